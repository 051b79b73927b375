//! `window.gyrorotor.set()` against a running app: an ignored field changes nothing, every
//! refusal says what and why (in the result and the notice line, with the link's words),
//! `set(state())` restores the state, and a notice about a state ends with that state.
//!
//! The page's `set()` is `SetCommand::parse`, then `refuse_for` against the state the call
//! will meet, then `GyrorotorApp::apply_script` (which refuses again against the frame's
//! state): [`set`] below is that path natively.

#![allow(clippy::unwrap_used)] // tests may unwrap

use egui_kittest::Harness;
use gyrorotor::app::link::parse_query;
use gyrorotor::app::script::{STATE_ONLY_KEYS, ScriptState, SetCommand, SetTarget};
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::free_support::Support;
use gyrorotor::physics::{Drive, DrivePreset, NamedPreset, Preset, State};
use gyrorotor::sim::{Intent, MAX_TRAJECTORIES};
use proptest::prelude::*;

const RAMP: Drive = Drive::Ramp {
    omega2_end_rad_per_s: 50.0,
    duration_s: 10.0,
};
const MODULATED: Drive = Drive::Modulated {
    depth: 0.01,
    omega_rad_per_s: 10.0,
};

/// A paused app (the default settings: the figure eight and its four showcase trajectories).
fn harness_with(settings: Settings) -> Harness<'static, GyrorotorApp> {
    let mut app = GyrorotorApp::from_settings(settings, None);
    app.push_intent(Intent::SetRunning(false));
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app);
    h.run_steps(1);
    h
}

fn harness() -> Harness<'static, GyrorotorApp> {
    harness_with(Settings::default())
}

/// `set(value)` as the page runs it; returns what the call returns (its warnings) after the
/// next frame has applied it.
fn set(h: &mut Harness<'static, GyrorotorApp>, value: serde_json::Value) -> Vec<String> {
    let (mut command, mut warnings) = SetCommand::parse(&value);
    let target = SetTarget::of_state(&ScriptState::of(h.state_mut(), 0, &[]));
    command.refuse_for(&target, &mut warnings);
    let mut lines = warnings.lines();
    let later = h.state_mut().apply_script(&command, &lines);
    assert!(
        later.is_empty(),
        "refused only against the frame's state: {later:?}"
    );
    lines.extend(later);
    h.run_steps(1);
    lines
}

fn state(h: &mut Harness<'static, GyrorotorApp>) -> ScriptState {
    ScriptState::of(h.state_mut(), 0, &[])
}

#[test]
fn an_ignored_list_of_trajectories_leaves_them_as_they_are() {
    for bad in [
        serde_json::json!({"trajectories": [{"phi0": "0.5", "dphi0": 0}]}),
        serde_json::json!({"trajectories": {"phi0": 0.5, "dphi0": 0}}),
        serde_json::json!({"trajectories": [{"phi0": 0.5, "dphi0": 0}, {"phi0": 2e6, "dphi0": 0}]}),
        serde_json::json!({"trajectories": vec![serde_json::json!({"phi0": 0.1, "dphi0": 0}); 150]}),
        serde_json::json!({"add": [{"phi0": 0.5, "dphi0": 0}, {"dphi0": 1}]}),
    ] {
        let mut h = harness();
        let before = h.state().sim().initial_conditions();
        assert_eq!(before.len(), 4, "the four showcase trajectories");
        let link_before = h.state_mut().query().to_owned();
        let warnings = set(&mut h, bad.clone());
        assert_eq!(warnings.len(), 1, "{bad}: {warnings:?}");
        assert!(
            warnings[0].contains("ignored") && warnings[0].contains("left as they are"),
            "{warnings:?}"
        );
        assert_eq!(h.state().sim().initial_conditions(), before, "{bad}");
        assert_eq!(
            h.state_mut().query(),
            link_before,
            "{bad}: the link keeps ic"
        );
        assert_eq!(
            h.state().notice(),
            Some(format!("{}.", warnings[0]).as_str()),
            "the notice line says it too"
        );
    }
}

