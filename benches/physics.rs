//! Physics benchmarks (criterion). Run: `cargo bench --bench physics`.
//! Figures are compared as ratios within one run (the machines here are noisy); the plain
//! RK4 step is the in-run baseline for the symplectic step.

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use gyrorotor::physics::integrators::{
    AdaptiveOptions, Dop853, ForceGradient4, Yoshida4, integrate_many_to,
};
use gyrorotor::physics::{Coefficients, ParamField, ParamSweep, PhasePortrait, Preset, State};

fn coefficients() -> Coefficients {
    Coefficients::from_params(&Preset::FigureEight.params())
}

/// Plain fixed-step RK4 on the same equation: the baseline (4 force evaluations a step).
fn rk4_step(c: &Coefficients, y: State, h: f64) -> State {
    let f = |y: State| c.vector_field(y);
    let add = |y: State, k: State, s: f64| {
        State::new(
            y.phi_rad + s * k.phi_rad,
            y.dphi_rad_per_s + s * k.dphi_rad_per_s,
        )
    };
    let k1 = f(y);
    let k2 = f(add(y, k1, 0.5 * h));
    let k3 = f(add(y, k2, 0.5 * h));
    let k4 = f(add(y, k3, h));
    State::new(
        y.phi_rad + h / 6.0 * (k1.phi_rad + 2.0 * k2.phi_rad + 2.0 * k3.phi_rad + k4.phi_rad),
        y.dphi_rad_per_s
            + h / 6.0
                * (k1.dphi_rad_per_s
                    + 2.0 * k2.dphi_rad_per_s
                    + 2.0 * k3.dphi_rad_per_s
                    + k4.dphi_rad_per_s),
    )
}

/// 100 initial conditions on a 10 × 10 grid over φ0 ∈ [−π, π), φ'0 ∈ [−15, 15] rad/s.
fn grid_initial_conditions() -> Vec<State> {
    let mut out = Vec::new();
    for i in 0..10 {
        for j in 0..10 {
            let phi = -std::f64::consts::PI + std::f64::consts::TAU * i as f64 / 10.0;
            let dphi = -15.0 + 30.0 * j as f64 / 9.0;
            out.push(State::new(phi, dphi));
        }
    }
    out
}

fn small(c: &mut Criterion) {
    let k = coefficients();
    c.bench_function("vector_field", |b| {
        let mut y = State::new(0.3, 1.0);
        b.iter(|| {
            let f = k.vector_field(black_box(y));
            y.phi_rad += 1e-9 * f.dphi_rad_per_s;
            f
        })
    });
    let fg = ForceGradient4::new(k, 1e-3);
    c.bench_function("symplectic_step (force-gradient 4A, 2 evaluations)", |b| {
        let mut y = fg.prepare(State::new(0.3, 1.0));
        b.iter(|| {
            y = fg.step(black_box(y));
            y
        })
    });
    c.bench_function(
        "symplectic_step ×8 trajectories in lockstep (force-gradient 4A)",
        |b| {
            let mut ys: Vec<_> = (0..8)
                .map(|i| fg.prepare(State::new(0.1 * i as f64, 1.0)))
                .collect();
            b.iter(|| {
                fg.steps_batch(black_box(&mut ys), 1);
                ys[0]
            })
        },
    );
    let integrator = Yoshida4::new(k, 1e-3);
    c.bench_function("symplectic_step (Yoshida-4, 3 force evaluations)", |b| {
        let mut y = State::new(0.3, 1.0);
        b.iter(|| {
            y = integrator.step(black_box(y));
            y
        })
    });
    c.bench_function("rk4_step baseline (4 force evaluations)", |b| {
        let mut y = State::new(0.3, 1.0);
        b.iter(|| {
            y = rk4_step(&k, black_box(y), 1e-3);
            y
        })
    });
    c.bench_function("equilibria + separatrix energies", |b| {
        b.iter(|| PhasePortrait::new(black_box(k)))
    });
    let portrait = PhasePortrait::new(k);
    c.bench_function("period by quadrature (lobe libration)", |b| {
        b.iter(|| portrait.period_s(black_box(State::new(1.0, 0.0))))
    });
    c.bench_function("period by quadrature (rotation)", |b| {
        b.iter(|| portrait.period_s(black_box(State::new(0.0, 20.0))))
    });
    // The bifurcation diagram of the tilted eight in ω2 over [0, 100] rad/s (issue 10: at most
    // 1 ms for 400 values), and its transitions located exactly.
    let sweep = ParamSweep::new(Preset::TiltedEight.params(), ParamField::Omega2).unwrap();
    let values: Vec<f64> = (0..400).map(|i| 100.0 * f64::from(i) / 399.0).collect();
    let mut diagram = Vec::with_capacity(values.len());
    c.bench_function(
        "bifurcation diagram: equilibria at 400 values of ω2",
        |b| {
            b.iter(|| {
                sweep
                    .equilibria_into(black_box(&values), &mut diagram)
                    .unwrap();
                diagram.len()
            })
        },
    );
    c.bench_function("bifurcation transitions in ω2 ∈ (0, 100)", |b| {
        b.iter(|| sweep.transitions(black_box(0.0), 100.0).unwrap())
    });
    // One frame of the app: recompute the portrait and the separatrix curves (a slider moved)
    // and advance 50 trajectories by 1/60 s at dt = 1 ms (17 steps each).
    let ics: Vec<State> = grid_initial_conditions().into_iter().take(50).collect();
    c.bench_function(
        "app frame: portrait + separatrices + 50 trajectories × 1/60 s",
        |b| {
            let mut states = ics.clone();
            b.iter(|| {
                let portrait = PhasePortrait::new(black_box(k));
                let curves = portrait.separatrix_curves(512);
                let integrator = ForceGradient4::new(portrait.coefficients, 1e-3);
                for y in &mut states {
                    *y = integrator.steps(*y, 17);
                }
                (curves.len(), states[0])
            })
        },
    );
}

