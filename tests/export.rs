//! The app's exports (issue 11): the Export menu and the views' export buttons save PNG, SVG,
//! CSV and lecture files of the live state where the front end puts files (here a directory),
//! the script API gets the same files back, PNGs are drawn finer at each scale (not
//! upscaled), and lecture files open from a drop or a picker — or say why not and change
//! nothing.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)
#![allow(clippy::disallowed_types)] // native-only tests: std::time::Instant bounds a wait here

mod common;

use std::path::{Path, PathBuf};
use std::sync::Arc;

use base64::Engine as _;
use common::cli::{dir_entries, scratch_dir};
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use gyrorotor::app::export::{DirectoryStore, ExportedFile};
use gyrorotor::app::lecture::Lecture;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::figure::{EQUILIBRIA_HEADER, TRAJECTORIES_HEADER};
use gyrorotor::physics::{Coefficients, Preset, State};
use gyrorotor::ui::export::{ExportFormat, ExportRequest, ExportTarget};
use gyrorotor::ui::layout::{NamedLayout, ViewKind};

fn harness(settings: Settings, store: Option<&Path>) -> Harness<'static, GyrorotorApp> {
    let store = store.map(Path::to_path_buf);
    Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| {
            let mut app = GyrorotorApp::from_settings(settings, None);
            if let Some(dir) = store {
                app.set_file_store(Box::new(DirectoryStore(dir)));
            }
            app
        })
}

/// The figure-eight preset with its showcase trajectories, run a little.
fn running_app(store: Option<&Path>) -> Harness<'static, GyrorotorApp> {
    let mut h = harness(Settings::showcase(Preset::FigureEight.params()), store);
    h.run_steps(30);
    h
}

