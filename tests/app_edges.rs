//! The app at the edges of the allowed ranges (issue 9): what it says where V is constant,
//! the step it shows for stiff parameters, and playback that slows and says so.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::orbits::integrated_period;
use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use egui_plot::PlotPoint;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::{
    ParamField, ParamValues, Params, Preset, State, TransitionKind, astroid_measure,
};
use gyrorotor::sim::{DT_S, Intent};
use gyrorotor::ui::layout::ViewKind;

fn harness(settings: Settings) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None))
}

fn settings(values: ParamValues, initial_conditions: Vec<State>) -> Settings {
    Settings {
        params: Params::new(values).unwrap(),
        initial_conditions,
        ..Settings::default()
    }
}

#[test]
fn a_constant_potential_is_said_so() {
    let values = ParamValues {
        e_m: 0.0,
        beta_deg: 90.0,
        ..Preset::FigureEight.params().values()
    };
    let mut h = harness(settings(values, vec![State::new(0.5, 2.0)]));
    h.run_steps(3);
    h.get_by_label("V is constant: every φ is an equilibrium, every motion a uniform rotation");
    // The trajectory turns uniformly: φ' is unchanged, φ advanced by φ' t exactly (to rounding).
    let t = &h.state().sim().trajectories()[0];
    let s = t.state();
    assert_eq!(s.dphi_rad_per_s, 2.0);
    assert!((s.phi_rad - (0.5 + 2.0 * t.t_s())).abs() < 1e-12, "{s:?}");
    assert!(t.t_s() > 0.0);
}

#[test]
fn stiff_parameters_show_their_step_and_keep_the_energy() {
    let values = ParamValues {
        omega2_rad_per_s: 1e4,
        beta_deg: 90.0,
        ..Preset::FigureEight.params().values()
    };
    let mut h = harness(settings(values, vec![State::new(0.1, 0.0)]));
    h.run_steps(30);
    let sim = h.state().sim();
    let t = &sim.trajectories()[0];
    let per_ms = t.substeps();
    assert!(per_ms > 1);
    // The read-out names the step in use.
    h.get_by_label_contains(&format!("({per_ms} per ms)"));
    assert!(t.energy_drift(&sim.portrait().coefficients) <= 1e-6);
    assert_eq!(sim.step_s(), DT_S / f64::from(per_ms));
}

#[test]
fn playback_that_cannot_keep_up_slows_and_says_so() {
    let values = ParamValues {
        omega2_rad_per_s: 1e4,
        beta_deg: 90.0,
        ..Preset::FigureEight.params().values()
    };
    let ics = (0..100).map(|k| State::new(0.01 * k as f64, 0.0)).collect();
    let mut h = harness(settings(values, ics));
    h.state_mut().push_intent(Intent::SetRate(8.0));
    h.run_steps(5);
    h.get_by_label_contains("Playback slowed to ×");
    assert!(h.state().sim().slowdown().is_some());
}

/// Drags the (λ, ψ) point along a straight line, in steps.
fn drag_lambda_psi(h: &mut Harness<'_, GyrorotorApp>, from: [f64; 2], to: [f64; 2]) {
    let transform = h.state().lambda_psi_transform().unwrap();
    let screen = |p: [f64; 2]| transform.position_from_point(&PlotPoint::new(p[0], p[1]));
    common::drag(h, screen(from), screen(to), 10);
}

#[test]
fn dragging_the_lambda_psi_point_across_the_astroid_changes_the_equilibria() {
    let mut h = harness(Settings::default());
    h.run_steps(3);
    let c = h.state().sim().portrait().coefficients;
    let start = [c.lambda().unwrap(), c.psi().unwrap()];
    assert_eq!(
        h.state().sim().portrait().equilibria.len(),
        4,
        "figure eight"
    );
    let target = [1.2, 0.5]; // outside the astroid
    assert!(astroid_measure(target[0], target[1]) > 1.0);
    drag_lambda_psi(&mut h, start, target);
    let sim = h.state().sim();
    let c = sim.portrait().coefficients;
    let (l, s) = (c.lambda().unwrap(), c.psi().unwrap());
    assert!(
        (l - 1.2).abs() < 0.03 && (s - 0.5).abs() < 0.03,
        "(λ, ψ) = ({l}, {s})"
    );
    assert_eq!(
        sim.portrait().equilibria.len(),
        2,
        "outside: two equilibria"
    );
    // Only ω2 and a moved.
    let (before, after) = (Settings::default().params, *sim.params());
    for field in [
        ParamField::E,
        ParamField::R,
        ParamField::Beta,
        ParamField::G,
    ] {
        assert_eq!(before.get(field), after.get(field), "{field}");
    }
    assert!(after.a_m() != 0.0 && after.omega2_rad_per_s() < 40.0);
    // And back inside: four again.
    drag_lambda_psi(&mut h, [l, s], [0.4, 0.1]);
    assert_eq!(h.state().sim().portrait().equilibria.len(), 4);
}

#[test]
fn another_slider_leaves_a_trace_in_the_lambda_psi_map() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    for omega2 in [40.0, 42.0, 44.0, 46.0] {
        let p = h
            .state()
            .sim()
            .params()
            .with(ParamField::Omega2, omega2)
            .unwrap();
        h.state_mut().push_intent(Intent::SetParams(p));
        h.run_steps(2);
    }
    assert_eq!(
        h.state().ui_lambda_psi_trace().len(),
        4,
        "one point per value"
    );
}

