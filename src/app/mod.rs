//! The eframe application: owns the persisted settings, the live simulation and the panels'
//! interaction state. `logic` applies intents and advances time; `ui` lays out the panels.
//! [`link`] writes and reads the state as a query string; [`script`] is the data of the
//! page's scripting interface.

mod drive_keys;
pub mod export;
pub mod lecture;
pub mod link;
pub mod offscreen;
mod saved;
pub mod script;
pub mod warnings;

pub use saved::settings_from_storage;

use eframe::egui;

use crate::physics::{Coefficients, Params, PhasePortrait, Preset, State};
use crate::scene::gpu_errors::ErrorLog;
use crate::sim::{Intent, Sim, showcase_initial_conditions};
use crate::ui::layout::{Layout, ViewKind};
use crate::ui::scene_view::SceneGpu;
use crate::ui::theme::{self, Palette};
use crate::ui::views::{self, Views};
use crate::ui::{ViewOptions, controls, help, params};

/// Most characters of a GPU error shown in the notice line (wgpu's can run to paragraphs).
const NOTICE_ERROR_CHARS: usize = 300;

/// `text` cut to at most `max_chars` characters, with "…" where it was cut.
fn shortened(text: &str, max_chars: usize) -> String {
    match text.char_indices().nth(max_chars) {
        Some((at, _)) => format!("{}…", &text[..at]),
        None => text.to_owned(),
    }
}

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

/// The app.
pub struct GyrorotorApp {
    sim: Sim,
    view: ViewOptions,
    /// The tiled views and each one's own state.
    views: Views,
    /// Text being typed into the parameter fields, and the reason it was refused.
    param_text: params::ParamEditor,
    /// Whether the help overlay is open.
    help_open: bool,
    pending: Vec<Intent>,
    /// The app's notice (load failures, exports, refused script input), shown while it is
    /// newer than the sim's.
    notice: Option<AppNotice>,
    /// The state the `set()` calls of this frame lead to (each refuses what cannot apply
    /// there); reset when the frame's intents are applied.
    script_target: Option<script::SetTarget>,
    applied_presentation: Option<bool>,
    /// Whether the scene's GPU objects are installed (absent in tests without a renderer),
    /// or were turned off after a GPU error.
    scene_gpu: SceneGpu,
    /// GPU errors no error scope caught (the device's handler), shown as a notice.
    gpu_errors: Option<ErrorLog>,
    /// Whether the app's fonts are installed (by `attach`, else in the first `ui`).
    fonts_installed: bool,
    /// The address links are made from (`https://host/path`), where the front end has one.
    link_base: Option<String>,
    /// When the last link was copied (egui time [s]).
    link_copied_at_s: Option<f64>,
    /// The query string of the state, made again only when the state changes.
    query: link::QueryCache,
    /// The lecture: the bookmarks to step through.
    lecture: lecture::Lecture,
    /// The bookmark last gone to.
    bookmark: Option<usize>,
    /// The parameters on their way to a bookmark's.
    morph: Option<Morph>,
    /// Whether the window's controls, parameters and notices are drawn (else the views
    /// alone, as a figure).
    chrome: bool,
    /// The exports asked for and under way.
    exports: export::Exports,
    /// The window's size at the last frame [points].
    screen_size_pt: egui::Vec2,
}

/// How long the parameters take to reach a bookmark's [s].
pub const MORPH_S: f64 = 0.5;

/// The parameters moving smoothly from one state to a bookmark's.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Morph {
    from: Params,
    to: Params,
    /// egui time when it started [s]; set by the first frame after it was asked for.
    start_s: Option<f64>,
}

