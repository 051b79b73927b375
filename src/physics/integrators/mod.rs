//! Time integrators for φ'' = −V'(φ): a fixed-step symplectic one for the live animation and an
//! adaptive high-order one with error control and dense output for accurate trajectories.

pub mod adaptive;
mod dop853_tableau;
pub mod driven;
pub mod equation;
pub mod gauss4;
pub mod step_size;
pub mod symplectic;

#[cfg(not(target_arch = "wasm32"))]
pub use adaptive::integrate_many_to_parallel;
pub use adaptive::{
    AdaptiveError, AdaptiveOptions, Dop853, Dop853Solver, OdeSystem, Sample, integrate_many_to,
    integrate_samples,
};
pub use driven::{DrivenForceGradient4, integrate_driven_symplectic_samples};
pub use equation::EquationOfMotion;
pub use gauss4::{Gauss4, Gauss4State, free_substeps_per_tick, integrate_free_symplectic_samples};
pub use symplectic::{ForceGradient4, StateWithForce, Yoshida4, integrate_symplectic_samples};
