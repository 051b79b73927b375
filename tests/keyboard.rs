//! The keyboard as an alternative to every click and drag (issue 20, item 4; WCAG 2.2,
//! 2.5.7): a trajectory started at a typed state, to the last bit, in every motion of the
//! support; the phase plane's crosshair (arrows, Shift, Enter, Delete, Escape); the
//! bifurcation diagram's, the (λ, ψ) map's and the atlas' cursors moved by the arrows as a
//! click sets them; Tab reaching every plot; the arrows going to a focused view before the
//! lecture; no single-letter shortcut while a text field has the focus.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::keys::{MAX_TABS, press, tab_to};
use eframe::egui::{self, Key, Modifiers};
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use gyrorotor::app::lecture::Lecture;
use gyrorotor::app::{GyrorotorApp, MORPH_S, Settings};
use gyrorotor::physics::free_support::{DEFAULT_J2_KG_M2, Support};
use gyrorotor::physics::{DrivePreset, ParamField, Preset, Regime, State};
use gyrorotor::sim::Intent;
use gyrorotor::ui::keyboard::{Step, focused_view};
use gyrorotor::ui::layout::{NamedLayout, ViewKind};

const SIZE: [f32; 2] = [1600.0, 1000.0];

/// The app with these settings, paused after two frames.
fn harness(settings: Settings) -> Harness<'static, GyrorotorApp> {
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None));
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.run_steps(3);
    h
}

/// The default parameters (the figure eight, ω2 = 40 rad/s) without trajectories.
fn empty() -> Settings {
    Settings {
        initial_conditions: Vec::new(),
        ..Settings::default()
    }
}

/// Types `text` into the text field labelled `label` (it takes the focus first).
fn type_into(h: &mut Harness<'_, GyrorotorApp>, label: &str, text: &str) {
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, label)
        .focus();
    h.run_steps(1);
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, label)
        .type_text(text);
    h.run_steps(1);
}

/// Types a start into both fields and presses Enter in the second.
fn typed_start(h: &mut Harness<'_, GyrorotorApp>, labels: [&str; 2], phi: &str, dphi: &str) {
    type_into(h, labels[0], phi);
    type_into(h, labels[1], dphi);
    h.key_press(Key::Enter);
    h.run_steps(2);
}

#[test]
fn a_typed_start_begins_at_the_typed_state_to_the_last_bit_in_every_motion() {
    let (phi, dphi) = ("0.1234567890123456789", "-2.718281828459045235");
    let expected = State::new(phi.parse().unwrap(), dphi.parse().unwrap());
    let driven = ["φ(0) [rad]", "φ'(0) [rad/s]"];
    let cases = [
        ("constant ω2", empty(), driven),
        (
            "programmed ω2(t)",
            Settings {
                drive: DrivePreset::SpinUp.drive(),
                ..empty()
            },
            driven,
        ),
        (
            "free support",
            Settings {
                support: Support::Free {
                    j2_kg_m2: DEFAULT_J2_KG_M2,
                },
                ..empty()
            },
            ["φ1(0) [rad]", "φ1'(0) [rad/s]"],
        ),
    ];
    for (motion, settings, labels) in cases {
        let mut h = harness(settings);
        assert!(h.state().sim().trajectories().is_empty(), "{motion}");
        typed_start(&mut h, labels, phi, dphi);
        let sim = h.state().sim();
        assert_eq!(
            sim.trajectories().len(),
            1,
            "{motion}: one start, one trajectory"
        );
        let t = &sim.trajectories()[0];
        let bits = |got: f64, want: f64| {
            assert_eq!(got.to_bits(), want.to_bits(), "{motion}: {got} vs {want}");
        };
        bits(t.initial.phi_rad, expected.phi_rad);
        bits(t.initial.dphi_rad_per_s, expected.dphi_rad_per_s);
        match motion {
            "free support" => {
                // The two-degree-of-freedom trajectory starts there, exactly, at φ2 = 0.
                let free = t.free().unwrap();
                bits(free.initial.phi1_rad, expected.phi_rad);
                bits(free.initial.dphi1_rad_per_s, expected.dphi_rad_per_s);
                // The disc's state it shows at t = 0 is read back from the momenta it steps
                // (a few units in the last place off φ1').
                let shown = t.state();
                bits(shown.phi_rad, expected.phi_rad);
                let off = shown.dphi_rad_per_s - expected.dphi_rad_per_s;
                assert!(off.abs() <= 1e-14 * expected.dphi_rad_per_s.abs(), "{off}");
            }
            _ => {
                // Paused, it stands where it starts (φ0 within one turn: no turn counted).
                bits(t.state().phi_rad, expected.phi_rad);
                bits(t.state().dphi_rad_per_s, expected.dphi_rad_per_s);
                let programmed = motion == "programmed ω2(t)";
                assert_eq!(t.drive().is_some(), programmed, "{motion}");
                assert!(t.free().is_none());
            }
        }
        // The panel says where it started, every digit of the f64 (it reads back the same).
        let said = format!(
            "Started at {} = {}, {} = {}.",
            labels[0], expected.phi_rad, labels[1], expected.dphi_rad_per_s
        );
        h.get_by_label(&said);
        // It runs.
        h.state_mut().push_intent(Intent::SetRunning(true));
        h.run_steps(5);
        assert!(h.state().sim().trajectories()[0].steps() > 0, "{motion}");
    }
}

