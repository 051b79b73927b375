//! The step of the fixed-step integrators, for every motion of the support: one rule,
//! [`substeps_for_rate`] (h ω ≤ [`ACCURATE_H_OMEGA`] in equal sub-steps of a tick), with ω
//! from the coefficients and the orbit at constant speed, from the whole programme under one,
//! from the reduced system for the free support (`physics::motion::Motion::substeps_per_tick`
//! picks the motion's).
//!
//! The force-gradient scheme ([`super::ForceGradient4`]) applied to a harmonic oscillator of
//! frequency ω is stable for h ω < 2√3 (the trace of its one-step matrix reaches −2 there; a
//! test computes it) and its energy error is O((h ω)⁴). Here ω is the fastest
//! small-oscillation frequency the potential can have: ω² bounds |V''(φ)| over the circle,
//! |V''| ≤ √(k_g² + k_a²) + |k_c|. A fast rotation sees the force change at the rate it
//! turns, so the step also respects the trajectory's top speed where that is faster.
//!
//! The live simulation advances in ticks of 1 ms and takes a whole number of equal sub-steps
//! per tick, so a trajectory stays the same at any frame rate and playback rate.

use crate::physics::{Coefficients, DrivenCoefficients, State};

/// The linear stability limit of the force-gradient scheme: stable for h ω < 2√3.
pub const STABILITY_H_OMEGA: f64 = 3.464_101_615_137_754_6;

/// The largest h ω an explicit step may have. The scheme is linearly stable up to 2√3, but on
/// the nonlinear motion its energy error grows fast beyond h ω ≈ 1: measured over every kind
/// of orbit of the presets and of the stiff edge (ω2 = 10⁴ rad/s, β = 90°), the worst
/// |ΔE| / (|k_g| + |k_c| + |k_a|) over 100 periods is 1.4e-2 at h ω = 1, 7.7e-2 at 1.3 and 3.5
/// at 1.7. So a step is accepted up to h ω = 1, where the motion is still the right one.
pub const ACCEPTED_H_OMEGA: f64 = 1.0;

/// The h ω (ω the larger of √max|V''| and the orbit's top speed) at which the relative energy
/// error |ΔE| / (|k_g| + |k_c| + |k_a|) stays ≤ [`ENERGY_ERROR_GOAL`] over every kind of orbit.
/// Measured as above: worst 1.9e-8 at 0.05, 3.0e-7 at 0.1, 4.9e-6 at 0.2 (the error is
/// O((h ω)⁴)); 0.1 keeps a factor 3 below the goal. A rotation faster than √max|V''| sees V's
/// harmonics at |φ'| and, from k_c's sin 2φ, at 2|φ'|; measured at this rule's step over
/// rotations up to 100 √max|V''| and every shape of V, the error levels off at 2.8e-7 where
/// k_c dominates (7e-8 where k_a does): the top speed itself, not twice it, keeps the goal.
/// Over 2000 cases of the property test's generator (the whole allowed range) the worst is
/// 2.8e-7. (This needs φ kept within a few hundred radians, as the live simulation and the
/// CLI keep it, reducing it every 1024 sub-steps: at 10⁶ rad its rounding alone costs 2.5e-6.)
/// `tests/step_size.rs` checks the goal over the whole allowed range.
pub const ACCURATE_H_OMEGA: f64 = 0.1;

/// The relative energy error the chosen step keeps to.
pub const ENERGY_ERROR_GOAL: f64 = 1e-6;

/// ω² bounding |V''(φ)| over the circle [1/s²]: √(k_g² + k_a²) + |k_c|.
pub fn stiffness_bound(c: &Coefficients) -> f64 {
    c.k_g.hypot(c.k_a) + c.k_c.abs()
}

/// The number of equal sub-steps per tick of `tick_s` seconds that keeps the relative energy
/// error within [`ENERGY_ERROR_GOAL`] for these coefficients and for speeds up to
/// `top_speed_rad_per_s` (|φ'| a trajectory reaches; 0 to ignore), at least 1.
pub fn substeps_per_tick(c: &Coefficients, top_speed_rad_per_s: f64, tick_s: f64) -> u32 {
    substeps_for_rate(
        stiffness_bound(c).sqrt().max(top_speed_rad_per_s.abs()),
        tick_s,
    )
}

