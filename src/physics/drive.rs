//! A programmed support speed ω2(t) (physics.md §9): the programmes ([`Drive`]) and the
//! equation of motion they give ([`DrivenCoefficients`]),
//!
//! ```text
//! φ'' = −k_g sin φ + k_a(t) cos φ + k_c(t) sin φ cos φ − k_s ω2'(t) cos φ,
//! ```
//!
//! with k_c(t) = ω2(t)² N/D, k_a(t) = ω2(t)² · 4 a e sin β/(r² D) and the Euler term's
//! k_s = 4 [e sin β (x0 + e cos β) + (r²/4) sin β cos β] / (r² D) (dimensionless), in which
//! x0 enters the motion. The energy of the instantaneous potential, E = φ'²/2 + V(φ; ω2(t)),
//! changes at the rate dE/dt = −2 ω2 ω2' (ĸ_a sin φ + (ĸ_c/2) sin²φ) − k_s ω2' φ' cos φ.

use std::f64::consts::TAU;
use std::fmt;

use super::coefficients::ShapeFactors;
use super::fields::{self, Field, ValueError};
pub use super::fields::{MAX_MOD_OMEGA_RAD_PER_S, MAX_RAMP_S, MIN_RAMP_S};
use super::{Coefficients, Params, State};

/// How the support speed ω2(t) runs, starting from the parameters' ω2 at t = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(tag = "kind", rename_all = "kebab-case")]
pub enum Drive {
    /// ω2(t) = ω2: the constant speed of §2 (the motion has the first integral E).
    #[default]
    Constant,
    /// ω2(t) = ω2 + (ω2_end − ω2) σ(t/T), σ(u) = u² (3 − 2u) on [0, 1], 1 after: a smooth
    /// ramp (ω2' = (ω2_end − ω2) 6u(1 − u)/T is continuous and zero at both ends; ω2'' jumps
    /// at t = 0 and t = T).
    Ramp {
        /// Final speed ω2_end [rad/s], in the range of [`super::ParamField::Omega2`].
        omega2_end_rad_per_s: f64,
        /// Duration T [s], in [[`MIN_RAMP_S`], [`MAX_RAMP_S`]].
        duration_s: f64,
    },
    /// ω2(t) = ω2 (1 + ε sin Ω t).
    Modulated {
        /// Relative depth ε, in [0, 1) (ω2(t) never changes sign).
        depth: f64,
        /// Angular frequency Ω [rad/s], in (0, [`MAX_MOD_OMEGA_RAD_PER_S`]].
        omega_rad_per_s: f64,
    },
}

/// One number of a [`Drive`], for error messages and UI labels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DriveField {
    /// The ramp's final speed ω2_end [rad/s].
    Omega2End,
    /// The ramp's duration T [s].
    RampDuration,
    /// The modulation's depth ε.
    ModDepth,
    /// The modulation's frequency Ω [rad/s].
    ModOmega,
}

impl DriveField {
    /// Short machine name (`omega2_end`, `ramp_s`, `mod_depth`, `mod_omega`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Omega2End => "omega2_end",
            Self::RampDuration => "ramp_s",
            Self::ModDepth => "mod_depth",
            Self::ModOmega => "mod_omega",
        }
    }

    /// The number's row in the state's table ([`super::fields`]).
    pub fn field(self) -> Field {
        match self {
            Self::Omega2End => fields::OMEGA2_END,
            Self::RampDuration => fields::RAMP_S,
            Self::ModDepth => fields::MOD_DEPTH,
            Self::ModOmega => fields::MOD_OMEGA,
        }
    }

    /// Whether `value` is allowed (finite and in range).
    pub fn contains(self, value: f64) -> bool {
        self.field().contains(value)
    }

    /// "allowed range is … unit": the wording every front end uses for this number.
    pub fn allowed(self) -> String {
        self.field().allowed()
    }

    /// Reads a value from text: a finite number in range, or why not ("not a number; …",
    /// "not finite; …", "out of range; …", naming the range).
    pub fn parse_value(self, text: &str) -> Result<f64, ValueError> {
        self.field().parse(text)
    }
}