#[test]
fn a_programme_on_a_free_support_is_refused_with_the_links_words() {
    let (_, link_warnings) = parse_query(
        "support=free&drive=ramp&omega2_end=50&ramp_s=10",
        &Settings::default(),
    );
    assert_eq!(
        link_warnings.lines(),
        vec!["drive=ramp ignored: a free support has no programme"]
    );
    let mut h = harness();
    assert!(set(&mut h, serde_json::json!({"support": "free"})).is_empty());
    let warnings = set(
        &mut h,
        serde_json::json!({"drive": "ramp", "omega2_end": 50, "ramp_s": 10}),
    );
    assert_eq!(
        warnings,
        vec![format!("set: {}", link_warnings.lines()[0])],
        "the link's words"
    );
    assert_eq!(h.state().sim().drive(), Drive::Constant);
    assert_eq!(
        h.state().notice(),
        Some("set: drive=ramp ignored: a free support has no programme.")
    );
    // Both in one call: the support changes, the programme is refused.
    let mut h = harness();
    let warnings = set(
        &mut h,
        serde_json::json!({"support": "free", "drive": {"kind": "modulated", "mod_depth": 0.1, "mod_omega": 5}}),
    );
    assert_eq!(
        warnings,
        vec!["set: drive=modulated ignored: a free support has no programme"]
    );
    assert!(h.state().sim().free_mode().is_some());
    assert_eq!(h.state().sim().drive(), Drive::Constant);
}

#[test]
fn a_programmes_preset_on_a_free_support_says_its_programme_is_left_out() {
    let mut h = harness();
    set(&mut h, serde_json::json!({"support": "free"}));
    let warnings = set(
        &mut h,
        serde_json::json!({"preset": "spin-up-through-the-pitchfork"}),
    );
    assert_eq!(
        warnings,
        vec!["set: drive=ramp ignored: a free support has no programme"]
    );
    let sim = h.state().sim();
    // The rest of the preset applies: its parameters and its start, on the free support.
    assert_eq!(*sim.params(), DrivePreset::SpinUp.params());
    assert_eq!(
        sim.initial_conditions(),
        DrivePreset::SpinUp.initial_conditions()
    );
    assert!(sim.free_mode().is_some());
    assert_eq!(sim.drive(), Drive::Constant);
    // The link says the same of the same request.
    let (_, link_warnings) = parse_query(
        "support=free&preset=spin-up-through-the-pitchfork",
        &Settings::default(),
    );
    assert_eq!(
        link_warnings.lines(),
        vec!["drive=ramp ignored: a free support has no programme"]
    );
}

#[test]
fn trajectories_added_beyond_the_limit_are_refused_whole_with_a_warning() {
    let settings = Settings {
        initial_conditions: (0..MAX_TRAJECTORIES)
            .map(|i| State::new(0.01 * i as f64, 0.0))
            .collect(),
        ..Settings::default()
    };
    let mut h = harness_with(settings);
    let before = h.state().sim().initial_conditions();
    let add: Vec<_> = (0..5)
        .map(|i| serde_json::json!({"phi0": 1.0 + f64::from(i), "dphi0": 0}))
        .collect();
    let warnings = set(&mut h, serde_json::json!({ "add": add }));
    assert_eq!(
        warnings,
        vec![format!(
            "set: add ignored: {MAX_TRAJECTORIES} trajectories and 5 more would be over the \
             limit; at most {MAX_TRAJECTORIES} trajectories"
        )]
    );
    assert_eq!(h.state().sim().initial_conditions(), before);
    assert!(h.state().notice().unwrap().starts_with("set: add ignored"));
    // The next call's result replaces it: one with nothing to refuse ends it.
    // Replacing them first makes room, in the same call.
    let warnings = set(
        &mut h,
        serde_json::json!({"trajectories": [{"phi0": 0.5, "dphi0": 0}], "add": add}),
    );
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(h.state().sim().trajectories().len(), 6);
    assert_eq!(h.state().notice(), None);
    // A selection of a trajectory that will not be there.
    let warnings = set(&mut h, serde_json::json!({"selected": 6}));
    assert_eq!(
        warnings,
        vec!["set: selected = 6 ignored: there are 6 trajectories (0 to 5)"]
    );
    assert_eq!(h.state().sim().selected(), Some(5), "the last added");
    assert!(set(&mut h, serde_json::json!({"selected": 2})).is_empty());
    assert_eq!(h.state().sim().selected(), Some(2));
}

