//! The eframe application, a hub of modules by concern: [`GyrorotorApp`] and the groups of
//! its state are declared here; `start` builds it (from settings, a link, the page's
//! storage), `logic` applies the frame's intents (keys, panels, scripts) and advances the
//! simulation, `panels` lays out the window (top bar, side panel, views' tiles, the lecture
//! bar), `presenter` gives the lecture (bookmarks, the morph between them), `access` is what
//! tests, the page and the command line read of it. [`export`] makes its files, [`link`]
//! and [`saved`](settings_from_storage) read and write its state as a query string and as
//! saved settings, [`script`] is the data of the page's scripting interface, [`describe`]
//! decides when the page's text description and live region change (screen readers).

mod access;
pub mod compact;
pub mod describe;
mod drive_keys;
pub mod export;
pub mod lecture;
pub mod link;
mod logic;
pub mod offscreen;
mod panels;
mod presenter;
mod saved;
pub mod script;
mod start;
pub mod warnings;

pub use access::address_url;
pub use presenter::MORPH_S;
pub use saved::settings_from_storage;

use eframe::egui;

use crate::physics::{Coefficients, Params, PhasePortrait, Preset, State};
use crate::scene::gpu_errors::ErrorLog;
use crate::sim::{Intent, Sim, showcase_initial_conditions};
use crate::ui::scene_view::SceneGpu;
use crate::ui::views::Views;
use crate::ui::{ViewOptions, params};

/// Storage key of the persisted settings (JSON).
pub const SETTINGS_KEY: &str = "gyrorotor.settings";
/// Storage key of the lecture (its JSON file).
pub const LECTURE_KEY: &str = "gyrorotor.lecture";

/// What is saved across restarts: parameters, initial conditions, view options, playback
/// rate. (Panel sizes are saved by egui itself.) Live state and GPU objects are not.
/// Stored as this JSON; read back field by field by [`settings_from_storage`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Settings {
    /// The parameters.
    pub params: Params,
    /// The trajectories' initial conditions.
    pub initial_conditions: Vec<State>,
    /// View options.
    pub view: ViewOptions,
    /// Playback rate.
    pub rate: f64,
    /// Driven or free support: stored as `"support": "driven"` or `"support": "free",
    /// "j2_kg_m2": J2` beside the other fields.
    #[serde(flatten)]
    pub support: crate::physics::free_support::Support,
    /// The programme of the support speed ω2(t) (physics.md §9): stored as `"drive":
    /// {"kind": "constant" | "ramp" | "modulated", …}`; constant with a free support.
    pub drive: crate::physics::Drive,
}

impl Settings {
    /// The parameters with the initial conditions that show what they are about.
    pub fn showcase(params: Params) -> Self {
        let portrait = PhasePortrait::new(Coefficients::from_params(&params));
        Self {
            params,
            initial_conditions: showcase_initial_conditions(&portrait),
            view: ViewOptions::default(),
            rate: 1.0,
            support: crate::physics::free_support::Support::Driven,
            drive: crate::physics::Drive::Constant,
        }
    }
}

impl Default for Settings {
    /// The figure-eight preset with its showcase trajectories.
    fn default() -> Self {
        Self::showcase(Preset::FigureEight.params())
    }
}

/// How the app starts.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Start {
    /// From the saved settings (or the defaults).
    Restore,
    /// At these parameters (from the command line or a URL), with showcase trajectories.
    At(Params),
}

/// A notice of the app's, and how many notices the sim had posted when it came: a notice the
/// sim posts later is newer and shows instead.
#[derive(Clone, Debug, PartialEq)]
struct AppNotice {
    text: String,
    over_sim: u64,
    /// Whether it says what a `set()` call refused: the next call's result replaces it (a
    /// call with nothing to refuse ends it).
    from_script: bool,
}

