//! The stroboscopic Poincaré section of the modulated drive ω2 (1 + ε sin Ω t) (physics.md
//! §9): (φ, φ') of many starts sampled once per period 2π/Ω, over the separatrices of the
//! potential at the sample times (there ω2(t_k) = ω2: the parameters' portrait). Regular
//! orbits draw curves (near the unperturbed level curves for small ε, islands round the
//! resonances), the chaotic layer round the separatrix a cloud.
//!
//! The starts are spread along φ' = 0 ([`section_starts`], as `gyrorotor poincare` takes
//! them, with the same integrator and tolerance, so the view shows the command's points);
//! a click adds a start there, a right-click removes the added start nearest to it. It never
//! blocks a frame: every start is advanced a little in turn within a time budget per frame
//! (`sim::PoincareJob`), and the section is computed again when the parameters, the
//! programme or the numbers of starts and periods change.

use std::f64::consts::{PI, TAU};

use std::borrow::Cow;

use eframe::egui;
use egui_plot::{Plot, PlotBounds, PlotPoint, PlotTransform};

use super::frame_budget::FrameBudget;
use super::plot_background::ShowWithBackground as _;
use super::plot_items::{self, Names};
use super::theme::Palette;
use crate::physics::integrators::{AdaptiveError, AdaptiveOptions};
use crate::physics::poincare::section_starts;
use crate::physics::{Drive, DrivenCoefficients, Params, State};
use crate::sim::{Intent, PoincareJob, Sim};

/// Plot id, shared with the tests.
pub const PLOT_ID: &str = "poincare";
/// The integrator's tolerance: `gyrorotor poincare`'s default.
pub const TOLERANCE: f64 = 1e-12;
/// Starts along φ' = 0 by default.
pub const DEFAULT_STARTS: usize = 24;
/// Periods per start by default.
pub const DEFAULT_PERIODS: u64 = 300;
/// The range of the number of starts along φ' = 0.
pub const STARTS_RANGE: (usize, usize) = (2, 200);
/// The range of the number of periods.
pub const PERIODS_RANGE: (u64, u64) = (10, 5000);
/// Most points in one section (the starts along φ' = 0 and the added ones, times the
/// periods): what the plot can draw every frame.
pub const MAX_POINTS: u64 = 200_000;
/// Most starts added by clicks.
pub const MAX_ADDED: usize = 50;
/// How close [points] a right-click must be to an added start to remove it.
const REMOVE_RADIUS: f32 = 16.0;

/// What a section is computed for.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Key {
    params: Params,
    drive: Drive,
    starts: usize,
    periods: u64,
}

/// The view's own state: the numbers of starts and periods, the starts added by clicks,
/// the section being computed.
#[derive(Clone)]
pub struct PoincareView {
    starts: usize,
    periods: u64,
    /// Starts added by clicks (after the ones along φ' = 0, in the job too).
    added: Vec<State>,
    key: Option<Key>,
    job: Option<PoincareJob>,
    /// Why no section could be started (a bad programme), shown instead.
    refused: Option<String>,
    /// The last note on a clamped number.
    note: Option<String>,
    /// The time it may take per frame, and took.
    pub budget: FrameBudget,
    transform: Option<PlotTransform>,
}

impl Default for PoincareView {
    fn default() -> Self {
        Self {
            starts: DEFAULT_STARTS,
            periods: DEFAULT_PERIODS,
            added: Vec::new(),
            key: None,
            job: None,
            refused: None,
            note: None,
            budget: FrameBudget::default(),
            transform: None,
        }
    }
}

impl std::fmt::Debug for PoincareView {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PoincareView")
            .field("starts", &self.starts)
            .field("periods", &self.periods)
            .field("added", &self.added.len())
            .field("progress", &self.progress())
            .finish_non_exhaustive()
    }
}

