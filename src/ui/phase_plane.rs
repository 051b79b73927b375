//! The phase plane (φ, φ'): exact energy contours, separatrices, equilibria, an optional
//! direction field, and the user's trajectories. Click starts a trajectory, drag moves an
//! initial condition, right-click removes the nearest trajectory. From the keyboard (Tab to
//! the plot, or click it): the arrow keys move a crosshair, Enter starts a trajectory there
//! (Delete, the app's key, removes the selected one; Escape leaves).
//!
//! [`PhasePlaneView::ui`] sets up the plot, [`draw`] fills it, [`PhasePlaneView::interact`]
//! turns the pointer into intents (the drag state machine lives there),
//! [`PhasePlaneView::keyboard`] the keys, and the status line names the state under the
//! cursor (or the crosshair).

use eframe::egui::{self, Color32, Pos2};
use egui_plot::{Arrows, MarkerShape, Plot, PlotBounds, PlotPoint, PlotTransform, PlotUi, Points};

use super::help::CursorKeys;
use super::keyboard::{self, Step};
use super::plot_background::ShowWithBackground as _;
use super::plot_cache::StaticLines;
use super::plot_items::{self, Names};
use super::theme::Palette;
use crate::physics::{State, wrap_angle};
use crate::plots::phase_plane;
use crate::sim::{Intent, Sim};

/// How close [points] the pointer must be to an initial condition to grab it.
pub const GRAB_RADIUS: f32 = 10.0;

/// Plot id, shared with the tests (they find the plot's rectangle through it).
pub const PLOT_ID: &str = "phase_plane";

/// The phase plane's options (persisted with the settings, carried by links).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct PhasePlaneOptions {
    /// φ unwrapped (continuous) instead of one turn [−π, π].
    pub unwrapped: bool,
    /// The direction field (φ', φ'') on a grid.
    pub direction_field: bool,
    /// The family of energy contours.
    pub contours: bool,
    /// Length of the trails [s] (the 3D view's trail of C is as long).
    pub trail_s: f64,
}

impl Default for PhasePlaneOptions {
    fn default() -> Self {
        Self {
            unwrapped: false,
            direction_field: false,
            contours: true,
            trail_s: 4.0,
        }
    }
}

/// The phase plane's own state.
#[derive(Clone, Debug, Default)]
pub struct PhasePlaneView {
    /// Index of the trajectory whose initial condition is being dragged.
    dragging: Option<usize>,
    /// Whether the user zoomed or scrolled (else the plot fits itself to the portrait).
    manual_bounds: bool,
    /// The last frame's transform (screen ↔ plot); `None` where not shown.
    transform: Option<PlotTransform>,
    /// The keyboard's crosshair (φ as drawn, φ'), shown while the plot has the focus.
    cursor: Option<[f64; 2]>,
    /// Whether the plot had the keyboard focus when last drawn.
    focused: bool,
}

impl PhasePlaneView {
    /// The last frame's transform between the plot (φ, φ') and the screen.
    pub fn transform(&self) -> Option<PlotTransform> {
        self.transform
    }

    /// Marks the view as not shown this frame.
    pub fn hidden(&mut self) {
        // (`focused` stays: the next `ui` draws the crosshair by the last frame's focus.)
        self.transform = None;
    }

    /// The keyboard's crosshair (φ as drawn, φ'), where the plot is shown and has the focus.
    pub fn cursor(&self) -> Option<State> {
        self.cursor
            .filter(|_| self.focused && self.transform.is_some())
            .map(|[x, y]| State::new(x, y))
    }

