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
use gyrorotor::scene::placement::{Part, ScenePose, scene_pose};
use gyrorotor::scene::renderer::{
    SceneRenderer, frame_from_pose, headless_device, mesh_of, meshes_of,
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
