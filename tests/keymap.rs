//! One keymap drives the shortcuts and the help: every key of the table does what the help
//! says, and the help lists every key (PageUp/PageDown, the arrows, Shift, Enter, Escape and
//! Tab among them).

#![allow(clippy::unwrap_used)] // tests may unwrap

mod common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use gyrorotor::app::{Blank, GyrorotorApp, Settings};
use gyrorotor::physics::Preset;
use gyrorotor::sim::Intent;
use gyrorotor::ui::help::{Action, KEYMAP, Scope, binding_text};
use gyrorotor::ui::keyboard::Step;
use gyrorotor::ui::layout::ViewKind;

fn harness() -> Harness<'static, GyrorotorApp> {
    let mut app = GyrorotorApp::from_settings(Settings::default(), None);
    app.push_intent(Intent::SetRunning(false));
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app);
    h.run_steps(2);
    h
}

#[test]
fn the_help_lists_every_binding_of_the_keymap() {
    let mut h = harness();
    h.key_press(egui::Key::F1);
    h.run_steps(2);
    for b in KEYMAP {
        h.get_by_label(b.label);
        h.get_by_label(&binding_text(&b));
    }
    for key in [
        "PageDown, Right or Down arrow",
        "PageUp, Left or Up arrow",
        "B or .",
        "S",
    ] {
        h.get_by_label(key);
    }
    // The keys of the keyboard's focus and of a focused view, modifiers included.
    let labels: Vec<&str> = KEYMAP.iter().map(|b| b.label).collect();
    for key in [
        "Tab / Shift + Tab",
        "Left, Right, Up or Down arrow (a view focused)",
        "Shift + Left, Right, Up or Down arrow",
        "Enter",
        "Escape",
        "Delete",
    ] {
        assert!(labels.contains(&key), "{key} is not in the keymap");
        h.get_by_label(key);
    }
    // The rule for the arrows is said.
    h.get_by_label_contains("the arrow keys step it only while nothing has the focus");
    // Every preset has its key.
    let presets = KEYMAP
        .iter()
        .filter(|b| matches!(b.action, Action::Preset(_)))
        .count();
    assert_eq!(presets, Preset::ALL.len());
    h.key_press(egui::Key::Escape);
    h.run_steps(2);
    assert!(h.query_by_label(KEYMAP[0].what).is_none(), "closed");
}

#[test]
fn each_key_of_the_keymap_does_what_the_help_says() {
    for b in KEYMAP {
        for &key in b.keys {
            if b.action.scope() == Scope::FocusedView {
                focused_view_key_does_what_the_help_says(b.action, key);
                continue;
            }
            let mut h = harness();
            let before_running = h.state().sim().is_running();
            let before_rate = h.state().sim().rate();
            let before_view = h.state().view().clone();
            let before_n = h.state().sim().trajectories().len();
            let before_t = h.state().sim().selected_trajectory().unwrap().t_s();
            if b.action == Action::Reset {
                h.state_mut().push_intent(Intent::Step);
                h.run_steps(1);
            }
            h.key_press(key);
            h.run_steps(2);
            let sim = h.state().sim();
            let view = h.state().view();
            let label = b.label;
            match b.action {
                Action::PlayPause => assert_ne!(sim.is_running(), before_running, "{label}"),
                Action::Step => assert!(sim.selected_trajectory().unwrap().t_s() > before_t),
                Action::Reset => assert_eq!(sim.selected_trajectory().unwrap().t_s(), 0.0),
                Action::Clear => assert!(sim.trajectories().is_empty()),
                Action::RemoveSelected => assert_eq!(sim.trajectories().len(), before_n - 1),
                Action::Slower => assert!(sim.rate() < before_rate, "{label}"),
                Action::Faster => assert!(sim.rate() > before_rate, "{label}"),
                Action::ToggleUnwrapped => assert_ne!(
                    view.phase_plane.unwrapped,
                    before_view.phase_plane.unwrapped
                ),
                Action::ToggleDirectionField => {
                    assert_ne!(
                        view.phase_plane.direction_field,
                        before_view.phase_plane.direction_field
                    )
                }
                Action::TogglePresentation => {
                    assert_ne!(view.presentation, before_view.presentation)
                }
                Action::NextBookmark | Action::PreviousBookmark | Action::CloseHelp => {
                    // Without a lecture and with the help closed, nothing changes.
                    assert_eq!(sim.is_running(), before_running, "{label}");
                    assert_eq!(*view, before_view, "{label}");
                }
                Action::Blank => {
                    assert_eq!(h.state().blank(), Some(Blank::Theme), "{label}");
                    // The same key brings the views back.
                    h.key_press(key);
                    h.run_steps(2);
                    assert_eq!(h.state().blank(), None, "{label}");
                }
                Action::BlankWhite => {
                    assert_eq!(h.state().blank(), Some(Blank::White), "{label}");
                    h.key_press(key);
                    h.run_steps(2);
                    assert_eq!(h.state().blank(), None, "{label}");
                }
                Action::ToggleHelp => {
                    h.get_by_label(KEYMAP[0].what);
                }
                Action::Preset(i) => assert_eq!(*sim.params(), Preset::ALL[i].params()),
                Action::Cursor | Action::CursorFar | Action::CursorStart => {
                    unreachable!("a focused view's keys are tried with the view focused")
                }
                Action::Egui => unreachable!("egui's own keys have no binding"),
            }
        }
    }
}

