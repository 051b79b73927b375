//! Orbits: classification, periods by quadrature against periods by integration and the
//! analytic anchors, and separatrices on the energy integral.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use std::f64::consts::{PI, TAU};

use common::orbits::integrated_period;
use gyrorotor::physics::integrators::{AdaptiveOptions, Dop853};
use gyrorotor::physics::{Coefficients, EquilibriumKind, Orbit, PhasePortrait, Preset, State};

fn portrait(p: Preset) -> PhasePortrait {
    PhasePortrait::new(Coefficients::from_params(&p.params()))
}

fn assert_periods_agree(p: &PhasePortrait, y0: State) {
    let orbit = p.classify(y0);
    let rotation = matches!(orbit, Orbit::Rotation { .. });
    assert!(
        rotation || matches!(orbit, Orbit::Libration { .. }),
        "{orbit:?}"
    );
    let by_quadrature = p.period_s(y0).unwrap();
    let by_integration = integrated_period(p.coefficients, y0, rotation);
    let rel = (by_quadrature - by_integration).abs() / by_integration;
    println!(
        "{y0:?} ({}): T = {by_quadrature:.12} s, integration {by_integration:.12} s, rel {rel:.1e}",
        orbit.name()
    );
    assert!(
        rel < 1e-8,
        "{y0:?}: quadrature {by_quadrature} vs integration {by_integration}"
    );
}

#[test]
fn period_by_quadrature_equals_period_by_integration() {
    let eight = portrait(Preset::FigureEight);
    let k_g = eight.coefficients.k_g;
    // Librations in a lobe, around the whole eight, and rotations.
    for y0 in [
        State::new(1.2, 0.0),
        State::new(0.784, 0.5),
        State::new(0.1, 9.0),
        State::new(2.5, 0.0),
        State::new(0.0, 20.0),
        State::new(0.3, -15.0),
    ] {
        assert_periods_agree(&eight, y0);
    }
    // Close to both separatrices (E = −k_g through 0, E = +k_g through π), from either side.
    for (energy, phi) in [(-k_g, 0.0), (k_g, PI)] {
        for rel in [1e-6, -1e-6, 1e-4, -1e-4] {
            let e = energy + rel * eight.coefficients.scale();
            let v = eight.coefficients.potential(phi);
            if e > v {
                let y0 = State::new(phi, (2.0 * (e - v)).sqrt());
                assert_periods_agree(&eight, y0);
            }
        }
    }
    // The other presets.
    for preset in [
        Preset::OneSidedSeparatrix,
        Preset::TiltedEight,
        Preset::DoubleFigureEight,
        Preset::TiltedPendulum,
        Preset::HeavyPendulum,
    ] {
        let p = portrait(preset);
        for y0 in [
            State::new(0.5, 0.0),
            State::new(0.0, 2.0),
            State::new(1.0, 30.0),
        ] {
            if matches!(
                p.classify(y0),
                Orbit::Libration { .. } | Orbit::Rotation { .. }
            ) {
                assert_periods_agree(&p, y0);
            }
        }
    }
}

/// Independent high-precision references (mpmath, 40 digits, tanh-sinh quadrature of the
/// energy integral) for the figure eight near its separatrices.
#[test]
fn periods_near_the_separatrix_match_high_precision_references() {
    let p = portrait(Preset::FigureEight);
    let c = p.coefficients;
    let s = c.scale();
    let at = |energy: f64, phi: f64| State::new(phi, (2.0 * (energy - c.potential(phi))).sqrt());
    for (y0, reference) in [
        (
            at(c.k_g + 1e-6 * s, std::f64::consts::PI),
            1.737_121_983_523_924_7,
        ),
        (
            at(c.k_g + 1e-4 * s, std::f64::consts::PI),
            1.296_612_028_217_336_2,
        ),
        (at(-c.k_g + 1e-6 * s, 0.0), 6.767_928_668_406_359),
    ] {
        let t = p.period_s(y0).unwrap();
        assert!(
            (t - reference).abs() / reference < 1e-11,
            "{y0:?}: {t} vs {reference}"
        );
    }
}

