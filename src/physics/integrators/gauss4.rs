//! The fixed-step integrator of the free support (physics.md §7) for the live simulation:
//! the two-stage Gauss–Legendre collocation method (order 4, symplectic, symmetric), applied
//! to Hamilton's equations in the canonical variables (φ1, φ2, p1, p2).
//!
//! The Lagrangian is not separable (the mass matrix depends on φ1), so no explicit splitting
//! applies; Gauss–Legendre is symplectic for any Hamiltonian, so its energy error stays
//! bounded (O(h⁴), no secular drift) over arbitrarily long runs. φ2 is cyclic, so ṗ2 = 0
//! identically and p2 is carried unchanged: it is conserved exactly (to the last bit), not
//! just to the integrator's error. H = ½ pᵀ M⁻¹ p + m g z_C with M = [[I11, J12], [J12, K]]:
//!
//! ```text
//! φ1' = (p1 − (J12/K) p2) / μ,   φ2' = (p2 − J12 φ1') / K,   μ = I11 − J12²/K,
//! p1' = J12' φ1' φ2' + ½ Jzz' φ2'² − m g d sin φ1.
//! ```
//!
//! The implicit stage equations are solved by fixed-point iteration, started from the last
//! step's collocation polynomial extrapolated (an O(h²) guess); at h ω ≤ 0.1 it contracts by
//! ~0.03 an iteration (measured: 4–6 iterations, 8–12 slope evaluations a step at the app's
//! 1 ms step for the presets). Nothing is allocated.

use std::f64::consts::PI;

use crate::physics::free_support::{FreeSample, FreeState, FreeSupport};
use crate::physics::reduced::ReducedSystem;

use super::sample::sample_time;
use super::step_size::substeps_for_rate;

/// √3/6.
const SQRT3_6: f64 = 0.288_675_134_594_812_9;
/// The Gauss–Legendre (order 4) tableau: a11 = a22 = 1/4, a12 = 1/4 − √3/6, a21 = 1/4 + √3/6,
/// b1 = b2 = 1/2 (nodes 1/2 ∓ √3/6).
const A11: f64 = 0.25;
const A12: f64 = 0.25 - SQRT3_6;
const A21: f64 = 0.25 + SQRT3_6;
const A22: f64 = 0.25;
/// 1/(c2 − c1) = √3: the slope of the collocation polynomial's derivative between the nodes.
const SQRT3: f64 = 1.732_050_807_568_877_2;
/// Most fixed-point iterations a step may take; a step that has not converged by then is
/// flagged (see [`Gauss4State::unconverged`]).
pub const MAX_ITERATIONS: u32 = 60;

/// A state of the free support in canonical variables.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Canonical {
    /// φ1 [rad].
    pub phi1_rad: f64,
    /// φ2 [rad].
    pub phi2_rad: f64,
    /// p1 = I11 φ1' + J12 φ2' [kg m²/s].
    pub p1: f64,
    /// p2 = J12 φ1' + K φ2' [kg m²/s] (constant).
    pub p2: f64,
}

impl Canonical {
    /// The canonical variables of a state.
    pub fn from_state(support: &FreeSupport, y: &FreeState) -> Self {
        let m = support.inertia(y.phi1_rad);
        Self {
            phi1_rad: y.phi1_rad,
            phi2_rad: y.phi2_rad,
            p1: m.i11 * y.dphi1_rad_per_s + m.j12 * y.dphi2_rad_per_s,
            p2: m.j12 * y.dphi1_rad_per_s + m.k * y.dphi2_rad_per_s,
        }
    }

    /// The state (φ1, φ2, φ1', φ2') of these canonical variables.
    pub fn to_state(&self, support: &FreeSupport) -> FreeState {
        let (w1, w2) = velocities(support, self.phi1_rad, self.p1, self.p2);
        FreeState::new(self.phi1_rad, self.phi2_rad, w1, w2)
    }
}

/// (φ1', φ2') from (φ1, p1, p2).
#[inline]
fn velocities(support: &FreeSupport, phi1: f64, p1: f64, p2: f64) -> (f64, f64) {
    let m = support.inertia(phi1);
    let ratio = m.j12 / m.k;
    let mu = m.i11 - m.j12 * ratio;
    let w1 = (p1 - ratio * p2) / mu;
    (w1, (p2 - m.j12 * w1) / m.k)
}

