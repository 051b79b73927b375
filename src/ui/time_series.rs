//! φ(t) (and optionally φ'(t)) of the selected trajectory, a scrolling window of the last
//! seconds, with a cursor linked to the phase plane and the potential; with a free support
//! φ2'(t) under it. Drawn from [`crate::plots::time_series`]'s panels.

use eframe::egui;
use egui_plot::{Legend, Plot, PlotBounds, VLine};

use super::plot_background::ShowWithBackground as _;
use super::plot_items::{self, Names};
use super::theme::Palette;
use crate::plots::{PlotModel, time_series};
use crate::sim::Sim;

/// Plot id.
pub const PLOT_ID: &str = "time_series";

/// Window widths offered [s].
pub const WINDOWS_S: [f64; 4] = [5.0, 10.0, 30.0, 60.0];

/// The time series' options (persisted with the settings, carried by links).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct TimeSeriesOptions {
    /// φ'(t) too.
    pub show_dphi: bool,
    /// Width of the window [s] (one of [`WINDOWS_S`]).
    pub time_window_s: f64,
}

impl Default for TimeSeriesOptions {
    fn default() -> Self {
        Self {
            show_dphi: false,
            time_window_s: 10.0,
        }
    }
}

/// The time-series panel, with the cursor at `hover_t_s` (last frame's). Returns the plot's
/// rectangle and the time under the pointer now (for the other views' cursors).
pub fn time_series_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    view: &mut TimeSeriesOptions,
    hover_t_s: Option<f64>,
    palette: &Palette,
) -> (egui::Rect, Option<f64>) {
    let (_, dphi_name) = crate::plots::phase_plane::angle_names(sim);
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
    let t0 = (now - window).max(0.0);
    let panels = time_series::model(
        sim,
        &time_series::Options {
            show_dphi: view.show_dphi,
            window_s: Some(window),
        },
    )
    .unwrap_or_default();
    // With a free support, φ2'(t) in a plot of its own below (a programme's ω2(t) and E(t)
    // are in the readout and the exports).
    let free = sim.free_mode().is_some();
    let free_height = if free {
        0.4 * ui.available_height()
    } else {
        0.0
    };
    let response = panel_ui(
        ui,
        PLOT_ID,
        panels.first(),
        (t0, window),
        Some(ui.available_height() - free_height),
        hover_t_s,
        palette,
    );
    if free {
        panel_ui(
            ui,
            DPHI2_PLOT_ID,
            panels.get(1),
            (t0, window),
            None,
            hover_t_s,
            palette,
        );
    }
    let r = &response.response;
    let hovered_t_s = r
        .hover_pos()
        .map(|pos| response.transform.value_from_position(pos).x)
        .filter(|t| *t >= 0.0 && *t <= now);
    (r.rect, hovered_t_s)
}

/// Plot id of φ2'(t) (with a free support).
pub const DPHI2_PLOT_ID: &str = "time_series_dphi2";

/// One panel of the time series over [t0, t0 + window] (the view scrolls a window of fixed
/// width), its y range the model's, with the cursor at `hover_t_s`.
fn panel_ui(
    ui: &mut egui::Ui,
    id: &str,
    panel: Option<&PlotModel>,
    (t0, window): (f64, f64),
    height: Option<f32>,
    hover_t_s: Option<f64>,
    palette: &Palette,
) -> egui_plot::PlotResponse<()> {
    let mut plot = Plot::new(id)
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .x_axis_label("t [s]")
        .x_grid_spacer(egui_plot::uniform_grid_spacer(super::axes::time_grid_steps))
        .legend(Legend::default());
    if let Some(h) = height {
        plot = plot.height(h);
    }
    if let Some(p) = panel.filter(|_| id != PLOT_ID) {
        plot = plot.y_axis_label(p.y_label.clone());
    }
    plot.show_with_background(ui, |plot_ui| {
        if let Some(p) = panel {
            plot_items::draw(plot_ui, &p.items, palette, Names::Curves);
            if p.has_data() {
                plot_ui.set_plot_bounds(PlotBounds::from_min_max(
                    [t0, p.y_range.0],
                    [t0 + window, p.y_range.1],
                ));
            }
        }
        if let Some(t) = hover_t_s {
            plot_ui.vline(VLine::new("", t).color(palette.foreground).width(1.0));
        }
    })
}

/// The time series' own state: where its plot was drawn.
#[derive(Clone, Debug, Default)]
pub struct TimeSeriesView {
    /// The plot's rectangle of the last frame; `None` where not shown.
    rect: Option<egui::Rect>,
}

impl super::view::View for TimeSeriesView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::TimeSeries
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        let (rect, hover_t_s) = time_series_ui(
            ui,
            ctx.sim,
            &mut ctx.options.time_series,
            ctx.hover_t_s,
            ctx.palette,
        );
        self.rect = Some(rect);
        ctx.hover_t_s = hover_t_s;
    }

    fn hidden(&mut self) {
        self.rect = None;
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.rect
    }
}
