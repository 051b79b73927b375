//! The period–energy families T(E) of a phase portrait (physics.md §5): every family of
//! closed orbits with its energy range, a start state of any energy in it, and samples of
//! T(E) that reach the small-oscillation end and the logarithmic divergence at each
//! separatrix.
//!
//! The families follow the merge tree of the wells of V on the circle:
//! - a libration family about each minimum, from E = V(min) up to the lower of the two
//!   maxima that flank it;
//! - where two maxima have different energies (the figure eight, the tilted eight), the
//!   librations round the whole eight (two minima and the lower maximum inside), from the lower
//!   maximum's energy up to the higher one's; where they merge (the double figure eight, within
//!   [`SEPARATRIX_MERGE_REL`]) there is no such family, and the sliver between the two
//!   energies counts as separatrix;
//! - rotations each way above the highest maximum (unbounded above).
//!
//! Degenerate equilibria are placed by the sign of V' on either side: a degenerate minimum
//! (at the pitchfork) or maximum bounds families like a centre or a saddle (its small-oscillation
//! period is infinite and the divergence at it is a power law, so neither is reported); a
//! degenerate inflection (on a fold, to rounding) bounds nothing and is passed over: its energy
//! then lies inside a libration or rotation family, where T has an isolated power-law peak (the
//! orbit at that energy creeps up to the inflection and never leaves it).
//!
//! Where V is constant (k_g = k_c = k_a = 0, V ≡ 0) every motion is a uniform rotation,
//! T = 2π/√(2E): the two rotation families start at E = 0 and are sampled over
//! [`CONSTANT_POTENTIAL_ENERGIES`] (there is no energy scale).
//!
//! Samples never come closer to a separatrix energy than [`SEPARATRIX_GAP_REL`] · scale: the
//! classification counts energies within [`SEPARATRIX_BAND_REL`] · scale of a saddle's as on
//! its separatrix (no period), so a sample there would have none. A family narrower than
//! [`MIN_SAMPLED_WIDTH_REL`] · scale (a sliver near a fold) is listed without samples.

use std::f64::consts::TAU;

use super::equilibria::{EquilibriumKind, SEPARATRIX_MERGE_REL};
use super::orbits::{SEPARATRIX_BAND_REL, turning_offset};
use super::{Coefficients, PhasePortrait, State, wrap_angle};

/// Closest approach of a sample to a separatrix energy, relative to the scale |k_g| + |k_c| +
/// |k_a|: ten times the classification's separatrix band, so every sample has a period.
pub const SEPARATRIX_GAP_REL: f64 = 10.0 * SEPARATRIX_BAND_REL;
/// Closest approach of a sample to the bottom of a well, relative to the family's width
/// (energy_max − energy_min): there T is within ~1e-12 of its small-oscillation limit.
pub const BOTTOM_GAP_REL: f64 = 1e-12;
/// Closest approach of a sample to a degenerate minimum (the pitchfork), relative to the
/// family's width: there the turning points of a tiny libration are roots of a near-quadruple
/// root of the turning-point quartic, known only to ~ε^{1/4} ≈ 1e-4 rad, so amplitudes must be
/// far larger (≈ 0.02 rad at this ΔE for the pitchfork of physics.md §4).
pub const DEGENERATE_BOTTOM_GAP_REL: f64 = 1e-8;
/// Closest approach of a sample to the bottom of a well in units of the rounding of E
/// (relative to max(|E|, scale)), where [`BOTTOM_GAP_REL`] of the width would be below it.
pub const BOTTOM_ROUNDING_REL: f64 = 1e-14;
/// How far above the highest maximum rotation samples reach, relative to the scale: there
/// T ≈ 2π/√(2E) within ~1 %.
pub const ROTATION_SPAN_REL: f64 = 1e2;
/// Families narrower than this (relative to the scale) are listed without samples: all their
/// energies lie within a few separatrix bands of a saddle's.
pub const MIN_SAMPLED_WIDTH_REL: f64 = 100.0 * SEPARATRIX_GAP_REL;
/// Energies [1/s²] over which rotations are sampled where V is constant (no energy scale).
pub const CONSTANT_POTENTIAL_ENERGIES: (f64, f64) = (1e-6, 1e6);
/// Default number of samples per family (the CLI's `--samples`).
pub const DEFAULT_SAMPLES: usize = 64;
/// Most samples per family.
pub const MAX_SAMPLES: usize = 10_000;

