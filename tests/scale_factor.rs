//! High-density screens natively (issue 18): at 2 pixels per point (a desktop scaled ×2, as
//! winit reports an X11/Wayland scale factor of 2) the app lays itself out in the same points
//! as at 1, a click at a point of the phase plane starts a trajectory there, a click on the ω2
//! slider sets what it sets at 1, and the picture — the 3D view's own target included — is
//! drawn at the device's pixels, with the disc where it is at 1.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use eframe::egui;
use egui_kittest::Harness;
use egui_plot::PlotPoint;
use gyrorotor::app::script::ScreenRects;
use gyrorotor::app::{GyrorotorApp, Settings};
use gyrorotor::physics::State;
use gyrorotor::sim::Intent;
use gyrorotor::ui::layout::ViewKind;

/// The window in points (the browser test's viewport).
const SIZE: [f32; 2] = [1280.0, 800.0];

fn harness(pixels_per_point: f32) -> Harness<'static, GyrorotorApp> {
    let settings = Settings {
        initial_conditions: vec![State::new(0.0, 0.0)],
        ..Settings::default()
    };
    let mut h = Harness::builder()
        .with_size(SIZE)
        .with_pixels_per_point(pixels_per_point)
        .with_step_dt(1.0 / 60.0)
        .wgpu()
        .build_eframe(move |cc| {
            let mut app = GyrorotorApp::from_settings(settings, None);
            app.attach(cc);
            app
        });
    h.state_mut().push_intent(Intent::SetRunning(false));
    h.run_steps(4);
    h
}

/// Every rectangle of the layout, by name.
fn rectangles(l: &ScreenRects) -> Vec<(String, egui::Rect)> {
    let views = [
        ("phase_plane", l.view(ViewKind::PhasePlane)),
        ("potential", l.view(ViewKind::Potential)),
        ("time_series", l.view(ViewKind::TimeSeries)),
        ("scene", l.view(ViewKind::Scene)),
        ("lambda_psi", l.view(ViewKind::LambdaPsi)),
    ];
    let mut out: Vec<(String, egui::Rect)> = views
        .into_iter()
        .filter_map(|(k, r)| r.map(|r| (k.to_owned(), r)))
        .collect();
    out.extend(l.tiles.iter().map(|&(k, r)| (format!("tiles.{k}"), r)));
    out.extend(l.sliders.iter().map(|(&k, &r)| (format!("sliders.{k}"), r)));
    out
}

/// The disc-coloured pixels of `rect` [points] in the picture: their share, and their centroid
/// as fractions of the rectangle (the browser test's measure).
fn disc(image: &image::RgbaImage, rect: egui::Rect, pixels_per_point: f32) -> (f64, [f64; 2]) {
    let px = |v: f32| (v * pixels_per_point).round() as u32;
    let (x0, y0, x1, y1) = (
        px(rect.min.x),
        px(rect.min.y),
        px(rect.max.x),
        px(rect.max.y),
    );
    let (mut n, mut sx, mut sy) = (0u64, 0.0, 0.0);
    for y in y0..y1 {
        for x in x0..x1 {
            let [r, g, b, _] = image.get_pixel(x, y).0.map(i32::from);
            if r > 90 && r > g + 30 && g > b + 30 {
                n += 1;
                sx += f64::from(x - x0);
                sy += f64::from(y - y0);
            }
        }
    }
    let (w, h) = (f64::from(x1 - x0), f64::from(y1 - y0));
    let n_f = n as f64;
    (n_f / (w * h), [sx / n_f / w, sy / n_f / h])
}

#[test]
fn at_two_pixels_per_point_the_layout_clicks_and_picture_match_one() {
    let mut one = harness(1.0);
    let mut two = harness(2.0);
    assert_eq!(two.ctx.pixels_per_point(), 2.0);

    // The same rectangles in points, within a pixel.
    let (l1, l2) = (one.state().layout(), two.state().layout());
    let (r1, r2) = (rectangles(&l1), rectangles(&l2));
    assert_eq!(
        r1.iter().map(|(k, _)| k).collect::<Vec<_>>(),
        r2.iter().map(|(k, _)| k).collect::<Vec<_>>()
    );
    assert!(r1.len() > 8, "{r1:?}");
    for ((name, a), (_, b)) in r1.iter().zip(&r2) {
        assert!(
            (a.min - b.min).length() <= 1.0 && (a.max - b.max).length() <= 1.0,
            "{name}: {a:?} at 1 pixel per point, {b:?} at 2"
        );
    }

    // Drawn at the device's pixels, the disc where it is at 1 pixel per point.
    let scene = l2.view(ViewKind::Scene).unwrap();
    let (p1, p2) = (one.render().unwrap(), two.render().unwrap());
    assert_eq!(p1.dimensions(), (1280, 800));
    assert_eq!(p2.dimensions(), (2560, 1600));
    let ((share1, c1), (share2, c2)) = (disc(&p1, scene, 1.0), disc(&p2, scene, 2.0));
    assert!(share1 > 0.02, "the disc shows: {share1}");
    assert!(
        (share1 - share2).abs() < 0.01
            && (c1[0] - c2[0]).abs() < 0.02
            && (c1[1] - c2[1]).abs() < 0.02,
        "disc: {share1} of the view at {c1:?} at 1 pixel per point, {share2} at {c2:?} at 2"
    );

    // A click at a point of the phase plane starts a trajectory there, to a pixel's worth.
    let transform = two.state().phase_plane_transform().unwrap();
    let target = PlotPoint::new(1.2, 2.0);
    let pos = transform.position_from_point(&target);
    common::click(&mut two, pos, egui::PointerButton::Primary);
    let trajectories = two.state().sim().trajectories();
    assert_eq!(trajectories.len(), 2, "one click, one trajectory");
    let ic = trajectories[1].initial;
    let one_px = transform.value_from_position(pos + egui::vec2(1.0, 1.0));
    assert!(
        (ic.phi_rad - target.x).abs() <= (one_px.x - target.x).abs()
            && (ic.dphi_rad_per_s - target.y).abs() <= (one_px.y - target.y).abs(),
        "started at {ic:?}, clicked at {target:?}"
    );

    // A click a quarter of the way along the ω2 rail sets the same ω2 at both densities.
    let omega2 = |h: &mut Harness<'_, GyrorotorApp>| {
        let rail = h.state().layout().sliders["omega2"];
        let at = egui::pos2(rail.min.x + 0.25 * rail.width(), rail.center().y);
        common::click(h, at, egui::PointerButton::Primary);
        (h.state().sim().params().omega2_rad_per_s(), rail.width())
    };
    let ((w1, rail), (w2, _)) = (omega2(&mut one), omega2(&mut two));
    assert!(w1 > 10.0 && w1 < 30.0, "ω2 = {w1}");
    assert!(
        (w1 - w2).abs() <= 80.0 / f64::from(rail),
        "ω2 {w1} at 1 pixel per point, {w2} at 2"
    );
}
