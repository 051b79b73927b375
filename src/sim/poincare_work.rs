//! A stroboscopic Poincaré section (physics.md §9, modulated drive) as work that never blocks a
//! frame: every start's section advanced a bounded number of integrator steps at a time, round
//! robin over the starts so that the picture fills in evenly, in slices sized from the
//! measured throughput to a time budget per call (web-time's clock: natively each slice is
//! shared out among the cores, on the web it runs on the page's one). Each start keeps its own
//! integration ([`SectionRun`]), so the section is the same however the work is sliced, and
//! the same as [`crate::physics::poincare::stroboscopic_section`] of each start.

use crate::physics::integrators::{AdaptiveError, AdaptiveOptions};
use crate::physics::poincare::SectionRun;
use crate::physics::{DrivenCoefficients, State};

use super::atlas_work::{Throughput, stopwatch};

/// Integrator steps one start takes in one unit of work (a unit costs some tens of µs
/// whatever the parameters: a stiff or slowly modulated motion takes more units a period).
pub const STEPS_PER_UNIT: u64 = 64;
/// Units in the first slice (before any throughput is measured).
const FIRST_UNITS: usize = 8;
/// Units below which a slice stays on this thread.
const PARALLEL_MIN_UNITS: usize = 64;
/// Most slices in one call (a coarse clock may read a small slice as taking no time).
const MAX_SLICES_PER_CALL: usize = 16;

/// A section being computed: the points of every start so far.
#[derive(Clone, Debug)]
pub struct PoincareJob {
    equation: DrivenCoefficients,
    starts: Vec<State>,
    periods: u64,
    options: AdaptiveOptions,
    runs: Vec<SectionRun<DrivenCoefficients>>,
    /// Per start, the points so far (period 1, 2, …; φ wrapped into [−π, π)).
    points: Vec<Vec<State>>,
    /// The start the next slice begins with.
    cursor: usize,
    error: Option<(usize, AdaptiveError)>,
    throughput: Throughput,
}

