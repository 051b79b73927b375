//! The sim's view of a free support (physics.md §7): the reduced system's portrait at the
//! selected trajectory's p2 ([`FreeMode`]), the switch between driven and free, and the
//! stepping of the free trajectories at the sim's 1 ms ticks. Each free trajectory is a
//! [`super::Trajectory`] like any other, stepping as a [`super::FreeTrajectory`] of
//! (φ1, φ2, φ1', φ2') and showing its disc's (φ1, φ1') as (φ, φ').

use crate::physics::Drive;
use crate::physics::free_support::{FreeState, FreeSupport, Support};
use crate::physics::motion::Motion;
use crate::physics::reduced::ReducedSystem;

use super::free_trajectory::{FreeTrajectory, reduced_portrait_curves};
use super::portrait::PortraitCurves;

/// Most Gauss–Legendre steps (all free trajectories together) one frame may take: about
/// 3.5 ms of work natively (0.43 µs a step). Beyond it playback slows, as for the driven
/// support's [`super::MAX_SUBSTEPS_PER_FRAME`].
pub const MAX_FREE_STEPS_PER_FRAME: u64 = 8_000;

/// The free support's portrait: the reduced system at the selected trajectory's p2.
#[derive(Clone, Debug)]
pub struct FreeMode {
    /// The reduced system the portrait shows, and its curves.
    reduced: ReducedSystem,
    curves: PortraitCurves,
}

impl FreeMode {
    /// The portrait of `support` at the p2 of the disc at rest at φ1 = 0 with φ2' = ω2.
    fn new(support: FreeSupport) -> Self {
        let reduced = ReducedSystem::new(support, rest_p2(&support));
        Self {
            curves: reduced_portrait_curves(&reduced),
            reduced,
        }
    }

    /// The model.
    pub fn support(&self) -> &FreeSupport {
        self.reduced.support()
    }

    /// J2 [kg m²].
    pub fn j2_kg_m2(&self) -> f64 {
        self.support().j2_kg_m2()
    }

    /// The reduced system the portrait shows (at the selected trajectory's p2; without
    /// trajectories, at the p2 of the disc at rest at φ1 = 0 with φ2' = ω2).
    pub fn reduced(&self) -> &ReducedSystem {
        &self.reduced
    }

    /// The reduced system's curves (energies in J).
    pub fn curves(&self) -> &PortraitCurves {
        &self.curves
    }

    /// Recomputes the portrait where `selected`'s p2 (that of the disc at rest without one)
    /// differs from the one shown.
    fn follow(&mut self, selected: Option<&FreeTrajectory>) {
        let support = *self.support();
        let p2 = selected.map_or_else(|| rest_p2(&support), FreeTrajectory::p2);
        if p2.to_bits() != self.reduced.p2().to_bits() {
            self.reduced = ReducedSystem::new(support, p2);
            self.curves = reduced_portrait_curves(&self.reduced);
        }
    }
}

/// p2 of the disc at rest at φ1 = 0 with φ2' = ω2.
fn rest_p2(support: &FreeSupport) -> f64 {
    support.p2(&FreeState::start(support.params(), 0.0, 0.0))
}

/// The sim's free-support side: the support switch, the portrait, the stepping.
impl super::Sim {
    /// How the support moves now.
    pub fn support(&self) -> Support {
        self.motion.support()
    }

    /// The free support's portrait, while the support is free.
    pub fn free_mode(&self) -> Option<&FreeMode> {
        self.free.as_ref()
    }

    /// The selected trajectory's free-support state, while the support is free.
    pub fn selected_free(&self) -> Option<&FreeTrajectory> {
        self.selected_trajectory().and_then(super::Trajectory::free)
    }

    /// Switches the support (an unchanged one changes nothing); every trajectory restarts.
    pub(super) fn set_support(&mut self, support: Support) {
        if support == self.support() {
            return;
        }
        let motion = match Motion::new(self.params(), Drive::Constant, support) {
            Ok(m) => m,
            Err(e) => {
                self.post_notice(format!("Support left as it is: {e}."));
                return;
            }
        };
        if motion.is_free() {
            // A free support has no programme: the drive goes back to constant.
            if !self.drive().is_constant() {
                self.post(super::Notice {
                    text: "The support is free: its speed programme is off (a free \
                           support turns as the disc lets it)."
                        .into(),
                    while_free: true,
                });
            }
        } else if self.notice.as_ref().is_some_and(|n| n.while_free) {
            // A notice about the free support ends with it.
            self.notice = None;
        }
        self.set_motion(motion);
        for t in &mut self.trajectories {
            t.restart(&self.motion, 0);
        }
        self.clock.reset();
    }

    /// Makes `motion` the sim's (the trajectories are restarted by the caller), with its
    /// free support's portrait.
    pub(super) fn set_motion(&mut self, motion: Motion) {
        self.free = motion.free_support().map(|&s| FreeMode::new(s));
        self.motion = motion;
    }

    /// The free support's portrait following the selected trajectory's p2.
    pub(super) fn follow_selected(&mut self) {
        let selected = self.selected.and_then(|i| self.trajectories.get(i));
        if let Some(free) = &mut self.free {
            free.follow(selected.and_then(super::Trajectory::free));
        }
    }
}
