//! The equilibria against one parameter and the values where their number changes: the
//! bifurcation diagram of physics.md §4 (folds on the astroid, pitchforks at its vertices).
//!
//! Transitions are located by eliminating φ from V'(φ) = V''(φ) = 0, which gives the astroid
//! λ = cos³φ*, ψ = −sin³φ* exactly (with φ* the degenerate equilibrium itself). Multiplied by
//! |k_c|^{2/3} that is the zero set of the *astroid excess*
//!
//! ```text
//! G(p) = (|k_g|^{2/3} + |k_a|^{2/3} − |k_c|^{2/3}) / (|k_g| + |k_a| + |k_c|)^{2/3}
//! ```
//!
//! (below 0: four equilibria; above 0: two), which is finite and continuous for every parameter
//! set, k_c = 0 included (there λ, ψ pass through infinity but G stays positive: no spurious
//! transition), and scale-free. Its roots in the parameter are found by a safeguarded
//! regula falsi to the last few bits, and φ* = atan2(−∛(k_a/k_c), ∛(k_g/k_c)) follows in closed
//! form: a well-conditioned equivalent of a Newton solve on (φ, p).

mod continuation;
mod scalar;

use continuation::continued_equilibria;
use scalar::{golden_min, refine_root};

use super::equilibria::{Equilibria, SeparatrixEnergies};
use super::{Coefficients, ParamError, ParamField, Params, wrap_angle};

/// Nodes of the uniform scanning grid over the swept interval (a second, geometric grid of as
/// many nodes resolves intervals that span decades; see [`ParamSweep::transitions`]).
pub const SCAN_NODES: usize = 2048;

/// |G| at or below this is G's own rounding (three cube roots of numbers ≤ 1, ~1e-16): on the
/// astroid to rounding, with no sign. A family that lies on the astroid to rounding (λ = 0,
/// |ψ| = 1 for every ω2, say) has no transitions; a grid node that lands on one is skipped.
pub const EXCESS_ROUNDING: f64 = 64.0 * f64::EPSILON;

/// The sign of G beyond its rounding: 1, −1, or 0 (on the astroid to rounding).
fn excess_sign(g: f64) -> f64 {
    if g > EXCESS_ROUNDING {
        1.0
    } else if g < -EXCESS_ROUNDING {
        -1.0
    } else {
        0.0
    }
}

/// |V'''(φ*)| at or below `PITCHFORK_REL · (|k_g| + |k_a| + |k_c|)` makes a transition a
/// pitchfork. On the astroid V'''(φ*) = 3 k_c sin φ* cos φ*, which vanishes only at its four
/// vertices (λ = ±1, ψ = 0 and λ = 0, ψ = ±1), the symmetric cases where one equilibrium splits
/// into three; 1e-9 is |ψ| ≲ 1e-27 from a vertex, a perfect pitchfork to any precision.
pub const PITCHFORK_REL: f64 = 1e-9;

/// Kind of a change in the number of equilibria (physics.md §4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum TransitionKind {
    /// Saddle–node: a centre–saddle pair is born or dies (V' = V'' = 0, V''' ≠ 0); (λ, ψ)
    /// crosses the astroid |λ|^{2/3} + |ψ|^{2/3} = 1 away from its vertices.
    Fold,
    /// One equilibrium splits into three (V' = V'' = V''' = 0): the symmetric λ = ±1, ψ = 0
    /// (a = 0; the paper's "trigger of coupled singularities" at λ = 1, the double figure
    /// eight at λ = −1), or λ = 0, ψ = ±1 (g = 0).
    Pitchfork,
}

impl TransitionKind {
    /// Lower-case name, as in the CLI's JSON (`fold`, `pitchfork`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Fold => "fold",
            Self::Pitchfork => "pitchfork",
        }
    }
}

