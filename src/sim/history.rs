//! The live trajectories' history and sub-step constants, shared by the driven
//! ([`super::trajectory`]) and the free ([`super::free_trajectory`]) steppers: how often a
//! point is kept, how long, and how often φ is reduced within a tick.

use super::clock::DT_S;

/// History is recorded every this many steps of the sim's clock (10 ms at 1 ms steps).
pub const HISTORY_EVERY_STEPS: u64 = 10;
/// Sub-steps within a tick between reductions of φ to within a turn of 0 (at the tick's
/// sub-step indices 1024, 2048, …; the history points reduce it too). Where a tick takes
/// more sub-steps than this (stiff parameters and a fast rotation), φ would otherwise grow by
/// up to 0.1 rad a sub-step until the next history point, 10⁶ rad and more, and its rounding
/// ulp(φ) would feed the energy a random error every step: at e = 1.33 µm, r = 1 µm,
/// β = 90°, a = 1000 m, ω2 = 10⁴ rad/s, φ' = 6.95e8 rad/s the relative energy error over
/// 10 ticks was 2.5e-6 unreduced against 5.8e-8 reduced. Reducing at fixed indices of the
/// tick keeps the motion independent of how frames split the work; at 1024 sub-steps
/// |φ| < π + 103 rad, whose rounding costs < 1e-10 of the scale over 10⁸ steps.
pub const REDUCE_EVERY_SUBSTEPS: u32 = 1024;
/// Longest history kept [s].
pub const HISTORY_SPAN_S: f64 = 60.0;
pub(super) const HISTORY_CAPACITY: usize =
    (HISTORY_SPAN_S / (DT_S * HISTORY_EVERY_STEPS as f64)) as usize;
