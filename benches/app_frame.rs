//! Per-frame CPU time of the whole app (logic + ui, no GPU) at 1600×1000 with 50
//! trajectories while a slider is being dragged (ω2 changes every frame, so coefficients,
//! equilibria, separatrices, contours and potential are all recomputed and every trajectory
//! restarts). Prints the median and the 95th percentile over 600 frames.
//!
//! With the regime atlas shown (over ω2 × a), the ω2 drag only moves its point; it is also
//! measured while a slider it does not show (e) is dragged, when every frame starts a new
//! atlas and spends its time budget on it, and while it fills from scratch (frames until it
//! is complete, and their median).
//!
//! Under a programmed support speed: the frame while a ramp runs (the portrait of the
//! instantaneous potential is made again every frame, as ω2(t) changes) against the same at
//! constant speed, and the Poincaré view of a modulated drive while its section fills in and
//! once it is complete (its points drawn every frame).
//!
//! The frames run through egui_kittest's harness (no renderer), which also builds the
//! accessibility tree each frame: the figures are an upper bound of the app's own cost.
//! Run: `cargo bench --bench app_frame` (`-- drive` for the programmed speed alone).

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap
#![allow(clippy::disallowed_types)] // a native-only benchmark: std::time::Instant is fine here

use std::time::Instant;

use egui_kittest::Harness;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::{Drive, ParamField, Params, Preset, State};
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
    let only_drive = std::env::args().skip(1).any(|a| a == "drive");
    let mut h = Harness::builder()
        .with_size([1600.0, 1000.0])
        .with_step_dt(1.0 / 60.0)
        .build_eframe(move |_cc| GyrorotorApp::from_settings(settings, None));
    h.run_steps(30);
    drive(&mut h, &params);
    if only_drive {
        return;
    }
    for (view_label, layout) in layouts() {
        h.state_mut().set_layout(layout);
        h.run_steps(5);
        measure(&mut h, &params, view_label, ParamField::Omega2);
    }
    // The atlas again: another slider dragged (e: every frame a new atlas), then filling.
    measure(
        &mut h,
        &params,
        "layout \"all\" (atlas among them)",
        ParamField::E,
    );
    h.state_mut().push_intent(Intent::SetParams(params));
    h.step();
    let p = params.with(ParamField::E, 0.05).unwrap();
    h.state_mut().push_intent(Intent::SetParams(p));
    let (mut times, mut work, t0) = (Vec::new(), Vec::new(), Instant::now());
    while !h.state().atlas_view().is_complete() && times.len() < 10_000 {
        let t = Instant::now();
        h.step();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        work.push(h.state().atlas_view().budget.last_work_s() * 1e3);
    }
    let total_s = t0.elapsed().as_secs_f64();
    let work_s: f64 = work.iter().sum::<f64>() * 1e-3;
    times.sort_by(f64::total_cmp);
    work.sort_by(f64::total_cmp);
    println!(
        "atlas filling from scratch (257 × 257 cells and their transition curves, budget {:.1} ms a frame): {} frames, {total_s:.3} s ({work_s:.3} s of atlas work), frame median {:.3} ms, p95 {:.3} ms, max {:.3} ms; atlas work a frame median {:.3} ms, max {:.3} ms",
        1e3 * h.state().atlas_view().budget.budget_s(),
        times.len(),
        percentile(&times, 0.5),
        percentile(&times, 0.95),
        times[times.len() - 1],
        percentile(&work, 0.5),
        work[work.len() - 1]
    );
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

/// Frames while `field` is dragged (a slow sweep about its value in `params`), then while the
/// sim runs with nothing dragged.
fn measure(
    h: &mut Harness<'_, GyrorotorApp>,
    params: &Params,
    view_label: &str,
    field: ParamField,
) {
    let dragged = format!("{} dragged", field.name());
    for (label, dragging) in [(dragged.as_str(), true), ("running, no drag", false)] {
        let mut times = Vec::with_capacity(600);
        let mut atlas_work = Vec::with_capacity(600);
        for frame in 0..600 {
            if dragging {
                // A slow sweep of ω2 through the pitchfork and back, as a lecturer's drag (e:
                // from 3 to 5 cm about the preset's 4).
                let wave = (frame as f64 * 0.02).sin();
                let value = match field {
                    ParamField::Omega2 => 30.0 + 15.0 * wave,
                    _ => params.get(field) * (1.0 + 0.25 * wave),
                };
                let p = params.with(field, value).unwrap();
                h.state_mut().push_intent(Intent::SetParams(p));
            }
            let t0 = Instant::now();
            h.step();
            times.push(t0.elapsed().as_secs_f64() * 1e3);
            let atlas = h.state().atlas_view();
            if atlas.transform().is_some() {
                atlas_work.push(atlas.budget.last_work_s() * 1e3);
            }
        }
        assert_eq!(h.state().sim().trajectories().len(), 50);
        times.sort_by(f64::total_cmp);
        atlas_work.sort_by(f64::total_cmp);
        let atlas = if atlas_work.is_empty() {
            String::new()
        } else {
            format!(
                " (atlas work median {:.3} ms)",
                percentile(&atlas_work, 0.5)
            )
        };
        println!(
            "app frame ({label}, {view_label} shown), 1600×1000, 50 trajectories: median {:.3} ms, p95 {:.3} ms, max {:.3} ms{atlas}",
            percentile(&times, 0.5),
            percentile(&times, 0.95),
            times[times.len() - 1]
        );
    }
}

