//! The kind of phase portrait at a parameter point, and the regime atlas over two parameters
//! (physics.md §4: four equilibria inside the astroid, two outside; the symmetric cases).

use super::{Coefficients, EquilibriumKind, ParamError, ParamField, Params};

/// What kind of phase portrait a parameter point has: its equilibria and the symmetries that
/// decide how its separatrices nest.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, serde::Serialize)]
pub struct Regime {
    /// Number of centres (0 to 2).
    pub centers: u8,
    /// Number of saddles (0 to 2).
    pub saddles: u8,
    /// Number of degenerate equilibria (V'' = 0 to rounding: on a fold or at the pitchfork).
    pub degenerate: u8,
    /// V is constant (k_g = k_c = k_a = 0): every φ is an equilibrium, none is listed.
    pub potential_constant: bool,
    /// Sign of the paper's Ω² = k_c: +1, −1, or 0 where it vanishes (λ, ψ undefined).
    pub omega_sq_sign: i8,
    /// A symmetric case: k_a = 0 (ψ = 0, a perfect pitchfork: V even in φ) or k_g = 0
    /// (λ = 0: V unchanged by φ → π − φ; with |ψ| < 1 its two saddles share one energy).
    pub symmetric: bool,
}

impl Regime {
    /// The regime of the potential with these coefficients.
    pub fn of(c: &Coefficients) -> Self {
        if c.potential_is_constant() {
            return Self {
                potential_constant: true,
                symmetric: true,
                ..Self::default()
            };
        }
        let eq = c.equilibria();
        // At most 4 of each: the casts cannot truncate.
        let count = |kind| eq.count(kind) as u8;
        let omega_sq_sign = match c.omega_sq() {
            Some(k) if k > 0.0 => 1,
            Some(_) => -1,
            None => 0,
        };
        Self {
            centers: count(EquilibriumKind::Center),
            saddles: count(EquilibriumKind::Saddle),
            degenerate: count(EquilibriumKind::Degenerate),
            potential_constant: false,
            omega_sq_sign,
            symmetric: c.k_a == 0.0 || c.k_g == 0.0,
        }
    }

    /// The regime at physical parameters.
    pub fn at(p: &Params) -> Self {
        Self::of(&Coefficients::from_params(p))
    }

    /// Total number of equilibria listed.
    pub fn equilibria(&self) -> u8 {
        self.centers + self.saddles + self.degenerate
    }

    /// A short name of the portrait, as the presets call them: "constant potential",
    /// "tilted pendulum" (k_c = 0), "pendulum" (one well, symmetric), "one-sided separatrix"
    /// (one tilted well), "figure eight" / "tilted eight" (Ω² > 0, four equilibria),
    /// "double figure eight" / "tilted double eight" (Ω² < 0, four equilibria), "degenerate"
    /// (on a transition).
    pub fn name(&self) -> &'static str {
        if self.potential_constant {
            return "constant potential";
        }
        if self.degenerate > 0 {
            return "degenerate";
        }
        match (self.equilibria(), self.omega_sq_sign, self.symmetric) {
            (_, 0, _) => "tilted pendulum",
            (4, 1, true) => "figure eight",
            (4, 1, false) => "tilted eight",
            (4, _, true) => "double figure eight",
            (4, _, false) => "tilted double eight",
            (_, _, true) => "pendulum",
            _ => "one-sided separatrix",
        }
    }
}

/// The regime atlas: the regime at every point of a grid over two parameters (the others as
/// in `base`), `ys.len()` rows of `xs.len()`, row by row (y outer, x inner). Fails on the
/// first grid value outside its field's range.
pub fn atlas(
    base: &Params,
    x: ParamField,
    xs: &[f64],
    y: ParamField,
    ys: &[f64],
) -> Result<Vec<Regime>, ParamError> {
    let mut out = Vec::with_capacity(xs.len() * ys.len());
    for &yv in ys {
        let row = base.with(y, yv)?;
        for &xv in xs {
            out.push(Regime::at(&row.with(x, xv)?));
        }
    }
    Ok(out)
}