#[test]
fn a_typed_start_out_of_range_or_not_a_number_is_refused_with_the_reason() {
    let mut h = harness(empty());
    let labels = ["φ(0) [rad]", "φ'(0) [rad/s]"];
    typed_start(&mut h, labels, "0.5", "2e6");
    h.get_by_label(
        "φ'(0) [rad/s] = '2e6': out of range; allowed range is [-1000000, 1000000] rad/s",
    );
    assert!(h.state().sim().trajectories().is_empty(), "refused");
    // Not a number (the text typed is kept, and "x" added to it).
    type_into(&mut h, labels[0], "x");
    h.key_press(Key::Enter);
    h.run_steps(2);
    h.get_by_label("φ(0) [rad] = '0.5x': not a number; allowed range is [-1000000, 1000000] rad");
    assert!(h.state().sim().trajectories().is_empty(), "refused");
}

#[test]
fn the_start_button_starts_the_typed_state_too() {
    let mut h = harness(empty());
    let labels = ["φ(0) [rad]", "φ'(0) [rad/s]"];
    type_into(&mut h, labels[0], "-1e-3");
    type_into(&mut h, labels[1], "12.5");
    h.get_by_label("start").click();
    h.run_steps(2);
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), 1);
    assert_eq!(sim.trajectories()[0].initial, State::new(-1e-3, 12.5));
}

#[test]
fn no_single_letter_shortcut_fires_while_a_text_field_has_the_focus() {
    let mut h = harness(Settings::default());
    let n = h.state().sim().trajectories().len();
    assert!(n > 0);
    let field = ["φ(0) [rad]", "φ'(0) [rad/s]"][0];
    h.get_by_role_and_label(egui::accesskit::Role::TextInput, field)
        .focus();
    h.run_steps(1);
    // C (clear), Space (play), D (direction field), 1 (a preset), typed into the field.
    for key in [Key::C, Key::Space, Key::D, Key::Num2] {
        h.key_press(key);
        h.run_steps(1);
    }
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), n, "C did not clear");
    assert!(!sim.is_running(), "Space did not play");
    assert!(!h.state().view().phase_plane.direction_field);
    assert_eq!(*sim.params(), Settings::default().params, "no preset");
    // The negative control: with the field left (Escape), C clears.
    press(&mut h, Modifiers::NONE, Key::Escape);
    assert!(h.ctx.memory(|m| m.focused()).is_none());
    press(&mut h, Modifiers::NONE, Key::C);
    assert!(h.state().sim().trajectories().is_empty());
}

/// The phase plane's step along x and y (a power of ten of its visible range).
fn phase_plane_steps(h: &Harness<'_, GyrorotorApp>) -> [Step; 2] {
    let bounds = *h.state().phase_plane_transform().unwrap().bounds();
    [Step::across(bounds.width()), Step::across(bounds.height())]
}

