//! The free support in the app (physics.md §7): the mode switch, the live free trajectories,
//! the reduced portrait, the invariants' read-out, links, saved settings, set()/state(), and
//! the 3D view's support angle.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use eframe::egui;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use egui_plot::PlotPoint;
use gyrorotor::app::link::{LinkState, parse_query, to_query};
use gyrorotor::app::script::{ScriptState, SetCommand};
use gyrorotor::app::{GyrorotorApp, Settings, settings_from_storage};
use gyrorotor::physics::free_support::{
    DEFAULT_J2_KG_M2, Dop853Free, FreeState, FreeSupport, Support,
};
use gyrorotor::physics::geometry::world_from_support;
use gyrorotor::physics::integrators::AdaptiveOptions;
use gyrorotor::physics::reactions::free_bearing_reactions;
use gyrorotor::physics::reduced::ReducedSystem;
use gyrorotor::physics::{ParamField, Params, Preset, State, bearing_reactions};
use gyrorotor::scene::overlays::params_at_rate;
use gyrorotor::scene::placement::{Part, scene_pose, scene_pose_with_reactions};
use gyrorotor::sim::{FreeTrajectory, Intent, Sim, reduced_portrait_curves};
use gyrorotor::ui::scene_view::scene_inputs;

const SIZE: [f32; 2] = [1600.0, 1000.0];

fn harness(settings: Settings) -> Harness<'static, GyrorotorApp> {
    Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None))
}

fn free(j2_kg_m2: f64) -> Support {
    Support::Free { j2_kg_m2 }
}

/// The reduced system of a free trajectory started at (φ1, φ1') with φ2'(0) = ω2.
fn reduced_at(params: Params, j2: f64, ic: State) -> ReducedSystem {
    let support = FreeSupport::new(params, j2).unwrap();
    let y0 = FreeState::start(&params, ic.phi_rad, ic.dphi_rad_per_s);
    ReducedSystem::new(support, support.p2(&y0))
}

/// The free trajectories of the sim's (each trajectory's, with a free support).
fn free_trajectories(sim: &Sim) -> Vec<&FreeTrajectory> {
    sim.trajectories().iter().filter_map(|t| t.free()).collect()
}

#[test]
fn switching_to_free_shows_the_reduced_portrait() {
    let settings = Settings::default();
    let params = settings.params;
    let first = settings.initial_conditions[0];
    let mut h = harness(settings);
    h.run_steps(2);
    assert_eq!(h.state().sim().support(), Support::Driven);
    assert!(h.query_by_label_contains("relative equilibria").is_none());
    h.get_by_label("free").click();
    h.run_steps(3);
    let sim = h.state().sim();
    assert_eq!(sim.support(), free(DEFAULT_J2_KG_M2));
    let mode = sim.free_mode().unwrap();
    assert_eq!(free_trajectories(sim).len(), sim.trajectories().len());
    // Every trajectory restarted as a free one from its start, φ2'(0) = ω2.
    for (f, t) in free_trajectories(sim).into_iter().zip(sim.trajectories()) {
        assert_eq!(
            f.initial,
            FreeState::start(&params, t.initial.phi_rad, t.initial.dphi_rad_per_s)
        );
    }
    // The portrait is the reduced system's at the selected (first) trajectory's p2.
    let expected = reduced_at(params, DEFAULT_J2_KG_M2, first);
    assert_eq!(sim.selected(), Some(0));
    assert_eq!(mode.reduced().p2(), expected.p2());
    assert_eq!(mode.reduced().equilibria(), expected.equilibria());
    assert!(!expected.equilibria().is_empty());
    assert_eq!(sim.curves(), &reduced_portrait_curves(&expected));
    assert_ne!(sim.curves().separatrices, Vec::new());
    // The panel lists the relative equilibria with their kinds and support rates.
    h.get_by_label_contains(&format!("at p2 = {:.6} kg m²/s", expected.p2()));
    for e in expected.equilibria().iter() {
        h.get_by_label_contains(&format!(
            "φ* = {:+.4} rad ({:+.1}°), {}, W = {:.3} rad/s",
            e.phi_rad,
            e.phi_rad.to_degrees(),
            e.kind.name(),
            e.omega2_rad_per_s
        ));
    }
    // The potential view shows U_eff [J]; the driven-only views say so.
    h.get_by_label_contains("U_eff(φ) [J] of the reduced system");
    assert!(h.query_by_label("V(φ) [1/s²]").is_none());
    h.get_by_label_contains("driven support only");
    // Back to driven: the driven portrait again.
    h.get_by_label("driven").click();
    h.run_steps(3);
    assert_eq!(h.state().sim().support(), Support::Driven);
    assert!(h.state().sim().free_mode().is_none());
    h.get_by_label("V(φ) [1/s²]");
}

