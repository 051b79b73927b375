//! The free support (physics.md §7): the equations of motion against a Lagrangian built from
//! the rigid body's kinematics, the invariants, the J2 → ∞ limit, the reduced system's
//! relative equilibria and their stability, and the live integrator's order.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use glam::{DMat3, DVec3};
use gyrorotor::physics::free_support::{
    DEFAULT_J2_KG_M2, Dop853Free, FreeState, FreeSupport, integrate_free_samples, invariant_drift,
};
use gyrorotor::physics::geometry::{
    centre_in_support, inertia_about_centre_disc, support_from_disc,
};
use gyrorotor::physics::integrators::{
    AdaptiveOptions, Gauss4, free_substeps_per_tick, integrate_free_symplectic_samples,
    integrate_samples,
};
use gyrorotor::physics::reduced::{ReducedOrbit, ReducedSystem};
use gyrorotor::physics::{Coefficients, EquilibriumKind, ParamValues, Params, Preset, State};
use proptest::prelude::*;

/// The kinetic energy of the disc [J] at φ1 with rates (φ1', φ2'), from the rigid body's
/// kinematics alone (no §7 formula): in the support frame, which turns at φ2' about z,
/// v_C = φ2' ẑ × C + φ1' x̂ × (C − P), ω = φ1' x̂ + φ2' ẑ, T = ½ m v_C² + ½ ω · I_C ω with
/// I_C rotated from disc coordinates by Rx(φ1); plus the support's ½ J2 φ2'².
fn kinetic_from_kinematics(p: &Params, j2: f64, phi1: f64, w1: f64, w2: f64) -> f64 {
    let c = centre_in_support(p, phi1);
    let pierce = support_from_disc(p, phi1).transform_point3(DVec3::ZERO);
    let v = w2 * DVec3::Z.cross(c) + w1 * DVec3::X.cross(c - pierce);
    let rot = DMat3::from_rotation_x(phi1);
    let inertia = rot * inertia_about_centre_disc(p) * rot.transpose();
    let omega = DVec3::new(w1, 0.0, w2);
    0.5 * p.m_kg() * v.length_squared() + 0.5 * omega.dot(inertia * omega) + 0.5 * j2 * w2 * w2
}

/// m g z_C [J] from the kinematics.
fn potential_from_kinematics(p: &Params, phi1: f64) -> f64 {
    p.m_kg() * p.g_m_per_s2() * centre_in_support(p, phi1).z
}

/// The mass matrix from the kinetic energy by polarisation (exact: T is quadratic in the
/// rates).
fn mass_matrix(p: &Params, j2: f64, phi1: f64) -> [[f64; 2]; 2] {
    let mut m = disc_mass_matrix(p, phi1);
    m[1][1] += j2;
    m
}

/// The disc's part of the mass matrix (the one that depends on φ1: differentiated apart from
/// the constant J2, whose rounding would swamp a small Jzz').
fn disc_mass_matrix(p: &Params, phi1: f64) -> [[f64; 2]; 2] {
    let t = |w1, w2| kinetic_from_kinematics(p, 0.0, phi1, w1, w2);
    let m11 = 2.0 * t(1.0, 0.0);
    let m22 = 2.0 * t(0.0, 1.0);
    let m12 = t(1.0, 1.0) - t(1.0, 0.0) - t(0.0, 1.0);
    [[m11, m12], [m12, m22]]
}

/// The step of [`derivative`].
const FD_STEP: f64 = 1e-3;

/// d/dφ of f at x, by Richardson-extrapolated central differences (error O(h⁴); rounding:
/// each of f's values off by ε |f| gives about 3 ε |f| / h).
fn derivative(f: impl Fn(f64) -> f64, x: f64) -> f64 {
    let h = FD_STEP;
    let central = |h: f64| (f(x + h) - f(x - h)) / (2.0 * h);
    (4.0 * central(0.5 * h) - central(h)) / 3.0
}

/// (φ1'', φ2'') from the Euler–Lagrange equations of L = T − V built above:
/// M q̈ = ∂L/∂q − (∂M/∂φ1 φ1') q̇, with ∂L/∂φ1 = ½ q̇ᵀ ∂M/∂φ1 q̇ − V', ∂L/∂φ2 = 0.
fn lagrangian_accelerations(p: &Params, j2: f64, y: &FreeState) -> (f64, f64) {
    let (phi, w1, w2) = (y.phi1_rad, y.dphi1_rad_per_s, y.dphi2_rad_per_s);
    let dm = |i: usize, j: usize| derivative(|x| disc_mass_matrix(p, x)[i][j], phi);
    let (d11, d12, d22) = (dm(0, 0), dm(0, 1), dm(1, 1));
    let dv = derivative(|x| potential_from_kinematics(p, x), phi);
    let quad = 0.5 * (d11 * w1 * w1 + 2.0 * d12 * w1 * w2 + d22 * w2 * w2);
    let r1 = quad - dv - w1 * (d11 * w1 + d12 * w2);
    let r2 = -w1 * (d12 * w1 + d22 * w2);
    let m = mass_matrix(p, j2, phi);
    let det = m[0][0] * m[1][1] - m[0][1] * m[0][1];
    (
        (m[1][1] * r1 - m[0][1] * r2) / det,
        (m[0][0] * r2 - m[0][1] * r1) / det,
    )
}

