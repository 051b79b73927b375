//! The 3D view's optional overlays, for the lecture hall: the trail of the centre of mass C,
//! the axes n1 (the shaft) and n2 (the vertical), the angle φ as an arc, and the angular
//! velocities ω1 = φ' n1 and ω2 n2 as arrows. Their geometry is plain data (tested, and what
//! the labels are anchored to); [`Overlays::add_to`] turns it into draws of the frame.

use glam::{DAffine3, DMat3, DVec3, Vec3};

use super::dimensions::{Dimensions, arrow_length_sizes};
use super::mesh;
use super::placement::to_gpu;
use super::renderer::{MeshKind, SceneFrame, colors};
use crate::physics::geometry::{centre_in_support, centre_in_world, world_from_support};
use crate::physics::motion::MotionState;
use crate::physics::{Coefficients, ParamField, Params, State, wrap_angle};

/// Most points of the trail of C drawn (the history is thinned to these).
pub const MAX_TRAIL_POINTS: usize = 400;
/// The arc of φ has a point at least every this many radians.
const ARC_STEP_RAD: f64 = 0.05;

/// Which overlays to draw.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct OverlayChoice {
    /// The axes n1 and n2, labelled.
    pub axes: bool,
    /// The angle φ as an arc about the shaft, from straight down to C.
    pub phi_arc: bool,
    /// ω1 = φ' n1 and ω2 n2 as arrows.
    pub omega_arrows: bool,
}

/// A straight piece from `from_m` to `to_m` [m, world].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Segment {
    /// Start [m].
    pub from_m: DVec3,
    /// End (an arrow's tip) [m].
    pub to_m: DVec3,
}

impl Segment {
    /// The point a fraction `s` of the way from the start to the end.
    pub fn at(&self, s: f64) -> DVec3 {
        self.from_m.lerp(self.to_m, s)
    }
}

/// The angle φ drawn about the shaft, in the plane across it through C.
#[derive(Clone, Debug, PartialEq)]
pub struct PhiAngle {
    /// φ wrapped into [−π, π) [rad]: what the arc spans.
    pub phi_rad: f64,
    /// The arc's centre on the shaft, level with C [m, world].
    pub centre_m: DVec3,
    /// The reference, straight down from the centre (φ = 0: C below the shaft).
    pub reference: Segment,
    /// From the centre through C, as far as the arc.
    pub to_c: Segment,
    /// The arc from the reference to the line through C, at its radius [m, world].
    pub arc_m: Vec<DVec3>,
}

/// A text to write at the projection of a world point.
#[derive(Clone, Debug, PartialEq)]
pub struct Label {
    /// Where [m, world].
    pub anchor_m: DVec3,
    /// What.
    pub text: String,
    /// Its colour (linear RGB, as the part it names).
    pub color: [f32; 4],
}

/// The overlays' geometry for one frame.
#[derive(Clone, Debug, PartialEq)]
pub struct Overlays {
    /// The axis n1 along the shaft line (past the shaft's outer end), an arrow.
    pub n1: Option<Segment>,
    /// The axis n2, the vertical through the post, from the arm up, an arrow.
    pub n2: Option<Segment>,
    /// ω1 = φ' n1 from P, where φ' ≠ 0.
    pub omega1: Option<Segment>,
    /// ω2 n2 above P (from P up, or down to P), where ω2 ≠ 0.
    pub omega2: Option<Segment>,
    /// The values drawn as ω1 and ω2 [rad/s].
    pub omega_rad_per_s: (f64, f64),
    /// The angle φ.
    pub phi: Option<PhiAngle>,
    /// The trail of C [m, world], oldest first.
    pub trail_m: Vec<DVec3>,
    /// The trail's colour (linear RGB).
    pub trail_color: [f32; 4],
    /// Radius of the axes' and φ's lines [m].
    pub line_radius_m: f64,
    /// Radius of the ω arrows' shafts (over the shaft ω1 runs along) [m].
    pub omega_radius_m: f64,
    /// Half the width of the trail's strip [m].
    pub trail_radius_m: f64,
}

