//! The phase plane (φ, φ'): exact energy contours, separatrices, equilibria, an optional
//! direction field, and the user's trajectories. Click starts a trajectory, drag moves an
//! initial condition, right-click removes the nearest trajectory.
//!
//! [`PhasePlaneView::ui`] sets up the plot, [`draw`] fills it, [`PhasePlaneView::interact`]
//! turns the pointer into intents (the drag state machine lives there), and the status line
//! names the state under the cursor.

use std::f64::consts::{PI, TAU};

use eframe::egui::{self, Color32, Pos2};
use egui_plot::{
    Arrows, Line, MarkerShape, Plot, PlotBounds, PlotPoint, PlotPoints, PlotTransform, PlotUi,
    Points,
};

use super::ViewOptions;
use super::plot_background::ShowWithBackground as _;
use super::plot_cache::StaticLines;
use super::theme::Palette;
use crate::physics::{EquilibriumKind, Orbit, State, wrap_angle};
use crate::sim::{Intent, PortraitCurves, Sim, Trajectory};

/// How close [points] the pointer must be to an initial condition to grab it.
pub const GRAB_RADIUS: f32 = 10.0;

/// Plot id, shared with the tests (they find the plot's rectangle through it).
pub const PLOT_ID: &str = "phase_plane";

/// The phase plane's own state.
#[derive(Clone, Debug, Default)]
pub struct PhasePlaneView {
    /// Index of the trajectory whose initial condition is being dragged.
    dragging: Option<usize>,
    /// Whether the user zoomed or scrolled (else the plot fits itself to the portrait).
    manual_bounds: bool,
    /// The last frame's transform (screen ↔ plot); `None` where not shown.
    transform: Option<PlotTransform>,
}

impl PhasePlaneView {
    /// The last frame's transform between the plot (φ, φ') and the screen.
    pub fn transform(&self) -> Option<PlotTransform> {
        self.transform
    }

    /// Marks the view as not shown this frame.
    pub fn hidden(&mut self) {
        self.transform = None;
    }

    /// The plot with its status line; pushes what a click or drag asks for.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        view: &ViewOptions,
        hover_t_s: Option<f64>,
        palette: &Palette,
        intents: &mut Vec<Intent>,
    ) {
        let status_height = ui.text_style_height(&egui::TextStyle::Body) + 6.0;
        let (phi, dphi) = super::free_support::disc_angle_names(sim);
        let plot = Plot::new(PLOT_ID)
            .allow_drag(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .x_axis_label(format!("{phi} [rad]"))
            .y_axis_label(format!("{dphi} [rad/s]"))
            .height((ui.available_height() - status_height).max(120.0))
            .show_crosshair(false);
        let fitted = (!self.manual_bounds).then(|| fitted_bounds(sim, view.unwrapped));
        let response = plot.show_with_background(ui, |plot_ui| {
            if let Some(bounds) = fitted {
                plot_ui.set_plot_bounds(bounds);
            }
            draw(plot_ui, sim, view, hover_t_s, palette);
        });
        let transform = response.transform;
        self.transform = Some(transform);
        let mapping = Mapping {
            transform,
            unwrapped: view.unwrapped,
        };
        self.interact(ui, &response.response, &mapping, sim, intents);
        let mut text = match response.response.hover_pos() {
            Some(pos) => hover_text(sim, mapping.to_state(pos)),
            None => "Click: start a trajectory · drag its start: move it · right-click: remove · double-click: fit".to_owned(),
        };
        if !sim.drive().is_constant() && sim.free_mode().is_none() {
            text = format!(
                "Contours of the instantaneous potential at ω2(t) = {:.3} rad/s (E is not \
                 conserved) · {text}",
                sim.portrait_omega2_rad_per_s()
            );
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
            match nearest_initial(pos) {
                Some(i) => intents.push(Intent::Select(i)),
                None => intents.push(Intent::AddTrajectory(mapping.to_state(pos))),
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

/// The bounds that fit the portrait: one turn (or every trajectory's φ, unwrapped) by the
/// curves' φ' extent.
fn fitted_bounds(sim: &Sim, unwrapped: bool) -> PlotBounds {
    let extent = sim.curves().dphi_extent_rad_per_s;
    let (x0, x1) = if unwrapped {
        unwrapped_x_range(sim)
    } else {
        (-PI, PI)
    };
    PlotBounds::from_min_max([x0, -extent], [x1, extent])
}

/// Everything the plot shows: contours, separatrices, the direction field, equilibria,
/// trajectories and the time series' cursor on the selected one.
fn draw<'a>(
    plot_ui: &mut PlotUi<'a>,
    sim: &'a Sim,
    view: &ViewOptions,
    hover_t_s: Option<f64>,
    palette: &'a Palette,
) {
    let curves = sim.curves();
    let unwrapped = view.unwrapped;
    let bounds = plot_ui.plot_bounds();
    let shifts = copies(&bounds, unwrapped);
    // Contours and separatrices change only with the parameters: tessellated once.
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
        portrait_lines(curves, contours, &line_shifts, palette)
    }));
    if view.direction_field {
        direction_field(plot_ui, sim, &bounds, palette);
    }
    equilibria_markers(plot_ui, sim, &shifts, palette);
    for (i, t) in sim.trajectories().iter().enumerate() {
        trajectory_items(
            plot_ui,
            t,
            i == sim.selected().unwrap_or(usize::MAX),
            view,
            palette,
        );
    }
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
                .color(Color32::WHITE),
        );
    }
}

