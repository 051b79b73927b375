//! The state's flags that not every subcommand takes (`--support`, `--j2`, `--drive` and its
//! numbers) follow one rule: accepted before or after the subcommand wherever they apply,
//! refused with exit status 2 and one line naming the flag where they do not. And an error
//! quotes a number as it was typed.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::cli::{refused, run};

const SUPPORT: [&str; 4] = ["--support", "free", "--j2", "0.02"];
const RAMP: [&str; 6] = ["--drive", "ramp", "--omega2-end", "50", "--ramp-s", "10"];

/// The command with `flags` before the subcommand, and with them after it: the same bytes on
/// stdout and stderr and the same exit status. Returns the exit status.
fn same_before_and_after(subcommand: &[&str], flags: &[&str]) -> Option<i32> {
    let before: Vec<&str> = flags.iter().chain(subcommand).copied().collect();
    let after: Vec<&str> = subcommand.iter().chain(flags).copied().collect();
    let (b, a) = (run(&before), run(&after));
    assert_eq!(
        String::from_utf8_lossy(&b.stderr),
        String::from_utf8_lossy(&a.stderr),
        "{before:?} / {after:?}"
    );
    assert_eq!(b.stdout, a.stdout, "{before:?} / {after:?}");
    assert_eq!(b.status.code(), a.status.code(), "{before:?} / {after:?}");
    b.status.code()
}

const SIMULATE: [&str; 9] = [
    "simulate",
    "--phi0",
    "0.5",
    "--dphi0",
    "0",
    "--t-end",
    "1",
    "--samples",
    "3",
];
const REACTIONS: [&str; 5] = ["reactions", "--phi", "0.5", "--dphi", "2"];

#[test]
fn the_support_is_taken_before_and_after_the_subcommand() {
    assert_eq!(same_before_and_after(&SIMULATE, &SUPPORT), Some(0));
    assert_eq!(same_before_and_after(&["equilibria"], &SUPPORT), Some(0));
    assert_eq!(same_before_and_after(&REACTIONS, &SUPPORT), Some(0));
    // Before the subcommand it is the free support's output, not the driven one's.
    let free = run(&[
        "--support",
        "free",
        "simulate",
        "--phi0",
        "0.5",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "3",
    ]);
    assert!(free.status.success());
    let v: serde_json::Value = serde_json::from_slice(&free.stdout).unwrap();
    assert_eq!(v["support"], "free");
    // `figure`'s driven-only views refuse the free support the same way wherever it is
    // written; its phase plane takes it either way.
    let figure = ["figure", "bifurcation", "--out", "never-written.svg"];
    assert_eq!(same_before_and_after(&figure, &SUPPORT), Some(2));
    let dir = std::env::temp_dir().join(format!("gyrorotor-state-flags-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("free.svg");
    let figure = ["figure", "phase-plane", "--out", svg.to_str().unwrap()];
    assert_eq!(same_before_and_after(&figure, &SUPPORT), Some(0));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_programme_is_taken_before_and_after_the_subcommand() {
    assert_eq!(same_before_and_after(&SIMULATE, &RAMP), Some(0));
    let mut reactions = REACTIONS.to_vec();
    reactions.extend(["--t", "5"]);
    assert_eq!(same_before_and_after(&reactions, &RAMP), Some(0));
    let ramped = run(&[
        "--drive",
        "ramp",
        "--omega2-end",
        "50",
        "--ramp-s",
        "10",
        "simulate",
        "--phi0",
        "0.5",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "3",
    ]);
    assert!(ramped.status.success());
    let v: serde_json::Value = serde_json::from_slice(&ramped.stdout).unwrap();
    assert_eq!(v["drive"]["kind"], "ramp");
    // `figure` takes the programme either way (the instantaneous portrait).
    let dir = std::env::temp_dir().join(format!("gyrorotor-state-ramp-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("ramp.svg");
    let figure = ["figure", "phase-plane", "--out", svg.to_str().unwrap()];
    assert_eq!(same_before_and_after(&figure, &RAMP), Some(0));
    std::fs::remove_dir_all(&dir).unwrap();
    // The programme's numbers alone, split around the subcommand.
    let split = run(&[
        "--drive",
        "ramp",
        "simulate",
        "--omega2-end",
        "50",
        "--phi0",
        "0.5",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "3",
        "--ramp-s",
        "10",
    ]);
    assert!(
        split.status.success(),
        "{}",
        String::from_utf8_lossy(&split.stderr)
    );
}

#[test]
fn a_state_flag_where_it_does_not_apply_is_refused_naming_it() {
    let cases: [(&[&str], &str); 9] = [
        (&["presets", "--support", "free"], "'--support'"),
        (&["--support", "free", "presets"], "'--support'"),
        (
            &["period", "--phi0", "1", "--dphi0", "0", "--j2", "1"],
            "'--j2'",
        ),
        (&["--drive", "ramp", "presets"], "'--drive'"),
        (
            &[
                "bifurcation",
                "--param",
                "omega2",
                "--from",
                "1",
                "--to",
                "2",
                "--ramp-s",
                "1",
            ],
            "'--ramp-s'",
        ),
        (&["--omega2-end", "5", "period-energy"], "'--omega2-end'"),
        (&["--mod-depth", "0.1", "presets"], "'--mod-depth'"),
        (
            &[
                "snapshot",
                "--out",
                "never-written.png",
                "--support",
                "free",
            ],
            "'--support'",
        ),
        (
            &[
                "poincare",
                "--mod-depth",
                "0.1",
                "--mod-omega",
                "5",
                "--drive",
                "modulated",
            ],
            "'--drive'",
        ),
    ];
    for (args, flag) in cases {
        let err = refused(args);
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(
            err.starts_with("error: unexpected argument"),
            "{args:?}: {err}"
        );
    }
    // The app (no subcommand) takes the parameters only.
    let err = refused(&["--support", "free"]);
    assert!(err.contains("'--support'"), "{err}");
}

#[test]
fn an_error_quotes_the_number_as_typed() {
    let err = refused(&[
        "bifurcation",
        "--param",
        "omega2",
        "--from",
        "30",
        "--to",
        "1e300",
    ]);
    assert!(
        err.contains("'1e300'") && err.contains("[-10000, 10000] rad/s"),
        "{err}"
    );
    assert!(!err.contains("000000000000000"), "{err}");
    let err = refused(&[
        "bifurcation",
        "--param",
        "a",
        "--from",
        "1e-1",
        "--to",
        "1e-2",
    ]);
    assert!(
        err.contains("'1e-2'") && err.contains("--from (1e-1)"),
        "{err}"
    );
    let err = refused(&[
        "atlas", "--x", "omega2", "--x-from", "0", "--x-to", "1e300", "--y", "a", "--y-from",
        "-0.02", "--y-to", "0.02",
    ]);
    assert!(
        err.contains("'1e300'") && err.contains("[-10000, 10000] rad/s"),
        "{err}"
    );
    assert!(!err.contains("000000000000000"), "{err}");
    // A parser's own error: clap quotes the text already.
    let err = refused(&["--omega2", "1e300", "equilibria"]);
    assert!(err.contains("'1e300'"), "{err}");
}