/// The positions of C [m, world] along a stretch of history: `samples` are (t [s], φ [rad]),
/// oldest first; the support is turned by ω2 t (or not at all in the rotating frame), as
/// the view turns it. Thinned evenly to at most [`MAX_TRAIL_POINTS`] (the newest kept).
pub fn centre_trail(p: &Params, samples: &[(f64, f64)], rotating_frame: bool) -> Vec<DVec3> {
    let omega2 = p.omega2_rad_per_s();
    let turned: Vec<(f64, f64)> = samples
        .iter()
        .map(|&(t_s, phi_rad)| (if rotating_frame { 0.0 } else { omega2 * t_s }, phi_rad))
        .collect();
    centre_trail_at_angles(p, &turned)
}

/// The positions of C [m, world] along a stretch of history given as (the support's angle φ2
/// [rad], φ [rad]), oldest first (under a programmed speed φ2 = ∫ ω2 dt). Thinned evenly to
/// at most [`MAX_TRAIL_POINTS`] (the newest kept).
pub fn centre_trail_at_angles(p: &Params, samples: &[(f64, f64)]) -> Vec<DVec3> {
    let stride = samples.len().div_ceil(MAX_TRAIL_POINTS).max(1);
    let newest = samples.len().saturating_sub(1);
    samples
        .iter()
        .enumerate()
        .filter(|(i, _)| (newest - i).is_multiple_of(stride))
        .map(|(_, &(phi2_rad, phi_rad))| centre_in_world(p, phi_rad, phi2_rad))
        .collect()
}

/// The natural rate of the motion, √(|k_g| + |k_c| + |k_a|) [rad/s]: the ω arrows draw it
/// half a scene size long (linear below it, logarithmic and bounded above, as the reaction
/// arrow). Where every coefficient vanishes, the larger of the two rates shown (or 1 rad/s).
pub fn reference_rate_rad_per_s(p: &Params, dphi_rad_per_s: f64) -> f64 {
    let natural = Coefficients::from(p).scale().sqrt();
    if natural > 0.0 && natural.is_finite() {
        return natural;
    }
    let shown = p.omega2_rad_per_s().abs().max(dphi_rad_per_s.abs());
    if shown > 0.0 && shown.is_finite() {
        shown
    } else {
        1.0
    }
}

/// `p` with the support turning at `omega2_rad_per_s` (clamped into ω2's range): the
/// parameters the ω2 arrow and the arrows' reference rate are drawn for; `p` itself at its
/// own ω2.
pub fn params_at_rate(p: &Params, omega2_rad_per_s: f64) -> Params {
    if omega2_rad_per_s.to_bits() == p.omega2_rad_per_s().to_bits() {
        return *p;
    }
    let range = ParamField::Omega2.range();
    p.with(
        ParamField::Omega2,
        omega2_rad_per_s.clamp(range.min, range.max),
    )
    .unwrap_or(*p)
}

impl Overlays {
    /// The overlays chosen for parameters `p` and the motion's state `state` (the disc's
    /// (φ, φ'), the support's φ2 and φ2': ω2 is drawn as φ2', with the reference rate of the
    /// coefficients at that rate, [`params_at_rate`]), with the trail `trail_m` (empty: none)
    /// in `trail_color`.
    pub fn of_motion(
        p: &Params,
        state: MotionState,
        choice: OverlayChoice,
        trail_m: Vec<DVec3>,
        trail_color: [f32; 4],
    ) -> Self {
        let at_rate = params_at_rate(p, state.dphi2_rad_per_s);
        Self::new(
            &at_rate,
            state.disc,
            state.phi2_rad,
            choice,
            trail_m,
            trail_color,
        )
    }