/// Frames under a programme: 600 of a ramp running (ω2(t) changes every frame, so the
/// instantaneous portrait is made again every frame) and 600 at constant speed, interleaved
/// in blocks of 50 so that the machine's load falls on both alike; then the Poincaré view
/// filling in and complete.
fn drive(h: &mut Harness<'_, GyrorotorApp>, params: &Params) {
    h.state_mut().set_layout(NamedLayout::Standard.layout());
    h.state_mut().push_intent(Intent::SetParams(*params));
    let ramp = Drive::Ramp {
        omega2_end_rad_per_s: 50.0,
        duration_s: 1000.0,
    };
    let (mut ramp_times, mut constant_times) = (Vec::new(), Vec::new());
    for block in 0..24 {
        let (drive, times) = if block % 2 == 0 {
            (ramp, &mut ramp_times)
        } else {
            (Drive::Constant, &mut constant_times)
        };
        if h.state().sim().drive() != drive {
            h.state_mut().push_intent(Intent::SetDrive(drive));
            h.run_steps(2);
        }
        for _ in 0..50 {
            let before = h.state().sim().portrait_omega2_rad_per_s();
            let t0 = Instant::now();
            h.step();
            times.push(t0.elapsed().as_secs_f64() * 1e3);
            if drive == ramp {
                assert_ne!(
                    before,
                    h.state().sim().portrait_omega2_rad_per_s(),
                    "the portrait follows ω2(t) every frame"
                );
            }
        }
    }
    for times in [&mut ramp_times, &mut constant_times] {
        times.sort_by(f64::total_cmp);
    }
    let (ramp_median, constant_median) = (
        percentile(&ramp_times, 0.5),
        percentile(&constant_times, 0.5),
    );
    println!(
        "app frame under a ramp (standard layout, 50 trajectories, the instantaneous portrait made every frame): median {ramp_median:.3} ms, p95 {:.3} ms; at constant speed median {constant_median:.3} ms, p95 {:.3} ms; the portrait's share {:.3} ms a frame",
        percentile(&ramp_times, 0.95),
        percentile(&constant_times, 0.95),
        ramp_median - constant_median
    );
    // The Poincaré view (a tab of the standard layout) of a modulated drive.
    h.state_mut().set_layout(
        NamedLayout::Standard
            .layout()
            .with_shown(ViewKind::Poincare),
    );
    h.state_mut()
        .push_intent(Intent::SetDrive(Drive::Modulated {
            depth: 0.01,
            omega_rad_per_s: 10.0,
        }));
    let (mut times, mut work, t0) = (Vec::new(), Vec::new(), Instant::now());
    while !h.state().poincare_view().is_complete() && times.len() < 20_000 {
        let t = Instant::now();
        h.step();
        times.push(t.elapsed().as_secs_f64() * 1e3);
        work.push(h.state().poincare_view().budget.last_work_s() * 1e3);
    }
    let total_s = t0.elapsed().as_secs_f64();
    let points = h
        .state()
        .poincare_view()
        .job()
        .map_or(0, |j| j.points_done());
    times.sort_by(f64::total_cmp);
    work.sort_by(f64::total_cmp);
    println!(
        "Poincaré view filling ({points} points: 24 starts × 300 periods, ε = 0.01, Ω = 10 rad/s, budget {:.1} ms a frame): {} frames, {total_s:.3} s, frame median {:.3} ms, p95 {:.3} ms; section work a frame median {:.3} ms, max {:.3} ms",
        1e3 * h.state().poincare_view().budget.budget_s(),
        times.len(),
        percentile(&times, 0.5),
        percentile(&times, 0.95),
        percentile(&work, 0.5),
        work[work.len() - 1]
    );
    let mut times = Vec::new();
    for _ in 0..300 {
        let t = Instant::now();
        h.step();
        times.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times.sort_by(f64::total_cmp);
    println!(
        "app frame with the complete section shown ({points} points drawn), 50 trajectories: median {:.3} ms, p95 {:.3} ms",
        percentile(&times, 0.5),
        percentile(&times, 0.95)
    );
    h.state_mut().push_intent(Intent::SetDrive(Drive::Constant));
    h.run_steps(2);
}
