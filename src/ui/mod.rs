//! The panels of the app, one file each (`*_ui` functions). They read the sim and the physics
//! and emit [`Intent`](crate::sim::Intent)s; they never change the simulation themselves.

pub mod atlas;
pub mod axes;
pub mod bifurcation;
pub mod bookmarks;
pub mod controls;
pub mod drive;
pub mod export;
pub mod frame_budget;
pub mod free_support;
pub mod help;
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
pub mod view;
pub mod views;

use crate::physics::ParamField;

/// What a screen reader (and a test's query) calls a combo box that shows only its value.
pub fn combo_info(name: &str) -> eframe::egui::WidgetInfo {
    eframe::egui::WidgetInfo::labeled(eframe::egui::Role::ComboBox, true, name)
}

/// View options the user chose (persisted with the settings).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct ViewOptions {
    /// Phase plane with φ unwrapped (continuous) instead of one turn [−π, π].
    pub unwrapped: bool,
    /// Draw the direction field (φ', φ'') on a grid.
    pub direction_field: bool,
    /// Draw the family of energy contours.
    pub contours: bool,
    /// Also plot φ'(t) in the time series.
    pub show_dphi: bool,
    /// Width of the time-series window [s].
    pub time_window_s: f64,
    /// Length of the trails in the phase plane [s].
    pub trail_s: f64,
    /// Presentation mode: larger text, thicker lines, high contrast.
    pub presentation: bool,
    /// Overlay V(φ) for several values of this parameter.
    pub overlay: Option<ParamField>,
    /// 3D view in the rotating frame of the support (else the inertial frame).
    pub scene_rotating_frame: bool,
    /// The 3D view's overlays and energy bar.
    pub scene_overlays: scene_view::SceneOverlays,
    /// The arrangement of the views.
    pub layout: layout::Layout,
}

impl Default for ViewOptions {
    fn default() -> Self {
        Self {
            unwrapped: false,
            direction_field: false,
            contours: true,
            show_dphi: false,
            time_window_s: 10.0,
            trail_s: 4.0,
            presentation: false,
            overlay: None,
            scene_rotating_frame: false,
            scene_overlays: scene_view::SceneOverlays::default(),
            layout: layout::Layout::default(),
        }
    }
}

pub use crate::plots::ranges::field_label;

/// Formats an optional number, "—" where undefined.
pub fn optional(v: Option<f64>, decimals: usize) -> String {
    // + 0.0 turns −0 into 0: "ψ = -0.00000" would be noise.
    v.map_or_else(|| "—".to_owned(), |x| format!("{:.decimals$}", x + 0.0))
}
