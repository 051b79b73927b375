//! The views in their tiles: each view's own state behind one registry ([`ViewStates`]:
//! every view a [`View`], listed once in `view_registry!`), the live `egui_tiles` tree the
//! user drags, splits and resizes, and the behaviour that draws each view in its tile
//! through the registry. The tree follows
//! [`ViewOptions::layout`] (a link, a named layout, a restart) and writes the user's changes
//! back to it, so that the layout persists and travels in links.

use eframe::egui;
use egui_tiles::{SimplificationOptions, TileId, Tiles, Tree, UiResponse};

use super::ViewOptions;
use super::a11y;
use super::atlas::AtlasView;
use super::bifurcation::BifurcationView;
use super::bookmarks::BookmarksView;
use super::export::{self, ExportRequest};
use super::lambda_psi::LambdaPsiView;
use super::layout::{Layout, ViewKind};
use super::period_energy::PeriodEnergyView;
use super::phase_plane::PhasePlaneView;
use super::poincare::PoincareView;
use super::potential::PotentialView;
use super::scene_view::{SceneGpu, SceneView};
use super::theme::Palette;
use super::time_series::TimeSeriesView;
pub use super::view::BookmarksInput;
use super::view::{JobContext, View, ViewContext};
use crate::plots::describe::Description;
use crate::sim::{Intent, Sim};

/// Registers the views: the typed fields of [`ViewStates`] listed once, in the order
/// `window.gyrorotor.layout()` reports their rectangles. A new view adds its field and one
/// line here.
macro_rules! view_registry {
    ($($field:ident),+ $(,)?) => {
        impl ViewStates {
            /// How many views there are.
            pub const COUNT: usize = [$(stringify!($field)),+].len();

            /// Every view, in the registry's order.
            pub fn each(&self) -> [&dyn View; Self::COUNT] {
                [$(&self.$field),+]
            }

            /// Every view, in the registry's order, to change.
            pub fn each_mut(&mut self) -> [&mut dyn View; Self::COUNT] {
                [$(&mut self.$field),+]
            }
        }
    };
}

view_registry!(
    phase_plane,
    potential,
    time_series,
    scene,
    lambda_psi,
    period_energy,
    bifurcation,
    atlas,
    poincare,
    bookmarks,
);

/// Each view's own state (what it keeps between frames, and where it was drawn).
#[derive(Clone, Debug, Default)]
pub struct ViewStates {
    /// The phase plane.
    pub phase_plane: PhasePlaneView,
    /// The potential.
    pub potential: PotentialView,
    /// The time series.
    pub time_series: TimeSeriesView,
    /// The 3D view.
    pub scene: SceneView,
    /// The (λ, ψ) map.
    pub lambda_psi: LambdaPsiView,
    /// The period–energy view.
    pub period_energy: PeriodEnergyView,
    /// The bifurcation diagram.
    pub bifurcation: BifurcationView,
    /// The bookmarks list.
    pub bookmarks: BookmarksView,
    /// The regime atlas.
    pub atlas: AtlasView,
    /// The Poincaré section.
    pub poincare: PoincareView,
    /// The time under the cursor in the time series, marked in the phase plane and V(φ): the
    /// one link between views that is not the simulation's state.
    pub hover_t_s: Option<f64>,
}

impl ViewStates {
    /// A copy for another egui context (an offscreen picture of the app): the same zoom and
    /// computed results; textures are uploaded again there.
    pub fn for_another_context(&self) -> Self {
        Self {
            atlas: self.atlas.for_another_context(),
            ..self.clone()
        }
    }

    /// Forgets where the views were drawn (each one drawn this frame records it again).
    pub fn hide_all(&mut self) {
        for view in self.each_mut() {
            view.hidden();
        }
    }

    /// The view of that kind.
    pub fn get(&self, kind: ViewKind) -> Option<&dyn View> {
        self.each().into_iter().find(|v| v.kind() == kind)
    }

    /// The view of that kind, to change.
    pub fn get_mut(&mut self, kind: ViewKind) -> Option<&mut dyn View> {
        self.each_mut().into_iter().find(|v| v.kind() == kind)
    }

