//! What each plot view shows, for every motion of the support, with no egui and no plotters:
//! curves, markers, labels, colours (by role), axis ranges. `ui` draws a model with egui_plot,
//! `figure` with plotters' SVG backend; neither recomputes what is in it.
//!
//! A [`PlotModel`] is a list of [`Item`]s on one pair of axes. The views' builders
//! ([`phase_plane`], [`potential`], [`time_series`], [`poincare`]) read the simulation (`sim`) and `physics`
//! and match on the support's motion there — constant ω2, a programme ω2(t), a free support —
//! so that every front end shows the same thing in each.
//!
//! Layering: reads `physics` and `sim`; never `ui`, `figure`, `app`, egui or plotters.

pub mod bifurcation;
pub mod describe;
pub mod palette;
pub mod period_energy;
pub mod phase_plane;
pub mod poincare;
pub mod potential;
pub mod ranges;
pub mod time_series;

pub use palette::{Rgb, Role, Theme};

use crate::physics::free_support::Support;
use crate::physics::{Coefficients, EquilibriumKind, Params};
use crate::sim::Sim;

/// A marker's shape.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// ○ or ● (a centre, a trajectory's state now).
    Circle,
    /// × (a saddle).
    Cross,
    /// ◇ (a degenerate equilibrium, the time cursor).
    Diamond,
    /// □ (a trajectory's start).
    Square,
}

impl Shape {
    /// The shape and fill of an equilibrium's marker: ○ a centre, × a saddle, ◇ a degenerate
    /// one.
    pub fn of_equilibrium(kind: EquilibriumKind) -> (Self, bool) {
        match kind {
            EquilibriumKind::Center => (Self::Circle, false),
            EquilibriumKind::Saddle => (Self::Cross, true),
            EquilibriumKind::Degenerate => (Self::Diamond, false),
        }
    }
}

/// One thing drawn on a plot. Widths and sizes are in points of the app's normal palette
/// (an SVG takes them as px; the presentation mode widens a trajectory's lines by its
/// line width over [`BASE_LINE_WIDTH_PT`], the separatrices and the potential by the
/// difference, and enlarges every marker by its radius less [`BASE_MARKER_RADIUS_PT`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A polyline.
    Line {
        /// Its legend entry (`None`: not in the legend).
        label: Option<String>,
        /// Its points (x, y).
        points: Vec<[f64; 2]>,
        /// Its colour.
        role: Role,
        /// Its width [pt].
        width_pt: f64,
        /// Dashed.
        dashed: bool,
    },
    /// Markers, all of one shape.
    Markers {
        /// Its legend entry (`None`: not in the legend).
        label: Option<String>,
        /// Where (x, y).
        points: Vec<[f64; 2]>,
        /// Their shape.
        shape: Shape,
        /// Filled.
        filled: bool,
        /// Their colour.
        role: Role,
        /// Radius [pt].
        radius_pt: f64,
    },
    /// A horizontal line over the whole plot at `y`.
    HLine {
        /// Its legend entry.
        label: Option<String>,
        /// Where.
        y: f64,
        /// Its colour.
        role: Role,
        /// Its width [pt].
        width_pt: f64,
        /// Dashed.
        dashed: bool,
    },
    /// A vertical line over the whole plot at `x`.
    VLine {
        /// Where.
        x: f64,
        /// Its colour.
        role: Role,
        /// Its width [pt].
        width_pt: f64,
    },
    /// A short text up and to the right of a point (a trajectory's number at its state
    /// now, so that no trajectory is told by its colour alone).
    Text {
        /// The point (x, y).
        at: [f64; 2],
        /// What.
        text: String,
        /// Its colour.
        role: Role,
    },
}

impl Item {
    /// A line without a legend entry.
    pub fn line(points: Vec<[f64; 2]>, role: Role, width_pt: f64) -> Self {
        Self::Line {
            label: None,
            points,
            role,
            width_pt,
            dashed: false,
        }
    }

    /// The same item with a legend entry.
    pub fn labelled(mut self, text: impl Into<String>) -> Self {
        let text = Some(text.into());
        match &mut self {
            Self::Line { label, .. } | Self::Markers { label, .. } | Self::HLine { label, .. } => {
                *label = text;
            }
            Self::VLine { .. } | Self::Text { .. } => {}
        }
        self
    }

    /// Its legend entry, where it has one.
    pub fn label(&self) -> Option<&str> {
        match self {
            Self::Line { label, .. } | Self::Markers { label, .. } | Self::HLine { label, .. } => {
                label.as_deref()
            }
            Self::VLine { .. } | Self::Text { .. } => None,
        }
    }

