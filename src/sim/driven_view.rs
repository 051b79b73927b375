//! What the views show of a programmed support speed (physics.md §9): ω2(t) at the selected
//! trajectory's time, the phase portrait of the instantaneous potential V(φ; ω2(t)) (made
//! again only where ω2(t) changed, at most once per call of [`Sim::refresh_instantaneous`],
//! which the app makes once per frame), E(t), dE/dt and the two tilts; and the state and
//! bearing reactions the 3D view draws, for every motion.

use crate::physics::motion::MotionState;
use crate::physics::reactions::{driven_bearing_reactions, free_bearing_reactions};
use crate::physics::{PhasePortrait, Reactions, State, bearing_reactions};

use super::{PortraitCurves, Sim};

/// The phase portrait of the instantaneous potential at one ω2(t).
#[derive(Clone, Debug)]
pub(super) struct InstantPortrait {
    omega2_rad_per_s: f64,
    portrait: PhasePortrait,
    curves: PortraitCurves,
}

/// The two tilts of the instantaneous potential while a programme runs [1/s²]: they enter
/// φ'' as `k_a cos φ` and `euler cos φ` (φ'' = … + (k_a + euler) cos φ + …); a positive tilt
/// pushes φ towards φ > 0 near φ = 0.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Tilts {
    /// k_a(t) = ω2(t)² ĸ_a, the offset's tilt [1/s²].
    pub k_a: f64,
    /// −k_s ω2'(t), the Euler term's tilt [1/s²].
    pub euler: f64,
}

impl Sim {
    /// The selected trajectory's own time [s] (since its start or restart); 0 without a
    /// selection.
    pub fn selected_time_s(&self) -> f64 {
        self.selected_trajectory().map_or(0.0, |t| t.t_s())
    }

    /// The programme's time of the views [s]: the selected trajectory's place in the
    /// programme (the programme's clock, [`Sim::programme_time_s`], between ticks; it differs
    /// only while a tick too big for one frame is in progress), or the programme's clock
    /// without a selection.
    pub fn programme_now_s(&self) -> f64 {
        self.selected_trajectory()
            .map_or(self.programme_time_s(), |t| t.programme_t_s())
    }

    /// ω2(t) [rad/s] now under the programme (the parameters' ω2 at constant speed).
    pub fn omega2_now_rad_per_s(&self) -> f64 {
        self.motion.omega2_at(self.programme_now_s())
    }

    /// The support's angle now [rad]: ∫ ω2 dt over the programme so far (ω2 t of the
    /// selected trajectory's time at constant speed).
    pub fn support_angle_now_rad(&self) -> f64 {
        self.motion
            .support_angle_at(self.programme_now_s(), self.selected_time_s())
    }

    /// The support's angle [rad] at time `own_t_s` of trajectory `t` (since its start): ω2 t
    /// at constant speed, ∫ ω2 dt up to its place in the programme under one.
    pub fn support_angle_of(&self, t: &super::Trajectory, own_t_s: f64) -> f64 {
        // Every trajectory runs under the sim's motion (a programme from its start tick).
        self.motion
            .support_angle_at(t.start_tick() as f64 * super::DT_S + own_t_s, own_t_s)
    }

    /// The state the 3D view draws now, for every motion: the selected trajectory's disc
    /// (φ, φ'; at rest without a selection) and the support's angle and rate, φ2 and φ2'
    /// (the free support's own; ∫ ω2 dt and ω2(t) under a programme; ω2 t and ω2 at
    /// constant speed).
    pub fn motion_state_now(&self) -> MotionState {
        if let Some(f) = self.selected_free() {
            return MotionState::free(&f.state());
        }
        MotionState {
            disc: self
                .selected_trajectory()
                .map_or(State::default(), |t| t.state()),
            phi2_rad: self.support_angle_now_rad(),
            dphi2_rad_per_s: self.omega2_now_rad_per_s(),
        }
    }

    /// The bearing reactions (support-frame components) at the state the 3D view draws: with a
    /// free support at its φ2' and φ2'' (§7's accelerations), under a programmed speed at ω2(t)
    /// and ω2'(t) on the selected trajectory's clock, else at the constant ω2.
    pub fn reactions_now(&self) -> Reactions {
        if let Some(f) = self.selected_free() {
            return free_bearing_reactions(f.support(), &f.state());
        }
        let p = self.params();
        match self.selected_trajectory() {
            Some(t) => match t.drive() {
                Some(driven) => driven_bearing_reactions(p, driven, t.programme_t_s(), t.state()),
                None => bearing_reactions(p, t.state()),
            },
            None => bearing_reactions(p, State::default()),
        }
    }

    /// The two tilts now, under a programme (else `None`).
    pub fn tilts_now(&self) -> Option<Tilts> {
        let d = self.motion.programme()?;
        let t = self.programme_now_s();
        let w = d.omega2_at(t);
        Some(Tilts {
            k_a: w * w * d.kappa_a(),
            euler: -d.k_s() * d.domega2_at(t),
        })
    }

    /// E(t) of the instantaneous potential and its rate dE/dt [1/s², 1/s³] of the selected
    /// trajectory, under a programme (else `None`).
    pub fn energy_and_rate_now(&self) -> Option<(f64, f64)> {
        let d = self.motion.programme()?;
        let traj = self.selected_trajectory()?;
        let t = traj.programme_t_s();
        let y: State = traj.state();
        Some((d.energy_at(t, y), d.energy_rate_at(t, y)))
    }

    /// Makes the portrait of the instantaneous potential again where ω2(t) of the selected
    /// trajectory's time changed (the views show it); at constant speed drops it. Returns
    /// whether it was made again.
    pub fn refresh_instantaneous(&mut self) -> bool {
        let Some(&d) = self.motion.programme() else {
            self.instant = None;
            return false;
        };
        let t = self.programme_now_s();
        let w = d.omega2_at(t);
        if self
            .instant
            .as_ref()
            .is_some_and(|i| i.omega2_rad_per_s.to_bits() == w.to_bits())
        {
            return false;
        }
        let portrait = PhasePortrait::new(d.coefficients_at(t));
        let curves = PortraitCurves::new(&portrait);
        self.instant = Some(InstantPortrait {
            omega2_rad_per_s: w,
            portrait,
            curves,
        });
        true
    }

    /// The portrait the views show: that of the instantaneous potential at ω2(t) under a
    /// programme (as of the last [`Self::refresh_instantaneous`]), else [`Self::portrait`].
    pub fn portrait_now(&self) -> &PhasePortrait {
        self.instant
            .as_ref()
            .map_or(&self.portrait, |i| &i.portrait)
    }

    /// The ω2 [rad/s] of the portrait the views show.
    pub fn portrait_omega2_rad_per_s(&self) -> f64 {
        self.instant
            .as_ref()
            .map_or(self.params().omega2_rad_per_s(), |i| i.omega2_rad_per_s)
    }

    /// The curves of the portrait at the parameters' ω2, under a programme too: the
    /// modulated drive ω2 (1 + ε sin Ω t) is back at ω2 at each of the stroboscopic
    /// section's times t_k = k · 2π/Ω, so there the instantaneous potential is this one.
    pub fn constant_speed_curves(&self) -> &PortraitCurves {
        &self.curves
    }

    pub(super) fn instant_curves(&self) -> Option<&PortraitCurves> {
        self.instant.as_ref().map(|i| &i.curves)
    }
}
