//! Share links (`app::link`) and the scripting interface's data (`app::script`), natively:
//! the browser test checks the same through the page.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use gyrorotor::app::link::{LinkState, parse_query, percent_decode, to_query};
use gyrorotor::app::script::SetCommand;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::{Coefficients, EquilibriumKind, ParamField, PhasePortrait, Preset, State};
use gyrorotor::sim::{Intent, MAX_TRAJECTORIES, Sim, showcase_initial_conditions};
use gyrorotor::ui::ViewOptions;
use proptest::prelude::*;

fn parse(query: &str) -> (LinkState, Vec<String>) {
    parse_query(query, &Settings::default())
}

fn showcase(p: &gyrorotor::physics::Params) -> Vec<State> {
    showcase_initial_conditions(&PhasePortrait::new(Coefficients::from_params(p)))
}

#[test]
fn empty_query_is_the_default_state_and_writes_nothing() {
    let (state, warnings) = parse("");
    assert!(warnings.is_empty());
    assert_eq!(state.settings, Settings::default());
    assert!(state.running);
    assert_eq!(to_query(&state), "");
    assert_eq!(parse("?").0, state);
}

#[test]
fn preset_and_overrides_apply_like_the_command_line() {
    let (state, warnings) = parse("?preset=double-figure-eight&omega2=30");
    assert!(warnings.is_empty(), "{warnings:?}");
    let expected = Preset::DoubleFigureEight
        .params()
        .with(ParamField::Omega2, 30.0)
        .unwrap();
    assert_eq!(state.settings.params, expected);
    // No `ic`: the showcase trajectories of the resulting parameters.
    assert_eq!(state.settings.initial_conditions, showcase(&expected));
    let portrait = PhasePortrait::new(Coefficients::from_params(
        &Preset::DoubleFigureEight.params(),
    ));
    assert_eq!(portrait.equilibria.count(EquilibriumKind::Center), 2);
    assert_eq!(portrait.equilibria.count(EquilibriumKind::Saddle), 2);
    assert_eq!(
        to_query(&state),
        "preset=double-figure-eight&omega2=30",
        "the preset, then only what differs from it"
    );
}

#[test]
fn malformed_values_are_ignored_one_by_one_with_a_warning() {
    let (state, warnings) = parse(
        "?e=abc&omega2=12&r=-1&preset=nope&ic=0.5,1;x,2;3&frame=sideways&window=7&bogus=1&beta_deg=45",
    );
    let defaults = Preset::FigureEight.params();
    let p = state.settings.params;
    assert_eq!(p.omega2_rad_per_s(), 12.0);
    assert_eq!(p.beta_deg(), 45.0);
    assert_eq!(p.e_m(), defaults.e_m(), "e=abc ignored");
    assert_eq!(p.r_m(), defaults.r_m(), "r=-1 ignored");
    assert_eq!(
        state.settings.initial_conditions,
        vec![State::new(0.5, 1.0)]
    );
    assert_eq!(state.settings.view, ViewOptions::default());
    let expected = [
        "preset=nope ignored: unknown preset; allowed: heavy-pendulum, figure-eight,",
        "e=abc ignored: not a number; allowed range is [0, 1000] m",
        "r=-1 ignored: out of range; allowed range is [0.000001, 1000] m",
        "ic entry 2 (x,2) ignored: expected PHI0,DPHI0",
        "ic entry 3 (3) ignored: expected PHI0,DPHI0",
        "frame=sideways ignored: allowed: rotating, inertial",
        "window=7 ignored: allowed: 5 s, 10 s, 30 s, 60 s",
        "bogus ignored: unknown key",
    ];
    assert_eq!(warnings.len(), expected.len(), "{warnings:#?}");
    for (w, e) in warnings.iter().zip(expected) {
        assert!(w.starts_with(e), "{w:?} should start with {e:?}");
    }
}

