//! Fourth-order explicit symplectic integrators for the separable Hamiltonian
//! H = p²/2 + V(φ), p = φ': Chin's force-gradient scheme [`ForceGradient4`] (the one the app
//! and the CLI use: two force evaluations a step) and, as a reference, Yoshida's triple-jump
//! composition of the leapfrog [`Yoshida4`] (drift–kick–drift–kick–drift–kick–drift: three).
//! Neither allocates. Being symplectic, their energy error stays bounded (it oscillates, with
//! no secular growth) over arbitrarily long runs; the error is O(dt⁴).

use crate::physics::{Coefficients, State};

/// Yoshida's fourth-order composition weights: w1 = 1/(2 − ∛2), w0 = −∛2/(2 − ∛2).
const W1: f64 = 1.351_207_191_959_657_8;
const W0: f64 = -1.702_414_383_919_315_3;
/// Drift weights c1 = c4 = w1/2, c2 = c3 = (w0 + w1)/2.
const C1: f64 = 0.5 * W1;
const C2: f64 = 0.5 * (W0 + W1);
/// Kick weights d1 = d3 = w1, d2 = w0.
const D1: f64 = W1;
const D2: f64 = W0;

/// The fourth-order symplectic integrator with a fixed step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Yoshida4 {
    /// Coefficients of the equation of motion.
    pub coefficients: Coefficients,
    /// Fixed step dt [s] (> 0).
    pub dt_s: f64,
}

impl Yoshida4 {
    /// An integrator with step `dt_s` [s].
    pub fn new(coefficients: Coefficients, dt_s: f64) -> Self {
        Self { coefficients, dt_s }
    }

    /// Advances the state by one step dt.
    #[inline]
    pub fn step(&self, y: State) -> State {
        let h = self.dt_s;
        let c = &self.coefficients;
        let mut phi = y.phi_rad;
        let mut p = y.dphi_rad_per_s;
        phi += C1 * h * p;
        p += D1 * h * c.acceleration(phi);
        phi += C2 * h * p;
        p += D2 * h * c.acceleration(phi);
        phi += C2 * h * p;
        p += D1 * h * c.acceleration(phi);
        phi += C1 * h * p;
        State::new(phi, p)
    }

    /// Advances the state by `n` steps.
    #[inline]
    pub fn steps(&self, mut y: State, n: u64) -> State {
        for _ in 0..n {
            y = self.step(y);
        }
        y
    }
}

/// Chin's fourth-order force-gradient symplectic integrator "4A" (S. A. Chin, Phys. Lett. A
/// 226 (1997) 344): kick ε/6 · f, drift ε/2, kick 2ε/3 · f̃, drift ε/2, kick ε/6 · f, with the
/// gradient-corrected middle force f̃ = f (1 − ε² V''/24) = −∇(V − ε²/48 · |∇V|²) for f = −V'
/// (the sign is the one that gives fourth order: the test measures 4.00; with + it is 2).
///
/// The last kick's force is the next step's first (first same as last), so a step costs two
/// force evaluations, each one `sin_cos` giving both f and V''. Its error constant is far
/// smaller than Yoshida's (errors 150× smaller at the same step here) at fewer evaluations.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ForceGradient4 {
    /// Coefficients of the equation of motion.
    pub coefficients: Coefficients,
    /// Fixed step dt [s] (> 0).
    pub dt_s: f64,
}

/// A state together with the force at it (carried from step to step).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StateWithForce {
    /// The state.
    pub state: State,
    /// φ'' = −V'(φ) at the state's φ [rad/s²].
    pub acceleration: f64,
}

impl ForceGradient4 {
    /// An integrator with step `dt_s` [s].
    pub fn new(coefficients: Coefficients, dt_s: f64) -> Self {
        Self { coefficients, dt_s }
    }

    /// Attaches the force to a state (once, at the start of a run).
    #[inline]
    pub fn prepare(&self, y: State) -> StateWithForce {
        StateWithForce {
            state: y,
            acceleration: self.coefficients.acceleration(y.phi_rad),
        }
    }

    /// Advances by one step dt.
    #[inline]
    pub fn step(&self, y: StateWithForce) -> StateWithForce {
        let h = self.dt_s;
        let c = &self.coefficients;
        let mut phi = y.state.phi_rad;
        let mut p = y.state.dphi_rad_per_s;
        p += (h / 6.0) * y.acceleration;
        phi += 0.5 * h * p;
        let (f, v2) = c.acceleration_and_stiffness(phi);
        // (2h/3) f (1 − h² V''/24), as two products in parallel.
        let (a, b) = (2.0 * h / 3.0, h * h * h / 36.0);
        p += a * f - (b * f) * v2;
        phi += 0.5 * h * p;
        let f_end = c.acceleration(phi);
        p += (h / 6.0) * f_end;
        StateWithForce {
            state: State::new(phi, p),
            acceleration: f_end,
        }
    }

    /// Advances several independent trajectories by `n` steps each, four at a time in
    /// lockstep so that their (sequential) force evaluations overlap in the CPU. Each result
    /// is bit-identical to stepping that trajectory alone.
    pub fn steps_batch(&self, ys: &mut [StateWithForce], n: u64) {
        let mut chunks = ys.chunks_exact_mut(4);
        for chunk in &mut chunks {
            let mut group = [chunk[0], chunk[1], chunk[2], chunk[3]];
            for _ in 0..n {
                group = [
                    self.step(group[0]),
                    self.step(group[1]),
                    self.step(group[2]),
                    self.step(group[3]),
                ];
            }
            chunk.copy_from_slice(&group);
        }
        for y in chunks.into_remainder() {
            for _ in 0..n {
                *y = self.step(*y);
            }
        }
    }

    /// Advances by `n` steps.
    #[inline]
    pub fn steps(&self, y: State, n: u64) -> State {
        let mut s = self.prepare(y);
        for _ in 0..n {
            s = self.step(s);
        }
        s.state
    }
}