    /// The plot with its status line; pushes what a click or drag asks for.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        view: &PhasePlaneOptions,
        hover_t_s: Option<f64>,
        palette: &Palette,
        intents: &mut Vec<Intent>,
    ) {
        let status_height = ui.text_style_height(&egui::TextStyle::Body) + 6.0;
        let (phi, dphi) = phase_plane::angle_names(sim);
        let plot = Plot::new(PLOT_ID)
            .allow_drag(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .x_axis_label(format!("{phi} [rad]"))
            .y_axis_label(format!("{dphi} [rad/s]"))
            .height((ui.available_height() - status_height).max(120.0))
            .show_crosshair(false);
        let fitted = (!self.manual_bounds).then(|| fitted_bounds(sim, view.unwrapped));
        let crosshair = self.cursor.filter(|_| self.focused);
        let crosshair_color = ui.visuals().strong_text_color();
        let response = plot.show_with_background(ui, |plot_ui| {
            super::plot_items::two_finger_pan(plot_ui);
            if let Some(bounds) = fitted {
                plot_ui.set_plot_bounds(bounds);
            }
            draw(plot_ui, sim, view, hover_t_s, palette);
            if let Some(c) = crosshair {
                crosshair_plot(plot_ui, c, crosshair_color);
            }
        });
        let transform = response.transform;
        self.transform = Some(transform);
        let mapping = Mapping {
            transform,
            unwrapped: view.unwrapped,
        };
        self.interact(ui, &response.response, &mapping, sim, intents);
        let keys = keyboard::plot_keys(&response.response, super::layout::ViewKind::PhasePlane);
        self.focused = keys.is_some();
        if let Some(keys) = keys
            && self.keyboard(keys, transform.bounds(), intents)
        {
            ui.ctx().request_repaint();
        }
        let mut text = match (self.cursor(), response.response.hover_pos()) {
            (Some(c), _) => format!(
                "Crosshair {} · Enter: start a trajectory here",
                hover_text(sim, c)
            ),
            (None, Some(pos)) => hover_text(sim, mapping.to_state(pos)),
            (None, None) => "Click: start a trajectory · drag its start: move it · right-click: remove · double-click: fit · Tab: keyboard crosshair".to_owned(),
        };
        // Under a programme, which portrait it is (the model's note; a free support's is in
        // the reduced read-out instead).
        if sim.free_mode().is_none()
            && let Some(note) = phase_plane::note(sim)
        {
            text = format!("{note} · {text}");
        }
        ui.label(egui::RichText::new(text).small());
    }

    /// The pointer on the plot: zoom hand-over, grabbing and dragging an initial condition,
    /// a click that starts or selects a trajectory, a right-click that removes one.
    fn interact(
        &mut self,
        ui: &egui::Ui,
        r: &egui::Response,
        mapping: &Mapping,
        sim: &Sim,
        intents: &mut Vec<Intent>,
    ) {
        // Zooming or scrolling hands the bounds to the user; a double click gives them back.
        if r.hovered() {
            let (scroll, zoom) = ui.input(|i| (i.smooth_scroll_delta, i.zoom_delta()));
            if scroll != egui::Vec2::ZERO || zoom != 1.0 {
                self.manual_bounds = true;
            }
        }
        if r.double_clicked() {
            self.manual_bounds = false;
        }
        let nearest_initial = |pos: Pos2| -> Option<usize> {
            sim.trajectories()
                .iter()
                .enumerate()
                .map(|(i, t)| (i, mapping.to_screen(t.initial).distance(pos)))
                .filter(|&(_, d)| d <= GRAB_RADIUS)
                .min_by(|a, b| a.1.total_cmp(&b.1))
                .map(|(i, _)| i)
        };
        // Grab by where the button went down (the drag only starts once the pointer has moved).
        let press_origin = ui.input(|i| i.pointer.press_origin());
        if r.drag_started_by(egui::PointerButton::Primary)
            && let Some(pos) = press_origin.or(r.interact_pointer_pos())
        {
            self.dragging = nearest_initial(pos);
            if let Some(i) = self.dragging {
                intents.push(Intent::Select(i));
            }
        }
        if let (Some(i), Some(pos)) = (self.dragging, r.interact_pointer_pos())
            && r.dragged()
        {
            intents.push(Intent::MoveInitial {
                index: i,
                to: mapping.to_state(pos),
            });
        }
        if r.drag_stopped() {
            self.dragging = None;
        }
        if r.clicked()
            && let Some(pos) = r.interact_pointer_pos()
        {
            let at = mapping.to_state(pos);
            // The keyboard's crosshair goes on from the click.
            self.cursor = Some([at.phi_rad, at.dphi_rad_per_s]);
            match nearest_initial(pos) {
                Some(i) => intents.push(Intent::Select(i)),
                None => intents.push(Intent::AddTrajectory(at)),
            }
        }
        // Right-click, or a long press on a touch screen, removes the nearest trajectory.
        if (r.secondary_clicked() || r.long_touched())
            && let Some(pos) = r.interact_pointer_pos()
        {
            // The nearest trajectory: by its initial condition or its current state.
            let nearest = sim
                .trajectories()
                .iter()
                .enumerate()
                .map(|(i, t)| {
                    let d = mapping
                        .to_screen(t.initial)
                        .distance(pos)
                        .min(mapping.to_screen(t.state()).distance(pos));
                    (i, d)
                })
                .min_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((i, _)) = nearest {
                intents.push(Intent::Remove(i));
            }
        }
    }
}

