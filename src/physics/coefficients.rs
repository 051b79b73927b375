//! The canonical equation of motion φ'' = −k_g sin φ + k_a cos φ + k_c sin φ cos φ, its
//! potential and energy (physics.md §2–§3).

use super::Params;

/// Coefficients of the canonical equation of motion, all in 1/s² (physics.md §2).
///
/// `k_g` is the gravity term, `k_c` the centrifugal term of the skewed disc (the paper's Ω²),
/// `k_a` the centrifugal term of the axes' offset a. They are finite for every valid
/// [`Params`]. They may also be set directly (e.g. from the paper's λ, ψ) for analysis.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Coefficients {
    /// Gravity coefficient k_g = 4 g e sin β / (r² D) [1/s²].
    pub k_g: f64,
    /// Centrifugal coefficient of the skewed disc k_c = ω2² N / D [1/s²] (the paper's Ω²).
    pub k_c: f64,
    /// Centrifugal coefficient of the axes' offset k_a = 4 ω2² a e sin β / (r² D) [1/s²].
    pub k_a: f64,
}

pub use super::state::State;

/// Relative size below which k_c counts as zero: |k_c| ≤ 1e-12 (|k_g| + |k_c| + |k_a|).
/// At tan β = r/(2e) rounding leaves k_c ~ 1e-15 of the others; λ = 10¹⁵ would be noise.
pub const K_C_ZERO_REL: f64 = 1e-12;

/// |N| at or below `N_NOISE_REL` times the sum of its two terms (plus the effect of β's own
/// rounding) is rounding noise (see [`Coefficients::from_params`]).
pub const N_NOISE_REL: f64 = 8.0 * f64::EPSILON;

/// sin and cos of an angle in degrees in [0°, 90°], reduced in degrees first: exact at 0°
/// and 90°, and as accurate near 90° as near 0° (cos(90° − x) = sin x with 90° − x exact).
/// Angles outside [0°, 90°] are computed directly.
pub fn sin_cos_deg(angle_deg: f64) -> (f64, f64) {
    if !(0.0..=90.0).contains(&angle_deg) {
        return angle_deg.to_radians().sin_cos();
    }
    if angle_deg <= 45.0 {
        angle_deg.to_radians().sin_cos()
    } else {
        // 90 − β is exact for β in [45, 90] (Sterbenz).
        let (s, c) = (90.0 - angle_deg).to_radians().sin_cos();
        (c, s)
    }
}

/// The exponent k with 2^k ≤ |x| < 2^(k+1), for finite non-zero x (subnormals included).
fn binary_exponent(x: f64) -> i32 {
    let bits = x.abs().to_bits();
    let biased = ((bits >> 52) & 0x7ff) as i32;
    if biased == 0 {
        // Subnormal: value = mantissa · 2^−1074.
        let mantissa = bits & ((1u64 << 52) - 1);
        63 - mantissa.leading_zeros() as i32 - 1074
    } else {
        biased - 1023
    }
}

/// x · 2^k, exactly wherever the result is a normal number (in steps that never overflow
/// or lose bits on the way).
fn scale_by_pow2(mut x: f64, mut k: i32) -> f64 {
    while k != 0 {
        let step = k.clamp(-1000, 1000);
        x *= f64::from_bits(((1023 + step) as u64) << 52);
        k -= step;
    }
    x
}

/// Wraps an angle into [−π, π).
pub fn wrap_angle(phi_rad: f64) -> f64 {
    if (-std::f64::consts::PI..std::f64::consts::PI).contains(&phi_rad) {
        return phi_rad; // exactly as given: no rounding from the shift
    }
    let tau = std::f64::consts::TAU;
    let w = (phi_rad + std::f64::consts::PI).rem_euclid(tau) - std::f64::consts::PI;
    // rem_euclid can round up to exactly τ for tiny negative inputs.
    if w >= std::f64::consts::PI {
        w - tau
    } else {
        w
    }
}

