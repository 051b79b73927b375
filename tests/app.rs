//! The whole app under egui_kittest: sliders, clicks on the phase plane, presets, pause and
//! step, persistence, and a snapshot of the UI rendered by wgpu on the software adapter.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)
#![allow(clippy::disallowed_types)] // native-only tests time parsing: std::time::Instant is fine here

mod common;

use eframe::egui::{self, Pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use egui_plot::PlotPoint;
use gyrorotor::app::script::ScriptState;
use gyrorotor::app::{GyrorotorApp, Settings, settings_from_storage};
use gyrorotor::physics::{EquilibriumKind, Preset, State};
use gyrorotor::sim::{DT_S, Intent, Sim};
use gyrorotor::ui::layout::ViewKind;

const SIZE: [f32; 2] = [1600.0, 1000.0];
/// The snapshot is taken at the smallest size the layout must serve (and is smaller on disk).
const SNAPSHOT_SIZE: [f32; 2] = [1280.0, 720.0];

fn harness(settings: Settings) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None))
}

#[test]
fn dragging_a_slider_changes_the_coefficients_shown() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    let c0 = h.state().sim().portrait().coefficients;
    let before = format!("{:.4}, {:.4}, {:.4}", c0.k_g, c0.k_c, c0.k_a);
    h.get_by_label(&before); // the read-out shows the current coefficients
    let slider = h.get_by_role_and_label(egui::accesskit::Role::Slider, "ω2 [rad/s]");
    let rect = slider.rect();
    let start = rect.center();
    common::drag(&mut h, start, start + egui::vec2(-60.0, 0.0), 10);
    h.run_steps(1);
    let p = *h.state().sim().params();
    assert!(p.omega2_rad_per_s() < 40.0, "ω2 = {}", p.omega2_rad_per_s());
    let c = h.state().sim().portrait().coefficients;
    let after = format!("{:.4}, {:.4}, {:.4}", c.k_g, c.k_c, c.k_a);
    assert_ne!(before, after);
    h.get_by_label(&after);
    assert!(h.query_by_label(&before).is_none());
}

#[test]
fn click_adds_a_trajectory_at_the_point_and_right_click_removes_it() {
    let mut h = harness(Settings {
        initial_conditions: Vec::new(),
        ..Settings::default()
    });
    h.run_steps(3);
    let transform = h.state().phase_plane_transform().unwrap();
    let target = PlotPoint::new(0.5, 3.0);
    let pos = transform.position_from_point(&target);
    common::click(&mut h, pos, egui::PointerButton::Primary);
    let trajectories = h.state().sim().trajectories();
    assert_eq!(trajectories.len(), 1, "one click, one trajectory");
    let ic = trajectories[0].initial;
    // Within a pixel's worth of φ and φ'.
    let one_px = transform.value_from_position(pos + egui::vec2(1.0, 1.0));
    let (dx, dy) = ((one_px.x - target.x).abs(), (one_px.y - target.y).abs());
    assert!(
        (ic.phi_rad - target.x).abs() <= dx,
        "φ0 = {} vs {}",
        ic.phi_rad,
        target.x
    );
    assert!(
        (ic.dphi_rad_per_s - target.y).abs() <= dy,
        "φ'0 = {} vs {}",
        ic.dphi_rad_per_s,
        target.y
    );
    // It runs.
    h.run_steps(10);
    assert!(h.state().sim().trajectories()[0].steps() > 0);
    // A right-click near it removes it.
    common::click(
        &mut h,
        pos + egui::vec2(2.0, 1.0),
        egui::PointerButton::Secondary,
    );
    assert!(h.state().sim().trajectories().is_empty());
}

#[test]
fn dragging_an_initial_condition_moves_it() {
    let mut h = harness(Settings {
        initial_conditions: vec![State::new(1.0, 0.0)],
        ..Settings::default()
    });
    h.run_steps(3);
    let transform = h.state().phase_plane_transform().unwrap();
    let from = transform.position_from_point(&PlotPoint::new(1.0, 0.0));
    let to = transform.position_from_point(&PlotPoint::new(-1.5, 4.0));
    common::drag(&mut h, from, to, 8);
    let t = &h.state().sim().trajectories()[0];
    assert_eq!(h.state().sim().trajectories().len(), 1, "moved, not added");
    assert!(
        (t.initial.phi_rad + 1.5).abs() < 0.02 && (t.initial.dphi_rad_per_s - 4.0).abs() < 0.1,
        "{:?}",
        t.initial
    );
}

