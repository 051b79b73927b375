//! The sim's free-support mode (physics.md §7): the trajectories as [`FreeTrajectory`]s
//! (state (φ1, φ2, φ1', φ2')), stepped at the sim's 1 ms ticks, and the reduced system's
//! portrait at the selected trajectory's p2. [`super::Sim`] owns one while the support is
//! free; each of its driven [`super::Trajectory`] records then shows the disc's (φ1, φ1') of
//! the free trajectory with the same index (so that every view of φ reads them as before).

use crate::physics::free_support::{FreeState, FreeSupport, J2Error, Support};
use crate::physics::reduced::ReducedSystem;
use crate::physics::{Params, State};

use super::Intent;
use super::free_support::{FreeTrajectory, reduced_portrait_curves};
use super::portrait::PortraitCurves;

/// Most Gauss–Legendre steps (all free trajectories together) one frame may take: about
/// 3.5 ms of work natively (0.43 µs a step). Beyond it playback slows, as for the driven
/// support's [`super::MAX_SUBSTEPS_PER_FRAME`].
pub const MAX_FREE_STEPS_PER_FRAME: u64 = 8_000;

/// The free support's part of the sim.
#[derive(Clone, Debug)]
pub struct FreeMode {
    support: FreeSupport,
    trajectories: Vec<FreeTrajectory>,
    /// The reduced system the portrait shows, and its curves.
    reduced: ReducedSystem,
    curves: PortraitCurves,
}

impl FreeMode {
    /// The free support at `params` and `j2_kg_m2`, with a trajectory from each initial
    /// condition (φ1, φ1') (φ2 = 0, φ2'(0) = ω2); the portrait at the first one's p2.
    pub fn new(params: Params, j2_kg_m2: f64, initial: &[State]) -> Result<Self, J2Error> {
        let support = FreeSupport::new(params, j2_kg_m2)?;
        let trajectories = initial
            .iter()
            .map(|&ic| FreeTrajectory::new(support, start(&params, ic)))
            .collect();
        let reduced = ReducedSystem::new(support, support.p2(&start(&params, State::default())));
        let mut mode = Self {
            support,
            trajectories,
            curves: reduced_portrait_curves(&reduced),
            reduced,
        };
        mode.follow(Some(0));
        Ok(mode)
    }

    /// The model.
    pub fn support(&self) -> &FreeSupport {
        &self.support
    }

    /// J2 [kg m²].
    pub fn j2_kg_m2(&self) -> f64 {
        self.support.j2_kg_m2()
    }

    /// The trajectories (same order as the sim's).
    pub fn trajectories(&self) -> &[FreeTrajectory] {
        &self.trajectories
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

    /// Recomputes the portrait where the selected trajectory's p2 differs from the one shown.
    pub(super) fn follow(&mut self, selected: Option<usize>) {
        let p2 = selected.and_then(|i| self.trajectories.get(i)).map_or_else(
            || {
                self.support
                    .p2(&start(self.support.params(), State::default()))
            },
            FreeTrajectory::p2,
        );
        if p2.to_bits() != self.reduced.p2().to_bits() {
            self.reduced = ReducedSystem::new(self.support, p2);
            self.curves = reduced_portrait_curves(&self.reduced);
        }
    }

    /// Adds a trajectory from (φ1, φ1') = `ic`.
    pub(super) fn add(&mut self, ic: State) {
        let t = FreeTrajectory::new(self.support, start(self.support.params(), ic));
        self.trajectories.push(t);
    }

    /// Restarts trajectory `index` from (φ1, φ1') = `ic`.
    pub(super) fn move_initial(&mut self, index: usize, ic: State) {
        if let Some(t) = self.trajectories.get_mut(index) {
            *t = FreeTrajectory::new(self.support, start(self.support.params(), ic));
        }
    }

    /// Removes trajectory `index`.
    pub(super) fn remove(&mut self, index: usize) {
        if index < self.trajectories.len() {
            self.trajectories.remove(index);
        }
    }

    /// Removes every trajectory.
    pub(super) fn clear(&mut self) {
        self.trajectories.clear();
    }

    /// Every trajectory back to its start.
    pub(super) fn reset(&mut self) {
        for t in &mut self.trajectories {
            *t = FreeTrajectory::new(self.support, t.initial);
        }
    }

    /// Gauss–Legendre steps per tick, all trajectories together.
    pub fn steps_per_tick(&self) -> u64 {
        self.trajectories
            .iter()
            .map(|t| u64::from(t.substeps()))
            .sum()
    }

    /// Advances every trajectory by `ticks` ticks (each on its own: its numbers do not
    /// depend on how the ticks are split over frames).
    pub(super) fn advance(&mut self, ticks: u64) {
        for t in &mut self.trajectories {
            t.advance(ticks);
        }
    }
}

/// The start of a free trajectory from the disc's (φ1, φ1'): φ2 = 0, φ2'(0) = ω2.
fn start(params: &Params, ic: State) -> FreeState {
    FreeState::start(params, ic.phi_rad, ic.dphi_rad_per_s)
}

/// The sim's free-support side: the mode switch, the intents' free half, the stepping.
impl super::Sim {
    /// How the support moves now.
    pub fn support(&self) -> Support {
        self.free
            .as_ref()
            .map_or(Support::Driven, |f| Support::Free {
                j2_kg_m2: f.j2_kg_m2(),
            })
    }

