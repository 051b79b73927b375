//! The stroboscopic Poincaré section of the modulated drive (criterion): 50 starts × 200
//! periods, as `gyrorotor poincare --starts 50 --periods 200` computes it (DOP853 at its
//! default tolerance 1e-12), on one core and on all of them; and the same at 1e-10.
//! Run: `cargo bench --bench poincare`.

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap

use std::time::Duration;

use criterion::{Criterion, criterion_group, criterion_main};
use gyrorotor::physics::integrators::AdaptiveOptions;
use gyrorotor::physics::parallel::map_each;
use gyrorotor::physics::poincare::{section_starts, stroboscopic_section};
use gyrorotor::physics::{Drive, DrivenCoefficients, Preset, State};

fn bench(c: &mut Criterion) {
    // The tilted eight (a = 0.5 mm, ω2 = 40 rad/s), ω2 (1 + 0.2 sin 30 t).
    let drive = Drive::Modulated {
        depth: 0.2,
        omega_rad_per_s: 30.0,
    };
    let d = DrivenCoefficients::new(&Preset::TiltedEight.params(), drive).unwrap();
    let period_s = drive.period_s().unwrap();
    let starts = section_starts(50);
    let section = |tol: f64, y0: &State| {
        let mut out = Vec::with_capacity(200);
        stroboscopic_section(
            d,
            *y0,
            period_s,
            200,
            AdaptiveOptions::with_tolerance(tol),
            &mut out,
        )
        .unwrap();
        out
    };
    let mut group = c.benchmark_group("poincare");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(10));
    for tol in [1e-12, 1e-10] {
        group.bench_function(
            format!("50 starts x 200 periods, tol {tol:e}, one core"),
            |b| b.iter(|| starts.iter().map(|y0| section(tol, y0)).collect::<Vec<_>>()),
        );
        group.bench_function(
            format!("50 starts x 200 periods, tol {tol:e}, every core"),
            |b| b.iter(|| map_each(&starts, 2, |y0| section(tol, y0))),
        );
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
