//! The phase plane (φ, φ'), as `ui::phase_plane` draws it: the sim's energy contours and
//! separatrices (`Sim::curves`), the equilibria (centres ○, saddles ×, degenerate ◇), and each
//! trajectory's kept history as polylines in φ wrapped into [−π, π) (broken at the seam), with
//! its current state (●) and its start (□).

use std::f64::consts::PI;

use plotters::prelude::*;

use super::chart::{
    Axes, CONTOUR, Chart, DrawResult, EQUILIBRIUM, SEPARATRIX, len, render, trajectory_color, width,
};
use super::{Figure, FigureError, FigureOptions};
use crate::physics::{EquilibriumKind, SeparatrixBranch, wrap_angle};
use crate::sim::{Sim, Trajectory};

/// Radius of the equilibrium markers [px].
const MARKER_PX: f64 = 6.0;

/// The figure.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let tracks: Vec<Vec<Vec<(f64, f64)>>> = sim
        .trajectories()
        .iter()
        .map(|t| segments(t, options.trail_s))
        .collect();
    // The app's φ' extent, widened where a trajectory goes beyond it (a figure never cuts one).
    let mut extent = sim.curves().dphi_extent_rad_per_s;
    for t in sim.trajectories() {
        for s in [t.initial, t.state()] {
            extent = extent.max(1.05 * s.dphi_rad_per_s.abs());
        }
    }
    for &(_, dphi) in tracks.iter().flatten().flatten() {
        extent = extent.max(1.05 * dphi.abs());
    }
    let axes = Axes {
        title: "Phase plane (φ, φ')",
        x_desc: "φ [rad]",
        y_desc: "φ' [rad/s]",
        x_range: (-PI, PI),
        y_range: (-extent, extent),
    };
    render(sim.params(), options, &axes, |chart| {
        let curves = sim.curves();
        if options.show_contours {
            branches(chart, &curves.contours, CONTOUR.stroke_width(width(0.8)))?;
        }
        branches(
            chart,
            &curves.separatrices,
            SEPARATRIX.stroke_width(width(1.8)),
        )?;
        equilibria(chart, sim)?;
        let selected = sim.selected();
        for (i, (t, track)) in sim.trajectories().iter().zip(&tracks).enumerate() {
            let color = trajectory_color(t.color_index);
            let stroke_px = if Some(i) == selected { 2.5 } else { 1.5 };
            for segment in track {
                chart.draw_series(std::iter::once(PathElement::new(
                    segment.clone(),
                    color.stroke_width(width(stroke_px)),
                )))?;
            }
            let now = t.wrapped_state();
            chart.draw_series(std::iter::once(Circle::new(
                (now.phi_rad, now.dphi_rad_per_s),
                len(4.0),
                color.filled(),
            )))?;
            // The start □ as a closed polyline (plotters writes no stroke width for an
            // unfilled rectangle).
            let start = (wrap_angle(t.initial.phi_rad), t.initial.dphi_rad_per_s);
            let h = len(4.0);
            let square = vec![(-h, -h), (h, -h), (h, h), (-h, h), (-h, -h)];
            chart.draw_series(std::iter::once(
                EmptyElement::at(start) + PathElement::new(square, color.stroke_width(width(1.2))),
            ))?;
        }
        Ok(None)
    })
}

/// The trajectory's kept history (its last `trail_s` seconds, if given) as polylines in
/// wrapped φ, a new one wherever φ jumps across the seam ±π; polylines of one point dropped.
pub(super) fn segments(t: &Trajectory, trail_s: Option<f64>) -> Vec<Vec<(f64, f64)>> {
    let since = trail_s.map_or(f64::NEG_INFINITY, |trail| t.t_s() - trail);
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    let mut segment: Vec<(f64, f64)> = Vec::new();
    for h in t.history().iter().filter(|h| h.t_s >= since) {
        let x = wrap_angle(h.phi_rad);
        if let Some(&(last_x, _)) = segment.last()
            && (x - last_x).abs() > PI
        {
            out.push(std::mem::take(&mut segment));
        }
        segment.push((x, h.dphi_rad_per_s));
    }
    out.push(segment);
    out.retain(|s| s.len() > 1);
    out
}

fn branches(
    chart: &mut Chart<'_, '_>,
    branches: &[SeparatrixBranch],
    style: ShapeStyle,
) -> DrawResult {
    for b in branches {
        chart.draw_series(std::iter::once(PathElement::new(
            b.points.iter().map(|p| (p[0], p[1])).collect::<Vec<_>>(),
            style,
        )))?;
    }
    Ok(())
}

/// Centres ○, saddles ×, degenerate equilibria ◇ on the φ axis; one at −π is drawn at +π too.
fn equilibria(chart: &mut Chart<'_, '_>, sim: &Sim) -> DrawResult {
    let style = EQUILIBRIUM.stroke_width(width(1.5));
    for e in sim.portrait().equilibria.iter() {
        let mut at = vec![e.phi_rad];
        if (e.phi_rad + PI).abs() < 1e-9 {
            at.push(PI);
        }
        for phi in at {
            marker(chart, e.kind, (phi, 0.0), style)?;
        }
    }
    Ok(())
}

/// One equilibrium marker of `kind` at a plot point.
pub(super) fn marker(
    chart: &mut Chart<'_, '_>,
    kind: EquilibriumKind,
    at: (f64, f64),
    style: ShapeStyle,
) -> DrawResult {
    let r = len(MARKER_PX);
    match kind {
        EquilibriumKind::Center => {
            chart.draw_series(std::iter::once(Circle::new(at, r, style)))?;
        }
        EquilibriumKind::Saddle => {
            chart.draw_series(std::iter::once(Cross::new(at, r, style)))?;
        }
        EquilibriumKind::Degenerate => {
            let diamond = vec![(0, -r), (r, 0), (0, r), (-r, 0), (0, -r)];
            chart.draw_series(std::iter::once(
                EmptyElement::at(at) + PathElement::new(diamond, style),
            ))?;
        }
    }
    Ok(())
}
