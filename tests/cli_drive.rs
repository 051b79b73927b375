//! `simulate --drive ramp|modulated` and `poincare` (physics.md §9): schemas, values against
//! the independent reference, the constant programme's output unchanged, bad input.

#![allow(clippy::unwrap_used)] // tests may unwrap

mod common;

use common::cli::{json, keys, num, refused, run};

/// physics.md §9's ramp: a = 0.5 mm, 20 → 50 rad/s over 10 s from (0.01, 0).
const RAMP: [&str; 18] = [
    "simulate",
    "--a",
    "0.0005",
    "--omega2",
    "20",
    "--drive",
    "ramp",
    "--omega2-end",
    "50",
    "--ramp-s",
    "10",
    "--phi0",
    "0.01",
    "--dphi0",
    "0",
    "--t-end",
    "10",
    "--samples=11",
];

#[test]
fn ramp_samples_carry_the_speed_and_the_energy_rate() {
    let v = json(&RAMP);
    assert_eq!(keys(&v), ["drive", "samples"]);
    assert_eq!(v["drive"]["kind"], "ramp");
    let s = v["samples"].as_array().unwrap();
    assert_eq!(s.len(), 11);
    for x in s {
        assert_eq!(keys(x), ["dE_dt", "dphi", "energy", "omega2", "phi", "t"]);
    }
    assert_eq!(num(&s[0]["omega2"]), 20.0);
    assert_eq!(num(&s[5]["omega2"]), 35.0);
    assert_eq!(num(&s[10]["omega2"]), 50.0);
    assert_eq!(num(&s[10]["dE_dt"]), 0.0, "ω2' = 0 at the ramp's end");
    // The independent reference (benches/drive_reference.py), at the default tolerance.
    let (phi, dphi) = (num(&s[10]["phi"]), num(&s[10]["dphi"]));
    assert!((phi - 1.0883008545000836).abs() < 1e-9, "{phi}");
    assert!((dphi - 0.6753555963932015).abs() < 1e-9, "{dphi}");
    // energy is E of the instantaneous potential: at t = 10 s that of ω2 = 50 rad/s, from
    // `equilibria`'s coefficients there.
    let c = json(&["equilibria", "--a", "0.0005", "--omega2", "50"])["coefficients"].clone();
    let (k_g, k_c, k_a) = (num(&c["k_g"]), num(&c["k_c"]), num(&c["k_a"]));
    let e = 0.5 * dphi * dphi - k_g * phi.cos() - k_a * phi.sin() - 0.5 * k_c * phi.sin().powi(2);
    assert!((num(&s[10]["energy"]) - e).abs() < 1e-9 * e.abs(), "{e}");
    // The energy rate integrates to the change of energy (trapezoid on 11 samples: loose).
    let rates: Vec<f64> = s.iter().map(|x| num(&x["dE_dt"])).collect();
    let integral: f64 = rates.windows(2).map(|w| 0.5 * (w[0] + w[1])).sum();
    let change = num(&s[10]["energy"]) - num(&s[0]["energy"]);
    assert!(change < -10.0, "the ramp takes energy out here: {change}");
    assert!(
        (integral - change).abs() < 0.3 * change.abs(),
        "{integral} vs {change}"
    );

    // With a = 0 the ramp's own tilt sends it to the φ < 0 well.
    let mut sym = RAMP;
    sym[2] = "0";
    let v = json(&sym);
    let phi = num(&v["samples"][10]["phi"]);
    assert!((phi - -1.042610962826726).abs() < 1e-9, "{phi}");

    // The symplectic method agrees; CSV has the documented header.
    let mut args = RAMP.to_vec();
    args.extend(["--method", "symplectic", "--format", "csv"]);
    let out = run(&args);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,phi,dphi,energy,omega2,dE_dt"));
    let last: Vec<f64> = lines
        .last()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert_eq!(last[0], 10.0);
    assert!((last[1] - 1.0883008545000836).abs() < 1e-8, "{last:?}");
}

