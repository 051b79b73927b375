//! Shareable links: the app's state as a readable query string with the command line's names,
//! and back.
//!
//! `?preset=NAME&e=…&r=…&beta_deg=…&a=…&omega2=…&g=…&m=…&x0=…&ic=PHI0,DPHI0;PHI0,DPHI0`
//! plus view options (`frame=rotating`, `unwrapped=1`, `field=1`, `contours=0`, `dphi=1`,
//! `window=30`, `presentation=1`, `theme=light` (or `dark`, `projector`), `overlay=omega2`, `layout=lecture` or an arrangement such as
//! `layout=h(scene,phase_plane)`) and playback (`rate=2`, `paused=1`). The support:
//! `support=free&j2=0.01` (J2 [kg m²], default 0.01; as the command line's `--support`,
//! `--j2`), driven where absent. The speed programme: `drive=ramp&omega2_end=50&ramp_s=10` or
//! `drive=modulated&mod_depth=0.1&mod_omega=5` (as `simulate --drive`), constant where absent.
//!
//! Reading is forgiving: every malformed value is ignored on its own with a warning naming the
//! key and what is allowed, and the rest still applies; a link that sets neither parameters nor
//! trajectories (`?fbclid=…`) keeps the saved ones. Writing is short and exact: the preset
//! nearest to the parameters, then only the fields that differ from it (numbers in Rust's
//! shortest round-trip form, so a link restores every digit); `ic` only where the trajectories
//! are not the preset's showcase ones; view options only where they differ from the defaults.

use std::collections::HashMap;

use crate::physics::fields;
use crate::physics::free_support::{DEFAULT_J2_KG_M2, Support, parse_j2};
use crate::physics::{
    Coefficients, NamedPreset, ParamField, Params, PhasePortrait, Preset, State, parse_finite,
};
use crate::plots::Theme;
use crate::sim::{MAX_TRAJECTORIES, RATES, showcase_initial_conditions};
use crate::ui::ViewOptions;
use crate::ui::layout::{Layout, allowed_layouts};
use crate::ui::time_series::WINDOWS_S;

use super::Settings;
use super::drive_keys::{
    DRIVE_FIELDS, drive_pairs, free_support_refuses, given_from_text, resolve_drive,
};
use super::warnings::{Warnings, list, quote};

/// Largest |φ0| [rad] and |φ'0| [rad/s] a link may carry (the command line's range).
pub use crate::physics::fields::MAX_IC_ABS;

/// What a link describes: the settings and whether the simulation runs.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkState {
    /// Parameters, initial conditions, view options and rate.
    pub settings: Settings,
    /// Whether the simulation runs (`paused=1` stops it).
    pub running: bool,
}

/// Longest query string read [bytes] (the link to the largest state is about a quarter of
/// this; see the test `the_longest_link_fits_the_bound`). Beyond it, whole `key=value` pairs
/// are dropped with a warning, so that a crafted link cannot stall the page.
pub const MAX_QUERY_BYTES: usize = 16 * 1024;

/// The keys that describe the physics: the parameters and the trajectories.
fn is_physics_key(key: &str) -> bool {
    matches!(
        key,
        "preset" | "beta_rad" | "ic" | "support" | "j2" | "drive"
    ) || ParamField::ALL.iter().any(|f| f.name() == key)
        || DRIVE_FIELDS.iter().any(|f| f.name() == key)
}

/// The keys of the view options and playback a link carries.
const VIEW_KEYS: [&str; 12] = [
    "theme",
    "frame",
    "unwrapped",
    "field",
    "contours",
    "dphi",
    "presentation",
    "paused",
    "window",
    "rate",
    "overlay",
    "layout",
];

/// The `key=value` pairs of a query string that describe the state (the physics, the view
/// options, playback), as given (percent-decoded), in order, the last of a repeated key:
/// what a lecture's first bookmark overrides.
pub fn state_pairs(query: &str) -> Vec<(String, String)> {
    let query = query.strip_prefix('?').unwrap_or(query);
    let mut pairs: Vec<(String, String)> = Vec::new();
    for part in query.split('&').filter(|p| !p.is_empty()) {
        let (key, value) = part.split_once('=').unwrap_or((part, ""));
        let key = percent_decode(key);
        if is_physics_key(&key) || VIEW_KEYS.contains(&key.as_str()) {
            pairs.retain(|(k, _)| *k != key);
            pairs.push((key, percent_decode(value)));
        }
    }
    pairs
}

