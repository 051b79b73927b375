//! The free support (physics.md §7): the support's angle φ2 is a second degree of freedom,
//! with moment of inertia J2 about the vertical axis and no drive torque.
//!
//! L = ½ I11 φ1'² + J12 φ1' φ2' + ½ (J2 + Jzz) φ2'² − m g z_C, with
//! J12 = m cos φ1 [d (x0 + c) + Ir sin β cos β],
//! Jzz = m [(x0 + c)² + (a + d sin φ1)² + Ir (1 + cos²β cos²φ1)], z_C = −d cos φ1
//! (d = e sin β, c = e cos β, Ir = r²/4). φ2 is cyclic: p2 = ∂L/∂φ2' is conserved, and so is
//! the energy E [J]. As J2 → ∞ the motion of φ1 is that of §2 at ω2 = φ2'(0).
//!
//! Here are the equations of motion ([`FreeSupport::accelerations`]), the invariants, the
//! adaptive integration ([`Dop853Free`], [`integrate_free_samples`]); the reduced system at
//! fixed p2 (Routh) is in [`super::reduced`], the live fixed-step integrator in
//! [`super::integrators::gauss4`].

use std::fmt;

use super::coefficients::sin_cos_deg;
use super::fields::{self, ValueError};
use super::integrators::adaptive::{AdaptiveError, AdaptiveOptions, Dop853Solver, OdeSystem};
use super::{Coefficients, ParamField, Params, Range};

/// The allowed range of J2 [kg m²] ([`fields::J2`]).
pub const J2_RANGE_KG_M2: Range = fields::J2.range();

/// The default J2 [kg m²]: comparable to the default disc's own Jzz (0.006 kg m² for
/// m = 1 kg, r = 0.12 m), so that the support visibly answers the disc.
pub const DEFAULT_J2_KG_M2: f64 = 0.01;

/// The unit of J2, for messages.
pub const J2_UNIT: &str = fields::J2.unit;

/// "allowed range is [0, 1000000] kg m²": the wording every front end uses for J2.
pub fn j2_allowed() -> String {
    fields::J2.allowed()
}

/// Reads J2 from text (a command-line flag, a link): a finite number in [`J2_RANGE_KG_M2`],
/// or why not, in the words of [`parse_in_range`].
pub fn parse_j2(text: &str) -> Result<f64, ValueError> {
    fields::J2.parse(text)
}

/// How the support moves: at the constant rate ω2 (physics.md §2), or freely (§7).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase", tag = "support")]
pub enum Support {
    /// φ2 = ω2 t: the drive keeps ω2 constant (one degree of freedom).
    #[default]
    Driven,
    /// φ2 free, with the support's moment of inertia J2 [kg m²] about the vertical axis and
    /// φ2'(0) = ω2 (two degrees of freedom).
    Free {
        /// J2 [kg m²], in [`J2_RANGE_KG_M2`].
        j2_kg_m2: f64,
    },
}

impl Support {
    /// "driven" or "free".
    pub fn name(&self) -> &'static str {
        match self {
            Self::Driven => "driven",
            Self::Free { .. } => "free",
        }
    }
}

/// J2 not finite or out of [`J2_RANGE_KG_M2`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct J2Error {
    /// The value that was given [kg m²].
    pub j2_kg_m2: f64,
}

impl fmt::Display for J2Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "j2 = {} is invalid: {}", self.j2_kg_m2, j2_allowed())
    }
}

impl std::error::Error for J2Error {}

/// A state of the free support: (φ1, φ2, φ1', φ2').
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FreeState {
    /// Disc angle φ1 about its shaft [rad] (φ1 = 0: C straight below the shaft).
    pub phi1_rad: f64,
    /// Support angle φ2 about the vertical axis [rad].
    pub phi2_rad: f64,
    /// φ1' [rad/s].
    pub dphi1_rad_per_s: f64,
    /// φ2' [rad/s]: the support's rate (ω2 of the driven support).
    pub dphi2_rad_per_s: f64,
}

