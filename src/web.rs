//! The WebAssembly front end: starts the same app on the page's canvas, restores the state
//! from the address (`?preset=…&e=…&ic=…`, a lecture in `#lecture=…` or `?lecture=…`) and
//! keeps the address in step with the state (the lecture in the fragment, which no server
//! receives),
//! exposes `window.gyrorotor` (`state()`, `layout()`, `set()`, `timing()`, `export()`; see the
//! README), saves exports as downloads and opens lecture files (picked or dropped), draws the
//! canvas at the device's pixels with the layout in CSS pixels ([`fit_canvas`]), keeps the
//! page's text description and `aria-live` region for screen readers ([`write_description`];
//! when: [`crate::app::describe`]), and replaces
//! the loading message with a readable one when the app cannot start or stops on a panic.

use std::cell::RefCell;
use std::rc::Rc;

use eframe::egui;
use wasm_bindgen::JsCast as _;
use wasm_bindgen::prelude::{Closure, JsValue};

use crate::app::export::{ExportedFile, FileStore, OpenOutcome, SaveOutcome};
use crate::app::script::{ScreenRects, ScriptState, SetCommand, SetTarget};
use crate::app::warnings::Warnings;
use crate::app::{GyrorotorApp, LECTURE_KEY, SETTINGS_KEY};
use crate::ui::export::ExportRequest;

use crate::frame_timing::FrameTimings;

/// Id of the canvas in `index.html`.
pub const CANVAS_ID: &str = "gyrorotor_canvas";
/// Id of the loading / error message element in `index.html`.
pub const STATUS_ID: &str = "gyrorotor_status";
/// Id of the text description of the views in `index.html` (visually hidden, read by screen
/// readers; one paragraph per section, [`crate::plots::describe`]).
pub const DESCRIPTION_ID: &str = "gyrorotor_description";
/// Id of the `aria-live="polite"` region in `index.html` that announces transitions.
pub const LIVE_ID: &str = "gyrorotor_live";
/// The address bar is rewritten at most this often while the state changes (browsers
/// throttle `history.replaceState`; a dragged slider changes the state every frame).
const ADDRESS_EVERY_S: f64 = 0.25;
/// Most warnings `state()` keeps (the newest).
const MAX_WARNINGS: usize = 50;
/// The canvas' attribute that caps its device pixels per CSS pixel where the browser draws
/// WebGL/WebGPU with the CPU (SwiftShader): a positive number (`index.html` gives 1).
pub const SOFTWARE_RATIO_ATTRIBUTE: &str = "data-software-max-pixel-ratio";
/// That cap where the attribute is absent or not a positive number: on a software rasterizer
/// the time of a frame grows with the pixels drawn (about 3–4× at devicePixelRatio 2, 7× at
/// 3, measured; README "High-density screens"), so there the picture is drawn at CSS pixels
/// and the browser scales it up; the layout is in CSS pixels either way.
const SOFTWARE_MAX_PIXELS_PER_CSS_PX: f32 = 1.0;

/// What the page's scripts see, updated every frame, and what they asked for.
#[derive(Default)]
struct Shared {
    /// The state at the last rendered frame (`None` before the first).
    state: Option<ScriptState>,
    /// The panels' rectangles at the last frame [egui points].
    layout: ScreenRects,
    /// CSS pixels per egui point: egui's zoom factor, as eframe maps the pointer (a point is
    /// `zoom_factor` CSS pixels once the canvas is drawn at `devicePixelRatio`,
    /// [`fit_canvas`]).
    css_px_per_point: f64,
    /// `set()` calls not yet applied, each with the warnings its call returned.
    commands: Vec<(SetCommand, Vec<String>)>,
    /// Warnings from the address and from `set()`.
    warnings: Vec<String>,
    /// To wake the app when a script calls `set()`.
    ctx: Option<egui::Context>,
    /// Where the frames' time went since the last `timing()`.
    timings: FrameTimings,
    /// `export()` calls not yet handed to the app, with their promise's resolve and reject.
    exports: Vec<(ExportRequest, js_sys::Function, js_sys::Function)>,
    /// Files the user opened (file picker) or dropped, read, not yet handed to the app.
    opened_files: Vec<(String, Result<Vec<u8>, String>)>,
}

