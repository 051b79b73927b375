//! Orbits through an initial condition: classification, period by quadrature of the energy
//! integral, and the separatrix curves (physics.md §5).

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use super::coefficients::wrap_angle;
use super::equilibria::{Equilibria, EquilibriumKind, SeparatrixEnergies};
use super::quadrature;
use super::{Coefficients, State};

/// Energies within `SEPARATRIX_BAND_REL · scale` of a saddle's count as on its separatrix.
pub const SEPARATRIX_BAND_REL: f64 = 1e-10;
/// A state at rest (φ' = 0) exactly at an equilibrium φ* is at rest there, and so is one
/// given outside [−π, π) that wraps to within `AT_REST_WRAP_REL · max(|φ|, π)` of it (the
/// rounding of the wrap: at most 1.5 units in the last place). Anything else moves.
pub const AT_REST_WRAP_REL: f64 = f64::EPSILON;
/// How far from a degenerate equilibrium [rad] V is probed to tell a minimum (V rises on both
/// sides, as at the pitchfork) from a maximum or an inflection.
const DEGENERATE_PROBE_RAD: f64 = 1e-4;
/// Librations whose relative anharmonic period correction is below this use the
/// second-order expansion of the period about the centre (see [`PhasePortrait::period_s`]).
pub const SMALL_OSCILLATION_REL: f64 = 1e-8;
/// Relative tolerance of the period quadrature.
pub const PERIOD_REL_TOL: f64 = 1e-13;

/// The type of the orbit through an initial condition.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Orbit {
    /// At rest at an equilibrium.
    Equilibrium {
        /// The equilibrium's φ [rad].
        phi_rad: f64,
        /// Its kind.
        kind: EquilibriumKind,
    },
    /// A closed oscillation between two turning points.
    Libration {
        /// Lower turning point [rad] (continuous: may be below −π when the well wraps).
        phi_min_rad: f64,
        /// Upper turning point [rad] (> `phi_min_rad`).
        phi_max_rad: f64,
        /// The centre it librates about, when it encloses exactly one; `None` for an orbit
        /// around a whole figure eight (two centres and a saddle inside).
        center_phi_rad: Option<f64>,
        /// Number of centres enclosed (1 or 2).
        centers_enclosed: u8,
    },
    /// Energy above every maximum of V: φ keeps turning in one direction.
    Rotation {
        /// +1 for increasing φ, −1 for decreasing.
        direction: i8,
    },
    /// On a separatrix (energy of a saddle, in the region that saddle bounds): infinite period.
    Separatrix {
        /// The saddle's φ [rad].
        saddle_phi_rad: f64,
    },
}

impl Orbit {
    /// Short name: "equilibrium", "libration", "rotation" or "separatrix".
    pub fn name(&self) -> &'static str {
        match self {
            Self::Equilibrium { .. } => "equilibrium",
            Self::Libration { .. } => "libration",
            Self::Rotation { .. } => "rotation",
            Self::Separatrix { .. } => "separatrix",
        }
    }
}

/// Everything that depends on the parameters only: coefficients, equilibria and separatrix
/// energies. Compute once per parameter change; classify and time as many orbits as needed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhasePortrait {
    /// Coefficients of the equation of motion.
    pub coefficients: Coefficients,
    /// Equilibria, sorted by φ.
    pub equilibria: Equilibria,
    /// Separatrix energies, ascending.
    pub separatrix_energies: SeparatrixEnergies,
}

impl PhasePortrait {
    /// Analyses the coefficients.
    pub fn new(coefficients: Coefficients) -> Self {
        let equilibria = coefficients.equilibria();
        let separatrix_energies = coefficients.separatrix_energies(&equilibria);
        Self {
            coefficients,
            equilibria,
            separatrix_energies,
        }
    }

    /// The largest value of V on the circle (the highest saddle or degenerate point) [1/s²];
    /// `None` where V is constant.
    pub fn max_potential(&self) -> Option<f64> {
        self.equilibria
            .iter()
            .filter(|e| e.kind != EquilibriumKind::Center)
            .map(|e| e.energy)
            .max_by(f64::total_cmp)
    }

