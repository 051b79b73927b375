//! Adaptive explicit Runge–Kutta integration with error control: DOP853 (Dormand–Prince
//! 8(5,3), Hairer, Nørsett & Wanner, *Solving Ordinary Differential Equations I*, §II.10),
//! with its seventh-order dense output for output at arbitrary times.
//!
//! Step-size control and error norm follow Hairer's code (as SciPy's `DOP853` does): the
//! local error estimate combines the 5th- and 3rd-order embedded estimates, the mixed
//! tolerance per component is `atol + rtol · max(|y|, |y_new|)` (for the angle φ the size is
//! capped at π: φ is not wrapped, and many turns must not loosen the control), the step grows at most ×10
//! and shrinks at least ×0.2 with a safety factor 0.9. All state is on the stack: a step
//! allocates nothing.

// The stage loops index the Butcher tableau as a_ij k_j, as the method is written.
#![allow(clippy::needless_range_loop)]

use std::f64::consts::{PI, TAU};
use std::fmt;

use crate::physics::{Coefficients, State};

use super::dop853_tableau::{A, A_NONZERO, C, D, E_NONZERO, E3, E5};
use super::equation::EquationOfMotion;
use super::sample::{Sample, sample_time};

const N_STAGES: usize = 12;
const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;
/// −1 / (error-estimator order + 1), the error estimator being of order 7.
const ERROR_EXPONENT: f64 = -1.0 / 8.0;

/// Tolerances and limits of the adaptive integrator.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AdaptiveOptions {
    /// Relative tolerance (dimensionless), in [1e-14, 1e-2].
    pub rtol: f64,
    /// Absolute tolerance, in rad for φ and rad/s for φ' (> 0).
    pub atol: f64,
    /// Largest step [s] (> 0; `f64::INFINITY` for no limit).
    pub max_step_s: f64,
    /// Largest number of accepted + rejected steps before giving up.
    pub max_steps: u64,
}

impl Default for AdaptiveOptions {
    /// rtol = atol = 1e-10, no step limit, at most 10⁸ steps.
    fn default() -> Self {
        Self::with_tolerance(1e-10)
    }
}

impl AdaptiveOptions {
    /// rtol = atol = `tol`.
    pub fn with_tolerance(tol: f64) -> Self {
        Self {
            rtol: tol,
            atol: tol,
            max_step_s: f64::INFINITY,
            max_steps: 100_000_000,
        }
    }
}

/// Why an adaptive integration stopped early.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum AdaptiveError {
    /// The step size fell below the resolution of t (the problem became too stiff).
    StepTooSmall {
        /// Time reached [s].
        t_s: f64,
    },
    /// `max_steps` was exhausted.
    TooManySteps {
        /// Time reached [s].
        t_s: f64,
    },
    /// The options are out of range.
    InvalidOptions(&'static str),
}

impl fmt::Display for AdaptiveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::StepTooSmall { t_s } => write!(f, "step size too small at t = {t_s} s"),
            Self::TooManySteps { t_s } => write!(f, "step limit reached at t = {t_s} s"),
            Self::InvalidOptions(why) => write!(f, "invalid integrator options: {why}"),
        }
    }
}

impl std::error::Error for AdaptiveError {}

type Vec2 = [f64; 2];

/// A first-order system y' = f(t, y) of N components that the adaptive integrator can solve.
/// Its stages are evaluated at their own times t + c_i h, and a step never crosses the
/// system's next breakpoint (the end of a ramp of ω2(t)): it lands on it exactly and goes on
/// from there.
///
/// Components flagged in [`Self::ANGLES`] are angles: their size for the relative error
/// control is capped at π (an angle is not wrapped, and many turns must not loosen the
/// control), and whole turns are taken out of them between steps (so their rounding stays
/// that of a fresh trajectory); the integrator reports them continuous.
pub trait OdeSystem<const N: usize> {
    /// Which components are angles.
    const ANGLES: [bool; N];
    /// The right-hand side f(t, y).
    fn rhs(&self, t_s: f64, y: &[f64; N]) -> [f64; N];
    /// The first time after `t_s` where the system is less smooth (none for an autonomous
    /// one).
    fn next_breakpoint_s(&self, _t_s: f64) -> Option<f64> {
        None
    }
}

