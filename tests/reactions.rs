//! Bearing reactions and geometry: the closed form of physics.md §6 against Newton–Euler from
//! first principles, the equation of motion as M_x = 0, and the static limit.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use glam::DVec3;
use gyrorotor::physics::geometry::{
    centre_in_support, centre_in_world, inertia_about_shaft, world_from_disc,
};
use gyrorotor::physics::reactions::{bearing_reactions_with_acceleration, reactions_newton_euler};
use gyrorotor::physics::{Coefficients, ParamValues, Params, Preset, State, bearing_reactions};
use proptest::prelude::*;

fn close(a: DVec3, b: DVec3, scale: f64) -> bool {
    (a - b).length() <= 1e-10 * scale
}

fn params_strategy() -> impl Strategy<Value = Params> {
    (
        0.0f64..0.2,
        0.01f64..0.5,
        0.0f64..90.0,
        -0.1f64..0.1,
        -80.0f64..80.0,
        0.0f64..20.0,
        0.1f64..10.0,
        -0.2f64..0.2,
    )
        .prop_map(|(e, r, b, a, w, g, m, x0)| {
            Params::new(ParamValues {
                e_m: e,
                r_m: r,
                beta_deg: b,
                a_m: a,
                omega2_rad_per_s: w,
                g_m_per_s2: g,
                m_kg: m,
                x0_m: x0,
            })
            .unwrap()
        })
}

proptest! {
    #[test]
    fn closed_form_equals_newton_euler(p in params_strategy(), phi in -10.0f64..10.0, dphi in -50.0f64..50.0) {
        let y = State::new(phi, dphi);
        let c = Coefficients::from_params(&p);
        let ddphi = c.acceleration(phi);
        let closed = bearing_reactions(&p, y);
        let first = reactions_newton_euler(&p, y, ddphi);
        let f_scale = p.m_kg() * (p.g_m_per_s2() + p.omega2_rad_per_s().powi(2) * 0.5 + dphi * dphi * 0.2 + 1.0);
        let m_scale = f_scale * 0.5;
        prop_assert!(close(closed.force_n, first.force_n, f_scale), "{:?} vs {:?}", closed.force_n, first.force_n);
        prop_assert!(close(closed.moment_n_m, first.moment_n_m, m_scale), "{:?} vs {:?}", closed.moment_n_m, first.moment_n_m);
        prop_assert!(close(closed.force_kinetic_n, first.force_kinetic_n, f_scale));
        prop_assert!(close(closed.moment_kinetic_n_m, first.moment_kinetic_n_m, m_scale));
        prop_assert!((closed.tau_drive_n_m - first.tau_drive_n_m).abs() <= 1e-10 * m_scale);
        // The equation of motion is M_x = 0: exactly when φ'' obeys it.
        prop_assert!(first.moment_n_m.x.abs() <= 1e-10 * m_scale, "M_x = {}", first.moment_n_m.x);
    }

    #[test]
    fn moment_about_the_shaft_measures_the_equation_of_motion(p in params_strategy(), phi in -4.0f64..4.0, dphi in -20.0f64..20.0, extra in -100.0f64..100.0) {
        // Off the equation of motion by `extra`, Newton–Euler needs the moment I11 · extra.
        let y = State::new(phi, dphi);
        let ddphi = Coefficients::from_params(&p).acceleration(phi) + extra;
        let first = reactions_newton_euler(&p, y, ddphi);
        let expected = inertia_about_shaft(&p) * extra;
        prop_assert!((first.moment_n_m.x - expected).abs() <= 1e-9 * (expected.abs() + p.m_kg() * 1e-2), "{} vs {}", first.moment_n_m.x, expected);
        // and the closed form, given the same φ'', agrees on everything else.
        let closed = bearing_reactions_with_acceleration(&p, y, ddphi);
        prop_assert!(close(closed.force_n, first.force_n, p.m_kg() * (100.0 + extra.abs())));
    }
}

#[test]
fn at_rest_without_rotation_the_bearings_carry_the_weight() {
    let p = Preset::FigureEight.params();
    let p = p.with(gyrorotor::physics::ParamField::Omega2, 0.0).unwrap();
    let p = p.with(gyrorotor::physics::ParamField::M, 2.5).unwrap();
    let r = bearing_reactions(&p, State::new(0.0, 0.0));
    let weight = DVec3::new(0.0, 0.0, 2.5 * 9.81);
    assert!((r.force_n - weight).length() < 1e-12, "{:?}", r.force_n);
    assert!(r.force_kinetic_n.length() < 1e-12);
    assert!(r.moment_kinetic_n_m.length() < 1e-12);
    assert_eq!(r.moment_n_m.x, 0.0);
    // The weight acts at C, offset e cos β along the shaft from P: M_y = −c m g.
    let c = p.e_m() * p.beta_rad().cos();
    assert!((r.moment_n_m.y + c * 2.5 * 9.81).abs() < 1e-12);
}

#[test]
fn centre_of_mass_follows_the_reference_geometry() {
    let p = Preset::OneSidedSeparatrix.params();
    let d = p.e_m() * p.beta_rad().sin();
    for phi in [0.0, 0.7, -2.0, 3.0] {
        let c = centre_in_support(&p, phi);
        assert!((c.x - (p.x0_m() + p.e_m() * p.beta_rad().cos())).abs() < 1e-15);
        assert!(
            (c.y - (p.a_m() + d * phi.sin())).abs() < 1e-15,
            "y_C = a + d sin φ"
        );
        assert!((c.z + d * phi.cos()).abs() < 1e-15, "z_C = −d cos φ");
    }
    // φ = 0 hangs C straight below the shaft; a positive φ swings it away from the axis (a > 0).
    assert!(centre_in_support(&p, 0.3).y > p.a_m());
    // The support turns C about the vertical axis by φ2; the height is unchanged.
    let c0 = centre_in_world(&p, 0.5, 0.0);
    let c1 = centre_in_world(&p, 0.5, 1.0);
    assert!((c0.z - c1.z).abs() < 1e-15);
    assert!((c0.truncate().length() - c1.truncate().length()).abs() < 1e-15);
    let angle = c1.truncate().to_angle() - c0.truncate().to_angle();
    assert!((angle - 1.0).abs() < 1e-12);
    // world_from_disc maps the disc normal to a unit vector at angle β to the shaft.
    let t = world_from_disc(&p, 0.9, 0.4);
    let k = t.transform_vector3(gyrorotor::physics::geometry::disc_normal(&p));
    let shaft = t.transform_vector3(DVec3::X);
    assert!((k.dot(shaft) - p.beta_rad().sin()).abs() < 1e-15);
}

#[test]
fn inertia_about_the_shaft_matches_the_tensor() {
    use gyrorotor::physics::geometry::{disc_centre, inertia_about_centre_disc};
    let p = Preset::TiltedEight.params();
    // I11 = x·I_C·x + m (distance of C from the shaft)².
    let i_c = inertia_about_centre_disc(&p);
    let c = disc_centre(&p);
    let expected = DVec3::X.dot(i_c * DVec3::X) + p.m_kg() * (c.y * c.y + c.z * c.z);
    assert!((inertia_about_shaft(&p) - expected).abs() < 1e-15);
}