impl fmt::Display for DriveField {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A drive number that is not finite or out of its range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DriveError {
    /// The offending number.
    pub field: DriveField,
    /// The value given.
    pub value: f64,
}

impl fmt::Display for DriveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} = {} is invalid: {}",
            self.field,
            self.value,
            self.field.allowed()
        )
    }
}

impl std::error::Error for DriveError {}

impl Drive {
    /// The programme's name (`constant`, `ramp`, `modulated`).
    pub fn name(&self) -> &'static str {
        match self {
            Self::Constant => "constant",
            Self::Ramp { .. } => "ramp",
            Self::Modulated { .. } => "modulated",
        }
    }

    /// Itself where every number is in range, else the first that is not.
    pub fn validate(self) -> Result<Self, DriveError> {
        let check = |field: DriveField, value: f64| {
            if field.contains(value) {
                Ok(())
            } else {
                Err(DriveError { field, value })
            }
        };
        match self {
            Self::Constant => {}
            Self::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            } => {
                check(DriveField::Omega2End, omega2_end_rad_per_s)?;
                check(DriveField::RampDuration, duration_s)?;
            }
            Self::Modulated {
                depth,
                omega_rad_per_s,
            } => {
                check(DriveField::ModDepth, depth)?;
                check(DriveField::ModOmega, omega_rad_per_s)?;
            }
        }
        Ok(self)
    }

    /// Whether ω2 is constant (the [`Drive::Constant`] programme).
    pub fn is_constant(&self) -> bool {
        matches!(self, Self::Constant)
    }

    /// (ω2(t), ω2'(t)) [rad/s, rad/s²] for a programme that starts from `omega2_rad_per_s`
    /// at t = 0. Before t = 0 the speed is the starting one.
    #[inline]
    pub fn omega2_and_rate_at(&self, omega2_rad_per_s: f64, t_s: f64) -> (f64, f64) {
        match *self {
            Self::Constant => (omega2_rad_per_s, 0.0),
            Self::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            } => {
                let u = t_s / duration_s;
                if u >= 1.0 {
                    (omega2_end_rad_per_s, 0.0)
                } else if u <= 0.0 {
                    (omega2_rad_per_s, 0.0)
                } else {
                    let delta = omega2_end_rad_per_s - omega2_rad_per_s;
                    let sigma = u * u * (3.0 - 2.0 * u);
                    (
                        omega2_rad_per_s + delta * sigma,
                        delta * (6.0 * u * (1.0 - u)) / duration_s,
                    )
                }
            }
            Self::Modulated {
                depth,
                omega_rad_per_s,
            } => {
                let (s, c) = super::trig::sin_cos(omega_rad_per_s * t_s);
                (
                    omega2_rad_per_s * (1.0 + depth * s),
                    omega2_rad_per_s * (depth * omega_rad_per_s) * c,
                )
            }
        }
    }

    /// ω2(t) [rad/s] (see [`Self::omega2_and_rate_at`]).
    pub fn omega2_at(&self, omega2_rad_per_s: f64, t_s: f64) -> f64 {
        self.omega2_and_rate_at(omega2_rad_per_s, t_s).0
    }

    /// ω2'(t) [rad/s²] (see [`Self::omega2_and_rate_at`]).
    pub fn domega2_at(&self, omega2_rad_per_s: f64, t_s: f64) -> f64 {
        self.omega2_and_rate_at(omega2_rad_per_s, t_s).1
    }

    /// The support's angle φ2(t) = ∫₀ᵗ ω2 dt [rad] (0 at t = 0; before t = 0 at the starting
    /// speed): ω2 t at constant speed; for the ramp ω2 t + (ω2_end − ω2) T (u³ − u⁴/2) during
    /// it (u = t/T) and ω2 t + (ω2_end − ω2)(t − T/2) after; for the modulation
    /// ω2 (t + ε (1 − cos Ω t)/Ω).
    pub fn support_angle_at(&self, omega2_rad_per_s: f64, t_s: f64) -> f64 {
        match *self {
            Self::Constant => omega2_rad_per_s * t_s,
            Self::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            } => {
                let delta = omega2_end_rad_per_s - omega2_rad_per_s;
                let u = t_s / duration_s;
                let extra = if u <= 0.0 {
                    0.0
                } else if u >= 1.0 {
                    delta * (t_s - 0.5 * duration_s)
                } else {
                    delta * duration_s * (u * u * u * (1.0 - 0.5 * u))
                };
                omega2_rad_per_s * t_s + extra
            }
            Self::Modulated {
                depth,
                omega_rad_per_s,
            } => {
                // 1 − cos x = 2 sin²(x/2): no cancellation for small Ω t.
                let half = super::trig::sin_cos(0.5 * omega_rad_per_s * t_s).0;
                omega2_rad_per_s * (t_s + depth * 2.0 * half * half / omega_rad_per_s)
            }
        }
    }

    /// The largest |ω2(t)| over all t ≥ 0 [rad/s].
    pub fn max_abs_omega2(&self, omega2_rad_per_s: f64) -> f64 {
        match *self {
            Self::Constant => omega2_rad_per_s.abs(),
            // σ runs monotonically over [0, 1]: ω2 stays between its ends.
            Self::Ramp {
                omega2_end_rad_per_s,
                ..
            } => omega2_rad_per_s.abs().max(omega2_end_rad_per_s.abs()),
            Self::Modulated { depth, .. } => omega2_rad_per_s.abs() * (1.0 + depth),
        }
    }

    /// The largest |ω2'(t)| over all t ≥ 0 [rad/s²]: 1.5 |ω2_end − ω2| / T at mid-ramp,
    /// |ω2| ε Ω for the modulation.
    pub fn max_abs_domega2(&self, omega2_rad_per_s: f64) -> f64 {
        match *self {
            Self::Constant => 0.0,
            Self::Ramp {
                omega2_end_rad_per_s,
                duration_s,
            } => 1.5 * (omega2_end_rad_per_s - omega2_rad_per_s).abs() / duration_s,
            Self::Modulated {
                depth,
                omega_rad_per_s,
            } => omega2_rad_per_s.abs() * depth * omega_rad_per_s,
        }
    }

    /// The rate at which the programme itself changes [rad/s]: Ω for the modulation, π/T for
    /// the ramp (σ is close to the half cosine (1 − cos πu)/2), 0 for the constant speed. A
    /// fixed step resolves the programme where h times this is small.
    pub fn time_rate_rad_per_s(&self) -> f64 {
        match *self {
            Self::Constant => 0.0,
            Self::Ramp { duration_s, .. } => std::f64::consts::PI / duration_s,
            Self::Modulated {
                omega_rad_per_s, ..
            } => omega_rad_per_s,
        }
    }

    /// The first instant after `t_s` where ω2'' jumps (the end of a ramp, T), if any: an
    /// integrator steps onto it exactly rather than across it.
    #[inline]
    pub fn next_breakpoint_s(&self, t_s: f64) -> Option<f64> {
        match *self {
            Self::Ramp { duration_s, .. } if t_s < duration_s => Some(duration_s),
            _ => None,
        }
    }

    /// The modulation's period 2π/Ω [s] (the stroboscopic section's), for the modulated
    /// programme only.
    pub fn period_s(&self) -> Option<f64> {
        match *self {
            Self::Modulated {
                omega_rad_per_s, ..
            } => Some(TAU / omega_rad_per_s),
            _ => None,
        }
    }
}

