//! The live experiment: parameters and their analysis, the user's trajectories, the fixed-step
//! clock, selection. Pure Rust, no UI: the ui layer reads it and sends [`Intent`]s.

pub mod atlas_job;
pub mod atlas_work;
pub mod clock;
pub mod driven_view;
pub mod free_motion;
pub mod free_trajectory;
mod history;
pub mod poincare_work;
pub mod portrait;
pub mod trajectory;
pub mod transition_curves;

use crate::physics::free_support::Support;
use crate::physics::integrators::{ForceGradient4, StateWithForce, step_size};
use crate::physics::motion::{Motion, MotionError};
use crate::physics::{Coefficients, Drive, DrivenCoefficients, Params, PhasePortrait, State};

pub use atlas_job::{AtlasAxis, AtlasJob, DisplayBlock};
pub use clock::{Clock, DT_S, RATES, next_rate};
pub use driven_view::Tilts;
pub use free_motion::{FreeMode, MAX_FREE_STEPS_PER_FRAME};
pub use free_trajectory::{FreeTrajectory, reduced_portrait_curves};
pub use poincare_work::PoincareJob;
pub use portrait::{PortraitCurves, showcase_initial_conditions};
pub use trajectory::{
    HISTORY_EVERY_STEPS, HistoryPoint, LiveTrajectory, REDUCE_EVERY_SUBSTEPS, Trajectory,
};
pub use transition_curves::{TransitionCurve, TransitionCurvesJob};

/// Most trajectories at once.
pub const MAX_TRAJECTORIES: usize = 100;
/// A single step (the "step" control) advances this many physics ticks (10 ms).
pub const SINGLE_STEP_STEPS: u64 = 10;
/// Most integrator sub-steps (all trajectories together) one frame may take: about 3 ms of
/// work natively (35 ns a sub-step in lockstep). Beyond it playback slows (see
/// [`Sim::slowdown`]); the trajectories themselves do not change.
pub const MAX_SUBSTEPS_PER_FRAME: u64 = 100_000;

/// Playback slower than asked because the frame budget was reached.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Slowdown {
    /// The playback rate reached (physics seconds per wall second).
    pub effective_rate: f64,
    /// The rate asked for.
    pub requested_rate: f64,
    /// Integrator sub-steps per tick of [`DT_S`], all trajectories together.
    pub substeps_per_tick: u64,
}

/// Something the user asked for, from a slider, a click, a key, a URL or the CLI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Intent {
    /// New parameters (already validated); trajectories restart from their initial conditions.
    SetParams(Params),
    /// Start a trajectory at this initial condition (it becomes the selected one).
    AddTrajectory(State),
    /// Move the initial condition of trajectory `index`; it restarts from there.
    MoveInitial {
        /// Which trajectory.
        index: usize,
        /// Its new initial condition.
        to: State,
    },
    /// Remove trajectory `index`.
    Remove(usize),
    /// Remove every trajectory.
    Clear,
    /// Select trajectory `index` (the one the potential and time plots follow).
    Select(usize),
    /// Play or pause.
    SetRunning(bool),
    /// Advance paused trajectories by [`SINGLE_STEP_STEPS`].
    Step,
    /// Every trajectory back to its initial condition.
    Reset,
    /// Playback rate (physics seconds per wall second).
    SetRate(f64),
    /// Dismiss the current notice.
    DismissNotice,
    /// A programme for the support speed ω2(t) (physics.md §9), from the parameters' ω2 at
    /// each trajectory's start; every trajectory restarts. A programme out of range is
    /// refused with a notice.
    SetDrive(Drive),
    /// Driven or free support (J2 checked again: an invalid one leaves the support as it is,
    /// with a notice); every trajectory restarts from its initial condition.
    SetSupport(Support),
}

/// A notice of the sim's: about an event, or about the free support's state (then it ends
/// when the support is driven again: a notice does not outlive its cause).
#[derive(Clone, Debug, PartialEq)]
struct Notice {
    text: String,
    while_free: bool,
}

