//! The transition curves of a regime atlas (the folds where a centre–saddle pair is born, the
//! pitchforks) as resumable work: the transitions along every grid line of the atlas, located
//! exactly by [`ParamSweep`] (rows along x, columns along y), joined into polylines.
//!
//! Every vertex of a curve is an exact transition on a grid line (V' = V'' = 0 to the last
//! bits of the parameter), never a cell edge of the picture. Within one cell of the lattice the
//! curve enters and leaves through the crossings on the cell's four sides; these are joined in
//! pairs (the shortest pairing, which never crosses itself), and the pairs chained across
//! cells. A curve that enters and leaves a cell through the same side between two grid lines
//! (a tip finer than the grid) is cut at that side. The lines are swept coarse to fine (every
//! 2^k-th row and column first), and the curves are joined again each time a level is
//! complete, so that a coarse set appears first; natively a slice of lines is shared out
//! among the cores, with the same result as on one.

use crate::physics::transitions::{ParamSweep, SweepError, TransitionKind, astroid_excess};
use crate::physics::{Coefficients, Params};

use super::AtlasAxis;

/// Uniform scanning nodes per grid line (see [`ParamSweep::transitions_scanned`]).
pub const LINE_SCAN_NODES: usize = 128;

/// Most crossings in one cell paired by trying every pairing (beyond it, greedily).
const EXACT_PAIRING_MAX: usize = 6;

/// One transition curve: consecutive exact transition points of one kind.
#[derive(Clone, Debug, PartialEq)]
pub struct TransitionCurve {
    /// Fold (a centre–saddle pair is born) or pitchfork (one equilibrium splits into three).
    pub kind: TransitionKind,
    /// The points, as (x value, y value) in the axes' units (β in degrees).
    pub points: Vec<[f64; 2]>,
}

/// A transition where a grid line crosses it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Crossing {
    /// The swept parameter's value there.
    value: f64,
    kind: TransitionKind,
}

/// A grid line: a row (y = y[j], swept along x) or a column (x = x[i], swept along y).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum GridLine {
    Row(usize),
    Column(usize),
}

/// The transition curves being found.
#[derive(Clone, Debug)]
pub struct TransitionCurvesJob {
    base: Params,
    x: AtlasAxis,
    y: AtlasAxis,
    /// Lines in the order they are swept, coarse to fine.
    order: Vec<GridLine>,
    /// `(stride, end)`: the lines of each level end at `order[end]`, coarsest first.
    levels: Vec<(usize, usize)>,
    done: usize,
    rows: Vec<Vec<Crossing>>,
    columns: Vec<Vec<Crossing>>,
    curves: Vec<TransitionCurve>,
    pitchforks: Vec<[f64; 2]>,
    /// The stride of the lattice the curves were last joined on.
    joined_stride: Option<usize>,
    error: Option<SweepError>,
}

impl TransitionCurvesJob {
    /// A job for the grid lines of x × y, the other parameters as in `base`; nothing is swept
    /// yet.
    pub fn new(base: Params, x: AtlasAxis, y: AtlasAxis) -> Self {
        let (nx, ny) = (x.values.len(), y.values.len());
        let (order, levels) = lines_coarse_to_fine(nx, ny);
        Self {
            base,
            rows: vec![Vec::new(); ny],
            columns: vec![Vec::new(); nx],
            x,
            y,
            order,
            levels,
            done: 0,
            curves: Vec::new(),
            pitchforks: Vec::new(),
            joined_stride: None,
            error: None,
        }
    }

    /// The parameters the other axes keep.
    pub fn base(&self) -> &Params {
        &self.base
    }

