//! Bearing reactions with a varying support rate (the free support's φ2'', a programmed
//! ω2'(t)): `bearing_reactions_with_support_rate` against m a_C and dL/dt taken by finite
//! differences of the geometry along prescribed motions, against Newton–Euler, the free
//! support's own torque balance, and, at ω2' = 0, the constant-rate closed form bit for bit.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use glam::{DMat3, DVec3};
use gyrorotor::physics::free_support::{FreeState, FreeSupport};
use gyrorotor::physics::geometry::{
    centre_in_world, disc_centre, inertia_about_centre_disc, support_from_disc, world_from_disc,
    world_from_support,
};
use gyrorotor::physics::reactions::{
    Reactions, bearing_reactions_with_acceleration, bearing_reactions_with_support_rate,
    driven_bearing_reactions, free_bearing_reactions, reactions_newton_euler_with_support_rate,
};
use gyrorotor::physics::{
    Coefficients, Drive, DrivenCoefficients, ParamValues, Params, Preset, State, bearing_reactions,
};

/// Parameter sets with every term alive: offsets a and x0, skewed discs, gravity.
fn param_sets() -> Vec<Params> {
    let base = Preset::TiltedEight.params().values();
    [
        ParamValues {
            a_m: 0.03,
            x0_m: 0.05,
            ..base
        },
        ParamValues {
            e_m: 0.01,
            beta_deg: 20.0,
            a_m: -0.02,
            x0_m: -0.1,
            omega2_rad_per_s: -12.0,
            m_kg: 2.5,
            ..base
        },
        ParamValues {
            beta_deg: 90.0,
            g_m_per_s2: 0.0,
            ..base
        },
        ParamValues {
            e_m: 0.0,
            beta_deg: 0.0,
            ..base
        },
    ]
    .into_iter()
    .map(|v| Params::new(v).unwrap())
    .collect()
}

/// A smooth prescribed motion (not a solution of anything): φ(t), φ2(t) and their first two
/// derivatives.
#[derive(Clone, Copy)]
struct Motion {
    phi: [f64; 4],  // φ0, φ'0, φ''0 / 2 coefficient, sine amplitude
    phi2: [f64; 4], // the same for φ2
}

impl Motion {
    fn eval(c: [f64; 4], nu: f64, t: f64) -> (f64, f64, f64) {
        let (s, co) = (nu * t).sin_cos();
        (
            c[0] + c[1] * t + c[2] * t * t + c[3] * s,
            c[1] + 2.0 * c[2] * t + c[3] * nu * co,
            2.0 * c[2] - c[3] * nu * nu * s,
        )
    }
    fn phi(&self, t: f64) -> (f64, f64, f64) {
        Self::eval(self.phi, 7.0, t)
    }
    fn phi2(&self, t: f64) -> (f64, f64, f64) {
        Self::eval(self.phi2, 3.0, t)
    }
}

const MOTIONS: [Motion; 3] = [
    Motion {
        phi: [0.3, 5.0, 4.0, 0.4],
        phi2: [0.1, 20.0, 15.0, 0.5],
    },
    Motion {
        phi: [-1.2, -2.0, 30.0, 0.0],
        phi2: [2.0, -35.0, -40.0, 0.2],
    },
    Motion {
        phi: [2.5, 0.0, 0.0, 1.0],
        phi2: [0.0, 8.0, 0.0, 2.0],
    },
];

/// The 4th-order central second difference of f at t with step h.
fn second_difference(f: impl Fn(f64) -> DVec3, t: f64, h: f64) -> DVec3 {
    (-f(t + 2.0 * h) + 16.0 * f(t + h) - 30.0 * f(t) + 16.0 * f(t - h) - f(t - 2.0 * h))
        / (12.0 * h * h)
}

