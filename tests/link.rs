//! Share links (`app::link`) and the scripting interface's data (`app::script`), natively:
//! the browser test checks the same through the page.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)
#![allow(clippy::disallowed_types)] // native-only tests time parsing: std::time::Instant is fine here

use gyrorotor::app::link::{
    LinkState, MAX_IC_ABS, MAX_QUERY_BYTES, parse_query, percent_decode, to_query,
};
use gyrorotor::app::script::SetCommand;
use gyrorotor::app::warnings::{MAX_QUOTED_CHARS, MAX_SHOWN, Warnings};
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::drive::{MAX_RAMP_S, MIN_RAMP_S};
use gyrorotor::physics::{
    Coefficients, Drive, EquilibriumKind, NamedPreset, ParamField, PhasePortrait, Preset, State,
};
use gyrorotor::sim::{Intent, MAX_TRAJECTORIES, RATES, Sim, showcase_initial_conditions};
use gyrorotor::ui::ViewOptions;
use gyrorotor::ui::layout::{Layout, NamedLayout};
use gyrorotor::ui::phase_plane::PhasePlaneOptions;
use gyrorotor::ui::potential::PotentialOptions;
use gyrorotor::ui::scene_view::{SceneOptions, SceneOverlays};
use gyrorotor::ui::time_series::{TimeSeriesOptions, WINDOWS_S};
use proptest::prelude::*;

/// Every programme, its numbers over their whole ranges (the ends included where allowed).
fn drive_strategy() -> impl Strategy<Value = Drive> {
    prop_oneof![
        Just(Drive::Constant),
        (
            prop_oneof![Just(-1.0e4), Just(1.0e4), -1.0e4f64..=1.0e4],
            prop_oneof![Just(MAX_RAMP_S), Just(MIN_RAMP_S), MIN_RAMP_S..=MAX_RAMP_S],
        )
            .prop_map(|(omega2_end_rad_per_s, duration_s)| Drive::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            }),
        (
            prop_oneof![Just(0.0), Just(1.0 - f64::EPSILON), 0.0f64..1.0],
            prop_oneof![Just(1.0e4), Just(f64::MIN_POSITIVE), 1.0e-9f64..=1.0e4],
        )
            .prop_map(|(depth, omega_rad_per_s)| Drive::Modulated {
                depth,
                omega_rad_per_s,
            }),
    ]
}

fn parse(query: &str) -> (LinkState, Warnings) {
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
    let query = "?e=abc&omega2=12&r=-1&preset=nope&ic=0.5,1;x,2;3&frame=sideways&window=7&bogus=1&beta_deg=45";
    let (state, warnings) = parse(query);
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
    // The first few are kept as text, the rest counted.
    assert_eq!(warnings.shown().len(), MAX_SHOWN);
    assert_eq!(warnings.more(), expected.len() - MAX_SHOWN);
    assert_eq!(
        warnings.lines().last().map(String::as_str),
        Some("and 3 more")
    );
    for (w, e) in warnings.shown().iter().zip(expected) {
        assert!(w.starts_with(e), "{w:?} should start with {e:?}");
    }
    // The last three on their own.
    let (_, rest) = parse("frame=sideways&window=7&bogus=1");
    for (w, e) in rest.shown().iter().zip(&expected[MAX_SHOWN..]) {
        assert!(w.starts_with(e), "{w:?} should start with {e:?}");
    }
    assert_eq!(rest.len(), 3);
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
        assert!(
            warnings.shown()[0].starts_with(&format!("{key}=")),
            "{warnings:?}"
        );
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
    assert!(
        v.scene.rotating_frame
            && v.phase_plane.unwrapped
            && v.phase_plane.direction_field
            && v.time_series.show_dphi
    );
    assert!(v.presentation && !v.phase_plane.contours);
    assert_eq!(v.time_series.time_window_s, 30.0);
    assert_eq!(v.potential.overlay, Some(ParamField::Omega2));
    assert_eq!(state.settings.rate, 0.25);
    assert!(!state.running);
    assert_eq!(to_query(&state), query);
    assert_eq!(parse(&to_query(&state)).0, state);
}

