//! What every figure shares: the SVG document on its theme's background, the title, the chart
//! with its axes and labels, the caption under it, the colours and the plot mapping.

use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::{Figure, FigureError, FigureOptions};
use crate::plots::{Rgb, Role, Theme};

/// The chart every view draws on: linear axes in f64, SVG backend.
pub(super) type Chart<'a, 'b> =
    ChartContext<'a, SVGBackend<'b>, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

/// What drawing returns (plotters' error for the SVG backend).
pub(super) type DrawResult = Result<(), DrawingAreaErrorKind<std::io::Error>>;

/// What a view's drawing returns: where the legend of its labelled series goes (`None`: no
/// legend).
pub(super) type ViewResult =
    Result<Option<SeriesLabelPosition>, DrawingAreaErrorKind<std::io::Error>>;

/// plotters' SVG backend writes whole units: the figure is drawn in units of 1/`SCALE` px
/// (a 800 × 600 px figure on a 8000 × 6000 canvas, in a `<g transform="scale(0.1)">` under the
/// root, whose user units are px), so curves are placed to 0.1 px, not rounded to whole pixels.
pub(super) const SCALE: u32 = 10;

/// A stroke width of `px` px, in drawing units.
pub(super) fn width(px: f64) -> u32 {
    // px ≤ a few: exact enough and in range.
    (px * f64::from(SCALE)).round() as u32
}

/// A length of `px` px, in drawing units.
pub(super) fn len(px: f64) -> i32 {
    (px * f64::from(SCALE)).round() as i32
}

/// A font size given to plotters for text of `px` px (plotters writes `font-size` as the size
/// given / 1.24), in drawing units.
fn font(px: f64) -> f64 {
    px * 1.24 * f64::from(SCALE)
}

/// Font family of every text: generic, so the reader's sans-serif is used.
pub(super) const FONT: FontFamily<'static> = FontFamily::SansSerif;
/// Font sizes [px].
const TITLE_FONT_PX: f64 = 18.0;
const AXIS_DESC_FONT_PX: f64 = 15.0;
const TICK_FONT_PX: f64 = 13.0;
const CAPTION_FONT_PX: f64 = 13.0;
/// Legend and in-plot labels [px].
const LABEL_FONT_PX: f64 = 12.0;
/// Height of one caption line [px].
const CAPTION_LINE_PX: f64 = 18.0;

/// Space under the chart for a caption of `lines` lines [px] (three: the constant speed's).
fn caption_height_px(lines: usize) -> f64 {
    lines as f64 * CAPTION_LINE_PX + 16.0
}

/// The style of the in-plot labels (transition values), in drawing units, in the theme's
/// text colour.
pub(super) fn label_style(theme: Theme) -> TextStyle<'static> {
    colored(
        TextStyle::from((FONT, font(LABEL_FONT_PX * theme.colors().text_scale)).into_font()),
        plotters_rgb(theme.colors().text),
    )
}

/// `style` in `color` (plotters' own `color` ties the style to the colour's borrow).
pub(super) fn colored(mut style: TextStyle<'_>, color: impl Color) -> TextStyle<'_> {
    style.color = color.to_backend_color();
    style
}

/// A colour of the plots' table, for plotters.
pub(super) fn plotters_rgb((r, g, b): Rgb) -> RGBColor {
    RGBColor(r, g, b)
}

/// The colour of a role in `theme` (a faint trajectory's at 55 %).
pub(super) fn color(theme: Theme, role: Role) -> RGBAColor {
    let c = rgb(theme, role);
    match role {
        Role::TrajectoryFaint(_) => c.mix(0.55),
        _ => c.to_rgba(),
    }
}

/// The opaque colour of a role in `theme`.
pub(super) fn rgb(theme: Theme, role: Role) -> RGBColor {
    plotters_rgb(theme.role_rgb(role))
}

/// The colour of trajectory colour slot `i` in `theme`, for plotters.
pub(super) fn trajectory_color(theme: Theme, i: usize) -> RGBColor {
    plotters_rgb(theme.trajectory_rgb(i))
}

/// A stroke of `px` px in the normal palette as `theme` draws it (thicker for the projector).
pub(super) fn themed_width(theme: Theme, px: f64) -> u32 {
    width(px * theme.colors().line_scale)
}

/// Linear map from plot coordinates to SVG user units over the plot area, as plotters maps
/// them (to within the whole unit it rounds to).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotMapping {
    /// The plot's x range (lower, upper), in the x axis' unit.
    pub x_range: (f64, f64),
    /// The plot's y range (lower, upper), in the y axis' unit.
    pub y_range: (f64, f64),
    /// SVG x [px] of the lower and upper end of the x range.
    pub x_px: (f64, f64),
    /// SVG y [px] of the lower and upper end of the y range (the upper end is higher up,
    /// so smaller).
    pub y_px: (f64, f64),
}