#[test]
fn two_calls_before_a_frame_are_refused_against_the_state_the_first_leads_to() {
    // The page queues both calls against the last frame's state: the second must see the
    // first's support and trajectories.
    let mut h = harness();
    let state = state(&mut h);
    let mut target = SetTarget::of_state(&state);
    assert_eq!(target, SetTarget::of(h.state().sim()));
    let mut all = Vec::new();
    for value in [
        serde_json::json!({"support": "free"}),
        serde_json::json!({"drive": "ramp", "omega2_end": 50, "ramp_s": 10}),
    ] {
        let (mut command, mut warnings) = SetCommand::parse(&value);
        target = command.refuse_for(&target, &mut warnings);
        all.extend(warnings.lines());
        let later = h.state_mut().apply_script(&command, &warnings.lines());
        assert!(later.is_empty(), "{later:?}");
    }
    h.run_steps(1);
    assert_eq!(
        all,
        vec!["set: drive=ramp ignored: a free support has no programme"]
    );
    assert!(h.state().sim().free_mode().is_some());
    assert_eq!(target, SetTarget::of(h.state().sim()));
    // Unrefused, the app itself refuses it against the frame's state (the page's state
    // moved on between the call and the frame).
    let (command, _) =
        SetCommand::parse(&serde_json::json!({"drive": "ramp", "omega2_end": 50, "ramp_s": 10}));
    let later = h.state_mut().apply_script(&command, &[]);
    assert_eq!(
        later,
        vec!["set: drive=ramp ignored: a free support has no programme"]
    );
}

/// What `set(state())` must restore: everything a script can set.
fn settable(s: &ScriptState) -> serde_json::Value {
    let json = serde_json::to_value(s).unwrap();
    let mut object = json.as_object().unwrap().clone();
    object.retain(|k, _| !STATE_ONLY_KEYS.contains(&k.as_str()));
    let trajectories: Vec<_> = s
        .trajectories
        .iter()
        .map(|t| serde_json::json!({"phi0": t.phi0, "dphi0": t.dphi0}))
        .collect();
    object.insert("trajectories".into(), trajectories.into());
    object.into()
}

#[test]
fn set_of_state_restores_every_preset_support_and_programme() {
    let mut cases = Vec::new();
    for preset in Preset::ALL.map(NamedPreset::Params) {
        for support in [Support::Driven, Support::Free { j2_kg_m2: 0.02 }] {
            cases.push((preset, support, Drive::Constant));
        }
        for drive in [RAMP, MODULATED] {
            cases.push((preset, Support::Driven, drive));
        }
    }
    for p in DrivePreset::ALL {
        cases.push((NamedPreset::Drive(p), Support::Driven, p.drive()));
        cases.push((
            NamedPreset::Drive(p),
            Support::Free { j2_kg_m2: 0.5 },
            Drive::Constant,
        ));
    }
    assert!(cases.len() >= 26, "{}", cases.len());
    for (preset, support, drive) in cases {
        let settings = Settings {
            params: preset.params(),
            initial_conditions: vec![State::new(0.3, -0.2), State::new(-1.0, 2.5)],
            support,
            drive,
            ..Settings::default()
        };
        let mut h = harness_with(settings);
        h.state_mut().push_intent(Intent::Select(0));
        h.run_steps(3);
        let wanted = state(&mut h);
        assert_eq!(wanted.support, support.name());
        assert_eq!(wanted.drive, drive);
        // Into a different state: another preset, the other support, no programme, running.
        let mut other = harness();
        set(
            &mut other,
            serde_json::json!({"preset": "tilted-eight", "running": true}),
        );
        if support == Support::Driven {
            set(
                &mut other,
                serde_json::json!({"support": "free", "j2": 3.0}),
            );
        }
        let whole = serde_json::to_value(&wanted).unwrap();
        let warnings = set(&mut other, whole);
        assert!(
            warnings.is_empty(),
            "{preset:?} {support:?} {drive:?}: {warnings:?}"
        );
        let got = state(&mut other);
        assert_eq!(
            settable(&got),
            settable(&wanted),
            "{preset:?} {support:?} {drive:?}"
        );
        assert_eq!(other.state().sim().support(), support);
        assert_eq!(other.state_mut().query(), h.state_mut().query());
    }
}

