//! The integrators: energy behaviour over long runs and measured orders of convergence.

#![allow(clippy::unwrap_used)] // tests may unwrap (DEVELOPERS.md: no unwrap outside tests)

use gyrorotor::physics::integrators::{
    AdaptiveOptions, Dop853, ForceGradient4, Yoshida4, integrate_many_to, integrate_samples,
};
use gyrorotor::physics::{Coefficients, PhasePortrait, Preset, State};

fn figure_eight() -> (Coefficients, PhasePortrait) {
    let c = Coefficients::from_params(&Preset::FigureEight.params());
    (c, PhasePortrait::new(c))
}

/// Max relative energy error |E − E0| / (|k_g| + |k_c| + |k_a|) over each of `blocks` equal
/// blocks of `steps` calls of `next` (one integrator step each, returning the new state).
fn block_energy_errors(
    c: Coefficients,
    y0: State,
    steps: u64,
    blocks: u64,
    mut next: impl FnMut() -> State,
) -> Vec<f64> {
    let e0 = c.energy(y0);
    let scale = c.scale();
    (0..blocks)
        .map(|_| {
            (0..steps / blocks)
                .map(|_| (c.energy(next()) - e0).abs() / scale)
                .fold(0.0, f64::max)
        })
        .collect()
}

fn symplectic_energy_errors(
    c: Coefficients,
    y0: State,
    dt: f64,
    steps: u64,
    blocks: u64,
) -> Vec<f64> {
    let integrator = Yoshida4::new(c, dt);
    let mut y = y0;
    block_energy_errors(c, y0, steps, blocks, || {
        y = integrator.step(y);
        y
    })
}

/// Bound on the relative energy error |ΔE| / (|k_g| + |k_c| + |k_a|) of Yoshida-4 at
/// dt = T/100 (measured: 4.7e-6 for the lobe libration, less for the others). The error is
/// O(dt⁴) and does not grow with time.
const SYMPLECTIC_ENERGY_BOUND: f64 = 1e-5;

#[test]
fn symplectic_energy_bounded_over_ten_thousand_periods() {
    let (c, portrait) = figure_eight();
    // A libration in the right lobe, a libration around the whole eight, and a rotation.
    for y0 in [
        State::new(1.0, 0.0),
        State::new(0.1, 9.0),
        State::new(0.0, 20.0),
    ] {
        let period = portrait.period_s(y0).unwrap();
        let dt = period / 100.0;
        let blocks = 10;
        for (name, errors, bound) in [
            (
                "force gradient",
                force_gradient_energy_errors(c, y0, dt, 100 * 10_000, blocks),
                FORCE_GRADIENT_ENERGY_BOUND,
            ),
            (
                "Yoshida",
                symplectic_energy_errors(c, y0, dt, 100 * 10_000, blocks),
                SYMPLECTIC_ENERGY_BOUND,
            ),
        ] {
            let first = errors[0];
            let last = errors[blocks as usize - 1];
            let worst = errors.iter().cloned().fold(0.0, f64::max);
            println!(
                "{name}, y0 = {y0:?}: T = {period:.6} s, max rel. energy error {worst:.3e}, first block {first:.3e}, last {last:.3e}"
            );
            assert!(worst < bound, "{name}: energy error {worst:e} for {y0:?}");
            // No secular growth: the last thousand periods are no worse than the first (the
            // error oscillates; 2× allows for where in its oscillation each block ends).
            assert!(
                last <= 2.0 * first + 1e-15,
                "{name}: drift: first {first:e}, last {last:e}"
            );
        }
    }
}

/// The same for the force-gradient integrator (the live one).
fn force_gradient_energy_errors(
    c: Coefficients,
    y0: State,
    dt: f64,
    steps: u64,
    blocks: u64,
) -> Vec<f64> {
    let integrator = ForceGradient4::new(c, dt);
    let mut y = integrator.prepare(y0);
    block_energy_errors(c, y0, steps, blocks, || {
        y = integrator.step(y);
        y.state
    })
}

