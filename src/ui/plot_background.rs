//! Plot backgrounds on the web. egui_plot fills each plot's frame with a blended, textured
//! rectangle; on a software rasterizer (SwiftShader in a browser without a GPU) such fills
//! cost more per pixel than anything else on the page. On the web the plot therefore draws no
//! background of its own, and its place in the paint order (before the grid and the items)
//! gets the same colour from a draw without blending ([`FillCallback`]) and egui's frame stroke.
//! Natively nothing changes.

use eframe::egui::{self, Rect, Shape};
use eframe::egui_wgpu;
use egui::layers::ShapeIdx;
use egui_plot::{Plot, PlotResponse, PlotUi};

use crate::scene::egui_adapter::FillCallback;

/// `plot.show_with_background(ui, …)`: `Plot::show` with the background drawn as this module
/// says (on the web; natively it is `show`).
pub trait ShowWithBackground<'a> {
    /// Shows the plot; its background is drawn without blending on the web.
    fn show_with_background<R>(
        self,
        ui: &mut egui::Ui,
        build_fn: impl FnOnce(&mut PlotUi<'a>) -> R + 'a,
    ) -> PlotResponse<R>;
}

impl<'a> ShowWithBackground<'a> for Plot<'a> {
    fn show_with_background<R>(
        self,
        ui: &mut egui::Ui,
        build_fn: impl FnOnce(&mut PlotUi<'a>) -> R + 'a,
    ) -> PlotResponse<R> {
        let (plot, background) = begin(ui, self);
        let response = plot.show(ui, build_fn);
        end(ui, background, *response.transform.frame());
        response
    }
}

/// Where a plot's background goes in the paint order (nothing natively).
pub struct PlotBackground(Option<[ShapeIdx; 2]>);

/// Before `plot.show`: on the web, with an opaque background colour, the plot draws no
/// background itself and two placeholders keep its place.
fn begin<'a>(ui: &egui::Ui, plot: Plot<'a>) -> (Plot<'a>, PlotBackground) {
    if !cfg!(target_arch = "wasm32") || !ui.visuals().extreme_bg_color.is_opaque() {
        return (plot, PlotBackground(None));
    }
    let painter = ui.painter();
    let places = [painter.add(Shape::Noop), painter.add(Shape::Noop)];
    (plot.show_background(false), PlotBackground(Some(places)))
}

/// After `plot.show`: the background egui_plot would have drawn in the plot's `frame`
/// (`PlotResponse::transform.frame()`): its fill, then its stroke.
fn end(ui: &egui::Ui, background: PlotBackground, frame: Rect) {
    let PlotBackground(Some([fill, stroke])) = background else {
        return;
    };
    let visuals = ui.visuals();
    let painter = ui.painter().with_clip_rect(frame);
    painter.set(
        fill,
        egui_wgpu::Callback::new_paint_callback(
            frame,
            FillCallback {
                color: visuals.extreme_bg_color.to_normalized_gamma_f32(),
            },
        ),
    );
    painter.set(
        stroke,
        egui::epaint::RectShape::stroke(
            frame,
            2,
            visuals.widgets.noninteractive.bg_stroke,
            egui::StrokeKind::Inside,
        ),
    );
}
