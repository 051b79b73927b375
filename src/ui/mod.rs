//! The panels of the app, one file each (`*_ui` functions). They read the sim and the physics
//! and emit [`Intent`](crate::sim::Intent)s; they never change the simulation themselves.

pub mod a11y;
pub mod atlas;
pub mod axes;
pub mod bifurcation;
pub mod bookmarks;
pub mod controls;
pub mod drive;
pub mod export;
pub mod frame_budget;
pub mod help;
pub mod keyboard;
pub mod lambda_psi;
pub mod layout;
pub mod params;
pub mod period_energy;
pub mod phase_plane;
pub mod plot_background;
pub mod plot_cache;
pub mod plot_items;
pub mod poincare;
pub mod potential;
pub mod scene_view;
pub mod support_editor;
pub mod theme;
pub mod time_series;
pub mod typed_start;
pub mod view;
pub mod views;

/// What a screen reader (and a test's query) calls a combo box that shows only its value.
pub fn combo_info(name: &str) -> eframe::egui::WidgetInfo {
    eframe::egui::WidgetInfo::labeled(eframe::egui::Role::ComboBox, true, name)
}

/// View options the user chose (persisted with the settings, carried by links): each view's
/// own options, which only its view reads and changes (the 3D trail follows the phase
/// plane's trail length), and the app's display (presentation mode, layout). The saved JSON
/// keeps one flat object, the keys of today (each part is flattened into it).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ViewOptions {
    /// The phase plane's options.
    #[serde(flatten)]
    pub phase_plane: phase_plane::PhasePlaneOptions,
    /// The time series' options.
    #[serde(flatten)]
    pub time_series: time_series::TimeSeriesOptions,
    /// The potential view's options.
    #[serde(flatten)]
    pub potential: potential::PotentialOptions,
    /// The 3D view's options.
    #[serde(flatten)]
    pub scene: scene_view::SceneOptions,
    /// Presentation mode: larger text, thicker lines (in the dark theme: black, white text).
    pub presentation: bool,
    /// The theme: dark, light (printing, bright rooms) or projector.
    pub theme: crate::plots::Theme,
    /// The arrangement of the views.
    pub layout: layout::Layout,
}

pub use crate::plots::ranges::field_label;

/// Formats an optional number, "—" where undefined.
pub fn optional(v: Option<f64>, decimals: usize) -> String {
    // + 0.0 turns −0 into 0: "ψ = -0.00000" would be noise.
    v.map_or_else(|| "—".to_owned(), |x| format!("{:.decimals$}", x + 0.0))
}
