//! The window on a narrow screen: a phone in portrait (390 × 844 points) gets one view at a
//! time across the width under a row of view tabs, the parameters slide in, every control is
//! a finger's size; on its side (844 × 390) two views side by side; a tablet (768 × 1024) two
//! views one above the other; a laptop (1280 × 800) the standard form.

#![allow(clippy::unwrap_used)] // tests may unwrap

mod common;

use eframe::egui;
use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use gyrorotor::app::compact::{Form, TOUCH_TARGET_PT};
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::sim::Intent;
use gyrorotor::ui::layout::{NamedLayout, ViewKind};

fn app_at(size: [f32; 2], settings: Settings) -> Harness<'static, GyrorotorApp> {
    let mut app = GyrorotorApp::from_settings(settings, None);
    app.push_intent(Intent::SetRunning(false));
    let mut h = Harness::builder()
        .with_size(size)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app);
    h.run_steps(3);
    h
}

fn tile(h: &Harness<'static, GyrorotorApp>, kind: ViewKind) -> Option<egui::Rect> {
    h.state()
        .shown_views()
        .iter()
        .find(|(k, _)| *k == kind)
        .map(|(_, r)| *r)
}

#[test]
fn the_forms_follow_the_screen() {
    let compact = |views, stacked| Form::Compact { views, stacked };
    assert_eq!(Form::of(egui::vec2(390.0, 844.0)), compact(1, false));
    assert_eq!(Form::of(egui::vec2(844.0, 390.0)), compact(2, false));
    assert_eq!(Form::of(egui::vec2(768.0, 1024.0)), compact(2, true));
    assert_eq!(Form::of(egui::vec2(1024.0, 768.0)), Form::Standard);
    assert_eq!(Form::of(egui::vec2(1280.0, 800.0)), Form::Standard);
}

#[test]
fn a_phone_in_portrait_shows_one_view_across_the_width_and_a_tab_for_each() {
    let mut h = app_at([390.0, 844.0], Settings::default());
    let shown = h.state().shown_views().to_vec();
    assert_eq!(shown.len(), 1, "{shown:?}");
    let (kind, rect) = shown[0];
    assert_eq!(kind, ViewKind::PhasePlane, "the phase plane first");
    assert!(rect.width() >= 0.9 * 390.0, "{rect:?}");
    assert!(rect.height() >= 300.0, "{rect:?}");
    // The plot itself, not only its tile.
    let plot = h.state().view_rect(ViewKind::PhasePlane).unwrap();
    assert!(
        plot.width() >= 0.85 * 390.0 && plot.height() >= 300.0,
        "{plot:?}"
    );
    // Each view of the layout has its tab, and a tap shows it across the width.
    let layout = h.state().view().layout.views();
    assert!(layout.len() >= 3, "{layout:?}");
    for kind in layout {
        // The tabs scroll sideways: brought into view first, as a finger would.
        h.get_by_role_and_label(Role::Button, kind.tab_title(false))
            .scroll_to_me();
        h.run_steps(3);
        h.get_by_role_and_label(Role::Button, kind.tab_title(false))
            .click();
        h.run_steps(3);
        let rect = tile(&h, kind).unwrap_or_else(|| panic!("{kind:?} not shown"));
        assert!(rect.width() >= 0.9 * 390.0, "{kind:?}: {rect:?}");
        assert_eq!(h.state().shown_views().len(), 1);
    }
    // The layout itself is kept (a wider screen gets its tiles back).
    assert_eq!(h.state().view().layout.named(), Some(NamedLayout::Standard));
}