#[test]
fn out_of_range_and_non_finite_numbers_are_refused() {
    for (query, key) in [
        ("omega2=1e5", "omega2"),
        ("beta_deg=91", "beta_deg"),
        ("g=inf", "g"),
        ("a=NaN", "a"),
        ("e=", "e"),
        ("beta_rad=2", "beta_rad"),
    ] {
        let (state, warnings) = parse(query);
        assert_eq!(
            state.settings.params,
            Preset::FigureEight.params(),
            "{query}"
        );
        assert_eq!(warnings.len(), 1, "{query}: {warnings:?}");
        assert!(warnings[0].starts_with(&format!("{key}=")), "{warnings:?}");
    }
    let (state, warnings) = parse("beta_rad=0.5");
    assert!(warnings.is_empty());
    assert!((state.settings.params.beta_deg() - 0.5f64.to_degrees()).abs() < 1e-12);
}

#[test]
fn view_options_rate_and_pause_round_trip() {
    let query = "frame=rotating&unwrapped=1&field=1&contours=0&dphi=1&presentation=1&window=30&overlay=omega2&rate=0.25&paused=1";
    let (state, warnings) = parse(query);
    assert!(warnings.is_empty(), "{warnings:?}");
    let v = &state.settings.view;
    assert!(v.scene_rotating_frame && v.unwrapped && v.direction_field && v.show_dphi);
    assert!(v.presentation && !v.contours);
    assert_eq!(v.time_window_s, 30.0);
    assert_eq!(v.overlay, Some(ParamField::Omega2));
    assert_eq!(state.settings.rate, 0.25);
    assert!(!state.running);
    assert_eq!(to_query(&state), query);
    assert_eq!(parse(&to_query(&state)).0, state);
}

#[test]
fn percent_encoding_and_repeated_keys() {
    assert_eq!(
        percent_decode("0.5%2C1%3B-2%2c3+x%zz%4"),
        "0.5,1;-2,3 x%zz%4"
    );
    let (state, _) = parse("ic=0.5%2C1%3B-2%2C3&omega2=5&omega2=7");
    assert_eq!(
        state.settings.initial_conditions,
        vec![State::new(0.5, 1.0), State::new(-2.0, 3.0)]
    );
    assert_eq!(
        state.settings.params.omega2_rad_per_s(),
        7.0,
        "the last one counts"
    );
    // An empty `ic` means no trajectories (not the showcase ones).
    let (state, warnings) = parse("ic=");
    assert!(warnings.is_empty());
    assert!(state.settings.initial_conditions.is_empty());
    assert_eq!(to_query(&state), "ic=");
}

#[test]
fn at_most_the_trajectory_limit_is_read() {
    let ics: Vec<String> = (0..MAX_TRAJECTORIES + 3)
        .map(|k| format!("{k},0"))
        .collect();
    let (state, warnings) = parse(&format!("ic={}", ics.join(";")));
    assert_eq!(state.settings.initial_conditions.len(), MAX_TRAJECTORIES);
    assert_eq!(warnings.len(), 3);
}

proptest! {
    /// Any valid state written as a link reads back to exactly the same state, every digit.
    #[test]
    fn links_round_trip_exactly(
        preset in 0usize..6,
        e in 0.0f64..0.2, omega2 in -80.0f64..80.0, beta in 0.0f64..90.0,
        change in proptest::collection::vec(any::<bool>(), 3),
        ics in proptest::collection::vec((-10.0f64..10.0, -20.0f64..20.0), 0..5),
        keep_showcase in any::<bool>(),
        running in any::<bool>(),
    ) {
        let mut params = Preset::ALL[preset].params();
        for (field, v, c) in [(ParamField::E, e, change[0]), (ParamField::Omega2, omega2, change[1]), (ParamField::Beta, beta, change[2])] {
            if c { params = params.with(field, v).unwrap(); }
        }
        let initial_conditions = if keep_showcase {
            showcase(&params)
        } else {
            ics.iter().map(|&(p, d)| State::new(p, d)).collect()
        };
        let state = LinkState {
            settings: Settings { params, initial_conditions, ..Settings::default() },
            running,
        };
        let query = to_query(&state);
        let (back, warnings) = parse(&query);
        prop_assert!(warnings.is_empty(), "{query}: {warnings:?}");
        prop_assert_eq!(back, state);
    }
}