#[test]
fn pause_and_step_are_deterministic() {
    let settings = Settings::default();
    let mut h = harness(settings.clone());
    h.run_steps(5);
    h.key_press(egui::Key::Space);
    h.run_steps(2);
    assert!(!h.state().sim().is_running());
    let t0 = h.state().sim().trajectories()[0].steps();
    h.run_steps(5);
    assert_eq!(
        h.state().sim().trajectories()[0].steps(),
        t0,
        "paused: time stands still"
    );
    for _ in 0..3 {
        h.key_press(egui::Key::S);
        h.run_steps(1);
    }
    let app_states: Vec<State> = h
        .state()
        .sim()
        .trajectories()
        .iter()
        .map(|t| t.state())
        .collect();
    assert_eq!(h.state().sim().trajectories()[0].steps(), t0 + 30);
    // The same number of steps in a plain simulation gives the same numbers.
    let mut reference = Sim::new(settings.params, &settings.initial_conditions);
    reference.advance((t0 + 30) as f64 * DT_S);
    let ref_states: Vec<State> = reference.trajectories().iter().map(|t| t.state()).collect();
    assert_eq!(app_states, ref_states);
}

#[test]
fn preset_buttons_set_the_expected_equilibria() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    h.get_by_label("double-figure-eight").click();
    h.run_steps(3);
    let sim = h.state().sim();
    assert_eq!(sim.params(), &Preset::DoubleFigureEight.params());
    let eq = &sim.portrait().equilibria;
    assert_eq!(eq.count(EquilibriumKind::Center), 2);
    assert_eq!(eq.count(EquilibriumKind::Saddle), 2);
    assert!(eq.saddles().all(|s| (s.phi_rad.abs() - 2.368).abs() < 1e-3));
    assert!(
        !sim.trajectories().is_empty(),
        "the preset comes with trajectories"
    );
    h.get_by_label("inside: 4 equilibria");
}

#[test]
fn corrupt_persisted_state_loads_defaults() {
    let (settings, notice) = settings_from_storage(Some("{\"params\": {\"e\": \"oops\""));
    assert_eq!(settings, Settings::default());
    let notice = notice.unwrap();
    assert!(notice.contains("could not be read"), "{notice}");
    // JSON of the wrong shape.
    let (settings, notice) = settings_from_storage(Some("[1, 2]"));
    assert_eq!(settings, Settings::default());
    assert!(notice.unwrap().contains("expected an object, got [1,2]"));
    // A good one round-trips.
    let mut s = Settings::showcase(Preset::TiltedEight.params());
    s.rate = 2.0;
    let (back, notice) = settings_from_storage(Some(&serde_json::to_string(&s).unwrap()));
    assert_eq!(back, s);
    assert!(notice.is_none());
    // The app shows the notice.
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| {
            let (settings, notice) = settings_from_storage(Some("garbage"));
            GyrorotorApp::from_settings(settings, notice)
        });
    h.run_steps(2);
    h.get_by_label_contains("could not be read");
}

#[test]
fn ui_snapshot() {
    let settings = Settings::default();
    let mut h = Harness::builder()
        .with_size(SNAPSHOT_SIZE)
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = GyrorotorApp::from_settings(settings, None);
            app.attach(cc);
            app
        });
    h.run_steps(30);
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.run_steps(2);
    h.snapshot_options("app_figure_eight", &common::snapshot_options(1280, 720));
}

#[test]
fn the_scene_overlays_menu_toggles_what_is_saved() {
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = GyrorotorApp::from_settings(Settings::default(), None);
            app.attach(cc);
            app
        });
    h.run_steps(2);
    let before = h.state().view().scene.overlays;
    assert!(!before.trail && !before.axes && !before.phi_arc && !before.omega_arrows);
    assert!(before.energy_bar, "the energy bar is on by default");
    for (item, expected) in [
        ("trail of C", [true, false, false, false, true]),
        ("axes n1, n2", [true, true, false, false, true]),
        ("angle φ", [true, true, true, false, true]),
        ("ω1, ω2 arrows", [true, true, true, true, true]),
        ("energy bar", [true, true, true, true, false]),
    ] {
        if h.query_by_label(item).is_none() {
            h.get_by_label("overlays").click();
            h.run_steps(2);
        }
        h.get_by_label(item).click();
        h.run_steps(2);
        let o = h.state().view().scene.overlays;
        assert_eq!(
            [o.trail, o.axes, o.phi_arc, o.omega_arrows, o.energy_bar],
            expected,
            "after {item}"
        );
    }
    // Saved with the settings, and read back.
    let stored = serde_json::to_string(&h.state().settings()).unwrap();
    let (back, notice) = settings_from_storage(Some(&stored));
    assert_eq!(notice, None);
    assert_eq!(back.view.scene.overlays, h.state().view().scene.overlays);
}