#[test]
fn a_tap_on_the_phase_plane_starts_a_trajectory_there() {
    let mut h = app_at([390.0, 844.0], Settings::default());
    let before = h.state().sim().trajectories().len();
    let plot = h.state().view_rect(ViewKind::PhasePlane).unwrap();
    let at = plot.center() + egui::vec2(30.0, -40.0);
    common::click(&mut h, at, egui::PointerButton::Primary);
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), before + 1);
    let transform = h.state().phase_plane_transform().unwrap();
    let expected = transform.value_from_position(at);
    let start = sim.trajectories().last().unwrap().initial;
    assert!(
        (start.phi_rad - expected.x).abs() < 0.05,
        "{start:?} vs {expected:?}"
    );
    assert!(
        (start.dphi_rad_per_s - expected.y).abs() < 0.1,
        "{start:?} vs {expected:?}"
    );
}

#[test]
fn the_parameters_slide_in_with_full_width_sliders() {
    let mut h = app_at([390.0, 844.0], Settings::default());
    assert!(
        h.query_by_label_contains("e [m]").is_none() || h.state().layout().sliders.is_empty(),
        "collapsed at first"
    );
    h.get_by_role_and_label(Role::Button, "Parameters").click();
    // The slide's animation.
    h.run_steps(30);
    let sliders = h.state().layout().sliders;
    assert!(!sliders.is_empty(), "the sliders are shown");
    for (name, rail) in &sliders {
        assert!(rail.width() >= 120.0, "{name}: {rail:?}");
        assert!(rail.max.x <= 390.0, "{name} on screen: {rail:?}");
    }
    // A slider dragged by a finger moves its parameter.
    let omega2_before = h.state().sim().params().omega2_rad_per_s();
    let (_, rail) = sliders.iter().find(|(n, _)| **n == "omega2").unwrap();
    let rail = *rail;
    common::drag(
        &mut h,
        rail.left_center() + egui::vec2(10.0, 0.0),
        rail.center() + egui::vec2(rail.width() * 0.3, 0.0),
        8,
    );
    h.run_steps(2);
    let omega2_after = h.state().sim().params().omega2_rad_per_s();
    assert!(
        omega2_after > omega2_before + 1.0,
        "{omega2_before} → {omega2_after}"
    );
    // Closed again with one tap.
    h.get_by_role_and_label(Role::Button, "Parameters").click();
    h.run_steps(30);
    let shown = h.state().shown_views().to_vec();
    assert!(shown[0].1.width() >= 0.9 * 390.0, "{shown:?}");
}

#[test]
fn every_control_is_at_least_a_fingers_size() {
    let h = app_at([390.0, 844.0], Settings::default());
    let mut checked = 0;
    for role in [Role::Button, Role::CheckBox, Role::ComboBox, Role::Tab] {
        for node in h.query_all_by_role(role) {
            let r = node.rect();
            // Only what is on screen (not scrolled away, not in a closed panel).
            if r.width() <= 0.0 || r.max.y > 844.0 || r.max.x > 390.0 || r.min.x < 0.0 {
                continue;
            }
            assert!(
                r.height() >= 24.0 && r.width() >= 24.0,
                "{role:?} {:?}: {r:?}",
                node.accesskit_node().label()
            );
            checked += 1;
        }
    }
    assert!(checked >= 5, "{checked} controls checked");
    const { assert!(TOUCH_TARGET_PT >= 24.0) };
}

#[test]
fn a_phone_on_its_side_shows_two_views_side_by_side() {
    let h = app_at([844.0, 390.0], Settings::default());
    let shown = h.state().shown_views().to_vec();
    assert_eq!(shown.len(), 2, "{shown:?}");
    assert_eq!(shown[0].0, ViewKind::PhasePlane);
    for (kind, rect) in &shown {
        assert!(rect.width() >= 0.45 * 844.0, "{kind:?}: {rect:?}");
    }
    assert!(shown[0].1.max.x <= shown[1].1.min.x, "side by side");
}

#[test]
fn a_tablet_in_portrait_shows_two_views_one_above_the_other() {
    let h = app_at([768.0, 1024.0], Settings::default());
    let shown = h.state().shown_views().to_vec();
    assert_eq!(shown.len(), 2, "{shown:?}");
    for (kind, rect) in &shown {
        assert!(rect.width() >= 0.9 * 768.0, "{kind:?}: {rect:?}");
        assert!(rect.height() >= 300.0, "{kind:?}: {rect:?}");
    }
    assert!(shown[0].1.max.y <= shown[1].1.min.y, "stacked");
}