/// φ, φ', E and the orbit type at a state.
pub fn hover_text(sim: &Sim, s: State) -> String {
    if let Some(free) = sim.free_mode() {
        return super::free_support::reduced_hover_text(free.reduced(), s);
    }
    let p = sim.portrait_now();
    let energy = p.coefficients.energy(s);
    let constant = p.coefficients.potential_is_constant();
    let orbit = match p.classify(s) {
        Orbit::Equilibrium { .. } if constant => {
            "at rest (V is constant: every φ is an equilibrium)".to_owned()
        }
        Orbit::Rotation { .. } if constant => "uniform rotation (V is constant)".to_owned(),
        Orbit::Equilibrium { kind, .. } => format!("at a {}", kind.name()),
        Orbit::Libration {
            center_phi_rad: Some(c),
            ..
        } => format!("libration about {c:+.3}"),
        Orbit::Libration { .. } => "libration round the figure eight".to_owned(),
        Orbit::Rotation { .. } => "rotation".to_owned(),
        Orbit::Separatrix { .. } => "separatrix".to_owned(),
    };
    let period = p
        .period_s(s)
        .map_or(String::new(), |t| format!(", T = {t:.4} s"));
    format!(
        "φ = {:+.4} rad, φ' = {:+.4} rad/s, E = {energy:.4} 1/s²: {orbit}{period}",
        s.phi_rad, s.dphi_rad_per_s
    )
}

/// The φ range covering every trajectory (unwrapped view), at least one turn.
fn unwrapped_x_range(sim: &Sim) -> (f64, f64) {
    let mut lo = -PI;
    let mut hi = PI;
    for t in sim.trajectories() {
        for h in t.history() {
            lo = lo.min(h.phi_rad);
            hi = hi.max(h.phi_rad);
        }
        lo = lo.min(t.initial.phi_rad);
        hi = hi.max(t.initial.phi_rad);
    }
    (lo, hi)
}

/// Shifts by whole turns that bring the one-turn portrait into view (only 0 when wrapped).
fn copies(bounds: &PlotBounds, unwrapped: bool) -> Vec<f64> {
    if !unwrapped {
        return vec![0.0];
    }
    let first = ((bounds.min()[0] - PI) / TAU).floor() as i64;
    let last = ((bounds.max()[0] + PI) / TAU).ceil() as i64;
    (first..=last.min(first + 40))
        .map(|k| k as f64 * TAU)
        .collect()
}

/// The energy contours (where `contours`) and the separatrices, each at every shift.
fn portrait_lines(
    curves: &PortraitCurves,
    contours: bool,
    shifts: &[f64],
    palette: &Palette,
) -> Vec<Line<'static>> {
    let mut lines = Vec::new();
    if contours {
        for branch in &curves.contours {
            for &shift in shifts {
                lines.push(
                    Line::new("", shifted(&branch.points, shift))
                        .color(palette.contour)
                        .width(1.0)
                        .allow_hover(false),
                );
            }
        }
    }
    for branch in &curves.separatrices {
        for &shift in shifts {
            lines.push(
                Line::new("separatrix", shifted(&branch.points, shift))
                    .color(palette.separatrix)
                    .width(palette.separatrix_width)
                    .allow_hover(false),
            );
        }
    }
    lines
}

fn shifted(points: &[[f64; 2]], shift: f64) -> PlotPoints<'static> {
    points.iter().map(|p| [p[0] + shift, p[1]]).collect()
}

