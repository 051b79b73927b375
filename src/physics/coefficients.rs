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

/// A state (φ, φ') of the one degree of freedom.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct State {
    /// Rotation angle φ of the disc about its shaft [rad] (φ = 0: C straight below the shaft).
    pub phi_rad: f64,
    /// Angular rate φ' [rad/s].
    pub dphi_rad_per_s: f64,
}

impl State {
    /// A state from φ [rad] and φ' [rad/s].
    pub fn new(phi_rad: f64, dphi_rad_per_s: f64) -> Self {
        Self {
            phi_rad,
            dphi_rad_per_s,
        }
    }
}

/// Relative size below which k_c counts as zero: |k_c| ≤ 1e-12 (|k_g| + |k_c| + |k_a|).
/// At tan β = r/(2e) rounding leaves k_c ~ 1e-15 of the others; λ = 10¹⁵ would be noise.
pub const K_C_ZERO_REL: f64 = 1e-12;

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
    /// (2e/r)² sin²β + 1 + sin²β: no cancellation beyond the physical one.
    pub fn from_params(p: &Params) -> Self {
        let (sin_b, cos_b) = p.beta_rad().sin_cos();
        let q = 2.0 * p.e_m() / p.r_m(); // 2e/r
        let q2_sin2 = q * q * sin_b * sin_b;
        let n = q2_sin2 - cos_b * cos_b;
        let d = q2_sin2 + 1.0 + sin_b * sin_b; // ≥ 1
        let w2 = p.omega2_rad_per_s() * p.omega2_rad_per_s();
        // 4 e sin β / (r² D) = 2 q sin β / (r D)
        let geometric = 2.0 * q * sin_b / (p.r_m() * d);
        Self {
            k_g: p.g_m_per_s2() * geometric,
            k_c: w2 * n / d,
            k_a: w2 * p.a_m() * geometric,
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
        self.omega_sq().map(|k_c| self.k_g / k_c)
    }

    /// The paper's ψ = k_a / k_c (dimensionless, corrected: physics.md §2);
    /// `None` where k_c vanishes.
    pub fn psi(&self) -> Option<f64> {
        self.omega_sq().map(|k_c| self.k_a / k_c)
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
        let half_sum = y_rad + 0.5 * dy_rad;
        let half_diff = 0.5 * dy_rad; // ((y + dy) − y) / 2
        let (s_hd, c_hd) = half_diff.sin_cos();
        let (s_hs, c_hs) = half_sum.sin_cos();
        // cos x − cos y = −2 sin((x+y)/2) sin((x−y)/2)
        let d_cos = -2.0 * s_hs * s_hd;
        // sin x − sin y = 2 cos((x+y)/2) sin((x−y)/2)
        let d_sin = 2.0 * c_hs * s_hd;
        // sin²x − sin²y = sin(x+y) sin(x−y)
        let d_sin2 = (2.0 * s_hs * c_hs) * (2.0 * s_hd * c_hd);
        // V(y + dy) − V(y), negated.
        self.k_g * d_cos + self.k_a * d_sin + 0.5 * self.k_c * d_sin2
    }

    /// Energy E = φ'²/2 + V(φ) [1/s²] (conserved; physics.md §3).
    pub fn energy(&self, y: State) -> f64 {
        0.5 * y.dphi_rad_per_s * y.dphi_rad_per_s + self.potential(y.phi_rad)
    }
}

impl From<&Params> for Coefficients {
    fn from(p: &Params) -> Self {
        Self::from_params(p)
    }
}