/// The equation of motion of §9 under a programme: the parts of the coefficients that do not
/// change with ω2 and the programme itself. Built once per change of parameters or programme;
/// gives the force at (t, φ), the instantaneous [`Coefficients`], E(t) and dE/dt.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrivenCoefficients {
    /// The coefficients at the starting speed (exactly `Coefficients::from_params`).
    start: Coefficients,
    /// Starting speed ω2 [rad/s] (the parameters').
    omega2_rad_per_s: f64,
    drive: Drive,
    /// k_g [1/s²].
    k_g: f64,
    /// N and D of §2.
    n: f64,
    d: f64,
    /// a · 4 e sin β / (r² D) = ĸ_a [dimensionless], as the product that k_a uses.
    kappa_a: f64,
    /// a [m] and 4 e sin β / (r² D) [1/m], so that k_a(t) is computed as §2's k_a is.
    a_m: f64,
    geometric_per_m: f64,
    /// ĸ_c = N/D.
    kappa_c: f64,
    /// k_s [dimensionless].
    k_s: f64,
}

impl DrivenCoefficients {
    /// The equation of motion for these parameters under this programme (validated).
    pub fn new(params: &Params, drive: Drive) -> Result<Self, DriveError> {
        let drive = drive.validate()?;
        let f = ShapeFactors::of(params);
        // k_s = 4 e sin β (x0 + e cos β)/(r² D) + sin β cos β / D.
        let k_s = f.geometric_per_m * (params.x0_m() + params.e_m() * f.cos_beta)
            + f.sin_beta * f.cos_beta / f.d;
        Ok(Self {
            start: Coefficients::from_params(params),
            omega2_rad_per_s: params.omega2_rad_per_s(),
            drive,
            k_g: params.g_m_per_s2() * f.geometric_per_m,
            n: f.n,
            d: f.d,
            kappa_a: params.a_m() * f.geometric_per_m,
            a_m: params.a_m(),
            geometric_per_m: f.geometric_per_m,
            kappa_c: f.n / f.d,
            k_s,
        })
    }