type SharedRef = Rc<RefCell<Shared>>;

fn push_warnings(shared: &mut Shared, warnings: Vec<String>) {
    shared.warnings.extend(warnings);
    let excess = shared.warnings.len().saturating_sub(MAX_WARNINGS);
    shared.warnings.drain(..excess);
}

/// The app plus what only the page has: the address bar, the scripting interface.
struct WebApp {
    app: GyrorotorApp,
    shared: SharedRef,
    /// The page's canvas (eframe draws into it; [`fit_canvas`] sizes its backing store).
    canvas: web_sys::HtmlCanvasElement,
    /// Whether the browser draws with the CPU (the canvas' pixels are then capped,
    /// [`SOFTWARE_RATIO_ATTRIBUTE`]).
    software: bool,
    frames: u64,
    /// The address (`?query#fragment`) last written to the address bar, and when [egui
    /// time, s].
    written_query: Option<String>,
    /// Whether the page may rewrite its address (not in a sandboxed iframe).
    address_writable: bool,
    written_at_s: f64,
    /// When this frame's `logic` began [ms, `performance.now()`].
    frame_start_ms: Option<f64>,
    /// The scripts' exports under way: the app's number, the promise's resolve and reject.
    exports: Vec<(u64, js_sys::Function, js_sys::Function)>,
    /// What the page's description and live region say, and when they change.
    announcer: crate::app::describe::Announcer,
}

/// `performance.now()` [ms], where the page has it.
fn now_ms() -> Option<f64> {
    Some(web_sys::window()?.performance()?.now())
}

impl WebApp {
    /// Keeps the address bar in step with the state (`?query`) and the lecture being given
    /// (`#fragment`), without reloading or adding history. An embedded page's address is
    /// nobody's to read and stays as it was opened (with its `embed=1`); where the browser
    /// refuses the rewrite for good (a sandboxed iframe's opaque origin: `SecurityError`),
    /// it is not tried again.
    fn sync_address(&mut self, ctx: &egui::Context, query: &str, fragment: &str) {
        if self.app.embedded() || !self.address_writable {
            return;
        }
        let address = crate::app::address_url("", query, fragment);
        if self.written_query.as_deref() == Some(address.as_str()) {
            return;
        }
        let now_s = ctx.input(|i| i.time);
        let wait_s = ADDRESS_EVERY_S - (now_s - self.written_at_s);
        if wait_s > 0.0 {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(wait_s));
            return;
        }
        let Some(window) = web_sys::window() else {
            return;
        };
        let path = window.location().pathname().unwrap_or_default();
        let url = format!("{path}{address}");
        if let Ok(history) = window.history() {
            match history.replace_state_with_url(&JsValue::NULL, "", Some(&url)) {
                Ok(()) => {
                    self.written_query = Some(address);
                    self.written_at_s = now_s;
                }
                // For good: the document may not change its address.
                Err(e) if is_security_error(&e) => self.address_writable = false,
                // A browser's rate limit leaves the old address; the next change retries.
                Err(_) => {}
            }
        }
    }
}

/// Whether `e` is a `DOMException` named `SecurityError` (what a sandboxed iframe's opaque
/// origin gets from `history.replaceState` and `localStorage`).
fn is_security_error(e: &JsValue) -> bool {
    js_sys::Reflect::get(e, &"name".into())
        .ok()
        .and_then(|name| name.as_string())
        .is_some_and(|name| name == "SecurityError")
}

impl eframe::App for WebApp {
    /// Draws the canvas at the device's pixels and lays the app out in CSS pixels, whatever
    /// size eframe gave the canvas ([`fit_canvas`]).
    fn raw_input_hook(&mut self, ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        let cap = if self.software {
            software_cap(&self.canvas)
        } else {
            f32::INFINITY
        };
        let Some(pixels_per_css_px) = fit_canvas(&self.canvas, cap) else {
            return;
        };
        // As eframe does it (`canvas_size_in_points`), from the canvas as it now is: a point is
        // `zoom_factor` CSS pixels, which is how eframe maps the pointer and touches.
        let pixels_per_point = ctx.zoom_factor() * pixels_per_css_px;
        let size =
            egui::vec2(self.canvas.width() as f32, self.canvas.height() as f32) / pixels_per_point;
        raw_input.screen_rect = Some(egui::Rect::from_min_size(egui::Pos2::ZERO, size));
        raw_input
            .viewports
            .entry(egui::ViewportId::ROOT)
            .or_default()
            .native_pixels_per_point = Some(pixels_per_css_px);
    }