    /// Classifies the orbit through `y`.
    ///
    /// Only a state exactly at rest at an equilibrium (φ' = 0, φ within a few units in the
    /// last place of it) is an equilibrium. Any other state in a centre's basin (below both
    /// barriers that enclose it) librates about that centre, however small its amplitude:
    /// its turning points are found from the energy measured from the centre,
    /// ΔE = φ'²/2 + V(φ) − V(φ*), which keeps full relative accuracy where E − V(φ*) is
    /// below the rounding of E itself.
    pub fn classify(&self, y: State) -> Orbit {
        self.analyse(y).0
    }

    /// The orbit and, for a libration, where its turning points are (see `LibrationEnds`).
    fn analyse(&self, y: State) -> (Orbit, Option<LibrationEnds>) {
        let c = &self.coefficients;
        let scale = c.scale();
        let phi = wrap_angle(y.phi_rad);
        let energy = c.energy(y);
        let direction = if y.dphi_rad_per_s >= 0.0 { 1 } else { -1 };

        if y.dphi_rad_per_s == 0.0 {
            for eq in self.equilibria.iter() {
                // Exactly there, or, for a φ given outside [−π, π), within the rounding of
                // wrapping it.
                let wrapping = if phi == y.phi_rad {
                    0.0
                } else {
                    AT_REST_WRAP_REL * y.phi_rad.abs().max(PI)
                };
                if cyclic_difference(phi, eq.phi_rad).abs() <= wrapping {
                    let orbit = Orbit::Equilibrium {
                        phi_rad: eq.phi_rad,
                        kind: eq.kind,
                    };
                    return (orbit, None);
                }
            }
        }
        if c.potential_is_constant() {
            // V constant: every φ is an equilibrium, every motion a uniform rotation.
            let orbit = if y.dphi_rad_per_s == 0.0 {
                Orbit::Equilibrium {
                    phi_rad: phi,
                    kind: EquilibriumKind::Degenerate,
                }
            } else {
                Orbit::Rotation { direction }
            };
            return (orbit, None);
        }
        let Some(v_max) = self.max_potential() else {
            // Not constant but without a maximum: only where rounding hides every
            // equilibrium; the motion is then a rotation to rounding.
            return (Orbit::Rotation { direction }, None);
        };
        let band = SEPARATRIX_BAND_REL * scale;

        // On a separatrix: the energy of a saddle whose region holds the state.
        for saddle in self.equilibria.saddles() {
            if (energy - saddle.energy).abs() <= band
                && self.connected(phi, saddle.phi_rad, saddle.energy + band)
            {
                let orbit = Orbit::Separatrix {
                    saddle_phi_rad: saddle.phi_rad,
                };
                return (orbit, None);
            }
        }
        if let Some(lib) = self.libration_in_basin(phi, y.dphi_rad_per_s) {
            let orbit = Orbit::Libration {
                phi_min_rad: lib.centre_phi_rad - lib.left_rad,
                phi_max_rad: lib.centre_phi_rad + lib.right_rad,
                center_phi_rad: Some(lib.centre_phi_rad),
                centers_enclosed: 1,
            };
            return (orbit, Some(lib));
        }
        if energy > v_max {
            return (Orbit::Rotation { direction }, None);
        }
        match self.well(phi, energy) {
            Some((lo, hi)) => {
                let mut count = 0u8;
                let mut centre = None;
                for cen in self.equilibria.centers() {
                    if contains_cyclic(lo, hi, cen.phi_rad) {
                        count += 1;
                        centre = Some(cen.phi_rad);
                    }
                }
                let orbit = Orbit::Libration {
                    phi_min_rad: lo,
                    phi_max_rad: hi,
                    center_phi_rad: if count == 1 { centre } else { None },
                    centers_enclosed: count,
                };
                let lib = LibrationEnds {
                    centre_phi_rad: lo,
                    left_rad: 0.0,
                    right_rad: hi - lo,
                    delta_energy: None,
                };
                (orbit, Some(lib))
            }
            // No turning points found although E ≤ max V: only at rounding level, where the
            // state is in fact at the top; report it as a separatrix of the highest saddle.
            None => match self
                .equilibria
                .saddles()
                .max_by(|a, b| a.energy.total_cmp(&b.energy))
            {
                Some(s) => (
                    Orbit::Separatrix {
                        saddle_phi_rad: s.phi_rad,
                    },
                    None,
                ),
                None => (Orbit::Rotation { direction }, None),
            },
        }
    }

