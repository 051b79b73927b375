//! The physics of the heavy gyrorotor: parameters, the equation of motion, integrators,
//! analysis (equilibria, separatrices, orbits, periods, the astroid), geometry and the
//! bearing reactions. Pure maths: no UI, no GPU, no I/O (a test checks that this folder
//! names none of egui, eframe or wgpu). Follows `../shared/physics.md` exactly.

pub mod coefficients;
pub mod drive;
pub mod equilibria;
pub mod fields;
pub mod free_support;
pub mod geometry;
pub mod integrators;
pub mod motion;
pub mod orbits;
pub mod parallel;
pub mod params;
pub mod period_energy;
pub mod poincare;
pub mod quadrature;
pub mod reactions;
pub mod reduced;
pub mod regime;
pub mod roots;
pub mod state;
pub mod transitions;
pub mod trig;
mod trig_table;

pub use coefficients::{Coefficients, State, wrap_angle};
pub use drive::{Drive, DriveError, DriveField, DrivePreset, DrivenCoefficients, NamedPreset};
pub use equilibria::{
    Equilibria, Equilibrium, EquilibriumKind, SeparatrixEnergies, astroid_measure, astroid_point,
    lambda_fold,
};
pub use orbits::{Orbit, PhasePortrait, SeparatrixBranch};
pub use params::{
    ParamError, ParamField, ParamValues, Params, Preset, Range, parse_finite, parse_in_range,
};
pub use period_energy::{FamilyKind, OrbitFamily, PeriodSample};
pub use reactions::{Reactions, bearing_reactions};
pub use regime::{Regime, atlas, linspace, omega2_and_a_for};
pub use transitions::{
    ParamSweep, SweepError, Transition, TransitionKind, astroid_excess, degenerate_phi,
};
