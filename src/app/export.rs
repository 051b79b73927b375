//! The app's exports: the files the Export menu, a view's export button and the page's
//! `window.gyrorotor.export()` ask for, made from the live state (the simulation as it
//! stands, the view options, each view's zoom), and saved where the front end puts files.
//!
//! - PNG: the window or one view, laid out at its size on screen and drawn `scale` times
//!   finer offscreen ([`super::offscreen`], the path of `gyrorotor snapshot`), on the window's
//!   own graphics device, read back over the next frames (never blocking one).
//! - SVG and CSV: [`crate::figure`], the code of `gyrorotor figure`.
//! - JSON: the lecture file.

use base64::Engine as _;
use eframe::egui;

use super::GyrorotorApp;
use super::offscreen::{self, Gpu};
use crate::figure::{self, DataKind, FigureOptions, MAX_SIZE_PX, MIN_SIZE_PX};
use crate::scene::renderer::Readback;
use crate::sim::Intent;
use crate::ui::export::{ExportFormat, ExportRequest, ExportTarget};
use crate::ui::layout::{Layout, ViewKind};

/// A view's figure size where it is not shown [points].
const DEFAULT_VIEW_SIZE_PT: [u32; 2] = [800, 600];

/// A file made by an export.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExportedFile {
    /// Its default name (`gyrorotor-figure-eight-phase.svg`).
    pub name: String,
    /// Its media type (`image/png`, `image/svg+xml`, `text/csv`, `application/json`).
    pub mime: &'static str,
    /// Its contents.
    pub bytes: Vec<u8>,
}

impl ExportedFile {
    /// Whether it is text (SVG, CSV, JSON) rather than an image.
    pub fn is_text(&self) -> bool {
        self.mime != "image/png"
    }

    /// What a script gets: the text of a text file, the base64 of a PNG.
    pub fn script_value(&self) -> String {
        if self.is_text() {
            String::from_utf8_lossy(&self.bytes).into_owned()
        } else {
            base64::engine::general_purpose::STANDARD.encode(&self.bytes)
        }
    }

    /// Its size for a notice ("12.3 kB").
    pub fn size_text(&self) -> String {
        let n = self.bytes.len();
        if n < 1000 {
            format!("{n} bytes")
        } else if n < 1_000_000 {
            format!("{:.1} kB", n as f64 / 1e3)
        } else {
            format!("{:.2} MB", n as f64 / 1e6)
        }
    }
}

/// What became of a file the user asked to save.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SaveOutcome {
    /// Written; where (a path, or "your downloads").
    Saved(String),
    /// The user cancelled the dialog: nothing written.
    Cancelled,
    /// It could not be written, and why (nothing was changed).
    Failed(String),
}

/// What became of asking the user for a file to open.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum OpenOutcome {
    /// This file (its name and contents).
    Opened(String, Vec<u8>),
    /// The front end delivers it later (the page's file picker), through
    /// [`GyrorotorApp::open_file`].
    Later,
    /// The user cancelled.
    Cancelled,
    /// It could not be read, and why.
    Failed(String),
}

/// Where the front end puts the files the user saves and finds the ones they open: a save
/// dialog natively, a download on the web, a directory in tests.
pub trait FileStore {
    /// Saves `file` where the user says.
    fn save(&mut self, file: &ExportedFile) -> SaveOutcome;
    /// Asks the user for a lecture file to open.
    fn open_lecture(&mut self) -> OpenOutcome;
}

/// Saves every file into one directory under its default name, through a temporary file and
/// a rename (nothing lost on failure); opens nothing (tests, scripts).
#[cfg(not(target_arch = "wasm32"))]
#[derive(Clone, Debug)]
pub struct DirectoryStore(pub std::path::PathBuf);

