//! Time integrators. For the driven support's φ'' = −∂U(φ, t)/∂φ (an [`EquationOfMotion`]:
//! the constant ω2 or a programme ω2(t)): Chin's fixed-step force-gradient scheme, autonomous
//! ([`symplectic`]: the live step at constant speed) and with time ([`driven`]: the live step
//! under a programme and the sampled runs), and DOP853 with error control and dense output
//! ([`adaptive`]: accurate trajectories). For the free support: the implicit Gauss–Legendre
//! scheme ([`gauss4`]). [`step_size`] chooses the fixed step for every motion; [`sample`] is
//! what a run reports. Imports among them form a tree: `sample` and `equation` are leaves,
//! `driven` builds on `symplectic`.

pub mod adaptive;
mod dop853_tableau;
pub mod driven;
pub mod equation;
pub mod gauss4;
pub mod sample;
pub mod step_size;
pub mod symplectic;

#[cfg(not(target_arch = "wasm32"))]
pub use adaptive::integrate_many_to_parallel;
pub use adaptive::{
    AdaptiveError, AdaptiveOptions, Dop853, Dop853Solver, OdeSystem, integrate_many_to,
    integrate_samples,
};
pub use driven::{
    DrivenForceGradient4, integrate_driven_symplectic_samples, integrate_symplectic_samples,
};
pub use equation::EquationOfMotion;
pub use gauss4::{Gauss4, Gauss4State, free_substeps_per_tick, integrate_free_symplectic_samples};
pub use sample::Sample;
pub use symplectic::{ForceGradient4, StateWithForce, Yoshida4};
