//! The regime atlas: a map over two parameters (default ω2 × a, over their slider ranges; the
//! others as they are), each cell coloured by its portrait (numbers of centres and saddles,
//! sign of Ω², the symmetric cases), with the transition curves on top (folds solid,
//! pitchforks dashed, located exactly: `sim::transition_curves`), a legend naming the
//! colours, and the current point: a click or a drag sets both parameters, as their sliders
//! do, and so do the arrow keys while the map has the focus (Tab to it, or click it; Shift
//! for ten steps); ctrl + scroll (or a box drawn with the right button) zooms into the slider ranges and
//! the atlas is computed again over the part shown, a double click goes back. It never blocks
//! a frame: the cells and the curves are computed coarse to fine within a
//! time budget per frame (`sim::AtlasJob`), the old picture kept until the new one is coarse
//! but whole. It is computed again when another parameter changes, not when the two shown do
//! (the point just moves).

use eframe::egui::{self, Color32};
use egui_plot::{MarkerShape, Plot, Points};

use crate::physics::{ParamField, Params, Regime};
use crate::sim::atlas_work::{AtlasWork, WorkRates};
use crate::sim::{AtlasAxis, Intent, Sim, TransitionCurve};

use super::field_label;
use super::frame_budget::FrameBudget;
use super::keyboard::{self, Step};
use super::params::{MOTION_FIELDS, slider_range};
use super::theme::Palette;

mod items;
mod legend;

pub use items::hover_text;
use items::{curve_items, nearest, picture_item, symmetric_lines};

pub use legend::{regime_color, regime_label};

/// Cells along each axis: 2⁸ + 1, so that the middle of a symmetric range (a = 0, where the
/// pitchfork is perfect) is a grid value and every coarse level ends on the last cell.
pub const CELLS_PER_AXIS: usize = 257;

/// What an atlas is computed for: the axes, their ranges, and every other parameter (the
/// shown two, and m and x0, which do not enter the motion, set to fixed values).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key {
    x: ParamField,
    y: ParamField,
    /// [from, to] along x and along y (the slider ranges, or the part of them zoomed to).
    ranges: [[f64; 2]; 2],
    base: Params,
}

impl Key {
    fn new(x: ParamField, y: ParamField, ranges: [[f64; 2]; 2], params: &Params) -> Option<Self> {
        let mut base = *params;
        for field in [x, y, ParamField::M, ParamField::X0] {
            base = base.with(field, slider_range(field).0).ok()?;
        }
        Some(Self { x, y, ranges, base })
    }
}

/// A field's slider range as [from, to].
fn slider_span(field: ParamField) -> [f64; 2] {
    let (lo, hi) = slider_range(field);
    [lo, hi]
}

/// One atlas being filled in or filled: its jobs and its picture.
#[derive(Clone)]
struct Layer {
    key: Key,
    /// Its number among the atlases started (for the texture's stamp).
    number: u64,
    work: AtlasWork,
    /// The picture as `AtlasJob::display` gives it, row-major from the top row (texture order).
    pixels: Vec<Color32>,
    /// Cells of `cells` already painted into `pixels`.
    painted: usize,
    /// The texture rows painted since the last upload (first, last).
    dirty_rows: Option<(usize, usize)>,
    /// Regime classes seen (bit per class of `legend`).
    seen: u32,
}

impl Layer {
    fn new(key: Key, number: u64) -> Option<Self> {
        let axis = |field: ParamField, [lo, hi]: [f64; 2]| {
            AtlasAxis::new(field, lo, hi, CELLS_PER_AXIS).ok()
        };
        let (x, y) = (axis(key.x, key.ranges[0])?, axis(key.y, key.ranges[1])?);
        let n = x.values.len() * y.values.len();
        Some(Self {
            key,
            number,
            work: AtlasWork::new(key.base, x, y),
            pixels: vec![Color32::TRANSPARENT; n],
            painted: 0,
            dirty_rows: None,
            seen: 0,
        })
    }

