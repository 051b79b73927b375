//! The potential view's model: V(φ) at the parameters' ω2 (at ω2(t), the instantaneous
//! potential, under a programme) or, with a free support, the reduced system's effective
//! potential U_eff(φ1) [J] at the selected trajectory's p2; its equilibria; the selected
//! trajectory's energy (dashed) and its ball at φ now; where asked, V for the five overlay
//! values of one parameter over its slider range (driven support: U_eff has no such family).

use std::f64::consts::PI;

use super::palette::overlay_slot;
use super::ranges::{field_label, overlay_values};
use super::{Corner, Item, PlotModel, Role, Shape, bounds, equilibrium_markers, padded};
use crate::physics::free_support::Support;
use crate::physics::reduced::ReducedSystem;
use crate::physics::{Coefficients, EquilibriumKind, ParamField, wrap_angle};
use crate::sim::Sim;

/// Points of each curve over [−π, π] (both ends included).
pub const CURVE_POINTS: usize = 600;
/// Points of each overlay curve.
pub const OVERLAY_POINTS: usize = 400;
/// Width of the potential's curve [pt].
pub const CURVE_WIDTH_PT: f64 = 2.0;
/// Width of an overlay curve and of the energy line [pt].
pub const THIN_WIDTH_PT: f64 = 1.0;
/// Radius of the selected trajectory's ball [pt].
pub const BALL_RADIUS_PT: f64 = super::BASE_MARKER_RADIUS_PT + 2.5;

/// The energy curve the view shows, by the support's motion.
#[derive(Clone, Copy, Debug)]
pub enum Curve<'a> {
    /// V(φ) [1/s²] of these coefficients (the parameters', or the instantaneous ones at
    /// ω2(t)).
    V(Coefficients),
    /// U_eff(φ1) [J] of the free support's reduced system.
    UEff(&'a ReducedSystem),
}

impl<'a> Curve<'a> {
    /// The curve of the simulation as it stands.
    pub fn of(sim: &'a Sim) -> Self {
        match sim.free_mode() {
            Some(free) => Self::UEff(free.reduced()),
            None => Self::V(sim.portrait_now().coefficients),
        }
    }

    /// Its value at φ.
    pub fn at(&self, phi_rad: f64) -> f64 {
        match self {
            Self::V(c) => c.potential(phi_rad),
            Self::UEff(r) => r.u_eff(phi_rad),
        }
    }

    /// Its equilibria (kind, φ*, energy there).
    pub fn equilibria(&self, sim: &Sim) -> Vec<(EquilibriumKind, f64, f64)> {
        match self {
            Self::V(_) => sim
                .portrait_now()
                .equilibria
                .iter()
                .map(|e| (e.kind, e.phi_rad, e.energy))
                .collect(),
            Self::UEff(r) => r
                .equilibria()
                .iter()
                .map(|e| (e.kind, e.phi_rad, e.energy_j))
                .collect(),
        }
    }

    /// Its name in the legend.
    pub fn name(&self) -> &'static str {
        match self {
            Self::V(_) => "V (current)",
            Self::UEff(_) => "U_eff",
        }
    }
}

/// The curve at `n` points evenly over [−π, π] (both ends included).
pub fn sampled(curve: impl Fn(f64) -> f64, n: usize) -> Vec<[f64; 2]> {
    let last = (n.max(2) - 1) as f64;
    (0..n.max(2))
        .map(|k| {
            let phi = -PI + 2.0 * PI * k as f64 / last;
            [phi, curve(phi)]
        })
        .collect()
}

/// The heading the view shows above its plot (and a figure's note).
pub fn heading(sim: &Sim) -> String {
    match sim.support() {
        Support::Free { .. } => format!(
            "U_eff(φ) [J] of the reduced system at p2 = {:.5} kg m²/s",
            sim.free_mode().map_or(f64::NAN, |f| f.reduced().p2())
        ),
        Support::Driven if !sim.drive().is_constant() => format!(
            "V(φ; ω2(t) = {:.3} rad/s) [1/s²], the instantaneous potential",
            sim.portrait_omega2_rad_per_s()
        ),
        Support::Driven => "V(φ) [1/s²]".to_owned(),
    }
}

