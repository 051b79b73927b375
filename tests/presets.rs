//! The presets of physics.md §8 show what the reference table says they show.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use gyrorotor::physics::{Coefficients, EquilibriumKind, Params, PhasePortrait, Preset};

fn portrait(p: Preset) -> PhasePortrait {
    PhasePortrait::new(Coefficients::from_params(&p.params()))
}

fn kinds(p: &PhasePortrait) -> Vec<(f64, EquilibriumKind)> {
    p.equilibria.iter().map(|e| (e.phi_rad, e.kind)).collect()
}

fn has(p: &PhasePortrait, phi: f64, kind: EquilibriumKind, tol: f64) -> bool {
    p.equilibria
        .iter()
        .any(|e| e.kind == kind && (e.phi_rad - phi).abs() <= tol)
}

#[test]
fn preset_parameters_are_valid() {
    for preset in Preset::ALL {
        let p = preset.params();
        let again = Params::new(p.values());
        assert_eq!(again, Ok(p), "{preset}");
        assert_eq!(Preset::from_name(preset.name()), Some(preset));
    }
}

#[test]
fn heavy_pendulum() {
    let p = portrait(Preset::HeavyPendulum);
    assert_eq!(p.equilibria.len(), 2, "{:?}", kinds(&p));
    assert!(
        has(&p, 0.0, EquilibriumKind::Center, 1e-12),
        "{:?}",
        kinds(&p)
    );
    assert!(has(
        &p,
        -std::f64::consts::PI,
        EquilibriumKind::Saddle,
        1e-12
    ));
    assert!(p.coefficients.lambda().unwrap() > 1.0);
}

#[test]
fn figure_eight() {
    let p = portrait(Preset::FigureEight);
    assert_eq!(p.equilibria.len(), 4, "{:?}", kinds(&p));
    assert!(has(&p, 0.784, EquilibriumKind::Center, 5e-4));
    assert!(has(&p, -0.784, EquilibriumKind::Center, 5e-4));
    assert!(has(&p, 0.0, EquilibriumKind::Saddle, 1e-12));
    assert!(has(
        &p,
        -std::f64::consts::PI,
        EquilibriumKind::Saddle,
        1e-12
    ));
    // cos φ* = λ exactly for ψ = 0.
    let lambda = p.coefficients.lambda().unwrap();
    assert!(has(&p, lambda.acos(), EquilibriumKind::Center, 1e-12));
    // The inner eight's separatrix at E = −k_g inside the outer one at +k_g.
    let k_g = p.coefficients.k_g;
    let seps = p.separatrix_energies.as_slice();
    assert_eq!(seps.len(), 2);
    assert!((seps[0] + k_g).abs() < 1e-12 * k_g && (seps[1] - k_g).abs() < 1e-12 * k_g);
}

#[test]
fn tilted_eight() {
    let p = portrait(Preset::TiltedEight);
    assert_eq!(
        p.equilibria.count(EquilibriumKind::Center),
        2,
        "{:?}",
        kinds(&p)
    );
    assert_eq!(p.equilibria.count(EquilibriumKind::Saddle), 2);
    let seps = p.separatrix_energies.as_slice();
    assert_eq!(seps.len(), 2, "unequal saddles");
    assert_eq!(p.coefficients.inside_astroid(), Some(true));
}

#[test]
fn one_sided_separatrix() {
    let p = portrait(Preset::OneSidedSeparatrix);
    assert_eq!(p.equilibria.len(), 2, "{:?}", kinds(&p));
    assert!(
        has(&p, 1.246, EquilibriumKind::Center, 5e-4),
        "{:?}",
        kinds(&p)
    );
    assert!(
        has(&p, -2.486, EquilibriumKind::Saddle, 5e-4),
        "{:?}",
        kinds(&p)
    );
    assert_eq!(p.coefficients.inside_astroid(), Some(false));
}

#[test]
fn double_figure_eight() {
    let p = portrait(Preset::DoubleFigureEight);
    assert!(p.coefficients.omega_sq().unwrap() < 0.0);
    assert_eq!(p.equilibria.len(), 4, "{:?}", kinds(&p));
    assert!(has(&p, 0.0, EquilibriumKind::Center, 1e-12));
    assert!(has(
        &p,
        -std::f64::consts::PI,
        EquilibriumKind::Center,
        1e-12
    ));
    assert!(
        has(&p, 2.368, EquilibriumKind::Saddle, 5e-4),
        "{:?}",
        kinds(&p)
    );
    assert!(has(&p, -2.368, EquilibriumKind::Saddle, 5e-4));
    assert_eq!(
        p.separatrix_energies.as_slice().len(),
        1,
        "one energy for both saddles"
    );
}

#[test]
fn tilted_pendulum() {
    let p = portrait(Preset::TiltedPendulum);
    let c = p.coefficients;
    assert!(c.k_c.abs() < 1e-13 * c.scale(), "k_c = {}", c.k_c);
    assert_eq!(c.omega_sq(), None);
    assert_eq!(c.lambda(), None);
    assert_eq!(c.psi(), None);
    assert_eq!(p.equilibria.len(), 2);
    let centre = c.k_a.atan2(c.k_g);
    assert!(
        has(&p, centre, EquilibriumKind::Center, 1e-12),
        "{:?}",
        kinds(&p)
    );
    let seps = p.separatrix_energies.as_slice();
    let expected = c.k_g.hypot(c.k_a);
    assert!((seps[0] - expected).abs() < 1e-12 * expected);
}

#[test]
fn pitchfork_omega_for_the_reference_geometry() {
    // physics.md §8: for e = 0.04, r = 0.12, β = 60°, λ = 1 at ω2 ≈ 33.66 rad/s.
    let base = Preset::HeavyPendulum.params();
    let (s, c) = base.beta_rad().sin_cos();
    let (e, r, g) = (base.e_m(), base.r_m(), base.g_m_per_s2());
    let omega2 = (g * e * s / (e * e * s * s - r * r * c * c / 4.0)).sqrt();
    assert!((omega2 - 33.66).abs() < 0.005, "ω2 = {omega2}");
    let at = base
        .with(gyrorotor::physics::ParamField::Omega2, omega2)
        .unwrap();
    let lambda = Coefficients::from_params(&at).lambda().unwrap();
    assert!((lambda - 1.0).abs() < 1e-12, "λ = {lambda}");
}
