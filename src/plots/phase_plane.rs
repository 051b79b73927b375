//! The phase plane's model: the portrait (energy contours, separatrices, equilibria) of the
//! motion's phase plane, each trajectory's kept history as polylines broken where φ crosses
//! the seam ±π, its state now (●) and its start (□), the axes' names and ranges, the note that
//! says which portrait it is, the direction field and the read-out under the cursor.
//!
//! Which portrait, by the support's motion: at constant ω2 the paper's (§2); under a programme
//! ω2(t) that of the instantaneous potential at ω2(t) (the sim's `portrait_now`); with a free
//! support the reduced system's (§7, Routh) at the selected trajectory's p2, in (φ1, φ1').

use std::f64::consts::{PI, TAU};

use super::{Item, PlotModel, Role, Shape, equilibrium_markers};
use crate::physics::free_support::Support;
use crate::physics::reduced::ReducedOrbit;
use crate::physics::{EquilibriumKind, Orbit, SeparatrixBranch, State, wrap_angle};
use crate::sim::{Sim, Trajectory};

/// What the phase plane shows beyond the simulation (the view's options).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Only each trajectory's last `trail_s` seconds [s]; `None`: its whole kept history.
    pub trail_s: Option<f64>,
    /// The energy contours (the separatrices are always drawn).
    pub contours: bool,
    /// φ continuous (turns counted) instead of wrapped into one turn.
    pub unwrapped: bool,
}

impl Default for Options {
    fn default() -> Self {
        Self {
            trail_s: None,
            contours: true,
            unwrapped: false,
        }
    }
}

/// Width of a contour [pt].
pub const CONTOUR_WIDTH_PT: f64 = 1.0;
/// Width of a separatrix [pt].
pub const SEPARATRIX_WIDTH_PT: f64 = 2.0;
/// Width of a trajectory's line [pt] (the selected one's: [`SELECTED_WIDTH_PT`]).
pub const TRAJECTORY_WIDTH_PT: f64 = super::BASE_LINE_WIDTH_PT;
/// Width of the selected trajectory's line [pt].
pub const SELECTED_WIDTH_PT: f64 = 1.8 * super::BASE_LINE_WIDTH_PT;
/// Radius of a trajectory's state now (●) [pt].
pub const NOW_RADIUS_PT: f64 = super::BASE_MARKER_RADIUS_PT;
/// Half the side of a trajectory's start (□) [pt].
pub const START_RADIUS_PT: f64 = super::BASE_MARKER_RADIUS_PT;

/// The disc's angle and rate as every view names them: φ, φ' with a driven support (the
/// paper's one degree of freedom), φ1, φ1' with a free one (physics.md §7, beside the
/// support's φ2).
pub fn angle_names(sim: &Sim) -> (&'static str, &'static str) {
    match sim.support() {
        Support::Free { .. } => ("φ1", "φ1'"),
        Support::Driven => ("φ", "φ'"),
    }
}

/// The whole model (a figure's): the portrait, then the trajectories, over one turn (or every
/// trajectory's φ, unwrapped) by the portrait's φ' extent, widened where a trajectory goes
/// beyond it (a figure never cuts one).
pub fn model(sim: &Sim, options: &Options) -> PlotModel {
    let x_range = if options.unwrapped {
        unwrapped_x_range(sim)
    } else {
        (-PI, PI)
    };
    let shifts = copies(x_range, options.unwrapped);
    let mut items = portrait_items(sim, options.contours, &shifts);
    items.extend(equilibria_items(sim, &shifts));
    items.extend(trajectory_items(sim, options));
    let mut extent = sim.curves().dphi_extent_rad_per_s;
    for t in sim.trajectories() {
        for s in [t.initial, t.state()] {
            extent = extent.max(1.05 * s.dphi_rad_per_s.abs());
        }
        for h in history_since(t, options.trail_s) {
            extent = extent.max(1.05 * h.dphi_rad_per_s.abs());
        }
    }
    let (phi, dphi) = angle_names(sim);
    PlotModel {
        title: format!("Phase plane ({phi}, {dphi})"),
        x_label: format!("{phi} [rad]"),
        y_label: format!("{dphi} [rad/s]"),
        x_range,
        y_range: (-extent, extent),
        note: note(sim),
        items,
        legend: None,
    }
}

/// The bounds that fit the portrait (the app's, before the user zooms): one turn (or every
/// trajectory's φ, unwrapped) by the curves' φ' extent.
pub fn fitted_ranges(sim: &Sim, unwrapped: bool) -> ((f64, f64), (f64, f64)) {
    let extent = sim.curves().dphi_extent_rad_per_s;
    let x = if unwrapped {
        unwrapped_x_range(sim)
    } else {
        (-PI, PI)
    };
    (x, (-extent, extent))
}

