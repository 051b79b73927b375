//! What the integrators integrate: φ'' as a function of time and angle, with its energy.
//! Implemented by [`Coefficients`] (constant ω2: time does not enter, and the integrators
//! compile to exactly the arithmetic of the autonomous equation) and by
//! [`DrivenCoefficients`] (a programmed ω2(t), physics.md §9).

use crate::physics::{Coefficients, DrivenCoefficients, State};

/// An equation of motion φ'' = f(t, φ) = −∂U(φ, t)/∂φ.
pub trait EquationOfMotion: Copy {
    /// φ'' at time t [rad/s²].
    fn acceleration_at(&self, t_s: f64, phi_rad: f64) -> f64;
    /// φ'' and ∂²U/∂φ² at time t [rad/s², 1/s²] (for the force-gradient integrator).
    fn acceleration_and_stiffness_at(&self, t_s: f64, phi_rad: f64) -> (f64, f64);
    /// The energy reported with a sample at time t [1/s²] (E(t) of the instantaneous
    /// potential).
    fn energy_at(&self, t_s: f64, y: State) -> f64;
    /// The first time after `t_s` where the equation is less smooth (a jump in a time
    /// derivative of the force): integrators step onto it, not across.
    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64>;
}

impl EquationOfMotion for Coefficients {
    #[inline(always)]
    fn acceleration_at(&self, _t_s: f64, phi_rad: f64) -> f64 {
        self.acceleration(phi_rad)
    }
    #[inline(always)]
    fn acceleration_and_stiffness_at(&self, _t_s: f64, phi_rad: f64) -> (f64, f64) {
        self.acceleration_and_stiffness(phi_rad)
    }
    #[inline]
    fn energy_at(&self, _t_s: f64, y: State) -> f64 {
        self.energy(y)
    }
    #[inline(always)]
    fn next_breakpoint_s(&self, _t_s: f64) -> Option<f64> {
        None
    }
}

impl EquationOfMotion for DrivenCoefficients {
    #[inline]
    fn acceleration_at(&self, t_s: f64, phi_rad: f64) -> f64 {
        DrivenCoefficients::acceleration_at(self, t_s, phi_rad)
    }
    #[inline]
    fn acceleration_and_stiffness_at(&self, t_s: f64, phi_rad: f64) -> (f64, f64) {
        DrivenCoefficients::acceleration_and_stiffness_at(self, t_s, phi_rad)
    }
    #[inline]
    fn energy_at(&self, t_s: f64, y: State) -> f64 {
        DrivenCoefficients::energy_at(self, t_s, y)
    }
    #[inline]
    fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        self.drive().next_breakpoint_s(t_s)
    }
}