    fn logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.frame_start_ms = now_ms();
        let (commands, exports, files) = {
            let mut shared = self.shared.borrow_mut();
            (
                std::mem::take(&mut shared.commands),
                std::mem::take(&mut shared.exports),
                std::mem::take(&mut shared.opened_files),
            )
        };
        for (command, warnings) in &commands {
            // Refused at the call already, against the state it will meet; a refusal found
            // only now (the state moved on) reaches `state().warnings` and the notice line.
            let refused = self.app.apply_script(command, warnings);
            push_warnings(&mut self.shared.borrow_mut(), refused);
        }
        for (name, bytes) in files {
            match bytes {
                Ok(bytes) => {
                    self.app.open_file(&name, &bytes);
                }
                Err(why) => self.app.file_unreadable(&name, &why),
            }
        }
        for (request, resolve, reject) in exports {
            let id = self.app.export_for_script(request);
            self.exports.push((id, resolve, reject));
        }
        read_dropped_files(ctx, &self.shared);
        self.app.logic(ctx, frame);
        for (id, file) in self.app.take_script_exports() {
            let Some(at) = self.exports.iter().position(|(k, _, _)| *k == id) else {
                continue;
            };
            let (_, resolve, reject) = self.exports.swap_remove(at);
            let _ = match file {
                Ok(file) => resolve.call1(&JsValue::NULL, &JsValue::from(file.script_value())),
                Err(why) => reject.call1(&JsValue::NULL, &js_sys::Error::new(&why).into()),
            };
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        self.app.ui(ui, frame);
        self.frames += 1;
        if self.frames == 1 {
            set_status("");
        }
        let ctx = ui.ctx().clone();
        let state = {
            let shared = self.shared.borrow();
            ScriptState::of(&mut self.app, self.frames, &shared.warnings)
        };
        self.sync_address(&ctx, &state.link, &state.fragment);
        let update = self.announcer.update(self.app.sim(), ctx.input(|i| i.time));
        write_description(&update);
        if let Some(again_s) = update.again_in_s {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(again_s.max(0.0)));
        }
        let mut shared = self.shared.borrow_mut();
        shared.state = Some(state);
        shared.layout = self.app.layout();
        shared.css_px_per_point = f64::from(ctx.zoom_factor());
        if let (Some(start_ms), Some(end_ms)) = (self.frame_start_ms.take(), now_ms()) {
            let previous_cpu_ms = frame.info().cpu_usage.map(|s| 1e3 * f64::from(s));
            shared
                .timings
                .record(start_ms, end_ms - start_ms, previous_cpu_ms);
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        self.app.save(storage);
    }

    /// The panels' colour: on the web the panels leave their background to this clear
    /// ([`crate::ui::theme::panel_frame`]).
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }
}

/// Reads the files dropped on the page (the browser gives their contents asynchronously) and
/// hands them to the app through `shared` in a later frame.
fn read_dropped_files(ctx: &egui::Context, shared: &SharedRef) {
    for file in ctx.input(|i| i.raw.dropped_files.clone()) {
        let shared = Rc::clone(shared);
        wasm_bindgen_futures::spawn_local(async move {
            let name = file.path().file_name().map_or_else(
                || "the dropped file".to_owned(),
                |n| n.to_string_lossy().into_owned(),
            );
            let bytes = file.bytes_async().await;
            deliver_opened_file(&shared, name, bytes);
        });
    }
}

/// Hands an opened or dropped file to the app in the next frame.
fn deliver_opened_file(shared: &SharedRef, name: String, bytes: Result<Vec<u8>, String>) {
    let mut shared = shared.borrow_mut();
    shared.opened_files.push((name, bytes));
    if let Some(ctx) = &shared.ctx {
        ctx.request_repaint();
    }
}

/// The page's files: a download for each file saved, the browser's file picker to open a
/// lecture.
struct PageFiles {
    shared: SharedRef,
}

