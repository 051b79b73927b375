//! The subcommands' computations and their JSON / CSV shapes (keys as documented in README).

use std::fmt::Write as _;

use serde::Serialize;

use super::UsageError;
use super::args::{Command, Format, MAX_SYMPLECTIC_STEPS, Method, SimulateArgs};
use crate::physics::fields::Typed;
use crate::physics::free_support::Support;
use crate::physics::integrators::{
    AdaptiveOptions, Sample, integrate_samples, integrate_symplectic_samples, step_size,
};
use crate::physics::motion::{Motion, MotionKind};
use crate::physics::{
    Coefficients, EquilibriumKind, Orbit, Params, PhasePortrait, Preset, State, bearing_reactions,
};
use crate::sim::DT_S as LIVE_TICK_S;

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

pub(super) fn json(value: &impl Serialize) -> Result<String, UsageError> {
    let mut text = serde_json::to_string_pretty(value).map_err(UsageError::unformattable)?;
    text.push('\n');
    Ok(text)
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
                let d = super::drive::driven(params, drive)?;
                let t = args.t.unwrap_or(0.0);
                (
                    driven_bearing_reactions(params, &d, t, y),
                    Some((d.omega2_at(t), d.domega2_at(t))),
                )
            }
        }
        Support::Free { j2_kg_m2 } => {
            super::free_commands::refuse_programme(drive)?;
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
