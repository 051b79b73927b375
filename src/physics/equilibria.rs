//! Equilibria, their kinds, the separatrix energies and the astroid (physics.md §4).

use super::Coefficients;
use super::roots::{TrigPoly2, TrigRoot};

/// Stability of an equilibrium, from the sign of V''.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum EquilibriumKind {
    /// V'' > 0: a minimum of V, a stable centre surrounded by librations.
    Center,
    /// V'' < 0: a maximum of V, an unstable saddle with separatrices.
    Saddle,
    /// V'' = 0 to rounding (on the fold or at the pitchfork): neither.
    #[default]
    Degenerate,
}

impl EquilibriumKind {
    /// The kind from V'' at an equilibrium of the normalised coefficients, whose scale is
    /// `unit_scale` (degenerate within [`DEGENERATE_REL`]).
    pub(crate) fn from_unit_v2(unit_v2: f64, unit_scale: f64) -> Self {
        if unit_v2.abs() <= DEGENERATE_REL * unit_scale {
            Self::Degenerate
        } else if unit_v2 > 0.0 {
            Self::Center
        } else {
            Self::Saddle
        }
    }

    /// Lower-case name, as in the CLI's JSON.
    pub fn name(self) -> &'static str {
        match self {
            Self::Center => "center",
            Self::Saddle => "saddle",
            Self::Degenerate => "degenerate",
        }
    }
}

/// One equilibrium φ* (V'(φ*) = 0).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Equilibrium {
    /// Location in [−π, π) [rad].
    pub phi_rad: f64,
    /// Centre, saddle or degenerate.
    pub kind: EquilibriumKind,
    /// V''(φ*) [1/s²]: the square of the small-oscillation frequency at a centre.
    pub v2: f64,
    /// Energy E = V(φ*) [1/s²].
    pub energy: f64,
}

/// |V''| below `DEGENERATE_REL · scale` counts as zero: the equilibrium is degenerate.
///
/// At parameter distance δ (relative) from a fold the two nearby roots have |V''| ~ √δ · scale,
/// and at distance δ from the pitchfork the middle root has |V''| ~ δ · scale; so this calls
/// degenerate only what lies within ~1e-9 of the pitchfork or ~1e-18 of a fold, where the
/// roots are within rounding of each other anyway.
pub const DEGENERATE_REL: f64 = 1e-9;

/// Saddle energies closer than `SEPARATRIX_MERGE_REL · scale` are one separatrix energy.
pub const SEPARATRIX_MERGE_REL: f64 = 1e-9;

/// All equilibria on one turn, sorted by φ in [−π, π). No heap allocation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Equilibria {
    items: [Equilibrium; 4],
    len: usize,
}

impl Equilibria {
    /// Iterates over the equilibria, sorted by φ.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = Equilibrium> + '_ {
        self.as_slice().iter().copied()
    }
    /// The equilibria as a slice, sorted by φ.
    pub fn as_slice(&self) -> &[Equilibrium] {
        &self.items[..self.len]
    }
    /// Number of equilibria (0 only where V is constant).
    pub fn len(&self) -> usize {
        self.len
    }
    /// Whether there is none (V constant).
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// The i-th equilibrium.
    pub fn get(&self, i: usize) -> Option<Equilibrium> {
        self.as_slice().get(i).copied()
    }
    /// Appends one (at most four are kept; the caller keeps them sorted).
    pub(crate) fn push(&mut self, e: Equilibrium) {
        if let Some(slot) = self.items.get_mut(self.len) {
            *slot = e;
            self.len += 1;
        }
    }
    /// Number of equilibria of one kind.
    pub fn count(&self, kind: EquilibriumKind) -> usize {
        self.iter().filter(|e| e.kind == kind).count()
    }
    /// Centres, sorted by φ.
    pub fn centers(&self) -> impl Iterator<Item = Equilibrium> + '_ {
        self.iter().filter(|e| e.kind == EquilibriumKind::Center)
    }
    /// Saddles, sorted by φ.
    pub fn saddles(&self) -> impl Iterator<Item = Equilibrium> + '_ {
        self.iter().filter(|e| e.kind == EquilibriumKind::Saddle)
    }
}

/// Up to two separatrix energies, ascending (one per distinct saddle energy) [1/s²].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SeparatrixEnergies {
    values: [f64; 2],
    len: usize,
}

impl SeparatrixEnergies {
    /// The energies, ascending.
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

impl Coefficients {
    /// V'(φ) as a trigonometric polynomial.
    pub(crate) fn potential_d1_poly(&self) -> TrigPoly2 {
        TrigPoly2 {
            a0: 0.0,
            a1: -self.k_a,
            b1: self.k_g,
            a2: 0.0,
            b2: -0.5 * self.k_c,
        }
    }