/// The one-degree-of-freedom systems (φ, φ'): physics.md §2 ([`Coefficients`], constant ω2;
/// time does not enter, and the integrator compiles to exactly the arithmetic of the
/// autonomous equation) and §9 (a programmed ω2(t)).
impl<F: EquationOfMotion> OdeSystem<2> for F {
    const ANGLES: [bool; 2] = [true, false];
    #[inline]
    fn rhs(&self, t_s: f64, y: &Vec2) -> Vec2 {
        [y[1], self.acceleration_at(t_s, y[0])]
    }
    #[inline]
    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        EquationOfMotion::next_breakpoint_s(self, t_s)
    }
}

/// A DOP853 integration in progress of an N-component [`OdeSystem`]: the current point, the
/// last step and its stages. [`Dop853`] is the one of physics.md §2 (states [`State`]); the
/// free support's (physics.md §7) is [`crate::physics::free_support::Dop853Free`].
#[derive(Clone, Debug)]
pub struct Dop853Solver<S, const N: usize> {
    system: S,
    options: AdaptiveOptions,
    t: f64,
    /// Current state; angles are kept within about one turn of 0 (see `turns`).
    y: [f64; N],
    /// Whole turns taken out of each angle: the continuous angle is y[i] + 2π · turns[i]
    /// (0 for the other components). Keeping the integrated angle small keeps its rounding
    /// error (and so the energy error) at the level of a fresh trajectory however many turns
    /// a rotation has made.
    turns: [f64; N],
    f: [f64; N],
    /// Proposed size of the next step.
    h_abs: f64,
    t_old: f64,
    y_old: [f64; N],
    h_previous: f64,
    /// Stages of the last accepted step (0..=12) and the dense-output stages (13..16).
    k: [[f64; N]; 16],
    /// Dense-output polynomial of the last step, computed on first use.
    dense: Option<[[f64; N]; 7]>,
    steps: u64,
    evaluations: u64,
    /// Whether the current step has been rejected at least once.
    retrying: bool,
    /// Where the current attempt ends.
    attempt_t_new: f64,
}

/// The DOP853 integration of φ'' = −V'(φ) (physics.md §2), or of a driven equation
/// ([`crate::physics::DrivenCoefficients`], §9).
pub type Dop853<F = Coefficients> = Dop853Solver<F, 2>;

impl<F: EquationOfMotion> Dop853Solver<F, 2> {
    /// Starts an integration at time `t0_s` from `y0`.
    pub fn new(
        coefficients: F,
        t0_s: f64,
        y0: State,
        options: AdaptiveOptions,
    ) -> Result<Self, AdaptiveError> {
        Self::start(coefficients, t0_s, [y0.phi_rad, y0.dphi_rad_per_s], options)
    }

    /// The equation being integrated.
    pub fn equation(&self) -> &F {
        &self.system
    }

    /// Current state (φ continuous).
    pub fn state(&self) -> State {
        let [phi, dphi] = self.y_continuous();
        State::new(phi, dphi)
    }

    /// The state at a time within the last step, [previous_t_s, t_s], from the seventh-order
    /// dense output (three extra stages, computed once per step on first use).
    pub fn dense_state(&mut self, t_s: f64) -> State {
        let [phi, dphi] = self.dense_y(t_s);
        State::new(phi, dphi)
    }

    /// Integrates up to exactly `t_s`, returning the state there.
    pub fn advance_to(&mut self, t_s: f64) -> Result<State, AdaptiveError> {
        while self.t < t_s {
            self.step(t_s)?;
        }
        Ok(self.state())
    }
}

impl<S: OdeSystem<N>, const N: usize> Dop853Solver<S, N> {
    /// Starts an integration of `system` at time `t0_s` from `y0` (angles as given).
    pub fn start(
        system: S,
        t0_s: f64,
        y0: [f64; N],
        options: AdaptiveOptions,
    ) -> Result<Self, AdaptiveError> {
        if !(options.rtol >= 1e-14 && options.rtol <= 1e-2) {
            return Err(AdaptiveError::InvalidOptions(
                "rtol must be in [1e-14, 1e-2]",
            ));
        }
        if !(options.atol > 0.0 && options.atol.is_finite()) {
            return Err(AdaptiveError::InvalidOptions("atol must be finite and > 0"));
        }
        if options.max_step_s.is_nan() || options.max_step_s <= 0.0 {
            return Err(AdaptiveError::InvalidOptions("max_step_s must be > 0"));
        }
        let y = y0;
        let mut solver = Self {
            system,
            options,
            t: t0_s,
            y,
            turns: [0.0; N],
            f: [0.0; N],
            h_abs: 0.0,
            t_old: t0_s,
            y_old: y,
            h_previous: 0.0,
            k: [[0.0; N]; 16],
            dense: None,
            steps: 0,
            evaluations: 0,
            retrying: false,
            attempt_t_new: t0_s,
        };
        solver.f = solver.rhs(t0_s, y);
        solver.h_abs = solver.initial_step();
        Ok(solver)
    }

