//! A plot model's items ([`crate::plots::Item`]) drawn with egui_plot, in the palette of the
//! mode: each role's colour, the widths and radii of the normal palette scaled for the
//! presentation mode (see [`crate::plots::Item`]).

use eframe::egui::{Align2, Color32, RichText};
use egui_plot::{HLine, Line, MarkerShape, PlotPoint, PlotUi, Points, Text, VLine};

use super::theme::Palette;
use crate::plots::{BASE_LINE_WIDTH_PT, BASE_MARKER_RADIUS_PT, Item, Role, Shape};

/// The colour of a role in `palette`.
pub fn color(palette: &Palette, role: Role) -> Color32 {
    match role {
        Role::Contour => palette.contour,
        Role::Separatrix => palette.separatrix,
        Role::Equilibrium => palette.equilibrium,
        Role::Potential => palette.potential,
        Role::Current => palette.current,
        Role::Trajectory(i) => palette.trajectory(i),
        Role::TrajectoryFaint(i) => palette.trajectory(i).gamma_multiply(0.6),
        Role::Overlay(k) => palette.trajectory(k).gamma_multiply(0.8),
    }
}

/// The width [pt] of a line of `role` that is `width_pt` wide in the normal palette: a
/// trajectory's lines scaled by the palette's line width, the separatrices and the potential
/// widened by the difference, the thin lines (contours, overlays) as they are.
pub fn line_width(palette: &Palette, role: Role, width_pt: f64) -> f32 {
    let base = BASE_LINE_WIDTH_PT as f32;
    let w = width_pt as f32;
    match role {
        Role::Trajectory(_) | Role::TrajectoryFaint(_) => w * palette.line_width / base,
        Role::Separatrix => w + palette.separatrix_width - 2.0,
        Role::Potential => w + palette.line_width - base,
        Role::Contour | Role::Equilibrium | Role::Current | Role::Overlay(_) => w,
    }
}

/// The radius [pt] of a marker `radius_pt` in the normal palette.
pub fn radius(palette: &Palette, radius_pt: f64) -> f32 {
    radius_pt as f32 + palette.marker_radius - BASE_MARKER_RADIUS_PT as f32
}

fn marker_shape(shape: Shape) -> MarkerShape {
    match shape {
        Shape::Circle => MarkerShape::Circle,
        Shape::Cross => MarkerShape::Cross,
        Shape::Diamond => MarkerShape::Diamond,
        Shape::Square => MarkerShape::Square,
    }
}

/// How the items behave on screen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Names {
    /// A portrait (the phase plane): markers named by their labels, lines not hovered (the
    /// view says what is under the pointer itself).
    Portrait,
    /// Curves (V(φ), φ(t)): lines named (the legend lists them) and hovered, markers
    /// unnamed.
    Curves,
    /// A section's many points (the Poincaré view): nothing hovered (the view says what is
    /// under the pointer itself; a search of 200 000 points a frame would not pay).
    Section,
}

/// A line of the model as egui_plot's (`None` for the other items).
pub fn line(item: &Item, palette: &Palette, names: Names) -> Option<Line<'static>> {
    let Item::Line {
        label,
        points,
        role,
        width_pt,
        dashed: _,
    } = item
    else {
        return None;
    };
    let line = Line::new(label.clone().unwrap_or_default(), points.clone())
        .color(color(palette, *role))
        .width(line_width(palette, *role, *width_pt));
    Some(match names {
        Names::Portrait | Names::Section => line.allow_hover(false),
        Names::Curves => line,
    })
}

/// Draws `items` in order.
pub fn draw(plot_ui: &mut PlotUi<'_>, items: &[Item], palette: &Palette, names: Names) {
    for item in items {
        match item {
            Item::Line { .. } => {
                if let Some(l) = line(item, palette, names) {
                    plot_ui.line(l);
                }
            }
            Item::Markers {
                label,
                points,
                shape,
                filled,
                role,
                radius_pt,
            } => {
                let name = match names {
                    Names::Portrait | Names::Section => label.clone().unwrap_or_default(),
                    Names::Curves => String::new(),
                };
                plot_ui.points(
                    Points::new(name, points.clone())
                        .shape(marker_shape(*shape))
                        .filled(*filled)
                        .radius(radius(palette, *radius_pt))
                        .color(color(palette, *role))
                        .allow_hover(names != Names::Section),
                );
            }
            // Solid on screen (dashed on paper).
            Item::HLine {
                label,
                y,
                role,
                width_pt,
                dashed: _,
            } => {
                plot_ui.hline(
                    HLine::new(label.clone().unwrap_or_default(), *y)
                        .color(color(palette, *role))
                        .width(*width_pt as f32),
                );
            }
            Item::VLine { x, role, width_pt } => {
                plot_ui.vline(
                    VLine::new("", *x)
                        .color(color(palette, *role))
                        .width(*width_pt as f32),
                );
            }
            Item::Text { at, text, role } => {
                let label = RichText::new(text.as_str())
                    .color(color(palette, *role))
                    .size(palette.label_size)
                    .strong();
                plot_ui.text(
                    Text::new("", PlotPoint::new(at[0], at[1]), label)
                        .anchor(Align2::LEFT_BOTTOM)
                        .allow_hover(false),
                );
            }
        }
    }
}

/// Two fingers dragged over a plot pan it (a pinch zooms it: egui_plot's own); a plot calls
/// this inside its `show` where it allows zooming.
pub fn two_finger_pan(plot_ui: &mut PlotUi<'_>) {
    let Some(touch) = plot_ui.ctx().input(|i| i.multi_touch()) else {
        return;
    };
    let d = touch.translation_delta;
    if d == eframe::egui::Vec2::ZERO || !plot_ui.response().rect.contains(touch.center_pos) {
        return;
    }
    let [dx_per_pt, dy_per_pt] = plot_ui.transform().dvalue_dpos();
    plot_ui.translate_bounds(eframe::egui::vec2(
        (-f64::from(d.x) * dx_per_pt) as f32,
        (-f64::from(d.y) * dy_per_pt) as f32,
    ));
}