    /// Paints the cells computed since the last call.
    fn paint(&mut self) {
        let (nx, ny) = (
            self.work.cells().x().values.len(),
            self.work.cells().y().values.len(),
        );
        for b in self.work.cells().blocks_since(self.painted) {
            let color = regime_color(&b.regime);
            self.seen |= 1 << legend::class(&b.regime);
            let top = (b.j + b.stride).min(ny); // rows b.j..top, texture rows ny - top..ny - b.j
            for j in b.j..top {
                let row = (ny - 1 - j) * nx;
                self.pixels[row + b.i..row + (b.i + b.stride).min(nx)].fill(color);
            }
            let (first, last) = (ny - top, ny - 1 - b.j);
            self.dirty_rows = Some(match self.dirty_rows {
                Some((a, z)) => (a.min(first), z.max(last)),
                None => (first, last),
            });
        }
        self.painted = self.work.cells().cells_done();
    }
}

/// The view's own state: the axes, the atlas being filled and the one shown, the texture.
#[derive(Clone)]
pub struct AtlasView {
    /// The parameter along x (default ω2).
    pub x_field: ParamField,
    /// The parameter along y (default a; another than x).
    pub y_field: ParamField,
    /// The time it may take per frame, and took.
    pub budget: FrameBudget,
    layer: Option<Layer>,
    /// The previous atlas, shown until `layer` is coarse but whole (same axes only).
    previous: Option<Layer>,
    /// The ranges zoomed to, for these axes (x, y); `None`: the slider ranges.
    zoomed: Option<(ParamField, ParamField, [[f64; 2]; 2])>,
    texture: Option<egui::TextureHandle>,
    /// The number of the layer the texture holds.
    uploaded: Option<u64>,
    layers_started: u64,
    rates: WorkRates,
    transform: Option<egui_plot::PlotTransform>,
    /// The legend's height at the last frame [points] (its rows follow the tile's width).
    legend_height_pt: Option<f32>,
}

impl Default for AtlasView {
    fn default() -> Self {
        Self {
            x_field: ParamField::Omega2,
            y_field: ParamField::A,
            budget: FrameBudget::default(),
            layer: None,
            previous: None,
            zoomed: None,
            texture: None,
            uploaded: None,
            layers_started: 0,
            rates: WorkRates::default(),
            transform: None,
            legend_height_pt: None,
        }
    }
}

impl std::fmt::Debug for AtlasView {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("AtlasView")
            .field("x_field", &self.x_field)
            .field("y_field", &self.y_field)
            .field("progress", &self.progress())
            .field("layers_started", &self.layers_started)
            .finish_non_exhaustive()
    }
}

impl AtlasView {
    /// The last frame's transform (plot ↔ screen); `None` where not shown.
    pub fn transform(&self) -> Option<egui_plot::PlotTransform> {
        self.transform
    }

    /// A copy for another egui context (an offscreen picture): the same atlas, its texture
    /// uploaded again there.
    pub fn for_another_context(&self) -> Self {
        Self {
            texture: None,
            uploaded: None,
            ..self.clone()
        }
    }

    /// Marks the view as not shown this frame (its work, in the app's logic, idles until it
    /// is shown again).
    pub fn hidden(&mut self) {
        self.transform = None;
    }

    /// How many atlases were started (one per change of the axes or of another parameter).
    pub fn atlases_started(&self) -> u64 {
        self.layers_started
    }

    /// Whether the current atlas, cells and curves, is complete.
    pub fn is_complete(&self) -> bool {
        self.layer.as_ref().is_some_and(|l| l.work.is_complete())
    }

    /// The fraction of the current atlas computed (cells and curves together), in [0, 1].
    pub fn progress(&self) -> f64 {
        self.layer.as_ref().map_or(0.0, |l| l.work.progress())
    }

