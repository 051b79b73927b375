//! The controls row on top of the window: play/pause, step, reset, clear and the playback
//! rate; the view options; the named layouts and the views menu; the Export menu and "copy
//! link"; and under it the numerical-honesty read-out (integrator, step, energy drift, why
//! playback is slowed).

use eframe::egui;

use super::ViewOptions;
use super::export::{ExportRequest, export_menu_ui};
use super::help::{Action, key_label};
use super::layout::{NamedLayout, ViewKind};
use crate::plots::Theme;
use crate::sim::{DT_S, Intent, RATES, Sim, Trajectory};

/// The integrator's step: "1 ms", or "21.3 µs (47 per ms)" where a tick is split.
fn step_label(step_s: f64) -> String {
    let per_ms = (DT_S / step_s).round();
    if per_ms <= 1.0 {
        format!("{} ms", DT_S * 1e3)
    } else {
        format!("{:.3} µs ({per_ms} per ms)", step_s * 1e6)
    }
}

fn rate_label(rate: f64) -> String {
    if rate >= 1.0 {
        format!("×{rate}")
    } else {
        format!("×1/{}", (1.0 / rate).round())
    }
}

/// The "copy link" control, where the front end can make links (the web page).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct LinkControl {
    /// Whether to show it.
    pub available: bool,
    /// Whether a link was copied a moment ago (shown as "copied").
    pub just_copied: bool,
}

/// The menus of the controls row beyond the simulation's own controls.
pub struct Menus<'a> {
    /// The "copy link" control.
    pub link: LinkControl,
    /// The views shown in the last frame (the Export menu offers each).
    pub shown_views: &'a [ViewKind],
    /// Where the Export menu puts what it is asked for.
    pub exports: &'a mut Vec<ExportRequest>,
}

/// Each view, to open (beside the others) or close.
fn views_menu_ui(ui: &mut egui::Ui, view: &mut ViewOptions, free_support: bool) {
    for kind in ViewKind::ALL {
        let mut open = view.layout.contains(kind);
        if ui
            .checkbox(&mut open, kind.tab_title(free_support))
            .changed()
        {
            view.layout = view.layout.toggled(kind);
        }
    }
}

/// The controls row and the read-out under it. Returns whether "copy link" was clicked.
pub fn controls_ui(
    ui: &mut egui::Ui,
    sim: &Sim,
    view: &mut ViewOptions,
    intents: &mut Vec<Intent>,
    menus: Menus<'_>,
) -> bool {
    let mut copy_link = false;
    ui.horizontal_wrapped(|ui| {
        playback_ui(ui, sim, intents);
        ui.separator();
        toggles_ui(ui, view);
        ui.separator();
        layout_ui(ui, sim, view);
        ui.separator();
        copy_link = menus_ui(ui, sim, menus);
    });
    readout_ui(ui, sim);
    copy_link
}

/// Play/pause, step, reset, clear and the playback rate (the hover texts name their keys).
fn playback_ui(ui: &mut egui::Ui, sim: &Sim, intents: &mut Vec<Intent>) {
    let running = sim.is_running();
    if ui
        .button(if running { "Pause" } else { "Play" })
        .on_hover_text(key_label(Action::PlayPause))
        .clicked()
    {
        intents.push(Intent::SetRunning(!running));
    }
    if ui
        .add_enabled(!running, egui::Button::new("Step"))
        .on_hover_text(format!("Advance 10 ms ({})", key_label(Action::Step)))
        .clicked()
    {
        intents.push(Intent::Step);
    }
    if ui
        .button("Reset")
        .on_hover_text(format!(
            "{}: every trajectory back to its start",
            key_label(Action::Reset)
        ))
        .clicked()
    {
        intents.push(Intent::Reset);
    }
    if ui
        .button("Clear")
        .on_hover_text(format!(
            "{}: remove every trajectory",
            key_label(Action::Clear)
        ))
        .clicked()
    {
        intents.push(Intent::Clear);
    }
    ui.separator();
    ui.label("rate");
    let mut rate = sim.rate();
    egui::ComboBox::from_id_salt("rate")
        .selected_text(rate_label(rate))
        .show_ui(ui, |ui| {
            for r in RATES {
                ui.selectable_value(&mut rate, r, rate_label(r));
            }
        })
        .response
        .widget_info(|| super::combo_info("playback rate"));
    if rate != sim.rate() {
        intents.push(Intent::SetRate(rate));
    }
}

/// The view options' checkboxes.
fn toggles_ui(ui: &mut egui::Ui, view: &mut ViewOptions) {
    let phase_plane = &mut view.phase_plane;
    ui.checkbox(&mut phase_plane.unwrapped, "unwrapped φ");
    ui.checkbox(&mut phase_plane.contours, "contours");
    ui.checkbox(&mut phase_plane.direction_field, "direction field");
    let presentation = format!("presentation ({})", key_label(Action::TogglePresentation));
    ui.checkbox(&mut view.presentation, presentation);
    theme_ui(ui, &mut view.theme);
}