    /// The y values it spans at (x, y) points (for fitting a range; lines over the plot have
    /// their y only).
    fn y_values(&self) -> Box<dyn Iterator<Item = f64> + '_> {
        match self {
            Self::Line { points, .. } | Self::Markers { points, .. } => {
                Box::new(points.iter().map(|p| p[1]))
            }
            Self::HLine { y, .. } => Box::new(std::iter::once(*y)),
            Self::VLine { .. } | Self::Text { .. } => Box::new(std::iter::empty()),
        }
    }
}

/// Where a plot's legend goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Corner {
    /// Upper right.
    UpperRight,
    /// Lower right.
    LowerRight,
}

/// One plot: its title, axes, ranges and items, drawn in order (later ones on top).
#[derive(Clone, Debug, PartialEq)]
pub struct PlotModel {
    /// The title (a figure's heading).
    pub title: String,
    /// The x axis' name with its unit.
    pub x_label: String,
    /// The y axis' name with its unit.
    pub y_label: String,
    /// The x range shown (lower, upper).
    pub x_range: (f64, f64),
    /// The y range shown (lower, upper).
    pub y_range: (f64, f64),
    /// A line about what is shown where it is not the plain picture (the instantaneous
    /// potential under a programme, the reduced system of a free support).
    pub note: Option<String>,
    /// What is drawn.
    pub items: Vec<Item>,
    /// Where the legend goes (`None`: no legend).
    pub legend: Option<Corner>,
}

impl PlotModel {
    /// Whether any item has a legend entry.
    pub fn has_labels(&self) -> bool {
        self.items.iter().any(|i| i.label().is_some())
    }

    /// Whether any line has points (a plot of no data fits no range to them).
    pub fn has_data(&self) -> bool {
        self.items
            .iter()
            .any(|i| matches!(i, Item::Line { points, .. } if !points.is_empty()))
    }

    /// The items' y values (for fitting ranges).
    pub fn y_values(&self) -> impl Iterator<Item = f64> + '_ {
        self.items.iter().flat_map(Item::y_values)
    }
}

/// A figure: one plot, or two stacked (φ(t) over φ2'(t) or over ω2(t)), with the caption that
/// names the model and its parameters.
#[derive(Clone, Debug, PartialEq)]
pub struct Figure {
    /// The plots, top to bottom (one or two).
    pub plots: Vec<PlotModel>,
    /// The caption's lines: the equation of motion, the parameters, the coefficients and,
    /// beyond the constant speed, the support's motion.
    pub caption: Vec<String>,
}

/// The caption's lines for the simulation as it stands: the equation of motion, the
/// parameters with units, the coefficients and, with a programme or a free support, a line
/// about the support's motion (with its values at the moment shown).
pub fn caption_lines(sim: &Sim) -> Vec<String> {
    let mut lines = params_caption(sim.params()).to_vec();
    match sim.support() {
        Support::Free { j2_kg_m2 } => {
            let p2 = sim.free_mode().map(|f| f.reduced().p2());
            lines.push(format!(
                "free support (no motor): J2 = {j2_kg_m2} kg m², φ2(0) = 0, φ2'(0) = ω2{}",
                p2.map_or(String::new(), |p2| format!(
                    "; reduced system (Routh) at p2 = {} kg m²/s",
                    significant(p2, 6)
                ))
            ));
        }
        Support::Driven if !sim.drive().is_constant() => {
            lines.push(format!(
                "programmed support speed ω2(t): {}; shown at t = {} s, ω2(t) = {} rad/s",
                describe_drive(&sim.drive(), sim.params().omega2_rad_per_s()),
                significant(sim.programme_time_s(), 6),
                significant(sim.portrait_omega2_rad_per_s(), 6)
            ));
        }
        Support::Driven => {}
    }
    lines
}

/// A programme in words with its numbers, as the caption names it.
pub fn describe_drive(drive: &crate::physics::Drive, omega2_rad_per_s: f64) -> String {
    use crate::physics::Drive;
    match *drive {
        Drive::Constant => format!("constant ω2 = {omega2_rad_per_s} rad/s"),
        Drive::Ramp {
            omega2_end_rad_per_s,
            duration_s,
        } => format!(
            "ramp from {omega2_rad_per_s} to {omega2_end_rad_per_s} rad/s over {duration_s} s"
        ),
        Drive::Modulated {
            depth,
            omega_rad_per_s,
        } => format!("ω2 (1 + {depth} sin {omega_rad_per_s} t), ω2 = {omega2_rad_per_s} rad/s"),
    }
}