impl FreeState {
    /// A state from (φ1, φ2, φ1', φ2').
    pub fn new(phi1_rad: f64, phi2_rad: f64, dphi1_rad_per_s: f64, dphi2_rad_per_s: f64) -> Self {
        Self {
            phi1_rad,
            phi2_rad,
            dphi1_rad_per_s,
            dphi2_rad_per_s,
        }
    }

    /// The start of a free-support run: the disc at (φ1, φ1'), the support at φ2 = 0 turning
    /// at the parameters' ω2 (φ2'(0) = ω2).
    pub fn start(params: &Params, phi1_rad: f64, dphi1_rad_per_s: f64) -> Self {
        Self::new(phi1_rad, 0.0, dphi1_rad_per_s, params.omega2_rad_per_s())
    }

    fn to_array(self) -> [f64; 4] {
        [
            self.phi1_rad,
            self.phi2_rad,
            self.dphi1_rad_per_s,
            self.dphi2_rad_per_s,
        ]
    }

    fn from_array(y: [f64; 4]) -> Self {
        Self::new(y[0], y[1], y[2], y[3])
    }
}

/// The inertia of the free support at one φ1: the mass matrix [[I11, J12], [J12, K]] with
/// K = J2 + Jzz, and the φ1-derivatives of its entries [kg m²].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Inertia {
    /// I11 = (m r²/4) D, about the shaft (constant).
    pub i11: f64,
    /// J12(φ1).
    pub j12: f64,
    /// Jzz(φ1): the disc's moment of inertia about the vertical axis.
    pub jzz: f64,
    /// K(φ1) = J2 + Jzz(φ1).
    pub k: f64,
    /// J12'(φ1).
    pub j12_d1: f64,
    /// Jzz'(φ1) (= K').
    pub jzz_d1: f64,
}

/// The free support's model: the parameters (m and x0 enter here), J2 and the constants of
/// §7, computed once.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FreeSupport {
    params: Params,
    j2_kg_m2: f64,
    /// I11 [kg m²].
    i11: f64,
    /// m [d (x0 + c) + Ir sin β cos β] [kg m²]: J12 = this · cos φ1.
    j12_amplitude: f64,
    /// m (x0 + c)² + m Ir [kg m²]: the part of Jzz independent of φ1.
    jzz_fixed: f64,
    /// m [kg], a [m], d = e sin β [m], m Ir cos²β [kg m²].
    m_kg: f64,
    a_m: f64,
    d_m: f64,
    m_ir_cos2_beta: f64,
    /// m g d [J]: the gravity term, m g z_C = −m g d cos φ1.
    mgd_j: f64,
}