/// Starts a download of `file` under its name.
fn download(file: &ExportedFile) -> Result<(), JsValue> {
    let window = web_sys::window().ok_or_else(|| JsValue::from_str("no window"))?;
    let document = window
        .document()
        .ok_or_else(|| JsValue::from_str("no document"))?;
    let parts = js_sys::Array::new();
    parts.push(&js_sys::Uint8Array::from(file.bytes.as_slice()));
    let options = web_sys::BlobPropertyBag::new();
    options.set_type(file.mime);
    let blob = web_sys::Blob::new_with_u8_array_sequence_and_options(&parts, &options)?;
    let url = web_sys::Url::create_object_url_with_blob(&blob)?;
    let anchor: web_sys::HtmlAnchorElement = document.create_element("a")?.dyn_into()?;
    anchor.set_href(&url);
    anchor.set_download(&file.name);
    anchor.click();
    web_sys::Url::revoke_object_url(&url)?;
    Ok(())
}

impl FileStore for PageFiles {
    fn save(&mut self, file: &ExportedFile) -> SaveOutcome {
        match download(file) {
            Ok(()) => SaveOutcome::Saved("your downloads".to_owned()),
            Err(e) => SaveOutcome::Failed(format!(
                "the browser refused the download ({})",
                js_error_text(&e)
            )),
        }
    }

    fn open_lecture(&mut self) -> OpenOutcome {
        match pick_file(&self.shared) {
            Ok(()) => OpenOutcome::Later,
            Err(e) => OpenOutcome::Failed(format!(
                "the browser has no file picker here ({})",
                js_error_text(&e)
            )),
        }
    }
}

/// Opens the browser's file picker for a lecture file; the file chosen reaches the app
/// through `shared`.
fn pick_file(shared: &SharedRef) -> Result<(), JsValue> {
    let document = web_sys::window()
        .and_then(|w| w.document())
        .ok_or_else(|| JsValue::from_str("no document"))?;
    let input: web_sys::HtmlInputElement = document.create_element("input")?.dyn_into()?;
    input.set_type("file");
    input.set_accept(".json,application/json");
    let chosen = input.clone();
    let shared = Rc::clone(shared);
    let on_change = Closure::<dyn FnMut()>::new(move || {
        let Some(file) = chosen.files().and_then(|files| files.get(0)) else {
            return;
        };
        let shared = Rc::clone(&shared);
        wasm_bindgen_futures::spawn_local(async move {
            let name = file.name();
            let bytes = wasm_bindgen_futures::JsFuture::from(file.array_buffer())
                .await
                .map(|buffer| js_sys::Uint8Array::new(&buffer).to_vec())
                .map_err(|e| js_error_text(&e));
            deliver_opened_file(&shared, name, bytes);
        });
    });
    input.set_onchange(Some(on_change.as_ref().unchecked_ref()));
    // The input lives as long as the page may still fire its change.
    on_change.forget();
    input.click();
    Ok(())
}

/// Writes the description's paragraphs (made on the first write, one per section, with ids
/// `gyrorotor_description_<section>`) and the live region's announcement, where the update
/// has them; a page without the elements is left as it is.
fn write_description(update: &crate::app::describe::Update) {
    let Some(document) = web_sys::window().and_then(|w| w.document()) else {
        return;
    };
    if let (Some(paragraphs), Some(region)) = (
        &update.description,
        document.get_element_by_id(DESCRIPTION_ID),
    ) {
        for (name, text) in paragraphs {
            let id = format!("{DESCRIPTION_ID}_{name}");
            let paragraph = document.get_element_by_id(&id).or_else(|| {
                let p = document.create_element("p").ok()?;
                p.set_id(&id);
                region.append_child(&p).ok()?;
                Some(p)
            });
            if let Some(p) = paragraph
                && p.text_content().as_deref() != Some(text.as_str())
            {
                p.set_text_content(Some(text));
            }
        }
    }
    if let (Some(text), Some(live)) = (&update.announcement, document.get_element_by_id(LIVE_ID)) {
        live.set_text_content(Some(text));
    }
}

fn status_element() -> Option<web_sys::Element> {
    web_sys::window()?.document()?.get_element_by_id(STATUS_ID)
}