/// Bound for the force-gradient integrator at dt = T/100 (measured: 2.3e-7 at most, for the
/// orbit round the whole eight; 8e-10 in a lobe).
const FORCE_GRADIENT_ENERGY_BOUND: f64 = 5e-7;

/// DOP853 is not symplectic: its energy error drifts linearly in time (measured here:
/// 1.6e-12 of the scale per second for the fast rotation at tol 1e-12). Over 50 s — 145 turns
/// of the rotation, 20 periods of the slow libration — it stays within 1e-10 of the scale.
#[test]
fn adaptive_energy_at_tol_1e12() {
    let (c, _) = figure_eight();
    let scale = c.scale();
    let mut out = Vec::new();
    for y0 in [
        State::new(1.2, 0.0),
        State::new(0.1, 9.0),
        State::new(0.0, 20.0),
    ] {
        integrate_samples(
            c,
            y0,
            50.0,
            501,
            AdaptiveOptions::with_tolerance(1e-12),
            &mut out,
        )
        .unwrap();
        let e0 = c.energy(y0);
        let worst = out
            .iter()
            .map(|s| (s.energy - e0).abs())
            .fold(0.0, f64::max);
        println!("y0 = {y0:?}: max |ΔE| / scale = {:.3e}", worst / scale);
        assert!(worst <= 1e-10 * scale, "|ΔE| = {worst:e} for {y0:?}");
    }
}

/// log2 of the error ratio when the step halves.
fn observed_order(err_h: f64, err_half: f64) -> f64 {
    (err_h / err_half).log2()
}

/// Asserts that `err(n)` (the error with n steps) falls like n^(−expected) between each n in
/// `ns` and 2n, within `tol`.
fn assert_order(name: &str, err: impl Fn(u64) -> f64, ns: &[u64], expected: f64, tol: f64) {
    for &n in ns {
        let (e1, e2) = (err(n), err(2 * n));
        let order = observed_order(e1, e2);
        println!("{name}, n = {n}: errors {e1:.3e} {e2:.3e}, observed order {order:.3}");
        assert!(
            (order - expected).abs() < tol,
            "{name}: order {order} at n = {n}"
        );
    }
}

fn reference(c: Coefficients, y0: State, t_end: f64) -> State {
    let mut s = Dop853::new(c, 0.0, y0, AdaptiveOptions::with_tolerance(1e-14)).unwrap();
    s.advance_to(t_end).unwrap()
}

fn distance(a: State, b: State) -> f64 {
    (a.phi_rad - b.phi_rad).hypot(a.dphi_rad_per_s - b.dphi_rad_per_s)
}

#[test]
fn symplectic_order_is_four() {
    let (c, _) = figure_eight();
    let y0 = State::new(1.2, 3.0);
    let t_end = 2.0;
    let exact = reference(c, y0, t_end);
    let err = |n: u64| {
        let dt = t_end / n as f64;
        distance(Yoshida4::new(c, dt).steps(y0, n), exact)
    };
    assert_order("Yoshida", err, &[200, 400, 800], 4.0, 0.2);
}

#[test]
fn force_gradient_order_is_four() {
    let (c, _) = figure_eight();
    let y0 = State::new(1.2, 3.0);
    let t_end = 2.0;
    let exact = reference(c, y0, t_end);
    let err = |n: u64| distance(ForceGradient4::new(c, t_end / n as f64).steps(y0, n), exact);
    assert_order("force gradient", err, &[100, 200, 400], 4.0, 0.2);
    // Against Yoshida at the same step: a far smaller error constant.
    let yoshida = distance(Yoshida4::new(c, t_end / 200.0).steps(y0, 200), exact);
    println!(
        "at n = 200: Yoshida {yoshida:.3e}, force gradient {:.3e}",
        err(200)
    );
}

