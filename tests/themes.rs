//! The themes' colours, computed from the palettes the app and the figures draw with: text
//! contrasts with its background by at least 4.5:1 and curves, markers and the disc's colours
//! by at least 3:1 (WCAG 2.2, 1.4.3 and 1.4.11), in every theme, presentation mode or not; and
//! the trajectories' colours stay apart for deuteranopia, protanopia and tritanopia (Machado,
//! Oliveira & Fernandes 2009, severity 1) by a CIEDE2000 difference of at least
//! [`MIN_DELTA_E`] between every pair, and from the separatrices'.

#![allow(clippy::unwrap_used)] // tests may unwrap

use eframe::egui::{Color32, Visuals};
use gyrorotor::plots::palette::TRAJECTORY_SLOTS;
use gyrorotor::plots::{Rgb, Role, Theme};
use gyrorotor::scene::renderer::colors;
use gyrorotor::ui::theme::{Palette, visuals};

/// The least CIEDE2000 difference between two trajectories' colours (and a trajectory's and
/// the separatrices'), in normal vision and in each dichromacy. 10 is about five just
/// noticeable differences: two thin lines side by side are told apart at a glance.
const MIN_DELTA_E: f64 = 10.0;

// ---- colour science -------------------------------------------------------------------

/// sRGB-encoded component → linear.
fn linear(c: f64) -> f64 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

fn linear_rgb((r, g, b): Rgb) -> [f64; 3] {
    [r, g, b].map(|c| linear(f64::from(c) / 255.0))
}

/// WCAG's relative luminance.
fn luminance(rgb: [f64; 3]) -> f64 {
    0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]
}

/// WCAG's contrast ratio of two sRGB colours.
fn contrast(a: Rgb, b: Rgb) -> f64 {
    let (la, lb) = (luminance(linear_rgb(a)), luminance(linear_rgb(b)));
    (la.max(lb) + 0.05) / (la.min(lb) + 0.05)
}

/// A dichromat's view of a colour.
#[derive(Clone, Copy, Debug)]
enum Vision {
    Normal,
    Protanopia,
    Deuteranopia,
    Tritanopia,
}

const VISIONS: [Vision; 4] = [
    Vision::Normal,
    Vision::Protanopia,
    Vision::Deuteranopia,
    Vision::Tritanopia,
];

/// Machado, Oliveira & Fernandes (2009), severity 1.0, on linear RGB.
fn simulate(vision: Vision, rgb: [f64; 3]) -> [f64; 3] {
    let m: [[f64; 3]; 3] = match vision {
        Vision::Normal => return rgb,
        Vision::Protanopia => [
            [0.152286, 1.052583, -0.204868],
            [0.114503, 0.786281, 0.099216],
            [-0.003882, -0.048116, 1.051998],
        ],
        Vision::Deuteranopia => [
            [0.367322, 0.860646, -0.227968],
            [0.280085, 0.672501, 0.047413],
            [-0.011820, 0.042940, 0.968881],
        ],
        Vision::Tritanopia => [
            [1.255528, -0.076749, -0.178779],
            [-0.078411, 0.930809, 0.147602],
            [0.004733, 0.691367, 0.303900],
        ],
    };
    m.map(|row| (row[0] * rgb[0] + row[1] * rgb[1] + row[2] * rgb[2]).clamp(0.0, 1.0))
}

/// CIELAB (D65) of linear sRGB.
fn lab(rgb: [f64; 3]) -> [f64; 3] {
    let [r, g, b] = rgb;
    let x = (0.4124564 * r + 0.3575761 * g + 0.1804375 * b) / 0.95047;
    let y = 0.2126729 * r + 0.7151522 * g + 0.0721750 * b;
    let z = (0.0193339 * r + 0.1191920 * g + 0.9503041 * b) / 1.08883;
    let f = |t: f64| {
        if t > 216.0 / 24389.0 {
            t.cbrt()
        } else {
            (24389.0 / 27.0 * t + 16.0) / 116.0
        }
    };
    let (fx, fy, fz) = (f(x), f(y), f(z));
    [116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)]
}

