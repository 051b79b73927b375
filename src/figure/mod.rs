//! Figures and data of the plot views, without a window: SVG vector figures (drawn with
//! plotters' SVG backend; text stays `<text>`) and CSV of the trajectories, the equilibria
//! and the Poincaré section, for every motion of the support (constant ω2, a programme
//! ω2(t), a free support).
//!
//! Beside `ui` in the layering: both draw what `plots` models (the phase plane, V(φ) or
//! U_eff(φ1), φ(t) with φ2'(t) or ω2(t) and E(t), φ*(p), T(E)); this module reads `plots`,
//! `sim` and `physics`, never `ui`, `app` or egui, so the same code serves `gyrorotor
//! figure`, the app's Export menu, `window.gyrorotor.export()` and the web build.
//!
//! Every figure has axis labels with units, a title, and a caption with the equation of
//! motion, the parameters (e, r, β, a, ω2, g with units), the coefficients k_g, k_c, k_a and,
//! beyond the constant speed, the support's motion. Sizes are in SVG user units (= CSS px)
//! of the root element; plotters' SVG backend writes whole units, so the drawing is made 10×
//! finer inside a scaled group (coordinates to 0.1 px).

mod bifurcation;
mod chart;
pub mod csv;
mod model;
mod period_energy;
mod phase_plane;
mod poincare;
mod potential;
mod time_series;

use std::fmt;

use crate::physics::{ParamField, Params, Preset};
use crate::sim::Sim;

pub use crate::plots::{Theme, params_caption as caption_lines};
pub use chart::PlotMapping;
pub use csv::{
    DataKind, EQUILIBRIA_HEADER, FREE_EQUILIBRIA_HEADER, FREE_TRAJECTORIES_HEADER,
    PROGRAMME_EQUILIBRIA_HEADER, PROGRAMME_TRAJECTORIES_HEADER, SECTION_HEADER,
    TRAJECTORIES_HEADER, equilibria_csv, section_csv, shown_equilibria_csv, trajectories_csv,
};
pub use poincare::section_svg;

/// Default figure width [SVG user units = px].
pub const DEFAULT_WIDTH_PX: u32 = 800;
/// Default figure height [SVG user units = px].
pub const DEFAULT_HEIGHT_PX: u32 = 600;
/// Smallest width or height [px] (room for the caption and the axes' labels).
pub const MIN_SIZE_PX: u32 = 240;
/// Largest width or height [px].
pub const MAX_SIZE_PX: u32 = 8192;

/// A plot view that has a vector figure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FigureView {
    /// The phase plane (φ, φ'): contours, separatrices, equilibria, trajectories.
    PhasePlane,
    /// The potential V(φ) with the equilibria (and optionally the overlay family).
    Potential,
    /// The elongation φ(t) of the selected trajectory (and optionally φ'(t)).
    TimeSeries,
    /// The bifurcation diagram φ*(p) over one parameter's slider range.
    Bifurcation,
    /// The period–energy curves T(E) of every orbit family.
    PeriodEnergy,
}

impl FigureView {
    /// Every view, in the order the CLI lists them.
    pub const ALL: [Self; 5] = [
        Self::PhasePlane,
        Self::Potential,
        Self::TimeSeries,
        Self::Bifurcation,
        Self::PeriodEnergy,
    ];

    /// The name on the command line (`phase-plane`, `potential`, `time-series`,
    /// `bifurcation`, `period-energy`).
    pub fn name(self) -> &'static str {
        match self {
            Self::PhasePlane => "phase-plane",
            Self::Potential => "potential",
            Self::TimeSeries => "time-series",
            Self::Bifurcation => "bifurcation",
            Self::PeriodEnergy => "period-energy",
        }
    }

    /// The view named `name` (see [`Self::name`]).
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|v| v.name() == name)
    }

    /// The names of every view, comma-separated (for error messages).
    pub fn names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }

    /// The view's part of a file name (`phase`, `potential`, `elongation`, `bifurcation`,
    /// `period`): see [`default_file_name`].
    pub fn file_stem(self) -> &'static str {
        match self {
            Self::PhasePlane => "phase",
            Self::Potential => "potential",
            Self::TimeSeries => "elongation",
            Self::Bifurcation => "bifurcation",
            Self::PeriodEnergy => "period",
        }
    }

    /// The data a CSV of this view holds by default: the trajectories for the phase plane
    /// and φ(t), the equilibria for the others.
    pub fn default_data(self) -> DataKind {
        match self {
            Self::PhasePlane | Self::TimeSeries => DataKind::Trajectories,
            Self::Potential | Self::Bifurcation | Self::PeriodEnergy => DataKind::Equilibria,
        }
    }
}

/// What a figure shows beyond the simulation itself (the app's view options, by name).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FigureOptions {
    /// Width [px], in [[`MIN_SIZE_PX`], [`MAX_SIZE_PX`]].
    pub width_px: u32,
    /// Height [px], in [[`MIN_SIZE_PX`], [`MAX_SIZE_PX`]].
    pub height_px: u32,
    /// Potential: V for five values of this parameter over its slider range, labelled.
    pub overlay: Option<ParamField>,
    /// Bifurcation: the swept parameter (one of [`ParamField::MOTION`]).
    pub bifurcation_field: ParamField,
    /// Phase plane: only the last `trail_s` seconds of each trajectory [s]; `None`: the whole
    /// kept history.
    pub trail_s: Option<f64>,
    /// φ(t): only the last `time_window_s` seconds [s]; `None`: the whole kept history.
    pub time_window_s: Option<f64>,
    /// φ(t): φ'(t) too.
    pub show_dphi: bool,
    /// Phase plane: the energy contours (the separatrices are always drawn).
    pub show_contours: bool,
    /// The colours: light (print) by default; the app's exports take its theme.
    pub theme: Theme,
}