#[test]
fn set_command_validates_each_part() {
    let value = serde_json::json!({
        "params": {"omega2": 20, "e": "x", "z": 1, "beta_deg": 100},
        "add": [{"phi0": 0.5, "dphi0": -1}, {"phi0": 1}],
        "running": "yes",
        "preset": "double-figure-eight",
        "what": 1,
    });
    let (cmd, warnings) = SetCommand::parse(&value);
    assert_eq!(cmd.preset, Some(Preset::DoubleFigureEight));
    assert_eq!(cmd.fields, vec![(ParamField::Omega2, 20.0)]);
    assert_eq!(cmd.add, vec![State::new(0.5, -1.0)]);
    assert_eq!(cmd.running, None);
    let expected = [
        "set: params.e = \"x\" ignored: allowed range is [0, 1000] m",
        "set: params.z ignored: unknown parameter",
        "set: params.beta_deg = 100 ignored: allowed range is [0, 90] deg",
        "set: add[1] = {\"phi0\":1} ignored: expected {phi0, dphi0}",
        "set: running ignored: expected true or false, got \"yes\"",
        "set: what ignored: unknown key; allowed: preset, params, trajectories, add, running",
    ];
    assert_eq!(warnings.len(), expected.len(), "{warnings:#?}");
    for e in expected {
        assert!(
            warnings.iter().any(|w| w.starts_with(e)),
            "missing {e:?} in {warnings:#?}"
        );
    }
    let (_, w) = SetCommand::parse(&serde_json::json!(42));
    assert_eq!(w.len(), 1);
    assert!(w[0].starts_with("set: expected an object"));
}

#[test]
fn set_commands_merge_with_the_state_they_are_applied_to() {
    // Two calls before a frame: the second must not undo the first.
    let mut sim = Sim::new(Preset::FigureEight.params(), &[]);
    for value in [
        serde_json::json!({"params": {"e": 0.1}}),
        serde_json::json!({"params": {"omega2": 12.5}, "add": [{"phi0": 1, "dphi0": 0}]}),
    ] {
        let (cmd, warnings) = SetCommand::parse(&value);
        assert!(warnings.is_empty());
        for intent in cmd.intents(sim.params()) {
            sim.apply(intent);
        }
    }
    assert_eq!(sim.params().e_m(), 0.1);
    assert_eq!(sim.params().omega2_rad_per_s(), 12.5);
    assert_eq!(sim.initial_conditions(), vec![State::new(1.0, 0.0)]);

    // A preset without trajectories brings its showcase ones; `trajectories` replaces them.
    let (cmd, _) = SetCommand::parse(&serde_json::json!({"preset": "tilted-eight"}));
    let intents = cmd.intents(sim.params());
    assert!(intents.contains(&Intent::Clear));
    for intent in intents {
        sim.apply(intent);
    }
    assert_eq!(*sim.params(), Preset::TiltedEight.params());
    assert_eq!(
        sim.initial_conditions(),
        showcase(&Preset::TiltedEight.params())
    );
    let (cmd, _) = SetCommand::parse(&serde_json::json!({
        "trajectories": [{"phi0": -1, "dphi0": 2}], "running": false
    }));
    for intent in cmd.intents(sim.params()) {
        sim.apply(intent);
    }
    assert_eq!(sim.initial_conditions(), vec![State::new(-1.0, 2.0)]);
    assert!(!sim.is_running());
}

#[test]
fn the_app_reports_link_warnings_and_makes_links_to_its_state() {
    let (state, warnings) = parse("e=abc&omega2=12&paused=1");
    let mut app = GyrorotorApp::from_link(state, &warnings, None);
    assert_eq!(
        app.notice(),
        Some("Link: e=abc ignored: not a number; allowed range is [0, 1000] m.")
    );
    assert!(!app.sim().is_running());
    assert_eq!(app.link(), None, "no address: no link");
    app.set_link_base("http://127.0.0.1:8080/".to_owned());
    assert_eq!(
        app.link().as_deref(),
        Some("http://127.0.0.1:8080/?omega2=12&paused=1")
    );
}
