//! The 3D scene: CPU cost of one frame's data (placement of every part and the draw list;
//! meshes are built once and only the disc is rebuilt when r changes) and the frame time of
//! a 1280×720 render on the adapter wgpu picks (the software Vulkan adapter without a GPU).
//! Run: `cargo bench --bench scene`.

#![allow(clippy::unwrap_used)] // benchmarks, like tests, may unwrap

use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use eframe::wgpu;
use gyrorotor::physics::{Preset, State};
use gyrorotor::scene::camera::Camera;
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
    let Ok((device, queue)) = headless_device() else {
        eprintln!("no graphics adapter: skipping the GPU benchmark");
        return;
    };
    let mut renderer = SceneRenderer::new(&device);
    let mut group = c.benchmark_group("scene GPU");
    group.sample_size(20);
    group.bench_function("render 1280×720 (4× MSAA) and wait", |b| {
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
    });
    group.finish();
}

criterion_group!(scene, benches);
criterion_main!(scene);