impl Morph {
    /// The parameters at egui time `now_s`, and whether they have arrived.
    fn at(&mut self, now_s: f64) -> (Params, bool) {
        let start_s = *self.start_s.get_or_insert(now_s);
        let t = ((now_s - start_s) / MORPH_S).clamp(0.0, 1.0);
        if t >= 1.0 {
            return (self.to, true);
        }
        // Smoothstep: no jump in the rate at either end.
        let s = t * t * (3.0 - 2.0 * t);
        let (a, b) = (self.from.values(), self.to.values());
        let mix = |x: f64, y: f64| x + (y - x) * s;
        let values = crate::physics::ParamValues {
            e_m: mix(a.e_m, b.e_m),
            r_m: mix(a.r_m, b.r_m),
            beta_deg: mix(a.beta_deg, b.beta_deg),
            a_m: mix(a.a_m, b.a_m),
            omega2_rad_per_s: mix(a.omega2_rad_per_s, b.omega2_rad_per_s),
            g_m_per_s2: mix(a.g_m_per_s2, b.g_m_per_s2),
            m_kg: mix(a.m_kg, b.m_kg),
            x0_m: mix(a.x0_m, b.x0_m),
        };
        // Each range is an interval, so a mix of two valid values is valid.
        (Params::new(values).unwrap_or(self.to), false)
    }
}

impl GyrorotorApp {
    /// The app from settings (and a notice to show, e.g. why saved settings were dropped).
    pub fn from_settings(settings: Settings, notice: Option<String>) -> Self {
        let mut sim = Sim::new(settings.params, &settings.initial_conditions);
        sim.apply(Intent::SetRate(settings.rate));
        sim.apply(Intent::SetSupport(settings.support));
        sim.apply(Intent::SetDrive(settings.drive));
        sim.refresh_instantaneous();
        let notice = notice.map(|text| AppNotice {
            text,
            over_sim: sim.notices_posted(),
            from_script: false,
        });
        Self {
            sim,
            view: settings.view,
            views: Views::default(),
            param_text: params::ParamEditor::default(),
            help_open: false,
            pending: Vec::new(),
            script_target: None,
            notice,
            applied_presentation: None,
            scene_gpu: SceneGpu::Absent,
            gpu_errors: None,
            fonts_installed: false,
            link_base: None,
            link_copied_at_s: None,
            query: link::QueryCache::default(),
            lecture: lecture::Lecture::default(),
            bookmark: None,
            morph: None,
            chrome: true,
            exports: export::Exports::default(),
            screen_size_pt: egui::vec2(1280.0, 800.0),
        }
    }

    /// The app at the state a link describes; `warnings` (the link's ignored values) and
    /// `notice` (e.g. unreadable saved settings) are shown in the notice line.
    pub fn from_link(
        state: link::LinkState,
        warnings: &warnings::Warnings,
        notice: Option<String>,
    ) -> Self {
        let mut lines: Vec<String> = notice.into_iter().collect();
        match warnings.len() {
            0 => {}
            1 => lines.push(format!("Link: {}.", warnings.joined())),
            n => lines.push(format!("Link: {n} values ignored: {}.", warnings.joined())),
        }
        let notice = (!lines.is_empty()).then(|| lines.join(" "));
        let mut app = Self::from_settings(state.settings, notice);
        app.sim.apply(Intent::SetRunning(state.running));
        app
    }

    /// The app as a page starts it: the saved settings (`stored`, their JSON), then the
    /// address' query string over them ([`link::parse_query`]: a query without parameters or
    /// trajectories, such as `?fbclid=…`, keeps the saved ones). Returns the link's warnings
    /// too (also shown in the notice line).
    pub fn from_storage_and_query(stored: Option<&str>, query: &str) -> (Self, warnings::Warnings) {
        let (saved, notice) = settings_from_storage(stored);
        let (state, mut warnings) = link::parse_query(query, &saved);
        let lecture = link::lecture_value(query).map(|v| lecture::Lecture::from_link_value(&v));
        match &lecture {
            Some(Err(why)) => warnings.push(format!("lecture ignored: {why}")),
            // The lecture opens at its first bookmark, whose state replaces the link's.
            Some(Ok(l)) if !l.bookmarks.is_empty() => {
                let given = link::state_pairs(query);
                if !given.is_empty() {
                    let pairs: Vec<String> = given
                        .iter()
                        .map(|(k, v)| format!("{k}={}", warnings::quote(v)))
                        .collect();
                    warnings.push(format!(
                        "{} ignored: the lecture opens at its first bookmark (\"{}\"), which \
                         sets the whole state",
                        pairs.join(", "),
                        warnings::quote(&l.bookmarks[0].name)
                    ));
                }
            }
            _ => {}
        }
        let mut app = Self::from_link(state, &warnings, notice);
        if let Some(Ok(lecture)) = lecture {
            app.set_lecture(lecture, true);
        }
        (app, warnings)
    }