    /// The programme.
    pub fn drive(&self) -> Drive {
        self.drive
    }

    /// The starting speed ω2 [rad/s].
    pub fn omega2_start_rad_per_s(&self) -> f64 {
        self.omega2_rad_per_s
    }

    /// The Euler coefficient k_s [dimensionless] (J12 / I11 = k_s cos φ).
    pub fn k_s(&self) -> f64 {
        self.k_s
    }

    /// ĸ_a = 4 a e sin β / (r² D) [dimensionless] (k_a = ω2² ĸ_a).
    pub fn kappa_a(&self) -> f64 {
        self.kappa_a
    }

    /// ĸ_c = N / D [dimensionless] (k_c = ω2² ĸ_c).
    pub fn kappa_c(&self) -> f64 {
        self.kappa_c
    }

    /// ω2(t) [rad/s].
    pub fn omega2_at(&self, t_s: f64) -> f64 {
        self.drive.omega2_at(self.omega2_rad_per_s, t_s)
    }

    /// ω2'(t) [rad/s²].
    pub fn domega2_at(&self, t_s: f64) -> f64 {
        self.drive.domega2_at(self.omega2_rad_per_s, t_s)
    }

    /// The coefficients at speed ω2 (as §2 computes them: at the starting speed exactly
    /// `Coefficients::from_params`).
    #[inline]
    fn coefficients_for(&self, omega2_rad_per_s: f64) -> Coefficients {
        let w2 = omega2_rad_per_s * omega2_rad_per_s;
        Coefficients {
            k_g: self.k_g,
            k_c: w2 * self.n / self.d,
            k_a: w2 * self.a_m * self.geometric_per_m,
        }
    }

    /// The coefficients of the instantaneous potential V(φ; ω2(t)) (for the constant
    /// programme those of the parameters, bit for bit).
    pub fn coefficients_at(&self, t_s: f64) -> Coefficients {
        if self.drive.is_constant() {
            return self.start;
        }
        self.coefficients_for(self.omega2_at(t_s))
    }

    /// φ'' at time t [rad/s²]: −V'(φ; ω2(t)) − k_s ω2'(t) cos φ.
    #[inline]
    pub fn acceleration_at(&self, t_s: f64, phi_rad: f64) -> f64 {
        self.acceleration_and_stiffness_at(t_s, phi_rad).0
    }

    /// φ'' and its gradient −∂φ''/∂φ = V''(φ; ω2(t)) − k_s ω2'(t) sin φ at time t
    /// [rad/s², 1/s²]. φ'' = −∂U/∂φ with U = V(φ; ω2(t)) + k_s ω2'(t) sin φ.
    #[inline]
    pub fn acceleration_and_stiffness_at(&self, t_s: f64, phi_rad: f64) -> (f64, f64) {
        let (w, dw) = self.drive.omega2_and_rate_at(self.omega2_rad_per_s, t_s);
        let c = self.coefficients_for(w);
        let (s, co) = super::trig::sin_cos(phi_rad);
        let euler = self.k_s * dw;
        (
            s * (c.k_c * co - c.k_g) + c.k_a * co - euler * co,
            c.k_g * co + c.k_a * s - c.k_c * (co - s) * (co + s) - euler * s,
        )
    }