impl Coefficients {
    /// Coefficients from the physical parameters (physics.md §2).
    ///
    /// N = ε sin²β − 1 and D = ε sin²β + 1 are computed as (2e/r)² sin²β − cos²β and
    /// (2e/r)² sin²β + 1 + sin²β: no cancellation beyond the physical one. sin β and cos β
    /// come from β in degrees reduced to [0°, 45°] first, so they are exact at 0° and 90°
    /// (cos 90° is 0, not 6e-17). Where N is below the rounding of its own two terms and of
    /// β (ε sin²β = 1 to rounding: tan β = r/(2e)), it is rounding noise and taken as 0, so
    /// k_c = 0 exactly there.
    pub fn from_params(p: &Params) -> Self {
        let f = ShapeFactors::of(p);
        let w2 = p.omega2_rad_per_s() * p.omega2_rad_per_s();
        // `+ 0.0`: a product of zeros with a negative factor (a < 0 with e = 0, N < 0 with
        // ω2 = 0, a = −0.0) is −0.0; the coefficient is zero, without a sign.
        Self {
            k_g: p.g_m_per_s2() * f.geometric_per_m + 0.0,
            k_c: w2 * f.n / f.d + 0.0,
            k_a: w2 * p.a_m() * f.geometric_per_m + 0.0,
        }
    }

    /// Whether V is constant (k_g = k_c = k_a = 0): every φ is then an equilibrium and every
    /// motion a uniform rotation.
    pub fn potential_is_constant(&self) -> bool {
        self.k_g == 0.0 && self.k_c == 0.0 && self.k_a == 0.0
    }

    /// The same coefficients multiplied by a power of two (exactly, also from subnormal
    /// values) so that the largest has magnitude in [1, 2): the shape of V, its equilibria and
    /// their kinds, without underflow. Zero coefficients stay zero; all zero gives all zero.
    pub fn normalised(&self) -> Self {
        let largest = self.k_g.abs().max(self.k_c.abs()).max(self.k_a.abs());
        if largest == 0.0 || !largest.is_finite() {
            return *self;
        }
        let exponent = binary_exponent(largest);
        Self {
            k_g: scale_by_pow2(self.k_g, -exponent),
            k_c: scale_by_pow2(self.k_c, -exponent),
            k_a: scale_by_pow2(self.k_a, -exponent),
        }
    }

    /// |k_g| + |k_c| + |k_a| [1/s²]: the natural scale for tolerances.
    pub fn scale(&self) -> f64 {
        self.k_g.abs() + self.k_c.abs() + self.k_a.abs()
    }

    /// Whether k_c counts as zero (see [`K_C_ZERO_REL`]).
    pub fn k_c_vanishes(&self) -> bool {
        self.k_c.abs() <= K_C_ZERO_REL * self.scale()
    }

    /// The paper's Ω² = k_c [1/s²]; `None` where k_c vanishes.
    pub fn omega_sq(&self) -> Option<f64> {
        (!self.k_c_vanishes()).then_some(self.k_c)
    }

    /// The paper's λ = k_g / k_c (dimensionless); `None` where k_c vanishes.
    pub fn lambda(&self) -> Option<f64> {
        // `+ 0.0`: 0 / (k_c < 0) is −0.0 (e = 0 or β = 0 with N < 0); λ is then plain 0.
        self.omega_sq().map(|k_c| self.k_g / k_c + 0.0)
    }

    /// The paper's ψ = k_a / k_c (dimensionless, corrected: physics.md §2);
    /// `None` where k_c vanishes.
    pub fn psi(&self) -> Option<f64> {
        // `+ 0.0`: 0 / (k_c < 0) is −0.0; ψ is then plain 0.
        self.omega_sq().map(|k_c| self.k_a / k_c + 0.0)
    }