impl FreeSupport {
    /// The model for these parameters and J2 [kg m²] (in [`J2_RANGE_KG_M2`]).
    pub fn new(params: Params, j2_kg_m2: f64) -> Result<Self, J2Error> {
        let Range { min, max } = J2_RANGE_KG_M2;
        if !(j2_kg_m2.is_finite() && (min..=max).contains(&j2_kg_m2)) {
            return Err(J2Error { j2_kg_m2 });
        }
        let (sin_b, cos_b) = sin_cos_deg(params.beta_deg());
        let m = params.m_kg();
        let e = params.e_m();
        let d = e * sin_b;
        let c = e * cos_b;
        let ir = 0.25 * params.r_m() * params.r_m();
        let x0c = params.x0_m() + c;
        Ok(Self {
            params,
            j2_kg_m2,
            i11: super::geometry::inertia_about_shaft(&params),
            j12_amplitude: m * (d * x0c + ir * sin_b * cos_b),
            jzz_fixed: m * (x0c * x0c + ir),
            m_kg: m,
            a_m: params.a_m(),
            d_m: d,
            m_ir_cos2_beta: m * ir * cos_b * cos_b,
            mgd_j: m * params.g_m_per_s2() * d,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// J2 [kg m²].
    pub fn j2_kg_m2(&self) -> f64 {
        self.j2_kg_m2
    }

    /// I11 [kg m²], the moment of inertia about the shaft.
    pub fn i11_kg_m2(&self) -> f64 {
        self.i11
    }

    /// m g d [J]: the depth of the gravity term, m g z_C = −m g d cos φ1.
    pub fn mgd_j(&self) -> f64 {
        self.mgd_j
    }

    /// The mass matrix and its derivatives at φ1.
    #[inline]
    pub fn inertia(&self, phi1_rad: f64) -> Inertia {
        let (s, co) = super::trig::sin_cos(phi1_rad);
        self.inertia_sc(s, co)
    }

    #[inline]
    fn inertia_sc(&self, s: f64, co: f64) -> Inertia {
        let arm = self.a_m + self.d_m * s; // a + d sin φ1: the y of C
        let jzz = self.jzz_fixed + self.m_kg * arm * arm + self.m_ir_cos2_beta * co * co;
        Inertia {
            i11: self.i11,
            j12: self.j12_amplitude * co,
            jzz,
            k: self.j2_kg_m2 + jzz,
            j12_d1: -self.j12_amplitude * s,
            jzz_d1: 2.0 * co * (self.m_kg * self.d_m * arm - self.m_ir_cos2_beta * s),
        }
    }

    /// Jzz''(φ1) [kg m²] = m [−2 a d sin φ1 + 2 (d² − Ir cos²β) cos 2φ1].
    pub fn jzz_d2(&self, phi1_rad: f64) -> f64 {
        let (s, co) = phi1_rad.sin_cos();
        let n = self.m_kg * self.d_m * self.d_m - self.m_ir_cos2_beta;
        -2.0 * self.m_kg * self.a_m * self.d_m * s + 2.0 * n * (co - s) * (co + s)
    }

    /// Jzz(y) − Jzz(x) [kg m²] from sin y − sin x and cos y − cos x (computed without
    /// cancellation by the caller): m d (sin y − sin x)(2a + d (sin x + sin y)) +
    /// m Ir cos²β (cos y − cos x)(cos x + cos y).
    pub fn jzz_gap(&self, x_rad: f64, y_rad: f64, d_sin: f64, d_cos: f64) -> f64 {
        let (sx, cx) = x_rad.sin_cos();
        let (sy, cy) = y_rad.sin_cos();
        self.m_kg * self.d_m * d_sin * (2.0 * self.a_m + self.d_m * (sx + sy))
            + self.m_ir_cos2_beta * d_cos * (cx + cy)
    }

    /// J12''(φ1) [kg m²] = −J12(φ1).
    pub fn j12_d2(&self, phi1_rad: f64) -> f64 {
        -self.j12_amplitude * phi1_rad.cos()
    }

    /// The accelerations (φ1'', φ2'') [rad/s²]: the 2×2 linear solve of physics.md §7,
    ///
    /// ```text
    /// [ I11  J12 ] [φ1'']   [ ½ Jzz' φ2'² − m g d sin φ1 ]
    /// [ J12   K  ] [φ2''] = [ −J12' φ1'² − Jzz' φ1' φ2'  ],
    /// ```
    ///
    /// solved by eliminating φ2'' (the Schur complement μ = I11 − J12²/K > 0: the mass
    /// matrix is positive definite), so that as J2 → ∞ φ1'' tends to the §2 acceleration
    /// without cancellation.
    #[inline]
    pub fn accelerations(&self, y: &FreeState) -> (f64, f64) {
        let (s, co) = super::trig::sin_cos(y.phi1_rad);
        let m = self.inertia_sc(s, co);
        let (w1, w2) = (y.dphi1_rad_per_s, y.dphi2_rad_per_s);
        let r1 = 0.5 * m.jzz_d1 * w2 * w2 - self.mgd_j * s;
        let r2 = -m.j12_d1 * w1 * w1 - m.jzz_d1 * w1 * w2;
        let ratio = m.j12 / m.k;
        let mu = m.i11 - m.j12 * ratio;
        let ddphi1 = (r1 - ratio * r2) / mu;
        let ddphi2 = (r2 - m.j12 * ddphi1) / m.k;
        (ddphi1, ddphi2)
    }

    /// The vector field (φ1', φ2', φ1'', φ2'').
    #[inline]
    pub fn vector_field(&self, y: &FreeState) -> FreeState {
        let (a1, a2) = self.accelerations(y);
        FreeState::new(y.dphi1_rad_per_s, y.dphi2_rad_per_s, a1, a2)
    }

    /// The kinetic energy T = ½ I11 φ1'² + J12 φ1' φ2' + ½ K φ2'² [J].
    pub fn kinetic_energy_j(&self, y: &FreeState) -> f64 {
        let m = self.inertia(y.phi1_rad);
        let (w1, w2) = (y.dphi1_rad_per_s, y.dphi2_rad_per_s);
        0.5 * m.i11 * w1 * w1 + m.j12 * w1 * w2 + 0.5 * m.k * w2 * w2
    }

    /// The potential energy m g z_C = −m g d cos φ1 [J].
    pub fn potential_energy_j(&self, phi1_rad: f64) -> f64 {
        -self.mgd_j * phi1_rad.cos()
    }

    /// The energy E = T + m g z_C [J] (conserved).
    pub fn energy_j(&self, y: &FreeState) -> f64 {
        self.kinetic_energy_j(y) + self.potential_energy_j(y.phi1_rad)
    }

    /// The support's angular momentum p2 = J12 φ1' + K φ2' [kg m²/s] (conserved: φ2 is
    /// cyclic).
    pub fn p2(&self, y: &FreeState) -> f64 {
        let m = self.inertia(y.phi1_rad);
        m.j12 * y.dphi1_rad_per_s + m.k * y.dphi2_rad_per_s
    }

    /// The scale against which the energy's drift is relative: the sum of the magnitudes of
    /// its terms at `y`, ½ I11 φ1'² + |J12 φ1' φ2'| + ½ K φ2'² + m g d [J].
    pub fn energy_scale_j(&self, y: &FreeState) -> f64 {
        let m = self.inertia(y.phi1_rad);
        let (w1, w2) = (y.dphi1_rad_per_s, y.dphi2_rad_per_s);
        0.5 * m.i11 * w1 * w1 + (m.j12 * w1 * w2).abs() + 0.5 * m.k * w2 * w2 + self.mgd_j.abs()
    }

    /// The scale against which p2's drift is relative: |J12 φ1'| + |K φ2'| at `y`
    /// [kg m²/s].
    pub fn p2_scale(&self, y: &FreeState) -> f64 {
        let m = self.inertia(y.phi1_rad);
        (m.j12 * y.dphi1_rad_per_s).abs() + (m.k * y.dphi2_rad_per_s).abs()
    }

    /// The coefficients of the driven support (§2) at ω2 = `omega2_rad_per_s` with these
    /// parameters: the J2 → ∞ limit, and the §4 system of a relative equilibrium turning at
    /// that rate. A rate beyond ω2's range (a relative equilibrium's can be) scales the ω2²
    /// terms from ω2 = 1 rad/s.
    pub fn driven_coefficients(&self, omega2_rad_per_s: f64) -> Coefficients {
        if let Ok(p) = self.params.with(ParamField::Omega2, omega2_rad_per_s) {
            return Coefficients::from_params(&p);
        }
        // ω2 = 1 rad/s is inside ω2's range, so `with` succeeds.
        let unit = self
            .params
            .with(ParamField::Omega2, 1.0)
            .unwrap_or(self.params);
        let c1 = Coefficients::from_params(&unit);
        let w2 = omega2_rad_per_s * omega2_rad_per_s;
        Coefficients {
            k_g: c1.k_g,
            k_c: c1.k_c * w2,
            k_a: c1.k_a * w2,
        }
    }

    /// k_s of physics.md §9, 4 [e sin β (x0 + e cos β) + (r²/4) sin β cos β] / (r² D):
    /// J12 / I11 = k_s cos φ1.
    pub fn k_s(&self) -> f64 {
        self.j12_amplitude / self.i11
    }
}

impl OdeSystem<4> for FreeSupport {
    const ANGLES: [bool; 4] = [true, true, false, false];
    #[inline]
    fn rhs(&self, _t_s: f64, y: &[f64; 4]) -> [f64; 4] {
        let (a1, a2) = self.accelerations(&FreeState::from_array(*y));
        [y[2], y[3], a1, a2]
    }
}

/// The DOP853 integration of the free support (state (φ1, φ2, φ1', φ2'), both angles
/// continuous).
pub type Dop853Free = Dop853Solver<FreeSupport, 4>;

impl Dop853Free {
    /// Starts an integration at time `t0_s` from `y0`.
    pub fn new(
        support: FreeSupport,
        t0_s: f64,
        y0: FreeState,
        options: AdaptiveOptions,
    ) -> Result<Self, AdaptiveError> {
        Self::start(support, t0_s, y0.to_array(), options)
    }

    /// Current state (angles continuous).
    pub fn state(&self) -> FreeState {
        FreeState::from_array(self.y_continuous())
    }

    /// The state at a time within the last step, from the dense output.
    pub fn dense_state(&mut self, t_s: f64) -> FreeState {
        FreeState::from_array(self.dense_y(t_s))
    }

    /// Integrates up to exactly `t_s`, returning the state there.
    pub fn advance_to(&mut self, t_s: f64) -> Result<FreeState, AdaptiveError> {
        self.advance_to_y(t_s).map(FreeState::from_array)
    }
}

/// One output sample of a free-support trajectory.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct FreeSample {
    /// Time t [s].
    pub t_s: f64,
    /// State at t (angles continuous).
    pub state: FreeState,
    /// Energy E at t [J].
    pub energy_j: f64,
    /// p2 at t [kg m²/s].
    pub p2: f64,
}

impl FreeSample {
    /// The sample of `state` at `t_s`, with its invariants.
    pub fn at(support: &FreeSupport, t_s: f64, state: FreeState) -> Self {
        Self {
            t_s,
            state,
            energy_j: support.energy_j(&state),
            p2: support.p2(&state),
        }
    }
}

/// Samples of an adaptive free-support run at `n_samples` times evenly spaced over
/// [0, t_end] (inclusive), from dense output. `out` is cleared first. Returns the solver.
pub fn integrate_free_samples(
    support: FreeSupport,
    y0: FreeState,
    t_end_s: f64,
    n_samples: usize,
    options: AdaptiveOptions,
    out: &mut Vec<FreeSample>,
) -> Result<Dop853Free, AdaptiveError> {
    out.clear();
    out.reserve(n_samples);
    let mut solver = Dop853Free::new(support, 0.0, y0, options)?;
    for k in 0..n_samples {
        let t = super::integrators::sample::sample_time(t_end_s, n_samples, k);
        while solver.t_s() < t {
            solver.step(t_end_s)?;
        }
        let state = if k == 0 { y0 } else { solver.dense_state(t) };
        out.push(FreeSample::at(&support, t, state));
    }
    Ok(solver)
}

/// The relative drift of the invariants over samples: max |E − E0| / scale_E and
/// max |p2 − p2(0)| / scale_p2, the scales those of [`FreeSupport::energy_scale_j`] and
/// [`FreeSupport::p2_scale`] at the first sample (an invariant whose scale is 0 is exactly 0
/// and its drift is reported absolute).
pub fn invariant_drift(support: &FreeSupport, samples: &[FreeSample]) -> (f64, f64) {
    let Some(first) = samples.first() else {
        return (0.0, 0.0);
    };
    let scale_e = support.energy_scale_j(&first.state);
    let scale_p = support.p2_scale(&first.state);
    let rel = |x: f64, s: f64| if s > 0.0 { x / s } else { x };
    samples.iter().fold((0.0, 0.0), |(de, dp), s| {
        (
            de.max(rel((s.energy_j - first.energy_j).abs(), scale_e)),
            dp.max(rel((s.p2 - first.p2).abs(), scale_p)),
        )
    })
}