#[test]
fn modulated_samples_follow_the_programme() {
    let v = json(&[
        "simulate",
        "--omega2",
        "40",
        "--drive",
        "modulated",
        "--mod-depth",
        "0.3",
        "--mod-omega",
        "7",
        "--x0",
        "0.01",
        "--phi0",
        "0.5",
        "--dphi0",
        "0",
        "--t-end",
        "10",
        "--samples",
        "21",
        "--a",
        "0.0005",
    ]);
    let s = v["samples"].as_array().unwrap();
    for x in s {
        let t = num(&x["t"]);
        let w = 40.0 * (1.0 + 0.3 * (7.0 * t).sin());
        assert!((num(&x["omega2"]) - w).abs() < 1e-12 * w, "t = {t}");
    }
    // The independent reference at t = 10 s (pumped into rotation: sensitive).
    let last = &s[20];
    assert!((num(&last["phi"]) - -18.79057555673513).abs() < 1e-7);
    assert!((num(&last["dphi"]) - -11.836673385949915).abs() < 1e-7);
}

/// `--drive constant` is the old command, byte for byte.
#[test]
fn the_constant_drive_prints_what_simulate_always_printed() {
    let base = [
        "simulate",
        "--phi0",
        "1",
        "--dphi0",
        "0.5",
        "--t-end",
        "3",
        "--samples",
        "7",
    ];
    for extra in [&[][..], &["--method", "symplectic"], &["--format", "csv"]] {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        let mut b = a.clone();
        b.extend(["--drive", "constant"]);
        let (x, y) = (run(&a), run(&b));
        assert!(x.status.success() && y.status.success());
        assert_eq!(x.stdout, y.stdout, "{extra:?}");
    }
    let v = json(&base);
    assert_eq!(keys(&v), ["samples"]);
    assert_eq!(keys(&v["samples"][0]), ["dphi", "energy", "phi", "t"]);
}

