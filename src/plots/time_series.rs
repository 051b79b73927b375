//! The time series' model: φ(t) of the selected trajectory (φ continuous, turns counted) and
//! optionally φ'(t), over its last seconds (or its whole kept history); under it, by the
//! support's motion, the free support's rate φ2'(t), or under a programme the speed ω2(t) and
//! the energy E(t) of the instantaneous potential (the app shows the free support's panel; a
//! figure shows every panel).

use super::{Corner, Item, PlotModel, Role, bounds, padded};
use crate::physics::DrivenCoefficients;
use crate::physics::State;
use crate::sim::{DT_S, Sim, Trajectory};

/// What the time series shows beyond the simulation (the view's options).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// φ'(t) too.
    pub show_dphi: bool,
    /// The last `window_s` seconds [s]; `None`: the whole kept history.
    pub window_s: Option<f64>,
}

/// Width of φ(t) [pt].
pub const PHI_WIDTH_PT: f64 = super::BASE_LINE_WIDTH_PT;
/// Width of the fainter curves (φ'(t), E(t)) [pt].
pub const FAINT_WIDTH_PT: f64 = 0.8 * super::BASE_LINE_WIDTH_PT;

/// Why there is no time series.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct NoTrajectory;

impl std::fmt::Display for NoTrajectory {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("φ(t) needs a trajectory, and there is none")
    }
}

/// The panels of the selected trajectory: φ(t) first, then (free support) φ2'(t), or (under a
/// programme) ω2(t) and E(t).
pub fn model(sim: &Sim, options: &Options) -> Result<Vec<PlotModel>, NoTrajectory> {
    let index = sim.selected().ok_or(NoTrajectory)?;
    let t = sim.trajectories().get(index).ok_or(NoTrajectory)?;
    let (t0, t1) = time_range(t, options.window_s);
    let mut panels = vec![phi_panel(sim, index, t, options, (t0, t1))];
    if let Some(panel) = dphi2_panel(sim, (t0, t1)) {
        panels.push(panel);
    }
    if let Some(d) = sim.driven() {
        panels.extend(programme_panels(t, d, (t0, t1)));
    }
    Ok(panels)
}

/// The time range shown: from the window's start (or the oldest kept sample) to now.
pub fn time_range(t: &Trajectory, window_s: Option<f64>) -> (f64, f64) {
    let now = t.t_s();
    let since = window_s.map_or(0.0, |w| (now - w).max(0.0));
    let t0 = t
        .history()
        .iter()
        .find(|h| h.t_s >= since)
        .map_or(since, |h| h.t_s);
    let t1 = if now > t0 { now } else { t0 + 1.0 };
    (t0, t1)
}

fn phi_panel(
    sim: &Sim,
    index: usize,
    t: &Trajectory,
    options: &Options,
    (t0, t1): (f64, f64),
) -> PlotModel {
    let (phi_name, dphi_name) = super::phase_plane::angle_names(sim);
    let recent: Vec<_> = t.history().iter().filter(|h| h.t_s >= t0).collect();
    let role = Role::Trajectory(t.color_index);
    let mut items = vec![
        Item::line(
            recent.iter().map(|h| [h.t_s, h.phi_rad]).collect(),
            role,
            PHI_WIDTH_PT,
        )
        .labelled(format!("{index}: {phi_name} [rad]")),
    ];
    if options.show_dphi {
        items.push(
            Item::line(
                recent.iter().map(|h| [h.t_s, h.dphi_rad_per_s]).collect(),
                Role::TrajectoryFaint(t.color_index),
                FAINT_WIDTH_PT,
            )
            .labelled(format!("{index}: {dphi_name} [rad/s]")),
        );
    }
    let (lo, hi) = bounds(items_y(&items));
    // 8 % of the span, at least of 0.2 (as the app pads).
    let y_range = if lo.is_finite() {
        let pad = 0.08 * (hi - lo).max(0.2);
        (lo - pad, hi + pad)
    } else {
        (-1.0, 1.0)
    };
    PlotModel {
        title: format!("Elongation {phi_name}(t) of trajectory {index}"),
        x_label: "t [s]".to_owned(),
        y_label: if options.show_dphi {
            format!("{phi_name} [rad], {dphi_name} [rad/s]")
        } else {
            format!("{phi_name} [rad]")
        },
        x_range: (t0, t1),
        y_range,
        note: None,
        items,
        legend: Some(Corner::UpperRight),
    }
}

