//! The free support's reduced system at fixed p2 (Routh; physics.md §7): one degree of
//! freedom φ = φ1 with the exact energy integral ½ μ(φ) φ'² + U_eff(φ) = E,
//!
//! ```text
//! K(φ) = J2 + Jzz(φ),   μ(φ) = I11 − J12²/K,   U_eff(φ) = p2²/(2K) + m g z_C.
//! ```
//!
//! Its phase plane (φ, φ') has exact level curves φ' = ±√(2 (E − U_eff)/μ), relative
//! equilibria where U_eff' = 0 (centres where U_eff'' > 0, saddles where U_eff'' < 0),
//! separatrices at the energies of the maxima of U_eff, and periods
//! T = 2 ∫ √(μ / (2 (E − U_eff))) dφ between turning points. Energies are in J.
//!
//! U_eff is not a trigonometric polynomial of degree 2 (K appears in a denominator), so its
//! stationary points and turning points are found on the circle by sampling and bracketing
//! ([`periodic_roots`]): 2K² U_eff' is a trigonometric polynomial of degree 5 (at most ten
//! relative equilibria) and K (E − U_eff) one of degree 3 (at most six turning points).

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use super::coefficients::wrap_angle;
use super::equilibria::{DEGENERATE_REL, EquilibriumKind, SEPARATRIX_MERGE_REL};
use super::free_support::{FreeState, FreeSupport};
use super::orbits::{PERIOD_REL_TOL, SEPARATRIX_BAND_REL, SeparatrixBranch};
use super::quadrature;

/// Most relative equilibria on one turn (2K² U_eff' has degree 5).
pub const MAX_RELATIVE_EQUILIBRIA: usize = 10;
/// Capacity of a root list (the most roots any function here can have).
const MAX_ROOTS: usize = 10;
/// Samples per turn of the root search: roots closer than 2π/720 are found all the same
/// (an extremum of f between two samples is checked), only a pair within about 1e-3 rad of
/// an inflection of f could be missed, which is within a hair of a fold.
const ROOT_SAMPLES: usize = 720;
/// Librations whose half-amplitude is below this [rad] take the small-oscillation period
/// 2π √(μ/U_eff'') (its anharmonic correction is O(amplitude²) ≤ 1e-10 there), where E − U_eff
/// would be below the rounding of E.
pub const SMALL_AMPLITUDE_RAD: f64 = 1e-5;

/// Up to [`MAX_ROOTS`] roots on [−π, π), sorted. No heap allocation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PeriodicRoots {
    values: [f64; MAX_ROOTS],
    len: usize,
}

impl PeriodicRoots {
    /// The roots, sorted, in [−π, π).
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }

    fn push(&mut self, x: f64) {
        let x = wrap_angle(x);
        let close = |r: &f64| (wrap_angle(r - x)).abs() <= 1e-12;
        if self.as_slice().iter().any(close) {
            return;
        }
        if let Some(slot) = self.values.get_mut(self.len) {
            *slot = x;
            self.len += 1;
        }
    }

    fn sort(&mut self) {
        self.values[..self.len].sort_by(f64::total_cmp);
    }
}

/// The roots on the circle of a smooth 2π-periodic f with derivative df: f is sampled at
/// [`ROOT_SAMPLES`] points; each sign change is bisected to the last bit; where |f| falls and
/// rises again between two samples without a sign change, the extremum (a root of df) is
/// bisected and, where f changes sign there, both roots are found, and where f vanishes
/// there (|f| ≤ `zero_tol`), it is a double root.
pub fn periodic_roots(
    f: impl Fn(f64) -> f64,
    df: impl Fn(f64) -> f64,
    zero_tol: f64,
) -> PeriodicRoots {
    let mut out = PeriodicRoots::default();
    // Samples off the special angles (0, ±π/2, ±π, where roots of symmetric systems sit),
    // and one interval across the seam ±π: x_N = x_0 + 2π.
    let step = TAU / ROOT_SAMPLES as f64;
    let x_at = |i: usize| -PI + (i as f64 + 0.5) * step;
    let mut x0 = x_at(0);
    let mut f0 = f(x0);
    let mut d0 = df(x0);
    for i in 1..=ROOT_SAMPLES {
        let x1 = x_at(i);
        let (f1, d1) = (f(x1), df(x1));
        if f0 == 0.0 {
            out.push(x0);
        } else if f1 != 0.0 && (f0 < 0.0) != (f1 < 0.0) {
            out.push(bisect(&f, x0, x1));
        } else if f1 != 0.0 && d0 != 0.0 && (d0 < 0.0) == (f0 > 0.0) && (d1 < 0.0) == (f1 < 0.0) {
            // |f| falls after x0 and rises before x1: an extremum of f in between.
            let xe = bisect(&df, x0, x1);
            let fe = f(xe);
            if fe.abs() <= zero_tol {
                out.push(xe);
            } else if (fe < 0.0) != (f0 < 0.0) {
                out.push(bisect(&f, x0, xe));
                out.push(bisect(&f, xe, x1));
            }
        }
        (x0, f0, d0) = (x1, f1, d1);
    }
    out.sort();
    out
}

