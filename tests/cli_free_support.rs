//! `--support free --j2` on the command line (physics.md §7): the samples' schema, the
//! invariants, the J2 → ∞ limit, the CSV columns, the relative equilibria and bad input.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::cli::{json, keys, num, refused, run};

const FREE: [&str; 10] = [
    "simulate",
    "--support",
    "free",
    "--phi0",
    "0.5",
    "--dphi0",
    "1",
    "--t-end",
    "5",
    "--samples",
];

#[test]
fn free_samples_carry_phi2_dphi2_p2_and_conserve_them() {
    let mut args = FREE.to_vec();
    args.extend(["201", "--j2", "0.005", "--preset", "tilted-eight"]);
    let v = json(&args);
    assert_eq!(keys(&v), ["drift", "j2", "samples", "support"]);
    assert_eq!(v["support"], "free");
    assert_eq!(num(&v["j2"]), 0.005);
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), 201);
    assert_eq!(
        keys(&samples[0]),
        ["dphi", "dphi2", "energy", "p2", "phi", "phi2", "t"]
    );
    let s0 = &samples[0];
    assert_eq!(
        (num(&s0["phi"]), num(&s0["dphi"]), num(&s0["phi2"])),
        (0.5, 1.0, 0.0)
    );
    assert_eq!(num(&s0["dphi2"]), 40.0, "φ2'(0) = ω2");
    let (e0, p0) = (num(&s0["energy"]), num(&s0["p2"]));
    let mut support_moved = 0.0_f64;
    for s in samples {
        assert!((num(&s["energy"]) - e0).abs() <= 1e-10 * e0.abs());
        assert!((num(&s["p2"]) - p0).abs() <= 1e-10 * p0.abs());
        support_moved = support_moved.max((num(&s["dphi2"]) - 40.0).abs());
    }
    // A light support answers the disc: φ2' is not constant.
    assert!(support_moved > 0.1, "{support_moved}");
    // φ2 advances by about ω2 t.
    let last = samples.last().unwrap();
    assert!((num(&last["phi2"]) / 200.0 - 1.0).abs() < 0.05);
    assert!(num(&v["drift"]["energy"]) <= 1e-10 && num(&v["drift"]["p2"]) <= 1e-10);
}

#[test]
fn a_heavy_support_is_the_driven_one() {
    let driven = json(&[
        "simulate", "--phi0", "0.5", "--dphi0", "1", "--t-end", "3", "--tol", "1e-13",
    ]);
    let free = json(&[
        "simulate",
        "--support",
        "free",
        "--j2",
        "1e6",
        "--phi0",
        "0.5",
        "--dphi0",
        "1",
        "--t-end",
        "3",
    ]);
    for (d, f) in driven["samples"]
        .as_array()
        .unwrap()
        .iter()
        .zip(free["samples"].as_array().unwrap())
    {
        assert_eq!(num(&d["t"]), num(&f["t"]));
        assert!((num(&d["phi"]) - num(&f["phi"])).abs() < 1e-8, "{d} vs {f}");
        assert!((num(&f["dphi2"]) - 40.0).abs() < 1e-7);
    }
}

#[test]
fn csv_has_the_same_numbers_and_the_free_columns() {
    let mut args = FREE.to_vec();
    args.extend(["11"]);
    let v = json(&args);
    args.extend(["--format", "csv"]);
    let out = run(&args);
    assert!(out.status.success());
    let text = String::from_utf8(out.stdout).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("t,phi,dphi,phi2,dphi2,p2,energy"));
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 11);
    for (row, s) in rows.iter().zip(v["samples"].as_array().unwrap()) {
        let cells: Vec<f64> = row.split(',').map(|c| c.parse().unwrap()).collect();
        let keys = ["t", "phi", "dphi", "phi2", "dphi2", "p2", "energy"];
        for (c, k) in cells.iter().zip(keys) {
            assert_eq!(c.to_bits(), num(&s[k]).to_bits(), "{k}");
        }
    }
}

#[test]
fn the_default_tolerance_of_the_free_support_is_1e_13() {
    let mut args = FREE.to_vec();
    args.extend(["5"]);
    let default = json(&args);
    args.extend(["--tol", "1e-13"]);
    assert_eq!(default, json(&args));
    args.pop();
    args.pop();
    args.extend(["--tol", "1e-10"]);
    assert_ne!(default, json(&args), "an explicit --tol is taken");
}

#[test]
fn symplectic_and_adaptive_free_support_agree() {
    let mut args = FREE.to_vec();
    args.extend(["51", "--j2", "0.002"]);
    let adaptive = json(&args);
    args.extend(["--method", "symplectic"]);
    let live = json(&args);
    for (a, s) in adaptive["samples"]
        .as_array()
        .unwrap()
        .iter()
        .zip(live["samples"].as_array().unwrap())
    {
        for k in ["phi", "dphi", "phi2", "dphi2"] {
            assert!((num(&a[k]) - num(&s[k])).abs() < 1e-7, "{k}: {a} vs {s}");
        }
    }
    assert!(num(&live["drift"]["p2"]) <= 1e-14);
    assert!(num(&live["drift"]["energy"]) <= 1e-9);
}

