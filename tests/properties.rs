//! Property tests over random valid parameters and states: nothing panics, every output is
//! finite, and the basic invariants hold.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use gyrorotor::physics::integrators::{AdaptiveOptions, Yoshida4, integrate_samples};
use gyrorotor::physics::{
    Coefficients, Orbit, ParamField, ParamValues, Params, PhasePortrait, State, bearing_reactions,
};
use proptest::prelude::*;

/// Any valid parameters, over the whole allowed ranges (log-uniform for lengths and rates).
fn any_params() -> impl Strategy<Value = Params> {
    let log = |lo: f64, hi: f64| (lo.ln()..hi.ln()).prop_map(f64::exp);
    (
        prop_oneof![Just(0.0), log(1e-6, 1e3)],
        log(1e-6, 1e3),
        // β in degrees over [0°, 90°], with both ends and the k_c = 0 skew of typical discs.
        prop_oneof![Just(0.0), Just(90.0), 0.0f64..=90.0, 55.0f64..58.0],
        prop_oneof![Just(0.0), -1e3f64..1e3, -0.1f64..0.1],
        prop_oneof![Just(0.0), -1e4f64..1e4, -80.0f64..80.0],
        prop_oneof![Just(0.0), 0.0f64..1e3],
        log(1e-9, 1e9),
        -1e3f64..1e3,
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

fn finite(x: f64) -> bool {
    x.is_finite()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn analysis_is_finite(p in any_params(), phi in -100.0f64..100.0, dphi_rel in -3.0f64..3.0) {
        let c = Coefficients::from_params(&p);
        prop_assert!(finite(c.k_g) && finite(c.k_c) && finite(c.k_a));
        for v in [c.omega_sq(), c.lambda(), c.psi()].into_iter().flatten() {
            prop_assert!(finite(v));
        }
        let portrait = PhasePortrait::new(c);
        for e in portrait.equilibria.iter() {
            prop_assert!(finite(e.phi_rad) && finite(e.v2) && finite(e.energy));
            prop_assert!(c.potential_d1(e.phi_rad).abs() <= 1e-12 * c.scale());
        }
        if c.scale() > 0.0 {
            prop_assert!(portrait.equilibria.len() >= 2 && portrait.equilibria.len() <= 4);
            prop_assert_eq!(portrait.equilibria.len(), c.predicted_equilibrium_count());
        }
        let dphi = dphi_rel * c.scale().sqrt();
        let y = State::new(phi, dphi);
        prop_assert!(finite(c.energy(y)));
        let orbit = portrait.classify(y);
        if let Some(t) = portrait.period_s(y) {
            prop_assert!(finite(t) && t > 0.0, "{:?}: T = {}", orbit, t);
        } else {
            prop_assert!(matches!(orbit, Orbit::Equilibrium { .. } | Orbit::Separatrix { .. }) || c.scale() == 0.0, "{:?} without a period", orbit);
        }
        let r = bearing_reactions(&p, y);
        for v in [r.force_n, r.moment_n_m, r.force_kinetic_n, r.moment_kinetic_n_m] {
            prop_assert!(v.is_finite());
        }
        prop_assert!(finite(r.tau_drive_n_m));
        for branch in portrait.separatrix_curves(64) {
            prop_assert!(branch.points.iter().all(|q| finite(q[0]) && finite(q[1])));
        }
    }

    #[test]
    fn integrators_are_finite(p in any_params(), phi in -4.0f64..4.0, dphi_rel in -3.0f64..3.0) {
        let c = Coefficients::from_params(&p);
        let omega = c.scale().sqrt().max(1e-3);
        let y = State::new(phi, dphi_rel * omega);
        // A few natural periods, whatever the scale.
        let t_end = 10.0 / omega;
        let mut out = Vec::new();
        let solver = integrate_samples(c, y, t_end, 11, AdaptiveOptions::with_tolerance(1e-8), &mut out);
        prop_assert!(solver.is_ok(), "{:?}", solver.err());
        prop_assert!(out.iter().all(|s| finite(s.state.phi_rad) && finite(s.state.dphi_rad_per_s) && finite(s.energy)));
        let s = Yoshida4::new(c, 0.01 / omega).steps(y, 1000);
        prop_assert!(finite(s.phi_rad) && finite(s.dphi_rad_per_s));
    }

    #[test]
    fn invalid_values_are_refused(field in 0usize..8, bad in prop_oneof![Just(f64::NAN), Just(f64::INFINITY), Just(f64::NEG_INFINITY), Just(1e300), Just(-1e300)]) {
        let field = ParamField::ALL[field];
        let base = Params::default();
        let err = base.with(field, bad).unwrap_err();
        prop_assert_eq!(err.field, field);
        let message = err.to_string();
        prop_assert!(message.contains(field.name()) && message.contains("allowed range"), "{}", message);
    }
}