/// [`atlas`] on every core (native only): rows are shared out among scoped threads; the
/// result is the same, cell for cell.
#[cfg(not(target_arch = "wasm32"))]
pub fn atlas_parallel(
    base: &Params,
    x: ParamField,
    xs: &[f64],
    y: ParamField,
    ys: &[f64],
) -> Result<Vec<Regime>, ParamError> {
    let threads = super::parallel::available_threads().min(ys.len().max(1));
    if threads <= 1 {
        return atlas(base, x, xs, y, ys);
    }
    let parts = super::parallel::map_chunks(ys, ys.len().div_ceil(threads), |rows| {
        atlas(base, x, xs, y, rows)
    });
    let mut out = Vec::with_capacity(xs.len() * ys.len());
    for part in parts {
        match part {
            Ok(part) => out.extend(part?),
            // A thread panics only on a bug: let that panic surface here.
            Err(payload) => std::panic::resume_unwind(payload),
        }
    }
    Ok(out)
}

/// `n` values evenly spaced over [from, to], both ends exact (n ≥ 2; n = 1 gives `from`).
pub fn linspace(from: f64, to: f64, n: usize) -> Vec<f64> {
    match n {
        0 => Vec::new(),
        1 => vec![from],
        _ => (0..n)
            .map(|k| {
                if k + 1 == n {
                    to
                } else {
                    from + (to - from) * k as f64 / (n - 1) as f64
                }
            })
            .collect(),
    }
}

/// The support rate ω2 [rad/s] and offset a [m] that put the paper's (λ, ψ) at the given
/// point, the other parameters as in `base`, and why not where they cannot.
///
/// ψ = k_a / k_c = a · 4 e sin β / (r² N) does not depend on ω2, and λ = k_g / k_c =
/// g · 4 e sin β / (r² N ω2²) does not depend on a (physics.md §2): so a follows from ψ and
/// |ω2| from λ (ω2 keeps the sign of `base`'s). λ has the sign of N, whatever ω2: a λ of the
/// other sign is reached as closely as the range allows (|ω2| at its largest). Values beyond
/// the allowed ranges are clamped to them. Errors: λ, ψ undefined (N = 0: tan β = r/(2e)),
/// or fixed at 0 (e = 0 or β = 0).
pub fn omega2_and_a_for(base: &Params, lambda: f64, psi: f64) -> Result<(f64, f64), String> {
    if !(lambda.is_finite() && psi.is_finite()) {
        return Err("λ and ψ must be finite".to_owned());
    }
    // Per unit ω2² and unit a: k_c = ω2² n, k_a = ω2² a q, k_g = g q.
    let unit = base
        .with(ParamField::Omega2, 1.0)
        .and_then(|p| p.with(ParamField::A, 1.0))
        .map_err(|e| e.to_string())?;
    let c = Coefficients::from_params(&unit);
    let (n, q) = (c.k_c, c.k_a);
    if n == 0.0 {
        return Err(
            "λ and ψ are undefined at this skew: k_c = 0 for every ω2 (tan β = r/(2e))".to_owned(),
        );
    }
    if q == 0.0 {
        return Err("λ = ψ = 0 for every ω2 and a here (e = 0 or β = 0)".to_owned());
    }
    let a_range = ParamField::A.range();
    let a_m = (psi * n / q).clamp(a_range.min, a_range.max);
    let w_range = ParamField::Omega2.range();
    let sign = if base.omega2_rad_per_s() < 0.0 {
        -1.0
    } else {
        1.0
    };
    let w2 = c.k_g / (lambda * n);
    let magnitude = if c.k_g == 0.0 {
        // g = 0: λ = 0 for every ω2; keep the current rate (or 1 rad/s from rest).
        let w = base.omega2_rad_per_s().abs();
        if w > 0.0 { w } else { 1.0 }
    } else if w2 > 0.0 && w2.is_finite() {
        w2.sqrt().min(w_range.max)
    } else {
        w_range.max
    };
    Ok((sign * magnitude, a_m))
}
