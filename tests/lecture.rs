//! Lecture bookmarks (issue 11): the built-in lecture, lecture files and links read back to
//! identical states, PageDown/PageUp stepping through them with the parameters morphing and
//! arriving exactly, and files that cannot be read changing nothing.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use gyrorotor::app::lecture::{Bookmark, Lecture, MAX_BOOKMARKS};
use gyrorotor::app::{GyrorotorApp, MORPH_S, Settings, link};
use gyrorotor::physics::{ParamField, Preset, State};
use gyrorotor::ui::layout::{NamedLayout, ViewKind};

fn harness(app: GyrorotorApp) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app)
}

/// Frames enough for a morph to finish.
fn settle(h: &mut Harness<'_, GyrorotorApp>) {
    h.run_steps((MORPH_S * 60.0) as usize + 6);
    assert!(!h.state().is_morphing());
}

#[test]
fn the_built_in_lecture_has_ten_states_each_read_without_a_warning() {
    let paper = Lecture::paper();
    assert_eq!(paper.title, "The paper in ten states");
    assert_eq!(paper.bookmarks.len(), 10);
    for b in &paper.bookmarks {
        let (_, warnings) = b.link_state(&Settings::default());
        assert!(warnings.is_empty(), "{}: {}", b.name, warnings.joined());
        assert!(!b.caption.is_empty(), "{} has a caption", b.name);
    }
    // The states tell the paper's story: the heavy pendulum first, the double eight later.
    let params = |i: usize| {
        paper.bookmarks[i]
            .link_state(&Settings::default())
            .0
            .settings
            .params
    };
    assert_eq!(params(0), Preset::HeavyPendulum.params());
    assert_eq!(params(7), Preset::DoubleFigureEight.params());
    let view = paper.bookmarks[1]
        .link_state(&Settings::default())
        .0
        .settings
        .view;
    assert_eq!(
        view.potential.overlay,
        Some(ParamField::E),
        "the potential family over e"
    );
    assert!(view.layout.contains(ViewKind::Potential));
}

fn custom_lecture() -> Lecture {
    let mut state = link::parse_query("", &Settings::default()).0;
    let mut bookmarks = Vec::new();
    for (k, omega2) in [12.5, 33.0, 47.123456789].into_iter().enumerate() {
        state.settings.params = state
            .settings
            .params
            .with(ParamField::Omega2, omega2)
            .unwrap();
        state.settings.initial_conditions = vec![State::new(0.1 * k as f64 + 1e-13, -0.7)];
        state.settings.view.layout = NamedLayout::ALL[k].layout();
        bookmarks.push(Bookmark::of(
            &format!("state {k}"),
            "a caption, with \"quotes\"",
            &state,
        ));
    }
    Lecture {
        title: "Ünïcode & symbols: ω2, λ".to_owned(),
        bookmarks,
    }
}

#[test]
fn a_lecture_reads_back_identically_from_its_file_and_from_its_link() {
    for lecture in [custom_lecture(), Lecture::paper()] {
        let back = Lecture::from_json(&lecture.to_json()).unwrap();
        assert_eq!(back, lecture);
        let value = lecture.to_link_value();
        assert!(
            value
                .bytes()
                .all(|b| b.is_ascii_alphanumeric() || b == b'-' || b == b'_'),
            "URL-safe as it is"
        );
        assert_eq!(Lecture::from_link_value(&value).unwrap(), lecture);
        // And the states they hold are identical, to the last digit.
        for (a, b) in back.bookmarks.iter().zip(&lecture.bookmarks) {
            assert_eq!(
                a.link_state(&Settings::default()).0,
                b.link_state(&Settings::default()).0
            );
        }
    }
    println!(
        "the built-in lecture's link value: {} bytes",
        Lecture::paper().to_link_value().len()
    );
    assert_eq!(Lecture::from_link_value("paper").unwrap(), Lecture::paper());
}

#[test]
fn a_lecture_file_that_cannot_be_read_says_why() {
    for (text, says) in [
        ("not json", "not a gyrorotor lecture file"),
        (
            r#"{"format": "other", "version": 1, "bookmarks": []}"#,
            "format \"other\"",
        ),
        (
            r#"{"format": "gyrorotor-lecture", "version": 7, "bookmarks": []}"#,
            "version 7 is not supported",
        ),
        (
            r#"{"format": "gyrorotor-lecture", "version": 1}"#,
            "missing field",
        ),
    ] {
        let why = Lecture::from_json(text).unwrap_err();
        assert!(why.contains(says), "{text}: {why}");
    }
    let many = Lecture {
        title: String::new(),
        bookmarks: vec![Lecture::paper().bookmarks[0].clone(); MAX_BOOKMARKS + 1],
    };
    assert!(
        Lecture::from_json(&many.to_json())
            .unwrap_err()
            .contains("at most")
    );
    for value in ["%%%", "AAAA", ""] {
        assert!(Lecture::from_link_value(value).is_err(), "{value}");
    }
}

