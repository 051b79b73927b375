//! The driven support's fixed-step symplectic integrator with time, for a time-dependent
//! force φ'' = −∂U(φ, t)/∂φ (a programmed ω2(t), physics.md §9): Chin's force-gradient
//! scheme 4A ([`super::ForceGradient4`]) in the extended phase space (φ, t; p, p_t),
//! H = p²/2 + p_t + U(φ, t).
//!
//! The split H = A + B with A = p²/2 + p_t (drift: φ += h p and t += h) and B = U(φ, t)
//! (kick: p −= h ∂U/∂φ at fixed φ and t) has exact flows, and the force-gradient term
//! [B, [A, B]] = −|∂U/∂φ|² involves no time derivative (p_t enters A linearly), so the
//! scheme is Chin's 4A unchanged, with the kicks' forces taken at the times the drifts have
//! reached: t, t + h/2, t + h. It keeps fourth order (measured in `tests/drive.rs`) and is
//! symplectic in the extended space. First same as last: two force evaluations a step.
//!
//! Where a step would cross a breakpoint of the force (the end of a ramp, where ω2'' jumps
//! and so ∂f/∂t does), it is taken as two steps meeting there: crossing the kink would cost
//! one local error of O(h²) and leave the scheme second order.
//!
//! Time is the step's index times the step (never a running sum), so a trajectory is the
//! same however its steps are grouped into frames. The live constant speed steps with the
//! autonomous [`super::ForceGradient4`] (not slowed by the time argument), to the bit the
//! same steps as this scheme's under a constant [`EquationOfMotion`]; the sampled runs of
//! `gyrorotor simulate --method symplectic` take this scheme for every motion of the driven
//! support: [`integrate_symplectic_samples`] at constant speed,
//! [`integrate_driven_symplectic_samples`] under any [`EquationOfMotion`].

use crate::physics::{Coefficients, State};

use super::equation::EquationOfMotion;
use super::sample::{Sample, sample_time};
use super::symplectic::StateWithForce;

/// Chin's force-gradient 4A for a time-dependent force, with a fixed step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrivenForceGradient4<F> {
    /// The equation of motion.
    pub equation: F,
    /// Fixed step dt [s] (> 0).
    pub dt_s: f64,
}

impl<F: EquationOfMotion> DrivenForceGradient4<F> {
    /// An integrator with step `dt_s` [s].
    pub fn new(equation: F, dt_s: f64) -> Self {
        Self { equation, dt_s }
    }

    /// Attaches the force at time `t_s` to a state (once, at the start of a run).
    #[inline]
    pub fn prepare(&self, t_s: f64, y: State) -> StateWithForce {
        StateWithForce {
            state: y,
            acceleration: self.equation.acceleration_at(t_s, y.phi_rad),
        }
    }

    /// Step number `k` (from k dt to (k + 1) dt), the state carrying the force at k dt.
    #[inline]
    pub fn step(&self, k: u64, y: StateWithForce) -> StateWithForce {
        let (t0_s, t1_s) = (k as f64 * self.dt_s, (k + 1) as f64 * self.dt_s);
        match self.equation.next_breakpoint_s(t0_s) {
            Some(b) if b < t1_s => self.split_step(t0_s, b, t1_s, y),
            // The step is dt itself (t1 − t0 may differ from it in the last bit): under a
            // constant speed this is `ForceGradient4::step` to the bit.
            _ => self.plain_step(t0_s, t1_s, self.dt_s, y),
        }
    }

    /// One step from `t0_s` to `t1_s` (> t0), split at a breakpoint of the force between.
    #[inline]
    pub fn step_span(&self, t0_s: f64, t1_s: f64, y: StateWithForce) -> StateWithForce {
        match self.equation.next_breakpoint_s(t0_s) {
            Some(b) if b < t1_s => self.split_step(t0_s, b, t1_s, y),
            _ => self.plain_step(t0_s, t1_s, t1_s - t0_s, y),
        }
    }

    /// Two steps, t0 → b → t1.
    #[inline]
    fn split_step(&self, t0_s: f64, b_s: f64, t1_s: f64, y: StateWithForce) -> StateWithForce {
        let mid = self.plain_step(t0_s, b_s, b_s - t0_s, y);
        self.plain_step(b_s, t1_s, t1_s - b_s, mid)
    }