    /// Coefficients from the paper's Ω², λ, ψ: k_c = Ω², k_g = λ Ω², k_a = ψ Ω².
    pub fn from_paper(omega_sq: f64, lambda: f64, psi: f64) -> Self {
        Self {
            k_g: lambda * omega_sq,
            k_c: omega_sq,
            k_a: psi * omega_sq,
        }
    }

    /// Angular acceleration φ'' = −V'(φ) [rad/s²]: the equation of motion.
    #[inline]
    pub fn acceleration(&self, phi_rad: f64) -> f64 {
        let (s, c) = super::trig::sin_cos(phi_rad);
        s * (self.k_c * c - self.k_g) + self.k_a * c
    }

    /// φ'' = −V'(φ) and V''(φ) together, from one sine–cosine pair [rad/s², 1/s²]
    /// (the force and its gradient, for the force-gradient integrator).
    #[inline]
    pub fn acceleration_and_stiffness(&self, phi_rad: f64) -> (f64, f64) {
        let (s, c) = super::trig::sin_cos(phi_rad);
        (
            s * (self.k_c * c - self.k_g) + self.k_a * c,
            self.k_g * c + self.k_a * s - self.k_c * (c - s) * (c + s),
        )
    }

    /// The vector field (φ', φ'') at a state.
    #[inline]
    pub fn vector_field(&self, y: State) -> State {
        State::new(y.dphi_rad_per_s, self.acceleration(y.phi_rad))
    }

    /// Potential V(φ) = −k_g cos φ − k_a sin φ − (k_c/2) sin²φ [1/s²] (physics.md §3).
    pub fn potential(&self, phi_rad: f64) -> f64 {
        let (s, c) = phi_rad.sin_cos();
        -self.k_g * c - self.k_a * s - 0.5 * self.k_c * s * s
    }

    /// V'(φ) = k_g sin φ − k_a cos φ − k_c sin φ cos φ [1/s²].
    pub fn potential_d1(&self, phi_rad: f64) -> f64 {
        -self.acceleration(phi_rad)
    }

    /// V''(φ) = k_g cos φ + k_a sin φ − k_c cos 2φ [1/s²].
    pub fn potential_d2(&self, phi_rad: f64) -> f64 {
        let (s, c) = phi_rad.sin_cos();
        self.k_g * c + self.k_a * s - self.k_c * (c - s) * (c + s)
    }

    /// V'''(φ) = −k_g sin φ + k_a cos φ + 2 k_c sin 2φ [1/s²].
    pub fn potential_d3(&self, phi_rad: f64) -> f64 {
        let (s, c) = phi_rad.sin_cos();
        -self.k_g * s + self.k_a * c + 4.0 * self.k_c * s * c
    }

    /// V(x) − V(y), computed from differences of angles without cancellation:
    /// exact to rounding even when x and y nearly coincide.
    pub fn potential_difference(&self, x_rad: f64, y_rad: f64) -> f64 {
        -self.potential_step(y_rad, x_rad - y_rad)
    }

    /// V(y) − V(y + dy), from y and the (possibly tiny) step dy itself, without forming
    /// y + dy: this keeps full relative accuracy even where y + dy would round.
    pub fn potential_step(&self, y_rad: f64, dy_rad: f64) -> f64 {
        -self.potential_gap(y_rad + 0.5 * dy_rad, 0.5 * dy_rad)
    }

    /// V(m + h) − V(m − h) [1/s²], from the midpoint m and the half-difference h themselves:
    /// full relative accuracy for any h (rounding in m only scales the result by 1 + O(ε)).
    pub fn potential_gap(&self, mid_rad: f64, half_diff_rad: f64) -> f64 {
        let (s_hd, c_hd) = half_diff_rad.sin_cos();
        let (s_hs, c_hs) = mid_rad.sin_cos();
        // cos x − cos y = −2 sin((x+y)/2) sin((x−y)/2)
        let d_cos = -2.0 * s_hs * s_hd;
        // sin x − sin y = 2 cos((x+y)/2) sin((x−y)/2)
        let d_sin = 2.0 * c_hs * s_hd;
        // sin²x − sin²y = sin(x+y) sin(x−y)
        let d_sin2 = (2.0 * s_hs * c_hs) * (2.0 * s_hd * c_hd);
        -self.k_g * d_cos - self.k_a * d_sin - 0.5 * self.k_c * d_sin2
    }