#[test]
fn state_drive_is_taken_by_set() {
    for drive in [RAMP, MODULATED, Drive::Constant] {
        let (command, warnings) = SetCommand::parse(
            &serde_json::json!({ "drive": serde_json::to_value(drive).unwrap() }),
        );
        assert!(warnings.is_empty(), "{drive:?}: {warnings:?}");
        assert_eq!(command.drive, Some(drive));
    }
    // The state's names are checked as the link's are.
    let (command, warnings) = SetCommand::parse(&serde_json::json!({
        "drive": {"kind": "modulated", "depth": 1.5, "omega_rad_per_s": 10}
    }));
    assert_eq!(command.drive, None);
    assert!(warnings.joined().contains("mod_depth"), "{warnings:?}");
}

#[test]
fn every_key_of_state_is_settable_or_known_to_follow_from_them() {
    let mut h = harness();
    let json = serde_json::to_value(state(&mut h)).unwrap();
    let settable = [
        "params",
        "trajectories",
        "selected",
        "running",
        "theme",
        "support",
        "j2",
        "drive",
    ];
    for key in json.as_object().unwrap().keys() {
        assert!(
            settable.contains(&key.as_str()) ^ STATE_ONLY_KEYS.contains(&key.as_str()),
            "{key}: neither settable nor state-only (or both)"
        );
    }
    for key in STATE_ONLY_KEYS {
        assert!(json.get(key).is_some(), "{key} is not a key of state()");
    }
    // A typo is still an unknown key.
    let (_, warnings) = SetCommand::parse(&serde_json::json!({"paramz": {}}));
    assert!(warnings.joined().contains("unknown key"));
}

#[test]
fn a_notice_about_the_free_support_ends_when_the_support_is_driven_again() {
    let (link, warnings) = parse_query(
        "drive=modulated&mod_depth=0.01&mod_omega=10",
        &Settings::default(),
    );
    assert!(warnings.is_empty());
    let mut app = GyrorotorApp::from_link(link, &warnings, None);
    app.push_intent(Intent::SetRunning(false));
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .build_eframe(move |_cc| app);
    h.run_steps(1);
    assert_eq!(h.state().sim().drive(), MODULATED);
    set(
        &mut h,
        serde_json::json!({"drive": "constant", "support": "free", "j2": 0.01}),
    );
    assert!(h.state().sim().free_mode().is_some());
    set(&mut h, serde_json::json!({"support": "driven"}));
    assert!(h.state().sim().free_mode().is_none());
    let notice = h.state().notice();
    assert!(
        notice.is_none_or(|n| !n.contains("free")),
        "a notice about the free support outlived it: {notice:?}"
    );
    // With a programme running, freeing the support says it is off, and driving it again
    // ends the notice.
    set(
        &mut h,
        serde_json::json!({"drive": "modulated", "mod_depth": 0.01, "mod_omega": 10}),
    );
    set(&mut h, serde_json::json!({"support": "free"}));
    assert!(h.state().notice().unwrap().contains("programme is off"));
    set(&mut h, serde_json::json!({"support": "driven"}));
    assert_eq!(h.state().notice(), None);
}

