//! Command-line arguments (clap), with value parsers that name the allowed range.

use clap::{Args, Parser, Subcommand, ValueEnum};

use crate::physics::fields::{self, Typed, ValueError};

use super::UsageError;
pub use super::parse::{DEFAULT_DRIVEN_TOL, DEFAULT_TOL, MAX_SAMPLES, MAX_T_END_S, flag_of};
use super::parse::{parse_theme, parse_whole};
use super::state_flags::SupportArgs;
use crate::physics::free_support::Support;
use crate::physics::{ParamError, ParamField, Params, Preset, parse_finite, parse_in_range};

/// gyrorotor: the nonlinear dynamics of a heavy gyrorotor.
///
/// With no subcommand, opens the interactive app (at the given preset and parameters).
/// Subcommands print JSON on stdout; on bad input they print one line on stderr and exit 2.
#[derive(Debug, Parser)]
#[command(name = "gyrorotor", version, about, long_about = None)]
pub struct Cli {
    /// What to do; none opens the app.
    #[command(subcommand)]
    pub command: Option<Command>,
    /// Physical parameters (valid for every subcommand and for the app).
    #[command(flatten)]
    pub params: ParamArgs,
    /// The support, `--support` and `--j2`: global as the parameters are (before or after
    /// the subcommand), for the subcommands in [`super::state_flags::SUPPORT_APPLIES`].
    #[command(flatten)]
    pub support: super::state_flags::SupportArgs,
    /// The speed programme, `--drive` and its numbers: global likewise, for the subcommands
    /// in [`super::state_flags::DRIVE_APPLIES`].
    #[command(flatten)]
    pub drive: super::state_flags::DriveArgs,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the presets, one line each.
    Presets,
    /// Coefficients, equilibria and separatrix energies (with --support free: the relative
    /// equilibria of the reduced system at the initial p2).
    Equilibria(EquilibriaArgs),
    /// Integrate a trajectory and print samples evenly spaced over [0, t-end].
    Simulate(SimulateArgs),
    /// Orbit type and period of the orbit through an initial condition.
    Period(InitialCondition),
    /// Bearing reactions (kinetic pressures) at a state, in the support frame.
    Reactions(ReactionsArgs),
    /// The period–energy families T(E): every orbit family, its energy range and samples.
    PeriodEnergy(super::period_energy::PeriodEnergyArgs),
    /// Render a picture without a window (software Vulkan where there is no GPU).
    Snapshot(SnapshotArgs),
    /// The regime of the portrait (centres, saddles, sign of Ω², symmetry) over a grid of two
    /// parameters.
    Atlas(super::atlas::AtlasArgs),
    /// Equilibria against one parameter, and every value where their number changes.
    Bifurcation(super::bifurcation::BifurcationArgs),
    /// A plot view as an SVG figure (FILE.svg), or its data (FILE.csv), without a window.
    Figure(super::figure::FigureArgs),
    /// The stroboscopic Poincaré section of the modulated drive ω2 (1 + ε sin Ω t): (φ, φ')
    /// once per period 2π/Ω for starts spread along φ' = 0.
    Poincare(super::poincare::PoincareArgs),
}

impl Command {
    /// Hands the global `--support`/`--j2` and `--drive` flags (read before or after the
    /// subcommand, [`Cli`]) to the subcommand that uses them.
    pub fn take_state(
        &mut self,
        support: &super::state_flags::SupportArgs,
        drive: &super::state_flags::DriveArgs,
    ) {
        match self {
            Self::Equilibria(a) => a.support = support.clone(),
            Self::Simulate(a) => {
                a.support = support.clone();
                a.drive = drive.clone();
            }
            Self::Reactions(a) => {
                a.support = support.clone();
                a.drive = drive.clone();
            }
            Self::Snapshot(a) => a.drive = drive.clone(),
            Self::Figure(a) => {
                a.support = support.clone();
                a.drive = drive.clone();
            }
            // The section's modulation: its numbers only (`--drive` does not apply).
            Self::Poincare(a) => {
                a.mod_depth = drive.mod_depth;
                a.mod_omega = drive.mod_omega;
            }
            Self::Presets
            | Self::Period(_)
            | Self::PeriodEnergy(_)
            | Self::Atlas(_)
            | Self::Bifurcation(_) => {}
        }
    }
}

/// What `snapshot` renders.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum View {
    /// The 3D view alone.
    Scene,
    /// The whole UI at that state.
    App,
}

