//! Free-support benchmarks (criterion): 20 s of motion, adaptive (DOP853 on the 4-D system)
//! and live (Gauss–Legendre at the app's 1 ms ticks), and the reduced system's analysis.
//! Run: `cargo bench --bench free_support`.

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use gyrorotor::physics::free_support::{
    DEFAULT_J2_KG_M2, Dop853Free, FreeState, FreeSupport, integrate_free_samples, invariant_drift,
};
use gyrorotor::physics::integrators::{AdaptiveOptions, Dop853, Gauss4};
use gyrorotor::physics::reduced::ReducedSystem;
use gyrorotor::physics::{Coefficients, Preset, State};
use gyrorotor::sim::reduced_portrait_curves;

fn free_support(c: &mut Criterion) {
    let p = Preset::FigureEight.params();
    let free = FreeSupport::new(p, DEFAULT_J2_KG_M2).unwrap();
    let y0 = FreeState::start(&p, 1.0, 2.0);
    let mut group = c.benchmark_group("free support, 20 s");
    group.sample_size(20);
    group.measurement_time(Duration::from_secs(10));
    for tol in [1e-10, 1e-13] {
        group.bench_function(format!("adaptive DOP853 4-D, tol {tol:e}"), |b| {
            b.iter(|| {
                let mut s = Dop853Free::new(
                    free,
                    0.0,
                    black_box(y0),
                    AdaptiveOptions::with_tolerance(tol),
                )
                .unwrap();
                let y = s.advance_to(20.0).unwrap();
                (y, s.steps())
            })
        });
    }
    // The driven 1-DOF run of the same length: the baseline of the 4-D one.
    let k = Coefficients::from_params(&p);
    group.bench_function("driven DOP853 2-D baseline, tol 1e-13", |b| {
        b.iter(|| {
            let mut s = Dop853::new(
                k,
                0.0,
                black_box(State::new(1.0, 2.0)),
                AdaptiveOptions::with_tolerance(1e-13),
            )
            .unwrap();
            s.advance_to(20.0).unwrap()
        })
    });
    let live = Gauss4::new(free, 1e-3);
    group.bench_function("live Gauss–Legendre, 20 000 steps of 1 ms", |b| {
        b.iter(|| live.steps(live.prepare(black_box(&y0)), 20_000).q)
    });
    group.finish();
    c.bench_function(
        "reduced system: relative equilibria + separatrix energies",
        |b| b.iter(|| ReducedSystem::through(free, black_box(&y0))),
    );
    let reduced = ReducedSystem::through(free, &y0);
    c.bench_function("reduced portrait curves (separatrices + contours)", |b| {
        b.iter(|| reduced_portrait_curves(black_box(&reduced)))
    });
    // Figures printed with the medians: the invariants' drift and the steps taken.
    for tol in [1e-10, 1e-13] {
        let mut out = Vec::new();
        let s = integrate_free_samples(
            free,
            y0,
            20.0,
            2001,
            AdaptiveOptions::with_tolerance(tol),
            &mut out,
        )
        .unwrap();
        let (de, dp) = invariant_drift(&free, &out);
        println!(
            "adaptive tol {tol:e}: {} steps, drift E {de:.2e}, p2 {dp:.2e}",
            s.steps()
        );
    }
    let s = live.steps(live.prepare(&y0), 20_000);
    println!(
        "live: {:.2} evaluations a step",
        s.evaluations as f64 / 20_000.0
    );
}

criterion_group!(benches, free_support);
criterion_main!(benches);
