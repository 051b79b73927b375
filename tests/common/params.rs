//! Parameters for property tests.

use gyrorotor::physics::{ParamValues, Params};
use proptest::prelude::*;

/// Any valid parameters over the whole allowed ranges: both ends of every range and zero
/// where allowed, log-uniform lengths, rates and masses, β uniform in degrees over [0°, 90°]
/// plus the k_c = 0 skew of typical discs (tan β = r/(2e) near 56°).
pub fn any_params() -> impl Strategy<Value = Params> {
    let log = |lo: f64, hi: f64| (lo.ln()..hi.ln()).prop_map(f64::exp);
    (
        prop_oneof![Just(0.0), Just(1e3), log(1e-6, 1e3)],
        prop_oneof![Just(1e-6), Just(1e3), log(1e-6, 1e3)],
        prop_oneof![Just(0.0), Just(90.0), 0.0f64..=90.0, 55.0f64..58.0],
        prop_oneof![Just(0.0), Just(1e3), Just(-1e3), -1e3f64..1e3, -0.1f64..0.1],
        prop_oneof![
            Just(0.0),
            Just(1e4),
            Just(-1e4),
            -1e4f64..1e4,
            -80.0f64..80.0
        ],
        prop_oneof![Just(0.0), Just(1e3), 0.0f64..1e3],
        prop_oneof![Just(1e-9), Just(1e9), log(1e-9, 1e9)],
        prop_oneof![Just(0.0), Just(1e3), Just(-1e3), -1e3f64..1e3],
    )
        .prop_map(|(e, r, b, a, w, g, m, x0)| {
            Params::new(ParamValues {
                e_m: e,
                r_m: r,
                beta_deg: b,
                a_m: a,
                omega2_rad_per_s: w,
                g_m_per_s2: g,
                m_kg: m,
                x0_m: x0,
            })
            .expect("every generated value is in its range")
        })
}
