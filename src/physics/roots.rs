//! Real roots on the circle of a trigonometric polynomial of degree two,
//! f(φ) = a0 + a1 cos φ + b1 sin φ + a2 cos 2φ + b2 sin 2φ.
//!
//! V'(φ) (equilibria) and E − V(φ) (turning points) are both of this form. With z = e^{iφ},
//! z² f(φ) is a quartic P(z) whose unit-circle roots are the real roots of f (physics.md §4–§5).
//! The method:
//! 1. all complex roots of P by the Aberth–Ehrlich iteration (degree trimmed where the leading
//!    and trailing coefficients vanish, e.g. k_c = 0);
//! 2. the argument of every root is a starting point for Newton's method on f itself, in real
//!    double precision (so a root of P that rounding moved off the circle still counts);
//! 3. a point is kept only where f vanishes to rounding; neighbours between which f does not
//!    rise above its rounding level are one (multiple) root, reported once with its multiplicity.
//!
//! Two distinct real roots whose separation is s are told apart as long as f at their midpoint,
//! ~ f'' s²/8, is above the rounding level ~1e-13 of f's scale, i.e. for s ≳ 1e-6 rad: that is a
//! parameter distance of ~1e-12 from a fold. Closer than that the pair is one degenerate root.

use std::f64::consts::{PI, TAU};

use super::coefficients::wrap_angle;

/// f(φ) = a0 + a1 cos φ + b1 sin φ + a2 cos 2φ + b2 sin 2φ.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrigPoly2 {
    /// Constant term.
    pub a0: f64,
    /// Coefficient of cos φ.
    pub a1: f64,
    /// Coefficient of sin φ.
    pub b1: f64,
    /// Coefficient of cos 2φ.
    pub a2: f64,
    /// Coefficient of sin 2φ.
    pub b2: f64,
}

/// One real root of a [`TrigPoly2`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrigRoot {
    /// Location in [−π, π) [rad].
    pub phi_rad: f64,
    /// How many numerically coincident roots were merged here (1 for a simple root).
    pub multiplicity: u8,
}

/// Up to four real roots, sorted by angle in [−π, π). No heap allocation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrigRoots {
    roots: [TrigRoot; 4],
    len: usize,
}

impl TrigRoots {
    /// The roots, sorted.
    pub fn as_slice(&self) -> &[TrigRoot] {
        &self.roots[..self.len]
    }
    /// Number of distinct roots.
    pub fn len(&self) -> usize {
        self.len
    }
    /// Whether there is none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    fn push(&mut self, root: TrigRoot) {
        if self.len < 4 {
            self.roots[self.len] = root;
            self.len += 1;
        }
    }
}

/// Relative rounding level of f: |f| below `ROUNDING_REL · scale` is indistinguishable from 0.
pub const ROUNDING_REL: f64 = 1e-13;

impl TrigPoly2 {
    /// f(φ).
    #[inline]
    pub fn eval(&self, phi_rad: f64) -> f64 {
        let (s, c) = phi_rad.sin_cos();
        let (s2, c2) = (2.0 * s * c, (c - s) * (c + s));
        self.a0 + self.a1 * c + self.b1 * s + self.a2 * c2 + self.b2 * s2
    }

    /// f'(φ).
    #[inline]
    pub fn derivative(&self, phi_rad: f64) -> f64 {
        let (s, c) = phi_rad.sin_cos();
        let (s2, c2) = (2.0 * s * c, (c - s) * (c + s));
        -self.a1 * s + self.b1 * c + 2.0 * (self.b2 * c2 - self.a2 * s2)
    }

    /// |a0| + |a1| + |b1| + |a2| + |b2|: a bound on |f|, the scale for tolerances.
    pub fn scale(&self) -> f64 {
        self.a0.abs() + self.a1.abs() + self.b1.abs() + self.a2.abs() + self.b2.abs()
    }

