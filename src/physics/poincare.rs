//! The stroboscopic Poincaré section of a periodically driven motion (the modulated support
//! speed of physics.md §9): the state (φ, φ') sampled once per period of the drive,
//! t_k = k · 2π/Ω, k = 1 … K, φ wrapped into [−π, π) (the phase space is a cylinder).
//!
//! Each start is integrated by DOP853 (error control) period by period: every step is taken
//! towards the next sample time t_k and the last one lands on it exactly, so sample k is the
//! integrator's own state there (no interpolation), and the steps up to t_k depend on nothing
//! after it: the k-th point is the same whatever the number of periods asked for, and
//! whatever how a caller splits the run into pieces ([`SectionRun::advance`]): a section
//! computed in slices over many frames is the one computed at once.

use std::f64::consts::{PI, TAU};

use super::integrators::{AdaptiveError, AdaptiveOptions, Dop853, EquationOfMotion};
use super::{State, wrap_angle};

/// The stroboscopic section of one start, being computed.
#[derive(Clone, Debug)]
pub struct SectionRun<F> {
    solver: Dop853<F>,
    period_s: f64,
    periods: u64,
    /// The next period to sample (1 … periods; periods + 1 when complete).
    next: u64,
}

impl<F: EquationOfMotion> SectionRun<F> {
    /// The section of `start` (at t = 0) over `periods` periods of `period_s` [s] (> 0,
    /// finite); nothing integrated yet.
    pub fn new(
        equation: F,
        start: State,
        period_s: f64,
        periods: u64,
        options: AdaptiveOptions,
    ) -> Result<Self, AdaptiveError> {
        if !(period_s > 0.0 && period_s.is_finite()) {
            return Err(AdaptiveError::InvalidOptions(
                "the period must be finite and > 0",
            ));
        }
        Ok(Self {
            solver: Dop853::new(equation, 0.0, start, options)?,
            period_s,
            periods,
            next: 1,
        })
    }

    /// The time of sample k: k · period [s].
    fn sample_time_s(&self, k: u64) -> f64 {
        k as f64 * self.period_s
    }

    /// Takes up to `max_steps` integrator steps (at least one where any is left), appending
    /// every sample reached to `out` (φ wrapped); returns the steps taken.
    pub fn advance(&mut self, max_steps: u64, out: &mut Vec<State>) -> Result<u64, AdaptiveError> {
        let mut taken = 0;
        while self.next <= self.periods {
            let t_k = self.sample_time_s(self.next);
            if self.solver.t_s() >= t_k {
                // Stepped towards t_k, the last step ended on it exactly: the state itself.
                let y = self.solver.dense_state(t_k);
                out.push(State::new(wrap_angle(y.phi_rad), y.dphi_rad_per_s));
                self.next += 1;
                continue;
            }
            if taken >= max_steps.max(1) {
                break;
            }
            // Never past the next sample: what follows t_k cannot change the steps before it.
            self.solver.step(t_k)?;
            taken += 1;
        }
        Ok(taken)
    }

    /// Whether every period is sampled.
    pub fn is_complete(&self) -> bool {
        self.next > self.periods
    }

    /// Periods sampled so far.
    pub fn periods_done(&self) -> u64 {
        self.next - 1
    }

    /// Integrator steps taken so far.
    pub fn steps(&self) -> u64 {
        self.solver.steps()
    }
}

/// The stroboscopic section of one start: the states at t_k = k · `period_s`, k = 1 …
/// `periods`, φ wrapped into [−π, π), appended to `out`.
pub fn stroboscopic_section<F: EquationOfMotion>(
    equation: F,
    start: State,
    period_s: f64,
    periods: u64,
    options: AdaptiveOptions,
    out: &mut Vec<State>,
) -> Result<(), AdaptiveError> {
    let mut run = SectionRun::new(equation, start, period_s, periods, options)?;
    while !run.is_complete() {
        run.advance(u64::MAX, out)?;
    }
    Ok(())
}

/// The starts of a section of `n` orbits: φ' = 0, φ_i = −π + 2π (i + ½)/n, i = 0 … n − 1.
/// Every libration crosses φ' = 0, so these cover every energy from the bottom of the wells
/// to the top of the potential, across the separatrices; for even n none falls on 0 or ±π
/// (equilibria of the symmetric portraits), and they are mirror-symmetric: φ_{n−1−i} = −φ_i exactly.
pub fn section_starts(n: usize) -> Vec<State> {
    let phi = |i: usize| -PI + TAU * (i as f64 + 0.5) / n as f64;
    (0..n)
        .map(|i| {
            // The upper half as the mirror image of the lower, exactly.
            let phi_rad = if 2 * i + 1 > n {
                -phi(n - 1 - i)
            } else {
                phi(i)
            };
            State::new(phi_rad, 0.0)
        })
        .collect()
}
