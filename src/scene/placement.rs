//! Where every part of the scene is, for a parameter set and a state: built from the same
//! `physics::geometry::world_from_disc` that the bearing reactions use.

use glam::{DAffine3, DMat3, DVec3, Mat4};

use super::dimensions::{Dimensions, arrow_length_sizes};
use crate::physics::geometry::{
    centre_in_world, disc_from_body, world_from_disc, world_from_support,
};
use crate::physics::{Params, Reactions, State, bearing_reactions};

/// One placed part: which mesh, and its world-from-mesh transform.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placed {
    /// The part.
    pub part: Part,
    /// World from mesh coordinates [m].
    pub world_from_mesh: DAffine3,
}

/// The parts of the scene.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Part {
    /// The vertical support post (unit cylinder along z, scaled).
    Post,
    /// The horizontal arm from the axis to the shaft (unit cylinder, scaled along y).
    Arm,
    /// The rotor shaft (unit cylinder along x).
    Shaft,
    /// A bearing on the shaft.
    Bearing,
    /// The disc (in its body frame: plane z = 0, radius r).
    Disc,
    /// The centre of mass C (unit sphere, scaled).
    Centre,
    /// The rim marker (unit sphere, scaled).
    RimMarker,
    /// The bearing reaction arrow (unit arrow along z, scaled to the force).
    Reaction,
}

/// The whole scene at one instant.
#[derive(Clone, Debug, PartialEq)]
pub struct ScenePose {
    /// Every placed part.
    pub parts: Vec<Placed>,
    /// The centre of mass C in world coordinates [m].
    pub centre_world: DVec3,
    /// P, where the shaft pierces the disc plane, in world coordinates [m].
    pub pivot_world: DVec3,
    /// Height of the ground plane [m].
    pub ground_z_m: f64,
    /// The support's scale (see [`Dimensions::size_m`]) [m].
    pub extent_m: f64,
    /// The bearing reaction's magnitude [N].
    pub reaction_n: f64,
    /// The disc's weight m g [N] (the reaction arrow's unit).
    pub weight_n: f64,
}

/// A map from the unit z axis to `direction` (any unit vector), as a rotation.
fn rotation_from_z(direction: DVec3) -> DMat3 {
    let d = direction.normalize_or_zero();
    if d == DVec3::ZERO {
        return DMat3::IDENTITY;
    }
    let helper = if d.z.abs() < 0.9 { DVec3::Z } else { DVec3::X };
    let x = helper.cross(d).normalize();
    let y = d.cross(x);
    DMat3::from_cols(x, y, d)
}

/// A part stretched from `from` to `to` (mesh along +z from 0 to 1) with cross-section radius
/// scale `radius`.
fn stretched(part: Part, from: DVec3, to: DVec3, radius: f64) -> Placed {
    let axis = to - from;
    let rot = rotation_from_z(axis);
    let scale = DMat3::from_diagonal(DVec3::new(radius, radius, axis.length()));
    Placed {
        part,
        world_from_mesh: DAffine3::from_mat3_translation(rot * scale, from),
    }
}

/// The scene for parameters `p`, state `y` (φ, φ') and support angle `phi2_rad` = ω2 t, the
/// reaction arrow that of the support turning steadily at the parameters' ω2.
pub fn scene_pose(p: &Params, y: State, phi2_rad: f64) -> ScenePose {
    scene_pose_with_reactions(p, y, phi2_rad, &bearing_reactions(p, y))
}

