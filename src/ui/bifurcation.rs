//! The bifurcation diagram φ*(p): the equilibria against one parameter over its slider range,
//! centres solid and saddles dashed, every transition (fold, pitchfork) marked with its value,
//! and the current value as a cursor: a click or a drag sets the parameter exactly as its
//! slider does, and so do the arrow keys while the plot has the focus (Tab to it, or click
//! it; Shift for ten steps). It follows the other sliders (recomputed when they move).

use eframe::egui::{self, Color32};
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Text, VLine};

use crate::physics::transitions::Transition;
use crate::physics::{EquilibriumKind, ParamField, Params};
use crate::sim::{Intent, Sim};

use super::field_label;
use super::keyboard::{self, Step};
use super::params::{MOTION_FIELDS, slider_range};
use super::theme::Palette;

pub use crate::plots::bifurcation::{Branch, Diagram, diagram};

/// The view's own state: the parameter swept, the diagram, the last transform.
#[derive(Clone, Debug)]
pub struct BifurcationView {
    /// The swept parameter (default ω2).
    pub field: ParamField,
    /// Whether the separatrix energies against p are shown under the diagram.
    pub show_separatrix_energies: bool,
    diagram: Option<Diagram>,
    transform: Option<egui_plot::PlotTransform>,
    energies_transform: Option<egui_plot::PlotTransform>,
    /// Where the marker of ω2(t) was drawn in the last frame [rad/s] (under a speed
    /// programme, with ω2 swept).
    drive_marker_rad_per_s: Option<f64>,
}

impl Default for BifurcationView {
    fn default() -> Self {
        Self {
            field: ParamField::Omega2,
            show_separatrix_energies: false,
            diagram: None,
            transform: None,
            energies_transform: None,
            drive_marker_rad_per_s: None,
        }
    }
}

impl BifurcationView {
    /// The last frame's transform (plot ↔ screen); `None` where not shown.
    pub fn transform(&self) -> Option<egui_plot::PlotTransform> {
        self.transform
    }

    /// Marks the view as not shown this frame.
    pub fn hidden(&mut self) {
        self.transform = None;
        self.energies_transform = None;
    }

    /// The separatrix-energy plot's transform of the last frame (p ↔ E), where it is shown.
    pub fn energies_transform(&self) -> Option<egui_plot::PlotTransform> {
        self.energies_transform
    }

    /// The separatrix energies against p of the current diagram: polylines of (p, E) [1/s²].
    pub fn separatrix_energy_curves(&self) -> &[Vec<[f64; 2]>] {
        self.diagram
            .as_ref()
            .map_or(&[], |d| d.separatrix_energies.as_slice())
    }

    /// The transitions of the current diagram (value, φ*, kind).
    pub fn transitions(&self) -> &[Transition] {
        self.diagram
            .as_ref()
            .map_or(&[], |d| d.transitions.as_slice())
    }

    fn update(&mut self, params: &Params) {
        let (lo, _) = slider_range(self.field);
        let Ok(others) = params.with(self.field, lo) else {
            self.diagram = None;
            return;
        };
        if self
            .diagram
            .as_ref()
            .is_some_and(|d| d.field == self.field && d.others == others)
        {
            return;
        }
        self.diagram = diagram(others, self.field);
    }

    /// Where the marker of ω2(t) was drawn in the last frame [rad/s]: `Some` under a speed
    /// programme with ω2 swept.
    pub fn drive_marker_rad_per_s(&self) -> Option<f64> {
        self.drive_marker_rad_per_s
    }