/// The overlay family: V for the five values of `field` (driven support only).
pub fn overlay_items(sim: &Sim, field: ParamField) -> Vec<Item> {
    if sim.free_mode().is_some() {
        return Vec::new();
    }
    let params = *sim.params();
    overlay_values(field)
        .into_iter()
        .enumerate()
        .filter_map(|(k, value)| {
            let p = params.with(field, value).ok()?;
            let c = Coefficients::from_params(&p);
            let label = format!("{} = {value:.4}", field_label(field));
            let points = sampled(|x| c.potential(x), OVERLAY_POINTS);
            Some(Item::line(points, Role::Overlay(overlay_slot(k)), THIN_WIDTH_PT).labelled(label))
        })
        .collect()
}

/// The selected trajectory's energy (in the curve's units) and its φ now, wrapped.
pub fn selected_energy_and_phi(sim: &Sim) -> Option<(usize, f64, f64)> {
    let t = sim.selected_trajectory()?;
    match sim.free_mode() {
        Some(_) => {
            let f = sim.selected_free()?;
            Some((t.color_index, f.energy0_j(), wrap_angle(f.state().phi1_rad)))
        }
        None => Some((t.color_index, t.energy0(), t.wrapped_state().phi_rad)),
    }
}

/// The whole model: the overlay family (where `overlay`), the curve, its equilibria, the
/// selected trajectory's energy and ball; y fitted to what is drawn.
pub fn model(sim: &Sim, overlay: Option<ParamField>) -> PlotModel {
    let curve = Curve::of(sim);
    let mut items = overlay.map_or_else(Vec::new, |f| overlay_items(sim, f));
    items.push(
        Item::line(
            sampled(|x| curve.at(x), CURVE_POINTS),
            Role::Potential,
            CURVE_WIDTH_PT,
        )
        .labelled(curve.name()),
    );
    items.extend(equilibrium_markers(curve.equilibria(sim), &[0.0]));
    let selected = selected_energy_and_phi(sim);
    if let Some((color, energy, phi)) = selected {
        items.extend(selected_items(color, energy, phi, curve.at(phi), sim));
    }
    let (lo, hi) = bounds(items.iter().flat_map(|i| match i {
        Item::Line { points, .. } => points.iter().map(|p| p[1]).collect::<Vec<_>>(),
        Item::HLine { y, .. } => vec![*y],
        _ => Vec::new(),
    }));
    let free = sim.free_mode().is_some();
    PlotModel {
        title: if free {
            "Effective potential U_eff(φ1)".to_owned()
        } else {
            "Potential V(φ)".to_owned()
        },
        x_label: if free { "φ1 [rad]" } else { "φ [rad]" }.to_owned(),
        y_label: if free { "U_eff [J]" } else { "V(φ) [1/s²]" }.to_owned(),
        x_range: (-PI, PI),
        y_range: padded((lo, hi), 0.08),
        note: (free || !sim.drive().is_constant()).then(|| heading(sim)),
        legend: Some(Corner::LowerRight),
        items,
    }
}

/// The selected trajectory's energy line and its ball on the curve at φ now.
fn selected_items(color: usize, energy: f64, phi: f64, at_phi: f64, sim: &Sim) -> [Item; 2] {
    let role = Role::Trajectory(color);
    let label = if sim.free_mode().is_some() {
        "E [J]"
    } else {
        "E"
    };
    [
        Item::HLine {
            label: Some(label.to_owned()),
            y: energy,
            role,
            width_pt: THIN_WIDTH_PT,
            dashed: true,
        },
        Item::Markers {
            label: None,
            points: vec![[phi, at_phi]],
            shape: Shape::Circle,
            filled: true,
            role,
            radius_pt: BALL_RADIUS_PT,
        },
    ]
}