/// Libration (closed oscillation between two turning points) or rotation (φ keeps turning).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum FamilyKind {
    /// Closed oscillations between two turning points.
    Libration,
    /// Motion round the whole circle in one direction.
    Rotation,
}

/// A maximum or minimum of V on the circle (an equilibrium that is not an inflection).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Extremum {
    phi_rad: f64,
    energy: f64,
    /// V'' [1/s²]; ~0 for a degenerate one.
    v2: f64,
    is_max: bool,
    /// Whether it is a non-degenerate centre or saddle.
    strict: bool,
}

/// One family of orbits: a continuum of orbits of one kind, one per energy in
/// (`energy_min`, `energy_max`), whose period T(E) is continuous there (except at the energy of
/// a degenerate inflection exactly on a fold; see the module documentation).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitFamily {
    /// Libration or rotation.
    pub kind: FamilyKind,
    /// For a libration about one minimum of V (a centre, or a degenerate minimum at the
    /// pitchfork): its φ [rad] in [−π, π); `None` for the librations round a whole figure eight
    /// and for rotations.
    pub center_phi_rad: Option<f64>,
    /// Number of minima of V the orbits enclose (1 or 2 for librations, 0 for rotations).
    pub minima_enclosed: u8,
    /// For a rotation: +1 (φ increasing) or −1; `None` for librations.
    pub direction: Option<i8>,
    /// Lowest energy [1/s²] (excluded): the bottom of the well or a separatrix energy.
    pub energy_min: f64,
    /// Highest energy [1/s²] (excluded): a separatrix energy; `None` for rotations (unbounded).
    pub energy_max: Option<f64>,
    /// The limit of T as E → `energy_min` for a libration about a centre: 2π/√V''(φ*) [s].
    pub small_oscillation_period_s: Option<f64>,
    /// C [s] in T(E) ≈ −C ln|E − energy_min| + const near `energy_min`, where that end is a
    /// separatrix through non-degenerate saddles: Σ over the passages of the orbit near a
    /// saddle per period of 1/√|V''(saddle)|.
    pub log_coefficient_min_s: Option<f64>,
    /// The same at `energy_max`.
    pub log_coefficient_max_s: Option<f64>,
    coefficients: Coefficients,
    /// Libration: the minimum from which the upper turning point is measured. Rotation: the
    /// top of V, where start states are placed.
    base_phi_rad: f64,
    /// Libration: the arc [rad] from the base up to the maximum above it, which bounds the
    /// upper turning point.
    reach_rad: f64,
}

/// One point of T(E) and the state it was measured from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PeriodSample {
    /// Energy E [1/s²].
    pub energy: f64,
    /// Period T [s]: `PhasePortrait::period_s(start)`.
    pub period_s: f64,
    /// The start state of that energy in the family ([`OrbitFamily::start_state`]).
    pub start: State,
}

impl OrbitFamily {
    /// Whether E [1/s²] lies strictly inside the family's energy range.
    pub fn contains_energy(&self, energy: f64) -> bool {
        energy > self.energy_min && self.energy_max.is_none_or(|max| energy < max)
    }

    /// A state of energy E [1/s²] on an orbit of this family, chosen deterministically: for a
    /// libration at rest at its upper turning point (the larger φ, reached from the base minimum
    /// going up), for a rotation at the top of V (the highest maximum) with φ' of the family's
    /// sign. φ in [−π, π). `None` where E is outside the range.
    ///
    /// An energy within [`SEPARATRIX_BAND_REL`] · scale of a separatrix energy gives a state
    /// that `PhasePortrait::classify` puts on the separatrix (no period): it is not nudged,
    /// since any nudge would change its energy; [`PhasePortrait::period_energy_samples`] keeps
    /// [`SEPARATRIX_GAP_REL`] · scale away instead.
    pub fn start_state(&self, energy: f64) -> Option<State> {
        if !self.contains_energy(energy) {
            return None;
        }
        let base_energy = self.coefficients.potential(self.base_phi_rad);
        self.start_state_above_base(energy - base_energy)
    }

