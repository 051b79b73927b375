//! The (λ, ψ) map: the astroid |λ|^{2/3} + |ψ|^{2/3} = 1 with its regions named, the line
//! ψ = 0 of the perfect pitchfork, and the current parameter point, draggable: dragging it
//! sets ω2 and a (λ ∝ 1/ω2², ψ = λ a ω2²/g), the other parameters held; so do the arrow
//! keys while the map has the focus (Tab to it, or click it): Left/Right move λ, Up/Down ψ,
//! by a step of the range shown (Shift for ten). While another slider moves, the point
//! leaves a short trace.

use std::collections::VecDeque;

use eframe::egui::{self, Pos2};
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Text};

use super::keyboard::{self, Step};
use super::plot_background::ShowWithBackground as _;
use super::theme::Palette;
use crate::physics::{Coefficients, ParamField, Params, Regime, astroid_point, omega2_and_a_for};
use crate::sim::{Intent, Sim};

/// Points of the trace kept (the last ones).
const TRACE_POINTS: usize = 48;
/// How near the point [px] a press grabs it.
const GRAB_RADIUS_PX: f32 = 14.0;
/// The plotted window: λ ∈ [−1.6, 1.6], ψ ∈ [−1.2, 1.2]; the point is pinned to its edge
/// when outside.
const LAMBDA_EXTENT: f64 = 1.6;
const PSI_EXTENT: f64 = 1.2;

/// The view's own state: the trace, the drag, and the last frame's transform.
#[derive(Clone, Debug, Default)]
pub struct LambdaPsiView {
    trace: VecDeque<[f64; 2]>,
    last: Option<[f64; 2]>,
    dragging: bool,
    transform: Option<egui_plot::PlotTransform>,
}

impl LambdaPsiView {
    /// The last frame's transform between the plot (λ, ψ) and the screen (for tests, the page).
    pub fn transform(&self) -> Option<egui_plot::PlotTransform> {
        self.transform
    }

    /// The trace's points, oldest first.
    pub fn trace(&self) -> impl Iterator<Item = [f64; 2]> + '_ {
        self.trace.iter().copied()
    }

    /// Marks the view as not shown this frame.
    pub fn hidden(&mut self) {
        self.transform = None;
    }

    /// Follows the current point: a move that did not come from this view's drag extends the
    /// trace; undefined (λ, ψ) clears it.
    fn follow(&mut self, point: Option<[f64; 2]>) {
        match point {
            None => {
                self.trace.clear();
                self.last = None;
            }
            Some(p) if self.last != Some(p) => {
                if self.dragging {
                    self.trace.clear();
                } else {
                    if self.trace.is_empty()
                        && let Some(previous) = self.last
                    {
                        self.trace.push_back(previous);
                    }
                    self.trace.push_back(p);
                    while self.trace.len() > TRACE_POINTS {
                        self.trace.pop_front();
                    }
                }
                self.last = Some(p);
            }
            Some(_) => {}
        }
    }

    /// The map, `height_pt` high, with the point draggable; pushes `SetParams` while it is
    /// dragged or clicked.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        palette: &Palette,
        intents: &mut Vec<Intent>,
        height_pt: f32,
    ) {
        let c = sim.portrait().coefficients;
        let point = lambda_psi(&c);
        self.follow(point);
        let response = self.map_plot_ui(ui, point, palette, height_pt);
        let transform = response.transform;
        self.transform = Some(transform);
        let r = &response.response;
        let base = *sim.params();
        if let Some(pos) = self.drag_target(ui, r, transform, point) {
            let p = transform.value_from_position(pos);
            if let Some(params) = params_at(&base, p) {
                intents.push(Intent::SetParams(params));
            }
        }
        if let Some(keys) = keyboard::plot_keys(r, super::layout::ViewKind::LambdaPsi)
            && let Some(target) = keyed_point(point, keys, transform.bounds())
            && let Some(params) = params_at(&base, target)
        {
            intents.push(Intent::SetParams(params));
        }
        if r.hovered()
            && let Some(pos) = r.hover_pos()
        {
            hover_text(r, sim, transform.value_from_position(pos));
        }
    }

    /// The plot: the astroid, the regions' names, the trace and the point (or why it is
    /// undefined).
    fn map_plot_ui(
        &self,
        ui: &mut egui::Ui,
        point: Option<[f64; 2]>,
        palette: &Palette,
        height_pt: f32,
    ) -> egui_plot::PlotResponse<()> {
        let weak = ui.visuals().weak_text_color();
        let ui_colors = (ui.visuals().text_color(), weak);
        Plot::new("lambda_psi")
            .height(height_pt.max(120.0))
            .data_aspect(1.0)
            .allow_drag(false)
            .allow_zoom(false)
            .allow_scroll(false)
            .allow_double_click_reset(false)
            .x_axis_label("λ")
            .y_axis_label("ψ")
            .default_x_bounds(-LAMBDA_EXTENT, LAMBDA_EXTENT)
            .default_y_bounds(-PSI_EXTENT, PSI_EXTENT)
            .show_with_background(ui, |plot_ui| {
                for item in astroid_items(ui_colors) {
                    plot_ui.line(item);
                }
                for text in region_labels(weak) {
                    plot_ui.text(text);
                }
                if self.trace.len() > 1 {
                    let trace: PlotPoints<'_> = self.trace.iter().map(|&p| shown(p)).collect();
                    plot_ui.line(
                        Line::new("trace", trace).color(palette.current.gamma_multiply(0.45)),
                    );
                }
                match point {
                    Some(p) => plot_ui.points(
                        Points::new("(λ, ψ)", vec![shown(p)])
                            .shape(MarkerShape::Circle)
                            .filled(true)
                            .radius(6.0)
                            .color(palette.current),
                    ),
                    None => plot_ui.text(Text::new(
                        "undefined",
                        PlotPoint::new(0.0, -0.9),
                        "λ, ψ undefined here: k_c = 0",
                    )),
                }
            })
    }

    /// Where the point is being put this frame: the pointer while a drag that grabbed the
    /// point goes on, or where the map was clicked.
    fn drag_target(
        &mut self,
        ui: &egui::Ui,
        r: &egui::Response,
        transform: egui_plot::PlotTransform,
        point: Option<[f64; 2]>,
    ) -> Option<Pos2> {
        let near_point = |pos: Pos2| {
            point.is_some_and(|p| {
                let [l, s] = shown(p);
                transform
                    .position_from_point(&PlotPoint::new(l, s))
                    .distance(pos)
                    <= GRAB_RADIUS_PX
            })
        };
        let press_origin = ui.input(|i| i.pointer.press_origin());
        if r.drag_started_by(egui::PointerButton::Primary)
            && let Some(pos) = press_origin.or(r.interact_pointer_pos())
        {
            self.dragging = near_point(pos);
        }
        let moving = (self.dragging && r.dragged()) || r.clicked();
        let target = if moving {
            r.interact_pointer_pos()
        } else {
            None
        };
        if r.drag_stopped() {
            self.dragging = false;
        }
        target
    }
}