#[test]
fn selecting_another_trajectory_moves_the_portrait_to_its_p2() {
    let params = Preset::FigureEight.params();
    let ics = [State::new(0.3, 0.0), State::new(1.0, 4.0)];
    let mut sim = Sim::new(params, &ics);
    sim.apply(Intent::SetSupport(free(0.01)));
    sim.apply(Intent::Select(1));
    let expected = reduced_at(params, 0.01, ics[1]);
    let mode = sim.free_mode().unwrap();
    assert_eq!(mode.reduced().p2(), expected.p2());
    assert_ne!(expected.p2(), reduced_at(params, 0.01, ics[0]).p2());
    assert_eq!(mode.reduced().equilibria(), expected.equilibria());
}

#[test]
fn a_click_in_free_mode_starts_a_free_trajectory_that_matches_dop853() {
    let mut h = harness(Settings {
        initial_conditions: Vec::new(),
        support: free(0.01),
        ..Settings::default()
    });
    h.run_steps(3);
    let transform = h.state().phase_plane_transform().unwrap();
    let pos = transform.position_from_point(&PlotPoint::new(0.5, 3.0));
    common::click(&mut h, pos, egui::PointerButton::Primary);
    let sim = h.state().sim();
    assert_eq!(sim.trajectories().len(), 1);
    let f = free_trajectories(sim)[0];
    let ic = sim.trajectories()[0].initial;
    assert!((ic.phi_rad - 0.5).abs() < 0.05 && (ic.dphi_rad_per_s - 3.0).abs() < 0.2);
    let params = *sim.params();
    let y0 = FreeState::start(&params, ic.phi_rad, ic.dphi_rad_per_s);
    assert_eq!(f.initial, y0);
    assert_eq!(y0.dphi2_rad_per_s, params.omega2_rad_per_s());
    // Exactly 1 s of it: back to the start, paused, 100 steps of 10 ms.
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.state_mut().push_intent(Intent::Reset);
    for _ in 0..100 {
        h.state_mut().push_intent(Intent::Step);
    }
    h.run_steps(1);
    let sim = h.state().sim();
    let f = sim.selected_free().unwrap();
    assert_eq!(f.steps(), 1000);
    let support = FreeSupport::new(params, 0.01).unwrap();
    let mut reference =
        Dop853Free::new(support, 0.0, y0, AdaptiveOptions::with_tolerance(1e-13)).unwrap();
    let exact = reference.advance_to(1.0).unwrap();
    let y = f.state();
    assert!(
        (y.phi1_rad - exact.phi1_rad).abs() < 1e-9,
        "φ1 {} vs {}",
        y.phi1_rad,
        exact.phi1_rad
    );
    assert!((y.phi2_rad - exact.phi2_rad).abs() < 1e-9);
    assert!((y.dphi1_rad_per_s - exact.dphi1_rad_per_s).abs() < 1e-8);
    // The disc's record the views read shows the same φ1.
    let t = &sim.trajectories()[0];
    assert_eq!(t.state().phi_rad, y.phi1_rad);
    assert_eq!(t.t_s(), 1.0);
    assert!(t.history().back().unwrap().t_s > 0.99);
}