#[test]
fn keyboard_shortcuts_toggle_modes_and_open_help() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    assert!(!h.state().view().presentation);
    h.key_press(egui::Key::P);
    h.run_steps(2);
    assert!(h.state().view().presentation, "P toggles presentation mode");
    assert!(h.query_by_label("space").is_none());
    h.key_press(egui::Key::F1);
    h.run_steps(2);
    h.get_by_label("play / pause"); // the help overlay lists the shortcuts
    h.key_press(egui::Key::Escape);
    h.run_steps(2);
    assert!(h.query_by_label("play / pause").is_none());
    h.key_press(egui::Key::Num5);
    h.run_steps(2);
    assert_eq!(
        h.state().sim().params(),
        &Preset::DoubleFigureEight.params(),
        "5: the fifth preset"
    );
    let n = h.state().sim().trajectories().len();
    h.key_press(egui::Key::Delete);
    h.run_steps(2);
    assert_eq!(h.state().sim().trajectories().len(), n - 1);
    h.key_press(egui::Key::C);
    h.run_steps(2);
    assert!(h.state().sim().trajectories().is_empty());
}

#[test]
fn typed_values_are_refused_or_clamped_with_a_reason() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    // The text box next to the ω2 slider.
    let boxes = h
        .get_all_by_role(egui::accesskit::Role::TextInput)
        .collect::<Vec<_>>()
        .len();
    assert!(boxes >= 6, "a text box per parameter");
    let field = h.get_all_by_value("40").next().unwrap();
    field.focus();
    h.run_steps(1);
    h.get_all_by_value("40").next().unwrap().type_text("x");
    h.run_steps(1);
    h.key_press(egui::Key::Enter);
    h.run_steps(2);
    h.get_by_label_contains(
        "ω2 [rad/s] = '40x': not a number; allowed range is [-10000, 10000] rad/s",
    );
    assert_eq!(h.state().sim().params().omega2_rad_per_s(), 40.0, "refused");
}

#[test]
fn copy_link_copies_the_address_of_the_current_state() {
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(|_cc| {
            let mut app = GyrorotorApp::from_settings(Settings::default(), None);
            app.set_link_base("http://127.0.0.1:8080/".to_owned());
            app
        });
    h.run_steps(2);
    h.get_by_label("double-figure-eight").click();
    h.run_steps(2);
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.run_steps(1);
    assert!(h.query_by_label("copied").is_none());
    h.get_by_label("copy link").click();
    h.run_steps(1);
    let copied = h
        .output()
        .platform_output
        .commands
        .iter()
        .find_map(|c| match c {
            egui::OutputCommand::CopyText(text) => Some(text.clone()),
            _ => None,
        });
    assert_eq!(
        copied.as_deref(),
        Some("http://127.0.0.1:8080/?preset=double-figure-eight&paused=1")
    );
    h.run_steps(1);
    h.get_by_label("copied");
    // Natively there is no address: no control.
    let mut native = harness(Settings::default());
    native.run_steps(2);
    assert!(native.query_by_label("copy link").is_none());
}