    /// The libration about a centre whose basin holds the state (φ wrapped, φ'), if any: the
    /// state lies between the two non-centre equilibria that flank the centre, with
    /// ΔE = φ'²/2 + V(φ) − V(φ*) strictly below both of their barriers. Its turning points
    /// are the roots of V(φ* + x) − V(φ*) = ΔE on either side, where that difference rises
    /// monotonically from 0 to the barrier (no equilibrium lies in between).
    fn libration_in_basin(&self, phi: f64, dphi: f64) -> Option<LibrationEnds> {
        let c = &self.coefficients;
        let eqs = self.equilibria.as_slice();
        let n = eqs.len();
        // A minimum of V: a centre, or a degenerate equilibrium (V'' = 0 to rounding, as at
        // the pitchfork itself) that V rises from on both sides.
        let is_minimum = |e: &super::Equilibrium| match e.kind {
            EquilibriumKind::Center => true,
            EquilibriumKind::Saddle => false,
            EquilibriumKind::Degenerate => {
                let rise = |x: f64| -c.potential_step(e.phi_rad, x);
                rise(DEGENERATE_PROBE_RAD) > 0.0 && rise(-DEGENERATE_PROBE_RAD) > 0.0
            }
        };
        for (i, centre) in eqs.iter().enumerate() {
            if !is_minimum(centre) {
                continue;
            }
            // The nearest equilibrium on each side, cyclically, that is not a minimum.
            let right = (1..n).map(|k| eqs[(i + k) % n]).find(|e| !is_minimum(e))?;
            let left = (1..n)
                .map(|k| eqs[(i + n - k) % n])
                .find(|e| !is_minimum(e))?;
            let c_phi = centre.phi_rad;
            let d_right = positive_arc(c_phi, right.phi_rad);
            let d_left = positive_arc(left.phi_rad, c_phi);
            // The state's offset from the centre, on the arc (−d_left, d_right).
            let mut x = cyclic_difference(phi, c_phi);
            if x >= 0.0 && x >= d_right {
                x -= TAU;
            } else if x < 0.0 && -x >= d_left {
                x += TAU;
            }
            if !(x > -d_left && x < d_right) {
                continue;
            }
            let rise = |offset: f64| -c.potential_step(c_phi, offset); // V(φ*+x) − V(φ*)
            let delta_energy = 0.5 * dphi * dphi + rise(x);
            let barrier_right = rise(d_right);
            let barrier_left = rise(-d_left);
            if !(delta_energy < barrier_right && delta_energy < barrier_left) {
                continue;
            }
            let guess = (2.0 * delta_energy / centre.v2.max(f64::MIN_POSITIVE)).sqrt();
            let solve = |side: f64, limit: f64| {
                if dphi == 0.0 && x != 0.0 && x.signum() == side {
                    x.abs() // released from rest: φ is this side's turning point
                } else {
                    turning_offset(|t| rise(side * t) - delta_energy, limit, guess)
                }
            };
            return Some(LibrationEnds {
                centre_phi_rad: c_phi,
                left_rad: solve(-1.0, d_left),
                right_rad: solve(1.0, d_right),
                delta_energy: Some((delta_energy, *centre)),
            });
        }
        None
    }

    /// Whether φ and the saddle at `saddle_phi` are joined by an arc on which V ≤ `level`.
    fn connected(&self, phi: f64, saddle_phi: f64, level: f64) -> bool {
        let c = &self.coefficients;
        // Walk from the saddle to φ both ways round; V must stay ≤ level on one of the arcs.
        let forward = (phi - saddle_phi).rem_euclid(TAU);
        let arcs = [forward, forward - TAU];
        arcs.iter().any(|&arc| {
            let n = 256;
            (1..=n).all(|k| c.potential(saddle_phi + arc * k as f64 / n as f64) <= level)
        })
    }