#[test]
fn a_huge_j2_gives_the_driven_motion() {
    let params = Preset::FigureEight.params();
    let ics = [State::new(1.0, 0.0), State::new(0.1, 9.0)];
    let mut driven = Sim::new(params, &ics);
    let mut freed = Sim::new(params, &ics);
    freed.apply(Intent::SetSupport(free(1.0e6)));
    for _ in 0..120 {
        driven.advance(1.0 / 60.0);
        freed.advance(1.0 / 60.0);
    }
    for (d, f) in driven.trajectories().iter().zip(freed.trajectories()) {
        assert_eq!(d.steps(), 2000);
        assert_eq!(f.steps(), 2000);
        let (a, b) = (d.state(), f.state());
        assert!(
            (a.phi_rad - b.phi_rad).abs() < 1e-7,
            "φ {} vs {}",
            a.phi_rad,
            b.phi_rad
        );
        assert!((a.dphi_rad_per_s - b.dphi_rad_per_s).abs() < 1e-7);
    }
    // The support still turns at ω2 to within 1e-6 of it.
    let f = freed.selected_free().unwrap();
    let w = params.omega2_rad_per_s();
    assert!((f.state().dphi2_rad_per_s - w).abs() < 1e-6 * w);
}

#[test]
fn the_invariants_shown_stay_within_1e_9_over_10_s() {
    let mut h = harness(Settings {
        support: free(0.01),
        rate: 8.0,
        ..Settings::default()
    });
    // 10 s of physics at ×8: 75 frames of 1/60 s.
    h.run_steps(76);
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.run_steps(2);
    let state = ScriptState::of(h.state_mut(), 0, &[]);
    assert_eq!(state.support, "free");
    assert_eq!(state.j2, Some(0.01));
    assert!(state.t >= 10.0, "t = {}", state.t);
    assert_eq!(
        state.trajectories.len(),
        Settings::default().initial_conditions.len()
    );
    for t in &state.trajectories {
        assert!(t.energy_drift < 1e-9, "E drift {}", t.energy_drift);
        assert!(t.p2_drift.unwrap() < 1e-9, "p2 drift {:?}", t.p2_drift);
        assert!(t.phi2.unwrap().abs() > 100.0, "the support turned");
        assert!(t.dphi2.unwrap() > 0.0);
        assert!(t.energy_j.unwrap() > 0.0);
    }
    // The controls' read-out shows the selected one's.
    let sim = h.state().sim();
    let f = sim.selected_free().unwrap();
    h.get_by_label_contains(&format!(
        "E = {:.6} J, |ΔE|/scale {:.1e} · p2 = {:.6} kg m²/s, |Δp2|/scale {:.1e}",
        f.energy0_j(),
        f.energy_drift(),
        f.p2(),
        f.p2_drift()
    ));
    // φ2'(t) is drawn under φ(t) (the time series is in the standard layout).
    h.get_by_label_contains("φ2' [rad/s]");
}

#[test]
fn free_trajectories_do_not_depend_on_the_frame_rate() {
    let run = |fps: f64, rate: f64, wall_s: f64| {
        let mut s = Sim::new(
            Preset::FigureEight.params(),
            &[State::new(1.0, 0.0), State::new(0.0, 20.0)],
        );
        s.apply(Intent::SetSupport(free(0.01)));
        s.apply(Intent::SetRate(rate));
        for _ in 0..(wall_s * fps).round() as usize {
            s.advance(1.0 / fps);
        }
        s
    };
    let a = run(30.0, 1.0, 2.0);
    let b = run(144.0, 1.0, 2.0);
    let c = run(60.0, 8.0, 0.25);
    let fa = free_trajectories(&a);
    for other in [&b, &c] {
        let fb = free_trajectories(other);
        for (x, y) in fa.iter().zip(fb) {
            assert_eq!(x.steps(), 2000);
            assert_eq!(x.state(), y.state(), "bit-identical");
            assert_eq!(x.history(), y.history());
        }
        for (x, y) in a.trajectories().iter().zip(other.trajectories()) {
            assert_eq!(x.history(), y.history());
        }
    }
    // Each is the free trajectory stepped on its own.
    let mut alone = FreeTrajectory::new(
        *a.free_mode().unwrap().support(),
        FreeState::start(&Preset::FigureEight.params(), 1.0, 0.0),
    );
    alone.advance(2000);
    assert_eq!(alone.state(), fa[0].state());
}

