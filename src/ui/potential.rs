//! The potential V(φ) with the equilibria, the selected trajectory's energy and a ball at
//! its φ. Click releases a new trajectory from rest there. Overlay: V for several values of
//! one parameter (as the paper's figure 2 does for e).

use std::f64::consts::PI;

use eframe::egui::{self, Color32};
use egui_plot::{HLine, Legend, Line, MarkerShape, Plot, PlotPoints, Points};

use super::params::slider_range;
use super::plot_background::ShowWithBackground as _;
use super::theme::Palette;
use super::{ViewOptions, field_label};
use crate::physics::{Coefficients, EquilibriumKind, ParamField, State, wrap_angle};
use crate::sim::{Intent, Sim, Trajectory};

/// Plot id.
pub const PLOT_ID: &str = "potential";

/// Values of the overlay parameter: five, evenly over its slider range.
pub fn overlay_values(field: ParamField) -> [f64; 5] {
    let (lo, hi) = slider_range(field);
    // Avoid r = its lower end exactly at 0 etc.: the slider ranges are all valid.
    std::array::from_fn(|k| lo + (hi - lo) * (k as f64 + 0.5) / 5.0)
}

/// The potential panel (`hover_t_s`: the time series' cursor, marked on the selected
/// trajectory). Returns the plot's rectangle.
pub fn potential_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    view: &mut ViewOptions,
    hover_t_s: Option<f64>,
    palette: &Palette,
    intents: &mut Vec<Intent>,
) -> egui::Rect {
    if let Some(free) = sim.free_mode() {
        return super::free_support::u_eff_ui(ui, sim, free, hover_t_s, palette, intents);
    }
    ui.horizontal_wrapped(|ui| {
        if sim.drive().is_constant() {
            ui.label("V(φ) [1/s²]");
        } else {
            ui.label(format!(
                "V(φ; ω2(t) = {:.3} rad/s) [1/s²], the instantaneous potential",
                sim.portrait_omega2_rad_per_s()
            ));
        }
        egui::ComboBox::from_id_salt("overlay")
            .selected_text(match view.overlay {
                None => "overlay: none".to_owned(),
                Some(f) => format!("overlay: {}", field_label(f)),
            })
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut view.overlay, None, "none");
                for f in super::params::MOTION_FIELDS {
                    ui.selectable_value(&mut view.overlay, Some(f), field_label(f));
                }
            })
            .response
            .widget_info(|| super::combo_info("overlay parameter"));
    });
    let c = sim.portrait_now().coefficients;
    let overlay = view.overlay;
    let params = *sim.params();
    let mut plot = Plot::new(PLOT_ID)
        .allow_drag(false)
        .allow_boxed_zoom(false)
        .x_axis_label("φ [rad]")
        .default_x_bounds(-PI, PI)
        .auto_bounds([false, true]);
    if overlay.is_some() {
        plot = plot.legend(Legend::default());
    }
    let response = plot.show_with_background(ui, |plot_ui| {
        if let Some(field) = overlay {
            for (k, value) in overlay_values(field).into_iter().enumerate() {
                if let Ok(p) = params.with(field, value) {
                    let ck = Coefficients::from_params(&p);
                    let label = format!("{} = {value:.4}", field_label(field));
                    plot_ui.line(
                        Line::new(
                            label,
                            PlotPoints::from_explicit_callback(
                                move |x| ck.potential(x),
                                -PI..=PI,
                                400,
                            ),
                        )
                        .color(palette.trajectory(k + 3).gamma_multiply(0.8))
                        .width(1.0),
                    );
                }
            }
        }
        plot_ui.line(
            Line::new(
                "V (current)",
                PlotPoints::from_explicit_callback(move |x| c.potential(x), -PI..=PI, 600),
            )
            .color(palette.potential)
            .width(palette.line_width + 0.5),
        );
        for e in sim.portrait_now().equilibria.iter() {
            equilibrium_marker(plot_ui, palette, e.kind, e.phi_rad, e.energy);
        }
        if let Some(t) = sim.selected_trajectory() {
            let marks = SelectedMarks {
                energy_label: "E",
                energy: t.energy0(),
                phi_now_rad: t.wrapped_state().phi_rad,
            };
            marks.draw(plot_ui, palette, t, hover_t_s, |x| c.potential(x));
        }
    });
    release_on_click(&response, intents)
}

/// An equilibrium on a curve of energy against φ: ○ a centre, × a saddle, ◇ a degenerate one,
/// at (φ*, its energy); a saddle at −π also at +π.
pub(super) fn equilibrium_marker(
    plot_ui: &mut egui_plot::PlotUi<'_>,
    palette: &Palette,
    kind: EquilibriumKind,
    phi_rad: f64,
    energy: f64,
) {
    let (shape, filled) = match kind {
        EquilibriumKind::Center => (MarkerShape::Circle, false),
        EquilibriumKind::Saddle => (MarkerShape::Cross, true),
        EquilibriumKind::Degenerate => (MarkerShape::Diamond, false),
    };
    let mut pts = vec![[phi_rad, energy]];
    if (phi_rad + PI).abs() < 1e-9 {
        pts.push([PI, energy]);
    }
    plot_ui.points(
        Points::new("", pts)
            .shape(shape)
            .filled(filled)
            .radius(palette.marker_radius + 1.5)
            .color(palette.equilibrium),
    );
}

/// The selected trajectory on a curve of energy against φ: its energy as a line, its ball at
/// φ now, and the time series' cursor.
pub(super) struct SelectedMarks {
    /// The energy line's name.
    pub energy_label: &'static str,
    /// Its energy (in the curve's units).
    pub energy: f64,
    /// φ now, wrapped [rad].
    pub phi_now_rad: f64,
}

impl SelectedMarks {
    /// Draws them on the curve `curve` (φ → energy) for trajectory `t`.
    pub(super) fn draw(
        &self,
        plot_ui: &mut egui_plot::PlotUi<'_>,
        palette: &Palette,
        t: &Trajectory,
        hover_t_s: Option<f64>,
        curve: impl Fn(f64) -> f64,
    ) {
        let color = palette.trajectory(t.color_index);
        plot_ui.hline(
            HLine::new(self.energy_label, self.energy)
                .color(color)
                .width(1.0),
        );
        let phi = self.phi_now_rad;
        plot_ui.points(
            Points::new("", vec![[phi, curve(phi)]])
                .shape(MarkerShape::Circle)
                .filled(true)
                .radius(palette.marker_radius + 2.5)
                .color(color),
        );
        if let Some(t_hover) = hover_t_s
            && let Some(h) = t
                .history()
                .iter()
                .min_by(|a, b| (a.t_s - t_hover).abs().total_cmp(&(b.t_s - t_hover).abs()))
        {
            let x = wrap_angle(h.phi_rad);
            plot_ui.points(
                Points::new("cursor", vec![[x, curve(x)]])
                    .shape(MarkerShape::Diamond)
                    .radius(palette.marker_radius + 2.0)
                    .color(Color32::WHITE),
            );
        }
    }
}

/// A click on a curve of energy against φ releases a trajectory from rest at that φ.
/// Returns the plot's rectangle.
pub(super) fn release_on_click(
    response: &egui_plot::PlotResponse<()>,
    intents: &mut Vec<Intent>,
) -> egui::Rect {
    let r = &response.response;
    if r.clicked()
        && let Some(pos) = r.interact_pointer_pos()
    {
        let p = response.transform.value_from_position(pos);
        intents.push(Intent::AddTrajectory(State::new(wrap_angle(p.x), 0.0)));
    }
    r.rect
}