/// The 4th-order central first difference.
fn first_difference(f: impl Fn(f64) -> DVec3, t: f64, h: f64) -> DVec3 {
    (-f(t + 2.0 * h) + 8.0 * f(t + h) - 8.0 * f(t - h) + f(t - 2.0 * h)) / (12.0 * h)
}

fn closed_form_at(p: &Params, m: &Motion, t: f64) -> Reactions {
    let (phi, dphi, ddphi) = m.phi(t);
    let (_, w2, dw2) = m.phi2(t);
    bearing_reactions_with_support_rate(p, State::new(phi, dphi), ddphi, w2, dw2)
}

/// The net force on the disc is m a_C: the bearings' force is m a_C + m g z, a_C from the
/// world position of C (`physics::geometry`) by finite differences along the motion. The
/// constant-rate formula (ω2' left out) misses it by far more than the tolerance.
#[test]
fn the_force_is_m_times_the_centre_s_acceleration_along_any_motion() {
    let mut worst: f64 = 0.0;
    for p in param_sets() {
        for motion in MOTIONS {
            for t in [0.0, 0.13, 0.4] {
                let position = |t: f64| centre_in_world(&p, motion.phi(t).0, motion.phi2(t).0);
                let a_c = second_difference(position, t, 2e-4);
                let expected = p.m_kg() * (a_c + DVec3::new(0.0, 0.0, p.g_m_per_s2()));
                let phi2 = motion.phi2(t).0;
                let got = closed_form_at(&p, &motion, t).to_world(phi2).force_n;
                let scale = expected.length().max(p.m_kg());
                worst = worst.max((got - expected).length() / scale);
                assert!(
                    (got - expected).length() <= 1e-7 * scale,
                    "{p:?} t = {t}: {got:?} against {expected:?}"
                );
                // Without ω2' (same ω2 and φ''): off where the support speeds up and C is off
                // the axis.
                let (phi, dphi, ddphi) = motion.phi(t);
                let (_, w2, dw2) = motion.phi2(t);
                let without =
                    bearing_reactions_with_support_rate(&p, State::new(phi, dphi), ddphi, w2, 0.0)
                        .to_world(phi2)
                        .force_n;
                let euler =
                    p.m_kg() * dw2.abs() * DVec3::new(p.x0_m() + p.e_m(), p.a_m(), 0.0).length();
                if euler > 1e-3 * scale {
                    assert!((without - expected).length() > 1e3 * 1e-7 * scale);
                }
            }
        }
    }
    println!("worst |F − m (a_C + g z)| / scale: {worst:.1e}");
}

/// The angular momentum about the fixed origin O, L = m r_C × v_C + I_C ω, from the geometry
/// (v_C = Rz(φ2) (φ2' z × r_C + φ' x × ρ), ω = Rz(φ2) (φ' x + φ2' z)) [kg m²/s].
fn angular_momentum(p: &Params, phi: (f64, f64), phi2: (f64, f64)) -> DVec3 {
    let (phi, dphi) = phi;
    let (phi2, dphi2) = phi2;
    let support = world_from_support(phi2);
    let rho = support_from_disc(p, phi).transform_vector3(disc_centre(p));
    let r_c = support_from_disc(p, phi).transform_point3(disc_centre(p));
    let v_c = support.transform_vector3(dphi2 * DVec3::Z.cross(r_c) + dphi * DVec3::X.cross(rho));
    let omega = support.transform_vector3(DVec3::new(dphi, 0.0, dphi2));
    let rot: DMat3 = world_from_disc(p, phi, phi2).matrix3;
    let inertia = rot * inertia_about_centre_disc(p) * rot.transpose();
    p.m_kg() * centre_in_world(p, phi, phi2).cross(v_c) + inertia * omega
}

