//! The period–energy families T(E) (physics::period_energy): every sample is the period of
//! its own start state, agrees with integration, diverges logarithmically at each separatrix
//! with the coefficient its passages near the saddles give, tends to the small-oscillation
//! period at each centre; and the families tile the energy axis. Plus the `period-energy`
//! subcommand.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use std::f64::consts::{PI, TAU};

use common::cli::{json, keys, num, run};
use common::orbits::integrated_period;
use gyrorotor::physics::{
    Coefficients, EquilibriumKind, FamilyKind, Orbit, OrbitFamily, ParamField, ParamValues, Params,
    PeriodSample, PhasePortrait, Preset, State, lambda_fold, wrap_angle,
};

const N: usize = 64;

fn from_params(p: &Params) -> PhasePortrait {
    PhasePortrait::new(Coefficients::from_params(p))
}

/// Every preset and portraits at the edges: either side of the pitchfork, the pitchfork and
/// the degenerate double eight themselves, a double eight by symmetry λ = 0 (g = 0), a tiny
/// well just inside the fold, a generic tilted eight.
fn portraits() -> Vec<(String, PhasePortrait)> {
    let mut out: Vec<(String, PhasePortrait)> = Preset::ALL
        .iter()
        .map(|p| (p.name().to_string(), from_params(&p.params())))
        .collect();
    let eight = Preset::FigureEight.params();
    for (name, field, value) in [
        ("just past the pitchfork", ParamField::Omega2, 33.7),
        ("just before the pitchfork", ParamField::Omega2, 33.6),
    ] {
        out.push((name.into(), from_params(&eight.with(field, value).unwrap())));
    }
    let g_zero = Params::new(ParamValues {
        g_m_per_s2: 0.0,
        a_m: 0.001,
        ..eight.values()
    })
    .unwrap();
    out.push(("double eight at g = 0".into(), from_params(&g_zero)));
    let paper = |name: &str, omega_sq: f64, lambda: f64, psi: f64| {
        (
            name.to_string(),
            PhasePortrait::new(Coefficients::from_paper(omega_sq, lambda, psi)),
        )
    };
    out.push(paper("pitchfork (degenerate centre)", 1.0, 1.0, 0.0));
    out.push(paper("degenerate double eight", -1.0, -1.0, 0.0));
    out.push(paper("tiny lobes past the pitchfork", 1.0, 0.999, 0.0));
    let psi = 0.2;
    out.push(paper(
        "tiny well inside the fold",
        1.0,
        lambda_fold(psi).unwrap() * (1.0 - 1e-3),
        psi,
    ));
    out.push(paper("generic tilted eight", 3.0, 0.3, 0.4));
    out
}

/// Whether x lies in the cyclic interval [lo, hi] (continuous angles).
fn contains_cyclic(lo: f64, hi: f64, x: f64) -> bool {
    lo + (x - lo).rem_euclid(TAU) <= hi
}

/// Cyclic distance between two angles [rad].
fn cyclic_distance(a: f64, b: f64) -> f64 {
    wrap_angle(a - b).abs()
}

fn family_label(f: &OrbitFamily) -> String {
    format!(
        "{:?} centre {:?} direction {:?} [{}, {:?}]",
        f.kind, f.center_phi_rad, f.direction, f.energy_min, f.energy_max
    )
}

