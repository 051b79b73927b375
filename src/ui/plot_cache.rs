//! Plot lines that stay put from frame to frame, tessellated once: the phase plane's energy
//! contours and separatrices change only with the parameters, the plot's rectangle or its
//! bounds, yet egui_plot turns every line into screen points and egui tessellates every
//! point of it (anti-aliased strokes) each frame. [`StaticLines`] is a plot item that does
//! exactly that work once — through the same `Line` items, the same tessellator and the same
//! options — keeps the mesh in egui's temporary memory, and on the next frames, while nothing
//! it depends on has changed, hands egui the finished mesh.
//!
//! Before tessellating, each line's screen points are thinned where they lie within
//! [`SIMPLIFY_TOLERANCE_PX`] of the straight segment between their neighbours kept
//! (Douglas–Peucker): a 400-point level curve is mostly straight at screen resolution, and every
//! point left costs the rasterizer thin triangles each frame (on a software rasterizer, such as
//! a browser's SwiftShader, most of a frame's time). A tenth of a pixel moves no edge visibly.

use std::ops::RangeInclusive;
use std::sync::Arc;

use eframe::egui::{self, Color32, Mesh, Pos2, Rect, Shape, epaint};
use egui_plot::{Line, PlotBounds, PlotGeometry, PlotItem, PlotItemBase, PlotTransform};

/// How far a line may move when its points are thinned [physical pixels].
pub const SIMPLIFY_TOLERANCE_PX: f32 = 0.1;

/// Everything besides the content that the tessellated mesh depends on.
#[derive(Clone, Copy, Debug, PartialEq)]
struct ScreenKey {
    /// The plot's frame on screen [points].
    frame: Rect,
    /// The plot bounds shown (min, max) [plot units].
    bounds: ([f64; 2], [f64; 2]),
    /// The items' clip rectangle (lines are cut to it) [points].
    clip: Rect,
    pixels_per_point: f32,
    options: epaint::TessellationOptions,
    font_image_size: [usize; 2],
}

/// What the temporary memory holds for one [`StaticLines`] id.
#[derive(Clone)]
struct Cached<K> {
    key: K,
    screen: ScreenKey,
    mesh: Arc<Mesh>,
}

/// A group of lines drawn from a cached mesh while `key` (what the lines are made of) and the
/// plot's geometry stay the same; `build` makes the lines when they must be tessellated anew.
/// The lines are not hoverable (the group has no geometry for egui_plot to search).
pub struct StaticLines<'a, K> {
    base: PlotItemBase,
    ctx: egui::Context,
    id: egui::Id,
    key: K,
    build: Box<dyn Fn() -> Vec<Line<'static>> + 'a>,
}

impl<'a, K> StaticLines<'a, K>
where
    K: Clone + PartialEq + Send + Sync + 'static,
{
    /// The lines that `build` makes, cached under `id` (unique per group and plot) while
    /// `key` — a value that changes whenever `build` would make different lines — is equal.
    pub fn new(
        ctx: &egui::Context,
        id: egui::Id,
        key: K,
        build: impl Fn() -> Vec<Line<'static>> + 'a,
    ) -> Self {
        Self {
            // No name: the group shows in no legend (and `allow_hover` says it is not
            // hoverable).
            base: PlotItemBase::new(String::new()),
            ctx: ctx.clone(),
            id,
            key,
            build: Box::new(build),
        }
    }

    /// The mesh for this frame: the cached one when it still fits, else a new one.
    fn mesh(&self, ui: &egui::Ui, transform: &PlotTransform) -> Arc<Mesh> {
        let screen = ScreenKey {
            frame: *transform.frame(),
            bounds: (transform.bounds().min(), transform.bounds().max()),
            clip: ui.clip_rect(),
            pixels_per_point: self.ctx.pixels_per_point(),
            options: self.ctx.tessellation_options(|o| *o),
            font_image_size: self.ctx.fonts(|f| f.font_image_size()),
        };
        let cached = self.ctx.data(|d| d.get_temp::<Cached<K>>(self.id));
        if let Some(c) = cached
            && c.key == self.key
            && c.screen == screen
        {
            return c.mesh;
        }
        // What egui_plot would paint for these lines this frame...
        let mut shapes = Vec::new();
        for line in (self.build)() {
            line.shapes(ui, transform, &mut shapes);
        }
        // ...tessellated as egui would at the end of the frame (the plot's painter clips to
        // the same rectangle the lines were cut to).
        let mut tessellator = epaint::Tessellator::new(
            screen.pixels_per_point,
            screen.options,
            screen.font_image_size,
            Vec::new(),
        );
        tessellator.set_clip_rect(screen.clip);
        let tolerance = SIMPLIFY_TOLERANCE_PX / screen.pixels_per_point;
        let mut mesh = Mesh::default();
        for mut shape in shapes {
            if let Shape::Path(path) = &mut shape
                && !path.closed
            {
                simplify(&mut path.points, tolerance);
            }
            tessellator.tessellate_shape(shape, &mut mesh);
        }
        let mesh = Arc::new(mesh);
        self.ctx.data_mut(|d| {
            d.insert_temp(
                self.id,
                Cached {
                    key: self.key.clone(),
                    screen,
                    mesh: Arc::clone(&mesh),
                },
            );
        });
        mesh
    }
}

