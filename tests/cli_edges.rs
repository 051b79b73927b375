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
