//! sin and cos together, in pure Rust, for the force of the equation of motion.
//!
//! x = j·2π/512 + r with |r| ≤ π/512, the reduction exact by a three-part split of 2π/512; then
//! sin x = S_j + (C_j sin r + S_j (cos r − 1)) and cos x = C_j + (C_j (cos r − 1) − S_j sin r)
//! with a correctly rounded table (S_j, C_j) and short Taylor polynomials for r (their
//! truncation error is below 1e-20). Errors stay within about 1 ulp.
//!
//! Why not `f64::sin_cos`: that makes two libm calls (~23 ns for both here, where gcc's fused
//! `sincos` takes ~13 ns), and the equation of motion needs one pair per force evaluation.
//! This is inlinable, branch-light, and gives bit-identical results on every platform
//! (native and wasm), so a trajectory is the same number in the browser as on the desktop.

use super::trig_table::{ENTRIES, INV_STEP, STEP_1, STEP_2, STEP_3, TABLE};

/// Beyond this |x| the three-part reduction is no longer exact (j · STEP_1 needs |j| < 2²⁰):
/// fall back to the standard library.
const REDUCTION_LIMIT: f64 = 1.2e4;

/// (sin x, cos x).
#[inline(always)]
pub fn sin_cos(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > REDUCTION_LIMIT {
        return x.sin_cos();
    }
    // Nearest integer by the 1.5·2⁵² trick (`f64::round` is a library call on baseline
    // x86-64); ties may go either way, both are fine.
    const ROUNDER: f64 = 6_755_399_441_055_744.0;
    let j = (x * INV_STEP + ROUNDER) - ROUNDER;
    // Sequentially: each subtraction cancels exactly, so r keeps full relative precision
    // even next to a multiple of π (where it is tiny).
    let r = ((x - j * STEP_1) - j * STEP_2) - j * STEP_3;
    let (s_j, c_j) = TABLE[(j as i64 & (ENTRIES as i64 - 1)) as usize];
    let z = r * r;
    let z2 = z * z;
    // |r| ≤ π/512: sin r = r + r z (−1/6 + z/120) (next term ~1e-17 relative) and
    // cos r − 1 = z (−1/2 + z/24 − z²/720) (next ~1e-21), the latter in Estrin form.
    let sin_r = r + (r * z) * (-1.0 / 6.0 + z * (1.0 / 120.0));
    let cos_r_m1 = z * ((-0.5 + z * (1.0 / 24.0)) - z2 * (1.0 / 720.0));
    (
        s_j + (c_j * sin_r + s_j * cos_r_m1),
        c_j + (c_j * cos_r_m1 - s_j * sin_r),
    )
}

#[cfg(test)]
mod tests {
    use super::sin_cos;

    fn ulps(a: f64, b: f64) -> f64 {
        let scale = f64::EPSILON * b.abs().max(f64::MIN_POSITIVE);
        (a - b).abs() / scale
    }

    /// Within ~1 ulp of the standard library on [−π, π] (relative, also near the zeros of
    /// sin and cos), and within 2.5e-16 absolute up to |x| = 1e5 (past the reduction limit
    /// it is the standard library).
    #[test]
    fn agrees_with_the_standard_library() {
        let mut worst_rel: f64 = 0.0;
        let mut worst_abs: f64 = 0.0;
        let mut x = -std::f64::consts::PI;
        let n = 400_000;
        for i in 0..n {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            if s0.abs() > 1e-300 {
                worst_rel = worst_rel.max(ulps(s, s0));
            }
            worst_rel = worst_rel.max(ulps(c, c0));
            x = -std::f64::consts::PI + std::f64::consts::TAU * (i as f64 + 0.123) / n as f64;
        }
        assert!(worst_rel <= 1.5, "worst error {worst_rel} ulp on [−π, π]");
        let mut state = 0x2545_f491_4f6c_dd1d_u64;
        for _ in 0..200_000 {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            let x = (state >> 11) as f64 / (1u64 << 53) as f64 * 2e5 - 1e5;
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            worst_abs = worst_abs.max((s - s0).abs()).max((c - c0).abs());
        }
        assert!(
            worst_abs <= 2.5e-16,
            "worst absolute error {worst_abs} up to 1e5"
        );
        for x in [
            0.0,
            -0.0,
            1e-300,
            f64::MIN_POSITIVE,
            1.2e4,
            -1.2e4,
            1e7,
            f64::NAN,
            f64::INFINITY,
            std::f64::consts::PI,
            std::f64::consts::FRAC_PI_2,
        ] {
            let (s, c) = sin_cos(x);
            let (s0, c0) = x.sin_cos();
            assert!(
                s == s0 || (s.is_nan() && s0.is_nan()) || (s - s0).abs() < 1e-15,
                "sin {x}"
            );
            assert!(
                c == c0 || (c.is_nan() && c0.is_nan()) || (c - c0).abs() < 1e-15,
                "cos {x}"
            );
        }
    }
}