#[test]
fn a_lecture_link_opens_its_first_state_and_page_down_steps_with_a_morph() {
    let lecture = custom_lecture();
    let query = format!("?lecture={}", lecture.to_link_value());
    let (app, warnings) = GyrorotorApp::from_storage_and_query(None, &query);
    assert!(warnings.is_empty(), "{}", warnings.joined());
    let mut h = harness(app);
    settle(&mut h);
    assert_eq!(h.state().lecture(), &lecture);
    assert_eq!(h.state().current_bookmark(), Some(0));
    let target = |i: usize| {
        lecture.bookmarks[i]
            .link_state(&Settings::default())
            .0
            .settings
    };
    assert_eq!(
        h.state().sim().params(),
        &target(0).params,
        "arrived exactly"
    );
    assert_eq!(
        h.state().sim().initial_conditions(),
        target(0).initial_conditions
    );

    // PageDown: the next state; ω2 moves through the values between, then arrives exactly.
    let from = h.state().sim().params().omega2_rad_per_s();
    h.key_press(egui::Key::PageDown);
    let mut seen = Vec::new();
    for _ in 0..((MORPH_S * 60.0) as usize + 6) {
        h.run_steps(1);
        seen.push(h.state().sim().params().omega2_rad_per_s());
    }
    let to = target(1).params.omega2_rad_per_s();
    assert_eq!(h.state().current_bookmark(), Some(1));
    assert_eq!(h.state().sim().params(), &target(1).params);
    assert_eq!(
        h.state().sim().params().omega2_rad_per_s().to_bits(),
        to.to_bits()
    );
    let between = seen
        .iter()
        .filter(|&&w| w > from.min(to) + 0.1 && w < from.max(to) - 0.1)
        .count();
    assert!(between >= 10, "a smooth change, not a jump: {seen:?}");
    assert!(
        seen.windows(2).all(|w| w[1] >= w[0]),
        "monotone from {from} to {to}: {seen:?}"
    );
    assert_eq!(h.state().view().layout, target(1).view.layout);

    // The arrow keys too; PageUp goes back; past the ends it stays.
    h.key_press(egui::Key::ArrowRight);
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(2));
    h.key_press(egui::Key::PageDown);
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(2), "the last one stays");
    h.key_press(egui::Key::PageUp);
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(1));
    assert_eq!(h.state().sim().params(), &target(1).params);
}

#[test]
fn a_saved_bookmark_restores_the_state_and_the_lecture_survives_a_restart() {
    let (app, _) = GyrorotorApp::from_storage_and_query(None, "?omega2=21.75&ic=0.25,0.5");
    let mut h = harness(app);
    h.run_steps(2);
    h.state_mut()
        .set_layout(NamedLayout::Lecture.layout().toggled(ViewKind::Bookmarks));
    h.run_steps(2);
    h.get_by_label("save current state").click();
    h.run_steps(2);
    assert_eq!(h.state().lecture().bookmarks.len(), 1);
    let saved = h.state().link_state();
    // Change everything, then open the bookmark again.
    h.state_mut().push_intent(gyrorotor::sim::Intent::SetParams(
        Preset::TiltedEight.params(),
    ));
    h.state_mut().push_intent(gyrorotor::sim::Intent::Clear);
    h.run_steps(2);
    h.state_mut().go_to_bookmark(0);
    settle(&mut h);
    assert_eq!(h.state().sim().params(), &saved.settings.params);
    assert_eq!(
        h.state().sim().initial_conditions(),
        saved.settings.initial_conditions
    );

    // A restart: the lecture as saved, read back.
    let json = h.state().lecture().to_json();
    let (mut restarted, _) = GyrorotorApp::from_storage_and_query(None, "");
    restarted.restore_lecture(Some(&json));
    assert_eq!(restarted.lecture(), h.state().lecture());
    // A damaged saved lecture is dropped with a notice; the settings stay.
    let (mut damaged, _) = GyrorotorApp::from_storage_and_query(None, "?omega2=21.75");
    damaged.restore_lecture(Some("{\"format\": \"gyrorotor-lecture\", \"ver"));
    assert!(damaged.lecture().bookmarks.is_empty());
    assert!(
        damaged
            .notice()
            .unwrap()
            .contains("saved lecture could not be read")
    );
    assert_eq!(damaged.sim().params().omega2_rad_per_s(), 21.75);
}

#[test]
fn presentation_mode_shows_the_caption_and_arrows_that_step() {
    let (app, _) = GyrorotorApp::from_storage_and_query(None, "?lecture=paper&presentation=1");
    let mut h = harness(app);
    settle(&mut h);
    // The bookmarks' view options apply, but the presentation mode is the lecturer's.
    assert!(h.state().view().presentation);
    h.get_by_label_contains("Heavy pendulum: Slow support");
    h.get_by_label("next >").click();
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(1));
    h.get_by_label_contains("The potential family");
    h.get_by_label("< previous").click();
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(0));
    assert_eq!(h.state().sim().params(), &Preset::HeavyPendulum.params());
}

#[test]
fn a_lecture_link_with_state_keys_says_the_lecture_won() {
    let (app, warnings) = GyrorotorApp::from_storage_and_query(
        None,
        "?lecture=paper&preset=double-figure-eight&paused=1",
    );
    let paper = Lecture::paper();
    assert_eq!(
        warnings.lines(),
        vec![format!(
            "preset=double-figure-eight, paused=1 ignored: the lecture opens at its first \
             bookmark (\"{}\"), which sets the whole state",
            paper.bookmarks[0].name
        )]
    );
    assert!(app.notice().unwrap().contains("preset=double-figure-eight"));
    let mut h = harness(app);
    settle(&mut h);
    let first = paper.bookmarks[0]
        .link_state(&Settings::default())
        .0
        .settings;
    assert_eq!(h.state().sim().params(), &first.params, "the lecture won");
    // Alone, neither warns; an unknown key is warned about once, as an unknown key.
    let (_, warnings) = GyrorotorApp::from_storage_and_query(None, "?lecture=paper&fbclid=x");
    assert_eq!(warnings.len(), 1, "{}", warnings.joined());
    assert!(warnings.joined().contains("unknown key"));
}