/// The value of `lecture=` in a query string (the last one), percent-decoded: a lecture
/// travels beside the state and is read by [`super::lecture::Lecture::from_link_value`].
pub fn lecture_value(query: &str) -> Option<String> {
    address_value(query, "lecture")
}

/// The value of the last `key=` in a query string, percent-decoded: the keys an address
/// carries beside the state (`lecture`, `bookmark`, `embed`).
pub fn address_value(query: &str, key: &str) -> Option<String> {
    let query = query.strip_prefix('?').unwrap_or(query);
    query
        .split('&')
        .filter_map(|part| part.split_once('='))
        .filter(|(k, _)| percent_decode(k) == key)
        .map(|(_, value)| percent_decode(value))
        .next_back()
}

/// Whether `key=1` (or `true`, `on`, `yes`) is the last `key=` of a query string.
pub fn address_flag(query: &str, key: &str) -> bool {
    address_value(query, key).is_some_and(|v| matches!(v.as_str(), "1" | "true" | "on" | "yes"))
}

/// The query string without its `key=…` pairs (the rest as given).
pub fn without_key(query: &str, key: &str) -> String {
    let query = query.strip_prefix('?').unwrap_or(query);
    query
        .split('&')
        .filter(|part| {
            !part.is_empty() && percent_decode(part.split_once('=').map_or(part, |(k, _)| k)) != key
        })
        .collect::<Vec<_>>()
        .join("&")
}

/// An address' query string (`?…`, what the server receives) and fragment (`#…`, what it
/// never receives) as one list of pairs to read: the query's first, then the fragment's (a
/// key in both: the fragment's counts). Old links (`?lecture=…`) and new ones
/// (`#lecture=…`) read the same.
pub fn join_address(query: &str, fragment: &str) -> String {
    let query = query.strip_prefix('?').unwrap_or(query);
    let fragment = fragment.strip_prefix('#').unwrap_or(fragment);
    match (query.is_empty(), fragment.is_empty()) {
        (_, true) => query.to_owned(),
        (true, false) => fragment.to_owned(),
        (false, false) => format!("{query}&{fragment}"),
    }
}

/// Longest query string an address written by the app gives the server [bytes]: a state
/// whose query is longer goes in the fragment with the lecture. Servers refuse long request
/// lines with 414 (nginx over 8 KiB by default, Python's `http.server` over 64 KiB); the
/// longest state the app writes is about 4 KiB (`the_longest_link_fits_the_bound`), so in
/// practice only a lecture rides in the fragment.
pub const MAX_SERVER_QUERY_BYTES: usize = 6 * 1024;

/// Where the parts of an address go: the state's query string in the query (`?…`) unless it
/// is longer than [`MAX_SERVER_QUERY_BYTES`], the other pairs (`lecture=…&bookmark=…`) in
/// the fragment (`#…`), never sent to a server. Returns (query, fragment), each without its
/// `?` or `#`, either possibly empty.
pub fn split_address(state_query: &str, fragment_pairs: &[String]) -> (String, String) {
    let mut fragment: Vec<&str> = Vec::new();
    let query = if state_query.len() > MAX_SERVER_QUERY_BYTES {
        fragment.push(state_query);
        ""
    } else {
        state_query
    };
    fragment.extend(fragment_pairs.iter().map(String::as_str));
    (query.to_owned(), fragment.join("&"))
}

