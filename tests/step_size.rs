//! The fixed step chosen from the coefficients (issue 9, item 3): the stability limit of the
//! force-gradient scheme, the energy error of the chosen step over every kind of orbit and
//! the whole allowed parameter range, and the live simulation at stiff parameters.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use common::params::any_params;
use gyrorotor::physics::integrators::step_size::{
    ACCEPTED_H_OMEGA, ENERGY_ERROR_GOAL, STABILITY_H_OMEGA, largest_accepted_step_s,
    stiffness_bound, substeps_for_orbit,
};
use gyrorotor::physics::integrators::{
    ForceGradient4, StateWithForce, integrate_symplectic_samples,
};
use gyrorotor::physics::{
    Coefficients, ParamField, ParamValues, Params, PhasePortrait, Preset, State,
};
use gyrorotor::sim::{
    DT_S, HISTORY_EVERY_STEPS, Intent, MAX_SUBSTEPS_PER_FRAME, REDUCE_EVERY_SUBSTEPS, Sim,
};
use proptest::prelude::*;

/// Half the trace of the scheme's one-step matrix for φ'' = −ω² φ at h ω = x (in the
/// variables (φ, φ'/ω)); the scheme is stable where it lies in (−1, 1).
fn half_trace(x: f64) -> f64 {
    let kick = |m: [[f64; 2]; 2], k: f64| {
        [
            [m[0][0], m[0][1]],
            [m[1][0] - k * x * m[0][0], m[1][1] - k * x * m[0][1]],
        ]
    };
    let drift = |m: [[f64; 2]; 2], d: f64| {
        [
            [m[0][0] + d * x * m[1][0], m[0][1] + d * x * m[1][1]],
            [m[1][0], m[1][1]],
        ]
    };
    let mut m = [[1.0, 0.0], [0.0, 1.0]];
    m = kick(m, 1.0 / 6.0);
    m = drift(m, 0.5);
    m = kick(m, 2.0 / 3.0 * (1.0 - x * x / 24.0));
    m = drift(m, 0.5);
    m = kick(m, 1.0 / 6.0);
    0.5 * (m[0][0] + m[1][1])
}

#[test]
fn stability_limit_is_two_root_three() {
    assert!((STABILITY_H_OMEGA - 2.0 * 3f64.sqrt()).abs() < 1e-15);
    // Stable below (the trace reaches −2 exactly at the limit), unstable just above.
    // (It touches −1 quadratically: the deviation at a relative distance 1e-3 is ~1.6e-7.)
    assert!(half_trace(STABILITY_H_OMEGA * (1.0 - 1e-3)) > -1.0);
    assert!(half_trace(STABILITY_H_OMEGA * (1.0 + 1e-3)) < -1.0);
    for k in 1..1000 {
        let x = STABILITY_H_OMEGA * k as f64 / 1000.0;
        assert!(half_trace(x).abs() <= 1.0, "h ω = {x}");
    }
    // The same, integrating a linear oscillator with the real integrator: bounded below the
    // limit, growing beyond it.
    let omega = 1.0e3;
    let oscillator = Coefficients {
        k_g: 0.0,
        k_c: -omega * omega, // V = (ω²/2) sin²φ ≈ ω² φ²/2 for small φ
        k_a: 0.0,
    };
    let amplitude_after = |h_omega: f64| {
        let fg = ForceGradient4::new(oscillator, h_omega / omega);
        fg.steps(State::new(1e-9, 0.0), 2000).phi_rad.abs()
    };
    assert!(amplitude_after(0.99 * STABILITY_H_OMEGA) < 1e-8);
    assert!(amplitude_after(1.05 * STABILITY_H_OMEGA) > 1e-3);
}

/// The worst relative energy error |E − E0| / (|k_g| + |k_c| + |k_a|) over `ticks` ticks of
/// 1 ms at the step the sim and the CLI choose for this orbit, taking whole turns out of φ
/// where the live simulation does (every [`REDUCE_EVERY_SUBSTEPS`] sub-steps of a tick and
/// at every history point), or, with `reduce` false, never.
fn energy_error_at_chosen_step_reducing(
    c: Coefficients,
    y0: State,
    ticks: u64,
    reduce: bool,
) -> (f64, State) {
    use std::f64::consts::{PI, TAU};
    let n = substeps_for_orbit(&c, y0, DT_S);
    let fg = ForceGradient4::new(c, DT_S / f64::from(n));
    let e0 = c.energy(y0);
    let scale = c.scale();
    let mut y = fg.prepare(y0);
    let mut turns = 0.0;
    let mut take_turns_out = |y: &mut StateWithForce| {
        if reduce && y.state.phi_rad.abs() > PI {
            let k = (y.state.phi_rad / TAU).round();
            y.state.phi_rad -= k * TAU;
            turns += k;
        }
    };
    let mut worst: f64 = 0.0;
    for tick in 1..=ticks {
        for k in 1..=n {
            y = fg.step(y);
            if k % REDUCE_EVERY_SUBSTEPS == 0 && k < n {
                take_turns_out(&mut y);
            }
        }
        worst = worst.max((c.energy(y.state) - e0).abs() / scale);
        if tick % HISTORY_EVERY_STEPS == 0 {
            take_turns_out(&mut y);
        }
    }
    let end = State::new(y.state.phi_rad + TAU * turns, y.state.dphi_rad_per_s);
    (worst, end)
}

