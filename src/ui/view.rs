//! A view as a unit: the [`View`] trait every view's state implements (its kind, its title,
//! its background work in the app's `logic`, its `ui`, what it forgets when not shown, its
//! plot rectangle of the last frame, what it exports), [`JobContext`], what the work gets,
//! and [`ViewContext`], what the views get from the app for one frame. The views
//! are registered once, in [`super::views::ViewStates`]' registry. The few types the
//! context carries for one view ([`SceneGpu`], [`BookmarkEntry`], [`BookmarkAction`]) live
//! here, re-exported by their views' modules, so that no view imports another through it.

use eframe::egui;

use super::ViewOptions;
use super::export::ExportTarget;
use super::layout::ViewKind;
use super::theme::Palette;
use crate::figure::FigureView;
use crate::sim::{Intent, Sim};

/// Whether the 3D view can draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneGpu {
    /// The scene's GPU objects are installed.
    Ready,
    /// No wgpu renderer (e.g. a test without one).
    Absent,
    /// Turned off after a GPU error (the notice line says which).
    Failed,
}

/// What the list shows of one bookmark.
#[derive(Clone, Debug, PartialEq)]
pub struct BookmarkEntry {
    /// Its name.
    pub name: String,
    /// Its caption.
    pub caption: String,
}

/// What the user asked the bookmarks view for.
#[derive(Clone, Debug, PartialEq)]
pub enum BookmarkAction {
    /// Go to this bookmark.
    Open(usize),
    /// Save the current state as a new bookmark (after the current one) with this name.
    SaveCurrent(String),
    /// Give a bookmark a new name.
    Rename(usize, String),
    /// Move a bookmark one place up (towards the start).
    MoveUp(usize),
    /// Delete a bookmark.
    Delete(usize),
    /// Replace the lecture by the built-in one.
    LoadBuiltIn,
    /// Remove every bookmark.
    ClearAll,
    /// Open a lecture file (replacing the bookmarks).
    OpenFile,
    /// Save the bookmarks as a lecture file.
    SaveFile,
}

/// What a view's background work gets for one frame, in the app's `logic` (before anything
/// is drawn, whether the view is shown or not).
#[derive(Clone, Copy)]
pub struct JobContext<'a> {
    /// The simulation as this frame's intents left it.
    pub sim: &'a Sim,
    /// The time since the last frame [s] (a slow frame gives the work a larger share).
    pub frame_interval_s: f64,
    /// Whether the view was drawn in the last frame. A view not shown idles: one behind
    /// another tab costs nothing (the standard layout keeps the atlas and the section behind
    /// V(φ)), and an export computes what it needs.
    pub shown: bool,
}

/// What a view gets from the app for one frame.
pub struct ViewContext<'a> {
    /// The simulation (read only).
    pub sim: &'a Sim,
    /// The view options: each view reads and changes its own part.
    pub options: &'a mut ViewOptions,
    /// Colours and widths.
    pub palette: &'a Palette,
    /// Where the views put what they ask for.
    pub intents: &'a mut Vec<Intent>,
    /// The time under the cursor in the time series (last drawn), marked in the phase plane
    /// and V(φ); the time series sets it.
    pub hover_t_s: Option<f64>,
    /// Whether the 3D view can draw.
    pub gpu: SceneGpu,
    /// The lecture's bookmarks, for the bookmarks view, and where it puts what it is asked.
    pub bookmarks: BookmarksInput<'a>,
}

/// What the bookmarks view shows and where its requests go.
pub struct BookmarksInput<'a> {
    /// The lecture's title.
    pub title: &'a str,
    /// The bookmarks.
    pub entries: &'a [BookmarkEntry],
    /// The bookmark last gone to.
    pub current: Option<usize>,
    /// What the user asked for.
    pub actions: &'a mut Vec<BookmarkAction>,
}

/// One view: its state and all of its behaviour in the tiles.
pub trait View {
    /// Which view it is.
    fn kind(&self) -> ViewKind;

    /// Its title.
    fn title(&self) -> &'static str {
        self.kind().title()
    }

    /// Advances the view's background work (a job filled in over frames) by at most its time
    /// budget for this frame. The app's `logic` calls it for every view before anything is
    /// drawn, whether the view is shown or not (a view may idle while not shown); a view with
    /// nothing to compute does nothing.
    /// Returns whether the work goes on (the app then asks for another frame).
    fn logic(&mut self, _job: &JobContext<'_>) -> bool {
        false
    }

    /// Draws the view in `ui` (its tile, inside the margin).
    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut ViewContext<'_>);

    /// Marks the view as not shown this frame (it forgets where it was drawn).
    fn hidden(&mut self);

    /// Its plot rectangle of the last frame (the plotting area inside its axes), where shown.
    fn rect(&self) -> Option<egui::Rect>;

    /// Whether `window.gyrorotor.layout()` reports [`Self::rect`] (views with a plot area).
    fn reports_rect(&self) -> bool {
        true
    }

    /// Whether it shows only with a driven support (with a free support its tile says so).
    fn driven_only(&self) -> bool {
        false
    }

    /// Its vector figure (SVG and the CSV of its model), where it has one.
    fn figure_view(&self) -> Option<FigureView> {
        ExportTarget::View(self.kind()).figure_view()
    }
}
