//! The regime atlas view (issue 10, item 3), driving the whole app: it fills in over frames
//! and each cell then has the regime (and colour) physics gives there; its fold curves lie on
//! the astroid and its pitchfork where λ = 1; dragging the point across the fold changes the
//! portrait from four equilibria to two without recomputing the atlas, another parameter
//! recomputes it; hovering names the portrait.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use egui_plot::PlotPoint;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::{
    Coefficients, ParamField, ParamValues, Params, Preset, Regime, TransitionKind, astroid_measure,
};
use gyrorotor::sim::Intent;
use gyrorotor::ui::atlas::{CELLS_PER_AXIS, regime_color};
use gyrorotor::ui::layout::ViewKind;

/// Frames allowed for an atlas to complete (it takes some 50 at 4 ms a frame).
const MAX_FRAMES: usize = 3000;

/// The app at `params` without trajectories, in the standard layout (the atlas in a tab
/// behind V(φ)).
fn standard(params: Params) -> Harness<'static, GyrorotorApp> {
    let settings = Settings {
        params,
        initial_conditions: vec![],
        ..Settings::default()
    };
    Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None))
}

/// The same with the atlas shown.
fn harness(params: Params) -> Harness<'static, GyrorotorApp> {
    let mut h = standard(params);
    h.state_mut().show_view(ViewKind::Atlas);
    h
}

/// Runs frames until the atlas is complete; returns how many it took.
fn fill(h: &mut Harness<'_, GyrorotorApp>) -> usize {
    for frame in 1..=MAX_FRAMES {
        h.step();
        if h.state().atlas_view().is_complete() {
            return frame;
        }
    }
    panic!("the atlas is not complete after {MAX_FRAMES} frames");
}

/// The parameters of cell (i, j): `params` with the two axes at the cell's grid values.
fn cell_params(h: &Harness<'_, GyrorotorApp>, params: &Params, i: usize, j: usize) -> Params {
    let (x, y) = h.state().atlas_view().axes().unwrap();
    params
        .with(x.field, x.values[i])
        .unwrap()
        .with(y.field, y.values[j])
        .unwrap()
}

/// Every cell of the complete atlas against `Regime::at` there, and its colour; returns the
/// numbers of cells with four and with two equilibria.
fn assert_cells_are_physics(h: &Harness<'_, GyrorotorApp>, params: &Params) -> (usize, usize) {
    let view = h.state().atlas_view();
    let (mut four, mut two) = (0, 0);
    for j in 0..CELLS_PER_AXIS {
        for i in 0..CELLS_PER_AXIS {
            let expected = Regime::at(&cell_params(h, params, i, j));
            assert_eq!(view.cell(i, j), Some(expected), "cell ({i}, {j})");
            assert_eq!(
                view.picture_color(i, j),
                Some(regime_color(&expected)),
                "colour of cell ({i}, {j}): {}",
                expected.name()
            );
            match expected.equilibria() {
                4 => four += 1,
                2 => two += 1,
                _ => {}
            }
        }
    }
    (four, two)
}

#[test]
fn the_atlas_fills_in_over_frames_and_every_cell_is_the_regime_physics_gives() {
    let params = Preset::TiltedEight.params();
    let mut h = harness(params);
    h.step();
    let view = h.state().atlas_view();
    let (x, y) = view.axes().unwrap();
    assert_eq!((x.field, y.field), (ParamField::Omega2, ParamField::A));
    assert_eq!((x.values[0], *x.values.last().unwrap()), (0.0, 80.0));
    assert_eq!((y.values[0], *y.values.last().unwrap()), (-0.1, 0.1));
    assert!(
        !view.is_complete(),
        "one frame of 4 ms cannot hold 257² cells"
    );
    let frames = 1 + fill(&mut h);
    assert!(frames > 10, "filled in {frames} frames: not progressive");
    let (four, two) = assert_cells_are_physics(&h, &params);
    // Both sides of the fold are in the picture (the astroid's wedge: |a| ≲ 5 mm).
    assert!(
        four > 500 && two > 10_000,
        "{four} cells with 4, {two} with 2"
    );
    // Once complete, no more work and no new atlas while nothing changes.
    let started = h.state().atlas_view().atlases_started();
    h.run_steps(5);
    assert_eq!(h.state().atlas_view().atlases_started(), started);
    assert!(h.state().atlas_view().is_complete());

    // Other axes: e × β for the figure eight (a = 0): every transition a pitchfork, at λ = ±1
    // (Ω² changes sign across tan β = r/2e, where λ passes through infinity).
    let params = Preset::FigureEight.params();
    h.state_mut().push_intent(Intent::SetParams(params));
    {
        let atlas = h.state_mut().atlas_view_mut();
        atlas.x_field = ParamField::Beta;
        atlas.y_field = ParamField::E;
    }
    fill(&mut h);
    let (four, two) = assert_cells_are_physics(&h, &params);
    assert!(
        four > 1000 && two > 1000,
        "{four} cells with 4, {two} with 2"
    );
    let view = h.state().atlas_view();
    let pitchfork_points: Vec<[f64; 2]> = view
        .curves()
        .iter()
        .filter(|c| c.kind == TransitionKind::Pitchfork)
        .flat_map(|c| c.points.iter().copied())
        .collect();
    assert!(pitchfork_points.len() > 200, "{}", pitchfork_points.len());
    assert!(
        view.curves()
            .iter()
            .all(|c| c.kind == TransitionKind::Pitchfork)
    );
    for [beta, e] in pitchfork_points {
        let p = params
            .with(ParamField::Beta, beta)
            .unwrap()
            .with(ParamField::E, e)
            .unwrap();
        let lambda = Coefficients::from_params(&p).lambda().unwrap();
        assert!(
            (lambda.abs() - 1.0).abs() < 1e-9,
            "β = {beta}, e = {e}: λ = {lambda}"
        );
    }
}

