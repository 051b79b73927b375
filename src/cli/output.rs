//! The subcommands' computations and their JSON / CSV shapes (keys as documented in README).

use std::fmt::Write as _;

use serde::Serialize;

use super::UsageError;
use super::args::{Command, Format, Method, SimulateArgs};
pub(super) use super::report::{
    StepChoice, check_finite, check_symplectic_steps, fixed_step_s, json,
};
use crate::physics::free_support::Support;
use crate::physics::integrators::{
    AdaptiveOptions, Sample, integrate_samples, integrate_symplectic_samples,
};
use crate::physics::motion::Motion;
use crate::physics::{
    Coefficients, EquilibriumKind, Orbit, Params, PhasePortrait, Preset, State, bearing_reactions,
};

#[derive(Serialize)]
struct CoefficientsOut {
    k_g: f64,
    k_c: f64,
    k_a: f64,
    omega_sq: Option<f64>,
    lambda: Option<f64>,
    psi: Option<f64>,
}

#[derive(Serialize)]
struct EquilibriumOut {
    phi: f64,
    kind: EquilibriumKind,
    v2: f64,
    energy: f64,
}

#[derive(Serialize)]
struct EquilibriaOut {
    params: Params,
    coefficients: CoefficientsOut,
    /// k_g = k_c = k_a = 0: V is constant, every φ an equilibrium (none listed) and every
    /// motion a uniform rotation.
    potential_constant: bool,
    equilibria: Vec<EquilibriumOut>,
    separatrix_energies: Vec<f64>,
}

#[derive(Serialize)]
struct SampleOut {
    t: f64,
    phi: f64,
    dphi: f64,
    energy: f64,
}

#[derive(Serialize)]
struct SamplesOut {
    samples: Vec<SampleOut>,
}

#[derive(Serialize)]
struct PeriodOut {
    kind: &'static str,
    period_s: Option<f64>,
    center_phi: Option<f64>,
}

#[derive(Serialize)]
struct ReactionsOut {
    #[serde(rename = "F")]
    force: [f64; 3],
    #[serde(rename = "M")]
    moment: [f64; 3],
    #[serde(rename = "F_kin")]
    force_kinetic: [f64; 3],
    #[serde(rename = "M_kin")]
    moment_kinetic: [f64; 3],
    tau_drive: f64,
    /// Under a programme or with a free support: the support's rate ω2 [rad/s] and angular
    /// acceleration ω2' [rad/s²] the reactions are for.
    #[serde(skip_serializing_if = "Option::is_none")]
    omega2: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    domega2: Option<f64>,
}

pub(super) fn execute(command: &Command, params: &Params) -> Result<String, UsageError> {
    let coefficients = Coefficients::from_params(params);
    match command {
        Command::Presets => Ok(presets()),
        Command::Equilibria(args) => match args.resolve()? {
            Support::Driven => json(&equilibria(params, coefficients)),
            Support::Free { j2_kg_m2 } => {
                super::free_commands::equilibria_free(params, args, j2_kg_m2)
            }
        },
        Command::Simulate(args) => match (args.support.resolve()?, args.drive.resolve()?) {
            (Support::Driven, crate::physics::Drive::Constant) => simulate(params, args),
            (Support::Driven, drive) => super::drive::simulate_driven(params, drive, args),
            (Support::Free { j2_kg_m2 }, _) => {
                super::free_commands::simulate_free(params, args, j2_kg_m2)
            }
        },
        Command::Poincare(args) => super::poincare::poincare(params, args),
        Command::Period(ic) => json(&period(coefficients, State::new(ic.phi0, ic.dphi0))),
        Command::Reactions(args) => reactions(params, args),
        Command::Snapshot(args) => super::snapshot::snapshot(params, args),
        Command::Atlas(args) => super::atlas::atlas(params, args),
        Command::PeriodEnergy(args) => super::period_energy::period_energy(coefficients, args),
        Command::Bifurcation(args) => super::bifurcation::bifurcation(params, args),
        Command::Figure(args) => super::figure::figure(params, args),
    }
}

fn presets() -> String {
    let mut out = String::new();
    for p in Preset::ALL {
        let _ = writeln!(out, "{:<22} {}", p.name(), p.description());
    }
    out
}

fn equilibria(params: &Params, c: Coefficients) -> EquilibriaOut {
    let portrait = PhasePortrait::new(c);
    EquilibriaOut {
        params: *params,
        coefficients: CoefficientsOut {
            k_g: c.k_g,
            k_c: c.k_c,
            k_a: c.k_a,
            omega_sq: c.omega_sq(),
            lambda: c.lambda(),
            psi: c.psi(),
        },
        potential_constant: c.potential_is_constant(),
        equilibria: portrait
            .equilibria
            .iter()
            .map(|e| EquilibriumOut {
                phi: e.phi_rad,
                kind: e.kind,
                v2: e.v2,
                energy: e.energy,
            })
            .collect(),
        separatrix_energies: portrait.separatrix_energies.as_slice().to_vec(),
    }
}