    /// The overlays chosen, for parameters `p`, state `y` and support angle `phi2_rad`,
    /// with the trail `trail_m` (empty: none) in `trail_color`.
    pub fn new(
        p: &Params,
        y: State,
        phi2_rad: f64,
        choice: OverlayChoice,
        trail_m: Vec<DVec3>,
        trail_color: [f32; 4],
    ) -> Self {
        let dims = Dimensions::new(p);
        let size = dims.size_m;
        let support = world_from_support(phi2_rad);
        let at = |v: DVec3| support.transform_point3(v);
        let a = p.a_m();
        let (_, x_hi) = dims.shaft_span_m(p);
        let line_radius_m = 0.7 * dims.shaft_radius_m;
        let omega_radius_m = 1.25 * dims.shaft_radius_m;
        let omega1 = y.dphi_rad_per_s;
        let omega2 = p.omega2_rad_per_s();
        let (omega1_arrow, omega2_arrow) = if choice.omega_arrows {
            let reference = reference_rate_rad_per_s(p, omega1);
            let length = |w: f64| arrow_length_sizes(w.abs() / reference) * size;
            let pivot = at(DVec3::new(p.x0_m(), a, 0.0));
            let drawn = |w: f64| w != 0.0 && w.is_finite();
            // ω1 from P along ±n1; ω2 above P, from P up or down to P (clear of the disc
            // hanging below and of the post).
            let shaft = support.transform_vector3(DVec3::X);
            (
                drawn(omega1).then(|| Segment {
                    from_m: pivot,
                    to_m: pivot + shaft * omega1.signum() * length(omega1),
                }),
                drawn(omega2).then(|| {
                    let top = pivot + DVec3::Z * length(omega2);
                    if omega2 > 0.0 {
                        Segment {
                            from_m: pivot,
                            to_m: top,
                        }
                    } else {
                        Segment {
                            from_m: top,
                            to_m: pivot,
                        }
                    }
                }),
            )
        } else {
            (None, None)
        };
        // The axes: n1 on from the shaft's outer end, n2 up from the arm; each reaching past
        // the ω arrow along it, if that is drawn (so that its head and label stay clear).
        let (n1, n2) = if choice.axes {
            let beyond_omega1_m = omega1_arrow.map_or(f64::NEG_INFINITY, |s| {
                let tip = support.inverse().transform_point3(s.to_m);
                tip.x + 0.15 * size
            });
            let n1_tip_m = (x_hi + 0.35 * size).max(beyond_omega1_m);
            let beyond_omega2_m = omega2_arrow.map_or(f64::NEG_INFINITY, |s| {
                s.to_m.z.max(s.from_m.z) + 0.15 * size
            });
            let top_m = (dims
                .disc_reach_m(p)
                .max(dims.bearing_radius_m)
                .max(0.25 * size)
                + 0.25 * size)
                .max(beyond_omega2_m);
            (
                Some(Segment {
                    from_m: at(DVec3::new(x_hi, a, 0.0)),
                    to_m: at(DVec3::new(n1_tip_m, a, 0.0)),
                }),
                Some(Segment {
                    from_m: DVec3::ZERO,
                    to_m: DVec3::new(0.0, 0.0, top_m),
                }),
            )
        } else {
            (None, None)
        };
        let phi = choice.phi_arc.then(|| phi_angle(p, y.phi_rad, &support));
        Self {
            n1,
            n2,
            omega1: omega1_arrow,
            omega2: omega2_arrow,
            omega_rad_per_s: (omega1, omega2),
            phi,
            trail_m,
            trail_color,
            line_radius_m,
            omega_radius_m,
            trail_radius_m: 0.35 * dims.centre_marker_radius_m,
        }
    }

