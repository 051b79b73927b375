//! The free support (physics.md §7) for the live experiment: the reduced system's phase
//! portrait (the same [`PortraitCurves`] the driven phase plane draws, energies in J), and one
//! live free-support trajectory stepped at the sim's 1 ms ticks by the Gauss–Legendre
//! integrator, with a bounded history and the drift of both invariants.

use std::collections::VecDeque;
use std::f64::consts::{PI, TAU};

use crate::physics::free_support::{FreeState, FreeSupport};
use crate::physics::integrators::{Gauss4, Gauss4State, free_substeps_per_tick};
use crate::physics::reduced::ReducedSystem;

use super::clock::DT_S;
use super::history::{HISTORY_EVERY_STEPS, HISTORY_SPAN_S, REDUCE_EVERY_SUBSTEPS};
use super::portrait::{CONTOUR_LEVELS, POINTS_PER_TURN, PortraitCurves};

const HISTORY_CAPACITY: usize = (HISTORY_SPAN_S / (DT_S * HISTORY_EVERY_STEPS as f64)) as usize;

/// The reduced system's portrait in the plane (φ1, φ1'): its separatrices (level sets through
/// the maxima of U_eff) and a family of contours from just above the lowest well to above the
/// highest saddle, all exact level curves ½ μ φ'² + U_eff = E; `potential_range` is
/// (min U_eff, max U_eff) over the circle [J].
pub fn reduced_portrait_curves(reduced: &ReducedSystem) -> PortraitCurves {
    let (u_min, u_max, mu_min) = (0..256).fold(
        (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY),
        |(lo, hi, mu), i| {
            let phi = -PI + TAU * f64::from(i) / 256.0;
            let u = reduced.u_eff(phi);
            (lo.min(u), hi.max(u), mu.min(reduced.mu(phi)))
        },
    );
    let (u_min, u_max) = reduced
        .equilibria()
        .iter()
        .fold((u_min, u_max), |(lo, hi), e| {
            (lo.min(e.energy_j), hi.max(e.energy_j))
        });
    let span = (u_max - u_min).max(1e-12 * reduced.scale_j().max(f64::MIN_POSITIVE));
    let separatrices = reduced.separatrix_curves(POINTS_PER_TURN);
    let mut contours = Vec::new();
    let band = 0.01 * span;
    for k in 1..=CONTOUR_LEVELS {
        let q = k as f64 / CONTOUR_LEVELS as f64;
        let energy = u_min + span * 1.8 * q * q;
        if reduced
            .separatrix_energies()
            .iter()
            .any(|&e| (e - energy).abs() < band)
        {
            continue;
        }
        reduced.level_curve(energy, POINTS_PER_TURN, &mut contours);
    }
    PortraitCurves {
        separatrices,
        contours,
        dphi_extent_rad_per_s: (2.0 * span * 1.8 / mu_min).sqrt().max(1e-3) * 1.1,
        potential_range: (u_min, u_max),
    }
}

/// A recorded point of a free-support trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeHistoryPoint {
    /// Time since the start [s].
    pub t_s: f64,
    /// The state, both angles continuous.
    pub state: FreeState,
}

/// One live free-support trajectory (the app steps it at [`DT_S`] ticks, as the driven
/// [`super::Trajectory`]).
#[derive(Clone, Debug, PartialEq)]
pub struct FreeTrajectory {
    /// Initial condition.
    pub initial: FreeState,
    support: FreeSupport,
    substeps: u32,
    /// Sub-steps of the tick in progress taken so far (0 between ticks; `substeps` once
    /// taken, until [`Self::finish_tick`]).
    in_tick: u32,
    steps: u64,
    state: Gauss4State,
    /// Whole turns taken out of φ1 and φ2.
    turns: [f64; 2],
    energy0_j: f64,
    energy_scale_j: f64,
    p2_0: f64,
    p2_scale: f64,
    history: VecDeque<FreeHistoryPoint>,
}

impl FreeTrajectory {
    /// A trajectory at its initial condition (the sub-steps per tick chosen from the motion,
    /// [`free_substeps_per_tick`]).
    pub fn new(support: FreeSupport, initial: FreeState) -> Self {
        let k = [
            (initial.phi1_rad / TAU).round(),
            (initial.phi2_rad / TAU).round(),
        ];
        let start = FreeState {
            phi1_rad: initial.phi1_rad - k[0] * TAU,
            phi2_rad: initial.phi2_rad - k[1] * TAU,
            ..initial
        };
        let substeps = free_substeps_per_tick(&support, &initial, DT_S);
        let integrator = Gauss4::new(support, DT_S / f64::from(substeps));
        let mut t = Self {
            initial,
            support,
            substeps,
            in_tick: 0,
            steps: 0,
            state: integrator.prepare(&start),
            turns: k,
            energy0_j: support.energy_j(&initial),
            energy_scale_j: support.energy_scale_j(&initial),
            p2_0: support.p2(&initial),
            p2_scale: support.p2_scale(&initial),
            history: VecDeque::with_capacity(HISTORY_CAPACITY),
        };
        t.record();
        t
    }

    /// The model.
    pub fn support(&self) -> &FreeSupport {
        &self.support
    }

    /// Integrator sub-steps per tick (≥ 1).
    pub fn substeps(&self) -> u32 {
        self.substeps
    }

