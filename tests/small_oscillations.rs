//! Tiny oscillations (issue 9, item 2): every state that is not exactly an equilibrium, inside
//! a centre's basin, librates about that centre, and its period tends to 2π/√V''(φ*).

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use gyrorotor::physics::{
    Coefficients, EquilibriumKind, Orbit, ParamField, PhasePortrait, Preset, State,
};

fn portraits() -> Vec<(String, PhasePortrait)> {
    let mut out: Vec<(String, PhasePortrait)> = Preset::ALL
        .into_iter()
        .map(|p| {
            (
                p.name().to_owned(),
                PhasePortrait::new(Coefficients::from_params(&p.params())),
            )
        })
        .collect();
    // Close to the pitchfork (λ just below 1): a soft centre with strong anharmonicity.
    let near_pitchfork = Preset::FigureEight
        .params()
        .with(ParamField::Omega2, 33.7)
        .unwrap();
    out.push((
        "near the pitchfork".to_owned(),
        PhasePortrait::new(Coefficients::from_params(&near_pitchfork)),
    ));
    out
}

#[test]
fn tiny_amplitudes_librate_about_the_centre_with_the_small_oscillation_period() {
    for (name, p) in portraits() {
        for centre in p.equilibria.centers() {
            let t0 = PhasePortrait::small_oscillation_period_s(centre.v2).unwrap();
            let omega0 = centre.v2.sqrt();
            for amplitude in [1e-3, 1e-5, 1e-7, 1e-9, 1e-12, 1e-15, 1e-200] {
                for y in [
                    State::new(centre.phi_rad, amplitude * omega0),
                    State::new(centre.phi_rad, -amplitude * omega0),
                    State::new(centre.phi_rad + amplitude, 0.0),
                    State::new(centre.phi_rad - amplitude, 0.0),
                ] {
                    if y.dphi_rad_per_s == 0.0 && y.phi_rad == centre.phi_rad {
                        continue; // an offset below the rounding of φ*: the equilibrium itself
                    }
                    match p.classify(y) {
                        Orbit::Libration {
                            center_phi_rad: Some(c),
                            centers_enclosed: 1,
                            phi_min_rad,
                            phi_max_rad,
                        } => {
                            assert_eq!(c, centre.phi_rad, "{name} {y:?}");
                            // (The ends are absolute angles: rounded to the ulp of φ*.)
                            let slack = 4.0 * f64::EPSILON * centre.phi_rad.abs();
                            assert!(
                                phi_min_rad - slack <= y.phi_rad
                                    && y.phi_rad <= phi_max_rad + slack,
                                "{name} {y:?}: [{phi_min_rad}, {phi_max_rad}]"
                            );
                        }
                        other => panic!("{name} {y:?}: {other:?}"),
                    }
                    let t = p.period_s(y).unwrap_or_else(|| panic!("{name} {y:?}"));
                    // The anharmonic correction is O(A²): scaled from its size at 1e-3 (up to
                    // 1.5e-4 near the pitchfork), and never above rounding for tiny A.
                    let deviation_at_1e3 = {
                        let y = State::new(centre.phi_rad, 1e-3 * omega0);
                        (p.period_s(y).unwrap() - t0).abs() / t0
                    };
                    let bound = 1e-13 + 1.5 * deviation_at_1e3 * (amplitude / 1e-3).powi(2);
                    assert!(
                        (t - t0).abs() <= bound * t0,
                        "{name} {y:?}: T = {t}, T0 = {t0}"
                    );
                }
            }
        }
    }
}

#[test]
fn only_the_exact_equilibrium_is_at_rest() {
    for (name, p) in portraits() {
        for eq in p.equilibria.iter() {
            let at = p.classify(State::new(eq.phi_rad, 0.0));
            assert_eq!(
                at,
                Orbit::Equilibrium {
                    phi_rad: eq.phi_rad,
                    kind: eq.kind
                },
                "{name}"
            );
            assert_eq!(p.period_s(State::new(eq.phi_rad, 0.0)), None);
            if eq.kind == EquilibriumKind::Center {
                // Any velocity at all: a libration, never "equilibrium".
                for dphi in [1e-300, 1e-12, -1e-9] {
                    let orbit = p.classify(State::new(eq.phi_rad, dphi));
                    assert_eq!(orbit.name(), "libration", "{name} φ' = {dphi}");
                }
            }
        }
    }
}