/// A parameter value where the number of equilibria changes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Transition {
    /// The swept parameter's value there, in its unit (β in degrees), to the last few bits.
    pub value: f64,
    /// The degenerate equilibrium φ* (V'(φ*) = V''(φ*) = 0) in [−π, π) [rad].
    pub phi_rad: f64,
    /// Fold or pitchfork.
    pub kind: TransitionKind,
    /// Number of equilibria just below `value` (2 or 4).
    pub count_below: usize,
    /// Number of equilibria just above `value` (4 or 2).
    pub count_above: usize,
}

/// Why a sweep cannot be made.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SweepError {
    /// The field does not enter the motion (m, x0): nothing changes along it.
    NotAMotionParameter(ParamField),
    /// A value outside the field's range (or not finite).
    Param(ParamError),
    /// The interval (from, to) is empty: `from` must be below `to`.
    EmptyInterval {
        /// Lower end given.
        from: f64,
        /// Upper end given.
        to: f64,
    },
}

impl std::fmt::Display for SweepError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::NotAMotionParameter(field) => {
                write!(f, "{field} does not enter the motion")
            }
            Self::Param(e) => e.fmt(f),
            Self::EmptyInterval { from, to } => {
                write!(f, "empty interval ({from}, {to}): from must be below to")
            }
        }
    }
}

impl std::error::Error for SweepError {}

impl From<ParamError> for SweepError {
    fn from(e: ParamError) -> Self {
        Self::Param(e)
    }
}

/// The astroid excess G of the module documentation (dimensionless, in [−1, 2]): negative
/// strictly inside the astroid (four equilibria), positive outside (two), zero on it (a fold or
/// a pitchfork) and where V is constant. Defined for k_c = 0 (then positive).
pub fn astroid_excess(c: &Coefficients) -> f64 {
    let unit = c.normalised(); // no underflow when squaring tiny coefficients
    let scale = unit.scale();
    if scale == 0.0 {
        return 0.0;
    }
    let two_thirds = |k: f64| {
        let x = k / scale;
        (x * x).cbrt()
    };
    two_thirds(unit.k_g) + two_thirds(unit.k_a) - two_thirds(unit.k_c)
}

/// The degenerate equilibrium on the astroid: φ* with λ = cos³φ*, ψ = −sin³φ*, i.e.
/// atan2(−∛(k_a/k_c), ∛(k_g/k_c)) wrapped to [−π, π) [rad]. Meaningful where
/// [`astroid_excess`] vanishes (elsewhere it is where the nearest degenerate point would be).
pub fn degenerate_phi(c: &Coefficients) -> f64 {
    let unit = c.normalised();
    let sign = if unit.k_c < 0.0 { -1.0 } else { 1.0 };
    // + 0.0: a φ* of −0 (the pitchfork at 0) prints as 0.
    wrap_angle((-sign * unit.k_a.cbrt()).atan2(sign * unit.k_g.cbrt())) + 0.0
}

/// A one-parameter family of the motion: a base parameter set with one field (among
/// [`ParamField::MOTION`]) swept.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ParamSweep {
    base: Params,
    field: ParamField,
}

impl ParamSweep {
    /// The family through `base` along `field`; refused for m and x0, which do not enter the
    /// motion.
    pub fn new(base: Params, field: ParamField) -> Result<Self, SweepError> {
        if ParamField::MOTION.contains(&field) {
            Ok(Self { base, field })
        } else {
            Err(SweepError::NotAMotionParameter(field))
        }
    }

    /// The swept field.
    pub fn field(&self) -> ParamField {
        self.field
    }

    /// The parameters at one value of the swept field (in its unit, β in degrees).
    pub fn params_at(&self, value: f64) -> Result<Params, ParamError> {
        self.base.with(self.field, value)
    }

    /// The coefficients k_g, k_c, k_a [1/s²] at one value of the swept field.
    pub fn coefficients_at(&self, value: f64) -> Result<Coefficients, ParamError> {
        self.params_at(value).map(|p| Coefficients::from_params(&p))
    }

