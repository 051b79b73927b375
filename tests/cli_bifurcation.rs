//! `gyrorotor bifurcation`: its JSON (the values asked for, the equilibria at each, the
//! transitions located exactly) and its refusals (exit 2, one line naming the flag).

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::cli::{json, keys, num, refused};
use gyrorotor::physics::{Coefficients, ParamField, Preset};

#[test]
fn prints_the_diagram_and_the_pitchfork_of_the_figure_eight() {
    let v = json(&[
        "bifurcation",
        "--param",
        "omega2",
        "--from",
        "20",
        "--to",
        "50",
        "--samples",
        "31",
    ]);
    assert_eq!(keys(&v), ["equilibria", "param", "transitions", "values"]);
    assert_eq!(v["param"], "omega2");
    let values = v["values"].as_array().unwrap();
    assert_eq!(values.len(), 31);
    assert_eq!(num(&values[0]), 20.0);
    assert_eq!(num(&values[30]), 50.0);
    assert_eq!(num(&values[1]), 21.0);
    let equilibria = v["equilibria"].as_array().unwrap();
    assert_eq!(equilibria.len(), 31);
    // The base is the figure eight with ω2 replaced: its geometry, a = 0.
    let p = Preset::FigureEight.params();
    for (value, eq) in values.iter().zip(equilibria) {
        let c = Coefficients::from_params(&p.with(ParamField::Omega2, num(value)).unwrap());
        let expected = c.equilibria();
        let eq = eq.as_array().unwrap();
        assert_eq!(eq.len(), expected.len(), "ω2 = {value}");
        for (e, x) in eq.iter().zip(expected.iter()) {
            assert_eq!(keys(e), ["kind", "phi"]);
            // Continued along the sweep: the same roots to rounding.
            assert!((num(&e["phi"]) - x.phi_rad).abs() < 1e-13, "{e} vs {x:?}");
            assert_eq!(e["kind"], x.kind.name());
        }
    }
    let transitions = v["transitions"].as_array().unwrap();
    assert_eq!(transitions.len(), 1, "{v}");
    let t = &transitions[0];
    assert_eq!(keys(t), ["phi", "type", "value"]);
    assert_eq!(t["type"], "pitchfork");
    assert_eq!(num(&t["phi"]), 0.0);
    let (e, r, g) = (p.e_m(), p.r_m(), p.g_m_per_s2());
    let (s, c) = p.beta_rad().sin_cos();
    let exact = (g * e * s / (e * e * s * s - r * r * c * c / 4.0)).sqrt();
    assert!(
        ((num(&t["value"]) - exact) / exact).abs() < 1e-13,
        "{t} vs {exact}"
    );
    // Two equilibria below it, four above.
    assert_eq!(equilibria[13].as_array().unwrap().len(), 2); // ω2 = 33
    assert_eq!(equilibria[14].as_array().unwrap().len(), 4); // ω2 = 34
}

#[test]
fn folds_follow_the_parameter_flags_and_the_default_samples() {
    let v = json(&[
        "bifurcation",
        "--preset",
        "tilted-eight",
        "--param",
        "a",
        "--from",
        "-0.01",
        "--to",
        "0.01",
    ]);
    assert_eq!(v["param"], "a");
    assert_eq!(v["values"].as_array().unwrap().len(), 401);
    let t = v["transitions"].as_array().unwrap();
    let kinds: Vec<&str> = t.iter().map(|t| t["type"].as_str().unwrap()).collect();
    assert_eq!(kinds, ["fold", "fold"], "{v}");
    // Symmetric: a → −a mirrors φ → −φ.
    let mirrored = |x: f64, y: f64| ((x + y) / y).abs() < 1e-13;
    assert!(mirrored(num(&t[0]["value"]), num(&t[1]["value"])), "{v}");
    assert!(mirrored(num(&t[0]["phi"]), num(&t[1]["phi"])), "{v}");
    // Outside the astroid (ω2 = 10) there is none.
    let v = json(&[
        "bifurcation",
        "--omega2",
        "10",
        "--param",
        "a",
        "--from",
        "-0.01",
        "--to",
        "0.01",
    ]);
    assert!(v["transitions"].as_array().unwrap().is_empty());
    // A constant potential: no equilibrium listed, no transition.
    let v = json(&[
        "bifurcation",
        "--omega2",
        "0",
        "--g",
        "0",
        "--param",
        "a",
        "--from",
        "-1",
        "--to",
        "1",
        "--samples",
        "3",
    ]);
    assert!(
        v["equilibria"]
            .as_array()
            .unwrap()
            .iter()
            .all(|e| e.as_array().unwrap().is_empty())
    );
    assert!(v["transitions"].as_array().unwrap().is_empty());
}

#[test]
fn bad_input_names_the_flag_and_the_allowed_range() {
    let base = [
        "bifurcation",
        "--param",
        "omega2",
        "--from",
        "20",
        "--to",
        "50",
    ];
    let with = |flag: &'static str, value: &'static str| {
        let mut args: Vec<&str> = base.to_vec();
        match args.iter().position(|a| *a == flag) {
            Some(i) => args[i + 1] = value,
            None => args.extend([flag, value]),
        }
        refused(&args)
    };
    let err = with("--param", "m");
    assert!(
        err.contains("'--param <NAME>'") && err.contains("e, r, beta_deg, a, omega2, g"),
        "{err}"
    );
    let err = with("--from", "-2e4");
    assert!(
        err.contains("'--from <X>'") && err.contains("[-10000, 10000] rad/s"),
        "{err}"
    );
    let err = with("--to", "nan");
    assert!(
        err.contains("'--to <Y>'") && err.contains("finite"),
        "{err}"
    );
    let err = with("--to", "10");
    assert!(
        err.contains("'--to <Y>'") && err.contains("greater than --from"),
        "{err}"
    );
    let err = with("--to", "20");
    assert!(err.contains("'--to <Y>'"), "{err}");
    for samples in ["1", "100001", "2.5", "x"] {
        let err = with("--samples", samples);
        assert!(
            err.contains("'--samples <N>'") && err.contains("[2, 100000]"),
            "{samples}: {err}"
        );
    }
    let err = refused(&["bifurcation", "--param", "e", "--from", "-0.1", "--to", "1"]);
    assert!(
        err.contains("'--from <X>'") && err.contains("[0, 1000] m"),
        "{err}"
    );
    let err = refused(&[
        "bifurcation",
        "--param",
        "beta_deg",
        "--from",
        "10",
        "--to",
        "91",
    ]);
    assert!(
        err.contains("'--to <Y>'") && err.contains("[0, 90] deg"),
        "{err}"
    );
    let err = refused(&["bifurcation", "--from", "1", "--to", "2"]);
    assert!(err.contains("--param"), "{err}");
}
