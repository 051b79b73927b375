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
    // The built-in lecture is written by its name; a copy of it in full.
    assert_eq!(Lecture::paper().to_link_value(), "paper");
    let copy = Lecture {
        title: "The paper, a copy".to_owned(),
        ..Lecture::paper()
    };
    println!(
        "a copy of the built-in lecture's link value: {} bytes",
        copy.to_link_value().len()
    );
    assert!(copy.to_link_value().len() > 500);
    assert_eq!(
        Lecture::from_link_value(&copy.to_link_value()).unwrap(),
        copy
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

// Issue 20, item 6: lectures as lectures.

/// The rectangle of the button labelled `label` [points].
fn button_rect(h: &Harness<'_, GyrorotorApp>, label: &str) -> egui::Rect {
    h.get_by_label(label).rect()
}

#[test]
fn a_lecture_link_shows_its_bar_without_presentation_mode() {
    let (app, warnings) = GyrorotorApp::from_storage_and_query(None, "?lecture=paper");
    assert!(warnings.is_empty(), "{}", warnings.joined());
    let mut h = harness(app);
    settle(&mut h);
    assert!(!h.state().view().presentation, "not in presentation mode");
    assert!(h.state().lecture_active());
    // The title, the current caption, the position and the two steps.
    h.get_by_label("The paper in ten states");
    h.get_by_label_contains("Heavy pendulum: Slow support");
    h.get_by_label("1 / 10");
    for label in ["< previous", "next >"] {
        let r = button_rect(&h, label);
        assert!(
            r.width() >= 24.0 && r.height() >= 24.0,
            "{label}: a touch target of at least 24 × 24 points, got {:?}",
            r.size()
        );
    }
    h.get_by_label("next >").click();
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(1));
    h.get_by_label("2 / 10");
    h.get_by_label_contains("The potential family");

    // Larger in presentation mode.
    let small = button_rect(&h, "next >");
    h.key_press(egui::Key::P);
    h.run_steps(3);
    let large = button_rect(&h, "next >");
    assert!(
        large.height() > small.height() + 8.0,
        "presentation: {large:?}, plain: {small:?}"
    );

    // A lecture only restored from the saved settings is not being given: no bar.
    let (mut plain, _) = GyrorotorApp::from_storage_and_query(None, "");
    plain.restore_lecture(Some(&Lecture::paper().to_json()));
    let mut h = harness(plain);
    h.run_steps(3);
    assert!(!h.state().lecture_active());
    assert!(h.query_by_label("next >").is_none(), "no bar");
}

#[test]
fn the_clicker_keys_step_and_the_arrows_yield_to_a_focused_widget() {
    let (app, _) = GyrorotorApp::from_storage_and_query(None, "?lecture=paper");
    let mut h = harness(app);
    settle(&mut h);
    fn press(h: &mut Harness<'_, GyrorotorApp>, key: egui::Key) -> Option<usize> {
        h.key_press(key);
        settle(h);
        h.state().current_bookmark()
    }
    assert_eq!(press(&mut h, egui::Key::PageDown), Some(1));
    assert_eq!(press(&mut h, egui::Key::ArrowRight), Some(2));
    assert_eq!(press(&mut h, egui::Key::ArrowDown), Some(3));
    assert_eq!(press(&mut h, egui::Key::ArrowUp), Some(2));
    // A control with keyboard focus keeps the arrows (egui moves the focus with them).
    h.get_by_label("next >").focus();
    h.run_steps(2);
    assert!(
        h.ctx.memory(|m| m.focused()).is_some(),
        "a widget has focus"
    );
    assert_eq!(
        press(&mut h, egui::Key::ArrowRight),
        Some(2),
        "the arrow is the widget's"
    );
    assert_eq!(press(&mut h, egui::Key::ArrowLeft), Some(2));
    // PageDown / PageUp step whatever has focus, and B blanks.
    assert_eq!(press(&mut h, egui::Key::PageDown), Some(3));
    assert_eq!(press(&mut h, egui::Key::PageUp), Some(2));
    h.key_press(egui::Key::B);
    h.run_steps(2);
    assert_eq!(h.state().blank(), Some(gyrorotor::app::Blank::Theme));
    h.key_press(egui::Key::B);
    h.run_steps(2);
    assert_eq!(h.state().blank(), None);
    // Escape gives the focus up; the arrows step again.
    h.key_press(egui::Key::Escape);
    h.run_steps(2);
    assert!(h.ctx.memory(|m| m.focused()).is_none());
    assert_eq!(press(&mut h, egui::Key::ArrowRight), Some(3));
}