    /// Sweeps up to `max_lines` more grid lines, coarse to fine, and joins the curves again
    /// where a level is complete; returns how many lines were swept.
    pub fn work(&mut self, max_lines: usize) -> usize {
        let end = (self.done + max_lines).min(self.order.len());
        let slice = &self.order[self.done..end];
        let results = sweep_lines(&self.base, &self.x, &self.y, slice);
        for (&line, result) in slice.iter().zip(results) {
            let crossings = match result {
                Ok(c) => c,
                Err(e) => {
                    // Only where an axis is not a valid sweep (from ≥ to): said once, by error().
                    self.error.get_or_insert(e);
                    Vec::new()
                }
            };
            match line {
                GridLine::Row(j) => self.rows[j] = crossings,
                GridLine::Column(i) => self.columns[i] = crossings,
            }
        }
        let n = end - self.done;
        self.done = end;
        let finest = self
            .levels
            .iter()
            .filter(|&&(_, level_end)| level_end <= self.done)
            .map(|&(stride, _)| stride)
            .min();
        if let Some(stride) = finest
            && self.joined_stride != Some(stride)
        {
            self.join(stride);
            self.joined_stride = Some(stride);
        }
        n
    }

    /// Whether every grid line is swept (and the curves joined on the full grid).
    pub fn is_complete(&self) -> bool {
        self.done == self.order.len()
    }

    /// The fraction of grid lines swept, in [0, 1].
    pub fn progress(&self) -> f64 {
        if self.order.is_empty() {
            1.0
        } else {
            self.done as f64 / self.order.len() as f64
        }
    }

    /// The curves joined so far (on the finest complete level).
    pub fn curves(&self) -> &[TransitionCurve] {
        &self.curves
    }

    /// Pitchfork points that lie on no pitchfork curve (where fold curves meet, as at the cusp
    /// of the astroid on a = 0), as (x value, y value).
    pub fn pitchforks(&self) -> &[[f64; 2]] {
        &self.pitchforks
    }

    /// The stride [cells] of the lattice the curves were last joined on (1: the full grid);
    /// `None` before the coarsest level is complete.
    pub fn joined_stride(&self) -> Option<usize> {
        self.joined_stride
    }

    /// Why a line could not be swept, if one could not (an axis with from ≥ to).
    pub fn error(&self) -> Option<&SweepError> {
        self.error.as_ref()
    }

    /// Joins the crossings on the lattice of every `stride`-th line (and the last) into curves.
    fn join(&mut self, stride: usize) {
        let xs = lattice(self.x.values.len(), stride);
        let ys = lattice(self.y.values.len(), stride);
        let x_at: Vec<f64> = xs.iter().map(|&i| self.x.values[i]).collect();
        let y_at: Vec<f64> = ys.iter().map(|&j| self.y.values[j]).collect();
        // The cell (a, b) of the lattice a value lies in, along one axis.
        let cell_of = |at: &[f64], v: f64| -> usize {
            at.partition_point(|&w| w <= v)
                .saturating_sub(1)
                .min(at.len().saturating_sub(2))
        };
        let mut points: Vec<([f64; 2], TransitionKind)> = Vec::new();
        // (cell a, cell b, point): each crossing lies on the sides of two cells.
        let mut members: Vec<(usize, usize, u32)> = Vec::new();
        let cells_x = xs.len().saturating_sub(1);
        let cells_y = ys.len().saturating_sub(1);
        for (b, &j) in ys.iter().enumerate() {
            for c in &self.rows[j] {
                let id = points.len() as u32;
                points.push(([c.value, self.y.values[j]], c.kind));
                let a = cell_of(&x_at, c.value);
                for cell_b in [b.checked_sub(1), (b < cells_y).then_some(b)]
                    .into_iter()
                    .flatten()
                {
                    members.push((a, cell_b, id));
                }
            }
        }
        for (a, &i) in xs.iter().enumerate() {
            for c in &self.columns[i] {
                let id = points.len() as u32;
                points.push(([self.x.values[i], c.value], c.kind));
                let b = cell_of(&y_at, c.value);
                for cell_a in [a.checked_sub(1), (a < cells_x).then_some(a)]
                    .into_iter()
                    .flatten()
                {
                    members.push((cell_a, b, id));
                }
            }
        }
        members.sort_unstable();
        let mut segments: Vec<[u32; 2]> = Vec::new();
        let mut start = 0;
        while start < members.len() {
            let (a, b, _) = members[start];
            let end = start + members[start..].partition_point(|m| (m.0, m.1) == (a, b));
            let scale = [
                (x_at[a + 1] - x_at[a]).abs().max(f64::MIN_POSITIVE),
                (y_at[b + 1] - y_at[b]).abs().max(f64::MIN_POSITIVE),
            ];
            let ids: Vec<u32> = members[start..end].iter().map(|m| m.2).collect();
            // In the cell's own units: (0, 0) to (1, 1).
            let at = |id: u32| {
                let p = points[id as usize].0;
                [(p[0] - x_at[a]) / scale[0], (p[1] - y_at[b]) / scale[1]]
            };
            let inside = |[u, v]: [f64; 2]| -> Option<bool> {
                let p = self
                    .base
                    .with(self.x.field, x_at[a] + u * (x_at[a + 1] - x_at[a]))
                    .and_then(|p| p.with(self.y.field, y_at[b] + v * (y_at[b + 1] - y_at[b])))
                    .ok()?;
                Some(astroid_excess(&Coefficients::from_params(&p)) < 0.0)
            };
            segments.extend(pair_up(&ids, &at, &inside));
            start = end;
        }
        let (curves, pitchforks) = chain(&points, &segments);
        self.curves = curves;
        self.pitchforks = pitchforks;
    }
}

