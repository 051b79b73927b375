//! `period-energy`: the period–energy families T(E) of the phase portrait as JSON
//! (physics::period_energy).

use clap::Args;
use serde::Serialize;

use super::UsageError;
use super::parse::parse_count;
use super::progress::Progress;
use crate::physics::period_energy::{DEFAULT_SAMPLES, MAX_SAMPLES};
use crate::physics::{Coefficients, FamilyKind, PhasePortrait};

/// `period-energy`'s arguments.
#[derive(Debug, Args)]
pub struct PeriodEnergyArgs {
    /// Samples of T(E) per family, in [2, 10000].
    #[arg(long, value_name = "N", default_value_t = DEFAULT_SAMPLES as u64, allow_hyphen_values = true, value_parser = parse_samples)]
    pub samples: u64,
}

fn parse_samples(s: &str) -> Result<u64, String> {
    parse_count(s, MAX_SAMPLES as u64)
}

#[derive(Serialize)]
struct SmallOscillationOut {
    center_phi: f64,
    period_s: f64,
}

#[derive(Serialize)]
struct SampleOut {
    energy: f64,
    period_s: f64,
}

#[derive(Serialize)]
struct FamilyOut {
    kind: FamilyKind,
    center_phi: Option<f64>,
    direction: Option<i8>,
    energy_min: f64,
    /// `null` for rotations (unbounded above).
    energy_max: Option<f64>,
    samples: Vec<SampleOut>,
}

#[derive(Serialize)]
struct PeriodEnergyOut {
    separatrix_energies: Vec<f64>,
    small_oscillation_periods: Vec<SmallOscillationOut>,
    families: Vec<FamilyOut>,
}

/// The JSON of `period-energy` for these coefficients.
pub(super) fn period_energy(
    c: Coefficients,
    args: &PeriodEnergyArgs,
) -> Result<String, UsageError> {
    let n = usize::try_from(args.samples)
        .map_err(|_| UsageError("error: invalid value for '--samples': too large".into()))?;
    let portrait = PhasePortrait::new(c);
    let families = portrait.orbit_families();
    // Family by family: the samples of one family are one piece of work.
    let progress = Progress::new("period-energy", (families.len() * n) as u64, "samples");
    let out = PeriodEnergyOut {
        separatrix_energies: portrait.separatrix_energies.as_slice().to_vec(),
        small_oscillation_periods: portrait
            .equilibria
            .centers()
            .filter_map(|e| {
                Some(SmallOscillationOut {
                    center_phi: e.phi_rad,
                    period_s: PhasePortrait::small_oscillation_period_s(e.v2)?,
                })
            })
            .collect(),
        families: families
            .iter()
            .map(|f| {
                let samples = portrait
                    .period_energy_samples(f, n)
                    .iter()
                    .map(|s| SampleOut {
                        energy: s.energy,
                        period_s: s.period_s,
                    })
                    .collect();
                progress.inc(n as u64);
                FamilyOut {
                    kind: f.kind,
                    center_phi: f.center_phi_rad,
                    direction: f.direction,
                    energy_min: f.energy_min,
                    energy_max: f.energy_max,
                    samples,
                }
            })
            .collect(),
    };
    drop(progress);
    super::report::json(&out)
}