impl PhasePlaneView {
    /// The keys of the focused plot: the arrows move the crosshair by a step of the visible
    /// range (a power of ten, [`Step::across`]; Shift ten steps), kept inside it; Enter
    /// starts a trajectory at the crosshair. A crosshair not yet placed, or outside the range
    /// shown, starts in its middle. Returns whether the crosshair moved.
    fn keyboard(
        &mut self,
        keys: CursorKeys,
        bounds: &PlotBounds,
        intents: &mut Vec<Intent>,
    ) -> bool {
        let (min, max) = (bounds.min(), bounds.max());
        let steps = [Step::across(max[0] - min[0]), Step::across(max[1] - min[1])];
        let inside = |c: &[f64; 2]| (0..2).all(|k| (min[k]..=max[k]).contains(&c[k]));
        let before = self.cursor.filter(inside);
        let mut c =
            before.unwrap_or_else(|| [0, 1].map(|k| steps[k].moved(0.5 * (min[k] + max[k]), 0.0)));
        for (k, n) in [(0, keys.steps_x), (1, keys.steps_y)] {
            if n != 0.0 {
                c[k] = steps[k].moved(c[k], n).clamp(min[k], max[k]);
            }
        }
        if keys.start {
            intents.push(Intent::AddTrajectory(State::new(c[0], c[1])));
        }
        self.cursor = Some(c);
        before != Some(c)
    }
}

/// The crosshair: a vertical and a horizontal line through it (no marker of its own: the
/// circles and crosses are the centres and saddles).
fn crosshair_plot(plot_ui: &mut PlotUi<'_>, [x, y]: [f64; 2], color: Color32) {
    plot_ui.vline(
        egui_plot::VLine::new("crosshair", x)
            .color(color)
            .width(1.0),
    );
    plot_ui.hline(
        egui_plot::HLine::new("crosshair", y)
            .color(color)
            .width(1.0),
    );
}

/// Screen ↔ state for the plot as drawn (φ wrapped into one turn unless unwrapped).
struct Mapping {
    transform: PlotTransform,
    unwrapped: bool,
}

impl Mapping {
    fn to_state(&self, pos: Pos2) -> State {
        let p = self.transform.value_from_position(pos);
        State::new(p.x, p.y)
    }

    fn to_screen(&self, s: State) -> Pos2 {
        let x = if self.unwrapped {
            s.phi_rad
        } else {
            wrap_angle(s.phi_rad)
        };
        self.transform
            .position_from_point(&PlotPoint::new(x, s.dphi_rad_per_s))
    }
}

/// The bounds that fit the portrait (the model's).
fn fitted_bounds(sim: &Sim, unwrapped: bool) -> PlotBounds {
    let ((x0, x1), (y0, y1)) = phase_plane::fitted_ranges(sim, unwrapped);
    PlotBounds::from_min_max([x0, y0], [x1, y1])
}