#[test]
fn link_warnings_show_in_the_notice_line_and_layout_names_the_panels() {
    let (state, warnings) =
        gyrorotor::app::link::parse_query("?e=abc&omega2=12", &Settings::default());
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_link(state, &warnings, None));
    h.run_steps(3);
    h.get_by_label("Link: e=abc ignored: not a number; allowed range is [0, 1000] m.");
    assert_eq!(h.state().sim().params().omega2_rad_per_s(), 12.0);
    let layout = h.state().layout();
    // The app's accessor reads the same registry as layout().
    for kind in ViewKind::ALL {
        assert_eq!(h.state().view_rect(kind), layout.view(kind), "{kind:?}");
    }
    let screen = egui::Rect::from_min_size(Pos2::ZERO, egui::vec2(SIZE[0], SIZE[1]));
    for (name, rect) in [
        ("phase_plane", layout.view(ViewKind::PhasePlane)),
        ("potential", layout.view(ViewKind::Potential)),
        ("time_series", layout.view(ViewKind::TimeSeries)),
        ("scene", layout.view(ViewKind::Scene)),
    ] {
        let rect = rect.unwrap_or_else(|| panic!("{name} missing"));
        assert!(
            screen.contains_rect(rect) && rect.area() > 100.0 * 100.0,
            "{name}: {rect:?}"
        );
    }
    // The panels do not overlap, and a click in the phase plane's rectangle adds a trajectory.
    let pp = layout.view(ViewKind::PhasePlane).unwrap();
    assert!(
        !pp.intersects(layout.view(ViewKind::Scene).unwrap())
            && !pp.intersects(layout.view(ViewKind::Potential).unwrap())
    );
    let before = h.state().sim().trajectories().len();
    common::click(
        &mut h,
        pp.center() + egui::vec2(0.3 * pp.width(), -0.3 * pp.height()),
        egui::PointerButton::Primary,
    );
    assert_eq!(h.state().sim().trajectories().len(), before + 1);
    // The ω2 slider's rail: a press at its right end sets ω2 near the top of its range.
    let rail = layout.sliders["omega2"];
    common::click(
        &mut h,
        rail.right_center() - egui::vec2(2.0, 0.0),
        egui::PointerButton::Primary,
    );
    let omega2 = h.state().sim().params().omega2_rad_per_s();
    assert!(omega2 > 75.0, "ω2 = {omega2}");
}

#[test]
fn a_gpu_error_is_a_notice_and_turns_the_3d_view_off_not_a_crash() {
    let device: std::sync::Arc<std::sync::Mutex<Option<eframe::wgpu::Device>>> =
        std::sync::Arc::default();
    let device_out = std::sync::Arc::clone(&device);
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = GyrorotorApp::from_settings(Settings::default(), None);
            app.attach(cc);
            let render_state = cc.wgpu_render_state.as_ref().unwrap();
            *device_out.lock().unwrap() = Some(render_state.device.clone());
            app
        });
    h.run_steps(2);
    assert!(h.state().scene_drawn());
    assert!(h.state().notice().is_none());
    // A validation error outside any error scope, as a broken draw would raise: wgpu's
    // default handler panics (exit 101 natively, a dead canvas on the web).
    let device = device.lock().unwrap().clone().unwrap();
    let _invalid = device.create_texture(&eframe::wgpu::TextureDescriptor {
        label: Some("invalid on purpose"),
        size: eframe::wgpu::Extent3d {
            width: 0,
            height: 4,
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: eframe::wgpu::TextureDimension::D2,
        format: eframe::wgpu::TextureFormat::Rgba8Unorm,
        usage: eframe::wgpu::TextureUsages::RENDER_ATTACHMENT,
        view_formats: &[],
    });
    h.run_steps(2);
    let notice = h.state().notice().unwrap().to_owned();
    assert!(
        notice.starts_with("The 3D view is off after a GPU error: GPU validation error: "),
        "{notice}"
    );
    assert!(!h.state().scene_drawn());
    h.get_by_label_contains("The 3D view is off after a GPU error (see the notice above).");
    h.get_by_label_contains("GPU validation error");
}

