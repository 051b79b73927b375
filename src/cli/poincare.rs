//! `gyrorotor poincare`: the stroboscopic Poincaré section of the modulated drive
//! ω2 (1 + ε sin Ω t) (physics.md §9), for starts spread along φ' = 0
//! ([`crate::physics::poincare::section_starts`]).

use clap::Args;
use serde::Serialize;

use super::UsageError;
use super::parse::{MAX_T_END_S, parse_whole_in};
use super::progress::Progress;
use super::state_flags::driven;
use crate::physics::integrators::{AdaptiveError, AdaptiveOptions};
use crate::physics::poincare::{SectionRun, section_starts};
use crate::physics::{Drive, Params, State};

/// Most starts.
pub const MAX_STARTS: u64 = 1000;
/// Most periods per start.
pub const MAX_PERIODS: u64 = 100_000;
/// Most points in all (starts × periods).
pub const MAX_POINTS: u64 = 1_000_000;
/// Integrator steps of one start between two updates of the progress bar.
const STEPS_PER_UPDATE: u64 = 4096;

/// `poincare`'s arguments.
#[derive(Debug, Args)]
pub struct PoincareArgs {
    /// The global `--mod-depth` (ε, in [0, 1)), before or after the subcommand (handed over
    /// by [`super::args::Command::take_state`]); required.
    #[arg(skip)]
    pub mod_depth: Option<f64>,
    /// The global `--mod-omega` (Ω [rad/s], in (0, 10000]; the section samples every 2π/Ω);
    /// required.
    #[arg(skip)]
    pub mod_omega: Option<f64>,
    /// Number of starts, in [1, 1000]: φ' = 0, φ_i = −π + 2π (i + ½)/N.
    #[arg(long, value_name = "N", default_value = "20", allow_hyphen_values = true, value_parser = parse_starts)]
    pub starts: u64,
    /// Periods sampled per start, in [1, 100000]; starts × periods at most 1000000, and
    /// periods × 2π/Ω at most 1e5 s.
    #[arg(long, value_name = "K", default_value = "200", allow_hyphen_values = true, value_parser = parse_periods)]
    pub periods: u64,
    /// Relative (and absolute) tolerance of the adaptive integrator, in [1e-14, 1e-2].
    #[arg(long, value_name = "REL", default_value = "1e-12", allow_hyphen_values = true, value_parser = parse_tol)]
    pub tol: f64,
}

fn parse_tol(s: &str) -> Result<f64, String> {
    crate::physics::parse_in_range(s, 1e-14, 1e-2, "(relative)")
}

#[derive(Serialize)]
struct StartOut {
    phi: f64,
    dphi: f64,
}

#[derive(Serialize)]
struct PointOut {
    /// Index into `starts`.
    start: usize,
    phi: f64,
    dphi: f64,
}

#[derive(Serialize)]
struct PoincareOut {
    /// The sampling period 2π/Ω [s].
    period_s: f64,
    starts: Vec<StartOut>,
    /// Start by start, period by period (t = 2π/Ω, 2 · 2π/Ω, …); φ in [−π, π).
    points: Vec<PointOut>,
}

/// The size of a section (`poincare`, and `figure poincare --out FILE.csv`, which takes the
/// same limits): starts × periods at most [`MAX_POINTS`], periods × `period_s` at most
/// [`MAX_T_END_S`]. (Starts and periods are each in range already: their flags' parsers.)
pub(super) fn check_section_size(
    starts: u64,
    periods: u64,
    period_s: f64,
) -> Result<(), UsageError> {
    if starts * periods > MAX_POINTS {
        return Err(UsageError(format!(
            "error: invalid value '{periods}' for '--periods <K>': starts × periods = {} points; at most {MAX_POINTS} allowed (lower --starts or --periods)",
            starts * periods
        )));
    }
    let span_s = periods as f64 * period_s;
    if span_s > MAX_T_END_S {
        return Err(UsageError(format!(
            "error: invalid value '{periods}' for '--periods <K>': periods × 2π/Ω = {span_s:e} s; at most {MAX_T_END_S:e} s allowed (lower --periods or raise --mod-omega)"
        )));
    }
    Ok(())
}

/// `--starts`: a whole number in [1, [`MAX_STARTS`]].
pub(super) fn parse_starts(s: &str) -> Result<u64, String> {
    parse_whole_in(s, 1, MAX_STARTS)
}
/// `--periods`: a whole number in [1, [`MAX_PERIODS`]].
pub(super) fn parse_periods(s: &str) -> Result<u64, String> {
    parse_whole_in(s, 1, MAX_PERIODS)
}

/// The modulation `poincare` samples, or the one line naming what is missing.
fn modulation(args: &PoincareArgs) -> Result<(f64, f64), UsageError> {
    let missing: Vec<&str> = [
        (args.mod_depth.is_none(), "--mod-depth EPS (in [0, 1))"),
        (
            args.mod_omega.is_none(),
            "--mod-omega RAD_PER_S (in (0, 10000])",
        ),
    ]
    .into_iter()
    .filter_map(|(absent, flag)| absent.then_some(flag))
    .collect();
    match (args.mod_depth, args.mod_omega) {
        (Some(depth), Some(omega_rad_per_s)) => Ok((depth, omega_rad_per_s)),
        _ => Err(UsageError(format!(
            "error: poincare needs {}: the section samples ω2 (1 + ε sin Ω t) once per period 2π/Ω",
            missing.join(" and ")
        ))),
    }
}

pub(super) fn poincare(params: &Params, args: &PoincareArgs) -> Result<String, UsageError> {
    let (depth, omega_rad_per_s) = modulation(args)?;
    let d = driven(
        params,
        Drive::Modulated {
            depth,
            omega_rad_per_s,
        },
    )?;
    let period_s = std::f64::consts::TAU / omega_rad_per_s;
    check_section_size(args.starts, args.periods, period_s)?;
    // starts ≤ MAX_STARTS: fits usize.
    let starts = section_starts(args.starts as usize);
    let options = AdaptiveOptions::with_tolerance(args.tol);
    let progress = Progress::new("poincare", args.starts * args.periods, "points");
    let sections = crate::physics::parallel::map_each(
        &starts,
        2,
        |&start| -> Result<Vec<State>, AdaptiveError> {
            let mut points: Vec<State> = Vec::with_capacity(args.periods as usize);
            // The section of one start, in pieces for the progress bar (the same points as at
            // once: `SectionRun` steps towards each sample time whatever the pieces).
            let mut run = SectionRun::new(d, start, period_s, args.periods, options)?;
            while !run.is_complete() {
                let before = points.len();
                run.advance(STEPS_PER_UPDATE, &mut points)?;
                progress.inc((points.len() - before) as u64);
            }
            Ok(points)
        },
    );
    drop(progress);
    let mut points = Vec::with_capacity((args.starts * args.periods) as usize);
    for (i, section) in sections.into_iter().enumerate() {
        let section = section.map_err(|e| {
            UsageError(format!(
                "error: integration failed for start {i} ({e}); try a larger '--tol' (allowed range is [1e-14, 0.01])"
            ))
        })?;
        points.extend(section.into_iter().map(|y| PointOut {
            start: i,
            phi: y.phi_rad,
            dphi: y.dphi_rad_per_s,
        }));
    }
    super::report::json(&PoincareOut {
        period_s,
        starts: starts
            .iter()
            .map(|s| StartOut {
                phi: s.phi_rad,
                dphi: s.dphi_rad_per_s,
            })
            .collect(),
        points,
    })
}