/// The slopes (φ1', φ2', p1') at (φ1, p1) for this p2.
#[inline]
fn slopes(support: &FreeSupport, phi1: f64, p1: f64, p2: f64) -> [f64; 3] {
    let (s, _) = crate::physics::trig::sin_cos(phi1);
    let m = support.inertia(phi1);
    let ratio = m.j12 / m.k;
    let mu = m.i11 - m.j12 * ratio;
    let w1 = (p1 - ratio * p2) / mu;
    let w2 = (p2 - m.j12 * w1) / m.k;
    let dp1 = m.j12_d1 * w1 * w2 + 0.5 * m.jzz_d1 * w2 * w2 - support.mgd_j() * s;
    [w1, w2, dp1]
}

/// The integrator's state: the canonical variables and the last step's stage slopes (the
/// guess for the next step's stages).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gauss4State {
    /// The canonical variables.
    pub q: Canonical,
    /// Stage slopes (φ1', φ2', p1') of the last step (or the slope at the start, twice).
    stages: [[f64; 3]; 2],
    /// Whether the stages' slopes come from a step (else from the start: no extrapolation).
    stepped: bool,
    /// The momentum scale of the motion, √(I11 · E_scale) + |p1(0)| [kg m²/s]: the stage
    /// iteration resolves p1 to the rounding of this.
    p_scale: f64,
    /// Whether some step's fixed-point iteration did not converge within
    /// [`MAX_ITERATIONS`] (the step is too large for the motion; sticky).
    pub unconverged: bool,
    /// Slope evaluations so far.
    pub evaluations: u64,
}

/// The two-stage Gauss–Legendre integrator of the free support with a fixed step.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Gauss4 {
    /// The model.
    pub support: FreeSupport,
    /// Fixed step dt [s] (> 0).
    pub dt_s: f64,
}

impl Gauss4 {
    /// An integrator with step `dt_s` [s].
    pub fn new(support: FreeSupport, dt_s: f64) -> Self {
        Self { support, dt_s }
    }

    /// The integrator's state at a free-support state.
    pub fn prepare(&self, y: &FreeState) -> Gauss4State {
        let q = Canonical::from_state(&self.support, y);
        let k = slopes(&self.support, q.phi1_rad, q.p1, q.p2);
        let p_scale =
            (self.support.i11_kg_m2() * self.support.energy_scale_j(y)).sqrt() + q.p1.abs();
        Gauss4State {
            q,
            stages: [k, k],
            stepped: false,
            p_scale: if p_scale > 0.0 {
                p_scale
            } else {
                f64::MIN_POSITIVE
            },
            unconverged: false,
            evaluations: 1,
        }
    }

    /// Advances by one step dt.
    #[inline]
    pub fn step(&self, s: Gauss4State) -> Gauss4State {
        self.step_by(s, self.dt_s)
    }

    /// Advances by `n` steps.
    pub fn steps(&self, mut s: Gauss4State, n: u64) -> Gauss4State {
        for _ in 0..n {
            s = self.step(s);
        }
        s
    }

    /// Advances by one step of `h_s` [s] (a sample time's partial step).
    pub fn step_by(&self, s: Gauss4State, h_s: f64) -> Gauss4State {
        let h = h_s;
        let q = s.q;
        let p2 = q.p2;
        // The guess: the last step's collocation polynomial (its derivative is linear between
        // the nodes) continued over this step, for a step of the same size.
        let [k1, k2] = s.stages;
        let mut k = if s.stepped && h == self.dt_s {
            let mut g = [[0.0; 3]; 2];
            for c in 0..3 {
                let slope = (k2[c] - k1[c]) * SQRT3;
                g[0][c] = k1[c] + slope;
                g[1][c] = k2[c] + slope;
            }
            g
        } else {
            s.stages
        };
        let mut evaluations = s.evaluations;
        let mut previous_error = f64::INFINITY;
        let mut converged = false;
        for iteration in 0..MAX_ITERATIONS {
            let y1 = (
                q.phi1_rad + h * (A11 * k[0][0] + A12 * k[1][0]),
                q.p1 + h * (A11 * k[0][2] + A12 * k[1][2]),
            );
            let y2 = (
                q.phi1_rad + h * (A21 * k[0][0] + A22 * k[1][0]),
                q.p1 + h * (A21 * k[0][2] + A22 * k[1][2]),
            );
            let new = [
                slopes(&self.support, y1.0, y1.1, p2),
                slopes(&self.support, y2.0, y2.1, p2),
            ];
            evaluations += 2;
            // The change of the stage values h Σ a k, in units of the rounding of φ1 (an
            // angle within a turn of 0) and of p1 (its scale).
            let change =
                |c: usize| h * (new[0][c] - k[0][c]).abs().max((new[1][c] - k[1][c]).abs());
            let error =
                (change(0) / (f64::EPSILON * PI)).max(change(2) / (f64::EPSILON * s.p_scale));
            k = new;
            if error <= 4.0 || (iteration >= 3 && error >= previous_error) {
                // At the rounding floor (or no longer improving there: converged if within
                // 10⁴ units of rounding, ~1e-12).
                converged = error <= 1e4;
                break;
            }
            previous_error = error;
        }
        let next = Canonical {
            phi1_rad: q.phi1_rad + h * 0.5 * (k[0][0] + k[1][0]),
            phi2_rad: q.phi2_rad + h * 0.5 * (k[0][1] + k[1][1]),
            p1: q.p1 + h * 0.5 * (k[0][2] + k[1][2]),
            p2,
        };
        Gauss4State {
            q: next,
            stages: k,
            stepped: true,
            p_scale: s.p_scale,
            unconverged: s.unconverged || !converged,
            evaluations,
        }
    }
}

