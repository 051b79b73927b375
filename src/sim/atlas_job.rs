//! The regime atlas as resumable work: computed coarse to fine, a bounded number of cells at a
//! time, so that a view can fill it in over frames without ever blocking one. The order of
//! the cells is fixed by the grid alone, so the atlas is the same natively (where each slice
//! of work is shared out among the cores) and on the web (one core).

use crate::physics::{ParamError, ParamField, Params, Regime, linspace};

/// Most cells along one axis.
pub const MAX_AXIS_CELLS: usize = 1024;

/// One axis of the atlas: a parameter and its values, both ends included.
#[derive(Clone, Debug, PartialEq)]
pub struct AtlasAxis {
    /// The parameter along this axis (one of [`ParamField::MOTION`]).
    pub field: ParamField,
    /// Its grid values, ascending.
    pub values: Vec<f64>,
}

impl AtlasAxis {
    /// `n` values evenly spaced over [from, to] (n clamped to [2, `MAX_AXIS_CELLS`]); fails
    /// where an end is outside the field's range.
    pub fn new(field: ParamField, from: f64, to: f64, n: usize) -> Result<Self, ParamError> {
        let range = field.range();
        for value in [from, to] {
            if !(value.is_finite() && (range.min..=range.max).contains(&value)) {
                return Err(ParamError { field, value });
            }
        }
        Ok(Self {
            field,
            values: linspace(from, to, n.clamp(2, MAX_AXIS_CELLS)),
        })
    }
}

/// The atlas being filled in: the regime of every cell computed so far.
#[derive(Clone, Debug, PartialEq)]
pub struct AtlasJob {
    base: Params,
    x: AtlasAxis,
    y: AtlasAxis,
    /// Row-major (y outer), `None` until computed.
    cells: Vec<Option<Regime>>,
    /// Cell indices in the order they are computed: every 2^k-th cell of both axes first,
    /// from the coarsest stride down to 1.
    order: Vec<u32>,
    /// How many of `order` are done.
    done: usize,
}

impl AtlasJob {
    /// A job for the grid x × y, the other parameters as in `base`. Nothing is computed yet.
    pub fn new(base: Params, x: AtlasAxis, y: AtlasAxis) -> Self {
        let (nx, ny) = (x.values.len(), y.values.len());
        Self {
            base,
            order: coarse_to_fine(nx, ny),
            cells: vec![None; nx * ny],
            x,
            y,
            done: 0,
        }
    }

    /// The parameters the other axes keep.
    pub fn base(&self) -> &Params {
        &self.base
    }
    /// The x axis.
    pub fn x(&self) -> &AtlasAxis {
        &self.x
    }
    /// The y axis.
    pub fn y(&self) -> &AtlasAxis {
        &self.y
    }

    /// Computes up to `max_cells` more cells, coarse to fine; returns how many. Natively the
    /// slice is shared out among the cores (the cells, and their order, are the same).
    pub fn work(&mut self, max_cells: usize) -> usize {
        let end = (self.done + max_cells).min(self.order.len());
        let slice = &self.order[self.done..end];
        let results = compute(&self.base, &self.x, &self.y, slice);
        for (&index, regime) in slice.iter().zip(results) {
            self.cells[index as usize] = regime;
        }
        let n = end - self.done;
        self.done = end;
        n
    }

    /// Whether every cell is computed.
    pub fn is_complete(&self) -> bool {
        self.done == self.order.len()
    }

    /// The fraction of cells computed, in [0, 1].
    pub fn progress(&self) -> f64 {
        if self.order.is_empty() {
            1.0
        } else {
            self.done as f64 / self.order.len() as f64
        }
    }

    /// The regime computed at cell (i along x, j along y), if it is.
    pub fn cell(&self, i: usize, j: usize) -> Option<Regime> {
        self.cells
            .get(j * self.x.values.len() + i)
            .copied()
            .flatten()
    }

    /// How many cells are computed (the first ones of the coarse-to-fine order).
    pub fn cells_done(&self) -> usize {
        self.done
    }

    /// The cells computed since the first `from` (in the order they were computed), each with
    /// the square of cells it stands for in [`Self::display`] until finer ones arrive: painting
    /// each block in turn over an empty picture gives `display` everywhere, so a view can keep
    /// its picture up to date by painting only what is new.
    pub fn blocks_since(&self, from: usize) -> impl Iterator<Item = DisplayBlock> + '_ {
        let nx = self.x.values.len();
        let top = top_stride(nx, self.y.values.len());
        self.order[from.min(self.done)..self.done]
            .iter()
            .filter_map(move |&index| {
                let index = index as usize;
                let (i, j) = (index % nx, index / nx);
                let regime = self.cells[index]?;
                // The level a cell is computed at: the largest stride (up to the top one) that
                // divides both of its indices. The first cell stands for the whole grid until
                // the others of the top level arrive (2 · top ≥ nx, ny).
                let mut stride = 1;
                while stride < top && i % (2 * stride) == 0 && j % (2 * stride) == 0 {
                    stride *= 2;
                }
                if index == 0 {
                    stride = 2 * top;
                }
                Some(DisplayBlock {
                    i,
                    j,
                    stride,
                    regime,
                })
            })
    }

    /// What to show at cell (i, j) while the atlas fills in: the cell itself where computed,
    /// else the nearest coarser cell below and to the left that is (the coarse picture first).
    pub fn display(&self, i: usize, j: usize) -> Option<Regime> {
        // Up to a stride beyond the grid, whose only lattice point is the first cell.
        let beyond = 2 * self.x.values.len().max(self.y.values.len());
        let mut stride = 1;
        while stride <= beyond {
            if let Some(r) = self.cell(i - i % stride, j - j % stride) {
                return Some(r);
            }
            stride *= 2;
        }
        None
    }
}