    /// Restores the saved lecture (its JSON file, as [`Self::save`] stores it); one that
    /// cannot be read is left out and the notice line says why (the settings are kept).
    pub fn restore_lecture(&mut self, stored: Option<&str>) {
        let Some(text) = stored else { return };
        match lecture::Lecture::from_json(text) {
            Ok(lecture) => {
                if self.lecture.bookmarks.is_empty() {
                    self.lecture = lecture;
                }
            }
            Err(why) => {
                let line = format!("The saved lecture could not be read: {why}.");
                let text = match self.notice.take() {
                    Some(n) => format!("{} {line}", n.text),
                    None => line,
                };
                self.post_notice(text);
            }
        }
    }

    /// Shows "copy link", making links from this address (no query string).
    pub fn set_link_base(&mut self, base: String) {
        self.link_base = Some(base);
    }

    /// The state as a link describes it.
    pub fn link_state(&self) -> link::LinkState {
        link::LinkState {
            settings: self.settings(),
            running: self.sim.is_running(),
        }
    }

    /// The query string of the current state (without `?`), made again only when the state
    /// changed since the last call.
    pub fn query(&mut self) -> &str {
        let state = self.link_state();
        self.query.query(state)
    }

    /// How many times [`Self::query`] had to make the query string (for tests).
    pub fn query_computations(&self) -> u64 {
        self.query.computations()
    }

    /// The link to the current state, where the front end gave an address.
    pub fn link(&mut self) -> Option<String> {
        let base = self.link_base.clone()?;
        let query = self.query();
        Some(if query.is_empty() {
            base
        } else {
            format!("{base}?{query}")
        })
    }

    /// Queues what a script asked for (applied in the next `logic`, against that frame's
    /// state, after the earlier calls of the frame). What cannot apply to that state is left
    /// out ([`script::SetCommand::refuse_for`]); those warnings are returned, and shown with
    /// `earlier` (the warnings of reading the call) in the notice line.
    pub fn apply_script(
        &mut self,
        command: &script::SetCommand,
        earlier: &[String],
    ) -> Vec<String> {
        let mut command = command.clone();
        let target = self
            .script_target
            .unwrap_or_else(|| script::SetTarget::of(&self.sim));
        let mut refused = warnings::Warnings::new();
        self.script_target = Some(command.refuse_for(&target, &mut refused));
        let refused = refused.lines();
        let shown: Vec<&str> = earlier.iter().chain(&refused).map(String::as_str).collect();
        if shown.is_empty() {
            // What an earlier call refused is not news after this one.
            if self.notice.as_ref().is_some_and(|n| n.from_script) {
                self.notice = None;
            }
        } else {
            self.post_notice(format!("{}.", shown.join("; ")));
            if let Some(n) = &mut self.notice {
                n.from_script = true;
            }
        }
        let intents = command.intents(self.sim.params());
        self.pending
            .extend(command.support_intent(self.sim.support()));
        self.pending.extend(intents);
        if let Some(layout) = &command.layout {
            self.view.layout = layout.clone();
        }
        refused
    }

    /// The views' rectangles of the last frame, in egui points, and the layout.
    pub fn layout(&self) -> script::Layout {
        let s = &self.views.states;
        script::Layout {
            phase_plane: s.phase_plane.transform().map(|t| *t.frame()),
            potential: s.potential_rect,
            time_series: s.time_series_rect,
            scene: s.scene.rect(),
            lambda_psi: s.lambda_psi.transform().map(|t| *t.frame()),
            period_energy: s.period_energy.transform().map(|t| *t.frame()),
            bifurcation: s.bifurcation.transform().map(|t| *t.frame()),
            atlas: s.atlas.transform().map(|t| *t.frame()),
            poincare: s.poincare.transform().map(|t| *t.frame()),
            tiles: self
                .views
                .shown()
                .iter()
                .map(|(kind, rect)| (kind.name(), *rect))
                .collect(),
            arrangement: self.view.layout.to_text(),
            sliders: params::MOTION_FIELDS
                .into_iter()
                .filter_map(|f| self.param_text.slider_rect(f).map(|r| (f.name(), r)))
                .collect(),
        }
    }