#[test]
fn the_crosshair_moves_by_the_keys_enter_starts_there_and_delete_removes_the_selected() {
    let mut h = harness(empty());
    assert_eq!(
        h.state().phase_plane_cursor(),
        None,
        "no crosshair unfocused"
    );
    tab_to(&mut h, ViewKind::PhasePlane);
    // It starts in the middle of the range shown, on the steps' grid.
    let bounds = *h.state().phase_plane_transform().unwrap().bounds();
    let [sx, sy] = phase_plane_steps(&h);
    assert!(sx.size() > 0.0 && bounds.width() / sx.size() >= 50.0);
    let mid = |k: usize| 0.5 * (bounds.min()[k] + bounds.max()[k]);
    let c0 = h.state().phase_plane_cursor().unwrap();
    assert_eq!(c0, State::new(sx.moved(mid(0), 0.0), sy.moved(mid(1), 0.0)));
    h.get_by_label_contains("Crosshair φ = ");
    // Right: one step; Shift + Up: ten; Left twice: two back.
    press(&mut h, Modifiers::NONE, Key::ArrowRight);
    let c1 = h.state().phase_plane_cursor().unwrap();
    assert_eq!(c1, State::new(sx.moved(c0.phi_rad, 1.0), c0.dphi_rad_per_s));
    assert!(c1.phi_rad > c0.phi_rad);
    press(&mut h, Modifiers::SHIFT, Key::ArrowUp);
    let c2 = h.state().phase_plane_cursor().unwrap();
    assert_eq!(c2.dphi_rad_per_s, sy.moved(c0.dphi_rad_per_s, 10.0));
    assert!(
        (c2.dphi_rad_per_s - c0.dphi_rad_per_s - 10.0 * sy.size()).abs() < 1e-9,
        "ten steps"
    );
    press(&mut h, Modifiers::NONE, Key::ArrowLeft);
    press(&mut h, Modifiers::NONE, Key::ArrowLeft);
    let c3 = h.state().phase_plane_cursor().unwrap();
    assert_eq!(c3.phi_rad, sx.moved(c0.phi_rad, -1.0));
    // The arrows kept the focus on the plot (egui would move it with them).
    assert_eq!(focused_view(&h.ctx), Some(ViewKind::PhasePlane));
    assert!(
        h.state().sim().trajectories().is_empty(),
        "moving adds nothing"
    );

    // Enter: a trajectory at the crosshair, exactly.
    press(&mut h, Modifiers::NONE, Key::Enter);
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), 1);
    assert_eq!(sim.trajectories()[0].initial, c3);
    assert_eq!(
        focused_view(&h.ctx),
        Some(ViewKind::PhasePlane),
        "still focused"
    );
    // Another, three steps down: it is the selected one.
    for _ in 0..3 {
        press(&mut h, Modifiers::NONE, Key::ArrowDown);
    }
    press(&mut h, Modifiers::NONE, Key::Enter);
    let c4 = h.state().phase_plane_cursor().unwrap();
    assert_eq!(c4.dphi_rad_per_s, sy.moved(c3.dphi_rad_per_s, -3.0));
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), 2);
    assert_eq!(sim.trajectories()[1].initial, c4);
    assert_eq!(sim.selected(), Some(1));
    // Delete removes the selected one; the first stays.
    press(&mut h, Modifiers::NONE, Key::Delete);
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), 1);
    assert_eq!(sim.trajectories()[0].initial, c3);
    // Space still plays while the plot has the focus.
    press(&mut h, Modifiers::NONE, Key::Space);
    assert!(h.state().sim().is_running());
    // Escape leaves: no focus, no crosshair.
    press(&mut h, Modifiers::NONE, Key::Escape);
    assert_eq!(focused_view(&h.ctx), None);
    assert_eq!(h.state().phase_plane_cursor(), None);
}

#[test]
fn the_crosshair_stays_inside_the_range_shown_and_a_click_places_it() {
    let mut h = harness(empty());
    tab_to(&mut h, ViewKind::PhasePlane);
    let bounds = *h.state().phase_plane_transform().unwrap().bounds();
    for _ in 0..20 {
        press(&mut h, Modifiers::SHIFT, Key::ArrowRight);
    }
    let c = h.state().phase_plane_cursor().unwrap();
    assert_eq!(c.phi_rad, bounds.max()[0], "held at the right edge");
    // A click starts a trajectory and takes the focus; the crosshair goes on from there.
    let transform = h.state().phase_plane_transform().unwrap();
    let at = transform.position_from_point(&egui_plot::PlotPoint::new(-1.0, 2.0));
    common::click(&mut h, at, egui::PointerButton::Primary);
    assert_eq!(h.state().sim().trajectories().len(), 1);
    assert_eq!(focused_view(&h.ctx), Some(ViewKind::PhasePlane));
    let clicked = h.state().sim().trajectories()[0].initial;
    assert_eq!(h.state().phase_plane_cursor(), Some(clicked));
}

