//! One live trajectory, for every motion of the support (`physics::motion`): its initial
//! condition, its current state, a bounded history of the disc's (φ, φ') and how it steps
//! ([`Stepper`]: in lockstep at constant speed, on the programme's clock under a programmed
//! ω2(t), or as a [`FreeTrajectory`] of (φ1, φ2, φ1', φ2') with a free support, whose disc
//! it shows as (φ, φ')).

use std::collections::VecDeque;

use crate::physics::integrators::{
    DrivenForceGradient4, ForceGradient4, StateWithForce, step_size,
};
use crate::physics::motion::{Motion, MotionKind};
use crate::physics::{Coefficients, DrivenCoefficients, State};

use super::clock::DT_S;
use super::free_trajectory::FreeTrajectory;

use super::history::HISTORY_CAPACITY;
pub use super::history::{HISTORY_EVERY_STEPS, HISTORY_SPAN_S, REDUCE_EVERY_SUBSTEPS};

/// A recorded point of a trajectory.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HistoryPoint {
    /// Time since the trajectory started [s].
    pub t_s: f64,
    /// φ, continuous [rad].
    pub phi_rad: f64,
    /// φ' [rad/s].
    pub dphi_rad_per_s: f64,
}

/// How a live trajectory steps: the per-trajectory part of its motion.
#[derive(Clone, Debug, PartialEq)]
enum Stepper {
    /// At the coefficients' constant speed, in lockstep with the others (`Sim`'s batches).
    Constant,
    /// Under a programmed support speed ω2(t) other than the constant one, on the
    /// programme's clock (shared by every trajectory: see `Trajectory::start_tick`), with
    /// [`DrivenForceGradient4`], one by one rather than in lockstep.
    Programmed(DrivenCoefficients),
    /// With a free support: the trajectory of (φ1, φ2, φ1', φ2') itself, whose disc
    /// (φ1, φ1') the trajectory's state and history show.
    Free(Box<FreeTrajectory>),
}

/// A trajectory started by the user, under any motion of the support.
pub type LiveTrajectory = Trajectory;

/// A trajectory started by the user ([`LiveTrajectory`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Trajectory {
    /// Initial condition (φ0 as given, φ'0).
    pub initial: State,
    /// Colour slot (stable while the trajectory lives).
    pub color_index: usize,
    /// Ticks of [`DT_S`] taken since the start.
    steps: u64,
    /// Equal sub-steps of the integrator per tick (≥ 1), chosen at the start from the
    /// coefficients and the orbit's top speed (`step_size::substeps_for_orbit`).
    substeps: u32,
    /// Sub-steps already taken of the tick in progress (0 between ticks; only where one
    /// tick is more work than a frame may take, see `Sim::advance`).
    substeps_in_tick: u32,
    /// Current state with φ kept within a turn of 0 (and the force there); `turns` holds
    /// the whole turns.
    state: StateWithForce,
    turns: f64,
    /// Energy at the start [1/s²].
    energy0: f64,
    /// Recent points, oldest first.
    history: VecDeque<HistoryPoint>,
    /// How it steps (the motion it was started under).
    stepper: Stepper,
    /// The programme's tick at the trajectory's start: a trajectory started later in a
    /// programme starts at that moment of it (its own time 0 is the programme's
    /// `start_tick · DT_S`).
    start_tick: u64,
}

impl Trajectory {
    /// A trajectory at its initial condition under `motion`, joining a programme at its tick
    /// `start_tick` (not looked at for the other motions).
    pub fn new(initial: State, color_index: usize, motion: &Motion, start_tick: u64) -> Self {
        let mut t = Self {
            initial,
            color_index,
            steps: 0,
            substeps: 1,
            substeps_in_tick: 0,
            state: StateWithForce {
                state: initial,
                acceleration: 0.0,
            },
            turns: 0.0,
            energy0: 0.0,
            history: VecDeque::with_capacity(HISTORY_CAPACITY),
            stepper: Stepper::Constant,
            start_tick: 0,
        };
        t.restart(motion, start_tick);
        t
    }

    /// Back to the initial condition under `motion` (a programme joined at its tick
    /// `start_tick`, which the other motions do not look at).
    pub fn restart(&mut self, motion: &Motion, start_tick: u64) {
        match motion.kind() {
            MotionKind::Constant(c) => self.restart_constant(c),
            MotionKind::Programmed(d) if d.drive().is_constant() => {
                self.restart_constant(&d.coefficients_at(0.0));
            }
            MotionKind::Programmed(d) => self.restart_programmed(d, start_tick),
            MotionKind::Free(support) => {
                // The disc's record starts as at the parameters' constant speed (its first
                // history point, its step read-out), then shows the free trajectory.
                self.restart_constant(&Coefficients::from_params(motion.params()));
                let free = FreeTrajectory::new(*support, Motion::free_start(support, self.initial));
                self.show_free(&free);
                self.stepper = Stepper::Free(Box::new(free));
            }
        }
    }