    /// Installs the fonts, and the 3D scene's GPU objects when eframe runs the wgpu renderer,
    /// with a handler that turns GPU errors into a notice (wgpu's default one panics).
    pub fn attach(&mut self, cc: &eframe::CreationContext<'_>) {
        cc.egui_ctx.set_fonts(theme::font_definitions());
        self.fonts_installed = true;
        if let Some(render_state) = cc.wgpu_render_state.as_ref() {
            self.gpu_errors = Some(ErrorLog::install(&render_state.device));
            crate::scene::egui_adapter::install(render_state);
            self.scene_gpu = SceneGpu::Ready;
        }
    }

    /// Installs the fonts and the 3D scene on another context and renderer (an offscreen
    /// picture on the window's device: the device's error handler stays the window's).
    pub fn attach_offscreen(
        &mut self,
        ctx: &egui::Context,
        render_state: &eframe::egui_wgpu::RenderState,
    ) {
        ctx.set_fonts(theme::font_definitions());
        self.fonts_installed = true;
        crate::scene::egui_adapter::install(render_state);
        self.scene_gpu = SceneGpu::Ready;
    }

    /// Whether the 3D view draws (false without a renderer, or after a GPU error).
    pub fn scene_drawn(&self) -> bool {
        self.scene_gpu == SceneGpu::Ready
    }

    /// Turns the GPU errors recorded since the last frame into the notice, and the 3D view
    /// off (its GPU objects may be unusable after one).
    fn check_gpu_errors(&mut self) {
        let Some(log) = &self.gpu_errors else {
            return;
        };
        let errors = log.take();
        let Some(first) = errors.first() else {
            return;
        };
        let more = match errors.len() {
            1 => String::new(),
            n => format!(" (and {} more)", n - 1),
        };
        self.post_notice(format!(
            "The 3D view is off after a GPU error{more}: {}",
            shortened(first, NOTICE_ERROR_CHARS)
        ));
        if self.scene_gpu == SceneGpu::Ready {
            self.scene_gpu = SceneGpu::Failed;
        }
    }

    /// The app as eframe creates it.
    pub fn new(cc: &eframe::CreationContext<'_>, start: Start) -> Self {
        let stored = cc.storage.and_then(|s| s.get_string(SETTINGS_KEY));
        let (settings, notice) = match start {
            Start::Restore => settings_from_storage(stored.as_deref()),
            Start::At(params) => {
                let (saved, notice) = settings_from_storage(stored.as_deref());
                (
                    Settings {
                        view: saved.view,
                        ..Settings::showcase(params)
                    },
                    notice,
                )
            }
        };
        let mut app = Self::from_settings(settings, notice);
        let lecture = cc.storage.and_then(|s| s.get_string(LECTURE_KEY));
        app.restore_lecture(lecture.as_deref());
        app.attach(cc);
        app
    }

    /// The current settings (what `save` stores).
    pub fn settings(&self) -> Settings {
        Settings {
            params: *self.sim.params(),
            initial_conditions: self.sim.initial_conditions(),
            view: self.view.clone(),
            rate: self.sim.rate(),
            support: self.sim.support(),
            drive: self.sim.drive(),
        }
    }

    /// The live simulation (for tests and the web API).
    pub fn sim(&self) -> &Sim {
        &self.sim
    }

    /// Queues an intent (applied in the next `logic`).
    pub fn push_intent(&mut self, intent: Intent) {
        self.pending.push(intent);
    }

    /// The phase plane's last transform between screen and plot coordinates.
    pub fn phase_plane_transform(&self) -> Option<egui_plot::PlotTransform> {
        self.views.states.phase_plane.transform()
    }

    /// The (λ, ψ) map's transform of the last frame (plot ↔ screen).
    pub fn lambda_psi_transform(&self) -> Option<egui_plot::PlotTransform> {
        self.views.states.lambda_psi.transform()
    }