/// Asks for `request` as a script does and runs frames until its file is back.
fn script_export(
    h: &mut Harness<'_, GyrorotorApp>,
    request: ExportRequest,
) -> Result<ExportedFile, String> {
    let id = h.state_mut().export_for_script(request);
    // A PNG is read back over frames, as the GPU finishes it: on a software rasterizer
    // shared with other tests that may take many (quick) frames, so the bound is a minute,
    // not a count of frames.
    let started = std::time::Instant::now();
    while started.elapsed() < std::time::Duration::from_secs(60) {
        h.run_steps(1);
        let done = h.state_mut().take_script_exports();
        if let Some((k, file)) = done.into_iter().next() {
            assert_eq!(k, id);
            return file;
        }
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    panic!("the export of {request:?} never finished");
}

fn request(target: ExportTarget, format: ExportFormat) -> ExportRequest {
    ExportRequest { target, format }
}

fn png_rgba(bytes: &[u8]) -> (u32, u32, Vec<u8>) {
    use image::ImageDecoder as _;
    let d = image::codecs::png::PngDecoder::new(std::io::Cursor::new(bytes)).unwrap();
    let (w, h) = d.dimensions();
    let mut buf = vec![0u8; d.total_bytes() as usize];
    assert_eq!(d.color_type(), image::ColorType::Rgba8);
    d.read_image(&mut buf).unwrap();
    (w, h, buf)
}

/// How many distinct colours a picture has (a blank one has one).
fn colours(rgba: &[u8]) -> usize {
    let mut seen = std::collections::HashSet::new();
    for p in rgba.chunks(4) {
        seen.insert([p[0], p[1], p[2]]);
    }
    seen.len()
}

#[test]
fn a_view_s_svg_is_the_live_state_s_figure_at_the_view_s_size() {
    let mut h = running_app(None);
    let (w, hgt) = {
        let (_, rect) = h
            .state()
            .shown_views()
            .iter()
            .find(|(k, _)| *k == ViewKind::PhasePlane)
            .copied()
            .unwrap();
        (rect.width().round(), rect.height().round())
    };
    let file = script_export(
        &mut h,
        request(ExportTarget::View(ViewKind::PhasePlane), ExportFormat::Svg),
    )
    .unwrap();
    assert_eq!(file.name, "gyrorotor-figure-eight-phase.svg");
    assert_eq!(file.mime, "image/svg+xml");
    let text = file.script_value();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let root = doc.root_element();
    assert_eq!(root.attribute("width").unwrap().parse::<f32>().unwrap(), w);
    assert_eq!(
        root.attribute("height").unwrap().parse::<f32>().unwrap(),
        hgt
    );
    let all: String = doc
        .descendants()
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join(" ");
    for needle in ["φ [rad]", "ω2 = 40", "k_g"] {
        assert!(all.contains(needle), "{needle} in the SVG's text");
    }
    // The 3D view has no vector figure: refused with the reason.
    let refused = ExportRequest::parse("scene", "svg", &serde_json::Value::Null).unwrap_err();
    assert!(refused.contains("no vector figure"), "{refused}");
}

#[test]
fn the_csv_holds_every_kept_sample_of_the_live_trajectories_with_its_energy() {
    let mut h = running_app(None);
    h.state_mut()
        .push_intent(gyrorotor::sim::Intent::SetRunning(false));
    h.run_steps(1);
    let all = script_export(
        &mut h,
        request(
            ExportTarget::View(ViewKind::PhasePlane),
            ExportFormat::Csv {
                data: gyrorotor::figure::DataKind::Trajectories,
                selected_only: false,
            },
        ),
    )
    .unwrap();
    let text = all.script_value();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(TRAJECTORIES_HEADER));
    let sim = h.state().sim();
    let kept: usize = sim.trajectories().iter().map(|t| t.history().len()).sum();
    assert!(kept > 10, "the trajectories ran ({kept} samples)");
    let c = Coefficients::from_params(sim.params());
    let mut rows = 0;
    for line in lines {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        let e = c.energy(State::new(v[2], v[3]));
        assert!((v[4] - e).abs() <= 1e-12 * e.abs().max(1.0), "{line}");
        rows += 1;
    }
    assert_eq!(rows, kept);
    // The selected one alone, and the equilibria.
    let selected = sim.selected().unwrap();
    let one = script_export(
        &mut h,
        request(
            ExportTarget::View(ViewKind::PhasePlane),
            ExportFormat::Csv {
                data: gyrorotor::figure::DataKind::Trajectories,
                selected_only: true,
            },
        ),
    )
    .unwrap();
    assert_eq!(
        one.name,
        format!("gyrorotor-figure-eight-trajectory-{selected}.csv")
    );
    let one_text = one.script_value();
    assert_eq!(
        one_text.lines().count() - 1,
        h.state().sim().trajectories()[selected].history().len()
    );
    assert!(
        one_text
            .lines()
            .skip(1)
            .all(|l| l.starts_with(&format!("{selected},")))
    );
    let eq = script_export(
        &mut h,
        request(
            ExportTarget::View(ViewKind::Potential),
            ExportFormat::Csv {
                data: gyrorotor::figure::DataKind::Equilibria,
                selected_only: false,
            },
        ),
    )
    .unwrap();
    let eq_text = eq.script_value();
    assert_eq!(eq_text.lines().next(), Some(EQUILIBRIA_HEADER));
    assert_eq!(
        eq_text.lines().count() - 1,
        h.state().sim().portrait().equilibria.len()
    );
}

#[test]
fn a_png_is_drawn_finer_at_each_scale_not_upscaled() {
    let mut h = running_app(None);
    let target = ExportTarget::View(ViewKind::PhasePlane);
    let one = script_export(&mut h, request(target, ExportFormat::Png { scale: 1 })).unwrap();
    let two = script_export(&mut h, request(target, ExportFormat::Png { scale: 2 })).unwrap();
    assert_eq!(one.name, "gyrorotor-figure-eight-phase.png");
    assert_eq!(two.name, "gyrorotor-figure-eight-phase@2x.png");
    let (w1, h1, p1) = png_rgba(&one.bytes);
    let (w2, h2, p2) = png_rgba(&two.bytes);
    assert_eq!((w2, h2), (2 * w1, 2 * h1));
    let rect = h
        .state()
        .shown_views()
        .iter()
        .find(|(k, _)| *k == ViewKind::PhasePlane)
        .map(|(_, r)| *r)
        .unwrap();
    assert_eq!(w1, rect.width().round() as u32);
    assert!(colours(&p1) > 20, "the 1× picture shows the view");
    // Drawn finer: the 2× picture has anti-aliased detail a 2× upscale of the 1× one lacks —
    // it differs from that upscale in many pixels.
    let mut differ = 0;
    for y in 0..h2 {
        for x in 0..w2 {
            let a = &p2[((y * w2 + x) * 4) as usize..][..3];
            let b = &p1[(((y / 2) * w1 + x / 2) * 4) as usize..][..3];
            if a.iter().zip(b).any(|(u, v)| u.abs_diff(*v) > 24) {
                differ += 1;
            }
        }
    }
    assert!(
        differ > (w2 * h2 / 200) as usize,
        "{differ} pixels differ from an upscale"
    );
    // The whole window, with its chrome, at the window's size.
    let window = script_export(
        &mut h,
        request(ExportTarget::Window, ExportFormat::Png { scale: 1 }),
    )
    .unwrap();
    let (ww, wh, _) = png_rgba(&window.bytes);
    assert_eq!((ww, wh), (1600, 1000));
    // A script gets the PNG as base64 of the same bytes.
    let decoded = base64::engine::general_purpose::STANDARD
        .decode(one.script_value())
        .unwrap();
    assert_eq!(decoded, one.bytes);
}