#[test]
fn a_newer_notice_of_the_sims_shows_over_an_older_one_of_the_apps() {
    let mut h = harness();
    set(&mut h, serde_json::json!({"running": "yes"}));
    assert!(
        h.state()
            .notice()
            .unwrap()
            .starts_with("set: running ignored")
    );
    h.state_mut()
        .push_intent(Intent::AddTrajectory(State::new(f64::NAN, 0.0)));
    h.run_steps(1);
    assert_eq!(
        h.state().notice(),
        Some("Ignored an initial condition that is not finite.")
    );
    set(&mut h, serde_json::json!({"j2": "x"}));
    assert!(h.state().notice().unwrap().starts_with("set: j2"));
}

/// One `set()` field as the generator draws it: valid, or refused (a wrong type, out of
/// range, a bad entry).
#[derive(Clone, Debug)]
enum Field {
    Absent,
    Valid(serde_json::Value),
    Invalid(serde_json::Value),
}

fn field(
    valid: BoxedStrategy<serde_json::Value>,
    invalid: BoxedStrategy<serde_json::Value>,
) -> impl Strategy<Value = Field> {
    prop_oneof![
        Just(Field::Absent),
        valid.prop_map(Field::Valid),
        invalid.prop_map(Field::Invalid),
    ]
}

fn ic(max: f64) -> impl Strategy<Value = serde_json::Value> {
    (-max..=max, -max..=max).prop_map(|(p, d)| serde_json::json!({"phi0": p, "dphi0": d}))
}

fn trajectories_field() -> impl Strategy<Value = Field> {
    let valid =
        prop::collection::vec(ic(1e6), 0..=MAX_TRAJECTORIES).prop_map(serde_json::Value::from);
    let invalid = prop_oneof![
        // A bad entry among good ones: a string, a missing key, out of range.
        (
            prop::collection::vec(ic(10.0), 0..6),
            0usize..6,
            prop_oneof![
                Just(serde_json::json!({"phi0": "0.5", "dphi0": 0})),
                Just(serde_json::json!({"phi0": 0.5})),
                (1.0e6f64..1e300).prop_map(|x| serde_json::json!({"phi0": x, "dphi0": 0})),
                Just(serde_json::json!(null)),
            ]
        )
            .prop_map(|(mut good, at, bad)| {
                good.insert(at.min(good.len()), bad);
                serde_json::Value::from(good)
            }),
        Just(serde_json::json!({"phi0": 0.5, "dphi0": 0})),
        Just(serde_json::json!("0.5,0")),
        (MAX_TRAJECTORIES + 1..=MAX_TRAJECTORIES + 60).prop_map(|n| {
            serde_json::Value::from(vec![serde_json::json!({"phi0": 0.1, "dphi0": 0}); n])
        }),
    ];
    field(valid.boxed(), invalid.boxed())
}

fn params_field() -> impl Strategy<Value = Field> {
    let valid = (0.0f64..=1000.0, -1.0e4f64..=1.0e4)
        .prop_map(|(e, omega2)| serde_json::json!({"e": e, "omega2": omega2}));
    let invalid = prop_oneof![
        Just(serde_json::json!({"e": "0.1"})),
        (1000.0f64..1e300).prop_map(|e| serde_json::json!({"e": e})),
        Just(serde_json::json!({"beta_deg": 91})),
        Just(serde_json::json!([1, 2])),
    ];
    field(valid.boxed(), invalid.boxed())
}

fn running_field() -> impl Strategy<Value = Field> {
    field(
        any::<bool>().prop_map(serde_json::Value::from).boxed(),
        prop_oneof![Just(serde_json::json!("yes")), Just(serde_json::json!(1))].boxed(),
    )
}

fn support_field() -> impl Strategy<Value = Field> {
    field(
        prop_oneof![
            Just(serde_json::json!("free")),
            Just(serde_json::json!("driven"))
        ]
        .boxed(),
        prop_oneof![
            Just(serde_json::json!("loose")),
            Just(serde_json::json!(true))
        ]
        .boxed(),
    )
}