    /// The turning points (lo, hi), lo ≤ φ ≤ hi (continuous angles), of the well holding φ
    /// at energy E: the nearest roots of E − V on either side of φ. A state released from
    /// rest sits on a turning point itself; its well lies on the side it accelerates to.
    pub fn well(&self, phi_rad: f64, energy: f64) -> Option<(f64, f64)> {
        const AT: f64 = 1e-9;
        let roots = self.coefficients.kinetic_poly(energy).roots();
        let phi = wrap_angle(phi_rad);
        let mut up = f64::INFINITY; // distance to the nearest root above φ
        let mut down = f64::INFINITY; // distance to the nearest root below φ
        let mut at_phi = false;
        for r in roots.as_slice() {
            let d_up = (r.phi_rad - phi).rem_euclid(TAU);
            if !(AT..=TAU - AT).contains(&d_up) {
                at_phi = true;
                continue;
            }
            up = up.min(d_up);
            down = down.min(TAU - d_up);
        }
        if at_phi {
            if self.coefficients.acceleration(phi) >= 0.0 {
                down = 0.0;
                if !up.is_finite() {
                    up = TAU;
                }
            } else {
                up = 0.0;
                if !down.is_finite() {
                    down = TAU;
                }
            }
        }
        (up.is_finite() && down.is_finite()).then_some((phi - down, phi + up))
    }

    /// The period of the orbit through `y` [s], by quadrature of the energy integral
    /// (physics.md §5): for a libration T = 2 ∫ dφ / √(2(E − V)) between the turning points,
    /// with φ = mid + half·sin θ removing the endpoint singularities; for a rotation the time
    /// to advance 2π (2π/|φ'| where V is constant). `None` for an equilibrium or a separatrix
    /// (infinite period).
    ///
    /// A libration so small about its centre φ* that the anharmonic correction to the
    /// small-oscillation period 2π/√V''(φ*) is below [`SMALL_OSCILLATION_REL`] takes that
    /// correction from the expansion of the frequency to second order in the amplitude
    /// (Landau & Lifshitz, Mechanics §28): ω = ω0 (1 + (V''''/(16 V'') − 5 V'''²/(48 V''²)) A²),
    /// A² = 2ΔE/V''. Its neglected terms are of the square of that correction, far below
    /// rounding; down to amplitudes where ΔE is below the rounding of E it tends to the
    /// linearised period, as it must.
    pub fn period_s(&self, y: State) -> Option<f64> {
        match self.analyse(y) {
            (Orbit::Libration { .. }, Some(lib)) => self.libration_period(&lib),
            (Orbit::Rotation { .. }, _) => self.rotation_period(self.coefficients.energy(y)),
            _ => None,
        }
    }

    /// The period of a libration [s] (see [`Self::period_s`]).
    fn libration_period(&self, lib: &LibrationEnds) -> Option<f64> {
        if let Some((delta_energy, centre)) = lib.delta_energy
            && centre.kind == EquilibriumKind::Center
        {
            let c = &self.coefficients;
            let v2 = centre.v2;
            let amplitude_sq = 2.0 * delta_energy / v2;
            let v3 = c.potential_d3(centre.phi_rad);
            let v4 = c.potential_d4(centre.phi_rad);
            let shift = (v4 / (16.0 * v2) - 5.0 * v3 * v3 / (48.0 * v2 * v2)) * amplitude_sq;
            if shift.is_finite() && shift.abs() <= SMALL_OSCILLATION_REL {
                return Self::small_oscillation_period_s(v2).map(|t0| t0 / (1.0 + shift));
            }
        }
        self.libration_quadrature(lib.centre_phi_rad, -lib.left_rad, lib.right_rad)
    }

