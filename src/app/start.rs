//! How the app starts: from settings, from a link, from the page's storage and address, from
//! eframe's creation context; the saved lecture restored; the fonts and the 3D scene's GPU
//! objects installed.

use eframe::egui;

use super::{
    AppNotice, GyrorotorApp, LECTURE_KEY, SETTINGS_KEY, Settings, Start, lecture, link,
    settings_from_storage, warnings,
};
use crate::scene::gpu_errors::ErrorLog;
use crate::sim::{Intent, Sim};
use crate::ui::scene_view::SceneGpu;
use crate::ui::theme;
use crate::ui::views::Views;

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
            pending: Vec::new(),
            script_target: None,
            view: settings.view,
            views: Views::default(),
            param_editors: crate::ui::params::ParamEditors::default(),
            notice,
            presenter: super::presenter::Presenter::default(),
            window: super::Window::default(),
            gpu: super::Gpu::default(),
            sharing: super::Sharing::default(),
            exports: super::export::Exports::default(),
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
        Self::from_storage_and_address(stored, query, "")
    }

    /// As [`Self::from_storage_and_query`], from an address' query string and its fragment
    /// (`#lecture=…`, [`link::join_address`]: the keys of both read as one list).
    ///
    /// A lecture (`lecture=`) opens at its first bookmark, whose state replaces the link's
    /// (with a warning naming what was ignored), or at `bookmark=N` (1-based): there the
    /// link's state, where it gives one, is the state the lecture was left at (the address
    /// the app writes while a lecture is given); without one, bookmark N's. `embed=1`
    /// shows the views alone ([`Self::set_embedded`]); `present=1` the presentation mode.
    pub fn from_storage_and_address(
        stored: Option<&str>,
        query: &str,
        fragment: &str,
    ) -> (Self, warnings::Warnings) {
        let address = link::join_address(query, fragment);
        let state_query = link::without_key(&address, "lecture");
        let (saved, notice) = settings_from_storage(stored);
        let (state, mut warnings) = link::parse_query(&state_query, &saved);
        let lecture = link::lecture_value(&address).map(|v| lecture::Lecture::from_link_value(&v));
        let bookmark = bookmark_index(&address, lecture.as_ref(), &mut warnings);
        let state_given = !link::state_pairs(&state_query).is_empty();
        match (&lecture, bookmark) {
            (Some(Err(why)), _) => warnings.push(format!("lecture ignored: {why}")),
            // The lecture opens at its first bookmark, whose state replaces the link's.
            (Some(Ok(l)), None) if !l.bookmarks.is_empty() => {
                warn_of_state_beside_lecture(&state_query, l, &mut warnings);
            }
            _ => {}
        }
        let mut app = Self::from_link(state, &warnings, notice);
        app.window.embed = link::address_flag(&address, "embed");
        if let Some(Ok(lecture)) = lecture {
            match bookmark {
                Some(i) => {
                    app.set_lecture(lecture, false);
                    if state_given {
                        app.resume_at_bookmark(i);
                    } else {
                        app.go_to_bookmark(i);
                    }
                }
                None => app.set_lecture(lecture, true),
            }
        }
        (app, warnings)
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

    /// Restores the saved lecture (its JSON file, as `save` stores it); one that cannot be
    /// read is left out and the notice line says why (the settings are kept).
    pub fn restore_lecture(&mut self, stored: Option<&str>) {
        let Some(text) = stored else { return };
        match lecture::Lecture::from_json(text) {
            Ok(lecture) => {
                if self.presenter.lecture.bookmarks.is_empty() {
                    self.presenter.lecture = lecture;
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

    /// Installs the fonts, and the 3D scene's GPU objects when eframe runs the wgpu renderer,
    /// with a handler that turns GPU errors into a notice (wgpu's default one panics).
    pub fn attach(&mut self, cc: &eframe::CreationContext<'_>) {
        cc.egui_ctx.set_fonts(theme::font_definitions());
        self.window.fonts_installed = true;
        if let Some(render_state) = cc.wgpu_render_state.as_ref() {
            self.gpu.errors = Some(ErrorLog::install(&render_state.device));
            crate::scene::egui_adapter::install(render_state);
            self.gpu.scene = SceneGpu::Ready;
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
        self.window.fonts_installed = true;
        crate::scene::egui_adapter::install(render_state);
        self.gpu.scene = SceneGpu::Ready;
    }
}

/// Warns of the state a link gives beside a lecture: the lecture's first bookmark replaces it.
fn warn_of_state_beside_lecture(
    query: &str,
    lecture: &lecture::Lecture,
    warnings: &mut warnings::Warnings,
) {
    let given = link::state_pairs(query);
    if given.is_empty() {
        return;
    }
    let pairs: Vec<String> = given
        .iter()
        .map(|(k, v)| format!("{k}={}", warnings::quote(v)))
        .collect();
    warnings.push(format!(
        "{} ignored: the lecture opens at its first bookmark (\"{}\"), which sets the whole state",
        pairs.join(", "),
        warnings::quote(&lecture.bookmarks[0].name)
    ));
}

/// The bookmark `bookmark=N` (1-based) names, as an index into the lecture; a value that
/// names none is ignored with a warning (the lecture then opens at its first).
fn bookmark_index(
    address: &str,
    lecture: Option<&Result<lecture::Lecture, String>>,
    warnings: &mut warnings::Warnings,
) -> Option<usize> {
    let text = link::address_value(address, "bookmark")?;
    let Some(Ok(lecture)) = lecture else {
        warnings.push(format!(
            "bookmark={} ignored: only with a lecture",
            warnings::quote(&text)
        ));
        return None;
    };
    let n = lecture.bookmarks.len();
    match text.trim().parse::<usize>() {
        Ok(k) if (1..=n).contains(&k) => Some(k - 1),
        _ => {
            warnings.push(format!(
                "bookmark={} ignored: allowed: 1 to {n} (the lecture's bookmarks)",
                warnings::quote(&text)
            ));
            None
        }
    }
}