    /// Advances by `ticks` ticks of [`DT_S`], recording history every
    /// [`HISTORY_EVERY_STEPS`] ticks (and taking whole turns out of the angles there). A tick
    /// in progress ([`Self::step_within_tick`]'s) is the first of them.
    pub fn advance(&mut self, ticks: u64) {
        let integrator = Gauss4::new(self.support, DT_S / f64::from(self.substeps));
        for _ in 0..ticks {
            self.take_steps(&integrator, u64::MAX);
            self.finish_tick();
        }
    }

    /// Sub-steps of the tick in progress not taken yet.
    pub fn substeps_left_in_tick(&self) -> u64 {
        u64::from(self.substeps - self.in_tick)
    }

    /// Whether a tick is in progress (some of its sub-steps taken, not finished).
    pub fn in_tick(&self) -> bool {
        self.in_tick > 0
    }

    /// Takes up to `budget` sub-steps of the tick in progress (or of a new one); returns the
    /// sub-steps taken. The tick is ended by [`Self::finish_tick`] once every trajectory of
    /// the sim has taken its sub-steps.
    pub fn step_within_tick(&mut self, budget: u64) -> u64 {
        let integrator = Gauss4::new(self.support, DT_S / f64::from(self.substeps));
        self.take_steps(&integrator, budget)
    }

    /// Up to `budget` sub-steps of the tick in progress with `integrator`, the angles reduced
    /// at the tick's multiples of [`REDUCE_EVERY_SUBSTEPS`] short of its end (a fast
    /// rotation's angle grows large between history points otherwise, and its rounding feeds
    /// the energy error): the same sub-steps however frames split the tick.
    fn take_steps(&mut self, integrator: &Gauss4, budget: u64) -> u64 {
        let mut taken = 0;
        while taken < budget && self.in_tick < self.substeps {
            let to_reduction = REDUCE_EVERY_SUBSTEPS - self.in_tick % REDUCE_EVERY_SUBSTEPS;
            let chunk = (self.substeps - self.in_tick).min(to_reduction);
            // At most `chunk` (a u32).
            let chunk = u64::from(chunk).min(budget - taken);
            self.state = integrator.steps(self.state, chunk);
            self.in_tick += u32::try_from(chunk).unwrap_or(u32::MAX);
            taken += chunk;
            if self.in_tick < self.substeps && self.in_tick.is_multiple_of(REDUCE_EVERY_SUBSTEPS) {
                self.take_turns_out();
            }
        }
        taken
    }

    /// Ends the tick whose sub-steps are all taken: counts it, and records the history point
    /// where one falls due.
    pub fn finish_tick(&mut self) {
        self.in_tick = 0;
        self.steps += 1;
        if self.steps.is_multiple_of(HISTORY_EVERY_STEPS) {
            self.take_turns_out();
            self.record();
        }
    }

    /// Takes whole turns out of φ1 and φ2 (into `turns`) where they are more than half a turn
    /// from 0.
    fn take_turns_out(&mut self) {
        for (i, angle) in [&mut self.state.q.phi1_rad, &mut self.state.q.phi2_rad]
            .into_iter()
            .enumerate()
        {
            if angle.abs() > PI {
                let k = (*angle / TAU).round();
                *angle -= k * TAU;
                self.turns[i] += k;
            }
        }
    }

    fn record(&mut self) {
        if self.history.len() == HISTORY_CAPACITY {
            self.history.pop_front();
        }
        let point = FreeHistoryPoint {
            t_s: self.t_s(),
            state: self.state(),
        };
        self.history.push_back(point);
    }

    /// Current state, both angles continuous.
    pub fn state(&self) -> FreeState {
        let y = self.state.q.to_state(&self.support);
        FreeState {
            phi1_rad: y.phi1_rad + TAU * self.turns[0],
            phi2_rad: y.phi2_rad + TAU * self.turns[1],
            ..y
        }
    }

    /// Time since the start [s].
    pub fn t_s(&self) -> f64 {
        self.steps as f64 * DT_S
    }

    /// Ticks of [`DT_S`] since the start.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// The energy at the start [J] (conserved).
    pub fn energy0_j(&self) -> f64 {
        self.energy0_j
    }

    /// p2 at the start [kg m²/s] (conserved; the reduced system's).
    pub fn p2(&self) -> f64 {
        self.p2_0
    }

    /// Relative energy drift |E − E0| / (the magnitudes of E's terms at the start).
    pub fn energy_drift(&self) -> f64 {
        let e = self.support.energy_j(&self.state.q.to_state(&self.support));
        relative(e - self.energy0_j, self.energy_scale_j)
    }

    /// Relative drift of p2 (the integrator carries p2 unchanged; this is the rounding of
    /// recomputing it from the state).
    pub fn p2_drift(&self) -> f64 {
        let p2 = self.support.p2(&self.state.q.to_state(&self.support));
        relative(p2 - self.p2_0, self.p2_scale)
    }

    /// Whether some step's implicit stage iteration failed to converge (never at the chosen
    /// sub-steps for the allowed parameters measured; reported so that a view can say so).
    pub fn unconverged(&self) -> bool {
        self.state.unconverged
    }

    /// The reduced system this trajectory moves in (its p2).
    pub fn reduced(&self) -> ReducedSystem {
        ReducedSystem::new(self.support, self.p2_0)
    }

    /// Recorded points, oldest first.
    pub fn history(&self) -> &VecDeque<FreeHistoryPoint> {
        &self.history
    }
}

fn relative(diff: f64, scale: f64) -> f64 {
    if scale > 0.0 {
        diff.abs() / scale
    } else {
        diff.abs()
    }
}