fn drive_field() -> impl Strategy<Value = Field> {
    let valid = prop_oneof![
        Just(serde_json::json!({"kind": "constant"})),
        (-1.0e4f64..=1.0e4, 0.01f64..=1e4).prop_map(
            |(end, s)| serde_json::json!({"kind": "ramp", "omega2_end": end, "ramp_s": s})
        ),
        (0.0f64..0.999, 0.01f64..=1e4).prop_map(
            |(d, w)| serde_json::json!({"kind": "modulated", "depth": d, "omega_rad_per_s": w})
        ),
    ];
    let invalid = prop_oneof![
        Just(serde_json::json!({"kind": "ramp", "omega2_end": 50})),
        (1.0f64..1e300)
            .prop_map(|d| serde_json::json!({"kind": "modulated", "mod_depth": d, "mod_omega": 5})),
        Just(serde_json::json!({"kind": "spin"})),
        Just(serde_json::json!({"kind": "ramp", "omega2_end": 50, "ramp_s": 10, "extra": 1})),
    ];
    field(valid.boxed(), invalid.boxed())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(96))]

    /// Each field of a `set()` is applied whole, or left as it was with a warning that names
    /// it: never half.
    #[test]
    fn each_field_of_set_applies_whole_or_not_at_all(
        trajectories in trajectories_field(),
        params in params_field(),
        running in running_field(),
        support in support_field(),
        drive in drive_field(),
    ) {
        let mut h = harness();
        let before = state(&mut h);
        let mut value = serde_json::Map::new();
        for (key, f) in [
            ("trajectories", &trajectories),
            ("params", &params),
            ("running", &running),
            ("support", &support),
            ("drive", &drive),
        ] {
            match f {
                Field::Absent => {}
                Field::Valid(v) | Field::Invalid(v) => {
                    value.insert(key.to_owned(), v.clone());
                }
            }
        }
        let warnings = set(&mut h, value.into()).join("\n");
        let after = state(&mut h);
        let free_after = match &support {
            Field::Valid(v) => v == "free",
            _ => before.support == "free",
        };
        match &trajectories {
            Field::Valid(list) => {
                let wanted: Vec<(f64, f64)> = list.as_array().unwrap().iter()
                    .map(|t| (t["phi0"].as_f64().unwrap(), t["dphi0"].as_f64().unwrap()))
                    .collect();
                let got: Vec<(f64, f64)> = after.trajectories.iter().map(|t| (t.phi0, t.dphi0)).collect();
                prop_assert_eq!(got, wanted);
            }
            Field::Invalid(_) => {
                prop_assert!(warnings.contains("set: trajectories"), "{}", warnings);
            }
            Field::Absent => {}
        }
        if !matches!(trajectories, Field::Valid(_)) {
            let got: Vec<(f64, f64)> = after.trajectories.iter().map(|t| (t.phi0, t.dphi0)).collect();
            let was: Vec<(f64, f64)> = before.trajectories.iter().map(|t| (t.phi0, t.dphi0)).collect();
            prop_assert_eq!(got, was);
        }
        match &params {
            Field::Valid(v) => {
                prop_assert_eq!(after.params.e_m(), v["e"].as_f64().unwrap());
                prop_assert_eq!(after.params.omega2_rad_per_s(), v["omega2"].as_f64().unwrap());
            }
            Field::Invalid(_) => {
                prop_assert!(warnings.contains("set: params"), "{}", warnings);
                prop_assert_eq!(after.params, before.params);
            }
            Field::Absent => prop_assert_eq!(after.params, before.params),
        }
        match &running {
            Field::Valid(v) => prop_assert_eq!(after.running, v.as_bool().unwrap()),
            Field::Invalid(_) => {
                prop_assert!(warnings.contains("set: running"), "{}", warnings);
                prop_assert_eq!(after.running, before.running);
            }
            Field::Absent => prop_assert_eq!(after.running, before.running),
        }
        match &support {
            Field::Valid(v) => prop_assert_eq!(after.support, v.as_str().unwrap()),
            Field::Invalid(_) => {
                prop_assert!(warnings.contains("set: support"), "{}", warnings);
                prop_assert_eq!(after.support, before.support);
            }
            Field::Absent => prop_assert_eq!(after.support, before.support),
        }
        match &drive {
            Field::Valid(v) => {
                let wanted = match v["kind"].as_str().unwrap() {
                    "ramp" => Drive::Ramp {
                        omega2_end_rad_per_s: v["omega2_end"].as_f64().unwrap(),
                        duration_s: v["ramp_s"].as_f64().unwrap(),
                    },
                    "modulated" => Drive::Modulated {
                        depth: v["depth"].as_f64().unwrap(),
                        omega_rad_per_s: v["omega_rad_per_s"].as_f64().unwrap(),
                    },
                    _ => Drive::Constant,
                };
                if free_after && !wanted.is_constant() {
                    prop_assert!(warnings.contains("a free support has no programme"), "{}", warnings);
                    prop_assert_eq!(after.drive, Drive::Constant);
                } else {
                    prop_assert_eq!(after.drive, wanted);
                }
            }
            Field::Invalid(_) => {
                prop_assert!(warnings.contains("set: drive") || warnings.contains("set: mod_depth"), "{}", warnings);
                prop_assert_eq!(after.drive, before.drive);
            }
            Field::Absent => prop_assert_eq!(after.drive, before.drive),
        }
        // Nothing valid was refused.
        let refusals = warnings.lines().count();
        let invalid = [&trajectories, &params, &running, &support, &drive]
            .iter()
            .filter(|f| matches!(f, Field::Invalid(_)))
            .count();
        let refused_programme = usize::from(warnings.contains("a free support has no programme"));
        prop_assert!(refusals >= invalid, "{}", warnings);
        prop_assert!(refusals <= 2 * invalid + refused_programme, "{}", warnings);
    }
}