/// [`scene_pose`] with the reaction arrow drawn for `reactions` (support-frame components:
/// e.g. those of a free support or of a programmed speed, `physics::reactions`).
pub fn scene_pose_with_reactions(
    p: &Params,
    y: State,
    phi2_rad: f64,
    reactions: &Reactions,
) -> ScenePose {
    let r = p.r_m();
    let dims = Dimensions::new(p);
    let size = dims.size_m;
    let ground = dims.ground_z_m;
    let support = world_from_support(phi2_rad);
    let at = |v: DVec3| support.transform_point3(v);
    let x0 = p.x0_m();
    let a = p.a_m();
    let (shaft_from_x, shaft_to_x) = dims.shaft_span_m(p);
    let mut parts = vec![
        stretched(
            Part::Post,
            DVec3::new(0.0, 0.0, ground),
            DVec3::new(0.0, 0.0, 0.0),
            dims.post_radius_m,
        ),
        stretched(
            Part::Arm,
            at(DVec3::ZERO),
            at(DVec3::new(0.0, a, 0.0)),
            dims.arm_radius_m,
        ),
        stretched(
            Part::Shaft,
            at(DVec3::new(shaft_from_x, a, 0.0)),
            at(DVec3::new(shaft_to_x, a, 0.0)),
            dims.shaft_radius_m,
        ),
    ];
    for side in [-1.0, 1.0] {
        let c = DVec3::new(x0 + side * dims.bearing_offset_m, a, 0.0);
        let half = DVec3::new(dims.bearing_half_length_m, 0.0, 0.0);
        parts.push(stretched(
            Part::Bearing,
            at(c - half),
            at(c + half),
            dims.bearing_radius_m,
        ));
    }
    let world_from_body = world_from_disc(p, y.phi_rad, phi2_rad) * disc_from_body(p);
    parts.push(Placed {
        part: Part::Disc,
        world_from_mesh: world_from_body,
    });
    let centre = centre_in_world(p, y.phi_rad, phi2_rad);
    let sphere = |part, at: DVec3, radius: f64| Placed {
        part,
        world_from_mesh: DAffine3::from_scale_rotation_translation(
            DVec3::splat(radius),
            glam::DQuat::IDENTITY,
            at,
        ),
    };
    parts.push(sphere(Part::Centre, centre, dims.centre_marker_radius_m));
    let rim = world_from_body.transform_point3(DVec3::new(-r, 0.0, 0.0));
    parts.push(sphere(Part::RimMarker, rim, dims.rim_marker_radius_m));
    // The bearing reaction at P, in world components: m g draws half a size, larger
    // forces a bounded, logarithmic length (`arrow_length_sizes`).
    let reactions = reactions.to_world(phi2_rad);
    let force = reactions.force_n;
    let weight_n = p.m_kg() * p.g_m_per_s2();
    let force_over_weight = force.length() / weight_n.max(f64::MIN_POSITIVE);
    let p_world = at(DVec3::new(x0, a, 0.0));
    if force.length() > 0.0 {
        parts.push(stretched(
            Part::Reaction,
            p_world,
            p_world + force.normalize() * arrow_length_sizes(force_over_weight) * size,
            dims.arrow_section_m,
        ));
    }
    ScenePose {
        parts,
        centre_world: centre,
        pivot_world: p_world,
        ground_z_m: ground,
        extent_m: size,
        reaction_n: force.length(),
        weight_n,
    }
}