/// Reads a query string (with or without the leading `?`) over `base` (the saved session).
///
/// - Parameters and trajectories: a link that sets any of them (an accepted `preset`, field,
///   `beta_rad` or `ic`) describes them whole, as [`to_query`] writes them: the figure-eight
///   preset unless `preset` says otherwise, its fields over it, and the parameters' showcase
///   trajectories unless `ic` is given. A link that sets none of them (`?fbclid=…`, `?rate=2`)
///   keeps `base`'s parameters and trajectories.
/// - View options and rate: each key present overrides `base`'s value; absent keys keep it.
/// - `paused=1` stops the simulation; it runs otherwise.
///
/// Every unknown key and malformed value is ignored on its own with a warning. Runs in time
/// linear in the length of the query, of which at most [`MAX_QUERY_BYTES`] are read.
pub fn parse_query(query: &str, base: &Settings) -> (LinkState, Warnings) {
    let mut warnings = Warnings::new();
    let query = Query::read(query, &mut warnings);
    let physics = read_physics(&query, base, &mut warnings);
    let (view, rate, running) = read_view_keys(&query, base, &mut warnings);
    (
        LinkState {
            settings: Settings {
                view,
                rate,
                ..physics
            },
            running,
        },
        warnings,
    )
}

/// A query string's `key=value` pairs, percent-decoded, and where the last copy of each key
/// is (a repeated key: the last one counts, as in a form that was edited).
struct Query {
    pairs: Vec<(String, String)>,
    last: HashMap<String, usize>,
}

impl Query {
    /// The pairs of the first [`MAX_QUERY_BYTES`] of `query` (whole pairs only: a value cut
    /// short could read as another valid value), with a warning where some are dropped.
    fn read(query: &str, warnings: &mut Warnings) -> Self {
        let query = query.strip_prefix('?').unwrap_or(query);
        let query = if query.len() > MAX_QUERY_BYTES {
            let kept = query.as_bytes()[..=MAX_QUERY_BYTES]
                .iter()
                .rposition(|&b| b == b'&')
                .unwrap_or(0);
            warnings.push(format!(
                "link of {} bytes: only its first {MAX_QUERY_BYTES} are read; {} bytes ignored",
                query.len(),
                query.len() - kept
            ));
            &query[..kept]
        } else {
            query
        };
        let mut pairs: Vec<(String, String)> = Vec::new();
        for part in query.split('&').filter(|p| !p.is_empty()) {
            let (key, value) = part.split_once('=').unwrap_or((part, ""));
            pairs.push((percent_decode(key), percent_decode(value)));
        }
        let mut last = HashMap::with_capacity(pairs.len());
        for (index, (key, _)) in pairs.iter().enumerate() {
            last.insert(key.clone(), index);
        }
        Self { pairs, last }
    }

    /// The value of the last copy of `key`.
    fn get(&self, key: &str) -> Option<&str> {
        self.last
            .get(key)
            .map(|&index| self.pairs[index].1.as_str())
    }

    /// Each key's last copy, in the order of the query.
    fn latest(&self) -> impl Iterator<Item = (&str, &str)> {
        self.pairs
            .iter()
            .enumerate()
            .filter(|(index, (key, _))| self.last.get(key) == Some(index))
            .map(|(_, (key, text))| (key.as_str(), text.as_str()))
    }
}

/// The parameters a link sets: the preset first, then the fields over it, each on its own
/// (`beta_rad` where `beta_deg` is not given). Also whether any was set, and the named
/// preset (a programme's preset brings its programme and its start too).
fn read_params(query: &Query, warnings: &mut Warnings) -> (Params, bool, Option<NamedPreset>) {
    let mut params = Preset::FigureEight.params();
    let mut params_set = false;
    let mut named = None;
    if let Some(name) = query.get("preset") {
        match NamedPreset::from_name(name.trim()) {
            Some(p) => {
                params = p.params();
                params_set = true;
                named = Some(p);
            }
            None => warnings.push_with(|| {
                format!(
                    "preset={} ignored: unknown preset; allowed: {}",
                    quote(name),
                    NamedPreset::names()
                )
            }),
        }
    }
    for field in ParamField::ALL {
        let Some(text) = query.get(field.name()) else {
            continue;
        };
        let read = field.parse_value(text);
        params_set |= apply(&mut params, field, (field.name(), text), read, warnings);
    }
    match (query.get("beta_rad"), query.get(ParamField::Beta.name())) {
        (Some(text), None) => {
            let read = fields::beta_rad().parse(text).map(f64::to_degrees);
            params_set |= apply(
                &mut params,
                ParamField::Beta,
                ("beta_rad", text),
                read,
                warnings,
            );
        }
        (Some(text), Some(_)) => warnings
            .push_with(|| format!("beta_rad={} ignored: beta_deg is given too", quote(text))),
        (None, _) => {}
    }
    (params, params_set, named)
}

