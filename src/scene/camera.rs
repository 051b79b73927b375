//! The orbit camera of the 3D view, and the default one that keeps the apparatus in view.

use glam::{DMat4, DVec3, Mat4};

use super::dimensions::Dimensions;
use super::placement::ScenePose;

/// An orbiting camera looking at `target_m`.
///
/// The field of view, [`Camera::FOV_RAD`], spans the view's smaller dimension, so that what
/// fits in a cone of half that angle is in view at every aspect ratio.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Azimuth about the vertical axis [rad].
    pub yaw_rad: f64,
    /// Elevation above the horizontal [rad].
    pub pitch_rad: f64,
    /// Distance from the target [m].
    pub distance_m: f64,
    /// The point looked at [m, world].
    pub target_m: DVec3,
    /// Radius of the region round the target the camera frames [m]; the near plane is put
    /// just in front of it (depth precision: near as far out as the scene allows).
    pub framed_radius_m: f64,
}

/// The smallest share of the view's smaller dimension the disc's diameter spans in the
/// default camera (1/10: 80 px of an 800 px high view; seen edge-on, the disc is a line that
/// long).
pub const MIN_DISC_FRACTION: f64 = 0.1;

/// The framed sphere fills the field of view's cone less this margin (10 %).
const FRAMING_MARGIN: f64 = 1.1;

impl Camera {
    /// Field of view across the view's smaller dimension [rad].
    pub const FOV_RAD: f64 = 0.75;

    /// A camera that frames the sphere of `radius_m` round `target_m`, from the default
    /// direction.
    pub fn framing(radius_m: f64, target_m: DVec3) -> Self {
        let radius_m = radius_m.max(f64::MIN_POSITIVE);
        Self {
            yaw_rad: -0.9,
            pitch_rad: 0.35,
            distance_m: FRAMING_MARGIN * radius_m / (0.5 * Self::FOV_RAD).sin(),
            target_m,
            framed_radius_m: radius_m,
        }
    }

    /// The default view of a scene (the app's "reset camera" too).
    ///
    /// It frames the whole apparatus — post, arm, shaft, bearings, disc and markers, at any
    /// φ and any support angle, so that the view does not breathe as the disc swings —
    /// whenever the disc's diameter then still spans [`MIN_DISC_FRACTION`] of the view.
    /// Where it would not (a 1 µm disc, a disc 1000 m out on the shaft: the apparatus
    /// reaching more than 6.4 r from its centre), "framed" means the disc's neighbourhood: the
    /// largest sphere in which the disc keeps that size ([`largest_framed_radius_m`], 6.4 r),
    /// round P where the disc's swing fits in it (the view then stays put as the disc swings),
    /// else round the disc's centre C (followed). Parts outside it (the post, 1000 m away)
    /// are then out of view.
    ///
    /// The margin and the near plane: the framed sphere fills the field of view's cone less
    /// 10 %, and the near plane sits just in front of it, so depth precision follows the
    /// framed region (no z-fighting at either end of the ranges).
    pub fn for_scene(p: &crate::physics::Params, pose: &ScenePose) -> Self {
        let dims = Dimensions::new(p);
        let (centre, radius_m) = dims.apparatus_sphere(p);
        let max_radius_m = largest_framed_radius_m(p.r_m());
        if radius_m <= max_radius_m {
            return Self::framing(radius_m, centre);
        }
        let target = if dims.disc_reach_m(p) <= max_radius_m {
            pose.pivot_world
        } else {
            pose.centre_world
        };
        Self::framing(max_radius_m, target)
    }

    /// The eye position [m, world].
    pub fn eye_m(&self) -> DVec3 {
        let (sy, cy) = self.yaw_rad.sin_cos();
        let (sp, cp) = self.pitch_rad.sin_cos();
        self.target_m + self.distance_m * DVec3::new(cp * cy, cp * sy, sp)
    }

    /// Clip from coordinates relative to the target (world axes, origin at `target_m`):
    /// what the GPU gets, in f32 without losing a 1 µm disc 1000 m from the origin.
    pub fn clip_from_target(&self, aspect: f64) -> Mat4 {
        let view = DMat4::look_at_rh(self.eye_m() - self.target_m, DVec3::ZERO, DVec3::Z);
        (self.clip_from_view(aspect) * view).as_mat4()
    }

    /// Clip from world, for an aspect ratio width / height (f64: for tests and picking).
    pub fn clip_from_world(&self, aspect: f64) -> DMat4 {
        let view = DMat4::look_at_rh(self.eye_m(), self.target_m, DVec3::Z);
        self.clip_from_view(aspect) * view
    }

    /// The perspective: the field of view on the smaller dimension; the near plane just in
    /// front of the framed sphere (or at 1 % of the distance when the eye is inside it), the
    /// far plane at 100 distances (the ground plate and grid beyond the framed region).
    fn clip_from_view(&self, aspect: f64) -> DMat4 {
        let aspect = aspect.max(1e-3);
        let half = 0.5 * Self::FOV_RAD;
        let fov_y = if aspect >= 1.0 {
            Self::FOV_RAD
        } else {
            2.0 * (half.tan() / aspect).atan()
        };
        let near_m = (self.distance_m - 1.5 * self.framed_radius_m).max(0.01 * self.distance_m);
        DMat4::perspective_rh(fov_y, aspect, near_m, 100.0 * self.distance_m)
    }
}

/// The radius of the largest sphere a default camera may frame so that a disc of radius
/// `r_m` anywhere in it still covers [`MIN_DISC_FRACTION`] of the view: at the framing
/// distance d = 1.1 R / sin(½ fov), the disc is at most d + R away, where its diameter
/// covers r / ((d + R) tan(½ fov)) of the view.
pub fn largest_framed_radius_m(r_m: f64) -> f64 {
    let half = 0.5 * Camera::FOV_RAD;
    r_m / (MIN_DISC_FRACTION * half.tan() * (FRAMING_MARGIN / half.sin() + 1.0))
}
