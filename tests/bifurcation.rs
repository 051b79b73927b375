//! Transitions against one parameter (issue 10): where the analytic conditions of physics.md §4
//! put them (the pitchfork at λ = ±1, the fold on the astroid), none where k_c changes sign or V
//! is constant, and, for random parameters, the count constant between them and changing across.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

mod common;

use std::f64::consts::PI;

use gyrorotor::physics::{
    Coefficients, ParamField, ParamSweep, ParamValues, Params, Preset, Transition, TransitionKind,
    astroid_excess, lambda_fold, wrap_angle,
};
use proptest::prelude::*;

fn params(values: ParamValues) -> Params {
    Params::new(values).unwrap()
}

fn transitions(base: Params, field: ParamField, from: f64, to: f64) -> Vec<Transition> {
    ParamSweep::new(base, field)
        .unwrap()
        .transitions(from, to)
        .unwrap()
}

fn relative_error(x: f64, exact: f64) -> f64 {
    ((x - exact) / exact).abs()
}

/// 4 e sin β / (r² N) [1/m] with N = (4e² sin²β − r² cos²β) / r² (physics.md §2): ψ = this · a
/// and λ = this · g / ω2².
fn geometric_over_n(p: &Params) -> f64 {
    let (s, c) = p.beta_rad().sin_cos();
    let (e, r) = (p.e_m(), p.r_m());
    let n = (4.0 * e * e * s * s - r * r * c * c) / (r * r);
    4.0 * e * s / (r * r * n)
}

/// V'(φ*) = V''(φ*) = 0 at the reported point, to rounding, and the kind agrees with V'''.
fn assert_degenerate(sweep_base: Params, field: ParamField, t: &Transition) {
    let c = Coefficients::from_params(&sweep_base.with(field, t.value).unwrap());
    let scale = c.scale();
    assert!(
        c.potential_d1(t.phi_rad).abs() < 1e-11 * scale,
        "{t:?}: {c:?}"
    );
    assert!(
        c.potential_d2(t.phi_rad).abs() < 1e-11 * scale,
        "{t:?}: {c:?}"
    );
    let v3 = c.potential_d3(t.phi_rad).abs() / scale;
    match t.kind {
        TransitionKind::Pitchfork => assert!(v3 < 1e-9, "{t:?}: V''' = {v3:e}"),
        TransitionKind::Fold => assert!(v3 > 1e-9, "{t:?}: V''' = {v3:e}"),
    }
    assert_ne!(t.count_below, t.count_above);
}

#[test]
fn pitchfork_of_the_figure_eight_in_omega2() {
    let base = Preset::FigureEight.params(); // a = 0
    let (e, r, g) = (base.e_m(), base.r_m(), base.g_m_per_s2());
    let (s, c) = base.beta_rad().sin_cos();
    // λ = 1 ⇔ ω2² = g e sin β / (e² sin²β − r² cos²β / 4) (physics.md §4).
    let exact = (g * e * s / (e * e * s * s - r * r * c * c / 4.0)).sqrt();
    assert!((exact - 33.66).abs() < 0.01, "{exact}");
    let found = transitions(base, ParamField::Omega2, 0.0, 100.0);
    assert_eq!(found.len(), 1, "{found:?}");
    let t = found[0];
    assert_eq!(t.kind, TransitionKind::Pitchfork);
    assert!(
        relative_error(t.value, exact) < 1e-13,
        "{} vs {exact}",
        t.value
    );
    assert_eq!(t.phi_rad, 0.0);
    assert_eq!((t.count_below, t.count_above), (2, 4));
    assert_degenerate(base, ParamField::Omega2, &t);
    // Both signs of ω2 (k_c, k_a ∝ ω2²): mirror-image pitchforks.
    let both = transitions(base, ParamField::Omega2, -100.0, 100.0);
    let values: Vec<f64> = both.iter().map(|t| t.value).collect();
    assert_eq!(values.len(), 2, "{both:?}");
    assert!(relative_error(values[0], -exact) < 1e-13 && relative_error(values[1], exact) < 1e-13);
    assert_eq!((both[0].count_below, both[0].count_above), (4, 2));
}