    /// The system being integrated.
    pub fn system(&self) -> &S {
        &self.system
    }

    #[inline]
    fn rhs(&mut self, t_s: f64, y: [f64; N]) -> [f64; N] {
        self.evaluations += 1;
        self.system.rhs(t_s, &y)
    }

    /// The time of stage `s` of the attempt of size `h` from t (the last, FSAL stage at the
    /// attempt's end exactly).
    #[inline]
    fn stage_time(&self, s: usize, h: f64) -> f64 {
        if s == N_STAGES {
            self.attempt_t_new
        } else {
            self.t + C[s] * h
        }
    }

    /// Hairer's starting-step heuristic (as in SciPy's `select_initial_step`).
    fn initial_step(&mut self) -> f64 {
        let opts = self.options;
        let inv_n = 1.0 / N as f64;
        let rms = |a: [f64; N], s: [f64; N]| {
            let mut acc = 0.0;
            for i in 0..N {
                acc += (a[i] / s[i]).powi(2) * inv_n;
            }
            acc.sqrt()
        };
        let sc = self.y.map(|v| opts.atol + v.abs() * opts.rtol);
        let d0 = rms(self.y, sc);
        let d1 = rms(self.f, sc);
        let h0 = if d0 < 1e-5 || d1 < 1e-5 {
            1e-6
        } else {
            0.01 * d0 / d1
        };
        let mut y1 = [0.0; N];
        for i in 0..N {
            y1[i] = self.y[i] + h0 * self.f[i];
        }
        let f1 = self.rhs(self.t + h0, y1);
        let mut df = [0.0; N];
        for i in 0..N {
            df[i] = f1[i] - self.f[i];
        }
        let d2 = rms(df, sc) / h0;
        let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
            (h0 * 1e-3).max(1e-6)
        } else {
            (0.01 / d1.max(d2)).powf(1.0 / 8.0)
        };
        (100.0 * h0).min(h1).min(opts.max_step_s)
    }

    /// Current time [s].
    pub fn t_s(&self) -> f64 {
        self.t
    }

    /// Current state, angles continuous.
    pub fn y_continuous(&self) -> [f64; N] {
        let mut out = self.y;
        for i in 0..N {
            if S::ANGLES[i] {
                out[i] = self.y[i] + TAU * self.turns[i];
            }
        }
        out
    }

    /// Takes whole turns out of the angles (between steps only: the last step's dense output
    /// refers to y_old and y in the same turn frame).
    fn normalise_angle(&mut self) {
        for i in 0..N {
            if S::ANGLES[i] && self.y[i].abs() > PI {
                let k = (self.y[i] / TAU).round();
                self.y[i] -= k * TAU;
                self.turns[i] += k;
            }
        }
    }
    /// Start time of the last accepted step [s].
    pub fn previous_t_s(&self) -> f64 {
        self.t_old
    }
    /// Accepted steps so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }
    /// Right-hand-side evaluations so far.
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// One Runge–Kutta step of size h from (t, y); fills k[0..=12] and returns y_new.
    #[inline]
    fn rk_step(&mut self, h: f64) -> [f64; N] {
        self.k[0] = self.f;
        for s in 1..N_STAGES {
            let dy = self.combination(s, h);
            let t_s = self.stage_time(s, h);
            self.k[s] = self.rhs(t_s, self.shifted(dy));
        }
        let dy = self.combination(N_STAGES, h);
        let y_new = self.shifted(dy);
        let t_new = self.stage_time(N_STAGES, h);
        self.k[N_STAGES] = self.rhs(t_new, y_new);
        y_new
    }

    /// y + dy.
    #[inline]
    fn shifted(&self, dy: [f64; N]) -> [f64; N] {
        let mut out = [0.0; N];
        for i in 0..N {
            out[i] = self.y[i] + dy[i];
        }
        out
    }

    /// h Σ_{j<row} A[row][j] k[j], over the non-zero a_ij only.
    #[inline]
    fn combination(&self, row: usize, h: f64) -> [f64; N] {
        let mut acc = [0.0; N];
        for &j in A_NONZERO[row] {
            let a = A[row][j];
            for i in 0..N {
                acc[i] += a * self.k[j][i];
            }
        }
        acc.map(|v| h * v)
    }

    fn error_norm(&self, h: f64, y_new: [f64; N]) -> f64 {
        let opts = self.options;
        let mut err5_sq = 0.0;
        let mut err3_sq = 0.0;
        for i in 0..N {
            let mut magnitude = self.y[i].abs().max(y_new[i].abs());
            if S::ANGLES[i] {
                // An angle's size for relative control is that of one turn at most, so that
                // a trajectory that has rotated many times is not integrated less accurately
                // than a new one.
                magnitude = magnitude.min(std::f64::consts::PI);
            }
            let scale = opts.atol + magnitude * opts.rtol;
            let mut e5 = 0.0;
            let mut e3 = 0.0;
            for j in E_NONZERO {
                e5 += E5[j] * self.k[j][i];
                e3 += E3[j] * self.k[j][i];
            }
            err5_sq += (e5 / scale).powi(2);
            err3_sq += (e3 / scale).powi(2);
        }
        if err5_sq == 0.0 && err3_sq == 0.0 {
            return 0.0;
        }
        let denom = err5_sq + 0.01 * err3_sq;
        h.abs() * err5_sq / (denom * N as f64).sqrt()
    }

    /// Takes one accepted step forward, never past `t_limit_s` (> t).
    pub fn step(&mut self, t_limit_s: f64) -> Result<(), AdaptiveError> {
        loop {
            let h = self.begin_attempt(t_limit_s)?;
            let y_new = self.rk_step(h);
            if self.end_attempt(h, y_new) {
                return Ok(());
            }
        }
    }

    /// The size of the next attempted step (after a rejection: the reduced one).
    fn begin_attempt(&mut self, t_limit_s: f64) -> Result<f64, AdaptiveError> {
        let t = self.t;
        let min_step = 10.0 * (t.next_up() - t).abs();
        if !self.retrying {
            self.normalise_angle();
            self.h_abs = self.h_abs.min(self.options.max_step_s).max(min_step);
        }
        if self.steps >= self.options.max_steps {
            return Err(AdaptiveError::TooManySteps { t_s: t });
        }
        if self.h_abs < min_step || !self.h_abs.is_finite() {
            return Err(AdaptiveError::StepTooSmall { t_s: t });
        }
        let limit = match self.system.next_breakpoint_s(t) {
            Some(b) if b < t_limit_s => b,
            _ => t_limit_s,
        };
        self.attempt_t_new = (t + self.h_abs).min(limit);
        Ok(self.attempt_t_new - t)
    }

    /// Accepts (returns true) or rejects the attempt of size `h` that gave `y_new`, and
    /// chooses the next step size.
    fn end_attempt(&mut self, h: f64, y_new: [f64; N]) -> bool {
        let err = self.error_norm(h, y_new);
        self.steps += 1;
        if err < 1.0 {
            let mut factor = if err == 0.0 {
                MAX_FACTOR
            } else {
                MAX_FACTOR.min(SAFETY * err.powf(ERROR_EXPONENT))
            };
            if self.retrying {
                factor = factor.min(1.0);
            }
            self.h_abs = h.abs() * factor;
            self.t_old = self.t;
            self.y_old = self.y;
            self.h_previous = h;
            self.t = self.attempt_t_new;
            self.y = y_new;
            self.f = self.k[N_STAGES];
            self.dense = None;
            self.retrying = false;
            true
        } else {
            self.h_abs = h.abs() * MIN_FACTOR.max(SAFETY * err.powf(ERROR_EXPONENT));
            self.retrying = true;
            false
        }
    }

    /// The state (angles continuous) at a time within the last step, [previous_t_s, t_s],
    /// from the seventh-order dense output (three extra stages, computed once per step on
    /// first use).
    pub fn dense_y(&mut self, t_s: f64) -> [f64; N] {
        if t_s == self.t {
            return self.y_continuous();
        }
        let h = self.h_previous;
        if h == 0.0 {
            return self.y_continuous();
        }
        let poly = match self.dense {
            Some(p) => p,
            None => {
                let p = self.dense_polynomial();
                self.dense = Some(p);
                p
            }
        };
        let x = (t_s - self.t_old) / h;
        let mut acc = [0.0; N];
        for (i, f) in poly.iter().rev().enumerate() {
            let w = if i % 2 == 0 { x } else { 1.0 - x };
            for c in 0..N {
                acc[c] = (acc[c] + f[c]) * w;
            }
        }
        let mut out = [0.0; N];
        for c in 0..N {
            out[c] = self.y_old[c] + acc[c];
            if S::ANGLES[c] {
                out[c] += TAU * self.turns[c];
            }
        }
        out
    }

    fn dense_polynomial(&mut self) -> [[f64; N]; 7] {
        let h = self.h_previous;
        for s in (N_STAGES + 1)..16 {
            let mut acc = [0.0; N];
            for j in 0..s {
                for c in 0..N {
                    acc[c] += A[s][j] * self.k[j][c];
                }
            }
            let mut y = [0.0; N];
            for c in 0..N {
                y[c] = self.y_old[c] + h * acc[c];
            }
            self.k[s] = self.rhs(self.t_old + C[s] * h, y);
        }
        let f_old = self.k[0];
        let f_new = self.f;
        let mut out = [[0.0; N]; 7];
        for i in 0..N {
            let delta = self.y[i] - self.y_old[i];
            out[0][i] = delta;
            out[1][i] = h * f_old[i] - delta;
            out[2][i] = 2.0 * delta - h * (f_new[i] + f_old[i]);
            for (row, d) in D.iter().enumerate() {
                let mut acc = 0.0;
                for j in 0..16 {
                    acc += d[j] * self.k[j][i];
                }
                out[3 + row][i] = h * acc;
            }
        }
        out
    }

    /// Takes one step of exactly `h_s` [s] with no error control (for measuring the order of
    /// the underlying eighth-order formula; ordinary use goes through [`Self::step`]).
    pub fn step_fixed(&mut self, h_s: f64) {
        self.normalise_angle();
        self.attempt_t_new = self.t + h_s;
        let y_new = self.rk_step(h_s);
        self.steps += 1;
        self.t_old = self.t;
        self.y_old = self.y;
        self.h_previous = h_s;
        self.t += h_s;
        self.y = y_new;
        self.f = self.k[N_STAGES];
        self.dense = None;
    }

    /// Integrates up to exactly `t_s`, returning the state there (angles continuous).
    pub fn advance_to_y(&mut self, t_s: f64) -> Result<[f64; N], AdaptiveError> {
        while self.t < t_s {
            self.step(t_s)?;
        }
        Ok(self.y_continuous())
    }
}

