//! Saved settings read back field by field: each field is checked as a link checks it (the
//! parameters' ranges, the time windows and rates offered, initial conditions a link can
//! carry), and a bad field falls back on its default on its own, named in the notice. The
//! stored form is [`Settings`]' JSON (`serde::Serialize`).

use serde_json::{Map, Value};

use crate::physics::fields;
use crate::physics::free_support::{DEFAULT_J2_KG_M2, Support};
use crate::physics::{Drive, ParamField, Params, State};
use crate::plots::Theme;
use crate::sim::MAX_TRAJECTORIES;
use crate::sim::trajectory::HISTORY_SPAN_S;
use crate::ui::ViewOptions;
use crate::ui::layout::{Layout, allowed_layouts};
use crate::ui::phase_plane::PhasePlaneOptions;
use crate::ui::potential::PotentialOptions;
use crate::ui::scene_view::{SceneOptions, SceneOverlays};
use crate::ui::time_series::TimeSeriesOptions;

use super::Settings;
use super::link::{
    ALLOWED_OVERLAYS, MAX_IC_ABS, allowed_rates, allowed_time_windows, is_initial_condition,
    is_rate, is_time_window_s,
};
use super::warnings::{Warnings, quote, quote_json};

/// Restores settings from their stored JSON: `(settings, notice)`. Each field that cannot be
/// used (unreadable, out of its range, not one of the values offered) is replaced by its
/// default on its own, and the notice names it; text that is not JSON gives the defaults.
/// Absent view options and rate take their defaults silently (older saves lack them).
pub fn settings_from_storage(stored: Option<&str>) -> (Settings, Option<String>) {
    let Some(text) = stored else {
        return (Settings::default(), None);
    };
    let object = match serde_json::from_str::<Value>(text) {
        Ok(Value::Object(object)) => object,
        Ok(other) => {
            let notice = format!(
                "Saved settings could not be read (expected an object, got {}); defaults loaded.",
                quote_json(&other)
            );
            return (Settings::default(), Some(notice));
        }
        Err(e) => {
            let notice = format!("Saved settings could not be read ({e}); defaults loaded.");
            return (Settings::default(), Some(notice));
        }
    };
    let mut warnings = Warnings::new();
    let params = read_params(object.get("params"), &mut warnings);
    let initial_conditions = match object.get("initial_conditions") {
        Some(Value::Array(items)) => read_initial_conditions(items, &mut warnings),
        other => {
            ignored(
                &mut warnings,
                "initial_conditions",
                other,
                "expected an array",
            );
            Settings::showcase(params).initial_conditions
        }
    };
    let view = match object.get("view") {
        None => ViewOptions::default(),
        Some(Value::Object(view)) => read_view(view, &mut warnings),
        Some(other) => {
            ignored(&mut warnings, "view", Some(other), "expected an object");
            ViewOptions::default()
        }
    };
    let rate = match object.get("rate") {
        None => 1.0,
        Some(v) => match v.as_f64().filter(|&r| is_rate(r)) {
            Some(r) => r,
            None => {
                ignored(&mut warnings, "rate", Some(v), &allowed_rates());
                1.0
            }
        },
    };
    let support = read_support(&object, &mut warnings);
    let drive = read_drive(object.get("drive"), support, &mut warnings);
    let settings = Settings {
        params,
        initial_conditions,
        view,
        rate,
        support,
        drive,
    };
    let notice = (!warnings.is_empty()).then(|| {
        format!(
            "Saved settings: {}; defaults used for {}.",
            warnings.joined(),
            if warnings.len() == 1 { "it" } else { "these" }
        )
    });
    (settings, notice)
}

/// The support: `"support": "driven"` (or absent, as in older saves), or `"support": "free"`
/// with `"j2_kg_m2"` in its range (absent: the default J2). A bad J2 keeps the free support
/// at the default J2; a bad `support` gives the driven one.
fn read_support(object: &Map<String, Value>, warnings: &mut Warnings) -> Support {
    let j2 = object.get("j2_kg_m2");
    match object.get("support") {
        None => Support::Driven,
        Some(Value::String(s)) if s == "driven" => Support::Driven,
        Some(Value::String(s)) if s == "free" => {
            let checked = match j2 {
                None => Ok(DEFAULT_J2_KG_M2),
                Some(v) => fields::J2
                    .check_number(v.as_f64())
                    .map_err(|e| e.to_string()),
            };
            let j2_kg_m2 = checked.unwrap_or_else(|why| {
                ignored(warnings, "j2_kg_m2", j2, &why);
                DEFAULT_J2_KG_M2
            });
            Support::Free { j2_kg_m2 }
        }
        other => {
            ignored(warnings, "support", other, "allowed: driven, free");
            Support::Driven
        }
    }
}