/// [`energy_error_at_chosen_step_reducing`] as the live simulation runs it.
fn energy_error_at_chosen_step(c: Coefficients, y0: State, ticks: u64) -> f64 {
    energy_error_at_chosen_step_reducing(c, y0, ticks, true).0
}

/// Starts covering each kind of orbit of a portrait: near each centre, halfway and close to
/// each separatrix, round the eights, and rotations slow and fast.
fn starts(p: &PhasePortrait) -> Vec<State> {
    let c = &p.coefficients;
    let omega = stiffness_bound(c).sqrt();
    let mut out = vec![
        State::new(0.0, 0.1 * omega),
        State::new(0.0, 3.0 * omega),
        State::new(1.0, -10.0 * omega),
    ];
    for e in p.equilibria.iter() {
        out.push(State::new(e.phi_rad + 0.01, 0.0));
        out.push(State::new(e.phi_rad + 0.5, 0.0));
        out.push(State::new(e.phi_rad, 1e-3 * omega));
        out.push(State::new(e.phi_rad, 0.7 * omega));
    }
    out
}

#[test]
fn chosen_step_keeps_the_energy_error_within_the_goal_for_the_presets_and_the_stiff_edge() {
    let stiff = Preset::FigureEight
        .params()
        .with(ParamField::Omega2, 1e4)
        .and_then(|p| p.with(ParamField::Beta, 90.0))
        .unwrap();
    let mut worst: f64 = 0.0;
    for params in Preset::ALL.map(Preset::params).into_iter().chain([stiff]) {
        let c = Coefficients::from_params(&params);
        let p = PhasePortrait::new(c);
        for y0 in starts(&p) {
            // Several periods of the fastest motion, at least 2 s.
            let omega = stiffness_bound(&c).sqrt();
            let ticks = ((40.0 / omega / DT_S) as u64).max(2000);
            let err = energy_error_at_chosen_step(c, y0, ticks);
            assert!(err <= ENERGY_ERROR_GOAL, "{params:?} {y0:?}: {err:e}");
            worst = worst.max(err);
        }
    }
    println!("worst relative energy error at the chosen step: {worst:.2e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn chosen_step_keeps_the_goal_over_the_whole_range(
        p in any_params(),
        phi in -3.2f64..3.2,
        dphi_rel in -3.0f64..3.0,
    ) {
        let c = Coefficients::from_params(&p);
        prop_assume!(c.scale() > 0.0);
        let omega = stiffness_bound(&c).sqrt();
        let y0 = State::new(phi, dphi_rel * omega);
        // 20 natural periods (bounded to keep the test short where ω is tiny).
        let ticks = ((20.0 * std::f64::consts::TAU / omega / DT_S) as u64).clamp(10, 50_000);
        let err = energy_error_at_chosen_step(c, y0, ticks);
        prop_assert!(err <= ENERGY_ERROR_GOAL, "{:?} {:?}: {:e}", p, y0, err);
    }
}