/// How many integrations [`integrate_many_to`] runs side by side.
const LANES: usize = 4;

/// Integrates many initial conditions to `t_end_s` (same coefficients and options), four at
/// a time in lockstep: their Runge–Kutta stages are computed stage by stage across the four,
/// so that the CPU overlaps their (sequential) force evaluations. Each integration keeps its
/// own step size and error control, and its result is bit-identical to integrating it alone.
/// `out` receives the final states in order.
pub fn integrate_many_to<F: EquationOfMotion>(
    coefficients: F,
    starts: &[State],
    t_end_s: f64,
    options: AdaptiveOptions,
    out: &mut Vec<State>,
) -> Result<(), AdaptiveError> {
    out.clear();
    for group in starts.chunks(LANES) {
        lockstep_group(coefficients, group, t_end_s, options, out)?;
    }
    Ok(())
}

/// [`integrate_many_to`] spread over `threads` OS threads (each running lanes in lockstep);
/// the results are the same numbers in the same order. Native only (wasm has no threads).
#[cfg(not(target_arch = "wasm32"))]
pub fn integrate_many_to_parallel<F: EquationOfMotion + Sync>(
    coefficients: F,
    starts: &[State],
    t_end_s: f64,
    options: AdaptiveOptions,
    threads: usize,
    out: &mut Vec<State>,
) -> Result<(), AdaptiveError> {
    out.clear();
    let threads = threads.clamp(1, starts.len().max(1));
    // Whole groups of LANES per thread, as evenly as possible.
    let per_thread = starts.len().div_ceil(threads).div_ceil(LANES) * LANES;
    let parts = crate::physics::parallel::map_chunks(starts, per_thread, |part| {
        let mut v = Vec::with_capacity(part.len());
        integrate_many_to(coefficients, part, t_end_s, options, &mut v).map(|()| v)
    });
    for part in parts {
        out.extend(part.unwrap_or(Err(AdaptiveError::InvalidOptions(
            "an integration thread panicked",
        )))?);
    }
    Ok(())
}