#[test]
fn the_fold_curves_lie_on_the_astroid_and_meet_at_the_pitchfork() {
    let params = Preset::FigureEight.params(); // a = 0, ω2 = 40
    let mut h = harness(params);
    fill(&mut h);
    let view = h.state().atlas_view();
    let (x, y) = view.axes().unwrap();
    let (cell_x, cell_y) = (x.values[1] - x.values[0], y.values[1] - y.values[0]);
    let folds: Vec<&Vec<[f64; 2]>> = view
        .curves()
        .iter()
        .filter(|c| c.kind == TransitionKind::Fold)
        .map(|c| &c.points)
        .collect();
    let points: Vec<[f64; 2]> = folds.iter().flat_map(|c| c.iter().copied()).collect();
    assert!(points.len() > 300, "{} fold points", points.len());
    for &[omega2, a] in &points {
        let p = params
            .with(ParamField::Omega2, omega2)
            .unwrap()
            .with(ParamField::A, a)
            .unwrap();
        let c = Coefficients::from_params(&p);
        let m = astroid_measure(c.lambda().unwrap(), c.psi().unwrap());
        assert!((m - 1.0).abs() < 1e-9, "ω2 = {omega2}, a = {a}: {m}");
    }
    // Both branches (a of both signs), out to the last column ω2 = 80.
    assert!(points.iter().any(|p| p[1] > 0.004) && points.iter().any(|p| p[1] < -0.004));
    assert!(points.iter().any(|p| p[0] == 80.0));
    // Joined across neighbouring cells only: consecutive points at most a cell apart.
    for curve in &folds {
        for w in curve.windows(2) {
            let (dx, dy) = ((w[1][0] - w[0][0]).abs(), (w[1][1] - w[0][1]).abs());
            assert!(
                dx <= cell_x * (1.0 + 1e-9) && dy <= cell_y * (1.0 + 1e-9),
                "{w:?}"
            );
        }
    }
    // The folds meet at the pitchfork on a = 0, at the analytic λ = 1:
    // ω2² = g e sin β / (e² sin²β − r² cos²β / 4).
    let (e, r, g) = (params.e_m(), params.r_m(), params.g_m_per_s2());
    let (s, c) = params.beta_rad().sin_cos();
    let omega2_pf = (g * e * s / (e * e * s * s - r * r * c * c / 4.0)).sqrt();
    let pitchforks = view.pitchforks();
    assert_eq!(pitchforks.len(), 1, "{pitchforks:?}");
    assert!((pitchforks[0][0] - omega2_pf).abs() < 1e-9 * omega2_pf);
    assert_eq!(pitchforks[0][1], 0.0);
    // One curve, joined without a break: from the last column (a > 0) through the cusp to
    // the last column again (a < 0).
    assert_eq!(folds.len(), 1, "{} fold curves", folds.len());
    let curve = folds[0];
    assert!(
        curve.contains(&pitchforks[0]),
        "the fold curve passes through the pitchfork"
    );
    let (first, last) = (curve[0], curve[curve.len() - 1]);
    assert!(first[0] == 80.0 && last[0] == 80.0, "{first:?} … {last:?}");
    assert!(first[1] * last[1] < 0.0, "{first:?} … {last:?}");
}