/// The rule every motion's step follows: the equal sub-steps per tick of `tick_s` seconds
/// that resolve the rate `omega_rad_per_s` with h ω ≤ [`ACCURATE_H_OMEGA`], at least 1. Each
/// motion gives its own ω: [`substeps_per_tick`] (constant speed), [`driven_rate_rad_per_s`]
/// (a programme), `gauss4::free_substeps_per_tick` (the free support).
pub fn substeps_for_rate(omega_rad_per_s: f64, tick_s: f64) -> u32 {
    let n = (tick_s * omega_rad_per_s / ACCURATE_H_OMEGA).ceil();
    if n.is_finite() && n >= 1.0 {
        // A valid parameter set has ω < 1e5 rad/s (a test checks the whole range), so this
        // stays far below u32::MAX; speeds beyond that are clamped.
        n.min(f64::from(u32::MAX)) as u32
    } else {
        1
    }
}

/// The largest explicit step [s] accepted for these coefficients (h ω ≤ [`ACCEPTED_H_OMEGA`],
/// ω = √max|V''|);
/// `None` where V is constant (any step is exact then).
pub fn largest_accepted_step_s(c: &Coefficients) -> Option<f64> {
    largest_accepted_step_at_rate_s(stiffness_bound(c).sqrt())
}

/// The largest explicit step [s] that resolves the rate `omega_rad_per_s` (h ω ≤
/// [`ACCEPTED_H_OMEGA`]); `None` where the rate vanishes.
fn largest_accepted_step_at_rate_s(omega_rad_per_s: f64) -> Option<f64> {
    (omega_rad_per_s > 0.0).then(|| ACCEPTED_H_OMEGA / omega_rad_per_s)
}

/// The top speed |φ'| [rad/s] on the orbit of energy `energy`
/// ([`Coefficients::top_speed_bound`]).
pub fn top_speed_bound(c: &Coefficients, energy: f64) -> f64 {
    c.top_speed_bound(energy)
}

/// The sub-steps per tick for the orbit through `y0`: [`substeps_per_tick`] with the orbit's
/// top speed bounded from its energy. The live simulation and `gyrorotor simulate` (without
/// `--dt`) both take their step from here.
pub fn substeps_for_orbit(c: &Coefficients, y0: State, tick_s: f64) -> u32 {
    substeps_per_tick(c, top_speed_bound(c, c.energy(y0)), tick_s)
}

/// The rate [rad/s] a fixed step must resolve under a programmed speed: the largest of
/// √(the stiffness bound over the whole programme, Euler term included), the orbit's speed
/// scale ([`DrivenCoefficients::top_speed_scale`]) and the programme's own rate (Ω, or π/T
/// for a ramp).
pub fn driven_rate_rad_per_s(d: &DrivenCoefficients, y0: State) -> f64 {
    d.stiffness_bound()
        .sqrt()
        .max(d.top_speed_scale(y0))
        .max(d.drive().time_rate_rad_per_s())
}

/// The sub-steps per tick of `tick_s` for the orbit through `y0` under a programmed speed:
/// h ω ≤ [`ACCURATE_H_OMEGA`] with ω from [`driven_rate_rad_per_s`], at least 1. (The energy
/// is not conserved here, so there is no energy goal to keep; the same h ω keeps the error
/// of the autonomous parts as small as it is at constant speed.) For the constant programme
/// this is [`substeps_for_orbit`].
pub fn substeps_for_driven_orbit(d: &DrivenCoefficients, y0: State, tick_s: f64) -> u32 {
    if d.drive().is_constant() {
        return substeps_for_orbit(&d.coefficients_at(0.0), y0, tick_s);
    }
    substeps_for_rate(driven_rate_rad_per_s(d, y0), tick_s)
}

/// The largest explicit step [s] accepted under a programmed speed: h ω ≤
/// [`ACCEPTED_H_OMEGA`] with ω the larger of √(stiffness bound over the programme) and the
/// programme's rate; `None` where both vanish.
pub fn largest_accepted_driven_step_s(d: &DrivenCoefficients) -> Option<f64> {
    largest_accepted_step_at_rate_s(
        d.stiffness_bound()
            .sqrt()
            .max(d.drive().time_rate_rad_per_s()),
    )
}
