//! The drawn sizes of the scene's parts that the parameters leave free, the region that
//! holds the whole apparatus (what the default camera frames), and the reaction arrow's
//! bounded length.

use glam::DVec3;

use crate::physics::Params;

/// Drawn sizes the parameters do not fix (thicknesses, the post's height, the shaft's
/// length), from the parameters alone, so that they stay put while the disc moves.
///
/// Most scale with `size_m` (the support's scale); whatever passes through the disc's
/// neighbourhood (post, arm, shaft, markers, arrow) is also kept thinner than the disc, so
/// that a 1 µm disc is not swallowed by a millimetre-thick shaft through its centre.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Dimensions {
    /// The support's scale, r + e + |a| + 2 cm [m] (x0 excluded: it moves the disc along
    /// the shaft without changing the parts' sizes).
    pub size_m: f64,
    /// Height of the ground plane, the post's foot: below the lowest point the disc reaches [m].
    pub ground_z_m: f64,
    /// Post radius [m].
    pub post_radius_m: f64,
    /// Arm radius [m].
    pub arm_radius_m: f64,
    /// Shaft radius [m].
    pub shaft_radius_m: f64,
    /// The shaft runs this far either side of P (and on to the arm) [m].
    pub shaft_half_length_m: f64,
    /// Bearing radius [m].
    pub bearing_radius_m: f64,
    /// Half the length of a bearing [m].
    pub bearing_half_length_m: f64,
    /// Distance of each bearing's middle from P along the shaft [m].
    pub bearing_offset_m: f64,
    /// Radius of the centre-of-mass marker [m].
    pub centre_marker_radius_m: f64,
    /// Radius of the rim marker [m].
    pub rim_marker_radius_m: f64,
    /// Cross-section scale of the unit reaction arrow (its shaft radius is 0.02 of it) [m].
    pub arrow_section_m: f64,
}

impl Dimensions {
    /// The drawn sizes for `p`.
    pub fn new(p: &Params) -> Self {
        let r = p.r_m();
        let e = p.e_m();
        let size = r + e + p.a_m().abs() + 0.02;
        let thin = 0.04 * size;
        let shaft_half_length_m = (0.6 * size).max(1.5 * r);
        Self {
            size_m: size,
            ground_z_m: -(r + e) - 0.25 * size,
            post_radius_m: thin.min(0.25 * r),
            arm_radius_m: (0.8 * thin).min(0.25 * r),
            shaft_radius_m: (0.5 * thin).min(0.25 * r),
            shaft_half_length_m,
            bearing_radius_m: 1.7 * thin,
            bearing_half_length_m: 0.07 * size,
            bearing_offset_m: 0.85 * shaft_half_length_m,
            centre_marker_radius_m: (0.8 * thin).min(0.15 * r),
            rim_marker_radius_m: (0.6 * thin).min(0.1 * r),
            arrow_section_m: size.min(2.0 * r),
        }
    }

    /// How far from P any point of the disc and its markers can be, at any φ [m].
    pub fn disc_reach_m(&self, p: &Params) -> f64 {
        // The disc's rim is r from C and C is e from P; the rim's half-thickness
        // (0.035 r) and the rim marker (at most 0.1 r) stay within 1.1 r of C.
        p.e_m() + 1.1 * p.r_m()
    }

    /// The shaft's drawn span along the support's x axis [m]: both sides of P, and on to
    /// the arm at x = 0 (so that the shaft is attached however far out P is).
    pub fn shaft_span_m(&self, p: &Params) -> (f64, f64) {
        let x0 = p.x0_m();
        (
            (x0 - self.shaft_half_length_m).min(0.0),
            (x0 + self.shaft_half_length_m).max(0.0),
        )
    }

