//! The programmed support speed in the app (physics.md §9): the spin-up preset and its
//! wells, the mirror image, the ω2 read-out following ω2(t), the instantaneous portrait,
//! links, set() and saved settings carrying the programme.

#![allow(clippy::unwrap_used)] // tests may unwrap

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable};
use gyrorotor::app::link::{parse_query, to_query};
use gyrorotor::app::script::SetCommand;
use gyrorotor::app::{GyrorotorApp, Settings, settings_from_storage};
use gyrorotor::physics::free_support::Support;
use gyrorotor::physics::integrators::{AdaptiveOptions, Dop853};
use gyrorotor::physics::reactions::driven_bearing_reactions;
use gyrorotor::physics::{
    Drive, DrivePreset, DrivenCoefficients, ParamField, Params, PhasePortrait, State,
    bearing_reactions,
};
use gyrorotor::sim::{Intent, PortraitCurves, Sim};

const RAMP: Drive = Drive::Ramp {
    omega2_end_rad_per_s: 50.0,
    duration_s: 10.0,
};

fn harness() -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(|_cc| GyrorotorApp::from_settings(Settings::default(), None))
}

/// φ(10 s) of DOP853 at a tight tolerance.
fn reference(params: &Params, drive: Drive, y0: State, t_s: f64) -> State {
    let d = DrivenCoefficients::new(params, drive).unwrap();
    let mut dop = Dop853::new(d, 0.0, y0, AdaptiveOptions::with_tolerance(1e-13)).unwrap();
    dop.advance_to(t_s).unwrap()
}

/// A paused sim at `params` from (0.01, 0) under `drive`, stepped to exactly 10 s.
fn spin_up(params: Params, drive: Drive) -> Sim {
    let mut s = Sim::new(params, &[State::new(0.01, 0.0)]);
    s.apply(Intent::SetDrive(drive));
    s.apply(Intent::SetRunning(false));
    for _ in 0..1000 {
        s.apply(Intent::Step);
    }
    assert_eq!(s.trajectories()[0].steps(), 10_000);
    s
}

#[test]
fn the_spin_up_preset_ends_in_the_positive_well() {
    let mut h = harness();
    h.run_steps(2);
    h.get_by_label("spin-up through the pitchfork").click();
    h.run_steps(2);
    let preset = DrivePreset::SpinUp;
    assert_eq!(*h.state().sim().params(), preset.params());
    assert_eq!(h.state().sim().drive(), RAMP);
    assert_eq!(
        h.state().sim().initial_conditions(),
        vec![State::new(0.01, 0.0)]
    );
    // Paused, back to t = 0, then exactly 10 s of single steps.
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.state_mut().push_intent(Intent::Reset);
    for _ in 0..1000 {
        h.state_mut().push_intent(Intent::Step);
    }
    h.run_steps(2);
    let sim = h.state().sim();
    let t = &sim.trajectories()[0];
    assert_eq!(t.steps(), 10_000);
    let live = t.state();
    let exact = reference(&preset.params(), RAMP, State::new(0.01, 0.0), t.t_s());
    let off = (live.phi_rad - exact.phi_rad)
        .abs()
        .max((live.dphi_rad_per_s - exact.dphi_rad_per_s).abs());
    println!(
        "spin-up: φ(10 s) = {:.10}, live vs DOP853 {off:.1e}",
        live.phi_rad
    );
    assert!(off < 1e-6, "{live:?} vs {exact:?}");
    assert!((live.phi_rad - 1.0883).abs() < 1e-3, "{live:?}");
    // The read-out shows ω2(t) at the end of the ramp; the parameter is unchanged.
    assert_eq!(sim.params().omega2_rad_per_s(), 20.0);
    assert_eq!(sim.omega2_now_rad_per_s(), 50.0);
    h.get_by_label_contains("ω2(t) = 50.000 rad/s at t = 10.00 s (parameter ω2 = 20 rad/s)");
    h.get_by_label_contains("−k_s ω2'(t) = ");
    h.get_by_label_contains("dE/dt = ");
    h.get_by_label_contains("V(φ; ω2(t) = 50.000 rad/s) [1/s²], the instantaneous potential");
    h.get_by_label_contains("Contours of the instantaneous potential at ω2(t) = 50.000 rad/s");
}

