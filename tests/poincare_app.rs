//! The Poincaré section in the app (physics.md §9, the modulated drive): the view's points are
//! the stroboscopic section `gyrorotor poincare` computes, filled in over frames; for a small
//! modulation they lie near the level curves of the potential at the sample times (where
//! ω2(t_k) = ω2); a click adds a start, a right-click removes it; without the modulated
//! drive the view offers one.

#![allow(clippy::unwrap_used)] // tests may unwrap

mod common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use egui_plot::PlotPoint;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::integrators::AdaptiveOptions;
use gyrorotor::physics::poincare::{section_starts, stroboscopic_section};
use gyrorotor::physics::{
    Coefficients, Drive, DrivenCoefficients, EquilibriumKind, ParamField, PhasePortrait, State,
};
use gyrorotor::sim::{Intent, PortraitCurves};
use gyrorotor::ui::layout::{Layout, ViewKind};
use gyrorotor::ui::poincare::{self, MAX_POINTS, PERIODS_RANGE, STARTS_RANGE};

fn modulated(depth: f64, omega_rad_per_s: f64) -> Drive {
    Drive::Modulated {
        depth,
        omega_rad_per_s,
    }
}

/// The app with the Poincaré view alone, under `drive`.
fn harness(drive: Drive) -> Harness<'static, GyrorotorApp> {
    let mut settings = Settings::default();
    settings.view.layout = Layout::view(ViewKind::Poincare);
    settings.drive = drive;
    Harness::builder()
        .with_size([1000.0, 800.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings.clone(), None))
}

/// Frames until the section is complete (at most `max`); returns the frames run.
fn run_until_complete(h: &mut Harness<'_, GyrorotorApp>, max: usize) -> usize {
    for k in 1..=max {
        h.run_steps(1);
        if h.state().poincare_view().is_complete() {
            return k;
        }
    }
    panic!("the section did not complete in {max} frames");
}

#[test]
fn the_view_shows_the_section_gyrorotor_poincare_computes() {
    let drive = modulated(0.05, 11.0);
    let mut h = harness(drive);
    h.run_steps(1);
    h.state_mut().poincare_view_mut().set_counts(6, 40);
    h.state_mut().poincare_view_mut().budget.set_budget_s(5e-4);
    let frames = run_until_complete(&mut h, 5000);
    assert!(frames > 1, "filled in over {frames} frames");
    let app = h.state();
    let job = app.poincare_view().job().unwrap();
    assert!(job.error().is_none());
    assert_eq!(job.starts(), section_starts(6).as_slice());
    let d = DrivenCoefficients::new(app.sim().params(), drive).unwrap();
    let period_s = drive.period_s().unwrap();
    for (i, &start) in job.starts().iter().enumerate() {
        let mut whole = Vec::new();
        stroboscopic_section(
            d,
            start,
            period_s,
            40,
            AdaptiveOptions::with_tolerance(poincare::TOLERANCE),
            &mut whole,
        )
        .unwrap();
        assert_eq!(job.points(i), whole.as_slice(), "start {i}");
        assert!(
            whole
                .iter()
                .all(|y| (-std::f64::consts::PI..std::f64::consts::PI).contains(&y.phi_rad))
        );
    }
    // Its counts are on screen.
    h.get_by_label("240 points");
}

/// The largest relative spread of E over the starts' points, (max E − min E) / (V_max − V_min),
/// of the potential at the sample times, and the start with it.
fn worst_spread(h: &Harness<'_, GyrorotorApp>) -> (f64, usize, Vec<f64>) {
    let app = h.state();
    let c = app.sim().portrait().coefficients;
    let (v_min, v_max) = PortraitCurves::new(app.sim().portrait()).potential_range;
    let job = app.poincare_view().job().unwrap();
    let spreads: Vec<f64> = (0..job.starts().len())
        .map(|i| {
            let e0 = c.energy(job.starts()[i]);
            job.points(i)
                .iter()
                .map(|y| (c.energy(*y) - e0).abs())
                .fold(0.0, f64::max)
                / (v_max - v_min)
        })
        .collect();
    let (i, worst) = spreads
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .map(|(i, s)| (i, *s))
        .unwrap();
    (worst, i, spreads)
}

