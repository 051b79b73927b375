//! φ(t) (and optionally φ'(t)) of the selected trajectory, a scrolling window of the last
//! seconds, with a cursor linked to the phase plane and the potential.

use eframe::egui;
use egui_plot::{Legend, Line, Plot, PlotBounds, PlotPoints, VLine};

use super::ViewOptions;
use super::plot_background::ShowWithBackground as _;
use super::theme::Palette;
use crate::sim::Sim;

/// Plot id.
pub const PLOT_ID: &str = "time_series";

/// Window widths offered [s].
pub const WINDOWS_S: [f64; 4] = [5.0, 10.0, 30.0, 60.0];

/// The time-series panel, with the cursor at `hover_t_s` (last frame's). Returns the plot's
/// rectangle and the time under the pointer now (for the other views' cursors).
pub fn time_series_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    view: &mut ViewOptions,
    hover_t_s: Option<f64>,
    palette: &Palette,
) -> (egui::Rect, Option<f64>) {
    let (phi_name, dphi_name) = super::free_support::disc_angle_names(sim);
    ui.horizontal_wrapped(|ui| {
        ui.checkbox(&mut view.show_dphi, format!("{dphi_name}(t)"));
        ui.label("window");
        for w in WINDOWS_S {
            ui.selectable_value(&mut view.time_window_s, w, format!("{w} s"));
        }
    });
    let trajectory = sim.selected_trajectory();
    let now = trajectory.map_or(0.0, |t| t.t_s());
    let window = view.time_window_s;
    // With a free support, φ2'(t) in a plot of its own below.
    let free_height = if sim.free_mode().is_some() {
        0.4 * ui.available_height()
    } else {
        0.0
    };
    let response = Plot::new(PLOT_ID)
        .height(ui.available_height() - free_height)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .x_axis_label("t [s]")
        .x_grid_spacer(egui_plot::uniform_grid_spacer(super::axes::time_grid_steps))
        .legend(Legend::default())
        .show_with_background(ui, |plot_ui| {
            let t0 = (now - window).max(0.0);
            if let Some(t) = trajectory {
                let color = palette.trajectory(t.color_index);
                let recent = || t.history().iter().filter(move |h| h.t_s >= t0);
                let phi: PlotPoints<'_> = recent().map(|h| [h.t_s, h.phi_rad]).collect();
                plot_ui.line(
                    Line::new(format!("{phi_name} [rad]"), phi)
                        .color(color)
                        .width(palette.line_width),
                );
                if view.show_dphi {
                    let dphi: PlotPoints<'_> =
                        recent().map(|h| [h.t_s, h.dphi_rad_per_s]).collect();
                    plot_ui.line(
                        Line::new(format!("{dphi_name} [rad/s]"), dphi)
                            .color(color.gamma_multiply(0.6))
                            .width(palette.line_width * 0.8),
                    );
                }
                let (lo, hi) = recent().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), h| {
                    let (a, b) = if view.show_dphi {
                        (
                            h.phi_rad.min(h.dphi_rad_per_s),
                            h.phi_rad.max(h.dphi_rad_per_s),
                        )
                    } else {
                        (h.phi_rad, h.phi_rad)
                    };
                    (lo.min(a), hi.max(b))
                });
                if lo.is_finite() && hi.is_finite() {
                    let pad = 0.08 * (hi - lo).max(0.2);
                    plot_ui.set_plot_bounds(PlotBounds::from_min_max(
                        [t0, lo - pad],
                        [t0 + window, hi + pad],
                    ));
                }
            }
            if let Some(t) = hover_t_s {
                plot_ui.vline(VLine::new("", t).color(egui::Color32::WHITE).width(1.0));
            }
        });
    if sim.free_mode().is_some() {
        let t0 = (now - window).max(0.0);
        super::free_support::dphi2_plot_ui(ui, sim, (t0, window), hover_t_s, palette);
    }
    let r = &response.response;
    let hovered_t_s = r
        .hover_pos()
        .map(|pos| response.transform.value_from_position(pos).x)
        .filter(|t| *t >= 0.0 && *t <= now);
    (r.rect, hovered_t_s)
}
