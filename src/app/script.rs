//! The scripting interface's data, platform-independent: what `window.gyrorotor.state()` and
//! `layout()` return, and what `set(partial_state)` accepts. The web front end binds these to
//! the page (`src/web.rs`); tests use them natively.

use std::collections::BTreeMap;

use eframe::egui;

use crate::physics::fields;
use crate::physics::free_support::{DEFAULT_J2_KG_M2, Support};
use crate::physics::{
    Coefficients, Drive, DriveField, NamedPreset, ParamField, Params, PhasePortrait, State,
};
use crate::sim::{Intent, MAX_TRAJECTORIES, showcase_initial_conditions};
use crate::ui::layout::ViewKind;

use super::GyrorotorApp;
use super::drive_keys::{
    DRIVE_FIELDS, Given, free_support_refuses, given_from_json, resolve_drive,
};
use super::link::{MAX_IC_ABS, is_initial_condition};
use super::warnings::{Warnings, quote, quote_json};

/// One trajectory, as scripts see it: where it started and where it is now.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct TrajectoryEntry {
    /// Initial angle φ0 [rad].
    pub phi0: f64,
    /// Initial rate φ'0 [rad/s].
    pub dphi0: f64,
    /// Angle φ now [rad], continuous (whole turns counted, not wrapped).
    pub phi: f64,
    /// Rate φ' now [rad/s].
    pub dphi: f64,
    /// Relative energy drift since the start, |E − E0| / (|k_g| + |k_c| + |k_a|)
    /// (dimensionless; the integrator keeps it near 1e-10 and below); with a free support,
    /// that of the physical energy E [J] (over the magnitudes of E's terms at the start).
    pub energy_drift: f64,
    /// Free support only (else null): the support's angle φ2 now [rad], continuous.
    pub phi2: Option<f64>,
    /// Free support only: the support's rate φ2' now [rad/s].
    pub dphi2: Option<f64>,
    /// Free support only: the support's angular momentum p2 [kg m²/s] (conserved).
    pub p2: Option<f64>,
    /// Free support only: the energy E [J] at the start (conserved).
    pub energy_j: Option<f64>,
    /// Free support only: the relative drift of p2 since the start.
    pub p2_drift: Option<f64>,
}

/// A relative equilibrium of the free support's reduced system, as scripts see it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RelativeEquilibriumEntry {
    /// φ* in [−π, π) [rad].
    pub phi: f64,
    /// `center`, `saddle` or `degenerate` (of the reduced system, U_eff'' > 0, < 0, = 0).
    pub kind: &'static str,
    /// The support's rate there, W = p2 / K(φ*) [rad/s].
    pub omega2: f64,
}

/// One equilibrium, as scripts see it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct EquilibriumEntry {
    /// φ* in [−π, π) [rad].
    pub phi: f64,
    /// `center`, `saddle` or `degenerate`.
    pub kind: &'static str,
}