#[cfg(not(target_arch = "wasm32"))]
fn write_atomically(path: &std::path::Path, bytes: &[u8]) -> SaveOutcome {
    use std::io::Write as _;
    let result = crate::atomic_file::AtomicFile::create(path)
        .and_then(|mut f| f.write_all(bytes).and_then(|()| f.commit()));
    match result {
        Ok(()) => SaveOutcome::Saved(path.display().to_string()),
        Err(e) => SaveOutcome::Failed(format!("cannot write {} ({e})", path.display())),
    }
}

#[cfg(not(target_arch = "wasm32"))]
impl FileStore for DirectoryStore {
    fn save(&mut self, file: &ExportedFile) -> SaveOutcome {
        write_atomically(&self.0.join(&file.name), &file.bytes)
    }

    fn open_lecture(&mut self) -> OpenOutcome {
        OpenOutcome::Failed("this window cannot open files".to_owned())
    }
}

/// The native save and open dialogs (the desktop's file chooser, through its portal).
/// Where no desktop session bus runs (so no portal, and no dialog could open), files are
/// saved in the working directory and the notice says so.
#[cfg(not(target_arch = "wasm32"))]
#[derive(Clone, Copy, Debug, Default)]
pub struct DialogStore;

/// Whether a desktop session bus is there for the file chooser portal.
#[cfg(not(target_arch = "wasm32"))]
fn has_session_bus() -> bool {
    std::env::var_os("DBUS_SESSION_BUS_ADDRESS").is_some_and(|a| !a.is_empty())
}

#[cfg(not(target_arch = "wasm32"))]
impl FileStore for DialogStore {
    fn save(&mut self, file: &ExportedFile) -> SaveOutcome {
        if !has_session_bus() {
            let dir = std::env::current_dir().unwrap_or_else(|_| std::path::PathBuf::from("."));
            return match write_atomically(&dir.join(&file.name), &file.bytes) {
                SaveOutcome::Saved(place) => SaveOutcome::Saved(format!(
                    "{place} (no file dialog here: no desktop session bus)"
                )),
                other => other,
            };
        }
        let extension = file.name.rsplit('.').next().unwrap_or("");
        let chosen = rfd::FileDialog::new()
            .set_title("Save")
            .set_file_name(&file.name)
            .add_filter(extension.to_uppercase(), &[extension])
            .save_file();
        match chosen {
            Some(path) => write_atomically(&path, &file.bytes),
            None => SaveOutcome::Cancelled,
        }
    }

    fn open_lecture(&mut self) -> OpenOutcome {
        if !has_session_bus() {
            return OpenOutcome::Failed(
                "no file dialog here (no desktop session bus): drop the file onto the window"
                    .to_owned(),
            );
        }
        let chosen = rfd::FileDialog::new()
            .set_title("Open a lecture")
            .add_filter("gyrorotor lecture", &["json"])
            .pick_file();
        let Some(path) = chosen else {
            return OpenOutcome::Cancelled;
        };
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        match read_limited(&path) {
            Ok(bytes) => OpenOutcome::Opened(name, bytes),
            Err(e) => OpenOutcome::Failed(format!("cannot read {} ({e})", path.display())),
        }
    }
}

/// A file's contents, refused beyond the largest lecture read (a wrong file dropped by
/// mistake is not read whole).
#[cfg(not(target_arch = "wasm32"))]
pub fn read_limited(path: &std::path::Path) -> std::io::Result<Vec<u8>> {
    use std::io::Read as _;
    let limit = super::lecture::MAX_LECTURE_BYTES as u64;
    let mut bytes = Vec::new();
    std::fs::File::open(path)?
        .take(limit + 1)
        .read_to_end(&mut bytes)?;
    Ok(bytes)
}

/// Who asked for an export.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Sink {
    /// The user (a menu): the file is saved through the [`FileStore`].
    User,
    /// A script: the file is handed back under this number.
    Script(u64),
}

/// A PNG being read back from the GPU.
struct PngJob {
    sink: Sink,
    name: String,
    gpu: Gpu,
    readback: Readback,
    size_px: [u32; 2],
}

