//! The plots' colours by role: a model says what a thing is (a contour, a separatrix,
//! trajectory slot 3), each front end picks the colour of that role in its palette (the app's
//! dark theme or presentation mode, the SVG's print colours). The trajectories' colours are
//! one table, the same on screen (outside presentation mode) and on paper.

/// A colour (r, g, b).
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

/// The trajectory colours (the app's outside presentation mode and the figures').
pub const TRAJECTORY_COLORS: [Rgb; 10] = [
    (31, 119, 180),
    (214, 39, 40),
    (44, 160, 44),
    (148, 103, 189),
    (255, 127, 14),
    (23, 190, 207),
    (227, 119, 194),
    (140, 86, 75),
    (188, 189, 34),
    (127, 127, 127),
];

/// The colour (r, g, b) of trajectory colour slot `i`.
pub fn trajectory_color_rgb(i: usize) -> Rgb {
    TRAJECTORY_COLORS[i % TRAJECTORY_COLORS.len()]
}

/// The colour slot of an overlay family's `k`-th curve (after the first trajectories').
pub fn overlay_slot(k: usize) -> usize {
    k + 3
}