/// The root of f between a and b (either order; f(a), f(b) of opposite signs or zero), by
/// bisection to the last bit.
fn bisect(f: &impl Fn(f64) -> f64, mut a: f64, mut b: f64) -> f64 {
    let fa = f(a);
    if fa == 0.0 {
        return a;
    }
    let negative_at_a = fa < 0.0;
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m == a || m == b {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if (fm < 0.0) == negative_at_a {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

/// The first root x of g in the direction `dir` (±1) from 0, |x| < 2π, where g(0) = `g0` ≥ 0
/// is the kinetic energy at x = 0 and dg its derivative: 0 itself where g0 = 0 and g falls
/// that way (a state at rest is its own turning point on that side); `None` if g stays
/// positive over the whole turn (a rotation).
fn first_root(
    g: &impl Fn(f64) -> f64,
    dg: &impl Fn(f64) -> f64,
    dir: f64,
    g0: f64,
    zero_tol: f64,
) -> Option<f64> {
    if g0 == 0.0 && dir * dg(0.0) <= 0.0 {
        return Some(0.0);
    }
    let step = TAU / ROOT_SAMPLES as f64;
    let (mut x0, mut g_0, mut d0) = (0.0, g0, dir * dg(0.0));
    for i in 1..ROOT_SAMPLES {
        let x1 = dir * step * i as f64;
        let (g1, d1) = (g(x1), dir * dg(x1));
        if g1 <= 0.0 {
            // Leaving 0 from a turning point: start from the top of g in between.
            let a = if g_0 == 0.0 {
                bisect(&|x| dir * dg(x), x0 + dir * step * 1e-9, x1)
            } else {
                x0
            };
            return Some(bisect(g, a, x1));
        }
        if d0 < 0.0 && d1 > 0.0 {
            // g falls and rises again: a minimum in between, maybe at or below 0.
            let xe = bisect(&|x| dir * dg(x), x0, x1);
            let ge = g(xe);
            if ge <= zero_tol {
                return Some(if ge >= 0.0 { xe } else { bisect(g, x0, xe) });
            }
        }
        (x0, g_0, d0) = (x1, g1, d1);
    }
    None
}

/// A relative equilibrium of the free support at fixed p2: φ1 = φ* constant, the support
/// turning at the constant rate W = p2 / K(φ*).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct RelativeEquilibrium {
    /// φ* in [−π, π) [rad].
    pub phi_rad: f64,
    /// Centre (U_eff'' > 0), saddle (U_eff'' < 0) or degenerate.
    pub kind: EquilibriumKind,
    /// U_eff''(φ*) [J/rad²] = I11 V''(φ*; ω2 = W) + W² Jzz'(φ*)² / K(φ*).
    pub u_eff_d2: f64,
    /// Energy E = U_eff(φ*) [J].
    pub energy_j: f64,
    /// The support's rate there, W = p2 / K(φ*) [rad/s].
    pub omega2_rad_per_s: f64,
    /// μ(φ*) [kg m²].
    pub mu_kg_m2: f64,
    /// w² = U_eff''/μ [1/s²]: the square of the small-oscillation frequency at a centre.
    pub frequency_sq: f64,
}

/// The relative equilibria on one turn, sorted by φ. No heap allocation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct RelativeEquilibria {
    items: [RelativeEquilibrium; MAX_RELATIVE_EQUILIBRIA],
    len: usize,
}

impl RelativeEquilibria {
    /// The equilibria, sorted by φ.
    pub fn as_slice(&self) -> &[RelativeEquilibrium] {
        &self.items[..self.len]
    }
    /// Iterates over the equilibria.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = RelativeEquilibrium> + '_ {
        self.as_slice().iter().copied()
    }
    /// Number of equilibria (0 only where U_eff is constant).
    pub fn len(&self) -> usize {
        self.len
    }
    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// Centres.
    pub fn centers(&self) -> impl Iterator<Item = RelativeEquilibrium> + '_ {
        self.iter().filter(|e| e.kind == EquilibriumKind::Center)
    }
    /// Saddles.
    pub fn saddles(&self) -> impl Iterator<Item = RelativeEquilibrium> + '_ {
        self.iter().filter(|e| e.kind == EquilibriumKind::Saddle)
    }
    fn push(&mut self, e: RelativeEquilibrium) {
        if let Some(slot) = self.items.get_mut(self.len) {
            *slot = e;
            self.len += 1;
        }
    }
}

