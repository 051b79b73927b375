//! The programmed support speed ω2(t) (physics.md §9): the §9 check, the energy balance
//! E(t) − E(0) = ∫ dE/dt, the mirror symmetry, an independent reference, the measured order
//! of the live fixed-step scheme, the constant programme through the new paths, the
//! stroboscopic section.

#![allow(clippy::unwrap_used)] // tests may unwrap

use gyrorotor::physics::integrators::{
    AdaptiveOptions, Dop853, DrivenForceGradient4, EquationOfMotion, ForceGradient4, Sample,
    integrate_driven_symplectic_samples, integrate_samples, integrate_symplectic_samples,
};
use gyrorotor::physics::poincare::{section_starts, stroboscopic_section};
use gyrorotor::physics::{
    Coefficients, Drive, DrivenCoefficients, Orbit, ParamValues, Params, PhasePortrait, Preset,
    State,
};

/// e = 0.04 m, r = 0.12 m, β = 60°, g = 9.81, with this a, x0 and ω2.
fn params(a_m: f64, x0_m: f64, omega2_rad_per_s: f64) -> Params {
    Params::new(ParamValues {
        a_m,
        x0_m,
        omega2_rad_per_s,
        ..Preset::FigureEight.params().values()
    })
    .unwrap()
}

fn ramp(omega2_end_rad_per_s: f64, duration_s: f64) -> Drive {
    Drive::Ramp {
        omega2_end_rad_per_s,
        duration_s,
    }
}

fn modulated(depth: f64, omega_rad_per_s: f64) -> Drive {
    Drive::Modulated {
        depth,
        omega_rad_per_s,
    }
}

fn driven(p: &Params, drive: Drive) -> DrivenCoefficients {
    DrivenCoefficients::new(p, drive).unwrap()
}

fn samples(eq: impl EquationOfMotion, y0: State, t_end: f64, n: usize, tol: f64) -> Vec<Sample> {
    let mut out = Vec::new();
    integrate_samples(
        eq,
        y0,
        t_end,
        n,
        AdaptiveOptions::with_tolerance(tol),
        &mut out,
    )
    .unwrap();
    out
}

fn end_state(eq: impl EquationOfMotion, y0: State, t_end: f64, tol: f64) -> State {
    samples(eq, y0, t_end, 2, tol)[1].state
}

fn distance(a: State, b: State) -> f64 {
    (a.phi_rad - b.phi_rad)
        .abs()
        .max((a.dphi_rad_per_s - b.dphi_rad_per_s).abs())
}

/// The centre an orbit of the portrait at `c` librates about.
fn well_of(c: Coefficients, y: State) -> f64 {
    match PhasePortrait::new(c).classify(y) {
        Orbit::Libration {
            center_phi_rad: Some(centre),
            ..
        } => centre,
        other => panic!("not a libration in one well: {other:?}"),
    }
}

/// physics.md §9: a = 0.5 mm, ramp 20 → 50 rad/s over 10 s from (0.01, 0): the disc ends in
/// the φ > 0 well, φ ≈ 1.09 at t = 10 s; with a = 0 the ramp's own tilt (the Euler term) sends
/// it to the φ < 0 well.
#[test]
fn section_9_ramp_check() {
    let y0 = State::new(0.01, 0.0);
    let tilted = driven(&params(0.0005, 0.0, 20.0), ramp(50.0, 10.0));
    let y = end_state(tilted, y0, 10.0, 1e-12);
    // The independent reference (benches/drive_reference.py: RK4 with Richardson
    // extrapolation in Python, estimated error 7e-15).
    let reference = State::new(1.0883008545000836, 0.6753555963932015);
    println!(
        "a = 0.5 mm: {y:?}, off the reference by {:.1e}",
        distance(y, reference)
    );
    assert!(distance(y, reference) < 1e-8, "{y:?}");
    assert!((y.phi_rad - 1.09).abs() < 0.005);
    let centre = well_of(tilted.coefficients_at(10.0), y);
    assert!(centre > 0.0, "well at {centre}");

    let symmetric = driven(&params(0.0, 0.0, 20.0), ramp(50.0, 10.0));
    let y = end_state(symmetric, y0, 10.0, 1e-12);
    let reference = State::new(-1.042610962826726, 0.21488522374057134);
    assert!(distance(y, reference) < 1e-8, "{y:?}");
    let centre = well_of(symmetric.coefficients_at(10.0), y);
    assert!(centre < 0.0, "well at {centre}");
}