/// What `state()` returns.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct ScriptState {
    /// The parameters `{e, r, beta_deg, a, omega2, g, m, x0}` (SI, β in degrees).
    pub params: Params,
    /// The trajectories, in order: initial conditions, current state, energy drift.
    pub trajectories: Vec<TrajectoryEntry>,
    /// The equilibria, sorted by φ (of the driven support at the parameters' ω2).
    pub equilibria: Vec<EquilibriumEntry>,
    /// `driven` or `free`.
    pub support: &'static str,
    /// J2 [kg m²] where the support is free (else null).
    pub j2: Option<f64>,
    /// Where the support is free: the p2 [kg m²/s] of the reduced system the portrait shows
    /// (the selected trajectory's), else null.
    pub reduced_p2: Option<f64>,
    /// Where the support is free: the reduced system's relative equilibria, sorted by φ.
    pub relative_equilibria: Option<Vec<RelativeEquilibriumEntry>>,
    /// The speed programme, `{kind: "constant"}` or e.g. `{kind: "ramp",
    /// omega2_end_rad_per_s, duration_s}` / `{kind: "modulated", depth, omega_rad_per_s}`.
    pub drive: crate::physics::Drive,
    /// ω2(t) [rad/s] now (the parameters' ω2 at constant speed).
    pub omega2_now: f64,
    /// Under a programme: its time now [s] (one clock for every trajectory, from the last
    /// restart; a trajectory added later joined it there) (else null).
    pub programme_t: Option<f64>,
    /// Under a programme: E(t) of the instantaneous potential of the selected trajectory
    /// [1/s²] (else null).
    pub energy_now: Option<f64>,
    /// Under a programme: its rate dE/dt [1/s³] (else null).
    pub energy_rate: Option<f64>,
    /// Under a programme: the offset's tilt k_a(t) [1/s²] (else null).
    pub tilt_k_a: Option<f64>,
    /// Under a programme: the Euler term's tilt −k_s ω2'(t) [1/s²] (else null).
    pub tilt_euler: Option<f64>,
    /// Whether the simulation runs.
    pub running: bool,
    /// The theme: `dark`, `light` or `projector`.
    pub theme: &'static str,
    /// Index of the selected trajectory.
    pub selected: Option<usize>,
    /// Simulated time of the selected trajectory [s].
    pub t: f64,
    /// The live integrator's step [s]: 1 ms, or an equal fraction of it where the
    /// coefficients or a fast orbit ask for a finer one ([`crate::sim::Sim::step_s`]).
    pub step_s: f64,
    /// Warnings so far: ignored link values, refused `set` values (oldest first).
    pub warnings: Vec<String>,
    /// The notice line as it reads now (null where none is shown).
    pub notice: Option<String>,
    /// Frames rendered since the start.
    pub frame: u64,
    /// The query string of the current state (what the address bar shows after `?`).
    pub link: String,
    /// The address' fragment (after `#`): the lecture being given (`lecture=…&bookmark=N`),
    /// empty where none is.
    pub fragment: String,
    /// The lecture being given, or prepared (null where it has no bookmarks).
    pub lecture: Option<LectureEntry>,
    /// Whether the page is embedded (`embed=1`).
    pub embedded: bool,
    /// The views blanked: `"theme"` (B), `"white"` (W), or null.
    pub blank: Option<&'static str>,
    /// How much of the regime atlas is computed, in [0, 1], where the atlas is shown (else
    /// null).
    pub atlas_progress: Option<f64>,
    /// The Poincaré section, where its view is shown with the modulated drive (else null).
    pub poincare: Option<PoincareEntry>,
}

/// The lecture as `state()` reports it.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct LectureEntry {
    /// Its title.
    pub title: String,
    /// How many bookmarks it has.
    pub bookmarks: usize,
    /// The bookmark last gone to (0-based), null before the first.
    pub current: Option<usize>,
    /// Whether it is being given (its bar shows in every mode).
    pub active: bool,
}

/// The Poincaré section's progress as `state()` reports it.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PoincareEntry {
    /// How much is computed, in [0, 1].
    pub progress: f64,
    /// Points computed so far.
    pub points: usize,
    /// Starts (along φ' = 0 and added by clicks).
    pub starts: usize,
    /// Periods per start.
    pub periods: u64,
}