/// A key of a focused view, tried in the phase plane (Tab to it): an arrow moves the
/// crosshair one step (Shift: ten), Enter starts a trajectory at it.
fn focused_view_key_does_what_the_help_says(action: Action, key: egui::Key) {
    let mut h = harness();
    common::keys::tab_to(&mut h, ViewKind::PhasePlane);
    let before = h.state().phase_plane_cursor().unwrap();
    let n = h.state().sim().trajectories().len();
    let modifiers = match action {
        Action::CursorFar => egui::Modifiers::SHIFT,
        _ => egui::Modifiers::NONE,
    };
    common::keys::press(&mut h, modifiers, key);
    let after = h.state().phase_plane_cursor().unwrap();
    let bounds = *h.state().phase_plane_transform().unwrap().bounds();
    let steps = match action {
        Action::CursorFar => 10.0,
        _ => 1.0,
    };
    let (sx, sy) = (Step::across(bounds.width()), Step::across(bounds.height()));
    let (x, y) = (before.phi_rad, before.dphi_rad_per_s);
    let moved = match key {
        egui::Key::ArrowRight => [sx.moved(x, steps), y],
        egui::Key::ArrowLeft => [sx.moved(x, -steps), y],
        egui::Key::ArrowUp => [x, sy.moved(y, steps)],
        egui::Key::ArrowDown => [x, sy.moved(y, -steps)],
        _ => [x, y],
    };
    match action {
        Action::Cursor | Action::CursorFar => {
            assert_eq!([after.phi_rad, after.dphi_rad_per_s], moved, "{key:?}");
            assert_ne!(after, before, "{key:?} moved it");
            assert_eq!(h.state().sim().trajectories().len(), n);
        }
        Action::CursorStart => {
            assert_eq!(after, before);
            let sim = h.state().sim();
            assert_eq!(sim.trajectories().len(), n + 1, "{key:?}");
            assert_eq!(sim.trajectories()[n].initial, after);
        }
        other => unreachable!("{other:?} is the app's"),
    }
}

/// Whether the help's `label` names `key`: one of its words (a list's comma aside) is the
/// key's name ("PageDown", "Right" for the right arrow) or its symbol (".", "?", ",").
fn names_key(label: &str, key: egui::Key) -> bool {
    label.split(' ').any(|word| {
        [word, word.strip_suffix(',').unwrap_or(word)]
            .iter()
            .any(|&w| w == key.name() || w == key.symbol_or_name())
    })
}

#[test]
fn every_key_the_keymap_handles_is_named_in_the_help() {
    // The check itself: a key left out of a label is caught.
    assert!(names_key("PageUp, Left or Up arrow", egui::Key::ArrowLeft));
    assert!(!names_key("PageUp, Left or Up arrow", egui::Key::ArrowDown));
    assert!(!names_key("PageUp", egui::Key::Home));
    assert!(names_key("W or ,", egui::Key::Comma));
    assert!(!names_key("PageUp, Left", egui::Key::Comma));
    let mut h = harness();
    h.key_press(egui::Key::F1);
    h.run_steps(2);
    let mut unnamed = Vec::new();
    for b in KEYMAP {
        // The help shows the binding's keys as written in the keymap…
        h.get_by_label(b.label);
        // …and they name every key the shortcuts act on.
        for &key in b.keys {
            if !names_key(b.label, key) {
                unnamed.push(format!(
                    "{key:?} does {:?}, but the help says \"{}\"",
                    b.action, b.label
                ));
            }
        }
    }
    assert!(unnamed.is_empty(), "{}", unnamed.join("\n"));
    // The lecture's keys among them (a presenter's clicker sends PageUp/PageDown or arrows).
    let handled: Vec<egui::Key> = KEYMAP.iter().flat_map(|b| b.keys).copied().collect();
    for key in [
        egui::Key::PageUp,
        egui::Key::PageDown,
        egui::Key::ArrowLeft,
        egui::Key::ArrowRight,
        egui::Key::ArrowUp,
        egui::Key::ArrowDown,
    ] {
        assert!(handled.contains(&key), "{key:?} is not in the keymap");
    }
}

/// The app reads keys only through the keymap: no other file of the app or the panels asks
/// egui whether a key was pressed (a text field's Enter aside), so no key acts unlisted.
#[test]
fn no_key_is_handled_outside_the_keymap() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    // Files that may ask for a key, and why.
    let allowed = [
        ("ui/help.rs", "the keymap itself"),
        ("ui/bookmarks.rs", "Enter ends a bookmark's rename"),
    ];
    let mut files = Vec::new();
    let mut dirs = vec![root.join("app"), root.join("ui")];
    while let Some(dir) = dirs.pop() {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                dirs.push(path);
            } else {
                files.push(path);
            }
        }
    }
    assert!(
        files.len() > 20,
        "expected the app's and the panels' files: {files:?}"
    );
    let mut found = Vec::new();
    for path in files {
        let name = path
            .strip_prefix(&root)
            .unwrap()
            .to_string_lossy()
            .replace('\\', "/");
        if allowed.iter().any(|(f, _)| *f == name) {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            if code.contains("key_pressed") || code.contains("key_down") {
                found.push(format!("src/{name}:{}: {line}", n + 1));
            }
        }
    }
    assert!(
        found.is_empty(),
        "keys read outside the keymap:\n{}",
        found.join("\n")
    );
}