    /// All real roots in [−π, π), sorted (see the module documentation for the method).
    /// A polynomial that vanishes identically has no isolated roots: the result is empty.
    pub fn roots(&self) -> TrigRoots {
        let scale = self.scale();
        let mut out = TrigRoots::default();
        if scale == 0.0 || !scale.is_finite() {
            return out;
        }
        let noise = ROUNDING_REL * scale;

        // 1. Complex roots of z² f.
        let half = 0.5;
        let coeffs = [
            Complex::new(half * self.a2, half * self.b2), // z⁰: (a2 + i b2)/2
            Complex::new(half * self.a1, half * self.b1), // z¹: (a1 + i b1)/2
            Complex::new(self.a0, 0.0),                   // z²
            Complex::new(half * self.a1, -half * self.b1), // z³: (a1 − i b1)/2
            Complex::new(half * self.a2, -half * self.b2), // z⁴: (a2 − i b2)/2
        ];
        let mut starts = [0.0_f64; 4];
        let n_starts = polynomial_root_args(&coeffs, &mut starts);

        // 2. Newton on f from each argument.
        let mut found = [0.0_f64; 4];
        let mut n_found = 0;
        for &start in &starts[..n_starts] {
            if let Some(phi) = self.newton(start, noise) {
                found[n_found] = phi;
                n_found += 1;
            }
        }
        let found = &mut found[..n_found];
        found.sort_by(f64::total_cmp);

        // 3. Merge numerically coincident neighbours (cyclically).
        let mut clusters: [(f64, f64, u8); 4] = [(0.0, 0.0, 0); 4]; // (first, last, count)
        let mut n_clusters = 0;
        for &phi in found.iter() {
            if n_clusters > 0 {
                let last = &mut clusters[n_clusters - 1];
                if self.same_root(last.1, phi, noise) {
                    last.1 = phi;
                    last.2 += 1;
                    continue;
                }
            }
            clusters[n_clusters] = (phi, phi, 1);
            n_clusters += 1;
        }
        if n_clusters > 1 {
            let (first, last) = (clusters[0], clusters[n_clusters - 1]);
            if self.same_root(last.1, first.0 + TAU, noise) {
                clusters[0] = (last.0 - TAU, first.1, first.2 + last.2);
                n_clusters -= 1;
            }
        }
        let mut roots = [TrigRoot {
            phi_rad: 0.0,
            multiplicity: 0,
        }; 4];
        for (root, &(first, last, count)) in roots.iter_mut().zip(&clusters[..n_clusters]) {
            *root = TrigRoot {
                phi_rad: wrap_angle(0.5 * (first + last)),
                multiplicity: count,
            };
        }
        let roots = &mut roots[..n_clusters];
        if self.is_odd() {
            self.exact_odd_roots(roots, noise);
        }
        roots.sort_by(|x, y| x.phi_rad.total_cmp(&y.phi_rad));
        for &root in roots.iter() {
            // Two clusters taken to the same exact root are one root.
            if let Some(last) = out.len.checked_sub(1).map(|i| &mut out.roots[i])
                && last.phi_rad == root.phi_rad
            {
                last.multiplicity = last.multiplicity.saturating_add(root.multiplicity);
                continue;
            }
            out.push(root);
        }
        out
    }

    /// Whether f is odd, f = sin φ (b1 + 2 b2 cos φ) (a0 = a1 = a2 = 0: V' where k_a = 0).
    fn is_odd(&self) -> bool {
        self.a0 == 0.0 && self.a1 == 0.0 && self.a2 == 0.0
    }

    /// For an odd f, 0 and −π are exact roots: a cluster that is the same root as one of them
    /// (f within rounding between) is reported exactly there, not at the midpoint of the
    /// points Newton's method stopped at (at a triple root, the pitchfork, these spread over
    /// ~1e-9 rad and need not straddle it symmetrically).
    fn exact_odd_roots(&self, roots: &mut [TrigRoot], noise: f64) {
        for root in roots.iter_mut() {
            for exact in [0.0, -PI] {
                let d = wrap_angle(root.phi_rad - exact);
                let (lo, hi) = if d < 0.0 {
                    (exact + d, exact)
                } else {
                    (exact, exact + d)
                };
                if d.abs() <= 1e-3 && self.same_root(lo, hi, noise) {
                    root.phi_rad = exact;
                }
            }
        }
    }