#[test]
fn a_small_modulation_keeps_the_points_near_the_level_curves_of_the_sample_times() {
    // Figure eight, Ω = 10 rad/s. Starts along φ' = 0 away from the separatrices (their
    // energies at least 5 % of the potential's span from the saddles'): regular orbits. Each
    // one's points lie on a curve within O(ε) of its level curve E = E0 of the potential at
    // the sample times: the spread of E is linear in ε (×10 for ε ×10; not the √ε of a
    // captured resonance nor the wandering of a chaotic orbit), and small. (Measured: ε = 1e-4
    // spreads 1.7e-5 – 1.0e-3 of V's span, the largest for the orbit of period 1.28 s near the
    // 2:1 resonance 2π/T ≈ Ω/2; ratios 9.8 – 12.3.)
    let (starts, periods) = (16, 150);
    let mut spreads_by_depth = Vec::new();
    let mut regular = Vec::new();
    for depth in [1e-4, 1e-3] {
        let mut h = harness(modulated(depth, 10.0));
        h.run_steps(1);
        h.state_mut()
            .poincare_view_mut()
            .set_counts(starts, periods);
        run_until_complete(&mut h, 20_000);
        let app = h.state();
        let portrait = app.sim().portrait();
        let c = portrait.coefficients;
        let (v_min, v_max) = PortraitCurves::new(portrait).potential_range;
        let saddles: Vec<f64> = portrait
            .equilibria
            .iter()
            .filter(|e| e.kind == EquilibriumKind::Saddle)
            .map(|e| c.potential(e.phi_rad))
            .collect();
        let job = app.poincare_view().job().unwrap();
        regular = (0..starts)
            .filter(|&i| {
                let e0 = c.energy(job.starts()[i]);
                saddles
                    .iter()
                    .all(|s| (e0 - s).abs() > 0.05 * (v_max - v_min))
            })
            .collect();
        let (_, _, spreads) = worst_spread(&h);
        spreads_by_depth.push(spreads);
    }
    assert!(
        regular.len() >= starts / 2,
        "{} regular starts",
        regular.len()
    );
    for &i in &regular {
        let (small, large) = (spreads_by_depth[0][i], spreads_by_depth[1][i]);
        println!("start {i}: E spread {small:.2e} at ε = 1e-4, {large:.2e} at 1e-3");
        assert!(
            small < 20.0 * 1e-4,
            "start {i}: spread {small:.2e} at ε = 1e-4"
        );
        let ratio = large / small;
        assert!((7.0..15.0).contains(&ratio), "start {i}: ratio {ratio}");
    }
}

#[test]
fn the_chaotic_layer_spreads_and_the_regular_orbits_do_not() {
    // ε = 0.01: a start next to the outer separatrix wanders over a band of energies (the
    // layer), one deep in a well stays on its curve.
    let mut h = harness(modulated(0.01, 10.0));
    h.run_steps(1);
    h.state_mut().poincare_view_mut().set_counts(2, 150);
    let portrait = PhasePortrait::new(Coefficients::from_params(h.state().sim().params()));
    let centre = portrait
        .equilibria
        .iter()
        .find(|e| e.kind == EquilibriumKind::Center && e.phi_rad > 0.0)
        .unwrap()
        .phi_rad;
    // Just inside the outer separatrix (E slightly below V(π)), and near the centre.
    let c = portrait.coefficients;
    let v_top = c.potential(std::f64::consts::PI);
    let near_separatrix = State::new(0.0, (2.0 * (0.999 * v_top - c.potential(0.0))).sqrt());
    assert!(h.state_mut().poincare_view_mut().add_start(near_separatrix));
    assert!(
        h.state_mut()
            .poincare_view_mut()
            .add_start(State::new(centre + 0.1, 0.0))
    );
    run_until_complete(&mut h, 20_000);
    let (_, _, spreads) = worst_spread(&h);
    println!("layer {:.2e}, well {:.2e}", spreads[2], spreads[3]);
    assert!(spreads[2] > 20.0 * spreads[3], "{spreads:?}");
}

