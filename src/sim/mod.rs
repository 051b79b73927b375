//! The live experiment: parameters and their analysis, the user's trajectories, the fixed-step
//! clock, selection. Pure Rust, no UI: the ui layer reads it and sends [`Intent`]s.

pub mod clock;
pub mod portrait;
pub mod trajectory;

use crate::physics::integrators::{ForceGradient4, StateWithForce};
use crate::physics::{Coefficients, Params, PhasePortrait, State};

pub use clock::{Clock, DT_S, RATES, next_rate};
pub use portrait::{PortraitCurves, showcase_initial_conditions};
pub use trajectory::{HISTORY_EVERY_STEPS, HistoryPoint, Trajectory};

/// Most trajectories at once.
pub const MAX_TRAJECTORIES: usize = 100;
/// A single step (the "step" control) advances this many physics steps (10 ms).
pub const SINGLE_STEP_STEPS: u64 = 10;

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
}

/// The live simulation.
#[derive(Clone, Debug)]
pub struct Sim {
    params: Params,
    portrait: PhasePortrait,
    curves: PortraitCurves,
    trajectories: Vec<Trajectory>,
    next_color: usize,
    selected: Option<usize>,
    running: bool,
    clock: Clock,
    /// A one-line notice for the user (e.g. the trajectory limit), until replaced.
    notice: Option<String>,
    /// Steps taken by the clock since the start (history points fall on multiples of
    /// [`HISTORY_EVERY_STEPS`]).
    clock_steps: u64,
    /// Scratch for stepping all trajectories in lockstep (no allocation per frame).
    scratch: Vec<StateWithForce>,
}

impl Sim {
    /// A running simulation at `params` with these initial conditions.
    pub fn new(params: Params, initial_conditions: &[State]) -> Self {
        let coefficients = Coefficients::from_params(&params);
        let portrait = PhasePortrait::new(coefficients);
        let mut sim = Self {
            params,
            portrait,
            curves: PortraitCurves::new(&portrait),
            trajectories: Vec::new(),
            next_color: 0,
            selected: None,
            running: true,
            clock: Clock::default(),
            notice: None,
            clock_steps: 0,
            scratch: Vec::new(),
        };
        for &ic in initial_conditions {
            sim.apply(Intent::AddTrajectory(ic));
        }
        sim.selected = (!sim.trajectories.is_empty()).then_some(0);
        sim
    }

    /// Applies one intent.
    pub fn apply(&mut self, intent: Intent) {
        match intent {
            Intent::SetParams(params) => {
                if params != self.params {
                    self.params = params;
                    let c = Coefficients::from_params(&params);
                    self.portrait = PhasePortrait::new(c);
                    self.curves = PortraitCurves::new(&self.portrait);
                    for t in &mut self.trajectories {
                        t.restart(&c);
                    }
                    self.clock.reset();
                }
            }
            Intent::AddTrajectory(ic) => {
                if !(ic.phi_rad.is_finite() && ic.dphi_rad_per_s.is_finite()) {
                    self.notice = Some("Ignored an initial condition that is not finite.".into());
                    return;
                }
                if self.trajectories.len() >= MAX_TRAJECTORIES {
                    self.notice = Some(format!(
                        "At most {MAX_TRAJECTORIES} trajectories; remove some to add more."
                    ));
                    return;
                }
                let t = Trajectory::new(ic, self.next_color, &self.portrait.coefficients);
                self.next_color += 1;
                self.trajectories.push(t);
                self.selected = Some(self.trajectories.len() - 1);
            }
            Intent::MoveInitial { index, to } => {
                if let Some(t) = self.trajectories.get_mut(index)
                    && to.phi_rad.is_finite()
                    && to.dphi_rad_per_s.is_finite()
                {
                    t.initial = to;
                    t.restart(&self.portrait.coefficients);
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
                self.step_all(SINGLE_STEP_STEPS);
            }
            Intent::Reset => {
                let c = self.portrait.coefficients;
                for t in &mut self.trajectories {
                    t.restart(&c);
                }
                self.clock.reset();
            }
            Intent::DismissNotice => self.notice = None,
            Intent::SetRate(rate) => {
                if rate.is_finite() && rate > 0.0 {
                    self.clock.rate = rate.clamp(RATES[0], RATES[RATES.len() - 1]);
                }
            }
        }
    }

    /// Advances the running simulation by `wall_dt_s` seconds of wall time (scaled by the
    /// playback rate, paid out in whole steps of [`DT_S`]). Returns the steps taken.
    pub fn advance(&mut self, wall_dt_s: f64) -> u64 {
        if !self.running {
            return 0;
        }
        let n = self.clock.steps_for(wall_dt_s);
        self.step_all(n);
        n
    }

    fn step_all(&mut self, mut n: u64) {
        let integrator = ForceGradient4::new(self.portrait.coefficients, DT_S);
        while n > 0 {
            // Up to the next history point of the clock.
            let to_checkpoint = HISTORY_EVERY_STEPS - self.clock_steps % HISTORY_EVERY_STEPS;
            let k = n.min(to_checkpoint);
            self.scratch.clear();
            self.scratch
                .extend(self.trajectories.iter().map(Trajectory::integrator_state));
            integrator.steps_batch(&mut self.scratch, k);
            for (t, s) in self.trajectories.iter_mut().zip(&self.scratch) {
                t.set_integrator_state(*s, k);
            }
            self.clock_steps += k;
            n -= k;
            if self.clock_steps.is_multiple_of(HISTORY_EVERY_STEPS) {
                for t in &mut self.trajectories {
                    t.checkpoint();
                }
            }
        }
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }
    /// Coefficients, equilibria and separatrix energies of the parameters.
    pub fn portrait(&self) -> &PhasePortrait {
        &self.portrait
    }
    /// The curves of the phase portrait (separatrices, contours).
    pub fn curves(&self) -> &PortraitCurves {
        &self.curves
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
        self.notice.as_deref()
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