#[test]
fn every_sample_is_the_period_of_its_start_state_in_its_family() {
    for (name, p) in portraits() {
        let scale = p.coefficients.scale();
        let families = p.orbit_families();
        assert!(!families.is_empty(), "{name}");
        for f in &families {
            let label = format!("{name}: {}", family_label(f));
            let samples = p.period_energy_samples(f, N);
            assert_eq!(samples.len(), N, "{label}");
            for w in samples.windows(2) {
                assert!(w[1].energy > w[0].energy, "{label}: energies ascend");
            }
            for s in &samples {
                assert!(f.contains_energy(s.energy), "{label}: {}", s.energy);
                let start = f.start_state(s.energy).unwrap();
                let e = p.coefficients.energy(start);
                assert!(
                    (e - s.energy).abs() <= 1e-12 * scale,
                    "{label}: start energy {e} vs {}",
                    s.energy
                );
                let t = p.period_s(start).unwrap();
                assert!(
                    (t - s.period_s).abs() <= 1e-12 * t,
                    "{label}: {t} vs {}",
                    s.period_s
                );
                assert_eq!(start, s.start, "{label}");
                match (f.kind, p.classify(start)) {
                    (FamilyKind::Rotation, Orbit::Rotation { direction }) => {
                        assert_eq!(Some(direction), f.direction, "{label}")
                    }
                    (
                        FamilyKind::Libration,
                        Orbit::Libration {
                            phi_min_rad,
                            phi_max_rad,
                            center_phi_rad,
                            centers_enclosed,
                        },
                    ) => {
                        // At rest at its upper turning point.
                        assert_eq!(start.dphi_rad_per_s, 0.0);
                        assert!(
                            cyclic_distance(start.phi_rad, phi_max_rad) < 1e-9,
                            "{label}: {start:?} vs {phi_max_rad}"
                        );
                        // The family's minima, and no other, inside.
                        let minima_inside = p
                            .equilibria
                            .iter()
                            .filter(|q| q.kind != EquilibriumKind::Saddle)
                            .filter(|q| contains_cyclic(phi_min_rad, phi_max_rad, q.phi_rad))
                            .filter(|q| p.coefficients.potential(q.phi_rad) < s.energy)
                            .count();
                        assert!(
                            minima_inside >= usize::from(f.minima_enclosed),
                            "{label}: {minima_inside}"
                        );
                        if let Some(c) = f.center_phi_rad {
                            assert!(contains_cyclic(phi_min_rad, phi_max_rad, c), "{label}");
                            if centers_enclosed == 1 {
                                assert_eq!(center_phi_rad, Some(c), "{label}");
                            }
                        } else {
                            assert_eq!(centers_enclosed, 2, "{label}");
                        }
                    }
                    (_, orbit) => panic!("{label}: E = {}: {orbit:?}", s.energy),
                }
            }
        }
    }
}

#[test]
fn samples_agree_with_the_period_measured_by_integration() {
    let mut worst: f64 = 0.0;
    for preset in Preset::ALL {
        let p = from_params(&preset.params());
        for f in p.orbit_families() {
            let samples = p.period_energy_samples(&f, 16);
            for s in [samples[1], samples[8], samples[14]] {
                let rotation = f.kind == FamilyKind::Rotation;
                let t = integrated_period(p.coefficients, s.start, rotation);
                let rel = (t - s.period_s).abs() / t;
                worst = worst.max(rel);
                assert!(
                    rel < 1e-6,
                    "{}: {}: E = {}: T(E) = {} vs integration {t}",
                    preset.name(),
                    family_label(&f),
                    s.energy,
                    s.period_s
                );
            }
        }
    }
    println!("worst relative difference from integration: {worst:.1e}");
}

/// How many times per period the orbit of `family` just inside its end at the separatrix
/// energy `e_s` passes near a saddle, and 1/√|V''| there, summed: counted from where the
/// orbit's turning points lie, independently of the library's own coefficient.
fn expected_log_coefficient(p: &PhasePortrait, f: &OrbitFamily, start: State, e_s: f64) -> f64 {
    let merge = 1e-9 * p.coefficients.scale();
    let saddles: Vec<_> = p
        .equilibria
        .saddles()
        .filter(|s| (s.energy - e_s).abs() <= merge)
        .collect();
    let passages = |phi: f64| -> f64 {
        match p.classify(start) {
            Orbit::Rotation { .. } => 1.0,
            Orbit::Libration {
                phi_min_rad,
                phi_max_rad,
                ..
            } => {
                let near = 2e-3;
                let at_ends = [phi_min_rad, phi_max_rad]
                    .iter()
                    .filter(|&&end| cyclic_distance(end, phi) < near)
                    .count() as f64;
                if at_ends > 0.0 {
                    at_ends
                } else if contains_cyclic(phi_min_rad, phi_max_rad, phi) {
                    2.0
                } else {
                    0.0
                }
            }
            other => panic!("{}: {other:?}", family_label(f)),
        }
    };
    saddles
        .iter()
        .map(|s| passages(s.phi_rad) / (-s.v2).sqrt())
        .sum()
}

