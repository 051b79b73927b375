//! What a run of an integrator reports: a [`Sample`] (t, (φ, φ'), E) and the evenly spaced
//! sample times every integrator shares ([`sample_time`]). A leaf: the integrators import
//! it, it imports none of them.

use crate::physics::State;

/// One output sample of a trajectory.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Sample {
    /// Time t [s].
    pub t_s: f64,
    /// State (φ, φ') at t; φ is continuous (not wrapped).
    pub state: State,
    /// Energy E at t [1/s²].
    pub energy: f64,
}

/// The k-th of n ≥ 2 sample times evenly spaced over [0, t_end], the last exactly t_end
/// (n = 1 gives t = 0 only).
pub fn sample_time(t_end_s: f64, n_samples: usize, k: usize) -> f64 {
    if n_samples <= 1 {
        0.0
    } else if k + 1 == n_samples {
        t_end_s
    } else {
        t_end_s * k as f64 / (n_samples - 1) as f64
    }
}
