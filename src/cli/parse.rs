//! The command line's shared readers and limits: whole numbers and counts as programs print
//! them, a parameter to sweep, a sweep's ends, a parameter's flag, and the bounds of
//! `simulate` and the long commands. A leaf of the command line: every subcommand's module
//! reads through it, and it reads none of them.

use crate::physics::fields::Typed;
use crate::physics::{ParamField, parse_finite};

/// Most samples `simulate` prints.
pub const MAX_SAMPLES: u64 = 1_000_000;
/// The adaptive method's tolerance where `--tol` is not given (constant drive).
pub const DEFAULT_TOL: f64 = 1e-10;
/// The adaptive method's tolerance where `--tol` is not given, under a programmed drive.
pub const DEFAULT_DRIVEN_TOL: f64 = 1e-12;
/// Longest simulated time [s].
pub const MAX_T_END_S: f64 = 1.0e5;
/// Most fixed steps a symplectic run may take.
pub const MAX_SYMPLECTIC_STEPS: f64 = 1.0e9;

/// A whole number in [min, max], written as programs print numbers: `1000`, `1e3`, `1E+3`,
/// `1000.0` (a float that is whole).
pub(super) fn parse_whole(s: &str, min: u64, max: u64, unit: &str) -> Result<u64, String> {
    let unit = if unit.is_empty() {
        String::new()
    } else {
        format!(" {unit}")
    };
    let what = format!("allowed range is whole numbers in [{min}, {max}]{unit}");
    let v = parse_finite(s, &what).map_err(|_| format!("not a whole number; {what}"))?;
    if v.fract() != 0.0 {
        return Err(format!("not a whole number; {what}"));
    }
    if v < min as f64 || v > max as f64 {
        return Err(format!("out of range; {what}"));
    }
    // Whole and within [min, max] ⊂ [0, 2^53]: exact.
    Ok(v as u64)
}
/// A parameter that enters the motion, by its link name (`e`, `r`, `beta_deg`, `a`, `omega2`,
/// `g`): what `bifurcation` and `atlas` sweep.
/// A theme's name (dark, light, projector).
pub(super) fn parse_theme(s: &str) -> Result<crate::plots::Theme, String> {
    crate::plots::Theme::parse(s)
}

pub(super) fn parse_motion_param(s: &str) -> Result<ParamField, String> {
    ParamField::from_name(s.trim())
        .filter(|f| ParamField::MOTION.contains(f))
        .ok_or_else(|| {
            let names = ParamField::MOTION.map(ParamField::name).join(", ");
            format!("unknown parameter; allowed: {names}")
        })
}

/// A number of samples in [2, max] (counts as programs print them: `400`, `4e2`).
pub(super) fn parse_count(s: &str, max: u64) -> Result<u64, String> {
    parse_whole(s, 2, max, "")
}

/// Any finite number (a sweep's end, checked against its parameter's range afterwards).
pub(super) fn parse_any_finite(s: &str) -> Result<Typed, String> {
    parse_finite(s, "a finite number is allowed").map(|value| Typed {
        value,
        text: s.to_owned(),
    })
}

/// The command-line flag that sets a parameter field.
pub fn flag_of(field: ParamField, beta_in_degrees: bool) -> &'static str {
    match field {
        ParamField::E => "--e",
        ParamField::R => "--r",
        ParamField::Beta if beta_in_degrees => "--beta-deg",
        ParamField::Beta => "--beta-rad",
        ParamField::A => "--a",
        ParamField::Omega2 => "--omega2",
        ParamField::G => "--g",
        ParamField::M => "--m",
        ParamField::X0 => "--x0",
    }
}

/// A sweep's ends, each in its parameter's range and in order, `from` < `to`, else the one
/// wording every sweep (`bifurcation`'s `--from`/`--to`, `atlas`' `--x-from`/`--x-to` and
/// `--y-from`/`--y-to`) refuses it with, quoting the ends as typed:
/// "invalid value 'FROM' for 'FROM_FLAG': out of range for {what}; allowed range is …" or
/// "invalid value 'TO' for 'TO_FLAG <V>': must be greater than FROM_FLAG (FROM)"
/// (`range_flags` as the first names them, `[from_flag, to_flag]` as the second).
pub(super) fn check_sweep(
    field: ParamField,
    what: &str,
    range_flags: [&str; 2],
    [from_flag, to_flag]: [&str; 2],
    [from, to]: [&Typed; 2],
) -> Result<(), super::UsageError> {
    for (flag, v) in range_flags.into_iter().zip([from, to]) {
        if field.validate(v.value).is_err() {
            return Err(super::UsageError::invalid_value(
                flag,
                &v.text,
                &format!("out of range for {what}; {}", field.allowed()),
            ));
        }
    }
    if from.value < to.value {
        return Ok(());
    }
    Err(super::UsageError::invalid_value(
        to_flag,
        &to.text,
        &format!("must be greater than {from_flag} ({from})"),
    ))
}

/// A whole number in [min, max] (as [`parse_count`] reads them, any lower bound).
pub(super) fn parse_whole_in(s: &str, min: u64, max: u64) -> Result<u64, String> {
    parse_whole(s, min, max, "")
}