/// The speed programme: absent (older saves) or `{"kind": "constant"}` is constant; a ramp or
/// modulation with every number in its range is used, anything else falls back on the
/// constant speed with a warning (as does a programme beside a free support).
fn read_drive(value: Option<&Value>, support: Support, warnings: &mut Warnings) -> Drive {
    let Some(v) = value else {
        return Drive::Constant;
    };
    let parsed = serde_json::from_value::<Drive>(v.clone())
        .map_err(|e| format!("expected {{kind: constant | ramp | modulated, …}} ({e})"))
        .and_then(|d| d.validate().map_err(|e| e.to_string()));
    match parsed {
        Ok(d) if !d.is_constant() && matches!(support, Support::Free { .. }) => {
            ignored(
                warnings,
                "drive",
                Some(v),
                "a free support has no programme",
            );
            Drive::Constant
        }
        Ok(d) => d,
        Err(why) => {
            ignored(warnings, "drive", Some(v), &why);
            Drive::Constant
        }
    }
}

/// Each field over the default parameters (the figure-eight preset), on its own.
fn read_params(value: Option<&Value>, warnings: &mut Warnings) -> Params {
    let mut params = Params::default();
    let Some(Value::Object(fields)) = value else {
        ignored(warnings, "params", value, "expected an object");
        return params;
    };
    for field in ParamField::ALL {
        let key = field.name();
        let v = fields.get(key);
        let checked = field.field().check_number(v.and_then(Value::as_f64));
        match checked
            .map_err(|e| e.to_string())
            .and_then(|x| params.with(field, x).map_err(|e| e.to_string()))
        {
            Ok(p) => params = p,
            Err(why) => ignored(warnings, &format!("params.{key}"), v, &why),
        }
    }
    params
}

fn read_initial_conditions(items: &[Value], warnings: &mut Warnings) -> Vec<State> {
    let mut out = Vec::new();
    for (n, item) in items.iter().enumerate() {
        let ic = serde_json::from_value::<State>(item.clone())
            .ok()
            .filter(|&ic| is_initial_condition(ic));
        match ic {
            Some(_) if out.len() >= MAX_TRAJECTORIES => ignored(
                warnings,
                &format!("initial_conditions[{n}]"),
                Some(item),
                &format!("at most {MAX_TRAJECTORIES} trajectories"),
            ),
            Some(ic) => out.push(ic),
            None => ignored(
                warnings,
                &format!("initial_conditions[{n}]"),
                Some(item),
                &format!(
                    "expected {{phi_rad, dphi_rad_per_s}} with numbers in [-{MAX_IC_ABS}, {MAX_IC_ABS}]"
                ),
            ),
        }
    }
    out
}

fn read_view(view: &Map<String, Value>, warnings: &mut Warnings) -> ViewOptions {
    let d = ViewOptions::default();
    let mut flag = |key: &str, default: bool| match view.get(key) {
        None => default,
        Some(v) => v.as_bool().unwrap_or_else(|| {
            ignored(
                warnings,
                &format!("view.{key}"),
                Some(v),
                "expected true or false",
            );
            default
        }),
    };
    let unwrapped = flag("unwrapped", d.phase_plane.unwrapped);
    let direction_field = flag("direction_field", d.phase_plane.direction_field);
    let contours = flag("contours", d.phase_plane.contours);
    let show_dphi = flag("show_dphi", d.time_series.show_dphi);
    let presentation = flag("presentation", d.presentation);
    let rotating_frame = flag("scene_rotating_frame", d.scene.rotating_frame);
    let scene_overlays = read_scene_overlays(view.get("scene_overlays"), warnings);
    let mut number =
        |key: &str, default: f64, valid: &dyn Fn(f64) -> bool, allowed: &str| match view.get(key) {
            None => default,
            Some(v) => v.as_f64().filter(|&x| valid(x)).unwrap_or_else(|| {
                ignored(warnings, &format!("view.{key}"), Some(v), allowed);
                default
            }),
        };
    let time_window_s = number(
        "time_window_s",
        d.time_series.time_window_s,
        &is_time_window_s,
        &allowed_time_windows(),
    );
    let trail_s = number(
        "trail_s",
        d.phase_plane.trail_s,
        &|t| t > 0.0 && t <= HISTORY_SPAN_S,
        &format!("allowed: more than 0 and at most {HISTORY_SPAN_S} s"),
    );
    let overlay = match view.get("overlay") {
        None => d.potential.overlay,
        Some(v) => serde_json::from_value::<Option<ParamField>>(v.clone()).unwrap_or_else(|_| {
            ignored(warnings, "view.overlay", Some(v), ALLOWED_OVERLAYS);
            d.potential.overlay
        }),
    };
    let theme = match view.get("theme") {
        None => d.theme,
        Some(v) => match v.as_str().map(Theme::parse) {
            Some(Ok(theme)) => theme,
            Some(Err(why)) => {
                ignored(warnings, "view.theme", Some(v), &why);
                d.theme
            }
            None => {
                ignored(
                    warnings,
                    "view.theme",
                    Some(v),
                    "allowed: dark, light, projector",
                );
                d.theme
            }
        },
    };
    let layout = match view.get("layout") {
        None => d.layout,
        Some(v) => match v.as_str().map(Layout::parse) {
            Some(Ok(layout)) => layout,
            Some(Err(why)) => {
                ignored(warnings, "view.layout", Some(v), &why);
                d.layout
            }
            None => {
                ignored(warnings, "view.layout", Some(v), &allowed_layouts());
                d.layout
            }
        },
    };
    ViewOptions {
        phase_plane: PhasePlaneOptions {
            unwrapped,
            direction_field,
            contours,
            trail_s,
        },
        time_series: TimeSeriesOptions {
            show_dphi,
            time_window_s,
        },
        potential: PotentialOptions { overlay },
        scene: SceneOptions {
            rotating_frame,
            overlays: scene_overlays,
        },
        presentation,
        theme,
        layout,
    }
}

