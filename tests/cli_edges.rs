//! The command line at the edges of the allowed ranges (issue 9): numbers as programs print
//! them, tiny oscillations, stiff parameters and the step, a constant potential and
//! coefficients that underflow.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::cli::{json, num, refused, run};

/// Every spelling of a number that Python's repr, JSON, C's %g or JavaScript print.
const SPELLINGS: [(&str, f64); 9] = [
    ("-3e-06", -3e-6),
    ("-1E+3", -1e3),
    ("1e+3", 1e3),
    ("-0.0", -0.0),
    (".5", 0.5),
    ("-.5", -0.5),
    ("-6.4e-86", -6.4e-86),
    ("+2.5", 2.5),
    ("1E-2", 1e-2),
];

#[test]
fn every_numeric_flag_reads_every_printed_number() {
    for (text, value) in SPELLINGS {
        // Initial conditions of period and simulate, and the state of reactions.
        let v = json(&[
            "simulate",
            "--phi0",
            text,
            "--dphi0",
            text,
            "--t-end",
            "0.01",
            "--samples",
            "2",
        ]);
        let s0 = &v["samples"][0];
        assert_eq!(num(&s0["phi"]).to_bits(), value.to_bits(), "--phi0 {text}");
        assert_eq!(
            num(&s0["dphi"]).to_bits(),
            value.to_bits(),
            "--dphi0 {text}"
        );
        let v = json(&["period", "--phi0", text, "--dphi0", text]);
        assert!(v["kind"].is_string(), "period {text}");
        json(&["reactions", "--phi", text, "--dphi", text]);
        // Signed parameters take the value as it is.
        for flag in ["--a", "--x0", "--omega2"] {
            let v = json(&["equilibria", flag, text]);
            let key = flag.trim_start_matches("--");
            assert_eq!(num(&v["params"][key]), value, "{flag} {text}");
        }
        // Non-negative parameters: the value where it is allowed, else a range error
        // (never an "unexpected argument").
        for (flag, max) in [("--e", 1e3), ("--g", 1e3), ("--beta-deg", 90.0)] {
            let out = run(&["equilibria", flag, text]);
            let err = String::from_utf8_lossy(&out.stderr);
            assert!(!err.contains("unexpected argument"), "{flag} {text}: {err}");
            if (0.0..=max).contains(&value) {
                assert!(out.status.success(), "{flag} {text}: {err}");
            } else {
                assert!(err.contains("allowed range"), "{flag} {text}: {err}");
            }
        }
    }
    // Times, tolerances, steps and counts as programs print them.
    let v = json(&[
        "simulate",
        "--phi0",
        "1e-1",
        "--dphi0",
        "-0e0",
        "--t-end",
        "1E+0",
        "--samples",
        "1e+1",
        "--tol",
        "1E-10",
        "--method",
        "symplectic",
        "--dt",
        "1e-04",
    ]);
    assert_eq!(v["samples"].as_array().unwrap().len(), 10);
    let v = json(&[
        "simulate",
        "--phi0",
        "0.1",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "5.0",
    ]);
    assert_eq!(v["samples"].as_array().unwrap().len(), 5);
    let err = refused(&[
        "simulate",
        "--phi0",
        "0.1",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "5.5",
    ]);
    assert!(err.contains("--samples") && err.contains("whole"), "{err}");
    // A flag where a value belongs is taken as that value: refused as not a number.
    let err = refused(&["period", "--dphi0", "1", "--phi0", "--x"]);
    assert!(
        err.contains("--phi0") && err.contains("allowed range"),
        "{err}"
    );
}

#[test]
fn a_script_can_feed_one_command_s_json_into_another() {
    // Every equilibrium the JSON lists, fed back as printed, is an equilibrium (at rest).
    for preset in ["figure-eight", "tilted-eight", "double-figure-eight"] {
        let v = json(&["equilibria", "--preset", preset]);
        for e in v["equilibria"].as_array().unwrap() {
            let phi = e["phi"].to_string();
            let p = json(&["period", "--preset", preset, "--phi0", &phi, "--dphi0", "0"]);
            assert_eq!(p["kind"], "equilibrium", "{preset} φ = {phi}");
        }
    }
    // A sample's state, printed by serde, read back.
    let v = json(&[
        "simulate",
        "--phi0",
        "2.5",
        "--dphi0",
        "-1e-5",
        "--t-end",
        "0.37",
        "--samples",
        "2",
    ]);
    let last = &v["samples"][1];
    let (phi, dphi) = (last["phi"].to_string(), last["dphi"].to_string());
    json(&["period", "--phi0", &phi, "--dphi0", &dphi]);
}