    /// The start state at ΔE [1/s²] above V at the base (the minimum for a libration, the top
    /// for a rotation): the ΔE keeps full accuracy at the bottom of a deep well.
    fn start_state_above_base(&self, delta_energy: f64) -> Option<State> {
        if !(delta_energy > 0.0 && delta_energy.is_finite()) {
            return None;
        }
        match self.kind {
            FamilyKind::Rotation => {
                let sign = f64::from(self.direction.unwrap_or(1));
                Some(State::new(
                    self.base_phi_rad,
                    sign * (2.0 * delta_energy).sqrt(),
                ))
            }
            FamilyKind::Libration => {
                let c = &self.coefficients;
                let base = self.base_phi_rad;
                let rise = |x: f64| -c.potential_step(base, x); // V(base + x) − V(base)
                if rise(self.reach_rad) <= delta_energy {
                    return None;
                }
                let v2 = c.potential_d2(base);
                let guess = if v2 > 0.0 {
                    (2.0 * delta_energy / v2).sqrt()
                } else {
                    0.5 * self.reach_rad
                };
                let x = turning_offset(|t| rise(t) - delta_energy, self.reach_rad, guess);
                Some(State::new(wrap_angle(base + x), 0.0))
            }
        }
    }
}

/// The maxima and minima of V around the circle, alternating, sorted by φ; empty where V is
/// constant or rounding hides every equilibrium.
fn extrema(p: &PhasePortrait) -> Vec<Extremum> {
    let c = &p.coefficients;
    let eqs = p.equilibria.as_slice();
    let n = eqs.len();
    let mut out: Vec<Extremum> = Vec::with_capacity(n);
    for (i, eq) in eqs.iter().enumerate() {
        let is_max = match eq.kind {
            EquilibriumKind::Center => false,
            EquilibriumKind::Saddle => true,
            EquilibriumKind::Degenerate => {
                // The sign of V' halfway to each neighbour (the arc is the whole turn when
                // it is alone).
                let prev = eqs[(i + n - 1) % n].phi_rad;
                let next = eqs[(i + 1) % n].phi_rad;
                let before = eq.phi_rad - 0.5 * arc_up(prev, eq.phi_rad);
                let after = eq.phi_rad + 0.5 * arc_up(eq.phi_rad, next);
                let (d_before, d_after) = (c.potential_d1(before), c.potential_d1(after));
                if d_before > 0.0 && d_after < 0.0 {
                    true
                } else if d_before < 0.0 && d_after > 0.0 {
                    false
                } else {
                    continue; // an inflection: no barrier, no well
                }
            }
        };
        let candidate = Extremum {
            phi_rad: eq.phi_rad,
            energy: eq.energy,
            v2: eq.v2,
            is_max,
            strict: eq.kind != EquilibriumKind::Degenerate,
        };
        // Two of a kind in a row only by rounding: keep the more extreme.
        match out.last_mut() {
            Some(last) if last.is_max == is_max => {
                if (is_max && candidate.energy > last.energy)
                    || (!is_max && candidate.energy < last.energy)
                {
                    *last = candidate;
                }
            }
            _ => out.push(candidate),
        }
    }
    if out.len() > 1
        && let (Some(first), Some(last)) = (out.first().copied(), out.last().copied())
        && first.is_max == last.is_max
    {
        let keep_last = if first.is_max {
            last.energy > first.energy
        } else {
            last.energy < first.energy
        };
        if keep_last {
            out[0] = last;
        }
        out.pop();
    }
    if out.iter().filter(|e| e.is_max).count() == 0 || out.iter().all(|e| e.is_max) {
        out.clear();
    }
    out
}

/// The arc from `from` up to `to`, in (0, 2π] (2π when they coincide).
fn arc_up(from: f64, to: f64) -> f64 {
    let d = (to - from).rem_euclid(TAU);
    if d == 0.0 { TAU } else { d }
}

/// 1/√|V''| [s] of a non-degenerate maximum; `None` for a degenerate one.
fn passage_s(max: &Extremum) -> Option<f64> {
    (max.strict && max.v2 < 0.0).then(|| 1.0 / (-max.v2).sqrt())
}

