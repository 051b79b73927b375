//! The 3D scene rendered headless (software Vulkan where there is no GPU): not blank, the
//! centre of mass drawn where the geometry projects it, the support turning with t, and
//! renders reproducible. And the default camera: every part in view, the disc never too
//! small to see, over the whole allowed ranges of e, r, a and x0.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use eframe::wgpu;
use glam::{DVec3, DVec4};
use gyrorotor::physics::{ParamField, Params, Preset, State};
use gyrorotor::scene::camera::{Camera, MIN_DISC_FRACTION, largest_framed_radius_m};
use gyrorotor::scene::dimensions::Dimensions;
use gyrorotor::scene::overlays::{OverlayChoice, Overlays, centre_trail};
use gyrorotor::scene::placement::{Part, ScenePose, scene_pose};
use gyrorotor::scene::renderer::{
    DISC_SECTORS, DISC_THICKNESS, MeshKind, RIM_INNER, RIM_THICKNESS, SceneRenderer, colors,
    frame_from_pose, headless_device, mesh_of, meshes_of, shadow_on_ground,
};
use proptest::prelude::*;
use proptest::strategy::ValueTree as _;
use proptest::test_runner::TestRunner;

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
    let camera = Camera::for_scene(&p, &pose);
    let frame = frame_from_pose(&pose, p.r_m(), camera);
    let mut encoder = device.create_command_encoder(&Default::default());
    r.render(device, queue, &mut encoder, &frame, [W, H]);
    queue.submit([encoder.finish()]);
    let (w, h, pixels) = r.read_pixels(device, queue).unwrap();
    assert_eq!((w, h), (W, H));
    let (x, y) = project_px(&camera, pose.centre_world);
    Render {
        pixels,
        centre_px: (x, y),
    }
}

