//! The eframe application: owns the persisted settings, the live simulation and the panels'
//! interaction state. `logic` applies intents and advances time; `ui` lays out the panels.
//! [`link`] writes and reads the state as a query string; [`script`] is the data of the
//! page's scripting interface.

pub mod link;
mod saved;
pub mod script;
pub mod warnings;

pub use saved::settings_from_storage;

use eframe::egui;

use crate::physics::{Coefficients, Params, PhasePortrait, Preset, State};
use crate::scene::gpu_errors::ErrorLog;
use crate::sim::{Intent, Sim, showcase_initial_conditions};
use crate::ui::scene_view::SceneGpu;
use crate::ui::theme::{self, Palette};
use crate::ui::{
    LowerView, UiState, ViewOptions, controls, help, params, phase_plane, potential, time_series,
};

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

/// The app.
pub struct GyrorotorApp {
    sim: Sim,
    view: ViewOptions,
    ui_state: UiState,
    pending: Vec<Intent>,
    notice: Option<String>,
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
}

impl GyrorotorApp {
    /// The app from settings (and a notice to show, e.g. why saved settings were dropped).
    pub fn from_settings(settings: Settings, notice: Option<String>) -> Self {
        let mut sim = Sim::new(settings.params, &settings.initial_conditions);
        sim.apply(Intent::SetRate(settings.rate));
        Self {
            sim,
            view: settings.view,
            ui_state: UiState::default(),
            pending: Vec::new(),
            notice,
            applied_presentation: None,
            scene_gpu: SceneGpu::Absent,
            gpu_errors: None,
            fonts_installed: false,
            link_base: None,
            link_copied_at_s: None,
            query: link::QueryCache::default(),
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
        let (state, warnings) = link::parse_query(query, &saved);
        (Self::from_link(state, &warnings, notice), warnings)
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

    /// Queues what a script asked for (applied in the next `logic`, against that frame's state).
    pub fn apply_script(&mut self, command: &script::SetCommand) {
        let intents = command.intents(self.sim.params());
        self.pending.extend(intents);
    }

    /// The panels' rectangles of the last frame, in egui points.
    pub fn layout(&self) -> script::Layout {
        let s = &self.ui_state;
        script::Layout {
            phase_plane: s.phase_transform.map(|t| *t.frame()),
            potential: s.potential_rect,
            time_series: s.time_series_rect,
            scene: s.scene_rect,
            lambda_psi: s.lambda_psi.transform().map(|t| *t.frame()),
            period_energy: s.period_energy.transform().map(|t| *t.frame()),
            bifurcation: s.bifurcation.transform().map(|t| *t.frame()),
            sliders: params::MOTION_FIELDS
                .into_iter()
                .filter_map(|f| s.param_text.slider_rect(f).map(|r| (f.name(), r)))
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
        self.notice = Some(format!(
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
        self.ui_state.phase_transform
    }

    /// The (λ, ψ) map's transform of the last frame (plot ↔ screen).
    pub fn lambda_psi_transform(&self) -> Option<egui_plot::PlotTransform> {
        self.ui_state.lambda_psi.transform()
    }

    /// Shows the potential or the period–energy view in the lower right panel.
    pub fn show_lower_view(&mut self, lower: crate::ui::LowerView) {
        self.ui_state.lower_view = lower;
    }

    /// The bifurcation diagram (its transform and transitions of the last frame).
    pub fn bifurcation_view(&self) -> &crate::ui::bifurcation::BifurcationView {
        &self.ui_state.bifurcation
    }

    /// The period–energy view (its transform and curves of the last frame).
    pub fn period_energy_view(&self) -> &crate::ui::period_energy::PeriodEnergyView {
        &self.ui_state.period_energy
    }

    /// The (λ, ψ) map's trace, oldest first.
    pub fn ui_lambda_psi_trace(&self) -> Vec<[f64; 2]> {
        self.ui_state.lambda_psi.trace().collect()
    }

    /// The notice line, if any (load failures, limits).
    pub fn notice(&self) -> Option<&str> {
        self.notice.as_deref().or(self.sim.notice())
    }

    /// The view options.
    pub fn view(&self) -> &ViewOptions {
        &self.view
    }

    fn shortcuts(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        use egui::Key;
        let pressed = |k: Key| ctx.input(|i| i.key_pressed(k));
        if pressed(Key::Space) {
            self.pending
                .push(Intent::SetRunning(!self.sim.is_running()));
        }
        if pressed(Key::Period) && !self.sim.is_running() {
            self.pending.push(Intent::Step);
        }
        if pressed(Key::R) {
            self.pending.push(Intent::Reset);
        }
        if pressed(Key::C) {
            self.pending.push(Intent::Clear);
        }
        if pressed(Key::Delete)
            && let Some(i) = self.sim.selected()
        {
            self.pending.push(Intent::Remove(i));
        }
        if pressed(Key::OpenBracket) || pressed(Key::CloseBracket) {
            let rate = crate::sim::next_rate(self.sim.rate(), pressed(Key::CloseBracket));
            self.pending.push(Intent::SetRate(rate));
        }
        if pressed(Key::U) {
            self.view.unwrapped = !self.view.unwrapped;
        }
        if pressed(Key::D) {
            self.view.direction_field = !self.view.direction_field;
        }
        if pressed(Key::P) {
            self.view.presentation = !self.view.presentation;
        }
        if pressed(Key::F1) || pressed(Key::Questionmark) {
            self.ui_state.help_open = !self.ui_state.help_open;
        }
        if pressed(Key::Escape) {
            self.ui_state.help_open = false;
        }
        let digits = [
            Key::Num1,
            Key::Num2,
            Key::Num3,
            Key::Num4,
            Key::Num5,
            Key::Num6,
        ];
        for (key, preset) in digits.into_iter().zip(Preset::ALL) {
            if pressed(key) {
                params::apply_preset(preset, &mut self.pending);
            }
        }
    }
}

impl eframe::App for GyrorotorApp {
    fn logic(&mut self, ctx: &egui::Context, _frame: &mut eframe::Frame) {
        self.check_gpu_errors();
        self.shortcuts(ctx);
        for intent in self.pending.drain(..) {
            self.sim.apply(intent);
        }
        // Wall time of the frame; a long stall counts as at most 0.1 s.
        let dt = f64::from(ctx.input(|i| i.stable_dt)).clamp(0.0, 0.1);
        self.sim.advance(dt);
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
        let sim = &self.sim;
        let view = &mut self.view;
        let state = &mut self.ui_state;
        let intents = &mut self.pending;

        let notice = self
            .notice
            .clone()
            .or_else(|| sim.notice().map(str::to_owned));
        if let Some(text) = notice {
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
        let width = ui.available_width();
        egui::Panel::left("parameters")
            .frame(theme::panel_frame(ui.style()))
            .resizable(true)
            .default_size((0.21 * width).clamp(250.0, 340.0))
            .min_size(250.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    params::params_ui(ui, sim, &mut state.param_text, intents);
                    state.lambda_psi.ui(ui, sim, intents);
                });
            });
        egui::Panel::right("plots")
            .frame(theme::panel_frame(ui.style()))
            .resizable(true)
            .default_size((0.4 * width).clamp(340.0, 680.0))
            .min_size(320.0)
            .show(ui, |ui| {
                let phase_height = (ui.available_height() * 0.6).max(200.0);
                let width = ui.available_width();
                ui.allocate_ui(egui::vec2(width, phase_height), |ui| {
                    ui.label("Phase plane (φ, φ')");
                    let t = phase_plane::phase_plane_ui(ui, sim, view, state, &palette, intents);
                    state.phase_transform = Some(t);
                });
                ui.separator();
                ui.horizontal(|ui| {
                    ui.selectable_value(&mut state.lower_view, LowerView::Potential, "V(φ)");
                    ui.selectable_value(&mut state.lower_view, LowerView::PeriodEnergy, "T(E)")
                        .on_hover_text("The period of every orbit family against its energy");
                    ui.selectable_value(&mut state.lower_view, LowerView::Bifurcation, "φ*(p)")
                        .on_hover_text(
                            "The equilibria against one parameter: the bifurcation diagram",
                        );
                });
                match state.lower_view {
                    LowerView::Potential => {
                        state.period_energy.hidden();
                        state.bifurcation.hidden();
                        state.potential_rect = Some(potential::potential_ui(
                            ui, sim, view, state, &palette, intents,
                        ));
                    }
                    LowerView::PeriodEnergy => {
                        state.potential_rect = None;
                        state.bifurcation.hidden();
                        state.period_energy.ui(ui, sim, &palette, intents);
                    }
                    LowerView::Bifurcation => {
                        state.potential_rect = None;
                        state.period_energy.hidden();
                        state.bifurcation.ui(ui, sim, &palette, intents);
                    }
                }
            });
        egui::Panel::bottom("time")
            .frame(theme::panel_frame(ui.style()))
            .resizable(true)
            .default_size(250.0)
            .min_size(150.0)
            .show(ui, |ui| {
                let now_s = ui.input(|i| i.time);
                let link_control = controls::LinkControl {
                    available: self.link_base.is_some(),
                    just_copied: self.link_copied_at_s.is_some_and(|t| now_s - t < 2.0),
                };
                if controls::controls_ui(ui, sim, view, intents, link_control) {
                    copy_link = true;
                }
                ui.separator();
                state.time_series_rect =
                    Some(time_series::time_series_ui(ui, sim, view, state, &palette));
            });
        let gpu = self.scene_gpu;
        egui::CentralPanel::default()
            .frame(theme::central_frame(ui.style()))
            .show(ui, |ui| {
                crate::ui::scene_view::scene_ui(ui, sim, view, state, gpu);
            });
        help::help_ui(&ctx, &mut state.help_open);
        if copy_link && let Some(url) = self.link() {
            ctx.copy_text(url);
            self.link_copied_at_s = Some(ctx.input(|i| i.time));
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(2.1));
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        match serde_json::to_string(&self.settings()) {
            Ok(json) => storage.set_string(SETTINGS_KEY, json),
            Err(e) => self.notice = Some(format!("Could not save the settings: {e}")),
        }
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
        Box::new(move |cc| Ok(Box::new(GyrorotorApp::new(cc, start)))),
    )
}