impl Default for FigureOptions {
    fn default() -> Self {
        Self {
            width_px: DEFAULT_WIDTH_PX,
            height_px: DEFAULT_HEIGHT_PX,
            overlay: None,
            bifurcation_field: ParamField::Omega2,
            trail_s: None,
            time_window_s: None,
            show_dphi: false,
            show_contours: true,
            theme: Theme::Light,
        }
    }
}

/// An SVG figure and where its plot lies in it.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The SVG document (UTF-8 text).
    pub svg: String,
    /// Plot coordinates → SVG user units, for the plot area of the figure.
    pub mapping: PlotMapping,
}

/// Why a figure could not be made.
#[derive(Clone, Debug, PartialEq)]
pub enum FigureError {
    /// A width or height outside [[`MIN_SIZE_PX`], [`MAX_SIZE_PX`]].
    Size {
        /// Width asked for [px].
        width_px: u32,
        /// Height asked for [px].
        height_px: u32,
    },
    /// φ(t) needs a selected trajectory.
    NoTrajectory,
    /// The bifurcation diagram's parameter does not enter the motion (m, x0).
    NotAMotionParameter(ParamField),
    /// The view is about the driven support's one degree of freedom (ω2 constant or
    /// programmed) and the support is free (as the app's view says).
    DrivenOnly(FigureView),
    /// The drawing backend failed (not expected for an SVG written to memory).
    Draw(String),
}

impl fmt::Display for FigureError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Size {
                width_px,
                height_px,
            } => write!(
                f,
                "a figure of {width_px} × {height_px} px: width and height must be in \
                 [{MIN_SIZE_PX}, {MAX_SIZE_PX}] px"
            ),
            Self::NoTrajectory => f.write_str("φ(t) needs a trajectory, and there is none"),
            Self::NotAMotionParameter(field) => {
                write!(
                    f,
                    "{field} does not enter the motion: no bifurcation diagram"
                )
            }
            Self::DrivenOnly(view) => write!(
                f,
                "{}: driven support only (it is about the driven support's one degree of \
                 freedom); with a free support export phase-plane, potential or time-series",
                view.name()
            ),
            Self::Draw(why) => write!(f, "the figure could not be drawn ({why})"),
        }
    }
}

impl std::error::Error for FigureError {}

/// The caption of a figure of `plots`: the simulation's lines ([`crate::plots::caption_lines`])
/// and each plot's note (which portrait or potential it shows), once each.
fn model_caption(sim: &Sim, plots: &[crate::plots::PlotModel]) -> Vec<String> {
    let mut lines = crate::plots::caption_lines(sim);
    for note in plots.iter().filter_map(|p| p.note.as_ref()) {
        if !lines.contains(note) {
            lines.push(note.clone());
        }
    }
    lines
}

/// A default name for a file of `stem` (a view's [`FigureView::file_stem`] or a
/// [`DataKind::name`]) at `params`: `gyrorotor-PRESET-STEM.EXTENSION`, with the preset's name
/// where the parameters are exactly a preset's, else `custom`
/// (`gyrorotor-figure-eight-phase.svg`, `gyrorotor-custom-trajectories.csv`).
pub fn default_file_name(params: &Params, stem: &str, extension: &str) -> String {
    let preset = Preset::ALL
        .into_iter()
        .find(|p| p.params() == *params)
        .map_or("custom", Preset::name);
    format!("gyrorotor-{preset}-{stem}.{extension}")
}

/// The figure's size within [[`MIN_SIZE_PX`], [`MAX_SIZE_PX`]] a side, or the error.
fn check_size(options: &FigureOptions) -> Result<(), FigureError> {
    let size_ok = |n: u32| (MIN_SIZE_PX..=MAX_SIZE_PX).contains(&n);
    if size_ok(options.width_px) && size_ok(options.height_px) {
        Ok(())
    } else {
        Err(FigureError::Size {
            width_px: options.width_px,
            height_px: options.height_px,
        })
    }
}

/// The SVG figure of `view` for the simulation as it stands (its parameters, portrait,
/// trajectories' kept histories and selection), as the app draws that view.
pub fn svg(view: FigureView, sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    check_size(options)?;
    let driven_only = matches!(view, FigureView::Bifurcation | FigureView::PeriodEnergy);
    if driven_only && sim.free_mode().is_some() {
        return Err(FigureError::DrivenOnly(view));
    }
    match view {
        FigureView::PhasePlane => phase_plane::figure(sim, options),
        FigureView::Potential => potential::figure(sim, options),
        FigureView::TimeSeries => time_series::figure(sim, options),
        FigureView::Bifurcation => bifurcation::figure(sim, options),
        FigureView::PeriodEnergy => period_energy::figure(sim, options),
    }
}
