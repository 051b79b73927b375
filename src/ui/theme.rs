//! Fonts, colours, line widths: the theme (dark, light, projector) and the presentation mode.

use std::sync::Arc;

use eframe::egui::{self, Color32};

use crate::plots::{Rgb, Theme};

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

/// Colours and widths for the plots in a theme, normal or presentation (larger, thicker).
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
    /// The current parameter value, the selected energy, the programme ω2(t).
    pub current: Color32,
    /// Markers of the state now and cursors: the text's colour (white on dark, black on
    /// light).
    pub foreground: Color32,
    /// Marker radius [points].
    pub marker_radius: f32,
    /// The size of in-plot labels (a trajectory's number) [points].
    pub label_size: f32,
    /// The theme the colours are of.
    pub theme: Theme,
}

/// An sRGB colour of the plots' table as egui's.
pub fn color32((r, g, b): Rgb) -> Color32 {
    Color32::from_rgb(r, g, b)
}

impl Palette {
    /// The palette of `theme`, in presentation mode or not.
    pub fn new(theme: Theme, presentation: bool) -> Self {
        let c = theme.colors();
        let scale = c.line_scale as f32 * if presentation { 2.0 } else { 1.0 };
        let marker_radius = if presentation || theme == Theme::Projector {
            7.0
        } else {
            4.5
        };
        let foreground = if theme == Theme::Dark && presentation {
            Color32::WHITE
        } else {
            color32(c.text)
        };
        Self {
            line_width: 1.5 * scale,
            separatrix_width: 2.0 + 1.5 * (scale - 1.0),
            separatrix: color32(c.separatrix),
            contour: color32(c.contour),
            equilibrium: color32(c.equilibrium),
            potential: color32(c.potential),
            current: color32(c.current),
            foreground,
            marker_radius,
            label_size: 15.0 * text_scale(theme, presentation),
            theme,
        }
    }

    /// The colour of trajectory slot `i`.
    pub fn trajectory(&self, i: usize) -> Color32 {
        color32(self.theme.trajectory_rgb(i))
    }

    /// The plots' background.
    pub fn background(&self) -> Color32 {
        color32(self.theme.colors().background)
    }
}

/// Text sizes of a theme, in presentation mode or not, over egui's.
pub fn text_scale(theme: Theme, presentation: bool) -> f32 {
    theme.colors().text_scale as f32 * if presentation { 1.35 } else { 1.0 }
}

/// The visuals of a theme: egui's dark or light ones with the plots' background, and for
/// the projector (and the dark presentation mode) the text at full contrast.
pub fn visuals(theme: Theme, presentation: bool) -> egui::Visuals {
    let c = theme.colors();
    let mut v = if theme.is_light() {
        egui::Visuals::light()
    } else {
        egui::Visuals::dark()
    };
    v.extreme_bg_color = color32(c.background);
    match theme {
        Theme::Dark if presentation => {
            v.panel_fill = Color32::BLACK;
            v.window_fill = Color32::BLACK;
            v.extreme_bg_color = Color32::BLACK;
            v.override_text_color = Some(Color32::WHITE);
        }
        Theme::Dark => {
            // egui's weak text (its text at 60 %) falls under 4.5:1 on its panels: its text
            // a shade brighter, the weak text at 4.8:1.
            v.widgets.noninteractive.fg_stroke.color = Color32::from_gray(170);
            v.weak_text_color = Some(Color32::from_gray(135));
        }
        Theme::Light => {
            // egui's light weak text, warning orange and link blue fall under 4.5:1 on its
            // panels: darker ones.
            v.weak_text_color = Some(Color32::from_gray(96));
            v.widgets.noninteractive.fg_stroke.color = Color32::from_gray(50);
            v.warn_fg_color = Color32::from_rgb(160, 70, 0);
            v.hyperlink_color = Color32::from_rgb(0, 90, 170);
        }
        Theme::Projector => {
            v.panel_fill = Color32::WHITE;
            v.window_fill = Color32::WHITE;
            v.override_text_color = Some(Color32::BLACK);
            v.weak_text_color = Some(Color32::from_gray(70));
            v.warn_fg_color = Color32::from_rgb(140, 60, 0);
            v.hyperlink_color = Color32::from_rgb(0, 70, 150);
            v.widgets.noninteractive.bg_stroke = egui::Stroke::new(1.5, Color32::from_gray(120));
            v.widgets.inactive.bg_stroke = egui::Stroke::new(1.5, Color32::from_gray(90));
            v.selection.stroke = egui::Stroke::new(2.0, Color32::BLACK);
        }
    }
    v
}

/// Applies the visuals of the theme and mode: set explicitly (not left to the system),
/// text larger in the projector theme and in presentation mode.
pub fn apply(ctx: &egui::Context, theme: Theme, presentation: bool) {
    let egui_theme = if theme.is_light() {
        egui::Theme::Light
    } else {
        egui::Theme::Dark
    };
    ctx.set_theme(egui_theme);
    let mut style = (*ctx.style_of(egui_theme)).clone();
    let base = egui::Style::default();
    let scale = text_scale(theme, presentation);
    for (text_style, font) in style.text_styles.iter_mut() {
        let size = base
            .text_styles
            .get(text_style)
            .map_or(font.size, |f| f.size);
        font.size = size * scale;
    }
    style.visuals = visuals(theme, presentation);
    ctx.set_style_of(egui_theme, style);
}