#[test]
fn separatrix_energies_split_at_the_pitchfork() {
    // a = 0: the saddle at π has E = +k_g throughout; past λ = 1 the new saddle at 0 adds
    // E = −k_g (the figure eight nested in the outer loop, physics.md §4).
    let base = Preset::FigureEight.params();
    let sweep = ParamSweep::new(base, ParamField::Omega2).unwrap();
    let values = [20.0, 30.0, 33.6, 33.7, 40.0, 60.0];
    let mut energies = Vec::new();
    sweep
        .separatrix_energies_into(&values, &mut energies)
        .unwrap();
    for (&w, e) in values.iter().zip(&energies) {
        let k_g = sweep.coefficients_at(w).unwrap().k_g;
        let expected: &[f64] = if w < 33.66 { &[k_g] } else { &[-k_g, k_g] };
        assert_eq!(e.as_slice().len(), expected.len(), "ω2 = {w}: {e:?}");
        for (x, y) in e.as_slice().iter().zip(expected) {
            assert!(
                (x - y).abs() < 1e-12 * k_g,
                "ω2 = {w}: {e:?} vs {expected:?}"
            );
        }
    }
}

#[test]
fn fold_of_the_tilted_eight_in_omega2_at_fixed_psi() {
    for a_m in [5e-4, -5e-4, 2e-3, 1e-7] {
        let base = params(ParamValues {
            a_m,
            ..Preset::TiltedEight.params().values()
        });
        let k = geometric_over_n(&base);
        let psi = k * a_m; // independent of ω2
        // λ = k g / ω2² = λ_fold(ψ) = (1 − |ψ|^{2/3})^{3/2}.
        let exact = (k * base.g_m_per_s2() / lambda_fold(psi).unwrap()).sqrt();
        let found = transitions(base, ParamField::Omega2, 1.0, 200.0);
        assert_eq!(found.len(), 1, "a = {a_m}: {found:?}");
        let t = found[0];
        assert_eq!(t.kind, TransitionKind::Fold, "a = {a_m}");
        assert!(
            relative_error(t.value, exact) < 1e-12,
            "a = {a_m}: {} vs {exact}",
            t.value
        );
        assert_eq!((t.count_below, t.count_above), (2, 4));
        // On the astroid λ = cos³φ*, ψ = −sin³φ*: φ* on the side opposite to a.
        let lambda = k * base.g_m_per_s2() / (t.value * t.value);
        let phi_exact = (-psi.cbrt()).atan2(lambda.cbrt());
        assert!(
            (t.phi_rad - phi_exact).abs() < 1e-12,
            "{t:?} vs {phi_exact}"
        );
        assert_degenerate(base, ParamField::Omega2, &t);
    }
}

#[test]
fn folds_in_a_at_fixed_lambda() {
    let base = Preset::FigureEight.params(); // ω2 = 40: λ < 1, inside at a = 0
    let k = geometric_over_n(&base);
    let w = base.omega2_rad_per_s();
    let lambda = k * base.g_m_per_s2() / (w * w);
    // |ψ|_fold = (1 − λ^{2/3})^{3/2} (the astroid is symmetric in λ and ψ), a = ψ / k.
    let exact = lambda_fold(lambda).unwrap() / k;
    let found = transitions(base, ParamField::A, -0.01, 0.01);
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(
        relative_error(found[0].value, -exact) < 1e-12,
        "{found:?} vs ±{exact}"
    );
    assert!(
        relative_error(found[1].value, exact) < 1e-12,
        "{found:?} vs ±{exact}"
    );
    assert_eq!((found[0].count_below, found[0].count_above), (2, 4));
    assert_eq!((found[1].count_below, found[1].count_above), (4, 2));
    for t in &found {
        assert_eq!(t.kind, TransitionKind::Fold);
        assert_degenerate(base, ParamField::A, t);
    }
    // Just past the pitchfork (λ = 1 − 1e-6) the two folds are ±5e-10 in ψ apart, far inside
    // one grid cell: found all the same (a = 0, where G has its cusp, is a scanning node).
    let w_pf = (k * base.g_m_per_s2()).sqrt();
    let near = params(ParamValues {
        omega2_rad_per_s: w_pf * (1.0 + 5e-7),
        ..base.values()
    });
    let lambda = k * near.g_m_per_s2() / (near.omega2_rad_per_s().powi(2));
    let exact = lambda_fold(lambda).unwrap() / k;
    assert!(exact < 1e-8, "{exact}");
    let found = transitions(near, ParamField::A, -1.0, 1.0);
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(
        relative_error(found[1].value, exact) < 1e-6,
        "{found:?} vs ±{exact}"
    );
}