/// The case a random run of the property test found (before φ was reduced inside a tick): a
/// 1.33 µm disc far off the axis at the top speed, turning at 6.95e8 rad/s, 7.7e6 sub-steps a
/// tick. Unreduced, φ reached 7.7e6 rad over the 10 ticks, and its rounding (ulp ≈ 1e-9 rad,
/// a random energy error of k_a · 1e-9 a step over 7.7e7 steps) gave a relative energy error
/// of 2.5e-6 against the 1e-6 goal; the step itself is right (the error at it, reduced, is
/// 5.8e-8, and 16× smaller at half the step: fourth order).
#[test]
fn the_fast_rotation_a_random_run_found_keeps_the_goal() {
    let params = Params::new(ParamValues {
        e_m: 1.33e-6,
        r_m: 1e-6,
        beta_deg: 90.0,
        a_m: 1000.0,
        omega2_rad_per_s: 1e4,
        g_m_per_s2: 0.0,
        ..Preset::FigureEight.params().values()
    })
    .unwrap();
    let c = Coefficients::from_params(&params);
    let y0 = State::new(0.0, 6.95e8);
    let n = substeps_for_orbit(&c, y0, DT_S);
    assert!(n > 100 * REDUCE_EVERY_SUBSTEPS, "{n} sub-steps a tick");
    let ticks = 10;
    let (reduced, end) = energy_error_at_chosen_step_reducing(c, y0, ticks, true);
    assert!(reduced <= 0.1 * ENERGY_ERROR_GOAL, "{reduced:e}");
    // The cause, for the record: the same sub-steps without the reductions lose the goal.
    let (unreduced, _) = energy_error_at_chosen_step_reducing(c, y0, ticks, false);
    assert!(unreduced > ENERGY_ERROR_GOAL, "{unreduced:e}");
    // The live simulation (each tick spread over frames) takes the same sub-steps, reduced at
    // the same places: the same state, bit for bit, and the goal.
    let mut sim = Sim::new(params, &[y0]);
    while sim.trajectories()[0].steps() < ticks {
        sim.advance(1.0 / 60.0);
    }
    let t = &sim.trajectories()[0];
    assert_eq!(t.steps(), ticks);
    assert_eq!(t.state(), end);
    assert!(
        t.energy_drift(&c) <= 0.1 * ENERGY_ERROR_GOAL,
        "{:e}",
        t.energy_drift(&c)
    );
    println!("reduced {reduced:.2e}, unreduced {unreduced:.2e}");
}

/// Rotations much faster than √max|V''| at the stiff edge, where the step follows the top speed:
/// a rotation sees V's harmonics at |φ'| (k_g, k_a) and 2|φ'| (k_c's sin 2φ), and the error at
/// the chosen step is largest where k_c dominates (measured over p/ω from 0.3 to 100 and each
/// shape of V: 2.8e-7 with k_c alone against 7e-8 with k_a alone), still within the goal.
#[test]
fn fast_rotations_keep_the_goal_at_the_stiff_edge() {
    let stiff = |e_m: f64, beta_deg: f64, a_m: f64| {
        Params::new(ParamValues {
            e_m,
            beta_deg,
            a_m,
            omega2_rad_per_s: 1e4,
            ..Preset::FigureEight.params().values()
        })
        .unwrap()
    };
    // k_c > 0 dominating, k_c < 0 alone (e = 0, β = 0: k_c = −ω2²), k_a dominating.
    let mut worst: f64 = 0.0;
    for params in [
        stiff(0.04, 90.0, 0.0),
        stiff(0.0, 0.0, 0.0),
        stiff(0.04, 90.0, 0.5),
    ] {
        let c = Coefficients::from_params(&params);
        let omega = stiffness_bound(&c).sqrt();
        assert!(omega > 1e3, "{c:?}");
        for rel in [1.5, 3.0, 10.0, 30.0] {
            for phi in [0.0, 0.8, 2.1, -1.3] {
                for sign in [1.0, -1.0] {
                    let y0 = State::new(phi, sign * rel * omega);
                    // At least 40 turns (and 2 ticks).
                    let turns_s = 40.0 * std::f64::consts::TAU / (rel * omega);
                    let ticks = ((turns_s / DT_S).ceil() as u64).max(2);
                    let err = energy_error_at_chosen_step(c, y0, ticks);
                    assert!(err <= 0.5 * ENERGY_ERROR_GOAL, "{params:?} {y0:?}: {err:e}");
                    worst = worst.max(err);
                }
            }
        }
    }
    println!("worst relative energy error of fast rotations at the stiff edge: {worst:.2e}");
}

