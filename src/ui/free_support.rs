//! The free support in the views (physics.md §7): the support row of the parameter panel
//! (driven | free, J2), the reduced system's read-out, U_eff(φ) in place of V(φ), φ2'(t)
//! under φ(t), the controls' invariants, the 3D view's support angle, and the line the views
//! about the driven support show instead of their picture.

use std::f64::consts::PI;

use eframe::egui::{self, Color32};
use egui_plot::{Line, Plot, PlotBounds, PlotPoints, VLine};

use super::plot_background::ShowWithBackground as _;
use super::theme::Palette;
use crate::physics::free_support::{DEFAULT_J2_KG_M2, J2_RANGE_KG_M2, Support, j2_allowed};
use crate::physics::motion::MotionState;
use crate::physics::reactions::{driven_bearing_reactions, free_bearing_reactions};
use crate::physics::reduced::{ReducedOrbit, ReducedSystem};
use crate::physics::{
    EquilibriumKind, Params, Reactions, State, bearing_reactions, parse_finite, wrap_angle,
};
use crate::sim::{FreeMode, Intent, Sim};

/// The label of J2's slider and box.
pub const J2_LABEL: &str = "J2 [kg m²]";

/// The J2 being typed, why it was refused or clamped, and the J2 a switch to the free
/// support takes (the last one used).
#[derive(Clone, Debug)]
pub struct SupportEditor {
    text: Option<String>,
    message: Option<String>,
    last_j2_kg_m2: f64,
}

impl Default for SupportEditor {
    fn default() -> Self {
        Self {
            text: None,
            message: None,
            last_j2_kg_m2: DEFAULT_J2_KG_M2,
        }
    }
}

/// Reads a typed J2: in range, or clamped into it with a notice, or refused with the reason.
pub fn parse_typed_j2(text: &str) -> Result<(f64, Option<String>), String> {
    let value = parse_finite(text, &j2_allowed())
        .map_err(|why| format!("{J2_LABEL} = '{}': {why}", text.trim()))?;
    let (lo, hi) = (J2_RANGE_KG_M2.min, J2_RANGE_KG_M2.max);
    if value < lo || value > hi {
        let clamped = value.clamp(lo, hi);
        return Ok((
            clamped,
            Some(format!(
                "{J2_LABEL} = {value}: out of range, clamped to {clamped}; {}",
                j2_allowed()
            )),
        ));
    }
    Ok((value, None))
}