#[test]
fn small_oscillation_period() {
    for preset in Preset::ALL {
        let p = portrait(preset);
        for centre in p.equilibria.centers() {
            let amplitude = 1e-4;
            let y0 = State::new(centre.phi_rad + amplitude, 0.0);
            let t = p.period_s(y0).unwrap();
            let t0 = PhasePortrait::small_oscillation_period_s(centre.v2).unwrap();
            // The correction is O(amplitude²).
            assert!((t - t0).abs() / t0 < 1e-6, "{preset}: {t} vs {t0}");
        }
    }
}

/// Complete elliptic integral of the first kind K(m), by the arithmetic–geometric mean, from
/// the complementary modulus k' = √(1 − m) (given directly: 1 − m would cancel near m = 1).
fn elliptic_k(k_complementary: f64) -> f64 {
    let (mut a, mut b) = (1.0f64, k_complementary);
    for _ in 0..40 {
        let (a1, b1) = (0.5 * (a + b), (a * b).sqrt());
        a = a1;
        b = b1;
    }
    PI / (2.0 * a)
}

#[test]
fn pendulum_period_is_the_elliptic_integral() {
    let k_g = 7.0;
    let p = PhasePortrait::new(Coefficients {
        k_g,
        k_c: 0.0,
        k_a: 0.0,
    });
    for amplitude in [0.01, 0.5, 1.5, 2.5, 3.0, PI - 1.6e-3] {
        let t = p.period_s(State::new(amplitude, 0.0)).unwrap();
        // m = sin²(A/2), k' = cos(A/2).
        let exact = 4.0 * elliptic_k((amplitude / 2.0_f64).cos()) / k_g.sqrt();
        // 1e-11: at A = π − 1.6e-3 (near the separatrix) the far turning point, found as a
        // root of E − V where |V'| = 0.011, is only known to ~1e-13 rad.
        assert!(
            (t - exact).abs() / exact < 1e-11,
            "A = {amplitude}: {t} vs {exact}"
        );
    }
}