/// Sets `field` to the value `read` from the pair `(key, text)`, or warns why not; whether it
/// was set.
fn apply(
    params: &mut Params,
    field: ParamField,
    (key, text): (&str, &str),
    read: Result<f64, fields::ValueError>,
    warnings: &mut Warnings,
) -> bool {
    // A value read in the field's range is one `with` accepts.
    match read.map(|v| params.with(field, v)) {
        Ok(Ok(p)) => {
            *params = p;
            return true;
        }
        Ok(Err(e)) => warnings.push_with(|| format!("{key}={} ignored: {e}", quote(text))),
        Err(why) => warnings.push_with(|| format!("{key}={} ignored: {why}", quote(text))),
    }
    false
}

/// The physics a link describes (parameters, trajectories, support, programme), or `base`'s
/// where it sets none of them; the view options and rate are `base`'s.
fn read_physics(query: &Query, base: &Settings, warnings: &mut Warnings) -> Settings {
    let (params, mut params_set, named) = read_params(query, warnings);
    let link_ics = query
        .get("ic")
        .and_then(|text| parse_initial_conditions(text, warnings));
    let support = parse_support(query.get("support"), query.get("j2"), warnings);
    params_set |= support.is_some();
    let drive_given =
        query.get("drive").is_some() || DRIVE_FIELDS.iter().any(|f| query.get(f.name()).is_some());
    let mut drive = resolve_drive(
        query.get("drive"),
        DRIVE_FIELDS.map(|f| query.get(f.name()).map(|text| given_from_text(f, text))),
        "",
        warnings,
    );
    params_set |= drive_given;
    if !drive_given && let Some(d) = named.and_then(NamedPreset::drive) {
        drive = Some(d);
    }
    if matches!(support, Some(Support::Free { .. }))
        && let Some(d) = drive.filter(|d| !d.is_constant())
    {
        warnings.push(free_support_refuses(d, ""));
        drive = None;
    }
    let (support, drive) = (support.unwrap_or_default(), drive.unwrap_or_default());
    let initial_conditions = match link_ics {
        Some(ics) => ics,
        None if params_set => named
            .and_then(NamedPreset::initial_conditions)
            .unwrap_or_else(|| showcase(&params)),
        None => return base.clone(),
    };
    Settings {
        params,
        initial_conditions,
        support,
        drive,
        ..base.clone()
    }
}