impl PoincareView {
    /// The section being computed or computed (`None` before the view was shown with the
    /// modulated drive).
    pub fn job(&self) -> Option<&PoincareJob> {
        self.job.as_ref()
    }

    /// The fraction computed, in [0, 1] (0 with no section).
    pub fn progress(&self) -> f64 {
        self.job.as_ref().map_or(0.0, PoincareJob::progress)
    }

    /// Whether the section is complete.
    pub fn is_complete(&self) -> bool {
        self.job.as_ref().is_some_and(PoincareJob::is_complete)
    }

    /// Starts along φ' = 0 and periods per start.
    pub fn counts(&self) -> (usize, u64) {
        (self.starts, self.periods)
    }

    /// Sets the numbers of starts along φ' = 0 and of periods, each clamped into its range
    /// and both so that the section has at most [`MAX_POINTS`] points; returns the note
    /// saying what was clamped, if anything.
    pub fn set_counts(&mut self, starts: usize, periods: u64) -> Option<String> {
        let s = starts.clamp(STARTS_RANGE.0, STARTS_RANGE.1);
        let mut p = periods.clamp(PERIODS_RANGE.0, PERIODS_RANGE.1);
        let mut notes = Vec::new();
        if s != starts {
            notes.push(format!(
                "starts {starts} is outside [{}, {}]: {s}",
                STARTS_RANGE.0, STARTS_RANGE.1
            ));
        }
        if p != periods {
            notes.push(format!(
                "periods {periods} is outside [{}, {}]: {p}",
                PERIODS_RANGE.0, PERIODS_RANGE.1
            ));
        }
        let all = (s + self.added.len()) as u64;
        if all * p > MAX_POINTS {
            p = (MAX_POINTS / all).max(1);
            notes.push(format!(
                "at most {MAX_POINTS} points: {p} periods for {all} starts"
            ));
        }
        self.starts = s;
        self.periods = p;
        self.note = (!notes.is_empty()).then(|| notes.join("; "));
        self.note.clone()
    }

    /// The starts added by clicks.
    pub fn added(&self) -> &[State] {
        &self.added
    }

    /// Adds a start (as a click does; at most [`MAX_ADDED`], and only while the points fit
    /// [`MAX_POINTS`]); returns whether it was added.
    pub fn add_start(&mut self, start: State) -> bool {
        let all = (self.starts + self.added.len() + 1) as u64;
        if self.added.len() >= MAX_ADDED || all * self.periods > MAX_POINTS {
            self.note = Some(format!(
                "no more starts: at most {MAX_ADDED} added and {MAX_POINTS} points"
            ));
            return false;
        }
        if !(start.phi_rad.is_finite() && start.dphi_rad_per_s.is_finite()) {
            return false;
        }
        self.added.push(start);
        if let Some(job) = &mut self.job {
            // The same options as the others: cannot fail where they did not.
            if job.push_start(start).is_err() {
                self.key = None;
            }
        }
        true
    }

    /// Removes added start `i`.
    pub fn remove_added(&mut self, i: usize) {
        if i < self.added.len() {
            self.added.remove(i);
            if let Some(job) = &mut self.job {
                job.remove_start(self.starts + i);
            }
        }
    }

    /// Removes every added start.
    pub fn clear_added(&mut self) {
        while !self.added.is_empty() {
            self.remove_added(self.added.len() - 1);
        }
    }

    /// The last frame's transform (screen ↔ (φ, φ')); `None` where not shown.
    pub fn transform(&self) -> Option<PlotTransform> {
        self.transform
    }

    /// Marks the view as not shown this frame.
    pub fn hidden(&mut self) {
        self.transform = None;
    }

