//! Fourth-order explicit symplectic integrator (Yoshida 1990: the triple-jump composition of
//! the leapfrog), for the separable Hamiltonian H = p²/2 + V(φ), p = φ'.
//!
//! Each step is drift–kick–drift–kick–drift–kick–drift: three force evaluations (one
//! `sin_cos` each), no allocation. Being symplectic, its energy error stays bounded (it
//! oscillates, with no secular growth) over arbitrarily long runs; the error is O(dt⁴).

use crate::physics::{Coefficients, State};

use super::adaptive::Sample;

/// Yoshida's fourth-order composition weights: w1 = 1/(2 − ∛2), w0 = −∛2/(2 − ∛2).
const W1: f64 = 1.351_207_191_959_657_8;
const W0: f64 = -1.702_414_383_919_315_3;
/// Drift weights c1 = c4 = w1/2, c2 = c3 = (w0 + w1)/2.
const C1: f64 = 0.5 * W1;
const C2: f64 = 0.5 * (W0 + W1);
/// Kick weights d1 = d3 = w1, d2 = w0.
const D1: f64 = W1;
const D2: f64 = W0;

/// The fourth-order symplectic integrator with a fixed step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Yoshida4 {
    /// Coefficients of the equation of motion.
    pub coefficients: Coefficients,
    /// Fixed step dt [s] (> 0).
    pub dt_s: f64,
}

impl Yoshida4 {
    /// An integrator with step `dt_s` [s].
    pub fn new(coefficients: Coefficients, dt_s: f64) -> Self {
        Self { coefficients, dt_s }
    }

    /// Advances the state by one step dt.
    #[inline]
    pub fn step(&self, y: State) -> State {
        let h = self.dt_s;
        let c = &self.coefficients;
        let mut phi = y.phi_rad;
        let mut p = y.dphi_rad_per_s;
        phi += C1 * h * p;
        p += D1 * h * c.acceleration(phi);
        phi += C2 * h * p;
        p += D2 * h * c.acceleration(phi);
        phi += C2 * h * p;
        p += D1 * h * c.acceleration(phi);
        phi += C1 * h * p;
        State::new(phi, p)
    }

    /// Advances the state by `n` steps.
    #[inline]
    pub fn steps(&self, mut y: State, n: u64) -> State {
        for _ in 0..n {
            y = self.step(y);
        }
        y
    }
}

/// Samples of a symplectic run at `n_samples` times evenly spaced over [0, t_end] (inclusive).
///
/// Steps are of size dt; a sample time that falls between steps is reached by one final
/// shortened step from the last full step before it (so samples are exact step results of the
/// same scheme and the main run is never perturbed). `out` is cleared first.
pub fn integrate_symplectic_samples(
    coefficients: Coefficients,
    y0: State,
    t_end_s: f64,
    n_samples: usize,
    dt_s: f64,
    out: &mut Vec<Sample>,
) {
    out.clear();
    out.reserve(n_samples);
    let integrator = Yoshida4::new(coefficients, dt_s);
    let mut y = y0;
    let mut steps_done: u64 = 0;
    for k in 0..n_samples {
        let t = sample_time(t_end_s, n_samples, k);
        // Whole steps up to t, then a partial step to land on t exactly.
        let whole = (t / dt_s).floor() as u64;
        if whole > steps_done {
            y = integrator.steps(y, whole - steps_done);
            steps_done = whole;
        }
        let rest = t - steps_done as f64 * dt_s;
        let at = if rest > 0.0 {
            Yoshida4::new(coefficients, rest).step(y)
        } else {
            y
        };
        out.push(Sample {
            t_s: t,
            state: at,
            energy: coefficients.energy(at),
        });
    }
}

/// The k-th of n ≥ 2 sample times evenly spaced over [0, t_end], the last exactly t_end
/// (n = 1 gives t = 0 only).
pub(crate) fn sample_time(t_end_s: f64, n_samples: usize, k: usize) -> f64 {
    if n_samples <= 1 {
        0.0
    } else if k + 1 == n_samples {
        t_end_s
    } else {
        t_end_s * k as f64 / (n_samples - 1) as f64
    }
}