/// The number of equal sub-steps per tick of `tick_s` seconds for the free support's motion
/// through `y0` (at least 1): h ω ≤ [`super::step_size::ACCURATE_H_OMEGA`] with ω the larger of the fastest
/// small-oscillation frequency of the reduced system, √max|U_eff''/μ|, and the fastest φ1'
/// its level reaches, both over 256 points of the circle (as the driven support's
/// `step_size::substeps_for_orbit`).
pub fn free_substeps_per_tick(support: &FreeSupport, y0: &FreeState, tick_s: f64) -> u32 {
    let reduced = ReducedSystem::through(*support, y0);
    let energy = support.energy_j(y0);
    let mut omega_sq: f64 = 0.0;
    let mut speed: f64 = y0.dphi1_rad_per_s.abs();
    for i in 0..256 {
        let phi = -std::f64::consts::PI + std::f64::consts::TAU * f64::from(i) / 256.0;
        let mu = reduced.mu(phi);
        omega_sq = omega_sq.max((reduced.u_eff_d2(phi) / mu).abs());
        if let Some(v) = reduced.dphi_on_level(phi, energy) {
            speed = speed.max(v);
        }
    }
    substeps_for_rate(omega_sq.sqrt().max(speed), tick_s)
}

/// Samples of a fixed-step Gauss–Legendre run of the free support at `n_samples` times evenly
/// spaced over [0, t_end] (inclusive). A sample time between steps is reached by one shortened
/// step from the last whole step before it (the main run is not perturbed). Both angles are
/// reported continuous (whole turns are taken out as it goes). `out` is cleared first.
/// Returns whether every step's stage iteration converged.
pub fn integrate_free_symplectic_samples(
    support: FreeSupport,
    y0: FreeState,
    t_end_s: f64,
    n_samples: usize,
    dt_s: f64,
    out: &mut Vec<FreeSample>,
) -> bool {
    use std::f64::consts::TAU;
    out.clear();
    out.reserve(n_samples);
    let integrator = Gauss4::new(support, dt_s);
    let turns1_0 = (y0.phi1_rad / TAU).round();
    let turns2_0 = (y0.phi2_rad / TAU).round();
    let (mut turns1, mut turns2) = (turns1_0, turns2_0);
    let start = FreeState {
        phi1_rad: y0.phi1_rad - turns1_0 * TAU,
        phi2_rad: y0.phi2_rad - turns2_0 * TAU,
        ..y0
    };
    let mut s = integrator.prepare(&start);
    let mut steps_done: u64 = 0;
    let mut converged = true;
    for k in 0..n_samples {
        let t = sample_time(t_end_s, n_samples, k);
        let whole = (t / dt_s).floor() as u64;
        while steps_done < whole {
            let chunk = (whole - steps_done).min(1024);
            s = integrator.steps(s, chunk);
            steps_done += chunk;
            for (angle, turns) in [
                (&mut s.q.phi1_rad, &mut turns1),
                (&mut s.q.phi2_rad, &mut turns2),
            ] {
                if angle.abs() > PI {
                    let shift = (*angle / TAU).round();
                    *angle -= shift * TAU;
                    *turns += shift;
                }
            }
        }
        converged &= !s.unconverged;
        let rest = t - steps_done as f64 * dt_s;
        let at = if rest > 0.0 {
            let partial = integrator.step_by(s, rest);
            converged &= !partial.unconverged;
            partial.q.to_state(&support)
        } else {
            s.q.to_state(&support)
        };
        let state = if k == 0 {
            y0
        } else {
            FreeState {
                phi1_rad: at.phi1_rad + turns1 * TAU,
                phi2_rad: at.phi2_rad + turns2 * TAU,
                ..at
            }
        };
        // The invariants from the wrapped state (periodic in both angles: the same values).
        let mut sample = FreeSample::at(&support, t, at);
        sample.state = state;
        out.push(sample);
    }
    converged
}