#[test]
fn the_period_diverges_logarithmically_at_each_separatrix() {
    let mut checked = 0;
    for (name, p) in portraits() {
        for f in p.orbit_families() {
            let samples = p.period_energy_samples(&f, N);
            // The end at energy_max (the last samples) and at energy_min (the first).
            let ends = [
                (f.energy_max, f.log_coefficient_max_s, N - 1),
                (Some(f.energy_min), f.log_coefficient_min_s, 0),
            ];
            for (e_s, coefficient, a) in ends {
                let (Some(e_s), Some(coefficient)) = (e_s, coefficient) else {
                    continue;
                };
                let expected = expected_log_coefficient(&p, &f, samples[a].start, e_s);
                let rel = (coefficient - expected).abs() / expected;
                assert!(
                    rel < 1e-12,
                    "{name}: {}: coefficient {coefficient} vs {expected}",
                    family_label(&f)
                );
                // T ≈ −C ln|E − E_s| + const over the last decade.
                // The nearest sample inward that is a decade further from E_s.
                let log_distance = |s: &PeriodSample| (s.energy - e_s).abs().ln();
                let sa = samples[a];
                let la = log_distance(&sa);
                let inward: Vec<usize> = if a == 0 {
                    (1..N).collect()
                } else {
                    (0..a).rev().collect()
                };
                let b = inward
                    .into_iter()
                    .find(|&i| log_distance(&samples[i]) - la >= 10f64.ln())
                    .unwrap();
                let sb = samples[b];
                let lb = log_distance(&sb);
                let slope = -(sa.period_s - sb.period_s) / (la - lb);
                let rel = (slope - expected).abs() / expected;
                println!(
                    "{name}: {}: C = {expected:.9} s, slope {slope:.9}, rel {rel:.1e}",
                    family_label(&f)
                );
                // The next term of T(E) is of relative order (δ/w) ln(δ/w), δ = |E − E_s|, w
                // the distance to the nearest other critical energy: tiny for the presets, not
                // next to a shallow lobe.
                let scale = p.coefficients.scale();
                let w = p
                    .equilibria
                    .iter()
                    .map(|q| (q.energy - e_s).abs())
                    .filter(|&d| d > 1e-9 * scale)
                    .fold(scale, f64::min);
                let ratio = (sb.energy - e_s).abs() / w;
                let tol = 1e-5 + ratio * ratio.ln().abs();
                assert!(rel < tol, "{name}: {}: slope {slope}", family_label(&f));
                checked += 1;
            }
        }
    }
    assert!(checked >= 20, "{checked}");
}

#[test]
fn librations_tend_to_the_small_oscillation_period_at_each_centre() {
    for (name, p) in portraits() {
        let centres = p.equilibria.centers().count();
        let families = p.orbit_families();
        let with_limit: Vec<_> = families
            .iter()
            .filter(|f| f.small_oscillation_period_s.is_some())
            .collect();
        assert_eq!(with_limit.len(), centres, "{name}");
        for f in with_limit {
            let centre = f.center_phi_rad.unwrap();
            let t0 = TAU / p.coefficients.potential_d2(centre).sqrt();
            let limit = f.small_oscillation_period_s.unwrap();
            assert!((limit - t0).abs() <= 1e-14 * t0, "{name}: {limit} vs {t0}");
            // The lowest sample: T0 with its second-order correction (Landau & Lifshitz §28),
            // which is itself tiny there.
            let first = p.period_energy_samples(f, N)[0];
            let (v2, v3, v4) = (
                p.coefficients.potential_d2(centre),
                p.coefficients.potential_d3(centre),
                p.coefficients.potential_d4(centre),
            );
            let amplitude_sq = 2.0 * (first.energy - f.energy_min) / v2;
            let shift = (v4 / (16.0 * v2) - 5.0 * v3 * v3 / (48.0 * v2 * v2)) * amplitude_sq;
            assert!(shift.abs() < 1e-6, "{name}: {shift}");
            let expected = t0 / (1.0 + shift);
            let rel = (first.period_s - expected).abs() / t0;
            println!(
                "{name}: T0 = {t0:.12} s, lowest sample {:.12} s, correction {shift:.1e}, rel {rel:.1e}",
                first.period_s
            );
            assert!(rel < 1e-10, "{name}: T = {} vs {expected}", first.period_s);
        }
    }
}