/// The exports asked for and under way, and where files go.
#[derive(Default)]
pub struct Exports {
    queued: Vec<(ExportRequest, Sink)>,
    jobs: Vec<PngJob>,
    finished: Vec<(u64, Result<ExportedFile, String>)>,
    next_script_id: u64,
    store: Option<Box<dyn FileStore>>,
    open_lecture_asked: bool,
}

impl std::fmt::Debug for Exports {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Exports")
            .field("queued", &self.queued)
            .field("jobs", &self.jobs.len())
            .field("finished", &self.finished.len())
            .field("store", &self.store.is_some())
            .finish()
    }
}

impl Exports {
    /// Queues what the user asked for (made in the next `logic`).
    pub fn ask(&mut self, request: ExportRequest) {
        self.queued.push((request, Sink::User));
    }

    /// Queues what a script asked for; returns the number its file will come back under.
    pub fn ask_for_script(&mut self, request: ExportRequest) -> u64 {
        let id = self.next_script_id;
        self.next_script_id += 1;
        self.queued.push((request, Sink::Script(id)));
        id
    }

    /// Sets where the user's files go.
    pub fn set_store(&mut self, store: Box<dyn FileStore>) {
        self.store = Some(store);
    }

    /// Asks for the lecture file picker (in the next `logic`).
    pub fn ask_open_lecture(&mut self) {
        self.open_lecture_asked = true;
    }

    /// The scripts' files made since the last call, by number.
    pub fn take_finished(&mut self) -> Vec<(u64, Result<ExportedFile, String>)> {
        std::mem::take(&mut self.finished)
    }

    /// Whether exports are queued or under way.
    pub fn busy(&self) -> bool {
        !(self.queued.is_empty() && self.jobs.is_empty())
    }
}

/// A name's part for the lecture's title: lower case letters, digits and dashes.
fn slug(title: &str) -> String {
    let mut out = String::new();
    for c in title.chars() {
        if c.is_alphanumeric() {
            out.extend(c.to_lowercase());
        } else if !out.ends_with('-') && !out.is_empty() {
            out.push('-');
        }
        if out.len() >= 40 {
            break;
        }
    }
    let out = out.trim_end_matches('-').to_owned();
    if out.is_empty() {
        "lecture".to_owned()
    } else {
        out
    }
}

/// The stem of the target's file names (`phase`, `app`, `atlas`, …).
fn stem(target: ExportTarget) -> &'static str {
    match target.figure_view() {
        Some(view) => view.file_stem(),
        None => match target {
            ExportTarget::Window => "app",
            ExportTarget::Lecture => "lecture",
            ExportTarget::View(ViewKind::Scene) => "scene",
            ExportTarget::View(ViewKind::Atlas) => "atlas",
            ExportTarget::View(ViewKind::LambdaPsi) => "lambda-psi",
            ExportTarget::View(_) => "bookmarks",
        },
    }
}

/// A size in points as whole points within the figures' range.
fn figure_size(size: egui::Vec2) -> [u32; 2] {
    let side = |x: f32| (x.round().max(0.0) as u32).clamp(MIN_SIZE_PX, MAX_SIZE_PX);
    [side(size.x), side(size.y)]
}

impl GyrorotorApp {
    /// Where the user's files go (a save dialog natively, a download on the web).
    pub fn set_file_store(&mut self, store: Box<dyn FileStore>) {
        self.exports.set_store(store);
    }

    /// Queues an export the user asked for (saved through the file store).
    pub fn export(&mut self, request: ExportRequest) {
        self.exports.ask(request);
    }

    /// Queues an export for a script; its file comes back from [`Self::take_script_exports`]
    /// under the number returned.
    pub fn export_for_script(&mut self, request: ExportRequest) -> u64 {
        self.exports.ask_for_script(request)
    }