    /// E − V(φ) as a trigonometric polynomial.
    pub(crate) fn kinetic_poly(&self, energy: f64) -> TrigPoly2 {
        // E − V = E + k_c/4 + k_g cos φ + k_a sin φ − (k_c/4) cos 2φ
        TrigPoly2 {
            a0: energy + 0.25 * self.k_c,
            a1: self.k_g,
            b1: self.k_a,
            a2: -0.25 * self.k_c,
            b2: 0.0,
        }
    }

    /// All equilibria on the circle (V'(φ) = 0), sorted, in [−π, π), with their kinds.
    ///
    /// Roots are found on the quartic of physics.md §4 and polished by Newton on V' in double
    /// precision (see `roots`); |V'| at each is at rounding level. Where V is constant
    /// (k_g = k_c = k_a = 0) every point is an equilibrium and none is isolated: empty.
    pub fn equilibria(&self) -> Equilibria {
        // Locations and kinds depend on the shape of V only: find them on the normalised
        // coefficients, so that tiny (even subnormal) coefficients do not underflow.
        let unit = self.normalised();
        let unit_scale = unit.scale();
        let mut out = Equilibria::default();
        for &TrigRoot { phi_rad, .. } in unit.potential_d1_poly().roots().as_slice() {
            let kind = EquilibriumKind::from_unit_v2(unit.potential_d2(phi_rad), unit_scale);
            out.push(self.equilibrium_at(phi_rad, kind));
        }
        out
    }

    /// The equilibrium at a root φ* of V' of known kind, with V'' and V there.
    pub(crate) fn equilibrium_at(&self, phi_rad: f64, kind: EquilibriumKind) -> Equilibrium {
        Equilibrium {
            phi_rad,
            kind,
            v2: self.potential_d2(phi_rad),
            energy: self.potential(phi_rad),
        }
    }

    /// The separatrix energies: one per distinct saddle energy, ascending [1/s²].
    pub fn separatrix_energies(&self, equilibria: &Equilibria) -> SeparatrixEnergies {
        let tol = SEPARATRIX_MERGE_REL * self.scale();
        let mut out = SeparatrixEnergies::default();
        for saddle in equilibria.saddles() {
            let energy = saddle.energy;
            if out.as_slice().iter().any(|&e| (e - energy).abs() <= tol) {
                continue;
            }
            if out.len < 2 {
                out.values[out.len] = energy;
                out.len += 1;
            }
        }
        out.values[..out.len].sort_by(f64::total_cmp);
        out
    }

    /// The astroid test (physics.md §4): `Some(true)` where (λ, ψ) lies strictly inside
    /// |λ|^{2/3} + |ψ|^{2/3} = 1 (four equilibria), `Some(false)` outside (two);
    /// `None` where λ, ψ are undefined (k_c = 0).
    pub fn inside_astroid(&self) -> Option<bool> {
        let lambda = self.lambda()?;
        let psi = self.psi()?;
        Some(astroid_measure(lambda, psi) < 1.0)
    }

    /// Number of equilibria the astroid predicts: 4 inside, 2 outside, and 2 where k_c = 0.
    /// On the curve itself (a fold) the count is not defined; this returns the outside count.
    pub fn predicted_equilibrium_count(&self) -> usize {
        match self.inside_astroid() {
            Some(true) => 4,
            _ => 2,
        }
    }
}

/// |λ|^{2/3} + |ψ|^{2/3}: below 1 inside the astroid, above 1 outside.
pub fn astroid_measure(lambda: f64, psi: f64) -> f64 {
    lambda.abs().powf(2.0 / 3.0) + psi.abs().powf(2.0 / 3.0)
}

/// The fold value λ_fold(ψ) = (1 − |ψ|^{2/3})^{3/2} for |ψ| ≤ 1 (where a centre–saddle pair
/// is born); `None` for |ψ| > 1.
pub fn lambda_fold(psi: f64) -> Option<f64> {
    let w = 1.0 - psi.abs().powf(2.0 / 3.0);
    (w >= 0.0).then(|| w.powf(1.5))
}

/// The point of the astroid at parameter θ: (λ, ψ) = (cos³θ, −sin³θ), where V' = V'' = 0.
pub fn astroid_point(theta_rad: f64) -> (f64, f64) {
    let (s, c) = theta_rad.sin_cos();
    (c * c * c, -s * s * s)
}