/// CIEDE2000 (Sharma, Wu & Dalal 2005), kL = kC = kH = 1.
fn delta_e_2000(lab1: [f64; 3], lab2: [f64; 3]) -> f64 {
    let [l1, a1, b1] = lab1;
    let [l2, a2, b2] = lab2;
    let c_bar = (a1.hypot(b1) + a2.hypot(b2)) / 2.0;
    let g = 0.5 * (1.0 - (c_bar.powi(7) / (c_bar.powi(7) + 25f64.powi(7))).sqrt());
    let (a1p, a2p) = ((1.0 + g) * a1, (1.0 + g) * a2);
    let (c1p, c2p) = (a1p.hypot(b1), a2p.hypot(b2));
    let hue = |b: f64, a: f64| {
        if a == 0.0 && b == 0.0 {
            0.0
        } else {
            b.atan2(a).to_degrees().rem_euclid(360.0)
        }
    };
    let (h1p, h2p) = (hue(b1, a1p), hue(b2, a2p));
    let dl = l2 - l1;
    let dc = c2p - c1p;
    let dh_deg = if c1p * c2p == 0.0 {
        0.0
    } else {
        let d = h2p - h1p;
        if d > 180.0 {
            d - 360.0
        } else if d < -180.0 {
            d + 360.0
        } else {
            d
        }
    };
    let dh = 2.0 * (c1p * c2p).sqrt() * (dh_deg.to_radians() / 2.0).sin();
    let l_bar = (l1 + l2) / 2.0;
    let cp_bar = (c1p + c2p) / 2.0;
    let h_bar = if c1p * c2p == 0.0 {
        h1p + h2p
    } else if (h1p - h2p).abs() <= 180.0 {
        (h1p + h2p) / 2.0
    } else if h1p + h2p < 360.0 {
        (h1p + h2p + 360.0) / 2.0
    } else {
        (h1p + h2p - 360.0) / 2.0
    };
    let cos = |deg: f64| deg.to_radians().cos();
    let t =
        1.0 - 0.17 * cos(h_bar - 30.0) + 0.24 * cos(2.0 * h_bar) + 0.32 * cos(3.0 * h_bar + 6.0)
            - 0.20 * cos(4.0 * h_bar - 63.0);
    let d_theta = 30.0 * (-((h_bar - 275.0) / 25.0).powi(2)).exp();
    let r_c = 2.0 * (cp_bar.powi(7) / (cp_bar.powi(7) + 25f64.powi(7))).sqrt();
    let s_l = 1.0 + 0.015 * (l_bar - 50.0).powi(2) / (20.0 + (l_bar - 50.0).powi(2)).sqrt();
    let s_c = 1.0 + 0.045 * cp_bar;
    let s_h = 1.0 + 0.015 * cp_bar * t;
    let r_t = -(2.0 * d_theta).to_radians().sin() * r_c;
    ((dl / s_l).powi(2) + (dc / s_c).powi(2) + (dh / s_h).powi(2) + r_t * (dc / s_c) * (dh / s_h))
        .sqrt()
}

/// The least difference of two sRGB colours over every vision, and the vision it is in.
fn least_difference(a: Rgb, b: Rgb) -> (f64, Vision) {
    VISIONS
        .iter()
        .map(|&v| {
            let d = delta_e_2000(
                lab(simulate(v, linear_rgb(a))),
                lab(simulate(v, linear_rgb(b))),
            );
            (d, v)
        })
        .min_by(|x, y| x.0.total_cmp(&y.0))
        .unwrap()
}

fn rgb(c: Color32) -> Rgb {
    assert_eq!(c.a(), 255, "{c:?} is not opaque");
    (c.r(), c.g(), c.b())
}

/// A colour with alpha (egui's premultiplied) over an opaque background.
fn over(c: Color32, background: Rgb) -> Rgb {
    let alpha = f64::from(c.a()) / 255.0;
    let mix = |fg: u8, bg: u8| (f64::from(fg) + f64::from(bg) * (1.0 - alpha)).round() as u8;
    (
        mix(c.r(), background.0),
        mix(c.g(), background.1),
        mix(c.b(), background.2),
    )
}

// ---- the tests --------------------------------------------------------------------------

