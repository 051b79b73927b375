//! The plots' colours by role and theme: a model says what a thing is (a contour, a
//! separatrix, trajectory slot 3), each front end picks the colour of that role in the
//! theme's palette ([`Theme::colors`]): the app's panels, the SVG figures and the 3D scene's
//! background read the same table.
//!
//! Every theme's colours meet WCAG 2.2's contrast minima against the theme's background
//! (text 4.5:1, curves and markers 3:1), and the trajectories' colours stay apart for
//! deuteranopia, protanopia and tritanopia: tests/colour_vision.rs computes both from these
//! tables. The dark theme's trajectories are Okabe & Ito's colour-blind-safe set (without
//! black, and with its orange kept for the separatrices); on white only four of theirs hold
//! 3:1, so the light themes add Paul Tol's indigo and wine.

/// A colour (r, g, b), sRGB-encoded.
pub type Rgb = (u8, u8, u8);

/// What a drawn thing is, for its colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Role {
    /// An energy contour.
    Contour,
    /// A separatrix, a branch of the bifurcation diagram.
    Separatrix,
    /// An equilibrium's marker, a transition.
    Equilibrium,
    /// The potential curve.
    Potential,
    /// The current parameter value, a highlighted energy.
    Current,
    /// Trajectory colour slot `i`.
    Trajectory(usize),
    /// Trajectory colour slot `i`, fainter (a second curve of the same trajectory).
    TrajectoryFaint(usize),
    /// The `k`-th curve of an overlay family.
    Overlay(usize),
}

/// The look of the app and its figures.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum Theme {
    /// Light curves on near-black (the app's default).
    #[default]
    Dark,
    /// Dark curves on white: for printing and bright rooms (the figures' default).
    Light,
    /// A hall's projector: white background, black text, thicker curves, larger text.
    Projector,
}

/// How many colours the trajectories cycle through (each carries its number too).
pub const TRAJECTORY_SLOTS: usize = 6;

/// A theme's colours and sizes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThemeColors {
    /// The plots' background (a figure's canvas, the plot area).
    pub background: Rgb,
    /// Text on the background.
    pub text: Rgb,
    /// The grid's major lines (figures).
    pub grid_major: Rgb,
    /// The grid's minor lines (figures).
    pub grid_minor: Rgb,
    /// Energy contours.
    pub contour: Rgb,
    /// Separatrices and the bifurcation diagram's branches.
    pub separatrix: Rgb,
    /// Equilibrium markers and transitions.
    pub equilibrium: Rgb,
    /// The potential V(φ).
    pub potential: Rgb,
    /// The current parameter value, the selected energy, the programme ω2(t).
    pub current: Rgb,
    /// The trajectories' colours, slot by slot.
    pub trajectories: [Rgb; TRAJECTORY_SLOTS],
    /// The 3D scene's background (the dark theme's is the scene's own clear, 0.08 of white).
    pub scene_background: Rgb,
    /// Curves' widths over the dark theme's.
    pub line_scale: f64,
    /// Text sizes over the dark theme's.
    pub text_scale: f64,
}

/// Okabe & Ito (2008): sky blue, vermillion, bluish green, reddish purple, yellow, blue.
const DARK: ThemeColors = ThemeColors {
    background: (10, 10, 10),
    text: (230, 230, 230),
    grid_major: (60, 60, 60),
    grid_minor: (35, 35, 35),
    contour: (115, 115, 115),
    separatrix: (230, 159, 0),
    equilibrium: (220, 220, 220),
    potential: (86, 180, 233),
    current: (255, 170, 0),
    trajectories: [
        (86, 180, 233),
        (213, 94, 0),
        (0, 158, 115),
        (204, 121, 167),
        (240, 228, 66),
        (0, 114, 178),
    ],
    scene_background: (20, 20, 23),
    line_scale: 1.0,
    text_scale: 1.0,
};

/// Okabe & Ito's blue, vermillion, bluish green and reddish purple (a shade darker, for 3:1
/// on white), with Paul Tol's wine and indigo.
const LIGHT_TRAJECTORIES: [Rgb; TRAJECTORY_SLOTS] = [
    (0, 114, 178),
    (213, 94, 0),
    (0, 158, 115),
    (197, 114, 160),
    (136, 34, 85),
    (51, 34, 136),
];

const LIGHT: ThemeColors = ThemeColors {
    background: (255, 255, 255),
    text: (20, 20, 20),
    grid_major: (225, 225, 225),
    grid_minor: (245, 245, 245),
    contour: (140, 140, 140),
    separatrix: (170, 0, 0),
    equilibrium: (20, 20, 20),
    potential: (0, 114, 178),
    current: (153, 102, 0),
    trajectories: LIGHT_TRAJECTORIES,
    scene_background: (246, 247, 249),
    line_scale: 1.0,
    text_scale: 1.0,
};

const PROJECTOR: ThemeColors = ThemeColors {
    background: (255, 255, 255),
    text: (0, 0, 0),
    grid_major: (200, 200, 200),
    grid_minor: (235, 235, 235),
    contour: (110, 110, 110),
    separatrix: (170, 0, 0),
    equilibrium: (0, 0, 0),
    potential: (0, 114, 178),
    current: (153, 102, 0),
    trajectories: LIGHT_TRAJECTORIES,
    scene_background: (246, 247, 249),
    line_scale: 1.8,
    text_scale: 1.3,
};

impl Theme {
    /// Every theme, in the order the controls list them.
    pub const ALL: [Self; 3] = [Self::Dark, Self::Light, Self::Projector];

    /// Its name in links, `set()`, the settings and the command line.
    pub fn name(self) -> &'static str {
        match self {
            Self::Dark => "dark",
            Self::Light => "light",
            Self::Projector => "projector",
        }
    }

    /// The theme of a name, or what the allowed names are.
    pub fn parse(text: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|t| t.name() == text.trim())
            .ok_or_else(|| "allowed: dark, light, projector".to_owned())
    }

    /// Whether its background is light (dark text on it).
    pub fn is_light(self) -> bool {
        !matches!(self, Self::Dark)
    }

    /// Its colours and sizes.
    pub fn colors(self) -> &'static ThemeColors {
        match self {
            Self::Dark => &DARK,
            Self::Light => &LIGHT,
            Self::Projector => &PROJECTOR,
        }
    }

    /// The colour of trajectory colour slot `i` (the slots cycle).
    pub fn trajectory_rgb(self, i: usize) -> Rgb {
        self.colors().trajectories[i % TRAJECTORY_SLOTS]
    }

    /// The colour of a role (a faint trajectory's colour is its slot's; front ends draw it
    /// fainter).
    pub fn role_rgb(self, role: Role) -> Rgb {
        let c = self.colors();
        match role {
            Role::Contour => c.contour,
            Role::Separatrix => c.separatrix,
            Role::Equilibrium => c.equilibrium,
            Role::Potential => c.potential,
            Role::Current => c.current,
            Role::Trajectory(i) | Role::TrajectoryFaint(i) | Role::Overlay(i) => {
                self.trajectory_rgb(i)
            }
        }
    }
}

/// The colour slot of an overlay family's `k`-th curve (after the first trajectories').
pub fn overlay_slot(k: usize) -> usize {
    k + 3
}