    /// E(t) = φ'²/2 + V(φ; ω2(t)) [1/s²], the energy of the instantaneous potential.
    pub fn energy_at(&self, t_s: f64, y: State) -> f64 {
        self.coefficients_at(t_s).energy(y)
    }

    /// dE/dt = −2 ω2 ω2' (ĸ_a sin φ + (ĸ_c/2) sin²φ) − k_s ω2' φ' cos φ [1/s³] along the
    /// motion (physics.md §9).
    pub fn energy_rate_at(&self, t_s: f64, y: State) -> f64 {
        let (w, dw) = self.drive.omega2_and_rate_at(self.omega2_rad_per_s, t_s);
        let (s, c) = y.phi_rad.sin_cos();
        -2.0 * w * dw * (self.kappa_a * s + 0.5 * self.kappa_c * s * s)
            - self.k_s * dw * y.dphi_rad_per_s * c
    }

    /// ω² bounding |∂φ''/∂φ| over the circle and over the whole programme [1/s²]:
    /// √(k_g² + (|k_a|max + k_s |ω2'|max)²) + |k_c|max (the Euler term tilts like k_a does).
    pub fn stiffness_bound(&self) -> f64 {
        let c = self.coefficients_for(self.drive.max_abs_omega2(self.omega2_rad_per_s));
        let tilt = c.k_a.abs() + self.k_s.abs() * self.drive.max_abs_domega2(self.omega2_rad_per_s);
        c.k_g.hypot(tilt) + c.k_c.abs()
    }

    /// A speed scale for the orbit through `y0` [rad/s] under the programme (a heuristic, not
    /// a bound: the drive pumps energy in or out): the top speed of that energy in the
    /// stiffest instantaneous potential, plus the largest Euler impulse k_s |Δω2| (the
    /// ramp's k_s |ω2_end − ω2|, the modulation's 2 k_s ε |ω2|).
    pub fn top_speed_scale(&self, y0: State) -> f64 {
        let stiffest = self.coefficients_for(self.drive.max_abs_omega2(self.omega2_rad_per_s));
        let swing = match self.drive {
            Drive::Constant => 0.0,
            Drive::Ramp {
                omega2_end_rad_per_s,
                ..
            } => (omega2_end_rad_per_s - self.omega2_rad_per_s).abs(),
            Drive::Modulated { depth, .. } => 2.0 * depth * self.omega2_rad_per_s.abs(),
        };
        let e0 = self.start.energy(y0);
        // The same energy above the stiffest potential's floor, and above the start's.
        let a = stiffest.top_speed_bound(e0);
        let b = self.start.top_speed_bound(e0);
        a.max(b) + self.k_s.abs() * swing
    }
}

/// Lecture demonstrations of a programmed speed: parameters, programme and start together
/// (beside the six [`super::Preset`]s of the constant speed, which stay as they are).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DrivePreset {
    /// Spin-up through the pitchfork (physics.md §9): the tilted-eight disc (a = 0.5 mm) from
    /// (φ, φ') = (0.01, 0), ω2 ramped 20 → 50 rad/s over 10 s. A small libration round
    /// φ = 0 ends up librating in one of the two new wells: the offset's tilt k_a cos φ and
    /// the ramp's own −k_s ω2' cos φ compete (here the offset wins: the φ > 0 well).
    SpinUp,
}

impl DrivePreset {
    /// Every drive preset.
    pub const ALL: [Self; 1] = [Self::SpinUp];

