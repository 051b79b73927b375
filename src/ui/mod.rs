//! The panels of the app, one file each (`*_ui` functions). They read the sim and the physics
//! and emit [`Intent`](crate::sim::Intent)s; they never change the simulation themselves.

pub mod bifurcation;
pub mod controls;
pub mod help;
pub mod lambda_psi;
pub mod params;
pub mod period_energy;
pub mod phase_plane;
pub mod plot_background;
pub mod plot_cache;
pub mod potential;
pub mod scene_view;
pub mod theme;
pub mod time_series;

use crate::physics::ParamField;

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
        }
    }
}

/// Interaction state of the panels (not persisted).
#[derive(Clone, Debug, Default)]
pub struct UiState {
    /// Index of the trajectory whose initial condition is being dragged.
    pub dragging: Option<usize>,
    /// The time under the cursor in the time series, shown in the other plots.
    pub hover_t_s: Option<f64>,
    /// Whether the help overlay is open.
    pub help_open: bool,
    /// Whether the phase plane fits itself to the portrait (until the user zooms).
    pub phase_manual_bounds: bool,
    /// Text being typed into the parameter fields, and the reason it was refused.
    pub param_text: params::ParamEditor,
    /// The phase plane's transform of the last frame (screen ↔ plot).
    pub phase_transform: Option<egui_plot::PlotTransform>,
    /// Screen rectangles of the last frame, for the layout query and tests.
    pub potential_rect: Option<eframe::egui::Rect>,
    /// The time series' rectangle.
    pub time_series_rect: Option<eframe::egui::Rect>,
    /// The area of the 3D scene.
    pub scene_rect: Option<eframe::egui::Rect>,
    /// The 3D camera's orbit offsets.
    pub orbit: scene_view::Orbit,
    /// The (λ, ψ) map's own state (trace, drag).
    pub lambda_psi: lambda_psi::LambdaPsiView,
    /// The period–energy view's own state (its curves for the current parameters).
    pub period_energy: period_energy::PeriodEnergyView,
    /// The bifurcation diagram's own state (parameter swept, diagram).
    pub bifurcation: bifurcation::BifurcationView,
    /// Which view the lower right panel shows.
    pub lower_view: LowerView,
}

/// The views the lower right panel can show.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LowerView {
    /// The potential V(φ).
    #[default]
    Potential,
    /// The period–energy families T(E).
    PeriodEnergy,
    /// The bifurcation diagram φ*(p).
    Bifurcation,
}

/// Labels of the parameter fields, with units, as shown on the sliders.
pub fn field_label(field: ParamField) -> &'static str {
    match field {
        ParamField::E => "e [m]",
        ParamField::R => "r [m]",
        ParamField::Beta => "β [deg]",
        ParamField::A => "a [m]",
        ParamField::Omega2 => "ω2 [rad/s]",
        ParamField::G => "g [m/s²]",
        ParamField::M => "m [kg]",
        ParamField::X0 => "x0 [m]",
    }
}

/// Formats an optional number, "—" where undefined.
pub fn optional(v: Option<f64>, decimals: usize) -> String {
    // + 0.0 turns −0 into 0: "ψ = -0.00000" would be noise.
    v.map_or_else(|| "—".to_owned(), |x| format!("{:.decimals$}", x + 0.0))
}