    /// The current atlas' axes (x, y): the parameters and their grid values.
    pub fn axes(&self) -> Option<(&AtlasAxis, &AtlasAxis)> {
        self.layer
            .as_ref()
            .map(|l| (l.work.cells().x(), l.work.cells().y()))
    }

    /// The parameters the current atlas is computed for (the shown two, m and x0 at their
    /// slider minimum).
    pub fn base(&self) -> Option<&Params> {
        self.layer.as_ref().map(|l| &l.key.base)
    }

    /// The regime computed at cell (i along x, j along y) of the current atlas, if it is.
    pub fn cell(&self, i: usize, j: usize) -> Option<Regime> {
        self.layer.as_ref()?.work.cells().cell(i, j)
    }

    /// The colour the current atlas' picture has at cell (i, j) (transparent where nothing is
    /// computed yet).
    pub fn picture_color(&self, i: usize, j: usize) -> Option<Color32> {
        let l = self.layer.as_ref()?;
        let (nx, ny) = (
            l.work.cells().x().values.len(),
            l.work.cells().y().values.len(),
        );
        (i < nx && j < ny).then(|| l.pixels[(ny - 1 - j) * nx + i])
    }

    /// The transition curves of the current atlas (as far as joined).
    pub fn curves(&self) -> &[TransitionCurve] {
        self.layer
            .as_ref()
            .map_or(&[], |l| l.work.curves().curves())
    }

    /// Pitchfork points of the current atlas where fold curves meet.
    pub fn pitchforks(&self) -> &[[f64; 2]] {
        self.layer
            .as_ref()
            .map_or(&[], |l| l.work.curves().pitchforks())
    }

    /// Starts a new atlas where the axes or the other parameters changed; keeps the old one to
    /// show while the new one is coarse where only the other parameters did.
    fn update(&mut self, params: &Params) {
        if self.x_field == self.y_field {
            // Keep the two distinct (where a caller set them equal).
            self.y_field = MOTION_FIELDS
                .into_iter()
                .find(|&f| f != self.x_field)
                .unwrap_or(ParamField::A);
        }
        let ranges = match self.zoomed {
            Some((x, y, ranges)) if (x, y) == (self.x_field, self.y_field) => ranges,
            _ => [slider_span(self.x_field), slider_span(self.y_field)],
        };
        let Some(key) = Key::new(self.x_field, self.y_field, ranges, params) else {
            self.layer = None;
            return;
        };
        if self.layer.as_ref().is_some_and(|l| l.key == key) {
            return;
        }
        let old = self.layer.take();
        // The old picture is worth keeping only over the same axes; the one shown now (the
        // older one, where the newest was not ready yet) stays.
        let keep = |l: &Layer| l.key.x == key.x && l.key.y == key.y;
        let old_shown = old.filter(|l| l.work.picture_ready() && l.work.curves_ready());
        match old_shown {
            Some(l) if keep(&l) => self.previous = Some(l),
            Some(_) => self.previous = None,
            None => {
                if !self.previous.as_ref().is_some_and(keep) {
                    self.previous = None;
                }
            }
        }
        self.layers_started += 1;
        self.layer = Layer::new(key, self.layers_started);
    }

    /// Computes cells and curves for at most the frame budget, and paints what arrived.
    fn work(&mut self, frame_interval_s: f64) {
        let Some(layer) = self.layer.as_mut() else {
            return;
        };
        let budget_s = self.budget.for_frame_s(frame_interval_s);
        let work_s = layer.work.work_for(budget_s, &mut self.rates);
        self.budget.worked(work_s);
        layer.paint();
        if layer.work.picture_ready() && layer.work.curves_ready() {
            self.previous = None;
        }
    }