#[test]
fn bad_drive_input_names_the_flag_and_the_range() {
    let sim = ["simulate", "--phi0", "0", "--dphi0", "1", "--t-end", "1"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = sim.to_vec();
        v.extend_from_slice(extra);
        v
    };
    let ramp = ["--drive", "ramp", "--omega2-end", "30", "--ramp-s", "2"];
    let modulated = [
        "--drive",
        "modulated",
        "--mod-depth",
        "0.2",
        "--mod-omega",
        "3",
    ];
    let cases: Vec<(Vec<&str>, &str, &str)> = vec![
        (
            with(&["--drive", "ramp", "--omega2-end", "30", "--ramp-s", "0"]),
            "--ramp-s",
            "[1e-8, 10000] s",
        ),
        (
            with(&["--drive", "ramp", "--omega2-end", "30", "--ramp-s", "1e5"]),
            "--ramp-s",
            "[1e-8, 10000] s",
        ),
        (
            with(&["--drive", "ramp", "--omega2-end", "2e4", "--ramp-s", "1"]),
            "--omega2-end",
            "[-10000, 10000] rad/s",
        ),
        (
            with(&["--drive", "ramp", "--omega2-end", "nan", "--ramp-s", "1"]),
            "--omega2-end",
            "[-10000, 10000] rad/s",
        ),
        (
            with(&[
                "--drive",
                "modulated",
                "--mod-depth",
                "1",
                "--mod-omega",
                "3",
            ]),
            "--mod-depth",
            "[0, 1)",
        ),
        (
            with(&[
                "--drive",
                "modulated",
                "--mod-depth",
                "-0.1",
                "--mod-omega",
                "3",
            ]),
            "--mod-depth",
            "[0, 1)",
        ),
        (
            with(&[
                "--drive",
                "modulated",
                "--mod-depth",
                "0.1",
                "--mod-omega",
                "0",
            ]),
            "--mod-omega",
            "(0, 10000] rad/s",
        ),
        (
            with(&[
                "--drive",
                "modulated",
                "--mod-depth",
                "0.1",
                "--mod-omega",
                "inf",
            ]),
            "--mod-omega",
            "(0, 10000] rad/s",
        ),
        // A programme's numbers are needed …
        (
            with(&["--drive", "ramp", "--omega2-end", "30"]),
            "--ramp-s",
            "[1e-8, 10000] s",
        ),
        (
            with(&["--drive", "ramp", "--ramp-s", "3"]),
            "--omega2-end",
            "[-10000, 10000] rad/s",
        ),
        (
            with(&["--drive", "modulated", "--mod-omega", "3"]),
            "--mod-depth",
            "[0, 1)",
        ),
        // … and another programme's are refused.
        (
            with(&[&ramp[..], &["--mod-depth", "0.2"]].concat()),
            "--mod-depth",
            "--drive modulated",
        ),
        (
            with(&[&modulated[..], &["--ramp-s", "2"]].concat()),
            "--ramp-s",
            "--drive ramp",
        ),
        (
            with(&["--omega2-end", "30"]),
            "--omega2-end",
            "--drive ramp",
        ),
        (
            with(&["--drive", "wobble"]),
            "--drive",
            "constant, ramp, modulated",
        ),
        // A free support has no programmed speed.
        (
            with(&[&ramp[..], &["--support", "free", "--j2", "0.01"]].concat()),
            "'--drive <DRIVE>'",
            "allowed with --support free is constant",
        ),
    ];
    for (args, flag, allowed) in cases {
        let err = refused(&args);
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(err.contains(allowed), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

const SECTION: [&str; 12] = [
    "poincare",
    "--mod-depth",
    "0.2",
    "--mod-omega",
    "30",
    "--starts",
    "6",
    "--periods",
    "25",
    "--a",
    "0.0005",
    "--x0=0.01",
];

#[test]
fn poincare_schema_and_facts() {
    let v = json(&SECTION);
    assert_eq!(keys(&v), ["period_s", "points", "starts"]);
    assert!((num(&v["period_s"]) - std::f64::consts::TAU / 30.0).abs() < 1e-15);
    let starts = v["starts"].as_array().unwrap();
    assert_eq!(starts.len(), 6);
    let points = v["points"].as_array().unwrap();
    assert_eq!(points.len(), 6 * 25);
    for (k, p) in points.iter().enumerate() {
        assert_eq!(keys(p), ["dphi", "phi", "start"]);
        assert_eq!(
            p["start"].as_u64().unwrap() as usize,
            k / 25,
            "start by start"
        );
        let phi = num(&p["phi"]);
        assert!((-std::f64::consts::PI..std::f64::consts::PI).contains(&phi));
    }
    for (i, s) in starts.iter().enumerate() {
        assert_eq!(num(&s["dphi"]), 0.0);
        let expected = -std::f64::consts::PI + std::f64::consts::TAU * (i as f64 + 0.5) / 6.0;
        assert!((num(&s["phi"]) - expected).abs() < 1e-15);
    }
    // The first point of each start is its state one period on: `simulate` agrees.
    for i in [0, 4] {
        let phi0 = num(&starts[i]["phi"]).to_string();
        let t = num(&v["period_s"]).to_string();
        let s = json(&[
            "simulate",
            "--drive",
            "modulated",
            "--mod-depth",
            "0.2",
            "--mod-omega",
            "30",
            "--a",
            "0.0005",
            "--x0",
            "0.01",
            "--phi0",
            &phi0,
            "--dphi0",
            "0",
            "--t-end",
            &t,
            "--samples",
            "2",
        ]);
        let end = &s["samples"][1];
        let p = &points[i * 25];
        assert!((num(&p["dphi"]) - num(&end["dphi"])).abs() < 1e-9);
        let dphi = (num(&p["phi"]) - num(&end["phi"])).rem_euclid(std::f64::consts::TAU);
        assert!(!(1e-9..=std::f64::consts::TAU - 1e-9).contains(&dphi));
    }
    // Mirror: (a, ω2) → (−a, −ω2) maps the section of start i onto that of start N − 1 − i.
    let mut mirrored = SECTION.to_vec();
    mirrored[10] = "-0.0005";
    mirrored.extend(["--omega2", "-40"]);
    let m = json(&mirrored);
    let mp = m["points"].as_array().unwrap();
    for i in 0..6 {
        for k in 0..25 {
            let (a, b) = (&points[i * 25 + k], &mp[(5 - i) * 25 + k]);
            assert!((num(&a["dphi"]) + num(&b["dphi"])).abs() < 1e-12);
            let s = (num(&a["phi"]) + num(&b["phi"])).abs();
            assert!(s < 1e-12 || (s - std::f64::consts::TAU).abs() < 1e-12);
        }
    }
}

#[test]
fn bad_poincare_input_names_the_flag_and_the_bound() {
    let base = ["poincare", "--mod-depth", "0.2", "--mod-omega", "30"];
    let with = |extra: &[&'static str]| -> Vec<&'static str> {
        let mut v = base.to_vec();
        v.extend_from_slice(extra);
        v
    };
    let cases: Vec<(Vec<&str>, &str, &str)> = vec![
        (with(&["--starts", "0"]), "--starts", "[1, 1000]"),
        (with(&["--starts", "1001"]), "--starts", "[1, 1000]"),
        (with(&["--periods", "0"]), "--periods", "[1, 100000]"),
        (with(&["--periods", "2.5"]), "--periods", "[1, 100000]"),
        (
            with(&["--starts", "1000", "--periods", "1001"]),
            "--periods",
            "at most 1000000",
        ),
        (
            vec![
                "poincare",
                "--mod-depth",
                "0.2",
                "--mod-omega",
                "0.001",
                "--periods",
                "100",
            ],
            "--periods",
            "at most 1e5 s",
        ),
        (
            vec!["poincare", "--mod-depth", "1", "--mod-omega", "3"],
            "--mod-depth",
            "[0, 1)",
        ),
        (
            vec!["poincare", "--mod-depth", "0.5"],
            "--mod-omega",
            "RAD_PER_S",
        ),
        (with(&["--tol", "1"]), "--tol", "0.01] (relative)"),
        (with(&["--r", "0"]), "--r", "allowed range"),
    ];
    for (args, flag, allowed) in cases {
        let err = refused(&args);
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(err.contains(allowed), "{args:?}: {err}");
    }
}

/// The three numbers of a JSON array.
fn vec3(v: &serde_json::Value) -> [f64; 3] {
    let a = v.as_array().unwrap();
    [num(&a[0]), num(&a[1]), num(&a[2])]
}

#[test]
fn reactions_under_a_programme_and_with_a_free_support() {
    use gyrorotor::physics::free_support::{FreeState, FreeSupport};
    use gyrorotor::physics::reactions::{driven_bearing_reactions, free_bearing_reactions};
    use gyrorotor::physics::{Drive, DrivenCoefficients, Preset, State};
    let params = Preset::FigureEight.params();
    let y = State::new(0.5, 2.0);
    // At constant speed: the keys as always.
    let plain = json(&["reactions", "--phi", "0.5", "--dphi", "2"]);
    assert_eq!(keys(&plain), ["F", "F_kin", "M", "M_kin", "tau_drive"]);
    // Under a ramp, at t = 5 s of 40 → 50 rad/s over 10 s: ω2 = 45, ω2' = 1.5.
    let ramp = json(&[
        "reactions",
        "--phi",
        "0.5",
        "--dphi",
        "2",
        "--drive",
        "ramp",
        "--omega2-end",
        "50",
        "--ramp-s",
        "10",
        "--t",
        "5",
    ]);
    assert_eq!((num(&ramp["omega2"]), num(&ramp["domega2"])), (45.0, 1.5));
    let d = DrivenCoefficients::new(
        &params,
        Drive::Ramp {
            omega2_end_rad_per_s: 50.0,
            duration_s: 10.0,
        },
    )
    .unwrap();
    let expected = driven_bearing_reactions(&params, &d, 5.0, y);
    assert_eq!(vec3(&ramp["F"]), expected.force_n.to_array());
    assert_eq!(vec3(&ramp["M"]), expected.moment_n_m.to_array());
    assert_eq!(num(&ramp["tau_drive"]), expected.tau_drive_n_m);
    // M_x = 0: φ'' is the programme's.
    assert!(vec3(&ramp["M"])[0].abs() < 1e-12);
    // A free support at φ2' = 40: §7's accelerations; the drive's torque is −J2 φ2''.
    for j2 in ["0.01", "1e6"] {
        let free = json(&[
            "reactions",
            "--phi",
            "0.5",
            "--dphi",
            "2",
            "--support",
            "free",
            "--j2",
            j2,
            "--dphi2",
            "40",
        ]);
        let support = FreeSupport::new(params, j2.parse().unwrap()).unwrap();
        let state = FreeState::new(0.5, 0.0, 2.0, 40.0);
        let expected = free_bearing_reactions(&support, &state);
        assert_eq!(vec3(&free["F"]), expected.force_n.to_array());
        let (_, ddphi2) = support.accelerations(&state);
        assert_eq!(num(&free["domega2"]), ddphi2);
        let tau = num(&free["tau_drive"]);
        assert!(
            (tau + support.j2_kg_m2() * ddphi2).abs() <= 1e-9 * tau.abs().max(1e-12),
            "J2 = {j2}: τ {tau} vs −J2 φ2'' {}",
            -support.j2_kg_m2() * ddphi2
        );
        // A heavy support barely changes speed: the driven reactions at ω2 = 40.
        if j2 == "1e6" {
            let f = vec3(&free["F"]);
            let p = vec3(&plain["F"]);
            for k in 0..3 {
                assert!(
                    (f[k] - p[k]).abs() <= 1e-6 * p[k].abs().max(1.0),
                    "{f:?} vs {p:?}"
                );
            }
        }
    }
    // Bad input: one line naming the flag.
    let err = refused(&["reactions", "--phi", "0.5", "--dphi", "2", "--t", "3"]);
    assert!(err.contains("'--t'") && err.contains("--drive"), "{err}");
    let err = refused(&["reactions", "--phi", "0.5", "--dphi", "2", "--dphi2", "3"]);
    assert!(
        err.contains("'--dphi2'") && err.contains("--support free"),
        "{err}"
    );
    let err = refused(&[
        "reactions",
        "--phi",
        "0.5",
        "--dphi",
        "2",
        "--support",
        "free",
        "--drive",
        "ramp",
        "--omega2-end",
        "50",
        "--ramp-s",
        "10",
    ]);
    assert!(err.contains("--drive"), "{err}");
    let err = refused(&[
        "reactions",
        "--phi",
        "0.5",
        "--dphi",
        "2",
        "--drive",
        "ramp",
        "--omega2-end",
        "50",
        "--ramp-s",
        "10",
        "--t",
        "-1",
    ]);
    assert!(err.contains("--t"), "{err}");
}

/// Sample k of the section is the same whatever the number of periods asked for (issue 18):
/// each start is integrated period by period, landing on every sample time.
#[test]
fn a_section_point_does_not_depend_on_the_run_s_length() {
    let section = |periods: &str| {
        json(&[
            "poincare",
            "--a",
            "0.0005",
            "--mod-depth",
            "0.2",
            "--mod-omega",
            "30",
            "--starts",
            "2",
            "--periods",
            periods,
        ])["points"]
            .as_array()
            .unwrap()
            .clone()
    };
    let short = section("2");
    let long = section("10");
    let longer = section("37");
    assert_eq!(short.len(), 4);
    for start in 0..2 {
        for k in 0..2 {
            let p = &short[start * 2 + k];
            for (other, periods) in [(&long, 10), (&longer, 37)] {
                let q = &other[start * periods + k];
                assert_eq!(p["start"], q["start"]);
                // Bit for bit: the numbers' shortest decimal forms are the same.
                assert_eq!(
                    p["phi"].to_string(),
                    q["phi"].to_string(),
                    "start {start}, k {k}"
                );
                assert_eq!(p["dphi"].to_string(), q["dphi"].to_string());
            }
        }
        for k in 0..10 {
            assert_eq!(
                long[start * 10 + k],
                longer[start * 37 + k],
                "start {start}, k {k}"
            );
        }
    }
}

/// `figure poincare --out FILE.csv` takes `poincare`'s limits (the README's two starts and
/// two periods included) and gives its points; a picture outside the app view's ranges is
/// refused with the reason.
#[test]
fn figure_poincare_csv_takes_the_command_s_limits() {
    let dir = common::cli::scratch_dir("section-limits");
    let base = ["--a", "0.0005", "--mod-depth", "0.2", "--mod-omega", "30"];
    for (starts, periods) in [("2", "2"), ("1", "3"), ("1000", "1")] {
        let csv = dir.join(format!("s{starts}-{periods}.csv"));
        let mut args = vec!["figure", "poincare", "--drive", "modulated"];
        args.extend(base);
        args.extend(["--starts", starts, "--periods", periods, "--out"]);
        args.push(csv.to_str().unwrap());
        json(&args);
        let mut args = vec!["poincare", "--starts", starts, "--periods", periods];
        args.extend(base);
        let points = json(&args)["points"].as_array().unwrap().clone();
        let text = std::fs::read_to_string(&csv).unwrap();
        let rows: Vec<Vec<&str>> = text
            .lines()
            .skip(1)
            .map(|l| l.split(',').collect())
            .collect();
        assert_eq!(rows.len(), points.len());
        for (r, p) in rows.iter().zip(&points) {
            assert_eq!(r[3].parse::<f64>().unwrap(), num(&p["phi"]), "bit for bit");
            assert_eq!(r[4].parse::<f64>().unwrap(), num(&p["dphi"]));
        }
    }
    // The same bounds as `poincare`, the same words.
    let csv = dir.join("bad.csv");
    let csv = csv.to_str().unwrap();
    for (extra, flag, allowed) in [
        (["--starts", "1001"], "--starts", "[1, 1000]"),
        (["--periods", "0"], "--periods", "[1, 100000]"),
        (["--periods", "5000"], "--periods", "at most 1000000"),
    ] {
        let mut args = vec!["figure", "poincare", "--drive", "modulated"];
        args.extend(base);
        args.extend(extra);
        if flag == "--periods" && extra[1] == "5000" {
            args.extend(["--starts", "1000"]);
        }
        args.extend(["--out", csv]);
        let err = refused(&args);
        assert!(
            err.contains(flag) && err.contains(allowed),
            "{args:?}: {err}"
        );
    }
    // The picture is the app's view: its ranges, and why.
    let png = dir.join("few.png");
    let mut args = vec!["figure", "poincare", "--drive", "modulated"];
    args.extend(base);
    args.extend([
        "--starts",
        "2",
        "--periods",
        "2",
        "--out",
        png.to_str().unwrap(),
    ]);
    let err = refused(&args);
    assert!(
        err.contains("'--periods <K>'")
            && err.contains("[10, 5000] periods")
            && err.contains("--out FILE.csv"),
        "{err}"
    );
    assert_eq!(
        common::cli::dir_entries(&dir),
        ["s1-3.csv", "s1000-1.csv", "s2-2.csv"]
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn poincare_takes_the_modulation_before_or_after_the_subcommand() {
    let after = run(&[
        "poincare",
        "--mod-depth",
        "0.2",
        "--mod-omega",
        "30",
        "--starts",
        "3",
        "--periods",
        "20",
    ]);
    assert!(after.status.success(), "{after:?}");
    let before = run(&[
        "--mod-depth",
        "0.2",
        "--mod-omega",
        "30",
        "poincare",
        "--starts",
        "3",
        "--periods",
        "20",
    ]);
    assert!(before.status.success(), "{before:?}");
    assert_eq!(before.stdout, after.stdout);
    let mixed = run(&[
        "--mod-omega",
        "30",
        "poincare",
        "--mod-depth",
        "0.2",
        "--starts",
        "3",
        "--periods",
        "20",
    ]);
    assert_eq!(mixed.stdout, after.stdout);
    // Both missing: one line naming both, with their ranges.
    let err = refused(&["poincare", "--starts", "3"]);
    assert!(
        err.contains("--mod-depth EPS (in [0, 1))") && err.contains("--mod-omega RAD_PER_S"),
        "{err}"
    );
    // One missing, given before the subcommand or not: the other named alone.
    let err = refused(&["--mod-omega", "30", "poincare"]);
    assert!(
        err.contains("--mod-depth") && !err.contains("--mod-omega"),
        "{err}"
    );
    // A bad value before the subcommand: the flag and its range.
    let err = refused(&["--mod-depth", "1", "--mod-omega", "30", "poincare"]);
    assert!(
        err.contains("--mod-depth") && err.contains("[0, 1)"),
        "{err}"
    );
    // `--drive` does not apply: the section is the modulated programme's.
    let err = refused(&[
        "--drive",
        "modulated",
        "--mod-depth",
        "0.2",
        "--mod-omega",
        "30",
        "poincare",
    ]);
    assert!(err.contains("'--drive'"), "{err}");
}