#[test]
fn a_click_adds_a_start_and_a_right_click_removes_it() {
    let mut h = harness(modulated(0.02, 10.0));
    h.run_steps(1);
    h.state_mut().poincare_view_mut().set_counts(2, 30);
    h.run_steps(2);
    let transform = h.state().poincare_view().transform().unwrap();
    let target = PlotPoint::new(0.6, 2.5);
    let pos = transform.position_from_point(&target);
    common::click(&mut h, pos, egui::PointerButton::Primary);
    let added = h.state().poincare_view().added().to_vec();
    assert_eq!(added.len(), 1, "one click, one start");
    let one_px = transform.value_from_position(pos + egui::vec2(1.0, 1.0));
    assert!((added[0].phi_rad - target.x).abs() <= (one_px.x - target.x).abs());
    assert!((added[0].dphi_rad_per_s - target.y).abs() <= (one_px.y - target.y).abs());
    run_until_complete(&mut h, 5000);
    let job = h.state().poincare_view().job().unwrap();
    assert_eq!(job.starts().len(), 3);
    assert_eq!(job.starts()[2], added[0]);
    assert_eq!(job.points(2).len(), 30);
    h.get_by_label("clear 1 added");
    // A right-click near it removes it (and its points).
    common::click(
        &mut h,
        pos + egui::vec2(3.0, -2.0),
        egui::PointerButton::Secondary,
    );
    assert!(h.state().poincare_view().added().is_empty());
    assert_eq!(h.state().poincare_view().job().unwrap().starts().len(), 2);
}

#[test]
fn the_section_fills_in_over_frames_and_starts_again_on_a_change() {
    let mut h = harness(modulated(0.1, 10.0));
    h.run_steps(1);
    h.state_mut().poincare_view_mut().set_counts(200, 1000);
    h.state_mut().poincare_view_mut().budget.set_budget_s(1e-3);
    let mut last = 0.0;
    for _ in 0..3 {
        h.run_steps(1);
        let p = h.state().poincare_view().progress();
        assert!(p > last && p < 1.0, "progress {p} after {last}");
        last = p;
    }
    // Another ω2: a new section from nothing.
    let params = h
        .state()
        .sim()
        .params()
        .with(ParamField::Omega2, 30.0)
        .unwrap();
    h.state_mut().push_intent(Intent::SetParams(params));
    h.run_steps(1);
    let p = h.state().poincare_view().progress();
    assert!(p < last, "started again: {p} after {last}");
    let job = h.state().poincare_view().job().unwrap();
    assert_eq!(job.equation().omega2_start_rad_per_s(), 30.0);
}

#[test]
fn counts_are_clamped_with_a_note() {
    let mut h = harness(modulated(0.1, 10.0));
    h.run_steps(1);
    let view = h.state_mut().poincare_view_mut();
    let note = view.set_counts(1, 1_000_000).unwrap();
    assert_eq!(view.counts().0, STARTS_RANGE.0);
    assert_eq!(view.counts().1, PERIODS_RANGE.1);
    assert!(note.contains("starts 1 is outside [2, 200]"), "{note}");
    let note = view.set_counts(200, 5000).unwrap();
    assert_eq!(view.counts(), (200, MAX_POINTS / 200));
    assert!(note.contains("at most 200000 points"), "{note}");
    h.run_steps(1);
    // The note is on screen until the next change.
    h.get_by_label(&format!(
        "at most {MAX_POINTS} points: {} periods for 200 starts",
        MAX_POINTS / 200
    ));
    assert!(
        h.state_mut()
            .poincare_view_mut()
            .set_counts(24, 300)
            .is_none()
    );
    h.run_steps(1);
    assert!(h.query_by_label_contains("at most").is_none());
}

