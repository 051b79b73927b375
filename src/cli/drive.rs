//! `simulate --drive ramp|modulated`: a programmed support speed ω2(t) (physics.md §9).
//! Samples add the instantaneous speed `omega2` and the rate `dE_dt` of the energy of the
//! instantaneous potential, `energy`.

use std::fmt::Write as _;

use clap::{Args, ValueEnum};
use serde::Serialize;

use super::UsageError;
use super::args::{DEFAULT_DRIVEN_TOL, Format, Method, SimulateArgs};
use super::output::StepChoice;
use crate::physics::fields::ValueError;
use crate::physics::integrators::{
    AdaptiveOptions, Sample, integrate_driven_symplectic_samples, integrate_samples, step_size,
};
use crate::physics::motion::Motion;
use crate::physics::{Drive, DriveField, DrivenCoefficients, Params, State};

/// The programme of the support speed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum DriveKind {
    /// ω2 constant (the parameters' --omega2).
    #[default]
    Constant,
    /// From --omega2 to --omega2-end over --ramp-s seconds, smoothly (σ(u) = u²(3 − 2u)).
    Ramp,
    /// ω2 (1 + ε sin Ω t), ε = --mod-depth, Ω = --mod-omega.
    Modulated,
}

/// The drive flags: global flags (before or after the subcommand).
#[derive(Clone, Debug, Default, Args)]
pub struct DriveArgs {
    /// Programme of the support speed ω2(t), starting from --omega2 at t = 0.
    #[arg(long, global = true, value_enum, default_value_t = DriveKind::Constant)]
    pub drive: DriveKind,
    /// Ramp: final speed ω2_end [rad/s], in [-10000, 10000].
    #[arg(long, global = true, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_omega2_end)]
    pub omega2_end: Option<f64>,
    /// Ramp: duration T [s], in [1e-8, 10000] (shorter ramps are too fast for the
    /// integrators to resolve).
    #[arg(long, global = true, value_name = "S", allow_hyphen_values = true, value_parser = parse_ramp_s)]
    pub ramp_s: Option<f64>,
    /// Modulation: relative depth ε, in [0, 1).
    #[arg(long, global = true, value_name = "EPS", allow_hyphen_values = true, value_parser = parse_mod_depth)]
    pub mod_depth: Option<f64>,
    /// Modulation: angular frequency Ω [rad/s], in (0, 10000].
    #[arg(long, global = true, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_mod_omega)]
    pub mod_omega: Option<f64>,
}

pub(super) fn parse_omega2_end(s: &str) -> Result<f64, ValueError> {
    DriveField::Omega2End.parse_value(s)
}
pub(super) fn parse_ramp_s(s: &str) -> Result<f64, ValueError> {
    DriveField::RampDuration.parse_value(s)
}
pub(super) fn parse_mod_depth(s: &str) -> Result<f64, ValueError> {
    DriveField::ModDepth.parse_value(s)
}
pub(super) fn parse_mod_omega(s: &str) -> Result<f64, ValueError> {
    DriveField::ModOmega.parse_value(s)
}

/// The flag of a drive number.
pub(super) fn flag_of(field: DriveField) -> &'static str {
    match field {
        DriveField::Omega2End => "--omega2-end",
        DriveField::RampDuration => "--ramp-s",
        DriveField::ModDepth => "--mod-depth",
        DriveField::ModOmega => "--mod-omega",
    }
}

impl DriveArgs {
    /// The programme the flags ask for: each flag only with its own programme, every number
    /// the programme needs given.
    pub fn resolve(&self) -> Result<Drive, UsageError> {
        let given = [
            (DriveField::Omega2End, self.omega2_end),
            (DriveField::RampDuration, self.ramp_s),
            (DriveField::ModDepth, self.mod_depth),
            (DriveField::ModOmega, self.mod_omega),
        ];
        let own: &[DriveField] = match self.drive {
            DriveKind::Constant => &[],
            DriveKind::Ramp => &[DriveField::Omega2End, DriveField::RampDuration],
            DriveKind::Modulated => &[DriveField::ModDepth, DriveField::ModOmega],
        };
        let name = |kind: DriveKind| match kind {
            DriveKind::Constant => "constant",
            DriveKind::Ramp => "ramp",
            DriveKind::Modulated => "modulated",
        };
        for (field, value) in given {
            if value.is_some() && !own.contains(&field) {
                let belongs = match field {
                    DriveField::Omega2End | DriveField::RampDuration => DriveKind::Ramp,
                    DriveField::ModDepth | DriveField::ModOmega => DriveKind::Modulated,
                };
                return Err(UsageError(format!(
                    "error: '{}' does not belong to '--drive {}'; it goes with '--drive {}'",
                    flag_of(field),
                    name(self.drive),
                    name(belongs)
                )));
            }
        }
        let need = |field: DriveField, value: Option<f64>| {
            value.ok_or_else(|| {
                UsageError(format!(
                    "error: '--drive {}' needs '{}'; {}",
                    name(self.drive),
                    flag_of(field),
                    field.allowed()
                ))
            })
        };
        Ok(match self.drive {
            DriveKind::Constant => Drive::Constant,
            DriveKind::Ramp => Drive::Ramp {
                omega2_end_rad_per_s: need(DriveField::Omega2End, self.omega2_end)?,
                duration_s: need(DriveField::RampDuration, self.ramp_s)?,
            },
            DriveKind::Modulated => Drive::Modulated {
                depth: need(DriveField::ModDepth, self.mod_depth)?,
                omega_rad_per_s: need(DriveField::ModOmega, self.mod_omega)?,
            },
        })
    }
}