    /// Adds the overlays' draws to `frame` (placed, as the frame's draws are, relative to
    /// its camera's target).
    pub fn add_to(&self, frame: &mut SceneFrame) {
        let target = frame.camera.target_m;
        let relative = |t: &DAffine3| to_gpu(&(DAffine3::from_translation(-target) * *t));
        let mut push = |kind: MeshKind, t: DAffine3, color: [f32; 4]| {
            frame.draws.push((kind, relative(&t), color));
        };
        for (segment, radius, color, head) in [
            (self.n1, self.line_radius_m, colors::AXES, true),
            (self.n2, self.line_radius_m, colors::AXES, true),
            (self.omega1, self.omega_radius_m, colors::OMEGA1, true),
            (self.omega2, self.omega_radius_m, colors::OMEGA2, true),
        ]
        .into_iter()
        .filter_map(|(s, r, c, h)| s.map(|s| (s, r, c, h)))
        .chain(self.phi.iter().flat_map(|phi| {
            [
                (
                    phi.reference,
                    self.line_radius_m,
                    colors::PHI_REFERENCE,
                    false,
                ),
                (phi.to_c, self.line_radius_m, colors::PHI, false),
            ]
        })) {
            for (kind, t) in arrow_pieces(segment, radius, head) {
                push(kind, t, color);
            }
        }
        let relative_points = |points: &[DVec3]| -> Vec<Vec3> {
            points.iter().map(|&q| (q - target).as_vec3()).collect()
        };
        if let Some(phi) = &self.phi {
            let arc = mesh::tube(&relative_points(&phi.arc_m), self.line_radius_m as f32, 8);
            frame.tubes.push((arc, colors::PHI));
        }
        if self.trail_m.len() >= 2 {
            // A screen-facing strip (two triangles a point) rather than a tube (twelve).
            let eye = (frame.camera.eye_m() - target).as_vec3();
            let trail = mesh::ribbon(
                &relative_points(&self.trail_m),
                self.trail_radius_m as f32,
                eye,
            );
            frame.tubes.push((trail, self.trail_color));
        }
    }

    /// The labels: n1 and n2 at their tips, ω1 and ω2 with their values at theirs, φ with its
    /// value beside the arc's middle.
    pub fn labels(&self) -> Vec<Label> {
        let mut labels = Vec::new();
        let beyond = |s: &Segment, text: String, color| {
            let along = (s.to_m - s.from_m).normalize_or_zero();
            Label {
                anchor_m: s.to_m + along * 0.08 * (s.to_m - s.from_m).length(),
                text,
                color,
            }
        };
        if let Some(s) = &self.n1 {
            labels.push(beyond(s, "n1".to_owned(), colors::AXES));
        }
        if let Some(s) = &self.n2 {
            labels.push(beyond(s, "n2".to_owned(), colors::AXES));
        }
        let (w1, w2) = self.omega_rad_per_s;
        if let Some(s) = &self.omega1 {
            let text = format!("ω1 = φ' = {} rad/s", rate_text(w1));
            labels.push(beyond(s, text, colors::OMEGA1));
        }
        if let Some(s) = &self.omega2 {
            // At its upper end (the tip, or the tail of an arrow pointing down).
            let upper = if s.to_m.z >= s.from_m.z {
                s.to_m
            } else {
                s.from_m
            };
            labels.push(Label {
                anchor_m: upper + DVec3::Z * 0.08 * (s.to_m - s.from_m).length(),
                text: format!("ω2 = {} rad/s", rate_text(w2)),
                color: colors::OMEGA2,
            });
        }
        if let Some(phi) = &self.phi {
            let middle = phi.arc_m.get(phi.arc_m.len() / 2).copied();
            let anchor = middle.map_or(phi.reference.to_m, |m| {
                phi.centre_m + 1.25 * (m - phi.centre_m)
            });
            labels.push(Label {
                anchor_m: anchor,
                text: format!(
                    "φ = {:.2} rad = {:.0}°",
                    phi.phi_rad + 0.0,
                    phi.phi_rad.to_degrees() + 0.0
                ),
                color: colors::PHI,
            });
        }
        labels
    }
}

/// A rate with three significant figures (plain from 0.01 to 10⁵).
fn rate_text(w: f64) -> String {
    let m = w.abs();
    if m == 0.0 || (0.01..1e5).contains(&m) {
        let decimals = if m >= 100.0 {
            0
        } else if m >= 10.0 {
            1
        } else {
            2
        };
        format!("{w:.decimals$}")
    } else {
        format!("{w:.2e}")
    }
}