#[test]
fn without_the_modulated_drive_the_view_offers_one() {
    let mut h = harness(Drive::Constant);
    h.run_steps(2);
    assert!(h.state().poincare_view().job().is_none());
    let params = *h.state().sim().params();
    let suggested = poincare::suggested_modulation(&params);
    // Ω = 2 √V'' at the deepest centre, to two digits.
    let portrait = PhasePortrait::new(Coefficients::from_params(&params));
    let c = portrait.coefficients;
    let v2 = portrait
        .equilibria
        .iter()
        .filter(|e| e.kind == EquilibriumKind::Center)
        .map(|e| c.potential_d2(e.phi_rad))
        .fold(0.0, f64::max);
    let Drive::Modulated {
        depth,
        omega_rad_per_s,
    } = suggested
    else {
        panic!("{suggested:?}")
    };
    assert_eq!(depth, 0.1);
    assert!(
        (omega_rad_per_s - 2.0 * v2.sqrt()).abs() <= 0.05 * omega_rad_per_s,
        "{omega_rad_per_s} vs {}",
        2.0 * v2.sqrt()
    );
    h.get_by_label(&format!(
        "modulate ω2 (ε = {depth}, Ω = {omega_rad_per_s} rad/s)"
    ))
    .click();
    h.run_steps(3);
    assert_eq!(h.state().sim().drive(), suggested);
    assert!(h.state().poincare_view().job().is_some());
    assert!(h.state().poincare_view().progress() > 0.0);
}

#[test]
fn the_view_s_csv_is_its_section_and_other_views_refuse_it() {
    use gyrorotor::figure::{DataKind, SECTION_HEADER, section_csv};
    use gyrorotor::ui::export::{ExportFormat, ExportRequest, ExportTarget};
    let drive = modulated(0.05, 11.0);
    let mut h = harness(drive);
    h.run_steps(1);
    h.state_mut().poincare_view_mut().set_counts(4, 20);
    run_until_complete(&mut h, 5000);
    // The script's export('poincare', 'csv'): the section by default.
    let request = ExportRequest::parse("poincare", "csv", &serde_json::Value::Null).unwrap();
    assert_eq!(
        request.format,
        ExportFormat::Csv {
            data: DataKind::Section,
            selected_only: false
        }
    );
    let id = h.state_mut().export_for_script(request);
    let mut file = None;
    for _ in 0..50 {
        h.run_steps(1);
        if let Some((k, f)) = h.state_mut().take_script_exports().into_iter().next() {
            assert_eq!(k, id);
            file = Some(f.unwrap());
            break;
        }
    }
    let file = file.unwrap();
    assert!(file.name.ends_with("-section.csv"), "{}", file.name);
    let text = String::from_utf8(file.bytes).unwrap();
    let job = h.state().poincare_view().job().unwrap();
    assert_eq!(text, section_csv(job));
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some(SECTION_HEADER));
    // One row per point; the energy is E of the instantaneous potential at t_k, which is the
    // parameters' (ω2(t_k) = ω2).
    let c = h.state().sim().portrait().coefficients;
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 4 * 20);
    let period_s = drive.period_s().unwrap();
    for r in &rows {
        let (i, k) = (r[0] as usize, r[1] as usize);
        let y = job.points(i)[k - 1];
        assert_eq!((r[3], r[4]), (y.phi_rad, y.dphi_rad_per_s));
        assert_eq!(r[2], k as f64 * period_s);
        let e = c.energy(y);
        assert!((r[5] - e).abs() <= 1e-12 * c.scale(), "{} vs {e}", r[5]);
    }
    // Another view's section is refused with the reason.
    let e = ExportRequest::parse(
        "phase_plane",
        "csv",
        &serde_json::json!({"data": "section"}),
    )
    .unwrap_err();
    assert!(e.contains("poincare view"), "{e}");
    assert_eq!(
        ExportRequest::parse("poincare", "png", &serde_json::Value::Null)
            .unwrap()
            .target,
        ExportTarget::View(ViewKind::Poincare)
    );
}