impl ScriptState {
    /// The app's state now (the link is made again only where the state changed).
    pub fn of(app: &mut GyrorotorApp, frame: u64, warnings: &[String]) -> Self {
        let (link, fragment) = app.address();
        let lecture = (!app.lecture().bookmarks.is_empty()).then(|| LectureEntry {
            title: app.lecture().title.clone(),
            bookmarks: app.lecture().bookmarks.len(),
            current: app.current_bookmark(),
            active: app.lecture_active(),
        });
        let blank = app.blank().map(|b| match b {
            super::Blank::Theme => "theme",
            super::Blank::White => "white",
        });
        let embedded = app.embedded();
        let notice = app.notice().map(str::to_owned);
        let atlas = app.atlas_view();
        let atlas_progress = atlas.transform().map(|_| atlas.progress());
        let section = app.poincare_view();
        let poincare = section
            .transform()
            .and(section.job())
            .map(|job| PoincareEntry {
                progress: job.progress(),
                points: job.points_done(),
                starts: job.starts().len(),
                periods: job.periods(),
            });
        let sim = app.sim();
        let coefficients = sim.portrait().coefficients;
        let free = sim.free_mode();
        Self {
            params: *sim.params(),
            trajectories: sim
                .trajectories()
                .iter()
                .map(|t| {
                    let now = t.state();
                    let f = t.free();
                    TrajectoryEntry {
                        phi0: t.initial.phi_rad,
                        dphi0: t.initial.dphi_rad_per_s,
                        phi: now.phi_rad,
                        dphi: now.dphi_rad_per_s,
                        energy_drift: f.map_or_else(
                            || t.energy_drift(&coefficients),
                            crate::sim::FreeTrajectory::energy_drift,
                        ),
                        phi2: f.map(|f| f.state().phi2_rad),
                        dphi2: f.map(|f| f.state().dphi2_rad_per_s),
                        p2: f.map(crate::sim::FreeTrajectory::p2),
                        energy_j: f.map(crate::sim::FreeTrajectory::energy0_j),
                        p2_drift: f.map(crate::sim::FreeTrajectory::p2_drift),
                    }
                })
                .collect(),
            support: sim.support().name(),
            drive: sim.drive(),
            omega2_now: sim.omega2_now_rad_per_s(),
            programme_t: (!sim.drive().is_constant()).then(|| sim.programme_now_s()),
            energy_now: sim.energy_and_rate_now().map(|(e, _)| e),
            energy_rate: sim.energy_and_rate_now().map(|(_, r)| r),
            tilt_k_a: sim.tilts_now().map(|t| t.k_a),
            tilt_euler: sim.tilts_now().map(|t| t.euler),
            j2: free.map(crate::sim::FreeMode::j2_kg_m2),
            reduced_p2: free.map(|f| f.reduced().p2()),
            relative_equilibria: free.map(|f| {
                f.reduced()
                    .equilibria()
                    .iter()
                    .map(|e| RelativeEquilibriumEntry {
                        phi: e.phi_rad,
                        kind: e.kind.name(),
                        omega2: e.omega2_rad_per_s,
                    })
                    .collect()
            }),
            equilibria: sim
                .portrait()
                .equilibria
                .iter()
                .map(|e| EquilibriumEntry {
                    phi: e.phi_rad,
                    kind: e.kind.name(),
                })
                .collect(),
            running: sim.is_running(),
            theme: app.view().theme.name(),
            selected: sim.selected(),
            t: sim.selected_trajectory().map_or(0.0, |t| t.t_s()),
            step_s: sim.step_s(),
            warnings: warnings.to_vec(),
            notice,
            frame,
            link,
            fragment,
            lecture,
            embedded,
            blank,
            atlas_progress,
            poincare,
        }
    }
}

/// A rectangle `{x, y, width, height}`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct RectEntry {
    /// Left edge.
    pub x: f64,
    /// Top edge.
    pub y: f64,
    /// Width.
    pub width: f64,
    /// Height.
    pub height: f64,
}

impl RectEntry {
    /// The rectangle scaled by `scale` and moved by `(dx, dy)` (egui points → page pixels).
    pub fn from_rect(r: egui::Rect, scale: f64, dx: f64, dy: f64) -> Self {
        Self {
            x: f64::from(r.min.x) * scale + dx,
            y: f64::from(r.min.y) * scale + dy,
            width: f64::from(r.width()) * scale,
            height: f64::from(r.height()) * scale,
        }
    }
}

/// Where the views and sliders were on screen in the last frame, in egui points (what
/// `window.gyrorotor.layout()` reports, in page pixels: [`PageRects`]).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ScreenRects {
    /// Each view that has a plotting area (from the views' registry, in its order), with
    /// that area inside its axes where it was shown (the Poincaré section's only with the
    /// modulated drive).
    pub views: Vec<(ViewKind, Option<egui::Rect>)>,
    /// Every view shown, by name, with its whole tile (tab bar excluded), in drawing order.
    pub tiles: Vec<(&'static str, egui::Rect)>,
    /// The layout in its text form (a named layout's name, or the arrangement).
    pub arrangement: String,
    /// The parameter sliders, by field name.
    pub sliders: BTreeMap<&'static str, egui::Rect>,
    /// The compact form's controls (`menu`, `play`, `parameters`, `help`, and each view's
    /// tab by the view's name); empty in the standard form.
    pub controls: BTreeMap<&'static str, egui::Rect>,
}

impl ScreenRects {
    /// The plotting area of `kind` in the last frame, where it was shown.
    pub fn view(&self, kind: ViewKind) -> Option<egui::Rect> {
        self.views
            .iter()
            .find(|(k, _)| *k == kind)
            .and_then(|(_, r)| *r)
    }
}

