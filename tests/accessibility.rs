//! What a screen reader gets natively (AccessKit, as egui_kittest queries it): every control
//! of the standard layout named, the sliders' names or values with their units, the typed
//! boxes named apart from their sliders, and each view a node named after it and described
//! in words (`plots::describe`).

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use eframe::egui::accesskit::Role;
use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT as _, Queryable as _};
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::free_support::Support;
use gyrorotor::physics::{Drive, Preset};
use gyrorotor::sim::Intent;
use gyrorotor::ui::layout::ViewKind;

const SIZE: [f32; 2] = [1600.0, 1000.0];

/// The roles a user operates (and so must hear named).
const CONTROLS: [Role; 9] = [
    Role::Button,
    Role::CheckBox,
    Role::ComboBox,
    Role::Slider,
    Role::SpinButton,
    Role::TextInput,
    Role::RadioButton,
    Role::Tab,
    Role::MenuItem,
];

fn harness(settings: Settings) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None))
}

/// Each control in the tree: its role, name (empty where it has none) and value.
fn controls<S>(h: &Harness<'_, S>) -> Vec<(Role, String, Option<String>)> {
    h.root()
        .children_recursive()
        .map(|n| n.accesskit_node())
        .filter(|n| CONTROLS.contains(&n.role()))
        .map(|n| (n.role(), n.label().unwrap_or_default(), n.value()))
        .collect()
}

/// The controls without a name.
fn unnamed<S>(h: &Harness<'_, S>) -> Vec<(Role, String, Option<String>)> {
    controls(h)
        .into_iter()
        .filter(|(_, l, _)| l.trim().is_empty())
        .collect()
}

fn assert_every_control_named(h: &Harness<'_, GyrorotorApp>, what: &str) {
    let all = controls(h);
    let unnamed = unnamed(h);
    assert!(
        unnamed.is_empty(),
        "{what}: {} of {} controls have no name: {unnamed:#?}",
        unnamed.len(),
        all.len()
    );
}

/// A negative control of the walk: a button without text and a bare text field are found
/// unnamed.
#[test]
fn the_walk_finds_an_unnamed_control() {
    let mut text = String::from("40");
    // (kittest's own check of names would stop the harness first: off here.)
    let mut h = Harness::builder()
        .with_accessibility_check(false)
        .build_ui(|ui| {
            ui.ctx().set_fonts(gyrorotor::ui::theme::font_definitions());
            ui.add(eframe::egui::Button::new(""));
            ui.text_edit_singleline(&mut text);
            let _ = ui.button("named");
        });
    h.run();
    let roles: Vec<Role> = unnamed(&h).into_iter().map(|(r, _, _)| r).collect();
    assert_eq!(roles, [Role::Button, Role::TextInput]);
}

#[test]
fn every_control_of_the_standard_layout_is_named_and_every_slider_has_its_unit() {
    let mut h = harness(Settings::default());
    h.run_steps(3);
    let all = controls(&h);
    let count = |role| all.iter().filter(|(r, _, _)| *r == role).count();
    // A negative control of the walk: the six motion sliders, the typed boxes, the buttons.
    assert!(count(Role::Slider) >= 6, "{all:#?}");
    assert!(count(Role::TextInput) >= 6, "{all:#?}");
    assert!(count(Role::Button) >= 10, "{all:#?}");
    assert!(count(Role::CheckBox) >= 3, "{all:#?}");
    assert_every_control_named(&h, "standard layout");
    for (role, label, value) in &all {
        if *role != Role::Slider {
            continue;
        }
        // "ω2 [rad/s]", valued "40 rad/s"; λ and ψ have no unit, and are no sliders.
        let unit = label
            .split_once('[')
            .and_then(|(_, rest)| rest.strip_suffix(']'))
            .unwrap_or_default();
        assert!(!unit.is_empty(), "slider {label:?} names no unit");
        let value = value.clone().unwrap_or_default();
        let unit_spoken = if unit == "deg" { "°" } else { unit };
        assert!(
            value.ends_with(unit_spoken),
            "slider {label:?}: value {value:?} without its unit"
        );
    }
    // Each slider's typed box is named after it (not after its hover text).
    for (_, label, _) in all.iter().filter(|(r, _, _)| *r == Role::Slider) {
        h.get_by_role_and_label(Role::TextInput, &format!("{label}, typed"));
    }
    let omega2 = h.get_by_role_and_label(Role::Slider, "ω2 [rad/s]");
    assert_eq!(omega2.value().as_deref(), Some("40 rad/s"));
    let beta = h.get_by_role_and_label(Role::Slider, "β [deg]");
    assert_eq!(beta.value().as_deref(), Some("60°"));
    // The box beside it is named apart, and holds the same number.
    let typed = h.get_by_role_and_label(Role::TextInput, "ω2 [rad/s], typed");
    assert_eq!(typed.value().as_deref(), Some("40"));
}

#[test]
fn each_view_is_a_node_named_after_it_and_described_in_words() {
    let mut h = harness(Settings::default());
    h.run_steps(3);
    let shown: Vec<ViewKind> = h.state().shown_views().iter().map(|(k, _)| *k).collect();
    assert!(shown.contains(&ViewKind::PhasePlane), "{shown:?}");
    for kind in shown {
        let label = gyrorotor::ui::a11y::view_label(kind, kind.title());
        let node = h.get_by_label(&label);
        if kind == ViewKind::Bookmarks {
            continue;
        }
        assert_eq!(node.accesskit_node().role(), Role::Figure, "{label}");
        let description = node.accesskit_node().description().unwrap_or_default();
        assert!(!description.is_empty(), "{label} is not described");
        if matches!(kind, ViewKind::PhasePlane | ViewKind::Potential) {
            assert!(
                description.contains(
                    "four equilibria (figure eight): centres at ±0.784 rad, saddles at 0 and π; \
                     inside the astroid"
                ),
                "{label}: {description}"
            );
            assert!(
                description.contains("Trajectory 1 (selected): "),
                "{description}"
            );
        }
    }
    // The description follows the state: past the pitchfork and back.
    h.state_mut()
        .push_intent(Intent::SetParams(Preset::HeavyPendulum.params()));
    h.run_steps(2);
    let phase_plane = h.get_by_label("Phase plane (φ, φ') view");
    let description = phase_plane.accesskit_node().description().unwrap();
    assert!(
        description.contains("two equilibria (pendulum): centre at 0, saddle at π"),
        "{description}"
    );
}

#[test]
fn the_programme_and_free_support_rows_are_named_too() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    h.state_mut().push_intent(Intent::SetDrive(Drive::Ramp {
        omega2_end_rad_per_s: 50.0,
        duration_s: 10.0,
    }));
    h.run_steps(3);
    assert_every_control_named(&h, "with a ramp");
    let duration = h.get_by_role_and_label(Role::TextInput, "T [s]");
    assert_eq!(duration.value().as_deref(), Some("10"));
    h.state_mut().push_intent(Intent::SetDrive(Drive::Constant));
    h.state_mut()
        .push_intent(Intent::SetSupport(Support::Free { j2_kg_m2: 1e-3 }));
    h.run_steps(3);
    assert_every_control_named(&h, "with a free support");
    let j2 = h.get_by_role_and_label(Role::Slider, "J2 [kg m²]");
    assert_eq!(j2.value().as_deref(), Some("0.001 kg m²"));
    h.get_by_role_and_label(Role::TextInput, "J2 [kg m²], typed");
}
