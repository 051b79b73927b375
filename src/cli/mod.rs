//! The command-line front end: parses, calls the physics, formats JSON or CSV. Thin by design.
//!
//! Every error is one line on stderr naming the flag and the allowed range, with exit status
//! 2 and nothing on stdout (all computation happens before the first byte is written).

mod args;
mod atlas;
mod bifurcation;
mod drive;
mod figure;
mod free_commands;
mod output;
mod parse;
mod period_energy;
mod poincare;
mod progress;
mod report;
mod snapshot;
mod state_flags;

use std::ffi::OsString;
use std::fmt;
use std::io::Write;

use clap::error::ErrorKind;
use clap::{CommandFactory, FromArgMatches};

pub use args::{Cli, Command, Format, Method, ParamArgs};
pub use figure::{FigureArgs, InitialConditions, MAX_FIGURE_T_S, run_for};
pub use progress::INTERRUPTED_STATUS;

/// What the command line asks for, once parsed and computed.
#[derive(Debug)]
pub enum Outcome {
    /// Text for stdout (JSON, CSV, help, version).
    Print(String),
    /// Open the interactive app: at the given parameters, or restoring the saved ones.
    OpenApp(crate::app::Start),
}

/// A usage error: one line, exit status 2.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct UsageError(pub String);

impl fmt::Display for UsageError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for UsageError {}

impl UsageError {
    /// "error: invalid value 'GIVEN' for 'FLAG': WHY", the value quoted as typed (`flag` with
    /// its value name, `--to <Y>`, as clap writes it).
    pub fn invalid_value(flag: &str, given: &str, why: &str) -> Self {
        Self(format!(
            "error: invalid value '{given}' for '{flag}': {why}"
        ))
    }

    /// "error: invalid value for 'FLAG': ERROR": a value refused once combined with others
    /// (the error names the value and the allowed range).
    pub fn invalid_for(flag: &str, error: impl fmt::Display) -> Self {
        Self(format!("error: invalid value for '{flag}': {error}"))
    }

    /// "error: unexpected argument 'FLAG': WHY": a flag given where it does not apply.
    pub fn unexpected(flag: &str, why: &str) -> Self {
        Self(format!("error: unexpected argument '{flag}': {why}"))
    }

    /// The adaptive integrator gave up: "error: integration failed (ERROR); try a larger
    /// '--tol' (allowed range is [1e-14, 0.01])".
    pub fn integration_failed(error: impl fmt::Display) -> Self {
        Self(format!(
            "error: integration failed ({error}); try a larger '--tol' (allowed range is [1e-14, 0.01])"
        ))
    }

    /// A fixed-step run left the finite numbers at `t_s`.
    pub fn diverged(t_s: f64) -> Self {
        Self(format!(
            "error: the integration diverged at t = {t_s} s; lower '--dt' (allowed range is [1e-07, 0.1] s)"
        ))
    }

    /// No picture could be rendered (no Vulkan driver).
    pub fn cannot_render(error: impl fmt::Display) -> Self {
        Self(format!(
            "error: cannot render: {error} (install a Vulkan driver, e.g. mesa-vulkan-drivers)"
        ))
    }

    /// The output could not be written as JSON (cannot happen for finite numbers).
    pub fn unformattable(error: impl fmt::Display) -> Self {
        Self(format!("error: could not format the output: {error}"))
    }
}

/// Parses the command line and computes the answer.
pub fn run<I, T>(argv: I) -> Result<Outcome, UsageError>
where
    I: IntoIterator<Item = T>,
    T: Into<OsString> + Clone,
{
    let mut matches = match Cli::command().try_get_matches_from(argv) {
        Ok(matches) => matches,
        Err(e) => {
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    Ok(Outcome::Print(e.render().to_string()))
                }
                _ => Err(UsageError(one_line(&e.render().to_string()))),
            };
        }
    };
    state_flags::refuse_where_not_applicable(&matches)?;
    let mut cli = Cli::from_arg_matches_mut(&mut matches)
        .map_err(|e| UsageError(one_line(&e.render().to_string())))?;
    if let Some(command) = &mut cli.command {
        command.take_state(&cli.support, &cli.drive);
    }
    let params = cli.params.resolve().map_err(|err| {
        let flag = args::flag_of(err.field, cli.params.beta_rad.is_none());
        UsageError::invalid_for(flag, err)
    })?;
    match cli.command {
        None if cli.params.is_empty() => Ok(Outcome::OpenApp(crate::app::Start::Restore)),
        None => Ok(Outcome::OpenApp(crate::app::Start::At(params))),
        Some(command) => {
            progress::install_interrupt_handler();
            output::execute(&command, &params).map(Outcome::Print)
        }
    }
}

/// Clap's message folded into one line: the lines up to the first blank one, without the
/// usage and help hints.
fn one_line(rendered: &str) -> String {
    rendered
        .lines()
        .take_while(|l| !l.trim().is_empty())
        .map(str::trim)
        .collect::<Vec<_>>()
        .join(" ")
}

/// Writes the outcome's text to stdout; a closed pipe (`| head`) is not an error.
pub fn print(text: &str) -> std::io::Result<()> {
    let mut out = std::io::stdout().lock();
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        other => other,
    }
}