/// Composite Simpson over equally spaced samples (an odd count).
fn simpson(values: &[f64], h: f64) -> f64 {
    assert!(values.len() % 2 == 1);
    let n = values.len() - 1;
    let mut sum = values[0] + values[n];
    for (i, v) in values.iter().enumerate().take(n).skip(1) {
        sum += if i % 2 == 1 { 4.0 } else { 2.0 } * v;
    }
    sum * h / 3.0
}

/// E(t) − E(0) equals ∫ dE/dt along the motion (Simpson over the dense output, the ramp's end
/// a panel boundary), for every programme, with a ≠ 0 and x0 ≠ 0 (so every term of §9's rate
/// is at work).
#[test]
fn energy_changes_by_the_integral_of_its_rate() {
    let p = params(0.002, 0.03, 35.0);
    let cases = [
        (ramp(55.0, 3.0), State::new(0.3, 1.0), 5.0),
        (ramp(-10.0, 2.5), State::new(-1.0, 4.0), 5.0),
        (modulated(0.3, 7.0), State::new(0.5, 0.0), 5.0),
        (modulated(0.6, 40.0), State::new(2.0, -3.0), 2.0),
        (Drive::Constant, State::new(0.5, 0.0), 5.0),
    ];
    for (drive, y0, t_end) in cases {
        let d = driven(&p, drive);
        let n = 40_001;
        let s = samples(d, y0, t_end, n, 1e-12);
        let rates: Vec<f64> = s.iter().map(|s| d.energy_rate_at(s.t_s, s.state)).collect();
        let integral = simpson(&rates, t_end / (n - 1) as f64);
        let change = s[n - 1].energy - s[0].energy;
        let scale = d.coefficients_at(t_end).scale();
        let err = (change - integral).abs() / scale;
        println!("{drive:?}: ΔE = {change:.9}, ∫dE/dt = {integral:.9}, |diff|/scale = {err:.1e}");
        assert!(err < 1e-9, "{drive:?}: {change} vs {integral}");
        if !drive.is_constant() {
            // Not trivially 0 = 0: the drive really exchanges energy.
            assert!(change.abs() > 1e-2 * scale, "{drive:?}: ΔE = {change}");
        }
    }
}

/// (a, ω2, ω2_end) → (−a, −ω2, −ω2_end) maps φ(t) → −φ(t): the adaptive and the fixed-step
/// integrators give the mirror image to rounding (in fact exactly).
#[test]
fn mirror_symmetry() {
    for (a, x0, w, drive, mirrored, y0) in [
        (
            0.0005,
            0.0,
            20.0,
            ramp(50.0, 10.0),
            ramp(-50.0, 10.0),
            State::new(0.01, 0.0),
        ),
        (
            0.003,
            0.02,
            40.0,
            modulated(0.4, 9.0),
            modulated(0.4, 9.0),
            State::new(0.7, -2.0),
        ),
    ] {
        let d = driven(&params(a, x0, w), drive);
        let m = driven(&params(-a, x0, -w), mirrored);
        let y0m = State::new(-y0.phi_rad, -y0.dphi_rad_per_s);
        let (s, sm) = (
            samples(d, y0, 12.0, 121, 1e-10),
            samples(m, y0m, 12.0, 121, 1e-10),
        );
        let mut fixed = Vec::new();
        let mut fixed_m = Vec::new();
        integrate_driven_symplectic_samples(d, y0, 12.0, 121, 1e-4, &mut fixed);
        integrate_driven_symplectic_samples(m, y0m, 12.0, 121, 1e-4, &mut fixed_m);
        let mut worst: f64 = 0.0;
        for (x, y) in s.iter().zip(&sm).chain(fixed.iter().zip(&fixed_m)) {
            worst = worst
                .max((x.state.phi_rad + y.state.phi_rad).abs())
                .max((x.state.dphi_rad_per_s + y.state.dphi_rad_per_s).abs())
                .max((x.energy - y.energy).abs() / d.coefficients_at(x.t_s).scale());
        }
        println!("{drive:?}: worst mirror mismatch {worst:.1e}");
        assert!(worst <= 1e-12, "{drive:?}: {worst}");
        // The motion is not trivially symmetric itself.
        assert!(s.iter().any(|x| x.state.phi_rad.abs() > 0.3));
    }
}

