//! The one rule for the flags of the state that not every subcommand takes: the support
//! (`--support`, `--j2`) and the speed programme (`--drive`, `--omega2-end`, `--ramp-s`,
//! `--mod-depth`, `--mod-omega`) are global flags, as the parameters are: accepted before or
//! after the subcommand (`gyrorotor --support free simulate …` = `gyrorotor simulate
//! --support free …`), and refused, with exit status 2 and one line naming the flag, by a
//! subcommand they do not apply to. Here are their clap arguments ([`SupportArgs`],
//! [`DriveArgs`]) and their readers, below every subcommand that takes them.

use clap::parser::ValueSource;
use clap::{ArgMatches, Args, ValueEnum};

use super::UsageError;
use crate::physics::fields::ValueError;
use crate::physics::free_support::{DEFAULT_J2_KG_M2, Support, j2_allowed, parse_j2};
use crate::physics::{Drive, DriveField, DrivenCoefficients, Params};

/// The subcommands `--support` and `--j2` apply to.
pub const SUPPORT_APPLIES: [&str; 4] = ["equilibria", "simulate", "reactions", "figure"];
/// The subcommands `--drive` and its numbers apply to.
pub const DRIVE_APPLIES: [&str; 4] = ["simulate", "reactions", "snapshot", "figure"];

/// Each global flag of the state: its argument's id, its flag, and where it applies.
const FLAGS: [(&str, &str, &[&str]); 7] = [
    ("support", "--support", &SUPPORT_APPLIES),
    ("j2", "--j2", &SUPPORT_APPLIES),
    ("drive", "--drive", &DRIVE_APPLIES),
    ("omega2_end", "--omega2-end", &DRIVE_APPLIES),
    ("ramp_s", "--ramp-s", &DRIVE_APPLIES),
    // `poincare` requires these two (and takes no `--drive`: it is the modulated one's).
    ("mod_depth", "--mod-depth", &MODULATION_APPLIES),
    ("mod_omega", "--mod-omega", &MODULATION_APPLIES),
];

/// The subcommands `--mod-depth` and `--mod-omega` apply to.
const MODULATION_APPLIES: [&str; 5] = ["simulate", "reactions", "snapshot", "figure", "poincare"];

/// The first global flag of the state given for a subcommand it does not apply to (or with
/// no subcommand: the app takes none of them), as one line:
/// "error: unexpected argument '--support' found; it applies to equilibria, simulate, …".
pub fn refuse_where_not_applicable(matches: &ArgMatches) -> Result<(), UsageError> {
    let subcommand = matches.subcommand_name();
    for (id, flag, applies) in FLAGS {
        let given = matches!(matches.value_source(id), Some(ValueSource::CommandLine));
        if given && !subcommand.is_some_and(|name| applies.contains(&name)) {
            return Err(UsageError(format!(
                "error: unexpected argument '{flag}' found; it applies to {} only",
                applies.join(", ")
            )));
        }
    }
    Ok(())
}

/// How the support moves.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, ValueEnum)]
pub enum SupportKind {
    /// φ2 = ω2 t: the drive keeps ω2 constant (physics.md §2, one degree of freedom).
    #[default]
    Driven,
    /// φ2 free with the support's moment of inertia --j2, φ2'(0) = ω2 (physics.md §7).
    Free,
}

/// `--support` and `--j2`: global flags (before or after the subcommand).
#[derive(Clone, Debug, Default, Args)]
pub struct SupportArgs {
    /// How the support moves: driven (constant ω2) or free (a second degree of freedom with
    /// moment of inertia --j2 about the vertical axis, starting at φ2 = 0, φ2' = ω2).
    #[arg(long, global = true, value_enum, default_value_t = SupportKind::Driven)]
    pub support: SupportKind,
    /// The support's moment of inertia J2 about the vertical axis [kg m²], in [0, 1e6]
    /// (only with --support free; default 0.01).
    #[arg(long, global = true, value_name = "KG_M2", allow_hyphen_values = true, value_parser = parse_j2)]
    pub j2: Option<f64>,
}

impl SupportArgs {
    /// The support asked for; `--j2` without `--support free` is refused.
    pub fn resolve(&self) -> Result<Support, UsageError> {
        match (self.support, self.j2) {
            (SupportKind::Driven, Some(_)) => Err(UsageError(format!(
                "error: '--j2' is only allowed with '--support free' (the driven support has no J2; with --support free, {})",
                j2_allowed()
            ))),
            (SupportKind::Driven, None) => Ok(Support::Driven),
            (SupportKind::Free, j2) => Ok(Support::Free {
                j2_kg_m2: j2.unwrap_or(DEFAULT_J2_KG_M2),
            }),
        }
    }
}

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
pub(super) fn drive_flag(field: DriveField) -> &'static str {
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
                    drive_flag(field),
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
                    drive_flag(field),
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
    DrivenCoefficients::new(params, drive)
        .map_err(|e| UsageError::invalid_for(drive_flag(e.field), e))
}

/// A programmed drive ω2(t) (`--drive`, physics.md §9) prescribes φ2 and cannot be combined
/// with a free φ2: any drive other than `constant` with `--support free` is refused, naming
/// both flags (`simulate`, `figure`, `reactions` alike).
pub(super) fn refuse_programme(drive: Drive) -> Result<(), UsageError> {
    if drive.is_constant() {
        return Ok(());
    }
    Err(UsageError::invalid_value(
        "--drive <DRIVE>",
        drive.name(),
        "a free support (--support free) turns as the disc lets it, so it has no programme; allowed with --support free is constant",
    ))
}