#[test]
fn dragging_the_point_across_the_fold_leaves_two_equilibria_and_keeps_the_atlas() {
    let params = Preset::TiltedEight.params(); // ω2 = 40, a = 0.5 mm: inside the astroid
    let mut h = harness(params);
    h.run_steps(8); // the plot's frame settles (its axes' widths) after the first frames
    assert_eq!(h.state().sim().portrait().equilibria.len(), 4);
    let started = h.state().atlas_view().atlases_started();
    let transform = h.state().atlas_view().transform().unwrap();
    assert_eq!(
        h.state().layout().view(ViewKind::Atlas),
        Some(*transform.frame())
    );
    let screen = |w: f64, a: f64| transform.position_from_point(&PlotPoint::new(w, a));
    // From the point up across the fold (|a| ≈ 0.8 mm at ω2 = 40) to a = 20 mm.
    common::drag(&mut h, screen(40.0, 0.0005), screen(40.0, 0.02), 8);
    let sim = h.state().sim();
    let (omega2, a) = (sim.params().omega2_rad_per_s(), sim.params().a_m());
    assert!((omega2 - 40.0).abs() < 0.5, "ω2 = {omega2}");
    assert!((a - 0.02).abs() < 1e-3, "a = {a}");
    assert_eq!(sim.portrait().equilibria.len(), 2);
    assert_eq!(Regime::at(sim.params()).name(), "one-sided separatrix");
    // Only ω2 and a moved, and the atlas (over ω2 × a) was not computed again.
    let back = sim
        .params()
        .with(ParamField::Omega2, 40.0)
        .unwrap()
        .with(ParamField::A, 0.0005)
        .unwrap();
    assert_eq!(back, params);
    assert_eq!(h.state().atlas_view().atlases_started(), started);
    // A click past the slider range (in the half cell the picture reaches beyond) is clamped.
    h.state_mut().push_intent(Intent::SetParams(params));
    h.run_steps(2);
    let beyond = transform.position_from_point(&PlotPoint::new(80.1, 0.0005));
    common::drag(&mut h, beyond, beyond, 1);
    assert_eq!(h.state().sim().params().omega2_rad_per_s(), 80.0);

    // Another parameter starts a new atlas (and the old picture is kept meanwhile).
    let e = params.with(ParamField::E, 0.05).unwrap();
    h.state_mut().push_intent(Intent::SetParams(e));
    h.run_steps(2);
    let view = h.state().atlas_view();
    assert_eq!(view.atlases_started(), started + 1);
    assert_eq!(view.base().unwrap().e_m(), 0.05);
}

#[test]
fn hovering_names_the_portrait_at_the_cell() {
    let params = Preset::TiltedEight.params();
    let mut h = harness(params);
    h.run_steps(8);
    let transform = h.state().atlas_view().transform().unwrap();
    h.hover_at(transform.position_from_point(&PlotPoint::new(60.0, 0.001)));
    h.run_steps(60);
    // The nearest cell: ω2 = 60 (192 of 256), a = 0.78125 mm (129 of 256).
    assert!(
        h.get_all_by_label_contains(
            "ω2 [rad/s] = 60.000, a [m] = 0.00078125: tilted eight, 4 equilibria (2 centre(s), 2 saddle(s)), Ω² > 0"
        )
        .next()
        .is_some()
    );
    h.hover_at(transform.position_from_point(&PlotPoint::new(60.0, 0.05)));
    h.run_steps(60);
    assert!(
        h.get_all_by_label_contains("one-sided separatrix, 2 equilibria")
            .next()
            .is_some()
    );
    // Hovering changes nothing.
    assert_eq!(*h.state().sim().params(), params);
}

#[test]
fn the_atlas_follows_values_typed_outside_the_slider_range() {
    // ω2 = 120 rad/s is valid but beyond the slider (0 to 80): the point is pinned to the
    // edge and the atlas is the one for the other parameters (no recomputation for ω2).
    let params = Params::new(ParamValues {
        omega2_rad_per_s: 120.0,
        ..Preset::TiltedEight.params().values()
    })
    .unwrap();
    let mut h = harness(params);
    h.run_steps(2);
    let base = *h.state().atlas_view().base().unwrap();
    assert_eq!(
        base,
        Preset::TiltedEight
            .params()
            .with(ParamField::Omega2, 0.0)
            .unwrap()
            .with(ParamField::A, -0.1)
            .unwrap()
            .with(ParamField::M, 0.1)
            .unwrap()
            .with(ParamField::X0, -0.2)
            .unwrap()
    );
}