/// Shows `text` over the canvas (the loading message, or why the app stopped); empty hides it.
fn set_status(text: &str) {
    if let Some(el) = status_element() {
        el.set_text_content(Some(text));
        if text.is_empty() {
            let _ = el.set_attribute("hidden", "");
        } else {
            let _ = el.remove_attribute("hidden");
        }
    }
}

/// Shows a failure: a message over the canvas, marked as an error for the page's style.
fn show_failure(text: &str) {
    set_status(text);
    if let Some(el) = status_element() {
        let _ = el.set_attribute("data-error", "");
    }
}

fn js_error_text(e: &JsValue) -> String {
    if let Some(s) = e.as_string() {
        return s;
    }
    if let Some(err) = e.dyn_ref::<js_sys::Error>() {
        return String::from(err.message());
    }
    format!("{e:?}")
}

/// Reports any later panic on the page (after the previous hook, eframe's, has logged it):
/// the canvas would otherwise freeze with no explanation.
fn install_panic_overlay() {
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        previous(info);
        show_failure(&format!(
            "gyrorotor stopped after an internal error ({info}). Reload the page to start again; \
             the browser console has the details."
        ));
    }));
}

fn json_to_js(json: &str) -> JsValue {
    js_sys::JSON::parse(json).unwrap_or(JsValue::NULL)
}

/// Defines `window.gyrorotor` with `state()`, `layout()`, `set(partial_state)` and `timing()`
/// (the means of [`crate::frame_timing::TimingSummary`] since the previous call).
fn install_api(window: &web_sys::Window, shared: &SharedRef) -> Result<(), JsValue> {
    let api = js_sys::Object::new();

    let s = Rc::clone(shared);
    let state = Closure::<dyn Fn() -> JsValue>::new(move || {
        let shared = s.borrow();
        shared
            .state
            .as_ref()
            .and_then(|st| serde_json::to_string(st).ok())
            .map_or(JsValue::NULL, |json| json_to_js(&json))
    });
    js_sys::Reflect::set(&api, &"state".into(), &state.into_js_value())?;

    let s = Rc::clone(shared);
    let layout = Closure::<dyn Fn() -> JsValue>::new(move || {
        let shared = s.borrow();
        let (dx, dy) = canvas_page_offset().unwrap_or((0.0, 0.0));
        let page = shared.layout.to_page(shared.css_px_per_point, dx, dy);
        serde_json::to_string(&page).map_or(JsValue::NULL, |json| json_to_js(&json))
    });
    js_sys::Reflect::set(&api, &"layout".into(), &layout.into_js_value())?;

    let s = Rc::clone(shared);
    let set = Closure::<dyn Fn(JsValue) -> JsValue>::new(move |partial: JsValue| {
        let text = js_sys::JSON::stringify(&partial)
            .ok()
            .and_then(|t| t.as_string());
        let value = text
            .as_deref()
            .and_then(|t| serde_json::from_str::<serde_json::Value>(t).ok())
            .unwrap_or(serde_json::Value::Null);
        let (mut command, mut warnings) = SetCommand::parse(&value);
        let mut shared = s.borrow_mut();
        // What cannot apply to the state this call will meet (the last frame's, after the
        // calls queued before it) is refused now, so that the call's result says so.
        let target = shared.commands.iter().fold(
            shared.state.as_ref().map(SetTarget::of_state),
            |target, (earlier, _)| {
                target.map(|t| earlier.clone().refuse_for(&t, &mut Warnings::new()))
            },
        );
        if let Some(target) = target {
            command.refuse_for(&target, &mut warnings);
        }
        let lines = warnings.lines();
        shared.commands.push((command, lines.clone()));
        push_warnings(&mut shared, lines.clone());
        if let Some(ctx) = &shared.ctx {
            ctx.request_repaint();
        }
        serde_json::to_string(&lines).map_or(JsValue::NULL, |json| json_to_js(&json))
    });
    js_sys::Reflect::set(&api, &"set".into(), &set.into_js_value())?;

    let s = Rc::clone(shared);
    let timing = Closure::<dyn Fn() -> JsValue>::new(move || {
        let summary = s.borrow_mut().timings.take_summary();
        serde_json::to_string(&summary).map_or(JsValue::NULL, |json| json_to_js(&json))
    });
    js_sys::Reflect::set(&api, &"timing".into(), &timing.into_js_value())?;

    let s = Rc::clone(shared);
    let export = Closure::<dyn Fn(JsValue, JsValue, JsValue) -> js_sys::Promise>::new(
        move |view: JsValue, format: JsValue, options: JsValue| {
            let options = js_sys::JSON::stringify(&options)
                .ok()
                .and_then(|t| t.as_string())
                .and_then(|t| serde_json::from_str::<serde_json::Value>(&t).ok())
                .unwrap_or(serde_json::Value::Null);
            let request = ExportRequest::parse(
                &view.as_string().unwrap_or_default(),
                &format.as_string().unwrap_or_default(),
                &options,
            );
            let request = match request {
                Ok(request) => request,
                Err(why) => {
                    return js_sys::Promise::reject(
                        &js_sys::Error::new(&format!("export: {why}")).into(),
                    );
                }
            };
            let s = Rc::clone(&s);
            js_sys::Promise::new(&mut |resolve, reject| {
                let mut shared = s.borrow_mut();
                shared.exports.push((request, resolve, reject));
                if let Some(ctx) = &shared.ctx {
                    ctx.request_repaint();
                }
            })
        },
    );
    js_sys::Reflect::set(&api, &"export".into(), &export.into_js_value())?;

    js_sys::Reflect::set(window, &"gyrorotor".into(), &api)?;
    Ok(())
}

