//! The programme of the support speed as links, scripts and saved settings carry it, with
//! the command line's names: `drive=constant|ramp|modulated`, `omega2_end`, `ramp_s` (a
//! ramp), `mod_depth`, `mod_omega` (a modulation). One reading for all of them: a programme
//! needs both of its numbers, each in its [`DriveField`] range; a number of another
//! programme, or one out of range, is left out with a warning, and a programme that lacks a
//! usable number is left out as a whole (the rest of the state still applies).

use crate::physics::{Drive, DriveField};

use super::warnings::{Warnings, quote};

/// Why a programme is left out on a free support, as links and scripts say it (`prefix` goes
/// before it, e.g. "set: ").
pub fn free_support_refuses(drive: Drive, prefix: &str) -> String {
    format!(
        "{prefix}drive={} ignored: a free support has no programme",
        drive.name()
    )
}

/// The four numbers of the programmes, in the command line's order.
pub const DRIVE_FIELDS: [DriveField; 4] = [
    DriveField::Omega2End,
    DriveField::RampDuration,
    DriveField::ModDepth,
    DriveField::ModOmega,
];

/// What `drive` may be.
pub const ALLOWED_DRIVES: &str = "allowed: constant, ramp, modulated";

/// The fields a programme of this name needs.
fn fields_of(kind: &str) -> &'static [DriveField] {
    match kind {
        "ramp" => &[DriveField::Omega2End, DriveField::RampDuration],
        "modulated" => &[DriveField::ModDepth, DriveField::ModOmega],
        _ => &[],
    }
}

/// The programme a field belongs to.
fn programme_of(field: DriveField) -> &'static str {
    match field {
        DriveField::Omega2End | DriveField::RampDuration => "ramp",
        DriveField::ModDepth | DriveField::ModOmega => "modulated",
    }
}

/// One number as given: its value, or the warning that says why it cannot be used.
pub type Given = Option<Result<f64, String>>;

/// The programme of `kind` and the numbers given (`values[i]` is [`DRIVE_FIELDS`]`[i]`), or
/// `None` where none is given or it cannot be used; every value left out is warned about
/// (`prefix` goes before each warning, e.g. "set: ").
pub fn resolve_drive(
    kind: Option<&str>,
    values: [Given; 4],
    prefix: &str,
    warnings: &mut Warnings,
) -> Option<Drive> {
    let kind = kind.map(str::trim);
    let known = matches!(kind, None | Some("constant" | "ramp" | "modulated"));
    if !known {
        warnings.push_with(|| {
            format!(
                "{prefix}drive={} ignored: {ALLOWED_DRIVES}",
                quote(kind.unwrap_or_default())
            )
        });
    }
    let needs = kind.map_or(&[][..], fields_of);
    let mut numbers = [None; 4];
    for ((field, given), slot) in DRIVE_FIELDS.into_iter().zip(values).zip(&mut numbers) {
        let Some(given) = given else { continue };
        if !needs.contains(&field) {
            warnings.push_with(|| {
                format!(
                    "{prefix}{field} ignored: only with drive={}",
                    programme_of(field)
                )
            });
            continue;
        }
        match given {
            Ok(v) => *slot = Some(v),
            Err(why) => warnings.push(format!("{prefix}{why}")),
        }
    }
    let [end, ramp_s, depth, omega] = numbers;
    let missing = |names: &str| {
        format!(
            "{prefix}drive={} ignored: needs usable {names}",
            kind.unwrap_or_default()
        )
    };
    match kind? {
        "constant" => Some(Drive::Constant),
        "ramp" => match (end, ramp_s) {
            (Some(omega2_end_rad_per_s), Some(duration_s)) => Some(Drive::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            }),
            _ => {
                warnings.push(missing("omega2_end and ramp_s"));
                None
            }
        },
        "modulated" => match (depth, omega) {
            (Some(depth), Some(omega_rad_per_s)) => Some(Drive::Modulated {
                depth,
                omega_rad_per_s,
            }),
            _ => {
                warnings.push(missing("mod_depth and mod_omega"));
                None
            }
        },
        _ => None,
    }
}

/// A number read from link text: in range, or the warning naming the key and the range.
pub fn given_from_text(field: DriveField, text: &str) -> Result<f64, String> {
    field
        .parse_value(text)
        .map_err(|why| format!("{field}={} ignored: {why}", quote(text)))
}

/// A number read from JSON: in range, or the warning naming the key and the range.
pub fn given_from_json(field: DriveField, value: &serde_json::Value) -> Result<f64, String> {
    let quoted = super::warnings::quote_json(value);
    match value.as_f64() {
        Some(v) if field.contains(v) => Ok(v),
        Some(_) => Err(format!(
            "{field} = {quoted} ignored: out of range; {}",
            field.allowed()
        )),
        None => Err(format!(
            "{field} = {quoted} ignored: not a number; {}",
            field.allowed()
        )),
    }
}

/// The programme's numbers as `(key, value)` pairs with the command line's names (none for
/// the constant speed).
pub fn drive_pairs(drive: Drive) -> Vec<(&'static str, f64)> {
    match drive {
        Drive::Constant => Vec::new(),
        Drive::Ramp {
            omega2_end_rad_per_s,
            duration_s,
        } => vec![
            (DriveField::Omega2End.name(), omega2_end_rad_per_s),
            (DriveField::RampDuration.name(), duration_s),
        ],
        Drive::Modulated {
            depth,
            omega_rad_per_s,
        } => vec![
            (DriveField::ModDepth.name(), depth),
            (DriveField::ModOmega.name(), omega_rad_per_s),
        ],
    }
}