#[test]
fn percent_encoding_and_repeated_keys() {
    assert_eq!(
        percent_decode("0.5%2C1%3B-2%2c3%20x%zz%4"),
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
        j2 in proptest::option::of(prop_oneof![Just(0.0), Just(0.01), Just(1.0e6), 0.0f64..=1.0e6]),
        drive in drive_strategy(),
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
            settings: Settings {
                params,
                initial_conditions,
                support: j2.map_or(gyrorotor::physics::free_support::Support::Driven, |j2_kg_m2| {
                    gyrorotor::physics::free_support::Support::Free { j2_kg_m2 }
                }),
                drive: if j2.is_some() { Drive::Constant } else { drive },
                ..Settings::default()
            },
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
    assert_eq!(
        cmd.preset,
        Some(NamedPreset::Params(Preset::DoubleFigureEight))
    );
    assert_eq!(cmd.fields, vec![(ParamField::Omega2, 20.0)]);
    // A list with an unusable entry is left out whole (the trajectories stay as they are).
    assert!(cmd.add.is_empty(), "{:?}", cmd.add);
    assert_eq!(cmd.running, None);
    let expected = [
        "set: params.e = \"x\" ignored: not a number; allowed range is [0, 1000] m",
        "set: params.z ignored: unknown parameter",
        "set: params.beta_deg = 100 ignored: out of range; allowed range is [0, 90] deg",
        "set: add[1] = {\"phi0\":1} ignored: expected {phi0, dphi0}",
        "set: running ignored: expected true or false, got \"yes\"",
        "set: what ignored: unknown key; allowed: preset, params, trajectories, add, running",
    ];
    assert_eq!(warnings.len(), expected.len(), "{warnings:#?}");
    // The first few kept as text (serde_json orders an object's keys), the rest counted.
    let lines = warnings.lines();
    assert_eq!(lines.len(), MAX_SHOWN + 1, "{lines:#?}");
    assert_eq!(lines[MAX_SHOWN], "and 1 more");
    for w in warnings.shown() {
        assert!(
            expected.iter().any(|e| w.starts_with(e)),
            "unexpected {w:?} (expected one of {expected:#?})"
        );
    }
    let (_, w) = SetCommand::parse(&serde_json::json!(42));
    assert_eq!(w.len(), 1);
    assert!(w.shown()[0].starts_with("set: expected an object"));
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

/// A saved session unlike the defaults: another preset, own trajectories, own view and rate.
fn saved_session() -> Settings {
    let mut saved = Settings::showcase(
        Preset::HeavyPendulum
            .params()
            .with(ParamField::E, 0.07)
            .unwrap(),
    );
    saved.initial_conditions.push(State::new(1.25, -0.5));
    saved.view.phase_plane.unwrapped = true;
    saved.view.time_series.time_window_s = 30.0;
    saved.rate = 0.5;
    saved
}

#[test]
fn a_link_without_parameters_or_trajectories_keeps_the_saved_session() {
    let saved = saved_session();
    // What social sites append to every shared link.
    let (state, warnings) = parse_query("?fbclid=IwAR0x", &saved);
    assert_eq!(state.settings, saved, "the saved session, whole");
    assert!(state.running);
    assert_eq!(warnings.shown(), ["fbclid ignored: unknown key"]);
    // Keys that are present override, the rest stays; a bad physics value sets nothing.
    let (state, warnings) = parse_query("?utm_source=x&rate=2&preset=nope&paused=1", &saved);
    assert_eq!(state.settings.params, saved.params);
    assert_eq!(state.settings.initial_conditions, saved.initial_conditions);
    assert_eq!(state.settings.view, saved.view);
    assert_eq!(state.settings.rate, 2.0);
    assert!(!state.running);
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    // A link that sets parameters describes them whole, as `to_query` writes them: relative
    // to the figure-eight preset, with the showcase trajectories of the result.
    let (state, _) = parse_query("?omega2=12", &saved);
    let expected = Preset::FigureEight
        .params()
        .with(ParamField::Omega2, 12.0)
        .unwrap();
    assert_eq!(state.settings.params, expected);
    assert_eq!(state.settings.initial_conditions, showcase(&expected));
    assert_eq!(
        state.settings.view, saved.view,
        "view options stay the session's"
    );
    // Trajectories alone: a figure-eight link with its own trajectories.
    let (state, _) = parse_query("?ic=1,0", &saved);
    assert_eq!(state.settings.params, Preset::FigureEight.params());
    assert_eq!(
        state.settings.initial_conditions,
        vec![State::new(1.0, 0.0)]
    );
    // So every link written from a state reads back to it over any saved session.
    let written = LinkState {
        settings: Settings {
            view: saved.view.clone(),
            rate: saved.rate,
            ..Settings::showcase(Preset::TiltedEight.params())
        },
        running: false,
    };
    assert_eq!(parse_query(&to_query(&written), &saved).0, written);
}

#[test]
fn a_plus_in_a_number_is_its_sign() {
    let (state, warnings) = parse("ic=1e+3,0;-2,+0.5&omega2=+12&g=9.8e+0");
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(
        state.settings.initial_conditions,
        vec![State::new(1000.0, 0.0), State::new(-2.0, 0.5)]
    );
    assert_eq!(state.settings.params.omega2_rad_per_s(), 12.0);
    assert_eq!(state.settings.params.g_m_per_s2(), 9.8);
    // `%2B` is a `+` as well.
    assert_eq!(
        parse("ic=1e%2B3,0").0.settings.initial_conditions,
        vec![State::new(1000.0, 0.0)]
    );
}

#[test]
fn a_crafted_link_is_read_in_linear_time_with_a_handful_of_warnings() {
    // 10⁵ distinct unknown keys: 28.9 s before (a scan of the pairs per key), and 10⁵
    // warnings joined into the notice line.
    let many_keys: String = (0..100_000).map(|k| format!("k{k}=1&")).collect();
    let started = std::time::Instant::now();
    let (state, warnings) = parse(&many_keys);
    let elapsed = started.elapsed();
    println!(
        "10^5 keys ({} bytes) parsed in {elapsed:?}",
        many_keys.len()
    );
    assert!(elapsed.as_secs_f64() < 1.0, "{elapsed:?}");
    assert_eq!(state.settings, Settings::default());
    assert!(
        warnings.shown()[0].starts_with(&format!(
            "link of {} bytes: only its first {MAX_QUERY_BYTES} are read",
            many_keys.len()
        )),
        "{warnings:?}"
    );
    // Only the pairs within the bound are read, each an unknown key.
    assert!(warnings.len() > 1000 && warnings.len() <= MAX_QUERY_BYTES / 4);
    assert!(warnings.lines().len() <= MAX_SHOWN + 1);
    assert!(warnings.joined().len() < 600, "{}", warnings.joined());

    // `ic` with 10⁵ entries: beyond the bound, so not read at all (before: 99 900 warnings,
    // 5.8 MB of text).
    let ics: Vec<String> = (0..100_000).map(|k| format!("{k},0")).collect();
    let started = std::time::Instant::now();
    let (state, warnings) = parse(&format!("omega2=12&ic={}", ics.join(";")));
    assert!(started.elapsed().as_secs_f64() < 1.0);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert_eq!(
        state.settings.params.omega2_rad_per_s(),
        12.0,
        "read up to the bound"
    );
    // Within the bound: 2 000 entries, of which the first 100 are read.
    let ics: Vec<String> = (0..2_000).map(|k| format!("{},0", k % 10)).collect();
    let (state, warnings) = parse(&format!("ic={}", ics.join(";")));
    assert_eq!(state.settings.initial_conditions.len(), MAX_TRAJECTORIES);
    assert_eq!(warnings.len(), 2_000 - MAX_TRAJECTORIES);
    assert_eq!(warnings.shown().len(), MAX_SHOWN);
}

#[test]
fn a_bound_cuts_whole_pairs_only() {
    // `omega2=12` straddling the bound would read as `omega2=1`: it is dropped whole.
    let pad = "x".repeat(MAX_QUERY_BYTES - "pad=".len() - "&omega2=1".len());
    let query = format!("pad={pad}&omega2=12");
    assert!(query.len() > MAX_QUERY_BYTES);
    let (state, warnings) = parse(&query);
    assert_eq!(state.settings.params, Preset::FigureEight.params());
    assert_eq!(warnings.len(), 2, "{warnings:?}"); // the bound, and `pad`
}

#[test]
fn warnings_quote_a_short_prefix_of_a_value() {
    let long = "x".repeat(1_000_000);
    for query in [
        format!("preset={long}"),
        format!("{long}=1"),
        format!("frame={long}"),
        format!("ic={long}"),
    ] {
        // A 1 MB value is over the bound: cut to it, the pair is dropped whole.
        let within = &query[..MAX_QUERY_BYTES / 2];
        let (_, warnings) = parse(within);
        assert_eq!(warnings.len(), 1, "{warnings:?}");
        let w = &warnings.shown()[0];
        // The quoted prefix and the allowed values (the seven presets' names), not the 1 MB.
        assert!(w.len() < 300, "{} bytes: {}…", w.len(), &w[..100]);
        assert!(
            w.contains(&format!("{}…", "x".repeat(MAX_QUOTED_CHARS))),
            "{w}"
        );
    }
    // `set()` quotes a prefix too (before: the whole 50 MB string, copied every frame).
    let started = std::time::Instant::now();
    let (_, warnings) = SetCommand::parse(&serde_json::json!({
        "preset": "x".repeat(50_000_000),
        "params": {"e": "y".repeat(1_000_000)},
        "add": [{"phi0": "z".repeat(1_000_000)}],
    }));
    assert_eq!(warnings.len(), 3);
    for w in warnings.shown() {
        assert!(w.len() < 250, "{} bytes", w.len());
        assert!(w.contains('…'), "{w}");
    }
    assert!(started.elapsed().as_secs_f64() < 2.0);
}

#[test]
fn the_longest_link_fits_the_bound_and_reads_back() {
    // Every parameter off its preset with 17 significant digits, the most trajectories at
    // the largest magnitudes with 17 digits, every view option changed.
    let mut params = Preset::TiltedEight.params();
    for (field, v) in [
        (ParamField::E, 0.012345678901234567),
        (ParamField::R, 0.12345678901234567),
        (ParamField::Beta, 12.345678901234567),
        (ParamField::A, -0.0012345678901234567),
        (ParamField::Omega2, -1234.5678901234567),
        (ParamField::G, 9.876543210987654),
        (ParamField::M, 1.2345678901234567e-7),
        (ParamField::X0, -123.45678901234567),
    ] {
        params = params.with(field, v).unwrap();
    }
    let initial_conditions = (0..MAX_TRAJECTORIES)
        .map(|k| {
            let x = -(MAX_IC_ABS - 0.123456789012345 * (k + 1) as f64);
            State::new(x, x / 3.0)
        })
        .collect();
    let state = LinkState {
        settings: Settings {
            params,
            initial_conditions,
            view: ViewOptions {
                phase_plane: PhasePlaneOptions {
                    unwrapped: true,
                    direction_field: true,
                    contours: false,
                    ..PhasePlaneOptions::default()
                },
                time_series: TimeSeriesOptions {
                    show_dphi: true,
                    time_window_s: 60.0,
                },
                potential: PotentialOptions {
                    overlay: Some(ParamField::Omega2),
                },
                scene: SceneOptions {
                    rotating_frame: true,
                    ..SceneOptions::default()
                },
                presentation: true,
                // The longest theme name.
                theme: gyrorotor::plots::Theme::Projector,
                ..ViewOptions::default()
            },
            rate: 0.125,
            // The longest programme (a free support, `support=free&j2=…`, is shorter and
            // has no programme).
            support: gyrorotor::physics::free_support::Support::Driven,
            drive: Drive::Modulated {
                depth: 0.12345678901234568,
                omega_rad_per_s: 9999.123456789012,
            },
        },
        running: false,
    };
    let query = to_query(&state);
    println!("longest link: {} bytes", query.len());
    assert!(query.len() < MAX_QUERY_BYTES / 2, "{} bytes", query.len());
    let (back, warnings) = parse(&query);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(back, state);
    // Tiny numbers are written with an exponent (1e-300, not 300 zeros).
    let tiny = LinkState {
        settings: Settings {
            initial_conditions: vec![State::new(1e-300, -2.5e-200)],
            ..Settings::default()
        },
        running: true,
    };
    assert_eq!(to_query(&tiny), "ic=1e-300,-2.5e-200");
    assert_eq!(parse(&to_query(&tiny)).0, tiny);
}

proptest! {
    /// Any valid settings saved and restored come back exactly, without a notice.
    #[test]
    fn saved_settings_round_trip_exactly(
        preset in 0usize..6,
        omega2 in -80.0f64..80.0,
        ics in proptest::collection::vec((-MAX_IC_ABS..MAX_IC_ABS, -MAX_IC_ABS..MAX_IC_ABS), 0..=MAX_TRAJECTORIES),
        flags in proptest::collection::vec(any::<bool>(), 11),
        window in 0usize..WINDOWS_S.len(),
        trail_s in 0.01f64..60.0,
        overlay in proptest::option::of(0usize..8),
        rate in 0usize..RATES.len(),
        layout in 0usize..6,
        theme in 0usize..3,
        j2 in proptest::option::of(0.0f64..=1.0e6),
        drive in drive_strategy(),
    ) {
        // Each named layout, an arrangement with shares and an open tab, and no view at all.
        let layout = match layout {
            k if k < NamedLayout::ALL.len() => NamedLayout::ALL[k].layout(),
            4 => Layout::parse("v(h(scene*0.3,phase_plane*0.7)*0.8,tabs(potential,atlas!)*0.2)").unwrap(),
            _ => Layout::none(),
        };
        let settings = Settings {
            params: Preset::ALL[preset].params().with(ParamField::Omega2, omega2).unwrap(),
            initial_conditions: ics.iter().map(|&(p, d)| State::new(p, d)).collect(),
            view: ViewOptions {
                phase_plane: PhasePlaneOptions {
                    unwrapped: flags[0],
                    direction_field: flags[1],
                    contours: flags[2],
                    trail_s,
                },
                time_series: TimeSeriesOptions {
                    show_dphi: flags[3],
                    time_window_s: WINDOWS_S[window],
                },
                presentation: flags[4],
                scene: SceneOptions {
                    rotating_frame: flags[5],
                    overlays: SceneOverlays {
                        trail: flags[6],
                        axes: flags[7],
                        phi_arc: flags[8],
                        omega_arrows: flags[9],
                        energy_bar: flags[10],
                    },
                },
                potential: PotentialOptions {
                    overlay: overlay.map(|k| ParamField::ALL[k]),
                },
                theme: gyrorotor::plots::Theme::ALL[theme],
                layout,
            },
            rate: RATES[rate],
            support: j2.map_or(gyrorotor::physics::free_support::Support::Driven, |j2_kg_m2| {
                gyrorotor::physics::free_support::Support::Free { j2_kg_m2 }
            }),
            // A free support has no programme.
            drive: if j2.is_some() { Drive::Constant } else { drive },
        };
        let stored = serde_json::to_string(&settings).unwrap();
        let (back, notice) = gyrorotor::app::settings_from_storage(Some(&stored));
        prop_assert_eq!(notice, None);
        prop_assert_eq!(back, settings);
    }
}

/// A link's and `set()`'s warnings quote a number as it was typed (`1e300`; `set()` as its
/// JSON text, `1e+300`, as the page's `JSON.stringify` writes it), not its 301 digits, with
/// the allowed range.
#[test]
fn a_warning_quotes_the_number_as_typed() {
    let (_, warnings) = parse_query("omega2=1e300&j2=1e300&support=free", &Settings::default());
    let text = warnings.joined();
    assert!(
        text.contains("omega2=1e300 ignored") && text.contains("[-10000, 10000] rad/s"),
        "{text}"
    );
    assert!(
        text.contains("j2=1e300 ignored") && text.contains("[0, 1000000] kg m²"),
        "{text}"
    );
    assert!(!text.contains("000000000000000"), "{text}");
    let (_, warnings) = SetCommand::parse(&serde_json::json!({
        "params": {"omega2": 1e300},
        "j2": 1e300,
    }));
    let text = warnings.joined();
    assert!(
        text.contains("set: params.omega2 = 1e+300 ignored")
            && text.contains("[-10000, 10000] rad/s"),
        "{text}"
    );
    assert!(
        text.contains("set: j2 = 1e+300 ignored") && text.contains("[0, 1000000] kg m²"),
        "{text}"
    );
    assert!(!text.contains("000000000000000"), "{text}");
    // A J2 beside the driven support: quoted as given too (it is in range, so the value is
    // taken and then refused).
    let (_, warnings) = SetCommand::parse(&serde_json::json!({"support": "driven", "j2": 1e5}));
    let text = warnings.joined();
    assert!(text.contains("only with support"), "{text}");
}

/// Issue 20: an address' query and fragment read as one list; what the app writes keeps the
/// server's part short.
#[test]
fn the_query_and_the_fragment_read_as_one_address_and_a_long_state_goes_in_the_fragment() {
    use gyrorotor::app::link::{
        MAX_SERVER_QUERY_BYTES, address_flag, address_value, join_address, split_address,
        without_key,
    };
    assert_eq!(
        join_address("?omega2=30", "#lecture=paper"),
        "omega2=30&lecture=paper"
    );
    assert_eq!(join_address("", "#lecture=paper"), "lecture=paper");
    assert_eq!(join_address("?a=1", ""), "a=1");
    // The fragment's copy of a key counts (it is read last).
    let both = join_address("?lecture=old&embed=0", "#lecture=new&embed=1");
    assert_eq!(address_value(&both, "lecture").as_deref(), Some("new"));
    assert!(address_flag(&both, "embed"));
    assert!(!address_flag("embed=0", "embed"));
    assert_eq!(
        without_key("omega2=30&lecture=x&ic=0,1", "lecture"),
        "omega2=30&ic=0,1"
    );
    // A state within the bound stays in the query; a longer one joins the lecture.
    let pairs = ["lecture=paper".to_owned(), "bookmark=2".to_owned()];
    let (query, fragment) = split_address("omega2=30", &pairs);
    assert_eq!(
        (query.as_str(), fragment.as_str()),
        ("omega2=30", "lecture=paper&bookmark=2")
    );
    let long = format!("ic={}", vec!["0.1234567890123,0.5"; 400].join(";"));
    assert!(long.len() > MAX_SERVER_QUERY_BYTES);
    let (query, fragment) = split_address(&long, &pairs);
    assert_eq!(query, "");
    assert_eq!(fragment, format!("{long}&lecture=paper&bookmark=2"));
    // …and reads back to the same state.
    let (state, _) = parse_query(
        &without_key(&join_address(&query, &fragment), "lecture"),
        &Settings::default(),
    );
    assert_eq!(state.settings.initial_conditions.len(), MAX_TRAJECTORIES);
}
