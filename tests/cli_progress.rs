//! Long commands on a terminal and when interrupted (issue 18, §6): a progress bar on stderr
//! where stderr is a terminal, nothing otherwise; Ctrl-C (SIGINT) or SIGTERM leaves no
//! partial output file and no temporary file.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use std::path::Path;
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use common::cli::{dir_entries, run, scratch_dir};

const BIN: &str = env!("CARGO_BIN_EXE_gyrorotor");

/// A grid that takes a few seconds.
const ATLAS: [&str; 17] = [
    "atlas", "--x", "omega2", "--x-from", "0", "--x-to", "80", "--y", "a", "--y-from", "-0.02",
    "--y-to", "0.02", "--nx", "300", "--ny", "300",
];

/// `cmd` run with its stdin, stdout and stderr on a pseudo-terminal (util-linux `script`),
/// stdout sent to `stdout_file`; returns what the terminal showed (stderr), or `None` where
/// `script` is not installed.
fn on_a_terminal(args: &[&str], stdout_file: &Path) -> Option<String> {
    let mut line = String::from(BIN);
    for a in args {
        line.push_str(&format!(" '{a}'"));
    }
    line.push_str(&format!(" > '{}'", stdout_file.display()));
    let out = Command::new("script")
        .args(["-q", "-e", "-c", &line, "/dev/null"])
        .env("TERM", "xterm")
        .stdin(Stdio::null())
        .output()
        .ok()?;
    assert!(
        out.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    Some(String::from_utf8_lossy(&out.stdout).into_owned())
}

#[test]
fn a_long_command_shows_its_progress_on_a_terminal_and_prints_the_same() {
    let dir = scratch_dir("progress-tty");
    let stdout_file = dir.join("atlas.json");
    let Some(terminal) = on_a_terminal(&ATLAS, &stdout_file) else {
        panic!("util-linux `script` is needed for this test (bsdutils)");
    };
    assert!(
        terminal.contains("atlas [") && terminal.contains("cells") && terminal.contains("left"),
        "no progress bar: {terminal:?}"
    );
    // The cells done, out of 300 × 300.
    assert!(terminal.contains("/90,000 cells"), "{terminal:?}");
    // stdout is the same JSON as without a terminal, byte for byte.
    let piped = run(&ATLAS);
    assert!(piped.status.success());
    assert!(piped.stderr.is_empty(), "nothing drawn on a pipe");
    assert_eq!(std::fs::read(&stdout_file).unwrap(), piped.stdout);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn without_a_terminal_long_commands_write_nothing_on_stderr() {
    let dir = scratch_dir("progress-pipe");
    let csv = dir.join("section.csv");
    for args in [
        vec![
            "poincare",
            "--mod-depth",
            "0.1",
            "--mod-omega",
            "10",
            "--starts",
            "4",
            "--periods",
            "50",
        ],
        vec!["period-energy", "--samples", "200"],
        vec!["figure", "phase-plane", "--out", csv.to_str().unwrap()],
        vec![
            "figure",
            "poincare",
            "--drive",
            "modulated",
            "--mod-depth",
            "0.1",
            "--mod-omega",
            "10",
            "--starts",
            "4",
            "--periods",
            "20",
            "--out",
            csv.to_str().unwrap(),
        ],
    ] {
        let out = run(&args);
        assert!(out.status.success(), "{args:?}");
        assert!(out.stderr.is_empty(), "{args:?}: {:?}", out.stderr);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Waits until `dir` holds a temporary file (`.NAME.PID-N.tmp`), at most `limit`.
fn wait_for_temp_file(child: &mut Child, dir: &Path, limit: Duration) {
    let poll = Duration::from_millis(20);
    // Counted in polls (clippy.toml bans std::time::Instant, which panics on wasm32).
    for _ in 0..=limit.as_millis() / poll.as_millis() {
        if dir_entries(dir).iter().any(|n| n.ends_with(".tmp")) {
            return;
        }
        assert!(
            child.try_wait().unwrap().is_none(),
            "the command ended before writing"
        );
        std::thread::sleep(poll);
    }
    panic!("no temporary file in {dir:?} after {limit:?}");
}

/// Whether this test process ignores signal `number` (then so does every child it starts):
/// `SigIgn` of /proc/self/status.
fn ignored_here(number: i32) -> bool {
    let status = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    status
        .lines()
        .find_map(|l| l.strip_prefix("SigIgn:"))
        .and_then(|m| u64::from_str_radix(m.trim(), 16).ok())
        .is_some_and(|mask| mask & (1 << (number - 1)) != 0)
}

/// Sends `signal` (INT, TERM) to the child and waits for it.
fn interrupt(child: &mut Child, signal: &str) -> std::process::ExitStatus {
    let sent = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(sent.success());
    child.wait().unwrap()
}

#[test]
fn an_interrupted_figure_leaves_no_partial_or_temporary_file() {
    let dir = scratch_dir("interrupt");
    let old = dir.join("old.csv");
    std::fs::write(&old, "the old file\n").unwrap();
    // Exit status 128 + the signal's number, as a shell reports a process it killed.
    for (signal, number, target) in [("INT", 2, "new.csv"), ("TERM", 15, "old.csv")] {
        if ignored_here(number) {
            // Run in the background of a shell (or under nohup for TERM): the command
            // inherits the signal ignored, and keeps it so (the test below).
            eprintln!("SIG{signal} is ignored by this test process: not sent");
            continue;
        }
        let out = dir.join(target);
        // A section of 200 000 points: about ten seconds, computed after the temporary file
        // beside the target is created (the place is checked first).
        let mut child = Command::new(BIN)
            .args(section_figure_args(200, &out))
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        wait_for_temp_file(&mut child, &dir, Duration::from_secs(30));
        std::thread::sleep(Duration::from_millis(100));
        let status = interrupt(&mut child, signal);
        assert_eq!(status.code(), Some(128 + number), "{signal}: {status:?}");
        let mut stderr = String::new();
        std::io::Read::read_to_string(&mut child.stderr.take().unwrap(), &mut stderr).unwrap();
        assert_eq!(stderr, "error: interrupted\n", "{signal}");
        // No temporary file, no partial target; an existing target untouched.
        assert_eq!(dir_entries(&dir), ["old.csv"], "{signal}");
        assert_eq!(std::fs::read_to_string(&old).unwrap(), "the old file\n");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `figure poincare` of `starts` × 1000 periods of the modulated drive into `out` (a CSV):
/// long enough to be interrupted while it computes.
fn section_figure_args(starts: u32, out: &std::path::Path) -> Vec<String> {
    let starts = starts.to_string();
    let out = out.to_str().unwrap();
    [
        "figure",
        "poincare",
        "--drive",
        "modulated",
        "--mod-depth",
        "0.1",
        "--mod-omega",
        "10",
        "--starts",
        &starts,
        "--periods",
        "1000",
        "--out",
        out,
    ]
    .map(str::to_owned)
    .to_vec()
}

/// A signal the caller ignores stays ignored (`nohup`, a shell's background jobs): the
/// command runs to the end and writes its file.
#[test]
fn a_signal_the_caller_ignores_does_not_end_the_command() {
    let dir = scratch_dir("ignored-signal");
    let out = dir.join("s.csv");
    let mut child = Command::new("sh")
        .args(["-c", r#"trap "" HUP; exec "$0" "$@""#, BIN])
        .args(section_figure_args(40, &out))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    wait_for_temp_file(&mut child, &dir, Duration::from_secs(30));
    let status = interrupt(&mut child, "HUP");
    assert!(status.success(), "{status:?}");
    assert_eq!(dir_entries(&dir), ["s.csv"]);
    std::fs::remove_dir_all(&dir).unwrap();
}