#[test]
fn the_section_computes_only_while_shown_and_keeps_its_points_behind_a_tab() {
    // The standard layout: the section in a tab behind V(φ).
    let settings = Settings {
        drive: modulated(0.1, 10.0),
        ..Settings::default()
    };
    let mut h = Harness::builder()
        .with_size([1000.0, 800.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings.clone(), None));
    assert!(h.state().view().layout.contains(ViewKind::Poincare));
    h.run_steps(10);
    assert!(
        h.state().poincare_view().job().is_none(),
        "nothing computed"
    );
    h.state_mut().show_view(ViewKind::Poincare);
    h.run_steps(1);
    h.state_mut().poincare_view_mut().set_counts(200, 1000);
    h.state_mut().poincare_view_mut().budget.set_budget_s(1e-3);
    h.run_steps(3);
    let filled = h.state().poincare_view().progress();
    assert!(filled > 0.0 && filled < 1.0, "progress {filled}");
    // Behind its tab: the points so far are kept, and no more come.
    h.state_mut().show_view(ViewKind::Potential);
    h.run_steps(2);
    let kept = h.state().poincare_view().progress();
    h.run_steps(10);
    assert_eq!(h.state().poincare_view().progress(), kept);
    assert!(kept >= filled);
    // Shown again: it goes on from there.
    h.state_mut().show_view(ViewKind::Poincare);
    h.run_steps(3);
    assert!(h.state().poincare_view().progress() > kept);
}

#[test]
fn the_view_s_svg_is_its_section_with_the_added_starts_even_when_never_shown() {
    use gyrorotor::plots::poincare::model;
    use gyrorotor::plots::{Item, Role};
    use gyrorotor::ui::export::ExportRequest;
    let drive = modulated(0.05, 11.0);
    let mut h = harness(drive);
    h.run_steps(1);
    h.state_mut().poincare_view_mut().set_counts(4, 20);
    assert!(
        h.state_mut()
            .poincare_view_mut()
            .add_start(State::new(0.4, 2.0))
    );
    run_until_complete(&mut h, 5000);
    let export = |h: &mut Harness<'static, GyrorotorApp>| {
        let request = ExportRequest::parse("poincare", "svg", &serde_json::Value::Null).unwrap();
        let id = h.state_mut().export_for_script(request);
        for _ in 0..50 {
            h.run_steps(1);
            if let Some((k, f)) = h.state_mut().take_script_exports().into_iter().next() {
                assert_eq!(k, id);
                return f.unwrap();
            }
        }
        panic!("no export");
    };
    let file = export(&mut h);
    assert!(file.name.ends_with(".svg"), "{}", file.name);
    let text = String::from_utf8(file.bytes).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    // One filled circle per point of the view's section: the model the view draws.
    let app = h.state();
    let job = app.poincare_view().job().unwrap();
    assert_eq!(job.starts().len(), 5);
    let circles = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .count();
    assert_eq!(circles, job.points_done());
    let m = model(app.sim(), Some(job), 1);
    let added: Vec<&Item> = m
        .items
        .iter()
        .filter(|i| {
            matches!(
                i,
                Item::Markers {
                    role: Role::Current,
                    ..
                }
            )
        })
        .collect();
    assert_eq!(added.len(), 1, "the added start is marked");
    let joined: String = doc
        .descendants()
        .filter_map(|n| n.text())
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        joined.contains("5 starts × 20 periods") && joined.contains("sin 11 t"),
        "{joined}"
    );
    // The same export from an app whose Poincaré view was never shown: computed for it.
    let settings = Settings {
        drive,
        ..Settings::default()
    };
    let mut hidden = Harness::builder()
        .with_size([1000.0, 800.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings.clone(), None));
    hidden.run_steps(1);
    assert!(hidden.state().poincare_view().job().is_none());
    let file = export(&mut hidden);
    let text = String::from_utf8(file.bytes).unwrap();
    let doc = roxmltree::Document::parse(&text).unwrap();
    let (starts, periods) = hidden.state().poincare_view().counts();
    let circles = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .count();
    assert_eq!(circles as u64, starts as u64 * periods);
}
