//! `bifurcation`: the equilibria against one motion parameter, and every value where their
//! number changes (folds and pitchforks, located exactly; physics::transitions).

use clap::Args;
use serde::Serialize;

use super::UsageError;
use super::parse::{parse_any_finite, parse_count, parse_motion_param};
use crate::physics::fields::Typed;
use crate::physics::{EquilibriumKind, ParamField, ParamSweep, Params, SweepError, TransitionKind};

/// Most values `bifurcation` samples.
pub const MAX_BIFURCATION_SAMPLES: u64 = 100_000;

/// `bifurcation`'s arguments.
#[derive(Debug, Args)]
pub struct BifurcationArgs {
    /// Parameter to sweep: e, r, beta_deg, a, omega2 or g (in its flag's unit; the other
    /// parameters keep their values).
    #[arg(long, value_name = "NAME", value_parser = parse_motion_param)]
    pub param: ParamField,
    /// Lower end of the sweep, within the parameter's allowed range.
    #[arg(long, value_name = "X", allow_hyphen_values = true, value_parser = parse_any_finite)]
    pub from: Typed,
    /// Upper end of the sweep, above --from and within the parameter's allowed range.
    #[arg(long, value_name = "Y", allow_hyphen_values = true, value_parser = parse_any_finite)]
    pub to: Typed,
    /// Number of values, evenly spaced from --from to --to inclusive, in [2, 100000].
    #[arg(long, value_name = "N", default_value = "401", allow_hyphen_values = true, value_parser = parse_samples)]
    pub samples: u64,
}

fn parse_samples(s: &str) -> Result<u64, String> {
    parse_count(s, MAX_BIFURCATION_SAMPLES)
}

#[derive(Serialize)]
struct EquilibriumOut {
    phi: f64,
    kind: EquilibriumKind,
}

#[derive(Serialize)]
struct TransitionOut {
    value: f64,
    phi: f64,
    #[serde(rename = "type")]
    kind: TransitionKind,
}

#[derive(Serialize)]
struct BifurcationOut {
    param: &'static str,
    values: Vec<f64>,
    equilibria: Vec<Vec<EquilibriumOut>>,
    transitions: Vec<TransitionOut>,
}

/// The diagram as JSON, or the one-line error naming the offending flag.
pub(super) fn bifurcation(params: &Params, args: &BifurcationArgs) -> Result<String, UsageError> {
    let field = args.param;
    let what = format!("--param {field}");
    super::parse::check_sweep(
        field,
        &what,
        ["--from <X>", "--to <Y>"],
        ["--from", "--to <Y>"],
        [&args.from, &args.to],
    )?;
    let (from, to) = (args.from.value, args.to.value);
    let sweep = ParamSweep::new(*params, field).map_err(sweep_error)?;
    let n = usize::try_from(args.samples)
        .map_err(|_| UsageError("error: invalid value for '--samples': too large".into()))?;
    let last = (n - 1) as f64;
    let values: Vec<f64> = (0..n)
        .map(|i| match i {
            0 => from,
            _ if i + 1 == n => to,
            _ => from + (to - from) * (i as f64 / last),
        })
        .collect();
    let mut equilibria = Vec::new();
    sweep
        .equilibria_into(&values, &mut equilibria)
        .map_err(|e| sweep_error(e.into()))?;
    let transitions = sweep.transitions(from, to).map_err(sweep_error)?;
    super::report::json(&BifurcationOut {
        param: field.name(),
        values,
        equilibria: equilibria
            .iter()
            .map(|eq| {
                eq.iter()
                    .map(|e| EquilibriumOut {
                        phi: e.phi_rad,
                        kind: e.kind,
                    })
                    .collect()
            })
            .collect(),
        transitions: transitions
            .iter()
            .map(|t| TransitionOut {
                value: t.value,
                phi: t.phi_rad,
                kind: t.kind,
            })
            .collect(),
    })
}

/// A sweep refused after the checks above (cannot happen for checked input; still one line).
fn sweep_error(e: SweepError) -> UsageError {
    UsageError::invalid_for("--param", e)
}