#[test]
fn tiny_oscillations_librate_about_their_centre() {
    let eq = json(&["equilibria"]);
    let centres: Vec<(f64, f64)> = eq["equilibria"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|e| e["kind"] == "center")
        .map(|e| (num(&e["phi"]), num(&e["v2"])))
        .collect();
    assert_eq!(centres.len(), 2);
    for (phi_star, v2) in centres {
        let t0 = std::f64::consts::TAU / v2.sqrt();
        // The issue's case (1e-6 at 0.784168474657811, next to the centre) and smaller.
        for (phi0, dphi0) in [
            (0.784168474657811 * phi_star.signum(), 1e-6),
            (phi_star, 1e-6),
            (phi_star, -1e-9),
            (phi_star + 1e-9, 0.0),
            (phi_star - 1e-12, 0.0),
            (phi_star, 1e-300),
        ] {
            let v = json(&[
                "period",
                "--phi0",
                &format!("{phi0:e}"),
                "--dphi0",
                &format!("{dphi0:e}"),
            ]);
            assert_eq!(v["kind"], "libration", "({phi0}, {dphi0}): {v}");
            assert_eq!(num(&v["center_phi"]), phi_star, "({phi0}, {dphi0})");
            let t = num(&v["period_s"]);
            assert!(
                (t - t0).abs() <= 1e-9 * t0,
                "({phi0}, {dphi0}): T = {t}, T0 = {t0}"
            );
        }
    }
}