#[test]
fn free_equilibria_report_the_relative_equilibria_at_the_initial_p2() {
    let v = json(&[
        "equilibria",
        "--support",
        "free",
        "--j2",
        "0.01",
        "--phi0",
        "0.3",
    ]);
    assert_eq!(
        keys(&v),
        [
            "dphi0",
            "energy",
            "j2",
            "p2",
            "params",
            "phi0",
            "potential_constant",
            "relative_equilibria",
            "separatrix_energies",
            "support"
        ]
    );
    let eqs = v["relative_equilibria"].as_array().unwrap();
    // The figure eight: two centres, two saddles, as driven; each turning at W = p2/K ≈ ω2.
    assert_eq!(eqs.len(), 4);
    for e in eqs {
        assert_eq!(
            keys(e),
            ["energy", "kind", "mu", "omega2", "phi", "u_eff_d2", "w_sq"]
        );
        let kind = e["kind"].as_str().unwrap();
        assert_eq!(kind == "center", num(&e["u_eff_d2"]) > 0.0, "{e}");
        assert!((num(&e["omega2"]) - 40.0).abs() < 2.0);
        assert!(
            (num(&e["w_sq"]) - num(&e["u_eff_d2"]) / num(&e["mu"])).abs()
                < 1e-12 * num(&e["w_sq"]).abs()
        );
    }
    assert_eq!(v["separatrix_energies"].as_array().unwrap().len(), 2);
    // The driven equilibria are unchanged without --support.
    assert!(json(&["equilibria"]).get("relative_equilibria").is_none());
}

#[test]
fn bad_support_input_is_refused_naming_the_flag_and_range() {
    let base = ["simulate", "--phi0", "0", "--dphi0", "0", "--t-end", "1"];
    let with = |extra: &[&'static str]| {
        let mut a = base.to_vec();
        a.extend_from_slice(extra);
        refused(&a)
    };
    for bad in ["-1", "2e6", "nan", "inf", "abc", "1e400"] {
        let err = with(&["--support", "free", "--j2", bad]);
        assert!(err.contains("'--j2"), "{bad}: {err}");
        assert!(
            err.contains("allowed range is [0, 1000000] kg m²"),
            "{bad}: {err}"
        );
    }
    let err = with(&["--j2", "1"]);
    assert!(
        err.contains("'--j2'") && err.contains("--support free"),
        "{err}"
    );
    let err = with(&["--support", "driven", "--j2", "1"]);
    assert!(err.contains("'--j2'"), "{err}");
    let err = with(&["--support", "loose"]);
    assert!(
        err.contains("--support") && err.contains("driven") && err.contains("free"),
        "{err}"
    );
    let err = refused(&["equilibria", "--phi0", "1"]);
    assert!(
        err.contains("'--phi0'") && err.contains("--support free"),
        "{err}"
    );
    let err = refused(&["equilibria", "--support", "free", "--j2", "-3"]);
    assert!(err.contains("'--j2"), "{err}");
    // A free support has no programme: a drive other than constant is refused, naming it.
    for drive in [
        &["--drive", "ramp", "--omega2-end", "50", "--ramp-s", "10"][..],
        &[
            "--drive",
            "modulated",
            "--mod-depth",
            "0.1",
            "--mod-omega",
            "5",
        ][..],
    ] {
        let err = with(&[&["--support", "free"][..], drive].concat());
        assert!(
            err.contains("'--drive <DRIVE>'") && err.contains("--support free"),
            "{err}"
        );
    }
    let mut a = base.to_vec();
    a.extend(["--support", "free", "--drive", "constant"]);
    json(&a);
    // The edges themselves are allowed.
    for j2 in ["0", "1e6"] {
        let mut a = base.to_vec();
        a.extend(["--support", "free", "--j2", j2]);
        json(&a);
    }
}

#[test]
fn figure_draws_the_free_support_in_svg_and_csv_too() {
    let dir = std::env::temp_dir().join(format!("gyrorotor-free-figure-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let svg = dir.join("free.svg");
    let out = json(&[
        "figure",
        "phase-plane",
        "--support",
        "free",
        "--out",
        svg.to_str().unwrap(),
    ]);
    assert_eq!(out["format"], "svg");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.contains("Phase plane (φ1, φ1"), "{text}");
    assert!(text.contains("free support (no motor)"), "{text}");
    let err = refused(&["figure", "phase-plane", "--j2", "1", "--out", "x.png"]);
    assert!(
        err.contains("'--j2'") && err.contains("--support free"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
