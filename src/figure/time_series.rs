//! The elongation φ(t) of the selected trajectory over its kept history (or its last
//! seconds), φ continuous (turns counted), as `ui::time_series` draws it; φ'(t) optional.

use plotters::prelude::*;

use super::chart::{Axes, bounds, legend_line, len, render, trajectory_color, width};
use super::{Figure, FigureError, FigureOptions};
use crate::sim::Sim;

/// The figure; [`FigureError::NoTrajectory`] without a selected trajectory.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let Some(index) = sim.selected() else {
        return Err(FigureError::NoTrajectory);
    };
    let Some(t) = sim.trajectories().get(index) else {
        return Err(FigureError::NoTrajectory);
    };
    let now = t.t_s();
    let since = options.time_window_s.map_or(0.0, |w| (now - w).max(0.0));
    let recent: Vec<_> = t.history().iter().filter(|h| h.t_s >= since).collect();
    let phi: Vec<(f64, f64)> = recent.iter().map(|h| (h.t_s, h.phi_rad)).collect();
    let dphi: Vec<(f64, f64)> = recent.iter().map(|h| (h.t_s, h.dphi_rad_per_s)).collect();
    let shown = phi
        .iter()
        .chain(if options.show_dphi { &dphi[..] } else { &[] })
        .map(|&(_, v)| v);
    let (lo, hi) = bounds(shown);
    // As the app pads: 8 % of the span, at least of 0.2.
    let (lo, hi) = if lo.is_finite() {
        let pad = 0.08 * (hi - lo).max(0.2);
        (lo - pad, hi + pad)
    } else {
        (-1.0, 1.0)
    };
    let t0 = recent.first().map_or(0.0, |h| h.t_s);
    let t1 = if now > t0 { now } else { t0 + 1.0 };
    let title = format!("Elongation φ(t) of trajectory {index}");
    let y_desc = if options.show_dphi {
        "φ [rad], φ' [rad/s]"
    } else {
        "φ [rad]"
    };
    let axes = Axes {
        title: &title,
        x_desc: "t [s]",
        y_desc,
        x_range: (t0, t1),
        y_range: (lo, hi),
    };
    let color = trajectory_color(t.color_index);
    render(sim.params(), options, &axes, |chart| {
        chart
            .draw_series(LineSeries::new(
                phi.iter().copied(),
                color.stroke_width(width(2.0)),
            ))?
            .label("φ [rad]")
            .legend(legend_line(color, 2.0));
        if options.show_dphi {
            let faint = color.mix(0.55);
            chart
                .draw_series(LineSeries::new(
                    dphi.iter().copied(),
                    faint.stroke_width(width(1.0)),
                ))?
                .label("φ' [rad/s]")
                .legend(move |(x, y)| {
                    PathElement::new(
                        vec![(x, y), (x + len(20.0), y)],
                        faint.stroke_width(width(1.0)),
                    )
                });
        }
        Ok(Some(SeriesLabelPosition::UpperRight))
    })
}
