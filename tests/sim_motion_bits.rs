//! The live step of every motion (constant ω2, a programmed ramp and modulation, the free
//! support) is the same at 30 and 144 frames/s, and the same bits as recorded before the
//! support's motion became one type (`physics::motion`): a digest of every trajectory's
//! steps, state and history (with the free support's (φ1, φ2, φ1', φ2') and its own history),
//! through additions, moves, removals, selections and a reset in the middle of the run.

#![allow(clippy::unwrap_used)] // tests may unwrap

use gyrorotor::physics::free_support::Support;
use gyrorotor::physics::{Drive, ParamValues, Params, Preset, State};
use gyrorotor::sim::{Intent, Sim};

/// FNV-1a over 64-bit words.
#[derive(Clone, Copy)]
struct Digest(u64);

impl Digest {
    fn new() -> Self {
        Self(0xcbf2_9ce4_8422_2325)
    }
    fn word(&mut self, w: u64) {
        for b in w.to_le_bytes() {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn f(&mut self, x: f64) {
        self.word(x.to_bits());
    }
}

fn params() -> Params {
    Params::new(ParamValues {
        a_m: 0.0005,
        omega2_rad_per_s: 20.0,
        ..Preset::FigureEight.params().values()
    })
    .unwrap()
}

fn digest(sim: &Sim) -> u64 {
    let mut d = Digest::new();
    d.word(sim.substeps_per_tick());
    d.f(sim.step_s());
    d.word(sim.programme_tick());
    let c = sim.portrait().coefficients;
    for t in sim.trajectories() {
        d.word(t.steps());
        d.word(u64::from(t.substeps()));
        d.f(t.step_s());
        let s = t.state();
        d.f(s.phi_rad);
        d.f(s.dphi_rad_per_s);
        let w = t.wrapped_state();
        d.f(w.phi_rad);
        d.f(w.dphi_rad_per_s);
        d.f(t.t_s());
        d.f(t.programme_t_s());
        for h in t.history() {
            d.f(h.t_s);
            d.f(h.phi_rad);
            d.f(h.dphi_rad_per_s);
        }
        if let Some(f) = t.free() {
            d.word(u64::from(f.substeps()));
            d.word(f.steps());
            let y = f.state();
            for x in [y.phi1_rad, y.phi2_rad, y.dphi1_rad_per_s, y.dphi2_rad_per_s] {
                d.f(x);
            }
            d.f(f.energy_drift());
            d.f(f.p2_drift());
            for h in f.history() {
                d.f(h.t_s);
                d.f(h.state.phi1_rad);
                d.f(h.state.phi2_rad);
                d.f(h.state.dphi1_rad_per_s);
                d.f(h.state.dphi2_rad_per_s);
            }
        } else {
            d.f(t.energy_drift(&c));
        }
    }
    if let Some(m) = sim.free_mode() {
        d.f(m.reduced().p2());
    }
    d.0
}

/// Runs `wall_s` seconds of frames at `fps` under `motion`, with edits at fixed frames of
/// wall time (the same physics time at every frame rate).
fn run(motion: &[Intent], fps: f64) -> u64 {
    let mut sim = Sim::new(
        params(),
        &[
            State::new(0.01, 0.0),
            State::new(1.0, 3.0),
            State::new(-2.0, 12.0),
            State::new(0.0, 25.0),
        ],
    );
    for &i in motion {
        sim.apply(i);
    }
    let frames = (3.0 * fps).round() as usize;
    let edits = [
        (0.5, Intent::AddTrajectory(State::new(0.3, -4.0))),
        (1.0, Intent::Select(1)),
        (
            1.0,
            Intent::MoveInitial {
                index: 2,
                to: State::new(2.5, 1.0),
            },
        ),
        (1.5, Intent::Remove(0)),
        (2.0, Intent::Reset),
        (2.5, Intent::AddTrajectory(State::new(-1.0, 30.0))),
    ];
    for frame in 0..frames {
        for &(at_s, intent) in &edits {
            // Whole frames at both rates: the same tick of the clock.
            if frame == (at_s * fps).round() as usize {
                sim.apply(intent);
            }
        }
        sim.advance(1.0 / fps);
    }
    digest(&sim)
}

fn motions() -> [(&'static str, Vec<Intent>, u64); 4] {
    [
        ("constant", vec![], 0x14f2_6b3b_159a_0f42),
        (
            "ramp",
            vec![Intent::SetDrive(Drive::Ramp {
                omega2_end_rad_per_s: 50.0,
                duration_s: 10.0,
            })],
            0xd62b_5aa2_f498_14af,
        ),
        (
            "modulated",
            vec![Intent::SetDrive(Drive::Modulated {
                depth: 0.3,
                omega_rad_per_s: 7.0,
            })],
            0xc11e_a8fd_1e38_736e,
        ),
        (
            "free",
            vec![Intent::SetSupport(Support::Free { j2_kg_m2: 0.01 })],
            0xa97b_7da6_8191_b7ee,
        ),
    ]
}

#[test]
fn every_motion_steps_the_same_bits_at_30_and_144_frames_per_second() {
    for (name, intents, recorded) in motions() {
        let a = run(&intents, 30.0);
        let b = run(&intents, 144.0);
        println!("{name}: {a:#018x}");
        assert_eq!(a, b, "{name}: bit-identical at 30 and 144 frames/s");
        assert_eq!(a, recorded, "{name}: the bits recorded before the redesign");
    }
}
