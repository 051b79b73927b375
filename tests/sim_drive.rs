//! The live simulation under a programmed support speed ω2(t) (physics.md §9): still
//! independent of frame rate and playback rate, the same numbers as the fixed-step
//! integrator it uses, accurate against DOP853, and the constant programme is the old sim.

#![allow(clippy::unwrap_used)] // tests may unwrap

use gyrorotor::physics::integrators::{
    AdaptiveOptions, Dop853, integrate_driven_symplectic_samples,
};
use gyrorotor::physics::{Drive, DrivenCoefficients, ParamValues, Params, Preset, State};
use gyrorotor::sim::{DT_S, Intent, Sim};

/// physics.md §9's check: a = 0.5 mm, ω2 = 20 rad/s.
fn params() -> Params {
    Params::new(ParamValues {
        a_m: 0.0005,
        omega2_rad_per_s: 20.0,
        ..Preset::FigureEight.params().values()
    })
    .unwrap()
}

const RAMP: Drive = Drive::Ramp {
    omega2_end_rad_per_s: 50.0,
    duration_s: 10.0,
};

fn starts() -> [State; 3] {
    [
        State::new(0.01, 0.0),
        State::new(1.0, 3.0),
        State::new(-2.0, 12.0),
    ]
}

fn driven_sim(drive: Drive) -> Sim {
    let mut s = Sim::new(params(), &starts());
    s.apply(Intent::SetDrive(drive));
    s
}

fn run(drive: Drive, fps: f64, rate: f64, wall_s: f64) -> Sim {
    let mut s = driven_sim(drive);
    s.apply(Intent::SetRate(rate));
    for _ in 0..(wall_s * fps).round() as usize {
        s.advance(1.0 / fps);
    }
    s
}

#[test]
fn driven_trajectories_do_not_depend_on_frames_or_rate() {
    let modulated = Drive::Modulated {
        depth: 0.3,
        omega_rad_per_s: 7.0,
    };
    for drive in [RAMP, modulated] {
        let a = run(drive, 30.0, 1.0, 2.0);
        let b = run(drive, 144.0, 1.0, 2.0);
        let c = run(drive, 60.0, 8.0, 0.25);
        assert_eq!(a.drive(), drive);
        for ((ta, tb), tc) in a
            .trajectories()
            .iter()
            .zip(b.trajectories())
            .zip(c.trajectories())
        {
            assert!(ta.drive().is_some());
            assert_eq!(ta.steps(), 2000);
            assert_eq!(ta.state(), tb.state(), "{drive:?}: bit-identical");
            assert_eq!(ta.state(), tc.state(), "{drive:?}: bit-identical");
            assert_eq!(ta.history(), tb.history());
        }
    }
}

#[test]
fn the_live_ramp_is_the_fixed_step_integrator_and_is_accurate() {
    let s = run(RAMP, 60.0, 4.0, 2.5); // 10 s of physics
    let d = DrivenCoefficients::new(&params(), RAMP).unwrap();
    for (t, &y0) in s.trajectories().iter().zip(&starts()) {
        assert_eq!(t.steps(), 10_000);
        let mut out = Vec::new();
        integrate_driven_symplectic_samples(d, y0, 10.0, 2, t.step_s(), &mut out);
        let live = t.state();
        let fixed = out[1].state;
        // The same steps; whole turns are taken out of φ at other instants (every 10 ticks
        // live, every 1024 steps there), so a rotation differs by rounding.
        assert!(
            (live.phi_rad - fixed.phi_rad).abs() < 1e-10
                && (live.dphi_rad_per_s - fixed.dphi_rad_per_s).abs() < 1e-10,
            "{live:?} vs {fixed:?}"
        );
        let mut exact = Dop853::new(d, 0.0, y0, AdaptiveOptions::with_tolerance(1e-13)).unwrap();
        let exact = exact.advance_to(10.0).unwrap();
        let off = (live.phi_rad - exact.phi_rad)
            .abs()
            .max((live.dphi_rad_per_s - exact.dphi_rad_per_s).abs());
        println!(
            "{y0:?}: live vs DOP853 at 1e-13: {off:.1e} (step {:.2e} s)",
            t.step_s()
        );
        assert!(off < 1e-7, "{live:?} vs {exact:?}");
        // The energy reported is the instantaneous one.
        let c50 = d.coefficients_at(10.0);
        assert!((t.energy_now(&c50) - c50.energy(live)).abs() < 1e-9 * c50.scale());
    }
    // §9: the first start ends in the φ > 0 well, φ ≈ 1.09.
    assert!((s.trajectories()[0].state().phi_rad - 1.0883).abs() < 1e-3);
}