    /// The atlas whose picture and curves are shown: the newest once coarse but whole, the
    /// previous one until then.
    fn shown(&self) -> Option<&Layer> {
        match (&self.layer, &self.previous) {
            (Some(l), _) if l.work.picture_ready() && l.work.curves_ready() => Some(l),
            (_, Some(p)) => Some(p),
            (l, None) => l.as_ref(),
        }
    }

    /// Uploads the shown picture where it changed: whole for a new atlas, else the rows
    /// painted since (a few per frame while the fine levels arrive).
    fn upload(&mut self, ctx: &egui::Context) {
        let newest_shown = self.layer.as_ref().is_some_and(|l| {
            (l.work.picture_ready() && l.work.curves_ready()) || self.previous.is_none()
        });
        let layer = if newest_shown {
            self.layer.as_mut()
        } else {
            self.previous.as_mut()
        };
        let Some(layer) = layer else {
            return;
        };
        let options = egui::TextureOptions::NEAREST;
        let nx = layer.work.cells().x().values.len();
        let ny = layer.work.cells().y().values.len();
        match (self.texture.as_mut(), layer.dirty_rows) {
            (Some(t), Some((first, last))) if self.uploaded == Some(layer.number) => {
                let rows = layer.pixels[first * nx..(last + 1) * nx].to_vec();
                t.set_partial(
                    [0, first],
                    egui::ColorImage::new([nx, last + 1 - first], rows),
                    options,
                );
            }
            (Some(_), None) if self.uploaded == Some(layer.number) => {}
            (texture, _) => {
                let image = egui::ColorImage::new([nx, ny], layer.pixels.clone());
                match texture {
                    Some(t) => t.set(image, options),
                    None => self.texture = Some(ctx.load_texture("regime_atlas", image, options)),
                }
                self.uploaded = Some(layer.number);
            }
        }
        layer.dirty_rows = None;
    }