/// The bearings' moment about P is dL_O/dt − (gravity's moment about O) − r_P × F, dL_O/dt by
/// finite differences. Its y and z components (support frame) are the closed form's (its M_x
/// is 0 by the equation of motion, which a prescribed motion does not obey).
#[test]
fn the_moment_is_the_rate_of_the_angular_momentum_along_any_motion() {
    let mut worst: f64 = 0.0;
    for p in param_sets() {
        for motion in MOTIONS {
            for t in [0.0, 0.13, 0.4] {
                let l = |t: f64| {
                    let (a, b, _) = motion.phi(t);
                    let (c, d, _) = motion.phi2(t);
                    angular_momentum(&p, (a, b), (c, d))
                };
                let dl = first_difference(l, t, 2e-4);
                let (phi, _, _) = motion.phi(t);
                let (phi2, _, _) = motion.phi2(t);
                let r_c = centre_in_world(&p, phi, phi2);
                let gravity_moment = r_c.cross(DVec3::new(0.0, 0.0, -p.m_kg() * p.g_m_per_s2()));
                let closed = closed_form_at(&p, &motion, t);
                let world = closed.to_world(phi2);
                let r_p =
                    world_from_support(phi2).transform_point3(DVec3::new(p.x0_m(), p.a_m(), 0.0));
                let about_p = dl - gravity_moment - r_p.cross(world.force_n);
                let in_support = world_from_support(phi2)
                    .inverse()
                    .transform_vector3(about_p);
                let scale = in_support.length().max(p.m_kg() * 1e-2);
                for k in [1, 2] {
                    worst = worst.max((in_support[k] - closed.moment_n_m[k]).abs() / scale);
                    assert!(
                        (in_support[k] - closed.moment_n_m[k]).abs() <= 1e-7 * scale,
                        "{p:?} t = {t}, component {k}: {in_support:?} against {:?}",
                        closed.moment_n_m
                    );
                }
                // τ_drive is the moment about the vertical axis through O.
                assert!((closed.tau_drive_n_m - (dl - gravity_moment).z).abs() <= 1e-7 * scale);
            }
        }
    }
    println!("worst |M − dL/dt …| / scale (y, z): {worst:.1e}");
}

/// The closed form equals Newton–Euler from first principles at any ω2' (force, M_y, M_z,
/// τ_drive); M_x of Newton–Euler is zero where φ'' obeys §9's motion for this ω2(t).
#[test]
fn closed_form_equals_newton_euler_with_a_support_acceleration() {
    for p in param_sets() {
        let driven = DrivenCoefficients::new(
            &p,
            Drive::Ramp {
                omega2_end_rad_per_s: 3.0 * p.omega2_rad_per_s() + 5.0,
                duration_s: 2.0,
            },
        )
        .unwrap();
        for t in [0.2, 0.9, 1.7] {
            for y in [
                State::new(0.4, 3.0),
                State::new(-2.0, -11.0),
                State::new(3.1, 0.0),
            ] {
                let (w2, dw2) = (driven.omega2_at(t), driven.domega2_at(t));
                assert!(dw2 != 0.0);
                let ddphi = driven.acceleration_at(t, y.phi_rad);
                let closed = bearing_reactions_with_support_rate(&p, y, ddphi, w2, dw2);
                let ne = reactions_newton_euler_with_support_rate(&p, y, ddphi, w2, dw2);
                let scale = ne.force_n.length().max(p.m_kg());
                assert!((closed.force_n - ne.force_n).length() <= 1e-10 * scale);
                assert!((closed.moment_n_m - ne.moment_n_m).length() <= 1e-10 * scale);
                assert!((closed.tau_drive_n_m - ne.tau_drive_n_m).abs() <= 1e-10 * scale);
                assert!(
                    ne.moment_n_m.x.abs() <= 1e-10 * scale,
                    "M_x = {}",
                    ne.moment_n_m.x
                );
                // The app's driven reaction is this one.
                assert_eq!(driven_bearing_reactions(&p, &driven, t, y), closed);
            }
        }
        // The constant programme: the §6 reactions.
        let constant = DrivenCoefficients::new(&p, Drive::Constant).unwrap();
        let y = State::new(0.7, 2.0);
        assert_eq!(
            driven_bearing_reactions(&p, &constant, 1.0, y),
            bearing_reactions(&p, y)
        );
    }
}