#[test]
fn pitchfork_of_the_double_figure_eight_at_lambda_minus_one() {
    let base = Preset::DoubleFigureEight.params(); // N < 0: Ω² < 0
    let k = geometric_over_n(&base);
    assert!(k < 0.0);
    // λ = k g / ω2² = −1.
    let exact = (-k * base.g_m_per_s2()).sqrt();
    let found = transitions(base, ParamField::Omega2, 0.5, 50.0);
    assert_eq!(found.len(), 1, "{found:?}");
    let t = found[0];
    assert_eq!(t.kind, TransitionKind::Pitchfork);
    assert!(
        relative_error(t.value, exact) < 1e-13,
        "{} vs {exact}",
        t.value
    );
    assert_eq!(t.phi_rad, -PI); // π, in [−π, π)
    assert_eq!((t.count_below, t.count_above), (2, 4));
    assert_degenerate(base, ParamField::Omega2, &t);
}

#[test]
fn pitchfork_at_the_other_vertex_where_g_vanishes() {
    // g = 0: λ = 0, and |ψ| = 1 is a vertex of the astroid (φ → π − φ symmetry).
    let base = params(ParamValues {
        g_m_per_s2: 0.0,
        ..Preset::FigureEight.params().values()
    });
    let exact = 1.0 / geometric_over_n(&base);
    let found = transitions(base, ParamField::A, -1.0, 1.0);
    assert_eq!(found.len(), 2, "{found:?}");
    for (t, sign) in found.iter().zip([-1.0, 1.0]) {
        assert_eq!(t.kind, TransitionKind::Pitchfork, "{t:?}");
        assert!(
            relative_error(t.value, sign * exact) < 1e-13,
            "{t:?} vs {exact}"
        );
        assert!((t.phi_rad.abs() - PI / 2.0).abs() < 1e-12, "{t:?}");
        assert_degenerate(base, ParamField::A, t);
    }
    // At the vertex itself (ψ = 1 to rounding for every ω2) the family lies on the astroid:
    // no sign of G, no transitions, however rounding falls.
    let on_vertex = base.with(ParamField::A, found[1].value).unwrap();
    assert!(transitions(on_vertex, ParamField::Omega2, -50.0, 50.0).is_empty());
    let edge = params(ParamValues {
        e_m: 1000.0,
        r_m: 1e-6,
        beta_deg: 90.0,
        a_m: 1000.0, // ψ = 4 a e / (r² (2e/r)²) = a / e = 1
        ..base.values()
    });
    assert!(transitions(edge, ParamField::Omega2, -1e-3, 1e-3).is_empty());
}

#[test]
fn no_spurious_transition_where_k_c_changes_sign() {
    // β through atan(r/2e): λ, ψ pass through infinity, two equilibria on both sides.
    let base = Preset::TiltedPendulum.params();
    let beta_zero = (base.r_m() / (2.0 * base.e_m())).atan().to_degrees();
    let sweep = ParamSweep::new(base, ParamField::Beta).unwrap();
    assert!(sweep.transitions(50.0, 60.0).unwrap().is_empty());
    let mut values: Vec<f64> = (0..=1000).map(|i| 50.0 + 0.01 * f64::from(i)).collect();
    values.push(beta_zero);
    let mut eq = Vec::new();
    sweep.equilibria_into(&values, &mut eq).unwrap();
    assert!(eq.iter().all(|e| e.len() == 2));
    // With a = 0 the only transitions are the two pitchforks at λ = ±1, one on each side.
    let base = params(ParamValues {
        a_m: 0.0,
        omega2_rad_per_s: 40.0,
        ..base.values()
    });
    let found = transitions(base, ParamField::Beta, 1.0, 89.0);
    let lambdas: Vec<f64> = found
        .iter()
        .map(|t| {
            let c = Coefficients::from_params(&base.with(ParamField::Beta, t.value).unwrap());
            c.lambda().unwrap()
        })
        .collect();
    assert_eq!(found.len(), 2, "{found:?}");
    assert!((lambdas[0] + 1.0).abs() < 1e-12 && (lambdas[1] - 1.0).abs() < 1e-12);
    assert!(found[0].value < beta_zero && beta_zero < found[1].value);
    for t in &found {
        assert_eq!(t.kind, TransitionKind::Pitchfork);
        assert_degenerate(base, ParamField::Beta, t);
    }
}