/// The live simulation.
#[derive(Clone, Debug)]
pub struct Sim {
    /// How the support moves (with the parameters): constant ω2, a programme, or free.
    motion: Motion,
    portrait: PhasePortrait,
    curves: PortraitCurves,
    /// Every trajectory, under the one motion.
    trajectories: Vec<LiveTrajectory>,
    next_color: usize,
    selected: Option<usize>,
    running: bool,
    clock: Clock,
    /// A one-line notice for the user (e.g. the trajectory limit), until replaced, dismissed
    /// or, for one about a state, until that state ends.
    notice: Option<Notice>,
    /// How many notices were posted since the start (a newer notice of the app's outranks
    /// an older one of the sim's, and the other way round).
    notices_posted: u64,
    /// Steps taken by the clock since the start (history points fall on multiples of
    /// [`HISTORY_EVERY_STEPS`]).
    clock_steps: u64,
    /// `clock_steps` at the programme's t = 0 (the last restart of every trajectory): the
    /// programme's clock, shared by every trajectory, is `clock_steps − programme_origin`.
    programme_origin: u64,
    /// Scratch for stepping all trajectories in lockstep (no allocation per frame).
    scratch: Vec<StateWithForce>,
    /// The last frame's slowdown, where the frame budget capped it.
    slowdown: Option<Slowdown>,
    /// The free support's reduced portrait, while the support is free (`sim::free_motion`).
    free: Option<FreeMode>,
    /// The portrait of the instantaneous potential at ω2(t), under a programme
    /// (`sim::driven_view`).
    instant: Option<driven_view::InstantPortrait>,
}

impl Sim {
    /// A running simulation at `params` with these initial conditions.
    pub fn new(params: Params, initial_conditions: &[State]) -> Self {
        let coefficients = Coefficients::from_params(&params);
        let portrait = PhasePortrait::new(coefficients);
        let mut sim = Self {
            motion: Motion::constant(&params),
            portrait,
            curves: PortraitCurves::new(&portrait),
            trajectories: Vec::new(),
            next_color: 0,
            selected: None,
            running: true,
            clock: Clock::default(),
            notice: None,
            notices_posted: 0,
            clock_steps: 0,
            programme_origin: 0,
            scratch: Vec::new(),
            slowdown: None,
            free: None,
            instant: None,
        };
        for &ic in initial_conditions {
            sim.apply(Intent::AddTrajectory(ic));
        }
        sim.selected = (!sim.trajectories.is_empty()).then_some(0);
        sim
    }

    /// Applies one intent (to every trajectory, whatever the motion).
    pub fn apply(&mut self, intent: Intent) {
        self.apply_intent(intent);
        self.follow_selected();
    }

    fn apply_intent(&mut self, intent: Intent) {
        match intent {
            Intent::SetParams(params) => {
                if params != *self.params() {
                    let c = Coefficients::from_params(&params);
                    self.portrait = PhasePortrait::new(c);
                    self.curves = PortraitCurves::new(&self.portrait);
                    self.set_params_motion(&params);
                    self.restart_all();
                }
            }
            Intent::AddTrajectory(ic) => {
                if !(ic.phi_rad.is_finite() && ic.dphi_rad_per_s.is_finite()) {
                    self.post_notice("Ignored an initial condition that is not finite.");
                    return;
                }
                if self.trajectories.len() >= MAX_TRAJECTORIES {
                    self.post_notice(format!(
                        "At most {MAX_TRAJECTORIES} trajectories; remove some to add more."
                    ));
                    return;
                }
                // It joins a programme where it stands (the support is one).
                let t = Trajectory::new(ic, self.next_color, &self.motion, self.programme_tick());
                self.next_color += 1;
                self.trajectories.push(t);
                self.selected = Some(self.trajectories.len() - 1);
            }
            Intent::MoveInitial { index, to } => {
                let now = self.programme_tick();
                if let Some(t) = self.trajectories.get_mut(index)
                    && to.phi_rad.is_finite()
                    && to.dphi_rad_per_s.is_finite()
                {
                    t.initial = to;
                    t.restart(&self.motion, now);
                }
            }
            Intent::Remove(index) => {
                if index < self.trajectories.len() {
                    self.trajectories.remove(index);
                    self.selected = match self.selected {
                        _ if self.trajectories.is_empty() => None,
                        Some(s) if s > index => Some(s - 1),
                        Some(s) if s == index => Some(index.min(self.trajectories.len() - 1)),
                        other => other,
                    };
                }
            }
            Intent::Clear => {
                self.trajectories.clear();
                self.selected = None;
            }
            Intent::Select(index) => {
                if index < self.trajectories.len() {
                    self.selected = Some(index);
                }
            }
            Intent::SetRunning(running) => {
                self.running = running;
                self.clock.reset();
            }
            Intent::Step => {
                // Within the frame budget too (a stiff step spreads over several presses).
                self.run_ticks(SINGLE_STEP_STEPS, MAX_SUBSTEPS_PER_FRAME);
            }
            Intent::Reset => self.restart_all(),
            Intent::SetDrive(drive) if self.motion.is_free() && !drive.is_constant() => {
                self.post_notice(
                    "Ignored the drive: a free support turns as the disc lets it and has no \
                     programme (switch the support to driven first).",
                );
            }
            Intent::SetDrive(drive) => match Motion::new(self.params(), drive, self.support()) {
                Ok(motion) => {
                    if motion != self.motion {
                        self.set_motion(motion);
                        self.restart_all();
                    }
                }
                Err(e) => self.post_notice(format!("Ignored the drive: {e}.")),
            },
            Intent::DismissNotice => self.notice = None,
            Intent::SetSupport(support) => self.set_support(support),
            Intent::SetRate(rate) => {
                if rate.is_finite() && rate > 0.0 {
                    self.clock.rate = rate.clamp(RATES[0], RATES[RATES.len() - 1]);
                }
            }
        }
    }