/// The views' plotting areas in page pixels, by name (`phase_plane`, `potential`,
/// `time_series`, `scene`, `lambda_psi`, `period_energy`, `bifurcation`, `atlas`, `poincare`),
/// `null` where not shown: the phase plane's (a click there starts a trajectory), the (λ, ψ)
/// map's (dragging the point there sets ω2 and a), T(E)'s (a click starts an orbit), the
/// bifurcation diagram's (a click sets the value), the atlas' (a click sets both parameters),
/// the Poincaré section's with the modulated drive (a click adds a start).
#[derive(Clone, Debug, PartialEq)]
pub struct ViewRects(pub Vec<(&'static str, Option<RectEntry>)>);

impl serde::Serialize for ViewRects {
    fn serialize<S: serde::Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap as _;
        let mut map = serializer.serialize_map(Some(self.0.len()))?;
        for (name, rect) in &self.0 {
            map.serialize_entry(name, rect)?;
        }
        map.end()
    }
}

/// What `layout()` returns: [`ScreenRects`] in page pixels.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PageRects {
    /// Each view's plotting area, by name, first (see [`ViewRects`]).
    #[serde(flatten)]
    pub views: ViewRects,
    /// Every view shown, by name (`scene`, `phase_plane`, …), with its tile.
    pub tiles: BTreeMap<&'static str, RectEntry>,
    /// The layout: `standard`, `lecture`, `analysis`, `all`, or the arrangement
    /// (`h(scene*0.6,phase_plane*0.4)`), as `layout=` in links.
    pub layout: String,
    /// The parameter sliders, by field name (`e`, `omega2`, …).
    pub sliders: BTreeMap<&'static str, RectEntry>,
    /// On a narrow screen (the compact form): its controls, `menu`, `play`, `parameters`,
    /// `help`, and each view's tab by the view's name (`phase_plane`, …).
    pub controls: BTreeMap<&'static str, RectEntry>,
}

impl PageRects {
    /// The plotting area of the view named `name`, where it was shown.
    pub fn view(&self, name: &str) -> Option<RectEntry> {
        self.views
            .0
            .iter()
            .find(|(k, _)| *k == name)
            .and_then(|(_, r)| *r)
    }
}

impl ScreenRects {
    /// In page pixels: scaled by `scale` (CSS pixels per egui point) and moved by the canvas'
    /// position on the page.
    pub fn to_page(&self, scale: f64, dx: f64, dy: f64) -> PageRects {
        let f = |r: Option<egui::Rect>| r.map(|r| RectEntry::from_rect(r, scale, dx, dy));
        PageRects {
            views: ViewRects(
                self.views
                    .iter()
                    .map(|&(kind, r)| (kind.name(), f(r)))
                    .collect(),
            ),
            tiles: self
                .tiles
                .iter()
                .map(|&(k, r)| (k, RectEntry::from_rect(r, scale, dx, dy)))
                .collect(),
            layout: self.arrangement.clone(),
            sliders: self
                .sliders
                .iter()
                .map(|(&k, &r)| (k, RectEntry::from_rect(r, scale, dx, dy)))
                .collect(),
            controls: self
                .controls
                .iter()
                .map(|(&k, &r)| (k, RectEntry::from_rect(r, scale, dx, dy)))
                .collect(),
        }
    }
}

/// A validated `set(partial_state)`: every part optional; applied at the next frame against
/// the state of that frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct SetCommand {
    /// Start from this preset's parameters (and, for a programme's preset, its programme and
    /// its start).
    pub preset: Option<NamedPreset>,
    /// Fields to change (after the preset).
    pub fields: Vec<(ParamField, f64)>,
    /// Replace every trajectory by these.
    pub trajectories: Option<Vec<State>>,
    /// Add these trajectories.
    pub add: Vec<State>,
    /// Select this trajectory (by its index, after the trajectories are replaced or added).
    pub selected: Option<usize>,
    /// Play or pause.
    pub running: Option<bool>,
    /// The layout of the views (a named layout or an arrangement, as `layout=` in links).
    pub layout: Option<crate::ui::layout::Layout>,
    /// The theme (`dark`, `light`, `projector`, as `theme=` in links).
    pub theme: Option<crate::plots::Theme>,
    /// `support`: `"free"` (true) or `"driven"` (false).
    pub support_free: Option<bool>,
    /// `j2` [kg m²], checked against its range.
    pub j2_kg_m2: Option<f64>,
    /// The speed programme: `drive: "ramp"` with flat `omega2_end`, `ramp_s` (or
    /// `mod_depth`, `mod_omega`), or `drive: {kind: "ramp", omega2_end, ramp_s}`.
    pub drive: Option<crate::physics::Drive>,
}

