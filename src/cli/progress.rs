//! Progress of the long commands (atlas, poincare, period-energy, figure) on stderr, and what
//! an interrupt does.
//!
//! A bar (indicatif) shows the work done and the time left, only where stderr is a terminal:
//! piped or redirected (scripts, tests), nothing is drawn, so stdout and stderr are
//! byte-for-byte those of a run without it. The bar is cleared when the command ends.
//!
//! Ctrl-C (SIGINT), SIGTERM and SIGHUP end the command at once with exit status 128 + the
//! signal's number (130 for Ctrl-C), after removing the temporary files of outputs not yet
//! complete ([`crate::atomic_file`]): an interrupted `figure` or `snapshot` leaves the old
//! file (or none) and no temporary file.

use std::io::IsTerminal as _;
use std::sync::Once;
use std::time::Duration;

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};

/// The exit status of a command ended by Ctrl-C (128 + SIGINT, as shells report it).
pub const INTERRUPTED_STATUS: i32 = 130;

/// How often the bar is redrawn while no work is reported (the time keeps running).
const TICK: Duration = Duration::from_millis(200);

/// A progress bar on stderr over `total` units of work, drawn only where stderr is a terminal.
#[derive(Debug)]
pub(super) struct Progress {
    bar: Option<ProgressBar>,
}

impl Progress {
    /// A bar for `total` units named `unit` (`cells`, `points`, …) of the work `what`
    /// (`atlas`, …); hidden where stderr is not a terminal or there is nothing to do.
    pub(super) fn new(what: &str, total: u64, unit: &str) -> Self {
        if total == 0 || !std::io::stderr().is_terminal() {
            return Self { bar: None };
        }
        // Within 80 columns for the names used here.
        let template = format!(
            "{what} [{{bar:24}}] {{human_pos}}/{{human_len}} {unit}, {{percent}} %, about {{eta}} left"
        );
        // A template error is a bug in the text above: then the default style.
        let style = ProgressStyle::with_template(&template).map_or_else(
            |_| ProgressStyle::default_bar(),
            |s| s.progress_chars("=> "),
        );
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::stderr())
            .with_style(style);
        bar.enable_steady_tick(TICK);
        Self { bar: Some(bar) }
    }

    /// Whether a bar is drawn (stderr is a terminal).
    #[cfg(test)]
    pub(super) fn is_drawn(&self) -> bool {
        self.bar.is_some()
    }

    /// `n` more units done (from any thread).
    pub(super) fn inc(&self, n: u64) {
        if let Some(bar) = &self.bar {
            bar.inc(n);
        }
    }
}

impl Drop for Progress {
    /// Done (or abandoned on an error): the bar goes, the terminal line is clean again.
    fn drop(&mut self) {
        if let Some(bar) = self.bar.take() {
            bar.finish_and_clear();
        }
    }
}

/// Installs the interrupt handler once per process (Ctrl-C, SIGTERM, SIGHUP, each unless the
/// process was started with it ignored; Unix): a thread
/// that waits for the signal, removes the pending temporary files, says so in one line on
/// stderr and ends the process with 128 + the signal's number ([`INTERRUPTED_STATUS`] for
/// Ctrl-C), as a process killed by it would report. Where the handler cannot be installed
/// (no pipe, no thread) the signal keeps its default action.
pub(super) fn install_interrupt_handler() {
    static INSTALL: Once = Once::new();
    INSTALL.call_once(|| {
        #[cfg(unix)]
        {
            use signal_hook::consts::signal::{SIGHUP, SIGINT, SIGTERM};
            // A signal the caller set to be ignored stays ignored (`nohup`, a shell's
            // background job): where the set of ignored signals cannot be read (no /proc),
            // SIGHUP is left alone.
            let ignored = ignored_signals();
            let caught: Vec<i32> = [SIGINT, SIGTERM, SIGHUP]
                .into_iter()
                .filter(|&s| match ignored {
                    Some(mask) => mask & (1 << (s - 1)) == 0,
                    None => s != SIGHUP,
                })
                .collect();
            if caught.is_empty() {
                return;
            }
            let Ok(mut signals) = signal_hook::iterator::Signals::new(caught) else {
                return;
            };
            // Where the thread cannot start, the closure and `signals` with it are dropped,
            // which unregisters the handlers: the signals keep their default action.
            let _ = std::thread::Builder::new()
                .name("interrupt".into())
                .spawn(move || {
                    if let Some(signal) = signals.forever().next() {
                        interrupted(signal);
                    }
                });
        }
    });
}

/// The signals this process ignores, as the bit mask of `SigIgn` in /proc/self/status (bit
/// n − 1 for signal n); `None` where it cannot be read (not Linux).
#[cfg(unix)]
fn ignored_signals() -> Option<u64> {
    sig_ign_mask(&std::fs::read_to_string("/proc/self/status").ok()?)
}

/// The `SigIgn:` mask of a /proc/PID/status text (hexadecimal).
#[cfg(unix)]
fn sig_ign_mask(status: &str) -> Option<u64> {
    let mask = status.lines().find_map(|l| l.strip_prefix("SigIgn:"))?;
    u64::from_str_radix(mask.trim(), 16).ok()
}

/// Ends the process after `signal`: temporary files removed first.
#[cfg(unix)]
fn interrupted(signal: i32) -> ! {
    // Held until the process ends: no temporary file is created or renamed after.
    let (_removed, _pending) = crate::atomic_file::remove_pending();
    if std::io::stderr().is_terminal() {
        // Off the progress bar's line.
        eprintln!();
    }
    eprintln!("error: interrupted");
    std::process::exit(128 + signal);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[cfg(unix)]
    #[test]
    fn the_ignored_signals_are_read() {
        // As `nohup` leaves it (SIGHUP, bit 0) in a shell's background job (SIGINT, SIGQUIT:
        // bits 1, 2).
        let status = "Name:\tgyrorotor\nSigBlk:\t0000000000000000\nSigIgn:\t0000000000000007\nSigCgt:\t0000000000004000\n";
        assert_eq!(sig_ign_mask(status), Some(0b111));
        assert_eq!(sig_ign_mask("Name:\tx\n"), None);
        #[cfg(target_os = "linux")]
        assert!(ignored_signals().is_some());
    }

    #[test]
    fn without_a_terminal_nothing_is_drawn() {
        // The tests' stderr is captured (a pipe), as in scripts.
        if !std::io::stderr().is_terminal() {
            let p = Progress::new("atlas", 100, "cells");
            assert!(!p.is_drawn());
            p.inc(5);
        }
        assert!(!Progress::new("atlas", 0, "cells").is_drawn());
    }
}
