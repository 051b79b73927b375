//! The live simulation: time is fixed-step, independent of frame rate and playback rate.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use gyrorotor::physics::{Params, Preset, State};
use gyrorotor::sim::{DT_S, Intent, Sim};

fn sim() -> Sim {
    Sim::new(
        Preset::FigureEight.params(),
        &[
            State::new(1.0, 0.0),
            State::new(0.1, 9.0),
            State::new(0.0, 20.0),
        ],
    )
}

/// Runs `wall_s` seconds of wall time in frames of `1/fps`; returns the final states and the
/// recorded histories.
fn run(fps: f64, rate: f64, wall_s: f64) -> Sim {
    let mut s = sim();
    s.apply(Intent::SetRate(rate));
    let frames = (wall_s * fps).round() as usize;
    for _ in 0..frames {
        s.advance(1.0 / fps);
    }
    s
}

#[test]
fn same_trajectory_at_30_and_144_fps() {
    let a = run(30.0, 1.0, 3.0);
    let b = run(144.0, 1.0, 3.0);
    for (ta, tb) in a.trajectories().iter().zip(b.trajectories()) {
        assert_eq!(ta.steps(), 3000, "3 s of physics at 1 ms");
        assert_eq!(ta.steps(), tb.steps());
        assert_eq!(ta.state(), tb.state(), "bit-identical");
        assert_eq!(ta.history(), tb.history());
    }
}

#[test]
fn same_trajectory_at_every_playback_rate() {
    // ×1/8 for 16 s of wall time and ×8 for 0.25 s both give 2 s of physics.
    let slow = run(60.0, 0.125, 16.0);
    let fast = run(60.0, 8.0, 0.25);
    let normal = run(60.0, 1.0, 2.0);
    for ((a, b), c) in slow
        .trajectories()
        .iter()
        .zip(fast.trajectories())
        .zip(normal.trajectories())
    {
        assert_eq!(a.steps(), 2000);
        assert_eq!(a.state(), b.state());
        assert_eq!(a.state(), c.state());
    }
}

#[test]
fn pause_and_step_are_deterministic() {
    let mut a = sim();
    let mut b = sim();
    a.apply(Intent::SetRunning(false));
    b.apply(Intent::SetRunning(false));
    assert_eq!(a.advance(1.0), 0, "paused: no steps");
    for _ in 0..7 {
        a.apply(Intent::Step);
    }
    b.apply(Intent::SetRunning(true));
    for _ in 0..7 {
        b.advance(gyrorotor::sim::SINGLE_STEP_STEPS as f64 * DT_S);
    }
    for (ta, tb) in a.trajectories().iter().zip(b.trajectories()) {
        assert_eq!(ta.steps(), 70);
        assert_eq!(ta.state(), tb.state());
    }
}

#[test]
fn trajectories_follow_the_integrator_and_conserve_energy() {
    let s = run(60.0, 1.0, 10.0);
    let c = s.portrait().coefficients;
    for t in s.trajectories() {
        assert!(t.energy_drift(&c) < 1e-9, "drift {}", t.energy_drift(&c));
        // φ is continuous: the rotation has turned many times.
        assert!(
            (t.state().phi_rad - t.wrapped_state().phi_rad).rem_euclid(std::f64::consts::TAU)
                < 1e-9
                || (t.state().phi_rad - t.wrapped_state().phi_rad)
                    .rem_euclid(std::f64::consts::TAU)
                    > std::f64::consts::TAU - 1e-9
        );
    }
    let rotation = &s.trajectories()[2];
    assert!(rotation.state().phi_rad > 150.0, "{:?}", rotation.state());
    // It agrees with an independent accurate integration.
    let exact = {
        use gyrorotor::physics::integrators::{AdaptiveOptions, Dop853};
        let mut d = Dop853::new(
            c,
            0.0,
            State::new(0.1, 9.0),
            AdaptiveOptions::with_tolerance(1e-13),
        )
        .unwrap();
        d.advance_to(10.0).unwrap()
    };
    let live = s.trajectories()[1].state();
    assert!(
        (live.phi_rad - exact.phi_rad).abs() < 1e-7,
        "{live:?} vs {exact:?}"
    );
}

#[test]
fn parameters_restart_trajectories_and_intents_edit_them() {
    let mut s = run(60.0, 1.0, 1.0);
    assert!(s.trajectories()[0].steps() > 0);
    let p = Preset::TiltedEight.params();
    s.apply(Intent::SetParams(p));
    assert_eq!(s.params(), &p);
    assert!(
        s.trajectories()
            .iter()
            .all(|t| t.steps() == 0 && t.state() == t.initial)
    );
    assert_eq!(s.portrait().equilibria.len(), 4);
    s.apply(Intent::AddTrajectory(State::new(0.5, 0.5)));
    assert_eq!(s.trajectories().len(), 4);
    assert_eq!(s.selected(), Some(3));
    s.apply(Intent::MoveInitial {
        index: 3,
        to: State::new(-0.5, 0.0),
    });
    assert_eq!(s.trajectories()[3].initial, State::new(-0.5, 0.0));
    s.apply(Intent::Remove(0));
    assert_eq!(s.trajectories().len(), 3);
    assert_eq!(s.selected(), Some(2), "selection follows its trajectory");
    s.apply(Intent::AddTrajectory(State::new(f64::NAN, 0.0)));
    assert_eq!(s.trajectories().len(), 3);
    assert!(s.notice().is_some());
    s.apply(Intent::Clear);
    assert!(s.trajectories().is_empty());
    assert_eq!(s.selected(), None);
    // Same parameters: nothing restarts.
    let q: Params = *s.params();
    s.apply(Intent::AddTrajectory(State::new(1.0, 0.0)));
    s.advance(0.5);
    s.apply(Intent::SetParams(q));
    assert!(s.trajectories()[0].steps() > 0);
}