/// The keys `set` accepts.
pub const SET_KEYS: &str = "preset, params, trajectories, add, selected, running, layout, \
                            theme, support, j2, drive, omega2_end, ramp_s, mod_depth, mod_omega";

/// The keys of `state()` that describe what follows from the settable ones (or the page's
/// progress): `set` passes over them in silence, so that `set(state())` restores a state.
pub const STATE_ONLY_KEYS: [&str; 21] = [
    "equilibria",
    "reduced_p2",
    "relative_equilibria",
    "omega2_now",
    "programme_t",
    "energy_now",
    "energy_rate",
    "tilt_k_a",
    "tilt_euler",
    "t",
    "step_s",
    "warnings",
    "notice",
    "frame",
    "link",
    "fragment",
    "lecture",
    "embedded",
    "blank",
    "atlas_progress",
    "poincare",
];

/// A programme's number by the name `state().drive` gives it ([`Drive`]'s serde names).
fn state_name(field: DriveField) -> &'static str {
    match field {
        DriveField::Omega2End => "omega2_end_rad_per_s",
        DriveField::RampDuration => "duration_s",
        DriveField::ModDepth => "depth",
        DriveField::ModOmega => "omega_rad_per_s",
    }
}

/// The programme as `set` gives it: `drive: "ramp"` with flat `omega2_end`, `ramp_s` (or
/// `mod_depth`, `mod_omega`), or `drive: {kind: "ramp", omega2_end, ramp_s}`.
#[derive(Default)]
struct DriveReader {
    kind: Option<String>,
    /// The numbers, `values[i]` of [`DRIVE_FIELDS`]`[i]`.
    values: [Given; 4],
    /// Whether any key of the programme was given.
    given: bool,
    /// An unknown key inside `drive: {…}` leaves the programme out whole.
    unknown_key: bool,
}

impl DriveReader {
    /// `drive`: a programme's name, or an object of its kind and numbers.
    fn read(&mut self, v: &serde_json::Value, warnings: &mut Warnings) {
        self.given = true;
        let fields = match v {
            serde_json::Value::String(kind) => {
                self.kind = Some(kind.clone());
                return;
            }
            serde_json::Value::Object(fields) => fields,
            other => {
                self.kind = Some(quote_json(other));
                return;
            }
        };
        for (name, x) in fields {
            if name == "kind" {
                self.kind = Some(x.as_str().map_or_else(|| quote_json(x), str::to_owned));
            } else if let Some(i) = DRIVE_FIELDS
                .iter()
                .position(|&f| f.name() == name || state_name(f) == name)
            {
                self.values[i] = Some(given_from_json(DRIVE_FIELDS[i], x));
            } else {
                self.unknown_key = true;
                warnings.push_with(|| {
                    format!(
                        "set: drive.{} ignored: unknown key; allowed: kind, omega2_end, ramp_s, \
                         mod_depth, mod_omega (or state()'s omega2_end_rad_per_s, duration_s, \
                         depth, omega_rad_per_s); the programme is left as it is",
                        quote(name)
                    )
                });
            }
        }
    }

    /// The programme, where it can be used.
    fn resolve(self, warnings: &mut Warnings) -> Option<Drive> {
        resolve_drive(self.kind.as_deref(), self.values, "set: ", warnings)
            .filter(|_| !self.unknown_key)
    }
}

