//! The 3D scene: CPU cost of one frame's data (placement of every part and the draw list;
//! meshes are built once and only the disc is rebuilt when r changes) and the frame time of
//! a 1280×720 render on the adapter wgpu picks (the software Vulkan adapter without a GPU),
//! with 4× multisampling (native) and 1 sample (the web build on a CPU), and with every
//! overlay of the 3D view on (the trail of C at its most points).
//! Run: `cargo bench --bench scene`.

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use eframe::wgpu;
use gyrorotor::physics::{Preset, State};
use gyrorotor::scene::camera::Camera;
use gyrorotor::scene::overlays::{MAX_TRAIL_POINTS, OverlayChoice, Overlays, centre_trail};
use gyrorotor::scene::placement::scene_pose;
use gyrorotor::scene::renderer::{SceneRenderer, frame_from_pose, headless_device};

fn benches(c: &mut Criterion) {
    let p = Preset::TiltedEight.params();
    c.bench_function("scene CPU: placement + draw list for one frame", |b| {
        let mut phi = 0.0;
        b.iter(|| {
            phi += 0.01;
            let pose = scene_pose(&p, black_box(State::new(phi, 1.0)), 0.3 * phi);
            frame_from_pose(&pose, p.r_m(), Camera::for_scene(&p, &pose))
        })
    });
    c.bench_function(
        "scene CPU: every overlay (trail of 400 points) for one frame",
        |b| {
            let choice = OverlayChoice {
                axes: true,
                phi_arc: true,
                omega_arrows: true,
            };
            let history: Vec<(f64, f64)> = (0..MAX_TRAIL_POINTS)
                .map(|k| (0.01 * k as f64, (0.03 * k as f64).sin()))
                .collect();
            let mut phi = 0.0;
            b.iter(|| {
                phi += 0.01;
                let y = black_box(State::new(phi, 1.0));
                let pose = scene_pose(&p, y, 0.3 * phi);
                let mut frame = frame_from_pose(&pose, p.r_m(), Camera::for_scene(&p, &pose));
                let trail = centre_trail(&p, &history, false);
                Overlays::new(&p, y, 0.3 * phi, choice, trail, [1.0; 4]).add_to(&mut frame);
                frame
            })
        },
    );
    let Ok((device, queue)) = headless_device() else {
        eprintln!("no graphics adapter: skipping the GPU benchmark");
        return;
    };
    let mut group = c.benchmark_group("scene GPU");
    group.sample_size(20);
    // 4×: natively; 1 sample: the web build on a CPU rasterizer (SwiftShader), FXAA after.
    for samples in [4, 1] {
        let mut renderer = SceneRenderer::with_samples(&device, samples);
        group.bench_function(
            format!("render 1280×720 ({samples} samples) and wait"),
            |b| {
                let mut phi = 0.0;
                b.iter(|| {
                    phi += 0.01;
                    let pose = scene_pose(&p, State::new(phi, 1.0), 0.3 * phi);
                    let frame = frame_from_pose(&pose, p.r_m(), Camera::for_scene(&p, &pose));
                    let mut encoder = device.create_command_encoder(&Default::default());
                    renderer.render(&device, &queue, &mut encoder, &frame, [1280, 720]);
                    queue.submit([encoder.finish()]);
                    device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
                })
            },
        );
    }
    // Every overlay on, the trail of C at its most points (built, uploaded and drawn
    // each frame).
    let mut renderer = SceneRenderer::with_samples(&device, 1);
    let choice = OverlayChoice {
        axes: true,
        phi_arc: true,
        omega_arrows: true,
    };
    let history: Vec<(f64, f64)> = (0..MAX_TRAIL_POINTS)
        .map(|k| (0.01 * k as f64, (0.03 * k as f64).sin()))
        .collect();
    group.bench_function(
        "render 1280×720 (1 sample) with every overlay and wait",
        |b| {
            let mut phi = 0.0;
            b.iter(|| {
                phi += 0.01;
                let y = State::new(phi, 1.0);
                let pose = scene_pose(&p, y, 0.3 * phi);
                let mut frame = frame_from_pose(&pose, p.r_m(), Camera::for_scene(&p, &pose));
                let trail = centre_trail(&p, &history, false);
                Overlays::new(&p, y, 0.3 * phi, choice, trail, [0.2, 0.4, 0.9, 1.0])
                    .add_to(&mut frame);
                let mut encoder = device.create_command_encoder(&Default::default());
                renderer.render(&device, &queue, &mut encoder, &frame, [1280, 720]);
                queue.submit([encoder.finish()]);
                device.poll(wgpu::PollType::wait_indefinitely()).unwrap();
            })
        },
    );
    group.finish();
}

criterion_group!(scene, benches);
criterion_main!(scene);