/// The transitions along each line, in order (natively shared out among the cores).
fn sweep_lines(
    base: &Params,
    x: &AtlasAxis,
    y: &AtlasAxis,
    lines: &[GridLine],
) -> Vec<Result<Vec<Crossing>, SweepError>> {
    let one = |line: &GridLine| -> Result<Vec<Crossing>, SweepError> {
        let (fixed_field, fixed_value, along) = match *line {
            GridLine::Row(j) => (y.field, y.values[j], x),
            GridLine::Column(i) => (x.field, x.values[i], y),
        };
        let p = base.with(fixed_field, fixed_value)?;
        let (Some(&from), Some(&to)) = (along.values.first(), along.values.last()) else {
            return Ok(Vec::new());
        };
        let found =
            ParamSweep::new(p, along.field)?.transitions_scanned(from, to, LINE_SCAN_NODES)?;
        Ok(found
            .into_iter()
            .map(|t| Crossing {
                value: t.value,
                kind: t.kind,
            })
            .collect())
    };
    // A sweep takes some 30 µs: below a dozen lines a thread costs more than it saves.
    crate::physics::parallel::map_each(lines, 12, one)
}

/// The coarsest stride of the lines (as for the cells: the largest power of two below the
/// longer axis).
fn top_stride(nx: usize, ny: usize) -> usize {
    let mut stride = 1;
    while stride * 2 < nx.max(ny) {
        stride *= 2;
    }
    stride
}

/// The indices of every `stride`-th line of `n`, and the last.
fn lattice(n: usize, stride: usize) -> Vec<usize> {
    let mut out: Vec<usize> = (0..n).step_by(stride.max(1)).collect();
    if n > 0 && out.last() != Some(&(n - 1)) {
        out.push(n - 1);
    }
    out
}

/// Every row and column once, coarse to fine (the lattice of each stride, less the coarser
/// one's), and where each level ends.
fn lines_coarse_to_fine(nx: usize, ny: usize) -> (Vec<GridLine>, Vec<(usize, usize)>) {
    let mut order = Vec::with_capacity(nx + ny);
    let mut levels = Vec::new();
    let mut stride = top_stride(nx, ny);
    let mut coarser: Option<usize> = None;
    loop {
        let seen_in = |n: usize, k: usize| coarser.is_some_and(|c| lattice(n, c).contains(&k));
        for j in lattice(ny, stride) {
            if !seen_in(ny, j) {
                order.push(GridLine::Row(j));
            }
        }
        for i in lattice(nx, stride) {
            if !seen_in(nx, i) {
                order.push(GridLine::Column(i));
            }
        }
        levels.push((stride, order.len()));
        if stride == 1 {
            break;
        }
        coarser = Some(stride);
        stride /= 2;
    }
    (order, levels)
}