/// The orbit of the reduced system through a state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ReducedOrbit {
    /// At rest at a relative equilibrium.
    Equilibrium {
        /// φ* [rad].
        phi_rad: f64,
    },
    /// Between two turning points (continuous angles, lo < hi).
    Libration {
        /// Lower turning point [rad].
        phi_min_rad: f64,
        /// Upper turning point [rad].
        phi_max_rad: f64,
    },
    /// Above every maximum of U_eff: φ keeps turning.
    Rotation,
    /// On a separatrix (a turning point is a saddle): infinite period.
    Separatrix,
}

/// The reduced system at one p2, with its relative equilibria and separatrix energies
/// (computed once: construct it per change of the parameters, J2 or p2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReducedSystem {
    support: FreeSupport,
    p2: f64,
    equilibria: RelativeEquilibria,
    separatrix_energies: [f64; MAX_RELATIVE_EQUILIBRIA / 2],
    separatrix_count: usize,
    /// The natural scale of U_eff: p2² / (2 min K) + m g d [J].
    scale_j: f64,
}

impl ReducedSystem {
    /// The reduced system of `support` at p2 [kg m²/s].
    pub fn new(support: FreeSupport, p2: f64) -> Self {
        let mut out = Self {
            support,
            p2,
            equilibria: RelativeEquilibria::default(),
            separatrix_energies: [0.0; MAX_RELATIVE_EQUILIBRIA / 2],
            separatrix_count: 0,
            scale_j: 0.0,
        };
        let k_min = (0..64)
            .map(|i| support.inertia(-PI + TAU * f64::from(i) / 64.0).k)
            .fold(f64::INFINITY, f64::min);
        out.scale_j = p2 * p2 / (2.0 * k_min) + support.mgd_j().abs();
        out.find_equilibria();
        out
    }

    /// The reduced system through a state of the free support (its p2).
    pub fn through(support: FreeSupport, y: &FreeState) -> Self {
        Self::new(support, support.p2(y))
    }

    /// The free support.
    pub fn support(&self) -> &FreeSupport {
        &self.support
    }

    /// p2 [kg m²/s].
    pub fn p2(&self) -> f64 {
        self.p2
    }

    /// p2² / (2 min K) + m g d [J]: the natural scale of U_eff and of its energies.
    pub fn scale_j(&self) -> f64 {
        self.scale_j
    }

    /// The relative equilibria, sorted by φ.
    pub fn equilibria(&self) -> &RelativeEquilibria {
        &self.equilibria
    }

    /// The separatrix energies [J]: one per distinct energy of a saddle (a maximum of
    /// U_eff), ascending.
    pub fn separatrix_energies(&self) -> &[f64] {
        &self.separatrix_energies[..self.separatrix_count]
    }

    /// Whether U_eff is constant (p2 = 0 and m g d = 0, or K constant too): no isolated
    /// equilibrium, every motion a rotation (or rest).
    pub fn potential_is_constant(&self) -> bool {
        self.equilibria.is_empty()
    }

    /// μ(φ) = I11 − J12²/K [kg m²] (> 0).
    pub fn mu(&self, phi_rad: f64) -> f64 {
        let m = self.support.inertia(phi_rad);
        m.i11 - m.j12 * m.j12 / m.k
    }