    /// Brings `view` on screen from the next frame: its tab opened where it is in a tab
    /// group, added beside the others where the layout lacks it.
    pub fn show_view(&mut self, view: ViewKind) {
        self.view.layout = self.view.layout.with_shown(view);
    }

    /// Sets the layout (applied from the next frame).
    pub fn set_layout(&mut self, layout: Layout) {
        self.view.layout = layout;
    }

    /// The views shown in the last frame, with their tiles' rectangles.
    pub fn shown_views(&self) -> &[(ViewKind, egui::Rect)] {
        self.views.shown()
    }

    /// Sets the parameter the bifurcation diagram sweeps.
    pub fn set_bifurcation_field(&mut self, field: crate::physics::ParamField) {
        self.views.states.bifurcation.field = field;
    }

    /// The bifurcation diagram (its transform and transitions of the last frame).
    pub fn bifurcation_view(&self) -> &crate::ui::bifurcation::BifurcationView {
        &self.views.states.bifurcation
    }

    /// The regime atlas (its axes, cells, picture, curves and transform of the last frame).
    pub fn atlas_view(&self) -> &crate::ui::atlas::AtlasView {
        &self.views.states.atlas
    }

    /// The regime atlas, to set its axes or its time budget per frame (tests, benchmarks).
    pub fn atlas_view_mut(&mut self) -> &mut crate::ui::atlas::AtlasView {
        &mut self.views.states.atlas
    }

    /// The Poincaré section view (its section, its transform of the last frame).
    pub fn poincare_view(&self) -> &crate::ui::poincare::PoincareView {
        &self.views.states.poincare
    }

    /// The Poincaré section view, to set its numbers or its time budget per frame.
    pub fn poincare_view_mut(&mut self) -> &mut crate::ui::poincare::PoincareView {
        &mut self.views.states.poincare
    }

    /// The period–energy view (its transform and curves of the last frame).
    pub fn period_energy_view(&self) -> &crate::ui::period_energy::PeriodEnergyView {
        &self.views.states.period_energy
    }

    /// The (λ, ψ) map's trace, oldest first.
    pub fn ui_lambda_psi_trace(&self) -> Vec<[f64; 2]> {
        self.views.states.lambda_psi.trace().collect()
    }

    /// The lecture being given (or prepared).
    pub fn lecture(&self) -> &lecture::Lecture {
        &self.lecture
    }

    /// The bookmark last gone to.
    pub fn current_bookmark(&self) -> Option<usize> {
        self.bookmark
    }

    /// Whether the parameters are still on their way to a bookmark's.
    pub fn is_morphing(&self) -> bool {
        self.morph.is_some()
    }

    /// Draws the window's controls, parameters panel and notices (`true`, the default), or
    /// the views alone (a figure: `gyrorotor figure`, exports).
    pub fn set_chrome(&mut self, chrome: bool) {
        self.chrome = chrome;
    }

    /// Replaces the lecture (and goes to its first bookmark where `open_first`).
    pub fn set_lecture(&mut self, lecture: lecture::Lecture, open_first: bool) {
        self.lecture = lecture;
        self.bookmark = None;
        if open_first && !self.lecture.bookmarks.is_empty() {
            self.go_to_bookmark(0);
        }
    }

    /// Saves the current state as a bookmark after the current one (or at the end).
    pub fn save_bookmark(&mut self, name: &str) {
        let at = self
            .bookmark
            .map_or(self.lecture.bookmarks.len(), |i| i + 1)
            .min(self.lecture.bookmarks.len());
        let bookmark = lecture::Bookmark::of(name, "", &self.link_state());
        self.lecture.bookmarks.insert(at, bookmark);
        self.bookmark = Some(at);
    }