/// The angle φ about the shaft: its centre on the shaft level with C, its radius 1.25 times
/// the larger of r and C's distance d from the shaft (outside the disc, and through C's line).
fn phi_angle(p: &Params, phi_rad: f64, support: &DAffine3) -> PhiAngle {
    let c = centre_in_support(p, phi_rad);
    let centre = DVec3::new(c.x, p.a_m(), 0.0);
    let phi = wrap_angle(phi_rad);
    let d = (c - centre).length();
    let radius = 1.25 * p.r_m().max(d);
    // φ turns −z towards +y about +x (physics.md §1): the direction at angle θ.
    let direction = |theta: f64| DVec3::new(0.0, theta.sin(), -theta.cos());
    let steps = ((phi.abs() / ARC_STEP_RAD).ceil() as usize).max(1);
    let arc_m = if phi == 0.0 {
        Vec::new()
    } else {
        (0..=steps)
            .map(|k| {
                let theta = phi * k as f64 / steps as f64;
                support.transform_point3(centre + radius * direction(theta))
            })
            .collect()
    };
    let world = |v: DVec3| support.transform_point3(v);
    PhiAngle {
        phi_rad: phi,
        centre_m: world(centre),
        reference: Segment {
            from_m: world(centre),
            to_m: world(centre + radius * direction(0.0)),
        },
        to_c: Segment {
            from_m: world(centre),
            to_m: world(centre + radius * direction(phi)),
        },
        arc_m,
    }
}

/// A line (a unit cylinder stretched from the start, of `radius`), or with `head` an arrow:
/// the line to the head's base and a cone of 2.5 radii to the tip, 8 radii long (at most
/// 40 % of the whole).
fn arrow_pieces(s: Segment, radius: f64, head: bool) -> Vec<(MeshKind, DAffine3)> {
    let axis = s.to_m - s.from_m;
    let length = axis.length();
    if length <= 0.0 || !length.is_finite() {
        return Vec::new();
    }
    let direction = axis / length;
    let head_m = if head {
        (8.0 * radius).min(0.4 * length)
    } else {
        0.0
    };
    let rotation = rotation_from_z(direction);
    let piece = |from: DVec3, along: f64, r: f64| {
        DAffine3::from_mat3_translation(
            rotation * DMat3::from_diagonal(DVec3::new(r, r, along)),
            from,
        )
    };
    let mut pieces = vec![(MeshKind::Cylinder, piece(s.from_m, length - head_m, radius))];
    if head {
        pieces.push((
            MeshKind::Cone,
            piece(
                s.from_m + direction * (length - head_m),
                head_m,
                2.5 * radius,
            ),
        ));
    }
    pieces
}

