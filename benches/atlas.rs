//! The regime atlas (criterion): a 256 × 256 grid over ω2 × a, on one core and on all of
//! them. Run: `cargo bench --bench atlas`. Goal (issue 10): ≤ 1 s natively.

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap

use std::hint::black_box;
use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use gyrorotor::physics::regime::atlas_parallel;
use gyrorotor::physics::{ParamField, Preset, Regime, atlas, linspace};

fn bench(c: &mut Criterion) {
    let base = Preset::FigureEight.params();
    let omega2 = linspace(0.0, 80.0, 256);
    let a = linspace(-0.02, 0.02, 256);
    let mut group = c.benchmark_group("atlas");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    group.bench_function("one regime (figure eight)", |b| {
        b.iter(|| Regime::at(black_box(&base)));
    });
    group.bench_function("256 x 256 omega2 x a, one core", |b| {
        b.iter(|| atlas(&base, ParamField::Omega2, &omega2, ParamField::A, &a).unwrap());
    });
    group.bench_function("256 x 256 omega2 x a, every core", |b| {
        b.iter(|| atlas_parallel(&base, ParamField::Omega2, &omega2, ParamField::A, &a).unwrap());
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