    /// Kebab-case name.
    pub fn name(self) -> &'static str {
        match self {
            Self::SpinUp => "spin-up-through-the-pitchfork",
        }
    }

    /// The button's label.
    pub fn label(self) -> &'static str {
        match self {
            Self::SpinUp => "spin-up through the pitchfork",
        }
    }

    /// One line on what it shows.
    pub fn description(self) -> &'static str {
        match self {
            Self::SpinUp => {
                "ω2 from 20 to 50 rad/s over 10 s, a = 0.5 mm, from (0.01, 0): a libration round 0 \
                 ends in one of the two new wells (offset tilt vs. the ramp's Euler tilt)"
            }
        }
    }

    /// The parameters (those of the tilted eight, at ω2 = 20 rad/s).
    pub fn params(self) -> Params {
        match self {
            Self::SpinUp => {
                let base = super::Preset::TiltedEight.params().values();
                Params::from_values_unchecked(super::ParamValues {
                    omega2_rad_per_s: 20.0,
                    ..base
                })
            }
        }
    }

    /// The programme.
    pub fn drive(self) -> Drive {
        match self {
            Self::SpinUp => Drive::Ramp {
                omega2_end_rad_per_s: 50.0,
                duration_s: 10.0,
            },
        }
    }

    /// The start(s).
    pub fn initial_conditions(self) -> Vec<State> {
        match self {
            Self::SpinUp => vec![State::new(0.01, 0.0)],
        }
    }
}

/// A preset by its name: one of the constant speed's ([`super::Preset`]) or a programme's
/// ([`DrivePreset`]), as links (`preset=`) and scripts (`set({preset})`) take them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum NamedPreset {
    /// Parameters at constant speed, with their showcase trajectories.
    Params(super::Preset),
    /// Parameters with a programme and its start.
    Drive(DrivePreset),
}

impl NamedPreset {
    /// The preset of that name (kebab case).
    pub fn from_name(name: &str) -> Option<Self> {
        super::Preset::from_name(name)
            .map(Self::Params)
            .or_else(|| {
                DrivePreset::ALL
                    .into_iter()
                    .find(|p| p.name() == name)
                    .map(Self::Drive)
            })
    }

    /// Every name, comma-separated.
    pub fn names() -> String {
        let mut names = super::Preset::names();
        for p in DrivePreset::ALL {
            names.push_str(", ");
            names.push_str(p.name());
        }
        names
    }

    /// The parameters.
    pub fn params(self) -> Params {
        match self {
            Self::Params(p) => p.params(),
            Self::Drive(p) => p.params(),
        }
    }

    /// The programme (a constant-speed preset has none of its own: `None`).
    pub fn drive(self) -> Option<Drive> {
        match self {
            Self::Params(_) => None,
            Self::Drive(p) => Some(p.drive()),
        }
    }