    /// The motion at new parameters `params`: the same support and programme. A programme
    /// valid once stays valid (its ranges do not depend on the parameters), and so does J2;
    /// should either not, the support is the constant-speed driven one (with a notice for J2).
    fn set_params_motion(&mut self, params: &Params) {
        let motion = match Motion::new(params, self.drive(), self.support()) {
            Ok(m) => m,
            Err(MotionError::Drive(_)) => Motion::new(params, Drive::Constant, self.support())
                .unwrap_or_else(|e| {
                    self.post_notice(e.to_string());
                    Motion::constant(params)
                }),
            Err(e @ MotionError::J2(_)) => {
                self.post_notice(e.to_string());
                Motion::constant(params)
            }
        };
        self.set_motion(motion);
    }

    /// Every trajectory back to its initial condition, under the current motion.
    fn restart_all(&mut self) {
        // At t = 0 the instantaneous portrait is the parameters' (made again on refresh).
        self.instant = None;
        self.programme_origin = self.clock_steps;
        for t in &mut self.trajectories {
            t.restart(&self.motion, 0);
        }
        self.clock.reset();
    }

    /// The programme's clock in ticks of [`DT_S`]: since the last restart of every
    /// trajectory (Reset, new parameters, a new programme or support). It runs while the
    /// simulation runs, with or without trajectories; a trajectory added or moved joins the
    /// programme at this tick.
    pub fn programme_tick(&self) -> u64 {
        self.clock_steps - self.programme_origin
    }

    /// The programme's time [s] ([`Self::programme_tick`] · [`DT_S`]).
    pub fn programme_time_s(&self) -> f64 {
        self.programme_tick() as f64 * DT_S
    }

    /// The programme of the support speed (constant unless set by [`Intent::SetDrive`]).
    pub fn drive(&self) -> Drive {
        self.motion.drive()
    }

    /// How the support moves: constant ω2, a programme or free (`physics::motion`).
    pub fn motion(&self) -> &Motion {
        &self.motion
    }

    /// The driven equation of motion, where the programme is not constant: ω2(t), the
    /// instantaneous coefficients, E(t) and dE/dt for a view (t is each trajectory's own).
    pub fn driven(&self) -> Option<&DrivenCoefficients> {
        self.motion.programme()
    }

    /// Advances the running simulation by `wall_dt_s` seconds of wall time (scaled by the
    /// playback rate, paid out in whole ticks of [`DT_S`]), at most
    /// [`MAX_SUBSTEPS_PER_FRAME`] integrator sub-steps in all: beyond that the owed time is
    /// dropped and [`Self::slowdown`] says how much slower playback ran. Where even one tick
    /// is more work than that (extremely stiff parameters), the tick is spread over frames.
    /// Either way every trajectory takes the same sub-steps in the same order: the motion does
    /// not depend on the frames. Returns the ticks completed.
    pub fn advance(&mut self, wall_dt_s: f64) -> u64 {
        if !self.running {
            self.slowdown = None;
            return 0;
        }
        let requested = self.clock.steps_for(wall_dt_s);
        let per_tick = self.substeps_per_tick().max(1);
        let (ticks, work) = self.run_ticks(requested, MAX_SUBSTEPS_PER_FRAME);
        let asked = requested.saturating_mul(per_tick);
        self.slowdown = (ticks < requested).then(|| Slowdown {
            effective_rate: self.clock.rate * work as f64 / asked as f64,
            requested_rate: self.clock.rate,
            substeps_per_tick: per_tick,
        });
        ticks
    }

