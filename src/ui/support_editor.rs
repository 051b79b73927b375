//! The parameter panel's support row (physics.md §7): driven | free, and with a free support
//! J2 (a slider and a typed box), with the read-out of the reduced system the portrait shows.

use eframe::egui;

use crate::physics::free_support::{DEFAULT_J2_KG_M2, J2_RANGE_KG_M2, Support, j2_allowed};
use crate::physics::{EquilibriumKind, parse_finite, wrap_angle};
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
        let slider = ui.add(slider);
        super::a11y::set_value_text(&slider, super::a11y::value_text(value, "kg m²"));
        if slider.changed() {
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
            .on_hover_text(format!("Type a value: {}", j2_allowed()))
            .accessible_name(super::a11y::typed_label(J2_LABEL));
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