/// The support row (beside ω2): driven | free, and with a free support J2 (a logarithmic
/// slider over its whole range and a typed box). Switching restarts the trajectories.
pub fn support_row(
    ui: &mut egui::Ui,
    sim: &Sim,
    editor: &mut SupportEditor,
    intents: &mut Vec<Intent>,
) {
    let current = sim.support();
    if let Support::Free { j2_kg_m2 } = current {
        editor.last_j2_kg_m2 = j2_kg_m2;
    }
    ui.horizontal(|ui| {
        ui.label("support");
        let mut chosen = current;
        ui.selectable_value(&mut chosen, Support::Driven, "driven")
            .on_hover_text("A motor keeps the support's rate at ω2 (one degree of freedom)");
        let free = Support::Free {
            j2_kg_m2: editor.last_j2_kg_m2,
        };
        if ui
            .selectable_label(matches!(current, Support::Free { .. }), "free")
            .on_hover_text(
                "No motor: the support turns freely with moment of inertia J2, starting at \
                 φ2 = 0, φ2' = ω2 (two degrees of freedom)",
            )
            .clicked()
        {
            chosen = free;
        }
        if chosen != current {
            intents.push(Intent::SetSupport(chosen));
        }
    });
    let Support::Free { j2_kg_m2 } = current else {
        return;
    };
    ui.horizontal(|ui| {
        let mut value = j2_kg_m2;
        let slider = egui::Slider::new(&mut value, J2_RANGE_KG_M2.min..=J2_RANGE_KG_M2.max)
            .logarithmic(true)
            .smallest_positive(1e-6)
            .text(J2_LABEL)
            .max_decimals(6);
        if ui.add(slider).changed() {
            let j2 = value.clamp(J2_RANGE_KG_M2.min, J2_RANGE_KG_M2.max);
            intents.push(Intent::SetSupport(Support::Free { j2_kg_m2: j2 }));
            editor.text = None;
        }
        let mut text = editor.text.clone().unwrap_or_else(|| format!("{j2_kg_m2}"));
        let response = ui
            .add(
                egui::TextEdit::singleline(&mut text)
                    .desired_width(70.0)
                    .id_salt("j2_text"),
            )
            .on_hover_text(format!("Type a value: {}", j2_allowed()));
        if response.changed() {
            editor.text = Some(text.clone());
        }
        if response.lost_focus() && editor.text.is_some() {
            match parse_typed_j2(&text) {
                Ok((j2, note)) => {
                    intents.push(Intent::SetSupport(Support::Free { j2_kg_m2: j2 }));
                    editor.message = note;
                    editor.text = None;
                }
                Err(why) => editor.message = Some(why),
            }
        }
    });
    ui.weak(format!(
        "φ2(0) = 0, φ2'(0) = ω2 = {} rad/s",
        sim.params().omega2_rad_per_s()
    ));
    if let Some(message) = &editor.message {
        ui.colored_label(ui.visuals().warn_fg_color, message);
    }
}

/// The read-out of the reduced system the portrait shows: its p2 and relative equilibria
/// (φ*, kind, the support's rate W there, U_eff), always at least four lines of them.
pub fn reduced_readout_ui(ui: &mut egui::Ui, free: &FreeMode) {
    let r = free.reduced();
    ui.label(format!(
        "Free support (J2 = {} kg m²): the reduced system (Routh) at p2 = {:.6} kg m²/s, the \
         selected trajectory's.",
        free.j2_kg_m2(),
        r.p2()
    ));
    let eq = r.equilibria();
    let count = |k: EquilibriumKind| eq.iter().filter(|e| e.kind == k).count();
    ui.label(format!(
        "relative equilibria: {}: {} centre(s), {} saddle(s){}",
        eq.len(),
        count(EquilibriumKind::Center),
        count(EquilibriumKind::Saddle),
        match count(EquilibriumKind::Degenerate) {
            0 => String::new(),
            n => format!(", {n} degenerate"),
        }
    ));
    if r.potential_is_constant() {
        ui.label("U_eff is constant: every φ is a relative equilibrium");
    }
    for e in eq.iter() {
        ui.label(format!(
            "φ* = {:+.4} rad ({:+.1}°), {}, W = {:.3} rad/s, U_eff = {:.4} J",
            e.phi_rad,
            wrap_angle(e.phi_rad).to_degrees(),
            e.kind.name(),
            e.omega2_rad_per_s,
            e.energy_j
        ));
    }
    for _ in eq.len()..4 {
        ui.label(" ");
    }
}

/// The controls' read-out with a free support: the integrator and the selected trajectory's
/// two invariants with their relative drifts (`None` with a driven support).
pub fn controls_readout(sim: &Sim, step: &str) -> Option<String> {
    let free = sim.free_mode()?;
    let f = sim.selected_free();
    let or_dash = |v: Option<String>| v.unwrap_or_else(|| "—".to_owned());
    Some(format!(
        "Integrator: Gauss–Legendre symplectic, 4th order (free support, J2 = {} kg m²), step {step} · selected trajectory: E = {} J, |ΔE|/scale {} · p2 = {} kg m²/s, |Δp2|/scale {} · t = {:.2} s · {} trajectories",
        free.j2_kg_m2(),
        or_dash(f.map(|f| format!("{:.6}", f.energy0_j()))),
        or_dash(f.map(|f| format!("{:.1e}", f.energy_drift()))),
        or_dash(f.map(|f| format!("{:.6}", f.p2()))),
        or_dash(f.map(|f| format!("{:.1e}", f.p2_drift()))),
        f.map_or(0.0, |f| f.t_s()),
        sim.trajectories().len()
    ))
}