/// The crossings of one cell (at `at`, in the cell's units: the cell is [0, 1]²) joined in
/// pairs. Two: one segment. Four (two curves through one cell): of the two pairings that do
/// not cross, the one that the side of the transition at the cell's centre allows (`inside`:
/// four equilibria there), as marching squares decides its saddle cells: the perimeter arc
/// between two neighbouring crossings is on the centre's side exactly when they are not
/// paired. Otherwise (or where `inside` is undefined) the pairing of least total length,
/// one crossing left alone where their number is odd (a curve cut through a corner).
fn pair_up(
    ids: &[u32],
    at: &impl Fn(u32) -> [f64; 2],
    inside: &impl Fn([f64; 2]) -> Option<bool>,
) -> Vec<[u32; 2]> {
    let distance = |p: u32, q: u32| {
        let (a, b) = (at(p), at(q));
        (a[0] - b[0]).hypot(a[1] - b[1])
    };
    if ids.len() < 2 {
        return Vec::new();
    }
    if ids.len() == 4 {
        // Round the perimeter: by angle about the centre.
        let angle = |id: u32| {
            let p = at(id);
            (p[1] - 0.5).atan2(p[0] - 0.5)
        };
        let mut q = [ids[0], ids[1], ids[2], ids[3]];
        q.sort_by(|&a, &b| angle(a).total_cmp(&angle(b)));
        // The perimeter point halfway (in angle) between q0 and q1.
        let mid = 0.5 * (angle(q[0]) + angle(q[1]));
        let (s, c) = mid.sin_cos();
        let t = 0.5 / c.abs().max(s.abs());
        let arc = [0.5 + t * c, 0.5 + t * s];
        if let (Some(centre), Some(arc)) = (inside([0.5, 0.5]), inside(arc)) {
            return if centre == arc {
                vec![[q[1], q[2]], [q[3], q[0]]]
            } else {
                vec![[q[0], q[1]], [q[2], q[3]]]
            };
        }
    }
    if ids.len() <= EXACT_PAIRING_MAX {
        return best_pairing(ids, &distance).1;
    }
    // Greedy: the closest pair first.
    let mut left: Vec<u32> = ids.to_vec();
    let mut out = Vec::new();
    while left.len() >= 2 {
        let mut best = (f64::INFINITY, 0, 1);
        for p in 0..left.len() {
            for q in p + 1..left.len() {
                let d = distance(left[p], left[q]);
                if d < best.0 {
                    best = (d, p, q);
                }
            }
        }
        let (_, p, q) = best;
        out.push([left[p], left[q]]);
        left.swap_remove(q); // q > p: p keeps its place
        left.swap_remove(p);
    }
    out
}

/// The pairing of `ids` with the least total length, one left alone where their number is
/// odd (tried every way: at most [`EXACT_PAIRING_MAX`] of them).
fn best_pairing(ids: &[u32], distance: &impl Fn(u32, u32) -> f64) -> (f64, Vec<[u32; 2]>) {
    let Some((&first, rest)) = ids.split_first() else {
        return (0.0, Vec::new());
    };
    let mut best: (f64, Vec<[u32; 2]>) = (f64::INFINITY, Vec::new());
    if ids.len() % 2 == 1 {
        // The first one alone.
        best = best_pairing(rest, distance);
    }
    for k in 0..rest.len() {
        let others: Vec<u32> = rest
            .iter()
            .enumerate()
            .filter(|&(m, _)| m != k)
            .map(|(_, &id)| id)
            .collect();
        let (length, mut pairs) = best_pairing(&others, distance);
        let length = length + distance(first, rest[k]);
        if length < best.0 {
            pairs.push([first, rest[k]]);
            best = (length, pairs);
        }
    }
    best
}