impl SetCommand {
    /// Reads a `set` argument (a JSON object). Every value that cannot be used is left out
    /// with a warning naming it; the rest applies.
    /// Values are quoted by a short prefix ([`quote_json`]), so that a huge argument costs
    /// its reading once and nothing per frame.
    pub fn parse(value: &serde_json::Value) -> (Self, Warnings) {
        let mut cmd = Self::default();
        let mut warnings = Warnings::new();
        let Some(object) = value.as_object() else {
            warnings.push(format!(
                "set: expected an object with any of {SET_KEYS}; got {}",
                quote_json(value)
            ));
            return (cmd, warnings);
        };
        let mut drive = DriveReader::default();
        for (key, v) in object {
            if let Some(i) = DRIVE_FIELDS.iter().position(|f| f.name() == key) {
                drive.values[i] = Some(given_from_json(DRIVE_FIELDS[i], v));
                drive.given = true;
                continue;
            }
            match key.as_str() {
                "drive" => drive.read(v, &mut warnings),
                // `state()` gives null where the support is driven.
                "j2" if v.is_null() => {}
                // What `state()` reports but a script cannot set: `set(state())` restores
                // the state without a warning.
                k if STATE_ONLY_KEYS.contains(&k) => {}
                _ => cmd.read_key(key, v, &mut warnings),
            }
        }
        if drive.given {
            cmd.drive = drive.resolve(&mut warnings);
        }
        if let (Some(false), Some(_)) = (cmd.support_free, cmd.j2_kg_m2) {
            cmd.j2_kg_m2 = None;
            // Quoted as given (`1e3`, not `1000`).
            let given = object.get("j2").map(quote_json).unwrap_or_default();
            warnings.push(format!(
                "set: j2 = {given} ignored: only with support \"free\""
            ));
        }
        (cmd, warnings)
    }

    /// Reads one key of `set`'s argument (not the programme's), or warns why not.
    fn read_key(&mut self, key: &str, v: &serde_json::Value, warnings: &mut Warnings) {
        match key {
            "preset" => match v.as_str().and_then(NamedPreset::from_name) {
                Some(p) => self.preset = Some(p),
                None => warnings.push_with(|| {
                    format!(
                        "set: preset {} ignored: unknown preset; allowed: {}",
                        quote_json(v),
                        NamedPreset::names()
                    )
                }),
            },
            "params" => match v.as_object() {
                Some(fields) => self.read_params(fields, warnings),
                None => warnings.push_with(|| {
                    format!(
                        "set: params ignored: expected an object, got {}",
                        quote_json(v)
                    )
                }),
            },
            "trajectories" => self.trajectories = initial_conditions(key, v, warnings),
            "add" => self.add = initial_conditions(key, v, warnings).unwrap_or_default(),
            "selected" => match v {
                serde_json::Value::Null => {}
                _ => match v.as_u64().and_then(|i| usize::try_from(i).ok()) {
                    Some(i) => self.selected = Some(i),
                    None => warnings.push_with(|| {
                        format!(
                            "set: selected = {} ignored: expected a trajectory's index \
                             (0, 1, …) or null",
                            quote_json(v)
                        )
                    }),
                },
            },
            "running" => match v.as_bool() {
                Some(b) => self.running = Some(b),
                None => warnings.push_with(|| {
                    format!(
                        "set: running ignored: expected true or false, got {}",
                        quote_json(v)
                    )
                }),
            },
            "layout" => self.read_layout(v, warnings),
            "theme" => match v.as_str().map(crate::plots::Theme::parse) {
                Some(Ok(theme)) => self.theme = Some(theme),
                Some(Err(why)) => {
                    warnings.push_with(|| format!("set: theme {} ignored: {why}", quote_json(v)))
                }
                None => warnings.push_with(|| {
                    "set: theme ignored: expected a string; allowed: dark, light, projector"
                        .to_owned()
                }),
            },
            "support" => match v.as_str() {
                Some("free") => self.support_free = Some(true),
                Some("driven") => self.support_free = Some(false),
                _ => warnings.push_with(|| {
                    format!(
                        "set: support {} ignored: allowed: \"driven\", \"free\"",
                        quote_json(v)
                    )
                }),
            },
            "j2" => match fields::J2.check_number(v.as_f64()) {
                Ok(x) => self.j2_kg_m2 = Some(x),
                Err(why) => {
                    warnings.push_with(|| format!("set: j2 = {} ignored: {why}", quote_json(v)))
                }
            },
            _ => warnings.push_with(|| {
                format!(
                    "set: {} ignored: unknown key; allowed: {SET_KEYS}",
                    quote(key)
                )
            }),
        }
    }

    /// `params: {name: value, …}`: each field in its range, on its own.
    fn read_params(
        &mut self,
        fields: &serde_json::Map<String, serde_json::Value>,
        warnings: &mut Warnings,
    ) {
        for (name, x) in fields {
            let Some(field) = ParamField::from_name(name) else {
                warnings.push_with(|| {
                    format!(
                        "set: params.{} ignored: unknown parameter; allowed: e, r, beta_deg, a, \
                         omega2, g, m, x0",
                        quote(name)
                    )
                });
                continue;
            };
            match field.field().check_number(x.as_f64()) {
                Ok(x) => self.fields.push((field, x)),
                Err(why) => warnings
                    .push_with(|| format!("set: params.{name} = {} ignored: {why}", quote_json(x))),
            }
        }
    }