fn equilibria_markers(plot_ui: &mut PlotUi<'_>, sim: &Sim, shifts: &[f64], palette: &Palette) {
    for (kind, shape, filled) in [
        (EquilibriumKind::Center, MarkerShape::Circle, false),
        (EquilibriumKind::Saddle, MarkerShape::Cross, true),
        (EquilibriumKind::Degenerate, MarkerShape::Diamond, false),
    ] {
        let mut pts: Vec<[f64; 2]> = Vec::new();
        // With a free support, the reduced system's relative equilibria.
        let phis: Vec<f64> = match sim.free_mode() {
            Some(free) => free
                .reduced()
                .equilibria()
                .iter()
                .filter(|e| e.kind == kind)
                .map(|e| e.phi_rad)
                .collect(),
            None => sim
                .portrait_now()
                .equilibria
                .iter()
                .filter(|e| e.kind == kind)
                .map(|e| e.phi_rad)
                .collect(),
        };
        for phi in phis {
            for &s in shifts {
                pts.push([phi + s, 0.0]);
                // A saddle at −π is also the one at +π.
                if (phi + PI).abs() < 1e-9 {
                    pts.push([PI + s, 0.0]);
                }
            }
        }
        if !pts.is_empty() {
            plot_ui.points(
                Points::new(kind.name(), pts)
                    .shape(shape)
                    .filled(filled)
                    .radius(palette.marker_radius + 1.5)
                    .color(palette.equilibrium),
            );
        }
    }
}

fn trajectory_items(
    plot_ui: &mut PlotUi<'_>,
    t: &Trajectory,
    selected: bool,
    view: &ViewOptions,
    palette: &Palette,
) {
    let color = palette.trajectory(t.color_index);
    let width = if selected {
        palette.line_width * 1.8
    } else {
        palette.line_width
    };
    let now = t.t_s();
    let recent = t.history().iter().filter(|h| h.t_s >= now - view.trail_s);
    let mut segment: Vec<[f64; 2]> = Vec::new();
    let mut last_x: Option<f64> = None;
    for h in recent {
        let x = if view.unwrapped {
            h.phi_rad
        } else {
            wrap_angle(h.phi_rad)
        };
        if let Some(lx) = last_x
            && (x - lx).abs() > PI
        {
            plot_ui.line(
                Line::new("", std::mem::take(&mut segment))
                    .color(color)
                    .width(width)
                    .allow_hover(false),
            );
        }
        segment.push([x, h.dphi_rad_per_s]);
        last_x = Some(x);
    }
    if segment.len() > 1 {
        plot_ui.line(
            Line::new("", segment)
                .color(color)
                .width(width)
                .allow_hover(false),
        );
    }
    let s = t.state();
    let x = if view.unwrapped {
        s.phi_rad
    } else {
        wrap_angle(s.phi_rad)
    };
    plot_ui.points(
        Points::new("", vec![[x, s.dphi_rad_per_s]])
            .shape(MarkerShape::Circle)
            .filled(true)
            .radius(palette.marker_radius + if selected { 1.5 } else { 0.0 })
            .color(color),
    );
    let ic = t.initial;
    let x0 = if view.unwrapped {
        ic.phi_rad
    } else {
        wrap_angle(ic.phi_rad)
    };
    plot_ui.points(
        Points::new("", vec![[x0, ic.dphi_rad_per_s]])
            .shape(MarkerShape::Square)
            .filled(false)
            .radius(palette.marker_radius)
            .color(color),
    );
}

fn direction_field(plot_ui: &mut PlotUi<'_>, sim: &Sim, bounds: &PlotBounds, palette: &Palette) {
    let c = sim.portrait_now().coefficients;
    let reduced = sim.free_mode().map(|f| *f.reduced());
    let (nx, ny) = (25, 17);
    let (x0, y0) = (bounds.min()[0], bounds.min()[1]);
    let cw = bounds.width() / nx as f64;
    let ch = bounds.height() / ny as f64;
    let mut origins = Vec::with_capacity(nx * ny);
    let mut tips = Vec::with_capacity(nx * ny);
    for i in 0..nx {
        for j in 0..ny {
            let phi = x0 + (i as f64 + 0.5) * cw;
            let dphi = y0 + (j as f64 + 0.5) * ch;
            let f = match &reduced {
                Some(r) => super::free_support::reduced_vector_field(r, State::new(phi, dphi)),
                None => c.vector_field(State::new(phi, dphi)),
            };
            // Direction in cell units, so arrows have one length on screen.
            let (ux, uy) = (f.phi_rad / cw, f.dphi_rad_per_s / ch);
            let norm = ux.hypot(uy);
            if norm > 0.0 {
                origins.push([phi, dphi]);
                tips.push([phi + 0.4 * cw * ux / norm, dphi + 0.4 * ch * uy / norm]);
            }
        }
    }
    plot_ui.arrows(
        Arrows::new("direction field", origins, tips)
            .color(palette.contour.gamma_multiply(1.5))
            .tip_length(4.0),
    );
}