/// The view options, rate and playback of a link: each key present over `base`'s value.
fn read_view_keys(
    query: &Query,
    base: &Settings,
    warnings: &mut Warnings,
) -> (ViewOptions, f64, bool) {
    let mut view = base.view.clone();
    let mut rate = base.rate;
    let mut running = true;
    for (key, text) in query.latest() {
        match key {
            k if is_physics_key(k) => {}
            // Read beside the state (`address_value`): the lecture and its current bookmark
            // (checked there), the embedded page (its value checked here).
            "lecture" | "bookmark" => {}
            "embed" => flag(&mut false, key, text, warnings),
            // The lecturer's display (as `presentation=1`, but not part of the state).
            "present" => flag(&mut view.presentation, key, text, warnings),
            "frame" => match text {
                "rotating" => set(&mut view.scene.rotating_frame, true),
                "inertial" => set(&mut view.scene.rotating_frame, false),
                _ => warn(warnings, key, text, "allowed: rotating, inertial"),
            },
            "unwrapped" => flag(&mut view.phase_plane.unwrapped, key, text, warnings),
            "field" => flag(&mut view.phase_plane.direction_field, key, text, warnings),
            "contours" => flag(&mut view.phase_plane.contours, key, text, warnings),
            "dphi" => flag(&mut view.time_series.show_dphi, key, text, warnings),
            "presentation" => flag(&mut view.presentation, key, text, warnings),
            "paused" => {
                let mut paused = !running;
                flag(&mut paused, key, text, warnings);
                running = !paused;
            }
            "window" => match parse_f64(text).filter(|&w| is_time_window_s(w)) {
                Some(w) => set(&mut view.time_series.time_window_s, w),
                None => warn(warnings, key, text, &allowed_time_windows()),
            },
            "rate" => match parse_f64(text).filter(|&r| is_rate(r)) {
                Some(r) => set(&mut rate, r),
                None => warn(warnings, key, text, &allowed_rates()),
            },
            "overlay" => read_overlay(&mut view.potential.overlay, text, warnings),
            "theme" => match Theme::parse(text) {
                Ok(theme) => set(&mut view.theme, theme),
                Err(why) => warn(warnings, key, text, &why),
            },
            "layout" => match Layout::parse(text) {
                Ok(layout) => set(&mut view.layout, layout),
                Err(why) => warnings.push_with(|| {
                    format!(
                        "layout={} ignored: {why}; {}",
                        quote(text),
                        allowed_layouts()
                    )
                }),
            },
            _ => warnings.push_with(|| format!("{} ignored: unknown key", quote(key))),
        }
    }
    (view, rate, running)
}

/// `overlay=none` or a parameter's name.
fn read_overlay(overlay: &mut Option<ParamField>, text: &str, warnings: &mut Warnings) {
    if text == "none" {
        set(overlay, None)
    } else {
        match ParamField::from_name(text) {
            Some(f) => set(overlay, Some(f)),
            None => warn(warnings, "overlay", text, ALLOWED_OVERLAYS),
        }
    }
}

/// The support of `support=driven|free` and `j2=KG_M2` (`None` where neither is given or
/// usable). `j2` needs `support=free` (as `--j2` needs `--support free`); a bad `j2` is
/// ignored with a warning and the free support takes the default J2.
fn parse_support(
    support: Option<&str>,
    j2: Option<&str>,
    warnings: &mut Warnings,
) -> Option<Support> {
    let free = match support.map(str::trim) {
        None => None,
        Some("free") => Some(true),
        Some("driven") => Some(false),
        Some(other) => {
            warnings
                .push_with(|| format!("support={} ignored: allowed: driven, free", quote(other)));
            None
        }
    };
    let j2 = j2.and_then(|text| match (free, parse_j2(text)) {
        (Some(true), Ok(v)) => Some(v),
        (Some(true), Err(why)) => {
            warnings.push_with(|| format!("j2={} ignored: {why}", quote(text)));
            None
        }
        _ => {
            warnings.push_with(|| format!("j2={} ignored: only with support=free", quote(text)));
            None
        }
    });
    free.map(|free| {
        if free {
            Support::Free {
                j2_kg_m2: j2.unwrap_or(DEFAULT_J2_KG_M2),
            }
        } else {
            Support::Driven
        }
    })
}

/// Whether `window_s` is one of the time-series windows [s] ([`WINDOWS_S`]).
pub fn is_time_window_s(window_s: f64) -> bool {
    WINDOWS_S.contains(&window_s)
}

/// Whether `rate` is one of the playback rates ([`RATES`]).
pub fn is_rate(rate: f64) -> bool {
    RATES.contains(&rate)
}

/// Whether an initial condition is one a link can carry: |φ0| and |φ'0| at most
/// [`MAX_IC_ABS`] (rad, rad/s), finite.
pub fn is_initial_condition(ic: State) -> bool {
    fields::check_initial_condition(ic).is_ok()
}

/// "allowed: 5 s, 10 s, 30 s, 60 s".
pub fn allowed_time_windows() -> String {
    format!("allowed: {}", list(&WINDOWS_S, " s"))
}

/// "allowed: 0.125, 0.25, …, 8".
pub fn allowed_rates() -> String {
    format!("allowed: {}", list(&RATES, ""))
}