    /// The view; pushes `SetParams` when the cursor is clicked or dragged.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        palette: &Palette,
        intents: &mut Vec<Intent>,
    ) {
        self.header_ui(ui);
        self.update(sim.params());
        let energies_height = if self.show_separatrix_energies {
            (0.38 * ui.available_height()).max(80.0)
        } else {
            0.0
        };
        let plots = DiagramPlots {
            link: egui::Id::unique("bifurcation_p"),
            energies_height,
        };
        self.diagram_plot_ui(ui, sim, palette, &plots, intents);
        if self.show_separatrix_energies {
            self.energies_plot_ui(ui, sim, palette, &plots, intents);
        }
    }

    /// The row over the plots: the swept parameter, the separatrix energies' checkbox.
    fn header_ui(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Equilibria φ* against");
            egui::ComboBox::from_id_salt("bifurcation_param")
                .selected_text(field_label(self.field))
                .show_ui(ui, |ui| {
                    for f in MOTION_FIELDS {
                        ui.selectable_value(&mut self.field, f, field_label(f));
                    }
                })
                .response
                .widget_info(|| super::combo_info("bifurcation parameter"));
            ui.checkbox(&mut self.show_separatrix_energies, "E_sep(p)")
                .on_hover_text("The separatrix energies against the parameter, under the diagram");
            ui.weak("click, drag or arrow keys (focused): set it");
        });
    }

    /// The diagram φ*(p): the branches, the transitions, the current value and, under a speed
    /// programme with ω2 swept, where ω2(t) has got to.
    fn diagram_plot_ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        palette: &Palette,
        plots: &DiagramPlots,
        intents: &mut Vec<Intent>,
    ) {
        let params = *sim.params();
        let field = self.field;
        let current = params.get(field);
        let (lo, hi) = slider_range(field);
        let diagram = self.diagram.as_ref();
        let weak = ui.visuals().weak_text_color();
        let drive_marker = field == ParamField::Omega2 && sim.driven().is_some();
        let response = Plot::new("bifurcation")
            .height((ui.available_height() - plots.energies_height).max(120.0))
            .link_axis(plots.link, [true, false])
            .link_cursor(plots.link, [true, false])
            .allow_drag(false)
            .allow_boxed_zoom(false)
            .x_axis_label(field_label(field))
            .y_axis_label("φ* [rad]")
            .default_x_bounds(lo, hi)
            .default_y_bounds(-std::f64::consts::PI, std::f64::consts::PI)
            .show(ui, |plot_ui| {
                super::plot_items::two_finger_pan(plot_ui);
                if let Some(d) = diagram {
                    branches_plot(plot_ui, d, palette);
                    transitions_plot(plot_ui, d, palette, weak);
                }
                plot_ui.vline(current_value_line(current, palette));
                if drive_marker {
                    drive_marker_plot(plot_ui, sim, palette);
                }
            });
        self.drive_marker_rad_per_s = drive_marker.then(|| sim.omega2_now_rad_per_s());
        let transform = response.transform;
        self.transform = Some(transform);
        self.interact(&response.response, transform, &params, intents);
    }

    /// The separatrix energies against p under the diagram, with the current ones marked.
    fn energies_plot_ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        palette: &Palette,
        plots: &DiagramPlots,
        intents: &mut Vec<Intent>,
    ) {
        let params = *sim.params();
        let field = self.field;
        let current = params.get(field);
        let (lo, hi) = slider_range(field);
        let curves = self
            .diagram
            .as_ref()
            .map_or(&[][..], |d| d.separatrix_energies.as_slice());
        let current_energies = sim.portrait().separatrix_energies.as_slice();
        let energies = Plot::new("bifurcation_separatrix_energies")
            .height(plots.energies_height)
            .link_axis(plots.link, [true, false])
            .link_cursor(plots.link, [true, false])
            .allow_drag(false)
            .allow_boxed_zoom(false)
            .x_axis_label(field_label(field))
            .y_axis_label("E_sep [1/s²]")
            .default_x_bounds(lo, hi)
            .show(ui, |plot_ui| {
                for curve in curves {
                    let points: PlotPoints<'_> = curve.iter().copied().collect();
                    plot_ui.line(
                        Line::new("separatrix energy", points)
                            .color(palette.separatrix)
                            .width(palette.line_width),
                    );
                }
                let now: Vec<[f64; 2]> = current_energies.iter().map(|&e| [current, e]).collect();
                if !now.is_empty() {
                    plot_ui.points(
                        Points::new("now", now)
                            .shape(MarkerShape::Circle)
                            .radius(4.0)
                            .filled(true)
                            .color(palette.current),
                    );
                }
                plot_ui.vline(current_value_line(current, palette));
            });
        self.energies_transform = Some(energies.transform);
        self.interact(&energies.response, energies.transform, &params, intents);
    }

    /// A click or drag sets the parameter at the pointer, and the arrow keys (the plot
    /// focused) move it by a step of the visible range (Left and Down lower it; Shift for
    /// ten steps) within the diagram's span; hovering names the portrait there.
    fn interact(
        &self,
        r: &egui::Response,
        transform: egui_plot::PlotTransform,
        params: &Params,
        intents: &mut Vec<Intent>,
    ) {
        let field = self.field;
        if (r.clicked() || r.dragged())
            && let Some(pos) = r.interact_pointer_pos()
        {
            let range = field.range();
            let value = transform
                .value_from_position(pos)
                .x
                .clamp(range.min, range.max);
            if let Ok(p) = params.with(field, value) {
                intents.push(Intent::SetParams(p));
            }
        }
        if let Some(keys) = keyboard::plot_keys(r, super::layout::ViewKind::Bifurcation) {
            let steps = keys.steps_x + keys.steps_y;
            // Within the diagram's span (the slider's), where a click can set it.
            let (lo, hi) = slider_range(field);
            let step = Step::across(transform.bounds().width());
            let value = step.moved(params.get(field), steps).clamp(lo, hi);
            if steps != 0.0
                && let Ok(p) = params.with(field, value)
                && p != *params
            {
                intents.push(Intent::SetParams(p));
            }
        }
        if r.hovered()
            && let Some(pos) = r.hover_pos()
        {
            let value = transform.value_from_position(pos).x;
            if let Ok(p) = params.with(field, value) {
                let regime = crate::physics::Regime::at(&p);
                r.clone().on_hover_text(format!(
                    "{} = {value:.4}: {} ({} centre(s), {} saddle(s))",
                    field_label(field),
                    regime.name(),
                    regime.centers,
                    regime.saddles
                ));
            }
        }
    }
}

