//! The 3D scene rendered headless (software Vulkan where there is no GPU): not blank, the
//! centre of mass drawn where the geometry projects it, the support turning with t, and
//! renders reproducible.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use eframe::wgpu;
use glam::{DVec3, Vec3, Vec4};
use gyrorotor::physics::{Preset, State};
use gyrorotor::scene::placement::scene_pose;
use gyrorotor::scene::renderer::{Camera, SceneRenderer, frame_from_pose, headless_device};

const W: u32 = 320;
const H: u32 = 240;

struct Render {
    pixels: Vec<u8>,
    /// Pixel (x, y) of the centre of mass C.
    centre_px: (i64, i64),
}

fn render(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    r: &mut SceneRenderer,
    phi: f64,
    phi2: f64,
) -> Render {
    let p = Preset::OneSidedSeparatrix.params();
    let pose = scene_pose(&p, State::new(phi, 0.0), phi2);
    let target = Vec3::new(0.0, p.a_m() as f32, -0.5 * (p.r_m() as f32));
    let camera = Camera::framing(pose.extent_m as f32, target);
    let frame = frame_from_pose(&pose, p.r_m(), camera);
    let mut encoder = device.create_command_encoder(&Default::default());
    r.render(device, queue, &mut encoder, &frame, [W, H]);
    queue.submit([encoder.finish()]);
    let (w, h, pixels) = r.read_pixels(device, queue).unwrap();
    assert_eq!((w, h), (W, H));
    let c = pose.centre_world.as_vec3();
    let clip = camera.clip_from_world(W as f32 / H as f32) * Vec4::new(c.x, c.y, c.z, 1.0);
    let ndc = clip / clip.w;
    let x = ((ndc.x + 1.0) * 0.5 * W as f32) as i64;
    let y = ((1.0 - ndc.y) * 0.5 * H as f32) as i64;
    let _ = DVec3::ZERO;
    Render {
        pixels,
        centre_px: (x, y),
    }
}

fn pixel(r: &Render, x: i64, y: i64) -> [u8; 4] {
    let i =
        4 * (y.clamp(0, H as i64 - 1) as usize * W as usize + x.clamp(0, W as i64 - 1) as usize);
    [
        r.pixels[i],
        r.pixels[i + 1],
        r.pixels[i + 2],
        r.pixels[i + 3],
    ]
}

fn reddish(c: [u8; 4]) -> bool {
    c[0] as i32 > c[1] as i32 + 60 && c[0] as i32 > c[2] as i32 + 60
}

#[test]
fn scene_renders_the_disc_where_the_geometry_says() {
    let Ok((device, queue)) = headless_device() else {
        panic!("no graphics adapter: install mesa-vulkan-drivers (.ci/setup does)");
    };
    let mut renderer = SceneRenderer::new(&device);
    let a = render(&device, &queue, &mut renderer, 0.0, 0.0);
    // Not blank: a good share of the image is not the background.
    let background = pixel(&a, 0, 0);
    let drawn = a
        .pixels
        .chunks(4)
        .filter(|p| p[..3] != background[..3])
        .count();
    assert!(drawn > (W * H / 20) as usize, "only {drawn} pixels drawn");
    // The red centre-of-mass marker is where C projects.
    let (x, y) = a.centre_px;
    assert!(
        reddish(pixel(&a, x, y)),
        "C at ({x}, {y}) shows {:?}",
        pixel(&a, x, y)
    );
    // Turning φ moves C on the image, and the marker follows.
    let b = render(&device, &queue, &mut renderer, 1.5, 0.0);
    let (bx, by) = b.centre_px;
    assert!(
        (bx - x).abs() + (by - y).abs() > 8,
        "C must move: {:?} → {:?}",
        a.centre_px,
        b.centre_px
    );
    assert!(reddish(pixel(&b, bx, by)));
    // Turning the support (t) turns the whole apparatus: the image changes widely, and the
    // marker is still where C now projects.
    let c = render(&device, &queue, &mut renderer, 0.0, 2.5);
    let changed = c
        .pixels
        .chunks(4)
        .zip(a.pixels.chunks(4))
        .filter(|(p, q)| p != q)
        .count();
    assert!(
        changed > (W * H / 50) as usize,
        "only {changed} pixels changed"
    );
    assert!(reddish(pixel(&c, c.centre_px.0, c.centre_px.1)));
    if let Ok(dir) = std::env::var("GYROROTOR_SCENE_DUMP") {
        for (name, r) in [("a", &a), ("b", &b), ("c", &c)] {
            image::RgbaImage::from_raw(W, H, r.pixels.clone())
                .unwrap()
                .save(format!("{dir}/scene_{name}.png"))
                .unwrap();
        }
    }
    // The same state renders to the same bytes.
    let again = render(&device, &queue, &mut renderer, 0.0, 0.0);
    assert_eq!(again.pixels, a.pixels);
}

/// The scene alone, as a reference image (lavapipe), with the shared tolerance.
#[test]
fn scene_snapshot() {
    let (device, queue) = headless_device().unwrap();
    let mut renderer = SceneRenderer::new(&device);
    let r = render(&device, &queue, &mut renderer, 0.8, 0.3);
    let image = image::RgbaImage::from_raw(W, H, r.pixels).unwrap();
    egui_kittest::image_snapshot_options(
        &image,
        "scene_one_sided",
        &common::snapshot_options(W, H),
    );
}