/// Fast rotations at stiff parameters, a few thousand sub-steps a tick: the lockstep path
/// (whole ticks, four trajectories at a time) and the path that spreads a tick over frames
/// (taken when all the trajectories' sub-steps of one tick exceed a frame's budget) reduce φ at
/// the same sub-steps: the same motion bit for bit, within the energy goal, with the whole
/// turns counted (φ continuous, as far as the speed carries it).
#[test]
fn fast_rotations_with_many_sub_steps_are_the_same_on_both_paths() {
    let params = Params::new(ParamValues {
        e_m: 1e-4,
        r_m: 1e-4,
        beta_deg: 90.0,
        a_m: 0.01,
        omega2_rad_per_s: 1e4,
        g_m_per_s2: 9.81,
        ..Preset::FigureEight.params().values()
    })
    .unwrap();
    let c = Coefficients::from_params(&params);
    let omega = stiffness_bound(&c).sqrt();
    let fast: Vec<State> = (0..5)
        .map(|k| State::new(0.3 * k as f64, (2.0 + 0.5 * k as f64) * omega))
        .collect();
    let per_trajectory: Vec<u32> = fast
        .iter()
        .map(|y| substeps_for_orbit(&c, *y, DT_S))
        .collect();
    assert!(
        per_trajectory.iter().all(|&n| n > REDUCE_EVERY_SUBSTEPS)
            && per_trajectory.iter().sum::<u32>() < 20_000,
        "{per_trajectory:?}"
    );
    // Enough slow company to make one tick more than a frame may take.
    let mut crowded = fast.clone();
    crowded.extend((0..60).map(|k| State::new(0.01 * f64::from(k), 2.0 * omega)));
    let ticks = 40;
    let run = |ics: &[State]| {
        let mut sim = Sim::new(params, ics);
        while sim.trajectories()[0].steps() < ticks {
            sim.advance(DT_S); // a tick a call (or part of one)
        }
        sim
    };
    let lockstep = run(&fast);
    let spread = run(&crowded);
    assert!(
        spread.substeps_per_tick() > MAX_SUBSTEPS_PER_FRAME,
        "one tick fits a frame"
    );
    for (k, (a, b)) in lockstep
        .trajectories()
        .iter()
        .zip(spread.trajectories())
        .enumerate()
    {
        assert_eq!(a.steps(), b.steps());
        assert_eq!(a.state(), b.state(), "trajectory {k}");
        assert!(
            a.energy_drift(&c) <= ENERGY_ERROR_GOAL,
            "{:e}",
            a.energy_drift(&c)
        );
        // φ continuous, every turn counted: the CLI's sampled run (its own reductions, every
        // 1024 steps from the start) at the same step ends at the same angle.
        let mut samples = Vec::new();
        integrate_symplectic_samples(c, fast[k], a.t_s(), 2, a.step_s(), &mut samples);
        let reference = samples[1].state;
        assert!(reference.phi_rad.abs() > 1e3, "{reference:?}");
        assert!(
            (a.state().phi_rad - reference.phi_rad).abs() < 1e-6,
            "{:?} against {reference:?}",
            a.state()
        );
    }
}

#[test]
fn largest_accepted_step_is_where_h_omega_is_one() {
    let c = Coefficients::from_params(&Preset::FigureEight.params());
    let h = largest_accepted_step_s(&c).unwrap();
    assert!((h * stiffness_bound(&c).sqrt() - ACCEPTED_H_OMEGA).abs() < 1e-12);
    const { assert!(ACCEPTED_H_OMEGA < STABILITY_H_OMEGA) };
    let constant = Coefficients {
        k_g: 0.0,
        k_c: 0.0,
        k_a: 0.0,
    };
    assert_eq!(largest_accepted_step_s(&constant), None);
}

fn stiff_sim(trajectories: usize) -> Sim {
    let params = Preset::FigureEight
        .params()
        .with(ParamField::Omega2, 1e4)
        .and_then(|p| p.with(ParamField::Beta, 90.0))
        .unwrap();
    let ics: Vec<State> = (0..trajectories)
        .map(|k| State::new(0.1 + 0.2 * k as f64, 0.0))
        .collect();
    Sim::new(params, &ics)
}

#[test]
fn the_live_simulation_sub_steps_stiff_parameters() {
    let mut sim = stiff_sim(3);
    assert!(sim.step_s() < DT_S, "sub-steps: {}", sim.step_s());
    for _ in 0..60 {
        sim.advance(1.0 / 60.0);
    }
    let c = sim.portrait().coefficients;
    for t in sim.trajectories() {
        let drift = t.energy_drift(&c);
        assert!(drift <= ENERGY_ERROR_GOAL, "drift {drift:e}");
        assert!(t.substeps() > 1);
    }
    // The read-out's step is the smallest in use.
    let smallest = sim
        .trajectories()
        .iter()
        .map(|t| t.step_s())
        .fold(f64::INFINITY, f64::min);
    assert_eq!(sim.step_s(), smallest);
}

