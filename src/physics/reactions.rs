//! Bearing reactions, the paper's "kinetic pressures" (physics.md §6).

use glam::{DMat3, DVec3};

use super::geometry::{
    centre_in_support, disc_centre, inertia_about_centre_disc, support_from_disc,
    world_from_support,
};
use super::{Coefficients, Params, State};

/// Resultant of the bearing forces on the rotor, reduced to P, in support-frame components.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reactions {
    /// Force F exerted by the bearings on the rotor [N].
    pub force_n: DVec3,
    /// Moment M about P [N m]; M_x = 0 (the shaft turns freely).
    pub moment_n_m: DVec3,
    /// Dynamic ("kinetic") part of the force, F − m g z [N].
    pub force_kinetic_n: DVec3,
    /// Dynamic part of the moment, M − m g (d sin φ, −e cos β, 0) [N m].
    pub moment_kinetic_n_m: DVec3,
    /// Torque about the vertical axis that keeps ω2 constant [N m].
    pub tau_drive_n_m: f64,
}

impl Reactions {
    /// The same vectors in inertial (world) components, the support having turned by φ2.
    pub fn to_world(&self, phi2_rad: f64) -> Self {
        let r = world_from_support(phi2_rad);
        let rot = |v: DVec3| r.transform_vector3(v);
        Self {
            force_n: rot(self.force_n),
            moment_n_m: rot(self.moment_n_m),
            force_kinetic_n: rot(self.force_kinetic_n),
            moment_kinetic_n_m: rot(self.moment_kinetic_n_m),
            tau_drive_n_m: self.tau_drive_n_m,
        }
    }
}

/// The bearing reactions at state (φ, φ'), with φ'' from the equation of motion, by the closed
/// form of physics.md §6.
pub fn bearing_reactions(p: &Params, y: State) -> Reactions {
    let coefficients = Coefficients::from_params(p);
    let ddphi = coefficients.acceleration(y.phi_rad);
    bearing_reactions_with_acceleration(p, y, ddphi)
}

/// The closed form of physics.md §6 for a given φ'' [rad/s²] (with φ'' from the equation of
/// motion, this is [`bearing_reactions`]).
pub fn bearing_reactions_with_acceleration(p: &Params, y: State, ddphi: f64) -> Reactions {
    let m = p.m_kg();
    let w2 = p.omega2_rad_per_s();
    let g = p.g_m_per_s2();
    let (sin_b, cos_b) = crate::physics::coefficients::sin_cos_deg(p.beta_deg());
    let (s, co) = y.phi_rad.sin_cos();
    let dphi = y.dphi_rad_per_s;
    let d = p.e_m() * sin_b;
    let c = p.e_m() * cos_b;
    let ir = p.r_m() * p.r_m() / 4.0;
    let x0 = p.x0_m();
    let a = p.a_m();

    let kw = sin_b * dphi + cos_b * co * w2;
    let dkw = sin_b * ddphi - cos_b * s * dphi * w2;

    let fx = -m * (2.0 * w2 * d * dphi * co + w2 * w2 * (x0 + c));
    let fy = m * (d * (ddphi * co - dphi * dphi * s) - w2 * w2 * (a + d * s));
    let fz = m * (d * (ddphi * s + dphi * dphi * co) + g);
    let my = m * ir * (w2 * (dphi + kw * sin_b) - cos_b * (dkw * s + kw * dphi * co))
        - d * co * fx
        - c * fz;
    let mz = m * ir * cos_b * (dkw * co - kw * dphi * s) + c * fy - d * s * fx;
    let force = DVec3::new(fx, fy, fz);
    let moment = DVec3::new(0.0, my, mz);
    let weight = DVec3::new(0.0, 0.0, m * g);
    Reactions {
        force_n: force,
        moment_n_m: moment,
        force_kinetic_n: force - weight,
        moment_kinetic_n_m: moment - m * g * DVec3::new(d * s, -c, 0.0),
        tau_drive_n_m: mz + x0 * fy - a * fx,
    }
}

/// The bearing reactions from first principles, for any φ'': F = m a_C + m g z and
/// M_P = dH_C/dt + ρ × F, with a_C and H_C built from `support_from_disc` and the inertia
/// tensor (no component formulas). Its M_x is I11 (φ'' − φ''_EOM): zero exactly when φ''
/// obeys the equation of motion. Used to check the closed form and the equation of motion.
pub fn reactions_newton_euler(p: &Params, y: State, ddphi: f64) -> Reactions {
    let m = p.m_kg();
    let w2 = p.omega2_rad_per_s();
    let omega_support = DVec3::new(0.0, 0.0, w2); // Ω = ω2 z
    let x_axis = DVec3::X;
    let dphi = y.dphi_rad_per_s;

    // Centre of mass: position, and velocity and acceleration relative to the support.
    let support_from_disc = support_from_disc(p, y.phi_rad);
    let rho = support_from_disc.transform_vector3(disc_centre(p)); // P → C
    let r_c = centre_in_support(p, y.phi_rad);
    let v_rel = dphi * x_axis.cross(rho);
    let a_rel = ddphi * x_axis.cross(rho) + dphi * x_axis.cross(v_rel);
    // Inertial acceleration in support components (Ω constant).
    let a_c =
        a_rel + 2.0 * omega_support.cross(v_rel) + omega_support.cross(omega_support.cross(r_c));

    // Angular momentum about C: H = I ω, ω = Ω + φ' x.
    let rot = DMat3::from_rotation_x(y.phi_rad);
    let inertia = rot * inertia_about_centre_disc(p) * rot.transpose();
    let omega = omega_support + dphi * x_axis;
    let h = inertia * omega;
    // d/dt in the support frame: İ = [φ' x]× I − I [φ' x]×, ω̇ = φ'' x.
    let skew = skew(dphi * x_axis);
    let inertia_dot = skew * inertia - inertia * skew;
    let h_dot_rel = inertia_dot * omega + inertia * (ddphi * x_axis);
    let h_dot = h_dot_rel + omega_support.cross(h);

    let weight = DVec3::new(0.0, 0.0, m * p.g_m_per_s2());
    let force = m * a_c + weight;
    let moment = h_dot + rho.cross(force);
    let p_point = DVec3::new(p.x0_m(), p.a_m(), 0.0);
    Reactions {
        force_n: force,
        moment_n_m: moment,
        force_kinetic_n: force - weight,
        moment_kinetic_n_m: moment - rho.cross(weight),
        tau_drive_n_m: moment.z + p_point.cross(force).z,
    }
}

fn skew(v: DVec3) -> DMat3 {
    DMat3::from_cols(
        DVec3::new(0.0, v.z, -v.y),
        DVec3::new(-v.z, 0.0, v.x),
        DVec3::new(v.y, -v.x, 0.0),
    )
}