/// The canvas' top-left corner in page coordinates (CSS pixels).
fn canvas_page_offset() -> Option<(f64, f64)> {
    let window = web_sys::window()?;
    let canvas = window.document()?.get_element_by_id(CANVAS_ID)?;
    let rect = canvas.get_bounding_client_rect();
    Some((
        rect.left() + window.scroll_x().unwrap_or(0.0),
        rect.top() + window.scroll_y().unwrap_or(0.0),
    ))
}

/// eframe's web options, chosen for a software rasterizer (SwiftShader, a weak laptop), where
/// every fragment costs CPU time: no dithering in egui's shader (it adds per-pixel noise
/// against banding in gradients, which the app does not draw: its flat colours come out the
/// same, to within one 8-bit level).
fn web_options() -> eframe::WebOptions {
    eframe::WebOptions {
        dithering: false,
        ..eframe::WebOptions::default()
    }
}

/// Sizes the canvas' backing store to its CSS size times the page's `devicePixelRatio` (at
/// most `max_pixels_per_css_px`), and returns the device pixels per CSS pixel it is drawn at;
/// `None` where the page has no size or ratio to go by (eframe's sizing then stays).
///
/// eframe 0.37 sizes the canvas from the `ResizeObserver`'s `devicePixelContentBoxSize` but
/// takes its pixels per point from `devicePixelRatio`. Where the two disagree — Chromium's
/// device emulation (DevTools' device mode, CDP's `Emulation.setDeviceMetricsOverride`, which
/// Playwright's `deviceScaleFactor` uses) reports that box in CSS pixels while
/// `devicePixelRatio` is 2 or 3 (microsoft/playwright#18591; with a real scale factor the box
/// is in device pixels) — the canvas kept its CSS size in pixels, egui laid the app
/// out in a window of 1/devicePixelRatio the size and drew it that many times too large, and
/// the pointer (CSS pixels / zoom factor) landed at 1/devicePixelRatio of what was drawn.
/// Where eframe's size is the product to within the browser's pixel snapping, it stays.
fn fit_canvas(canvas: &web_sys::HtmlCanvasElement, max_pixels_per_css_px: f32) -> Option<f32> {
    let ratio = web_sys::window()?.device_pixel_ratio() as f32;
    if !(ratio.is_finite() && ratio > 0.0) {
        return None;
    }
    let scale = ratio.min(max_pixels_per_css_px);
    // The canvas has no border or padding (web/style.css): its box is its content box.
    let rect = canvas.get_bounding_client_rect();
    let css = [rect.width() as f32, rect.height() as f32];
    if !css.iter().all(|&c| c.is_finite() && c > 0.0) {
        return None;
    }
    let wanted = css.map(|c| (c * scale).round() as u32);
    let have = [canvas.width(), canvas.height()];
    // Snapping to device pixels may differ from the rounded product by a pixel or so.
    let snapping = scale.ceil() as u32 + 1;
    if have
        .iter()
        .zip(wanted)
        .any(|(&h, w)| h.abs_diff(w) > snapping)
    {
        canvas.set_width(wanted[0]);
        canvas.set_height(wanted[1]);
    }
    Some(scale)
}