    /// Goes to bookmark `index`: its view options, layout, rate and trajectories at once, its
    /// parameters smoothly over [`MORPH_S`] (they arrive exactly). Warnings of a bookmark
    /// that could not be read whole go to the notice line.
    pub fn go_to_bookmark(&mut self, index: usize) {
        let Some(bookmark) = self.lecture.bookmarks.get(index) else {
            return;
        };
        let (state, warnings) = bookmark.link_state(&Settings::default());
        if !warnings.is_empty() {
            self.post_notice(format!(
                "Bookmark \"{}\": {}.",
                bookmark.name,
                warnings.joined()
            ));
        }
        let target = state.settings;
        // The presentation mode is the lecturer's display, not part of the state.
        let presentation = self.view.presentation;
        self.view = ViewOptions {
            presentation,
            ..target.view
        };
        self.pending.push(Intent::SetRate(target.rate));
        self.pending.push(Intent::SetSupport(target.support));
        self.pending.push(Intent::SetDrive(target.drive));
        self.pending.push(Intent::Clear);
        self.pending.extend(
            target
                .initial_conditions
                .iter()
                .copied()
                .map(Intent::AddTrajectory),
        );
        if !target.initial_conditions.is_empty() {
            self.pending.push(Intent::Select(0));
        }
        self.pending.push(Intent::SetRunning(state.running));
        let from = *self.sim.params();
        self.morph = (from != target.params).then_some(Morph {
            from,
            to: target.params,
            start_s: None,
        });
        self.bookmark = Some(index);
    }

    /// Goes to the next (or previous) bookmark, if there is one.
    pub fn step_bookmark(&mut self, forward: bool) {
        let n = self.lecture.bookmarks.len();
        if n == 0 {
            return;
        }
        let next = match (self.bookmark, forward) {
            (None, _) => 0,
            (Some(i), true) => (i + 1).min(n - 1),
            (Some(i), false) => i.saturating_sub(1),
        };
        if Some(next) != self.bookmark || self.bookmark.is_none() {
            self.go_to_bookmark(next);
        }
    }

    fn apply_bookmark_action(&mut self, action: crate::ui::bookmarks::BookmarkAction) {
        use crate::ui::bookmarks::BookmarkAction as A;
        let n = self.lecture.bookmarks.len();
        match action {
            A::Open(i) => self.go_to_bookmark(i),
            A::SaveCurrent(name) => self.save_bookmark(&name),
            A::Rename(i, name) => {
                if let Some(b) = self.lecture.bookmarks.get_mut(i) {
                    b.name = name;
                }
            }
            A::MoveUp(i) if i > 0 && i < n => {
                self.lecture.bookmarks.swap(i - 1, i);
                self.bookmark = self.bookmark.map(|b| match b {
                    b if b == i => i - 1,
                    b if b == i - 1 => i,
                    b => b,
                });
            }
            A::MoveUp(_) => {}
            A::Delete(i) if i < n => {
                self.lecture.bookmarks.remove(i);
                self.bookmark = match self.bookmark {
                    Some(b) if b == i => None,
                    Some(b) if b > i => Some(b - 1),
                    other => other,
                };
            }
            A::Delete(_) => {}
            A::LoadBuiltIn => self.set_lecture(lecture::Lecture::paper(), true),
            A::ClearAll => self.set_lecture(lecture::Lecture::default(), false),
            A::OpenFile => self.exports.ask_open_lecture(),
            A::SaveFile => self.export(crate::ui::export::ExportRequest {
                target: crate::ui::export::ExportTarget::Lecture,
                format: crate::ui::export::ExportFormat::LectureJson,
            }),
        }
    }

    /// The notice line, if any (load failures, limits, refused input): the newest of the
    /// app's and the sim's.
    pub fn notice(&self) -> Option<&str> {
        let sim = self.sim.notice();
        match &self.notice {
            Some(n) if sim.is_none() || n.over_sim >= self.sim.notices_posted() => Some(&n.text),
            _ => sim,
        }
    }

    /// Shows `text` in the notice line (until replaced, dismissed or outranked by a newer
    /// notice of the sim's).
    fn post_notice(&mut self, text: String) {
        self.notice = Some(AppNotice {
            text,
            over_sim: self.sim.notices_posted(),
            from_script: false,
        });
    }

    /// The view options.
    pub fn view(&self) -> &ViewOptions {
        &self.view
    }

    /// The keys pressed this frame, as the keymap ([`help::KEYMAP`]) binds them.
    fn shortcuts(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        for action in help::pressed_actions(ctx) {
            self.perform(action);
        }
    }