#[test]
fn the_constant_programme_is_the_old_simulation() {
    let mut old = Sim::new(params(), &starts());
    let mut new = driven_sim(RAMP);
    new.apply(Intent::SetDrive(Drive::Constant));
    assert_eq!(new.drive(), Drive::Constant);
    assert!(new.driven().is_none());
    for _ in 0..90 {
        old.advance(1.0 / 60.0);
        new.advance(1.0 / 60.0);
    }
    for (a, b) in old.trajectories().iter().zip(new.trajectories()) {
        assert!(b.drive().is_none());
        assert_eq!(a.state(), b.state());
        assert_eq!(a.history(), b.history());
    }
}

#[test]
fn a_bad_programme_is_refused_with_a_notice() {
    let mut s = driven_sim(RAMP);
    s.apply(Intent::SetDrive(Drive::Modulated {
        depth: 1.5,
        omega_rad_per_s: 3.0,
    }));
    assert_eq!(s.drive(), RAMP, "unchanged");
    let notice = s.notice().unwrap();
    assert!(
        notice.contains("mod_depth") && notice.contains("[0, 1)"),
        "{notice}"
    );
    // New parameters keep the programme; new trajectories run under it.
    s.apply(Intent::SetParams(Preset::TiltedEight.params()));
    assert_eq!(s.drive(), RAMP);
    s.apply(Intent::AddTrajectory(State::new(0.2, 0.0)));
    assert!(s.trajectories().iter().all(|t| t.drive().is_some()));
}

/// A ramp so short that one tick of 1 ms takes more sub-steps than a frame may: the tick is
/// spread over frames, and the result is still the fixed-step integrator's.
#[test]
fn a_tick_spread_over_frames_under_a_drive() {
    let drive = Drive::Ramp {
        omega2_end_rad_per_s: 40.0,
        duration_s: 2e-8,
    };
    let y0 = State::new(0.3, 0.0);
    let mut s = Sim::new(params(), &[y0]);
    s.apply(Intent::SetDrive(drive));
    let substeps = s.trajectories()[0].substeps();
    assert!(
        u64::from(substeps) > gyrorotor::sim::MAX_SUBSTEPS_PER_FRAME,
        "{substeps}"
    );
    let mut frames = 0;
    while s.trajectories()[0].steps() < 2 {
        s.advance(1.0 / 60.0);
        frames += 1;
    }
    assert!(frames > 2, "spread over frames");
    let d = DrivenCoefficients::new(&params(), drive).unwrap();
    let mut out = Vec::new();
    integrate_driven_symplectic_samples(d, y0, 2.0 * DT_S, 2, DT_S / f64::from(substeps), &mut out);
    let (live, fixed) = (s.trajectories()[0].state(), out[1].state);
    assert!(
        (live.phi_rad - fixed.phi_rad).abs() < 1e-12
            && (live.dphi_rad_per_s - fixed.dphi_rad_per_s).abs() < 1e-12,
        "{live:?} vs {fixed:?}"
    );
    // The ramp's Euler kick, −k_s Δω2 cos φ in φ' (an impulse over 20 ns), is there.
    let kick = -d.k_s() * 20.0 * y0.phi_rad.cos();
    assert!(
        (live.dphi_rad_per_s - kick).abs() < 0.05 * kick.abs(),
        "{live:?}, kick {kick}"
    );
}

/// A free support has no programme: making the support free turns a programme off (with a
/// notice), and a programme asked for while it is free is refused (with a notice).
#[test]
fn a_free_support_has_no_programme() {
    use gyrorotor::physics::free_support::Support;
    let ramp = Drive::Ramp {
        omega2_end_rad_per_s: 50.0,
        duration_s: 10.0,
    };
    let mut sim = Sim::new(Preset::FigureEight.params(), &[State::new(0.5, 0.0)]);
    sim.apply(Intent::SetDrive(ramp));
    assert_eq!(sim.drive(), ramp);
    sim.apply(Intent::SetSupport(Support::Free { j2_kg_m2: 0.01 }));
    assert_eq!(sim.support(), Support::Free { j2_kg_m2: 0.01 });
    assert_eq!(sim.drive(), Drive::Constant);
    assert!(sim.notice().unwrap().contains("programme is off"));
    sim.apply(Intent::SetDrive(ramp));
    assert_eq!(sim.drive(), Drive::Constant);
    assert!(sim.notice().unwrap().contains("no programme"));
    sim.apply(Intent::SetSupport(Support::Driven));
    sim.apply(Intent::SetDrive(ramp));
    assert_eq!(sim.drive(), ramp);
}