/// `window.gyrorotor.layout()`'s JSON: the views' plotting areas by name, in the order the
/// page has always read them (from the views' registry), `null` where not shown, then the
/// tiles, the layout and the sliders.
#[test]
fn layout_json_names_the_views_in_their_order_then_tiles_layout_and_sliders() {
    use eframe::egui;
    use gyrorotor::app::script::ScreenRects;
    use gyrorotor::ui::layout::ViewKind;
    use gyrorotor::ui::views::ViewStates;
    let rect = egui::Rect::from_min_size(egui::pos2(1.0, 2.0), egui::vec2(3.0, 4.0));
    let shown =
        |k: ViewKind| (k == ViewKind::PhasePlane || k == ViewKind::Poincare).then_some(rect);
    let screen = ScreenRects {
        views: ViewStates::default()
            .rects()
            .into_iter()
            .map(|(k, _)| (k, shown(k)))
            .collect(),
        tiles: vec![("phase_plane", rect)],
        arrangement: "standard".to_owned(),
        sliders: [("e", rect)].into_iter().collect(),
        controls: [("parameters", rect)].into_iter().collect(),
    };
    let page = screen.to_page(2.0, 10.0, 20.0);
    let r = r#"{"x":12.0,"y":24.0,"width":6.0,"height":8.0}"#;
    assert_eq!(
        serde_json::to_string(&page).unwrap(),
        format!(
            r#"{{"phase_plane":{r},"potential":null,"time_series":null,"scene":null,"lambda_psi":null,"period_energy":null,"bifurcation":null,"atlas":null,"poincare":{r},"tiles":{{"phase_plane":{r}}},"layout":"standard","sliders":{{"e":{r}}},"controls":{{"parameters":{r}}}}}"#
        )
    );
    assert_eq!(screen.view(ViewKind::Poincare), Some(rect));
    assert_eq!(screen.view(ViewKind::Scene), None);
    assert!(page.view("phase_plane").is_some() && page.view("bookmarks").is_none());
}