    /// The plot rectangle of the last frame of each view that reports one, in the
    /// registry's order.
    pub fn rects(&self) -> Vec<(ViewKind, Option<egui::Rect>)> {
        self.each()
            .into_iter()
            .filter(|v| v.reports_rect())
            .map(|v| (v.kind(), v.rect()))
            .collect()
    }
}

/// The tiled views.
pub struct Views {
    /// Each view's state.
    pub states: ViewStates,
    tree: Tree<ViewKind>,
    /// The layout `tree` was made from or last read as.
    tree_layout: Layout,
    /// The rectangle of each view shown in the last frame, in drawing order.
    shown: Vec<(ViewKind, egui::Rect)>,
}

impl Default for Views {
    fn default() -> Self {
        let layout = Layout::default();
        Self {
            states: ViewStates::default(),
            tree: layout.to_tree(tree_id()),
            tree_layout: layout,
            shown: Vec::new(),
        }
    }
}

fn tree_id() -> egui::Id {
    egui::Id::unique("gyrorotor_views")
}

/// What the views need from the app for one frame (their input, not an `egui::Frame`).
pub struct ViewsInput<'a> {
    /// The simulation (read only).
    pub sim: &'a Sim,
    /// The view options (the layout among them).
    pub view: &'a mut ViewOptions,
    /// Colours and widths.
    pub palette: &'a Palette,
    /// Where the views put what they ask for.
    pub intents: &'a mut Vec<Intent>,
    /// Whether the 3D view can draw.
    pub gpu: SceneGpu,
    /// Whether tabs show their close button (not in a figure).
    pub closable: bool,
    /// Where the views' export buttons put what they are asked for.
    pub exports: &'a mut Vec<ExportRequest>,
    /// The lecture's bookmarks, for the bookmarks view, and where it puts what it is asked.
    pub bookmarks: BookmarksInput<'a>,
}

impl Views {
    /// The views' background work for one frame (the app's `logic`, before anything is
    /// drawn): every view's [`View::logic`], told whether it was shown in the last frame. A
    /// view that shows only with a driven support idles with a free one. Returns whether any
    /// work goes on (another frame is wanted).
    pub fn logic(&mut self, sim: &Sim, frame_interval_s: f64) -> bool {
        let free = sim.free_mode().is_some();
        let mut going_on = false;
        for view in self.states.each_mut() {
            if view.driven_only() && free {
                continue;
            }
            let kind = view.kind();
            let job = JobContext {
                sim,
                frame_interval_s,
                shown: self.shown.iter().any(|(v, _)| *v == kind),
            };
            going_on |= view.logic(&job);
        }
        going_on
    }

    /// Starts a frame: no view is shown until it is drawn (call before any panel draws).
    pub fn begin_frame(&mut self) {
        self.states.hide_all();
        self.shown.clear();
    }

    /// The views in the layout of `input.view`, filling `ui`; the user's drags, splits,
    /// resizes and closed tabs are written back to `input.view.layout`.
    pub fn ui(&mut self, ui: &mut egui::Ui, input: ViewsInput<'_>) {
        if input.view.layout != self.tree_layout {
            self.tree = input.view.layout.to_tree(tree_id());
            self.tree_layout = input.view.layout.clone();
        }
        self.shown.clear();
        if self.tree.is_empty() {
            ui.centered_and_justified(|ui| {
                ui.weak("No views: open one from the Views menu, or pick a layout.");
            });
            return;
        }
        let mut description = None;
        let mut behavior =
            Behavior::new(&mut self.states, &mut self.shown, &mut description, input);
        self.tree.ui(&mut behavior, ui);
        let now = Layout::from_tree(&self.tree);
        if now != self.tree_layout {
            self.tree_layout = now.clone();
            behavior.view.layout = now;
        }
    }