/// Up to [`LANES`] integrations in lockstep; appends their final states to `out`.
fn lockstep_group<F: EquationOfMotion>(
    coefficients: F,
    group: &[State],
    t_end_s: f64,
    options: AdaptiveOptions,
    out: &mut Vec<State>,
) -> Result<(), AdaptiveError> {
    let mut solvers = Vec::with_capacity(LANES);
    for &y0 in group {
        solvers.push(Dop853::new(coefficients, 0.0, y0, options)?);
    }
    let n = solvers.len();
    loop {
        let mut h = [0.0; LANES];
        let mut active = [false; LANES];
        for (l, s) in solvers.iter_mut().enumerate() {
            if s.t < t_end_s {
                h[l] = s.begin_attempt(t_end_s)?;
                active[l] = true;
            }
        }
        if !active.iter().any(|&a| a) {
            break;
        }
        // Stage by stage across the lanes.
        for (l, s) in solvers.iter_mut().enumerate() {
            if active[l] {
                s.k[0] = s.f;
            }
        }
        for stage in 1..=N_STAGES {
            for (l, s) in solvers.iter_mut().enumerate() {
                if active[l] {
                    let dy = s.combination(stage, h[l]);
                    let y = s.shifted(dy);
                    let t_s = s.stage_time(stage, h[l]);
                    s.k[stage] = s.rhs(t_s, y);
                }
            }
        }
        for l in 0..n {
            if active[l] {
                let s = &mut solvers[l];
                let dy = s.combination(N_STAGES, h[l]);
                let y_new = s.shifted(dy);
                s.end_attempt(h[l], y_new);
            }
        }
    }
    out.extend(solvers.iter().map(Dop853::<F>::state));
    Ok(())
}