/// The transform as an f32 matrix for the GPU.
pub fn to_gpu(t: &DAffine3) -> Mat4 {
    glam::DMat4::from(*t).as_mat4()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::geometry::disc_normal;
    use crate::physics::{ParamField, Preset};
    use crate::scene::dimensions::MAX_ARROW_LENGTH_SIZES;

    #[test]
    fn the_disc_is_where_the_physics_puts_it() {
        let p = Preset::TiltedEight.params();
        for (phi, phi2) in [(0.0, 0.0), (0.7, 1.3), (-2.0, 4.0)] {
            let pose = scene_pose(&p, State::new(phi, 0.0), phi2);
            let disc = pose.parts.iter().find(|x| x.part == Part::Disc).unwrap();
            let centre = disc.world_from_mesh.transform_point3(DVec3::ZERO);
            assert!((centre - centre_in_world(&p, phi, phi2)).length() < 1e-12);
            // The body z axis is the disc normal k in the world.
            let normal = disc.world_from_mesh.transform_vector3(DVec3::Z);
            let expected = world_from_disc(&p, phi, phi2).transform_vector3(disc_normal(&p));
            assert!((normal - expected).length() < 1e-12);
            // The C marker sits on C.
            let c = pose.parts.iter().find(|x| x.part == Part::Centre).unwrap();
            assert!((c.world_from_mesh.translation - pose.centre_world).length() < 1e-12);
        }
    }

    #[test]
    fn the_support_turns_the_shaft_about_the_vertical_axis() {
        let p = Preset::OneSidedSeparatrix.params();
        let shaft_dir = |phi2: f64| {
            let pose = scene_pose(&p, State::new(0.3, 0.0), phi2);
            let s = pose.parts.iter().find(|x| x.part == Part::Shaft).unwrap();
            s.world_from_mesh.transform_vector3(DVec3::Z).normalize()
        };
        let d0 = shaft_dir(0.0);
        let d1 = shaft_dir(1.0);
        assert!((d0 - DVec3::X).length() < 1e-12, "shaft along x at φ2 = 0");
        assert!((d1.truncate().to_angle() - 1.0).abs() < 1e-12);
        assert!(d1.z.abs() < 1e-12, "the shaft stays horizontal");
    }

    #[test]
    fn reaction_arrow_points_along_the_force() {
        let p = Preset::FigureEight.params();
        let y = State::new(0.5, 3.0);
        let pose = scene_pose(&p, y, 0.2);
        let arrow = pose
            .parts
            .iter()
            .find(|x| x.part == Part::Reaction)
            .unwrap();
        let dir = arrow
            .world_from_mesh
            .transform_vector3(DVec3::Z)
            .normalize();
        let f = bearing_reactions(&p, y).to_world(0.2).force_n.normalize();
        assert!((dir - f).length() < 1e-12);
        assert!(pose.reaction_n > 0.0);
        let m = to_gpu(&arrow.world_from_mesh);
        assert!(m.is_finite());
    }

    /// Length of the drawn reaction arrow [m].
    fn drawn_arrow_m(pose: &ScenePose) -> f64 {
        let arrow = pose
            .parts
            .iter()
            .find(|x| x.part == Part::Reaction)
            .unwrap();
        arrow.world_from_mesh.transform_vector3(DVec3::Z).length()
    }

    #[test]
    fn the_reaction_arrow_stays_short_at_high_rates() {
        // ω2 = 80 rad/s: the force is over 10 m g. The arrow was 0.25 size per m g, capped
        // at 3 sizes, and crossed the whole view.
        let p = Preset::FigureEight
            .params()
            .with(ParamField::Omega2, 80.0)
            .unwrap();
        let pose = scene_pose(&p, State::new(0.784, 0.0), 0.0);
        let q = pose.reaction_n / pose.weight_n;
        assert!(q > 10.0, "{q}");
        let length_m = drawn_arrow_m(&pose);
        assert!(
            length_m <= MAX_ARROW_LENGTH_SIZES * pose.extent_m,
            "{length_m}"
        );
        // Inside the view: less than the framed radius of the default camera.
        let camera = crate::scene::camera::Camera::for_scene(&p, &pose);
        assert!(length_m < camera.framed_radius_m, "{length_m}");
        eprintln!(
            "ω2 = 80 rad/s: |F| = {:.1} N = {q:.2} m g, arrow {length_m:.4} m ({:.3} sizes; \
             the view frames {:.4} m round its target)",
            pose.reaction_n,
            length_m / pose.extent_m,
            camera.framed_radius_m
        );
        assert!((length_m - arrow_length_sizes(q) * pose.extent_m).abs() < 1e-12);
        // At the extreme rate, too.
        for omega2 in [1.0e4, -1.0e4] {
            let p = p.with(ParamField::Omega2, omega2).unwrap();
            let pose = scene_pose(&p, State::new(1.0, 300.0), 0.3);
            assert!(drawn_arrow_m(&pose) < MAX_ARROW_LENGTH_SIZES * pose.extent_m);
        }
    }

    #[test]
    fn the_shaft_reaches_the_arm_however_far_out_the_disc_is() {
        let p = Preset::FigureEight
            .params()
            .with(ParamField::X0, 1000.0)
            .unwrap();
        let pose = scene_pose(&p, State::new(0.0, 0.0), 0.0);
        let shaft = pose.parts.iter().find(|x| x.part == Part::Shaft).unwrap();
        let from = shaft.world_from_mesh.transform_point3(DVec3::ZERO);
        let to = shaft.world_from_mesh.transform_point3(DVec3::Z);
        assert!(from.x <= 0.0 && to.x >= 1000.0, "from {from} to {to}");
    }
}