    /// Back to the initial condition under a programmed support speed (not constant), at the
    /// programme's tick `start_tick`.
    fn restart_programmed(&mut self, driven: &DrivenCoefficients, start_tick: u64) {
        self.start_tick = start_tick;
        self.steps = 0;
        self.substeps_in_tick = 0;
        let k = (self.initial.phi_rad / std::f64::consts::TAU).round();
        self.turns = k;
        let start = State::new(
            self.initial.phi_rad - k * std::f64::consts::TAU,
            self.initial.dphi_rad_per_s,
        );
        self.substeps = step_size::substeps_for_driven_orbit(driven, self.initial, DT_S);
        self.stepper = Stepper::Programmed(*driven);
        let t0_s = self.programme_t_s();
        self.state = DrivenForceGradient4::new(*driven, self.step_s()).prepare(t0_s, start);
        self.energy0 = driven.energy_at(t0_s, self.initial);
        self.history.clear();
        self.record();
    }

    /// The programmed speed the trajectory runs under, where it is not constant.
    pub fn drive(&self) -> Option<&DrivenCoefficients> {
        match &self.stepper {
            Stepper::Programmed(d) => Some(d),
            Stepper::Constant | Stepper::Free(_) => None,
        }
    }

    /// The trajectory of (φ1, φ2, φ1', φ2'), with a free support.
    pub fn free(&self) -> Option<&FreeTrajectory> {
        match &self.stepper {
            Stepper::Free(f) => Some(f),
            Stepper::Constant | Stepper::Programmed(_) => None,
        }
    }

    /// Whether it steps in lockstep with the others at the coefficients' constant speed.
    pub(super) fn in_lockstep(&self) -> bool {
        matches!(self.stepper, Stepper::Constant)
    }

    /// Takes `ticks` whole ticks under the programmed speed, if there is one (then returns
    /// true). The sub-steps are numbered from the start, so each has its own exact time.
    pub(super) fn step_ticks_driven(&mut self, ticks: u64) -> bool {
        let Some(&driven) = self.drive() else {
            return false;
        };
        let integrator = DrivenForceGradient4::new(driven, self.step_s());
        for _ in 0..ticks {
            self.take_substeps(self.substeps_left_in_tick(), |k, y| integrator.step(k, y));
            self.finish_tick();
        }
        true
    }

    /// Back to the initial condition at the constant speed of `coefficients`.
    fn restart_constant(&mut self, coefficients: &Coefficients) {
        self.stepper = Stepper::Constant;
        self.start_tick = 0;
        self.steps = 0;
        self.substeps_in_tick = 0;
        let k = (self.initial.phi_rad / std::f64::consts::TAU).round();
        self.turns = k;
        let start = State::new(
            self.initial.phi_rad - k * std::f64::consts::TAU,
            self.initial.dphi_rad_per_s,
        );
        self.substeps = step_size::substeps_for_orbit(coefficients, self.initial, DT_S);
        self.state = ForceGradient4::new(*coefficients, self.step_s()).prepare(start);
        self.energy0 = coefficients.energy(self.initial);
        self.history.clear();
        self.record();
    }

    /// The integrator's state, for stepping many trajectories in lockstep.
    pub(super) fn integrator_state(&self) -> StateWithForce {
        self.state
    }

    /// The integrator's step [s]: [`DT_S`] / [`Self::substeps`].
    pub fn step_s(&self) -> f64 {
        DT_S / f64::from(self.substeps)
    }

    /// The step its live integrator takes [s]: the free support's sub-step where the support
    /// is free (its own rule, [`FreeTrajectory::substeps`]), else [`Self::step_s`].
    pub fn live_step_s(&self) -> f64 {
        self.free_substeps()
            .map_or_else(|| self.step_s(), |n| DT_S / f64::from(n))
    }

    /// Equal sub-steps of the integrator per tick of [`DT_S`] (1 unless the parameters or the
    /// orbit's speed are stiff).
    pub fn substeps(&self) -> u32 {
        self.substeps
    }

    /// Takes up to `budget` sub-steps of the tick in progress, one trajectory alone (bit-identical
    /// to the lockstep path); returns how many it took. The tick itself is counted by
    /// [`Self::finish_tick`] once every trajectory has taken all of its sub-steps.
    /// With a free support, its own Gauss–Legendre sub-steps
    /// ([`FreeTrajectory::step_within_tick`]), the disc shown where they left it.
    pub(super) fn step_within_tick(&mut self, coefficients: &Coefficients, budget: u64) -> u64 {
        if let Some(n) = self.with_free(|free| free.step_within_tick(budget)) {
            return n;
        }
        let n = self.substeps_left_in_tick().min(budget);
        if let Some(&driven) = self.drive() {
            let integrator = DrivenForceGradient4::new(driven, self.step_s());
            self.take_substeps(n, |k, y| integrator.step(k, y));
        } else {
            let integrator = ForceGradient4::new(*coefficients, self.step_s());
            self.take_substeps(n, |_, y| integrator.step(y));
        }
        n
    }