#[test]
fn parameter_changes_and_edits_restart_the_free_trajectories() {
    let params = Preset::FigureEight.params();
    let mut sim = Sim::new(params, &[State::new(1.0, 0.0)]);
    sim.apply(Intent::SetSupport(free(0.01)));
    sim.advance(0.05);
    let faster = params.with(ParamField::Omega2, 30.0).unwrap();
    sim.apply(Intent::SetParams(faster));
    let f = sim.selected_free().unwrap();
    assert_eq!(f.steps(), 0);
    assert_eq!(f.initial.dphi2_rad_per_s, 30.0, "φ2'(0) = the new ω2");
    sim.apply(Intent::AddTrajectory(State::new(0.2, 1.0)));
    sim.apply(Intent::MoveInitial {
        index: 0,
        to: State::new(-0.5, 0.0),
    });
    let frees = free_trajectories(&sim);
    assert_eq!(frees.len(), 2);
    assert_eq!(frees[0].initial.phi1_rad, -0.5);
    assert_eq!(frees[1].initial.phi1_rad, 0.2);
    assert_eq!(sim.selected(), Some(1));
    sim.apply(Intent::Remove(0));
    assert_eq!(free_trajectories(&sim).len(), 1);
    assert_eq!(free_trajectories(&sim)[0].initial.phi1_rad, 0.2);
    // An invalid J2 leaves the support as it is, with a notice.
    sim.apply(Intent::SetSupport(free(-1.0)));
    assert_eq!(sim.support(), free(0.01));
    assert!(
        sim.notice()
            .unwrap()
            .contains("allowed range is [0, 1000000] kg m²")
    );
}

#[test]
fn the_3d_view_turns_the_support_at_phi2() {
    let params = Preset::FigureEight
        .params()
        .with(ParamField::A, 0.05)
        .unwrap();
    let mut sim = Sim::new(params, &[State::new(1.0, 0.0)]);
    sim.apply(Intent::SetSupport(free(0.001)));
    for _ in 0..45 {
        sim.advance(1.0 / 60.0);
    }
    let y = sim.selected_free().unwrap().state();
    let t_s = sim.selected_free().unwrap().t_s();
    // With so light a support φ2 is not ω2 t.
    assert!((y.phi2_rad - params.omega2_rad_per_s() * t_s).abs() > 1e-3);
    let (p, state) = scene_inputs(&sim, false);
    let (disc, phi2) = (state.disc, state.phi2_rad);
    assert_eq!(phi2, y.phi2_rad);
    assert_eq!(disc, State::new(y.phi1_rad, y.dphi1_rad_per_s));
    assert_eq!(state.dphi2_rad_per_s, y.dphi2_rad_per_s);
    assert_eq!(
        p,
        *sim.params(),
        "the parameters as they are (φ2' is the state's)"
    );
    // The ω2 arrow is drawn at φ2'.
    assert_eq!(
        params_at_rate(&p, state.dphi2_rad_per_s).omega2_rad_per_s(),
        y.dphi2_rad_per_s
    );
    let pose = scene_pose(&p, disc, phi2);
    let arm = pose.parts.iter().find(|p| p.part == Part::Arm).unwrap();
    // The arm runs from the axis along the support's y axis, turned by φ2.
    let along = arm.world_from_mesh.matrix3.z_axis.normalize();
    let expected = world_from_support(phi2)
        .transform_vector3(glam::DVec3::Y * params.a_m().signum())
        .normalize();
    assert!((along - expected).length() < 1e-12, "{along} vs {expected}");
    // In the rotating frame the support stands still.
    assert_eq!(scene_inputs(&sim, true).1.phi2_rad, 0.0);
    // The driven support turns at ω2 t.
    let mut driven = Sim::new(params, &[State::new(1.0, 0.0)]);
    driven.advance(0.05);
    let t_s = driven.selected_trajectory().unwrap().t_s();
    assert!(t_s > 0.0);
    assert_eq!(
        scene_inputs(&driven, false).1.phi2_rad,
        params.omega2_rad_per_s() * t_s
    );
}