/// Everything the plot shows: contours, separatrices, the direction field, equilibria,
/// trajectories and the time series' cursor on the selected one.
fn draw<'a>(
    plot_ui: &mut PlotUi<'a>,
    sim: &'a Sim,
    view: &PhasePlaneOptions,
    hover_t_s: Option<f64>,
    palette: &'a Palette,
) {
    let unwrapped = view.unwrapped;
    let bounds = plot_ui.plot_bounds();
    let shifts = phase_plane::copies((bounds.min()[0], bounds.max()[0]), unwrapped);
    // Contours and separatrices change only with the portrait: tessellated once.
    let key = (
        sim.portrait_now().coefficients,
        // With a free support the curves are the reduced system's at this J2 and p2.
        sim.free_mode()
            .map(|f| (f.j2_kg_m2().to_bits(), f.reduced().p2().to_bits())),
        view.contours,
        shifts.clone(),
        (
            palette.contour,
            palette.separatrix,
            palette.separatrix_width,
        ),
    );
    let ctx = plot_ui.ctx().clone();
    let id = plot_ui.response().id.with("curves");
    let line_shifts = shifts.clone();
    let contours = view.contours;
    plot_ui.add(StaticLines::new(&ctx, id, key, move || {
        phase_plane::portrait_items(sim, contours, &line_shifts)
            .iter()
            .filter_map(|item| plot_items::line(item, palette, Names::Portrait))
            .collect()
    }));
    if view.direction_field {
        direction_field(plot_ui, sim, &bounds, palette);
    }
    let options = phase_plane::Options {
        trail_s: Some(view.trail_s),
        contours,
        unwrapped,
    };
    plot_items::draw(
        plot_ui,
        &phase_plane::equilibria_items(sim, &shifts),
        palette,
        Names::Portrait,
    );
    plot_items::draw(
        plot_ui,
        &phase_plane::trajectory_items(sim, &options),
        palette,
        Names::Portrait,
    );
    if let (Some(t_hover), Some(t)) = (hover_t_s, sim.selected_trajectory())
        && let Some(h) = t
            .history()
            .iter()
            .min_by(|a, b| (a.t_s - t_hover).abs().total_cmp(&(b.t_s - t_hover).abs()))
    {
        let x = if unwrapped {
            h.phi_rad
        } else {
            wrap_angle(h.phi_rad)
        };
        plot_ui.points(
            Points::new("cursor", vec![[x, h.dphi_rad_per_s]])
                .shape(MarkerShape::Diamond)
                .radius(palette.marker_radius + 2.0)
                .color(palette.foreground),
        );
    }
}

/// φ, φ', E and the orbit type at a state (the model's read-out).
pub fn hover_text(sim: &Sim, s: State) -> String {
    phase_plane::hover_text(sim, s)
}

/// The direction field over the plot's bounds (25 × 17 arrows of the model's).
fn direction_field(plot_ui: &mut PlotUi<'_>, sim: &Sim, bounds: &PlotBounds, palette: &Palette) {
    let arrows = phase_plane::direction_field(
        sim,
        (bounds.min()[0], bounds.max()[0]),
        (bounds.min()[1], bounds.max()[1]),
        (25, 17),
    );
    let (origins, tips): (Vec<[f64; 2]>, Vec<[f64; 2]>) = arrows.into_iter().unzip();
    plot_ui.arrows(
        Arrows::new("direction field", origins, tips)
            .color(palette.contour.gamma_multiply(1.5))
            .tip_length(4.0),
    );
}

impl super::view::View for PhasePlaneView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::PhasePlane
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        PhasePlaneView::ui(
            self,
            ui,
            ctx.sim,
            &ctx.options.phase_plane,
            ctx.hover_t_s,
            ctx.palette,
            ctx.intents,
        );
    }

    fn hidden(&mut self) {
        PhasePlaneView::hidden(self);
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.transform.map(|t| *t.frame())
    }
}