#[test]
fn the_families_tile_the_energy_axis_without_gaps_or_overlaps() {
    for (name, p) in portraits() {
        let c = p.coefficients;
        let scale = c.scale();
        let families = p.orbit_families();
        let v_min = p
            .equilibria
            .iter()
            .map(|e| e.energy)
            .fold(f64::INFINITY, f64::min);
        let v_top = p.max_potential().unwrap();
        let phis: Vec<f64> = (0..2000)
            .map(|k| -PI + TAU * (k as f64 + 0.5) / 2000.0)
            .collect();
        let n_energies = 200;
        for j in 1..n_energies {
            let e = v_min + (v_top + 0.5 * scale - v_min) * j as f64 / n_energies as f64;
            let near_separatrix = p
                .equilibria
                .iter()
                .filter(|q| q.kind != EquilibriumKind::Center)
                .any(|q| (q.energy - e).abs() <= 1e-6 * scale);
            if near_separatrix {
                continue;
            }
            let holding: Vec<&OrbitFamily> =
                families.iter().filter(|f| f.contains_energy(e)).collect();
            if e > v_top {
                let dirs: Vec<_> = holding.iter().map(|f| (f.kind, f.direction)).collect();
                assert_eq!(
                    dirs,
                    [
                        (FamilyKind::Rotation, Some(1)),
                        (FamilyKind::Rotation, Some(-1))
                    ],
                    "{name}: E = {e}"
                );
                continue;
            }
            let wells: Vec<(f64, f64)> = holding
                .iter()
                .map(|f| {
                    assert_eq!(f.kind, FamilyKind::Libration, "{name}: E = {e}");
                    match p.classify(f.start_state(e).unwrap()) {
                        Orbit::Libration {
                            phi_min_rad,
                            phi_max_rad,
                            ..
                        } => (phi_min_rad, phi_max_rad),
                        other => panic!("{name}: E = {e}: {other:?}"),
                    }
                })
                .collect();
            for &phi in &phis {
                let v = c.potential(phi);
                if (v - e).abs() <= 1e-6 * scale {
                    continue;
                }
                let count = wells
                    .iter()
                    .filter(|&&(lo, hi)| contains_cyclic(lo, hi, phi))
                    .count();
                let expected = usize::from(v < e);
                assert_eq!(count, expected, "{name}: E = {e}, φ = {phi}: {wells:?}");
            }
        }
    }
}

#[test]
fn cli_prints_the_families_with_their_samples() {
    let v = json(&[
        "period-energy",
        "--preset",
        "tilted-eight",
        "--samples",
        "3",
    ]);
    assert_eq!(
        keys(&v),
        [
            "families",
            "separatrix_energies",
            "small_oscillation_periods"
        ]
    );
    let p = from_params(&Preset::TiltedEight.params());
    let seps: Vec<f64> = v["separatrix_energies"]
        .as_array()
        .unwrap()
        .iter()
        .map(num)
        .collect();
    assert_eq!(seps, p.separatrix_energies.as_slice());
    let small = v["small_oscillation_periods"].as_array().unwrap();
    assert_eq!(small.len(), 2);
    for s in small {
        assert_eq!(keys(s), ["center_phi", "period_s"]);
        let t0 = TAU / p.coefficients.potential_d2(num(&s["center_phi"])).sqrt();
        assert!((num(&s["period_s"]) - t0).abs() < 1e-12 * t0);
    }
    let families = v["families"].as_array().unwrap();
    let kinds: Vec<(&str, bool, Option<i64>)> = families
        .iter()
        .map(|f| {
            (
                f["kind"].as_str().unwrap(),
                f["center_phi"].is_number(),
                f["direction"].as_i64(),
            )
        })
        .collect();
    assert_eq!(
        kinds,
        [
            ("libration", true, None),
            ("libration", true, None),
            ("libration", false, None),
            ("rotation", false, Some(1)),
            ("rotation", false, Some(-1)),
        ]
    );
    for (f, lib) in families.iter().zip(p.orbit_families()) {
        assert_eq!(
            keys(f),
            [
                "center_phi",
                "direction",
                "energy_max",
                "energy_min",
                "kind",
                "samples"
            ]
        );
        assert_eq!(num(&f["energy_min"]), lib.energy_min);
        assert_eq!(f["energy_max"].as_f64(), lib.energy_max);
        let samples = f["samples"].as_array().unwrap();
        assert_eq!(samples.len(), 3);
        for (s, want) in samples.iter().zip(p.period_energy_samples(&lib, 3)) {
            assert_eq!(keys(s), ["energy", "period_s"]);
            assert_eq!(num(&s["energy"]), want.energy);
            assert_eq!(num(&s["period_s"]), want.period_s);
        }
    }
    // The default is 64 per family.
    let v = json(&["period-energy", "--preset", "heavy-pendulum"]);
    for f in v["families"].as_array().unwrap() {
        assert_eq!(f["samples"].as_array().unwrap().len(), 64);
    }
}