/// A rotation taking +z to `d` (a unit vector).
fn rotation_from_z(d: DVec3) -> DMat3 {
    let helper = if d.z.abs() < 0.9 { DVec3::Z } else { DVec3::X };
    let x = helper.cross(d).normalize();
    let y = d.cross(x);
    DMat3::from_cols(x, y, d)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::Preset;

    fn all() -> OverlayChoice {
        OverlayChoice {
            axes: true,
            phi_arc: true,
            omega_arrows: true,
        }
    }

    #[test]
    fn the_arc_of_phi_runs_from_straight_down_to_the_line_through_c() {
        let p = Preset::TiltedEight.params();
        for (phi, phi2) in [(0.8, 0.0), (-2.0, 1.3), (7.0, 4.0)] {
            let o = Overlays::new(&p, State::new(phi, 0.0), phi2, all(), Vec::new(), [1.0; 4]);
            let a = o.phi.unwrap();
            assert!((a.phi_rad - wrap_angle(phi)).abs() < 1e-12);
            let c = centre_in_world(&p, phi, phi2);
            // C lies on the line from the centre towards the arc's end.
            let towards_c = (c - a.centre_m).normalize();
            let line = (a.to_c.to_m - a.centre_m).normalize();
            assert!((towards_c - line).length() < 1e-9, "{towards_c} vs {line}");
            // The reference hangs straight down.
            let down = (a.reference.to_m - a.centre_m).normalize();
            assert!((down - DVec3::new(0.0, 0.0, -1.0)).length() < 1e-12);
            // The arc starts on the reference, ends on the line through C, keeps its radius
            // and lies across the shaft.
            let radius = (a.reference.to_m - a.centre_m).length();
            assert!((a.arc_m[0] - a.reference.to_m).length() < 1e-12);
            assert!((a.arc_m.last().unwrap() - a.to_c.to_m).length() < 1e-12);
            let shaft = world_from_support(phi2).transform_vector3(DVec3::X);
            for q in &a.arc_m {
                assert!(((q - a.centre_m).length() - radius).abs() < 1e-12);
                assert!((q - a.centre_m).dot(shaft).abs() < 1e-12);
            }
            // The angle between the ends is |φ|.
            let angle = (a.arc_m[0] - a.centre_m).angle_between(a.to_c.to_m - a.centre_m);
            assert!((angle - wrap_angle(phi).abs()).abs() < 1e-9);
            assert!(radius > p.r_m(), "outside the disc");
        }
    }

    #[test]
    fn the_omega_arrows_point_along_the_shaft_and_up_with_their_signs() {
        let p = Preset::FigureEight.params();
        let phi2 = 0.7;
        let shaft = world_from_support(phi2).transform_vector3(DVec3::X);
        for dphi in [3.0, -3.0] {
            let o = Overlays::new(&p, State::new(0.4, dphi), phi2, all(), Vec::new(), [1.0; 4]);
            let w1 = o.omega1.unwrap();
            let along = (w1.to_m - w1.from_m).normalize();
            assert!((along - dphi.signum() * shaft).length() < 1e-12);
            let pivot =
                world_from_support(phi2).transform_point3(DVec3::new(p.x0_m(), p.a_m(), 0.0));
            assert!((w1.from_m - pivot).length() < 1e-12);
            let w2 = o.omega2.unwrap();
            let up = (w2.to_m - w2.from_m).normalize();
            assert!((up - p.omega2_rad_per_s().signum() * DVec3::Z).length() < 1e-12);
            assert!(w2.from_m.z.min(w2.to_m.z) == pivot.z, "above P");
            // Lengths compare as the rates do (both on the same scale).
            let size = Dimensions::new(&p).size_m;
            let reference = reference_rate_rad_per_s(&p, dphi);
            let expected = arrow_length_sizes(dphi.abs() / reference) * size;
            assert!(((w1.to_m - w1.from_m).length() - expected).abs() < 1e-12);
        }
        // ω2 < 0 points down, to P.
        let reversed = p.with(crate::physics::ParamField::Omega2, -5.0).unwrap();
        let o = Overlays::new(
            &reversed,
            State::new(0.4, 1.0),
            0.0,
            all(),
            Vec::new(),
            [1.0; 4],
        );
        let w2 = o.omega2.unwrap();
        assert!(w2.to_m.z < w2.from_m.z);
        assert!((w2.to_m - DVec3::new(reversed.x0_m(), reversed.a_m(), 0.0)).length() < 1e-12);
        // At rest: no ω1 arrow; without the support turning: no ω2 arrow.
        let still = p.with(crate::physics::ParamField::Omega2, 0.0).unwrap();
        let o = Overlays::new(
            &still,
            State::new(0.4, 0.0),
            0.0,
            all(),
            Vec::new(),
            [1.0; 4],
        );
        assert!(o.omega1.is_none() && o.omega2.is_none());
        assert!(o.labels().iter().all(|l| !l.text.starts_with('ω')));
    }

    #[test]
    fn the_axes_are_the_shaft_line_and_the_vertical() {
        let p = Preset::OneSidedSeparatrix.params();
        let o = Overlays::new(&p, State::new(0.0, 0.0), 1.0, all(), Vec::new(), [1.0; 4]);
        let n1 = o.n1.unwrap();
        let n2 = o.n2.unwrap();
        let support = world_from_support(1.0);
        let in_support = support.inverse();
        for q in [n1.from_m, n1.to_m] {
            let s = in_support.transform_point3(q);
            assert!(
                (s.y - p.a_m()).abs() < 1e-12 && s.z.abs() < 1e-12,
                "on the shaft line"
            );
        }
        assert!(in_support.transform_point3(n1.to_m).x > in_support.transform_point3(n1.from_m).x);
        assert!(n2.from_m.truncate().length() < 1e-12 && n2.to_m.truncate().length() < 1e-12);
        assert!(n2.to_m.z > n2.from_m.z);
        // Each axis reaches past the ω arrow along it.
        for dphi in [0.5, 300.0, -300.0] {
            let o = Overlays::new(&p, State::new(0.0, dphi), 1.0, all(), Vec::new(), [1.0; 4]);
            let (n1, n2) = (o.n1.unwrap(), o.n2.unwrap());
            let (w1, w2) = (o.omega1.unwrap(), o.omega2.unwrap());
            let x = |q: DVec3| in_support.transform_point3(q).x;
            assert!(x(n1.to_m) > x(w1.to_m).max(x(w1.from_m)), "φ' = {dphi}");
            assert!(n2.to_m.z > w2.to_m.z.max(w2.from_m.z));
        }
        let texts: Vec<String> = o.labels().into_iter().map(|l| l.text).collect();
        for t in ["n1", "n2"] {
            assert!(texts.iter().any(|x| x == t), "{texts:?}");
        }
        assert!(
            texts.iter().any(|x| x.starts_with("φ = 0.00 rad")),
            "{texts:?}"
        );
        // Nothing chosen: nothing drawn.
        let none = Overlays::new(
            &p,
            State::new(0.3, 1.0),
            1.0,
            OverlayChoice::default(),
            Vec::new(),
            [1.0; 4],
        );
        assert!(none.n1.is_none() && none.omega1.is_none() && none.phi.is_none());
        assert!(none.labels().is_empty());
    }

    #[test]
    fn the_trail_is_where_c_was_and_thinned_keeping_the_newest() {
        let p = Preset::FigureEight.params();
        let samples: Vec<(f64, f64)> = (0..1000)
            .map(|k| (0.01 * k as f64, 0.002 * k as f64))
            .collect();
        let inertial = centre_trail(&p, &samples, false);
        assert!(inertial.len() <= MAX_TRAIL_POINTS && inertial.len() >= MAX_TRAIL_POINTS / 2);
        let (t, phi) = samples[999];
        assert_eq!(
            *inertial.last().unwrap(),
            centre_in_world(&p, phi, p.omega2_rad_per_s() * t)
        );
        let rotating = centre_trail(&p, &samples, true);
        assert_eq!(*rotating.last().unwrap(), centre_in_world(&p, phi, 0.0));
        // Few samples: all kept.
        assert_eq!(centre_trail(&p, &samples[..10], false).len(), 10);
        assert!(centre_trail(&p, &[], false).is_empty());
    }

    #[test]
    fn arrows_are_a_line_and_a_cone_ending_at_the_tip() {
        let s = Segment {
            from_m: DVec3::new(1.0, 2.0, 3.0),
            to_m: DVec3::new(1.0, 2.0, 3.0) + DVec3::new(2.0, -1.0, 0.5),
        };
        let pieces = arrow_pieces(s, 0.01, true);
        assert_eq!(pieces.len(), 2);
        let (_, cone) = pieces[1];
        assert!((cone.transform_point3(DVec3::Z) - s.to_m).length() < 1e-12);
        let (_, line) = pieces[0];
        assert!((line.transform_point3(DVec3::ZERO) - s.from_m).length() < 1e-12);
        assert!(
            (line.transform_point3(DVec3::Z) - cone.transform_point3(DVec3::ZERO)).length() < 1e-12
        );
        assert!(
            arrow_pieces(
                Segment {
                    from_m: s.from_m,
                    to_m: s.from_m
                },
                0.01,
                true
            )
            .is_empty()
        );
    }
}
