//! A plot model ([`crate::plots::PlotModel`]) drawn with plotters: each item in its role's
//! print colour, in order (later ones on top), labelled series in the legend.

use plotters::prelude::*;

use super::chart::{
    Axes, Chart, DrawResult, PlotMapping, chart_on, color, colored, label_style, legend,
    legend_line, len, mapping_of, on_canvas, width, with_caption,
};
use super::{Figure, FigureError, FigureOptions};
use crate::plots::Theme;
use crate::plots::{Corner, Item, PlotModel, Shape};
use plotters::style::text_anchor::{HPos, Pos, VPos};

/// The stroke of an unfilled marker (○, ×, ◇) [px].
const MARKER_STROKE_PX: f64 = 1.5;
/// The stroke of a trajectory's start □ [px].
const START_STROKE_PX: f64 = 1.2;
/// A dashed line's dash and gap [px].
const DASH_PX: (f64, f64) = (8.0, 5.0);

/// Draws the figure of plot models, stacked top to bottom in equal parts above the caption;
/// the mapping is the first plot's.
pub(super) fn render(
    caption: &[String],
    options: &FigureOptions,
    plots: &[PlotModel],
) -> Result<Figure, FigureError> {
    let theme = options.theme;
    on_canvas(options, |root| {
        let top = with_caption(root, caption, theme)?;
        let areas = top.split_evenly((plots.len().max(1), 1));
        let mut first = None;
        for (plot, area) in plots.iter().zip(&areas) {
            let axes = Axes {
                title: &plot.title,
                x_desc: &plot.x_label,
                y_desc: &plot.y_label,
                x_range: plot.x_range,
                y_range: plot.y_range,
            };
            let mut chart = chart_on(area, &axes, theme)?;
            draw_items(&mut chart, plot, theme)?;
            if let Some(corner) = plot.legend.filter(|_| plot.has_labels()) {
                legend(&mut chart, position_of(corner), theme)?;
            }
            first.get_or_insert_with(|| mapping_of(&chart, &axes));
        }
        Ok(first.unwrap_or(PlotMapping {
            x_range: (0.0, 1.0),
            y_range: (0.0, 1.0),
            x_px: (0.0, 1.0),
            y_px: (1.0, 0.0),
        }))
    })
}

fn position_of(corner: Corner) -> SeriesLabelPosition {
    match corner {
        Corner::UpperRight => SeriesLabelPosition::UpperRight,
        Corner::LowerRight => SeriesLabelPosition::LowerRight,
    }
}

/// Draws every item of `plot` on its chart, in `theme`'s colours and line widths.
pub(super) fn draw_items(chart: &mut Chart<'_, '_>, plot: &PlotModel, theme: Theme) -> DrawResult {
    let scale = theme.colors().line_scale;
    let color = |role| color(theme, role);
    // Labels go to the legend only where the plot has one (the phase plane names its
    // separatrices for the app's hover, not for a legend).
    let legend = plot.legend.is_some();
    for item in &plot.items {
        match item {
            Item::Line {
                label,
                points,
                role,
                width_pt,
                dashed,
            } => {
                let points = points.iter().map(|p| (p[0], p[1])).collect();
                let style = (color(*role), *width_pt * scale, *dashed);
                line(chart, points, style, label_if(legend, label))?;
            }
            Item::HLine {
                label,
                y,
                role,
                width_pt,
                dashed,
            } => {
                let (x0, x1) = plot.x_range;
                let style = (color(*role), *width_pt * scale, *dashed);
                line(
                    chart,
                    vec![(x0, *y), (x1, *y)],
                    style,
                    label_if(legend, label),
                )?;
            }
            Item::Text { at, text, role } => {
                let style = colored(label_style(theme), color(*role))
                    .pos(Pos::new(HPos::Left, VPos::Bottom));
                chart.draw_series(std::iter::once(
                    EmptyElement::at((at[0], at[1]))
                        + plotters::element::Text::new(text.clone(), (len(4.0), -len(3.0)), style),
                ))?;
            }
            Item::VLine { x, role, width_pt } => {
                let (y0, y1) = plot.y_range;
                let style = (color(*role), *width_pt * scale, false);
                line(chart, vec![(*x, y0), (*x, y1)], style, None)?;
            }
            Item::Markers {
                label: _,
                points,
                shape,
                filled,
                role,
                radius_pt,
            } => {
                for p in points {
                    marker(
                        chart,
                        *shape,
                        *filled,
                        color(*role),
                        *radius_pt,
                        (p[0], p[1]),
                    )?;
                }
            }
        }
    }
    Ok(())
}

fn label_if(legend: bool, label: &Option<String>) -> Option<&str> {
    label.as_deref().filter(|_| legend)
}

/// A polyline (dashed where asked), in the legend where labelled.
fn line(
    chart: &mut Chart<'_, '_>,
    points: Vec<(f64, f64)>,
    (color, width_px, dashed): (RGBAColor, f64, bool),
    label: Option<&str>,
) -> DrawResult {
    let style = color.stroke_width(width(width_px));
    let series = if dashed {
        chart.draw_series(DashedLineSeries::new(
            points,
            len(DASH_PX.0),
            len(DASH_PX.1),
            style,
        ))?
    } else {
        chart.draw_series(std::iter::once(PathElement::new(points, style)))?
    };
    if let Some(label) = label {
        series.label(label).legend(legend_line(color, width_px));
    }
    Ok(())
}

/// One marker of `shape` at a plot point: ○/● circles, × crosses, ◇ diamonds, □ squares
/// (the last two as closed polylines: plotters writes no stroke width for an unfilled
/// rectangle).
fn marker(
    chart: &mut Chart<'_, '_>,
    shape: Shape,
    filled: bool,
    color: RGBAColor,
    radius_px: f64,
    at: (f64, f64),
) -> DrawResult {
    let r = len(radius_px);
    let stroke = color.stroke_width(width(MARKER_STROKE_PX));
    match shape {
        Shape::Circle if filled => {
            chart.draw_series(std::iter::once(Circle::new(at, r, color.filled())))?;
        }
        Shape::Circle => {
            chart.draw_series(std::iter::once(Circle::new(at, r, stroke)))?;
        }
        Shape::Cross => {
            chart.draw_series(std::iter::once(Cross::new(at, r, stroke)))?;
        }
        Shape::Diamond => {
            let diamond = vec![(0, -r), (r, 0), (0, r), (-r, 0), (0, -r)];
            chart.draw_series(std::iter::once(
                EmptyElement::at(at) + PathElement::new(diamond, stroke),
            ))?;
        }
        Shape::Square => {
            let square = vec![(-r, -r), (r, -r), (r, r), (-r, r), (-r, -r)];
            let style = color.stroke_width(width(START_STROKE_PX));
            chart.draw_series(std::iter::once(
                EmptyElement::at(at) + PathElement::new(square, style),
            ))?;
        }
    }
    Ok(())
}