#[test]
fn the_export_menu_saves_through_the_store_and_says_where() {
    let dir = scratch_dir("export-menu");
    let mut h = running_app(Some(&dir));
    h.get_by_label("Export").click();
    h.run_steps(2);
    h.get_by_label("equilibria (CSV)").click();
    h.run_steps(3);
    let name = "gyrorotor-figure-eight-equilibria.csv";
    assert_eq!(dir_entries(&dir), [name]);
    let text = std::fs::read_to_string(dir.join(name)).unwrap();
    assert!(text.starts_with(EQUILIBRIA_HEADER));
    let notice = h.state().notice().unwrap().to_owned();
    assert!(
        notice.contains(&dir.join(name).display().to_string()),
        "{notice}"
    );
    // A view's own export button, in its tab bar: the potential as SVG.
    let buttons = h.query_all_by_label("export").count();
    assert!(buttons >= 2, "a button per tab bar ({buttons})");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_file_that_cannot_be_written_leaves_nothing_and_says_why() {
    let dir = scratch_dir("export-fail");
    let missing: PathBuf = dir.join("no-such-directory");
    let mut h = running_app(Some(&missing));
    h.state_mut().export(request(
        ExportTarget::View(ViewKind::PhasePlane),
        ExportFormat::Svg,
    ));
    h.run_steps(2);
    let notice = h.state().notice().unwrap().to_owned();
    assert!(
        notice.starts_with("Could not save gyrorotor-figure-eight-phase.svg"),
        "{notice}"
    );
    assert!(notice.contains("Nothing was written"), "{notice}");
    assert!(dir_entries(&dir).is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A file dropped on the window, as egui reports one.
#[derive(Debug)]
struct Dropped(PathBuf);

impl egui::DroppedFile for Dropped {
    fn path(&self) -> &Path {
        &self.0
    }

    fn bytes(&self) -> Result<Vec<u8>, String> {
        std::fs::read(&self.0).map_err(|e| e.to_string())
    }
}

#[test]
fn a_lecture_file_round_trips_through_export_and_a_drop() {
    let dir = scratch_dir("export-lecture");
    let mut h = running_app(Some(&dir));
    h.state_mut().set_lecture(Lecture::paper(), false);
    h.state_mut()
        .export(request(ExportTarget::Lecture, ExportFormat::LectureJson));
    h.run_steps(2);
    let name = "gyrorotor-lecture-the-paper-in-ten-states.json";
    assert_eq!(dir_entries(&dir), [name]);
    let saved = Lecture::from_json(&std::fs::read_to_string(dir.join(name)).unwrap()).unwrap();
    assert_eq!(saved, Lecture::paper());

    // Dropped onto a window with no bookmarks, it opens.
    let mut fresh = running_app(None);
    assert!(fresh.state().lecture().bookmarks.is_empty());
    fresh
        .input_mut()
        .dropped_files
        .push(Arc::new(Dropped(dir.join(name))));
    fresh.run_steps(2);
    assert_eq!(*fresh.state().lecture(), Lecture::paper());
    assert!(fresh.state().notice().unwrap().contains("10 bookmarks"));

    // A file that is not a lecture says why and changes nothing.
    let bad = dir.join("notes.json");
    std::fs::write(
        &bad,
        "{\"format\": \"something else\", \"version\": 1, \"bookmarks\": []}",
    )
    .unwrap();
    fresh.input_mut().dropped_files.push(Arc::new(Dropped(bad)));
    fresh.run_steps(2);
    assert_eq!(*fresh.state().lecture(), Lecture::paper());
    let notice = fresh.state().notice().unwrap().to_owned();
    assert!(notice.starts_with("Could not open notes.json"), "{notice}");
    assert!(notice.contains("Nothing was changed"), "{notice}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_script_api_reads_its_arguments_and_refuses_bad_ones() {
    let null = serde_json::Value::Null;
    let ok = ExportRequest::parse("phase_plane", "png", &serde_json::json!({"scale": 4})).unwrap();
    assert_eq!(ok.format, ExportFormat::Png { scale: 4 });
    assert_eq!(
        ExportRequest::parse("app", "png", &null).unwrap().target,
        ExportTarget::Window
    );
    assert_eq!(
        ExportRequest::parse("time_series", "csv", &null)
            .unwrap()
            .format,
        ExportFormat::Csv {
            data: gyrorotor::figure::DataKind::Trajectories,
            selected_only: false
        }
    );
    for (view, format, options, why) in [
        ("nowhere", "svg", null.clone(), "unknown view"),
        ("phase_plane", "gif", null.clone(), "unknown format"),
        (
            "phase_plane",
            "png",
            serde_json::json!({"scale": 0}),
            "allowed range is [1, 8]",
        ),
        (
            "phase_plane",
            "png",
            serde_json::json!({"scale": 9}),
            "allowed range is [1, 8]",
        ),
        (
            "phase_plane",
            "png",
            serde_json::json!({"scale": 1.5}),
            "whole number",
        ),
        ("atlas", "svg", null.clone(), "no vector figure"),
        (
            "phase_plane",
            "csv",
            serde_json::json!({"data": "cells"}),
            "trajectories, equilibria",
        ),
        ("lecture", "png", null.clone(), "json only"),
        ("phase_plane", "json", null.clone(), "the lecture's format"),
    ] {
        let e = ExportRequest::parse(view, format, &options).unwrap_err();
        assert!(e.contains(why), "{view} {format} {options}: {e}");
    }
    // Every named layout's views can be exported as PNG.
    for named in NamedLayout::ALL {
        for view in named.layout().views() {
            assert!(ExportRequest::parse(view.name(), "png", &null).is_ok());
        }
    }
}

#[test]
fn a_free_support_s_files_are_its_own_in_every_format() {
    use gyrorotor::figure::{FREE_EQUILIBRIA_HEADER, FREE_TRAJECTORIES_HEADER};
    use gyrorotor::physics::free_support::Support;
    let mut h = running_app(None);
    h.state_mut()
        .push_intent(gyrorotor::sim::Intent::SetSupport(Support::Free {
            j2_kg_m2: 0.01,
        }));
    h.run_steps(5);
    assert!(h.state().sim().free_mode().is_some());
    let texts = every_motion_s_files_are_made(&mut h);
    // The phase plane is the reduced system's in (φ1, φ1'), the potential its U_eff, φ(t)
    // has φ2'(t) under it; the caption names the support.
    assert!(
        texts.svg[0].contains("Phase plane (φ1, φ1')"),
        "phase plane"
    );
    assert!(texts.svg[0].contains("free support (no motor): J2 = 0.01 kg m²"));
    assert!(texts.svg[1].contains("Effective potential U_eff(φ1)"));
    assert!(texts.svg[2].contains("The support's rate φ2'(t)"));
    assert_eq!(texts.trajectories_header, FREE_TRAJECTORIES_HEADER);
    assert_eq!(texts.equilibria_header, FREE_EQUILIBRIA_HEADER);
    // The reduced system's relative equilibria, one row each.
    let sim = h.state().sim();
    let reduced = sim.free_mode().unwrap().reduced();
    assert_eq!(texts.equilibria_rows, reduced.equilibria().len());
    assert!(texts.equilibria_rows >= 2);
}

/// The SVG of the phase plane, the potential and φ(t), and the CSV of the trajectories and
/// the equilibria, are made; the PNG of the phase plane too.
struct MotionFiles {
    svg: Vec<String>,
    trajectories_header: String,
    equilibria_header: String,
    equilibria_rows: usize,
}

fn every_motion_s_files_are_made(h: &mut Harness<'_, GyrorotorApp>) -> MotionFiles {
    // Paused: every file is of one state.
    h.state_mut()
        .push_intent(gyrorotor::sim::Intent::SetRunning(false));
    h.run_steps(2);
    let mut svg = Vec::new();
    for kind in [
        ViewKind::PhasePlane,
        ViewKind::Potential,
        ViewKind::TimeSeries,
    ] {
        let file = script_export(h, request(ExportTarget::View(kind), ExportFormat::Svg))
            .unwrap_or_else(|e| panic!("{kind:?}: {e}"));
        let text = file.script_value();
        // The text of its <text> elements, one line each.
        let doc = roxmltree::Document::parse(&text).unwrap();
        let lines: Vec<&str> = doc
            .descendants()
            .filter(|n| n.has_tag_name("text"))
            .filter_map(|n| n.text())
            .collect();
        svg.push(lines.join("\n"));
    }
    let target = ExportTarget::View(ViewKind::PhasePlane);
    let csv = |h: &mut Harness<'_, GyrorotorApp>, data| {
        let format = ExportFormat::Csv {
            data,
            selected_only: false,
        };
        script_export(h, request(target, format))
            .unwrap()
            .script_value()
    };
    let trajectories = csv(h, gyrorotor::figure::DataKind::Trajectories);
    let equilibria = csv(h, gyrorotor::figure::DataKind::Equilibria);
    let header = |t: &str| t.lines().next().unwrap().to_owned();
    let kept: usize = h
        .state()
        .sim()
        .trajectories()
        .iter()
        .map(|t| t.history().len())
        .sum();
    assert_eq!(trajectories.lines().count(), 1 + kept, "every kept sample");
    let png = script_export(h, request(target, ExportFormat::Png { scale: 1 })).unwrap();
    assert!(colours(&png_rgba(&png.bytes).2) > 20);
    MotionFiles {
        svg,
        trajectories_header: header(&trajectories),
        equilibria_header: header(&equilibria),
        equilibria_rows: equilibria.lines().count() - 1,
    }
}

#[test]
fn under_a_programme_the_files_show_the_instantaneous_portrait_and_the_programme() {
    use gyrorotor::figure::{PROGRAMME_EQUILIBRIA_HEADER, PROGRAMME_TRAJECTORIES_HEADER};
    use gyrorotor::physics::Drive;
    let mut h = running_app(None);
    h.state_mut()
        .push_intent(gyrorotor::sim::Intent::SetDrive(Drive::Ramp {
            omega2_end_rad_per_s: 50.0,
            duration_s: 10.0,
        }));
    h.run_steps(5);
    let texts = every_motion_s_files_are_made(&mut h);
    assert!(texts.svg[0].contains("Contours of the instantaneous potential at ω2(t)"));
    assert!(texts.svg[0].contains("programmed support speed ω2(t): ramp from"));
    assert!(texts.svg[1].contains("the instantaneous potential"));
    assert!(texts.svg[2].contains("The programme ω2(t): ramp"));
    assert!(texts.svg[2].contains("Energy E(t) of the instantaneous potential"));
    assert_eq!(texts.trajectories_header, PROGRAMME_TRAJECTORIES_HEADER);
    assert_eq!(texts.equilibria_header, PROGRAMME_EQUILIBRIA_HEADER);
    assert_eq!(
        texts.equilibria_rows,
        h.state().sim().portrait_now().equilibria.len()
    );
    // Back at constant speed the constant speed's files.
    let target = ExportTarget::View(ViewKind::PhasePlane);
    h.state_mut()
        .push_intent(gyrorotor::sim::Intent::SetDrive(Drive::Constant));
    h.run_steps(2);
    let format = ExportFormat::Csv {
        data: gyrorotor::figure::DataKind::Trajectories,
        selected_only: false,
    };
    let csv = script_export(&mut h, request(target, format))
        .unwrap()
        .script_value();
    assert_eq!(csv.lines().next(), Some(TRAJECTORIES_HEADER));
}

#[test]
fn the_section_s_csv_is_made_though_its_view_was_never_shown() {
    use gyrorotor::physics::Drive;
    let mut h = running_app(None);
    h.state_mut()
        .push_intent(gyrorotor::sim::Intent::SetDrive(Drive::Modulated {
            depth: 0.1,
            omega_rad_per_s: 9.0,
        }));
    h.state_mut().poincare_view_mut().set_counts(3, 20);
    h.run_steps(3);
    assert!(
        !h.state()
            .shown_views()
            .iter()
            .any(|(k, _)| *k == ViewKind::Poincare),
        "the default layout has no section"
    );
    assert!(h.state().poincare_view().job().is_none(), "not computed");
    let format = ExportFormat::Csv {
        data: gyrorotor::figure::DataKind::Section,
        selected_only: false,
    };
    let target = ExportTarget::View(ViewKind::Poincare);
    let csv = script_export(&mut h, request(target, format))
        .unwrap()
        .script_value();
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(gyrorotor::figure::SECTION_HEADER));
    // Every start, every period.
    assert_eq!(lines.count(), 3 * 20);
}
