//! Periods measured by integration (DOP853 at tol 1e-13, on its dense output): the
//! independent check of every period the quadrature gives.

use std::f64::consts::TAU;

use gyrorotor::physics::integrators::{AdaptiveOptions, Dop853};
use gyrorotor::physics::{Coefficients, State};

/// Finds the first time after `after` where g(state) crosses zero upwards, on the dense output.
pub fn next_crossing(s: &mut Dop853, after: f64, g: &impl Fn(State) -> f64) -> f64 {
    loop {
        let t0 = s.t_s();
        let g0 = g(s.state());
        s.step(f64::INFINITY).expect("the integration proceeds");
        let g1 = g(s.state());
        if s.t_s() > after && g0 < 0.0 && g1 >= 0.0 {
            // Bisection on the dense output of this step.
            let (mut lo, mut hi) = (t0, s.t_s());
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if mid <= lo || mid >= hi {
                    break;
                }
                if g(s.dense_state(mid)) < 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            return 0.5 * (lo + hi);
        }
    }
}

/// The period by integration: successive upward crossings of φ' = 0 (libration) or the time
/// for φ to advance by 2π (rotation), on DOP853 at tol 1e-13.
pub fn integrated_period(c: Coefficients, y0: State, rotation: bool) -> f64 {
    let mut s = Dop853::new(c, 0.0, y0, AdaptiveOptions::with_tolerance(1e-13))
        .expect("the integration proceeds");
    if rotation {
        let sign = y0.dphi_rad_per_s.signum();
        let target = y0.phi_rad + sign * TAU;
        let g = move |y: State| sign * (y.phi_rad - target);
        next_crossing(&mut s, 0.0, &g)
    } else {
        let g = |y: State| y.dphi_rad_per_s;
        let t1 = next_crossing(&mut s, 0.0, &g);
        let t2 = next_crossing(&mut s, t1, &g);
        t2 - t1
    }
}
