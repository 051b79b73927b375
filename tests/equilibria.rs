//! Equilibria: exact where the analytic conditions put them, counted as the astroid predicts,
//! also right next to the fold, with kinds that agree with V''.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use std::f64::consts::PI;

use gyrorotor::physics::{
    Coefficients, EquilibriumKind, ParamValues, Params, Preset, astroid_measure, astroid_point,
    lambda_fold,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

fn check_roots(c: &Coefficients) {
    let eq = c.equilibria();
    let scale = c.scale();
    let mut previous = -PI - 1.0;
    for e in eq.iter() {
        assert!((-PI..PI).contains(&e.phi_rad), "{e:?} outside [−π, π)");
        assert!(e.phi_rad > previous, "not sorted: {eq:?}");
        previous = e.phi_rad;
        let v1 = c.potential_d1(e.phi_rad);
        assert!(
            v1.abs() <= 1e-12 * scale,
            "|V'| = {v1:e} at {e:?} for {c:?}"
        );
        match e.kind {
            EquilibriumKind::Center => assert!(e.v2 > 0.0),
            EquilibriumKind::Saddle => assert!(e.v2 < 0.0),
            EquilibriumKind::Degenerate => {}
        }
        assert_eq!(e.v2, c.potential_d2(e.phi_rad));
        assert_eq!(e.energy, c.potential(e.phi_rad));
    }
}

/// Sign changes of V' on a fine grid: an independent count for well-separated roots.
fn grid_count(c: &Coefficients, n: usize) -> usize {
    let mut count = 0;
    let f = |k: usize| c.potential_d1(-PI + 2.0 * PI * (k as f64 + 0.37) / n as f64);
    let mut prev = f(n - 1);
    for k in 0..n {
        let v = f(k);
        if (v > 0.0) != (prev > 0.0) {
            count += 1;
        }
        prev = v;
    }
    count
}

#[test]
fn random_paper_parameters_follow_the_astroid() {
    let mut runner = TestRunner::new(Config {
        cases: 5000,
        ..Config::default()
    });
    runner
        .run(
            &(-1.6f64..1.6, -1.6f64..1.6, prop::bool::ANY, 0.01f64..100.0),
            |(lambda, psi, positive, size)| {
                let omega_sq = if positive { size } else { -size };
                let c = Coefficients::from_paper(omega_sq, lambda, psi);
                let measure = astroid_measure(lambda, psi);
                prop_assume!((measure - 1.0).abs() > 1e-9);
                check_roots(&c);
                let eq = c.equilibria();
                let expected = if measure < 1.0 { 4 } else { 2 };
                prop_assert_eq!(eq.len(), expected, "λ = {}, ψ = {}: {:?}", lambda, psi, eq);
                prop_assert_eq!(c.predicted_equilibrium_count(), expected);
                prop_assert_eq!(eq.count(EquilibriumKind::Center), expected / 2);
                prop_assert_eq!(eq.count(EquilibriumKind::Saddle), expected / 2);
                if (measure - 1.0).abs() > 1e-3 {
                    prop_assert_eq!(grid_count(&c, 20_000), expected);
                }
                Ok(())
            },
        )
        .unwrap();
}

#[test]
fn within_1e6_of_the_fold() {
    // Points at relative distance 1e-6 inside and outside the astroid, all round it
    // (the cusps themselves, where three roots meet, are the pitchfork test's business).
    let mut runner = TestRunner::new(Config {
        cases: 3000,
        ..Config::default()
    });
    runner
        .run(
            &(0.0f64..(2.0 * PI), prop::bool::ANY, prop::bool::ANY),
            |(theta, inside, positive)| {
                let (l, p) = astroid_point(theta);
                prop_assume!(l.abs() > 1e-3 && p.abs() > 1e-3);
                let delta = 1e-6;
                let factor = if inside { 1.0 - delta } else { 1.0 + delta };
                let (lambda, psi) = (l * factor, p * factor);
                let c = Coefficients::from_paper(if positive { 1.0 } else { -1.0 }, lambda, psi);
                check_roots(&c);
                let eq = c.equilibria();
                let expected = if inside { 4 } else { 2 };
                prop_assert_eq!(
                    eq.len(),
                    expected,
                    "θ = {}: λ = {}, ψ = {}: {:?}",
                    theta,
                    lambda,
                    psi,
                    eq
                );
                prop_assert_eq!(eq.count(EquilibriumKind::Degenerate), 0);
                Ok(())
            },
        )
        .unwrap();
}

#[test]
fn fold_value_is_where_the_pair_is_born() {
    for psi in [0.05, 0.2, 0.5, 0.8, -0.3] {
        let lf = lambda_fold(psi).unwrap();
        for (lambda, n) in [(lf * (1.0 - 1e-6), 4), (lf * (1.0 + 1e-6), 2)] {
            let c = Coefficients::from_paper(1.0, lambda, psi);
            assert_eq!(c.equilibria().len(), n, "ψ = {psi}, λ = {lambda}");
        }
    }
    assert_eq!(lambda_fold(1.5), None);
}

#[test]
fn pitchfork_at_lambda_one() {
    // ψ = 0: φ = 0 and π always, plus cos φ* = λ for |λ| < 1.
    for delta in [1e-2, 1e-4, 1e-6, 1e-8] {
        let lambda = 1.0 - delta;
        let c = Coefficients::from_paper(2.0, lambda, 0.0);
        check_roots(&c);
        let eq = c.equilibria();
        assert_eq!(eq.len(), 4, "λ = {lambda}: {eq:?}");
        let expected = lambda.acos();
        let centres: Vec<f64> = eq.centers().map(|e| e.phi_rad).collect();
        assert_eq!(centres.len(), 2, "λ = {lambda}: {eq:?}");
        assert!((centres[0] + expected).abs() < 1e-9 && (centres[1] - expected).abs() < 1e-9);
        let saddles: Vec<f64> = eq.saddles().map(|e| e.phi_rad).collect();
        assert!(saddles.iter().any(|&p| p.abs() < 1e-12), "{eq:?}");
        assert!(saddles.iter().any(|&p| (p + PI).abs() < 1e-12), "{eq:?}");

        let c = Coefficients::from_paper(2.0, 1.0 + delta, 0.0);
        let eq = c.equilibria();
        assert_eq!(eq.len(), 2, "λ = {}: {eq:?}", 1.0 + delta);
        assert_eq!(eq.count(EquilibriumKind::Center), 1);
    }
    // On the pitchfork itself: the triple root at 0 is one degenerate equilibrium.
    let c = Coefficients::from_paper(2.0, 1.0, 0.0);
    let eq = c.equilibria();
    assert_eq!(eq.len(), 2, "{eq:?}");
    let at_zero = eq.iter().find(|e| e.phi_rad.abs() < 1e-4).unwrap();
    assert_eq!(at_zero.kind, EquilibriumKind::Degenerate);
}

#[test]
fn double_figure_eight_at_lambda_minus_one() {
    // Ω² < 0, ψ = 0, λ > −1 close to it: π is a centre between two saddles at one energy.
    let c = Coefficients::from_paper(-3.0, -1.0 + 1e-6, 0.0);
    let eq = c.equilibria();
    assert_eq!(eq.len(), 4, "{eq:?}");
    let saddles: Vec<_> = eq.saddles().collect();
    assert_eq!(saddles.len(), 2);
    assert!((saddles[0].energy - saddles[1].energy).abs() < 1e-12);
    assert_eq!(c.separatrix_energies(&eq).as_slice().len(), 1);
    let expected = (-1.0f64 + 1e-6).acos();
    assert!(
        saddles
            .iter()
            .all(|s| (s.phi_rad.abs() - expected).abs() < 1e-9)
    );
}

#[test]
fn tilted_pendulum_when_k_c_vanishes() {
    let c = Coefficients {
        k_g: 3.0,
        k_c: 0.0,
        k_a: -4.0,
    };
    let eq = c.equilibria();
    assert_eq!(eq.len(), 2);
    let centre = eq.centers().next().unwrap();
    assert!((centre.phi_rad - (-4.0f64).atan2(3.0)).abs() < 1e-14);
    let saddle = eq.saddles().next().unwrap();
    assert!(
        (saddle.energy - 5.0).abs() < 1e-14,
        "separatrix energy √(k_g² + k_a²)"
    );
    assert_eq!(c.separatrix_energies(&eq).as_slice(), &[saddle.energy]);
}

#[test]
fn zero_eccentricity() {
    // e = 0: k_g = k_a = 0, k_c = −ω2² cos²β / (1 + sin²β).
    let p = Preset::FigureEight.params();
    let p = Params::new(ParamValues {
        e_m: 0.0,
        a_m: 0.01,
        ..p.values()
    })
    .unwrap();
    let c = Coefficients::from_params(&p);
    assert_eq!(c.k_g, 0.0);
    assert_eq!(c.k_a, 0.0);
    let (s, co) = p.beta_rad().sin_cos();
    let expected = -1600.0 * co * co / (1.0 + s * s);
    assert!((c.k_c - expected).abs() < 1e-12 * expected.abs());
    assert_eq!(c.psi(), Some(0.0));
    // V = −(k_c/2) sin²φ with k_c < 0: minima at 0, π; maxima at ±π/2.
    let eq = c.equilibria();
    assert_eq!(eq.len(), 4);
    assert_eq!(eq.count(EquilibriumKind::Center), 2);
}

#[test]
fn constant_potential_has_no_isolated_equilibria() {
    let p = Params::new(ParamValues {
        omega2_rad_per_s: 0.0,
        g_m_per_s2: 0.0,
        ..Preset::FigureEight.params().values()
    })
    .unwrap();
    let c = Coefficients::from_params(&p);
    assert_eq!(c.scale(), 0.0);
    assert!(c.equilibria().is_empty());
    assert_eq!(c.lambda(), None);
}

#[test]
fn coefficients_are_finite_at_the_edges() {
    for (e, beta_deg, omega2) in [
        (0.0, 60.0, 40.0),
        (0.04, 0.0, 40.0),
        (0.04, 90.0, 40.0),
        (0.04, 60.0, 0.0),
        (1e3, 90.0, 1e4),
    ] {
        let p = Params::new(ParamValues {
            e_m: e,
            r_m: 1e-6,
            beta_deg,
            a_m: 1e3,
            omega2_rad_per_s: omega2,
            g_m_per_s2: 1e3,
            m_kg: 1.0,
            x0_m: 0.0,
        })
        .unwrap();
        let c = Coefficients::from_params(&p);
        assert!(
            c.k_g.is_finite() && c.k_c.is_finite() && c.k_a.is_finite(),
            "{c:?}"
        );
        check_roots(&c);
    }
    // ε sin²β = 1 exactly: tan β = r/(2e).
    let beta = (0.12f64 / 0.08).atan().to_degrees();
    let p = Params::new(ParamValues {
        beta_deg: beta,
        a_m: 0.02,
        omega2_rad_per_s: 10.0,
        ..Preset::FigureEight.params().values()
    })
    .unwrap();
    let c = Coefficients::from_params(&p);
    assert!(c.k_c_vanishes() && c.omega_sq().is_none());
}

#[test]
fn coefficients_match_the_physics_reference() {
    // physics.md §2 written out with ε, N, D for the figure-eight preset.
    let p = Preset::FigureEight.params();
    let (e, r, b) = (p.e_m(), p.r_m(), p.beta_rad());
    let eps = 1.0 + (2.0 * e / r).powi(2);
    let s2 = b.sin().powi(2);
    let (n, d) = (eps * s2 - 1.0, eps * s2 + 1.0);
    let c = Coefficients::from_params(&p);
    let k_g = 4.0 * 9.81 * e * b.sin() / (r * r * d);
    let k_c = 1600.0 * n / d;
    assert!((c.k_g - k_g).abs() < 1e-13 * k_g);
    assert!((c.k_c - k_c).abs() < 1e-12 * k_c);
    assert_eq!(c.k_a, 0.0);
    // ψ = λ a ω2² / g (corrected formula) for a tilted eight.
    let p = Preset::TiltedEight.params();
    let c = Coefficients::from_params(&p);
    let psi = c.lambda().unwrap() * p.a_m() * 1600.0 / 9.81;
    assert!((c.psi().unwrap() - psi).abs() < 1e-12 * psi.abs());
}