fn kind_name(kind: EquilibriumKind) -> &'static str {
    match kind {
        EquilibriumKind::Center => "centres",
        EquilibriumKind::Saddle => "saddles",
        EquilibriumKind::Degenerate => "degenerate",
    }
}

/// How the diagram and the separatrix energies under it share the p axis.
struct DiagramPlots {
    /// The id linking their p axes and cursors.
    link: egui::Id,
    /// The separatrix energies' plot height [points] (0 where it is not shown).
    energies_height: f32,
}

/// The cursor at the current value of the swept parameter.
fn current_value_line(current: f64, palette: &Palette) -> VLine {
    VLine::new("current value", current)
        .color(palette.current)
        .width(1.5)
}

/// The branches: centres solid, saddles dashed, degenerate ones in the equilibrium colour.
fn branches_plot(plot_ui: &mut egui_plot::PlotUi<'_>, d: &Diagram, palette: &Palette) {
    for b in &d.branches {
        let points: PlotPoints<'_> = b.points.iter().copied().collect();
        let line = Line::new(kind_name(b.kind), points).width(palette.line_width);
        plot_ui.line(match b.kind {
            EquilibriumKind::Center => line.color(palette.separatrix),
            EquilibriumKind::Saddle => line
                .color(palette.separatrix)
                .style(LineStyle::dashed_dense()),
            EquilibriumKind::Degenerate => line.color(palette.equilibrium),
        });
    }
}

/// Each transition as a diamond with its kind and value.
fn transitions_plot(
    plot_ui: &mut egui_plot::PlotUi<'_>,
    d: &Diagram,
    palette: &Palette,
    weak: Color32,
) {
    for t in &d.transitions {
        plot_ui.points(
            Points::new(t.kind.name(), vec![[t.value, t.phi_rad]])
                .shape(MarkerShape::Diamond)
                .radius(5.0)
                .filled(true)
                .color(palette.equilibrium),
        );
        plot_ui.text(Text::new(
            "transition",
            PlotPoint::new(t.value, t.phi_rad + 0.35),
            egui::RichText::new(format!("{} {:.6}", t.kind.name(), t.value))
                .small()
                .color(weak),
        ));
    }
}

/// Under a speed programme: where ω2(t) has got to (the selected trajectory's time), with the
/// equilibria of the instantaneous potential on it.
fn drive_marker_plot(plot_ui: &mut egui_plot::PlotUi<'_>, sim: &Sim, palette: &Palette) {
    let now = sim.omega2_now_rad_per_s();
    let marker = palette.foreground;
    plot_ui.vline(
        VLine::new("ω2(t)", now)
            .color(marker)
            .style(LineStyle::dashed_loose())
            .width(1.5),
    );
    let points: Vec<[f64; 2]> = sim
        .portrait_now()
        .equilibria
        .iter()
        .map(|e| [now, e.phi_rad])
        .collect();
    plot_ui.points(
        Points::new("ω2(t)", points)
            .shape(MarkerShape::Circle)
            .radius(4.0)
            .filled(true)
            .color(marker),
    );
    plot_ui.text(Text::new(
        "ω2(t)",
        PlotPoint::new(now, -2.8),
        egui::RichText::new(format!("ω2(t) = {now:.3}"))
            .small()
            .color(marker),
    ));
}

impl super::view::View for BifurcationView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::Bifurcation
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        BifurcationView::ui(self, ui, ctx.sim, ctx.palette, ctx.intents);
    }

    fn hidden(&mut self) {
        BifurcationView::hidden(self);
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.transform.map(|t| *t.frame())
    }

    fn driven_only(&self) -> bool {
        true
    }
}