/// What `overlay` may be.
pub const ALLOWED_OVERLAYS: &str =
    "allowed: none or a parameter name (e, r, beta_deg, a, omega2, g, m, x0)";

/// The query string of a state, made again only when the state changes (the page asks for
/// it every frame to keep the address bar in step; making it builds a phase portrait).
#[derive(Clone, Debug, Default)]
pub struct QueryCache {
    state: Option<LinkState>,
    query: String,
    computations: u64,
}

impl QueryCache {
    /// The query string of `state` ([`to_query`]).
    pub fn query(&mut self, state: LinkState) -> &str {
        if self.state.as_ref() != Some(&state) {
            self.query = to_query(&state);
            self.state = Some(state);
            self.computations += 1;
        }
        &self.query
    }

    /// How many times the query string was made (for tests of the caching).
    pub fn computations(&self) -> u64 {
        self.computations
    }
}

/// Writes the query string (without `?`; empty for the default state) that [`parse_query`]
/// reads back to the same state.
pub fn to_query(state: &LinkState) -> String {
    let s = &state.settings;
    let mut parts: Vec<String> = Vec::new();
    let preset = nearest_preset(&s.params);
    let preset_params = preset.params();
    if preset != Preset::FigureEight {
        parts.push(format!("preset={}", preset.name()));
    }
    for field in ParamField::ALL {
        let v = s.params.get(field);
        if v.to_bits() != preset_params.get(field).to_bits() {
            parts.push(format!("{}={}", field.name(), number(v)));
        }
    }
    if let Support::Free { j2_kg_m2 } = s.support {
        parts.push("support=free".to_owned());
        if j2_kg_m2.to_bits() != DEFAULT_J2_KG_M2.to_bits() {
            parts.push(format!("j2={}", number(j2_kg_m2)));
        }
    }
    if !s.drive.is_constant() {
        parts.push(format!("drive={}", s.drive.name()));
        for (key, value) in drive_pairs(s.drive) {
            parts.push(format!("{key}={}", number(value)));
        }
    }
    if s.initial_conditions != showcase(&s.params) {
        let ics: Vec<String> = s
            .initial_conditions
            .iter()
            .map(|ic| format!("{},{}", number(ic.phi_rad), number(ic.dphi_rad_per_s)))
            .collect();
        parts.push(format!("ic={}", ics.join(";")));
    }
    let d = ViewOptions::default();
    let v = &s.view;
    if v.scene.rotating_frame != d.scene.rotating_frame {
        let frame = if v.scene.rotating_frame {
            "rotating"
        } else {
            "inertial"
        };
        parts.push(format!("frame={frame}"));
    }
    for (key, value, default) in [
        (
            "unwrapped",
            v.phase_plane.unwrapped,
            d.phase_plane.unwrapped,
        ),
        (
            "field",
            v.phase_plane.direction_field,
            d.phase_plane.direction_field,
        ),
        ("contours", v.phase_plane.contours, d.phase_plane.contours),
        ("dphi", v.time_series.show_dphi, d.time_series.show_dphi),
        ("presentation", v.presentation, d.presentation),
    ] {
        if value != default {
            parts.push(format!("{key}={}", u8::from(value)));
        }
    }
    if v.time_series.time_window_s != d.time_series.time_window_s {
        parts.push(format!("window={}", number(v.time_series.time_window_s)));
    }
    if v.potential.overlay != d.potential.overlay {
        parts.push(format!(
            "overlay={}",
            v.potential.overlay.map_or("none", ParamField::name)
        ));
    }
    if v.theme != d.theme {
        parts.push(format!("theme={}", v.theme.name()));
    }
    if v.layout != d.layout {
        // The text form has no `&`, `=`, `#`, `%` or space: it goes into the query as it is.
        parts.push(format!("layout={}", v.layout.to_text()));
    }
    if s.rate != 1.0 {
        parts.push(format!("rate={}", number(s.rate)));
    }
    if !state.running {
        parts.push("paused=1".to_owned());
    }
    parts.join("&")
}