    /// Newton's method on f from `start`; `Some(root)` if it converges to a point where f
    /// vanishes to rounding, wrapped to [−π, π).
    fn newton(&self, start: f64, noise: f64) -> Option<f64> {
        let mut phi = start;
        for _ in 0..60 {
            let f = self.eval(phi);
            let df = self.derivative(phi);
            if f == 0.0 {
                break;
            }
            if df == 0.0 {
                break;
            }
            // Damped: never more than half a radian at a time.
            let step = (f / df).clamp(-0.5, 0.5);
            phi -= step;
            if step.abs() <= 4.0 * f64::EPSILON * (1.0 + phi.abs()) {
                break;
            }
        }
        // A root within rounding of 0 or ±π (the symmetric portraits' roots) is taken there
        // exactly where f is no larger: Newton's last step leaves residues such as 1e-81.
        for exact in [0.0, PI, -PI] {
            if (phi - exact).abs() <= 8.0 * f64::EPSILON * (1.0 + exact.abs())
                && self.eval(exact).abs() <= self.eval(phi).abs()
            {
                phi = exact;
            }
        }
        (phi.is_finite() && self.eval(phi).abs() <= noise).then(|| wrap_angle(phi))
    }

    /// Two roots x < y are one root if f stays within its rounding level between them.
    fn same_root(&self, x: f64, y: f64, noise: f64) -> bool {
        if y - x <= 1e-13 {
            return true;
        }
        let probes = [0.25, 0.5, 0.75];
        probes
            .iter()
            .all(|&w| self.eval(x + w * (y - x)).abs() <= noise)
    }
}

/// A minimal complex number for the quartic.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Complex {
    re: f64,
    im: f64,
}

impl Complex {
    const ZERO: Self = Self { re: 0.0, im: 0.0 };
    fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }
    fn norm(self) -> f64 {
        self.re.hypot(self.im)
    }
    fn arg(self) -> f64 {
        self.im.atan2(self.re)
    }
    fn add(self, o: Self) -> Self {
        Self::new(self.re + o.re, self.im + o.im)
    }
    fn sub(self, o: Self) -> Self {
        Self::new(self.re - o.re, self.im - o.im)
    }
    fn mul(self, o: Self) -> Self {
        Self::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    fn div(self, o: Self) -> Self {
        // Smith's algorithm: no overflow for large |o|.
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let d = o.re + o.im * r;
            Self::new((self.re + self.im * r) / d, (self.im - self.re * r) / d)
        } else {
            let r = o.re / o.im;
            let d = o.re * r + o.im;
            Self::new((self.re * r + self.im) / d, (self.im * r - self.re) / d)
        }
    }
}

