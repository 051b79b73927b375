//! The potential V(φ) (U_eff(φ1) with a free support) with the equilibria, the selected
//! trajectory's energy and a ball at its φ, drawn from [`crate::plots::potential`]'s model.
//! Click releases a new trajectory from rest there. Overlay: V for several values of one
//! parameter (as the paper's figure 2 does for e).

use std::f64::consts::PI;

use eframe::egui;
use egui_plot::{Legend, MarkerShape, Plot, Points};

use super::field_label;
use super::plot_background::ShowWithBackground as _;
use super::plot_items::{self, Names};
use super::theme::Palette;
use crate::physics::ParamField;
use crate::physics::{State, wrap_angle};
use crate::plots::potential;
use crate::sim::{Intent, Sim, Trajectory};

/// Plot id.
pub const PLOT_ID: &str = "potential";

pub use crate::plots::ranges::overlay_values;

/// The potential view's options (persisted with the settings, carried by links).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PotentialOptions {
    /// V(φ) also for several values of this parameter (none with a free support).
    pub overlay: Option<ParamField>,
}

/// The potential panel (`hover_t_s`: the time series' cursor, marked on the selected
/// trajectory): the model of [`crate::plots::potential`] — V(φ), the instantaneous V under a
/// programme, U_eff(φ1) with a free support. Returns the plot's rectangle.
pub fn potential_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    view: &mut PotentialOptions,
    hover_t_s: Option<f64>,
    palette: &Palette,
    intents: &mut Vec<Intent>,
) -> egui::Rect {
    let free = sim.free_mode().is_some();
    ui.horizontal_wrapped(|ui| {
        ui.label(potential::heading(sim));
        // U_eff has no overlay family.
        if !free {
            overlay_ui(ui, view);
        }
    });
    let overlay = view.overlay.filter(|_| !free);
    let model = potential::model(sim, overlay);
    let mut plot = Plot::new(PLOT_ID)
        .allow_drag(false)
        .allow_boxed_zoom(false)
        .x_axis_label(model.x_label.clone())
        .default_x_bounds(-PI, PI)
        .auto_bounds([false, true]);
    if free {
        plot = plot.y_axis_label(model.y_label.clone());
    }
    if overlay.is_some() {
        plot = plot.legend(Legend::default());
    }
    let curve = potential::Curve::of(sim);
    let response = plot.show_with_background(ui, |plot_ui| {
        super::plot_items::two_finger_pan(plot_ui);
        plot_items::draw(plot_ui, &model.items, palette, Names::Curves);
        if let (Some(t_hover), Some(t)) = (hover_t_s, sim.selected_trajectory()) {
            cursor(plot_ui, palette, t, t_hover, |x| curve.at(x));
        }
    });
    release_on_click(&response, intents)
}

/// The overlay's menu: none, or one parameter of the motion.
fn overlay_ui(ui: &mut egui::Ui, view: &mut PotentialOptions) {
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
}

/// The time series' cursor on a curve of energy against φ: the selected trajectory's state
/// nearest to `t_hover` (its own time), on the curve.
fn cursor(
    plot_ui: &mut egui_plot::PlotUi<'_>,
    palette: &Palette,
    t: &Trajectory,
    t_hover: f64,
    curve: impl Fn(f64) -> f64,
) {
    if let Some(h) = t
        .history()
        .iter()
        .min_by(|a, b| (a.t_s - t_hover).abs().total_cmp(&(b.t_s - t_hover).abs()))
    {
        let x = wrap_angle(h.phi_rad);
        plot_ui.points(
            Points::new("cursor", vec![[x, curve(x)]])
                .shape(MarkerShape::Diamond)
                .radius(palette.marker_radius + 2.0)
                .color(palette.foreground),
        );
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

/// The potential view's own state: where its plot was drawn.
#[derive(Clone, Debug, Default)]
pub struct PotentialView {
    /// The plot's rectangle of the last frame; `None` where not shown.
    rect: Option<egui::Rect>,
}

impl super::view::View for PotentialView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::Potential
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        self.rect = Some(potential_ui(
            ui,
            ctx.sim,
            &mut ctx.options.potential,
            ctx.hover_t_s,
            ctx.palette,
            ctx.intents,
        ));
    }

    fn hidden(&mut self) {
        self.rect = None;
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.rect
    }
}