/// φ'' of §9 written out from physics.md's formulas (nothing shared with the library).
struct Reference {
    k_g: f64,
    kappa_a: f64,
    kappa_c: f64,
    k_s: f64,
    drive: fn(f64) -> (f64, f64),
}

impl Reference {
    fn new(e: f64, r: f64, beta_deg: f64, a: f64, x0: f64, drive: fn(f64) -> (f64, f64)) -> Self {
        let b = beta_deg.to_radians();
        let (sb, cb) = (b.sin(), b.cos());
        let d = (4.0 * e * e * sb * sb + r * r * (1.0 + sb * sb)) / (r * r);
        let n = (4.0 * e * e * sb * sb - r * r * cb * cb) / (r * r);
        Self {
            k_g: 4.0 * 9.81 * e * sb / (r * r * d),
            kappa_a: 4.0 * a * e * sb / (r * r * d),
            kappa_c: n / d,
            k_s: 4.0 * (e * sb * (x0 + e * cb) + r * r / 4.0 * sb * cb) / (r * r * d),
            drive,
        }
    }

    fn rhs(&self, t: f64, y: [f64; 2]) -> [f64; 2] {
        let (w, dw) = (self.drive)(t);
        let (s, c) = y[0].sin_cos();
        [
            y[1],
            -self.k_g * s + w * w * self.kappa_a * c + w * w * self.kappa_c * s * c
                - self.k_s * dw * c,
        ]
    }