impl PlotMapping {
    /// Where the plot point (x, y) lies in the SVG [px].
    pub fn to_px(&self, x: f64, y: f64) -> (f64, f64) {
        let lerp =
            |v: f64, (a, b): (f64, f64), (pa, pb): (f64, f64)| pa + (v - a) / (b - a) * (pb - pa);
        (
            lerp(x, self.x_range, self.x_px),
            lerp(y, self.y_range, self.y_px),
        )
    }
}

/// The plot's title, axis descriptions and ranges.
pub(super) struct Axes<'t> {
    pub title: &'t str,
    pub x_desc: &'t str,
    pub y_desc: &'t str,
    pub x_range: (f64, f64),
    pub y_range: (f64, f64),
}

/// Draws a one-panel figure: background, caption (`caption`'s lines), title, axes, then
/// `draw` on the chart and the legend where it asks for one; returns the SVG and the plot
/// mapping.
pub(super) fn render(
    caption: &[String],
    options: &FigureOptions,
    axes: &Axes<'_>,
    draw: impl FnOnce(&mut Chart<'_, '_>) -> ViewResult,
) -> Result<Figure, FigureError> {
    let theme = options.theme;
    on_canvas(options, |root| {
        let top = with_caption(root, caption, theme)?;
        let mut chart = chart_on(&top, axes, theme)?;
        if let Some(position) = draw(&mut chart)? {
            legend(&mut chart, position, theme)?;
        }
        Ok(mapping_of(&chart, axes))
    })
}

/// A figure of `options`' size drawn by `draw` on its theme's background; the SVG in px.
pub(super) fn on_canvas(
    options: &FigureOptions,
    draw: impl FnOnce(
        &DrawingArea<SVGBackend<'_>, Shift>,
    ) -> Result<PlotMapping, DrawingAreaErrorKind<std::io::Error>>,
) -> Result<Figure, FigureError> {
    let (w, h) = (options.width_px, options.height_px);
    let mut canvas = String::new();
    let mapping = {
        let size = (w * SCALE, h * SCALE);
        let root = SVGBackend::with_string(&mut canvas, size).into_drawing_area();
        let background = plotters_rgb(options.theme.colors().background);
        root.fill(&background).map_err(draw_error)?;
        let mapping = draw(&root).map_err(draw_error)?;
        root.present().map_err(draw_error)?;
        mapping
    };
    let svg = in_px(&canvas, (w, h))?;
    Ok(Figure { svg, mapping })
}

/// The canvas plotters wrote (in drawing units) as a document of `size` px: its root element
/// replaced by one with the size in px, its content in a group scaled by 1/[`SCALE`].
fn in_px(canvas: &str, (w, h): (u32, u32)) -> Result<String, FigureError> {
    let malformed = || FigureError::Draw("the SVG backend wrote no <svg> element".into());
    let start = canvas.find("<svg").ok_or_else(malformed)?;
    let open_end = start + canvas[start..].find('>').ok_or_else(malformed)?;
    let close = canvas.rfind("</svg>").ok_or_else(malformed)?;
    if close < open_end {
        return Err(malformed());
    }
    let content = canvas[open_end + 1..close].trim_matches('\n');
    Ok(format!(
        "<svg width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\" \
         xmlns=\"http://www.w3.org/2000/svg\">\n<g transform=\"scale({})\">\n{content}\n</g>\n</svg>\n",
        1.0 / f64::from(SCALE)
    ))
}