    /// Chin's 4A from t0 to t1: kick h/6 f(t0), drift h/2, kick 2h/3 f̃(t0 + h/2), drift h/2,
    /// kick h/6 f(t1), f̃ = f (1 − h² U''/24), h = `h_s` (t1 − t0 up to rounding).
    #[inline]
    fn plain_step(&self, t0_s: f64, t1_s: f64, h_s: f64, y: StateWithForce) -> StateWithForce {
        let h = h_s;
        let mut phi = y.state.phi_rad;
        let mut p = y.state.dphi_rad_per_s;
        p += (h / 6.0) * y.acceleration;
        phi += 0.5 * h * p;
        let (f, v2) = self
            .equation
            .acceleration_and_stiffness_at(t0_s + 0.5 * h, phi);
        let (a, b) = (2.0 * h / 3.0, h * h * h / 36.0);
        p += a * f - (b * f) * v2;
        phi += 0.5 * h * p;
        let f_end = self.equation.acceleration_at(t1_s, phi);
        p += (h / 6.0) * f_end;
        StateWithForce {
            state: State::new(phi, p),
            acceleration: f_end,
        }
    }
}

/// Samples of a symplectic run (the force-gradient integrator) at `n_samples` times evenly
/// spaced over [0, t_end] (inclusive).
///
/// Steps are of size dt; a sample time that falls between steps is reached by one final
/// shortened step from the last full step before it (so the main run is never perturbed).
/// Whole turns are taken out of φ as it goes (φ is reported continuous), so that a long
/// rotation is integrated as accurately as a fresh one. `out` is cleared first.
///
/// This is [`integrate_driven_symplectic_samples`] of the constant speed: its steps
/// are [`ForceGradient4`]'s to the bit there.
pub fn integrate_symplectic_samples(
    coefficients: Coefficients,
    y0: State,
    t_end_s: f64,
    n_samples: usize,
    dt_s: f64,
    out: &mut Vec<Sample>,
) {
    integrate_driven_symplectic_samples(coefficients, y0, t_end_s, n_samples, dt_s, out);
}

/// Samples of a fixed-step run of [`DrivenForceGradient4`] at `n_samples` times evenly
/// spaced over [0, t_end] (inclusive), as [`super::integrate_symplectic_samples`] does for the
/// constant speed: whole steps k dt, a sample between steps reached by one shortened step
/// from the last whole one (the run itself is not perturbed), whole turns taken out of φ as
/// it goes (φ is reported continuous). The energy is E(t) of the instantaneous potential.
/// `out` is cleared first.
pub fn integrate_driven_symplectic_samples<F: EquationOfMotion>(
    equation: F,
    y0: State,
    t_end_s: f64,
    n_samples: usize,
    dt_s: f64,
    out: &mut Vec<Sample>,
) {
    use std::f64::consts::{PI, TAU};
    out.clear();
    out.reserve(n_samples);
    let integrator = DrivenForceGradient4::new(equation, dt_s);
    let turns0 = (y0.phi_rad / TAU).round();
    let mut turns = turns0;
    let mut y = integrator.prepare(
        0.0,
        State::new(y0.phi_rad - turns0 * TAU, y0.dphi_rad_per_s),
    );
    let mut steps_done: u64 = 0;
    for k in 0..n_samples {
        let t = sample_time(t_end_s, n_samples, k);
        let whole = (t / dt_s).floor() as u64;
        while steps_done < whole {
            let chunk = (whole - steps_done).min(1024);
            for _ in 0..chunk {
                y = integrator.step(steps_done, y);
                steps_done += 1;
            }
            if y.state.phi_rad.abs() > PI {
                let shift = (y.state.phi_rad / TAU).round();
                y.state.phi_rad -= shift * TAU;
                turns += shift;
            }
        }
        let t_whole = steps_done as f64 * dt_s;
        let at = if t > t_whole {
            integrator.step_span(t_whole, t, y).state
        } else {
            y.state
        };
        let continuous = if k == 0 {
            y0
        } else {
            State::new(at.phi_rad + turns * TAU, at.dphi_rad_per_s)
        };
        out.push(Sample {
            t_s: t,
            state: continuous,
            energy: equation.energy_at(t, at),
        });
    }
}
