//! The command-line front end: JSON schemas of every subcommand, and bad input.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use std::process::Command;

use common::cli::{json, keys, num, run};
use serde_json::Value;

#[test]
fn equilibria_schema_and_values() {
    let v = json(&["equilibria"]);
    assert_eq!(
        keys(&v),
        [
            "coefficients",
            "equilibria",
            "params",
            "potential_constant",
            "separatrix_energies"
        ]
    );
    assert_eq!(
        keys(&v["params"]),
        ["a", "beta_deg", "e", "g", "m", "omega2", "r", "x0"]
    );
    assert_eq!(num(&v["params"]["beta_deg"]), 60.0);
    assert_eq!(
        keys(&v["coefficients"]),
        ["k_a", "k_c", "k_g", "lambda", "omega_sq", "psi"]
    );
    let eq = v["equilibria"].as_array().unwrap();
    assert_eq!(eq.len(), 4, "figure-eight by default");
    for e in eq {
        assert_eq!(keys(e), ["energy", "kind", "phi", "v2"]);
        let kind = e["kind"].as_str().unwrap();
        assert!(["center", "saddle", "degenerate"].contains(&kind));
        assert_eq!(kind == "center", num(&e["v2"]) > 0.0);
    }
    let lambda = num(&v["coefficients"]["lambda"]);
    let centre = eq
        .iter()
        .find(|e| e["kind"] == "center" && num(&e["phi"]) > 0.0)
        .unwrap();
    assert!((num(&centre["phi"]) - lambda.acos()).abs() < 1e-12);
    assert_eq!(v["separatrix_energies"].as_array().unwrap().len(), 2);
}

#[test]
fn undefined_paper_constants_are_null() {
    let v = json(&["equilibria", "--preset", "tilted-pendulum"]);
    for k in ["omega_sq", "lambda", "psi"] {
        assert!(v["coefficients"][k].is_null(), "{k}");
    }
    let v = json(&["equilibria", "--omega2", "0"]);
    assert!(v["coefficients"]["lambda"].is_null());
}

#[test]
fn presets_and_overrides() {
    let out = run(&["presets"]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let names: Vec<&str> = text
        .lines()
        .map(|l| l.split_whitespace().next().unwrap())
        .collect();
    assert_eq!(
        names,
        [
            "heavy-pendulum",
            "figure-eight",
            "tilted-eight",
            "one-sided-separatrix",
            "double-figure-eight",
            "tilted-pendulum"
        ]
    );
    // A preset first, explicit flags override it; flags before or after the subcommand.
    let v = json(&[
        "--preset",
        "double-figure-eight",
        "equilibria",
        "--omega2",
        "13",
    ]);
    assert_eq!(num(&v["params"]["e"]), 0.01);
    assert_eq!(num(&v["params"]["omega2"]), 13.0);
    let v = json(&["equilibria", "--beta-rad", "0.5"]);
    assert!((num(&v["params"]["beta_deg"]) - 0.5f64.to_degrees()).abs() < 1e-12);
    let v = json(&["equilibria", "--preset", "one-sided-separatrix"]);
    let eq = v["equilibria"].as_array().unwrap();
    assert_eq!(eq.len(), 2);
}

#[test]
fn simulate_schema_samples_and_formats() {
    let v = json(&[
        "simulate", "--phi0", "-1.2", "--dphi0", "-3", "--t-end", "2", "--a", "-0.01",
    ]);
    assert_eq!(keys(&v), ["samples"]);
    let s = v["samples"].as_array().unwrap();
    assert_eq!(s.len(), 101, "default sample count");
    for (k, sample) in s.iter().enumerate() {
        assert_eq!(keys(sample), ["dphi", "energy", "phi", "t"]);
        assert!((num(&sample["t"]) - 2.0 * k as f64 / 100.0).abs() < 1e-15);
    }
    assert_eq!(num(&s[0]["phi"]), -1.2);
    assert_eq!(num(&s[100]["t"]), 2.0);
    let e0 = num(&s[0]["energy"]);
    assert!(
        s.iter()
            .all(|x| (num(&x["energy"]) - e0).abs() < 1e-7 * e0.abs())
    );

    // A rotation keeps counting: φ is not wrapped.
    let v = json(&[
        "simulate",
        "--phi0",
        "0",
        "--dphi0",
        "20",
        "--t-end",
        "5",
        "--samples",
        "11",
    ]);
    let last = num(&v["samples"][10]["phi"]);
    assert!(last > 50.0, "φ = {last}");

    // Symplectic and adaptive agree; CSV has the documented header.
    let a = json(&[
        "simulate",
        "--phi0",
        "1",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "5",
    ]);
    let b = json(&[
        "simulate",
        "--phi0",
        "1",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "5",
        "--method",
        "symplectic",
        "--dt",
        "1e-4",
    ]);
    for k in 0..5 {
        assert!((num(&a["samples"][k]["phi"]) - num(&b["samples"][k]["phi"])).abs() < 1e-9);
    }
    let out = run(&[
        "simulate",
        "--phi0",
        "1",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "3",
        "--format",
        "csv",
    ]);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines[0], "t,phi,dphi,energy");
    assert_eq!(lines.len(), 4);
    let fields: Vec<f64> = lines[3].split(',').map(|f| f.parse().unwrap()).collect();
    assert_eq!(fields[0], 1.0);
    assert!((fields[1] - num(&a["samples"][4]["phi"])).abs() < 1e-12);
}