/// Arguments of the roots of Σ c_k z^k (k = 0..=4, lowest first), written into `out`;
/// returns how many. Leading and trailing coefficients negligible against the largest are
/// dropped first (roots at 0 and ∞ are never on the unit circle).
fn polynomial_root_args(coeffs: &[Complex; 5], out: &mut [f64; 4]) -> usize {
    let max = coeffs.iter().map(|c| c.norm()).fold(0.0, f64::max);
    let negligible = |c: &Complex| c.norm() <= 1e-15 * max;
    let Some(hi) = coeffs.iter().rposition(|c| !negligible(c)) else {
        return 0;
    };
    let Some(lo) = coeffs.iter().position(|c| !negligible(c)) else {
        return 0;
    };
    let degree = hi - lo;
    if degree == 0 {
        return 0;
    }
    // Monic polynomial p(z) = z^n + Σ_{k<n} m_k z^k.
    let lead = coeffs[hi];
    let mut monic = [Complex::ZERO; 5];
    for (k, m) in monic.iter_mut().enumerate().take(degree + 1) {
        *m = coeffs[lo + k].div(lead);
    }
    // Start on a circle of radius (|m_0|)^(1/n) (the geometric mean of the roots' moduli),
    // at angles offset from any symmetry of the coefficients.
    let radius = monic[0].norm().powf(1.0 / degree as f64).max(1e-3);
    let mut z = [Complex::ZERO; 4];
    for (k, zk) in z.iter_mut().enumerate().take(degree) {
        let angle = TAU * k as f64 / degree as f64 + 0.4 + 0.1 * PI / degree as f64;
        *zk = Complex::new(radius * angle.cos(), radius * angle.sin());
    }
    let eval = |x: Complex| -> (Complex, Complex) {
        // Horner for p and p'.
        let mut p = Complex::new(1.0, 0.0);
        let mut dp = Complex::ZERO;
        for k in (0..degree).rev() {
            dp = dp.mul(x).add(p);
            p = p.mul(x).add(monic[k]);
        }
        (p, dp)
    };
    for _ in 0..200 {
        let mut max_correction: f64 = 0.0;
        for k in 0..degree {
            let (p, dp) = eval(z[k]);
            if p == Complex::ZERO {
                continue;
            }
            let ratio = p.div(dp);
            let mut repulsion = Complex::ZERO;
            for (j, zj) in z.iter().enumerate().take(degree) {
                if j != k {
                    let d = z[k].sub(*zj);
                    if d != Complex::ZERO {
                        repulsion = repulsion.add(Complex::new(1.0, 0.0).div(d));
                    }
                }
            }
            let denom = Complex::new(1.0, 0.0).sub(ratio.mul(repulsion));
            let correction = if denom == Complex::ZERO {
                ratio
            } else {
                ratio.div(denom)
            };
            if correction.re.is_finite() && correction.im.is_finite() {
                z[k] = z[k].sub(correction);
                max_correction = max_correction.max(correction.norm() / (1.0 + z[k].norm()));
            }
        }
        if max_correction <= 1e-15 {
            break;
        }
    }
    // A few plain Newton steps on the polynomial sharpen simple roots.
    for zk in z.iter_mut().take(degree) {
        for _ in 0..2 {
            let (p, dp) = eval(*zk);
            if dp != Complex::ZERO {
                let step = p.div(dp);
                if step.re.is_finite() && step.im.is_finite() {
                    *zk = zk.sub(step);
                }
            }
        }
    }
    for (o, zk) in out.iter_mut().zip(z.iter().take(degree)) {
        *o = zk.arg();
    }
    degree
}

#[cfg(test)]
mod tests {
    use super::*;

    /// V' = k_g sin φ − (k_c/2) sin 2φ (k_a = 0): 0 and −π exactly, also at and beside the
    /// pitchfork k_g = k_c, where 0 is a triple root and Newton's points spread round it.
    #[test]
    fn an_odd_polynomial_has_its_roots_at_0_and_minus_pi_exactly() {
        let k_c: f64 = 64.00000000000016;
        for k_g in [
            k_c,
            k_c.next_up(),
            k_c.next_down(),
            k_c * (1.0 + 1e-10),
            45.3,
            70.0,
        ] {
            let f = TrigPoly2 {
                a0: 0.0,
                a1: -0.0,
                b1: k_g,
                a2: 0.0,
                b2: -0.5 * k_c,
            };
            let roots = f.roots();
            let phis: Vec<f64> = roots.as_slice().iter().map(|r| r.phi_rad).collect();
            assert!(phis.contains(&0.0), "k_g = {k_g}: {phis:?}");
            assert_eq!(phis[0], -PI, "k_g = {k_g}: {phis:?}");
            // Nothing else within rounding of 0: the other roots (past the pitchfork) are
            // ±acos(k_g/k_c), well apart.
            assert!(
                phis.iter().all(|&p| p == 0.0 || p == -PI || p.abs() > 1e-6),
                "k_g = {k_g}: {phis:?}"
            );
        }
    }
}