    /// The scripts' files made since the last call.
    pub fn take_script_exports(&mut self) -> Vec<(u64, Result<ExportedFile, String>)> {
        self.exports.take_finished()
    }

    /// Whether exports are queued or under way (a PNG read back over frames).
    pub fn exports_busy(&self) -> bool {
        self.exports.busy()
    }

    /// Opens a file the user gave the app (dropped on the window, or from the page's file
    /// picker): a lecture file replaces the bookmarks; anything else is refused, and a file
    /// that cannot be read says why and changes nothing. Returns whether it was opened.
    pub fn open_file(&mut self, name: &str, bytes: &[u8]) -> bool {
        let result = std::str::from_utf8(bytes)
            .map_err(|_| "not a lecture file (not text)".to_owned())
            .and_then(super::lecture::Lecture::from_json);
        match result {
            Ok(lecture) => {
                let n = lecture.bookmarks.len();
                let title = if lecture.title.is_empty() {
                    String::new()
                } else {
                    format!(" \u{201c}{}\u{201d}", lecture.title)
                };
                self.set_lecture(lecture, false);
                self.post_notice(format!(
                    "Opened the lecture{title} from {name}: {n} bookmarks (PageDown steps through them)."
                ));
                true
            }
            Err(why) => {
                self.post_notice(format!(
                    "Could not open {name}: {why}. Nothing was changed."
                ));
                false
            }
        }
    }

    /// Says that a file the user gave could not be read (nothing changes).
    pub fn file_unreadable(&mut self, name: &str, why: &str) {
        self.post_notice(format!(
            "Could not read {name} ({why}). Nothing was changed."
        ));
    }

    /// A size for `target`: the window's, or the view's on screen (a default where not shown).
    fn export_size_pt(&self, target: ExportTarget) -> [u32; 2] {
        match target {
            ExportTarget::View(kind) => self
                .views
                .shown()
                .iter()
                .find(|(k, _)| *k == kind)
                .map_or(DEFAULT_VIEW_SIZE_PT, |(_, rect)| figure_size(rect.size())),
            ExportTarget::Window | ExportTarget::Lecture => figure_size(self.window.screen_size_pt),
        }
    }

    /// The app as a picture of `target` shows it: this state (the simulation as it stands,
    /// paused; the views' zoom and computed results), with or without the window's chrome.
    fn picture_app(&self, target: ExportTarget) -> GyrorotorApp {
        let mut settings = self.settings();
        if let ExportTarget::View(kind) = target {
            settings.view.layout = Layout::view(kind);
        }
        let mut app = GyrorotorApp::from_settings(settings, None);
        app.sim = self.sim.clone();
        app.sim.apply(Intent::SetRunning(false));
        app.views.states = self.views.states.for_another_context();
        app.param_editors = self.param_editors.clone();
        app.presenter.lecture = self.presenter.lecture.clone();
        app.presenter.bookmark = self.presenter.bookmark;
        app.window.chrome = target == ExportTarget::Window;
        if app.window.chrome {
            app.notice = self.notice.clone();
        }
        app
    }

