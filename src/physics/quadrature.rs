//! Globally adaptive Gauss–Kronrod (7, 15) quadrature, QUADPACK's QAG strategy: always bisect
//! the interval with the largest error estimate. Fixed-capacity storage: no allocation.

/// Abscissae of the 15-point Kronrod rule on [−1, 1] (non-negative half; the Gauss points
/// are the odd indices and 0).
const XGK: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
/// Weights of the 15-point Kronrod rule.
const WGK: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
/// Weights of the 7-point Gauss rule (at XGK[1], XGK[3], XGK[5], XGK[7]).
const WG: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

const MAX_INTERVALS: usize = 400;

/// Result of a quadrature.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Quadrature {
    /// The integral's estimate.
    pub value: f64,
    /// Estimated absolute error.
    pub error: f64,
    /// Whether the requested tolerance was met.
    pub converged: bool,
}

/// One Gauss–Kronrod (7, 15) estimate on [a, b]: (Kronrod value, |Kronrod − Gauss|).
fn gk15(f: &mut impl FnMut(f64) -> f64, a: f64, b: f64) -> (f64, f64) {
    let centre = 0.5 * (a + b);
    let half = 0.5 * (b - a);
    let fc = f(centre);
    let mut kronrod = WGK[7] * fc;
    let mut gauss = WG[3] * fc;
    for i in 0..7 {
        let dx = half * XGK[i];
        let sum = f(centre - dx) + f(centre + dx);
        kronrod += WGK[i] * sum;
        if i % 2 == 1 {
            gauss += WG[i / 2] * sum;
        }
    }
    (kronrod * half, ((kronrod - gauss) * half).abs())
}

/// ∫_a^b f, to relative tolerance `rel_tol` (or the limits of double precision).
pub fn integrate(mut f: impl FnMut(f64) -> f64, a: f64, b: f64, rel_tol: f64) -> Quadrature {
    let mut intervals = [(0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64); MAX_INTERVALS]; // (a, b, value, error)
    let (v, e) = gk15(&mut f, a, b);
    intervals[0] = (a, b, v, e);
    let mut n = 1;
    loop {
        let (total, total_err) = intervals[..n]
            .iter()
            .fold((0.0, 0.0), |(s, e), iv| (s + iv.2, e + iv.3));
        let target = rel_tol * total.abs();
        if total_err <= target || total_err <= 1e-300 {
            return Quadrature {
                value: total,
                error: total_err,
                converged: total.is_finite(),
            };
        }
        // Bisect the interval with the largest error.
        let Some((worst, _)) = intervals[..n]
            .iter()
            .enumerate()
            .max_by(|x, y| x.1.3.total_cmp(&y.1.3))
        else {
            break;
        };
        let (lo, hi, _, _) = intervals[worst];
        let mid = 0.5 * (lo + hi);
        if n >= MAX_INTERVALS || !(lo < mid && mid < hi) {
            return Quadrature {
                value: total,
                error: total_err,
                converged: false,
            };
        }
        let (v1, e1) = gk15(&mut f, lo, mid);
        let (v2, e2) = gk15(&mut f, mid, hi);
        intervals[worst] = (lo, mid, v1, e1);
        intervals[n] = (mid, hi, v2, e2);
        n += 1;
    }
    Quadrature {
        value: f64::NAN,
        error: f64::INFINITY,
        converged: false,
    }
}
