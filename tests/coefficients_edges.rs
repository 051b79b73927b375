//! Coefficients at the edges (issue 9, item 4): β exact at multiples of 90°, a coefficient
//! that is rounding noise is 0, a constant potential, coefficients that underflow.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use gyrorotor::physics::coefficients::sin_cos_deg;
use gyrorotor::physics::{
    Coefficients, EquilibriumKind, Orbit, ParamField, ParamValues, Params, PhasePortrait, Preset,
    State,
};

fn params(values: ParamValues) -> Params {
    Params::new(values).unwrap()
}

fn base() -> ParamValues {
    Preset::FigureEight.params().values()
}

#[test]
fn sine_and_cosine_of_beta_are_exact_at_multiples_of_90_degrees() {
    assert_eq!(sin_cos_deg(0.0), (0.0, 1.0));
    assert_eq!(sin_cos_deg(90.0), (1.0, 0.0));
    // And accurate in between, on both sides of 45°.
    for k in 0..=900 {
        let deg = k as f64 / 10.0;
        let (s, c) = sin_cos_deg(deg);
        let (s_ref, c_ref) = deg.to_radians().sin_cos();
        assert!(
            (s - s_ref).abs() <= 4e-16 && (c - c_ref).abs() <= 4e-16,
            "{deg}°"
        );
    }
    // At β = 90° cos β is 0 exactly: N = (2e/r)², D = (2e/r)² + 2.
    let p = params(ParamValues {
        beta_deg: 90.0,
        ..base()
    });
    let c = Coefficients::from_params(&p);
    let q = 2.0 * p.e_m() / p.r_m();
    let expected = 1600.0 * (q * q) / (q * q + 2.0);
    assert!((c.k_c - expected).abs() <= 1e-15 * expected);
}

#[test]
fn a_coefficient_that_is_rounding_noise_is_zero() {
    // tan β = r/(2e): N = ε sin²β − 1 vanishes; rounding leaves ~1e-16 of its terms.
    let tilted = Coefficients::from_params(&Preset::TiltedPendulum.params());
    assert_eq!(tilted.k_c, 0.0);
    assert!(tilted.omega_sq().is_none() && tilted.lambda().is_none());
    for (e, r) in [(0.04_f64, 0.12_f64), (0.01, 0.5), (3.0, 0.2), (1e-3, 1e-3)] {
        let beta_deg = (r / (2.0 * e)).atan().to_degrees();
        let c = Coefficients::from_params(&params(ParamValues {
            e_m: e,
            r_m: r,
            beta_deg,
            ..base()
        }));
        assert_eq!(c.k_c, 0.0, "e = {e}, r = {r}");
        // A skew one step of the slider away is not noise.
        let c = Coefficients::from_params(&params(ParamValues {
            e_m: e,
            r_m: r,
            beta_deg: beta_deg + 1e-6,
            ..base()
        }));
        assert!(c.k_c != 0.0 && c.omega_sq().is_some(), "e = {e}, r = {r}");
    }
}

#[test]
fn constant_potential() {
    let cases = [
        ParamValues {
            e_m: 0.0,
            beta_deg: 90.0,
            ..base()
        },
        ParamValues {
            e_m: 0.0,
            beta_deg: 90.0,
            a_m: 0.3,
            omega2_rad_per_s: 1e4,
            ..base()
        },
        ParamValues {
            omega2_rad_per_s: 0.0,
            g_m_per_s2: 0.0,
            ..base()
        },
        ParamValues {
            beta_deg: 0.0,
            omega2_rad_per_s: 0.0,
            ..base()
        },
    ];
    for values in cases {
        let c = Coefficients::from_params(&params(values));
        assert!(c.potential_is_constant(), "{values:?}: {c:?}");
        let p = PhasePortrait::new(c);
        assert!(p.equilibria.is_empty());
        assert!(p.separatrix_energies.as_slice().is_empty());
        let y = State::new(0.4, -3.0);
        assert_eq!(p.classify(y), Orbit::Rotation { direction: -1 });
        let t = p.period_s(y).unwrap();
        assert!((t - std::f64::consts::TAU / 3.0).abs() <= 1e-14 * t);
        assert_eq!(p.classify(State::new(0.4, 0.0)).name(), "equilibrium");
        assert_eq!(p.period_s(State::new(0.4, 0.0)), None);
    }
    assert!(!Coefficients::from_params(&Preset::FigureEight.params()).potential_is_constant());
}

#[test]
fn tiny_coefficients_keep_their_equilibria() {
    // k_c alone, down to the smallest subnormal: equilibria at 0, ±π/2, π whatever its size.
    for omega2 in [1e-161, 1e-158, 1e-150, 1e-100, 1e-10] {
        let p = params(ParamValues {
            omega2_rad_per_s: omega2,
            g_m_per_s2: 0.0,
            ..base()
        });
        let c = Coefficients::from_params(&p);
        assert!(c.k_c > 0.0, "ω2 = {omega2}: {c:?}");
        let eq = c.equilibria();
        assert_eq!(eq.len(), 4, "ω2 = {omega2}");
        assert_eq!(eq.count(EquilibriumKind::Center), 2);
        assert_eq!(eq.count(EquilibriumKind::Saddle), 2);
        // Same locations as at a normal ω2.
        let normal = Coefficients::from_params(&p.with(ParamField::Omega2, 40.0).unwrap());
        for (a, b) in eq.iter().zip(normal.equilibria().iter()) {
            assert!((a.phi_rad - b.phi_rad).abs() < 1e-14);
            assert_eq!(a.kind, b.kind);
        }
    }
    // Every coefficient tiny but in proportion: the same portrait as at full size.
    let full = Coefficients::from_params(&Preset::TiltedEight.params());
    let tiny = Coefficients {
        k_g: full.k_g * 1e-300,
        k_c: full.k_c * 1e-300,
        k_a: full.k_a * 1e-300,
    };
    let (a, b) = (full.equilibria(), tiny.equilibria());
    assert_eq!(a.len(), b.len());
    for (x, y) in a.iter().zip(b.iter()) {
        assert!((x.phi_rad - y.phi_rad).abs() < 1e-12, "{x:?} {y:?}");
        assert_eq!(x.kind, y.kind);
    }
}

#[test]
fn normalised_coefficients_are_exact_powers_of_two_apart() {
    for c in [
        Coefficients {
            k_g: 5e-324,
            k_c: -1e-320,
            k_a: 0.0,
        },
        Coefficients {
            k_g: 3.0e8,
            k_c: 1.5,
            k_a: -2.0e-3,
        },
    ] {
        let n = c.normalised();
        let largest = n.k_g.abs().max(n.k_c.abs()).max(n.k_a.abs());
        assert!((1.0..2.0).contains(&largest), "{n:?}");
        // Scaled by one power of two: the ratios between the coefficients are unchanged
        // (bit for bit), and zeros stay zero.
        let pairs = [(c.k_g, n.k_g), (c.k_c, n.k_c), (c.k_a, n.k_a)];
        for (a, b) in pairs {
            assert_eq!(a == 0.0, b == 0.0);
        }
        for (a1, b1) in pairs {
            for (a2, b2) in pairs {
                if a2 != 0.0 {
                    assert_eq!(a1 / a2, b1 / b2, "{c:?} → {n:?}");
                }
            }
        }
        let m = largest.log2().floor(); // 0: the largest is in [1, 2)
        assert_eq!(m, 0.0);
    }
}