impl PhasePortrait {
    /// Every family of orbits (see the module documentation): the librations about each
    /// minimum (sorted by φ), the librations round a whole figure eight where there is one, then
    /// the rotations, +1 first. Their energy ranges tile the energy axis above min V: below
    /// the highest maximum every energy that is not a separatrix energy lies in the libration
    /// families whose wells make up {V < E}, each point of it in one; above it, in the two
    /// rotation families only.
    pub fn orbit_families(&self) -> Vec<OrbitFamily> {
        let c = self.coefficients;
        let rotation = |base_phi_rad: f64, energy_min: f64, log_min: Option<f64>| {
            [1, -1].map(|direction| OrbitFamily {
                kind: FamilyKind::Rotation,
                center_phi_rad: None,
                minima_enclosed: 0,
                direction: Some(direction),
                energy_min,
                energy_max: None,
                small_oscillation_period_s: None,
                log_coefficient_min_s: log_min,
                log_coefficient_max_s: None,
                coefficients: c,
                base_phi_rad,
                reach_rad: TAU,
            })
        };
        if c.potential_is_constant() {
            return rotation(0.0, 0.0, None).to_vec();
        }
        let ext = extrema(self);
        let n = ext.len();
        let merge = SEPARATRIX_MERGE_REL * c.scale();
        let mut families = Vec::new();
        let Some(top) = ext
            .iter()
            .filter(|e| e.is_max)
            .max_by(|a, b| a.energy.total_cmp(&b.energy))
            .copied()
        else {
            return families;
        };
        for (i, min) in ext.iter().enumerate().filter(|(_, e)| !e.is_max) {
            let left = ext[(i + n - 1) % n];
            let right = ext[(i + 1) % n];
            let barrier = left.energy.min(right.energy);
            // Each end of the well at the barrier's energy is one passage near that maximum.
            let log_max = [left, right]
                .iter()
                .filter(|m| m.energy - barrier <= merge)
                .map(passage_s)
                .sum::<Option<f64>>();
            families.push(OrbitFamily {
                kind: FamilyKind::Libration,
                center_phi_rad: Some(min.phi_rad),
                minima_enclosed: 1,
                direction: None,
                energy_min: min.energy,
                energy_max: Some(barrier),
                small_oscillation_period_s: if min.strict {
                    PhasePortrait::small_oscillation_period_s(min.v2)
                } else {
                    None
                },
                log_coefficient_min_s: None,
                log_coefficient_max_s: log_max,
                coefficients: c,
                base_phi_rad: min.phi_rad,
                reach_rad: arc_up(min.phi_rad, right.phi_rad),
            });
        }
        // Round the whole eight: two maxima at different energies.
        if n == 4 {
            let low_index = (0..n)
                .filter(|&i| ext[i].is_max)
                .min_by(|&a, &b| ext[a].energy.total_cmp(&ext[b].energy));
            if let Some(lo) = low_index
                && top.energy - ext[lo].energy > merge
            {
                let low = ext[lo];
                // The minimum above the low maximum; the upper turning point lies between it
                // and the top.
                let base = ext[(lo + 1) % n];
                families.push(OrbitFamily {
                    kind: FamilyKind::Libration,
                    center_phi_rad: None,
                    minima_enclosed: 2,
                    direction: None,
                    energy_min: low.energy,
                    energy_max: Some(top.energy),
                    small_oscillation_period_s: None,
                    // The low saddle is passed twice (once each way), the top once at each end.
                    log_coefficient_min_s: passage_s(&low).map(|t| 2.0 * t),
                    log_coefficient_max_s: passage_s(&top).map(|t| 2.0 * t),
                    coefficients: c,
                    base_phi_rad: base.phi_rad,
                    reach_rad: arc_up(base.phi_rad, top.phi_rad),
                });
            }
        }
        let log_rotation = ext
            .iter()
            .filter(|m| m.is_max && top.energy - m.energy <= merge)
            .map(passage_s)
            .sum::<Option<f64>>();
        families.extend(rotation(top.phi_rad, top.energy, log_rotation));
        families
    }