    /// U_eff(φ) = p2²/(2K) − m g d cos φ [J].
    pub fn u_eff(&self, phi_rad: f64) -> f64 {
        let k = self.support.inertia(phi_rad).k;
        0.5 * self.p2 * self.p2 / k + self.support.potential_energy_j(phi_rad)
    }

    /// U_eff'(φ) = −p2² K'/(2K²) + m g d sin φ [J/rad].
    pub fn u_eff_d1(&self, phi_rad: f64) -> f64 {
        let m = self.support.inertia(phi_rad);
        let w = self.p2 / m.k; // the support's rate at rest, W
        -0.5 * w * w * m.jzz_d1 + self.support.mgd_j() * phi_rad.sin()
    }

    /// U_eff''(φ) = p2² K'²/K³ − p2² K''/(2K²) + m g d cos φ [J/rad²].
    pub fn u_eff_d2(&self, phi_rad: f64) -> f64 {
        let m = self.support.inertia(phi_rad);
        let w = self.p2 / m.k;
        w * w * (m.jzz_d1 * m.jzz_d1 / m.k - 0.5 * self.support.jzz_d2(phi_rad))
            + self.support.mgd_j() * phi_rad.cos()
    }

    /// U_eff(m + h) − U_eff(m − h) [J], from the midpoint m and the half-difference h
    /// themselves, without cancellation: full relative accuracy for any h (as
    /// `Coefficients::potential_gap`). With x = m − h, y = m + h:
    /// K(y) − K(x) = m_d d (sin y − sin x)(2a + d (sin x + sin y)) + m Ir cos²β (cos²y − cos²x)
    /// and sin y − sin x = 2 cos m sin h, cos y − cos x = −2 sin m sin h.
    pub fn u_eff_gap(&self, mid_rad: f64, half_rad: f64) -> f64 {
        let (x, y) = (mid_rad - half_rad, mid_rad + half_rad);
        let (s_h, _) = half_rad.sin_cos();
        let (s_m, c_m) = mid_rad.sin_cos();
        let d_sin = 2.0 * c_m * s_h;
        let d_cos = -2.0 * s_m * s_h;
        let (kx, ky) = (self.support.inertia(x).k, self.support.inertia(y).k);
        let d_k = self.support.jzz_gap(x, y, d_sin, d_cos);
        // p2²/(2K(y)) − p2²/(2K(x)) = −p2² (K(y) − K(x)) / (2 K(x) K(y)).
        -0.5 * self.p2 * self.p2 * d_k / (kx * ky) - self.support.mgd_j() * d_cos
    }

    /// The reduced energy ½ μ φ'² + U_eff(φ) [J] (equal to the free support's E).
    pub fn energy_j(&self, phi_rad: f64, dphi_rad_per_s: f64) -> f64 {
        0.5 * self.mu(phi_rad) * dphi_rad_per_s * dphi_rad_per_s + self.u_eff(phi_rad)
    }

    /// φ' ≥ 0 on the level E [J] at φ: √(2 (E − U_eff)/μ) [rad/s]; `None` where
    /// E < U_eff(φ) (the level does not reach φ).
    pub fn dphi_on_level(&self, phi_rad: f64, energy_j: f64) -> Option<f64> {
        let kinetic = energy_j - self.u_eff(phi_rad);
        (kinetic >= 0.0).then(|| (2.0 * kinetic / self.mu(phi_rad)).sqrt())
    }

    /// The support's rate at (φ, φ') on this p2: φ2' = (p2 − J12 φ')/K [rad/s].
    pub fn support_rate(&self, phi_rad: f64, dphi_rad_per_s: f64) -> f64 {
        let m = self.support.inertia(phi_rad);
        (self.p2 - m.j12 * dphi_rad_per_s) / m.k
    }

    /// The free-support state at (φ1, φ1') on this p2, with the support at `phi2_rad`.
    pub fn free_state(&self, phi_rad: f64, dphi_rad_per_s: f64, phi2_rad: f64) -> FreeState {
        FreeState::new(
            phi_rad,
            phi2_rad,
            dphi_rad_per_s,
            self.support_rate(phi_rad, dphi_rad_per_s),
        )
    }