/// The window around the views: what is drawn of it and how it looks.
#[derive(Clone, Debug)]
struct Window {
    /// Whether the window's controls, parameters and notices are drawn (else the views
    /// alone, as a figure).
    chrome: bool,
    /// Whether the help overlay is open.
    help_open: bool,
    /// The compact form's view chosen by its tabs (`None`: the phase plane, or the layout's
    /// first view).
    compact_view: Option<crate::ui::layout::ViewKind>,
    /// Whether the compact form's parameters are slid in.
    parameters_open: bool,
    /// The compact form's controls of the last frame (its menu, play, parameters, help and
    /// each view's tab by the view's name), for `layout()`; empty in the standard form.
    control_rects: Vec<(&'static str, egui::Rect)>,
    /// The window's size at the last frame [points].
    screen_size_pt: egui::Vec2,
    /// Whether the app's fonts are installed (by `attach`, else in the first `ui`).
    fonts_installed: bool,
    /// The theme and presentation mode the visuals were last set for.
    applied_look: Option<(crate::plots::Theme, bool)>,
    /// Whether the page is embedded (`embed=1`): the views alone, play/pause and "open in
    /// full"; nothing saved.
    embed: bool,
    /// The views blanked (B, W), as slide software blanks the screen.
    blank: Option<Blank>,
}

/// A blanked screen's colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Blank {
    /// The theme's: black in a dark theme, white in a light one (B or `.`).
    Theme,
    /// White (W or `,`).
    White,
}

impl Default for Window {
    fn default() -> Self {
        Self {
            chrome: true,
            help_open: false,
            compact_view: None,
            parameters_open: false,
            control_rects: Vec::new(),
            screen_size_pt: egui::vec2(1280.0, 800.0),
            fonts_installed: false,
            applied_look: None,
            embed: false,
            blank: None,
        }
    }
}

/// The 3D scene's GPU: whether its objects are installed and the errors the device reports.
struct Gpu {
    /// Whether the scene's GPU objects are installed (absent in tests without a renderer),
    /// or were turned off after a GPU error.
    scene: SceneGpu,
    /// GPU errors no error scope caught (the device's handler), shown as a notice.
    errors: Option<ErrorLog>,
}

impl Default for Gpu {
    fn default() -> Self {
        Self {
            scene: SceneGpu::Absent,
            errors: None,
        }
    }
}

/// Links to the state: where they are made from and the query string made last.
#[derive(Default)]
struct Sharing {
    /// The address links are made from (`https://host/path`), where the front end has one.
    base: Option<String>,
    /// When the last link was copied (egui time [s]).
    copied_at_s: Option<f64>,
    /// The query string of the state, made again only when the state changes.
    query: link::QueryCache,
}

/// The app.
pub struct GyrorotorApp {
    /// The live simulation.
    sim: Sim,
    /// The intents of this frame (keys, panels, scripts, the lecture), applied in `logic`.
    pending: Vec<Intent>,
    /// The state the `set()` calls of this frame lead to (each refuses what cannot apply
    /// there); reset when the frame's intents are applied.
    script_target: Option<script::SetTarget>,
    /// The view options (saved, and carried in links).
    view: ViewOptions,
    /// The tiled views and each one's own state.
    views: Views,
    /// The parameter panel's editors: typed field text, the support's row, the drive's row.
    param_editors: params::ParamEditors,
    /// The app's notice (load failures, exports, refused script input), shown while it is
    /// newer than the sim's.
    notice: Option<AppNotice>,
    /// The lecture being given: its bookmarks, the one last gone to, the morph to one.
    presenter: presenter::Presenter,
    /// The window around the views.
    window: Window,
    /// The 3D scene's GPU.
    gpu: Gpu,
    /// Links to the state.
    sharing: Sharing,
    /// The exports asked for and under way.
    exports: export::Exports,
}

impl eframe::App for GyrorotorApp {
    fn logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.frame_logic(ctx, frame);
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        self.panels_ui(ui);
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        // An embedded page shows someone else's state: the reader's own session stays.
        if self.window.embed {
            return;
        }
        match serde_json::to_string(&self.settings()) {
            Ok(json) => storage.set_string(SETTINGS_KEY, json),
            Err(e) => self.post_notice(format!("Could not save the settings: {e}")),
        }
        storage.set_string(LECTURE_KEY, self.presenter.lecture.to_json());
    }
}

/// Opens the app in a native window.
#[cfg(not(target_arch = "wasm32"))]
pub fn run_native(start: Start) -> eframe::Result {
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title("gyrorotor")
            .with_inner_size([1600.0, 1000.0])
            .with_min_inner_size([960.0, 600.0]),
        ..Default::default()
    };
    eframe::run_native(
        "gyrorotor",
        options,
        Box::new(move |cc| {
            let mut app = GyrorotorApp::new(cc, start);
            app.set_file_store(Box::new(export::DialogStore));
            Ok(Box::new(app))
        }),
    )
}
