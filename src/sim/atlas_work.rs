//! One regime atlas as work that never blocks a frame: its cells ([`AtlasJob`]) and its
//! transition curves ([`TransitionCurvesJob`]) computed for at most a given time per call,
//! in slices sized from the measured throughput, coarse to fine. The clock is web-time's, so
//! the same code runs natively (each slice shared among the cores) and in the browser.

use crate::physics::Params;

use super::{AtlasAxis, AtlasJob, TransitionCurvesJob};

/// Share of the time the curves get while the cells are not complete either.
pub const CURVES_SHARE: f64 = 0.4;
/// Cells computed before the picture counts as coarse but whole (the stride-16 lattice of a
/// 257 × 257 grid).
pub const COARSE_CELLS: usize = 17 * 17;
/// Curves joined on a lattice this fine (or finer) [cells] count as coarse but whole.
pub const COARSE_CURVE_STRIDE: usize = 16;
/// Most cells or grid lines in one slice.
const MAX_SLICE: usize = 1 << 16;
/// Most slices in one call: normally a few fill the budget; this bounds a call where the clock
/// is coarse (browsers may round performance.now() to 0.1 ms or more, so that a small slice
/// reads as taking no time).
const MAX_SLICES_PER_CALL: usize = 16;
/// The first slices (before any throughput is measured): cells, lines.
const FIRST_CELLS: usize = 64;
const FIRST_LINES: usize = 4;

/// Measured speed of one kind of work [items/s], to size each slice to the time left.
#[derive(Clone, Copy, Debug, Default)]
pub struct Throughput {
    per_s: Option<f64>,
}

impl Throughput {
    /// Items to do in `time_s`: `first` before anything is measured; at least one.
    pub(super) fn slice(&self, time_s: f64, first: usize) -> usize {
        match self.per_s {
            // f64 → usize saturates; at least one item, so that work always advances.
            Some(rate) => ((rate * time_s) as usize).clamp(1, MAX_SLICE),
            None => first,
        }
    }

    pub(super) fn measured(&mut self, items: usize, elapsed_s: f64) {
        if items == 0 || elapsed_s <= 0.0 {
            return;
        }
        let rate = items as f64 / elapsed_s;
        // Smoothed: one slow slice (a thread start, a page fault) does not halve the next.
        self.per_s = Some(self.per_s.map_or(rate, |r| 0.5 * (r + rate)));
    }

    /// The measured speed [items/s], once there is one.
    pub fn per_s(&self) -> Option<f64> {
        self.per_s
    }
}

/// The speeds of cells and of grid lines, kept from one atlas to the next (same machine).
#[derive(Clone, Copy, Debug, Default)]
pub struct WorkRates {
    /// Cells [1/s].
    pub cells: Throughput,
    /// Grid lines swept for the curves [1/s].
    pub lines: Throughput,
}

/// One atlas being computed: cells and curves over the same grid.
#[derive(Clone, Debug)]
pub struct AtlasWork {
    cells: AtlasJob,
    curves: TransitionCurvesJob,
}

impl AtlasWork {
    /// The atlas over x × y, the other parameters as in `base`; nothing computed yet.
    pub fn new(base: Params, x: AtlasAxis, y: AtlasAxis) -> Self {
        Self {
            curves: TransitionCurvesJob::new(base, x.clone(), y.clone()),
            cells: AtlasJob::new(base, x, y),
        }
    }

    /// The cells.
    pub fn cells(&self) -> &AtlasJob {
        &self.cells
    }

    /// The transition curves.
    pub fn curves(&self) -> &TransitionCurvesJob {
        &self.curves
    }

    /// Whether cells and curves are complete.
    pub fn is_complete(&self) -> bool {
        self.cells.is_complete() && self.curves.is_complete()
    }

    /// Whether enough cells are computed for a coarse but whole picture.
    pub fn picture_ready(&self) -> bool {
        self.cells.is_complete() || self.cells.cells_done() >= COARSE_CELLS
    }

    /// Whether the curves are joined on a coarse lattice at least.
    pub fn curves_ready(&self) -> bool {
        self.curves.is_complete()
            || self
                .curves
                .joined_stride()
                .is_some_and(|s| s <= COARSE_CURVE_STRIDE)
    }

    /// The fraction done, cells and curves weighted by their cost, in [0, 1].
    pub fn progress(&self) -> f64 {
        let (nx, ny) = (self.cells.x().values.len(), self.cells.y().values.len());
        // A grid line costs some 30 cells.
        let w = (nx * ny) as f64 / (nx * ny + 30 * (nx + ny)) as f64;
        w * self.cells.progress() + (1.0 - w) * self.curves.progress()
    }

    /// Computes for at most about `budget_s` (one slice may run over by its own error; at
    /// most a fixed number of slices):
    /// the curves first (up to [`CURVES_SHARE`] of it while cells remain), then cells; the
    /// slices sized by `rates`, which it updates. Returns the time it took [s].
    pub fn work_for(&mut self, budget_s: f64, rates: &mut WorkRates) -> f64 {
        let since_start_s = stopwatch();
        let mut curves_s = 0.0;
        for _ in 0..MAX_SLICES_PER_CALL {
            let elapsed_s = since_start_s();
            if elapsed_s >= budget_s || self.is_complete() {
                break;
            }
            let cells_done = self.cells.is_complete();
            let since_slice_s = stopwatch();
            if !self.curves.is_complete() && (cells_done || curves_s < CURVES_SHARE * budget_s) {
                let time_s = if cells_done {
                    budget_s - elapsed_s
                } else {
                    CURVES_SHARE * budget_s - curves_s
                };
                let n = self.curves.work(rates.lines.slice(time_s, FIRST_LINES));
                let dt = since_slice_s();
                curves_s += dt;
                rates.lines.measured(n, dt);
            } else {
                let n = self
                    .cells
                    .work(rates.cells.slice(budget_s - elapsed_s, FIRST_CELLS));
                rates.cells.measured(n, since_slice_s());
            }
        }
        since_start_s()
    }
}

/// A clock started now: the seconds since, on wasm32 too (web-time: performance.now() in the
/// browser; natively it is std's `Instant`, which the wasm32 ban on that type need not cover).
#[allow(clippy::disallowed_types)]
pub(super) fn stopwatch() -> impl Fn() -> f64 {
    let start = web_time::Instant::now();
    move || start.elapsed().as_secs_f64()
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::physics::{ParamField, Preset};

    #[test]
    fn work_in_slices_gives_the_atlas_of_one_go() {
        let base = Preset::TiltedEight.params();
        let x = AtlasAxis::new(ParamField::Omega2, 0.0, 80.0, 33).unwrap();
        let y = AtlasAxis::new(ParamField::A, -0.01, 0.01, 33).unwrap();
        let mut sliced = AtlasWork::new(base, x.clone(), y.clone());
        let mut rates = WorkRates::default();
        let mut calls = 0;
        while !sliced.is_complete() {
            sliced.work_for(1e-4, &mut rates);
            calls += 1;
        }
        assert!(calls > 1, "in slices");
        assert!(rates.cells.per_s().is_some() && rates.lines.per_s().is_some());
        let mut whole = AtlasWork::new(base, x, y);
        whole.work_for(1e3, &mut rates);
        assert!(whole.is_complete());
        assert_eq!(sliced.cells(), whole.cells());
        assert_eq!(sliced.curves().curves(), whole.curves().curves());
        assert!(!whole.curves().curves().is_empty());
    }
}