    /// `samples` points of T(E) in `family` (at most [`MAX_SAMPLES`]), energies ascending,
    /// spaced so that they reach both ends: geometrically in the distance to each end, down to
    /// [`BOTTOM_GAP_REL`] of the width at the bottom of a well (or [`BOTTOM_ROUNDING_REL`] of
    /// the energy, where that is larger) and to [`SEPARATRIX_GAP_REL`] · scale at a separatrix (up to [`ROTATION_SPAN_REL`] · scale above the top for
    /// rotations). Each start state is `family.start_state(energy)` and each period
    /// `self.period_s` of it; a sample whose
    /// start state has no period (a sliver of a family within rounding of a separatrix) is
    /// left out, and a family narrower than [`MIN_SAMPLED_WIDTH_REL`] · scale has none.
    pub fn period_energy_samples(&self, family: &OrbitFamily, samples: usize) -> Vec<PeriodSample> {
        let n = samples.min(MAX_SAMPLES);
        let c = &self.coefficients;
        let scale = c.scale();
        let energies: Vec<f64> = match family.energy_max {
            None => {
                let (lo, hi) = if c.potential_is_constant() {
                    CONSTANT_POTENTIAL_ENERGIES
                } else {
                    (SEPARATRIX_GAP_REL * scale, ROTATION_SPAN_REL * scale)
                };
                geometric(lo, hi, n)
                    .map(|d| family.energy_min + d)
                    .collect()
            }
            Some(max) => {
                let width = max - family.energy_min;
                if width.is_nan() || width <= MIN_SAMPLED_WIDTH_REL * scale {
                    return Vec::new();
                }
                let gap_sep = SEPARATRIX_GAP_REL * scale / width;
                // At the bottom of a well, no closer than the rounding of E allows.
                let gap_min = if family.center_phi_rad.is_some() {
                    let rounding = BOTTOM_ROUNDING_REL * family.energy_min.abs().max(scale);
                    let relative = if family.small_oscillation_period_s.is_some() {
                        BOTTOM_GAP_REL
                    } else {
                        DEGENERATE_BOTTOM_GAP_REL
                    };
                    relative.max(rounding / width)
                } else {
                    gap_sep
                };
                // r = (E − E_min)/(E_max − E), geometric from gap_min to 1/gap_sep.
                geometric(gap_min, 1.0 / gap_sep, n)
                    .map(|r| family.energy_min + width * r / (1.0 + r))
                    .collect()
            }
        };
        energies
            .into_iter()
            .filter_map(|energy| {
                let start = family.start_state(energy)?;
                let period_s = self.period_s(start)?;
                Some(PeriodSample {
                    energy,
                    period_s,
                    start,
                })
            })
            .collect()
    }
}