/// The driven equation, or the flag of the number that is out of range.
pub(super) fn driven(params: &Params, drive: Drive) -> Result<DrivenCoefficients, UsageError> {
    DrivenCoefficients::new(params, drive).map_err(|e| UsageError::invalid_for(flag_of(e.field), e))
}

#[derive(Serialize)]
#[allow(non_snake_case)] // dE_dt, as the README names it
struct DrivenSampleOut {
    t: f64,
    phi: f64,
    dphi: f64,
    energy: f64,
    omega2: f64,
    dE_dt: f64,
}

#[derive(Serialize)]
struct DrivenSamplesOut {
    drive: Drive,
    samples: Vec<DrivenSampleOut>,
}

pub(super) fn simulate_driven(
    params: &Params,
    drive: Drive,
    args: &SimulateArgs,
) -> Result<String, UsageError> {
    let d = driven(params, drive)?;
    let y0 = State::new(args.initial.phi0, args.initial.dphi0);
    let n = usize::try_from(args.samples)
        .map_err(|_| UsageError("error: invalid value for '--samples': too large".into()))?;
    let mut samples: Vec<Sample> = Vec::new();
    match args.method {
        Method::Adaptive => {
            integrate_samples(
                d,
                y0,
                args.t_end,
                n,
                AdaptiveOptions::with_tolerance(args.tol.unwrap_or(DEFAULT_DRIVEN_TOL)),
                &mut samples,
            )
            .map_err(UsageError::integration_failed)?;
        }
        Method::Symplectic => {
            let dt =
                super::output::fixed_step_s(&Motion::programmed(params, d), y0, args.dt.as_ref())?;
            let why = chosen_step_cause(&d, drive, y0);
            let choice = match args.dt {
                Some(_) => StepChoice::Given,
                None => StepChoice::Chosen(&why),
            };
            super::output::check_symplectic_steps(args.t_end, dt, choice)?;
            integrate_driven_symplectic_samples(d, y0, args.t_end, n, dt, &mut samples);
        }
    }
    super::output::check_finite(&samples)?;
    let rows = samples.iter().map(|s| DrivenSampleOut {
        t: s.t_s,
        phi: s.state.phi_rad,
        dphi: s.state.dphi_rad_per_s,
        energy: s.energy,
        omega2: d.omega2_at(s.t_s),
        // + 0.0: no "-0" where ω2' = 0.
        dE_dt: d.energy_rate_at(s.t_s, s.state) + 0.0,
    });
    match args.format {
        Format::Json => super::output::json(&DrivenSamplesOut {
            drive,
            samples: rows.collect(),
        }),
        Format::Csv => {
            let mut out = String::with_capacity(96 * samples.len() + 48);
            out.push_str("t,phi,dphi,energy,omega2,dE_dt\n");
            for r in rows {
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{}",
                    r.t, r.phi, r.dphi, r.energy, r.omega2, r.dE_dt
                );
            }
            Ok(out)
        }
    }
}

/// What made the chosen fixed step under a programme as small as it is: the programme's own
/// rate (naming its flag as given: `--mod-omega Ω`, `--ramp-s T`) where that is the largest of
/// the rates [`step_size::driven_rate_rad_per_s`] takes, else the stiffness or the orbit's speed.
fn chosen_step_cause(d: &DrivenCoefficients, drive: Drive, y0: State) -> String {
    let programme = drive.time_rate_rad_per_s();
    let stiffness = d.stiffness_bound().sqrt();
    let speed = d.top_speed_scale(y0);
    let what = if programme >= stiffness && programme >= speed {
        match drive {
            Drive::Modulated {
                omega_rad_per_s, ..
            } => format!("the programme's rate, '--mod-omega {omega_rad_per_s}'"),
            Drive::Ramp { duration_s, .. } => {
                format!("the programme's rate π/T, '--ramp-s {duration_s}'")
            }
            Drive::Constant => "the programme's rate".to_owned(),
        }
    } else if stiffness >= speed {
        "the stiffness of these parameters over the whole programme".to_owned()
    } else {
        "this orbit's speed".to_owned()
    };
    format!(
        "1 ms split into equal sub-steps of h·ω = {} for {what}",
        step_size::ACCURATE_H_OMEGA
    )
}