#[test]
fn the_arrows_go_to_the_focused_view_and_step_the_lecture_only_when_nothing_has_focus() {
    let query = format!("?lecture={}", Lecture::paper().to_link_value());
    let (app, _) = GyrorotorApp::from_storage_and_query(None, &query);
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app);
    let settle = |h: &mut Harness<'_, GyrorotorApp>| h.run_steps((MORPH_S * 60.0) as usize + 6);
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(0));
    h.state_mut().show_view(ViewKind::PhasePlane);
    h.run_steps(2);
    tab_to(&mut h, ViewKind::PhasePlane);
    let c0 = h.state().phase_plane_cursor().unwrap();
    press(&mut h, Modifiers::NONE, Key::ArrowRight);
    settle(&mut h);
    assert_eq!(
        h.state().current_bookmark(),
        Some(0),
        "the view took the arrow"
    );
    assert!(h.state().phase_plane_cursor().unwrap().phi_rad > c0.phi_rad);
    // PageDown is not the view's: it steps the lecture even so.
    press(&mut h, Modifiers::NONE, Key::PageDown);
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(1));
    // Nothing focused: the arrows step the lecture.
    press(&mut h, Modifiers::NONE, Key::Escape);
    assert!(h.ctx.memory(|m| m.focused()).is_none());
    press(&mut h, Modifiers::NONE, Key::ArrowRight);
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(2));
}

#[test]
fn the_bifurcation_cursor_moves_with_the_keys_and_sets_omega2_as_a_click_does() {
    let p0 = Preset::FigureEight.params();
    let mut h = harness(empty());
    h.state_mut().show_view(ViewKind::Bifurcation);
    h.run_steps(3);
    tab_to(&mut h, ViewKind::Bifurcation);
    let bounds = *h.state().bifurcation_view().transform().unwrap().bounds();
    let step = Step::across(bounds.width());
    assert_eq!(
        step.size(),
        1.0,
        "ω2's slider range, 0 to 80 rad/s: steps of 1"
    );
    press(&mut h, Modifiers::NONE, Key::ArrowRight);
    assert_eq!(
        *h.state().sim().params(),
        p0.with(ParamField::Omega2, 41.0).unwrap()
    );
    press(&mut h, Modifiers::NONE, Key::ArrowUp);
    assert_eq!(
        h.state().sim().params().omega2_rad_per_s(),
        42.0,
        "Up raises it"
    );
    // Shift + Left twice: 20 steps down, to 22 rad/s, below the pitchfork (about 25.6):
    // one centre and one saddle, as the drag there gives.
    press(&mut h, Modifiers::SHIFT, Key::ArrowLeft);
    press(&mut h, Modifiers::SHIFT, Key::ArrowLeft);
    let sim = h.state().sim();
    assert_eq!(*sim.params(), p0.with(ParamField::Omega2, 22.0).unwrap());
    assert_eq!(sim.portrait().equilibria.len(), 2);
    assert_eq!(Regime::at(sim.params()).equilibria(), 2);
    // Down to the diagram's end (the slider's, 0 rad/s), and no further.
    for _ in 0..5 {
        press(&mut h, Modifiers::SHIFT, Key::ArrowDown);
    }
    assert_eq!(h.state().sim().params().omega2_rad_per_s(), 0.0);
    assert_eq!(focused_view(&h.ctx), Some(ViewKind::Bifurcation));
}