#[test]
fn lockstep_adaptive_integrations_equal_single_ones() {
    let (c, _) = figure_eight();
    let starts: Vec<State> = (0..7)
        .map(|i| State::new(-3.0 + i as f64, 2.0 * i as f64 - 5.0))
        .collect();
    let options = AdaptiveOptions::with_tolerance(1e-10);
    let mut out = Vec::new();
    integrate_many_to(c, &starts, 30.0, options, &mut out).unwrap();
    assert_eq!(out.len(), starts.len());
    for (y0, y) in starts.iter().zip(&out) {
        let mut s = Dop853::new(c, 0.0, *y0, options).unwrap();
        assert_eq!(*y, s.advance_to(30.0).unwrap(), "bit-identical for {y0:?}");
    }
    let mut parallel = Vec::new();
    gyrorotor::physics::integrators::integrate_many_to_parallel(
        c,
        &starts,
        30.0,
        options,
        2,
        &mut parallel,
    )
    .unwrap();
    assert_eq!(parallel, out, "threads change nothing");
}

#[test]
fn batched_steps_equal_single_steps() {
    let (c, _) = figure_eight();
    let fg = ForceGradient4::new(c, 1e-3);
    let starts: Vec<State> = (0..7)
        .map(|i| State::new(-3.0 + i as f64, 0.5 * i as f64))
        .collect();
    let mut batch: Vec<_> = starts.iter().map(|&y| fg.prepare(y)).collect();
    fg.steps_batch(&mut batch, 1234);
    for (y0, b) in starts.iter().zip(&batch) {
        assert_eq!(b.state, fg.steps(*y0, 1234), "bit-identical");
    }
}

#[test]
fn dop853_order_is_eight() {
    let (c, _) = figure_eight();
    let y0 = State::new(1.2, 3.0);
    let t_end = 2.0;
    let fixed = |n: u64| {
        let mut s = Dop853::new(c, 0.0, y0, AdaptiveOptions::default()).unwrap();
        let h = t_end / n as f64;
        for _ in 0..n {
            s.step_fixed(h);
        }
        s.state()
    };
    // Reference: the same formula with a far smaller step (its error ~1e-20, below rounding).
    let exact = fixed(2000);
    assert!(distance(exact, reference(c, y0, t_end)) < 1e-11);
    // Pre-asymptotic at these large steps (8.6–8.7 measured), hence ±0.8.
    assert_order("DOP853", |n| distance(fixed(n), exact), &[20, 40], 8.0, 0.8);
}

#[test]
fn adaptive_error_follows_tolerance() {
    let (c, _) = figure_eight();
    let y0 = State::new(0.1, 9.0);
    let t_end = 20.0;
    let exact = reference(c, y0, t_end);
    let mut previous = f64::INFINITY;
    for tol in [1e-6, 1e-8, 1e-10, 1e-12] {
        let mut s = Dop853::new(c, 0.0, y0, AdaptiveOptions::with_tolerance(tol)).unwrap();
        let err = distance(s.advance_to(t_end).unwrap(), exact);
        println!("tol {tol:e}: error {err:.3e}, {} steps", s.steps());
        // The global error over ~10 periods is proportional to tol (within a constant):
        // each 100× tighter tolerance gains at least 20×.
        assert!(err < 1e4 * tol, "error {err:e} at tol {tol:e}");
        assert!(err * 20.0 < previous, "error {err:e} after {previous:e}");
        previous = err;
    }
}

#[test]
fn dense_output_matches_landing_exactly() {
    let (c, _) = figure_eight();
    let y0 = State::new(0.1, 9.0);
    let mut out = Vec::new();
    integrate_samples(
        c,
        y0,
        10.0,
        1001,
        AdaptiveOptions::with_tolerance(1e-12),
        &mut out,
    )
    .unwrap();
    for sample in out.iter().step_by(97) {
        let landed = reference(c, y0, sample.t_s);
        assert!(
            distance(sample.state, landed) < 1e-9,
            "at t = {}",
            sample.t_s
        );
    }
    assert_eq!(out.len(), 1001);
    assert_eq!(out[1000].t_s, 10.0);
}

#[test]
fn symplectic_and_adaptive_agree() {
    let (c, _) = figure_eight();
    let y0 = State::new(0.0, 20.0);
    let t_end = 5.0;
    let exact = reference(c, y0, t_end);
    let y = Yoshida4::new(c, 1e-4).steps(y0, 50_000);
    assert!(distance(y, exact) < 1e-9, "{y:?} vs {exact:?}");
}