    /// The views `kinds` without tiles (the compact form of a narrow screen), filling `ui`:
    /// side by side, or one above the other where `stacked`; each drawn as its tile draws it.
    /// The layout (`input.view.layout`) is left as it is.
    pub fn untiled_ui(
        &mut self,
        ui: &mut egui::Ui,
        input: ViewsInput<'_>,
        kinds: &[ViewKind],
        stacked: bool,
    ) {
        self.shown.clear();
        if kinds.is_empty() {
            ui.centered_and_justified(|ui| {
                ui.weak("No views: open one from the menu's views list.");
            });
            return;
        }
        let mut description = None;
        let mut behavior =
            Behavior::new(&mut self.states, &mut self.shown, &mut description, input);
        let rect = ui.available_rect_before_wrap();
        for (i, (kind, cell)) in kinds
            .iter()
            .zip(cells(rect, kinds.len(), stacked))
            .enumerate()
        {
            let mut child = ui.new_child(
                egui::UiBuilder::new()
                    .max_rect(cell)
                    .id_salt(("untiled", i))
                    .layout(egui::Layout::top_down(egui::Align::Min)),
            );
            child.set_clip_rect(cell.intersect(ui.clip_rect()));
            let mut kind = *kind;
            let _ = egui_tiles::Behavior::pane_ui(
                &mut behavior,
                &mut child,
                TileId::from_u64(i as u64),
                &mut kind,
            );
        }
        ui.allocate_rect(rect, egui::Sense::hover());
    }

    /// Where each view shown in the last frame was, in drawing order.
    pub fn shown(&self) -> &[(ViewKind, egui::Rect)] {
        &self.shown
    }

    /// Whether `view` was drawn in the last frame.
    pub fn is_shown(&self, view: ViewKind) -> bool {
        self.shown.iter().any(|(v, _)| *v == view)
    }
}

struct Behavior<'a, 'f> {
    states: &'a mut ViewStates,
    sim: &'f Sim,
    view: &'f mut ViewOptions,
    palette: &'f Palette,
    intents: &'f mut Vec<Intent>,
    gpu: SceneGpu,
    closable: bool,
    exports: &'f mut Vec<ExportRequest>,
    bookmarks: BookmarksInput<'f>,
    shown: &'a mut Vec<(ViewKind, egui::Rect)>,
    /// What the views show in words, made once a frame where AccessKit asks for it.
    description: &'a mut Option<Description>,
}

impl<'a, 'f> Behavior<'a, 'f> {
    /// The behaviour that draws the views of `input` with their states, noting where each is
    /// shown.
    fn new(
        states: &'a mut ViewStates,
        shown: &'a mut Vec<(ViewKind, egui::Rect)>,
        description: &'a mut Option<Description>,
        input: ViewsInput<'f>,
    ) -> Self {
        let ViewsInput {
            sim,
            view,
            palette,
            intents,
            gpu,
            closable,
            exports,
            bookmarks,
        } = input;
        Self {
            states,
            sim,
            view,
            palette,
            intents,
            gpu,
            closable,
            exports,
            bookmarks,
            shown,
            description,
        }
    }
}

impl egui_tiles::Behavior<ViewKind> for Behavior<'_, '_> {
    fn pane_ui(&mut self, ui: &mut egui::Ui, _tile_id: TileId, kind: &mut ViewKind) -> UiResponse {
        self.shown.push((*kind, ui.max_rect()));
        let sim = self.sim;
        let s = &mut *self.states;
        let b = &mut self.bookmarks;
        let mut ctx = ViewContext {
            sim,
            options: &mut *self.view,
            palette: self.palette,
            intents: &mut *self.intents,
            hover_t_s: s.hover_t_s,
            gpu: self.gpu,
            bookmarks: BookmarksInput {
                title: b.title,
                entries: b.entries,
                current: b.current,
                actions: &mut *b.actions,
            },
        };
        if let Some(view) = s.get_mut(*kind) {
            // The view is one node for a screen reader: named, with roles, described in words.
            let title = kind.tab_title(sim.free_mode().is_some());
            let role = if view.reports_rect() {
                egui::accesskit::Role::Figure
            } else {
                egui::accesskit::Role::Group
            };
            let scope = egui::UiBuilder::new()
                .accessibility_label(a11y::view_label(*kind, title))
                .accessibility_role(role);
            let view_ui_id = ui
                .scope_builder(scope, |ui| {
                    // A margin inside the tile, as the panels had.
                    egui::Frame::new()
                        .inner_margin(egui::Margin::same(4))
                        .show(ui, |ui| {
                            if view.driven_only() && sim.free_mode().is_some() {
                                driven_only_ui(ui, view.title());
                            } else {
                                view.ui(ui, &mut ctx);
                            }
                        });
                    ui.unique_id()
                })
                .inner;
            a11y::describe_view(ui.ctx(), view_ui_id, *kind, self.description, || {
                Description::of(sim)
            });
        }
        s.hover_t_s = ctx.hover_t_s;
        UiResponse::None
    }