#[test]
fn stiff_runs_are_bit_identical_at_any_frame_rate_and_playback_rate() {
    let run = |fps: f64, rate: f64, wall_s: f64| {
        let mut s = stiff_sim(2);
        s.apply(Intent::SetRate(rate));
        for _ in 0..(wall_s * fps).round() as usize {
            s.advance(1.0 / fps);
        }
        s
    };
    let a = run(30.0, 1.0, 0.5);
    let b = run(144.0, 1.0, 0.5);
    let c = run(60.0, 0.25, 2.0);
    for ((ta, tb), tc) in a
        .trajectories()
        .iter()
        .zip(b.trajectories())
        .zip(c.trajectories())
    {
        assert_eq!(ta.steps(), 500);
        assert_eq!(ta.state(), tb.state());
        assert_eq!(ta.state(), tc.state());
    }
}

#[test]
fn playback_slows_and_says_so_where_a_frame_cannot_take_the_work() {
    let mut sim = stiff_sim(100);
    let per_tick = sim.substeps_per_tick();
    // ×8 at 60 frames/s asks for 133 ticks a frame: more than the budget.
    assert!(
        per_tick * 133 > MAX_SUBSTEPS_PER_FRAME,
        "{per_tick} sub-steps per tick"
    );
    sim.apply(Intent::SetRate(8.0));
    let ticks = sim.advance(1.0 / 60.0);
    assert!(ticks * per_tick <= MAX_SUBSTEPS_PER_FRAME);
    let slow = sim.slowdown().unwrap();
    assert!(slow.effective_rate < slow.requested_rate);
    assert_eq!(slow.requested_rate, 8.0);
    // Soft parameters: no slowdown.
    let mut soft = Sim::new(Preset::FigureEight.params(), &[State::new(1.0, 0.0)]);
    soft.advance(1.0 / 60.0);
    assert_eq!(soft.slowdown(), None);
    assert_eq!(soft.step_s(), DT_S);
}

/// The stiffest corner of the allowed range: a 1 µm disc far off the axis (a = 1000 m) at
/// ω2 = 10⁴ rad/s has √max|V''| ≈ 10⁸ rad/s: one 1 ms tick needs ~10⁶ sub-steps, more than a
/// frame may take. The tick is spread over frames, and the motion is still the same whatever
/// the frames.
#[test]
fn a_tick_too_big_for_one_frame_is_spread_over_frames() {
    let params = Params::new(ParamValues {
        e_m: 0.7e-6,
        r_m: 1e-6,
        a_m: 1e3,
        omega2_rad_per_s: 1e4,
        ..Preset::FigureEight.params().values()
    })
    .unwrap();
    let ics = [State::new(0.3, 0.0), State::new(-1.0, 0.0)];
    let per_tick = Sim::new(params, &ics).substeps_per_tick();
    assert!(per_tick > 4 * MAX_SUBSTEPS_PER_FRAME, "{per_tick}");
    let run = |fps: f64, frames: usize| {
        let mut s = Sim::new(params, &ics);
        let mut ticks = 0;
        for _ in 0..frames {
            ticks += s.advance(1.0 / fps);
            let slow = s.slowdown().unwrap();
            assert!(slow.effective_rate < 0.01, "{slow:?}");
        }
        (s, ticks)
    };
    let (a, ticks_a) = run(60.0, 4 * (per_tick / MAX_SUBSTEPS_PER_FRAME + 1) as usize);
    let (b, ticks_b) = run(144.0, 4 * (per_tick / MAX_SUBSTEPS_PER_FRAME + 1) as usize);
    assert!(ticks_a >= 3, "{ticks_a} ticks");
    assert_eq!(
        ticks_a, ticks_b,
        "the budget, not the frame time, sets the pace"
    );
    let c = a.portrait().coefficients;
    for (ta, tb) in a.trajectories().iter().zip(b.trajectories()) {
        assert_eq!(ta.state(), tb.state());
        assert!(
            ta.energy_drift(&c) <= ENERGY_ERROR_GOAL,
            "{:e}",
            ta.energy_drift(&c)
        );
    }
    // The same sub-steps as one long uninterrupted run of the integrator.
    let step_s = a.trajectories()[0].step_s();
    let n = u64::from(a.trajectories()[0].substeps()) * ticks_a;
    let alone = ForceGradient4::new(c, step_s).steps(ics[0], n);
    assert_eq!(a.trajectories()[0].steps(), ticks_a);
    let mut tracked = a.trajectories()[0].state();
    // The sim keeps φ within a turn between history points; compare modulo whole turns.
    tracked.phi_rad -=
        (tracked.phi_rad - alone.phi_rad).div_euclid(std::f64::consts::TAU) * std::f64::consts::TAU;
    assert!((tracked.phi_rad - alone.phi_rad).abs() < 1e-12);
    assert_eq!(tracked.dphi_rad_per_s, alone.dphi_rad_per_s);
}