    /// The free support's part, while the support is free.
    pub fn free_mode(&self) -> Option<&FreeMode> {
        self.free.as_ref()
    }

    /// The selected trajectory's free-support state, while the support is free.
    pub fn selected_free(&self) -> Option<&FreeTrajectory> {
        let free = self.free.as_ref()?;
        self.selected.and_then(|i| free.trajectories().get(i))
    }

    /// Switches the support (an unchanged one changes nothing); every trajectory restarts.
    pub(super) fn set_support(&mut self, support: Support) {
        if support == self.support() {
            return;
        }
        match support {
            Support::Driven => {
                self.free = None;
                // A notice about the free support ends with it.
                if self.notice.as_ref().is_some_and(|n| n.while_free) {
                    self.notice = None;
                }
            }
            Support::Free { j2_kg_m2 } => {
                let ics = self.initial_conditions();
                match FreeMode::new(self.params, j2_kg_m2, &ics) {
                    Ok(mode) => {
                        self.free = Some(mode);
                        // A free support has no programme: the drive goes back to constant.
                        if self.driven.take().is_some() {
                            self.post(super::Notice {
                                text: "The support is free: its speed programme is off (a \
                                       free support turns as the disc lets it)."
                                    .into(),
                                while_free: true,
                            });
                        }
                    }
                    Err(e) => {
                        self.post_notice(format!("Support left as it is: {e}."));
                        return;
                    }
                }
            }
        }
        let c = self.portrait.coefficients;
        for t in &mut self.trajectories {
            t.restart(&c);
        }
        self.clock.reset();
        self.after_free_change();
    }

    /// The free half of `intent`, after the driven records took it (`before`: how many
    /// trajectories there were).
    pub(super) fn apply_free(&mut self, intent: Intent, before: usize) {
        let ics = match intent {
            Intent::SetParams(_) => self.initial_conditions(),
            _ => Vec::new(),
        };
        let Some(free) = &mut self.free else { return };
        match intent {
            Intent::SetParams(params) if *free.support().params() != params => {
                match FreeMode::new(params, free.j2_kg_m2(), &ics) {
                    Ok(mode) => *free = mode,
                    // J2 was valid and does not depend on the parameters.
                    Err(e) => self.post_notice(e.to_string()),
                }
            }
            Intent::AddTrajectory(ic) if self.trajectories.len() > before => free.add(ic),
            Intent::MoveInitial { index, to } => {
                if let Some(t) = self.trajectories.get(index)
                    && to.phi_rad.is_finite()
                    && to.dphi_rad_per_s.is_finite()
                {
                    free.move_initial(index, t.initial);
                }
            }
            Intent::Remove(index) => free.remove(index),
            Intent::Clear => free.clear(),
            Intent::Reset => free.reset(),
            _ => {}
        }
        self.after_free_change();
    }

    /// The driven records shown from the free trajectories, and the portrait following the
    /// selected one.
    fn after_free_change(&mut self) {
        let Some(free) = &mut self.free else { return };
        free.follow(self.selected);
        for (t, f) in self.trajectories.iter_mut().zip(free.trajectories()) {
            t.mirror_free(f);
        }
    }

    /// Up to `ticks` ticks of every free trajectory within `budget` (in the driven
    /// sub-steps' units: [`super::MAX_SUBSTEPS_PER_FRAME`] stands for
    /// [`MAX_FREE_STEPS_PER_FRAME`] Gauss–Legendre steps), at least one tick. Returns the
    /// ticks taken and the work in Gauss–Legendre steps.
    pub(super) fn run_free_ticks(&mut self, ticks: u64, budget: u64) -> (u64, u64) {
        let Some(free) = &mut self.free else {
            return (0, 0);
        };
        let per_tick = free.steps_per_tick().max(1);
        let steps_budget =
            budget.saturating_mul(MAX_FREE_STEPS_PER_FRAME) / super::MAX_SUBSTEPS_PER_FRAME.max(1);
        let n = ticks.min((steps_budget / per_tick).max(1));
        free.advance(n);
        self.clock_steps += n;
        self.after_free_change();
        (n, n * per_tick)
    }
}