    /// The section an export writes: the view's own where it was computed for the simulation
    /// as it stands (its points so far), else one computed now, to the end, for the view's
    /// starts and periods (the view need never have been shown). `Err` says why there is
    /// none: the section samples the modulated drive once per period.
    pub fn section_for_export(&self, sim: &Sim) -> Result<Cow<'_, PoincareJob>, String> {
        let driven = match (sim.drive(), sim.driven()) {
            (Drive::Modulated { .. }, Some(d)) => *d,
            _ => {
                return Err(
                    "no Poincaré section: it samples the modulated drive (ω2(t): modulated) \
                     once per period 2π/Ω"
                        .to_owned(),
                );
            }
        };
        if self.key == Some(self.key_for(sim))
            && let Some(job) = &self.job
        {
            return Ok(Cow::Borrowed(job));
        }
        let mut job = new_job(driven, self.starts, &self.added, self.periods)
            .map_err(|e| format!("no section: {e}"))?;
        while !job.is_complete() && job.error().is_none() && job.work(1 << 16) > 0 {}
        match job.error() {
            Some((i, e)) => Err(format!("the section's start {i} failed: {e}")),
            None => Ok(Cow::Owned(job)),
        }
    }

    fn key_for(&self, sim: &Sim) -> Key {
        Key {
            params: *sim.params(),
            drive: sim.drive(),
            starts: self.starts,
            periods: self.periods,
        }
    }

    /// Starts the section again where what it is computed for changed.
    fn update(&mut self, sim: &Sim) {
        let Some(driven) = sim.driven().copied() else {
            return;
        };
        let key = self.key_for(sim);
        if self.key == Some(key) {
            return;
        }
        self.key = Some(key);
        match new_job(driven, self.starts, &self.added, self.periods) {
            Ok(job) => {
                self.job = Some(job);
                self.refused = None;
            }
            Err(e) => {
                self.job = None;
                self.refused = Some(format!("no section: {e}"));
            }
        }
    }

    /// The view: the section with its controls, or what it needs.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        palette: &Palette,
        intents: &mut Vec<Intent>,
    ) {
        let Drive::Modulated {
            depth,
            omega_rad_per_s,
        } = sim.drive()
        else {
            needs_modulation_ui(ui, sim, intents);
            return;
        };
        // What a control changed last frame starts its section now (its points come in the
        // app's logic).
        self.update(sim);
        self.controls_ui(ui, depth, omega_rad_per_s);
        let status_height = ui.text_style_height(&egui::TextStyle::Body) + 6.0;
        let extent = sim.constant_speed_curves().dphi_extent_rad_per_s;
        let plot = Plot::new(PLOT_ID)
            .allow_drag(false)
            .allow_boxed_zoom(false)
            .allow_double_click_reset(false)
            .x_axis_label("φ [rad] at t = k · 2π/Ω")
            .y_axis_label("φ' [rad/s]")
            .height((ui.available_height() - status_height).max(120.0))
            .show_crosshair(false);
        // The section's model (also the SVG's): the separatrices at ω2, the points, the
        // added starts.
        let model = crate::plots::poincare::model(sim, self.job.as_ref(), self.added.len());
        let response = plot.show_with_background(ui, |plot_ui| {
            super::plot_items::two_finger_pan(plot_ui);
            plot_ui.set_plot_bounds(PlotBounds::from_min_max([-PI, -extent], [PI, extent]));
            plot_items::draw(plot_ui, &model.items, palette, Names::Section);
        });
        let transform = response.transform;
        self.transform = Some(transform);
        let r = &response.response;
        if r.clicked()
            && let Some(pos) = r.interact_pointer_pos()
        {
            let p = transform.value_from_position(pos);
            self.add_start(State::new(p.x, p.y));
        }
        if (r.secondary_clicked() || r.long_touched())
            && let Some(pos) = r.interact_pointer_pos()
        {
            let nearest = self
                .added
                .iter()
                .enumerate()
                .map(|(i, s)| {
                    let at = transform.position_from_point(&PlotPoint::new(
                        crate::physics::wrap_angle(s.phi_rad),
                        s.dphi_rad_per_s,
                    ));
                    (i, at.distance(pos))
                })
                .filter(|&(_, d)| d <= REMOVE_RADIUS)
                .min_by(|a, b| a.1.total_cmp(&b.1));
            if let Some((i, _)) = nearest {
                self.remove_added(i);
            }
        }
        let text = match (r.hover_pos(), self.job.as_ref()) {
            (Some(pos), Some(job)) => hover_text(job, sim, transform, pos),
            _ => "Click: add a start there · right-click: remove an added start".to_owned(),
        };
        ui.label(egui::RichText::new(text).small());
    }

    /// The numbers of starts and periods, the programme, the progress.
    fn controls_ui(&mut self, ui: &mut egui::Ui, depth: f64, omega_rad_per_s: f64) {
        ui.horizontal_wrapped(|ui| {
            ui.label(format!(
                "ω2 (1 + {depth} sin {omega_rad_per_s} t), every 2π/Ω = {:.4} s ·",
                TAU / omega_rad_per_s
            ));
            let (mut starts, mut periods) = (self.starts, self.periods);
            ui.label("starts");
            let s = ui.add(
                egui::DragValue::new(&mut starts)
                    .range(STARTS_RANGE.0..=STARTS_RANGE.1)
                    .speed(0.2),
            );
            ui.label("periods");
            let p = ui.add(
                egui::DragValue::new(&mut periods)
                    .range(PERIODS_RANGE.0..=PERIODS_RANGE.1)
                    .speed(5.0),
            );
            if (s.changed() || p.changed()) && (starts, periods) != (self.starts, self.periods) {
                self.set_counts(starts, periods);
            }
            if !self.added.is_empty()
                && ui
                    .small_button(format!("clear {} added", self.added.len()))
                    .clicked()
            {
                self.clear_added();
            }
            match (&self.job, &self.refused) {
                (_, Some(why)) => {
                    ui.colored_label(ui.visuals().warn_fg_color, why);
                }
                (Some(job), None) => {
                    if let Some((i, e)) = job.error() {
                        ui.colored_label(
                            ui.visuals().warn_fg_color,
                            format!("start {i} stopped: {e}"),
                        );
                    } else if job.is_complete() {
                        ui.weak(format!("{} points", job.points_done()));
                    } else {
                        ui.weak(format!(
                            "computing {:.0} % ({} points)",
                            100.0 * job.progress(),
                            job.points_done()
                        ));
                    }
                }
                (None, None) => {}
            }
        });
        if let Some(note) = &self.note {
            ui.colored_label(ui.visuals().warn_fg_color, note);
        }
    }
}