#[test]
fn without_the_offset_the_ramp_tilts_it_into_the_negative_well() {
    let p = DrivePreset::SpinUp
        .params()
        .with(ParamField::A, 0.0)
        .unwrap();
    let s = spin_up(p, RAMP);
    let live = s.trajectories()[0].state();
    let exact = reference(&p, RAMP, State::new(0.01, 0.0), 10.0);
    assert!(
        (live.phi_rad - exact.phi_rad).abs() < 1e-6,
        "{live:?} vs {exact:?}"
    );
    assert!((live.phi_rad + 1.0426).abs() < 1e-3, "{live:?}");
    // Mid-ramp the Euler tilt pushes to φ < 0 and there is no offset tilt.
    let mut mid = Sim::new(p, &[State::new(0.01, 0.0)]);
    mid.apply(Intent::SetDrive(RAMP));
    mid.apply(Intent::SetRunning(false));
    for _ in 0..500 {
        mid.apply(Intent::Step);
    }
    let tilts = mid.tilts_now().unwrap();
    assert_eq!(tilts.k_a, 0.0);
    assert!(tilts.euler < 0.0, "{tilts:?}");
}

#[test]
fn the_mirror_image_is_exact() {
    let p = DrivePreset::SpinUp.params();
    let mirrored = p
        .with(ParamField::A, -p.values().a_m)
        .unwrap()
        .with(ParamField::Omega2, -20.0)
        .unwrap();
    let back = Drive::Ramp {
        omega2_end_rad_per_s: -50.0,
        duration_s: 10.0,
    };
    let a = spin_up(p, RAMP);
    let mut b = Sim::new(mirrored, &[State::new(-0.01, 0.0)]);
    b.apply(Intent::SetDrive(back));
    b.apply(Intent::SetRunning(false));
    for _ in 0..1000 {
        b.apply(Intent::Step);
    }
    let (ya, yb) = (a.trajectories()[0].state(), b.trajectories()[0].state());
    assert!(ya.phi_rad > 1.0 && yb.phi_rad < -1.0);
    assert!((ya.phi_rad + yb.phi_rad).abs() <= 1e-12, "{ya:?} vs {yb:?}");
    assert!((ya.dphi_rad_per_s + yb.dphi_rad_per_s).abs() <= 1e-12);
    let (ta, tb) = (a.tilts_now().unwrap(), b.tilts_now().unwrap());
    assert_eq!(ta.k_a, -tb.k_a);
}

#[test]
fn the_portrait_follows_omega2_t_and_the_parameter_stays() {
    let mut s = Sim::new(DrivePreset::SpinUp.params(), &[State::new(0.01, 0.0)]);
    s.apply(Intent::SetDrive(RAMP));
    s.apply(Intent::SetRunning(false));
    assert!(s.refresh_instantaneous());
    assert!(
        !s.refresh_instantaneous(),
        "unchanged ω2(t): not made again"
    );
    for _ in 0..500 {
        s.apply(Intent::Step);
    }
    assert!(s.refresh_instantaneous());
    let d = DrivenCoefficients::new(s.params(), RAMP).unwrap();
    let t = s.selected_time_s();
    assert_eq!(s.omega2_now_rad_per_s(), d.omega2_at(t));
    assert!((s.omega2_now_rad_per_s() - 35.0).abs() < 1e-9);
    let expected = PhasePortrait::new(d.coefficients_at(t));
    assert_eq!(s.portrait_now().coefficients, expected.coefficients);
    assert_eq!(s.curves(), &PortraitCurves::new(&expected));
    assert_ne!(s.portrait_now().coefficients, s.portrait().coefficients);
    assert_eq!(s.params().omega2_rad_per_s(), 20.0);
    let (e, rate) = s.energy_and_rate_now().unwrap();
    let y = s.trajectories()[0].state();
    assert_eq!(e, d.energy_at(t, y));
    assert_eq!(rate, d.energy_rate_at(t, y));
    // Back to constant: the parameters' portrait again.
    s.apply(Intent::SetDrive(Drive::Constant));
    assert!(!s.refresh_instantaneous());
    assert_eq!(s.portrait_now(), s.portrait());
    assert_eq!(s.omega2_now_rad_per_s(), 20.0);
    assert!(s.energy_and_rate_now().is_none());
}