/// Chains segments between points into polylines of one kind (a segment is a pitchfork where
/// both its ends are), and lists the pitchfork points on no pitchfork segment.
fn chain(
    points: &[([f64; 2], TransitionKind)],
    segments: &[[u32; 2]],
) -> (Vec<TransitionCurve>, Vec<[f64; 2]>) {
    use TransitionKind::{Fold, Pitchfork};
    let kind_of = |s: &[u32; 2]| {
        if points[s[0] as usize].1 == Pitchfork && points[s[1] as usize].1 == Pitchfork {
            Pitchfork
        } else {
            Fold
        }
    };
    // Each point's segments (a point lies on the sides of at most two cells: two at most).
    let mut ends: Vec<Vec<usize>> = vec![Vec::new(); points.len()];
    for (k, s) in segments.iter().enumerate() {
        ends[s[0] as usize].push(k);
        ends[s[1] as usize].push(k);
    }
    let mut used = vec![false; segments.len()];
    let mut curves = Vec::new();
    // Start at the points where a chain must end (not two segments of one kind), then go
    // round what is left (closed curves).
    let mut starts: Vec<usize> = (0..points.len())
        .filter(|&p| {
            let e = &ends[p];
            e.len() != 2 || kind_of(&segments[e[0]]) != kind_of(&segments[e[1]])
        })
        .collect();
    starts.extend(0..points.len());
    for start in starts {
        while let Some(&first) = ends[start].iter().find(|&&k| !used[k]) {
            let kind = kind_of(&segments[first]);
            let mut line = vec![points[start].0];
            let (mut at, mut segment) = (start, first);
            loop {
                used[segment] = true;
                let s = segments[segment];
                at = if s[0] as usize == at {
                    s[1] as usize
                } else {
                    s[0] as usize
                };
                line.push(points[at].0);
                let next = ends[at]
                    .iter()
                    .copied()
                    .find(|&k| !used[k] && kind_of(&segments[k]) == kind);
                match next {
                    Some(k) if ends[at].len() == 2 => segment = k,
                    _ => break,
                }
            }
            curves.push(TransitionCurve { kind, points: line });
        }
    }
    let pitchforks = (0..points.len())
        .filter(|&p| {
            points[p].1 == Pitchfork && ends[p].iter().all(|&k| kind_of(&segments[k]) == Fold)
        })
        .map(|p| points[p].0)
        .collect();
    (curves, pitchforks)
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;

    #[test]
    fn every_line_comes_once_and_levels_end_in_order() {
        for (nx, ny) in [(2, 2), (5, 3), (17, 17), (9, 33), (100, 7)] {
            let (order, levels) = lines_coarse_to_fine(nx, ny);
            assert_eq!(order.len(), nx + ny, "{nx}×{ny}");
            for (k, line) in order.iter().enumerate() {
                assert!(!order[..k].contains(line), "{nx}×{ny}: {line:?} twice");
            }
            assert_eq!(levels.last().map(|l| l.1), Some(nx + ny));
            assert!(
                levels
                    .windows(2)
                    .all(|w| w[0].1 <= w[1].1 && w[0].0 > w[1].0)
            );
        }
    }

    fn sorted(pairs: Vec<[u32; 2]>) -> Vec<[u32; 2]> {
        let mut pairs: Vec<[u32; 2]> = pairs
            .into_iter()
            .map(|mut p| {
                p.sort_unstable();
                p
            })
            .collect();
        pairs.sort_unstable();
        pairs
    }

    #[test]
    fn four_crossings_are_paired_as_the_side_at_the_centre_says() {
        // Two branches through one cell, left to right, close together (the shortest pairing
        // would join each side's two): the band between them, centre included, is inside.
        let pts = [[0.0, 0.6], [1.0, 0.7], [0.0, 0.4], [1.0, 0.3]];
        let at = |i: u32| pts[i as usize];
        let band = |p: [f64; 2]| Some(p[1] > 0.4 - 0.1 * p[0] && p[1] < 0.6 + 0.1 * p[0]);
        assert_eq!(
            sorted(pair_up(&[0, 1, 2, 3], &at, &band)),
            vec![[0, 1], [2, 3]]
        );
        // A neck instead (two arcs hugging the left and the right side, the centre outside):
        // each side's two are joined.
        let neck = |p: [f64; 2]| {
            Some(
                (p[0] < 0.05 && (p[1] - 0.5).abs() < 0.1)
                    || (p[0] > 0.95 && (p[1] - 0.5).abs() < 0.2),
            )
        };
        assert_eq!(
            sorted(pair_up(&[0, 1, 2, 3], &at, &neck)),
            vec![[0, 2], [1, 3]]
        );
        // Sides undefined: the shortest pairing.
        let none = |_: [f64; 2]| None;
        assert_eq!(
            sorted(pair_up(&[0, 1, 2, 3], &at, &none)),
            vec![[0, 2], [1, 3]]
        );
        assert!(pair_up(&[4], &|_| [0.0, 0.0], &none).is_empty());
    }
}
