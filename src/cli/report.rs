//! What several subcommands share to report their results: the JSON text, the fixed step of
//! a symplectic run and its bounds, the divergence check. A leaf of the command line below
//! the subcommands (`output` dispatches to them; they report through here).

use serde::Serialize;

use super::UsageError;
use super::parse::MAX_SYMPLECTIC_STEPS;
use crate::physics::State;
use crate::physics::fields::Typed;
use crate::physics::integrators::{Sample, step_size};
use crate::physics::motion::{Motion, MotionKind};
use crate::sim::DT_S as LIVE_TICK_S;

/// The JSON text of `value`, pretty-printed with a final newline.
pub(super) fn json(value: &impl Serialize) -> Result<String, UsageError> {
    let mut text = serde_json::to_string_pretty(value).map_err(UsageError::unformattable)?;
    text.push('\n');
    Ok(text)
}

/// The fixed step of a symplectic run under `motion` from the disc's `y0`, for every motion:
/// `dt` (`--dt`, as typed) where given, refused beyond the largest step the motion accepts
/// (h ω ≤ 1 for the driven support, `Motion::largest_accepted_step_s`; the free support's
/// implicit scheme has no such bound), else the live simulation's: 1 ms split into the equal
/// sub-steps of `Motion::substeps_per_tick` for this orbit.
pub(super) fn fixed_step_s(
    motion: &Motion,
    y0: State,
    dt: Option<&Typed>,
) -> Result<f64, UsageError> {
    let Some(given) = dt else {
        let n = motion.substeps_per_tick(y0, LIVE_TICK_S);
        return Ok(LIVE_TICK_S / f64::from(n));
    };
    let dt = given.value;
    let too_large = |why: String| Err(UsageError::invalid_value("--dt <S>", &given.text, &why));
    match (motion.largest_accepted_step_s(), motion.kind()) {
        (Some(largest), MotionKind::Constant(c)) if dt > largest => too_large(format!(
            "too large for these parameters (h·ω = {:.3}, ω = √max|V''| = {:.6e} rad/s; beyond h·ω = 1 the energy error exceeds 1 % and the motion becomes wrong); the largest step accepted here is {largest:.6e} s",
            dt * step_size::stiffness_bound(c).sqrt(),
            step_size::stiffness_bound(c).sqrt(),
        )),
        (Some(largest), _) if dt > largest => too_large(format!(
            "too large for these parameters and this drive (h·ω = {:.3}; ω from the stiffness over the whole programme and the programme's rate); the largest step accepted here is {largest:.6e} s",
            dt * 1.0 / largest
        )),
        _ => Ok(dt),
    }
}

/// Where a symplectic step came from: `--dt` as given, or chosen by the program (1 ms split
/// into sub-steps) for a reason named in the error message.
#[derive(Clone, Copy, Debug)]
pub(super) enum StepChoice<'a> {
    /// `--dt` was given.
    Given,
    /// Chosen; the text says what made it this small ("the stiffness of these parameters").
    Chosen(&'a str),
}

/// A fixed-step run of `t_end / dt` steps, at most [`MAX_SYMPLECTIC_STEPS`]; the error names
/// the flag the user gave that is at fault: `--dt` where given (with the smallest step
/// accepted for this `--t-end`), else `--t-end` (with the longest run accepted at the step
/// chosen, and what made that step small).
pub(super) fn check_symplectic_steps(
    t_end_s: f64,
    dt_s: f64,
    choice: StepChoice<'_>,
) -> Result<(), UsageError> {
    let steps = t_end_s / dt_s;
    if steps <= MAX_SYMPLECTIC_STEPS {
        return Ok(());
    }
    Err(UsageError(match choice {
        StepChoice::Given => format!(
            "error: invalid value '{dt_s}' for '--dt <S>': t-end / dt = {steps:e} steps; at most {MAX_SYMPLECTIC_STEPS:e} allowed, so with '--t-end {t_end_s}' the step must be at least {:e} s (or lower --t-end, or use '--method adaptive')",
            t_end_s / MAX_SYMPLECTIC_STEPS
        ),
        StepChoice::Chosen(why) => format!(
            "error: invalid value '{t_end_s}' for '--t-end <S>': the symplectic step chosen here is {dt_s:e} s ({why}), so t-end / step = {steps:e} steps; at most {MAX_SYMPLECTIC_STEPS:e} allowed: '--t-end' at most {:e} s here (or use '--method adaptive')",
            MAX_SYMPLECTIC_STEPS * dt_s
        ),
    }))
}

/// Every sample finite, else the time where the fixed-step integration diverged.
pub(super) fn check_finite(samples: &[Sample]) -> Result<(), UsageError> {
    if let Some(bad) = samples.iter().find(|s| {
        !(s.state.phi_rad.is_finite() && s.state.dphi_rad_per_s.is_finite() && s.energy.is_finite())
    }) {
        return Err(UsageError::diverged(bad.t_s));
    }
    Ok(())
}