#[test]
fn the_script_state_reports_each_trajectory_now_and_its_energy_drift() {
    let mut app = GyrorotorApp::from_settings(Settings::default(), None);
    let before = ScriptState::of(&mut app, 0, &[]);
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(0.1)
        .build_eframe(move |_cc| app);
    assert_eq!(before.trajectories.len(), 4);
    for t in &before.trajectories {
        assert_eq!((t.phi, t.dphi), (t.phi0, t.dphi0), "at the start");
        assert_eq!(t.energy_drift, 0.0);
    }
    // Three simulated seconds later: the numbers are the live simulation's.
    h.run_steps(30);
    let after = ScriptState::of(h.state_mut(), 30, &[]);
    let sim = h.state().sim();
    let coefficients = sim.portrait().coefficients;
    assert_eq!(after.trajectories.len(), sim.trajectories().len());
    for (entry, t) in after.trajectories.iter().zip(sim.trajectories()) {
        assert_eq!(
            (entry.phi0, entry.dphi0),
            (t.initial.phi_rad, t.initial.dphi_rad_per_s)
        );
        assert_eq!(
            (entry.phi, entry.dphi),
            (t.state().phi_rad, t.state().dphi_rad_per_s)
        );
        assert_eq!(entry.energy_drift, t.energy_drift(&coefficients));
        assert!(entry.energy_drift < 1e-6, "drift {}", entry.energy_drift);
    }
    assert!(after.t > 2.9, "t = {}", after.t);
    // The live step: 1 ms at the figure-eight preset, finer at stiff parameters.
    assert_eq!(after.step_s, sim.step_s());
    assert_eq!(after.step_s, DT_S);
    let stiff = Preset::FigureEight
        .params()
        .with(gyrorotor::physics::ParamField::Omega2, 1e4)
        .and_then(|p| p.with(gyrorotor::physics::ParamField::Beta, 90.0))
        .unwrap();
    h.state_mut().push_intent(Intent::SetParams(stiff));
    h.run_steps(2);
    let stiff_state = ScriptState::of(h.state_mut(), 32, &[]);
    assert_eq!(stiff_state.step_s, h.state().sim().step_s());
    assert!(
        stiff_state.step_s > 0.0 && stiff_state.step_s < DT_S,
        "step {} s",
        stiff_state.step_s
    );
    assert!(
        after
            .trajectories
            .iter()
            .zip(&before.trajectories)
            .all(|(a, b)| a.phi != b.phi),
        "every trajectory moved: {:?}",
        after.trajectories
    );
    // The showcase rotation goes round: φ is continuous, past whole turns.
    assert!(
        after
            .trajectories
            .iter()
            .any(|t| t.phi.abs() > 2.0 * std::f64::consts::TAU),
        "{:?} at t = {}",
        after.trajectories,
        after.t
    );
}

#[test]
fn the_link_is_made_again_only_when_the_state_changes() {
    let mut h = harness(Settings::default());
    let mut links = Vec::new();
    for frame in 0..30 {
        h.run_steps(1);
        links.push(ScriptState::of(h.state_mut(), frame, &[]).link);
    }
    // Running, the trajectories move but the state a link describes does not.
    assert!(h.state().sim().is_running());
    assert_eq!(h.state().query_computations(), 1, "made once in 30 frames");
    assert!(links.iter().all(|l| l.is_empty()), "{links:?}");
    h.state_mut()
        .push_intent(Intent::SetParams(Preset::TiltedEight.params()));
    h.run_steps(1);
    let link = ScriptState::of(h.state_mut(), 31, &[]).link;
    assert!(link.starts_with("preset=tilted-eight"), "{link}");
    assert_eq!(h.state().query_computations(), 2);
    for frame in 32..40 {
        h.run_steps(1);
        assert_eq!(ScriptState::of(h.state_mut(), frame, &[]).link, link);
    }
    assert_eq!(h.state().query_computations(), 2);
}