/// A free support has no drive torque: what the bearings exert on the rotor about the
/// vertical axis, τ_drive, is what the support loses, −J2 φ2''; and M_x = 0 (Newton–Euler)
/// at §7's accelerations.
#[test]
fn a_free_support_s_reaction_torque_is_minus_j2_times_its_acceleration() {
    for p in param_sets() {
        for j2 in [1e-3, 0.05, 3.0] {
            let support = FreeSupport::new(p, j2).unwrap();
            for y in [
                FreeState::new(0.4, 0.0, 3.0, p.omega2_rad_per_s()),
                FreeState::new(-2.0, 1.0, -11.0, 25.0),
                FreeState::new(1.2, 0.0, 0.0, -7.0),
            ] {
                let (a1, a2) = support.accelerations(&y);
                let r = free_bearing_reactions(&support, &y);
                let scale = r.force_n.length().max(p.m_kg()) * 0.5;
                assert!(
                    (r.tau_drive_n_m + j2 * a2).abs() <= 1e-10 * scale + 1e-12 * (j2 * a2).abs(),
                    "τ = {} against −J2 φ2'' = {}",
                    r.tau_drive_n_m,
                    -j2 * a2
                );
                let s = State::new(y.phi1_rad, y.dphi1_rad_per_s);
                let ne = reactions_newton_euler_with_support_rate(&p, s, a1, y.dphi2_rad_per_s, a2);
                assert!(
                    ne.moment_n_m.x.abs() <= 1e-10 * scale,
                    "M_x = {}",
                    ne.moment_n_m.x
                );
            }
        }
    }
}

/// The constant-rate closed form as it was before ω2' entered (verbatim), for the bit-for-bit
/// check.
fn old_closed_form(p: &Params, y: State, ddphi: f64) -> Reactions {
    let m = p.m_kg();
    let w2 = p.omega2_rad_per_s();
    let g = p.g_m_per_s2();
    let (sin_b, cos_b) = gyrorotor::physics::coefficients::sin_cos_deg(p.beta_deg());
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

fn bits(r: &Reactions) -> Vec<u64> {
    [
        r.force_n,
        r.moment_n_m,
        r.force_kinetic_n,
        r.moment_kinetic_n_m,
    ]
    .iter()
    .flat_map(|v| v.to_array())
    .chain([r.tau_drive_n_m])
    .map(f64::to_bits)
    .collect()
}

#[test]
fn no_support_acceleration_gives_the_constant_rate_reactions_bit_for_bit() {
    let mut sets = param_sets();
    sets.extend(gyrorotor::physics::Preset::ALL.map(Preset::params));
    sets.push(
        Params::new(ParamValues {
            omega2_rad_per_s: 0.0,
            a_m: 0.0,
            x0_m: 0.0,
            ..Preset::HeavyPendulum.params().values()
        })
        .unwrap(),
    );
    for p in sets {
        let c = Coefficients::from_params(&p);
        for y in [
            State::new(0.0, 0.0),
            State::new(-0.0, 0.0),
            State::new(0.7, -3.0),
            State::new(std::f64::consts::PI, 12.0),
            State::new(-2.3, 0.0),
        ] {
            let ddphi = c.acceleration(y.phi_rad);
            let old = bits(&old_closed_form(&p, y, ddphi));
            let via_rate =
                bearing_reactions_with_support_rate(&p, y, ddphi, p.omega2_rad_per_s(), 0.0);
            assert_eq!(bits(&via_rate), old, "{p:?} {y:?}");
            assert_eq!(
                bits(&bearing_reactions_with_acceleration(&p, y, ddphi)),
                old
            );
            assert_eq!(bits(&bearing_reactions(&p, y)), old);
        }
    }
}