/// The preset from which the fewest fields differ (the first such in [`Preset::ALL`]).
fn nearest_preset(params: &Params) -> Preset {
    let differing = |p: Preset| {
        let pp = p.params();
        ParamField::ALL
            .iter()
            .filter(|&&f| pp.get(f).to_bits() != params.get(f).to_bits())
            .count()
    };
    // Figure-eight is the default (no `preset=` needed), so it wins ties.
    let mut best = Preset::FigureEight;
    for p in Preset::ALL {
        if differing(p) < differing(best) {
            best = p;
        }
    }
    best
}

fn showcase(params: &Params) -> Vec<State> {
    showcase_initial_conditions(&PhasePortrait::new(Coefficients::from_params(params)))
}

/// The initial conditions of `ic=PHI0,DPHI0;…`, or `None` where it names none that can be
/// used (an empty `ic=` is used: no trajectories). Each bad entry is left out with a warning.
fn parse_initial_conditions(text: &str, warnings: &mut Warnings) -> Option<Vec<State>> {
    let mut out = Vec::new();
    let mut bad = 0;
    for (n, entry) in text.split(';').enumerate() {
        let entry = entry.trim();
        if entry.is_empty() {
            continue;
        }
        let parsed = fields::parse_initial_condition(entry).ok();
        match parsed {
            Some(_) if out.len() >= MAX_TRAJECTORIES => {
                bad += 1;
                warnings.push_with(|| {
                    format!(
                        "ic entry {} ({}) ignored: at most {MAX_TRAJECTORIES} trajectories",
                        n + 1,
                        quote(entry)
                    )
                });
            }
            Some(ic) => out.push(ic),
            None => {
                bad += 1;
                warnings.push_with(|| {
                    format!(
                        "ic entry {} ({}) ignored: expected PHI0,DPHI0 with numbers in [-{MAX_IC_ABS}, {MAX_IC_ABS}] (rad, rad/s)",
                        n + 1,
                        quote(entry)
                    )
                });
            }
        }
    }
    (!out.is_empty() || bad == 0).then_some(out)
}

/// A finite number, read as every front end reads one ([`parse_finite`]).
fn parse_f64(text: &str) -> Option<f64> {
    parse_finite(text, "").ok()
}

/// The shortest text that reads back to the same `f64`: Rust's shortest round-trip digits,
/// positional (`0.25`, `40`) or with an exponent (`1e-300`, never a `+`) where that is
/// shorter; `-0` written as `0`.
fn number(v: f64) -> String {
    let v = v + 0.0;
    let positional = format!("{v}");
    let exponent = format!("{v:e}");
    if exponent.len() < positional.len() {
        exponent
    } else {
        positional
    }
}

fn set<T>(slot: &mut T, value: T) {
    *slot = value;
}

fn flag(slot: &mut bool, key: &str, text: &str, warnings: &mut Warnings) {
    match text {
        "1" | "true" | "on" | "yes" => set(slot, true),
        "0" | "false" | "off" | "no" => set(slot, false),
        _ => warn(warnings, key, text, "allowed: 1 or 0"),
    }
}

fn warn(warnings: &mut Warnings, key: &str, text: &str, allowed: &str) {
    warnings.push_with(|| format!("{key}={} ignored: {allowed}", quote(text)));
}

/// Decodes `%XX` escapes. A `+` stays a `+` (not a space, as in form encoding): every value of
/// a link is a number or a name, where `+` can only be a sign (`1e+3`). Invalid escapes are
/// kept as they are; invalid UTF-8 becomes U+FFFD.
pub fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'%' if i + 2 < bytes.len() => match (hex(bytes[i + 1]), hex(bytes[i + 2])) {
                (Some(h), Some(l)) => {
                    out.push(h * 16 + l);
                    i += 2;
                }
                _ => out.push(b'%'),
            },
            b => out.push(b),
        }
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

fn hex(b: u8) -> Option<u8> {
    match b {
        b'0'..=b'9' => Some(b - b'0'),
        b'a'..=b'f' => Some(b - b'a' + 10),
        b'A'..=b'F' => Some(b - b'A' + 10),
        _ => None,
    }
}