#[test]
fn stiff_parameters_get_a_stable_step() {
    let stiff = [
        "--omega2",
        "10000",
        "--beta-deg",
        "90",
        "--phi0",
        "0.1",
        "--dphi0",
        "0",
        "--t-end",
        "1",
        "--samples",
        "201",
        "--method",
        "symplectic",
    ];
    let mut args = vec!["simulate"];
    args.extend_from_slice(&stiff);
    let v = json(&args);
    let samples = v["samples"].as_array().unwrap();
    let e0 = num(&samples[0]["energy"]);
    let eq = json(&["equilibria", "--omega2", "10000", "--beta-deg", "90"]);
    let c = &eq["coefficients"];
    let scale = num(&c["k_g"]).abs() + num(&c["k_c"]).abs() + num(&c["k_a"]).abs();
    let worst = samples
        .iter()
        .map(|s| (num(&s["energy"]) - e0).abs() / scale)
        .fold(0.0, f64::max);
    assert!(worst <= 1e-6, "relative energy error {worst:e}");

    // An explicit step beyond the stable one is refused, naming --dt and the largest one.
    args.extend_from_slice(&["--dt", "0.001"]);
    let err = refused(&args);
    assert!(
        err.contains("--dt") && err.contains("largest step"),
        "{err}"
    );
    let largest: f64 = err
        .split("largest step accepted here is ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("no step in: {err}"));
    assert!(largest > 1e-5 && largest < 1e-3, "{largest}");
    // That step is accepted, and it keeps the motion bounded.
    let mut ok = vec!["simulate"];
    ok.extend_from_slice(&stiff);
    let text = format!("{largest:e}");
    ok.extend_from_slice(&["--dt", &text]);
    let v = json(&ok);
    let worst = v["samples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| (num(&s["energy"]) - e0).abs() / scale)
        .fold(0.0, f64::max);
    assert!(worst < 0.1, "at the largest accepted step: {worst:e}");
}

#[test]
fn constant_potential() {
    let v = json(&["equilibria", "--e", "0", "--beta-deg", "90"]);
    let c = &v["coefficients"];
    assert_eq!(
        (num(&c["k_g"]), num(&c["k_c"]), num(&c["k_a"])),
        (0.0, 0.0, 0.0)
    );
    assert_eq!(v["potential_constant"], true);
    assert!(v["equilibria"].as_array().unwrap().is_empty());
    assert!(v["separatrix_energies"].as_array().unwrap().is_empty());
    assert!(c["omega_sq"].is_null() && c["lambda"].is_null() && c["psi"].is_null());
    let constant = ["--e", "0", "--beta-deg", "90"];
    let period = |phi0: &str, dphi0: &str| {
        let mut a = vec!["period", "--phi0", phi0, "--dphi0", dphi0];
        a.extend_from_slice(&constant);
        json(&a)
    };
    let v = period("0.3", "-2.5");
    assert_eq!(v["kind"], "rotation");
    let t = num(&v["period_s"]);
    assert!((t - std::f64::consts::TAU / 2.5).abs() <= 1e-14 * t, "{t}");
    let v = period("0.3", "0");
    assert_eq!(v["kind"], "equilibrium");
    assert!(v["period_s"].is_null());
    // ω2 = 0 and g = 0 give the same; the default has a potential.
    let v = json(&["equilibria", "--omega2", "0", "--g", "0"]);
    assert_eq!(v["potential_constant"], true);
    assert_eq!(json(&["equilibria"])["potential_constant"], false);
}

#[test]
fn every_output_is_consistent_with_itself() {
    // Ω² underflows to a subnormal: still four equilibria, as for any k_c > 0 with g = a = 0.
    for omega2 in ["1e-161", "1e-155", "1e-100", "3e-5"] {
        let v = json(&["equilibria", "--omega2", omega2, "--g", "0"]);
        let c = &v["coefficients"];
        assert!(num(&c["omega_sq"]) > 0.0, "{omega2}");
        let eq = v["equilibria"].as_array().unwrap();
        assert_eq!(eq.len(), 4, "ω2 = {omega2}: {v}");
        let kind_at = |phi: f64| {
            eq.iter()
                .find(|e| (num(&e["phi"]) - phi).abs() < 1e-12)
                .map(|e| e["kind"].as_str().unwrap().to_owned())
        };
        let half_pi = std::f64::consts::FRAC_PI_2;
        assert_eq!(kind_at(half_pi).as_deref(), Some("center"), "{omega2}");
        assert_eq!(kind_at(-half_pi).as_deref(), Some("center"), "{omega2}");
        assert_eq!(kind_at(0.0).as_deref(), Some("saddle"), "{omega2}");
        assert_eq!(kind_at(-std::f64::consts::PI).as_deref(), Some("saddle"));
    }
    // Over a sweep of edge values: a non-null Ω² comes with at least two equilibria, and a
    // potential that is not constant has some.
    for args in [
        ["--e", "0", "--beta-deg", "0"],
        ["--e", "1e-300", "--beta-deg", "90"],
        ["--omega2", "1e-200", "--g", "1e-300"],
        ["--r", "1e-6", "--e", "1000"],
        ["--beta-deg", "90", "--a", "1000"],
        ["--g", "0", "--a", "-1e-3"],
    ] {
        let mut a = vec!["equilibria"];
        a.extend_from_slice(&args);
        let v = json(&a);
        let n = v["equilibria"].as_array().unwrap().len();
        if !v["coefficients"]["omega_sq"].is_null() {
            assert!(n >= 2, "{args:?}: {v}");
        }
        assert_eq!(v["potential_constant"] == true, n == 0, "{args:?}: {v}");
    }
}

// Issue 18, §6: the command line.

/// The step chosen by the program is not the user's `--dt`: a run too long for it names
/// `--t-end` (with the longest accepted) and what made the step small (`--mod-omega`).
#[test]
fn a_run_too_long_for_the_chosen_step_names_what_the_user_gave() {
    let err = refused(&[
        "simulate",
        "--drive",
        "modulated",
        "--mod-depth",
        "0.5",
        "--mod-omega",
        "10000",
        "--phi0",
        "0.1",
        "--dphi0",
        "0",
        "--t-end",
        "100000",
        "--method",
        "symplectic",
    ]);
    assert!(
        err.starts_with("error: invalid value '100000' for '--t-end <S>'"),
        "{err}"
    );
    assert!(err.contains("'--mod-omega 10000'"), "{err}");
    assert!(!err.contains("--dt"), "no --dt was given: {err}");
    // The bound: t-end at most 1e9 steps of the chosen step (1 ms in 100 sub-steps here:
    // h·ω = 0.1 at Ω = 1e4 rad/s).
    let bound: f64 = err
        .split("'--t-end' at most ")
        .nth(1)
        .and_then(|rest| rest.split(' ').next())
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| panic!("no bound in {err}"));
    let step = 1e-3 / (1e-3 * 1e4 / 0.1_f64).ceil();
    assert!(
        (bound - 1e9 * step).abs() <= 1e-9 * bound,
        "{bound} vs {step}"
    );
    // Stiff parameters at constant speed: the stiffness, not a flag of the programme.
    let err = refused(&[
        "simulate",
        "--omega2",
        "10000",
        "--beta-deg",
        "90",
        "--phi0",
        "0.1",
        "--dphi0",
        "0",
        "--t-end",
        "1e5",
        "--method",
        "symplectic",
    ]);
    assert!(
        err.contains("'--t-end <S>'") && err.contains("stiffness"),
        "{err}"
    );
    // A given --dt is named, with the smallest step accepted for this --t-end.
    let err = refused(&[
        "simulate",
        "--phi0",
        "0.1",
        "--dphi0",
        "0",
        "--t-end",
        "1000",
        "--method",
        "symplectic",
        "--dt",
        "1e-7",
    ]);
    assert!(
        err.starts_with("error: invalid value '0.0000001' for '--dt <S>'")
            || err.starts_with("error: invalid value '1e-7' for '--dt <S>'"),
        "{err}"
    );
    assert!(err.contains("at least 1e-6 s"), "{err}");
}

/// A ramp shorter than the integrators resolve is refused naming `--ramp-s` and its range;
/// the shortest accepted ramp, at the largest speed change, integrates with either method.
#[test]
fn the_shortest_ramp_is_one_the_integrators_resolve() {
    let ramp = |ramp_s: &str, method: &str| {
        run(&[
            "simulate",
            "--omega2",
            "-10000",
            "--drive",
            "ramp",
            "--omega2-end",
            "10000",
            "--ramp-s",
            ramp_s,
            "--phi0",
            "0.1",
            "--dphi0",
            "0",
            "--t-end",
            "0.001",
            "--samples",
            "3",
            "--method",
            method,
        ])
    };
    for tiny in ["1e-300", "1e-9", "9.99e-9"] {
        let err = refused(&[
            "simulate",
            "--drive",
            "ramp",
            "--omega2-end",
            "50",
            "--ramp-s",
            tiny,
            "--phi0",
            "0.1",
            "--dphi0",
            "0",
            "--t-end",
            "1",
        ]);
        assert!(
            err.starts_with(&format!(
                "error: invalid value '{tiny}' for '--ramp-s <S>': out of range; allowed range is [1e-8, 10000] s"
            )),
            "{err}"
        );
    }
    for method in ["adaptive", "symplectic"] {
        let out = ramp("1e-8", method);
        assert!(
            out.status.success(),
            "{method}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
        let last = &v["samples"][2];
        assert_eq!(num(&last["omega2"]), 10000.0, "{method}: after the ramp");
        assert!(num(&last["phi"]).is_finite() && num(&last["dphi"]).is_finite());
    }
}

/// A file name that starts with '-' is a file name after `--out` (figure and snapshot).
#[test]
fn an_out_file_may_start_with_a_hyphen() {
    let dir = common::cli::scratch_dir("hyphen-out");
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gyrorotor"))
        .current_dir(&dir)
        .args(["figure", "phase-plane", "--t", "0", "--out", "-.svg"])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["out"], "-.svg");
    assert!(
        std::fs::read_to_string(dir.join("-.svg"))
            .unwrap()
            .starts_with("<svg")
    );
    assert_eq!(common::cli::dir_entries(&dir), ["-.svg"]);
    // snapshot takes it as its file too: the error is the width's, not '-x'.
    let err = refused(&["snapshot", "--out", "-x.png", "--width", "1"]);
    assert!(err.contains("'--width <PX>'"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Sweeps whose ends are the wrong way round: one wording, `bifurcation`'s and `atlas`'.
#[test]
fn reversed_sweep_ends_have_one_wording() {
    let err = refused(&[
        "atlas", "--x", "omega2", "--x-from", "80", "--x-to", "0", "--y", "a", "--y-from", "-0.02",
        "--y-to", "0.02",
    ]);
    assert_eq!(
        err.trim_end(),
        "error: invalid value '0' for '--x-to <X>': must be greater than --x-from (80)"
    );
    let err = refused(&[
        "atlas", "--x", "omega2", "--x-from", "0", "--x-to", "80", "--y", "a", "--y-from", "0.02",
        "--y-to", "0.02",
    ]);
    assert_eq!(
        err.trim_end(),
        "error: invalid value '0.02' for '--y-to <Y>': must be greater than --y-from (0.02)"
    );
    let err = refused(&[
        "bifurcation",
        "--param",
        "omega2",
        "--from",
        "40",
        "--to",
        "30",
    ]);
    assert_eq!(
        err.trim_end(),
        "error: invalid value '30' for '--to <Y>': must be greater than --from (40)"
    );
}

/// What is exactly zero is printed as 0: λ = k_g/k_c with k_g = 0 and k_c < 0 is not −0.0;
/// the equilibria sin φ = 0 of a symmetric portrait (k_a = 0) are exactly 0 and −π, also at
/// the pitchfork itself; and so are the free support's relative equilibria with a = 0.
#[test]
fn exact_zeros_are_printed_as_zero() {
    let out = run(&["equilibria", "--e", "0", "--beta-deg", "0"]);
    let text = String::from_utf8(out.stdout).unwrap();
    assert!(
        !text.contains("-0.0,") && !text.contains("-0.0\n"),
        "{text}"
    );
    let v: serde_json::Value = serde_json::from_str(&text).unwrap();
    assert!(num(&v["coefficients"]["k_c"]) < 0.0);
    assert_eq!(v["coefficients"]["lambda"].to_string(), "0.0");
    assert_eq!(v["coefficients"]["psi"].to_string(), "0.0");
    // a < 0 with e = 0: k_a = ω2² a · 0.
    let v = json(&["equilibria", "--e", "0", "--a", "-0.01"]);
    assert_eq!(v["coefficients"]["k_a"].to_string(), "0.0");

    // The figure eight's pitchfork: a triple root at 0, exactly there.
    let v = json(&["equilibria", "--omega2", "33.65651836049064"]);
    let eq = v["equilibria"].as_array().unwrap();
    let phis: Vec<f64> = eq.iter().map(|e| num(&e["phi"])).collect();
    assert_eq!(phis, [-std::f64::consts::PI, 0.0], "{eq:?}");
    assert_eq!(eq[1]["kind"], "degenerate");
    assert_eq!(eq[1]["phi"].to_string(), "0.0");
    // Beside it (10 ulps off on either side) still exactly 0.
    for omega2 in ["33.656518360490675", "33.6565183604906"] {
        let v = json(&["equilibria", "--omega2", omega2]);
        let phis: Vec<f64> = v["equilibria"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| num(&e["phi"]))
            .collect();
        assert!(phis.contains(&0.0), "{omega2}: {phis:?}");
        assert!(
            phis.iter().all(|p| *p == 0.0 || p.abs() > 1e-6),
            "{omega2}: {phis:?}"
        );
    }

    // The free support, a = 0: 0 and −π are relative equilibria, exactly.
    for args in [
        vec!["equilibria", "--support", "free"],
        vec!["equilibria", "--support", "free", "--j2", "0"],
        vec![
            "equilibria",
            "--support",
            "free",
            "--preset",
            "heavy-pendulum",
        ],
    ] {
        let v = json(&args);
        let phis: Vec<f64> = v["relative_equilibria"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| num(&e["phi"]))
            .collect();
        assert!(
            phis.contains(&0.0) && phis.contains(&-std::f64::consts::PI),
            "{args:?}: {phis:?}"
        );
        assert!(
            phis.iter().all(|p| *p == 0.0 || p.abs() > 1e-6),
            "{args:?}: {phis:?}"
        );
    }
}
