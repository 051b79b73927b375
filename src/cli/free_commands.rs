//! `--support driven|free` and `--j2` (physics.md §7): the free support's `simulate` and
//! `equilibria`.

use std::fmt::Write as _;

use serde::Serialize;

use super::UsageError;
use super::args::{Format, Method, SimulateArgs};
use super::report::{StepChoice, json};
use super::state_flags::refuse_programme;
use crate::physics::free_support::{
    FreeSample, FreeState, FreeSupport, integrate_free_samples, invariant_drift,
};
use crate::physics::integrators::{AdaptiveOptions, integrate_free_symplectic_samples};
use crate::physics::motion::Motion;
use crate::physics::reduced::ReducedSystem;
use crate::physics::{EquilibriumKind, Params, State};

/// The adaptive tolerance `simulate --support free` uses unless `--tol` is given: the free
/// support's angle φ2 runs at ω2 for the whole run, and at 1e-10 its phase error over 20 s
/// reaches 1e-6 rad; at 1e-13 every state component stays within ~2e-9 of a 1e-14 reference
/// over 20 s for the presets.
pub const FREE_DEFAULT_TOL: f64 = 1e-13;

fn free_support(params: &Params, j2_kg_m2: f64) -> Result<FreeSupport, UsageError> {
    FreeSupport::new(*params, j2_kg_m2).map_err(|e| UsageError::invalid_for("--j2", e))
}

#[derive(Serialize)]
struct FreeSampleOut {
    t: f64,
    phi: f64,
    dphi: f64,
    phi2: f64,
    dphi2: f64,
    p2: f64,
    energy: f64,
}

#[derive(Serialize)]
struct DriftOut {
    /// max |E − E0| over the samples / (½ I11 φ1'² + |J12 φ1' φ2'| + ½ K φ2'² + m g d at t = 0).
    energy: f64,
    /// max |p2 − p2(0)| / (|J12 φ1'| + |K φ2'| at t = 0).
    p2: f64,
}

#[derive(Serialize)]
struct FreeSamplesOut {
    support: &'static str,
    j2: f64,
    drift: DriftOut,
    samples: Vec<FreeSampleOut>,
}

/// `simulate --support free`.
pub(super) fn simulate_free(
    params: &Params,
    args: &SimulateArgs,
    j2_kg_m2: f64,
) -> Result<String, UsageError> {
    refuse_programme(args.drive.resolve()?)?;
    let free = free_support(params, j2_kg_m2)?;
    let y0 = FreeState::start(params, args.initial.phi0, args.initial.dphi0);
    let n = usize::try_from(args.samples)
        .map_err(|_| UsageError("error: invalid value for '--samples': too large".into()))?;
    let mut samples: Vec<FreeSample> = Vec::new();
    match args.method {
        Method::Adaptive => {
            integrate_free_samples(
                free,
                y0,
                args.t_end,
                n,
                AdaptiveOptions::with_tolerance(args.tol.unwrap_or(FREE_DEFAULT_TOL)),
                &mut samples,
            )
            .map_err(UsageError::integration_failed)?;
        }
        Method::Symplectic => {
            let disc = State::new(args.initial.phi0, args.initial.dphi0);
            let dt = super::report::fixed_step_s(&Motion::free(free), disc, args.dt.as_ref())?;
            let choice = match args.dt {
                Some(_) => StepChoice::Given,
                None => StepChoice::Chosen(
                    "1 ms split into equal sub-steps for the stiffness and speed of this free motion",
                ),
            };
            super::report::check_symplectic_steps(args.t_end, dt, choice)?;
            let converged =
                integrate_free_symplectic_samples(free, y0, args.t_end, n, dt, &mut samples);
            if !converged {
                let given = args.dt.as_ref().map_or(dt.to_string(), |t| t.text.clone());
                return Err(UsageError::invalid_value(
                    "--dt <S>",
                    &given,
                    "too large for this motion (the implicit Gauss–Legendre stages did not converge); lower '--dt' (allowed range is [1e-07, 0.1] s)",
                ));
            }
        }
    }
    if let Some(bad) = samples.iter().find(|s| {
        let y = &s.state;
        ![
            y.phi1_rad,
            y.phi2_rad,
            y.dphi1_rad_per_s,
            y.dphi2_rad_per_s,
            s.energy_j,
            s.p2,
        ]
        .iter()
        .all(|v| v.is_finite())
    }) {
        return Err(UsageError::diverged(bad.t_s));
    }
    let (de, dp) = invariant_drift(&free, &samples);
    match args.format {
        Format::Json => json(&FreeSamplesOut {
            support: "free",
            j2: j2_kg_m2,
            drift: DriftOut { energy: de, p2: dp },
            samples: samples
                .iter()
                .map(|s| FreeSampleOut {
                    t: s.t_s,
                    phi: s.state.phi1_rad,
                    dphi: s.state.dphi1_rad_per_s,
                    phi2: s.state.phi2_rad,
                    dphi2: s.state.dphi2_rad_per_s,
                    p2: s.p2,
                    energy: s.energy_j,
                })
                .collect(),
        }),
        Format::Csv => {
            let mut out = String::with_capacity(128 * samples.len() + 64);
            out.push_str("t,phi,dphi,phi2,dphi2,p2,energy\n");
            for s in &samples {
                let y = &s.state;
                let _ = writeln!(
                    out,
                    "{},{},{},{},{},{},{}",
                    s.t_s,
                    y.phi1_rad,
                    y.dphi1_rad_per_s,
                    y.phi2_rad,
                    y.dphi2_rad_per_s,
                    s.p2,
                    s.energy_j
                );
            }
            Ok(out)
        }
    }
}