#[test]
fn links_carry_each_programme_and_bad_values_warn() {
    let base = Settings::default();
    for (query, drive) in [
        ("drive=ramp&omega2_end=50&ramp_s=10", RAMP),
        (
            "drive=modulated&mod_depth=0.1&mod_omega=5",
            Drive::Modulated {
                depth: 0.1,
                omega_rad_per_s: 5.0,
            },
        ),
    ] {
        let (state, warnings) = parse_query(query, &base);
        assert!(warnings.is_empty(), "{warnings:?}");
        assert_eq!(state.settings.drive, drive);
        let written = to_query(&state);
        assert!(written.contains(query), "{written}");
        assert_eq!(parse_query(&written, &base).0, state);
    }
    for (query, needle) in [
        (
            "a=0.001&drive=ramp&omega2_end=abc&ramp_s=10",
            "omega2_end=abc ignored: not a number",
        ),
        (
            "a=0.001&drive=modulated&mod_depth=1&mod_omega=5",
            "mod_depth=1 ignored: out of range",
        ),
        (
            "a=0.001&drive=spin",
            "drive=spin ignored: allowed: constant, ramp, modulated",
        ),
        (
            "a=0.001&drive=ramp&omega2_end=50&ramp_s=10&mod_omega=5",
            "mod_omega ignored: only with drive=modulated",
        ),
        (
            "a=0.001&drive=ramp&omega2_end=50",
            "drive=ramp ignored: needs usable omega2_end and ramp_s",
        ),
        (
            "a=0.001&support=free&drive=ramp&omega2_end=50&ramp_s=10",
            "a free support has no programme",
        ),
    ] {
        let (state, warnings) = parse_query(query, &base);
        let lines = warnings.lines().join(" | ");
        assert!(lines.contains(needle), "{query}: {lines}");
        // The rest still applies.
        assert_eq!(state.settings.params.values().a_m, 0.001, "{query}");
        if !query.contains("omega2_end=50&ramp_s=10&mod") {
            assert_eq!(state.settings.drive, Drive::Constant, "{query}");
        } else {
            assert_eq!(state.settings.drive, RAMP);
        }
    }
}

#[test]
fn set_carries_the_programme_nested_or_flat_and_warns() {
    let nested = serde_json::json!({"drive": {"kind": "ramp", "omega2_end": 50, "ramp_s": 10}});
    let (cmd, warnings) = SetCommand::parse(&nested);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(cmd.drive, Some(RAMP));
    let flat = serde_json::json!({"drive": "modulated", "mod_depth": 0.1, "mod_omega": 5});
    let (cmd, warnings) = SetCommand::parse(&flat);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(
        cmd.drive,
        Some(Drive::Modulated {
            depth: 0.1,
            omega_rad_per_s: 5.0
        })
    );
    let bad =
        serde_json::json!({"drive": "ramp", "omega2_end": 1e9, "ramp_s": 10, "running": false});
    let (cmd, warnings) = SetCommand::parse(&bad);
    let lines = warnings.lines().join(" | ");
    assert!(lines.contains("set: omega2_end = 1000000000"), "{lines}");
    assert!(lines.contains("out of range"), "{lines}");
    assert_eq!(cmd.drive, None);
    assert_eq!(cmd.running, Some(false));
    // Applied in the app: the programme runs, and state() reports it.
    let mut app = GyrorotorApp::from_settings(Settings::default(), None);
    let (cmd, _) = SetCommand::parse(&nested);
    for intent in cmd.intents(app.sim().params()) {
        app.push_intent(intent);
    }
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .build_eframe(move |_cc| app);
    h.run_steps(2);
    assert_eq!(h.state().sim().drive(), RAMP);
    assert_eq!(h.state().settings().drive, RAMP);
    let state = gyrorotor::app::script::ScriptState::of(h.state_mut(), 0, &[]);
    assert_eq!(state.drive, RAMP);
    assert!(state.energy_rate.is_some() && state.tilt_euler.is_some());
    let json = serde_json::to_value(&state).unwrap();
    assert_eq!(json["drive"]["kind"], "ramp");
    assert!(
        state.link.contains("drive=ramp&omega2_end=50&ramp_s=10"),
        "{}",
        state.link
    );
}