    fn find_equilibria(&mut self) {
        let zero = 16.0 * f64::EPSILON * self.scale_j;
        let roots = periodic_roots(|x| self.u_eff_d1(x), |x| self.u_eff_d2(x), zero);
        // U_eff constant (to rounding): no isolated equilibrium.
        let constant =
            (0..64).all(|i| self.u_eff_d1(-PI + TAU * f64::from(i) / 64.0).abs() <= zero);
        if constant || self.scale_j == 0.0 {
            return;
        }
        for &phi in self.exact_symmetric_roots(roots, zero).as_slice() {
            let e = self.equilibrium_at(phi);
            self.equilibria.push(e);
        }
        let tol = SEPARATRIX_MERGE_REL * self.scale_j;
        for s in self.equilibria.saddles() {
            let known = self.separatrix_energies[..self.separatrix_count]
                .iter()
                .any(|&e| (e - s.energy_j).abs() <= tol);
            if !known && self.separatrix_count < self.separatrix_energies.len() {
                self.separatrix_energies[self.separatrix_count] = s.energy_j;
                self.separatrix_count += 1;
            }
        }
        self.separatrix_energies[..self.separatrix_count].sort_by(f64::total_cmp);
    }

    /// With a = 0, U_eff is even in φ (Jzz and z_C are), so U_eff' is odd and vanishes exactly
    /// at 0 and −π: those roots are listed exactly there, in place of any the search found
    /// within rounding of them (bisection ends anywhere in the band where U_eff' rounds to
    /// 0 or changes sign, e.g. at 3.4e-64 for 0). Other parameters: the roots as found.
    fn exact_symmetric_roots(&self, found: PeriodicRoots, zero: f64) -> PeriodicRoots {
        if self.support.params().a_m() != 0.0 {
            return found;
        }
        let mut out = PeriodicRoots::default();
        let exact = [-PI, 0.0];
        for x in exact {
            out.push(x);
        }
        for &r in found.as_slice() {
            let at_exact = exact.iter().any(|&x| {
                let d = wrap_angle(r - x);
                // The same root where U_eff' stays at rounding level between them.
                d.abs() <= 1e-3
                    && [0.25, 0.5, 0.75, 1.0]
                        .iter()
                        .all(|&w| self.u_eff_d1(x + w * d).abs() <= zero)
            });
            if !at_exact {
                out.push(r);
            }
        }
        out.sort();
        out
    }

    /// The relative equilibrium at a root φ* of U_eff'.
    fn equilibrium_at(&self, phi_rad: f64) -> RelativeEquilibrium {
        let m = self.support.inertia(phi_rad);
        let w = self.p2 / m.k;
        let u2 = self.u_eff_d2(phi_rad);
        // The scale of U_eff'' there: the sum of its terms' magnitudes.
        let scale = w * w * (m.jzz_d1 * m.jzz_d1 / m.k + 0.5 * self.support.jzz_d2(phi_rad).abs())
            + self.support.mgd_j().abs();
        let kind = if u2.abs() <= DEGENERATE_REL * scale {
            EquilibriumKind::Degenerate
        } else if u2 > 0.0 {
            EquilibriumKind::Center
        } else {
            EquilibriumKind::Saddle
        };
        let mu = m.i11 - m.j12 * m.j12 / m.k;
        RelativeEquilibrium {
            phi_rad,
            kind,
            u_eff_d2: u2,
            energy_j: self.u_eff(phi_rad),
            omega2_rad_per_s: w,
            mu_kg_m2: mu,
            frequency_sq: u2 / mu,
        }
    }

    /// The §7 stability criterion at a relative equilibrium φ* turning at W:
    /// I11 V''(φ*; ω2 = W) + W² Jzz'(φ*)² / K(φ*) [J/rad²] (> 0: stable at fixed p2).
    pub fn stability_criterion(support: &FreeSupport, phi_rad: f64, omega2_rad_per_s: f64) -> f64 {
        let m = support.inertia(phi_rad);
        let c = support.driven_coefficients(omega2_rad_per_s);
        m.i11 * c.potential_d2(phi_rad)
            + omega2_rad_per_s * omega2_rad_per_s * m.jzz_d1 * m.jzz_d1 / m.k
    }

