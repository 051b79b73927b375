//! `simulate --drive ramp|modulated`: a programmed support speed ω2(t) (physics.md §9).
//! Samples add the instantaneous speed `omega2` and the rate `dE_dt` of the energy of the
//! instantaneous potential, `energy`.

use std::fmt::Write as _;

use serde::Serialize;

use super::UsageError;
use super::args::{DEFAULT_DRIVEN_TOL, Format, Method, SimulateArgs};
use super::report::StepChoice;
use super::state_flags::driven;
use crate::physics::integrators::{
    AdaptiveOptions, Sample, integrate_driven_symplectic_samples, integrate_samples, step_size,
};
use crate::physics::motion::Motion;
use crate::physics::{Drive, DrivenCoefficients, Params, State};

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
                super::report::fixed_step_s(&Motion::programmed(params, d), y0, args.dt.as_ref())?;
            let why = chosen_step_cause(&d, drive, y0);
            let choice = match args.dt {
                Some(_) => StepChoice::Given,
                None => StepChoice::Chosen(&why),
            };
            super::report::check_symplectic_steps(args.t_end, dt, choice)?;
            integrate_driven_symplectic_samples(d, y0, args.t_end, n, dt, &mut samples);
        }
    }
    super::report::check_finite(&samples)?;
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
        Format::Json => super::report::json(&DrivenSamplesOut {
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
