//! Shareable links: the app's state as a readable query string with the command line's names,
//! and back.
//!
//! `?preset=NAME&e=…&r=…&beta_deg=…&a=…&omega2=…&g=…&m=…&x0=…&ic=PHI0,DPHI0;PHI0,DPHI0`
//! plus view options (`frame=rotating`, `unwrapped=1`, `field=1`, `contours=0`, `dphi=1`,
//! `window=30`, `presentation=1`, `overlay=omega2`) and playback (`rate=2`, `paused=1`).
//!
//! Reading is forgiving: every malformed value is ignored on its own with a warning naming the
//! key and what is allowed, and the rest still applies. Writing is short and exact: the preset
//! nearest to the parameters, then only the fields that differ from it (numbers in Rust's
//! shortest round-trip form, so a link restores every digit); `ic` only where the trajectories
//! are not the preset's showcase ones; view options only where they differ from the defaults.

use crate::physics::{
    Coefficients, ParamField, Params, PhasePortrait, Preset, State, parse_in_range,
};
use crate::sim::{MAX_TRAJECTORIES, RATES, showcase_initial_conditions};
use crate::ui::ViewOptions;
use crate::ui::time_series::WINDOWS_S;

use super::Settings;

/// Largest |φ0| [rad] and |φ'0| [rad/s] a link may carry (the command line's range).
pub const MAX_IC_ABS: f64 = 1.0e6;

/// What a link describes: the settings and whether the simulation runs.
#[derive(Clone, Debug, PartialEq)]
pub struct LinkState {
    /// Parameters, initial conditions, view options and rate.
    pub settings: Settings,
    /// Whether the simulation runs (`paused=1` stops it).
    pub running: bool,
}