    /// The view; pushes `SetParams` when the map is clicked or dragged.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        palette: &Palette,
        intents: &mut Vec<Intent>,
    ) {
        let params = *sim.params();
        self.controls_ui(ui);
        // The axes just chosen start their atlas now (its cells come in the app's logic).
        self.update(&params);
        self.upload(ui.ctx());
        let response = self.plot_ui(ui, &params, palette);
        self.transform = Some(response.transform);
        self.follow_bounds(response.transform.bounds());
        self.interact(&response.response, response.transform, &params, intents);
        self.legend_ui(ui);
    }

    /// The part of the slider ranges the plot shows (zoomed with ctrl + scroll or a box drawn
    /// with the right button; a double click goes back): the next atlas covers that.
    fn follow_bounds(&mut self, bounds: &egui_plot::PlotBounds) {
        let visible = |[lo, hi]: [f64; 2], min: f64, max: f64| -> Option<[f64; 2]> {
            let (from, to) = (min.max(lo), max.min(hi));
            // Not narrower than a millionth of the slider range (nor empty).
            (to - from > 1e-6 * (hi - lo)).then_some([from, to])
        };
        let (x, y) = (self.x_field, self.y_field);
        let (min, max) = (bounds.min(), bounds.max());
        if let (Some(xr), Some(yr)) = (
            visible(slider_span(x), min[0], max[0]),
            visible(slider_span(y), min[1], max[1]),
        ) {
            self.zoomed = Some((x, y, [xr, yr]));
        }
    }

    /// The axis choices and the progress.
    fn controls_ui(&mut self, ui: &mut egui::Ui) {
        let before = (self.x_field, self.y_field);
        ui.horizontal_wrapped(|ui| {
            ui.label("Regimes over");
            for (salt, field) in [
                ("atlas_x", &mut self.x_field),
                ("atlas_y", &mut self.y_field),
            ] {
                egui::ComboBox::from_id_salt(salt)
                    .selected_text(field_label(*field))
                    .show_ui(ui, |ui| {
                        for f in MOTION_FIELDS {
                            ui.selectable_value(field, f, field_label(f));
                        }
                    })
                    .response
                    .widget_info(|| {
                        super::combo_info(if salt == "atlas_x" {
                            "atlas x parameter"
                        } else {
                            "atlas y parameter"
                        })
                    });
            }
            if let Some(l) = &self.layer
                && !l.work.is_complete()
            {
                ui.weak(format!("computing {:.0} %", 100.0 * self.progress()));
            } else {
                ui.weak("click, drag or arrow keys (focused): set both; ctrl + scroll zooms");
            }
        });
        // One axis set to the other's parameter: they swap.
        if self.x_field == self.y_field {
            if self.x_field == before.0 {
                self.x_field = before.1;
            } else {
                self.y_field = before.0;
            }
        }
    }

    /// The picture, the curves and the current point.
    fn plot_ui(
        &self,
        ui: &mut egui::Ui,
        params: &Params,
        palette: &Palette,
    ) -> egui_plot::PlotResponse<()> {
        let (x_field, y_field) = (self.x_field, self.y_field);
        let (x_lo, x_hi) = slider_range(x_field);
        let (y_lo, y_hi) = slider_range(y_field);
        // The default view: the picture over the slider ranges, half a cell beyond each end.
        let half_cell = |lo: f64, hi: f64| 0.5 * (hi - lo) / (CELLS_PER_AXIS - 1) as f64;
        let (hx, hy) = (half_cell(x_lo, x_hi), half_cell(y_lo, y_hi));
        let shown = self.shown();
        let texture = self.texture.as_ref().map(egui::TextureHandle::id);
        // The legend's height at the last frame (its rows depend on the tile's width), three
        // rows before the first.
        let legend_height = self
            .legend_height_pt
            .unwrap_or(3.0 * ui.text_style_height(&egui::TextStyle::Body));
        // One plot memory per pair of axes: each keeps its own zoom.
        Plot::new(("regime_atlas", x_field, y_field))
            .height((ui.available_height() - legend_height).max(120.0))
            .allow_drag(false) // a drag sets the parameters
            .allow_scroll(false)
            .x_axis_label(field_label(x_field))
            .y_axis_label(field_label(y_field))
            .default_x_bounds(x_lo - hx, x_hi + hx)
            .default_y_bounds(y_lo - hy, y_hi + hy)
            .show(ui, |plot_ui| {
                if let (Some(layer), Some(id)) = (shown, texture)
                    && layer.key.x == x_field
                    && layer.key.y == y_field
                {
                    plot_ui.image(picture_item(
                        layer.work.cells().x(),
                        layer.work.cells().y(),
                        id,
                    ));
                    for item in curve_items(layer.work.curves().curves(), palette) {
                        plot_ui.line(item);
                    }
                    let marks = layer.work.curves().pitchforks().to_vec();
                    if !marks.is_empty() {
                        plot_ui.points(
                            Points::new("pitchfork", marks)
                                .shape(MarkerShape::Diamond)
                                .filled(true)
                                .radius(5.0)
                                .color(Color32::WHITE),
                        );
                    }
                }
                for line in symmetric_lines(x_field, y_field) {
                    plot_ui.line(line);
                }
                let current = [
                    params.get(x_field).clamp(x_lo, x_hi),
                    params.get(y_field).clamp(y_lo, y_hi),
                ];
                plot_ui.points(
                    Points::new("current point outline", vec![current])
                        .shape(MarkerShape::Circle)
                        .filled(true)
                        .radius(7.5)
                        .color(Color32::BLACK),
                );
                plot_ui.points(
                    Points::new("current point", vec![current])
                        .shape(MarkerShape::Circle)
                        .filled(true)
                        .radius(5.5)
                        .color(Color32::WHITE),
                );
            })
    }

    /// A click or a drag sets both parameters (clamped to their slider ranges); hovering
    /// names the portrait at the cell under the pointer.
    fn interact(
        &self,
        r: &egui::Response,
        transform: egui_plot::PlotTransform,
        params: &Params,
        intents: &mut Vec<Intent>,
    ) {
        let (x_field, y_field) = (self.x_field, self.y_field);
        // (A drag with the secondary button draws a zoom box instead.)
        if (r.clicked() || r.dragged_by(egui::PointerButton::Primary))
            && let Some(pos) = r.interact_pointer_pos()
        {
            let v = transform.value_from_position(pos);
            let (x_lo, x_hi) = slider_range(x_field);
            let (y_lo, y_hi) = slider_range(y_field);
            if let Ok(p) = params
                .with(x_field, v.x.clamp(x_lo, x_hi))
                .and_then(|p| p.with(y_field, v.y.clamp(y_lo, y_hi)))
                && p != *params
            {
                intents.push(Intent::SetParams(p));
            }
        }
        if let Some(keys) = keyboard::plot_keys(r, super::layout::ViewKind::Atlas)
            && let Some(p) = keyed_params(params, [x_field, y_field], keys, transform.bounds())
        {
            intents.push(Intent::SetParams(p));
        }
        if r.hovered()
            && let Some(pos) = r.hover_pos()
            && let Some((x, y)) = self.axes()
        {
            let v = transform.value_from_position(pos);
            let (xv, yv) = (nearest(&x.values, v.x), nearest(&y.values, v.y));
            if let Ok(p) = params.with(x_field, xv).and_then(|p| p.with(y_field, yv)) {
                r.clone().on_hover_text(hover_text(&p, x_field, y_field));
            }
        }
    }

    /// The colours of the regimes seen in the shown atlas, and the lines' styles.
    fn legend_ui(&mut self, ui: &mut egui::Ui) {
        let seen = self.shown().map_or(0, |l| l.seen);
        let symmetric = !symmetric_lines(self.x_field, self.y_field).is_empty();
        let rows = ui.horizontal_wrapped(|ui| legend::classes_ui(ui, seen, symmetric));
        let height = rows.response.rect.height() + ui.spacing().item_spacing.y;
        if self.legend_height_pt != Some(height) {
            self.legend_height_pt = Some(height);
            // The plot takes what the legend leaves: the next frame lays it out at this height.
            ui.ctx().request_repaint();
        }
    }
}