#[test]
fn the_colour_difference_matches_sharmas_test_data() {
    // Pairs 1, 17, 13 and 25 of Sharma, Wu & Dalal (2005), Table 1.
    for (a, b, expected) in [
        ([50.0, 2.6772, -79.7751], [50.0, 0.0, -82.7485], 2.0425),
        ([50.0, 2.5, 0.0], [73.0, 25.0, -18.0], 27.1492),
        ([50.0, 2.49, -0.001], [50.0, -2.49, 0.0009], 7.1792),
        (
            [60.2574, -34.0099, 36.2677],
            [60.4626, -34.1751, 39.4387],
            1.2644,
        ),
    ] {
        let d = delta_e_2000(a, b);
        assert!((d - expected).abs() < 1e-4, "{a:?} {b:?}: {d} ≠ {expected}");
    }
    // White stays white; the simulations keep a grey grey.
    for v in VISIONS {
        let grey = simulate(v, [0.5, 0.5, 0.5]);
        assert!(
            grey.iter().all(|c| (c - 0.5).abs() < 0.01),
            "{v:?}: {grey:?}"
        );
    }
}

#[test]
fn the_old_palette_fails_where_the_new_one_holds() {
    // The test can fail: the palette before (matplotlib's tab10) put its green and orange
    // within 1.3 of each other for a protanope.
    let (d, _) = least_difference((44, 160, 44), (255, 127, 14));
    assert!(d < 2.0, "{d}");
}

#[test]
fn every_pair_of_trajectory_colours_stays_apart_in_every_vision() {
    for theme in Theme::ALL {
        let c = theme.colors();
        let mut least = (f64::INFINITY, String::new());
        for i in 0..TRAJECTORY_SLOTS {
            let mut others: Vec<(Rgb, String)> = (i + 1..TRAJECTORY_SLOTS)
                .map(|j| (c.trajectories[j], format!("slot {j}")))
                .collect();
            others.push((c.separatrix, "the separatrix".to_owned()));
            for (other, name) in others {
                let (d, vision) = least_difference(c.trajectories[i], other);
                assert!(
                    d >= MIN_DELTA_E,
                    "{theme:?}: slot {i} {:?} and {name} {other:?}: ΔE00 {d:.2} for {vision:?}",
                    c.trajectories[i]
                );
                if d < least.0 {
                    least = (d, format!("slot {i} and {name}, {vision:?}"));
                }
            }
        }
        println!("{}: least ΔE00 {:.2} ({})", theme.name(), least.0, least.1);
    }
}

/// The pairs of text and background the app's panels, windows, fields and buttons show.
fn text_pairs(v: &Visuals) -> Vec<(&'static str, Color32, Color32)> {
    let w = &v.widgets;
    let mut pairs = Vec::new();
    for (bg_name, bg) in [
        ("panel", v.panel_fill),
        ("window", v.window_fill),
        ("text field", v.text_edit_bg_color()),
    ] {
        pairs.push((bg_name, v.text_color(), bg));
        pairs.push((bg_name, v.weak_text_color(), bg));
        pairs.push((bg_name, v.warn_fg_color, bg));
        pairs.push((bg_name, v.hyperlink_color, bg));
        pairs.push((bg_name, w.noninteractive.fg_stroke.color, bg));
    }
    for (state, widget) in [
        ("inactive", &w.inactive),
        ("hovered", &w.hovered),
        ("active", &w.active),
        ("open", &w.open),
    ] {
        let text = v.override_text_color.unwrap_or(widget.fg_stroke.color);
        pairs.push((state, text, widget.weak_bg_fill));
        pairs.push((state, text, widget.bg_fill));
    }
    pairs
}

#[test]
fn text_contrasts_with_its_background_by_at_least_4_5_to_1() {
    for theme in Theme::ALL {
        for presentation in [false, true] {
            let v = visuals(theme, presentation);
            let mut least = f64::INFINITY;
            for (name, text, bg) in text_pairs(&v) {
                let bg = rgb(bg);
                let ratio = contrast(over(text, bg), bg);
                assert!(
                    ratio >= 4.5,
                    "{theme:?} (presentation {presentation}): text {text:?} on {name} {bg:?}: {ratio:.2}:1"
                );
                least = least.min(ratio);
            }
            // The figures' text on their canvas.
            let c = theme.colors();
            let figure = contrast(c.text, c.background);
            assert!(figure >= 4.5, "{theme:?}: the figures' text {figure:.2}:1");
            println!(
                "{} (presentation {presentation}): text ≥ {least:.2}:1, figures' text {figure:.2}:1",
                theme.name()
            );
        }
    }
}