/// The 3D view's reaction with a free support counts the support's acceleration φ2'' (§7):
/// it is `free_bearing_reactions` at the selected state, and differs from the formula at a
/// steady ω2 = φ2' by the Euler terms m φ2'' (−(a + d sin φ), x0 + e cos β, 0) where so
/// light a support swings.
#[test]
fn the_3d_view_s_reaction_counts_the_support_s_acceleration() {
    let params = Preset::FigureEight
        .params()
        .with(ParamField::A, 0.05)
        .unwrap();
    let mut sim = Sim::new(params, &[State::new(1.0, 0.0)]);
    sim.apply(Intent::SetSupport(free(0.001)));
    for _ in 0..45 {
        sim.advance(1.0 / 60.0);
    }
    let f = sim.selected_free().unwrap();
    let y = f.state();
    let (_, ddphi2) = f.support().accelerations(&y);
    assert!(ddphi2.abs() > 1.0, "φ2'' = {ddphi2}");
    let shown = sim.reactions_now();
    assert_eq!(shown, free_bearing_reactions(f.support(), &y));
    let (p, state) = scene_inputs(&sim, false);
    let (disc, phi2) = (state.disc, state.phi2_rad);
    let steady = bearing_reactions(&params_at_rate(&p, state.dphi2_rad_per_s), disc);
    let euler = (shown.force_n - steady.force_n).length();
    assert!(
        euler > 1e-3 * shown.force_n.length(),
        "{shown:?} vs {steady:?}"
    );
    // The arrow's size is the reaction shown.
    let pose = scene_pose_with_reactions(&p, disc, phi2, &shown);
    assert!((pose.reaction_n - shown.force_n.length()).abs() <= 1e-12 * pose.reaction_n);
}

/// With a free support the potential view shows U_eff(φ) [J], and its tab says so; back on
/// the driven support it is V(φ) again. The layout's names are untouched.
#[test]
fn the_potential_tab_is_titled_by_what_it_shows() {
    let mut h = harness(Settings::default());
    h.run_steps(2);
    assert!(h.query_by_label("Potential V(φ)").is_some());
    assert!(h.query_by_label("Effective potential U_eff(φ)").is_none());
    h.get_by_label("free").click();
    h.run_steps(3);
    assert!(h.state().sim().free_mode().is_some());
    assert!(h.query_by_label("Effective potential U_eff(φ)").is_some());
    assert!(h.query_by_label("Potential V(φ)").is_none());
    // The Views menu names it so too.
    h.get_by_label("views").click();
    h.run_steps(2);
    assert_eq!(
        h.query_all_by_label("Effective potential U_eff(φ)").count(),
        2,
        "the tab and the menu's check box"
    );
    assert!(h.query_by_label("Potential V(φ)").is_none());
    h.key_press(egui::Key::Escape);
    h.run_steps(2);
    h.get_by_label("driven").click();
    h.run_steps(3);
    assert!(h.state().sim().free_mode().is_none());
    assert!(h.query_by_label("Potential V(φ)").is_some());
    assert!(h.query_by_label("Effective potential U_eff(φ)").is_none());
}