    /// Takes up to `ticks` ticks within `budget` sub-steps: first the rest of a tick in
    /// progress, then whole ticks in lockstep, then, where not even one whole tick fits, part
    /// of the next. Returns the ticks completed and the sub-steps taken. With a free support
    /// the sub-steps are Gauss–Legendre steps, [`MAX_SUBSTEPS_PER_FRAME`] standing for
    /// [`MAX_FREE_STEPS_PER_FRAME`] of them (a light support under a heavy, far-out disc asks
    /// for millions a tick: the tick is spread over frames).
    fn run_ticks(&mut self, ticks: u64, budget: u64) -> (u64, u64) {
        if ticks == 0 {
            return (0, 0);
        }
        let free = self.motion.is_free();
        let budget = if free {
            budget.saturating_mul(MAX_FREE_STEPS_PER_FRAME) / MAX_SUBSTEPS_PER_FRAME.max(1)
        } else {
            budget
        };
        let (done, work) = self.run_ticks_within(ticks, budget);
        if free {
            self.follow_selected();
        }
        (done, work)
    }

    /// [`Self::run_ticks`] within `budget` of the motion's own sub-steps.
    fn run_ticks_within(&mut self, ticks: u64, budget: u64) -> (u64, u64) {
        let mut done = 0;
        let mut work = 0;
        if self.trajectories.iter().any(Trajectory::in_tick) {
            work += self.step_within_tick(budget);
            if self.trajectories.iter().any(Trajectory::in_tick) {
                return (0, work);
            }
            done += 1;
        }
        let per_tick = self.substeps_per_tick().max(1);
        let whole = (ticks - done).min(budget.saturating_sub(work) / per_tick);
        self.step_all(whole);
        done += whole;
        work += whole * per_tick;
        if done < ticks && done == 0 && work < budget {
            work += self.step_within_tick(budget - work);
            if !self.trajectories.iter().any(Trajectory::in_tick) {
                done += 1;
            }
        }
        (done, work)
    }

    /// Sub-steps of the tick in progress (or of a new one), trajectory by trajectory, within
    /// `budget`; completes the tick (with its history point) when every trajectory is through.
    fn step_within_tick(&mut self, mut budget: u64) -> u64 {
        let c = self.portrait.coefficients;
        let mut work = 0;
        for t in &mut self.trajectories {
            let n = t.step_within_tick(&c, budget);
            work += n;
            budget -= n;
        }
        if self
            .trajectories
            .iter()
            .all(|t| t.substeps_left_in_tick() == 0)
        {
            for t in &mut self.trajectories {
                t.finish_tick();
            }
            self.clock_steps += 1;
            if self.clock_steps.is_multiple_of(HISTORY_EVERY_STEPS) {
                for t in &mut self.trajectories {
                    t.checkpoint();
                }
            }
        }
        work
    }

    /// Integrator sub-steps per tick of [`DT_S`], all trajectories together.
    pub fn substeps_per_tick(&self) -> u64 {
        self.trajectories
            .iter()
            .map(|t| u64::from(t.free_substeps().unwrap_or_else(|| t.substeps())))
            .sum()
    }

    /// The last frame's slowdown: `Some` where the frame budget made playback slower than
    /// the playback rate asks (stiff parameters, many trajectories).
    pub fn slowdown(&self) -> Option<Slowdown> {
        self.slowdown
    }

    /// The live integrator's step [s]: the smallest sub-step any trajectory takes (1 ms, or an
    /// equal fraction of it for stiff parameters or fast orbits); without trajectories, the
    /// step the coefficients alone ask for.
    pub fn step_s(&self) -> f64 {
        if self.motion.is_free() {
            return self
                .trajectories
                .iter()
                .map(Trajectory::live_step_s)
                .fold(DT_S, f64::min);
        }
        self.trajectories
            .iter()
            .map(Trajectory::step_s)
            .reduce(f64::min)
            .unwrap_or_else(|| {
                let n = step_size::substeps_per_tick(&self.portrait.coefficients, 0.0, DT_S);
                DT_S / f64::from(n)
            })
    }

    fn step_all(&mut self, mut n: u64) {
        while n > 0 {
            // Up to the next history point of the clock.
            let to_checkpoint = HISTORY_EVERY_STEPS - self.clock_steps % HISTORY_EVERY_STEPS;
            let k = n.min(to_checkpoint);
            self.step_trajectories(k);
            self.clock_steps += k;
            n -= k;
            if self.clock_steps.is_multiple_of(HISTORY_EVERY_STEPS) {
                for t in &mut self.trajectories {
                    t.checkpoint();
                }
            }
        }
    }