#[test]
fn the_expansion_hands_over_to_the_quadrature_smoothly() {
    // Below a relative correction of 1e-8 the period comes from the second-order expansion
    // T = T0 / (1 + κ A²), above it from the quadrature. κ estimated from either,
    // (T0/T − 1)/A², must be the same number on both sides of the hand-over: this checks the
    // expansion's coefficient against the quadrature.
    let mut checked = 0;
    for (name, p) in portraits() {
        for centre in p.equilibria.centers() {
            let t0 = PhasePortrait::small_oscillation_period_s(centre.v2).unwrap();
            let omega0 = centre.v2.sqrt();
            let estimates: Vec<(f64, f64)> = (0..80)
                .map(|k| {
                    let amplitude = 1e-7 * 1.25f64.powi(k);
                    let y = State::new(centre.phi_rad, amplitude * omega0);
                    let t = p.period_s(y).unwrap();
                    (amplitude, (t0 / t - 1.0) / (amplitude * amplitude))
                })
                .filter(|&(a, kappa)| (1e-10..=1e-6).contains(&(kappa * a * a).abs()))
                .collect();
            assert!(estimates.len() >= 10, "{name}: {estimates:?}");
            let (lo, hi) = estimates
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(_, k)| {
                    (lo.min(k), hi.max(k))
                });
            assert!(
                (hi - lo).abs() <= 1e-3 * hi.abs(),
                "{name}: κ from {lo} to {hi}"
            );
            checked += 1;
        }
    }
    assert!(checked >= 8, "{checked} centres");
}

#[test]
fn librations_about_the_degenerate_minimum_at_the_pitchfork() {
    // λ = 1, ψ = 0 exactly: at φ = 0 V'' = 0 and V rises as φ⁴ (k_c/8 · φ⁴... a quartic well).
    let p = PhasePortrait::new(Coefficients::from_paper(1.0, 1.0, 0.0));
    let at_zero = p
        .equilibria
        .iter()
        .find(|e| e.phi_rad.abs() < 1e-6)
        .unwrap();
    assert_eq!(at_zero.kind, EquilibriumKind::Degenerate);
    let mut periods = Vec::new();
    for amplitude in [1e-2, 1e-3, 1e-4, 1e-6] {
        for y in [State::new(amplitude, 0.0), State::new(-amplitude, 0.0)] {
            match p.classify(y) {
                Orbit::Libration {
                    center_phi_rad: Some(c),
                    phi_min_rad,
                    phi_max_rad,
                    ..
                } => {
                    assert_eq!(c, at_zero.phi_rad);
                    // Symmetric well: the turning points are ±A, to the rounding of V(A) − V(0),
                    // a difference of terms O(A²) that cancel to O(A⁴) (~1e-8 relative at
                    // A = 1e-4, ~1e-5 at 1e-6).
                    let tolerance = if amplitude >= 1e-4 { 1e-6 } else { 1e-3 };
                    assert!(
                        (phi_max_rad - amplitude).abs() < tolerance * amplitude,
                        "{y:?}"
                    );
                    assert!(
                        (phi_min_rad + amplitude).abs() < tolerance * amplitude,
                        "{y:?}: [{phi_min_rad}, {phi_max_rad}] about {c}"
                    );
                }
                other => panic!("{y:?}: {other:?}"),
            }
        }
        periods.push(p.period_s(State::new(amplitude, 0.0)).unwrap());
    }
    // In a quartic well T ∝ 1/A: ten times smaller, ten times slower (to the φ⁶ correction).
    for w in periods.windows(2).take(2) {
        assert!((w[1] / w[0] - 10.0).abs() < 0.01, "{periods:?}");
    }
}