#[test]
fn links_carry_the_support() {
    let base = Settings::default();
    let state = LinkState {
        settings: Settings {
            support: free(0.25),
            ..Settings::default()
        },
        running: true,
    };
    let query = to_query(&state);
    assert_eq!(query, "support=free&j2=0.25");
    let (back, warnings) = parse_query(&query, &base);
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(back, state);
    // The default J2 is not written; driven writes nothing.
    let default_j2 = LinkState {
        settings: Settings {
            support: free(DEFAULT_J2_KG_M2),
            ..Settings::default()
        },
        running: true,
    };
    assert_eq!(to_query(&default_j2), "support=free");
    assert_eq!(parse_query("support=free", &base).0, default_j2);
    assert_eq!(
        parse_query("support=driven", &base).0.settings.support,
        Support::Driven
    );
    // A link without physics keeps the saved support.
    let saved = Settings {
        support: free(3.0),
        ..Settings::default()
    };
    assert_eq!(parse_query("rate=2", &saved).0.settings.support, free(3.0));
    // Every J2 digit survives.
    let odd = LinkState {
        settings: Settings {
            support: free(0.1 + 0.2),
            ..Settings::default()
        },
        running: true,
    };
    assert_eq!(parse_query(&to_query(&odd), &base).0, odd);
}

#[test]
fn bad_support_values_in_a_link_warn_and_keep_the_rest() {
    let base = Settings::default();
    let (state, warnings) = parse_query("support=free&j2=-1&e=0.05", &base);
    assert_eq!(state.settings.support, free(DEFAULT_J2_KG_M2));
    assert_eq!(state.settings.params.e_m(), 0.05);
    let w = warnings.joined();
    assert!(
        w.contains("j2=-1 ignored: out of range; allowed range is [0, 1000000] kg m²"),
        "{w}"
    );
    let (state, warnings) = parse_query("j2=0.5&e=0.05", &base);
    assert_eq!(state.settings.support, Support::Driven);
    assert_eq!(state.settings.params.e_m(), 0.05);
    assert!(
        warnings
            .joined()
            .contains("j2=0.5 ignored: only with support=free")
    );
    let (state, warnings) = parse_query("support=loose&e=0.05", &base);
    assert_eq!(state.settings.support, Support::Driven);
    assert_eq!(state.settings.params.e_m(), 0.05);
    assert!(
        warnings
            .joined()
            .contains("support=loose ignored: allowed: driven, free")
    );
    let (state, warnings) = parse_query("support=free&j2=abc", &base);
    assert_eq!(state.settings.support, free(DEFAULT_J2_KG_M2));
    assert!(warnings.joined().contains("j2=abc ignored: not a number"));
    // The app shows them and starts free.
    let (app, _) = GyrorotorApp::from_storage_and_query(None, "support=free&j2=2e6");
    assert_eq!(app.sim().support(), free(DEFAULT_J2_KG_M2));
    assert!(app.notice().unwrap().contains("j2=2e6 ignored"));
}

#[test]
fn saved_settings_carry_the_support_and_a_bad_j2_falls_back_alone() {
    let settings = Settings {
        support: free(0.5),
        rate: 2.0,
        ..Settings::default()
    };
    let json = serde_json::to_string(&settings).unwrap();
    assert!(json.contains("\"support\":\"free\"") && json.contains("\"j2_kg_m2\":0.5"));
    let (back, notice) = settings_from_storage(Some(&json));
    assert_eq!(notice, None);
    assert_eq!(back, settings);
    // Older saves have no support: driven, silently.
    let driven = serde_json::to_string(&Settings::default()).unwrap();
    assert!(driven.contains("\"support\":\"driven\""));
    let old = driven.replace(",\"support\":\"driven\"", "");
    assert!(!old.contains("support"));
    assert_eq!(
        settings_from_storage(Some(&old)),
        (Settings::default(), None)
    );
    // A bad J2: the default J2, the rest kept, and the notice names it.
    let bad = json.replace("\"j2_kg_m2\":0.5", "\"j2_kg_m2\":-3");
    let (back, notice) = settings_from_storage(Some(&bad));
    assert_eq!(back.support, free(DEFAULT_J2_KG_M2));
    assert_eq!(back.rate, 2.0);
    assert_eq!(back.params, settings.params);
    let notice = notice.unwrap();
    assert!(notice.contains("j2_kg_m2") && notice.contains("allowed range is [0, 1000000] kg m²"));
    let bad = json.replace("\"support\":\"free\"", "\"support\":7");
    let (back, notice) = settings_from_storage(Some(&bad));
    assert_eq!(back.support, Support::Driven);
    assert_eq!(back.rate, 2.0);
    assert!(notice.unwrap().contains("allowed: driven, free"));
    // The app restores it.
    let app = GyrorotorApp::from_settings(settings.clone(), None);
    assert_eq!(app.settings(), settings);
}

