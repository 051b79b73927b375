//! The one rule for the flags of the state that not every subcommand takes: the support
//! (`--support`, `--j2`) and the speed programme (`--drive`, `--omega2-end`, `--ramp-s`,
//! `--mod-depth`, `--mod-omega`) are global flags, as the parameters are: accepted before or
//! after the subcommand (`gyrorotor --support free simulate …` = `gyrorotor simulate
//! --support free …`), and refused, with exit status 2 and one line naming the flag, by a
//! subcommand they do not apply to.

use clap::ArgMatches;
use clap::parser::ValueSource;

use super::UsageError;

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