/// Which portrait is shown, where it is not the constant speed's.
pub fn note(sim: &Sim) -> Option<String> {
    match sim.support() {
        Support::Free { j2_kg_m2 } => sim.free_mode().map(|f| {
            format!(
                "The reduced system (Routh) of the free support (J2 = {j2_kg_m2} kg m²) at p2 = \
                 {:.6} kg m²/s, the selected trajectory's; energies in J",
                f.reduced().p2()
            )
        }),
        Support::Driven if !sim.drive().is_constant() => Some(format!(
            "Contours of the instantaneous potential at ω2(t) = {:.3} rad/s (E is not \
             conserved)",
            sim.portrait_omega2_rad_per_s()
        )),
        Support::Driven => None,
    }
}

/// The shifts by whole turns that bring the one-turn portrait into `x_range` (only 0 when
/// wrapped; at most 41 copies).
pub fn copies((x0, x1): (f64, f64), unwrapped: bool) -> Vec<f64> {
    if !unwrapped {
        return vec![0.0];
    }
    let first = ((x0 - PI) / TAU).floor() as i64;
    let last = ((x1 + PI) / TAU).ceil() as i64;
    (first..=last.min(first + 40))
        .map(|k| k as f64 * TAU)
        .collect()
}

/// The energy contours (where `contours`) and the separatrices, each at every shift. They
/// change only with the portrait (a front end may keep what it made of them).
pub fn portrait_items(sim: &Sim, contours: bool, shifts: &[f64]) -> Vec<Item> {
    let curves = sim.curves();
    let mut items = Vec::new();
    if contours {
        push_branches(&mut items, &curves.contours, shifts, Role::Contour, None);
    }
    push_branches(
        &mut items,
        &curves.separatrices,
        shifts,
        Role::Separatrix,
        Some("separatrix"),
    );
    items
}

fn push_branches(
    items: &mut Vec<Item>,
    branches: &[SeparatrixBranch],
    shifts: &[f64],
    role: Role,
    name: Option<&str>,
) {
    let width_pt = match role {
        Role::Contour => CONTOUR_WIDTH_PT,
        _ => SEPARATRIX_WIDTH_PT,
    };
    for branch in branches {
        for &shift in shifts {
            let points = branch.points.iter().map(|p| [p[0] + shift, p[1]]).collect();
            let mut item = Item::line(points, role, width_pt);
            if let (Some(name), Item::Line { label, .. }) = (name, &mut item) {
                // Named for the front ends that name what they draw (egui's hover), not a
                // legend entry: see [`PlotModel::legend`].
                *label = Some(name.to_owned());
            }
            items.push(item);
        }
    }
}

/// The equilibria of the phase plane shown (the reduced system's relative equilibria with a
/// free support), as (kind, φ*).
pub fn equilibria(sim: &Sim) -> Vec<(EquilibriumKind, f64)> {
    match sim.free_mode() {
        Some(free) => free
            .reduced()
            .equilibria()
            .iter()
            .map(|e| (e.kind, e.phi_rad))
            .collect(),
        None => sim
            .portrait_now()
            .equilibria
            .iter()
            .map(|e| (e.kind, e.phi_rad))
            .collect(),
    }
}

/// The equilibria's markers on the φ axis, at every shift (one at −π also at +π).
pub fn equilibria_items(sim: &Sim, shifts: &[f64]) -> Vec<Item> {
    equilibrium_markers(
        equilibria(sim).into_iter().map(|(k, phi)| (k, phi, 0.0)),
        shifts,
    )
}

/// Each trajectory's line (its kept history, or its last `trail_s` seconds), its state now
/// with its number (its index, as `state()` and `--trajectory` count) and its start, in its
/// colour; the selected one's line thicker.
pub fn trajectory_items(sim: &Sim, options: &Options) -> Vec<Item> {
    let mut items = Vec::new();
    for (i, t) in sim.trajectories().iter().enumerate() {
        let selected = sim.selected() == Some(i);
        let role = Role::Trajectory(t.color_index);
        let width_pt = if selected {
            SELECTED_WIDTH_PT
        } else {
            TRAJECTORY_WIDTH_PT
        };
        for segment in segments(t, options.trail_s, options.unwrapped) {
            items.push(Item::line(segment, role, width_pt));
        }
        let at = |s: State| [shown_phi(s.phi_rad, options.unwrapped), s.dphi_rad_per_s];
        items.push(Item::Text {
            at: at(t.state()),
            text: format!(" {i}"),
            role,
        });
        items.push(Item::Markers {
            label: None,
            points: vec![at(t.state())],
            shape: Shape::Circle,
            filled: true,
            role,
            radius_pt: NOW_RADIUS_PT + if selected { 1.5 } else { 0.0 },
        });
        items.push(Item::Markers {
            label: None,
            points: vec![at(t.initial)],
            shape: Shape::Square,
            filled: false,
            role,
            radius_pt: START_RADIUS_PT,
        });
    }
    items
}