#[test]
fn saved_settings_carry_the_programme_and_a_bad_one_falls_back_alone() {
    for drive in [
        RAMP,
        Drive::Modulated {
            depth: 0.25,
            omega_rad_per_s: 30.0,
        },
    ] {
        let settings = Settings {
            drive,
            ..Settings::default()
        };
        let stored = serde_json::to_string(&settings).unwrap();
        let (back, notice) = settings_from_storage(Some(&stored));
        assert_eq!(notice, None);
        assert_eq!(back, settings);
    }
    let mut value = serde_json::to_value(Settings {
        rate: 2.0,
        ..Settings::default()
    })
    .unwrap();
    value["drive"] =
        serde_json::json!({"kind": "ramp", "omega2_end_rad_per_s": 50.0, "duration_s": -1.0});
    let (back, notice) = settings_from_storage(Some(&value.to_string()));
    let notice = notice.unwrap();
    assert!(
        notice.contains("drive = ") && notice.contains("ramp_s = -1 is invalid"),
        "{notice}"
    );
    assert_eq!(back.drive, Drive::Constant);
    assert_eq!(back.rate, 2.0);
    value["drive"] =
        serde_json::json!({"kind": "ramp", "omega2_end_rad_per_s": 50.0, "duration_s": 10.0});
    value["support"] = serde_json::json!("free");
    let (back, notice) = settings_from_storage(Some(&value.to_string()));
    assert!(notice.unwrap().contains("a free support has no programme"));
    assert_eq!(back.drive, Drive::Constant);
    assert!(matches!(back.support, Support::Free { .. }));
}

/// Where the bifurcation diagram is shown, a marker travels with ω2(t) during a ramp: at the
/// programme's ω2 at the selected trajectory's time, not at the parameter's.
#[test]
fn the_bifurcation_marker_follows_omega2_t() {
    use gyrorotor::ui::layout::NamedLayout;
    let mut h = harness();
    h.run_steps(2);
    h.state_mut().set_layout(NamedLayout::Analysis.layout());
    h.get_by_label("spin-up through the pitchfork").click();
    h.run_steps(2);
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.state_mut().push_intent(Intent::Reset);
    h.run_steps(2);
    assert_eq!(
        h.state().bifurcation_view().drive_marker_rad_per_s(),
        Some(20.0)
    );
    for _ in 0..500 {
        h.state_mut().push_intent(Intent::Step);
    }
    h.run_steps(2);
    // Half-way through the ramp (5 s of 10): σ(½) = ½, ω2(t) = 35 rad/s.
    let marker = h
        .state()
        .bifurcation_view()
        .drive_marker_rad_per_s()
        .unwrap();
    assert!((marker - 35.0).abs() < 1e-9, "{marker}");
    assert_eq!(h.state().sim().params().omega2_rad_per_s(), 20.0);
    // At a constant speed there is no marker.
    h.state_mut().push_intent(Intent::SetDrive(Drive::Constant));
    h.run_steps(2);
    assert_eq!(h.state().bifurcation_view().drive_marker_rad_per_s(), None);
}

