//! Bearing reactions, the paper's "kinetic pressures" (physics.md §6).

use glam::{DMat3, DVec3};

use super::free_support::{FreeState, FreeSupport};
use super::geometry::{
    centre_in_support, disc_centre, inertia_about_centre_disc, support_from_disc,
    world_from_support,
};
use super::{Coefficients, DrivenCoefficients, Params, State};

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
    bearing_reactions_with_support_rate(p, y, ddphi, p.omega2_rad_per_s(), 0.0)
}

/// The closed form of physics.md §6 with a varying support rate: the support turning at
/// `omega2_rad_per_s` (the parameters' ω2 is not used) and speeding up at
/// `domega2_rad_per_s2` = ω2' = φ2'' [rad/s²], for a given φ'' [rad/s²]. At ω2' = 0 it is
/// [`bearing_reactions_with_acceleration`] at that ω2, bit for bit.
///
/// ω2' adds, to §6 with Ω = ω2 z and Ω' = ω2' z (derived as §6 is, from F = m a_C + m g z and
/// M_P = dH_C/dt + ρ × F): the Euler acceleration Ω' × r_C of C,
///
/// ```text
/// F_x += −m ω2' (a + d s),   F_y += m ω2' (x0 + c),
/// ```
///
/// and, in dH_C/dt, I_C Ω': kw' gains cos β co ω2' (kw = k·ω with ω = (φ', 0, ω2)) and M_z
/// gains m Ir ω2'. M_y and M_z take the ρ × F of the new F as §6 writes them. M_x = 0 holds
/// where φ'' obeys the motion under this ω2(t): I11 φ'' + J12 ω2' = ½ Jzz' ω2² − m g d s
/// (§9's equation, §7's first row). τ_drive = M_z + x0 F_y − a F_x is the torque that makes
/// the support follow ω2(t); for a free support (no drive torque) it is −J2 φ2''.
pub fn bearing_reactions_with_support_rate(
    p: &Params,
    y: State,
    ddphi: f64,
    omega2_rad_per_s: f64,
    domega2_rad_per_s2: f64,
) -> Reactions {
    // x + dx, exactly x where dx is 0 (so ω2' = 0 keeps every bit, the sign of a zero too).
    let plus = |x: f64, dx: f64| if dx == 0.0 { x } else { x + dx };
    let m = p.m_kg();
    let w2 = omega2_rad_per_s;
    let dw2 = domega2_rad_per_s2;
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
    let dkw = plus(sin_b * ddphi - cos_b * s * dphi * w2, cos_b * co * dw2);

    let fx = plus(
        -m * (2.0 * w2 * d * dphi * co + w2 * w2 * (x0 + c)),
        -m * dw2 * (a + d * s),
    );
    let fy = plus(
        m * (d * (ddphi * co - dphi * dphi * s) - w2 * w2 * (a + d * s)),
        m * dw2 * (x0 + c),
    );
    let fz = m * (d * (ddphi * s + dphi * dphi * co) + g);
    let my = m * ir * (w2 * (dphi + kw * sin_b) - cos_b * (dkw * s + kw * dphi * co))
        - d * co * fx
        - c * fz;
    let mz = plus(m * ir * cos_b * (dkw * co - kw * dphi * s), m * ir * dw2) + c * fy - d * s * fx;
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

/// The bearing reactions of a free support (physics.md §7) at state `y`: the closed form at
/// ω2 = φ2' and ω2' = φ2'', with φ1'' and φ2'' from §7's equations of motion.
pub fn free_bearing_reactions(support: &FreeSupport, y: &FreeState) -> Reactions {
    let (ddphi1, ddphi2) = support.accelerations(y);
    bearing_reactions_with_support_rate(
        support.params(),
        State::new(y.phi1_rad, y.dphi1_rad_per_s),
        ddphi1,
        y.dphi2_rad_per_s,
        ddphi2,
    )
}

/// The bearing reactions under a programmed support speed (physics.md §9) at time `t_s` of
/// the programme and state `y`: the closed form at ω2(t) and ω2'(t), with φ'' from §9's
/// equation of motion. `p` are the parameters `driven` was made from. For the constant
/// programme this is [`bearing_reactions`].
pub fn driven_bearing_reactions(
    p: &Params,
    driven: &DrivenCoefficients,
    t_s: f64,
    y: State,
) -> Reactions {
    if driven.drive().is_constant() {
        return bearing_reactions(p, y);
    }
    bearing_reactions_with_support_rate(
        p,
        y,
        driven.acceleration_at(t_s, y.phi_rad),
        driven.omega2_at(t_s),
        driven.domega2_at(t_s),
    )
}

/// The bearing reactions from first principles, for any φ'': F = m a_C + m g z and
/// M_P = dH_C/dt + ρ × F, with a_C and H_C built from `support_from_disc` and the inertia
/// tensor (no component formulas). Its M_x is I11 (φ'' − φ''_EOM): zero exactly when φ''
/// obeys the equation of motion. Used to check the closed form and the equation of motion.
pub fn reactions_newton_euler(p: &Params, y: State, ddphi: f64) -> Reactions {
    reactions_newton_euler_with_support_rate(p, y, ddphi, p.omega2_rad_per_s(), 0.0)
}

/// [`reactions_newton_euler`] for a support turning at `omega2_rad_per_s` and speeding up at
/// `domega2_rad_per_s2` [rad/s²]: a_C gains Ω' × r_C, dH_C/dt gains I Ω'. Its M_x is then
/// I11 φ'' + J12 ω2' − (½ Jzz' ω2² − m g d sin φ): zero where φ'' obeys that motion.
pub fn reactions_newton_euler_with_support_rate(
    p: &Params,
    y: State,
    ddphi: f64,
    omega2_rad_per_s: f64,
    domega2_rad_per_s2: f64,
) -> Reactions {
    let m = p.m_kg();
    let w2 = omega2_rad_per_s;
    let omega_support = DVec3::new(0.0, 0.0, w2); // Ω = ω2 z
    let domega_support = DVec3::new(0.0, 0.0, domega2_rad_per_s2); // Ω' = ω2' z
    let x_axis = DVec3::X;
    let dphi = y.dphi_rad_per_s;

    // Centre of mass: position, and velocity and acceleration relative to the support.
    let support_from_disc = support_from_disc(p, y.phi_rad);
    let rho = support_from_disc.transform_vector3(disc_centre(p)); // P → C
    let r_c = centre_in_support(p, y.phi_rad);
    let v_rel = dphi * x_axis.cross(rho);
    let a_rel = ddphi * x_axis.cross(rho) + dphi * x_axis.cross(v_rel);
    // Inertial acceleration in support components.
    let a_c = a_rel
        + 2.0 * omega_support.cross(v_rel)
        + omega_support.cross(omega_support.cross(r_c))
        + domega_support.cross(r_c);

    // Angular momentum about C: H = I ω, ω = Ω + φ' x.
    let rot = DMat3::from_rotation_x(y.phi_rad);
    let inertia = rot * inertia_about_centre_disc(p) * rot.transpose();
    let omega = omega_support + dphi * x_axis;
    let h = inertia * omega;
    // d/dt in the support frame: İ = [φ' x]× I − I [φ' x]×, ω̇ = φ'' x + Ω'.
    let skew = skew(dphi * x_axis);
    let inertia_dot = skew * inertia - inertia * skew;
    let h_dot_rel = inertia_dot * omega + inertia * (ddphi * x_axis + domega_support);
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
