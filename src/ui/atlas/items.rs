//! The atlas' plot items and texts, built by small pure helpers: the picture, the curves,
//! the symmetric line, the hover text.

use eframe::egui::{self, Color32};
use egui_plot::{Line, LineStyle, PlotImage, PlotPoint, PlotPoints};

use crate::physics::transitions::TransitionKind;
use crate::physics::{ParamField, Params, Regime};
use crate::sim::{AtlasAxis, TransitionCurve};

use super::super::field_label;
use super::super::params::slider_range;
use super::super::theme::Palette;

/// What the hover says at a cell: the two values, the regime and its equilibria.
pub fn hover_text(p: &Params, x_field: ParamField, y_field: ParamField) -> String {
    let regime = Regime::at(p);
    let omega_sq = match regime.omega_sq_sign {
        1 => "Ω² > 0",
        -1 => "Ω² < 0",
        _ => "Ω² = 0",
    };
    format!(
        "{} = {}, {} = {}: {}, {} equilibria ({} centre(s), {} saddle(s)), {omega_sq}",
        field_label(x_field),
        value_text(p.get(x_field)),
        field_label(y_field),
        value_text(p.get(y_field)),
        regime.name(),
        regime.equilibria(),
        regime.centers,
        regime.saddles,
    )
}

/// A value with five significant digits (at least none after the point).
pub(super) fn value_text(v: f64) -> String {
    let magnitude = if v == 0.0 {
        0
    } else {
        // |log10| of a finite value is below 400: the cast cannot truncate.
        v.abs().log10().floor() as i32
    };
    let decimals = (4 - magnitude).clamp(0, 9) as usize;
    format!("{:.decimals$}", v + 0.0)
}

/// The grid value nearest to `v` (ascending values).
pub(super) fn nearest(values: &[f64], v: f64) -> f64 {
    let k = values.partition_point(|&w| w < v);
    let below = k.checked_sub(1).and_then(|i| values.get(i));
    match (below, values.get(k)) {
        (Some(&a), Some(&b)) => {
            if v - a <= b - v {
                a
            } else {
                b
            }
        }
        (Some(&a), None) => a,
        (None, Some(&b)) => b,
        (None, None) => v,
    }
}

/// The picture as a plot item: one texel per cell, centred on the cell's grid values (so the
/// picture reaches half a cell beyond the ranges).
pub(super) fn picture_item(x: &AtlasAxis, y: &AtlasAxis, id: egui::TextureId) -> PlotImage {
    let extent = |a: &AtlasAxis| -> (f64, f64) {
        let (lo, hi) = (a.values[0], a.values[a.values.len() - 1]);
        let cell = (hi - lo) / (a.values.len() - 1).max(1) as f64;
        (0.5 * (lo + hi), (hi - lo) + cell)
    };
    let ((cx, w), (cy, h)) = (extent(x), extent(y));
    // Plot sizes are f32 in egui_plot; the ranges are far inside its precision.
    PlotImage::new("regimes", id, PlotPoint::new(cx, cy), [w as f32, h as f32])
}

/// The transition curves as lines: folds solid, pitchforks dashed.
pub(super) fn curve_items<'a>(curves: &'a [TransitionCurve], palette: &Palette) -> Vec<Line<'a>> {
    curves
        .iter()
        .map(|c| {
            let owned: PlotPoints<'_> = c.points.iter().copied().collect();
            let line = Line::new(c.kind.name(), owned).width(palette.line_width + 0.5);
            match c.kind {
                TransitionKind::Fold => line.color(Color32::from_gray(15)),
                TransitionKind::Pitchfork => {
                    line.color(Color32::WHITE).style(LineStyle::dashed_dense())
                }
            }
        })
        .collect()
}

/// The lines where the portrait is symmetric, where an axis crosses zero inside its range
/// (a = 0: k_a = 0, a perfect pitchfork; only a's slider range has 0 inside), dotted.
pub(super) fn symmetric_lines(x_field: ParamField, y_field: ParamField) -> Vec<Line<'static>> {
    let (x_lo, x_hi) = slider_range(x_field);
    let (y_lo, y_hi) = slider_range(y_field);
    let mut out = Vec::new();
    if x_field == ParamField::A && x_lo < 0.0 && x_hi > 0.0 {
        let points: PlotPoints<'_> = vec![[0.0, y_lo], [0.0, y_hi]].into();
        out.push(symmetric_line(points));
    }
    if y_field == ParamField::A && y_lo < 0.0 && y_hi > 0.0 {
        let points: PlotPoints<'_> = vec![[x_lo, 0.0], [x_hi, 0.0]].into();
        out.push(symmetric_line(points));
    }
    out
}

pub(super) fn symmetric_line(points: PlotPoints<'static>) -> Line<'static> {
    Line::new("a = 0: symmetric", points)
        .color(Color32::from_gray(200))
        .width(1.0)
        .style(LineStyle::dotted_dense())
}