/// Reads a query string (with or without the leading `?`). Keys that are absent keep the
/// values of `base` (view options, rate) or the defaults (parameters: the figure-eight preset
/// unless `preset` says otherwise; trajectories: the parameters' showcase ones unless `ic`
/// is given). Returns the state and one warning per ignored key or value.
pub fn parse_query(query: &str, base: &Settings) -> (LinkState, Vec<String>) {
    let mut warnings = Vec::new();
    let mut pairs: Vec<(String, String)> = Vec::new();
    for part in query.trim_start_matches('?').split('&') {
        if part.is_empty() {
            continue;
        }
        let (key, value) = part.split_once('=').unwrap_or((part, ""));
        let (key, value) = (percent_decode(key), percent_decode(value));
        // A repeated key: the last one counts (as in a form that was edited).
        pairs.retain(|(k, _)| *k != key);
        pairs.push((key, value));
    }
    let get = |key: &str| {
        pairs
            .iter()
            .find(|(k, _)| k == key)
            .map(|(_, v)| v.as_str())
    };

    // Parameters: the preset first, then the fields over it, each on its own.
    let mut params = Preset::FigureEight.params();
    if let Some(name) = get("preset") {
        match Preset::from_name(name.trim()) {
            Some(p) => params = p.params(),
            None => warnings.push(format!(
                "preset={name} ignored: unknown preset; allowed: {}",
                preset_names()
            )),
        }
    }
    for field in ParamField::ALL {
        let key = field.name();
        let Some(text) = get(key) else { continue };
        match field.parse_value(text).map(|v| params.with(field, v)) {
            Ok(Ok(p)) => params = p,
            // The value was read in the field's range, so `with` accepts it.
            Ok(Err(e)) => warnings.push(format!("{key}={text} ignored: {e}")),
            Err(why) => warnings.push(format!("{key}={text} ignored: {why}")),
        }
    }
    match (get("beta_rad"), get(ParamField::Beta.name())) {
        (Some(text), None) => {
            let range = ParamField::Beta.range();
            let (min, max) = (range.min.to_radians(), range.max.to_radians());
            match parse_in_range(text, min, max, "rad")
                .map(|v| params.with(ParamField::Beta, v.to_degrees()))
            {
                Ok(Ok(p)) => params = p,
                Ok(Err(e)) => warnings.push(format!("beta_rad={text} ignored: {e}")),
                Err(why) => warnings.push(format!("beta_rad={text} ignored: {why}")),
            }
        }
        (Some(text), Some(_)) => {
            warnings.push(format!("beta_rad={text} ignored: beta_deg is given too"));
        }
        (None, _) => {}
    }

    let initial_conditions = match get("ic") {
        Some(text) => parse_initial_conditions(text, &mut warnings),
        None => showcase(&params),
    };

    let mut view = base.view.clone();
    let mut rate = base.rate;
    let mut running = true;
    for (key, text) in &pairs {
        let key = key.as_str();
        let text = text.as_str();
        match key {
            "preset" | "ic" | "beta_rad" => {}
            k if ParamField::ALL.iter().any(|f| f.name() == k) => {}
            "frame" => match text {
                "rotating" => set(&mut view.scene_rotating_frame, true),
                "inertial" => set(&mut view.scene_rotating_frame, false),
                _ => warn(&mut warnings, key, text, "allowed: rotating, inertial"),
            },
            "unwrapped" => flag(&mut view.unwrapped, key, text, &mut warnings),
            "field" => flag(&mut view.direction_field, key, text, &mut warnings),
            "contours" => flag(&mut view.contours, key, text, &mut warnings),
            "dphi" => flag(&mut view.show_dphi, key, text, &mut warnings),
            "presentation" => flag(&mut view.presentation, key, text, &mut warnings),
            "paused" => {
                let mut paused = !running;
                flag(&mut paused, key, text, &mut warnings);
                running = !paused;
            }
            "window" => match parse_f64(text).filter(|w| WINDOWS_S.contains(w)) {
                Some(w) => set(&mut view.time_window_s, w),
                None => warn(
                    &mut warnings,
                    key,
                    text,
                    &format!("allowed: {}", list(&WINDOWS_S, " s")),
                ),
            },
            "rate" => match parse_f64(text).filter(|r| RATES.contains(r)) {
                Some(r) => set(&mut rate, r),
                None => warn(
                    &mut warnings,
                    key,
                    text,
                    &format!("allowed: {}", list(&RATES, "")),
                ),
            },
            "overlay" => {
                if text == "none" {
                    set(&mut view.overlay, None)
                } else {
                    match ParamField::ALL.into_iter().find(|f| f.name() == text) {
                        Some(f) => set(&mut view.overlay, Some(f)),
                        None => warn(
                            &mut warnings,
                            key,
                            text,
                            "allowed: none or a parameter name (e, r, beta_deg, a, omega2, g, m, x0)",
                        ),
                    }
                }
            }
            _ => warnings.push(format!("{key} ignored: unknown key")),
        }
    }

    (
        LinkState {
            settings: Settings {
                params,
                initial_conditions,
                view,
                rate,
            },
            running,
        },
        warnings,
    )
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
    if v.scene_rotating_frame != d.scene_rotating_frame {
        let frame = if v.scene_rotating_frame {
            "rotating"
        } else {
            "inertial"
        };
        parts.push(format!("frame={frame}"));
    }
    for (key, value, default) in [
        ("unwrapped", v.unwrapped, d.unwrapped),
        ("field", v.direction_field, d.direction_field),
        ("contours", v.contours, d.contours),
        ("dphi", v.show_dphi, d.show_dphi),
        ("presentation", v.presentation, d.presentation),
    ] {
        if value != default {
            parts.push(format!("{key}={}", u8::from(value)));
        }
    }
    if v.time_window_s != d.time_window_s {
        parts.push(format!("window={}", number(v.time_window_s)));
    }
    if v.overlay != d.overlay {
        parts.push(format!(
            "overlay={}",
            v.overlay.map_or("none", ParamField::name)
        ));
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

fn parse_initial_conditions(text: &str, warnings: &mut Vec<String>) -> Vec<State> {
    let mut out = Vec::new();
    for (n, entry) in text.split(';').enumerate() {
        let entry = entry.trim();
        if entry.is_empty() {
            continue;
        }
        let parsed = entry.split_once(',').and_then(|(phi, dphi)| {
            let phi = parse_f64(phi).filter(|x| x.abs() <= MAX_IC_ABS)?;
            let dphi = parse_f64(dphi).filter(|x| x.abs() <= MAX_IC_ABS)?;
            Some(State::new(phi, dphi))
        });
        match parsed {
            Some(_) if out.len() >= MAX_TRAJECTORIES => {
                warnings.push(format!(
                    "ic entry {} ({entry}) ignored: at most {MAX_TRAJECTORIES} trajectories",
                    n + 1
                ));
            }
            Some(ic) => out.push(ic),
            None => warnings.push(format!(
                "ic entry {} ({entry}) ignored: expected PHI0,DPHI0 with numbers in [-{MAX_IC_ABS}, {MAX_IC_ABS}] (rad, rad/s)",
                n + 1
            )),
        }
    }
    out
}

fn parse_f64(text: &str) -> Option<f64> {
    text.trim().parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Rust's shortest representation that reads back to the same `f64`; `-0` written as `0`.
fn number(v: f64) -> String {
    format!("{}", v + 0.0)
}

fn set<T>(slot: &mut T, value: T) {
    *slot = value;
}

fn flag(slot: &mut bool, key: &str, text: &str, warnings: &mut Vec<String>) {
    match text {
        "1" | "true" | "on" | "yes" => set(slot, true),
        "0" | "false" | "off" | "no" => set(slot, false),
        _ => warn(warnings, key, text, "allowed: 1 or 0"),
    }
}

fn warn(warnings: &mut Vec<String>, key: &str, text: &str, allowed: &str) {
    warnings.push(format!("{key}={text} ignored: {allowed}"));
}

fn list(values: &[f64], unit: &str) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v}{unit}")).collect();
    items.join(", ")
}

fn preset_names() -> String {
    let names: Vec<&str> = Preset::ALL.iter().map(|p| p.name()).collect();
    names.join(", ")
}

/// Decodes `%XX` escapes and `+` (a space in form encoding). Invalid escapes are kept as they
/// are; invalid UTF-8 becomes U+FFFD.
pub fn percent_decode(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        match bytes[i] {
            b'+' => out.push(b' '),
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