/// A harness with the real renderer (the blank screen's pixels are read back).
fn rendered_harness(app: GyrorotorApp) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size([640.0, 400.0])
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = app;
            app.attach(cc);
            app
        })
}

/// How many pixels of the picture are not `rgb`.
fn pixels_unlike(h: &mut Harness<'_, GyrorotorApp>, rgb: [u8; 3]) -> (usize, usize) {
    let image = h.render().unwrap();
    let total = (image.width() * image.height()) as usize;
    let unlike = image.pixels().filter(|p| p.0[..3] != rgb).count();
    (unlike, total)
}

#[test]
fn b_or_period_blanks_the_views_and_the_same_key_brings_them_back() {
    let (app, _) = GyrorotorApp::from_storage_and_query(None, "?lecture=paper");
    let mut h = rendered_harness(app);
    settle(&mut h);
    let (unlike, total) = pixels_unlike(&mut h, [0, 0, 0]);
    assert!(
        unlike > total / 2,
        "the app shows: {unlike} of {total} not black"
    );
    for key in [egui::Key::B, egui::Key::Period] {
        h.key_press(key);
        h.run_steps(2);
        assert_eq!(
            h.state().blank(),
            Some(gyrorotor::app::Blank::Theme),
            "{key:?}"
        );
        // Black (the dark theme's), and nothing of the app to read or click.
        assert_eq!(pixels_unlike(&mut h, [0, 0, 0]).0, 0, "{key:?}: all black");
        assert!(h.query_by_label("next >").is_none());
        assert!(h.query_by_label("Pause").is_none());
        // The clicker still steps behind the blank screen.
        h.key_press(key);
        h.run_steps(2);
        assert_eq!(h.state().blank(), None, "{key:?} brings the views back");
        h.get_by_label("next >");
    }
    // W (or ,) blanks white, as slide software does; B over it turns it black.
    h.key_press(egui::Key::W);
    h.run_steps(2);
    assert_eq!(pixels_unlike(&mut h, [255, 255, 255]).0, 0, "all white");
    h.key_press(egui::Key::B);
    h.run_steps(2);
    assert_eq!(h.state().blank(), Some(gyrorotor::app::Blank::Theme));
    h.key_press(egui::Key::Period);
    h.run_steps(2);
    assert_eq!(h.state().blank(), None);
    // A click on the blank screen brings the views back too (a tap on a tablet).
    h.key_press(egui::Key::Comma);
    h.run_steps(2);
    assert_eq!(h.state().blank(), Some(gyrorotor::app::Blank::White));
    let at = egui::pos2(320.0, 200.0);
    h.hover_at(at);
    h.run_steps(1);
    h.drag_at(at);
    h.run_steps(1);
    h.drop_at(at);
    h.run_steps(2);
    assert_eq!(h.state().blank(), None);
}

#[test]
fn present_1_opens_the_link_in_presentation_mode() {
    for query in ["?lecture=paper&present=1", "?present=1"] {
        let (app, warnings) = GyrorotorApp::from_storage_and_query(None, query);
        assert!(warnings.is_empty(), "{query}: {}", warnings.joined());
        let mut h = harness(app);
        settle(&mut h);
        assert!(h.state().view().presentation, "{query}");
    }
    // The lecture's bar, larger, in presentation mode.
    let (app, _) = GyrorotorApp::from_storage_and_query(None, "?lecture=paper&present=1");
    let mut h = harness(app);
    settle(&mut h);
    let r = button_rect(&h, "next >");
    assert!(r.height() >= 40.0, "{r:?}");
    h.get_by_label_contains("Heavy pendulum: Slow support");
    let (_, warnings) = GyrorotorApp::from_storage_and_query(None, "?present=maybe");
    assert!(
        warnings.joined().contains("present=maybe ignored"),
        "{}",
        warnings.joined()
    );
}