/// The theme's combo box: dark, light (printing, bright rooms), projector.
fn theme_ui(ui: &mut egui::Ui, theme: &mut Theme) {
    let response = egui::ComboBox::from_id_salt("theme")
        .selected_text(format!("theme: {}", theme.name()))
        .show_ui(ui, |ui| {
            for t in Theme::ALL {
                ui.selectable_value(theme, t, t.name())
                    .on_hover_text(theme_description(t));
            }
        })
        .response;
    response.widget_info(|| super::combo_info("theme"));
    response.on_hover_text("The colours of the app and of its exported figures");
}

/// What a theme is for.
fn theme_description(theme: Theme) -> &'static str {
    match theme {
        Theme::Dark => "light curves on near-black",
        Theme::Light => "dark curves on white: printing and bright rooms",
        Theme::Projector => "a hall's projector: white, black text, thick curves, large text",
    }
}

/// The named layouts and the views menu.
fn layout_ui(ui: &mut egui::Ui, sim: &Sim, view: &mut ViewOptions) {
    ui.label("layout");
    for named in NamedLayout::ALL {
        let current = view.layout.named() == Some(named);
        if ui
            .selectable_label(current, named.name())
            .on_hover_text(named.description())
            .clicked()
        {
            view.layout = named.layout();
        }
    }
    ui.menu_button("views", |ui| {
        views_menu_ui(ui, view, sim.free_mode().is_some());
    })
    .response
    .on_hover_text("Open or close each view; drag a view by its tab to move or split");
}

/// The Export menu and "copy link"; returns whether "copy link" was clicked.
fn menus_ui(ui: &mut egui::Ui, sim: &Sim, menus: Menus<'_>) -> bool {
    let Menus {
        link,
        shown_views,
        exports,
    } = menus;
    ui.menu_button("Export", |ui| {
        export_menu_ui(
            ui,
            shown_views,
            sim.selected().is_some(),
            sim.free_mode().is_some(),
            exports,
        );
    })
    .response
    .on_hover_text("Save the window or a view as PNG, a plot as SVG, the numbers as CSV");
    let mut copy_link = false;
    if link.available {
        ui.separator();
        copy_link = ui
            .button("copy link")
            .on_hover_text("Copy a link to this state (parameters, trajectories, view)")
            .clicked();
        if link.just_copied {
            ui.weak("copied");
        }
    }
    copy_link
}

/// The controls' read-out with a free support: the integrator and the selected trajectory's
/// two invariants with their relative drifts (`None` with a driven support).
fn free_readout(sim: &Sim, step: &str) -> Option<String> {
    let free = sim.free_mode()?;
    let f = sim.selected_free();
    let or_dash = |v: Option<String>| v.unwrap_or_else(|| "—".to_owned());
    Some(format!(
        "Integrator: Gauss–Legendre symplectic, 4th order (free support, J2 = {} kg m²), step {step} · selected trajectory: E = {} J, |ΔE|/scale {} · p2 = {} kg m²/s, |Δp2|/scale {} · t = {:.2} s · {} trajectories",
        free.j2_kg_m2(),
        or_dash(f.map(|f| format!("{:.6}", f.energy0_j()))),
        or_dash(f.map(|f| format!("{:.1e}", f.energy_drift()))),
        or_dash(f.map(|f| format!("{:.6}", f.p2()))),
        or_dash(f.map(|f| format!("{:.1e}", f.p2_drift()))),
        f.map_or(0.0, |f| f.t_s()),
        sim.trajectories().len()
    ))
}

/// The numerical-honesty read-out under the row: the integrator, its step, the selected
/// trajectory's energy drift and time, and why playback is slowed where it is.
fn readout_ui(ui: &mut egui::Ui, sim: &Sim) {
    let selected = sim.selected_trajectory();
    let drift = selected.map(|t| t.energy_drift(&sim.portrait().coefficients));
    let step_s = selected.map_or_else(|| sim.step_s(), Trajectory::live_step_s);
    if let Some(text) = free_readout(sim, &step_label(step_s)) {
        ui.label(egui::RichText::new(text).small());
    } else {
        ui.label(
        egui::RichText::new(format!(
            "Integrator: force-gradient symplectic, 4th order, step {} · |ΔE|/scale of the selected trajectory: {} · t = {:.2} s · {} trajectories",
            step_label(step_s),
            drift.map_or("—".to_owned(), |d| format!("{d:.1e}")),
            selected.map_or(0.0, |t| t.t_s()),
            sim.trajectories().len()
        ))
        .small(),
    );
    }
    if let Some(slow) = sim.slowdown() {
        ui.label(
            egui::RichText::new(format!(
                "Playback slowed to ×{:.3} of the asked {}: these parameters need {} integrator steps per ms (all trajectories), more than a frame can take; the motion itself is unchanged.",
                slow.effective_rate,
                rate_label(slow.requested_rate),
                slow.substeps_per_tick
            ))
            .small()
            .color(ui.visuals().warn_fg_color),
        );
    }
}
