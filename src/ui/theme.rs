//! Fonts, colours, line widths and the presentation mode.

use std::sync::Arc;

use eframe::egui::{self, Color32};

/// The proportional font: a subset of egui's Ubuntu Light (`assets/fonts/subset.py`).
pub const PROPORTIONAL_FONT: &[u8] =
    include_bytes!("../../assets/fonts/Ubuntu-Light-gyrorotor.ttf");
/// The monospace font (plot read-outs): a subset of egui's Hack.
pub const MONOSPACE_FONT: &[u8] = include_bytes!("../../assets/fonts/Hack-Regular-gyrorotor.ttf");

/// The app's fonts: egui's own two, cut to the characters the app uses (the full ones are a
/// sixth of the web build's download). The same on every platform, so snapshots show what
/// the browser shows.
pub fn font_definitions() -> egui::FontDefinitions {
    let mut defs = egui::FontDefinitions::empty();
    for (name, bytes) in [
        ("Ubuntu-Light", PROPORTIONAL_FONT),
        ("Hack", MONOSPACE_FONT),
    ] {
        defs.font_data.insert(
            name.to_owned(),
            Arc::new(egui::FontData::from_static(bytes)),
        );
    }
    defs.families.insert(
        egui::FontFamily::Proportional,
        vec!["Ubuntu-Light".to_owned()],
    );
    defs.families.insert(
        egui::FontFamily::Monospace,
        vec!["Hack".to_owned(), "Ubuntu-Light".to_owned()],
    );
    defs
}

/// The frame of the side, top and bottom panels: egui's, except that on the web its fill is
/// left to the canvas' clear, which has the panels' colour (`web::WebApp::clear_color`). On a
/// software rasterizer (SwiftShader in a browser without a GPU) egui's filled rectangles over
/// the whole canvas took half of a frame's time; the clear is nearly free. The same pixels.
pub fn panel_frame(style: &egui::Style) -> egui::Frame {
    fill_left_to_the_clear(egui::Frame::side_top_panel(style))
}

/// The central panel's frame, as [`panel_frame`] (egui's, without its fill on the web).
pub fn central_frame(style: &egui::Style) -> egui::Frame {
    fill_left_to_the_clear(egui::Frame::central_panel(style))
}

fn fill_left_to_the_clear(frame: egui::Frame) -> egui::Frame {
    if cfg!(target_arch = "wasm32") {
        frame.fill(Color32::TRANSPARENT)
    } else {
        frame
    }
}

/// Colours and widths for the plots, normal or presentation (high contrast, thick).
#[derive(Clone, Copy, Debug)]
pub struct Palette {
    /// Width of trajectory lines [points].
    pub line_width: f32,
    /// Width of separatrices [points].
    pub separatrix_width: f32,
    /// Separatrix colour.
    pub separatrix: Color32,
    /// Contour colour.
    pub contour: Color32,
    /// Equilibrium marker colour.
    pub equilibrium: Color32,
    /// Potential curve colour.
    pub potential: Color32,
    /// Marker radius [points].
    pub marker_radius: f32,
    presentation: bool,
}

/// The trajectories' colours: the plots' one table ([`crate::plots::palette`]), the same on
/// paper.
const TRAJECTORY_COLORS: [Color32; 10] = {
    let table = crate::plots::palette::TRAJECTORY_COLORS;
    let mut out = [Color32::BLACK; 10];
    let mut i = 0;
    while i < out.len() {
        let (r, g, b) = table[i];
        out[i] = Color32::from_rgb(r, g, b);
        i += 1;
    }
    out
};

const HIGH_CONTRAST_COLORS: [Color32; 6] = [
    Color32::from_rgb(0, 200, 255),
    Color32::from_rgb(255, 60, 60),
    Color32::from_rgb(80, 255, 80),
    Color32::from_rgb(255, 230, 0),
    Color32::from_rgb(255, 120, 255),
    Color32::from_rgb(255, 255, 255),
];

impl Palette {
    /// The palette for the current mode.
    pub fn new(presentation: bool) -> Self {
        if presentation {
            Self {
                line_width: 3.0,
                separatrix_width: 3.5,
                separatrix: Color32::from_rgb(255, 170, 0),
                contour: Color32::from_gray(110),
                equilibrium: Color32::WHITE,
                potential: Color32::from_rgb(0, 200, 255),
                marker_radius: 7.0,
                presentation,
            }
        } else {
            Self {
                line_width: 1.5,
                separatrix_width: 2.0,
                separatrix: Color32::from_rgb(230, 120, 0),
                contour: Color32::from_gray(120).gamma_multiply(0.6),
                equilibrium: Color32::from_gray(220),
                potential: Color32::from_rgb(31, 119, 180),
                marker_radius: 4.5,
                presentation,
            }
        }
    }

    /// The colour of trajectory slot `i`.
    pub fn trajectory(&self, i: usize) -> Color32 {
        if self.presentation {
            HIGH_CONTRAST_COLORS[i % HIGH_CONTRAST_COLORS.len()]
        } else {
            TRAJECTORY_COLORS[i % TRAJECTORY_COLORS.len()]
        }
    }
}

/// Applies the visuals of the mode: dark theme always (set explicitly, not left to the
/// system), larger text and pure black background in presentation mode.
pub fn apply(ctx: &egui::Context, presentation: bool) {
    ctx.set_theme(egui::Theme::Dark);
    let mut style = (*ctx.style_of(egui::Theme::Dark)).clone();
    let base = egui::Style::default();
    for (text_style, font) in style.text_styles.iter_mut() {
        let size = base
            .text_styles
            .get(text_style)
            .map_or(font.size, |f| f.size);
        font.size = if presentation { size * 1.35 } else { size };
    }
    style.visuals = if presentation {
        let mut v = egui::Visuals::dark();
        v.panel_fill = Color32::BLACK;
        v.window_fill = Color32::BLACK;
        v.extreme_bg_color = Color32::BLACK;
        v.override_text_color = Some(Color32::WHITE);
        v
    } else {
        egui::Visuals::dark()
    };
    ctx.set_style_of(egui::Theme::Dark, style);
}