/// The device pixels per CSS pixel a software rasterizer draws the canvas at, at most: the
/// canvas' [`SOFTWARE_RATIO_ATTRIBUTE`] (read each frame: a page or a test may change it),
/// else [`SOFTWARE_MAX_PIXELS_PER_CSS_PX`].
fn software_cap(canvas: &web_sys::HtmlCanvasElement) -> f32 {
    canvas
        .get_attribute(SOFTWARE_RATIO_ATTRIBUTE)
        .and_then(|text| text.trim().parse::<f32>().ok())
        .filter(|cap| cap.is_finite() && *cap > 0.0)
        .unwrap_or(SOFTWARE_MAX_PIXELS_PER_CSS_PX)
}

/// Starts the app on the page's canvas (called by the wasm binary's `main`).
pub fn start() {
    wasm_bindgen_futures::spawn_local(async {
        let Some(window) = web_sys::window() else {
            return;
        };
        let Some(canvas) = window
            .document()
            .and_then(|d| d.get_element_by_id(CANVAS_ID))
            .and_then(|e| e.dyn_into::<web_sys::HtmlCanvasElement>().ok())
        else {
            show_failure("gyrorotor could not start: the page has no canvas.");
            return;
        };
        let location = window.location();
        let query = location.search().unwrap_or_default();
        let fragment = location.hash().unwrap_or_default();
        // From the whole address, not `origin` + `pathname`: a sandboxed iframe's origin is
        // opaque ("null"), its address is still where it was loaded from.
        let href = location.href().unwrap_or_default();
        let base = href.split(['?', '#']).next().unwrap_or_default().to_owned();
        let shared: SharedRef = Rc::default();
        if let Err(e) = install_api(&window, &shared) {
            show_failure(&format!(
                "gyrorotor could not define window.gyrorotor: {}",
                js_error_text(&e)
            ));
            return;
        }

        // eframe installs its own panic hook here; ours goes after it and calls it first.
        let runner = eframe::WebRunner::new();
        install_panic_overlay();
        let app_shared = Rc::clone(&shared);
        let app_canvas = canvas.clone();
        let result = runner
            .start(
                canvas,
                web_options(),
                Box::new(move |cc| {
                    let stored = cc.storage.and_then(|s| s.get_string(SETTINGS_KEY));
                    let (mut app, warnings) = GyrorotorApp::from_storage_and_address(
                        stored.as_deref(),
                        &query,
                        &fragment,
                    );
                    let lecture = cc.storage.and_then(|s| s.get_string(LECTURE_KEY));
                    app.restore_lecture(lecture.as_deref());
                    app.attach(cc);
                    let software = cc.wgpu_render_state.as_ref().is_some_and(|rs| {
                        rs.adapter.get_info().device_type == eframe::wgpu::DeviceType::Cpu
                    });
                    app.set_link_base(base);
                    app.set_file_store(Box::new(PageFiles {
                        shared: Rc::clone(&app_shared),
                    }));
                    {
                        let mut shared = app_shared.borrow_mut();
                        push_warnings(&mut shared, warnings.lines());
                        shared.ctx = Some(cc.egui_ctx.clone());
                    }
                    Ok(Box::new(WebApp {
                        app,
                        shared: app_shared,
                        canvas: app_canvas,
                        software,
                        frames: 0,
                        written_query: None,
                        address_writable: true,
                        written_at_s: f64::NEG_INFINITY,
                        frame_start_ms: None,
                        exports: Vec::new(),
                        announcer: crate::app::describe::Announcer::default(),
                    }))
                }),
            )
            .await;
        if let Err(e) = result {
            show_failure(&format!(
                "gyrorotor could not start: it needs WebGL2 or WebGPU, and this browser offered \
                 neither ({}). Try a current Firefox, Chrome, Edge or Safari with hardware \
                 acceleration on.",
                js_error_text(&e)
            ));
        }
    });
}