#[test]
fn saved_settings_fall_back_field_by_field() {
    let mut saved = Settings::showcase(Preset::TiltedEight.params());
    saved.rate = 2.0;
    saved.view.phase_plane.unwrapped = true;
    saved.view.time_series.time_window_s = 30.0;
    let good: serde_json::Value = serde_json::to_value(&saved).unwrap();
    let edit = |f: &dyn Fn(&mut serde_json::Value)| {
        let mut v = good.clone();
        f(&mut v);
        settings_from_storage(Some(&v.to_string()))
    };
    // One bad parameter: only it falls back (to the figure-eight preset's value).
    let (back, notice) = edit(&|v| v["params"]["r"] = (-1.0).into());
    let notice = notice.unwrap();
    assert_eq!(back.params.r_m(), Preset::FigureEight.params().r_m());
    assert_eq!(
        back.params.a_m(),
        saved.params.a_m(),
        "the other fields stay"
    );
    assert_eq!(back.initial_conditions, saved.initial_conditions);
    assert_eq!((back.view.clone(), back.rate), (saved.view.clone(), 2.0));
    assert_eq!(
        notice,
        "Saved settings: params.r = -1.0 ignored: out of range; allowed range is [0.000001, 1000] m; \
         defaults used for it."
    );
    // Fields that were accepted unchecked before: rate, time window, trail, overlay.
    let (back, notice) = edit(&|v| {
        v["rate"] = 1e300.into();
        v["view"]["time_window_s"] = (-5.0).into();
        v["view"]["trail_s"] = 1e9.into();
        v["view"]["overlay"] = "Bogus".into();
    });
    let notice = notice.unwrap();
    assert_eq!(back.rate, 1.0);
    assert_eq!(back.view.time_series.time_window_s, 10.0);
    assert_eq!(back.view.phase_plane.trail_s, 4.0);
    assert_eq!(back.view.potential.overlay, None);
    assert!(
        back.view.phase_plane.unwrapped,
        "the other view options stay"
    );
    assert_eq!(back.params, saved.params);
    for name in [
        "rate = 1e+300",
        "view.time_window_s = -5.0",
        "view.trail_s = 1000000000.0",
        "view.overlay = \"Bogus\"",
    ] {
        assert!(notice.contains(name), "{name} not in {notice}");
    }
    // An initial condition a link cannot carry is dropped on its own, so every link written
    // from the restored state reads back (before: accepted, and its links unreadable).
    let (back, notice) = edit(&|v| {
        let ics = v["initial_conditions"].as_array_mut().unwrap();
        ics.insert(
            1,
            serde_json::json!({"phi_rad": 1e300, "dphi_rad_per_s": 0.0}),
        );
        ics.push(serde_json::json!({"phi_rad": "x"}));
    });
    assert_eq!(back.initial_conditions, saved.initial_conditions);
    let notice = notice.unwrap();
    assert!(notice.contains("initial_conditions[1] = {"), "{notice}");
    let last = saved.initial_conditions.len() + 1;
    assert!(
        notice.contains(&format!(
            "initial_conditions[{last}] = {{\"phi_rad\":\"x\"}} ignored"
        )),
        "{notice}"
    );
    let state = gyrorotor::app::link::LinkState {
        settings: back,
        running: true,
    };
    let (read, warnings) = gyrorotor::app::link::parse_query(
        &gyrorotor::app::link::to_query(&state),
        &Settings::default(),
    );
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(read, state);
    // Whole sections of the wrong type, and older saves without view or rate.
    let (back, notice) = edit(&|v| v["params"] = "x".into());
    assert_eq!(back.params, Preset::FigureEight.params());
    assert!(
        notice
            .unwrap()
            .starts_with("Saved settings: params = \"x\" ignored: expected an object")
    );
    let (back, notice) = edit(&|v| {
        let o = v.as_object_mut().unwrap();
        o.remove("view");
        o.remove("rate");
    });
    assert_eq!(notice, None);
    assert_eq!(
        (back.view, back.rate),
        (gyrorotor::ui::ViewOptions::default(), 1.0)
    );
    // Many bad fields: the notice names a handful.
    let (_, notice) = edit(&|v| {
        for key in ["e", "r", "beta_deg", "a", "omega2", "g", "m", "x0"] {
            v["params"][key] = "y".repeat(10_000).into();
        }
    });
    let notice = notice.unwrap();
    assert!(notice.contains("and 3 more"), "{notice}");
    assert!(notice.len() < 700, "{} bytes", notice.len());
    // The app names the field in its notice line.
    let stored = good
        .to_string()
        .replace("\"omega2\":40.0", "\"omega2\":1e9");
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| {
            let (settings, notice) = settings_from_storage(Some(&stored));
            GyrorotorApp::from_settings(settings, notice)
        });
    h.run_steps(2);
    h.get_by_label_contains("params.omega2 = 1000000000.0 ignored");
    assert_eq!(h.state().sim().params().a_m(), saved.params.a_m());
}

#[test]
fn a_page_opened_with_an_unknown_key_keeps_the_saved_session() {
    let mut saved = Settings::showcase(Preset::DoubleFigureEight.params());
    saved.initial_conditions.truncate(1);
    saved.rate = 0.5;
    let stored = serde_json::to_string(&saved).unwrap();
    let (app, warnings) = GyrorotorApp::from_storage_and_query(Some(&stored), "?fbclid=IwAR0x");
    assert_eq!(warnings.shown(), ["fbclid ignored: unknown key"]);
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app);
    h.run_steps(2);
    h.get_by_label("Link: fbclid ignored: unknown key.");
    // The state, and so what the next autosave writes, is the saved session.
    assert_eq!(h.state().settings(), saved);
    // A crafted link: quick, and a notice line of a handful of warnings.
    let query: String = (0..100_000).map(|k| format!("&k{k}=1")).collect();
    let started = std::time::Instant::now();
    let (app, warnings) = GyrorotorApp::from_storage_and_query(Some(&stored), &query);
    assert!(started.elapsed().as_secs_f64() < 1.0);
    assert!(warnings.len() > 1000);
    let notice = app.notice().unwrap().to_owned();
    assert!(
        notice.ends_with(&format!("; and {} more.", warnings.len() - 5)),
        "{notice}"
    );
    assert!(notice.len() < 400, "{notice}");
    assert_eq!(app.settings(), saved);
}