#[test]
fn the_lambda_psi_point_moves_with_the_keys_and_sets_omega2_and_a_as_a_click_does() {
    let p0 = Preset::TiltedEight.params();
    let mut h = harness(Settings {
        params: p0,
        ..empty()
    });
    // The standard layout keeps the map in the parameters panel.
    tab_to(&mut h, ViewKind::LambdaPsi);
    let lambda_psi = |h: &Harness<'_, GyrorotorApp>| {
        let c = h.state().sim().portrait().coefficients;
        [c.lambda().unwrap(), c.psi().unwrap()]
    };
    let [l0, s0] = lambda_psi(&h);
    let bounds = *h.state().lambda_psi_transform().unwrap().bounds();
    let (sl, ss) = (Step::across(bounds.width()), Step::across(bounds.height()));
    press(&mut h, Modifiers::NONE, Key::ArrowRight);
    let [l1, s1] = lambda_psi(&h);
    assert!((l1 - sl.moved(l0, 1.0)).abs() < 1e-9, "λ {l0} → {l1}");
    assert!((s1 - s0).abs() < 1e-9, "ψ held: {s0} → {s1}");
    press(&mut h, Modifiers::SHIFT, Key::ArrowUp);
    let [l2, s2] = lambda_psi(&h);
    assert!((l2 - l1).abs() < 1e-9, "λ held");
    assert!((s2 - ss.moved(s1, 10.0)).abs() < 1e-9, "ψ {s1} → {s2}");
    // Only ω2 and a moved (as a click on the map sets them).
    let p = *h.state().sim().params();
    assert_ne!(p, p0);
    let back = p
        .with(ParamField::Omega2, p0.omega2_rad_per_s())
        .and_then(|q| q.with(ParamField::A, p0.a_m()))
        .unwrap();
    assert_eq!(back, p0);
    assert_eq!(focused_view(&h.ctx), Some(ViewKind::LambdaPsi));
}

#[test]
fn the_atlas_point_moves_with_the_keys_and_sets_both_parameters_as_a_click_does() {
    let p0 = Preset::TiltedEight.params(); // ω2 = 40, a = 0.5 mm
    let mut h = harness(Settings {
        params: p0,
        ..empty()
    });
    h.state_mut().show_view(ViewKind::Atlas);
    h.run_steps(8);
    tab_to(&mut h, ViewKind::Atlas);
    let bounds = *h.state().atlas_view().transform().unwrap().bounds();
    let (sx, sy) = (Step::across(bounds.width()), Step::across(bounds.height()));
    press(&mut h, Modifiers::NONE, Key::ArrowRight);
    let w = sx.moved(40.0, 1.0);
    assert_eq!(
        *h.state().sim().params(),
        p0.with(ParamField::Omega2, w).unwrap()
    );
    press(&mut h, Modifiers::SHIFT, Key::ArrowUp);
    let a = sy.moved(p0.a_m(), 10.0);
    let expected = p0
        .with(ParamField::Omega2, w)
        .and_then(|p| p.with(ParamField::A, a))
        .unwrap();
    assert_eq!(*h.state().sim().params(), expected);
    assert!(a > p0.a_m());
    // The atlas (over ω2 × a) is not computed again for a move of the point.
    assert_eq!(focused_view(&h.ctx), Some(ViewKind::Atlas));
}