    /// T = 2 ∫ dφ / √(2(E − V)) between the turning points base + lo and base + hi
    /// (offsets lo < hi from a base angle). With φ = base + mid + half·sin θ, dφ = half cos θ dθ,
    /// and E − V near each end is computed as V(end) − V(φ) from the distance to that end
    /// itself (`potential_gap`), so the integrand cos θ / √(2(E − V)) is smooth and finite up
    /// to θ = ±π/2, and small librations keep full accuracy (the offsets, not the rounded
    /// absolute angles, carry the amplitude).
    fn libration_quadrature(&self, base: f64, lo: f64, hi: f64) -> Option<f64> {
        let c = &self.coefficients;
        let half = 0.5 * (hi - lo);
        let integrand = |theta: f64| -> f64 {
            // Half the distance to the nearer end, without cancellation:
            // 1 − sin θ = 2 sin²(π/4 − θ/2), 1 + sin θ = 2 sin²(π/4 + θ/2).
            let cos_theta = theta.cos();
            let kinetic = if theta >= 0.0 {
                let w = (0.25 * PI - 0.5 * theta).sin();
                let h = half * w * w; // (hi − x)/2
                c.potential_gap(base + (hi - h), h) // V(hi) − V(x)
            } else {
                let w = (0.25 * PI + 0.5 * theta).sin();
                let h = half * w * w; // (x − lo)/2
                -c.potential_gap(base + (lo + h), h) // V(lo) − V(x)
            };
            if kinetic <= 0.0 || cos_theta <= 0.0 {
                // Only at θ = ±π/2 exactly, which GK15 never samples; the limit is finite.
                return 0.0;
            }
            half * cos_theta / (2.0 * kinetic).sqrt()
        };
        let q = quadrature::integrate(integrand, -FRAC_PI_2, FRAC_PI_2, PERIOD_REL_TOL);
        (q.value.is_finite() && q.value > 0.0).then_some(2.0 * q.value)
    }

    /// T = ∫ over one turn of dφ / √(2(E − V)), E above every maximum of V.
    fn rotation_period(&self, energy: f64) -> Option<f64> {
        let c = &self.coefficients;
        // Measure E − V from the top of V, without cancellation near the top.
        let top = self
            .equilibria
            .iter()
            .filter(|e| e.kind != EquilibriumKind::Center)
            .max_by(|a, b| a.energy.total_cmp(&b.energy));
        let (phi_top, excess) = match top {
            Some(t) => (t.phi_rad, energy - t.energy),
            None => (0.0, energy - c.potential(0.0)),
        };
        if excess <= 0.0 {
            return None;
        }
        let integrand = |phi: f64| -> f64 {
            let kinetic = excess + c.potential_difference(phi_top, phi);
            if kinetic <= 0.0 {
                return f64::INFINITY;
            }
            1.0 / (2.0 * kinetic).sqrt()
        };
        // Start the turn at the top, so the near-singularity sits at both ends.
        let q = quadrature::integrate(integrand, phi_top, phi_top + TAU, PERIOD_REL_TOL);
        (q.value.is_finite() && q.value > 0.0).then_some(q.value)
    }

    /// The small-oscillation period 2π/√V'' at a centre [s].
    pub fn small_oscillation_period_s(v2: f64) -> Option<f64> {
        (v2 > 0.0).then(|| TAU / v2.sqrt())
    }

    /// The separatrix curves: for each separatrix energy E_s, the branches
    /// φ' = ±√(2(E_s − V(φ))) over the arcs of the circle where V ≤ E_s, each sampled at
    /// `n_per_turn` points per 2π (at least 8), and ending exactly at the arc's ends
    /// (saddles or turning points). Points are (φ [rad], φ' [rad/s]) with φ in [−π, π]
    /// (continuous along a branch; a branch crossing ±π is split there).
    pub fn separatrix_curves(&self, n_per_turn: usize) -> Vec<SeparatrixBranch> {
        let mut out = Vec::new();
        for &energy in self.separatrix_energies.as_slice() {
            self.level_curve(energy, n_per_turn, &mut out);
        }
        out
    }

