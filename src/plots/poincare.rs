//! What the Poincaré view shows (physics.md §9, the modulated drive): the stroboscopic
//! section (φ, φ') at t = k · 2π/Ω of each start, one colour per start, over the separatrices
//! of the portrait at the constant speed ω2 (the section's unmodulated reference), the starts
//! added by clicks marked □. The ui draws it with egui_plot, the figure with plotters.

use std::f64::consts::PI;

use super::{Item, PlotModel, Role, Shape};
use crate::physics::wrap_angle;
use crate::sim::{PoincareJob, Sim};

/// A section point's radius [pt] (small: a section holds up to 200 000 of them).
pub const POINT_RADIUS_PT: f64 = 1.35;
/// An added start's marker radius [pt].
pub const ADDED_RADIUS_PT: f64 = super::BASE_MARKER_RADIUS_PT;
/// The separatrices' width [pt] (thin: the section is the picture).
pub const SEPARATRIX_WIDTH_PT: f64 = 1.0;

/// The plot of `job`'s points so far (the last `added_starts` of its starts were added by
/// clicks), over the separatrices of `sim`'s portrait at constant ω2; without a section (one
/// that could not start), the separatrices alone.
pub fn model(sim: &Sim, job: Option<&PoincareJob>, added_starts: usize) -> PlotModel {
    let curves = sim.constant_speed_curves();
    let extent = curves.dphi_extent_rad_per_s;
    let mut items: Vec<Item> = curves
        .separatrices
        .iter()
        .map(|branch| {
            Item::line(branch.points.clone(), Role::Separatrix, SEPARATRIX_WIDTH_PT)
                .labelled("separatrix at ω2")
        })
        .collect();
    let note = job.map(|job| {
        items.extend(section_items(job, added_starts));
        let period_s = job.equation().drive().period_s().unwrap_or(f64::NAN);
        format!(
            "stroboscopic section: {} starts × {} periods of 2π/Ω = {} s ({} points), over \
             the separatrices at constant ω2",
            job.starts().len(),
            job.periods(),
            super::significant(period_s, 6),
            job.points_done()
        )
    });
    PlotModel {
        title: "Poincaré section".to_owned(),
        x_label: "φ [rad] at t = k · 2π/Ω".to_owned(),
        y_label: "φ' [rad/s]".to_owned(),
        x_range: (-PI, PI),
        y_range: (-extent, extent),
        note,
        items,
        legend: None,
    }
}

/// Each start's points in its colour, and the added starts' marks.
fn section_items(job: &PoincareJob, added_starts: usize) -> Vec<Item> {
    let starts = job.starts();
    let mut items: Vec<Item> = (0..starts.len())
        .filter(|&i| !job.points(i).is_empty())
        .map(|i| Item::Markers {
            label: None,
            points: job
                .points(i)
                .iter()
                .map(|y| [y.phi_rad, y.dphi_rad_per_s])
                .collect(),
            shape: Shape::Circle,
            filled: true,
            role: Role::Trajectory(i),
            radius_pt: POINT_RADIUS_PT,
        })
        .collect();
    let added: Vec<[f64; 2]> = starts
        .iter()
        .skip(starts.len().saturating_sub(added_starts))
        .map(|s| [wrap_angle(s.phi_rad), s.dphi_rad_per_s])
        .collect();
    if !added.is_empty() {
        items.push(Item::Markers {
            label: Some("added start".to_owned()),
            points: added,
            shape: Shape::Square,
            filled: false,
            role: Role::Current,
            radius_pt: ADDED_RADIUS_PT,
        });
    }
    items
}
