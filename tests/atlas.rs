//! The regime of a portrait and the regime atlas (issue 10): the presets' regimes, the atlas
//! against the astroid's analytic condition, and the `atlas` subcommand.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::cli::{json, keys, num, run};
use gyrorotor::physics::regime::atlas_parallel;
use gyrorotor::physics::{
    Coefficients, ParamField, ParamValues, Params, Preset, Regime, astroid_measure, atlas, linspace,
};
use gyrorotor::sim::{AtlasAxis, AtlasJob};

#[test]
fn the_presets_have_the_regimes_they_are_named_for() {
    for (preset, name, centres, saddles) in [
        (Preset::HeavyPendulum, "pendulum", 1, 1),
        (Preset::FigureEight, "figure eight", 2, 2),
        (Preset::TiltedEight, "tilted eight", 2, 2),
        (Preset::OneSidedSeparatrix, "one-sided separatrix", 1, 1),
        (Preset::DoubleFigureEight, "double figure eight", 2, 2),
        (Preset::TiltedPendulum, "tilted pendulum", 1, 1),
    ] {
        let r = Regime::at(&preset.params());
        assert_eq!(r.name(), name, "{preset}");
        assert_eq!((r.centers, r.saddles, r.degenerate), (centres, saddles, 0));
    }
    let constant = Params::new(ParamValues {
        e_m: 0.0,
        beta_deg: 90.0,
        ..Preset::FigureEight.params().values()
    })
    .unwrap();
    let r = Regime::at(&constant);
    assert!(r.potential_constant);
    assert_eq!((r.equilibria(), r.name()), (0, "constant potential"));
    // Ω² < 0 with a ≠ 0: four equilibria, not symmetric.
    let tilted_double = Preset::DoubleFigureEight
        .params()
        .with(ParamField::A, 1e-4)
        .unwrap();
    assert_eq!(Regime::at(&tilted_double).name(), "tilted double eight");
    // g = 0 with |ψ| < 1: the other symmetric case (two saddles at one energy).
    let weightless = Preset::TiltedEight
        .params()
        .with(ParamField::G, 0.0)
        .unwrap();
    let r = Regime::at(&weightless);
    assert!(r.symmetric && r.equilibria() == 4, "{r:?}");
}

#[test]
fn the_atlas_has_four_equilibria_exactly_inside_the_astroid() {
    let base = Preset::FigureEight.params();
    let omega2 = linspace(-80.0, 80.0, 81);
    let a = linspace(-0.03, 0.03, 61);
    let cells = atlas(&base, ParamField::Omega2, &omega2, ParamField::A, &a).unwrap();
    assert_eq!(cells.len(), omega2.len() * a.len());
    let (mut inside, mut outside) = (0, 0);
    for (j, &av) in a.iter().enumerate() {
        for (i, &wv) in omega2.iter().enumerate() {
            let cell = cells[j * omega2.len() + i];
            let p = base
                .with(ParamField::Omega2, wv)
                .and_then(|p| p.with(ParamField::A, av))
                .unwrap();
            let c = Coefficients::from_params(&p);
            match (c.lambda(), c.psi()) {
                (Some(l), Some(s)) => {
                    let m = astroid_measure(l, s);
                    if (m - 1.0).abs() < 1e-9 {
                        continue; // on the fold itself
                    }
                    let expected = if m < 1.0 { 4 } else { 2 };
                    assert_eq!(cell.equilibria(), expected, "ω2 = {wv}, a = {av}: {cell:?}");
                    if m < 1.0 {
                        inside += 1;
                        assert_eq!((cell.centers, cell.saddles), (2, 2));
                    } else {
                        outside += 1;
                    }
                    assert_eq!(cell.omega_sq_sign, c.k_c.signum() as i8);
                    assert_eq!(cell.symmetric, av == 0.0);
                }
                // ω2 = 0: k_c = k_a = 0, a plain pendulum.
                _ => assert_eq!((cell.centers, cell.saddles, cell.omega_sq_sign), (1, 1, 0)),
            }
        }
    }
    assert!(
        inside > 200 && outside > 200,
        "{inside} inside, {outside} outside"
    );
}

#[test]
fn the_parallel_atlas_is_the_same_cell_for_cell() {
    let base = Preset::TiltedEight.params();
    let beta = linspace(0.0, 90.0, 37);
    let e = linspace(0.0, 0.2, 29);
    let one = atlas(&base, ParamField::Beta, &beta, ParamField::E, &e).unwrap();
    let all = atlas_parallel(&base, ParamField::Beta, &beta, ParamField::E, &e).unwrap();
    assert_eq!(one, all);
    // Out of range values are refused, naming the field.
    let err = atlas(&base, ParamField::Beta, &[0.0, 91.0], ParamField::E, &e).unwrap_err();
    assert_eq!(err.field, ParamField::Beta);
}