/// Writes the caption's lines at the bottom of `root`; returns the area above them (at
/// least a third of the figure: a long caption on a small figure is cut, not the plot).
pub(super) fn with_caption<'a>(
    root: &DrawingArea<SVGBackend<'a>, Shift>,
    caption: &[String],
    theme: Theme,
) -> Result<DrawingArea<SVGBackend<'a>, Shift>, DrawingAreaErrorKind<std::io::Error>> {
    let (_, height) = root.dim_in_pixel();
    let caption_height = u32::try_from(len(caption_height_px(caption.len()))).unwrap_or(0);
    let top_height = height.saturating_sub(caption_height).max(height / 3);
    let (top, bottom) = root.split_vertically(top_height);
    let style = colored(
        TextStyle::from((FONT, font(CAPTION_FONT_PX)).into_font()),
        plotters_rgb(theme.colors().text),
    )
    .pos(Pos::new(HPos::Left, VPos::Top));
    for (k, line) in caption.iter().enumerate() {
        let y = len(6.0 + CAPTION_LINE_PX * k as f64);
        bottom.draw_text(line, &style, (len(16.0), y))?;
    }
    Ok(top)
}

/// The chart on `area`: its title, its axes with their descriptions, ticks and grid.
pub(super) fn chart_on<'a, 'b>(
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    axes: &Axes<'_>,
    theme: Theme,
) -> Result<Chart<'a, 'b>, DrawingAreaErrorKind<std::io::Error>> {
    let (x0, x1) = axes.x_range;
    let (y0, y1) = axes.y_range;
    let c = theme.colors();
    let text = plotters_rgb(c.text);
    let scale = c.text_scale;
    let title = TextStyle::from((FONT, font(TITLE_FONT_PX * scale)).into_font()).color(&text);
    let mut chart = ChartBuilder::on(area)
        .caption(axes.title, title)
        .margin(len(14.0))
        .x_label_area_size(len(44.0))
        .y_label_area_size(len(66.0))
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(axes.x_desc)
        .y_desc(axes.y_desc)
        .axis_desc_style(
            TextStyle::from((FONT, font(AXIS_DESC_FONT_PX * scale)).into_font()).color(&text),
        )
        .label_style(TextStyle::from((FONT, font(TICK_FONT_PX * scale)).into_font()).color(&text))
        .set_all_tick_mark_size(len(5.0))
        .bold_line_style(plotters_rgb(c.grid_major).stroke_width(width(0.8)))
        .light_line_style(plotters_rgb(c.grid_minor).stroke_width(width(0.8)))
        .axis_style(text.stroke_width(width(1.0)))
        .draw()?;
    Ok(chart)
}

/// The legend of the chart's labelled series at `position`.
pub(super) fn legend<'a, 'b: 'a>(
    chart: &mut Chart<'a, 'b>,
    position: SeriesLabelPosition,
    theme: Theme,
) -> DrawResult {
    let c = theme.colors();
    chart
        .configure_series_labels()
        .position(position)
        .margin(len(8.0))
        .legend_area_size(len(28.0))
        .background_style(plotters_rgb(c.background).mix(0.85))
        // No border: plotters writes no stroke width for it (it would be 1/SCALE px).
        .border_style(TRANSPARENT)
        .label_font(
            TextStyle::from((FONT, font(LABEL_FONT_PX * c.text_scale)).into_font())
                .color(&plotters_rgb(c.text)),
        )
        .draw()
}

/// Plot coordinates → SVG px over the chart's plot area.
pub(super) fn mapping_of(chart: &Chart<'_, '_>, axes: &Axes<'_>) -> PlotMapping {
    let (x0, x1) = axes.x_range;
    let (y0, y1) = axes.y_range;
    let (px0, py0) = chart.backend_coord(&(x0, y0));
    let (px1, py1) = chart.backend_coord(&(x1, y1));
    let unit = f64::from(SCALE);
    PlotMapping {
        x_range: axes.x_range,
        y_range: axes.y_range,
        x_px: (f64::from(px0) / unit, f64::from(px1) / unit),
        y_px: (f64::from(py0) / unit, f64::from(py1) / unit),
    }
}

fn draw_error(e: DrawingAreaErrorKind<std::io::Error>) -> FigureError {
    FigureError::Draw(e.to_string())
}

/// The legend's sample of a line in `color`, `stroke_px` px wide.
pub(super) fn legend_line<C: Color + Copy>(
    color: C,
    stroke_px: f64,
) -> impl Fn((i32, i32)) -> PathElement<(i32, i32)> {
    move |(x, y)| {
        PathElement::new(
            vec![(x, y), (x + len(20.0), y)],
            color.stroke_width(width(stroke_px)),
        )
    }
}
