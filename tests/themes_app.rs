//! The themes as a user meets them: chosen by a link (`theme=`), by `set()`, kept in the saved
//! settings, on the command line (`figure --theme`, `snapshot --theme`); the pictures and the
//! figures drawn in the theme's colours; and each trajectory carrying its number where it is
//! drawn, so that none is told by colour alone.

#![allow(clippy::unwrap_used)] // tests may unwrap

mod common;

use common::cli::{json, refused, scratch_dir};
use egui_kittest::Harness;
use gyrorotor::app::link::{LinkState, parse_query, to_query};
use gyrorotor::app::script::{ScriptState, SetCommand, SetTarget};
use gyrorotor::app::{GyrorotorApp, Settings, settings_from_storage};
use gyrorotor::plots::{Item, Theme, phase_plane};
use gyrorotor::sim::{Intent, Sim};

fn paused_app(settings: Settings) -> Harness<'static, GyrorotorApp> {
    let mut app = GyrorotorApp::from_settings(settings, None);
    app.push_intent(Intent::SetRunning(false));
    let mut h = Harness::builder()
        .with_size([1280.0, 800.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app);
    h.run_steps(2);
    h
}

#[test]
fn a_link_carries_the_theme_and_warns_about_a_bad_one() {
    let base = Settings::default();
    for theme in Theme::ALL {
        let (state, warnings) = parse_query(&format!("theme={}", theme.name()), &base);
        assert!(warnings.is_empty(), "{:?}", warnings.lines());
        assert_eq!(state.settings.view.theme, theme);
        // Written back only where it is not the default.
        let query = to_query(&state);
        assert_eq!(
            query.contains(&format!("theme={}", theme.name())),
            theme != Theme::Dark,
            "{query}"
        );
        let (again, _) = parse_query(&query, &base);
        assert_eq!(again.settings.view.theme, theme);
    }
    let (state, warnings) = parse_query("theme=purple&omega2=12", &base);
    assert_eq!(state.settings.view.theme, Theme::Dark);
    assert_eq!(state.settings.params.omega2_rad_per_s(), 12.0);
    let lines = warnings.lines();
    assert_eq!(lines.len(), 1, "{lines:?}");
    assert!(
        lines[0].contains("theme=") && lines[0].contains("dark, light, projector"),
        "{lines:?}"
    );
}

#[test]
fn the_saved_settings_keep_the_theme_and_a_damaged_one_keeps_the_rest() {
    let mut settings = Settings::default();
    settings.view.theme = Theme::Projector;
    settings.view.phase_plane.unwrapped = true;
    let json_text = serde_json::to_string(&settings).unwrap();
    assert!(json_text.contains("\"theme\":\"projector\""), "{json_text}");
    let (read, warning) = settings_from_storage(Some(&json_text));
    assert_eq!(warning, None);
    assert_eq!(read, settings);
    let damaged = json_text.replace("\"projector\"", "\"sepia\"");
    let (read, warning) = settings_from_storage(Some(&damaged));
    assert_eq!(read.view.theme, Theme::Dark);
    assert!(read.view.phase_plane.unwrapped, "the rest is kept");
    assert!(warning.unwrap().contains("view.theme"));
}

fn set(h: &mut Harness<'static, GyrorotorApp>, value: serde_json::Value) -> Vec<String> {
    let (mut command, mut warnings) = SetCommand::parse(&value);
    let target = SetTarget::of_state(&ScriptState::of(h.state_mut(), 0, &[]));
    command.refuse_for(&target, &mut warnings);
    let mut lines = warnings.lines();
    lines.extend(h.state_mut().apply_script(&command, &lines));
    h.run_steps(2);
    lines
}

#[test]
fn set_changes_the_theme_and_state_reports_it() {
    let mut h = paused_app(Settings::default());
    assert_eq!(ScriptState::of(h.state_mut(), 0, &[]).theme, "dark");
    assert!(set(&mut h, serde_json::json!({"theme": "projector"})).is_empty());
    assert_eq!(h.state().view().theme, Theme::Projector);
    assert_eq!(ScriptState::of(h.state_mut(), 0, &[]).theme, "projector");
    // The visuals follow: a light panel with black text.
    let visuals = h.ctx.style_of(h.ctx.theme()).visuals.clone();
    assert_eq!(visuals.panel_fill, eframe::egui::Color32::WHITE);
    assert_eq!(visuals.text_color(), eframe::egui::Color32::BLACK);
    let refusals = set(&mut h, serde_json::json!({"theme": "neon"}));
    assert_eq!(refusals.len(), 1, "{refusals:?}");
    assert!(refusals[0].contains("theme"), "{refusals:?}");
    assert_eq!(
        h.state().view().theme,
        Theme::Projector,
        "a refusal changes nothing"
    );
    // set(state()) restores the theme too.
    assert!(set(&mut h, serde_json::json!({"theme": "light"})).is_empty());
    assert!(!h.ctx.style_of(h.ctx.theme()).visuals.dark_mode);
    let link = ScriptState::of(h.state_mut(), 0, &[]).link;
    assert!(link.contains("theme=light"), "{link}");
}