#[test]
fn zooming_computes_the_atlas_over_the_part_shown_and_a_double_click_goes_back() {
    let params = Preset::TiltedEight.params();
    let mut h = harness(params);
    h.run_steps(8);
    let transform = h.state().atlas_view().transform().unwrap();
    // Zoom about (60 rad/s, 0) by 8×: the wedge of the astroid fills the view.
    h.hover_at(transform.position_from_point(&PlotPoint::new(60.0, 0.0)));
    h.run_steps(1);
    h.event(egui::Event::Zoom(8.0));
    h.run_steps(2);
    fill(&mut h);
    let view = h.state().atlas_view();
    let (x, y) = view.axes().unwrap();
    let (x_span, y_span) = (x.values[256] - x.values[0], y.values[256] - y.values[0]);
    assert!(x_span < 15.0 && y_span < 0.03, "{x_span} × {y_span}");
    assert!(x.values[0] < 60.0 && 60.0 < x.values[256]);
    // Still physics, cell by cell (and the fold still on the astroid).
    let (four, two) = assert_cells_are_physics(&h, &params);
    assert!(
        four > 5000 && two > 5000,
        "{four} cells with 4, {two} with 2"
    );
    let view = h.state().atlas_view();
    let folds = view
        .curves()
        .iter()
        .filter(|c| c.kind == TransitionKind::Fold);
    for &[omega2, a] in folds.flat_map(|c| c.points.iter()) {
        let p = params
            .with(ParamField::Omega2, omega2)
            .unwrap()
            .with(ParamField::A, a)
            .unwrap();
        let c = Coefficients::from_params(&p);
        let m = astroid_measure(c.lambda().unwrap(), c.psi().unwrap());
        assert!((m - 1.0).abs() < 1e-9, "ω2 = {omega2}, a = {a}: {m}");
    }
    // Zooming set no parameter.
    assert_eq!(*h.state().sim().params(), params);
    // A double click: the slider ranges again.
    let transform = h.state().atlas_view().transform().unwrap();
    let centre = transform.frame().center();
    h.event(egui::Event::PointerMoved(centre));
    for _ in 0..2 {
        for pressed in [true, false] {
            h.event(egui::Event::PointerButton {
                pos: centre,
                button: egui::PointerButton::Primary,
                pressed,
                modifiers: egui::Modifiers::NONE,
            });
        }
    }
    h.run_steps(3);
    let (x, y) = h.state().atlas_view().axes().unwrap();
    assert_eq!((x.values[0], x.values[256]), (0.0, 80.0));
    assert_eq!((y.values[0], y.values[256]), (-0.1, 0.1));
}

fn shown(h: &Harness<'_, GyrorotorApp>, view: ViewKind) -> bool {
    h.state().shown_views().iter().any(|(v, _)| *v == view)
}

#[test]
fn the_atlas_computes_in_the_app_s_logic_only_while_shown_and_follows_what_changed_meanwhile() {
    let params = Preset::TiltedEight.params();
    let mut h = standard(params);
    // The standard layout holds the atlas in a tab behind V(φ): no atlas is computed.
    assert!(h.state().view().layout.contains(ViewKind::Atlas));
    h.run_steps(30);
    assert!(!shown(&h, ViewKind::Atlas));
    assert_eq!(h.state().atlas_view().atlases_started(), 0);
    assert_eq!(h.state().atlas_view().progress(), 0.0);
    // Shown: it fills in over frames, each cell the regime physics gives.
    h.state_mut().show_view(ViewKind::Atlas);
    let frames = fill(&mut h);
    assert!(frames > 2, "filled in over {frames} frames");
    assert_eq!(h.state().atlas_view().atlases_started(), 1);
    assert_cells_are_physics(&h, &params);
    // Behind its tab again while another parameter changes: nothing is computed meanwhile,
    // and the atlas shown afterwards is the one of the parameters as they are then.
    h.state_mut().show_view(ViewKind::Potential);
    h.run_steps(2);
    assert!(!shown(&h, ViewKind::Atlas));
    let changed = params.with(ParamField::E, 0.05).unwrap();
    h.state_mut().push_intent(Intent::SetParams(changed));
    h.run_steps(20);
    assert_eq!(h.state().atlas_view().atlases_started(), 1);
    h.state_mut().show_view(ViewKind::Atlas);
    fill(&mut h);
    assert_eq!(h.state().atlas_view().atlases_started(), 2);
    assert_eq!(
        h.state().atlas_view().base().unwrap().get(ParamField::E),
        changed.get(ParamField::E)
    );
    assert_cells_are_physics(&h, &changed);
}