    /// Carries out what a key asks for.
    fn perform(&mut self, action: help::Action) {
        use help::Action;
        match action {
            Action::PlayPause => self
                .pending
                .push(Intent::SetRunning(!self.sim.is_running())),
            Action::Step if !self.sim.is_running() => self.pending.push(Intent::Step),
            Action::Step => {}
            Action::Reset => self.pending.push(Intent::Reset),
            Action::Clear => self.pending.push(Intent::Clear),
            Action::RemoveSelected => {
                if let Some(i) = self.sim.selected() {
                    self.pending.push(Intent::Remove(i));
                }
            }
            Action::Slower | Action::Faster => {
                let rate = crate::sim::next_rate(self.sim.rate(), action == Action::Faster);
                self.pending.push(Intent::SetRate(rate));
            }
            Action::ToggleUnwrapped => self.view.unwrapped = !self.view.unwrapped,
            Action::ToggleDirectionField => {
                self.view.direction_field = !self.view.direction_field;
            }
            Action::TogglePresentation => self.view.presentation = !self.view.presentation,
            Action::NextBookmark => self.step_bookmark(true),
            Action::PreviousBookmark => self.step_bookmark(false),
            Action::ToggleHelp => self.help_open = !self.help_open,
            Action::CloseHelp => self.help_open = false,
            Action::Preset(i) => {
                if let Some(&preset) = Preset::ALL.get(i) {
                    params::apply_preset(preset, &mut self.pending);
                }
            }
            Action::Egui => {}
        }
    }
}