#[test]
fn each_trajectory_carries_its_number_at_its_state_now() {
    let sim = Sim::new(
        gyrorotor::physics::Preset::FigureEight.params(),
        &Settings::default().initial_conditions,
    );
    let options = phase_plane::Options {
        trail_s: None,
        contours: true,
        unwrapped: false,
    };
    let items = phase_plane::trajectory_items(&sim, &options);
    let labels: Vec<(String, [f64; 2])> = items
        .iter()
        .filter_map(|i| match i {
            Item::Text { at, text, .. } => Some((text.trim().to_owned(), *at)),
            _ => None,
        })
        .collect();
    assert_eq!(labels.len(), sim.trajectories().len());
    for (k, (text, at)) in labels.iter().enumerate() {
        assert_eq!(text, &k.to_string());
        let now = sim.trajectories()[k].state();
        assert_eq!(at[1], now.dphi_rad_per_s);
    }
}

/// The share of a PNG's pixels brighter than mid-grey.
fn bright_share(path: &std::path::Path) -> f64 {
    let image = image::open(path).unwrap().to_rgb8();
    let bright = image
        .pixels()
        .filter(|p| u32::from(p[0]) + u32::from(p[1]) + u32::from(p[2]) > 3 * 160)
        .count();
    bright as f64 / f64::from(image.width() * image.height())
}

#[test]
fn snapshots_and_figures_follow_the_theme() {
    let dir = scratch_dir("themes");
    let png = |name: &str, args: &[&str]| {
        let out = dir.join(name);
        let mut all = vec!["snapshot", "--out", out.to_str().unwrap()];
        all.extend_from_slice(args);
        all.extend_from_slice(&["--width", "640", "--height", "400"]);
        json(&all);
        bright_share(&out)
    };
    let dark = png("dark.png", &[]);
    let projector = png("projector.png", &["--theme", "projector"]);
    assert!(dark < 0.2, "the dark app is dark: {dark}");
    assert!(projector > 0.6, "the projector's app is light: {projector}");
    let scene = png("scene.png", &["--view", "scene", "--theme", "light"]);
    assert!(scene > 0.5, "the light scene: {scene}");
    // The figure's canvas, text and line widths.
    let svg = |theme: Option<&str>| {
        let out = dir.join(format!("{}.svg", theme.unwrap_or("default")));
        let mut args = vec!["figure", "phase-plane", "--out", out.to_str().unwrap()];
        if let Some(t) = theme {
            args.extend_from_slice(&["--theme", t]);
        }
        json(&args);
        std::fs::read_to_string(out).unwrap()
    };
    let default = svg(None);
    let light = svg(Some("light"));
    assert_eq!(default, light, "the figures' default is the light theme");
    let first_fill = |s: &str| {
        let at = s.find("fill=\"").unwrap() + 6;
        s[at..at + 7].to_owned()
    };
    assert_eq!(first_fill(&light), "#FFFFFF");
    let dark = svg(Some("dark"));
    assert_eq!(first_fill(&dark), "#0A0A0A");
    let projector = svg(Some("projector"));
    assert_eq!(first_fill(&projector), "#FFFFFF");
    assert_ne!(projector, light, "the projector's curves are thicker");
    let err = refused(&[
        "figure",
        "phase-plane",
        "--out",
        "x.svg",
        "--theme",
        "sepia",
    ]);
    assert!(
        err.contains("--theme") && err.contains("dark, light, projector"),
        "{err}"
    );
    let err = refused(&["snapshot", "--out", "x.png", "--theme", "sepia"]);
    assert!(err.contains("--theme"), "{err}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_app_applies_each_theme_it_is_given() {
    for theme in Theme::ALL {
        let mut settings = Settings::default();
        settings.view.theme = theme;
        let h = paused_app(settings);
        let visuals = h.ctx.style_of(h.ctx.theme()).visuals.clone();
        assert_eq!(visuals.dark_mode, !theme.is_light(), "{theme:?}");
        let c = theme.colors();
        assert_eq!(
            visuals.extreme_bg_color,
            eframe::egui::Color32::from_rgb(c.background.0, c.background.1, c.background.2),
            "{theme:?}: the plots' background"
        );
    }
    // The link state keeps the theme it was given.
    let state = LinkState {
        settings: Settings::default(),
        running: true,
    };
    assert!(!to_query(&state).contains("theme"));
}