/// φ as the plot shows it: wrapped into [−π, π), or continuous.
pub fn shown_phi(phi_rad: f64, unwrapped: bool) -> f64 {
    if unwrapped {
        phi_rad
    } else {
        wrap_angle(phi_rad)
    }
}

fn history_since(
    t: &Trajectory,
    trail_s: Option<f64>,
) -> impl Iterator<Item = &crate::sim::HistoryPoint> {
    let since = trail_s.map_or(f64::NEG_INFINITY, |trail| t.t_s() - trail);
    t.history().iter().filter(move |h| h.t_s >= since)
}

/// The trajectory's kept history (its last `trail_s` seconds, if given) as polylines, a new
/// one wherever the shown φ jumps by more than π (across the seam ±π, wrapped); polylines of
/// one point dropped.
pub fn segments(t: &Trajectory, trail_s: Option<f64>, unwrapped: bool) -> Vec<Vec<[f64; 2]>> {
    let mut out: Vec<Vec<[f64; 2]>> = Vec::new();
    let mut segment: Vec<[f64; 2]> = Vec::new();
    for h in history_since(t, trail_s) {
        let x = shown_phi(h.phi_rad, unwrapped);
        if let Some(last) = segment.last()
            && (x - last[0]).abs() > PI
        {
            out.push(std::mem::take(&mut segment));
        }
        segment.push([x, h.dphi_rad_per_s]);
    }
    out.push(segment);
    out.retain(|s| s.len() > 1);
    out
}

/// The φ range covering every trajectory (unwrapped view), at least one turn.
pub fn unwrapped_x_range(sim: &Sim) -> (f64, f64) {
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

/// The vector field (φ', φ'') of the phase plane shown at a state: the instantaneous
/// equation's under a programme, the reduced system's with a free support (φ2' = p2/K −
/// J12 φ1'/K).
pub fn vector_field(sim: &Sim, s: State) -> State {
    match sim.free_mode() {
        Some(free) => {
            let r = free.reduced();
            let y = r.free_state(s.phi_rad, s.dphi_rad_per_s, 0.0);
            let (a1, _) = r.support().accelerations(&y);
            State::new(s.dphi_rad_per_s, a1)
        }
        None => sim.portrait_now().coefficients.vector_field(s),
    }
}

/// The direction field over a plot's ranges: `nx` × `ny` cells, in each an arrow (origin,
/// tip) of one length on screen (40 % of a cell) along the flow; none where the flow is at
/// rest.
pub fn direction_field(
    sim: &Sim,
    (x0, x1): (f64, f64),
    (y0, y1): (f64, f64),
    (nx, ny): (usize, usize),
) -> Vec<([f64; 2], [f64; 2])> {
    let cw = (x1 - x0) / nx as f64;
    let ch = (y1 - y0) / ny as f64;
    let mut arrows = Vec::with_capacity(nx * ny);
    for i in 0..nx {
        for j in 0..ny {
            let phi = x0 + (i as f64 + 0.5) * cw;
            let dphi = y0 + (j as f64 + 0.5) * ch;
            let f = vector_field(sim, State::new(phi, dphi));
            // Direction in cell units, so arrows have one length on screen.
            let (ux, uy) = (f.phi_rad / cw, f.dphi_rad_per_s / ch);
            let norm = ux.hypot(uy);
            if norm > 0.0 {
                arrows.push((
                    [phi, dphi],
                    [phi + 0.4 * cw * ux / norm, dphi + 0.4 * ch * uy / norm],
                ));
            }
        }
    }
    arrows
}

/// φ, φ', E and the orbit type at a state of the phase plane shown.
pub fn hover_text(sim: &Sim, s: State) -> String {
    if let Some(free) = sim.free_mode() {
        return reduced_hover_text(free.reduced(), s);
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

/// φ1, φ1', the reduced energy and the orbit type at a state of the reduced phase plane.
pub fn reduced_hover_text(r: &crate::physics::reduced::ReducedSystem, s: State) -> String {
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