impl eframe::App for GyrorotorApp {
    fn logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.check_gpu_errors();
        self.run_exports(ctx, frame);
        self.shortcuts(ctx);
        if let Some(morph) = &mut self.morph {
            let now_s = ctx.input(|i| i.time);
            let (params, arrived) = morph.at(now_s);
            self.pending.push(Intent::SetParams(params));
            if arrived {
                self.morph = None;
            } else {
                ctx.request_repaint();
            }
        }
        for intent in self.pending.drain(..) {
            self.sim.apply(intent);
        }
        self.script_target = None;
        // Wall time of the frame; a long stall counts as at most 0.1 s.
        let dt = f64::from(ctx.input(|i| i.stable_dt)).clamp(0.0, 0.1);
        self.sim.advance(dt);
        // The portrait of the instantaneous potential, at most once a frame.
        self.sim.refresh_instantaneous();
        if self.sim.is_running() {
            ctx.request_repaint();
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let ctx = ui.ctx().clone();
        if !self.fonts_installed {
            // Where no creation context installed them (tests building the app directly).
            ctx.set_fonts(theme::font_definitions());
            self.fonts_installed = true;
        }
        if self.applied_presentation != Some(self.view.presentation) {
            theme::apply(&ctx, self.view.presentation);
            self.applied_presentation = Some(self.view.presentation);
        }
        let palette = Palette::new(self.view.presentation);
        self.screen_size_pt = ctx.content_rect().size();
        let shown: Vec<ViewKind> = self.views.shown().iter().map(|(k, _)| *k).collect();
        let notice = self.notice().map(str::to_owned);
        let mut export_requests = Vec::new();
        self.views.begin_frame();
        let sim = &self.sim;
        let view = &mut self.view;
        let intents = &mut self.pending;

        let chrome = self.chrome;
        if let Some(text) = notice.filter(|_| chrome) {
            egui::Panel::top("notice")
                .frame(theme::panel_frame(ui.style()))
                .show(ui, |ui| {
                    ui.horizontal(|ui| {
                        ui.colored_label(ui.visuals().warn_fg_color, text);
                        if ui.small_button("dismiss").clicked() {
                            self.notice = None;
                            intents.push(Intent::DismissNotice);
                        }
                    });
                });
        }
        let mut copy_link = false;
        if chrome {
            egui::Panel::top("controls")
                .frame(theme::panel_frame(ui.style()))
                .show(ui, |ui| {
                    let now_s = ui.input(|i| i.time);
                    let link_control = controls::LinkControl {
                        available: self.link_base.is_some(),
                        just_copied: self.link_copied_at_s.is_some_and(|t| now_s - t < 2.0),
                    };
                    let menus = controls::Menus {
                        link: link_control,
                        shown_views: &shown,
                        exports: &mut export_requests,
                    };
                    if controls::controls_ui(ui, sim, view, intents, menus) {
                        copy_link = true;
                    }
                });
        }
        let width = ui.available_width();
        let param_text = &mut self.param_text;
        let states = &mut self.views.states;
        if chrome {
            egui::Panel::left("parameters")
                .frame(theme::panel_frame(ui.style()))
                .resizable(true)
                .default_size((0.21 * width).clamp(250.0, 340.0))
                .min_size(250.0)
                .show(ui, |ui| {
                    egui::ScrollArea::vertical().show(ui, |ui| {
                        params::params_ui(ui, sim, param_text, intents);
                        // The (λ, ψ) map lives here unless the layout gives it a tile.
                        if sim.free_mode().is_some() {
                            ui.weak("(λ, ψ) map: driven support only.");
                        } else if !view.layout.contains(ViewKind::LambdaPsi) {
                            states.lambda_psi.ui(ui, sim, intents, 170.0);
                        }
                    });
                });
        }
        // In presentation mode with a lecture: the caption and the arrows under the views.
        let mut step: Option<bool> = None;
        if chrome && view.presentation && !self.lecture.bookmarks.is_empty() {
            let n = self.lecture.bookmarks.len();
            let current = self.bookmark;
            let caption =
                current
                    .and_then(|i| self.lecture.bookmarks.get(i))
                    .map_or(String::new(), |b| {
                        if b.caption.is_empty() {
                            b.name.clone()
                        } else {
                            format!("{}: {}", b.name, b.caption)
                        }
                    });
            egui::Panel::bottom("lecture")
                .frame(theme::panel_frame(ui.style()))
                .show(ui, |ui| {
                    ui.horizontal(|ui| {
                        if ui
                            .add_enabled(
                                current.is_some_and(|i| i > 0),
                                egui::Button::new("< previous"),
                            )
                            .on_hover_text("PageUp")
                            .clicked()
                        {
                            step = Some(false);
                        }
                        ui.label(format!(
                            "{} / {n}",
                            current.map_or("–".to_owned(), |i| (i + 1).to_string())
                        ));
                        if ui
                            .add_enabled(
                                current.is_none_or(|i| i + 1 < n),
                                egui::Button::new("next >"),
                            )
                            .on_hover_text("PageDown")
                            .clicked()
                        {
                            step = Some(true);
                        }
                        ui.label(egui::RichText::new(caption).strong());
                    });
                });
        }
        let entries: Vec<crate::ui::bookmarks::BookmarkEntry> = self
            .lecture
            .bookmarks
            .iter()
            .map(|b| crate::ui::bookmarks::BookmarkEntry {
                name: b.name.clone(),
                caption: b.caption.clone(),
            })
            .collect();
        let mut actions = Vec::new();
        let gpu = self.scene_gpu;
        egui::CentralPanel::default()
            .frame(theme::central_frame(ui.style()).inner_margin(2))
            .show(ui, |ui| {
                self.views.ui(
                    ui,
                    views::Frame {
                        sim,
                        view,
                        palette: &palette,
                        intents,
                        gpu,
                        closable: chrome,
                        exports: &mut export_requests,
                        bookmarks: views::BookmarksFrame {
                            title: &self.lecture.title,
                            entries: &entries,
                            current: self.bookmark,
                            actions: &mut actions,
                        },
                    },
                );
            });
        for action in actions {
            self.apply_bookmark_action(action);
        }
        for request in export_requests {
            self.export(request);
        }
        if let Some(forward) = step {
            self.step_bookmark(forward);
        }
        help::help_ui(&ctx, &mut self.help_open);
        if copy_link && let Some(url) = self.link() {
            ctx.copy_text(url);
            self.link_copied_at_s = Some(ctx.input(|i| i.time));
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(2.1));
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        match serde_json::to_string(&self.settings()) {
            Ok(json) => storage.set_string(SETTINGS_KEY, json),
            Err(e) => self.post_notice(format!("Could not save the settings: {e}")),
        }
        storage.set_string(LECTURE_KEY, self.lecture.to_json());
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