#[test]
fn the_spin_up_preset_travels_by_name_in_links_and_set() {
    let preset = DrivePreset::SpinUp;
    let name = preset.name();
    let base = Settings::default();
    // A link: the preset's parameters, programme and start.
    let (state, warnings) = parse_query(&format!("preset={name}"), &base);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(state.settings.params, preset.params());
    assert_eq!(state.settings.drive, RAMP);
    assert_eq!(
        state.settings.initial_conditions,
        vec![State::new(0.01, 0.0)]
    );
    // Its keys over it: another programme, other starts, another offset.
    let (state, warnings) = parse_query(
        &format!("preset={name}&drive=constant&ic=0.2,0&a=-0.0005"),
        &base,
    );
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(state.settings.drive, Drive::Constant);
    assert_eq!(
        state.settings.initial_conditions,
        vec![State::new(0.2, 0.0)]
    );
    assert_eq!(state.settings.params.values().a_m, -0.0005);
    assert_eq!(state.settings.params.omega2_rad_per_s(), 20.0);
    // An unknown preset names it among the allowed.
    let (_, warnings) = parse_query("preset=spin", &base);
    assert!(warnings.lines().join(" ").contains(name), "{warnings:?}");
    // set({preset}): the same in a running app.
    let (cmd, warnings) = SetCommand::parse(&serde_json::json!({ "preset": name }));
    assert!(warnings.is_empty(), "{warnings:?}");
    let mut app = GyrorotorApp::from_settings(Settings::default(), None);
    for intent in cmd.intents(app.sim().params()) {
        app.push_intent(intent);
    }
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .build_eframe(move |_cc| app);
    h.run_steps(2);
    let sim = h.state().sim();
    assert_eq!(*sim.params(), preset.params());
    assert_eq!(sim.drive(), RAMP);
    assert_eq!(sim.initial_conditions(), vec![State::new(0.01, 0.0)]);
    // A constant-speed preset leaves the programme as it is.
    let (cmd, _) = SetCommand::parse(&serde_json::json!({ "preset": "figure-eight" }));
    for intent in cmd.intents(h.state().sim().params()) {
        h.state_mut().push_intent(intent);
    }
    h.run_steps(2);
    assert_eq!(h.state().sim().drive(), RAMP);
}

#[test]
fn the_omega2_slider_follows_the_programme_while_the_parameter_stays() {
    let settings = Settings {
        params: DrivePreset::SpinUp.params(),
        drive: RAMP,
        initial_conditions: vec![State::new(0.01, 0.0)],
        ..Settings::default()
    };
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings.clone(), None));
    h.run_steps(1);
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.state_mut().push_intent(Intent::Reset);
    h.run_steps(1);
    assert_eq!(slider_values(&h), [20.0, 20.0], "at t = 0");
    // 5 s into the 20 → 50 ramp (σ(½) = ½): ω2(t) = 35 rad/s.
    for _ in 0..500 {
        h.state_mut().push_intent(Intent::Step);
    }
    h.run_steps(2);
    let t = h.state().sim().selected_time_s();
    assert!((t - 5.0).abs() < 1e-9, "t = {t}");
    let now = h.state().sim().omega2_now_rad_per_s();
    assert!((now - 35.0).abs() < 1e-9, "ω2(t) = {now}");
    // The slider's value box shows ω2(t), the parameter stays at its start.
    assert_eq!(slider_values(&h), [35.0, 35.0], "the slider shows ω2(t)");
    assert_eq!(h.state().sim().params().omega2_rad_per_s(), 20.0);
}

/// The values of the ω2 slider and its value box.
fn slider_values(h: &Harness<'_, GyrorotorApp>) -> Vec<f64> {
    h.get_all_by_label_contains("ω2 [rad/s]")
        .filter_map(|n| n.accesskit_node().numeric_value())
        .collect()
}