/// The caption's three lines for parameters (the constant speed's): the equation of motion,
/// the parameters with units (shortest round-trip form), the coefficients (six significant
/// digits).
pub fn params_caption(params: &Params) -> [String; 3] {
    let c = Coefficients::from_params(params);
    [
        "φ'' = −k_g sin φ + k_a cos φ + k_c sin φ cos φ".to_owned(),
        format!(
            "e = {} m, r = {} m, β = {}°, a = {} m, ω2 = {} rad/s, g = {} m/s²",
            params.e_m(),
            params.r_m(),
            params.beta_deg(),
            params.a_m(),
            params.omega2_rad_per_s(),
            params.g_m_per_s2()
        ),
        format!(
            "k_g = {} 1/s², k_c = {} 1/s², k_a = {} 1/s²",
            significant(c.k_g, 6),
            significant(c.k_c, 6),
            significant(c.k_a, 6)
        ),
    ]
}

/// `x` to `digits` (1 to 17) significant digits, plainly for magnitudes from 1e-3 to below
/// 1e6, else in exponent form.
pub fn significant(x: f64, digits: usize) -> String {
    let digits = digits.clamp(1, 17);
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let magnitude = x.abs().log10().floor();
    if (-3.0..6.0).contains(&magnitude) {
        // Within [0, digits + 2]: the cast is exact.
        let decimals = (digits as f64 - 1.0 - magnitude).max(0.0) as usize;
        format!("{x:.decimals$}")
    } else {
        let decimals = digits - 1;
        format!("{x:.decimals$e}")
    }
}

/// A range with room around it: `frac` of its width on each side; a range of no width (or
/// not finite) becomes one of width 2 round its value (or [−1, 1]).
pub fn padded((lo, hi): (f64, f64), frac: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (-1.0, 1.0);
    }
    let width = hi - lo;
    if width <= 1e-12 * lo.abs().max(hi.abs()) || width <= f64::MIN_POSITIVE {
        let mid = 0.5 * (lo + hi);
        let half = (0.1 * mid.abs()).max(1.0);
        return (mid - half, mid + half);
    }
    (lo - frac * width, hi + frac * width)
}

/// The smallest and largest of some values (infinite where there are none).
pub fn bounds(values: impl IntoIterator<Item = f64>) -> (f64, f64) {
    values
        .into_iter()
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        })
}

/// The equilibria's markers on a plot at (φ*, y(φ*)) (y = 0 in the phase plane, the energy
/// on a potential), each also shifted by `shifts` turns' worth; one at −π also at +π (the same
/// point of the circle, at both ends of a one-turn plot).
pub fn equilibrium_markers(
    equilibria: impl IntoIterator<Item = (EquilibriumKind, f64, f64)>,
    shifts: &[f64],
) -> Vec<Item> {
    let equilibria: Vec<_> = equilibria.into_iter().collect();
    let mut out = Vec::new();
    for kind in [
        EquilibriumKind::Center,
        EquilibriumKind::Saddle,
        EquilibriumKind::Degenerate,
    ] {
        let mut points = Vec::new();
        for &(k, phi, y) in &equilibria {
            if k != kind {
                continue;
            }
            for &s in shifts {
                points.push([phi + s, y]);
                if (phi + std::f64::consts::PI).abs() < 1e-9 {
                    points.push([std::f64::consts::PI + s, y]);
                }
            }
        }
        if points.is_empty() {
            continue;
        }
        let (shape, filled) = Shape::of_equilibrium(kind);
        out.push(Item::Markers {
            // Named for the front ends that name what they draw (egui's hover).
            label: Some(kind.name().to_owned()),
            points,
            shape,
            filled,
            role: Role::Equilibrium,
            radius_pt: EQUILIBRIUM_RADIUS_PT,
        });
    }
    out
}

/// Radius of an equilibrium's marker [pt].
pub const EQUILIBRIUM_RADIUS_PT: f64 = BASE_MARKER_RADIUS_PT + 1.5;

/// The width of a trajectory's line in the app's normal palette [pt]: the base that the
/// presentation mode scales (a trajectory's lines by its line width over this).
pub const BASE_LINE_WIDTH_PT: f64 = 1.5;
/// A trajectory's marker radius in the app's normal palette [pt]: the base that the
/// presentation mode enlarges (every marker by its radius less this).
pub const BASE_MARKER_RADIUS_PT: f64 = 4.5;