    /// The equilibria at each value, appended to `out` (cleared first); no allocation beyond
    /// `out`'s growth. Fails on the first value outside the field's range.
    ///
    /// The same equilibria as [`Coefficients::equilibria`] at each value (to rounding), but
    /// continued from the previous value by Newton's method on V' wherever that is safe (the
    /// astroid predicts the previous count, each root keeps its kind, stays non-degenerate and
    /// distinct), which is ~10× faster on a fine sweep; found afresh everywhere else.
    pub fn equilibria_into(
        &self,
        values: &[f64],
        out: &mut Vec<Equilibria>,
    ) -> Result<(), ParamError> {
        out.clear();
        out.reserve(values.len());
        for &value in values {
            let c = self.coefficients_at(value)?;
            out.push(continued_equilibria(&c, out.last()));
        }
        Ok(())
    }

    /// The separatrix energies (one per distinct saddle energy, ascending) [1/s²] at each
    /// value, appended to `out` (cleared first), from the equilibria continued along the sweep
    /// as in [`Self::equilibria_into`]. Fails on the first value outside the field's range.
    pub fn separatrix_energies_into(
        &self,
        values: &[f64],
        out: &mut Vec<SeparatrixEnergies>,
    ) -> Result<(), ParamError> {
        out.clear();
        out.reserve(values.len());
        let mut previous: Option<Equilibria> = None;
        for &value in values {
            let c = self.coefficients_at(value)?;
            let eq = continued_equilibria(&c, previous.as_ref());
            out.push(c.separatrix_energies(&eq));
            previous = Some(eq);
        }
        Ok(())
    }

    /// Every value in the open interval (from, to) where the number of equilibria changes,
    /// ascending, each located to a few units in the last place of the parameter, with its
    /// degenerate equilibrium and kind.
    ///
    /// The sign of [`astroid_excess`] is scanned on [`SCAN_NODES`] uniform nodes, as many
    /// geometric ones where the interval spans decades, and the values where k_g, k_a or k_c
    /// vanish (where G has cusps: the astroid's vertices, k_c = 0); a local extremum of G on
    /// that grid that points towards zero is searched for a hidden pair of roots. Sign changes
    /// are then refined. An isolated value where V is constant (ω2 = 0 with g = 0) is not a
    /// transition: the count is the same on both sides.
    ///
    /// Why nothing is missed, however close two transitions are: every sweep moves (λ, ψ) along
    /// a line (a: ψ ∝ a at fixed λ; g: λ ∝ g; ω2: λ ∝ 1/ω2² at fixed ψ) or a ray from the origin
    /// (e, r, β: both ∝ t = 4 e sin β / (4 e² sin²β − r² cos²β), monotone in each), and
    /// monotonically on each side of the nodes where k_g, k_a or k_c vanish. The astroid is
    /// star-shaped and symmetric about both axes, so each such piece crosses it at most once
    /// (at most twice for a line, on either side of the axis it crosses, which is a node): each
    /// crossing is a sign change between nodes. The search for grid dips is a guard only.
    pub fn transitions(&self, from: f64, to: f64) -> Result<Vec<Transition>, SweepError> {
        self.transitions_scanned(from, to, SCAN_NODES)
    }

    /// [`Self::transitions`] with `scan_nodes` uniform nodes (and half as many geometric ones
    /// on each side of zero) instead of [`SCAN_NODES`]: for the many sweeps of a regime
    /// atlas' transition curves, where a 2048-node scan per grid line would cost ~0.4 ms. The
    /// argument of [`Self::transitions`] holds for any grid that has the cusp values as nodes
    /// (each monotone piece crosses the astroid at most once, so a crossing is a sign change
    /// between its nodes); the dense scan is a safety margin. At least 8 nodes are used.
    pub fn transitions_scanned(
        &self,
        from: f64,
        to: f64,
        scan_nodes: usize,
    ) -> Result<Vec<Transition>, SweepError> {
        self.params_at(from)?;
        self.params_at(to)?;
        if from.partial_cmp(&to) != Some(std::cmp::Ordering::Less) {
            return Err(SweepError::EmptyInterval { from, to });
        }
        let excess = |p: f64| self.coefficients_at(p).map(|c| astroid_excess(&c));
        let mut nodes = self.scan_nodes(from, to, scan_nodes.max(8));
        let mut g: Vec<f64> = nodes.iter().map(|&p| excess(p)).collect::<Result<_, _>>()?;
        self.add_hidden_roots(&mut nodes, &mut g)?;

        let mut out = Vec::new();
        let mut last: Option<(f64, f64)> = None; // last node with G ≠ 0, and G there
        for (&p, &gp) in nodes.iter().zip(&g) {
            if gp.abs() <= EXCESS_ROUNDING {
                continue;
            }
            if let Some((q, gq)) = last
                && (gq < 0.0) != (gp < 0.0)
            {
                let value = refine_root(&excess, q, gq, p, gp)?;
                if value > from && value < to {
                    out.push(self.transition_at(value, gq < 0.0)?);
                }
            }
            last = Some((p, gp));
        }
        Ok(out)
    }