/// n values from `lo` to `hi` (> lo > 0), equally spaced in log; one value: √(lo·hi).
fn geometric(lo: f64, hi: f64, n: usize) -> impl Iterator<Item = f64> {
    let (l0, l1) = (lo.ln(), hi.ln());
    (0..n).map(move |k| {
        if n == 1 {
            (0.5 * (l0 + l1)).exp()
        } else {
            (l0 + (l1 - l0) * k as f64 / (n - 1) as f64).exp()
        }
    })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]

    use super::*;
    use crate::physics::{ParamField, Preset};

    fn portrait(p: Preset) -> PhasePortrait {
        PhasePortrait::new(Coefficients::from_params(&p.params()))
    }

    #[test]
    fn figure_eight_has_two_lobes_an_outer_eight_and_two_rotations() {
        let p = portrait(Preset::FigureEight);
        let f = p.orbit_families();
        let kinds: Vec<(FamilyKind, u8)> = f.iter().map(|f| (f.kind, f.minima_enclosed)).collect();
        assert_eq!(
            kinds,
            [
                (FamilyKind::Libration, 1),
                (FamilyKind::Libration, 1),
                (FamilyKind::Libration, 2),
                (FamilyKind::Rotation, 0),
                (FamilyKind::Rotation, 0)
            ]
        );
        let k_g = p.coefficients.k_g;
        // Lobes from the bottom to E = −k_g (saddle 0), the eight up to +k_g (saddle π).
        assert!((f[0].energy_max.unwrap() + k_g).abs() < 1e-12 * k_g);
        assert!((f[2].energy_min + k_g).abs() < 1e-12 * k_g);
        assert!((f[2].energy_max.unwrap() - k_g).abs() < 1e-12 * k_g);
        assert!((f[3].energy_min - k_g).abs() < 1e-12 * k_g);
        assert_eq!((f[3].direction, f[4].direction), (Some(1), Some(-1)));
    }

    #[test]
    fn double_eight_has_no_outer_family_and_lobes_pass_both_saddles() {
        let p = portrait(Preset::DoubleFigureEight);
        let f = p.orbit_families();
        assert_eq!(f.len(), 4);
        let saddles: Vec<f64> = p
            .equilibria
            .saddles()
            .map(|s| 1.0 / (-s.v2).sqrt())
            .collect();
        let both: f64 = saddles.iter().sum();
        for lobe in &f[..2] {
            let c = lobe.log_coefficient_max_s.unwrap();
            assert!((c - both).abs() < 1e-12 * both, "{c} vs {both}");
        }
        assert!((f[2].log_coefficient_min_s.unwrap() - both).abs() < 1e-12 * both);
    }

    #[test]
    fn constant_potential_rotations_have_the_free_period() {
        let params = Preset::FigureEight
            .params()
            .with(ParamField::E, 0.0)
            .unwrap()
            .with(ParamField::Omega2, 0.0)
            .unwrap();
        let p = PhasePortrait::new(Coefficients::from_params(&params));
        assert!(p.coefficients.potential_is_constant());
        let f = p.orbit_families();
        assert_eq!(f.len(), 2);
        for fam in &f {
            let s = p.period_energy_samples(fam, 5);
            assert_eq!(s.len(), 5);
            for x in s {
                let free = TAU / (2.0 * x.energy).sqrt();
                assert!((x.period_s - free).abs() < 1e-12 * free);
            }
        }
    }

    #[test]
    fn start_state_within_the_separatrix_band_is_on_the_separatrix() {
        let p = portrait(Preset::FigureEight);
        let scale = p.coefficients.scale();
        for f in p.orbit_families() {
            let (e_s, inward) = match f.energy_max {
                Some(max) => (max, -1.0),
                None => (f.energy_min, 1.0),
            };
            let inside_band = f.start_state(e_s + inward * 0.5 * SEPARATRIX_BAND_REL * scale);
            let y = inside_band.unwrap();
            assert!(
                matches!(p.classify(y), crate::physics::Orbit::Separatrix { .. }),
                "{f:?}"
            );
            assert_eq!(p.period_s(y), None);
            // The closest sample is outside the band and has a period.
            let samples = p.period_energy_samples(&f, 16);
            let closest = if inward < 0.0 {
                samples[15]
            } else {
                samples[0]
            };
            let gap = (closest.energy - e_s).abs();
            assert!(gap > SEPARATRIX_BAND_REL * scale && gap < 2.0 * SEPARATRIX_GAP_REL * scale);
        }
    }

    #[test]
    fn a_well_too_shallow_for_the_separatrix_band_has_no_samples() {
        // Just inside the fold: a centre–saddle pair whose well is ~1e-12 of the scale deep.
        let psi = 0.3;
        let lambda = crate::physics::lambda_fold(psi).unwrap() * (1.0 - 1e-8);
        let p = PhasePortrait::new(Coefficients::from_paper(1.0, lambda, psi));
        assert_eq!(p.equilibria.len(), 4);
        let scale = p.coefficients.scale();
        let families = p.orbit_families();
        let shallow: Vec<_> = families
            .iter()
            .filter(|f| {
                f.energy_max
                    .is_some_and(|m| m - f.energy_min < MIN_SAMPLED_WIDTH_REL * scale)
            })
            .collect();
        assert!(!shallow.is_empty(), "{families:?}");
        for f in &families {
            let n = p.period_energy_samples(f, 8).len();
            assert_eq!(n, if shallow.contains(&f) { 0 } else { 8 }, "{f:?}");
        }
    }

    #[test]
    fn start_state_outside_the_range_is_none() {
        let p = portrait(Preset::HeavyPendulum);
        let f = p.orbit_families();
        let lib = f[0];
        assert!(lib.start_state(lib.energy_min).is_none());
        assert!(lib.start_state(lib.energy_max.unwrap()).is_none());
        assert!(
            lib.start_state(0.5 * (lib.energy_min + lib.energy_max.unwrap()))
                .is_some()
        );
    }
}