    /// `layout`: a named layout or an arrangement, as `layout=` in links.
    fn read_layout(&mut self, v: &serde_json::Value, warnings: &mut Warnings) {
        match v.as_str().map(crate::ui::layout::Layout::parse) {
            Some(Ok(layout)) => self.layout = Some(layout),
            Some(Err(why)) => {
                warnings.push_with(|| format!("set: layout {} ignored: {why}", quote_json(v)))
            }
            None => warnings.push_with(|| {
                format!(
                    "set: layout ignored: expected a string; {}",
                    crate::ui::layout::allowed_layouts()
                )
            }),
        }
    }

    /// The support the command asks for, on a simulation whose support is `current`:
    /// `support` switches it (a free one at `j2`, else the current J2 or the default); `j2`
    /// alone sets J2 and makes the support free (`support: "driven"` with `j2` is driven:
    /// [`Self::parse`] drops that `j2` with a warning).
    pub fn support_intent(&self, current: Support) -> Option<Intent> {
        let current_j2 = match current {
            Support::Free { j2_kg_m2 } => Some(j2_kg_m2),
            Support::Driven => None,
        };
        let free = self.support_free.or(self.j2_kg_m2.map(|_| true))?;
        let support = if free {
            Support::Free {
                j2_kg_m2: self.j2_kg_m2.or(current_j2).unwrap_or(DEFAULT_J2_KG_M2),
            }
        } else {
            Support::Driven
        };
        (support != current).then_some(Intent::SetSupport(support))
    }

    /// The parameters after the command, on a simulation at `current`.
    fn params_over(&self, current: &Params) -> Params {
        let mut params = self.preset.map_or(*current, NamedPreset::params);
        for &(field, value) in &self.fields {
            // The values were checked against the field's range when parsed.
            if let Ok(p) = params.with(field, value) {
                params = p;
            }
        }
        params
    }

    /// The trajectories that replace every one (`trajectories`, or a preset's), at the
    /// parameters `params` the command leads to.
    fn replacement(&self, params: &Params) -> Option<Vec<State>> {
        match (&self.trajectories, self.preset) {
            (Some(ics), _) => Some(ics.clone()),
            (None, Some(p)) => Some(p.initial_conditions().unwrap_or_else(|| {
                showcase_initial_conditions(&PhasePortrait::new(Coefficients::from_params(params)))
            })),
            (None, None) => None,
        }
    }

    /// Leaves out, with a warning each, what cannot apply to a state like `target` (the same
    /// words as a link's): a programme (given, or a preset's) on a free support, trajectories
    /// added beyond [`MAX_TRAJECTORIES`], a selection of a trajectory that will not exist.
    /// Returns the state after the command (for a command that follows in the same frame).
    pub fn refuse_for(&mut self, target: &SetTarget, warnings: &mut Warnings) -> SetTarget {
        let support_free = self
            .support_free
            .or(self.j2_kg_m2.map(|_| true))
            .unwrap_or(target.support_free);
        if support_free {
            let programme = match self.drive {
                Some(d) => Some(d),
                None => self.preset.and_then(NamedPreset::drive),
            };
            if let Some(d) = programme.filter(|d| !d.is_constant()) {
                warnings.push(free_support_refuses(d, "set: "));
                // What a free support has: no programme (a preset's is not taken either).
                self.drive = Some(Drive::Constant);
            }
        }
        let params = self.params_over(&target.params);
        let kept = self
            .replacement(&params)
            .map_or(target.trajectories, |ics| ics.len());
        let room = MAX_TRAJECTORIES.saturating_sub(kept);
        if self.add.len() > room {
            warnings.push(format!(
                "set: add ignored: {kept} trajectories and {} more would be over the limit; at \
                 most {MAX_TRAJECTORIES} trajectories",
                self.add.len()
            ));
            self.add.clear();
        }
        let trajectories = kept + self.add.len();
        if let Some(i) = self.selected.filter(|&i| i >= trajectories) {
            warnings.push(match trajectories {
                0 => format!("set: selected = {i} ignored: there are no trajectories"),
                n => format!(
                    "set: selected = {i} ignored: there are {n} trajectories (0 to {})",
                    n - 1
                ),
            });
            self.selected = None;
        }
        SetTarget {
            params,
            support_free,
            trajectories,
        }
    }