#[test]
fn set_and_state_carry_the_support() {
    let mut app = GyrorotorApp::from_settings(Settings::default(), None);
    let (cmd, warnings) = SetCommand::parse(&serde_json::json!({"support": "free", "j2": 0.02}));
    assert!(warnings.is_empty(), "{warnings:?}");
    app.apply_script(&cmd, &[]);
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| app);
    h.run_steps(2);
    assert_eq!(h.state().sim().support(), free(0.02));
    let state = ScriptState::of(h.state_mut(), 0, &[]);
    assert_eq!(state.support, "free");
    assert_eq!(state.j2, Some(0.02));
    let sim = h.state().sim();
    let mode = sim.free_mode().unwrap();
    assert_eq!(state.reduced_p2, Some(mode.reduced().p2()));
    let rel = state.relative_equilibria.as_ref().unwrap();
    assert_eq!(rel.len(), mode.reduced().equilibria().len());
    for (entry, f) in state.trajectories.iter().zip(free_trajectories(sim)) {
        assert_eq!(entry.phi2, Some(f.state().phi2_rad));
        assert_eq!(entry.dphi2, Some(f.state().dphi2_rad_per_s));
        assert_eq!(entry.p2, Some(f.p2()));
        assert_eq!(entry.energy_j, Some(f.energy0_j()));
    }
    let json = serde_json::to_value(&state).unwrap();
    assert_eq!(json["support"], "free");
    assert!(json["trajectories"][0]["phi2"].is_number());
    // A bad j2 warns and the rest applies.
    let (cmd, warnings) = SetCommand::parse(&serde_json::json!({"j2": -5, "params": {"e": 0.05}}));
    assert_eq!(cmd.j2_kg_m2, None);
    assert_eq!(cmd.fields, vec![(ParamField::E, 0.05)]);
    assert!(
        warnings
            .joined()
            .contains("set: j2 = -5 ignored: out of range; allowed range is [0, 1000000] kg m²"),
        "{}",
        warnings.joined()
    );
    let (_, warnings) = SetCommand::parse(&serde_json::json!({"j2": "heavy"}));
    assert!(warnings.joined().contains("not a number"));
    let (_, warnings) = SetCommand::parse(&serde_json::json!({"support": "loose"}));
    assert!(warnings.joined().contains("allowed: \"driven\", \"free\""));
    // j2 alone makes the support free at that J2; support: driven goes back.
    let (cmd, _) = SetCommand::parse(&serde_json::json!({"j2": 4.0}));
    assert_eq!(
        cmd.support_intent(Support::Driven),
        Some(Intent::SetSupport(free(4.0)))
    );
    let (cmd, _) = SetCommand::parse(&serde_json::json!({"support": "free"}));
    assert_eq!(cmd.support_intent(free(4.0)), None, "unchanged");
    let (cmd, _) = SetCommand::parse(&serde_json::json!({"support": "driven"}));
    assert_eq!(
        cmd.support_intent(free(4.0)),
        Some(Intent::SetSupport(Support::Driven))
    );
    // The driven state has nulls.
    let mut driven = GyrorotorApp::from_settings(Settings::default(), None);
    let state = ScriptState::of(&mut driven, 0, &[]);
    assert_eq!(state.support, "driven");
    assert_eq!(state.j2, None);
    assert_eq!(state.trajectories[0].phi2, None);
}