/// Removes the points of an open polyline that lie within `tolerance` of the segment between
/// the neighbours kept (Douglas–Peucker; the ends are kept), so that no point of the original
/// is farther than `tolerance` from the result.
pub fn simplify(points: &mut Vec<Pos2>, tolerance: f32) {
    let n = points.len();
    if n < 3 {
        return;
    }
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[n - 1] = true;
    let mut stack = vec![(0, n - 1)];
    while let Some((first, last)) = stack.pop() {
        let (a, b) = (points[first], points[last]);
        let mut farthest = (first, 0.0_f32);
        for (i, &p) in points.iter().enumerate().take(last).skip(first + 1) {
            let d = distance_to_segment(p, a, b);
            if d > farthest.1 {
                farthest = (i, d);
            }
        }
        if farthest.1 > tolerance {
            keep[farthest.0] = true;
            stack.push((first, farthest.0));
            stack.push((farthest.0, last));
        }
    }
    let mut k = keep.iter();
    points.retain(|_| k.next().copied().unwrap_or(true));
}

/// Distance from `p` to the segment `a`–`b`.
fn distance_to_segment(p: Pos2, a: Pos2, b: Pos2) -> f32 {
    let ab = b - a;
    let length_sq = ab.length_sq();
    let t = if length_sq > 0.0 {
        ((p - a).dot(ab) / length_sq).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + t * ab)
}

impl<K> PlotItem for StaticLines<'_, K>
where
    K: Clone + PartialEq + Send + Sync + 'static,
{
    fn shapes(&self, ui: &egui::Ui, transform: &PlotTransform, shapes: &mut Vec<Shape>) {
        let mesh = self.mesh(ui, transform);
        if !mesh.is_empty() {
            shapes.push(Shape::Mesh(mesh));
        }
    }

    fn initialize(&mut self, _x_range: RangeInclusive<f64>) {}

    fn color(&self) -> Color32 {
        Color32::TRANSPARENT
    }

    fn allow_hover(&self) -> bool {
        false
    }

    fn geometry(&self) -> PlotGeometry<'_> {
        PlotGeometry::None
    }

    /// The lines' bounds (egui_plot asks only for automatic bounds, which the phase plane
    /// does not use; built afresh rather than cached).
    fn bounds(&self) -> PlotBounds {
        let mut bounds = PlotBounds::NOTHING;
        for line in (self.build)() {
            bounds.merge(&line.bounds());
        }
        bounds
    }

    fn base(&self) -> &PlotItemBase {
        &self.base
    }

    fn base_mut(&mut self) -> &mut PlotItemBase {
        &mut self.base
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use eframe::egui::pos2;

    #[test]
    fn simplification_stays_within_the_tolerance_and_thins_a_gentle_curve() {
        // A parabola across 400 px in 400 points, as a level curve is on screen.
        let original: Vec<Pos2> = (0..400)
            .map(|i| {
                let x = i as f32;
                pos2(x, 100.0 + 0.002 * (x - 200.0) * (x - 200.0))
            })
            .collect();
        let mut thinned = original.clone();
        simplify(&mut thinned, 0.1);
        assert_eq!(thinned.first(), original.first());
        assert_eq!(thinned.last(), original.last());
        assert!(
            thinned.len() < original.len() / 4,
            "{} points",
            thinned.len()
        );
        for p in &original {
            let d = thinned
                .windows(2)
                .map(|w| distance_to_segment(*p, w[0], w[1]))
                .fold(f32::INFINITY, f32::min);
            assert!(d <= 0.1 + 1e-4, "{p:?} is {d} px from the thinned line");
        }
    }

    #[test]
    fn a_corner_is_kept() {
        let mut points = vec![
            pos2(0.0, 0.0),
            pos2(5.0, 0.0),
            pos2(10.0, 0.0),
            pos2(10.0, 10.0),
        ];
        simplify(&mut points, 0.1);
        assert_eq!(
            points,
            vec![pos2(0.0, 0.0), pos2(10.0, 0.0), pos2(10.0, 10.0)]
        );
    }
}
