//! The curves of the phase portrait for the current parameters: the separatrices and a family
//! of energy contours, all exact level sets of the energy integral (no integration).

use crate::physics::{PhasePortrait, SeparatrixBranch};

/// Points per turn for each level-set branch.
pub const POINTS_PER_TURN: usize = 400;
/// Number of ordinary energy contours.
pub const CONTOUR_LEVELS: usize = 14;

/// Separatrices and contours, recomputed once per parameter change.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct PortraitCurves {
    /// Branches of the separatrices (through every saddle).
    pub separatrices: Vec<SeparatrixBranch>,
    /// Branches of ordinary level sets.
    pub contours: Vec<SeparatrixBranch>,
    /// A φ' range that shows the interesting part of the portrait [rad/s].
    pub dphi_extent_rad_per_s: f64,
    /// min V and max V over the circle [1/s²].
    pub potential_range: (f64, f64),
}

impl PortraitCurves {
    /// Computes the curves.
    pub fn new(p: &PhasePortrait) -> Self {
        let c = &p.coefficients;
        let (v_min, v_max) = potential_range(p);
        let span = (v_max - v_min).max(1e-12 * c.scale().max(1.0));
        let separatrices = p.separatrix_curves(POINTS_PER_TURN);
        let mut contours = Vec::new();
        let band = 0.01 * span;
        for k in 1..=CONTOUR_LEVELS {
            // Levels from just above the lowest well to well above the highest saddle.
            let q = k as f64 / CONTOUR_LEVELS as f64;
            let energy = v_min + span * 1.8 * q * q;
            if p.separatrix_energies
                .as_slice()
                .iter()
                .any(|&e| (e - energy).abs() < band)
            {
                continue;
            }
            p.level_curve(energy, POINTS_PER_TURN, &mut contours);
        }
        let dphi_extent = (2.0 * span * 1.8).sqrt().max(1e-3) * 1.1;
        Self {
            separatrices,
            contours,
            dphi_extent_rad_per_s: dphi_extent,
            potential_range: (v_min, v_max),
        }
    }
}

/// min V and max V over the circle: at the equilibria (or V(0) if V is constant).
fn potential_range(p: &PhasePortrait) -> (f64, f64) {
    let mut lo = f64::INFINITY;
    let mut hi = f64::NEG_INFINITY;
    for e in p.equilibria.iter() {
        lo = lo.min(e.energy);
        hi = hi.max(e.energy);
    }
    // Sampling guards against degenerate cases (a fold, V constant).
    for k in 0..64 {
        let phi = -std::f64::consts::PI + std::f64::consts::TAU * k as f64 / 64.0;
        let v = p.coefficients.potential(phi);
        lo = lo.min(v);
        hi = hi.max(v);
    }
    (lo, hi)
}

/// Initial conditions that show what a phase portrait is about: a libration inside each
/// well (halfway up to its separatrix), an orbit between two separatrices where there are
/// two, and a rotation above the highest saddle.
pub fn showcase_initial_conditions(p: &PhasePortrait) -> Vec<crate::physics::State> {
    use crate::physics::State;
    let c = &p.coefficients;
    let seps = p.separatrix_energies.as_slice();
    let mut out = Vec::new();
    let Some(&top) = seps.last() else {
        // V constant: a free rotation.
        return vec![State::new(0.0, 1.0)];
    };
    for centre in p.equilibria.centers() {
        let v = centre.energy;
        // The lowest separatrix above this centre bounds its well.
        let bound = seps.iter().copied().find(|&e| e > v).unwrap_or(top);
        let e = v + 0.5 * (bound - v);
        out.push(State::new(centre.phi_rad, (2.0 * (e - v)).sqrt()));
    }
    if let [low, high] = seps
        && let Some(s) = p
            .equilibria
            .saddles()
            .find(|s| (s.energy - low).abs() <= 1e-9 * c.scale())
    {
        let e = 0.5 * (low + high);
        out.push(State::new(s.phi_rad, (2.0 * (e - s.energy)).sqrt()));
    }
    if let Some(s) = p.equilibria.saddles().find(|s| s.energy == top) {
        let (v_min, _) = potential_range(p);
        let e = top + 0.35 * (top - v_min).max(1e-9);
        out.push(State::new(s.phi_rad, (2.0 * (e - s.energy)).sqrt()));
    }
    out
}