/// Where the arrow keys put the point (λ, ψ): a step of the range shown along each (a power
/// of ten, [`Step::across`]) within the plotted window, `None` where they ask for no move
/// or the point is undefined.
fn keyed_point(
    point: Option<[f64; 2]>,
    keys: super::help::CursorKeys,
    bounds: &egui_plot::PlotBounds,
) -> Option<PlotPoint> {
    let [l, s] = point?;
    if keys.steps_x == 0.0 && keys.steps_y == 0.0 {
        return None;
    }
    let along = |value: f64, steps: f64, span: f64| {
        if steps == 0.0 {
            value
        } else {
            Step::across(span).moved(value, steps)
        }
    };
    // Within the plotted window, where a click can put it.
    let [l, s] = shown([
        along(l, keys.steps_x, bounds.width()),
        along(s, keys.steps_y, bounds.height()),
    ]);
    Some(PlotPoint::new(l, s))
}

/// The parameters that put the point at `p` = (λ, ψ): `base` with the ω2 and a that reach it
/// (`None` where none do).
fn params_at(base: &Params, p: PlotPoint) -> Option<Params> {
    let (omega2, a) = omega2_and_a_for(base, p.x, p.y).ok()?;
    base.with(ParamField::Omega2, omega2)
        .and_then(|q| q.with(ParamField::A, a))
        .ok()
}

/// The hover text at `p` = (λ, ψ): how to drag, and what the portrait would be there (the
/// regime at the ω2 and a that reach it).
fn hover_text(r: &egui::Response, sim: &Sim, p: PlotPoint) {
    let what = params_at(sim.params(), p).map_or_else(String::new, |q| {
        let regime = Regime::at(&q);
        format!(
            "\n(λ, ψ) = ({:.3}, {:.3}): {}, {} equilibria (ω2 = {:.3} rad/s, a = {:.5} m)",
            p.x,
            p.y,
            regime.name(),
            regime.equilibria(),
            q.omega2_rad_per_s(),
            q.a_m()
        )
    });
    r.clone().on_hover_text(format!(
        "Drag the point (or click) to set ω2 and a (λ = k_g/k_c falls as 1/ω2², ψ = k_a/k_c grows with a); the other parameters stay{what}"
    ));
}

/// (λ, ψ) of the coefficients, where defined.
fn lambda_psi(c: &Coefficients) -> Option<[f64; 2]> {
    Some([c.lambda()?, c.psi()?])
}

/// A point pinned to the plotted window.
fn shown([l, s]: [f64; 2]) -> [f64; 2] {
    [
        l.clamp(-LAMBDA_EXTENT, LAMBDA_EXTENT),
        s.clamp(-PSI_EXTENT, PSI_EXTENT),
    ]
}

/// The astroid and the line ψ = 0 of the perfect pitchfork (dashed).
fn astroid_items((strong, weak): (egui::Color32, egui::Color32)) -> [Line<'static>; 2] {
    let curve: PlotPoints<'_> = (0..=256)
        .map(|k| {
            let (l, s) = astroid_point(std::f64::consts::TAU * k as f64 / 256.0);
            [l, s]
        })
        .collect();
    let axis: PlotPoints<'_> = vec![[-LAMBDA_EXTENT, 0.0], [LAMBDA_EXTENT, 0.0]].into();
    [
        Line::new("astroid", curve).color(strong),
        Line::new("ψ = 0: perfect pitchfork", axis)
            .color(weak)
            .style(LineStyle::dashed_dense()),
    ]
}

/// The regions' names.
fn region_labels(color: egui::Color32) -> [Text; 3] {
    let label = |x: f64, y: f64, text: &str| {
        Text::new(
            text,
            PlotPoint::new(x, y),
            egui::RichText::new(text).small().color(color),
        )
    };
    [
        label(0.0, 0.35, "inside: 4 equilibria"),
        label(0.0, 1.05, "outside: 2"),
        label(-1.05, 0.12, "ψ = 0"),
    ]
}

impl super::view::View for LambdaPsiView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::LambdaPsi
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        let height = ui.available_height();
        LambdaPsiView::ui(self, ui, ctx.sim, ctx.palette, ctx.intents, height);
    }

    fn hidden(&mut self) {
        LambdaPsiView::hidden(self);
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.transform.map(|t| *t.frame())
    }

    fn driven_only(&self) -> bool {
        true
    }
}