/// `snapshot`'s arguments.
#[derive(Debug, Args)]
pub struct SnapshotArgs {
    /// Output PNG file (a name that starts with '-' is a file name here).
    #[arg(long, value_name = "FILE.png", allow_hyphen_values = true)]
    pub out: std::path::PathBuf,
    /// What to render.
    #[arg(long, value_enum, default_value_t = View::App)]
    pub view: View,
    /// Width [px], in [16, 8192].
    #[arg(long, value_name = "PX", default_value = "1280", allow_hyphen_values = true, value_parser = parse_px)]
    pub width: u32,
    /// Height [px], in [16, 8192].
    #[arg(long, value_name = "PX", default_value = "800", allow_hyphen_values = true, value_parser = parse_px)]
    pub height: u32,
    /// Disc angle φ [rad] (app view: the first trajectory starts there).
    #[arg(long, value_name = "RAD", allow_hyphen_values = true, value_parser = parse_angle)]
    pub phi: Option<f64>,
    /// Disc rate φ' [rad/s] (the bearing reaction; app view: the first trajectory's start).
    #[arg(long, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_rate)]
    pub dphi: Option<f64>,
    /// Time t [s]: the support has turned by ω2 t (app view: the simulation has run for t).
    #[arg(long, value_name = "S", default_value = "0", allow_hyphen_values = true, value_parser = parse_time)]
    pub t: f64,
    /// App view: the layout of the views, a named layout (standard, lecture, analysis, all)
    /// or an arrangement as in links (`h(scene,v(phase_plane,bifurcation))`).
    #[arg(long, value_name = "LAYOUT", default_value = "standard", value_parser = parse_layout)]
    pub layout: crate::ui::layout::Layout,
    /// The theme: dark (the app's default), light (printing, bright rooms) or projector.
    #[arg(long, value_name = "NAME", default_value = "dark", value_parser = parse_theme)]
    pub theme: crate::plots::Theme,
    /// App view: a programmed support speed ω2(t) (--drive ramp|modulated and its numbers),
    /// the app's trajectories run under it for --t seconds.
    #[arg(skip)]
    pub drive: super::state_flags::DriveArgs,
}

/// Parameter flags; a preset first, explicit flags override it.
#[derive(Debug, Default, Args)]
pub struct ParamArgs {
    /// Start from this preset (default: figure-eight).
    #[arg(long, global = true, value_name = "NAME", value_parser = parse_preset)]
    pub preset: Option<Preset>,
    /// Eccentricity e [m].
    #[arg(long, global = true, value_name = "M", allow_hyphen_values = true, value_parser = parse_e)]
    pub e: Option<f64>,
    /// Disc radius r [m].
    #[arg(long, global = true, value_name = "M", allow_hyphen_values = true, value_parser = parse_r)]
    pub r: Option<f64>,
    /// Skew angle β of the disc to its shaft [degrees].
    #[arg(long, global = true, value_name = "DEG", allow_hyphen_values = true, value_parser = parse_beta_deg, conflicts_with = "beta_rad")]
    pub beta_deg: Option<f64>,
    /// Skew angle β of the disc to its shaft [rad].
    #[arg(long, global = true, value_name = "RAD", allow_hyphen_values = true, value_parser = parse_beta_rad)]
    pub beta_rad: Option<f64>,
    /// Signed offset a of the shaft from the support axis [m].
    #[arg(long, global = true, value_name = "M", allow_hyphen_values = true, value_parser = parse_a)]
    pub a: Option<f64>,
    /// Rate ω2 of the support about the vertical axis [rad/s].
    #[arg(long, global = true, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_omega2)]
    pub omega2: Option<f64>,
    /// Gravitational acceleration g [m/s²].
    #[arg(long, global = true, value_name = "M_PER_S2", allow_hyphen_values = true, value_parser = parse_g)]
    pub g: Option<f64>,
    /// Disc mass m [kg] (reactions only).
    #[arg(long, global = true, value_name = "KG", allow_hyphen_values = true, value_parser = parse_m)]
    pub m: Option<f64>,
    /// Axial position x0 of the disc on the shaft [m] (reactions; the motion only under a
    /// --drive other than constant, through the Euler term).
    #[arg(long, global = true, value_name = "M", allow_hyphen_values = true, value_parser = parse_x0)]
    pub x0: Option<f64>,
}

impl ParamArgs {
    /// Whether no parameter flag (and no preset) was given.
    pub fn is_empty(&self) -> bool {
        self.preset.is_none()
            && [
                self.e,
                self.r,
                self.beta_deg,
                self.beta_rad,
                self.a,
                self.omega2,
                self.g,
                self.m,
                self.x0,
            ]
            .iter()
            .all(Option::is_none)
    }