    /// Classical RK4 with `n` equal steps over each of [0, bp] and [bp, t_end] (bp = t_end
    /// where there is no breakpoint).
    fn rk4(&self, y0: State, t_end: f64, bp: f64, n: usize) -> [f64; 2] {
        let mut y = [y0.phi_rad, y0.dphi_rad_per_s];
        for (a, b) in [(0.0, bp), (bp, t_end)] {
            if b <= a {
                continue;
            }
            let h = (b - a) / n as f64;
            for i in 0..n {
                let t = a + i as f64 * h;
                let add = |y: [f64; 2], k: [f64; 2], s: f64| [y[0] + s * k[0], y[1] + s * k[1]];
                let k1 = self.rhs(t, y);
                let k2 = self.rhs(t + h / 2.0, add(y, k1, h / 2.0));
                let k3 = self.rhs(t + h / 2.0, add(y, k2, h / 2.0));
                let k4 = self.rhs(t + h, add(y, k3, h));
                for j in 0..2 {
                    y[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
                }
            }
        }
        y
    }

    /// RK4 at n and 2n steps, Richardson-extrapolated; and the estimated error.
    fn state(&self, y0: State, t_end: f64, bp: f64, n: usize) -> (State, f64) {
        let (c, f) = (self.rk4(y0, t_end, bp, n), self.rk4(y0, t_end, bp, 2 * n));
        let best = State::new((16.0 * f[0] - c[0]) / 15.0, (16.0 * f[1] - c[1]) / 15.0);
        let err = ((f[0] - c[0]).abs()).max((f[1] - c[1]).abs()) / 15.0;
        (best, err)
    }
}

fn ramp_40_to_minus_10_over_3(t: f64) -> (f64, f64) {
    let u = t / 3.0;
    if u >= 1.0 {
        (-10.0, 0.0)
    } else {
        (
            40.0 - 50.0 * u * u * (3.0 - 2.0 * u),
            -50.0 * 6.0 * u * (1.0 - u) / 3.0,
        )
    }
}

fn ramp_20_to_50_over_10(t: f64) -> (f64, f64) {
    let u = t / 10.0;
    if u >= 1.0 {
        (50.0, 0.0)
    } else {
        (
            20.0 + 30.0 * u * u * (3.0 - 2.0 * u),
            30.0 * 6.0 * u * (1.0 - u) / 10.0,
        )
    }
}

fn modulation_40_03_7(t: f64) -> (f64, f64) {
    (
        40.0 * (1.0 + 0.3 * (7.0 * t).sin()),
        40.0 * 0.3 * 7.0 * (7.0 * t).cos(),
    )
}

/// A case: name, parameters, programme, its ω2(t) and ω2'(t) written out, start, end time,
/// the ramp's end (or the end time), the bound at tolerance 1e-10.
type ReferenceCase = (
    &'static str,
    Params,
    Drive,
    fn(f64) -> (f64, f64),
    State,
    f64,
    f64,
    f64,
);

/// DOP853 against an independent check: RK4 with tiny steps on the equation written out from
/// physics.md here, extrapolated; at the CLI's default tolerance under a drive (1e-12) to
/// 1e-8 in the state, at 1e-10 to 1e-7 where the motion is not chaotic.
#[test]
fn adaptive_agrees_with_an_independent_reference() {
    let cases: [ReferenceCase; 3] = [
        (
            "§9 ramp",
            params(0.0005, 0.0, 20.0),
            ramp(50.0, 10.0),
            ramp_20_to_50_over_10,
            State::new(0.01, 0.0),
            12.0,
            10.0,
            1e-7,
        ),
        (
            "ramp 40 → −10, x0 = 3 cm",
            params(0.002, 0.03, 40.0),
            ramp(-10.0, 3.0),
            ramp_40_to_minus_10_over_3,
            State::new(1.0, 2.0),
            5.0,
            3.0,
            1e-7,
        ),
        (
            // Pumped into rotation, sensitive: errors grow ~4000× over 10 s.
            "modulated 40 (1 + 0.3 sin 7t), x0 = 1 cm",
            params(0.0005, 0.01, 40.0),
            modulated(0.3, 7.0),
            modulation_40_03_7,
            State::new(0.5, 0.0),
            10.0,
            10.0,
            1e-6,
        ),
    ];
    for (name, p, drive, w, y0, t_end, bp, bound_at_1e10) in cases {
        let reference = Reference::new(0.04, 0.12, 60.0, p.a_m(), p.x0_m(), w);
        let (best, err) = reference.state(y0, t_end, bp, 100_000);
        assert!(err < 1e-10, "{name}: reference error {err:e}");
        let d = driven(&p, drive);
        for (tol, bound) in [(1e-13, 1e-9), (1e-12, 1e-8), (1e-10, bound_at_1e10)] {
            let y = end_state(d, y0, t_end, tol);
            let off = distance(y, best);
            println!("{name}: tol {tol:e}: off the reference by {off:.1e} (reference ± {err:.0e})");
            assert!(off < bound, "{name}, tol {tol:e}: {y:?} vs {best:?}");
        }
    }
}

/// An equation with its breakpoints hidden: for measuring what stepping across the ramp's
/// end costs.
#[derive(Clone, Copy)]
struct NoBreakpoints(DrivenCoefficients);

impl EquationOfMotion for NoBreakpoints {
    fn acceleration_at(&self, t_s: f64, phi_rad: f64) -> f64 {
        self.0.acceleration_at(t_s, phi_rad)
    }
    fn acceleration_and_stiffness_at(&self, t_s: f64, phi_rad: f64) -> (f64, f64) {
        self.0.acceleration_and_stiffness_at(t_s, phi_rad)
    }
    fn energy_at(&self, t_s: f64, y: State) -> f64 {
        self.0.energy_at(t_s, y)
    }
    fn next_breakpoint_s(&self, _t_s: f64) -> Option<f64> {
        None
    }
}

fn fixed_step_end(eq: impl EquationOfMotion, y0: State, t_end: f64, dt: f64) -> State {
    let mut out = Vec::new();
    integrate_driven_symplectic_samples(eq, y0, t_end, 2, dt, &mut out);
    out[1].state
}

/// Errors at steps dt, dt/2, dt/4, dt/8 against DOP853 at 1e-14.
fn fixed_step_errors(eq: impl EquationOfMotion, y0: State, t_end: f64, dt: f64) -> Vec<f64> {
    let exact = end_state(eq, y0, t_end, 1e-14);
    let errors: Vec<f64> = (0..4)
        .map(|k| distance(fixed_step_end(eq, y0, t_end, dt / f64::from(1 << k)), exact))
        .collect();
    let shown: Vec<String> = errors.iter().map(|e| format!("{e:.3e}")).collect();
    println!("errors at dt, dt/2, dt/4, dt/8: {shown:?}");
    errors
}

/// The measured orders log2(e(h)/e(h/2)).
fn orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// The live fixed-step scheme (force-gradient 4A in the extended phase space) is fourth
/// order under every programme; the ramp's end is stepped onto (stepping across it, where
/// ω2'' jumps, costs one local error of O(h²) and leaves about second order).
#[test]
fn the_live_scheme_is_fourth_order_under_a_drive() {
    let p = params(0.002, 0.03, 35.0);
    // The ramp ends at 3 s, which no step of these sizes lands on (3 / 0.0042 = 714.3).
    let dt = 0.0042;
    for (drive, y0) in [
        (ramp(55.0, 3.0), State::new(0.3, 1.0)),
        (modulated(0.3, 7.0), State::new(0.5, 0.0)),
        (modulated(0.5, 60.0), State::new(-1.0, 3.0)),
    ] {
        let d = driven(&p, drive);
        let measured = orders(&fixed_step_errors(d, y0, 5.0, dt));
        println!("{drive:?}: measured orders {measured:.3?}");
        for p in &measured {
            assert!(*p > 3.8 && *p < 4.3, "{drive:?}: orders {measured:?}");
        }
    }
    let d = driven(&p, ramp(55.0, 3.0));
    let y0 = State::new(0.3, 1.0);
    let split = fixed_step_errors(d, y0, 5.0, dt);
    let across = fixed_step_errors(NoBreakpoints(d), y0, 5.0, dt);
    let mean_order = (across[0] / across[3]).log2() / 3.0;
    println!(
        "across the ramp's end: measured orders {:.3?}, mean {mean_order:.2}",
        orders(&across)
    );
    assert!(mean_order < 3.0, "{across:?}");
    assert!(across[3] > 100.0 * split[3], "{across:?} vs {split:?}");
}

/// The constant programme through the new paths gives the old numbers bit for bit: the
/// adaptive integrator, the fixed-step one and the samples' energies.
#[test]
fn constant_programme_through_the_new_paths_is_the_old_path() {
    for preset in Preset::ALL {
        let p = preset.params();
        let c = Coefficients::from_params(&p);
        let d = driven(&p, Drive::Constant);
        let y0 = State::new(0.4, 1.5);
        let (old, new) = (
            samples(c, y0, 7.0, 71, 1e-10),
            samples(d, y0, 7.0, 71, 1e-10),
        );
        assert_eq!(old, new, "{preset:?}: adaptive");
        let dt = 1e-3
            / f64::from(
                gyrorotor::physics::integrators::step_size::substeps_for_orbit(&c, y0, 1e-3),
            );
        let (mut old, mut new) = (Vec::new(), Vec::new());
        integrate_symplectic_samples(c, y0, 7.0, 71, dt, &mut old);
        integrate_driven_symplectic_samples(d, y0, 7.0, 71, dt, &mut new);
        // Same steps; only where a sample falls between steps the last partial step's size
        // is computed as t − k dt in both, so these agree to the bit too.
        for (a, b) in old.iter().zip(&new) {
            assert!(
                distance(a.state, b.state) <= 1e-12,
                "{preset:?}: {a:?} vs {b:?}"
            );
        }
        // Step by step, exactly.
        let (fg, dfg) = (ForceGradient4::new(c, dt), DrivenForceGradient4::new(d, dt));
        let (mut a, mut b) = (fg.prepare(y0), dfg.prepare(0.0, y0));
        for k in 0..2000 {
            a = fg.step(a);
            b = dfg.step(k, b);
        }
        assert_eq!(a, b, "{preset:?}: fixed step");
    }
}

/// A step of the adaptive integrator lands on the ramp's end exactly.
#[test]
fn the_adaptive_integrator_steps_onto_the_ramp_end() {
    let d = driven(&params(0.0005, 0.0, 20.0), ramp(50.0, 3.3));
    let mut s = Dop853::new(d, 0.0, State::new(0.01, 0.0), AdaptiveOptions::default()).unwrap();
    let mut landed = false;
    while s.t_s() < 6.0 {
        s.step(6.0).unwrap();
        landed |= s.t_s() == 3.3;
        assert!(!(s.previous_t_s() < 3.3 && s.t_s() > 3.3), "stepped across");
    }
    assert!(landed);
}

/// The stroboscopic section: without modulation (ε = 0) every point keeps its start's energy
/// (the points lie on the level curve); with it they do not; the section of the mirrored
/// parameters is the mirror image of the section of the mirrored starts.
#[test]
fn stroboscopic_section_facts() {
    let options = AdaptiveOptions::with_tolerance(1e-12);
    let p = params(0.0005, 0.0, 40.0);
    let starts = section_starts(8);
    let still = driven(&p, modulated(0.0, 5.0));
    let c = Coefficients::from_params(&p);
    for &y0 in &starts {
        let mut points = Vec::new();
        stroboscopic_section(
            still,
            y0,
            std::f64::consts::TAU / 5.0,
            50,
            options,
            &mut points,
        )
        .unwrap();
        assert_eq!(points.len(), 50);
        for y in &points {
            assert!((-std::f64::consts::PI..std::f64::consts::PI).contains(&y.phi_rad));
            assert!(
                (c.energy(*y) - c.energy(y0)).abs() < 1e-9 * c.scale(),
                "{y:?}"
            );
        }
    }
    let drive = modulated(0.3, 25.0);
    let d = driven(&p, drive);
    let m = driven(&params(-0.0005, 0.0, -40.0), drive);
    let period = drive.period_s().unwrap();
    let mut changed = false;
    for (i, &y0) in starts.iter().enumerate() {
        let mirror_start = starts[starts.len() - 1 - i];
        assert_eq!(mirror_start.phi_rad, -y0.phi_rad);
        let (mut a, mut b) = (Vec::new(), Vec::new());
        stroboscopic_section(d, y0, period, 30, options, &mut a).unwrap();
        stroboscopic_section(m, mirror_start, period, 30, options, &mut b).unwrap();
        for (x, y) in a.iter().zip(&b) {
            // φ wraps into [−π, π): −(−π) is π, which wraps to −π.
            let dphi = (x.phi_rad + y.phi_rad).abs();
            assert!(
                dphi < 1e-12 || (dphi - std::f64::consts::TAU).abs() < 1e-12,
                "{x:?} {y:?}"
            );
            assert!((x.dphi_rad_per_s + y.dphi_rad_per_s).abs() < 1e-12);
            changed |= (c.energy(*x) - c.energy(y0)).abs() > 1e-3 * c.scale();
        }
    }
    assert!(changed, "the modulation changes the energy at the section");
}