    /// Branches of the level set E = const (as for [`Self::separatrix_curves`]).
    pub fn level_curve(&self, energy: f64, n_per_turn: usize, out: &mut Vec<SeparatrixBranch>) {
        let c = &self.coefficients;
        let n_per_turn = n_per_turn.max(8);
        // Arc ends: the turning points (the saddles at this energy join them).
        let ends: Vec<f64> = self
            .coefficients
            .kinetic_poly(energy)
            .roots()
            .as_slice()
            .iter()
            .map(|r| r.phi_rad)
            .collect();
        let kinetic = |phi: f64| (2.0 * (energy - c.potential(phi))).max(0.0).sqrt();
        level_curve_branches(
            LevelSet {
                energy,
                ends,
                equilibria: self.equilibria.iter().map(|e| (e.phi_rad, e.energy)),
                band: SEPARATRIX_BAND_REL * c.scale(),
                above_every_maximum: energy > self.max_potential().unwrap_or(f64::NEG_INFINITY),
            },
            |phi| c.potential(phi),
            kinetic,
            n_per_turn,
            out,
        );
    }
}

/// A level set's energy and what bounds its arcs.
pub(super) struct LevelSet<I> {
    /// The energy.
    pub energy: f64,
    /// The turning points at this energy.
    pub ends: Vec<f64>,
    /// The equilibria, (φ*, energy): those within `band` of the energy end arcs too.
    pub equilibria: I,
    /// How close an equilibrium's energy counts as this one.
    pub band: f64,
    /// Whether the energy is above every maximum of the potential (then, without ends, the
    /// whole turn is one arc).
    pub above_every_maximum: bool,
}

/// The branches φ' = ±`kinetic`(φ) of a level set over the arcs between its ends (turning
/// points and the saddles at this energy) where `potential` is below the energy, each arc
/// sampled at `n_per_turn` points per 2π (at least 4 a branch), split at the seam ±π.
pub(super) fn level_curve_branches<I: Iterator<Item = (f64, f64)>>(
    level: LevelSet<I>,
    potential: impl Fn(f64) -> f64,
    kinetic: impl Fn(f64) -> f64,
    n_per_turn: usize,
    out: &mut Vec<SeparatrixBranch>,
) {
    let LevelSet {
        energy,
        mut ends,
        equilibria,
        band,
        above_every_maximum,
    } = level;
    for (phi_eq, energy_eq) in equilibria {
        if (energy_eq - energy).abs() <= band
            && !ends.iter().any(|&e| wrap_angle(e - phi_eq).abs() < 1e-9)
        {
            ends.push(phi_eq);
        }
    }
    ends.sort_by(f64::total_cmp);
    let arcs: Vec<(f64, f64)> = if ends.is_empty() {
        // Above every maximum: the whole turn.
        if above_every_maximum {
            vec![(-PI, PI)]
        } else {
            Vec::new()
        }
    } else {
        (0..ends.len())
            .map(|i| {
                let a = ends[i];
                let b = ends.get(i + 1).copied().unwrap_or(ends[0] + TAU);
                (a, b)
            })
            .filter(|&(a, b)| b > a && energy - potential(0.5 * (a + b)) > 0.0)
            .collect()
    };
    for (a, b) in arcs {
        let n = ((n_per_turn as f64 * (b - a) / TAU).ceil() as usize).max(4);
        for sign in [1.0, -1.0] {
            let points = (0..=n).map(|k| {
                let phi = a + (b - a) * k as f64 / n as f64;
                [phi, sign * kinetic(phi)]
            });
            split_at_seam(energy, points, &kinetic, sign, out);
        }
    }
}