    /// The trajectories' starts of a programme's preset (`None` for a constant-speed one:
    /// its parameters' showcase trajectories).
    pub fn initial_conditions(self) -> Option<Vec<State>> {
        match self {
            Self::Params(_) => None,
            Self::Drive(p) => Some(p.initial_conditions()),
        }
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::physics::ParamField;

    #[test]
    fn the_support_angle_is_the_integral_of_the_speed() {
        let programmes = [
            Drive::Constant,
            Drive::Ramp {
                omega2_end_rad_per_s: -35.0,
                duration_s: 2.5,
            },
            Drive::Modulated {
                depth: 0.3,
                omega_rad_per_s: 7.0,
            },
        ];
        for drive in programmes {
            let w0 = 20.0;
            // Simpson's rule on a fine grid against the closed form, and continuity at T.
            let n = 20_000;
            let t_end = 4.0;
            let h = t_end / n as f64;
            let mut integral = 0.0;
            for k in 0..n {
                let (a, b) = (k as f64 * h, (k + 1) as f64 * h);
                integral += h / 6.0
                    * (drive.omega2_at(w0, a)
                        + 4.0 * drive.omega2_at(w0, 0.5 * (a + b))
                        + drive.omega2_at(w0, b));
                if k % 1000 == 999 {
                    let exact = drive.support_angle_at(w0, b);
                    assert!(
                        (integral - exact).abs() < 1e-9 * exact.abs().max(1.0),
                        "{drive:?} at {b}: {integral} vs {exact}"
                    );
                }
            }
            assert_eq!(drive.support_angle_at(w0, 0.0), 0.0);
        }
    }
    use crate::physics::{ParamValues, Preset};

    #[test]
    fn the_spin_up_preset_is_valid_and_as_physics_md_says() {
        let p = DrivePreset::SpinUp.params();
        assert!(Params::new(p.values()).is_ok());
        assert_eq!(p.values().a_m, 0.0005);
        assert_eq!(p.omega2_rad_per_s(), 20.0);
        assert!(DrivePreset::SpinUp.drive().validate().is_ok());
    }

    fn ramp() -> Drive {
        Drive::Ramp {
            omega2_end_rad_per_s: 50.0,
            duration_s: 10.0,
        }
    }

    #[test]
    fn ramp_profile_is_smooth_and_reaches_its_end() {
        let d = ramp();
        assert_eq!(d.omega2_at(20.0, 0.0), 20.0);
        assert_eq!(d.omega2_at(20.0, 10.0), 50.0);
        assert_eq!(d.omega2_at(20.0, 12.0), 50.0);
        assert_eq!(d.omega2_at(20.0, 5.0), 35.0);
        assert_eq!(d.domega2_at(20.0, 0.0), 0.0);
        assert_eq!(d.domega2_at(20.0, 10.0), 0.0);
        // ω2' = 30 · 6 · ½ · ½ / 10 at mid-ramp, the largest.
        assert!((d.domega2_at(20.0, 5.0) - 4.5).abs() < 1e-15);
        assert_eq!(d.max_abs_domega2(20.0), 4.5);
        // ω2' is the derivative of ω2 (central differences).
        for t in [0.7, 3.3, 9.9] {
            let h = 1e-5;
            let fd = (d.omega2_at(20.0, t + h) - d.omega2_at(20.0, t - h)) / (2.0 * h);
            assert!((fd - d.domega2_at(20.0, t)).abs() < 1e-8, "t = {t}");
        }
        assert_eq!(d.next_breakpoint_s(0.0), Some(10.0));
        assert_eq!(d.next_breakpoint_s(10.0), None);
    }

    #[test]
    fn modulation_rate_is_the_derivative() {
        let d = Drive::Modulated {
            depth: 0.3,
            omega_rad_per_s: 7.0,
        };
        for t in [0.0, 0.4, 2.1] {
            let h = 1e-6;
            let fd = (d.omega2_at(40.0, t + h) - d.omega2_at(40.0, t - h)) / (2.0 * h);
            assert!((fd - d.domega2_at(40.0, t)).abs() < 1e-6, "t = {t}");
        }
        assert_eq!(d.period_s(), Some(TAU / 7.0));
        assert!((d.max_abs_omega2(40.0) - 52.0).abs() < 1e-12);
    }

    #[test]
    fn constant_programme_gives_the_parameters_coefficients_bit_for_bit() {
        for preset in Preset::ALL {
            let p = preset.params();
            let c = Coefficients::from_params(&p);
            let d = DrivenCoefficients::new(&p, Drive::Constant).unwrap();
            assert_eq!(d.coefficients_at(3.7), c);
            // Also through the general formula, at the starting speed.
            assert_eq!(d.coefficients_for(p.omega2_rad_per_s()), c);
            for phi in [-2.0, 0.3, 1.0] {
                assert_eq!(
                    d.acceleration_at(1.0, phi).to_bits(),
                    c.acceleration(phi).to_bits()
                );
                let (f, v2) = d.acceleration_and_stiffness_at(1.0, phi);
                assert_eq!((f, v2), c.acceleration_and_stiffness(phi));
                assert_eq!(d.energy_rate_at(1.0, State::new(phi, 2.0)), 0.0);
            }
        }
    }

    #[test]
    fn k_s_and_kappas_as_in_physics_md() {
        let p = Params::new(ParamValues {
            x0_m: 0.03,
            a_m: 0.002,
            ..Preset::FigureEight.params().values()
        })
        .unwrap();
        let d = DrivenCoefficients::new(&p, ramp()).unwrap();
        let (e, r, b, x0, a) = (0.04_f64, 0.12_f64, 60_f64.to_radians(), 0.03, 0.002);
        let eps = 1.0 + (2.0 * e / r).powi(2);
        let big_d = eps * b.sin().powi(2) + 1.0;
        let n = eps * b.sin().powi(2) - 1.0;
        let k_s = 4.0 * (e * b.sin() * (x0 + e * b.cos()) + r * r / 4.0 * b.sin() * b.cos())
            / (r * r * big_d);
        assert!((d.k_s() - k_s).abs() < 1e-14, "{} vs {k_s}", d.k_s());
        assert!((d.kappa_c() - n / big_d).abs() < 1e-14);
        let kappa_a = 4.0 * a * e * b.sin() / (r * r * big_d);
        assert!((d.kappa_a() - kappa_a).abs() < 1e-14);
        // The instantaneous coefficients are §2's at ω2(t).
        let t = 4.0;
        let w = d.omega2_at(t);
        let c = d.coefficients_at(t);
        let at_w = Coefficients::from_params(&p.with(ParamField::Omega2, w).unwrap());
        assert!((c.k_c - at_w.k_c).abs() <= 1e-12 * at_w.k_c.abs());
        assert!((c.k_a - at_w.k_a).abs() <= 1e-12 * at_w.k_a.abs());
        assert_eq!(c.k_g, at_w.k_g);
    }

    #[test]
    fn energy_rate_is_the_derivative_of_the_energy_along_the_motion() {
        let p = Preset::TiltedEight.params();
        let p = p.with(ParamField::X0, 0.05).unwrap();
        for drive in [
            ramp(),
            Drive::Modulated {
                depth: 0.4,
                omega_rad_per_s: 9.0,
            },
        ] {
            let d = DrivenCoefficients::new(&p, drive).unwrap();
            // d/dt E(t, φ(t), φ'(t)) by the chain rule with a central difference in each
            // argument, φ'' from the equation of motion.
            for (t, y) in [(1.3, State::new(0.4, -2.0)), (6.0, State::new(-2.5, 5.0))] {
                let h = 1e-6;
                let de_dt = (d.energy_at(t + h, y) - d.energy_at(t - h, y)) / (2.0 * h);
                let de_dphi = (d.energy_at(t, State::new(y.phi_rad + h, y.dphi_rad_per_s))
                    - d.energy_at(t, State::new(y.phi_rad - h, y.dphi_rad_per_s)))
                    / (2.0 * h);
                let chain = de_dt
                    + de_dphi * y.dphi_rad_per_s
                    + y.dphi_rad_per_s * d.acceleration_at(t, y.phi_rad);
                let rate = d.energy_rate_at(t, y);
                assert!(
                    (chain - rate).abs() < 1e-5 * (1.0 + rate.abs()),
                    "{drive:?} t = {t}: {chain} vs {rate}"
                );
            }
        }
    }

    #[test]
    fn bad_programmes_are_refused_naming_the_number() {
        let p = Preset::FigureEight.params();
        for (drive, field) in [
            (
                Drive::Ramp {
                    omega2_end_rad_per_s: 2e4,
                    duration_s: 1.0,
                },
                DriveField::Omega2End,
            ),
            (
                Drive::Ramp {
                    omega2_end_rad_per_s: 2.0,
                    duration_s: 0.0,
                },
                DriveField::RampDuration,
            ),
            (
                Drive::Modulated {
                    depth: 1.0,
                    omega_rad_per_s: 1.0,
                },
                DriveField::ModDepth,
            ),
            (
                Drive::Modulated {
                    depth: 0.5,
                    omega_rad_per_s: f64::NAN,
                },
                DriveField::ModOmega,
            ),
        ] {
            let err = DrivenCoefficients::new(&p, drive).unwrap_err();
            assert_eq!(err.field, field);
            assert!(err.to_string().contains("allowed range"), "{err}");
        }
        assert_eq!(
            DriveField::ModDepth
                .parse_value("1")
                .unwrap_err()
                .to_string(),
            "out of range; allowed range is [0, 1) (relative)"
        );
        assert_eq!(DriveField::RampDuration.parse_value("1e4"), Ok(1e4));
    }
}