    /// The intents that carry the command out on a simulation at `current`.
    pub fn intents(&self, current: &Params) -> Vec<Intent> {
        let mut intents = Vec::new();
        let params = self.params_over(current);
        if params != *current {
            intents.push(Intent::SetParams(params));
        }
        if let Some(ics) = self.replacement(&params) {
            intents.push(Intent::Clear);
            intents.extend(ics.into_iter().map(Intent::AddTrajectory));
            intents.push(Intent::Select(0));
        }
        intents.extend(self.add.iter().copied().map(Intent::AddTrajectory));
        if let Some(i) = self.selected {
            intents.push(Intent::Select(i));
        }
        if let Some(drive) = self
            .drive
            .or_else(|| self.preset.and_then(NamedPreset::drive))
        {
            intents.push(Intent::SetDrive(drive));
        }
        if let Some(running) = self.running {
            intents.push(Intent::SetRunning(running));
        }
        intents
    }
}

/// What a `set()` must know of the state it applies to, to refuse what cannot apply there
/// ([`SetCommand::refuse_for`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SetTarget {
    /// The parameters.
    pub params: Params,
    /// Whether the support is free.
    pub support_free: bool,
    /// How many trajectories there are.
    pub trajectories: usize,
}

impl SetTarget {
    /// The simulation's state now.
    pub fn of(sim: &crate::sim::Sim) -> Self {
        Self {
            params: *sim.params(),
            support_free: sim.free_mode().is_some(),
            trajectories: sim.trajectories().len(),
        }
    }

    /// The state a page saw at its last frame.
    pub fn of_state(state: &ScriptState) -> Self {
        Self {
            params: state.params,
            // `j2` is reported where the support is free, and only there.
            support_free: state.j2.is_some(),
            trajectories: state.trajectories.len(),
        }
    }
}

/// The initial conditions of `trajectories` or `add`: every entry usable, at most
/// [`MAX_TRAJECTORIES`] of them, or `None` with one warning that says why the list is left out
/// whole (the trajectories then stay as they are: a field applies whole or not at all).
fn initial_conditions(
    key: &str,
    v: &serde_json::Value,
    warnings: &mut Warnings,
) -> Option<Vec<State>> {
    let Some(items) = v.as_array() else {
        warnings.push_with(|| {
            format!(
                "set: {key} ignored: expected an array of {{phi0, dphi0}}, got {}; {LEFT_AS_THEY_ARE}",
                quote_json(v)
            )
        });
        return None;
    };
    if items.len() > MAX_TRAJECTORIES {
        warnings.push_with(|| {
            format!(
                "set: {key} ignored: {} entries, at most {MAX_TRAJECTORIES} trajectories; \
                 {LEFT_AS_THEY_ARE}",
                items.len()
            )
        });
        return None;
    }
    let read = |item: &serde_json::Value| {
        let get = |name: &str| item.get(name).and_then(serde_json::Value::as_f64);
        let (phi, dphi) = (get("phi0")?, get("dphi0")?);
        Some(State::new(phi, dphi)).filter(|&ic| is_initial_condition(ic))
    };
    let mut out = Vec::with_capacity(items.len());
    let mut bad = items
        .iter()
        .enumerate()
        .filter_map(|(n, item)| match read(item) {
            Some(ic) => {
                out.push(ic);
                None
            }
            None => Some((n, item)),
        });
    let first_bad = bad.next();
    let more_bad = bad.count();
    let Some((n, item)) = first_bad else {
        return Some(out);
    };
    warnings.push_with(|| {
        let more = match more_bad {
            0 => String::new(),
            1 => " (and 1 more entry)".to_owned(),
            k => format!(" (and {k} more entries)"),
        };
        format!(
            "set: {key}[{n}] = {} ignored: expected {{phi0, dphi0}} with numbers in \
             [-{MAX_IC_ABS}, {MAX_IC_ABS}]{more}, so {key} is ignored whole; {LEFT_AS_THEY_ARE}",
            quote_json(item)
        )
    });
    None
}

/// How a refused list of trajectories ends its warning.
const LEFT_AS_THEY_ARE: &str = "the trajectories are left as they are";