/// Samples of an adaptive run at `n_samples` times evenly spaced over [0, t_end] (inclusive),
/// from dense output (the integration itself is not disturbed by the sampling). `out` is
/// cleared first. Returns the solver, e.g. for its step count.
pub fn integrate_samples<F: EquationOfMotion>(
    coefficients: F,
    y0: State,
    t_end_s: f64,
    n_samples: usize,
    options: AdaptiveOptions,
    out: &mut Vec<Sample>,
) -> Result<Dop853<F>, AdaptiveError> {
    out.clear();
    out.reserve(n_samples);
    let mut solver = Dop853::new(coefficients, 0.0, y0, options)?;
    for k in 0..n_samples {
        let t = sample_time(t_end_s, n_samples, k);
        while solver.t_s() < t {
            solver.step(t_end_s)?;
        }
        let state = if k == 0 { y0 } else { solver.dense_state(t) };
        out.push(Sample {
            t_s: t,
            state,
            energy: coefficients.energy_at(t, state),
        });
    }
    Ok(solver)
}

#[cfg(test)]
mod tests {
    use super::super::dop853_tableau::{A, A_NONZERO, C, E_NONZERO, E3, E5};

    /// The sparsity lists name exactly the non-zero coefficients.
    #[test]
    fn sparsity_lists_match_the_tableau() {
        for (i, cols) in A_NONZERO.iter().enumerate() {
            let expected: Vec<usize> = (0..i).filter(|&j| A[i][j] != 0.0).collect();
            assert_eq!(cols.to_vec(), expected, "row {i}");
        }
        let expected: Vec<usize> = (0..13).filter(|&j| E3[j] != 0.0 || E5[j] != 0.0).collect();
        assert_eq!(E_NONZERO.to_vec(), expected);
    }

    /// The tableau is consistent: every row of A sums to its node c_i (to rounding), the
    /// weights b (row 12) sum to 1.
    #[test]
    fn tableau_rows_sum_to_nodes() {
        for (i, row) in A.iter().enumerate() {
            let sum: f64 = row.iter().sum();
            assert!(
                (sum - C[i]).abs() < 1e-13,
                "row {i}: Σa = {sum}, c = {}",
                C[i]
            );
        }
    }
}