    /// Advances every trajectory by `ticks` ticks: those with the same sub-steps per tick
    /// together, in lockstep (usually all of them at once).
    fn step_trajectories(&mut self, ticks: u64) {
        let c = self.portrait.coefficients;
        // Under a programmed speed each trajectory steps at its own place in the programme
        // (started at another tick): one by one.
        let mut remaining = self.trajectories.len();
        // With a free support each steps its own (φ1, φ2) system.
        for t in &mut self.trajectories {
            if t.step_ticks_driven(ticks) || t.advance_free(ticks) {
                remaining -= 1;
            }
        }
        let mut below: Option<u32> = None; // the next group has the most sub-steps below this
        while remaining > 0 {
            let Some(substeps) = self
                .trajectories
                .iter()
                .filter(|t| t.in_lockstep())
                .map(Trajectory::substeps)
                .filter(|&s| below.is_none_or(|b| s < b))
                .max()
            else {
                break;
            };
            below = Some(substeps);
            let group = |t: &&mut Trajectory| t.substeps() == substeps && t.in_lockstep();
            self.scratch.clear();
            self.scratch.extend(
                self.trajectories
                    .iter_mut()
                    .filter(group)
                    .map(|t| t.integrator_state()),
            );
            let integrator = ForceGradient4::new(c, DT_S / f64::from(substeps));
            if substeps <= REDUCE_EVERY_SUBSTEPS {
                integrator.steps_batch(&mut self.scratch, ticks * u64::from(substeps));
            } else {
                // As `Trajectory::step_within_tick` does: φ reduced at the same sub-steps.
                for _ in 0..ticks {
                    let mut in_tick = 0;
                    while in_tick < substeps {
                        let chunk = (substeps - in_tick).min(REDUCE_EVERY_SUBSTEPS);
                        integrator.steps_batch(&mut self.scratch, u64::from(chunk));
                        in_tick += chunk;
                        if in_tick < substeps {
                            for (t, s) in self
                                .trajectories
                                .iter_mut()
                                .filter(group)
                                .zip(self.scratch.iter_mut())
                            {
                                t.take_turns_out_of(s);
                            }
                        }
                    }
                }
            }
            for (t, s) in self
                .trajectories
                .iter_mut()
                .filter(group)
                .zip(&self.scratch)
            {
                t.set_integrator_state(*s, ticks);
            }
            remaining -= self.scratch.len();
        }
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        self.motion.params()
    }
    /// Coefficients, equilibria and separatrix energies of the parameters.
    pub fn portrait(&self) -> &PhasePortrait {
        &self.portrait
    }
    /// The curves of the phase portrait (separatrices, contours): with a free support, the
    /// reduced system's at the selected trajectory's p2 (energies in J); under a programme,
    /// those of the instantaneous potential at ω2(t) ([`Self::portrait_now`]).
    pub fn curves(&self) -> &PortraitCurves {
        match &self.free {
            Some(free) => free.curves(),
            None => self.instant_curves().unwrap_or(&self.curves),
        }
    }
    /// The trajectories, in the order they were started.
    pub fn trajectories(&self) -> &[Trajectory] {
        &self.trajectories
    }
    /// The selected trajectory's index.
    pub fn selected(&self) -> Option<usize> {
        self.selected
    }
    /// The selected trajectory.
    pub fn selected_trajectory(&self) -> Option<&Trajectory> {
        self.selected.and_then(|i| self.trajectories.get(i))
    }
    /// Whether time runs.
    pub fn is_running(&self) -> bool {
        self.running
    }
    /// The playback rate.
    pub fn rate(&self) -> f64 {
        self.clock.rate
    }
    /// The current notice, if any.
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_ref().map(|n| n.text.as_str())
    }
    /// How many notices were posted since the start (also counting replaced ones).
    pub fn notices_posted(&self) -> u64 {
        self.notices_posted
    }
    /// Shows a notice about an event (until replaced or dismissed).
    fn post_notice(&mut self, text: impl Into<String>) {
        self.post(Notice {
            text: text.into(),
            while_free: false,
        });
    }
    fn post(&mut self, notice: Notice) {
        self.notice = Some(notice);
        self.notices_posted += 1;
    }
    /// Clears the notice.
    pub fn clear_notice(&mut self) {
        self.notice = None;
    }
    /// Initial conditions of all trajectories (what is persisted).
    pub fn initial_conditions(&self) -> Vec<State> {
        self.trajectories.iter().map(|t| t.initial).collect()
    }
}
