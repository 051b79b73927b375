//! Per-frame CPU time of the whole app (logic + ui, no GPU) at 1600×1000 with 50
//! trajectories while a slider is being dragged (ω2 changes every frame, so coefficients,
//! equilibria, separatrices, contours and potential are all recomputed and every trajectory
//! restarts). Prints the median and the 95th percentile over 600 frames.
//!
//! The frames run through egui_kittest's harness (no renderer), which also builds the
//! accessibility tree each frame: the figures are an upper bound of the app's own cost.
//! Run: `cargo bench --bench app_frame`.

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap
#![allow(clippy::disallowed_types)] // a native-only benchmark: std::time::Instant is fine here

use std::time::Instant;

use egui_kittest::Harness;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::{ParamField, Params, Preset, State};
use gyrorotor::sim::Intent;
use gyrorotor::ui::layout::{Layout, NamedLayout, ViewKind};

fn percentile(sorted: &[f64], q: f64) -> f64 {
    let i = ((sorted.len() - 1) as f64 * q).round() as usize;
    sorted[i]
}

fn main() {
    let params = Preset::FigureEight.params();
    let initial_conditions: Vec<State> = (0..50)
        .map(|k| {
            let phi = -3.0 + 6.0 * (k % 10) as f64 / 9.0;
            let dphi = -12.0 + 24.0 * (k / 10) as f64 / 4.0;
            State::new(phi, dphi)
        })
        .collect();
    let settings = Settings {
        params,
        initial_conditions,
        ..Settings::default()
    };
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None));
    h.run_steps(30);
    for (view_label, layout) in layouts() {
        h.state_mut().set_layout(layout);
        h.run_steps(5);
        measure(&mut h, &params, view_label);
    }
}

/// The layouts measured in turn: the standard one with each of its tabs open, then every
/// view at once.
fn layouts() -> [(&'static str, Layout); 5] {
    let standard = NamedLayout::Standard.layout();
    [
        ("standard layout, V(φ)", standard.clone()),
        (
            "standard layout, T(E)",
            standard.with_shown(ViewKind::PeriodEnergy),
        ),
        (
            "standard layout, φ*(p)",
            standard.with_shown(ViewKind::Bifurcation),
        ),
        (
            "standard layout, atlas",
            standard.with_shown(ViewKind::Atlas),
        ),
        ("layout \"all\": every view", NamedLayout::All.layout()),
    ]
}

fn measure(h: &mut Harness<'_, GyrorotorApp>, params: &Params, view_label: &str) {
    for (label, dragging) in [("slider dragged", true), ("running, no drag", false)] {
        let mut times = Vec::with_capacity(600);
        for frame in 0..600 {
            if dragging {
                // A slow sweep of ω2 through the pitchfork and back, as a lecturer's drag.
                let omega2 = 30.0 + 15.0 * (frame as f64 * 0.02).sin();
                let p = params.with(ParamField::Omega2, omega2).unwrap();
                h.state_mut().push_intent(Intent::SetParams(p));
            }
            let t0 = Instant::now();
            h.step();
            times.push(t0.elapsed().as_secs_f64() * 1e3);
        }
        assert_eq!(h.state().sim().trajectories().len(), 50);
        times.sort_by(f64::total_cmp);
        println!(
            "app frame ({label}, {view_label} shown), 1600×1000, 50 trajectories: median {:.3} ms, p95 {:.3} ms, max {:.3} ms",
            percentile(&times, 0.5),
            percentile(&times, 0.95),
            times[times.len() - 1]
        );
    }
}