/// Where the arrow keys put the point: each parameter moved by a step of the range shown
/// (a power of ten, [`Step::across`]; Left/Right along x, Up/Down along y), within its
/// slider range as a click is; `None` where nothing moves.
fn keyed_params(
    params: &Params,
    [x_field, y_field]: [ParamField; 2],
    keys: super::help::CursorKeys,
    bounds: &egui_plot::PlotBounds,
) -> Option<Params> {
    let along = |field: ParamField, steps: f64, span: f64| {
        let (lo, hi) = slider_range(field);
        let value = params.get(field);
        if steps == 0.0 {
            value
        } else {
            Step::across(span).moved(value, steps).clamp(lo, hi)
        }
    };
    let x = along(x_field, keys.steps_x, bounds.width());
    let y = along(y_field, keys.steps_y, bounds.height());
    let p = params
        .with(x_field, x)
        .and_then(|p| p.with(y_field, y))
        .ok()?;
    (p != *params).then_some(p)
}

impl super::view::View for AtlasView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::Atlas
    }

    /// Fills the atlas in (cells, then curves) within the frame's budget while the view is
    /// shown; an atlas behind another tab, or closed, idles.
    fn logic(&mut self, job: &super::view::JobContext<'_>) -> bool {
        if !job.shown {
            return false;
        }
        self.update(job.sim.params());
        self.work(job.frame_interval_s);
        !self.is_complete()
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        AtlasView::ui(self, ui, ctx.sim, ctx.palette, ctx.intents);
    }

    fn hidden(&mut self) {
        AtlasView::hidden(self);
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.transform.map(|t| *t.frame())
    }

    fn driven_only(&self) -> bool {
        true
    }
}
