//! The period–energy curves' data: every orbit family of a portrait with its (E, T) samples
//! and its name. The view (`ui::period_energy`) and the figure (`figure`) draw them.

use crate::physics::{FamilyKind, OrbitFamily, PhasePortrait};

/// Samples per family drawn once the parameters rest.
pub const SAMPLES_PER_FAMILY: usize = 48;

/// Every orbit family of the portrait with `samples` (E [1/s²], T [s]) points, as the view
/// and the SVG figure draw them: rotations only up to as far above the
/// top of V as the wells are deep.
pub fn family_curves(
    portrait: &PhasePortrait,
    samples: usize,
) -> Vec<(OrbitFamily, Vec<[f64; 2]>)> {
    let families = portrait.orbit_families();
    // Rotations are shown up to as far above the top as the wells are deep.
    let bottom = families
        .iter()
        .filter(|f| f.kind == FamilyKind::Libration)
        .map(|f| f.energy_min)
        .fold(f64::INFINITY, f64::min);
    let top = families
        .iter()
        .filter(|f| f.kind == FamilyKind::Rotation)
        .map(|f| f.energy_min)
        .fold(f64::NEG_INFINITY, f64::max);
    let depth = if bottom.is_finite() && top.is_finite() {
        (top - bottom).max(0.0)
    } else {
        portrait.coefficients.scale()
    };
    let shown_max = top + 1.5 * depth.max(f64::MIN_POSITIVE);
    families
        .into_iter()
        .map(|family| {
            let points = portrait
                .period_energy_samples(&family, samples)
                .into_iter()
                .filter(|s| family.kind == FamilyKind::Libration || s.energy <= shown_max)
                .map(|s| [s.energy, s.period_s])
                .collect();
            (family, points)
        })
        .collect()
}

/// A legend name: "libration about +0.784", "libration round the eight", "rotation +".
pub fn family_name(f: &OrbitFamily) -> String {
    match (f.kind, f.center_phi_rad, f.direction) {
        (FamilyKind::Libration, Some(c), _) => format!("libration about {c:+.3}"),
        (FamilyKind::Libration, None, _) => "libration round the eight".to_owned(),
        (FamilyKind::Rotation, _, Some(d)) if d < 0 => "rotation −".to_owned(),
        (FamilyKind::Rotation, _, _) => "rotation +".to_owned(),
    }
}