/// What a view about the driven support shows with a free support.
pub fn driven_only_ui(ui: &mut egui::Ui, what: &str) {
    ui.centered_and_justified(|ui| {
        ui.weak(format!(
            "{what}: driven support only. It is about the driven support's one degree of \
             freedom (ω2 constant); switch the support to driven to see it."
        ));
    });
}

/// The disc's angle and rate as every view names them: φ, φ' with a driven support (the
/// paper's one degree of freedom), φ1, φ1' with a free one (physics.md §7, beside the
/// support's φ2).
pub fn disc_angle_names(sim: &Sim) -> (&'static str, &'static str) {
    if sim.free_mode().is_some() {
        ("φ1", "φ1'")
    } else {
        ("φ", "φ'")
    }
}

/// What the 3D view draws: the parameters and the motion's state (the disc's (φ, φ') or
/// (φ1, φ1'), the support's φ2 and φ2', `Sim::motion_state_now`), with φ2 = 0 in the rotating
/// frame. The bearing reaction is [`scene_reactions`]'s.
pub fn scene_inputs(sim: &Sim, rotating_frame: bool) -> (Params, MotionState) {
    let state = sim.motion_state_now();
    let state = if rotating_frame {
        state.in_rotating_frame()
    } else {
        state
    };
    (*sim.params(), state)
}

/// The bearing reactions (support-frame components) at the state the 3D view draws: with a
/// free support at its φ2' and φ2'' (§7's accelerations), under a programmed speed at ω2(t)
/// and ω2'(t) on the selected trajectory's clock, else at the constant ω2.
pub fn scene_reactions(sim: &Sim) -> Reactions {
    if let Some(f) = sim.selected_free() {
        return free_bearing_reactions(f.support(), &f.state());
    }
    let p = sim.params();
    match sim.selected_trajectory() {
        Some(t) => match t.drive() {
            Some(driven) => driven_bearing_reactions(p, driven, t.programme_t_s(), t.state()),
            None => bearing_reactions(p, t.state()),
        },
        None => bearing_reactions(p, State::default()),
    }
}

/// The reduced system's vector field at (φ1, φ1'): (φ1', φ1'') with φ2' = p2/K − J12 φ1'/K.
pub fn reduced_vector_field(r: &ReducedSystem, s: State) -> State {
    let y = r.free_state(s.phi_rad, s.dphi_rad_per_s, 0.0);
    let (a1, _) = r.support().accelerations(&y);
    State::new(s.dphi_rad_per_s, a1)
}

/// φ1, φ1', the reduced energy and the orbit type at a state of the reduced phase plane.
pub fn reduced_hover_text(r: &ReducedSystem, s: State) -> String {
    let (phi, dphi) = (s.phi_rad, s.dphi_rad_per_s);
    let orbit = match r.classify(phi, dphi) {
        ReducedOrbit::Equilibrium { phi_rad } => {
            format!("at a relative equilibrium ({phi_rad:+.3})")
        }
        ReducedOrbit::Libration {
            phi_min_rad,
            phi_max_rad,
        } => format!("libration between {phi_min_rad:+.3} and {phi_max_rad:+.3}"),
        ReducedOrbit::Rotation => "rotation".to_owned(),
        ReducedOrbit::Separatrix => "separatrix".to_owned(),
    };
    let period = r
        .period_s(phi, dphi)
        .map_or(String::new(), |t| format!(", T = {t:.4} s"));
    format!(
        "φ1 = {phi:+.4} rad, φ1' = {dphi:+.4} rad/s, E = {:.5} J: {orbit}{period}; φ2' = {:.3} rad/s",
        r.energy_j(phi, dphi),
        r.support_rate(phi, dphi)
    )
}

