//! The potential V(φ), as `ui::potential` draws it: the curve with its equilibria, the
//! selected trajectory's energy (dashed) and its φ now (●), and, where asked, V for the five
//! overlay values of one parameter over its slider range, labelled.

use std::f64::consts::PI;

use plotters::prelude::*;

use super::chart::{
    Axes, EQUILIBRIUM, POTENTIAL, bounds, legend_line, len, padded, render, trajectory_color, width,
};
use super::phase_plane::marker;
use super::{Figure, FigureError, FigureOptions};
use crate::physics::{Coefficients, wrap_angle};
use crate::sim::Sim;
use crate::ui::field_label;
use crate::ui::potential::overlay_values;

/// Points of each curve over [−π, π] (as the app's).
const CURVE_POINTS: usize = 600;

/// V of `c` at `n` points evenly over [−π, π] (both ends included).
fn curve(c: &Coefficients, n: usize) -> Vec<(f64, f64)> {
    let last = (n - 1) as f64;
    (0..n)
        .map(|k| {
            let phi = -PI + 2.0 * PI * k as f64 / last;
            (phi, c.potential(phi))
        })
        .collect()
}

/// The figure.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let portrait = sim.portrait();
    let c = portrait.coefficients;
    let params = *sim.params();
    let main = curve(&c, CURVE_POINTS);
    let overlays: Vec<(String, Vec<(f64, f64)>)> = options
        .overlay
        .map(|field| {
            overlay_values(field)
                .into_iter()
                .filter_map(|value| {
                    let p = params.with(field, value).ok()?;
                    let label = format!("{} = {value:.4}", field_label(field));
                    Some((label, curve(&Coefficients::from_params(&p), CURVE_POINTS)))
                })
                .collect()
        })
        .unwrap_or_default();
    let selected = sim
        .selected_trajectory()
        .map(|t| (t, c.energy(t.initial), t.wrapped_state()));
    let (v_lo, v_hi) = bounds(
        main.iter()
            .chain(overlays.iter().flat_map(|(_, pts)| pts))
            .map(|&(_, v)| v)
            .chain(selected.map(|(_, e, _)| e)),
    );
    let axes = Axes {
        title: "Potential V(φ)",
        x_desc: "φ [rad]",
        y_desc: "V(φ) [1/s²]",
        x_range: (-PI, PI),
        y_range: padded((v_lo, v_hi), 0.08),
    };
    render(&params, options, &axes, |chart| {
        for (k, (label, points)) in overlays.iter().enumerate() {
            let color = trajectory_color(k + 3);
            chart
                .draw_series(LineSeries::new(
                    points.iter().copied(),
                    color.stroke_width(width(1.0)),
                ))?
                .label(label.as_str())
                .legend(legend_line(color, 1.0));
        }
        chart
            .draw_series(LineSeries::new(
                main.iter().copied(),
                POTENTIAL.stroke_width(width(2.0)),
            ))?
            .label("V (current)")
            .legend(legend_line(POTENTIAL, 2.0));
        for e in portrait.equilibria.iter() {
            let style = EQUILIBRIUM.stroke_width(width(1.5));
            marker(chart, e.kind, (e.phi_rad, e.energy), style)?;
            if (e.phi_rad + PI).abs() < 1e-9 {
                marker(chart, e.kind, (PI, e.energy), style)?;
            }
        }
        if let Some((t, energy, now)) = selected {
            let color = trajectory_color(t.color_index);
            chart
                .draw_series(DashedLineSeries::new(
                    [(-PI, energy), (PI, energy)],
                    len(8.0),
                    len(5.0),
                    color.stroke_width(width(1.0)),
                ))?
                .label("E of the selected trajectory")
                .legend(legend_line(color, 1.0));
            chart.draw_series(std::iter::once(Circle::new(
                (now.phi_rad, c.potential(wrap_angle(now.phi_rad))),
                len(6.0),
                color.filled(),
            )))?;
        }
        let legend = !overlays.is_empty() || selected.is_some();
        Ok(legend.then_some(SeriesLabelPosition::LowerRight))
    })
}