#[test]
fn the_read_out_shows_the_free_integrator_s_own_step() {
    // A fast start: the free support's own rule asks for two Gauss–Legendre sub-steps per ms.
    let params = Preset::TiltedEight.params();
    let start = State::new(0.5, 120.0);
    let mut h = harness(Settings {
        params,
        initial_conditions: vec![start],
        support: free(DEFAULT_J2_KG_M2),
        ..Settings::default()
    });
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.run_steps(2);
    let t = h.state().sim().selected_trajectory().unwrap();
    let n = t.free().unwrap().substeps();
    assert_eq!(n, 2, "the start is fast enough to sub-step");
    assert_eq!(t.live_step_s(), 1e-3 / f64::from(n));
    let step = format!(
        "Gauss–Legendre symplectic, 4th order (free support, J2 = {DEFAULT_J2_KG_M2} kg m²), step {:.3} µs ({n} per ms)",
        1e3 / f64::from(n)
    );
    h.get_by_label_contains(&step);
}

/// The parameters of the case `each_field_of_set_applies_whole_or_not_at_all` found (CI seed
/// 936072129205275611): a disc 836 m off its shaft on a support of J2 = 0.01 kg m² at
/// ω2 = 2952 rad/s. The free support's step rule asks for 10⁵ Gauss–Legendre sub-steps a tick
/// at rest and 2·10⁷ at φ1' = 7·10⁵ rad/s; a frame used to take at least one whole tick of
/// every trajectory (52 of them there: the app hung).
fn far_out_disc() -> Params {
    Preset::FigureEight
        .params()
        .with(ParamField::E, 836.0120008223254)
        .unwrap()
        .with(ParamField::Omega2, 2951.8120142575503)
        .unwrap()
}

#[test]
fn a_tick_split_over_frames_gives_the_whole_tick_s_motion_bit_for_bit() {
    let params = far_out_disc();
    let support = FreeSupport::new(params, DEFAULT_J2_KG_M2).unwrap();
    let start = FreeState::start(&params, 0.1, 0.0);
    let mut whole = FreeTrajectory::new(support, start);
    let mut split = FreeTrajectory::new(support, start);
    let n = whole.substeps();
    assert!(n > 10_000, "{n} sub-steps a tick");
    whole.advance(12);
    for _ in 0..12 {
        // Pieces that straddle the reductions every 1024 sub-steps.
        while split.substeps_left_in_tick() > 0 {
            let taken = split.step_within_tick(7919);
            assert!(taken <= 7919 && taken > 0);
        }
        assert!(split.in_tick());
        split.finish_tick();
        assert!(!split.in_tick());
    }
    assert_eq!(split.steps(), whole.steps());
    let (a, b) = (whole.state(), split.state());
    for (x, y) in [
        (a.phi1_rad, b.phi1_rad),
        (a.phi2_rad, b.phi2_rad),
        (a.dphi1_rad_per_s, b.dphi1_rad_per_s),
        (a.dphi2_rad_per_s, b.dphi2_rad_per_s),
    ] {
        assert_eq!(x.to_bits(), y.to_bits());
    }
    assert_eq!(whole.history(), split.history());
    // Half a tick, then whole ticks: the tick in progress is finished first.
    let mut resumed = FreeTrajectory::new(support, start);
    resumed.step_within_tick(u64::from(n) / 2);
    resumed.advance(12);
    assert_eq!(resumed.steps(), whole.steps());
    assert_eq!(resumed.state().phi1_rad.to_bits(), a.phi1_rad.to_bits());
}

#[test]
fn a_free_support_too_stiff_for_a_tick_a_frame_slows_playback_and_never_hangs() {
    let params = far_out_disc();
    let starts = vec![
        State::new(871651.552819472, 666669.9278985058),
        State::new(-316253.5327484418, 990866.2816049628),
        State::new(0.1, 0.0),
    ];
    let mut h = harness(Settings {
        params,
        initial_conditions: starts,
        support: free(DEFAULT_J2_KG_M2),
        ..Settings::default()
    });
    h.run_steps(5);
    let sim = h.state().sim();
    let slow = sim.slowdown().expect("playback slowed");
    assert!(slow.substeps_per_tick > 10_000_000, "{slow:?}");
    assert!(slow.effective_rate < 1e-3, "{slow:?}");
    // Five frames of at most the frame's budget: not one whole tick yet, but the work goes on.
    assert_eq!(sim.trajectories()[0].steps(), 0);
    h.get_by_label_contains("Playback slowed to");
}