#[test]
fn curves_and_markers_contrast_with_the_plots_background_by_at_least_3_to_1() {
    for theme in Theme::ALL {
        for presentation in [false, true] {
            let palette = Palette::new(theme, presentation);
            let v = visuals(theme, presentation);
            let mut roles = vec![
                Role::Contour,
                Role::Separatrix,
                Role::Equilibrium,
                Role::Potential,
                Role::Current,
            ];
            roles.extend((0..TRAJECTORY_SLOTS).map(Role::Trajectory));
            let mut least = f64::INFINITY;
            // On screen: the plot's background and the panel around it.
            for bg in [v.extreme_bg_color, v.panel_fill] {
                let bg = rgb(bg);
                let mut drawn: Vec<(String, Color32)> = roles
                    .iter()
                    .map(|&r| {
                        (
                            format!("{r:?}"),
                            gyrorotor::ui::plot_items::color(&palette, r),
                        )
                    })
                    .collect();
                drawn.push(("the state now".into(), palette.foreground));
                for (name, color) in drawn {
                    let ratio = contrast(over(color, bg), bg);
                    assert!(
                        ratio >= 3.0,
                        "{theme:?} (presentation {presentation}): {name} {color:?} on {bg:?}: {ratio:.2}:1"
                    );
                    least = least.min(ratio);
                }
            }
            // On paper: every role on the figure's canvas.
            let c = theme.colors();
            for &role in &roles {
                let ratio = contrast(theme.role_rgb(role), c.background);
                assert!(ratio >= 3.0, "{theme:?} figure: {role:?} {ratio:.2}:1");
                least = least.min(ratio);
            }
            println!(
                "{} (presentation {presentation}): curves and markers ≥ {least:.2}:1",
                theme.name()
            );
        }
    }
}

/// A linear-RGB part colour as sRGB.
fn srgb_of_linear(c: [f32; 4]) -> Rgb {
    let encode = |v: f32| {
        let v = f64::from(v).clamp(0.0, 1.0);
        let s = if v <= 0.0031308 {
            12.92 * v
        } else {
            1.055 * v.powf(1.0 / 2.4) - 0.055
        };
        (s * 255.0).round() as u8
    };
    (encode(c[0]), encode(c[1]), encode(c[2]))
}

#[test]
fn the_discs_and_the_parts_colours_contrast_with_the_scenes_background() {
    // The parts that show the motion (the ground, its grid and the shadow are the floor).
    let parts = [
        ("disc, even sectors", colors::DISC_EVEN),
        ("disc, odd sectors", colors::DISC_ODD),
        ("rim", colors::RIM),
        ("support", colors::SUPPORT),
        ("shaft", colors::SHAFT),
        ("bearing", colors::BEARING),
        ("centre of mass", colors::CENTRE),
        ("rim marker", colors::RIM_MARKER),
        ("reaction", colors::REACTION),
        ("axes", colors::AXES),
        ("ω1", colors::OMEGA1),
        ("ω2", colors::OMEGA2),
        ("φ", colors::PHI),
        ("φ's reference", colors::PHI_REFERENCE),
    ];
    for theme in Theme::ALL {
        let background = theme.colors().scene_background;
        let mut least = f64::INFINITY;
        for (name, color) in parts {
            let shown = srgb_of_linear(colors::in_theme(color, theme));
            let ratio = contrast(shown, background);
            assert!(
                ratio >= 3.0,
                "{theme:?}: the {name} {shown:?} on {background:?}: {ratio:.2}:1"
            );
            least = least.min(ratio);
        }
        // The trails, in the trajectories' colours.
        for i in 0..TRAJECTORY_SLOTS {
            let ratio = contrast(theme.trajectory_rgb(i), background);
            assert!(ratio >= 3.0, "{theme:?}: trail {i} {ratio:.2}:1");
            least = least.min(ratio);
        }
        // The disc's two sets of sectors tell its turning apart from each other.
        let (even, odd) = (
            srgb_of_linear(colors::in_theme(colors::DISC_EVEN, theme)),
            srgb_of_linear(colors::in_theme(colors::DISC_ODD, theme)),
        );
        assert!(
            contrast(even, odd) >= 1.5,
            "{theme:?}: sectors {even:?} {odd:?}"
        );
        println!("{}: the scene's parts ≥ {least:.2}:1", theme.name());
    }
    // The dark frame is the renderer's own: its background is the theme's.
    let dark = Theme::Dark.colors().scene_background;
    assert_eq!(dark, (20, 20, 23));
}