/// A section of `starts` starts along φ' = 0 and the `added` ones.
fn new_job(
    driven: DrivenCoefficients,
    starts: usize,
    added: &[State],
    periods: u64,
) -> Result<PoincareJob, AdaptiveError> {
    let mut all = section_starts(starts);
    all.extend_from_slice(added);
    PoincareJob::new(
        driven,
        all,
        periods,
        AdaptiveOptions::with_tolerance(TOLERANCE),
    )
}

/// Without the modulated drive: what the view shows and a button that sets one.
fn needs_modulation_ui(ui: &mut egui::Ui, sim: &Sim, intents: &mut Vec<Intent>) {
    let drive = suggested_modulation(sim.params());
    ui.vertical_centered(|ui| {
        ui.add_space(ui.available_height() * 0.3);
        ui.weak(
            "The stroboscopic Poincaré section is the modulated drive's: ω2(t) = ω2 (1 + ε sin Ω t), \
             (φ, φ') sampled once per period 2π/Ω.",
        );
        if let Drive::Modulated {
            depth,
            omega_rad_per_s,
        } = drive
            && ui
                .button(format!("modulate ω2 (ε = {depth}, Ω = {omega_rad_per_s} rad/s)"))
                .on_hover_text(
                    "Ω twice the small oscillations' angular frequency in the deepest well: the \
                     parametric resonance",
                )
                .clicked()
        {
            intents.push(Intent::SetDrive(drive));
        }
    });
}