#[test]
fn period_schema() {
    let v = json(&["period", "--phi0", "1.0", "--dphi0", "0"]);
    assert_eq!(keys(&v), ["center_phi", "kind", "period_s"]);
    assert_eq!(v["kind"], "libration");
    assert!(num(&v["center_phi"]) > 0.78 && num(&v["center_phi"]) < 0.79);
    let v = json(&["period", "--phi0", "0", "--dphi0", "20"]);
    assert_eq!(v["kind"], "rotation");
    assert!(num(&v["period_s"]) > 0.0);
    assert!(v["center_phi"].is_null());
    let v = json(&["period", "--phi0", "0", "--dphi0", "0"]);
    assert_eq!(v["kind"], "equilibrium");
    assert!(v["period_s"].is_null());
    let v = json(&["period", "--phi0", "0.1", "--dphi0", "9"]);
    assert_eq!(v["kind"], "libration");
    assert!(v["center_phi"].is_null(), "around the whole eight");
}

#[test]
fn reactions_schema() {
    let v = json(&[
        "reactions",
        "--phi",
        "0",
        "--dphi",
        "0",
        "--omega2",
        "0",
        "--m",
        "2",
    ]);
    assert_eq!(keys(&v), ["F", "F_kin", "M", "M_kin", "tau_drive"]);
    let f: Vec<f64> = v["F"].as_array().unwrap().iter().map(num).collect();
    assert_eq!(f.len(), 3);
    assert!(f[0].abs() < 1e-12 && f[1].abs() < 1e-12 && (f[2] - 2.0 * 9.81).abs() < 1e-12);
    assert_eq!(num(&v["M"][0]), 0.0);
}

/// Every bad input: exit status 2, nothing on stdout, one line on stderr naming the flag.
#[test]
fn bad_input_is_one_line_and_exit_2() {
    let sim = ["simulate", "--phi0", "0", "--dphi0", "1", "--t-end", "1"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v: Vec<&'static str> = sim.to_vec();
        v.extend_from_slice(extra);
        v
    };
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["equilibria", "--r", "0"], "--r"),
        (vec!["equilibria", "--e", "nan"], "--e"),
        (vec!["equilibria", "--omega2", "inf"], "--omega2"),
        (vec!["equilibria", "--beta-deg", "abc"], "--beta-deg"),
        (vec!["equilibria", "--beta-deg", "400"], "--beta-deg"),
        (vec!["equilibria", "--beta-deg", "-5"], "--beta-deg"),
        (
            vec!["simulate", "--phi0", "0", "--dphi0", "1", "--t-end", "-1"],
            "--t-end",
        ),
        (with(&["--samples", "0"]), "--samples"),
        (with(&["--samples", "1e12"]), "--samples"),
        (with(&["--samples", "1000000000000"]), "--samples"),
        (with(&["--tol", "0"]), "--tol"),
        (with(&["--dt", "-1"]), "--dt"),
        (with(&["--method", "euler"]), "--method"),
        (
            vec!["simulate", "--phi0", "nan", "--dphi0", "1", "--t-end", "1"],
            "--phi0",
        ),
        (vec!["simulate", "--phi0", "0", "--dphi0", "1"], "--t-end"),
        (vec!["equilibria", "--foo"], "--foo"),
        (vec!["equilibria", "--preset", "nope"], "--preset"),
        (vec!["reactions", "--phi", "x", "--dphi", "0"], "--phi"),
        (vec!["equilibria", "--m", "0"], "--m"),
        (vec!["equilibria", "--g", "-9.81"], "--g"),
        (vec!["frobnicate"], "frobnicate"),
    ];
    for (args, flag) in cases {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        assert!(out.stdout.is_empty(), "{args:?} printed on stdout");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        if !["--foo", "frobnicate", "--t-end"].contains(&flag) || args.contains(&"-1") {
            assert!(
                err.contains("allowed") || err.contains("possible values"),
                "{args:?} does not give the allowed values: {err}"
            );
        }
    }
}

