//! The equilibria along a sweep, continued from one value to the next by Newton's method on V'
//! where that is safe (a tenth of the cost of finding them afresh on a fine sweep).

use super::astroid_excess;
use crate::physics::equilibria::{Equilibria, EquilibriumKind};
use crate::physics::roots::ROUNDING_REL;
use crate::physics::{Coefficients, wrap_angle};

/// The equilibria at `c` continued from `previous` (those at a nearby parameter value), or
/// found afresh by [`Coefficients::equilibria`] where continuation cannot be trusted: the
/// astroid's count differs or is undefined, a Newton step jumps more than 0.1 rad or does not
/// settle in 12 steps, a root changes kind or becomes degenerate, or two roots merge.
pub(super) fn continued_equilibria(c: &Coefficients, previous: Option<&Equilibria>) -> Equilibria {
    let fresh = || c.equilibria();
    let Some(previous) = previous else {
        return fresh();
    };
    let g = astroid_excess(c);
    let expected = if g < 0.0 { 4 } else { 2 };
    if g == 0.0 || previous.len() != expected {
        return fresh();
    }
    let unit = c.normalised();
    let unit_scale = unit.scale();
    let mut found = [(0.0, EquilibriumKind::Degenerate); 4];
    for (slot, e) in found.iter_mut().zip(previous.iter()) {
        let Some(phi_rad) = newton_on_v1(&unit, e.phi_rad) else {
            return fresh();
        };
        let kind = EquilibriumKind::from_unit_v2(unit.potential_d2(phi_rad), unit_scale);
        if kind != e.kind || unit.potential_d1(phi_rad).abs() > ROUNDING_REL * unit_scale {
            return fresh();
        }
        *slot = (wrap_angle(phi_rad), kind);
    }
    let found = &mut found[..expected];
    found.sort_by(|x, y| x.0.total_cmp(&y.0));
    let distinct = found
        .windows(2)
        .all(|w| w[1].0 - w[0].0 > MIN_SEPARATION_RAD)
        && found[0].0 + std::f64::consts::TAU - found[expected - 1].0 > MIN_SEPARATION_RAD;
    if !distinct {
        return fresh();
    }
    let mut out = Equilibria::default();
    for &(phi_rad, kind) in found.iter() {
        out.push(c.equilibrium_at(phi_rad, kind));
    }
    out
}

/// Continued roots closer than this are taken as one found twice (distinct roots are never
/// this close away from a fold, where continuation is not used).
const MIN_SEPARATION_RAD: f64 = 1e-6;

/// Newton's method on V' of normalised coefficients from `start`: the root, or `None` if a step
/// exceeds 0.1 rad (the start is not in the root's basin) or it does not settle in 12 steps.
fn newton_on_v1(unit: &Coefficients, start: f64) -> Option<f64> {
    let mut phi = start;
    for _ in 0..12 {
        let (s, c) = crate::physics::trig::sin_cos(phi);
        let d1 = unit.k_g * s - unit.k_a * c - unit.k_c * s * c;
        let d2 = unit.k_g * c + unit.k_a * s - unit.k_c * (c - s) * (c + s);
        let step = d1 / d2;
        if step.is_nan() || step.abs() > 0.1 {
            return None; // a NaN step: V'' = 0
        }
        phi -= step;
        if step.abs() <= 4.0 * f64::EPSILON * (1.0 + phi.abs()) {
            return Some(phi);
        }
    }
    None
}
