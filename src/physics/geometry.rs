//! Geometry of the gyrorotor (physics.md §1): frames, the disc's placement, and
//! `world_from_disc`, the one transform that both the 3D view and the reactions use.
//!
//! Frames: *world* (inertial; z up), *support* (turns about z by φ2; x along the rotor shaft,
//! the shaft is the line (s, a, 0)), *disc* (= Rx(φ) on top of the support frame, origin at
//! P = (x0, a, 0), where the shaft pierces the disc plane), and *body* (origin at the disc
//! centre C, z along the disc normal k: a canonical flat disc for drawing).

use glam::{DAffine3, DMat3, DVec3};

use super::Params;

/// Unit normal of the disc plane in disc coordinates: k = (sin β, 0, cos β).
pub fn disc_normal(p: &Params) -> DVec3 {
    let (s, c) = crate::physics::coefficients::sin_cos_deg(p.beta_deg());
    DVec3::new(s, 0.0, c)
}

/// The disc centre C in disc coordinates (from P): c = (e cos β, 0, −e sin β) [m].
/// It lies in the disc plane (c · k = 0), at distance d = e sin β from the shaft.
pub fn disc_centre(p: &Params) -> DVec3 {
    let (s, c) = crate::physics::coefficients::sin_cos_deg(p.beta_deg());
    DVec3::new(p.e_m() * c, 0.0, -p.e_m() * s)
}

/// Disc coordinates → support coordinates: T(x0, a, 0) · Rx(φ).
pub fn support_from_disc(p: &Params, phi_rad: f64) -> DAffine3 {
    DAffine3::from_translation(DVec3::new(p.x0_m(), p.a_m(), 0.0))
        * DAffine3::from_rotation_x(phi_rad)
}

/// Support coordinates → world coordinates: Rz(φ2), φ2 = ω2 t + φ20.
pub fn world_from_support(phi2_rad: f64) -> DAffine3 {
    DAffine3::from_rotation_z(phi2_rad)
}

/// Disc coordinates → world coordinates: Rz(φ2) · T(x0, a, 0) · Rx(φ) (physics.md §1).
pub fn world_from_disc(p: &Params, phi_rad: f64, phi2_rad: f64) -> DAffine3 {
    world_from_support(phi2_rad) * support_from_disc(p, phi_rad)
}

/// Body coordinates (origin C, z = k, x from C towards P in the disc plane) → disc
/// coordinates. A flat disc of radius r in the body xy-plane is the physical disc.
pub fn disc_from_body(p: &Params) -> DAffine3 {
    let k = disc_normal(p);
    let (s, c) = crate::physics::coefficients::sin_cos_deg(p.beta_deg());
    // In-plane unit vector from C towards P (−c/|c|), defined for e = 0 too.
    let x = DVec3::new(-c, 0.0, s);
    let y = k.cross(x);
    DAffine3::from_mat3_translation(DMat3::from_cols(x, y, k), disc_centre(p))
}

/// Position of the centre of mass C in support coordinates [m]:
/// (x0 + e cos β, a + d sin φ, −d cos φ), d = e sin β.
pub fn centre_in_support(p: &Params, phi_rad: f64) -> DVec3 {
    support_from_disc(p, phi_rad).transform_point3(disc_centre(p))
}

/// Position of C in world coordinates [m].
pub fn centre_in_world(p: &Params, phi_rad: f64, phi2_rad: f64) -> DVec3 {
    world_from_disc(p, phi_rad, phi2_rad).transform_point3(disc_centre(p))
}

/// Inertia tensor about C in disc coordinates [kg m²]: (m r²/4)(1 + k kᵀ)
/// (axial m r²/2, diametral m r²/4).
pub fn inertia_about_centre_disc(p: &Params) -> DMat3 {
    let k = disc_normal(p);
    let ir = p.m_kg() * p.r_m() * p.r_m() / 4.0;
    (DMat3::IDENTITY + outer(k, k)) * ir
}

/// Moment of inertia about the shaft I11 = (m r²/4) D [kg m²] (physics.md §2).
pub fn inertia_about_shaft(p: &Params) -> f64 {
    let (s, _) = crate::physics::coefficients::sin_cos_deg(p.beta_deg());
    let q = 2.0 * p.e_m() / p.r_m();
    let d = q * q * s * s + 1.0 + s * s;
    p.m_kg() * p.r_m() * p.r_m() / 4.0 * d
}

fn outer(a: DVec3, b: DVec3) -> DMat3 {
    DMat3::from_cols(a * b.x, a * b.y, a * b.z)
}