/// A computed cell and the square of cells it stands for while the atlas fills in: cells
/// (i..i + stride) × (j..j + stride), cut at the grid's edge.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayBlock {
    /// The cell's index along x.
    pub i: usize,
    /// The cell's index along y.
    pub j: usize,
    /// The side of the square [cells]: the stride of the level it was computed at.
    pub stride: usize,
    /// The cell's regime.
    pub regime: Regime,
}

/// The coarsest stride of an nx × ny grid: the largest power of two below max(nx, ny) (1 for
/// a grid of one cell along both axes).
fn top_stride(nx: usize, ny: usize) -> usize {
    let mut stride = 1;
    while stride * 2 < nx.max(ny) {
        stride *= 2;
    }
    stride
}

/// Regimes of the listed cells (`None` where a value is out of range, which the axes rule out).
fn compute(base: &Params, x: &AtlasAxis, y: &AtlasAxis, cells: &[u32]) -> Vec<Option<Regime>> {
    let one = |&index: &u32| -> Option<Regime> {
        let index = index as usize;
        let nx = x.values.len();
        let (i, j) = (index % nx, index / nx);
        let p = base
            .with(x.field, x.values[i])
            .and_then(|p| p.with(y.field, y.values[j]))
            .ok()?;
        Some(Regime::at(&p))
    };
    // Below a few hundred cells a thread costs more than it saves.
    crate::physics::parallel::map_each(cells, 512, one)
}

/// Every cell index of an nx × ny grid once, coarse to fine: first the cells on every
/// 2^k-th row and column for the largest k, then those new at each halving of the stride.
fn coarse_to_fine(nx: usize, ny: usize) -> Vec<u32> {
    let mut stride = top_stride(nx, ny);
    let mut order = Vec::with_capacity(nx * ny);
    let mut coarser: Option<usize> = None;
    loop {
        for j in (0..ny).step_by(stride) {
            for i in (0..nx).step_by(stride) {
                let seen = coarser.is_some_and(|c| i % c == 0 && j % c == 0);
                if !seen {
                    // nx, ny ≤ MAX_AXIS_CELLS: the index fits u32.
                    order.push((j * nx + i) as u32);
                }
            }
        }
        if stride == 1 {
            break;
        }
        coarser = Some(stride);
        stride /= 2;
    }
    order
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    #[test]
    fn every_cell_comes_once_coarse_first() {
        for (nx, ny) in [(1, 1), (2, 2), (5, 3), (64, 64), (100, 7), (3, 257)] {
            let order = coarse_to_fine(nx, ny);
            let mut seen = vec![false; nx * ny];
            for &k in &order {
                assert!(!seen[k as usize], "{nx}×{ny}: {k} twice");
                seen[k as usize] = true;
            }
            assert!(seen.iter().all(|&s| s), "{nx}×{ny}: a cell missing");
            if nx * ny > 1 {
                assert_eq!(order[0], 0, "the corner first");
            }
        }
        // 8×8: the first four are the corners of the stride-4 lattice.
        assert_eq!(&coarse_to_fine(8, 8)[..4], &[0, 4, 32, 36]);
    }

    #[test]
    fn painting_the_new_blocks_gives_the_display_at_every_stage() {
        let base = crate::physics::Preset::TiltedEight.params();
        for (nx, ny) in [(17, 17), (9, 5), (3, 12)] {
            let x = AtlasAxis::new(ParamField::Omega2, 0.0, 80.0, nx).unwrap();
            let y = AtlasAxis::new(ParamField::A, -0.01, 0.01, ny).unwrap();
            let mut job = AtlasJob::new(base, x, y);
            let mut picture: Vec<Option<Regime>> = vec![None; nx * ny];
            let mut painted = 0;
            for slice in [1, 2, 3, 7, 20, 1000] {
                job.work(slice);
                for b in job.blocks_since(painted) {
                    for j in b.j..(b.j + b.stride).min(ny) {
                        for i in b.i..(b.i + b.stride).min(nx) {
                            picture[j * nx + i] = Some(b.regime);
                        }
                    }
                }
                painted = job.cells_done();
                for j in 0..ny {
                    for i in 0..nx {
                        assert_eq!(
                            picture[j * nx + i],
                            job.display(i, j),
                            "{nx}×{ny} after {painted}: ({i}, {j})"
                        );
                    }
                }
            }
            assert!(job.is_complete());
        }
    }
}