#[test]
fn a_trajectory_added_mid_programme_joins_it_where_it_stands() {
    // The support is one: a start added 4 s into the ramp starts at ω2(4 s), and its motion
    // is the equation's from t = 4 s on, not a ramp of its own from t = 0.
    let params = DrivePreset::SpinUp.params();
    let mut s = Sim::new(params, &[State::new(0.01, 0.0)]);
    s.apply(Intent::SetDrive(RAMP));
    s.apply(Intent::SetRunning(false));
    for _ in 0..400 {
        s.apply(Intent::Step);
    }
    assert_eq!(s.programme_tick(), 4000);
    let before = s.omega2_now_rad_per_s();
    let y0 = State::new(-0.3, 0.5);
    s.apply(Intent::AddTrajectory(y0));
    assert_eq!(s.selected(), Some(1));
    assert_eq!(
        s.omega2_now_rad_per_s(),
        before,
        "the read-out does not jump back"
    );
    assert_eq!(s.trajectories()[1].start_tick(), 4000);
    for _ in 0..300 {
        s.apply(Intent::Step);
    }
    let late = &s.trajectories()[1];
    assert_eq!(late.t_s(), 3.0);
    assert_eq!(late.programme_t_s(), 7.0);
    let d = DrivenCoefficients::new(&params, RAMP).unwrap();
    let mut dop = Dop853::new(d, 4.0, y0, AdaptiveOptions::with_tolerance(1e-13)).unwrap();
    let exact = dop.advance_to(7.0).unwrap();
    let live = late.state();
    let off = (live.phi_rad - exact.phi_rad)
        .abs()
        .max((live.dphi_rad_per_s - exact.dphi_rad_per_s).abs());
    println!("joined at 4 s, after 3 s: live vs DOP853 from t = 4 s {off:.1e}");
    assert!(off < 1e-6, "{off:e}");
    // Its energy is of the instantaneous potential at its place in the programme.
    let e_now = late.energy_now(&s.portrait().coefficients);
    assert!((e_now - d.energy_at(7.0, live)).abs() < 1e-12 * d.coefficients_at(7.0).scale());
    // The first one's motion is untouched by the second's arrival.
    let first = s.trajectories()[0].state();
    let exact = reference(&params, RAMP, State::new(0.01, 0.0), 7.0);
    assert!((first.phi_rad - exact.phi_rad).abs() < 1e-6);
    // Reset: the programme from t = 0 for both.
    s.apply(Intent::Reset);
    assert_eq!(s.programme_tick(), 0);
    assert!(s.trajectories().iter().all(|t| t.start_tick() == 0));
    assert_eq!(s.omega2_now_rad_per_s(), 20.0);
    // The support's angle is ∫ ω2 dt: after the whole ramp and 2 s more, 20·12 + 30·(12 − 5).
    for _ in 0..1200 {
        s.apply(Intent::Step);
    }
    let angle = s.support_angle_now_rad();
    assert!((angle - (240.0 + 30.0 * 7.0)).abs() < 1e-9, "{angle}");
}

/// Under a programmed speed the 3D view's reaction is that at ω2(t) and ω2'(t) of the
/// selected trajectory's clock (`driven_bearing_reactions`), not the steady one at the
/// starting ω2.
#[test]
fn the_3d_view_s_reaction_follows_the_programme() {
    let params = Params::default();
    let mut s = Sim::new(params, &[State::new(0.01, 0.0)]);
    s.apply(Intent::SetDrive(RAMP));
    s.apply(Intent::SetRunning(false));
    for _ in 0..300 {
        s.apply(Intent::Step);
    }
    let t = s.selected_trajectory().unwrap();
    let driven = t.drive().unwrap();
    assert!(driven.domega2_at(t.t_s()) > 0.0);
    let shown = s.reactions_now();
    assert_eq!(
        shown,
        driven_bearing_reactions(&params, driven, t.t_s(), t.state())
    );
    let steady = bearing_reactions(&params, t.state());
    assert!((shown.force_n - steady.force_n).length() > 1e-3 * shown.force_n.length());
}