    /// The preset (default figure-eight) with the explicit flags applied.
    pub fn resolve(&self) -> Result<Params, ParamError> {
        let mut p = self.preset.unwrap_or(Preset::FigureEight).params();
        let beta = self.beta_deg.or(self.beta_rad.map(f64::to_degrees));
        let overrides = [
            (ParamField::E, self.e),
            (ParamField::R, self.r),
            (ParamField::Beta, beta),
            (ParamField::A, self.a),
            (ParamField::Omega2, self.omega2),
            (ParamField::G, self.g),
            (ParamField::M, self.m),
            (ParamField::X0, self.x0),
        ];
        for (field, value) in overrides {
            if let Some(v) = value {
                p = p.with(field, v)?;
            }
        }
        Ok(p)
    }
}

/// An initial condition (φ0, φ'0).
#[derive(Debug, Args)]
pub struct InitialCondition {
    /// Initial angle φ0 [rad].
    #[arg(long, value_name = "RAD", allow_hyphen_values = true, value_parser = parse_angle)]
    pub phi0: f64,
    /// Initial rate φ'0 [rad/s].
    #[arg(long, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_rate)]
    pub dphi0: f64,
}

/// A state (φ, φ').
#[derive(Debug, Args)]
pub struct StateArgs {
    /// Angle φ [rad].
    #[arg(long, value_name = "RAD", allow_hyphen_values = true, value_parser = parse_angle)]
    pub phi: f64,
    /// Rate φ' [rad/s].
    #[arg(long, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_rate)]
    pub dphi: f64,
}

/// `reactions`' arguments: the state, and how the support moves.
#[derive(Debug, Args)]
pub struct ReactionsArgs {
    /// The disc's state.
    #[command(flatten)]
    pub state: StateArgs,
    /// A programmed support speed ω2(t): the reactions at --t of it, at ω2(t) and with its
    /// angular acceleration ω2'(t).
    #[arg(skip)]
    pub drive: super::state_flags::DriveArgs,
    /// With --drive ramp|modulated: the programme's time t [s], in [0, 1e5] (default 0).
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = parse_time)]
    pub t: Option<f64>,
    /// The support: driven, or free (--support free --j2 KG_M2: the reactions with the
    /// support's angular acceleration φ2'' of physics.md §7).
    #[arg(skip)]
    pub support: super::state_flags::SupportArgs,
    /// With --support free: the support's rate φ2' [rad/s] (default --omega2).
    #[arg(long, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_rate)]
    pub dphi2: Option<f64>,
}

/// Integration method.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Method {
    /// DOP853 with error control and dense output.
    Adaptive,
    /// Fourth-order force-gradient symplectic integrator, fixed step --dt.
    Symplectic,
}

/// Output format of `simulate`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// `{"samples": [{"t", "phi", "dphi", "energy"}]}` (with --support free also "phi2",
    /// "dphi2", "p2", and "support", "j2", "drift"; with a --drive other than constant also
    /// `"drive"`, and `"omega2"`, `"dE_dt"` in each sample).
    Json,
    /// A header `t,phi,dphi,energy` (with --support free `t,phi,dphi,phi2,dphi2,p2,energy`,
    /// with a drive `t,phi,dphi,energy,omega2,dE_dt`), then one line per sample.
    Csv,
}

/// `simulate`'s arguments.
#[derive(Debug, Args)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub initial: InitialCondition,
    /// End time [s], in (0, 1e5].
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = parse_t_end)]
    pub t_end: f64,
    /// Number of samples, evenly spaced from 0 to t-end inclusive, in [2, 1000000].
    #[arg(long, value_name = "N", default_value = "101", allow_hyphen_values = true, value_parser = parse_samples)]
    pub samples: u64,
    /// Integration method.
    #[arg(long, value_enum, default_value_t = Method::Adaptive)]
    pub method: Method,
    /// Step of the symplectic method [s], in [1e-7, 0.1], and at most the largest stable
    /// step for the parameters (the error message names it). Default: chosen from the
    /// coefficients as the app does (1 ms, or an equal fraction of it for stiff parameters).
    #[arg(long, value_name = "S", allow_hyphen_values = true, value_parser = parse_dt)]
    pub dt: Option<Typed>,
    /// Relative (and absolute) tolerance of the adaptive method, in [1e-14, 1e-2] [default:
    /// 1e-10; 1e-12 under a --drive other than constant, where the motion is more sensitive;
    /// 1e-13 with --support free, where φ2's phase accumulates the error].
    #[arg(long, value_name = "REL", allow_hyphen_values = true, value_parser = parse_tol)]
    pub tol: Option<f64>,
    /// Output format.
    #[arg(long, value_enum, default_value_t = Format::Json)]
    pub format: Format,
    /// The support: driven (constant ω2) or free (--support free --j2 KG_M2); the global
    /// flags' (filled in by [`Command::take_state`]).
    #[arg(skip)]
    pub support: super::state_flags::SupportArgs,
    /// The support speed's programme ω2(t).
    #[arg(skip)]
    pub drive: super::state_flags::DriveArgs,
}