    /// The transition at a root `value` of G; `inside_below`: four equilibria below it.
    fn transition_at(&self, value: f64, inside_below: bool) -> Result<Transition, ParamError> {
        let c = self.coefficients_at(value)?;
        let phi_rad = degenerate_phi(&c);
        let unit = c.normalised();
        let kind = if unit.potential_d3(phi_rad).abs() <= PITCHFORK_REL * unit.scale() {
            TransitionKind::Pitchfork
        } else {
            TransitionKind::Fold
        };
        let (count_below, count_above) = if inside_below { (4, 2) } else { (2, 4) };
        Ok(Transition {
            value,
            phi_rad,
            kind,
            count_below,
            count_above,
        })
    }

    /// The scanning grid over [from, to] (`scan_nodes` ≥ 2 uniform nodes, geometric ones,
    /// the cusp values), sorted, without duplicates (see `transitions`).
    fn scan_nodes(&self, from: f64, to: f64, scan_nodes: usize) -> Vec<f64> {
        let mut nodes = Vec::with_capacity(2 * scan_nodes + 8);
        let cells = (scan_nodes - 1) as f64;
        for i in 0..scan_nodes {
            let t = i as f64 / cells;
            nodes.push(if i + 1 == scan_nodes {
                to
            } else {
                from + (to - from) * t
            });
        }
        // Geometric nodes on each side of zero, from 1e-12 of the largest |value| outwards.
        let largest = from.abs().max(to.abs());
        let floor = 1e-12 * largest;
        for (lo, hi, sign) in [(from.max(0.0), to, 1.0), (-to.min(0.0), -from, -1.0)] {
            let lo = lo.max(floor);
            if hi > 10.0 * lo && lo > 0.0 {
                let ratio = (hi / lo).ln();
                let half = scan_nodes / 2;
                for i in 0..=half {
                    nodes.push(sign * lo * (ratio * i as f64 / half as f64).exp());
                }
            }
        }
        nodes.extend(self.cusp_values());
        nodes.retain(|&p| p >= from && p <= to);
        nodes.sort_by(f64::total_cmp);
        nodes.dedup();
        nodes
    }

    /// Values of the swept field where k_g, k_a or k_c vanishes (G's cusps: the astroid's
    /// vertices and k_c = 0), for the base's other fields.
    fn cusp_values(&self) -> [f64; 2] {
        let p = &self.base;
        // N = (2e/r)² sin²β − cos²β = 0 (k_c = 0 for ω2 ≠ 0), solved for the swept field.
        let (sin_b, cos_b) = super::coefficients::sin_cos_deg(p.beta_deg());
        let n_zero = match self.field {
            ParamField::E => 0.5 * p.r_m() * cos_b / sin_b,
            ParamField::R => 2.0 * p.e_m() * sin_b / cos_b,
            ParamField::Beta => (0.5 * p.r_m() / p.e_m()).atan().to_degrees(),
            _ => 0.0,
        };
        // Zero: a = 0 (k_a), ω2 = 0 (k_a, k_c), e, β, g = 0 (k_g, k_a) where in range.
        [0.0, if n_zero.is_finite() { n_zero } else { 0.0 }]
    }