/// Wraps a continuous branch into [−π, π], splitting it where it crosses the seam ±π (with
/// the exact point on the seam ending one piece and starting the next).
pub(super) fn split_at_seam(
    energy: f64,
    points: impl Iterator<Item = [f64; 2]>,
    kinetic: &impl Fn(f64) -> f64,
    sign: f64,
    out: &mut Vec<SeparatrixBranch>,
) {
    let mut current: Vec<[f64; 2]> = Vec::new();
    let mut last_turn: Option<f64> = None;
    for [phi, dphi] in points {
        // Which copy of [−π, π) this point lies in.
        let turn = ((phi + PI) / TAU).floor();
        if let Some(prev) = last_turn
            && turn != prev
        {
            let seam = PI * (2.0 * turn.max(prev) - 1.0);
            let v = sign * kinetic(seam);
            let (end_x, start_x) = if turn > prev { (PI, -PI) } else { (-PI, PI) };
            current.push([end_x, v]);
            out.push(SeparatrixBranch {
                energy,
                points: std::mem::take(&mut current),
            });
            current.push([start_x, v]);
        }
        last_turn = Some(turn);
        current.push([phi - TAU * turn, dphi]);
    }
    if current.len() > 1 {
        out.push(SeparatrixBranch {
            energy,
            points: current,
        });
    }
}

/// One branch of a separatrix (or any level curve) in the phase plane.
#[derive(Clone, Debug, PartialEq)]
pub struct SeparatrixBranch {
    /// The energy of the level set [1/s²].
    pub energy: f64,
    /// Points (φ [rad], φ' [rad/s]), φ in [−π, π].
    pub points: Vec<[f64; 2]>,
}

/// A libration's turning points, as offsets from a base angle (the centre, for a libration in
/// one centre's basin), so that small amplitudes keep their accuracy.
#[derive(Clone, Copy, Debug, PartialEq)]
struct LibrationEnds {
    /// The base angle [rad]: the centre φ*, or the lower turning point.
    centre_phi_rad: f64,
    /// Distance from the base down to the lower turning point [rad] (≥ 0).
    left_rad: f64,
    /// Distance from the base up to the upper turning point [rad] (> 0).
    right_rad: f64,
    /// ΔE = E − V(φ*) [1/s²] and the centre, for a libration in one centre's basin.
    delta_energy: Option<(f64, super::Equilibrium)>,
}

/// a − b for angles in [−π, π), brought into [−π, π) without rounding beyond that of a − b
/// (the shift by 2π is exact there).
fn cyclic_difference(a: f64, b: f64) -> f64 {
    let d = a - b;
    if d >= PI {
        d - TAU
    } else if d < -PI {
        d + TAU
    } else {
        d
    }
}

/// The arc from `from` to `to` going up, in (0, 2π] (2π when they coincide).
fn positive_arc(from: f64, to: f64) -> f64 {
    let d = (to - from).rem_euclid(TAU);
    if d == 0.0 { TAU } else { d }
}

/// The root t in (0, limit) of an increasing f with f(0) < 0 < f(limit): Newton's method
/// (slope from a small secant) from `guess`, kept inside the bracket the evaluations build
/// up, falling back on bisection (geometric while the bracket spans decades); it stops where
/// the step or the bracket is a few units in the last place of t.
pub(super) fn turning_offset(f: impl Fn(f64) -> f64, limit: f64, guess: f64) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, limit);
    let mut t = if guess > 0.0 && guess < limit {
        guess
    } else {
        0.5 * limit
    };
    for _ in 0..200 {
        let ft = f(t);
        if ft == 0.0 {
            return t;
        }
        if ft < 0.0 {
            lo = t;
        } else {
            hi = t;
        }
        if hi - lo <= 4.0 * f64::EPSILON * hi {
            return 0.5 * (lo + hi);
        }
        let dt = (hi - lo).min(t) * 1e-4;
        let slope = (f(t + dt) - ft) / dt;
        let newton = t - ft / slope;
        if newton.is_finite() && newton > lo && newton < hi {
            if (newton - t).abs() <= 2.0 * f64::EPSILON * t {
                return newton;
            }
            t = newton;
        } else if lo == 0.0 {
            t = 0.25 * hi;
        } else if hi > 4.0 * lo {
            t = (lo * hi).sqrt();
        } else {
            t = 0.5 * (lo + hi);
        }
    }
    t
}

/// Whether `x` lies in the cyclic interval (lo, hi) (continuous angles, hi − lo ≤ 2π).
fn contains_cyclic(lo: f64, hi: f64, x: f64) -> bool {
    let shifted = lo + (x - lo).rem_euclid(TAU);
    shifted > lo && shifted < hi
}
