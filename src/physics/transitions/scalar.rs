//! Scalar root and minimum bracketing for the transitions: safeguarded regula falsi and
//! golden-section search, both down to the last few bits, generic over a fallible function.

/// The minimum of f on [lo, hi] by golden-section search down to rounding (≤ 100 steps).
pub(super) fn golden_min<E>(
    f: impl Fn(f64) -> Result<f64, E>,
    mut lo: f64,
    mut hi: f64,
) -> Result<(f64, f64), E> {
    const INV_PHI: f64 = 0.618_033_988_749_894_8;
    let mut x1 = hi - INV_PHI * (hi - lo);
    let mut x2 = lo + INV_PHI * (hi - lo);
    let (mut f1, mut f2) = (f(x1)?, f(x2)?);
    for _ in 0..100 {
        if f1 < 0.0 || f2 < 0.0 || hi - lo <= 4.0 * f64::EPSILON * lo.abs().max(hi.abs()) {
            break;
        }
        if f1 <= f2 {
            hi = x2;
            (x2, f2) = (x1, f1);
            x1 = hi - INV_PHI * (hi - lo);
            f1 = f(x1)?;
        } else {
            lo = x1;
            (x1, f1) = (x2, f2);
            x2 = lo + INV_PHI * (hi - lo);
            f2 = f(x2)?;
        }
    }
    Ok(if f1 <= f2 { (x1, f1) } else { (x2, f2) })
}

/// A root of f between a and b, where f(a) and f(b) are non-zero with opposite signs: the
/// Illinois variant of regula falsi, with a bisection whenever a step fails to halve the
/// bracket, until the bracket is a few units in the last place wide (≤ 200 steps).
pub(super) fn refine_root<E>(
    f: &impl Fn(f64) -> Result<f64, E>,
    mut a: f64,
    mut fa: f64,
    mut b: f64,
    mut fb: f64,
) -> Result<f64, E> {
    let mut side = 0i8; // which end was kept last: for the Illinois halving
    for _ in 0..200 {
        let width = (b - a).abs();
        if width <= 2.0 * f64::EPSILON * a.abs().max(b.abs()) || width == 0.0 {
            break;
        }
        let falsi = (a * fb - b * fa) / (fb - fa);
        let mid = 0.5 * (a + b);
        let lo = a.min(b);
        let hi = a.max(b);
        let mut x = if falsi > lo && falsi < hi { falsi } else { mid };
        if x == a || x == b {
            x = mid;
            if x == a || x == b {
                break;
            }
        }
        let fx = f(x)?;
        if fx == 0.0 {
            return Ok(x);
        }
        if (fx < 0.0) == (fa < 0.0) {
            (a, fa) = (x, fx);
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        } else {
            (b, fb) = (x, fx);
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        }
        if (b - a).abs() > 0.5 * width {
            // Slow progress: bisect once.
            let m = 0.5 * (a + b);
            let fm = f(m)?;
            if fm == 0.0 {
                return Ok(m);
            }
            if (fm < 0.0) == (fa < 0.0) {
                (a, fa) = (m, fm);
            } else {
                (b, fb) = (m, fm);
            }
            side = 0;
        }
    }
    Ok(if fa.abs() <= fb.abs() { a } else { b })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refine_root_reaches_the_last_bits() {
        let f = |x: f64| Ok::<f64, ()>(x * x * x - 2.0);
        let root = refine_root(&f, 0.0, -2.0, 10.0, 998.0);
        assert_eq!(root.map(|r| (r - 2f64.cbrt()).abs() < 4e-16), Ok(true));
    }

    #[test]
    fn golden_min_finds_the_minimum() {
        let f = |x: f64| Ok::<f64, ()>((x - 0.3) * (x - 0.3) + 1.0);
        let (x, fx) = golden_min(f, -2.0, 5.0).unwrap();
        assert!(
            (x - 0.3).abs() < 1e-7 && (fx - 1.0).abs() < 1e-14,
            "{x} {fx}"
        );
    }
}