#[test]
fn a_constant_potential_is_no_transition() {
    // ω2 = g = 0: V ≡ 0 for every a. e = 0, β = 90°: V ≡ 0 for every ω2.
    let still = params(ParamValues {
        omega2_rad_per_s: 0.0,
        g_m_per_s2: 0.0,
        ..Preset::TiltedEight.params().values()
    });
    assert!(transitions(still, ParamField::A, -1.0, 1.0).is_empty());
    let flat = params(ParamValues {
        e_m: 0.0,
        beta_deg: 90.0,
        ..Preset::FigureEight.params().values()
    });
    assert!(transitions(flat, ParamField::Omega2, -50.0, 50.0).is_empty());
    // g = 0, |ψ| < 1: four equilibria for every ω2 ≠ 0, none isolated at ω2 = 0.
    let weightless = params(ParamValues {
        g_m_per_s2: 0.0,
        ..Preset::TiltedEight.params().values()
    });
    assert!(transitions(weightless, ParamField::Omega2, -50.0, 50.0).is_empty());
    let mut eq = Vec::new();
    ParamSweep::new(weightless, ParamField::Omega2)
        .unwrap()
        .equilibria_into(&[-1.0, 0.0, 1.0], &mut eq)
        .unwrap();
    let counts: Vec<usize> = eq.iter().map(|e| e.len()).collect();
    assert_eq!(counts, [4, 0, 4]);
}

#[test]
fn transitions_at_the_ends_are_outside_the_open_interval() {
    let base = Preset::FigureEight.params();
    let t = transitions(base, ParamField::Omega2, 0.0, 100.0)[0];
    let after = transitions(base, ParamField::Omega2, t.value, 100.0);
    let before = transitions(base, ParamField::Omega2, 0.0, t.value);
    let near = |v: &Vec<Transition>| v.iter().all(|u| relative_error(u.value, t.value) < 1e-15);
    assert!(near(&after) && near(&before));
    // At most one of the two can see it (to rounding, G may change sign a bit inside).
    assert!(after.len() + before.len() <= 1, "{after:?} {before:?}");
    // The full ranges: e over [0, 1000] m and β over [0°, 90°] for the tilted eight.
    for field in [
        ParamField::E,
        ParamField::Beta,
        ParamField::R,
        ParamField::G,
    ] {
        let base = Preset::TiltedEight.params();
        let range = field.range();
        for t in transitions(base, field, range.min, range.max) {
            assert!(t.value > range.min && t.value < range.max);
            assert_degenerate(base, field, &t);
        }
    }
}

/// Discs like the presets' (e, r ~ cm, β about the k_c = 0 skew, a ~ mm, ω2 about the
/// pitchfork): where folds and pitchforks are.
fn typical_params() -> impl Strategy<Value = Params> {
    (
        0.005f64..0.08,
        0.05f64..0.2,
        prop_oneof![20.0f64..89.0, Just(60.0)],
        prop_oneof![Just(0.0), -0.01f64..0.01, -1e-5f64..1e-5],
        -80.0f64..80.0,
        prop_oneof![Just(0.0), 0.0f64..20.0],
    )
        .prop_map(|(e_m, r_m, beta_deg, a_m, omega2_rad_per_s, g_m_per_s2)| {
            params(ParamValues {
                e_m,
                r_m,
                beta_deg,
                a_m,
                omega2_rad_per_s,
                g_m_per_s2,
                ..Preset::FigureEight.params().values()
            })
        })
}