/// The 3D view's overlays: each flag on its own (absent: its default).
fn read_scene_overlays(value: Option<&Value>, warnings: &mut Warnings) -> SceneOverlays {
    let mut overlays = SceneOverlays::default();
    match value {
        None => {}
        Some(Value::Object(fields)) => {
            for key in SceneOverlays::KEYS {
                let (Some(v), Some(flag)) = (fields.get(key), overlays.flag_mut(key)) else {
                    continue;
                };
                match v.as_bool() {
                    Some(b) => *flag = b,
                    None => ignored(
                        warnings,
                        &format!("view.scene_overlays.{key}"),
                        Some(v),
                        "expected true or false",
                    ),
                }
            }
        }
        Some(other) => ignored(
            warnings,
            "view.scene_overlays",
            Some(other),
            "expected an object",
        ),
    }
    overlays
}

/// "`key` = `value` ignored: `why`" (or "`key` missing: `why`").
fn ignored(warnings: &mut Warnings, key: &str, value: Option<&Value>, why: &str) {
    warnings.push_with(|| match value {
        Some(v) => format!("{} = {} ignored: {why}", quote(key), quote_json(v)),
        None => format!("{} missing: {why}", quote(key)),
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The keys of [`ViewOptions`]' JSON that [`read_view`] reads.
    const VIEW_KEYS: [&str; 12] = [
        "layout",
        "theme",
        "unwrapped",
        "direction_field",
        "contours",
        "show_dphi",
        "time_window_s",
        "trail_s",
        "presentation",
        "overlay",
        "scene_rotating_frame",
        "scene_overlays",
    ];

    #[test]
    fn the_overlays_are_read_flag_by_flag() {
        let stored = |overlays: Value| {
            let mut settings = serde_json::to_value(Settings::default()).unwrap();
            settings["view"]["scene_overlays"] = overlays;
            settings.to_string()
        };
        let text = stored(serde_json::json!({"trail": true, "axes": "yes", "phi_arc": true}));
        let (settings, notice) = settings_from_storage(Some(&text));
        let o = settings.view.scene.overlays;
        assert!(o.trail && o.phi_arc, "{o:?}");
        assert_eq!(
            o.axes,
            SceneOverlays::default().axes,
            "a bad flag: its default"
        );
        assert_eq!(
            o.energy_bar,
            SceneOverlays::default().energy_bar,
            "absent: default"
        );
        let notice = notice.unwrap_or_default();
        assert!(
            notice.contains("view.scene_overlays.axes") && notice.contains("\"yes\""),
            "{notice}"
        );
        let (settings, notice) = settings_from_storage(Some(&stored(serde_json::json!(3))));
        assert_eq!(settings.view.scene.overlays, SceneOverlays::default());
        assert!(notice.unwrap_or_default().contains("view.scene_overlays"));
        // Every flag set comes back.
        let all = serde_json::json!({"trail": true, "axes": true, "phi_arc": true,
            "omega_arrows": true, "energy_bar": false});
        let (settings, notice) = settings_from_storage(Some(&stored(all)));
        assert_eq!(notice, None);
        let o = settings.view.scene.overlays;
        assert!(o.trail && o.axes && o.phi_arc && o.omega_arrows && !o.energy_bar);
    }

    #[test]
    fn every_key_of_the_view_options_is_read() {
        let json = serde_json::to_value(ViewOptions::default()).ok();
        let keys: Vec<&str> = json
            .as_ref()
            .and_then(Value::as_object)
            .map(|o| o.keys().map(String::as_str).collect())
            .unwrap_or_default();
        let mut expected = VIEW_KEYS.to_vec();
        expected.sort_unstable();
        let mut keys = keys;
        keys.sort_unstable();
        assert_eq!(keys, expected, "a new view option needs its reader here");
    }
}