#[test]
fn atlas_subcommand_schema_and_values() {
    let v = json(&[
        "atlas", "--x", "omega2", "--x-from", "0", "--x-to", "80", "--y", "a", "--y-from", "-0.02",
        "--y-to", "0.02", "--nx", "9", "--ny", "5",
    ]);
    assert_eq!(
        keys(&v),
        [
            "centers",
            "degenerate",
            "omega_sq_sign",
            "potential_constant",
            "saddles",
            "symmetric",
            "x",
            "y"
        ]
    );
    assert_eq!(v["x"]["param"], "omega2");
    assert_eq!(v["y"]["param"], "a");
    let xs: Vec<f64> = v["x"]["values"]
        .as_array()
        .unwrap()
        .iter()
        .map(num)
        .collect();
    assert_eq!(xs.len(), 9);
    assert_eq!((xs[0], xs[8]), (0.0, 80.0));
    let centres = v["centers"].as_array().unwrap();
    assert_eq!(centres.len(), 5, "ny rows");
    assert!(centres.iter().all(|row| row.as_array().unwrap().len() == 9));
    // Row a = 0 (the middle one): the pitchfork at ω2 ≈ 33.66 rad/s splits one centre in two.
    let middle: Vec<u64> = centres[2]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_u64().unwrap())
        .collect();
    assert_eq!(middle, [1, 1, 1, 1, 2, 2, 2, 2, 2], "ω2 = 0, 10, …, 80");
    assert_eq!(v["symmetric"][2][4], true);
    assert_eq!(v["omega_sq_sign"][2][0], 0, "ω2 = 0: k_c = 0");
    // The default preset's point itself.
    let p = Preset::FigureEight.params();
    let r = Regime::at(&p);
    assert_eq!(num(&v["centers"][2][4]) as u8, r.centers);
}

#[test]
fn atlas_bad_input_names_the_flag() {
    let base = [
        "atlas", "--x", "omega2", "--x-from", "0", "--x-to", "80", "--y", "a", "--y-from", "-0.02",
        "--y-to", "0.02",
    ];
    let with = |change: &[(&str, &'static str)]| {
        let mut args: Vec<&str> = base.to_vec();
        for &(flag, value) in change {
            let i = args.iter().position(|a| *a == flag).unwrap();
            args[i + 1] = value;
        }
        args
    };
    for (args, flag) in [
        (with(&[("--x", "m")]), "--x"),
        (with(&[("--y", "omega2")]), "--y"),
        (with(&[("--x-from", "-2e4")]), "--x-from"),
        (with(&[("--x-to", "-5")]), "--x-to"),
        (with(&[("--y-to", "nan")]), "--y-to"),
        (with(&[("--y-from", "5")]), "--y-from"),
    ] {
        let out = run(&args);
        assert_eq!(out.status.code(), Some(2), "{args:?}");
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(flag), "{args:?}: {err}");
        assert!(
            err.contains("allowed") || err.contains("greater than"),
            "{err}"
        );
    }
    let mut nx = base.to_vec();
    nx.extend_from_slice(&["--nx", "1"]);
    let err = String::from_utf8(run(&nx).stderr).unwrap();
    assert!(err.contains("--nx") && err.contains("[2, 4096]"), "{err}");
}

#[test]
fn the_progressive_atlas_fills_in_coarse_to_fine_and_ends_as_the_whole_one() {
    let base = Preset::TiltedEight.params();
    let x = AtlasAxis::new(ParamField::Omega2, 0.0, 80.0, 100).unwrap();
    let y = AtlasAxis::new(ParamField::A, -0.02, 0.02, 70).unwrap();
    let whole = atlas(&base, x.field, &x.values, y.field, &y.values).unwrap();
    // In slices of any size (the frame budget), natively shared out among the cores or not:
    // the same cells.
    for slice in [1, 37, 600, 100_000] {
        let mut job = AtlasJob::new(base, x.clone(), y.clone());
        let mut last_progress = 0.0;
        let mut first_pass = true;
        while !job.is_complete() {
            assert!(job.work(slice) > 0);
            assert!(job.progress() > last_progress);
            last_progress = job.progress();
            if first_pass {
                // After the first slice something is shown everywhere (the coarse picture).
                assert!((0..100).all(|i| (0..70).all(|j| job.display(i, j).is_some())));
                first_pass = false;
            }
        }
        assert_eq!(job.work(slice), 0);
        for j in 0..70 {
            for i in 0..100 {
                assert_eq!(
                    job.cell(i, j),
                    Some(whole[j * 100 + i]),
                    "slice {slice}: ({i}, {j})"
                );
                assert_eq!(job.display(i, j), job.cell(i, j));
            }
        }
    }
    // Ends outside the range are refused.
    assert!(AtlasAxis::new(ParamField::Beta, 0.0, 95.0, 10).is_err());
    assert!(AtlasAxis::new(ParamField::G, f64::NAN, 1.0, 10).is_err());
}