#[test]
fn a_laptop_keeps_the_standard_form_and_a_links_layout_applies_where_it_fits() {
    let mut settings = Settings::default();
    settings.view.layout = NamedLayout::All.layout();
    let wide = app_at([1600.0, 1000.0], settings.clone());
    let views = settings.view.layout.views();
    assert_eq!(wide.state().shown_views().len(), views.len());
    // The same link on a phone: its views behind the tabs, the first the phase plane.
    let narrow = app_at([390.0, 844.0], settings);
    assert_eq!(narrow.state().shown_views().len(), 1);
    narrow.get_by_label_contains("compact: 1 of the layout's");
    for kind in views {
        narrow.get_by_role_and_label(Role::Button, kind.tab_title(false));
    }
}

/// Two fingers on the phase plane: moved together they pan it, moved apart they zoom in.
#[test]
fn two_fingers_pan_and_pinch_the_plots() {
    let mut h = app_at([390.0, 844.0], Settings::default());
    let plot = h.state().view_rect(ViewKind::PhasePlane).unwrap();
    let bounds =
        |h: &Harness<'static, GyrorotorApp>| *h.state().phase_plane_transform().unwrap().bounds();
    let touch = |h: &mut Harness<'static, GyrorotorApp>, id: u64, phase, pos| {
        h.event(egui::Event::Touch {
            device_id: egui::TouchDeviceId(0),
            id: egui::TouchId(id),
            phase,
            pos,
            force: None,
        });
    };
    let (a, b) = (
        plot.center() - egui::vec2(40.0, 0.0),
        plot.center() + egui::vec2(40.0, 0.0),
    );
    // The browser moves the pointer with the first finger; egui_plot zooms where it is.
    h.hover_at(plot.center());
    h.run_steps(1);
    let before = bounds(&h);
    let trajectories = h.state().sim().trajectories().len();
    touch(&mut h, 0, egui::TouchPhase::Start, a);
    touch(&mut h, 1, egui::TouchPhase::Start, b);
    h.run_steps(1);
    for k in 1..=10 {
        let d = egui::vec2(5.0 * k as f32, 0.0);
        touch(&mut h, 0, egui::TouchPhase::Move, a + d);
        touch(&mut h, 1, egui::TouchPhase::Move, b + d);
        h.run_steps(1);
    }
    let panned = bounds(&h);
    let shift = panned.min()[0] - before.min()[0];
    let per_pt = before.width() / f64::from(plot.width());
    assert!(
        shift < -20.0 * per_pt,
        "dragged right by 50 points: the view moves left ({shift})"
    );
    assert!(
        (panned.width() - before.width()).abs() < 0.05 * before.width(),
        "no zoom"
    );
    // Apart: a pinch out zooms in.
    for k in 1..=10 {
        let d = egui::vec2(4.0 * k as f32, 0.0);
        touch(
            &mut h,
            0,
            egui::TouchPhase::Move,
            a + egui::vec2(50.0, 0.0) - d,
        );
        touch(
            &mut h,
            1,
            egui::TouchPhase::Move,
            b + egui::vec2(50.0, 0.0) + d,
        );
        h.run_steps(1);
    }
    let zoomed = bounds(&h);
    assert!(
        zoomed.width() < 0.8 * panned.width(),
        "{} → {}",
        panned.width(),
        zoomed.width()
    );
    touch(&mut h, 0, egui::TouchPhase::End, a);
    touch(&mut h, 1, egui::TouchPhase::End, b);
    h.run_steps(3);
    assert_eq!(
        h.state().sim().trajectories().len(),
        trajectories,
        "a two-finger gesture starts no trajectory"
    );
}