fn parse_in(s: &str, min: f64, max: f64, unit: &str) -> Result<f64, String> {
    parse_in_range(s, min, max, unit)
}

fn parse_field(s: &str, field: ParamField) -> Result<f64, ValueError> {
    field.parse_value(s)
}

fn parse_e(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::E)
}
fn parse_r(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::R)
}
fn parse_beta_deg(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::Beta)
}
fn parse_beta_rad(s: &str) -> Result<f64, ValueError> {
    fields::beta_rad().parse(s)
}
fn parse_a(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::A)
}
fn parse_omega2(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::Omega2)
}
fn parse_g(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::G)
}
fn parse_m(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::M)
}
fn parse_x0(s: &str) -> Result<f64, ValueError> {
    parse_field(s, ParamField::X0)
}
fn parse_angle(s: &str) -> Result<f64, ValueError> {
    fields::PHI0.parse(s)
}
fn parse_rate(s: &str) -> Result<f64, ValueError> {
    fields::DPHI0.parse(s)
}
fn parse_t_end(s: &str) -> Result<f64, String> {
    let what = format!("allowed range is (0, {MAX_T_END_S}] s");
    let v = parse_finite(s, &what)?;
    if v > 0.0 && v <= MAX_T_END_S {
        Ok(v)
    } else {
        Err(format!("out of range; {what}"))
    }
}
fn parse_px(s: &str) -> Result<u32, String> {
    let n = parse_whole(s, 16, 8192, "px")?;
    u32::try_from(n)
        .map_err(|_| "out of range; allowed range is whole numbers in [16, 8192] px".into())
}
fn parse_layout(s: &str) -> Result<crate::ui::layout::Layout, String> {
    crate::ui::layout::Layout::parse(s)
        .map_err(|why| format!("{why}; {}", crate::ui::layout::allowed_layouts()))
}
fn parse_time(s: &str) -> Result<f64, String> {
    parse_in(s, 0.0, MAX_T_END_S, "s")
}
fn parse_dt(s: &str) -> Result<Typed, String> {
    parse_in(s, 1e-7, 0.1, "s").map(|value| Typed {
        value,
        text: s.to_owned(),
    })
}
fn parse_tol(s: &str) -> Result<f64, String> {
    parse_in(s, 1e-14, 1e-2, "(relative)")
}
fn parse_samples(s: &str) -> Result<u64, String> {
    parse_whole(s, 2, MAX_SAMPLES, "")
}
fn parse_preset(s: &str) -> Result<Preset, String> {
    Preset::from_name(s.trim())
        .ok_or_else(|| format!("unknown preset; allowed: {}", Preset::names()))
}

/// `equilibria`'s arguments: the support, and for the free support the initial state that
/// sets p2.
#[derive(Debug, Default, Args)]
pub struct EquilibriaArgs {
    #[arg(skip)]
    pub support: SupportArgs,
    /// With --support free: the disc's initial angle φ1(0) [rad] that, with --dphi0 and
    /// φ2'(0) = ω2, sets p2 (default 0).
    #[arg(long, value_name = "RAD", allow_hyphen_values = true, value_parser = parse_angle)]
    pub phi0: Option<f64>,
    /// With --support free: the disc's initial rate φ1'(0) [rad/s] (default 0).
    #[arg(long, value_name = "RAD_PER_S", allow_hyphen_values = true, value_parser = parse_rate)]
    pub dphi0: Option<f64>,
}

impl EquilibriaArgs {
    /// The support; `--phi0`/`--dphi0` without `--support free` are refused.
    pub fn resolve(&self) -> Result<Support, UsageError> {
        let support = self.support.resolve()?;
        if support == Support::Driven {
            for (flag, given) in [("--phi0", self.phi0), ("--dphi0", self.dphi0)] {
                if given.is_some() {
                    return Err(UsageError(format!(
                        "error: '{flag}' is only allowed with 'equilibria --support free' (it sets the free support's p2)"
                    )));
                }
            }
        }
        Ok(support)
    }
}