/// A modulation that shows the section's features: ε = 0.1 and Ω twice the small
/// oscillations' angular frequency √V'' in the deepest well (the parametric resonance), to
/// two significant digits (5 rad/s where there is no well).
pub fn suggested_modulation(params: &Params) -> Drive {
    let portrait =
        crate::physics::PhasePortrait::new(crate::physics::Coefficients::from_params(params));
    let c = portrait.coefficients;
    let deepest = portrait
        .equilibria
        .iter()
        .filter(|e| e.kind == crate::physics::EquilibriumKind::Center)
        .min_by(|a, b| c.potential(a.phi_rad).total_cmp(&c.potential(b.phi_rad)));
    let omega = deepest
        .map(|e| 2.0 * c.potential_d2(e.phi_rad).max(0.0).sqrt())
        .filter(|w| w.is_finite() && *w > 0.0)
        .map_or(5.0, two_digits);
    Drive::Modulated {
        depth: 0.1,
        omega_rad_per_s: omega.clamp(1e-3, 1e4),
    }
}

/// `x` rounded to two significant digits.
fn two_digits(x: f64) -> f64 {
    let scale = 10f64.powf(x.log10().floor() - 1.0);
    (x / scale).round() * scale
}

/// The state under the pointer and the start whose point is nearest, with the spread of its
/// energy at the sample times (small for a regular orbit, large in the chaotic layer).
fn hover_text(job: &PoincareJob, sim: &Sim, transform: PlotTransform, pos: egui::Pos2) -> String {
    let p = transform.value_from_position(pos);
    let c = sim.portrait().coefficients;
    let mut text = format!(
        "φ = {:+.4} rad, φ' = {:+.4} rad/s, E = {:.4} 1/s²",
        p.x,
        p.y,
        c.energy(State::new(p.x, p.y))
    );
    let nearest = (0..job.starts().len())
        .flat_map(|i| job.points(i).iter().map(move |y| (i, *y)))
        .map(|(i, y)| {
            let at = transform.position_from_point(&PlotPoint::new(y.phi_rad, y.dphi_rad_per_s));
            (i, at.distance(pos))
        })
        .filter(|&(_, d)| d <= REMOVE_RADIUS)
        .min_by(|a, b| a.1.total_cmp(&b.1));
    if let Some((i, _)) = nearest {
        let start = job.starts()[i];
        let (lo, hi) = job
            .points(i)
            .iter()
            .map(|y| c.energy(*y))
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), e| {
                (lo.min(e), hi.max(e))
            });
        text.push_str(&format!(
            " · start {i} at ({:+.3}, {:+.3}): {} points, E from {lo:.4} to {hi:.4}",
            start.phi_rad,
            start.dphi_rad_per_s,
            job.points(i).len()
        ));
    }
    text
}

impl super::view::View for PoincareView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::Poincare
    }

    /// Advances the section within the frame's budget while the view is shown and the drive
    /// is modulated; else it idles (an export computes the section it needs).
    fn logic(&mut self, job: &super::view::JobContext<'_>) -> bool {
        if !job.shown || !matches!(job.sim.drive(), Drive::Modulated { .. }) {
            return false;
        }
        self.update(job.sim);
        let Some(section) = &mut self.job else {
            return false;
        };
        let budget_s = self.budget.for_frame_s(job.frame_interval_s);
        self.budget.worked(section.work_for(budget_s));
        !section.is_complete() && section.error().is_none()
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        PoincareView::ui(self, ui, ctx.sim, ctx.palette, ctx.intents);
    }

    fn hidden(&mut self) {
        PoincareView::hidden(self);
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.transform.map(|t| *t.frame())
    }

    fn driven_only(&self) -> bool {
        true
    }
}