    /// The text files (SVG, CSV, JSON) of a request.
    fn text_file(&self, request: ExportRequest) -> Result<ExportedFile, String> {
        let params = self.sim.params();
        let target = request.target;
        let (stem, text) = match request.format {
            ExportFormat::LectureJson => {
                let name = format!(
                    "gyrorotor-lecture-{}.json",
                    slug(&self.presenter.lecture.title)
                );
                return Ok(ExportedFile {
                    name,
                    mime: request.format.mime(),
                    bytes: self.presenter.lecture.to_json().into_bytes(),
                });
            }
            ExportFormat::Svg => {
                let [width_px, height_px] = self.export_size_pt(target);
                let options = FigureOptions {
                    width_px,
                    height_px,
                    overlay: self.view.potential.overlay,
                    bifurcation_field: self.views.states.bifurcation.field,
                    trail_s: Some(self.view.phase_plane.trail_s),
                    time_window_s: Some(self.view.time_series.time_window_s),
                    show_dphi: self.view.time_series.show_dphi,
                    show_contours: self.view.phase_plane.contours,
                    theme: self.view.theme,
                };
                let svg = if target == ExportTarget::View(ViewKind::Poincare) {
                    let section = &self.views.states.poincare;
                    let job = section.section_for_export(&self.sim)?;
                    figure::section_svg(&self.sim, &job, section.added().len(), &options)
                } else {
                    let view = target
                        .figure_view()
                        .ok_or_else(|| format!("{} has no vector figure", target.name()))?;
                    figure::svg(view, &self.sim, &options)
                }
                .map_err(|e| format!("cannot make the figure: {e}"))?;
                (stem(target).to_owned(), svg.svg)
            }
            ExportFormat::Csv {
                data: DataKind::Trajectories,
                selected_only,
            } => {
                let only = if selected_only {
                    Some(
                        self.sim
                            .selected()
                            .ok_or_else(|| "no trajectory is selected".to_owned())?,
                    )
                } else {
                    None
                };
                let stem = match only {
                    Some(i) => format!("trajectory-{i}"),
                    None => DataKind::Trajectories.name().to_owned(),
                };
                (stem, figure::trajectories_csv(&self.sim, only))
            }
            ExportFormat::Csv {
                data: DataKind::Equilibria,
                ..
            } => (
                DataKind::Equilibria.name().to_owned(),
                figure::shown_equilibria_csv(&self.sim),
            ),
            ExportFormat::Csv {
                data: DataKind::Section,
                ..
            } => {
                let job = self.views.states.poincare.section_for_export(&self.sim)?;
                (
                    DataKind::Section.name().to_owned(),
                    figure::section_csv(&job),
                )
            }
            ExportFormat::Png { .. } => return Err("a PNG is not text".to_owned()),
        };
        Ok(ExportedFile {
            name: figure::default_file_name(params, &stem, request.format.extension()),
            mime: request.format.mime(),
            bytes: text.into_bytes(),
        })
    }

    /// Starts drawing the PNG of a request on `gpu`.
    fn start_png(
        &self,
        request: ExportRequest,
        scale: u32,
        gpu: Gpu,
        sink: Sink,
    ) -> Result<PngJob, String> {
        let target = request.target;
        let size_pt = self.export_size_pt(target);
        let texture = offscreen::draw(&gpu, self.picture_app(target), size_pt, scale)?;
        let size_px = [size_pt[0] * scale, size_pt[1] * scale];
        let readback = Readback::start(&gpu.device, &gpu.queue, &texture, size_px);
        let stem = match scale {
            1 => stem(target).to_owned(),
            k => format!("{}@{k}x", stem(target)),
        };
        Ok(PngJob {
            sink,
            name: figure::default_file_name(self.sim.params(), &stem, "png"),
            gpu,
            readback,
            size_px,
        })
    }

    /// Hands a finished file to whoever asked.
    fn deliver(&mut self, sink: Sink, file: Result<ExportedFile, String>) {
        match sink {
            Sink::Script(id) => self.exports.finished.push((id, file)),
            Sink::User => {
                let file = match file {
                    Ok(file) => file,
                    Err(why) => {
                        self.post_notice(format!("Could not export: {why}."));
                        return;
                    }
                };
                let outcome = match self.exports.store.as_mut() {
                    Some(store) => store.save(&file),
                    None => SaveOutcome::Failed("this window cannot save files".to_owned()),
                };
                self.post_notice(match outcome {
                    SaveOutcome::Saved(place) => {
                        format!("Saved {} ({}) to {place}.", file.name, file.size_text())
                    }
                    SaveOutcome::Cancelled => {
                        format!("Export of {} cancelled: nothing was written.", file.name)
                    }
                    SaveOutcome::Failed(why) => {
                        format!("Could not save {}: {why}. Nothing was written.", file.name)
                    }
                });
            }
        }
    }