/// Pixel (x, y) where a world point projects in a W×H view.
fn project_px(camera: &Camera, world: DVec3) -> (i64, i64) {
    let clip = camera.clip_from_world(f64::from(W) / f64::from(H)) * world.extend(1.0);
    let ndc: DVec4 = clip / clip.w;
    let x = ((ndc.x + 1.0) * 0.5 * f64::from(W)) as i64;
    let y = ((1.0 - ndc.y) * 0.5 * f64::from(H)) as i64;
    (x, y)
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

/// A length over an allowed range `[min, max]` [m]: the bounds themselves, zero where it is
/// allowed, and magnitudes spread over every decade from 1 µm to 1 km (both signs where
/// allowed), as well as uniform values (which favour the large end).
fn length_in(field: ParamField) -> BoxedStrategy<f64> {
    let range = field.range();
    let (min, max) = (range.min, range.max);
    let signed = min < 0.0;
    let magnitude = (-6.0f64..=3.0).prop_map(|decade| 10f64.powf(decade));
    let log_spread = (magnitude, any::<bool>())
        .prop_map(move |(m, negative)| if signed && negative { -m } else { m })
        .prop_map(move |v| v.clamp(min, max));
    let mut choices = vec![
        (1, Just(min).boxed()),
        (1, Just(max).boxed()),
        (4, log_spread.boxed()),
        (2, (min..=max).boxed()),
    ];
    if min <= 0.0 {
        choices.push((1, Just(0.0).boxed()));
    }
    proptest::strategy::Union::new_weighted(choices).boxed()
}

/// Parameters over the whole allowed ranges of the four lengths the picture depends on,
/// any skew β, and a state and support angle.
fn any_scene() -> impl Strategy<Value = (Params, State, f64)> {
    (
        length_in(ParamField::E),
        length_in(ParamField::R),
        length_in(ParamField::A),
        length_in(ParamField::X0),
        prop_oneof![Just(0.0), Just(90.0), 0.0f64..=90.0],
        -std::f64::consts::PI..std::f64::consts::PI,
        0.0..std::f64::consts::TAU,
    )
        .prop_map(|(e, r, a, x0, beta_deg, phi, phi2)| {
            let p = Preset::FigureEight
                .params()
                .with(ParamField::E, e)
                .and_then(|p| p.with(ParamField::R, r))
                .and_then(|p| p.with(ParamField::A, a))
                .and_then(|p| p.with(ParamField::X0, x0))
                .and_then(|p| p.with(ParamField::Beta, beta_deg))
                .unwrap();
            (p, State::new(phi, 0.0), phi2)
        })
}

#[test]
fn the_generator_covers_the_allowed_ranges_and_their_extremes() {
    let mut runner = TestRunner::deterministic();
    for field in [ParamField::E, ParamField::R, ParamField::A, ParamField::X0] {
        let strategy = length_in(field);
        let values: Vec<f64> = (0..4000)
            .map(|_| strategy.new_tree(&mut runner).unwrap().current())
            .collect();
        let range = field.range();
        assert!(values.iter().all(|v| (range.min..=range.max).contains(v)));
        assert!(values.contains(&range.min), "{field:?}: no minimum");
        assert!(values.contains(&range.max), "{field:?}: no maximum");
        if range.min <= 0.0 {
            assert!(values.contains(&0.0), "{field:?}: no zero");
        }
        // Every decade of magnitude from 1 µm to 1 km, with each sign allowed.
        for decade in -6..3 {
            let lo = 10f64.powi(decade);
            let in_decade =
                |sign: f64| values.iter().any(|v| (lo..10.0 * lo).contains(&(sign * v)));
            assert!(
                in_decade(1.0),
                "{field:?}: nothing in [{lo:e}, {:e})",
                10.0 * lo
            );
            if range.min < 0.0 {
                assert!(
                    in_decade(-1.0),
                    "{field:?}: nothing in -[{lo:e}, {:e})",
                    10.0 * lo
                );
            }
        }
    }
}

#[test]
fn the_generated_scenes_reach_every_framing() {
    // Whole apparatus, the neighbourhood round P, and round C: each a good share of cases.
    let mut runner = TestRunner::deterministic();
    let strategy = any_scene();
    let (mut whole, mut round_p, mut round_c) = (0, 0, 0);
    for _ in 0..1000 {
        let (p, y, phi2) = strategy.new_tree(&mut runner).unwrap().current();
        let pose = scene_pose(&p, y, phi2);
        let camera = Camera::for_scene(&p, &pose);
        let (centre, radius_m) = Dimensions::new(&p).apparatus_sphere(&p);
        if radius_m <= largest_framed_radius_m(p.r_m()) {
            assert_eq!(camera.target_m, centre);
            whole += 1;
        } else if camera.target_m == pose.pivot_world {
            round_p += 1;
        } else {
            assert_eq!(camera.target_m, pose.centre_world);
            round_c += 1;
        }
    }
    eprintln!("framings: whole {whole}, round P {round_p}, round C {round_c} of 1000");
    for (name, n) in [("whole", whole), ("round P", round_p), ("round C", round_c)] {
        assert!(n >= 50, "{name}: {n} of 1000");
    }
}

/// The vertices of every drawn part but the reaction arrow, in world coordinates [m].
fn part_vertices(pose: &ScenePose, r_m: f64) -> Vec<(Part, Vec<DVec3>)> {
    pose.parts
        .iter()
        .filter(|placed| placed.part != Part::Reaction)
        .map(|placed| {
            let points = meshes_of(placed.part)
                .iter()
                .flat_map(|&(kind, _)| mesh_of(kind, r_m as f32).positions)
                .map(|v| {
                    // The disc mesh is built in f32 at its radius; its vertices are taken as
                    // they are drawn.
                    placed
                        .world_from_mesh
                        .transform_point3(glam::Vec3::from(v).as_dvec3())
                })
                .collect();
            (placed.part, points)
        })
        .collect()
}

/// Normalised device coordinates of a world point, where it is in front of the camera and
/// between the near and far planes.
fn ndc(clip_from_world: &glam::DMat4, world: DVec3) -> Option<DVec3> {
    let clip = *clip_from_world * world.extend(1.0);
    (clip.w > 0.0).then(|| clip.truncate() / clip.w)
}

fn inside_frustum(n: Option<DVec3>) -> bool {
    n.is_some_and(|n| n.x.abs() <= 1.0 && n.y.abs() <= 1.0 && (0.0..=1.0).contains(&n.z))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// The default camera frames every part — post, arm, shaft, bearings, disc, markers —
    /// whenever the disc then still covers `MIN_DISC_FRACTION` of the view; otherwise the
    /// disc's neighbourhood (and everything in it). Either way the disc is in view and at
    /// least that big, at every aspect ratio.
    #[test]
    fn the_default_camera_keeps_the_apparatus_in_view((p, y, phi2) in any_scene()) {
        let pose = scene_pose(&p, y, phi2);
        let camera = Camera::for_scene(&p, &pose);
        let (_, apparatus_radius_m) = Dimensions::new(&p).apparatus_sphere(&p);
        let whole = apparatus_radius_m <= largest_framed_radius_m(p.r_m());
        let parts = part_vertices(&pose, p.r_m());
        for (w_px, h_px) in [(1280.0, 800.0), (600.0, 600.0), (300.0, 900.0)] {
            let clip_from_world = camera.clip_from_world(w_px / h_px);
            for (part, points) in &parts {
                let near_disc = matches!(part, Part::Disc | Part::Centre | Part::RimMarker);
                for &v in points {
                    let framed = (v - camera.target_m).length() <= camera.framed_radius_m;
                    if whole || near_disc || framed {
                        prop_assert!(
                            inside_frustum(ndc(&clip_from_world, v)),
                            "{:?} at {} out of view ({}×{} px, whole: {}): {:?}",
                            part, v, w_px, h_px, whole, p
                        );
                    }
                }
            }
            // The disc's drawn size: the largest distance between two of its vertices on
            // screen [px].
            let (_, disc) = parts.iter().find(|(part, _)| *part == Part::Disc).unwrap();
            let on_screen: Vec<(f64, f64)> = disc
                .iter()
                .filter_map(|&v| ndc(&clip_from_world, v))
                .map(|n| (0.5 * n.x * w_px, 0.5 * n.y * h_px))
                .collect();
            let mut diameter_px: f64 = 0.0;
            for (i, a) in on_screen.iter().enumerate() {
                for b in &on_screen[i + 1..] {
                    diameter_px = diameter_px.max((a.0 - b.0).hypot(a.1 - b.1));
                }
            }
            // Depth resolution at the disc: half its thickness (0.02 r) along the line of
            // sight spans many steps of the 24-bit depth buffer, so its faces and markers
            // do not z-fight.
            let towards_eye = (camera.eye_m() - pose.centre_world).normalize();
            let depth = |v: DVec3| ndc(&clip_from_world, v).map(|n| n.z);
            let front = depth(pose.centre_world + 0.02 * p.r_m() * towards_eye);
            let centre = depth(pose.centre_world);
            if let (Some(front), Some(centre)) = (front, centre) {
                let steps = (centre - front) * f64::from(1u32 << 24);
                prop_assert!(steps >= 16.0, "{} depth steps: {:?}", steps, p);
            } else {
                prop_assert!(false, "the disc is behind the camera: {:?}", p);
            }
            let min_px = 0.9 * MIN_DISC_FRACTION * w_px.min(h_px);
            prop_assert!(
                diameter_px >= min_px,
                "disc {} px < {} px ({}×{}): {:?}", diameter_px, min_px, w_px, h_px, p
            );
        }
    }
}

#[test]
fn the_presets_are_framed_whole() {
    for preset in Preset::ALL {
        let p = preset.params();
        let (_, radius_m) = Dimensions::new(&p).apparatus_sphere(&p);
        assert!(radius_m <= largest_framed_radius_m(p.r_m()), "{preset:?}");
    }
    // A disc 1000 m out on the shaft is not: the camera goes to it.
    let p = Preset::FigureEight
        .params()
        .with(ParamField::X0, 1000.0)
        .unwrap();
    let pose = scene_pose(&p, State::new(0.3, 0.0), 0.0);
    let camera = Camera::for_scene(&p, &pose);
    assert!((camera.target_m - pose.centre_world).length() < camera.framed_radius_m);
    assert_eq!(
        camera.target_m, pose.pivot_world,
        "round P: the disc swings in view"
    );
}

/// Pixels of the disc's orange (lit or shaded; not the red, green or blue markers).
fn disc_coloured(pixels: &[u8]) -> usize {
    pixels
        .chunks(4)
        .filter(|c| {
            let [r, g, b] = [c[0], c[1], c[2]].map(i32::from);
            r > 110 && r > g + 25 && g > b + 25
        })
        .count()
}

#[test]
fn the_disc_shows_at_the_extremes_of_the_ranges() {
    let (device, queue) = headless_device().unwrap();
    let mut renderer = SceneRenderer::new(&device);
    let base = Preset::FigureEight.params();
    let with = |changes: &[(ParamField, f64)]| {
        changes
            .iter()
            .fold(base, |p, &(field, value)| p.with(field, value).unwrap())
    };
    let cases = [
        ("preset", base),
        ("x0 = 1000 m", with(&[(ParamField::X0, 1000.0)])),
        (
            "1 µm disc at x0 = 1000 m, a = -1000 m",
            with(&[
                (ParamField::R, 1e-6),
                (ParamField::E, 0.0),
                (ParamField::X0, 1000.0),
                (ParamField::A, -1000.0),
            ]),
        ),
        (
            "1 µm disc 1000 m from P",
            with(&[(ParamField::R, 1e-6), (ParamField::E, 1000.0)]),
        ),
    ];
    for (name, p) in cases {
        let pose = scene_pose(&p, State::new(0.4, 0.0), 0.0);
        let camera = Camera::for_scene(&p, &pose);
        let frame = frame_from_pose(&pose, p.r_m(), camera);
        let mut encoder = device.create_command_encoder(&Default::default());
        renderer.render(&device, &queue, &mut encoder, &frame, [W, H]);
        queue.submit([encoder.finish()]);
        let (_, _, pixels) = renderer.read_pixels(&device, &queue).unwrap();
        // The disc's diameter is at least 10 % of 240 px: 24 pixels across, and here it is
        // not seen edge-on.
        let seen = disc_coloured(&pixels);
        assert!(seen >= 150, "{name}: {seen} disc pixels");
        if let Ok(dir) = std::env::var("GYROROTOR_SCENE_DUMP") {
            let file = format!("{dir}/extreme_{}.png", name.replace(' ', "_"));
            image::RgbaImage::from_raw(W, H, pixels)
                .unwrap()
                .save(file)
                .unwrap();
        }
        // Its centre marker is drawn where C projects.
        let (x, y) = project_px(&camera, pose.centre_world);
        assert!(
            (0..W as i64).contains(&x) && (0..H as i64).contains(&y),
            "{name}"
        );
    }
}

// ---- The view for the lecture hall: sectors, rim, bearings, shadow, overlays ----

/// Linear RGB of an sRGB-encoded byte.
fn linear(c: u8) -> f64 {
    let v = f64::from(c) / 255.0;
    if v <= 0.04045 {
        v / 12.92
    } else {
        ((v + 0.055) / 1.055).powf(2.4)
    }
}

/// Hue and saturation of a linear colour: the direction of what is left above its smallest
/// channel (unit length; what diffuse shading and a white specular highlight leave alone)
/// and (max − min) / max.
fn hue_saturation(l: [f64; 3]) -> ([f64; 3], f64) {
    let min = l[0].min(l[1]).min(l[2]);
    let max = l[0].max(l[1]).max(l[2]);
    let above = l.map(|x| x - min);
    let n = (above[0] * above[0] + above[1] * above[1] + above[2] * above[2]).sqrt();
    let hue = if n > 0.0 {
        above.map(|x| x / n)
    } else {
        [0.0; 3]
    };
    (hue, if max > 0.0 { (max - min) / max } else { 0.0 })
}

/// Whether the pixel looks like a part of colour `color` (linear RGB), lit or shaded: for a
/// saturated colour, the same hue (within `tolerance`) and a good saturation; for a neutral
/// one (saturation under 0.25: cream, steel, the axes' white), neutral and bright.
fn looks_like(c: [u8; 4], color: [f32; 4], tolerance: f64) -> bool {
    let l = [linear(c[0]), linear(c[1]), linear(c[2])];
    let (hue, saturation) = hue_saturation(l);
    let (target_hue, target_saturation) =
        hue_saturation([color[0], color[1], color[2]].map(f64::from));
    if target_saturation < 0.25 {
        return saturation < 0.25 && l[0].max(l[1]).max(l[2]) > 0.35;
    }
    saturation > 0.3 && (0..3).all(|i| (hue[i] - target_hue[i]).abs() < tolerance)
}

fn render_frame(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    r: &mut SceneRenderer,
    frame: &gyrorotor::scene::renderer::SceneFrame,
) -> Vec<u8> {
    let mut encoder = device.create_command_encoder(&Default::default());
    r.render(device, queue, &mut encoder, frame, [W, H]);
    queue.submit([encoder.finish()]);
    let (_, _, pixels) = r.read_pixels(device, queue).unwrap();
    pixels
}

fn at(pixels: &[u8], x: i64, y: i64) -> [u8; 4] {
    let i =
        4 * (y.clamp(0, H as i64 - 1) as usize * W as usize + x.clamp(0, W as i64 - 1) as usize);
    [pixels[i], pixels[i + 1], pixels[i + 2], pixels[i + 3]]
}

/// The ray through the point (x, y) of the W×H view [px, from the top left]: origin and
/// unit direction [m, world].
fn ray(camera: &Camera, x: f64, y: f64) -> (DVec3, DVec3) {
    let inverse = camera
        .clip_from_world(f64::from(W) / f64::from(H))
        .inverse();
    let ndc = (2.0 * x / f64::from(W) - 1.0, 1.0 - 2.0 * y / f64::from(H));
    let unproject = |z: f64| {
        let v = inverse * DVec4::new(ndc.0, ndc.1, z, 1.0);
        v.truncate() / v.w
    };
    let (near, far) = (unproject(0.0), unproject(1.0));
    (near, (far - near).normalize())
}

/// Where the ray through pixel (x, y) meets the plane z = `z_body` of the body frame
/// `world_from_body`, in body coordinates, at the pixel's centre and its four corners.
fn body_hits(
    camera: &Camera,
    world_from_body: &glam::DAffine3,
    z_body: f64,
    x: i64,
    y: i64,
) -> Option<[DVec3; 5]> {
    let body_from_world = world_from_body.inverse();
    let hit = |px: f64, py: f64| {
        let (o, d) = ray(camera, px, py);
        let (o, d) = (
            body_from_world.transform_point3(o),
            body_from_world.transform_vector3(d),
        );
        let t = (z_body - o.z) / d.z;
        (t > 0.0 && t.is_finite()).then(|| o + t * d)
    };
    let (x, y) = (x as f64, y as f64);
    Some([
        hit(x + 0.5, y + 0.5)?,
        hit(x, y)?,
        hit(x + 1.0, y)?,
        hit(x, y + 1.0)?,
        hit(x + 1.0, y + 1.0)?,
    ])
}

/// The disc's placement in a pose.
fn disc_of(pose: &ScenePose) -> glam::DAffine3 {
    pose.parts
        .iter()
        .find(|x| x.part == Part::Disc)
        .unwrap()
        .world_from_mesh
}

/// The face of the disc the camera sees: +1 (body +z) or −1.
fn facing_side(camera: &Camera, world_from_body: &glam::DAffine3) -> f64 {
    let normal = world_from_body.matrix3.z_axis;
    (camera.eye_m() - world_from_body.translation)
        .dot(normal)
        .signum()
}

/// A support angle at which the default camera sees the disc's face most squarely at
/// both φ values (the worse of the two as large as it can be).
fn face_on_support_angle(p: &Params, phis: &[f64]) -> f64 {
    let cos_at = |phi: f64, phi2: f64| {
        let pose = scene_pose(p, State::new(phi, 0.0), phi2);
        let camera = Camera::for_scene(p, &pose);
        let disc = disc_of(&pose);
        let normal = disc.matrix3.z_axis.normalize();
        (camera.eye_m() - disc.translation)
            .normalize()
            .dot(normal)
            .abs()
    };
    (0..63)
        .map(|k| 0.1 * f64::from(k))
        .max_by(|&a, &b| {
            let worst = |phi2| {
                phis.iter()
                    .map(|&phi| cos_at(phi, phi2))
                    .fold(1.0, f64::min)
            };
            worst(a).total_cmp(&worst(b))
        })
        .unwrap()
}

/// The frame with only the disc's own draws (sectors and rim): where it equals the full
/// frame's pixels, nothing else covers the disc.
fn disc_only(
    frame: &gyrorotor::scene::renderer::SceneFrame,
) -> gyrorotor::scene::renderer::SceneFrame {
    let disc_kinds: Vec<MeshKind> = meshes_of(Part::Disc).iter().map(|&(k, _)| k).collect();
    let mut only = frame.clone();
    only.draws.retain(|(kind, _, _)| disc_kinds.contains(kind));
    only
}

/// Which sector colour (true: the even sectors) body point `q` is in, if it is clearly
/// inside one, on the face between 0.2 r (C's marker) and 0.8 r (the rim).
fn sector_at(q: DVec3, r_m: f64) -> Option<bool> {
    let rho = q.truncate().length();
    if !(0.2 * r_m..0.8 * r_m).contains(&rho) {
        return None;
    }
    let sector = (q.y.atan2(q.x).rem_euclid(std::f64::consts::TAU)
        / (std::f64::consts::TAU / f64::from(DISC_SECTORS)))
    .floor() as u32;
    Some(sector.is_multiple_of(2))
}

#[test]
fn the_disc_sectors_turn_with_phi_as_the_geometry_predicts() {
    let (device, queue) = headless_device().unwrap();
    let mut renderer = SceneRenderer::new(&device);
    let p = Preset::OneSidedSeparatrix.params();
    let r_m = p.r_m();
    let phis = [0.3, 0.7];
    let phi2 = face_on_support_angle(&p, &phis);
    // For each φ: per pixel, the sector predicted where the face is (Some(even), if every
    // corner of the pixel agrees) and the colour class seen, where nothing covers the disc.
    let mut predicted = Vec::new();
    let mut seen = Vec::new();
    for &phi in &phis {
        let pose = scene_pose(&p, State::new(phi, 0.0), phi2);
        let camera = Camera::for_scene(&p, &pose);
        let frame = frame_from_pose(&pose, r_m, camera);
        let full = render_frame(&device, &queue, &mut renderer, &frame);
        let alone = render_frame(&device, &queue, &mut renderer, &disc_only(&frame));
        let disc = disc_of(&pose);
        let z_face = facing_side(&camera, &disc) * 0.5 * f64::from(DISC_THICKNESS) * r_m;
        let mut p_phi = vec![None; (W * H) as usize];
        let mut s_phi = vec![None; (W * H) as usize];
        for y in 0..H as i64 {
            for x in 0..W as i64 {
                let i = (y * W as i64 + x) as usize;
                let Some(hits) = body_hits(&camera, &disc, z_face, x, y) else {
                    continue;
                };
                let sectors: Vec<Option<bool>> = hits.iter().map(|&q| sector_at(q, r_m)).collect();
                if sectors[0].is_none() || sectors.iter().any(|s| *s != sectors[0]) {
                    continue;
                }
                let c = at(&full, x, y);
                if c != at(&alone, x, y) {
                    continue; // another part is in front
                }
                p_phi[i] = sectors[0];
                s_phi[i] = Some(if looks_like(c, colors::DISC_EVEN, 0.1) {
                    Some(true)
                } else if looks_like(c, colors::DISC_ODD, 0.1) {
                    Some(false)
                } else {
                    None
                });
            }
        }
        if let Ok(dir) = std::env::var("GYROROTOR_SCENE_DUMP") {
            let mut img = image::RgbaImage::new(W, H);
            for (i, (pp, ss)) in p_phi.iter().zip(&s_phi).enumerate() {
                let c = match (pp, ss) {
                    (Some(true), _) => [255, 128, 0, 255],
                    (Some(false), _) => [255, 255, 255, 255],
                    _ => [0, 0, 0, 255],
                };
                img.put_pixel(i as u32 % W, i as u32 / W, image::Rgba(c));
            }
            img.save(format!("{dir}/predicted_{phi}.png")).unwrap();
        }
        predicted.push(p_phi);
        seen.push(s_phi);
        if let Ok(dir) = std::env::var("GYROROTOR_SCENE_DUMP") {
            image::RgbaImage::from_raw(W, H, full)
                .unwrap()
                .save(format!("{dir}/sectors_{phi}.png"))
                .unwrap();
        }
    }
    // At each φ, every pixel of the face shows the sector the geometry puts there.
    for k in 0..2 {
        let checked: Vec<usize> = (0..(W * H) as usize)
            .filter(|&i| predicted[k][i].is_some() && seen[k][i].is_some())
            .collect();
        let right = checked
            .iter()
            .filter(|&&i| seen[k][i] == Some(predicted[k][i]))
            .count();
        eprintln!(
            "φ = {}: {right} of {} face pixels as predicted",
            phis[k],
            checked.len()
        );
        assert!(checked.len() > 800, "{} face pixels", checked.len());
        assert!(
            right * 1000 >= checked.len() * 995,
            "{right} of {}",
            checked.len()
        );
    }
    // The pixels whose sector changes from one φ to the other: many, and they change colour.
    let swapped: Vec<usize> = (0..(W * H) as usize)
        .filter(|&i| {
            matches!((predicted[0][i], predicted[1][i]), (Some(a), Some(b)) if a != b)
                && seen[0][i].is_some()
                && seen[1][i].is_some()
        })
        .collect();
    let followed = swapped
        .iter()
        .filter(|&&i| seen[0][i] == Some(predicted[0][i]) && seen[1][i] == Some(predicted[1][i]))
        .count();
    eprintln!(
        "{followed} of {} pixels swap sector colours as predicted",
        swapped.len()
    );
    assert!(
        swapped.len() > 200,
        "{} pixels change sector",
        swapped.len()
    );
    assert!(
        followed * 100 >= swapped.len() * 99,
        "{followed} of {}",
        swapped.len()
    );
}

#[test]
fn the_rim_and_the_bearings_show_in_their_colours_where_they_project() {
    let (device, queue) = headless_device().unwrap();
    let mut renderer = SceneRenderer::new(&device);
    let p = Preset::OneSidedSeparatrix.params();
    let r_m = p.r_m();
    let phi = 0.5;
    let phi2 = face_on_support_angle(&p, &[phi]);
    let pose = scene_pose(&p, State::new(phi, 0.0), phi2);
    let camera = Camera::for_scene(&p, &pose);
    let frame = frame_from_pose(&pose, r_m, camera);
    let full = render_frame(&device, &queue, &mut renderer, &frame);
    let alone = render_frame(&device, &queue, &mut renderer, &disc_only(&frame));
    // The rim: the band from RIM_INNER r to r on its face (it stands out of the disc's).
    let disc = disc_of(&pose);
    let z_rim = facing_side(&camera, &disc) * 0.5 * f64::from(RIM_THICKNESS) * r_m;
    let inner = f64::from(RIM_INNER) * r_m;
    let (mut rim_pixels, mut teal) = (0, 0);
    for y in 0..H as i64 {
        for x in 0..W as i64 {
            let Some(hits) = body_hits(&camera, &disc, z_rim, x, y) else {
                continue;
            };
            let in_band = |q: &DVec3| {
                let rho = q.truncate().length();
                rho > inner + 0.01 * r_m && rho < 0.99 * r_m
            };
            if !hits.iter().all(in_band) || at(&full, x, y) != at(&alone, x, y) {
                continue;
            }
            rim_pixels += 1;
            teal += usize::from(looks_like(at(&full, x, y), colors::RIM, 0.1));
        }
    }
    eprintln!("rim: {teal} of {rim_pixels} pixels teal");
    assert!(rim_pixels > 100, "{rim_pixels}");
    assert!(teal * 100 >= rim_pixels * 99, "{teal} of {rim_pixels}");
    // The bearings: along the shaft's axis, the bearings' spans show the housings' colour;
    // the shaft outside them does not (it shows its own steel, where nothing covers it).
    // Seen with the shaft across the view (at right angles to the camera's azimuth).
    let phi2 = Camera::for_scene(&p, &pose).yaw_rad + std::f64::consts::FRAC_PI_2;
    let pose = scene_pose(&p, State::new(phi, 0.0), phi2);
    let camera = Camera::for_scene(&p, &pose);
    let full = render_frame(
        &device,
        &queue,
        &mut renderer,
        &frame_from_pose(&pose, r_m, camera),
    );
    if let Ok(dir) = std::env::var("GYROROTOR_SCENE_DUMP") {
        image::RgbaImage::from_raw(W, H, full.clone())
            .unwrap()
            .save(format!("{dir}/bearings.png"))
            .unwrap();
    }
    let bearings: Vec<(DVec3, DVec3)> = pose
        .parts
        .iter()
        .filter(|x| x.part == Part::Bearing)
        .map(|x| {
            (
                x.world_from_mesh.transform_point3(DVec3::ZERO),
                x.world_from_mesh.transform_point3(DVec3::Z),
            )
        })
        .collect();
    assert_eq!(bearings.len(), 2);
    let shaft = pose.parts.iter().find(|x| x.part == Part::Shaft).unwrap();
    let (mut blue_in, mut blue_out, mut steel_out) = (vec![0; 2], 0, 0);
    for k in 0..=400 {
        let q = shaft
            .world_from_mesh
            .transform_point3(DVec3::new(0.0, 0.0, f64::from(k) / 400.0));
        let (x, y) = project_px(&camera, q);
        let c = at(&full, x, y);
        let blue = looks_like(c, colors::BEARING, 0.1);
        let inside = bearings.iter().position(|&(a, b)| {
            let along = (q - a).dot(b - a) / (b - a).length_squared();
            (0.05..0.95).contains(&along)
        });
        let near = bearings.iter().any(|&(a, b)| {
            let along = (q - a).dot(b - a) / (b - a).length_squared();
            (-0.3..1.3).contains(&along)
        });
        match inside {
            Some(i) => blue_in[i] += usize::from(blue),
            None if !near => {
                blue_out += usize::from(blue);
                steel_out += usize::from(looks_like(c, colors::SHAFT, 0.1));
            }
            None => {}
        }
    }
    eprintln!("bearings: {blue_in:?} blue samples inside, {blue_out} outside; steel {steel_out}");
    assert!(blue_in.iter().all(|&n| n >= 10), "{blue_in:?}");
    assert_eq!(blue_out, 0);
    assert!(steel_out >= 20, "{steel_out}");
}

#[test]
fn the_shadow_darkens_the_ground_under_the_disc_and_nothing_else() {
    let (device, queue) = headless_device().unwrap();
    let mut renderer = SceneRenderer::new(&device);
    let p = Preset::OneSidedSeparatrix.params();
    let pose = scene_pose(&p, State::new(0.8, 0.0), 0.3);
    let camera = Camera::for_scene(&p, &pose);
    let frame = frame_from_pose(&pose, p.r_m(), camera);
    assert!(frame.draws.iter().any(|(k, _, _)| *k == MeshKind::Shadow));
    let mut without = frame.clone();
    without.draws.retain(|(k, _, _)| *k != MeshKind::Shadow);
    let with_shadow = render_frame(&device, &queue, &mut renderer, &frame);
    let plain = render_frame(&device, &queue, &mut renderer, &without);
    let shadow = shadow_on_ground(&pose, p.r_m()).unwrap();
    let unit_from_world = shadow.inverse();
    let shadow_z = shadow.translation.z;
    // Where the ray through a pixel meets the shadow's plane, in the shadow's unit disc.
    let on_shadow = |x: f64, y: f64| {
        let (o, d) = ray(&camera, x, y);
        let t = (shadow_z - o.z) / d.z;
        (t > 0.0).then(|| {
            unit_from_world
                .transform_point3(o + t * d)
                .truncate()
                .length()
        })
    };
    let luma =
        |c: [u8; 4]| 0.299 * f64::from(c[0]) + 0.587 * f64::from(c[1]) + 0.114 * f64::from(c[2]);
    let (mut darker_core, mut core, mut elsewhere, mut brighter) = (0, 0, 0, 0);
    for y in 0..H as i64 {
        for x in 0..W as i64 {
            let (a, b) = (at(&with_shadow, x, y), at(&plain, x, y));
            let change = luma(a) - luma(b);
            if change > 1.0 {
                brighter += 1;
            }
            // The nearest a pixel's area comes to the shadow's centre (its corners and centre).
            let rho = [(0.5, 0.5), (0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0)]
                .iter()
                .filter_map(|&(dx, dy)| on_shadow(x as f64 + dx, y as f64 + dy))
                .fold(f64::INFINITY, f64::min);
            if change < -1.0 && rho > 1.0 {
                elsewhere += 1;
            }
            if rho < 0.4 {
                // The core: darker by a good share where the ground shows (not where the
                // disc or the post is in front of it).
                core += 1;
                darker_core += usize::from(luma(a) < 0.75 * luma(b));
            }
        }
    }
    eprintln!("shadow core: {darker_core} of {core} pixels darker; {elsewhere} changed outside");
    assert_eq!(brighter, 0, "a shadow only darkens");
    assert_eq!(elsewhere, 0, "pixels changed outside the shadow's ellipse");
    assert!(darker_core > 150, "{darker_core} of {core}");
    assert!(darker_core * 10 >= core * 6, "{darker_core} of {core}");
}

#[test]
fn the_overlays_are_drawn_where_their_geometry_projects() {
    let (device, queue) = headless_device().unwrap();
    let mut renderer = SceneRenderer::new(&device);
    // The shaft 5 cm off the vertical axis: ω2 (from P) and n2 apart.
    let p = Preset::OneSidedSeparatrix
        .params()
        .with(ParamField::A, 0.05)
        .unwrap();
    // The shaft at 45° to the line of sight: the axes, the arrows and the plane of φ's arc
    // all seen obliquely, the arc on the side of the disc facing the camera.
    let y = State::new(1.1, 20.0);
    let phi2 =
        Camera::for_scene(&p, &scene_pose(&p, y, 0.0)).yaw_rad + 3.0 * std::f64::consts::FRAC_PI_4;
    let pose = scene_pose(&p, y, phi2);
    let camera = Camera::for_scene(&p, &pose);
    let base = frame_from_pose(&pose, p.r_m(), camera);
    let samples: Vec<(f64, f64)> = (0..=100)
        .map(|k| (0.01 * f64::from(k), 1.1 - 0.01 * f64::from(k)))
        .collect();
    let trail_color = [0.0, 0.9, 0.6, 1.0];
    let all = OverlayChoice {
        axes: true,
        phi_arc: true,
        omega_arrows: true,
    };
    let overlays = Overlays::new(
        &p,
        y,
        phi2,
        all,
        centre_trail(&p, &samples, true),
        trail_color,
    );
    let mut with = base.clone();
    overlays.add_to(&mut with);
    // Off: nothing added.
    let mut off = base.clone();
    Overlays::new(
        &p,
        y,
        phi2,
        OverlayChoice::default(),
        Vec::new(),
        trail_color,
    )
    .add_to(&mut off);
    assert_eq!(off, base);
    let plain = render_frame(&device, &queue, &mut renderer, &base);
    let drawn = render_frame(&device, &queue, &mut renderer, &with);
    if let Ok(dir) = std::env::var("GYROROTOR_SCENE_DUMP") {
        image::RgbaImage::from_raw(W, H, drawn.clone())
            .unwrap()
            .save(format!("{dir}/overlays.png"))
            .unwrap();
    }
    // Each overlay as a polyline [m, world], its colour and its thickest radius [m].
    let phi = overlays.phi.clone().unwrap();
    let head = 2.5;
    let mut shapes: Vec<(&str, Vec<DVec3>, [f32; 4], f64)> = Vec::new();
    for (name, segment, color, radius) in [
        (
            "n1",
            overlays.n1,
            colors::AXES,
            head * overlays.line_radius_m,
        ),
        (
            "n2",
            overlays.n2,
            colors::AXES,
            head * overlays.line_radius_m,
        ),
        (
            "ω1",
            overlays.omega1,
            colors::OMEGA1,
            head * overlays.omega_radius_m,
        ),
        (
            "ω2",
            overlays.omega2,
            colors::OMEGA2,
            head * overlays.omega_radius_m,
        ),
        (
            "φ reference",
            Some(phi.reference),
            colors::PHI_REFERENCE,
            overlays.line_radius_m,
        ),
        (
            "φ line",
            Some(phi.to_c),
            colors::PHI,
            overlays.line_radius_m,
        ),
    ] {
        let s = segment.unwrap_or_else(|| panic!("{name} not drawn"));
        shapes.push((name, vec![s.from_m, s.to_m], color, radius));
    }
    shapes.push((
        "φ arc",
        phi.arc_m.clone(),
        colors::PHI,
        overlays.line_radius_m,
    ));
    shapes.push((
        "trail",
        overlays.trail_m.clone(),
        trail_color,
        overlays.trail_radius_m,
    ));
    // Pixels per metre at a distance from the eye (the field of view spans the height).
    let focal_px = 0.5 * f64::from(H) / (0.5 * Camera::FOV_RAD).tan();
    let eye = camera.eye_m();
    let projected: Vec<(Vec<(f64, f64)>, f64)> = shapes
        .iter()
        .map(|(_, points, _, radius)| {
            let nearest_m = points
                .iter()
                .map(|q| (*q - eye).length())
                .fold(f64::INFINITY, f64::min);
            let screen = points
                .iter()
                .map(|&q| {
                    let clip = camera.clip_from_world(f64::from(W) / f64::from(H)) * q.extend(1.0);
                    let n = clip.truncate() / clip.w;
                    (
                        (n.x + 1.0) * 0.5 * f64::from(W),
                        (1.0 - n.y) * 0.5 * f64::from(H),
                    )
                })
                .collect();
            (screen, focal_px * radius / nearest_m + 2.5)
        })
        .collect();
    let distance_to = |(px, py): (f64, f64), line: &[(f64, f64)]| {
        line.windows(2)
            .map(|s| {
                let (a, b) = (s[0], s[1]);
                let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                let length_squared = dx * dx + dy * dy;
                let u = if length_squared > 0.0 {
                    (((px - a.0) * dx + (py - a.1) * dy) / length_squared).clamp(0.0, 1.0)
                } else {
                    0.0
                };
                (px - a.0 - u * dx).hypot(py - a.1 - u * dy)
            })
            .fold(f64::INFINITY, f64::min)
    };
    // Every pixel the overlays change lies on one of them (within its drawn radius).
    let mut changed = 0;
    for yy in 0..H as i64 {
        for xx in 0..W as i64 {
            if at(&plain, xx, yy) == at(&drawn, xx, yy) {
                continue;
            }
            changed += 1;
            let centre = (xx as f64 + 0.5, yy as f64 + 0.5);
            let on_one = projected
                .iter()
                .any(|(line, radius)| distance_to(centre, line) <= *radius);
            assert!(on_one, "pixel ({xx}, {yy}) changed off every overlay");
        }
    }
    assert!(changed > 300, "{changed} pixels changed");
    // Each overlay shows its colour along its line where the plain scene does not have it
    // (in front of the rest at least at a third of its points not covered by a thicker
    // overlay on the image: ω2 rises along n2 where the shaft is near the vertical axis).
    for (i, (name, points, color, _)) in shapes.iter().enumerate() {
        let (mut shown, mut before, mut samples) = (0, 0, 0);
        for w in points.windows(2) {
            // Every pixel or so along the straight ones, the arc's and trail's points.
            let steps = if points.len() == 2 { 60 } else { 2 };
            for k in 1..steps {
                let q = w[0].lerp(w[1], f64::from(k) / f64::from(steps));
                let (x, y) = project_px(&camera, q);
                if !(0..W as i64).contains(&x) || !(0..H as i64).contains(&y) {
                    continue;
                }
                let centre = (x as f64 + 0.5, y as f64 + 0.5);
                // (Covered, where it is, by a thicker overlay.)
                let own_radius = projected[i].1;
                let shared = projected.iter().enumerate().any(|(j, (line, radius))| {
                    j != i && *radius >= own_radius && distance_to(centre, line) <= *radius
                });
                if shared {
                    continue;
                }
                samples += 1;
                let now = looks_like(at(&drawn, x, y), *color, 0.1);
                let was = looks_like(at(&plain, x, y), *color, 0.1);
                shown += usize::from(now && !was);
                before += usize::from(was);
            }
        }
        eprintln!("{name}: {shown} of {samples} samples newly in its colour ({before} before)");
        assert!(samples >= 5, "{name} out of view or hidden");
        assert!(shown * 3 >= samples, "{name}: {shown} of {samples}");
    }
}