#[derive(Serialize)]
struct RelativeEquilibriumOut {
    phi: f64,
    kind: EquilibriumKind,
    /// U_eff''(φ*) [J/rad²].
    u_eff_d2: f64,
    /// U_eff(φ*) [J].
    energy: f64,
    /// W = p2 / K(φ*) [rad/s].
    omega2: f64,
    /// μ(φ*) [kg m²].
    mu: f64,
    /// w² = U_eff''/μ [1/s²].
    w_sq: f64,
}

#[derive(Serialize)]
struct FreeEquilibriaOut {
    params: Params,
    support: &'static str,
    j2: f64,
    phi0: f64,
    dphi0: f64,
    p2: f64,
    energy: f64,
    potential_constant: bool,
    relative_equilibria: Vec<RelativeEquilibriumOut>,
    separatrix_energies: Vec<f64>,
}

/// `equilibria --support free`: the relative equilibria of the reduced system at the initial
/// p2, their kinds and U_eff''.
pub(super) fn equilibria_free(
    params: &Params,
    args: &super::args::EquilibriaArgs,
    j2_kg_m2: f64,
) -> Result<String, UsageError> {
    let free = free_support(params, j2_kg_m2)?;
    let (phi0, dphi0) = (args.phi0.unwrap_or(0.0), args.dphi0.unwrap_or(0.0));
    let y0 = FreeState::start(params, phi0, dphi0);
    let reduced = ReducedSystem::through(free, &y0);
    json(&FreeEquilibriaOut {
        params: *params,
        support: "free",
        j2: j2_kg_m2,
        phi0,
        dphi0,
        p2: reduced.p2(),
        energy: free.energy_j(&y0),
        potential_constant: reduced.potential_is_constant(),
        relative_equilibria: reduced
            .equilibria()
            .iter()
            .map(|e| RelativeEquilibriumOut {
                phi: e.phi_rad,
                kind: e.kind,
                u_eff_d2: e.u_eff_d2,
                energy: e.energy_j,
                omega2: e.omega2_rad_per_s,
                mu: e.mu_kg_m2,
                w_sq: e.frequency_sq,
            })
            .collect(),
        separatrix_energies: reduced.separatrix_energies().to_vec(),
    })
}