    /// V''''(φ) = −k_g cos φ − k_a sin φ + 4 k_c cos 2φ [1/s²].
    pub fn potential_d4(&self, phi_rad: f64) -> f64 {
        let (s, c) = phi_rad.sin_cos();
        -self.k_g * c - self.k_a * s + 4.0 * self.k_c * (c - s) * (c + s)
    }

    /// The top speed |φ'| [rad/s] on the orbit of energy `energy`: √(2 (E − min V)), from a
    /// bound min V ≥ −(√(k_g² + k_a²) + |k_c|/2) (V = −k_g cos φ − k_a sin φ − (k_c/2) sin²φ).
    pub fn top_speed_bound(&self, energy: f64) -> f64 {
        let v_min_bound = -(self.k_g.hypot(self.k_a) + 0.5 * self.k_c.abs());
        (2.0 * (energy - v_min_bound)).max(0.0).sqrt()
    }

    /// Energy E = φ'²/2 + V(φ) [1/s²] (conserved; physics.md §3).
    pub fn energy(&self, y: State) -> f64 {
        0.5 * y.dphi_rad_per_s * y.dphi_rad_per_s + self.potential(y.phi_rad)
    }
}

/// The parts of the coefficients that depend on the shape alone (not on ω2 or g): N, D and
/// 4 e sin β / (r² D), computed as [`Coefficients::from_params`] explains, and sin β, cos β.
/// One computation for the constant-speed coefficients and the driven ones
/// ([`super::drive::DrivenCoefficients`]), so that both give the same numbers at the same ω2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct ShapeFactors {
    /// N = ε sin²β − 1 (0 where it is rounding noise).
    pub n: f64,
    /// D = ε sin²β + 1 ≥ 1.
    pub d: f64,
    /// 4 e sin β / (r² D) [1/m].
    pub geometric_per_m: f64,
    /// sin β.
    pub sin_beta: f64,
    /// cos β.
    pub cos_beta: f64,
}

impl ShapeFactors {
    /// The factors of a parameter set.
    pub fn of(p: &Params) -> Self {
        let (sin_b, cos_b) = sin_cos_deg(p.beta_deg());
        let q = 2.0 * p.e_m() / p.r_m(); // 2e/r
        let q2_sin2 = q * q * sin_b * sin_b;
        let cos2 = cos_b * cos_b;
        let n = q2_sin2 - cos2;
        // Each term carries a few roundings (sin, cos, squares, q), and β itself is known to
        // half a unit in its last place (in degrees), which moves N by dN/dβ = 2 sin β cos β
        // (q² + 1) per radian: |N| within those is indistinguishable from 0.
        let beta_rounding_rad = f64::EPSILON * p.beta_rad();
        let noise = N_NOISE_REL * (q2_sin2 + cos2)
            + 2.0 * (2.0 * sin_b * cos_b * (q * q + 1.0)).abs() * beta_rounding_rad;
        let n = if n.abs() <= noise { 0.0 } else { n };
        let d = q2_sin2 + 1.0 + sin_b * sin_b; // ≥ 1
        // 4 e sin β / (r² D) = 2 q sin β / (r D)
        let geometric_per_m = 2.0 * q * sin_b / (p.r_m() * d);
        Self {
            n,
            d,
            geometric_per_m,
            sin_beta: sin_b,
            cos_beta: cos_b,
        }
    }
}

impl From<&Params> for Coefficients {
    fn from(p: &Params) -> Self {
        Self::from_params(p)
    }
}