    /// Where three consecutive nodes have G of one sign with the middle one nearest zero, G may
    /// dip through zero and back between them: minimise |G| there (golden section) and insert
    /// the minimiser as a node if G changes sign at it.
    fn add_hidden_roots(&self, nodes: &mut Vec<f64>, g: &mut Vec<f64>) -> Result<(), ParamError> {
        let mut found = Vec::new();
        for i in 1..nodes.len().saturating_sub(1) {
            let (ga, gb, gc) = (g[i - 1], g[i], g[i + 1]);
            let sign = excess_sign(gb);
            if sign == 0.0 || excess_sign(ga) != sign || excess_sign(gc) != sign {
                continue;
            }
            // A minimum of |G| on the grid, by more than rounding (flat noise is no dip).
            let (da, dc) = (sign * (ga - gb), sign * (gc - gb));
            if da > 0.0 && dc >= 0.0 && da.max(dc) > EXCESS_ROUNDING {
                let (p, gp) = golden_min(
                    |x| self.coefficients_at(x).map(|c| sign * astroid_excess(&c)),
                    nodes[i - 1],
                    nodes[i + 1],
                )?;
                if gp < -EXCESS_ROUNDING {
                    found.push((p, sign * gp));
                }
            }
        }
        for (p, gp) in found {
            let at = nodes.partition_point(|&q| q < p);
            if nodes.get(at) != Some(&p) {
                nodes.insert(at, p);
                g.insert(at, gp);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{ParamValues, Preset, astroid_point};

    #[test]
    fn excess_vanishes_on_the_astroid_and_has_the_right_sign_off_it() {
        for i in 0..64 {
            let theta = -3.0 + 0.1 * i as f64;
            let (lambda, psi) = astroid_point(theta);
            let on = Coefficients::from_paper(-2.5, lambda, psi);
            assert!(astroid_excess(&on).abs() < 1e-14, "θ = {theta}");
            let inside = Coefficients::from_paper(-2.5, 0.9 * lambda, 0.9 * psi);
            let outside = Coefficients::from_paper(-2.5, 1.1 * lambda, 1.1 * psi);
            assert!(astroid_excess(&inside) < 0.0 && astroid_excess(&outside) > 0.0);
            // The degenerate equilibrium is θ itself: V' = V'' = 0 there.
            let phi = degenerate_phi(&on);
            assert!(
                (wrap_angle(phi - theta)).abs() < 1e-13,
                "θ = {theta}: φ* = {phi}"
            );
            assert!(on.potential_d1(phi).abs() < 1e-13 * on.scale());
            assert!(on.potential_d2(phi).abs() < 1e-13 * on.scale());
        }
        // k_c = 0: outside (two equilibria), and V constant: zero.
        assert!(astroid_excess(&Coefficients::from_paper(0.0, 0.0, 0.0)) == 0.0);
        let tilted = Coefficients {
            k_g: 1.0,
            k_c: 0.0,
            k_a: 2.0,
        };
        assert!(astroid_excess(&tilted) > 0.0);
    }

    #[test]
    fn sweeps_refuse_what_does_not_enter_the_motion_and_empty_intervals() {
        let base = Preset::FigureEight.params();
        assert_eq!(
            ParamSweep::new(base, ParamField::M),
            Err(SweepError::NotAMotionParameter(ParamField::M))
        );
        let sweep = ParamSweep::new(base, ParamField::Omega2).unwrap();
        assert!(matches!(
            sweep.transitions(40.0, 30.0),
            Err(SweepError::EmptyInterval { .. })
        ));
        assert!(matches!(
            sweep.transitions(30.0, 2e4),
            Err(SweepError::Param(_))
        ));
        // a = 0 everywhere: one pitchfork in (30, 40), where λ = 1.
        let p = Params::new(ParamValues {
            a_m: 0.0,
            ..base.values()
        })
        .unwrap();
        let found = ParamSweep::new(p, ParamField::Omega2)
            .unwrap()
            .transitions(30.0, 40.0)
            .unwrap();
        let kinds: Vec<_> = found.iter().map(|t| t.kind).collect();
        assert_eq!(kinds, [TransitionKind::Pitchfork]);
    }
}