    fn tab_title_for_pane(&mut self, kind: &ViewKind) -> egui::WidgetText {
        kind.tab_title(self.sim.free_mode().is_some()).into()
    }

    fn tab_title_for_tile(&mut self, tiles: &Tiles<ViewKind>, tile_id: TileId) -> egui::WidgetText {
        let free = self.sim.free_mode().is_some();
        match tiles.get(tile_id) {
            Some(egui_tiles::Tile::Pane(kind)) => kind.tab_title(free).into(),
            // A split dragged into a tab group: named by its views.
            Some(egui_tiles::Tile::Container(c)) => {
                let titles: Vec<&str> = c
                    .children()
                    .filter_map(|id| match tiles.get(*id) {
                        Some(egui_tiles::Tile::Pane(k)) => Some(k.tab_title(free)),
                        _ => None,
                    })
                    .collect();
                if titles.is_empty() {
                    "views".into()
                } else {
                    titles.join(" · ").into()
                }
            }
            None => "".into(),
        }
    }

    /// The open tab's "export" button, at the right of each tab bar (not in a figure).
    fn top_bar_right_ui(
        &mut self,
        tiles: &Tiles<ViewKind>,
        ui: &mut egui::Ui,
        _tile_id: TileId,
        tabs: &egui_tiles::Tabs,
        _scroll_offset: &mut f32,
    ) {
        if !self.closable {
            return;
        }
        let active = tabs.active.and_then(|id| tiles.get(id));
        if let Some(egui_tiles::Tile::Pane(kind)) = active {
            ui.add_space(4.0);
            let title = kind.tab_title(self.sim.free_mode().is_some());
            export::view_export_button_ui(ui, *kind, title, self.exports);
        }
    }

    fn is_tab_closable(&self, _tiles: &Tiles<ViewKind>, _tile_id: TileId) -> bool {
        self.closable
    }

    fn simplification_options(&self) -> SimplificationOptions {
        SimplificationOptions {
            // Every view has a tab: its title, and the handle to drag it by.
            all_panes_must_have_tabs: true,
            ..SimplificationOptions::default()
        }
    }

    fn tab_bar_height(&self, style: &egui::Style) -> f32 {
        // Room for the tab's text at the current (possibly presentation) size.
        let text = style
            .text_styles
            .get(&egui::TextStyle::Button)
            .map_or(14.0, |f| f.size);
        (text + 10.0).max(22.0)
    }

    fn gap_width(&self, _style: &egui::Style) -> f32 {
        3.0
    }

    fn min_size(&self) -> f32 {
        60.0
    }
}

/// `n` equal cells of `rect` with a gap of 3 points: side by side, or one above the other.
fn cells(rect: egui::Rect, n: usize, stacked: bool) -> Vec<egui::Rect> {
    let gap = 3.0;
    let count = n.max(1) as f32;
    (0..n)
        .map(|i| {
            let k = i as f32;
            if stacked {
                let h = (rect.height() - gap * (count - 1.0)) / count;
                egui::Rect::from_min_size(
                    rect.min + egui::vec2(0.0, k * (h + gap)),
                    egui::vec2(rect.width(), h),
                )
            } else {
                let w = (rect.width() - gap * (count - 1.0)) / count;
                egui::Rect::from_min_size(
                    rect.min + egui::vec2(k * (w + gap), 0.0),
                    egui::vec2(w, rect.height()),
                )
            }
        })
        .collect()
}

/// What a view about the driven support shows with a free support.
fn driven_only_ui(ui: &mut egui::Ui, what: &str) {
    ui.centered_and_justified(|ui| {
        ui.weak(format!(
            "{what}: driven support only. It is about the driven support's one degree of \
             freedom (ω2 constant); switch the support to driven to see it."
        ));
    });
}