    /// Takes `n` (≤ the sub-steps left in the tick) sub-steps of the tick in progress with
    /// `step` (given the sub-step's index counted from the start, and the state), reducing φ
    /// at the tick's multiples of [`REDUCE_EVERY_SUBSTEPS`] short of its end.
    fn take_substeps(&mut self, n: u64, step: impl Fn(u64, StateWithForce) -> StateWithForce) {
        let per_tick = u64::from(self.substeps);
        let mut left = n;
        while left > 0 {
            let in_tick = u64::from(self.substeps_in_tick);
            let reduce = u64::from(REDUCE_EVERY_SUBSTEPS);
            let chunk = left.min(reduce - in_tick % reduce);
            // Counted in the programme: its tick at the start, then the ticks since.
            let first = (self.start_tick + self.steps) * per_tick + in_tick;
            for k in first..first + chunk {
                self.state = step(k, self.state);
            }
            // chunk ≤ left ≤ the sub-steps left in the tick ≤ u32::MAX.
            self.substeps_in_tick += chunk as u32;
            left -= chunk;
            if self.substeps_in_tick.is_multiple_of(REDUCE_EVERY_SUBSTEPS)
                && self.substeps_in_tick < self.substeps
            {
                self.take_turns_out();
            }
        }
    }

    /// Takes whole turns out of φ (into `turns`) where it is more than half a turn from 0.
    /// The force is 2π-periodic: the cached value stays valid.
    fn take_turns_out(&mut self) {
        self.turns += take_turns_out(&mut self.state);
    }

    /// Takes whole turns out of `state` (a lockstep copy of this trajectory's integrator
    /// state, inside a tick) into this trajectory's turns.
    pub(super) fn take_turns_out_of(&mut self, state: &mut StateWithForce) {
        self.turns += take_turns_out(state);
    }

    /// Sub-steps still to take in the tick in progress (a free support's own).
    pub(super) fn substeps_left_in_tick(&self) -> u64 {
        match self.free() {
            Some(free) => free.substeps_left_in_tick(),
            None => u64::from(self.substeps - self.substeps_in_tick),
        }
    }

    /// Whether a tick is in progress (some sub-steps taken, not all).
    pub(super) fn in_tick(&self) -> bool {
        self.substeps_in_tick > 0 || self.free().is_some_and(FreeTrajectory::in_tick)
    }

    /// Ends the tick in progress (all sub-steps taken). A free support's ends its own
    /// tick, its history point included.
    pub(super) fn finish_tick(&mut self) {
        if self.with_free(FreeTrajectory::finish_tick).is_some() {
            return;
        }
        self.substeps_in_tick = 0;
        self.steps += 1;
    }

    /// Takes the integrator's state back after `n` ticks.
    pub(super) fn set_integrator_state(&mut self, state: StateWithForce, n: u64) {
        self.state = state;
        self.steps += n;
    }

    /// At a history point (every [`HISTORY_EVERY_STEPS`] steps of the sim's clock): takes
    /// whole turns out of φ and records the point. Doing both only at these global instants
    /// keeps the numbers independent of how frames split the steps.
    /// A free support's trajectory keeps its own history points: nothing to do.
    pub(super) fn checkpoint(&mut self) {
        if self.free().is_some() {
            return;
        }
        self.take_turns_out();
        self.record();
    }

    fn record(&mut self) {
        if self.history.len() == HISTORY_CAPACITY {
            self.history.pop_front();
        }
        let s = self.state();
        self.history.push_back(HistoryPoint {
            t_s: self.t_s(),
            phi_rad: s.phi_rad,
            dphi_rad_per_s: s.dphi_rad_per_s,
        });
    }

    /// Current state, φ continuous.
    pub fn state(&self) -> State {
        State::new(
            self.state.state.phi_rad + std::f64::consts::TAU * self.turns,
            self.state.state.dphi_rad_per_s,
        )
    }

    /// Current state with φ wrapped into [−π, π).
    pub fn wrapped_state(&self) -> State {
        let s = self.state.state;
        State::new(crate::physics::wrap_angle(s.phi_rad), s.dphi_rad_per_s)
    }

    /// Time since the start [s].
    pub fn t_s(&self) -> f64 {
        self.steps as f64 * DT_S
    }