fn large(c: &mut Criterion) {
    let k = coefficients();
    let mut group = c.benchmark_group("long runs");
    group.sample_size(10);
    group.measurement_time(Duration::from_secs(20));
    let integrator = ForceGradient4::new(k, 1e-3);
    group.bench_function("1e7 symplectic steps (force-gradient 4A)", |b| {
        b.iter(|| integrator.steps(black_box(State::new(0.3, 1.0)), 10_000_000))
    });
    let ics = grid_initial_conditions();
    let scale = k.scale();
    let mut worst_energy_error: f64 = 0.0;
    group.bench_function(
        "100 trajectories × 100 s adaptive (DOP853, tol 1e-10)",
        |b| {
            b.iter(|| {
                let mut steps = 0;
                for &y0 in &ics {
                    let mut s =
                        Dop853::new(k, 0.0, y0, AdaptiveOptions::with_tolerance(1e-10)).unwrap();
                    let y = s.advance_to(100.0).unwrap();
                    steps += s.steps();
                    worst_energy_error =
                        worst_energy_error.max((k.energy(y) - k.energy(y0)).abs() / scale);
                }
                steps
            })
        },
    );
    group.bench_function(
        "100 trajectories × 100 s adaptive, 4 in lockstep (DOP853, tol 1e-10)",
        |b| {
            let mut out = Vec::with_capacity(ics.len());
            b.iter(|| {
                integrate_many_to(
                    k,
                    &ics,
                    100.0,
                    AdaptiveOptions::with_tolerance(1e-10),
                    &mut out,
                )
                .unwrap();
                out[0]
            })
        },
    );
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    group.bench_function(
        format!(
            "100 trajectories × 100 s adaptive, lockstep on {threads} threads (DOP853, tol 1e-10)"
        ),
        |b| {
            let mut out = Vec::with_capacity(ics.len());
            b.iter(|| {
                gyrorotor::physics::integrators::integrate_many_to_parallel(
                    k,
                    &ics,
                    100.0,
                    AdaptiveOptions::with_tolerance(1e-10),
                    threads,
                    &mut out,
                )
                .unwrap();
                out[0]
            })
        },
    );
    group.finish();
    println!(
        "100 × 100 s adaptive: worst |ΔE| / (|k_g|+|k_c|+|k_a|) at t = 100 s: {worst_energy_error:.3e}"
    );
}

criterion_group!(benches, small, large);
criterion_main!(benches);