    /// The largest U_eff at a non-centre equilibrium [J]; `None` where U_eff is constant.
    pub fn max_potential_j(&self) -> Option<f64> {
        self.equilibria
            .iter()
            .filter(|e| e.kind != EquilibriumKind::Center)
            .map(|e| e.energy_j)
            .max_by(f64::total_cmp)
    }

    /// The turning points on the level E [J] (U_eff = E), sorted, in [−π, π).
    pub fn turning_points(&self, energy_j: f64) -> PeriodicRoots {
        periodic_roots(
            |x| energy_j - self.u_eff(x),
            |x| -self.u_eff_d1(x),
            16.0 * f64::EPSILON * self.scale_j.max(energy_j.abs()),
        )
    }

    /// Classifies the orbit through (φ, φ').
    ///
    /// The turning points are found as offsets x from φ where the kinetic energy
    /// g(x) = ½ μ(φ) φ'² − (U_eff(φ + x) − U_eff(φ)) vanishes, the difference computed without
    /// cancellation ([`Self::u_eff_gap`]): exact relative accuracy however large U_eff is
    /// against the well's depth (a heavy support carries a large p2²/2K) and however small the
    /// amplitude. A state at rest is its own turning point on the side it does not accelerate
    /// to.
    pub fn classify(&self, phi_rad: f64, dphi_rad_per_s: f64) -> ReducedOrbit {
        let phi = wrap_angle(phi_rad);
        if dphi_rad_per_s == 0.0 {
            for e in self.equilibria.iter() {
                if wrap_angle(phi - e.phi_rad).abs() <= 4.0 * f64::EPSILON * PI {
                    return ReducedOrbit::Equilibrium { phi_rad: e.phi_rad };
                }
            }
        }
        if self.potential_is_constant() {
            return if dphi_rad_per_s == 0.0 {
                ReducedOrbit::Equilibrium { phi_rad: phi }
            } else {
                ReducedOrbit::Rotation
            };
        }
        let kinetic = 0.5 * self.mu(phi) * dphi_rad_per_s * dphi_rad_per_s;
        let g = |x: f64| kinetic - self.u_eff_gap(phi + 0.5 * x, 0.5 * x);
        let dg = |x: f64| -self.u_eff_d1(phi + x);
        let zero_tol = 16.0 * f64::EPSILON * self.scale_j;
        let (Some(up), Some(down)) = (
            first_root(&g, &dg, 1.0, kinetic, zero_tol),
            first_root(&g, &dg, -1.0, kinetic, zero_tol),
        ) else {
            return ReducedOrbit::Rotation;
        };
        let (lo, hi) = (phi + down, phi + up);
        // A saddle at the level on an end: the separatrix.
        let energy = kinetic + self.u_eff(phi);
        let band = SEPARATRIX_BAND_REL * self.scale_j;
        for s in self.equilibria.saddles() {
            if (s.energy_j - energy).abs() <= band
                && [lo, hi]
                    .iter()
                    .any(|&end| wrap_angle(end - s.phi_rad).abs() <= 1e-6)
            {
                return ReducedOrbit::Separatrix;
            }
        }
        ReducedOrbit::Libration {
            phi_min_rad: lo,
            phi_max_rad: hi,
        }
    }

    /// The period of the orbit through (φ, φ') [s]: T = 2 ∫ √(μ/(2(E − U_eff))) dφ between
    /// the turning points (φ = mid + half·sin θ removing the endpoint singularities), or for a
    /// rotation the time to advance 2π; `None` at rest at an equilibrium and on a separatrix
    /// (infinite period). A libration of half-amplitude below [`SMALL_AMPLITUDE_RAD`] takes the
    /// small-oscillation period.
    pub fn period_s(&self, phi_rad: f64, dphi_rad_per_s: f64) -> Option<f64> {
        let energy = self.energy_j(phi_rad, dphi_rad_per_s);
        match self.classify(phi_rad, dphi_rad_per_s) {
            ReducedOrbit::Equilibrium { .. } | ReducedOrbit::Separatrix => None,
            ReducedOrbit::Rotation => self.rotation_period_s(energy),
            ReducedOrbit::Libration {
                phi_min_rad,
                phi_max_rad,
            } => self.libration_period_s(phi_min_rad, phi_max_rad, energy),
        }
    }