    /// Makes the queued exports, finishes the PNGs the GPU has read back, and opens the files
    /// dropped on the window. Called by `logic` with the window's renderer, where it has one.
    pub(super) fn run_exports(&mut self, ctx: &egui::Context, frame: &eframe::Frame) {
        self.open_dropped_files(ctx);
        if std::mem::take(&mut self.exports.open_lecture_asked) {
            let outcome = match self.exports.store.as_mut() {
                Some(store) => store.open_lecture(),
                None => OpenOutcome::Failed("this window cannot open files".to_owned()),
            };
            match outcome {
                OpenOutcome::Opened(name, bytes) => {
                    self.open_file(&name, &bytes);
                }
                OpenOutcome::Later | OpenOutcome::Cancelled => {}
                OpenOutcome::Failed(why) => {
                    self.post_notice(format!("Could not open a lecture: {why}."));
                }
            }
        }
        for (request, sink) in std::mem::take(&mut self.exports.queued) {
            match request.format {
                ExportFormat::Png { scale } => {
                    let gpu = match frame.wgpu_render_state() {
                        Some(state) => Ok(Gpu::of(state)),
                        #[cfg(not(target_arch = "wasm32"))]
                        None => Gpu::headless(),
                        #[cfg(target_arch = "wasm32")]
                        None => Err("no graphics device to draw a PNG on".to_owned()),
                    };
                    match gpu.and_then(|gpu| self.start_png(request, scale, gpu, sink)) {
                        Ok(job) => self.exports.jobs.push(job),
                        Err(why) => self.deliver(sink, Err(why)),
                    }
                }
                _ => {
                    let file = self.text_file(request);
                    self.deliver(sink, file);
                }
            }
        }
        let mut pending = Vec::new();
        for job in std::mem::take(&mut self.exports.jobs) {
            match job.readback.poll(&job.gpu.device) {
                None => pending.push(job),
                Some(rows) => {
                    let file = rows
                        .and_then(|rows| encode_png(&rows, job.size_px))
                        .map(|bytes| ExportedFile {
                            name: job.name.clone(),
                            mime: "image/png",
                            bytes,
                        });
                    self.deliver(job.sink, file);
                }
            }
        }
        if !pending.is_empty() {
            ctx.request_repaint();
        }
        self.exports.jobs = pending;
    }

    /// Files dropped on the window: lecture files are opened (on the web the page reads them,
    /// the browser giving their contents only asynchronously, and hands them to
    /// [`Self::open_file`]).
    fn open_dropped_files(&mut self, ctx: &egui::Context) {
        #[cfg(not(target_arch = "wasm32"))]
        for file in ctx.input(|i| i.raw.dropped_files.clone()) {
            let path = file.path();
            let name = path.file_name().map_or_else(
                || path.display().to_string(),
                |n| n.to_string_lossy().into_owned(),
            );
            match read_limited(path) {
                Ok(bytes) => {
                    self.open_file(&name, &bytes);
                }
                Err(e) => self.file_unreadable(&name, &e.to_string()),
            }
        }
        #[cfg(target_arch = "wasm32")]
        let _ = ctx;
    }
}

/// RGBA rows of `size_px` as a PNG file.
pub fn encode_png(rows: &[u8], size_px: [u32; 2]) -> Result<Vec<u8>, String> {
    let [w, h] = size_px;
    let mut out = Vec::new();
    let mut encoder = png::Encoder::new(&mut out, w, h);
    encoder.set_color(png::ColorType::Rgba);
    encoder.set_depth(png::BitDepth::Eight);
    let mut writer = encoder
        .write_header()
        .map_err(|e| format!("cannot encode the PNG ({e})"))?;
    writer
        .write_image_data(rows)
        .and_then(|()| writer.finish())
        .map_err(|e| format!("cannot encode the PNG ({e})"))?;
    Ok(out)
}
