//! How the support moves (physics.md §2, §7, §9), as one type: at the parameters' constant
//! ω2, at a programmed ω2(t), or free with its own moment of inertia J2. What depends on which
//! of the three it is is decided here, once: the step rule (the equal sub-steps of a live
//! tick, the largest step a fixed-step run accepts), the energy a trajectory starts with and
//! the scale of its drift, the state the 3D scene draws ([`MotionState`]: the disc's φ, φ'
//! and the support's φ2, φ2') and which phase portrait the views show ([`PortraitKind`]).

use std::fmt;

use super::free_support::{FreeState, FreeSupport, J2Error, Support};
use super::integrators::{free_substeps_per_tick, step_size};
use super::{Coefficients, Drive, DriveError, DrivenCoefficients, Params, State};

/// The support's motion at a set of parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motion {
    params: Params,
    kind: MotionKind,
}

/// Which motion, with the equation of motion it needs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionKind {
    /// ω2 constant, the parameters' (the paper's one degree of freedom): φ'' = −V'(φ).
    Constant(Coefficients),
    /// ω2(t) programmed (physics.md §9): φ'' = −∂U(φ, t)/∂φ, on the programme's clock.
    Programmed(DrivenCoefficients),
    /// The support turns as the disc lets it (physics.md §7): (φ1, φ2) with φ2'(0) = ω2.
    Free(FreeSupport),
}

/// Why a motion could not be made: its programme or its J2 is out of range.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MotionError {
    /// The programme of ω2(t).
    Drive(DriveError),
    /// The free support's J2.
    J2(J2Error),
}

impl fmt::Display for MotionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Drive(e) => e.fmt(f),
            Self::J2(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for MotionError {}

impl From<DriveError> for MotionError {
    fn from(e: DriveError) -> Self {
        Self::Drive(e)
    }
}

impl From<J2Error> for MotionError {
    fn from(e: J2Error) -> Self {
        Self::J2(e)
    }
}

/// The state the 3D scene draws at one instant, for every motion.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MotionState {
    /// The disc's angle and rate (φ, φ'; φ1, φ1' with a free support) [rad, rad/s].
    pub disc: State,
    /// The support's angle φ2 [rad]: ω2 t, ∫ ω2 dt under a programme, the free support's own.
    pub phi2_rad: f64,
    /// The support's rate φ2' [rad/s]: ω2, ω2(t), the free support's own.
    pub dphi2_rad_per_s: f64,
}

impl MotionState {
    /// The free support's state as drawn.
    pub fn free(y: &FreeState) -> Self {
        Self {
            disc: State::new(y.phi1_rad, y.dphi1_rad_per_s),
            phi2_rad: y.phi2_rad,
            dphi2_rad_per_s: y.dphi2_rad_per_s,
        }
    }

    /// The same state seen from the support (the rotating frame): φ2 = 0.
    pub fn in_rotating_frame(self) -> Self {
        Self {
            phi2_rad: 0.0,
            ..self
        }
    }
}

/// Which phase portrait the views show for a motion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PortraitKind {
    /// The parameters' fixed portrait (constant ω2).
    Fixed,
    /// That of the instantaneous potential V(φ; ω2(t)) (a programme).
    Instantaneous,
    /// The reduced system's at the selected trajectory's p2 (the free support).
    Reduced,
}

impl Motion {
    /// The motion of `support` under `drive` at `params` (a free support has no programme:
    /// `drive` is then not looked at).
    pub fn new(params: &Params, drive: Drive, support: Support) -> Result<Self, MotionError> {
        let kind = match support {
            Support::Free { j2_kg_m2 } => MotionKind::Free(FreeSupport::new(*params, j2_kg_m2)?),
            Support::Driven if drive.is_constant() => {
                MotionKind::Constant(Coefficients::from_params(params))
            }
            Support::Driven => MotionKind::Programmed(DrivenCoefficients::new(params, drive)?),
        };
        Ok(Self {
            params: *params,
            kind,
        })
    }

    /// The constant speed of `params`.
    pub fn constant(params: &Params) -> Self {
        Self {
            params: *params,
            kind: MotionKind::Constant(Coefficients::from_params(params)),
        }
    }

    /// The programme `driven` made at `params` (ω2(t) from their ω2), kept as a programme
    /// even where it is constant (its step rule then gives the constant speed's steps).
    pub fn programmed(params: &Params, driven: DrivenCoefficients) -> Self {
        Self {
            params: *params,
            kind: MotionKind::Programmed(driven),
        }
    }

    /// The free support `support` (at its parameters).
    pub fn free(support: FreeSupport) -> Self {
        Self {
            params: *support.params(),
            kind: MotionKind::Free(support),
        }
    }

    /// The parameters.
    pub fn params(&self) -> &Params {
        &self.params
    }

    /// Which motion, with its equation.
    pub fn kind(&self) -> &MotionKind {
        &self.kind
    }

    /// The programme of ω2 (constant for the constant speed and the free support).
    pub fn drive(&self) -> Drive {
        match &self.kind {
            MotionKind::Programmed(d) => d.drive(),
            MotionKind::Constant(_) | MotionKind::Free(_) => Drive::Constant,
        }
    }

    /// Driven or free.
    pub fn support(&self) -> Support {
        match &self.kind {
            MotionKind::Free(s) => Support::Free {
                j2_kg_m2: s.j2_kg_m2(),
            },
            MotionKind::Constant(_) | MotionKind::Programmed(_) => Support::Driven,
        }
    }

    /// Whether the support is free.
    pub fn is_free(&self) -> bool {
        matches!(self.kind, MotionKind::Free(_))
    }