#[test]
fn cli_refuses_bad_input_with_one_line_naming_the_flag_and_range() {
    for bad in ["1", "0", "-3", "10001", "2.5", "many", "nan", "1e300"] {
        let out = run(&["period-energy", "--samples", bad]);
        assert_eq!(out.status.code(), Some(2), "--samples {bad}");
        assert!(out.stdout.is_empty());
        let err = String::from_utf8(out.stderr).unwrap();
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(
            err.contains("--samples") && err.contains("[2, 10000]"),
            "--samples {bad}: {err}"
        );
    }
    let out = run(&["period-energy", "--omega2", "1e9"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).unwrap();
    assert_eq!(err.trim_end().lines().count(), 1, "{err}");
    assert!(err.contains("--omega2"), "{err}");
}

#[test]
fn cli_constant_potential_gives_free_rotations() {
    let v = json(&[
        "period-energy",
        "--e",
        "0",
        "--omega2",
        "0",
        "--samples",
        "4",
    ]);
    assert_eq!(v["separatrix_energies"].as_array().unwrap().len(), 0);
    let families = v["families"].as_array().unwrap();
    assert_eq!(families.len(), 2);
    for f in families {
        assert_eq!(f["kind"], "rotation");
        assert_eq!(num(&f["energy_min"]), 0.0);
        assert!(f["energy_max"].is_null());
        for s in f["samples"].as_array().unwrap() {
            let free = TAU / (2.0 * num(&s["energy"])).sqrt();
            assert!((num(&s["period_s"]) - free).abs() < 1e-12 * free);
        }
    }
}

proptest::proptest! {
    #![proptest_config(proptest::prelude::ProptestConfig::with_cases(500))]

    /// Over the whole allowed parameter range: the families end in the rotations, their ranges
    /// chain (each libration's top is a separatrix energy or the top of V), and every sample
    /// is finite, in its family, of its energy, and the period of its own start state.
    #[test]
    fn families_hold_over_the_whole_parameter_range(params in common::params::any_params()) {
        let p = from_params(&params);
        let scale = p.coefficients.scale();
        let families = p.orbit_families();
        let rotations: Vec<_> = families
            .iter()
            .filter(|f| f.kind == FamilyKind::Rotation)
            .map(|f| f.direction)
            .collect();
        proptest::prop_assert_eq!(rotations, [Some(1), Some(-1)]);
        for f in &families {
            for s in p.period_energy_samples(f, 8) {
                proptest::prop_assert!(s.period_s.is_finite() && s.period_s > 0.0);
                proptest::prop_assert!(f.contains_energy(s.energy));
                let e = p.coefficients.energy(s.start);
                proptest::prop_assert!((e - s.energy).abs() <= 1e-12 * scale.max(s.energy.abs()));
                proptest::prop_assert_eq!(p.period_s(s.start), Some(s.period_s));
                let kind_matches = matches!(
                    (f.kind, p.classify(s.start)),
                    (FamilyKind::Libration, Orbit::Libration { .. })
                        | (FamilyKind::Rotation, Orbit::Rotation { .. })
                );
                proptest::prop_assert!(kind_matches, "{:?} at E = {}", f, s.energy);
            }
        }
    }
}