#[test]
fn classification() {
    let p = portrait(Preset::FigureEight);
    let c = p.coefficients;
    let right = p.equilibria.centers().last().unwrap().phi_rad;
    // Released from rest at 1.0, right of the right centre, inside the right lobe.
    match p.classify(State::new(1.0, 0.0)) {
        Orbit::Libration {
            center_phi_rad,
            centers_enclosed,
            phi_min_rad,
            phi_max_rad,
        } => {
            assert_eq!(center_phi_rad, Some(right));
            assert_eq!(centers_enclosed, 1);
            assert!(
                phi_min_rad > 0.0 && phi_max_rad == 1.0,
                "{phi_min_rad} {phi_max_rad}"
            );
        }
        other => panic!("{other:?}"),
    }
    match p.classify(State::new(0.1, 9.0)) {
        Orbit::Libration {
            center_phi_rad,
            centers_enclosed,
            ..
        } => {
            assert_eq!(center_phi_rad, None);
            assert_eq!(centers_enclosed, 2);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(
        p.classify(State::new(0.0, 20.0)),
        Orbit::Rotation { direction: 1 }
    );
    assert_eq!(
        p.classify(State::new(0.0, -20.0)),
        Orbit::Rotation { direction: -1 }
    );
    // On the inner separatrix (E = −k_g), away from the saddle.
    let phi = 1.0;
    let dphi = (2.0 * (-c.k_g - c.potential(phi))).sqrt();
    assert_eq!(
        p.classify(State::new(phi, dphi)),
        Orbit::Separatrix {
            saddle_phi_rad: 0.0
        }
    );
    // On the outer one (E = +k_g).
    let dphi = (2.0 * (c.k_g - c.potential(phi))).sqrt();
    match p.classify(State::new(phi, dphi)) {
        Orbit::Separatrix { saddle_phi_rad } => assert!((saddle_phi_rad.abs() - PI).abs() < 1e-12),
        other => panic!("{other:?}"),
    }
    assert_eq!(
        p.classify(State::new(right, 0.0)),
        Orbit::Equilibrium {
            phi_rad: right,
            kind: EquilibriumKind::Center
        }
    );
    assert_eq!(p.period_s(State::new(right, 0.0)), None);
    // Released from rest at 1.2, just outside the lobe: around the whole eight.
    assert!(matches!(
        p.classify(State::new(1.2, 0.0)),
        Orbit::Libration {
            centers_enclosed: 2,
            ..
        }
    ));
    // Released from rest on the left of a lobe: the turning point is the state itself.
    match p.classify(State::new(0.3, 0.0)) {
        Orbit::Libration {
            phi_min_rad,
            center_phi_rad,
            ..
        } => {
            assert_eq!(phi_min_rad, 0.3);
            assert_eq!(center_phi_rad, Some(right));
        }
        other => panic!("{other:?}"),
    }
    // Wrapped angles classify the same.
    assert_eq!(
        p.classify(State::new(1.0 + TAU, 0.0)),
        p.classify(State::new(1.0, 0.0)).clone()
    );
}

#[test]
fn separatrices_lie_on_the_energy_integral() {
    for preset in Preset::ALL {
        let p = portrait(preset);
        let c = p.coefficients;
        let branches = p.separatrix_curves(512);
        assert!(!branches.is_empty(), "{preset}");
        for b in &branches {
            assert!(b.points.len() >= 2);
            for &[phi, dphi] in &b.points {
                assert!((-PI..=PI).contains(&phi), "{preset}: φ = {phi}");
                let e = c.energy(State::new(phi, dphi));
                assert!(
                    (e - b.energy).abs() < 1e-9 * c.scale(),
                    "{preset}: E = {e} vs {}",
                    b.energy
                );
            }
            for w in b.points.windows(2) {
                assert!((w[1][0] - w[0][0]).abs() < 0.1, "{preset}: a jump in φ");
            }
        }
        // Every saddle is an end point of some branch.
        for s in p.equilibria.saddles() {
            let touches = branches.iter().any(|b| {
                [b.points[0], b.points[b.points.len() - 1]].iter().any(|q| {
                    (q[0] - s.phi_rad).abs() < 1e-9
                        || (q[0].abs() - PI).abs() < 1e-9 && s.phi_rad.abs() > 3.0
                })
            });
            assert!(touches, "{preset}: no branch ends at the saddle {s:?}");
        }
    }
}

#[test]
fn integration_follows_the_separatrix() {
    // Started on the one-sided separatrix next to its saddle, the trajectory stays on it
    // (the analytic curve from the energy integral) for 5 s.
    let p = portrait(Preset::OneSidedSeparatrix);
    let c = p.coefficients;
    let saddle = p.equilibria.saddles().next().unwrap();
    let phi0 = saddle.phi_rad + 1e-3;
    let dphi0 = (2.0 * (saddle.energy - c.potential(phi0))).max(0.0).sqrt();
    let y0 = State::new(phi0, dphi0);
    assert_eq!(p.classify(y0).name(), "separatrix");
    let mut s = Dop853::new(c, 0.0, y0, AdaptiveOptions::with_tolerance(1e-12)).unwrap();
    for _ in 0..200 {
        s.step(5.0).unwrap();
        let y = s.state();
        let on_curve = (2.0 * (saddle.energy - c.potential(y.phi_rad)))
            .max(0.0)
            .sqrt();
        assert!((y.dphi_rad_per_s.abs() - on_curve).abs() < 1e-5, "{y:?}");
    }
}

#[test]
fn small_librations_agree_with_integration() {
    // Librations of 1e-4 and 1e-2 rad about every centre of every preset: the period (from
    // the expansion or the quadrature between turning points found from the centre) equals
    // the period by integration.
    for preset in Preset::ALL {
        let p = portrait(preset);
        for centre in p.equilibria.centers() {
            for amplitude in [1e-4, 1e-2] {
                let y0 = State::new(centre.phi_rad, amplitude * centre.v2.sqrt());
                let t = p.period_s(y0).unwrap();
                let by_integration = integrated_period(p.coefficients, y0, false);
                assert!(
                    (t - by_integration).abs() <= 1e-9 * t,
                    "{preset} A = {amplitude}: {t} vs {by_integration}"
                );
            }
        }
    }
}