fn simulate(params: &Params, args: &SimulateArgs) -> Result<String, UsageError> {
    let c = Coefficients::from_params(params);
    let y0 = State::new(args.initial.phi0, args.initial.dphi0);
    let n = usize::try_from(args.samples)
        .map_err(|_| UsageError("error: invalid value for '--samples': too large".into()))?;
    let mut samples: Vec<Sample> = Vec::new();
    match args.method {
        Method::Adaptive => {
            integrate_samples(
                c,
                y0,
                args.t_end,
                n,
                AdaptiveOptions::with_tolerance(args.tol.unwrap_or(super::args::DEFAULT_TOL)),
                &mut samples,
            )
            .map_err(UsageError::integration_failed)?;
        }
        Method::Symplectic => {
            let dt = fixed_step_s(&Motion::constant(params), y0, args.dt.as_ref())?;
            let choice = match args.dt {
                Some(_) => StepChoice::Given,
                None => StepChoice::Chosen(
                    "1 ms split into equal sub-steps for the stiffness of these parameters and this orbit's speed",
                ),
            };
            check_symplectic_steps(args.t_end, dt, choice)?;
            integrate_symplectic_samples(c, y0, args.t_end, n, dt, &mut samples);
        }
    }
    check_finite(&samples)?;
    match args.format {
        Format::Json => json(&SamplesOut {
            samples: samples
                .iter()
                .map(|s| SampleOut {
                    t: s.t_s,
                    phi: s.state.phi_rad,
                    dphi: s.state.dphi_rad_per_s,
                    energy: s.energy,
                })
                .collect(),
        }),
        Format::Csv => {
            let mut out = String::with_capacity(64 * samples.len() + 32);
            out.push_str("t,phi,dphi,energy\n");
            for s in &samples {
                let _ = writeln!(
                    out,
                    "{},{},{},{}",
                    s.t_s, s.state.phi_rad, s.state.dphi_rad_per_s, s.energy
                );
            }
            Ok(out)
        }
    }
}

fn period(c: Coefficients, y0: State) -> PeriodOut {
    let portrait = PhasePortrait::new(c);
    let orbit = portrait.classify(y0);
    let center_phi = match orbit {
        Orbit::Libration { center_phi_rad, .. } => center_phi_rad,
        Orbit::Equilibrium {
            phi_rad,
            kind: EquilibriumKind::Center,
        } => Some(phi_rad),
        _ => None,
    };
    PeriodOut {
        kind: orbit.name(),
        period_s: portrait.period_s(y0),
        center_phi,
    }
}

/// `reactions`: at constant speed §6's closed form; under a programme at --t of it (ω2(t),
/// ω2'(t), §9's φ''); with a free support at φ2' = --dphi2 with §7's φ1'' and φ2''.
fn reactions(params: &Params, args: &super::args::ReactionsArgs) -> Result<String, UsageError> {
    use crate::physics::free_support::{FreeState, FreeSupport};
    use crate::physics::reactions::{driven_bearing_reactions, free_bearing_reactions};
    let y = State::new(args.state.phi, args.state.dphi);
    let drive = args.drive.resolve()?;
    let support = args.support.resolve()?;
    let refuse = |flag: &str, why: &str| Err(UsageError::unexpected(flag, why));
    let (r, rates) = match support {
        Support::Driven => {
            if args.dphi2.is_some() {
                return refuse(
                    "--dphi2",
                    "the support's rate is a degree of freedom only with '--support free'",
                );
            }
            if drive.is_constant() {
                if args.t.is_some() {
                    return refuse(
                        "--t",
                        "it is the time of a programme: give '--drive ramp|modulated' with it",
                    );
                }
                (bearing_reactions(params, y), None)
            } else {
                let d = super::state_flags::driven(params, drive)?;
                let t = args.t.unwrap_or(0.0);
                (
                    driven_bearing_reactions(params, &d, t, y),
                    Some((d.omega2_at(t), d.domega2_at(t))),
                )
            }
        }
        Support::Free { j2_kg_m2 } => {
            super::state_flags::refuse_programme(drive)?;
            if args.t.is_some() {
                return refuse("--t", "a free support has no programme");
            }
            let free = FreeSupport::new(*params, j2_kg_m2)
                .map_err(|e| UsageError::invalid_for("--j2", e))?;
            let w2 = args.dphi2.unwrap_or(params.omega2_rad_per_s());
            let state = FreeState::new(y.phi_rad, 0.0, y.dphi_rad_per_s, w2);
            let (_, ddphi2) = free.accelerations(&state);
            (free_bearing_reactions(&free, &state), Some((w2, ddphi2)))
        }
    };
    json(&ReactionsOut {
        force: r.force_n.to_array(),
        moment: r.moment_n_m.to_array(),
        force_kinetic: r.force_kinetic_n.to_array(),
        moment_kinetic: r.moment_kinetic_n_m.to_array(),
        tau_drive: r.tau_drive_n_m,
        omega2: rates.map(|(w, _)| w),
        domega2: rates.map(|(_, a)| a),
    })
}