fn items_y(items: &[Item]) -> impl Iterator<Item = f64> + '_ {
    items.iter().flat_map(|i| match i {
        Item::Line { points, .. } => points.iter().map(|p| p[1]).collect::<Vec<_>>(),
        _ => Vec::new(),
    })
}

/// A range round values that may barely vary (a rate of the support): 8 % of the span, the
/// span at least a thousandth of the values' size.
fn rate_range((lo, hi): (f64, f64)) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let pad = 0.08 * (hi - lo).max(1e-3 * hi.abs().max(lo.abs())).max(1e-9);
    (lo - pad, hi + pad)
}

/// φ2'(t) of the selected trajectory, with a free support.
fn dphi2_panel(sim: &Sim, (t0, t1): (f64, f64)) -> Option<PlotModel> {
    sim.free_mode()?;
    let f = sim.selected_free()?;
    let t = sim.selected_trajectory()?;
    let points: Vec<[f64; 2]> = f
        .history()
        .iter()
        .filter(|h| h.t_s >= t0)
        .map(|h| [h.t_s, h.state.dphi2_rad_per_s])
        .collect();
    let y_range = rate_range(bounds(points.iter().map(|p| p[1])));
    Some(PlotModel {
        title: "The support's rate φ2'(t)".to_owned(),
        x_label: "t [s]".to_owned(),
        y_label: "φ2' [rad/s]".to_owned(),
        x_range: (t0, t1),
        y_range,
        note: None,
        items: vec![
            Item::line(points, Role::Trajectory(t.color_index), PHI_WIDTH_PT)
                .labelled("φ2' [rad/s]"),
        ],
        legend: Some(Corner::UpperRight),
    })
}

/// ω2(t) and E(t) of the instantaneous potential along the selected trajectory, under a
/// programme (t is the trajectory's own time; the programme's is its start's tick later).
fn programme_panels(
    t: &Trajectory,
    d: &DrivenCoefficients,
    (t0, t1): (f64, f64),
) -> [PlotModel; 2] {
    let start_s = t.start_tick() as f64 * DT_S;
    let recent: Vec<_> = t.history().iter().filter(|h| h.t_s >= t0).collect();
    let omega: Vec<[f64; 2]> = recent
        .iter()
        .map(|h| [h.t_s, d.omega2_at(start_s + h.t_s)])
        .collect();
    let energy: Vec<[f64; 2]> = recent
        .iter()
        .map(|h| {
            let y = State::new(h.phi_rad, h.dphi_rad_per_s);
            [h.t_s, d.energy_at(start_s + h.t_s, y)]
        })
        .collect();
    let omega_range = rate_range(bounds(omega.iter().map(|p| p[1])));
    let energy_range = padded(bounds(energy.iter().map(|p| p[1])), 0.08);
    let role = Role::Trajectory(t.color_index);
    [
        PlotModel {
            title: format!("The programme ω2(t): {}", d.drive().name()),
            x_label: "t [s]".to_owned(),
            y_label: "ω2 [rad/s]".to_owned(),
            x_range: (t0, t1),
            y_range: omega_range,
            note: None,
            items: vec![Item::line(omega, Role::Current, PHI_WIDTH_PT).labelled("ω2(t) [rad/s]")],
            legend: Some(Corner::UpperRight),
        },
        PlotModel {
            title: "Energy E(t) of the instantaneous potential".to_owned(),
            x_label: "t [s]".to_owned(),
            y_label: "E [1/s²]".to_owned(),
            x_range: (t0, t1),
            y_range: energy_range,
            note: None,
            items: vec![Item::line(energy, role, PHI_WIDTH_PT).labelled("E(t) [1/s²]")],
            legend: Some(Corner::UpperRight),
        },
    ]
}