impl PoincareJob {
    /// The section of `starts` over `periods` periods of the modulation of `equation` (which
    /// must be the modulated programme); nothing computed yet.
    pub fn new(
        equation: DrivenCoefficients,
        starts: Vec<State>,
        periods: u64,
        options: AdaptiveOptions,
    ) -> Result<Self, AdaptiveError> {
        let period_s = equation
            .drive()
            .period_s()
            .ok_or(AdaptiveError::InvalidOptions(
                "a stroboscopic section needs the modulated drive",
            ))?;
        let runs = starts
            .iter()
            .map(|&y0| SectionRun::new(equation, y0, period_s, periods, options))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            equation,
            points: vec![Vec::new(); starts.len()],
            starts,
            periods,
            options,
            runs,
            cursor: 0,
            error: None,
            throughput: Throughput::default(),
        })
    }

    /// Adds a start (at t = 0, as the others), its section computed with theirs from the
    /// next slice on; returns its index.
    pub fn push_start(&mut self, start: State) -> Result<usize, AdaptiveError> {
        let period_s = self
            .equation
            .drive()
            .period_s()
            .ok_or(AdaptiveError::InvalidOptions(
                "a stroboscopic section needs the modulated drive",
            ))?;
        let run = SectionRun::new(self.equation, start, period_s, self.periods, self.options)?;
        self.runs.push(run);
        self.starts.push(start);
        self.points.push(Vec::new());
        Ok(self.starts.len() - 1)
    }

    /// Removes start `i` and its points (the later starts move down by one); `false` for an
    /// unknown start.
    pub fn remove_start(&mut self, i: usize) -> bool {
        if i >= self.starts.len() {
            return false;
        }
        self.runs.remove(i);
        self.starts.remove(i);
        self.points.remove(i);
        self.cursor = 0;
        match self.error {
            Some((j, _)) if j == i => self.error = None,
            Some((j, e)) if j > i => self.error = Some((j - 1, e)),
            _ => {}
        }
        true
    }

    /// Points computed so far, over every start.
    pub fn points_done(&self) -> usize {
        self.points.iter().map(Vec::len).sum()
    }

    /// The equation (parameters and programme) of the section.
    pub fn equation(&self) -> &DrivenCoefficients {
        &self.equation
    }

    /// The starts, in order.
    pub fn starts(&self) -> &[State] {
        &self.starts
    }

    /// The points of start `i` so far (empty for an unknown start).
    pub fn points(&self, i: usize) -> &[State] {
        self.points.get(i).map_or(&[], Vec::as_slice)
    }

    /// Periods per start.
    pub fn periods(&self) -> u64 {
        self.periods
    }

    /// Whether every start is through, or the job stopped on an error.
    pub fn is_complete(&self) -> bool {
        self.error.is_some() || self.runs.iter().all(SectionRun::is_complete)
    }

    /// The start whose integration failed, and why (the job stops there).
    pub fn error(&self) -> Option<(usize, AdaptiveError)> {
        self.error
    }

    /// The fraction of the points computed, in [0, 1].
    pub fn progress(&self) -> f64 {
        let total = self.runs.len() as f64 * self.periods as f64;
        if total == 0.0 {
            return 1.0;
        }
        self.runs
            .iter()
            .map(|r| r.periods_done() as f64)
            .sum::<f64>()
            / total
    }

    /// Takes up to `max_units` units ([`STEPS_PER_UNIT`] steps of one start each), round
    /// robin over the unfinished starts; returns how many it took.
    pub fn work(&mut self, max_units: usize) -> usize {
        if self.is_complete() || max_units == 0 {
            return 0;
        }
        let n = self.runs.len();
        let chosen: Vec<usize> = (0..n)
            .map(|k| (self.cursor + k) % n)
            .filter(|&i| !self.runs[i].is_complete())
            .take(max_units)
            .collect();
        let Some(&last) = chosen.last() else {
            return 0;
        };
        self.cursor = (last + 1) % n;
        let runs: Vec<&SectionRun<DrivenCoefficients>> =
            chosen.iter().map(|&i| &self.runs[i]).collect();
        let results = crate::physics::parallel::map_each(&runs, PARALLEL_MIN_UNITS, |run| {
            let mut run = (*run).clone();
            let mut new_points = Vec::new();
            let result = run.advance(STEPS_PER_UNIT, &mut new_points);
            (run, new_points, result)
        });
        for (&i, (run, new_points, result)) in chosen.iter().zip(results) {
            self.runs[i] = run;
            self.points[i].extend(new_points);
            if let Err(e) = result
                && self.error.is_none()
            {
                self.error = Some((i, e));
            }
        }
        chosen.len()
    }

    /// Computes for at most about `budget_s` (a slice may run over by its own error; at most
    /// a fixed number of slices); returns the time it took [s].
    pub fn work_for(&mut self, budget_s: f64) -> f64 {
        let since_start_s = stopwatch();
        for _ in 0..MAX_SLICES_PER_CALL {
            let elapsed_s = since_start_s();
            if elapsed_s >= budget_s || self.is_complete() {
                break;
            }
            let since_slice_s = stopwatch();
            let units = self.throughput.slice(budget_s - elapsed_s, FIRST_UNITS);
            let done = self.work(units);
            self.throughput.measured(done, since_slice_s());
        }
        since_start_s()
    }
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::physics::poincare::{section_starts, stroboscopic_section};
    use crate::physics::{Drive, Preset};

    #[test]
    fn sliced_section_is_the_section_of_each_start() {
        let params = Preset::TiltedEight.params();
        let drive = Drive::Modulated {
            depth: 0.2,
            omega_rad_per_s: 30.0,
        };
        let d = DrivenCoefficients::new(&params, drive).unwrap();
        let options = AdaptiveOptions::with_tolerance(1e-10);
        let starts = section_starts(6);
        let mut job = PoincareJob::new(d, starts.clone(), 40, options).unwrap();
        let mut calls = 0;
        while !job.is_complete() {
            job.work_for(2e-4);
            calls += 1;
        }
        assert!(calls > 1, "in slices");
        assert!(job.error().is_none());
        assert_eq!(job.progress(), 1.0);
        for (i, &y0) in starts.iter().enumerate() {
            let mut whole = Vec::new();
            stroboscopic_section(d, y0, drive.period_s().unwrap(), 40, options, &mut whole)
                .unwrap();
            assert_eq!(job.points(i), whole.as_slice(), "start {i}");
            assert_eq!(whole.len(), 40);
        }
    }

    #[test]
    fn a_section_needs_the_modulated_drive() {
        let d = DrivenCoefficients::new(&Preset::FigureEight.params(), Drive::Constant).unwrap();
        assert!(PoincareJob::new(d, section_starts(2), 5, AdaptiveOptions::default()).is_err());
    }
}