#[test]
fn negative_numbers_are_values() {
    let v = json(&[
        "simulate",
        "--a",
        "-0.01",
        "--phi0",
        "-1.2",
        "--dphi0",
        "-3",
        "--t-end",
        "1",
        "--samples",
        "2",
    ]);
    assert_eq!(num(&v["samples"][0]["phi"]), -1.2);
    assert_eq!(num(&v["samples"][0]["dphi"]), -3.0);
    let v = json(&["equilibria", "--a", "-0.01"]);
    assert_eq!(num(&v["params"]["a"]), -0.01);
}

#[test]
fn help_and_version_succeed() {
    for args in [
        vec!["--help"],
        vec!["simulate", "--help"],
        vec!["--version"],
    ] {
        let out = run(&args);
        assert!(out.status.success(), "{args:?}");
        assert!(!out.stdout.is_empty());
    }
}

#[test]
fn snapshot_writes_a_png_of_the_scene() {
    let dir = std::env::temp_dir().join(format!("gyrorotor-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("scene.png");
    let path = out.to_str().unwrap();
    let v = json(&[
        "snapshot",
        "--preset",
        "tilted-eight",
        "--out",
        path,
        "--width",
        "200",
        "--height",
        "120",
        "--phi",
        "0.5",
        "--t",
        "0.2",
    ]);
    assert_eq!(v["width"], 200);
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    // IHDR: width and height, big-endian, at bytes 16..24.
    assert_eq!(u32::from_be_bytes(bytes[16..20].try_into().unwrap()), 200);
    assert_eq!(u32::from_be_bytes(bytes[20..24].try_into().unwrap()), 120);
    for (args, flag) in [
        (vec!["snapshot", "--out", path, "--width", "0"], "--width"),
        (
            vec!["snapshot", "--out", path, "--height", "abc"],
            "--height",
        ),
        (vec!["snapshot", "--out", "/nonexistent-dir/x.png"], "--out"),
        (vec!["snapshot", "--out", "picture.jpg"], "--out"),
    ] {
        let o = run(&args);
        assert_eq!(o.status.code(), Some(2), "{args:?}");
        assert!(o.stdout.is_empty());
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(flag), "{err}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn snapshot_of_the_whole_app() {
    let dir = std::env::temp_dir().join(format!("gyrorotor-cli-app-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("app.png");
    let path = out.to_str().unwrap();
    // The default view is the whole app.
    json(&[
        "snapshot",
        "--preset",
        "figure-eight",
        "--out",
        path,
        "--width",
        "960",
        "--height",
        "600",
        "--t",
        "0.5",
    ]);
    let bytes = std::fs::read(&out).unwrap();
    assert_eq!(u32::from_be_bytes(bytes[16..20].try_into().unwrap()), 960);
    assert_eq!(u32::from_be_bytes(bytes[20..24].try_into().unwrap()), 600);
    assert!(
        bytes.len() > 20_000,
        "a full UI, not a blank image ({} bytes)",
        bytes.len()
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_failed_snapshot_leaves_the_old_file_untouched() {
    let dir = common::cli::scratch_dir("cli-keep");
    let keep = dir.join("keep.png");
    let old = b"the figure of last week".to_vec();
    std::fs::write(&keep, &old).unwrap();
    let path = keep.to_str().unwrap();
    // No adapter: the DirectX 12 backend does not exist on this platform.
    for view in ["scene", "app"] {
        let o = Command::new(env!("CARGO_BIN_EXE_gyrorotor"))
            .env("WGPU_BACKEND", "dx12")
            .args([
                "snapshot", "--view", view, "--out", path, "--width", "64", "--height", "48",
            ])
            .output()
            .unwrap();
        let err = String::from_utf8(o.stderr).unwrap();
        assert_eq!(o.status.code(), Some(2), "{view}: {err}");
        assert!(o.stdout.is_empty());
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.starts_with("error: cannot render: "), "{err}");
        assert_eq!(
            std::fs::read(&keep).unwrap(),
            old,
            "{view}: keep.png changed"
        );
        assert_eq!(
            common::cli::dir_entries(&dir),
            ["keep.png"],
            "{view}: a file was left behind"
        );
    }
    // The render succeeds but the file cannot replace a directory of that name: an error
    // after the picture was written to the temporary file, which goes.
    let taken = dir.join("taken.png");
    std::fs::create_dir(&taken).unwrap();
    let o = run(&[
        "snapshot",
        "--view",
        "scene",
        "--out",
        taken.to_str().unwrap(),
        "--width",
        "64",
        "--height",
        "48",
    ]);
    let err = String::from_utf8(o.stderr).unwrap();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("--out"), "{err}");
    assert_eq!(common::cli::dir_entries(&dir), ["keep.png", "taken.png"]);
    assert!(taken.is_dir());
    // And a good render replaces the old file whole.
    json(&[
        "snapshot", "--view", "scene", "--out", path, "--width", "64", "--height", "48",
    ]);
    assert_eq!(&std::fs::read(&keep).unwrap()[1..4], b"PNG");
    assert_eq!(common::cli::dir_entries(&dir), ["keep.png", "taken.png"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn snapshot_prints_the_path_as_json_whatever_it_contains() {
    let dir = common::cli::scratch_dir("cli-json").join("a \"quoted\" dir\\with back\\slashes");
    std::fs::create_dir_all(&dir).unwrap();
    // "café" with a combining acute accent (e + U+0301), spaces, quotes, a tab-free name.
    let out = dir.join("cafe\u{301} au \"lait\" \\ 1.png");
    let path = out.to_str().unwrap();
    let v = json(&[
        "snapshot", "--view", "scene", "--out", path, "--width", "32", "--height", "24",
    ]);
    assert_eq!(v["out"].as_str(), Some(path), "{v}");
    assert_eq!(keys(&v), ["height", "out", "width"]);
    assert_eq!(v["width"], 32);
    assert!(out.is_file());
    std::fs::remove_dir_all(dir.parent().unwrap()).unwrap();
}

#[cfg(unix)]
#[test]
fn a_path_that_is_not_utf8_still_gives_valid_json() {
    use std::os::unix::ffi::OsStrExt as _;
    let dir = common::cli::scratch_dir("cli-non-utf8");
    let out = dir.join(std::ffi::OsStr::from_bytes(b"fig\xff.png"));
    let o = Command::new(env!("CARGO_BIN_EXE_gyrorotor"))
        .arg("snapshot")
        .args([
            "--view", "scene", "--width", "32", "--height", "24", "--out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    let shown = v["out"].as_str().unwrap();
    assert!(shown.ends_with("fig\u{fffd}.png"), "{shown}");
    assert!(out.is_file());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_scene_snapshot_shows_the_disc_far_out_on_the_shaft() {
    let dir = common::cli::scratch_dir("cli-far-disc");
    let out = dir.join("far.png");
    json(&[
        "snapshot",
        "--view",
        "scene",
        "--x0",
        "1000",
        "--out",
        out.to_str().unwrap(),
        "--width",
        "320",
        "--height",
        "200",
    ]);
    let image = image::open(&out).unwrap().to_rgba8();
    // The disc's orange (lit or shaded), not the red, green or blue markers.
    let disc_px = image
        .pixels()
        .filter(|c| {
            let [r, g, b] = [c[0], c[1], c[2]].map(i32::from);
            r > 110 && r > g + 25 && g > b + 25
        })
        .count();
    assert!(disc_px >= 100, "{disc_px} disc pixels");
    std::fs::remove_dir_all(&dir).unwrap();
}