    fn libration_period_s(&self, lo: f64, hi: f64, energy: f64) -> Option<f64> {
        let half = 0.5 * (hi - lo);
        let mid = 0.5 * (hi + lo);
        if half < SMALL_AMPLITUDE_RAD {
            let u2 = self.u_eff_d2(mid);
            return (u2 > 0.0).then(|| TAU * (self.mu(mid) / u2).sqrt());
        }
        let _ = energy; // E = U_eff at both turning points: measured from the nearer one.
        let integrand = |theta: f64| -> f64 {
            // Half the distance to the nearer end, without cancellation:
            // 1 − sin θ = 2 sin²(π/4 − θ/2), 1 + sin θ = 2 sin²(π/4 + θ/2); then
            // E − U_eff(φ) = U_eff(end) − U_eff(φ) from that distance itself.
            let cos_theta = theta.cos();
            let (phi, kinetic) = if theta >= 0.0 {
                let w = (0.25 * PI - 0.5 * theta).sin();
                let h = half * w * w; // (hi − φ)/2
                (hi - 2.0 * h, self.u_eff_gap(hi - h, h)) // U(hi) − U(φ)
            } else {
                let w = (0.25 * PI + 0.5 * theta).sin();
                let h = half * w * w; // (φ − lo)/2
                (lo + 2.0 * h, -self.u_eff_gap(lo + h, h)) // U(lo) − U(φ)
            };
            if kinetic <= 0.0 || cos_theta <= 0.0 {
                return 0.0;
            }
            half * cos_theta * (self.mu(phi) / (2.0 * kinetic)).sqrt()
        };
        let q = quadrature::integrate(integrand, -FRAC_PI_2, FRAC_PI_2, PERIOD_REL_TOL);
        (q.value.is_finite() && q.value > 0.0).then_some(2.0 * q.value)
    }

    fn rotation_period_s(&self, energy: f64) -> Option<f64> {
        let top = self
            .equilibria
            .iter()
            .filter(|e| e.kind != EquilibriumKind::Center)
            .max_by(|a, b| a.energy_j.total_cmp(&b.energy_j))
            .map_or(0.0, |e| e.phi_rad);
        let integrand = |phi: f64| -> f64 {
            let kinetic = energy - self.u_eff(phi);
            if kinetic <= 0.0 {
                return f64::INFINITY;
            }
            (self.mu(phi) / (2.0 * kinetic)).sqrt()
        };
        let q = quadrature::integrate(integrand, top, top + TAU, PERIOD_REL_TOL);
        (q.value.is_finite() && q.value > 0.0).then_some(q.value)
    }

    /// The separatrix curves: the level sets at the separatrix energies (as
    /// [`Self::level_curve`]).
    pub fn separatrix_curves(&self, n_per_turn: usize) -> Vec<SeparatrixBranch> {
        let mut out = Vec::new();
        for &e in self.separatrix_energies() {
            self.level_curve(e, n_per_turn, &mut out);
        }
        out
    }

    /// Branches of the level set ½ μ φ'² + U_eff = E [J] in the plane (φ [rad], φ' [rad/s]):
    /// φ' = ±√(2 (E − U_eff)/μ) over the arcs where U_eff ≤ E, each sampled at `n_per_turn`
    /// points per 2π (at least 8) and ending exactly at the arc's ends (turning points and
    /// saddles at this energy), φ in [−π, π] (a branch crossing ±π is split there). The
    /// branches' `energy` is E in J.
    pub fn level_curve(&self, energy_j: f64, n_per_turn: usize, out: &mut Vec<SeparatrixBranch>) {
        let n_per_turn = n_per_turn.max(8);
        super::orbits::level_curve_branches(
            super::orbits::LevelSet {
                energy: energy_j,
                ends: self.turning_points(energy_j).as_slice().to_vec(),
                equilibria: self.equilibria.iter().map(|e| (e.phi_rad, e.energy_j)),
                band: SEPARATRIX_BAND_REL * self.scale_j,
                above_every_maximum: energy_j > self.max_potential_j().unwrap_or(f64::NEG_INFINITY),
            },
            |phi| self.u_eff(phi),
            |phi: f64| self.dphi_on_level(phi, energy_j).unwrap_or(0.0),
            n_per_turn,
            out,
        );
    }
}