/// The swept field and an interval about the base value: from 1e-6 to 1e4 wide on each side,
/// clamped to the field's range.
fn sweep_case() -> impl Strategy<Value = (Params, ParamField, f64, f64)> {
    (
        prop_oneof![common::params::any_params(), typical_params()],
        0usize..6,
        -6.0f64..4.0,
        -6.0f64..4.0,
    )
        .prop_filter_map("an empty interval", |(p, i, below, above)| {
            let field = ParamField::MOTION[i];
            let range = field.range();
            let v = p.get(field);
            let scale = v.abs().max(1e-3);
            let from = (v - scale * 10f64.powf(below)).max(range.min);
            let to = (v + scale * 10f64.powf(above)).min(range.max);
            (from < to).then_some((p, field, from, to))
        })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]
    #[test]
    fn the_count_is_constant_between_transitions_and_changes_across(
        (base, field, from, to) in sweep_case()
    ) {
        let sweep = ParamSweep::new(base, field).unwrap();
        let found = sweep.transitions(from, to).unwrap();
        let n = 1500;
        let values: Vec<f64> = (1..n).map(|i| from + (to - from) * f64::from(i) / f64::from(n)).collect();
        let mut eq = Vec::new();
        sweep.equilibria_into(&values, &mut eq).unwrap();
        for w in found.windows(2) {
            prop_assert!(w[0].value < w[1].value, "{found:?}");
            prop_assert_eq!(w[0].count_above, w[1].count_below, "{:?}", found);
        }
        let mut first_count: Option<usize> = None;
        for (&p, e) in values.iter().zip(&eq) {
            let c = sweep.coefficients_at(p).unwrap();
            // Next to the astroid (the ranges' ends touch a vertex) or where V is constant the
            // count is not defined: within δ of a pitchfork its three roots are √δ apart and V'
            // between them is ~δ^{3/2}, below the root finder's rounding level (1e-13) for
            // δ ≲ 1e-9, so they are one root there.
            if astroid_excess(&c).abs() < 1e-7 || c.potential_is_constant() {
                continue;
            }
            let above = found.partition_point(|t| t.value < p);
            let expected = match (above.checked_sub(1), found.get(above)) {
                (Some(i), _) => found[i].count_above,
                (None, Some(t)) => t.count_below,
                (None, None) => *first_count.get_or_insert(e.len()),
            };
            prop_assert_eq!(e.len(), expected, "{} = {} ({:?}): {:?}", field, p, c, found);
            // Continued along the sweep, the same equilibria as found afresh.
            let fresh = c.equilibria();
            prop_assert_eq!(e.len(), fresh.len());
            // (as points of the circle: a root next to π may be listed at either end).
            for x in e.iter() {
                prop_assert!(
                    fresh.iter().any(|y| wrap_angle(x.phi_rad - y.phi_rad).abs() < 1e-12 && x.kind == y.kind),
                    "{:?} vs {:?}", e, fresh
                );
            }
        }
        for t in &found {
            prop_assert!(t.value > from && t.value < to);
            let c = sweep.coefficients_at(t.value).unwrap();
            prop_assert!(c.potential_d1(t.phi_rad).abs() < 1e-10 * c.scale(), "{t:?}: {c:?}");
            // Located to a few units in the last place: G (negative where there are four
            // equilibria) has the sides' signs 64 ulp either way, to G's own rounding (a sum
            // of O(1) terms: a few ulp of 1, 4ε). Where G turns slowly (a fold in ω2 at
            // ω2 = 52 of a disc 1000 m out with r = 1 µm, the case CI's seed
            // 267225484469585638 drew: G = −1.1e-16 64 ulp below it) both sides are within
            // that rounding, and no sign can place it closer. (V''(φ*) itself need not be
            // small: next to k_c = 0 with ω2 = 1e4 one ulp of β moves k_c by 1e-8 of itself.)
            const G_ROUNDING: f64 = 4.0 * f64::EPSILON;
            let ulps = 64.0 * f64::EPSILON * t.value.abs();
            let side = |p: f64| astroid_excess(&sweep.coefficients_at(p.clamp(from, to)).unwrap());
            let (below, above) = (side(t.value - ulps), side(t.value + ulps));
            let agrees = |g: f64, count: usize| {
                if count == 4 { g <= G_ROUNDING } else { g >= -G_ROUNDING }
            };
            prop_assert!(agrees(below, t.count_below) && agrees(above, t.count_above), "{t:?}: G = {below:e}, {above:e}");
        }
    }
}