#[test]
fn tab_reaches_every_plot_and_every_stop_is_drawn_where_its_ring_goes() {
    let mut h = harness(Settings {
        view: gyrorotor::ui::ViewOptions {
            layout: NamedLayout::All.layout(),
            ..Default::default()
        },
        ..Settings::default()
    });
    let mut stops: Vec<egui::Id> = Vec::new();
    let mut views = Vec::new();
    // The typed start's fields and button among the stops.
    let start_row = [
        (Some(egui::accesskit::Role::TextInput), "φ(0) [rad]"),
        (Some(egui::accesskit::Role::TextInput), "φ'(0) [rad/s]"),
        (None, "start"),
    ];
    let mut start_reached = [false; 3];
    for _ in 0..MAX_TABS {
        h.key_press(Key::Tab);
        h.run_steps(1);
        let Some(id) = h.ctx.memory(|m| m.focused()) else {
            continue; // between the last stop and the first
        };
        if stops.first() == Some(&id) {
            break; // round once
        }
        // Each stop is on screen, where the focus ring is drawn round it.
        let r = h.ctx.read_response(id).unwrap();
        assert!(
            r.interact_rect.is_positive(),
            "{id:?} at {:?}",
            r.interact_rect
        );
        stops.push(id);
        if let Some(v) = focused_view(&h.ctx) {
            views.push(v);
        }
        for (reached, (role, label)) in start_reached.iter_mut().zip(start_row) {
            let node = match role {
                Some(role) => h.query_by_role_and_label(role, label),
                None => h.query_by_label(label),
            };
            *reached |= node.is_some_and(|n| n.is_focused());
        }
    }
    assert_eq!(start_reached, [true; 3], "{start_row:?}");
    assert!(
        stops.len() > 30,
        "the controls, the parameters, the views: {}",
        stops.len()
    );
    for view in [
        ViewKind::PhasePlane,
        ViewKind::Bifurcation,
        ViewKind::LambdaPsi,
        ViewKind::Atlas,
    ] {
        assert!(views.contains(&view), "{view:?} not reached: {views:?}");
    }
    // Shift + Tab goes back a stop.
    h.key_press(Key::Tab);
    h.run_steps(2);
    assert_eq!(h.ctx.memory(|m| m.focused()), Some(stops[1]));
    h.key_press_modifiers(Modifiers::SHIFT, Key::Tab);
    h.run_steps(2);
    assert_eq!(h.ctx.memory(|m| m.focused()), Some(stops[0]));
}

/// Whether the last frame drew a vertical line across the phase plane at φ = `phi_rad`
/// (a path of two points, both at its x on screen) in `color`.
fn vertical_line_drawn(h: &Harness<'_, GyrorotorApp>, phi_rad: f64, color: egui::Color32) -> bool {
    let transform = h.state().phase_plane_transform().unwrap();
    let x = transform
        .position_from_point(&egui_plot::PlotPoint::new(phi_rad, 0.0))
        .x;
    fn any(shape: &egui::Shape, f: &dyn Fn(&egui::epaint::PathShape) -> bool) -> bool {
        match shape {
            egui::Shape::Vec(shapes) => shapes.iter().any(|s| any(s, f)),
            egui::Shape::Path(p) => f(p),
            _ => false,
        }
    }
    let frame = *transform.frame();
    let is_it = |p: &egui::epaint::PathShape| {
        p.points.len() == 2
            && p.points.iter().all(|q| (q.x - x).abs() < 0.5)
            && (p.points[0].y - p.points[1].y).abs() >= 0.9 * frame.height()
            && p.stroke.color == egui::epaint::ColorMode::Solid(color)
    };
    h.output().shapes.iter().any(|c| any(&c.shape, &is_it))
}

#[test]
fn the_crosshair_is_drawn_while_the_plot_has_the_focus() {
    let mut h = harness(empty());
    let color = h.ctx.global_style().visuals.strong_text_color();
    tab_to(&mut h, ViewKind::PhasePlane);
    press(&mut h, Modifiers::NONE, Key::ArrowRight);
    let c = h.state().phase_plane_cursor().unwrap();
    assert!(
        vertical_line_drawn(&h, c.phi_rad, color),
        "the crosshair at {c:?}"
    );
    // The check itself: no such line a step away.
    assert!(!vertical_line_drawn(&h, c.phi_rad + 0.5, color));
    press(&mut h, Modifiers::NONE, Key::Escape);
    h.run_steps(1);
    assert!(
        !vertical_line_drawn(&h, c.phi_rad, color),
        "gone with the focus"
    );
}

#[test]
fn space_on_a_focused_control_is_the_control_s_and_letters_still_act() {
    let mut h = harness(Settings::default());
    assert!(!h.state().sim().is_running());
    assert!(!h.state().view().phase_plane.direction_field);
    h.get_by_label("direction field").focus();
    h.run_steps(1);
    // Space ticks the focused checkbox (egui's) and does not play as well.
    press(&mut h, Modifiers::NONE, Key::Space);
    assert!(h.state().view().phase_plane.direction_field, "ticked");
    assert!(!h.state().sim().is_running(), "Space was the checkbox's");
    assert!(
        h.ctx.memory(|m| m.focused()).is_some(),
        "it keeps the focus"
    );
    // A letter is the app's even so.
    press(&mut h, Modifiers::NONE, Key::U);
    assert!(h.state().view().phase_plane.unwrapped);
}