/// A lecture of `n` bookmarks whose states do not compress (many trajectories at full
/// precision each): its link value is long.
fn long_lecture(n: usize) -> Lecture {
    let mut state = link::parse_query("", &Settings::default()).0;
    let mut bookmarks = Vec::new();
    for k in 0..n {
        state.settings.initial_conditions = (0..20)
            .map(|j| {
                let x = ((k * 20 + j) as f64 * 0.618_033_988_749_895).fract();
                State::new(3.0 * x - 1.5 + 1e-9 * k as f64, 7.0 * x.sqrt() - 3.3)
            })
            .collect();
        bookmarks.push(Bookmark::of(
            &format!("state {}", k + 1),
            &format!("caption {k}: twenty trajectories at full precision"),
            &state,
        ));
    }
    Lecture {
        title: "A long lecture".to_owned(),
        bookmarks,
    }
}

#[test]
fn a_lecture_rides_in_the_fragment_and_the_address_reads_back_to_the_same_place() {
    let lecture = long_lecture(20);
    let value = lecture.to_link_value();
    assert!(
        value.len() > 8 * 1024,
        "a lecture too long for nginx's request line: {} bytes",
        value.len()
    );
    let (app, warnings) =
        GyrorotorApp::from_storage_and_address(None, "", &format!("#lecture={value}"));
    assert!(warnings.is_empty(), "{}", warnings.joined());
    let mut h = harness(app);
    settle(&mut h);
    assert_eq!(h.state().lecture(), &lecture);
    h.key_press(egui::Key::PageDown);
    h.key_press(egui::Key::PageDown);
    settle(&mut h);
    assert_eq!(h.state().current_bookmark(), Some(2));
    let (query, fragment) = h.state_mut().address();
    // What a server receives stays short; the lecture is in the fragment.
    assert!(query.len() < 8 * 1024, "query of {} bytes", query.len());
    assert!(!query.contains("lecture="), "{query}");
    assert_eq!(fragment, format!("lecture={value}&bookmark=3"));
    // Reloaded: the same lecture, at the same bookmark, in the same state.
    let before = h.state().link_state();
    let (back, warnings) = GyrorotorApp::from_storage_and_address(None, &query, &fragment);
    assert!(warnings.is_empty(), "{}", warnings.joined());
    assert_eq!(back.lecture(), &lecture);
    assert_eq!(back.current_bookmark(), Some(2));
    assert!(back.lecture_active());
    assert_eq!(back.link_state(), before);
    // A state changed within a bookmark is kept on reload (the link's state wins there).
    h.state_mut()
        .push_intent(gyrorotor::sim::Intent::SetRunning(false));
    h.run_steps(2);
    let (query, fragment) = h.state_mut().address();
    assert!(query.contains("paused=1"), "{query}");
    let (back, _) = GyrorotorApp::from_storage_and_address(None, &query, &fragment);
    assert!(!back.sim().is_running());
    assert_eq!(back.current_bookmark(), Some(2));
    // The built-in lecture is written by its name.
    let (mut paper, _) = GyrorotorApp::from_storage_and_query(None, "?lecture=paper");
    assert_eq!(paper.address().1, "lecture=paper&bookmark=1");
    // `bookmark=N` alone opens bookmark N; beyond the lecture it is ignored with a warning.
    let (third, warnings) =
        GyrorotorApp::from_storage_and_address(None, "", "#lecture=paper&bookmark=3");
    assert!(warnings.is_empty(), "{}", warnings.joined());
    assert_eq!(third.current_bookmark(), Some(2));
    let (_, warnings) =
        GyrorotorApp::from_storage_and_address(None, "", "#lecture=paper&bookmark=11");
    assert!(
        warnings
            .joined()
            .contains("bookmark=11 ignored: allowed: 1 to 10"),
        "{}",
        warnings.joined()
    );
    // Without a lecture the address has no fragment.
    let (mut none, _) = GyrorotorApp::from_storage_and_query(None, "?omega2=30");
    assert_eq!(none.address(), ("omega2=30".to_owned(), String::new()));
}