fn support(preset: Preset, j2: f64) -> FreeSupport {
    FreeSupport::new(preset.params(), j2).unwrap()
}

/// Parameters over the allowed ranges that matter here (lengths log-uniform over six decades
/// each, signs both ways, β over [0°, 90°], every m).
fn any_params() -> impl Strategy<Value = Params> {
    (
        -4.0..1.0f64,
        -3.0..1.0f64,
        0.0..=90.0f64,
        -1.0..1.0f64,
        -60.0..60.0f64,
        0.0..30.0f64,
        -9.0..9.0f64,
        -1.0..1.0f64,
    )
        .prop_map(|(le, lr, beta, a, w, g, lm, x0)| {
            Params::new(ParamValues {
                e_m: 10f64.powf(le),
                r_m: 10f64.powf(lr),
                beta_deg: beta,
                a_m: a * 10f64.powf(le),
                omega2_rad_per_s: w,
                g_m_per_s2: g,
                m_kg: 10f64.powf(lm),
                x0_m: x0 * 10f64.powf(lr),
            })
            .unwrap()
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// The 2×2 solve of §7 gives the accelerations of the Euler–Lagrange equations of the
    /// rigid body's own Lagrangian, to 1e-9 of their scale, at random parameters, J2 and
    /// states.
    #[test]
    fn equations_of_motion_match_the_lagrangian(
        p in any_params(),
        lj2 in -8.0..6.0f64,
        phi1 in -3.2..3.2f64,
        w1 in -30.0..30.0f64,
        w2 in -60.0..60.0f64,
    ) {
        let j2 = 10f64.powf(lj2) * p.m_kg();
        let Ok(free) = FreeSupport::new(p, j2.min(1e6)) else { return Ok(()); };
        let y = FreeState::new(phi1, 0.7, w1, w2);
        let (a1, a2) = free.accelerations(&y);
        let (l1, l2) = lagrangian_accelerations(&p, free.j2_kg_m2(), &y);
        // The scale: the accelerations the largest terms would give on their own.
        let inertia = free.inertia(phi1);
        let k_g = free.mgd_j() / inertia.i11;
        let scale1 = a1.abs() + k_g + (w1 * w1 + w2 * w2) * (inertia.jzz_d1.abs() + inertia.j12_d1.abs()) / inertia.i11;
        let scale2 = a2.abs() + (w1 * w1 + w2 * w2) * (inertia.jzz_d1.abs() + inertia.j12_d1.abs()) / inertia.k + scale1 * inertia.j12.abs() / inertia.k;
        // The reference's own error: its derivatives of the mass matrix carry the rounding of
        // the matrix itself, 3 ε |M| / h each (times 2 for f's own rounding), where |M| may be
        // far larger than its φ-dependent part (a disc far out on a long shaft): the
        // accelerations' share of it. (A case found at random: e = 1.6 mm, r = 1 m, β = 84°,
        // x0 = 0.75 m, φ1 = 0.0011, φ2' = 31.3: φ1'' −5.4554042037e-3 here, the reference
        // −5.4554040840e-3 at h = 1e-3, −5.4554042119e-3 at h = 1e-2: the reference moves.)
        let m_max = mass_matrix(&p, 0.0, phi1).iter().flatten().fold(0.0f64, |a, x| a.max(x.abs()));
        let fd = (w1 * w1 + w2 * w2) * 6.0 * f64::EPSILON * m_max / FD_STEP;
        let tol1 = 1e-9 * scale1 + fd / inertia.i11;
        let tol2 = 1e-9 * scale2 + fd / inertia.k + tol1 * inertia.j12.abs() / inertia.k;
        prop_assert!((a1 - l1).abs() <= tol1, "φ1'' {a1} vs {l1} (scale {scale1}, tolerance {tol1})");
        prop_assert!((a2 - l2).abs() <= tol2, "φ2'' {a2} vs {l2} (scale {scale2}, tolerance {tol2})");
        // The energy and p2 are the Lagrangian's.
        let m = mass_matrix(&p, free.j2_kg_m2(), phi1);
        let p2 = m[0][1] * w1 + m[1][1] * w2;
        let e = kinetic_from_kinematics(&p, free.j2_kg_m2(), phi1, w1, w2) + potential_from_kinematics(&p, phi1);
        prop_assert!((free.p2(&y) - p2).abs() <= 1e-12 * free.p2_scale(&y).max(1e-300));
        prop_assert!((free.energy_j(&y) - e).abs() <= 1e-12 * free.energy_scale_j(&y));
    }

    /// J12 / I11 = k_s cos φ1 with §9's k_s = 4 [e sin β (x0 + e cos β) + (r²/4) sin β cos β]
    /// / (r² D), written out here from §9.
    #[test]
    fn j12_over_i11_is_k_s_cos_phi(p in any_params(), phi in -3.2..3.2f64) {
        let free = FreeSupport::new(p, 1.0).unwrap();
        let (sb, cb) = p.beta_rad().sin_cos();
        let (e, r, x0) = (p.e_m(), p.r_m(), p.x0_m());
        let d_big = (4.0 * e * e * sb * sb + r * r * (1.0 + sb * sb)) / (r * r);
        let k_s = 4.0 * (e * sb * (x0 + e * cb) + 0.25 * r * r * sb * cb) / (r * r * d_big);
        let m = free.inertia(phi);
        let scale = 4.0 * (e * sb * (x0.abs() + e * cb) + 0.25 * r * r * sb * cb) / (r * r * d_big);
        prop_assert!((m.j12 / m.i11 - k_s * phi.cos()).abs() <= 1e-12 * scale.max(1e-300));
        prop_assert!((free.k_s() - k_s).abs() <= 1e-12 * scale.max(1e-300));
    }
}

/// The driven support's energy of §3 times I11 differs from the free support's E only by the
/// support's and the coupling terms: at φ1' = 0, E = ½ K ω2² − m g d cos φ and
/// I11 V(φ) = −m g d cos φ − ½ ω2² (Jzz(φ) − Jzz(0)) + const: Jzz is the centrifugal
/// potential. Checked as U_eff'' ↔ V'' below; here the rigid-body Jzz against §2's k_c, k_a.
#[test]
fn jzz_is_the_centrifugal_potential_of_section_2() {
    for preset in Preset::ALL {
        let free = support(preset, 1.0);
        let c = Coefficients::from_params(&preset.params());
        let w = preset.params().omega2_rad_per_s();
        for i in 0..32 {
            let phi = -3.0 + 0.2 * f64::from(i);
            let m = free.inertia(phi);
            // I11 V'(φ) = m g d sin φ − ½ Jzz'(φ) ω2².
            let lhs = m.i11 * c.potential_d1(phi);
            let rhs = free.mgd_j() * phi.sin() - 0.5 * m.jzz_d1 * w * w;
            assert!(
                (lhs - rhs).abs() <= 1e-12 * (free.mgd_j() + m.jzz_d1.abs() * w * w),
                "{preset} φ = {phi}: {lhs} vs {rhs}"
            );
        }
    }
}

fn adaptive(tol: f64) -> AdaptiveOptions {
    AdaptiveOptions::with_tolerance(tol)
}

/// The worst relative drift of E and p2 over 20 s at this tolerance, over every preset,
/// strong and weak coupling, librations and rotations.
fn worst_drift_over_20_s(tol: f64) -> (f64, f64) {
    let mut worst: (f64, f64) = (0.0, 0.0);
    for preset in Preset::ALL {
        for j2 in [0.0, 1e-3, DEFAULT_J2_KG_M2, 1.0, 1e3] {
            let free = support(preset, j2);
            for (phi, dphi) in [(0.5, 0.0), (-2.0, 3.0), (0.0, 25.0)] {
                let y0 = FreeState::start(&preset.params(), phi, dphi);
                let mut out = Vec::new();
                integrate_free_samples(free, y0, 20.0, 2001, adaptive(tol), &mut out).unwrap();
                let (de, dp) = invariant_drift(&free, &out);
                worst = (worst.0.max(de), worst.1.max(dp));
            }
        }
    }
    worst
}

/// Energy and p2 are conserved to 1e-9 of their scale over 20 s by the adaptive integrator at
/// tol 1e-11 (at the CLI's default 1e-10 the worst case, a fast rotation, reaches 1.3e-9).
#[test]
fn adaptive_conserves_energy_and_p2_over_20_s() {
    for tol in [1e-10, 1e-11, 1e-12] {
        let (de, dp) = worst_drift_over_20_s(tol);
        println!("adaptive 20 s, tol {tol:e}: worst relative drift E {de:.2e}, p2 {dp:.2e}");
        if tol <= 1e-11 {
            assert!(
                de <= 1e-9 && dp <= 1e-9,
                "tol {tol:e}: ΔE {de:e}, Δp2 {dp:e}"
            );
        }
    }
}

/// As J2 → ∞ the free support's φ1(t) tends to the driven solution at ω2 = φ2'(0), the error
/// falling as 1/J2 (a factor 10 per decade, within 20 %).
#[test]
fn large_j2_reproduces_the_driven_motion() {
    for (preset, phi0, dphi0) in [
        (Preset::FigureEight, 0.5, 0.0),
        (Preset::TiltedEight, -1.0, 2.0),
        (Preset::HeavyPendulum, 2.0, 0.0),
    ] {
        let p = preset.params();
        let c = Coefficients::from_params(&p);
        let mut driven = Vec::new();
        integrate_samples(
            c,
            State::new(phi0, dphi0),
            3.0,
            301,
            adaptive(1e-13),
            &mut driven,
        )
        .unwrap();
        let mut errors = Vec::new();
        for j2 in [1e1, 1e2, 1e3, 1e4] {
            let free = FreeSupport::new(p, j2).unwrap();
            let mut out = Vec::new();
            integrate_free_samples(
                free,
                FreeState::start(&p, phi0, dphi0),
                3.0,
                301,
                adaptive(1e-13),
                &mut out,
            )
            .unwrap();
            let err = out
                .iter()
                .zip(&driven)
                .map(|(f, d)| (f.state.phi1_rad - d.state.phi_rad).abs())
                .fold(0.0, f64::max);
            errors.push(err);
        }
        println!(
            "{preset}: max |φ1 − φ1_driven| over 3 s at J2 = 1e1..1e4: {}",
            errors
                .iter()
                .map(|e| format!("{e:.3e}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        for w in errors.windows(2) {
            let ratio = w[0] / w[1];
            assert!((8.0..12.5).contains(&ratio), "{preset}: {errors:?}");
        }
        assert!(errors[3] < 1e-4, "{preset}: {errors:?}");
    }
}

/// The reduced system of every preset at several J2 and initial states: each relative
/// equilibrium is a root of U_eff', an equilibrium of §4 at ω2 = W = p2/K(φ*), its U_eff''
/// is §7's criterion I11 V''(φ*; W) + W² Jzz'² / K (and U_eff's second difference), and it is
/// a centre exactly where that is positive.
fn check_relative_equilibria(free: FreeSupport, reduced: &ReducedSystem) -> usize {
    let scale = reduced.scale_j();
    for eq in reduced.equilibria().iter() {
        let phi = eq.phi_rad;
        let w = eq.omega2_rad_per_s;
        let m = free.inertia(phi);
        let c = free.driven_coefficients(w);
        // V'(φ*; W) (and U_eff' = I11 V'(φ; W) there) is a sum of terms up to
        // I11 (|k_g| + |k_a| + |k_c|) at W, which at a fast W is far above U_eff's scale: its
        // rounding (16 ε of that) counts too, and so does the root's own limit, one ulp of φ*
        // (|U_eff''| ε |φ*|, a few times over).
        let v1_rounding = 16.0 * f64::EPSILON * m.i11 * (c.k_g.abs() + c.k_a.abs() + c.k_c.abs());
        let root_limit = 4.0 * f64::EPSILON * eq.u_eff_d2.abs() * phi.abs().max(1.0);
        assert!(
            reduced.u_eff_d1(phi).abs() <= 1e-11 * scale + v1_rounding + root_limit,
            "U_eff' at {eq:?}"
        );
        assert!((w - reduced.p2() / m.k).abs() <= 1e-14 * w.abs().max(1e-300));
        assert!(
            c.potential_d1(phi).abs() * m.i11 <= 1e-11 * scale + v1_rounding,
            "not a §4 equilibrium at ω2 = W: {eq:?}"
        );
        let criterion = ReducedSystem::stability_criterion(&free, phi, w);
        let term_scale = (m.i11 * c.potential_d2(phi)).abs() + w * w * m.jzz_d1 * m.jzz_d1 / m.k;
        assert!(
            (eq.u_eff_d2 - criterion).abs() <= 1e-9 * term_scale,
            "U_eff'' {} vs criterion {criterion}",
            eq.u_eff_d2
        );
        let h = 1e-3;
        let d2 = |h: f64| {
            (reduced.u_eff(phi + h) - 2.0 * reduced.u_eff(phi) + reduced.u_eff(phi - h)) / (h * h)
        };
        let second = (4.0 * d2(0.5 * h) - d2(h)) / 3.0;
        // The finite difference's own truncation error, from the next Richardson level (large
        // where U_eff changes on a scale near h: a tiny disc far out, turning fast).
        let finer = (4.0 * d2(0.25 * h) - d2(0.5 * h)) / 3.0;
        let truncation = 2.0 * (second - finer).abs();
        let rounding = 64.0 * f64::EPSILON * (scale + reduced.u_eff(phi).abs()) / (0.0625 * h * h);
        assert!(
            (finer - eq.u_eff_d2).abs() <= 1e-6 * term_scale + rounding + truncation,
            "{finer} vs {eq:?}"
        );
        let expected = if criterion > 0.0 {
            EquilibriumKind::Center
        } else {
            EquilibriumKind::Saddle
        };
        assert_eq!(eq.kind, expected, "{eq:?}");
        assert!(
            (eq.frequency_sq - eq.u_eff_d2 / reduced.mu(phi)).abs()
                <= 1e-14 * eq.frequency_sq.abs()
        );
    }
    // On the circle, minima and maxima alternate.
    assert_eq!(
        reduced.equilibria().centers().count(),
        reduced.equilibria().saddles().count(),
        "{:?} J2 = {} p2 = {}: {:?}",
        free.params(),
        free.j2_kg_m2(),
        reduced.p2(),
        reduced.equilibria().as_slice()
    );
    assert_eq!(
        reduced.equilibria().centers().count(),
        reduced.equilibria().saddles().count()
    );
    reduced.equilibria().len()
}

#[test]
fn centres_are_the_stable_relative_equilibria_of_the_criterion() {
    let mut counts = Vec::new();
    for preset in Preset::ALL {
        for j2 in [0.0, 1e-3, DEFAULT_J2_KG_M2, 1.0, 1e4] {
            let free = support(preset, j2);
            for (phi, dphi) in [(0.0, 0.0), (0.5, 3.0), (-2.0, -10.0)] {
                let y0 = FreeState::start(&preset.params(), phi, dphi);
                let reduced = ReducedSystem::through(free, &y0);
                counts.push(check_relative_equilibria(free, &reduced));
            }
        }
        // At J2 → ∞ the relative equilibria are the driven ones at ω2.
        let free = support(preset, 1e6);
        let reduced = ReducedSystem::through(free, &FreeState::start(&preset.params(), 0.0, 0.0));
        let driven = Coefficients::from_params(&preset.params()).equilibria();
        assert_eq!(reduced.equilibria().len(), driven.len(), "{preset}");
        for (r, d) in reduced.equilibria().iter().zip(driven.iter()) {
            assert!(
                (r.phi_rad - d.phi_rad).abs() < 1e-5,
                "{preset}: {r:?} vs {d:?}"
            );
            assert_eq!(r.kind, d.kind, "{preset}");
        }
    }
    // Both two and four equilibria occur.
    assert!(counts.contains(&2) && counts.contains(&4), "{counts:?}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    /// The same over random parameters, J2 and states.
    #[test]
    fn relative_equilibria_follow_the_criterion(
        p in any_params(),
        lj2 in -8.0..6.0f64,
        phi in -3.2..3.2f64,
        dphi in -10.0..10.0f64,
    ) {
        let free = FreeSupport::new(p, (10f64.powf(lj2) * p.m_kg()).min(1e6)).unwrap();
        let reduced = ReducedSystem::through(free, &FreeState::start(&p, phi, dphi));
        check_relative_equilibria(free, &reduced);
    }
}

/// Two cases found by a search over the allowed ranges (round values): a relative
/// equilibrium that is a saddle of the driven system at its own rate W but a centre of the
/// free support (W² Jzz'²/K outweighs I11 V'' < 0). The free motion released next to it stays
/// next to it; the driven one at ω2 = W runs away.
#[test]
fn a_free_support_stabilises_a_driven_saddle() {
    let cases = [
        // (e, r, β, a, ω2, J2): the state at rest at φ1 = 0 sets p2.
        (0.1, 0.05, 70.0, 0.05, 20.0, 0.01),
        (0.3, 0.05, 90.0, 0.3, 1.0, 0.0),
    ];
    for (e, r, beta, a, w0, j2) in cases {
        let p = Params::new(ParamValues {
            e_m: e,
            r_m: r,
            beta_deg: beta,
            a_m: a,
            omega2_rad_per_s: w0,
            ..Preset::FigureEight.params().values()
        })
        .unwrap();
        let free = FreeSupport::new(p, j2).unwrap();
        let reduced = ReducedSystem::through(free, &FreeState::start(&p, 0.0, 0.0));
        let stabilised = reduced
            .equilibria()
            .centers()
            .find(|eq| {
                free.driven_coefficients(eq.omega2_rad_per_s)
                    .potential_d2(eq.phi_rad)
                    < 0.0
            })
            .expect("a stabilised saddle");
        let w = stabilised.omega2_rad_per_s;
        let driven = free.driven_coefficients(w);
        let saddle = driven
            .equilibria()
            .saddles()
            .find(|s| (s.phi_rad - stabilised.phi_rad).abs() < 1e-9)
            .expect("a saddle of the driven system at ω2 = W");
        println!(
            "stabilised: φ* = {:.6}, W = {w:.6} rad/s, U_eff'' = {:.6} J, I11 V'' = {:.6} J",
            stabilised.phi_rad,
            stabilised.u_eff_d2,
            free.i11_kg_m2() * saddle.v2
        );
        // Released 1e-3 from it at the same p2: a small libration, for ten periods.
        let period = std::f64::consts::TAU / stabilised.frequency_sq.sqrt();
        let y0 = reduced.free_state(stabilised.phi_rad + 1e-3, 0.0, 0.0);
        let mut out = Vec::new();
        integrate_free_samples(free, y0, 10.0 * period, 2001, adaptive(1e-12), &mut out).unwrap();
        let swing = out
            .iter()
            .map(|s| (s.state.phi1_rad - stabilised.phi_rad).abs())
            .fold(0.0, f64::max);
        assert!(swing < 1.5e-3, "free: {swing}");
        let mut driven_out = Vec::new();
        integrate_samples(
            driven,
            State::new(stabilised.phi_rad + 1e-3, 0.0),
            10.0 * period,
            2001,
            adaptive(1e-12),
            &mut driven_out,
        )
        .unwrap();
        let driven_swing = driven_out
            .iter()
            .map(|s| (s.state.phi_rad - stabilised.phi_rad).abs())
            .fold(0.0, f64::max);
        assert!(driven_swing > 0.5, "driven: {driven_swing}");
    }
}

/// Upward crossings of φ1 = level of an adaptive free-support run, located by bisection on the
/// dense output: the mean time between successive ones over `n` periods.
fn measured_period(free: FreeSupport, y0: FreeState, level: f64, t_max: f64, n: usize) -> f64 {
    let mut solver = Dop853Free::new(free, 0.0, y0, adaptive(1e-13)).unwrap();
    let mut crossings = Vec::new();
    let mut prev = y0.phi1_rad - level;
    while crossings.len() <= n && solver.t_s() < t_max {
        solver.step(t_max).unwrap();
        let now = solver.state().phi1_rad - level;
        if prev < 0.0 && now >= 0.0 {
            let (mut a, mut b) = (solver.previous_t_s(), solver.t_s());
            for _ in 0..80 {
                let m = 0.5 * (a + b);
                if solver.dense_state(m).phi1_rad - level < 0.0 {
                    a = m
                } else {
                    b = m
                }
            }
            crossings.push(0.5 * (a + b));
        }
        prev = now;
    }
    assert!(crossings.len() > n, "{} crossings", crossings.len());
    (crossings[n] - crossings[0]) / n as f64
}

/// The small-oscillation frequency w² = U_eff''/μ at every centre of the presets (and of the
/// stabilised saddle) is that of the integrated motion released 1e-5 from it at the same p2,
/// to 1e-7.
#[test]
fn small_oscillation_frequency_matches_the_integration() {
    let mut worst: f64 = 0.0;
    for preset in Preset::ALL {
        for j2 in [0.0, DEFAULT_J2_KG_M2, 1.0] {
            let free = support(preset, j2);
            let reduced =
                ReducedSystem::through(free, &FreeState::start(&preset.params(), 0.0, 0.0));
            for centre in reduced.equilibria().centers() {
                let t0 = std::f64::consts::TAU / centre.frequency_sq.sqrt();
                let y0 = reduced.free_state(centre.phi_rad - 1e-5, 0.0, 0.0);
                let t = measured_period(free, y0, centre.phi_rad, 20.0 * t0, 5);
                let rel = (t - t0).abs() / t0;
                worst = worst.max(rel);
                assert!(
                    rel < 1e-7,
                    "{preset} J2 = {j2} centre {:.4}: {t} vs {t0}",
                    centre.phi_rad
                );
                // The reduced system's own period of that orbit agrees.
                let q = reduced
                    .period_s(centre.phi_rad - 1e-5, 0.0)
                    .unwrap_or_else(|| {
                        panic!(
                            "{preset} J2 = {j2} {centre:?}: {:?} {:?}",
                            reduced.classify(centre.phi_rad - 1e-5, 0.0),
                            reduced
                                .turning_points(reduced.u_eff(centre.phi_rad - 1e-5))
                                .as_slice()
                        )
                    });
                assert!(
                    (q - t0).abs() / t0 < 1e-7,
                    "{preset}: quadrature {q} vs {t0}"
                );
            }
        }
    }
    println!("small oscillations: worst relative period error {worst:.2e}");
}

/// Finite librations and rotations: the period by quadrature of the reduced energy integral
/// equals the integrated one to 1e-9; the level curve through the state holds the energy.
#[test]
fn reduced_periods_and_level_curves_match_the_motion() {
    for (preset, j2, phi, dphi) in [
        (Preset::FigureEight, DEFAULT_J2_KG_M2, 1.0, 0.0),
        (Preset::FigureEight, 0.0, 0.3, 12.0),
        (Preset::TiltedEight, 1e-3, -2.0, 3.0),
        (Preset::HeavyPendulum, DEFAULT_J2_KG_M2, 0.5, 0.0),
        (Preset::OneSidedSeparatrix, 0.0, 0.0, 30.0),
        (Preset::DoubleFigureEight, DEFAULT_J2_KG_M2, 0.2, 2.0),
    ] {
        let free = support(preset, j2);
        let y0 = FreeState::start(&preset.params(), phi, dphi);
        let reduced = ReducedSystem::through(free, &y0);
        let energy = free.energy_j(&y0);
        assert!((reduced.energy_j(phi, dphi) - energy).abs() <= 1e-13 * free.energy_scale_j(&y0));
        let orbit = reduced.classify(phi, dphi);
        let t = reduced.period_s(phi, dphi).unwrap();
        let measured = match orbit {
            ReducedOrbit::Libration {
                phi_min_rad,
                phi_max_rad,
            } => measured_period(free, y0, 0.5 * (phi_min_rad + phi_max_rad), 30.0 * t, 3),
            ReducedOrbit::Rotation => {
                // The time to advance 2π.
                let mut solver = Dop853Free::new(free, 0.0, y0, adaptive(1e-13)).unwrap();
                let target = phi + std::f64::consts::TAU * dphi.signum();
                while (solver.state().phi1_rad - target) * dphi.signum() < 0.0 {
                    solver.step(10.0 * t).unwrap();
                }
                let (mut a, mut b) = (solver.previous_t_s(), solver.t_s());
                for _ in 0..80 {
                    let m = 0.5 * (a + b);
                    if (solver.dense_state(m).phi1_rad - target) * dphi.signum() < 0.0 {
                        a = m
                    } else {
                        b = m
                    }
                }
                0.5 * (a + b)
            }
            other => panic!("{preset}: {other:?}"),
        };
        assert!(
            (t - measured).abs() <= 1e-9 * t,
            "{preset} ({phi}, {dphi}): {t} vs {measured}"
        );
        let mut branches = Vec::new();
        reduced.level_curve(energy, 400, &mut branches);
        assert!(!branches.is_empty());
        for b in &branches {
            for &[x, v] in &b.points {
                let e = reduced.energy_j(x, v);
                assert!(
                    (e - energy).abs() <= 1e-9 * reduced.scale_j(),
                    "{preset}: {e} vs {energy}"
                );
            }
        }
        // The support's rate on the level is the free motion's.
        let w2 = reduced.support_rate(phi, dphi);
        assert!((w2 - y0.dphi2_rad_per_s).abs() <= 1e-13 * w2.abs().max(1.0));
        // The separatrices pass through their saddles.
        for s in reduced.equilibria().saddles() {
            assert!(
                reduced
                    .separatrix_energies()
                    .iter()
                    .any(|&e| (e - s.energy_j).abs() <= 1e-9 * reduced.scale_j())
            );
        }
    }
}

/// The live integrator (two-stage Gauss–Legendre) has order 4, keeps p2 exactly and the
/// energy bounded over 20 s at the app's 1 ms step (no secular drift).
#[test]
fn live_integrator_order_and_invariants() {
    let free = support(Preset::FigureEight, DEFAULT_J2_KG_M2);
    let p = Preset::FigureEight.params();
    let y0 = FreeState::start(&p, 1.0, 2.0);
    let mut reference = Vec::new();
    integrate_free_samples(free, y0, 1.0, 2, adaptive(1e-14), &mut reference).unwrap();
    let exact = reference[1].state;
    let error = |n: u64| {
        let g = Gauss4::new(free, 1.0 / n as f64);
        let s = g.steps(g.prepare(&y0), n);
        let y = s.q.to_state(&free);
        (y.phi1_rad - exact.phi1_rad).abs() + (y.phi2_rad - exact.phi2_rad).abs()
    };
    let (e1, e2, e3) = (error(100), error(200), error(400));
    let (o1, o2) = ((e1 / e2).log2(), (e2 / e3).log2());
    println!(
        "Gauss–Legendre: errors at h = 10, 5, 2.5 ms: {e1:.3e} {e2:.3e} {e3:.3e}; orders {o1:.3} {o2:.3}"
    );
    assert!(
        (3.8..4.2).contains(&o1) && (3.8..4.2).contains(&o2),
        "orders {o1} {o2}"
    );

    let (mut worst_e, mut worst_p, mut max_substeps): (f64, f64, u32) = (0.0, 0.0, 0);
    for preset in Preset::ALL {
        for j2 in [0.0, DEFAULT_J2_KG_M2, 1.0] {
            let free = support(preset, j2);
            for (phi, dphi) in [(0.5, 0.0), (0.0, 25.0)] {
                let y0 = FreeState::start(&preset.params(), phi, dphi);
                let n = free_substeps_per_tick(&free, &y0, 1e-3);
                let mut out = Vec::new();
                let ok = integrate_free_symplectic_samples(
                    free,
                    y0,
                    20.0,
                    2001,
                    1e-3 / f64::from(n),
                    &mut out,
                );
                assert!(ok, "{preset}: the stage iteration converged");
                let (de, dp) = invariant_drift(&free, &out[..1001]);
                let (de_all, dp_all) = invariant_drift(&free, &out);
                assert!(dp_all <= 1e-13, "{preset} J2 = {j2}: p2 {dp_all:e}");
                assert!(
                    de_all <= 1e-8,
                    "{preset} J2 = {j2} ({phi}, {dphi}): E {de_all:e} (substeps {n})"
                );
                // Bounded: the second 10 s add nothing beyond the first's oscillation.
                assert!(
                    de_all <= 3.0 * de.max(1e-15),
                    "{preset}: {de:e} then {de_all:e}"
                );
                let _ = dp;
                worst_e = worst_e.max(de_all);
                worst_p = worst_p.max(dp_all);
                max_substeps = max_substeps.max(n);
            }
        }
    }
    let g = Gauss4::new(support(Preset::FigureEight, DEFAULT_J2_KG_M2), 1e-3);
    let s = g.steps(g.prepare(&FreeState::start(&p, 1.0, 2.0)), 20_000);
    println!(
        "Gauss–Legendre 20 s at 1 ms ticks: worst relative drift E {worst_e:.2e}, p2 {worst_p:.2e} (at most {max_substeps} sub-steps a tick); {:.1} evaluations a step",
        s.evaluations as f64 / 20_000.0
    );
}

/// The sim's pieces: the live free trajectory at the app's ticks matches the adaptive run, its
/// history is bounded and its invariants' drift small; the reduced portrait's curves are level
/// sets of the reduced energy.
#[test]
fn live_trajectory_and_reduced_portrait() {
    use gyrorotor::sim::{FreeTrajectory, reduced_portrait_curves};
    let p = Preset::TiltedEight.params();
    let free = support(Preset::TiltedEight, DEFAULT_J2_KG_M2);
    let y0 = FreeState::start(&p, 0.7, -1.0);
    let mut live = FreeTrajectory::new(free, y0);
    live.advance(5000);
    let mut reference = Vec::new();
    integrate_free_samples(free, y0, 5.0, 2, adaptive(1e-13), &mut reference).unwrap();
    let (a, b) = (live.state(), reference[1].state);
    assert!((live.t_s() - 5.0).abs() < 1e-12);
    for (x, y) in [
        (a.phi1_rad, b.phi1_rad),
        (a.phi2_rad, b.phi2_rad),
        (a.dphi1_rad_per_s, b.dphi1_rad_per_s),
        (a.dphi2_rad_per_s, b.dphi2_rad_per_s),
    ] {
        assert!((x - y).abs() < 1e-7, "{a:?} vs {b:?}");
    }
    assert!(live.energy_drift() < 1e-9 && live.p2_drift() < 1e-14);
    assert!(!live.unconverged());
    assert_eq!(live.history().len(), 501);
    live.advance(70_000);
    assert_eq!(live.history().len(), 6000, "60 s of history at 10 ms");
    let reduced = live.reduced();
    let curves = reduced_portrait_curves(&reduced);
    assert!(!curves.separatrices.is_empty() && !curves.contours.is_empty());
    for b in curves.separatrices.iter().chain(&curves.contours) {
        for &[x, v] in &b.points {
            assert!((reduced.energy_j(x, v) - b.energy).abs() <= 1e-9 * reduced.scale_j());
        }
    }
    let (lo, hi) = curves.potential_range;
    assert!(lo < hi && curves.dphi_extent_rad_per_s > 0.0);
}

/// A case a random run once found (a tiny, skewed disc far out, turning fast): U_eff changes
/// on a scale near the finite difference's step, and the check still holds.
#[test]
fn relative_equilibria_of_a_tiny_fast_disc_follow_the_criterion() {
    let p = Params::new(ParamValues {
        e_m: 1.0,
        r_m: 0.001_693_572_989_919_315_3,
        beta_deg: 88.859_691_983_983_51,
        a_m: 0.0,
        omega2_rad_per_s: 0.0,
        g_m_per_s2: 0.0,
        m_kg: 1.0,
        x0_m: 0.0,
    })
    .unwrap();
    let free = FreeSupport::new(p, 10f64.powf(-7.046_653_733_292_996)).unwrap();
    let reduced = ReducedSystem::through(free, &FreeState::start(&p, 0.0, -8.061_316_281_844_848));
    assert!(check_relative_equilibria(free, &reduced) > 0);
}

/// The case a random run found: the reference's rounding, not the equations (see the
/// property test above), at the test's tolerance.
#[test]
fn a_disc_far_out_on_a_long_shaft_matches_the_lagrangian_within_the_reference_s_error() {
    let p = Params::new(ParamValues {
        e_m: 0.0015907242163670312,
        r_m: 1.0,
        beta_deg: 84.34844014092754,
        a_m: 0.0,
        omega2_rad_per_s: 0.0,
        g_m_per_s2: 0.0,
        m_kg: 1.0,
        x0_m: 0.748155198283449,
    })
    .unwrap();
    let free = FreeSupport::new(p, 1.0).unwrap();
    let (phi1, w1, w2) = (0.0011408262092768673, 0.0, 31.3320573117332);
    let y = FreeState::new(phi1, 0.7, w1, w2);
    let (a1, _) = free.accelerations(&y);
    let (l1, _) = lagrangian_accelerations(&p, free.j2_kg_m2(), &y);
    let m_max = mass_matrix(&p, 0.0, phi1)
        .iter()
        .flatten()
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let fd = w2 * w2 * 6.0 * f64::EPSILON * m_max / FD_STEP / free.inertia(phi1).i11;
    assert!(
        (a1 - l1).abs() <= fd,
        "{a1} vs {l1}: {:e} > {fd:e}",
        a1 - l1
    );
    assert!(
        (a1 - l1).abs() > 1e-11,
        "the reference's error is there to see"
    );
}

/// A case found at random: relative equilibria at W = 7.2e5 rad/s (a big, skewed disc far
/// off the axis on a light support), where V'(φ*; W) sums terms of 2.3e12 J and its rounding
/// alone is ~1e-4 J — more than 1e-11 of U_eff's scale; U_eff' itself is 2e-6 there.
#[test]
fn relative_equilibria_of_a_fast_support_follow_the_criterion() {
    let p = Params::new(ParamValues {
        e_m: 1.6448442898438418,
        r_m: 0.016744092357978326,
        beta_deg: 89.87863834119044,
        a_m: 1.0503822263395015,
        omega2_rad_per_s: 59.62062151057389,
        g_m_per_s2: 3.2928689788384666,
        m_kg: 1.0,
        x0_m: -0.0033771392256179765,
    })
    .unwrap();
    let free = FreeSupport::new(p, 10f64.powf(-4.672655648618694)).unwrap();
    let reduced = ReducedSystem::through(free, &FreeState::start(&p, 0.0, 0.0));
    assert!(
        reduced
            .equilibria()
            .iter()
            .any(|e| e.omega2_rad_per_s.abs() > 1e5),
        "{:?}",
        reduced.equilibria().as_slice()
    );
    assert_eq!(check_relative_equilibria(free, &reduced), 4);
    // Another: W = 1.6e5 rad/s, where U_eff' at the root found is at its rounding limit.
    let p = Params::new(ParamValues {
        e_m: 1.0,
        r_m: 0.008318844963133148,
        beta_deg: 89.97523679799994,
        a_m: -0.40941075900364743,
        omega2_rad_per_s: -47.05232311879499,
        g_m_per_s2: 0.0,
        m_kg: 1.0,
        x0_m: 0.0,
    })
    .unwrap();
    let free = FreeSupport::new(p, 10f64.powf(-4.484979993664334)).unwrap();
    let reduced = ReducedSystem::through(free, &FreeState::start(&p, 0.0, 0.0));
    assert!(check_relative_equilibria(free, &reduced) >= 2);
}