    /// The programme's time now [s]: its tick at the trajectory's start plus the ticks since
    /// (= [`Self::t_s`] for a trajectory started with the programme, and at constant speed).
    pub fn programme_t_s(&self) -> f64 {
        (self.start_tick + self.steps) as f64 * DT_S
    }

    /// The programme's tick at the trajectory's start (0 at constant speed).
    pub fn start_tick(&self) -> u64 {
        self.start_tick
    }

    /// Ticks of [`DT_S`] since the start.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// Energy at the start [1/s²].
    pub fn energy0(&self) -> f64 {
        self.energy0
    }

    /// The energy now [1/s²]: under a programmed speed that of the instantaneous potential
    /// V(φ; ω2(t)), else that of `coefficients`.
    pub fn energy_now(&self, coefficients: &Coefficients) -> f64 {
        match self.drive() {
            Some(driven) => driven.energy_at(self.programme_t_s(), self.state.state),
            None => coefficients.energy(self.state.state),
        }
    }

    /// Relative energy drift |E − E0| / (|k_g| + |k_c| + |k_a|) since the start. Under a
    /// programmed speed E is that of the instantaneous potential (and the coefficients those
    /// at the trajectory's time), which the drive changes: then this is the energy exchanged
    /// with the drive, not an error of the integrator.
    pub fn energy_drift(&self, coefficients: &Coefficients) -> f64 {
        if let Some(driven) = self.drive() {
            let t = self.programme_t_s();
            let scale = driven.coefficients_at(t).scale();
            if scale == 0.0 {
                return 0.0;
            }
            return (driven.energy_at(t, self.state.state) - self.energy0).abs() / scale;
        }
        let scale = coefficients.scale();
        if scale == 0.0 {
            return 0.0;
        }
        (coefficients.energy(self.state.state) - self.energy0).abs() / scale
    }

    /// Recorded points, oldest first.
    pub fn history(&self) -> &VecDeque<HistoryPoint> {
        &self.history
    }

    /// With a free support, advances the trajectory of (φ1, φ2, φ1', φ2') by `ticks` ticks
    /// and shows its disc (returns false, doing nothing, for the other motions).
    pub(super) fn advance_free(&mut self, ticks: u64) -> bool {
        self.with_free(|free| free.advance(ticks)).is_some()
    }

    /// Runs `f` on the free trajectory (taken out while it runs, then its disc shown),
    /// where the support is free.
    fn with_free<R>(&mut self, f: impl FnOnce(&mut FreeTrajectory) -> R) -> Option<R> {
        if !matches!(self.stepper, Stepper::Free(_)) {
            return None;
        }
        let mut stepper = std::mem::replace(&mut self.stepper, Stepper::Constant);
        let out = if let Stepper::Free(free) = &mut stepper {
            let out = f(free);
            self.show_free(free);
            Some(out)
        } else {
            None
        };
        self.stepper = stepper;
        out
    }

    /// Gauss–Legendre steps per tick with a free support (its own sub-steps), else `None`.
    pub(super) fn free_substeps(&self) -> Option<u32> {
        self.free().map(FreeTrajectory::substeps)
    }

    /// Shows the disc's (φ1, φ1') of the free-support trajectory `free`: its time, state and
    /// the history points recorded since the last call.
    fn show_free(&mut self, free: &FreeTrajectory) {
        self.steps = free.steps();
        self.substeps_in_tick = 0;
        let y = free.state();
        let k = (y.phi1_rad / std::f64::consts::TAU).round();
        self.turns = k;
        self.state.state = State::new(y.phi1_rad - k * std::f64::consts::TAU, y.dphi1_rad_per_s);
        let last_s = self.history.back().map_or(f64::NEG_INFINITY, |h| h.t_s);
        if free.history().back().is_some_and(|h| h.t_s < last_s) {
            self.history.clear(); // the free trajectory restarted
        }
        let last_s = self.history.back().map_or(f64::NEG_INFINITY, |h| h.t_s);
        let history = free.history();
        let new = history.iter().rev().take_while(|h| h.t_s > last_s).count();
        for h in history.range(history.len() - new..) {
            let p = HistoryPoint {
                t_s: h.t_s,
                phi_rad: h.state.phi1_rad,
                dphi_rad_per_s: h.state.dphi1_rad_per_s,
            };
            if self.history.len() == HISTORY_CAPACITY {
                self.history.pop_front();
            }
            self.history.push_back(p);
        }
    }
}

/// Takes whole turns out of φ where it is more than half a turn from 0; returns them.
fn take_turns_out(state: &mut StateWithForce) -> f64 {
    let phi = state.state.phi_rad;
    if phi.abs() > std::f64::consts::PI {
        let k = (phi / std::f64::consts::TAU).round();
        state.state.phi_rad -= k * std::f64::consts::TAU;
        k
    } else {
        0.0
    }
}