    /// The programme's equation of motion, where ω2 is programmed.
    pub fn programme(&self) -> Option<&DrivenCoefficients> {
        match &self.kind {
            MotionKind::Programmed(d) => Some(d),
            MotionKind::Constant(_) | MotionKind::Free(_) => None,
        }
    }

    /// The free support's model, where the support is free.
    pub fn free_support(&self) -> Option<&FreeSupport> {
        match &self.kind {
            MotionKind::Free(s) => Some(s),
            MotionKind::Constant(_) | MotionKind::Programmed(_) => None,
        }
    }

    /// Which portrait the views show.
    pub fn portrait_kind(&self) -> PortraitKind {
        match &self.kind {
            MotionKind::Constant(_) => PortraitKind::Fixed,
            MotionKind::Programmed(_) => PortraitKind::Instantaneous,
            MotionKind::Free(_) => PortraitKind::Reduced,
        }
    }

    /// The free support's start from the disc's (φ1, φ1') = `ic`: φ2 = 0, φ2'(0) = ω2.
    pub fn free_start(support: &FreeSupport, ic: State) -> FreeState {
        FreeState::start(support.params(), ic.phi_rad, ic.dphi_rad_per_s)
    }

    /// The equal sub-steps per tick of `tick_s` of the live step for the orbit from `initial`
    /// (the step rule, `integrators::step_size`, with this motion's rate).
    pub fn substeps_per_tick(&self, initial: State, tick_s: f64) -> u32 {
        match &self.kind {
            MotionKind::Constant(c) => step_size::substeps_for_orbit(c, initial, tick_s),
            MotionKind::Programmed(d) => step_size::substeps_for_driven_orbit(d, initial, tick_s),
            MotionKind::Free(s) => free_substeps_per_tick(s, &Self::free_start(s, initial), tick_s),
        }
    }

    /// The largest step [s] a fixed-step run of the driven support accepts (h ω ≤
    /// `step_size::ACCEPTED_H_OMEGA`); `None` where any step is (V constant, no programme)
    /// and for the free support, whose implicit scheme has no such limit.
    pub fn largest_accepted_step_s(&self) -> Option<f64> {
        match &self.kind {
            MotionKind::Constant(c) => step_size::largest_accepted_step_s(c),
            MotionKind::Programmed(d) => step_size::largest_accepted_driven_step_s(d),
            MotionKind::Free(_) => None,
        }
    }

    /// The driven support's energy at the programme's time `t_s` [1/s²]: E of V at constant
    /// speed, E(t) of the instantaneous potential V(φ; ω2(t)) under a programme; for the free
    /// support E [J] of the disc at `y` with the support starting at φ2' = ω2.
    pub fn energy_at(&self, t_s: f64, y: State) -> f64 {
        match &self.kind {
            MotionKind::Constant(c) => c.energy(y),
            MotionKind::Programmed(d) => d.energy_at(t_s, y),
            MotionKind::Free(s) => s.energy_j(&Self::free_start(s, y)),
        }
    }

    /// The scale the relative energy drift is measured in, at the programme's time `t_s`:
    /// |k_g| + |k_c| + |k_a| (of the instantaneous coefficients under a programme); for the
    /// free support the magnitudes of E's terms at `y` started as [`Self::energy_at`].
    pub fn energy_scale_at(&self, t_s: f64, y: State) -> f64 {
        match &self.kind {
            MotionKind::Constant(c) => c.scale(),
            MotionKind::Programmed(d) => d.coefficients_at(t_s).scale(),
            MotionKind::Free(s) => s.energy_scale_j(&Self::free_start(s, y)),
        }
    }

    /// The driven support's state as drawn at the programme's time `t_s` (the disc at `y`):
    /// φ2 = ω2 t at constant speed (t the trajectory's own time, `own_t_s`), ∫ ω2 dt under a
    /// programme; for the free support its start from `y`.
    pub fn state_at(&self, t_s: f64, own_t_s: f64, y: State) -> MotionState {
        match &self.kind {
            MotionKind::Constant(_) | MotionKind::Programmed(_) => MotionState {
                disc: y,
                phi2_rad: self.support_angle_at(t_s, own_t_s),
                dphi2_rad_per_s: self.omega2_at(t_s),
            },
            MotionKind::Free(s) => MotionState::free(&Self::free_start(s, y)),
        }
    }

    /// The support's speed at the programme's time `t_s` [rad/s]: the parameters' ω2 unless
    /// programmed (the free support's φ2' is its state's: this gives its start, ω2).
    pub fn omega2_at(&self, t_s: f64) -> f64 {
        match &self.kind {
            MotionKind::Programmed(d) => d.omega2_at(t_s),
            MotionKind::Constant(_) | MotionKind::Free(_) => self.params.omega2_rad_per_s(),
        }
    }

    /// The driven support's angle [rad] at the programme's time `t_s`, for a trajectory at
    /// its own time `own_t_s`: ω2 · `own_t_s` at constant speed, ∫ ω2 dt up to `t_s` under a
    /// programme (the free support's φ2 is its state's: this gives ω2 · `own_t_s`).
    pub fn support_angle_at(&self, t_s: f64, own_t_s: f64) -> f64 {
        match &self.kind {
            MotionKind::Programmed(d) => {
                d.drive().support_angle_at(d.omega2_start_rad_per_s(), t_s)
            }
            MotionKind::Constant(_) | MotionKind::Free(_) => {
                self.params.omega2_rad_per_s() * own_t_s
            }
        }
    }
}