/// The effective potential U_eff(φ) [J] of the reduced system, with its relative equilibria,
/// the selected trajectory's E and a ball at its φ1 (the potential view with a free
/// support). A click releases a trajectory from rest there. Returns the plot's rectangle.
pub fn u_eff_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    free: &FreeMode,
    hover_t_s: Option<f64>,
    palette: &Palette,
    intents: &mut Vec<Intent>,
) -> egui::Rect {
    let r = *free.reduced();
    ui.label(format!(
        "U_eff(φ) [J] of the reduced system at p2 = {:.5} kg m²/s",
        r.p2()
    ));
    let plot = Plot::new(super::potential::PLOT_ID)
        .allow_drag(false)
        .allow_boxed_zoom(false)
        .x_axis_label("φ1 [rad]")
        .y_axis_label("U_eff [J]")
        .default_x_bounds(-PI, PI)
        .auto_bounds([false, true]);
    let response = plot.show_with_background(ui, |plot_ui| {
        plot_ui.line(
            Line::new(
                "U_eff",
                PlotPoints::from_explicit_callback(move |x| r.u_eff(x), -PI..=PI, 600),
            )
            .color(palette.potential)
            .width(palette.line_width + 0.5),
        );
        for e in r.equilibria().iter() {
            super::potential::equilibrium_marker(plot_ui, palette, e.kind, e.phi_rad, e.energy_j);
        }
        if let (Some(f), Some(t)) = (sim.selected_free(), sim.selected_trajectory()) {
            let marks = super::potential::SelectedMarks {
                energy_label: "E [J]",
                energy: f.energy0_j(),
                phi_now_rad: wrap_angle(f.state().phi1_rad),
            };
            marks.draw(plot_ui, palette, t, hover_t_s, |x| r.u_eff(x));
        }
    });
    super::potential::release_on_click(&response, intents)
}

/// Plot id of φ2'(t).
pub const DPHI2_PLOT_ID: &str = "time_series_dphi2";

/// φ2'(t) of the selected trajectory over [t0, t0 + window] (under φ(t), with a free
/// support), with the time cursor.
pub fn dphi2_plot_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    (t0, window): (f64, f64),
    hover_t_s: Option<f64>,
    palette: &Palette,
) {
    Plot::new(DPHI2_PLOT_ID)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .x_axis_label("t [s]")
        .x_grid_spacer(egui_plot::uniform_grid_spacer(super::axes::time_grid_steps))
        .y_axis_label("φ2' [rad/s]")
        .legend(egui_plot::Legend::default())
        .show_with_background(ui, |plot_ui| {
            if let (Some(f), Some(t)) = (sim.selected_free(), sim.selected_trajectory()) {
                let recent = || f.history().iter().filter(move |h| h.t_s >= t0);
                let points: PlotPoints<'_> =
                    recent().map(|h| [h.t_s, h.state.dphi2_rad_per_s]).collect();
                plot_ui.line(
                    Line::new("φ2' [rad/s]", points)
                        .color(palette.trajectory(t.color_index))
                        .width(palette.line_width),
                );
                let (lo, hi) = recent().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), h| {
                    let w = h.state.dphi2_rad_per_s;
                    (lo.min(w), hi.max(w))
                });
                if lo.is_finite() && hi.is_finite() {
                    let pad = 0.08 * (hi - lo).max(1e-3 * hi.abs().max(lo.abs())).max(1e-9);
                    plot_ui.set_plot_bounds(PlotBounds::from_min_max(
                        [t0, lo - pad],
                        [t0 + window, hi + pad],
                    ));
                }
            }
            if let Some(t) = hover_t_s {
                plot_ui.vline(VLine::new("", t).color(Color32::WHITE).width(1.0));
            }
        });
}