    /// A region that holds every part but the reaction arrow, at any φ and any support
    /// angle φ2: a sphere about a point of the vertical axis. Returns (centre, radius) [m].
    pub fn apparatus_sphere(&self, p: &Params) -> (DVec3, f64) {
        let a = p.a_m().abs();
        let x0 = p.x0_m().abs();
        let (x_lo, x_hi) = self.shaft_span_m(p);
        let reach = self.disc_reach_m(p);
        // Largest distance from the vertical axis (what turning about it sweeps), and the
        // height range, of each part.
        let rho_m = [
            self.post_radius_m,
            a + self.arm_radius_m,
            x_lo.abs().max(x_hi.abs()).hypot(a) + self.shaft_radius_m,
            (x0 + self.bearing_offset_m + self.bearing_half_length_m).hypot(a)
                + self.bearing_radius_m,
            x0.hypot(a) + reach,
        ]
        .into_iter()
        .fold(0.0, f64::max);
        let z_top_m = [
            self.arm_radius_m,
            self.shaft_radius_m,
            self.bearing_radius_m,
            reach,
        ]
        .into_iter()
        .fold(0.0, f64::max);
        let z_bottom_m = self.ground_z_m.min(-z_top_m);
        let centre = DVec3::new(0.0, 0.0, 0.5 * (z_top_m + z_bottom_m));
        (centre, rho_m.hypot(0.5 * (z_top_m - z_bottom_m)))
    }
}

/// Drawn length of the reaction arrow, in units of the scene size, for a force of
/// `force_over_weight` = |F| / (m g): linear up to m g (half a size: past the rim of a disc
/// on the presets' proportions), then growing with the logarithm and bounded:
/// ℓ = ½ (1 + 2L / (2 + L)), L = ln(|F| / m g), so 10 m g draws 1.04, 100 m g 1.20,
/// 10⁴ m g 1.32, and nothing reaches [`MAX_ARROW_LENGTH_SIZES`] (1.5). The slope is continuous
/// at m g. The magnitude itself is in the label.
pub fn arrow_length_sizes(force_over_weight: f64) -> f64 {
    if force_over_weight.is_nan() {
        return 0.0;
    }
    if force_over_weight <= 1.0 {
        return 0.5 * force_over_weight.max(0.0);
    }
    let l = force_over_weight.ln();
    if l.is_infinite() {
        return MAX_ARROW_LENGTH_SIZES;
    }
    0.5 * (1.0 + 2.0 * l / (2.0 + l))
}

/// The bound of [`arrow_length_sizes`] (scene sizes).
pub const MAX_ARROW_LENGTH_SIZES: f64 = 1.5;

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{ParamField, Preset};

    #[test]
    fn arrow_length_is_linear_to_the_weight_then_logarithmic_and_bounded() {
        assert_eq!(arrow_length_sizes(0.0), 0.0);
        assert_eq!(arrow_length_sizes(0.5), 0.25);
        assert_eq!(arrow_length_sizes(1.0), 0.5);
        assert_eq!(arrow_length_sizes(f64::NAN), 0.0);
        // Continuous with a continuous slope at m g.
        let h = 1e-7;
        let slope_above = (arrow_length_sizes(1.0 + h) - arrow_length_sizes(1.0)) / h;
        assert!((slope_above - 0.5).abs() < 1e-5, "{slope_above}");
        // Strictly increasing and below the bound over every magnitude an f64 holds.
        let mut previous = arrow_length_sizes(1.0);
        for k in 1..=3080 {
            let q = 10f64.powf(0.1 * k as f64);
            let l = arrow_length_sizes(q);
            assert!(l < MAX_ARROW_LENGTH_SIZES, "q = {q:e}: {l}");
            if q.is_finite() && q < 1e300 {
                assert!(l > previous, "q = {q:e}: {l} after {previous}");
            }
            previous = l;
        }
        assert_eq!(arrow_length_sizes(f64::INFINITY), MAX_ARROW_LENGTH_SIZES);
        assert!((arrow_length_sizes(10.0) - 1.04).abs() < 0.005);
        assert!((arrow_length_sizes(100.0) - 1.20).abs() < 0.005);
    }

    #[test]
    fn nothing_through_a_tiny_disc_is_thicker_than_it() {
        let p = Preset::FigureEight
            .params()
            .with(ParamField::R, 1e-6)
            .unwrap()
            .with(ParamField::E, 0.0)
            .unwrap();
        let d = Dimensions::new(&p);
        for radius_m in [
            d.post_radius_m,
            d.arm_radius_m,
            d.shaft_radius_m,
            d.centre_marker_radius_m,
            d.rim_marker_radius_m,
            0.06 * d.arrow_section_m,
        ] {
            assert!(radius_m <= 0.25e-6, "{radius_m}");
        }
    }
}