#[test]
fn a_click_on_t_of_e_starts_an_orbit_of_that_energy_and_period() {
    let mut h = harness(Settings {
        initial_conditions: vec![],
        ..Settings::default()
    });
    h.state_mut().show_view(ViewKind::PeriodEnergy);
    h.run_steps(3);
    // A point on the libration family about +0.784, halfway up its energy range.
    let (family, point) = {
        let view = h.state().period_energy_view();
        let (family, points) = view
            .curves()
            .find(|(f, _)| f.center_phi_rad.is_some_and(|c| c > 0.5))
            .unwrap();
        (*family, points[points.len() / 2])
    };
    let transform = h.state().period_energy_view().transform().unwrap();
    let pos = transform.position_from_point(&PlotPoint::new(point[0], point[1]));
    let clicked_energy = transform.value_from_position(pos).x;
    common::click(&mut h, pos, egui::PointerButton::Primary);
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), 1, "one trajectory started");
    let c = sim.portrait().coefficients;
    let start = sim.trajectories()[0].initial;
    let scale = c.scale();
    assert!(
        (c.energy(start) - clicked_energy).abs() <= 1e-9 * scale,
        "E = {} vs clicked {clicked_energy}",
        c.energy(start)
    );
    assert!(family.contains_energy(clicked_energy));
    // Its period by integration equals the plotted T(E) at that energy.
    let plotted = sim.portrait().period_s(start).unwrap();
    let measured = integrated_period(c, start, false);
    assert!(
        (measured - plotted).abs() <= 1e-6 * plotted,
        "{measured} vs {plotted}"
    );
}

#[test]
fn dragging_the_bifurcation_cursor_sets_omega2_and_the_portrait_follows() {
    let mut h = harness(Settings::default());
    h.state_mut().show_view(ViewKind::Bifurcation);
    h.run_steps(3);
    // The figure eight's pitchfork is marked, located exactly.
    let transitions = h.state().bifurcation_view().transitions().to_vec();
    let pitchfork = transitions
        .iter()
        .find(|t| t.kind == TransitionKind::Pitchfork)
        .unwrap();
    let p = Preset::FigureEight.params();
    let (s, c) = p.beta_rad().sin_cos();
    let (e, r) = (p.e_m(), p.r_m());
    let analytic = (p.g_m_per_s2() * e * s / (e * e * s * s - r * r * c * c / 4.0)).sqrt();
    assert!((pitchfork.value - analytic).abs() < 1e-9 * analytic);
    // Drag the cursor from ω2 = 40 down to 20 (below the pitchfork): one centre, one saddle.
    let transform = h.state().bifurcation_view().transform().unwrap();
    let screen = |w: f64| transform.position_from_point(&PlotPoint::new(w, 1.0));
    common::drag(&mut h, screen(40.0), screen(20.0), 8);
    let sim = h.state().sim();
    let omega2 = sim.params().omega2_rad_per_s();
    assert!((omega2 - 20.0).abs() < 0.5, "ω2 = {omega2}");
    assert_eq!(sim.portrait().equilibria.len(), 2);
    // Only ω2 moved.
    assert_eq!(sim.params().with(ParamField::Omega2, 40.0).unwrap(), p);
}

#[test]
fn hovering_the_lambda_psi_map_names_the_portrait_there() {
    let mut h = harness(Settings::default());
    h.run_steps(3);
    let transform = h.state().lambda_psi_transform().unwrap();
    h.hover_at(transform.position_from_point(&PlotPoint::new(1.2, 0.5)));
    h.run_steps(60);
    assert!(
        h.get_all_by_label_contains("one-sided separatrix, 2 equilibria")
            .next()
            .is_some()
    );
    h.hover_at(transform.position_from_point(&PlotPoint::new(0.3, -0.1)));
    h.run_steps(60);
    assert!(
        h.get_all_by_label_contains("tilted eight, 4 equilibria")
            .next()
            .is_some()
    );
    // Hovering changes nothing.
    assert_eq!(*h.state().sim().params(), Settings::default().params);
}

#[test]
fn the_bifurcation_view_shows_the_separatrix_energies_against_the_parameter() {
    let mut h = harness(Settings::default());
    h.state_mut().show_view(ViewKind::Bifurcation);
    h.run_steps(3);
    assert!(h.state().bifurcation_view().energies_transform().is_none());
    h.get_by_label("E_sep(p)").click();
    h.run_steps(3);
    let view = h.state().bifurcation_view();
    assert!(view.energies_transform().is_some(), "the strip is shown");
    let curves = view.separatrix_energy_curves().to_vec();
    // The figure eight's ω2 sweep: one saddle below the pitchfork, two above, at different
    // energies (the saddles at 0 and π): three polylines.
    assert_eq!(
        curves.len(),
        3,
        "{:?}",
        curves.iter().map(Vec::len).collect::<Vec<_>>()
    );
    let base = Preset::FigureEight.params();
    let mut checked = 0;
    for curve in &curves {
        for point in curve.iter().step_by(25) {
            let p = base.with(ParamField::Omega2, point[0]).unwrap();
            let portrait = gyrorotor::physics::PhasePortrait::new(
                gyrorotor::physics::Coefficients::from_params(&p),
            );
            let exact = portrait.separatrix_energies.as_slice();
            let scale = portrait.coefficients.scale();
            assert!(
                exact.iter().any(|e| (e - point[1]).abs() <= 1e-9 * scale),
                "ω2 = {}: E_sep {} not among {exact:?}",
                point[0],
                point[1]
            );
            checked += 1;
        }
    }
    assert!(checked >= 16, "{checked}");
    // A click in the strip sets ω2, as in the diagram above it.
    let t = h.state().bifurcation_view().energies_transform().unwrap();
    let pos = t.position_from_point(&PlotPoint::new(20.0, t.bounds().center().y));
    common::click(&mut h, pos, egui::PointerButton::Primary);
    let omega2 = h.state().sim().params().omega2_rad_per_s();
    assert!((omega2 - 20.0).abs() < 0.5, "ω2 = {omega2}");
}
