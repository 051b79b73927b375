//! The period–energy curves T(E), as `ui::period_energy` draws them (its `family_curves`):
//! every orbit family (librations in each well, round a whole eight, rotations each way), the
//! separatrix energies dashed (where T diverges), the small-oscillation limit 2π/√V'' at
//! each centre (○).

use plotters::prelude::*;

use super::chart::{Axes, legend_line, len, render, rgb, themed_width, trajectory_color};
use super::{Figure, FigureError, FigureOptions};
use crate::plots::period_energy::{SAMPLES_PER_FAMILY, family_curves, family_name};
use crate::plots::{Role, bounds, padded};
use crate::sim::Sim;

/// The figure.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let portrait = sim.portrait();
    let families = family_curves(portrait, SAMPLES_PER_FAMILY);
    let separatrices = portrait.separatrix_energies.as_slice();
    let points = || families.iter().flat_map(|(_, pts)| pts.iter());
    let (e_lo, e_hi) = bounds(points().map(|p| p[0]).chain(separatrices.iter().copied()));
    let (_, t_hi) = bounds(points().map(|p| p[1]));
    let t_hi = if t_hi.is_finite() && t_hi > 0.0 {
        t_hi
    } else {
        1.0
    };
    let axes = Axes {
        title: "Period T(E) of every orbit family",
        x_desc: "E [1/s²]",
        y_desc: "T [s]",
        x_range: padded((e_lo, e_hi), 0.03),
        y_range: (0.0, 1.08 * t_hi),
    };
    let y_top = axes.y_range.1;
    let theme = options.theme;
    let (separatrix, equilibrium) = (rgb(theme, Role::Separatrix), rgb(theme, Role::Equilibrium));
    let (w1, w2) = (themed_width(theme, 1.0), themed_width(theme, 2.0));
    render(&crate::plots::caption_lines(sim), options, &axes, |chart| {
        for (k, &e) in separatrices.iter().enumerate() {
            let anno = chart.draw_series(DashedLineSeries::new(
                [(e, 0.0), (e, y_top)],
                len(7.0),
                len(5.0),
                separatrix.stroke_width(w1),
            ))?;
            if k == 0 {
                anno.label("separatrix energies")
                    .legend(legend_line(separatrix, 1.0));
            }
        }
        let mut small_named = false;
        for (k, (family, pts)) in families.iter().enumerate() {
            let color = trajectory_color(theme, k);
            chart
                .draw_series(LineSeries::new(
                    pts.iter().map(|p| (p[0], p[1])),
                    color.stroke_width(w2),
                ))?
                .label(family_name(family))
                .legend(legend_line(color, 2.0));
            if let Some(t0) = family.small_oscillation_period_s {
                let anno = chart.draw_series(std::iter::once(Circle::new(
                    (family.energy_min, t0),
                    len(6.0),
                    equilibrium.stroke_width(w2),
                )))?;
                if !small_named {
                    small_named = true;
                    anno.label("2π/√V''").legend(move |(x, y)| {
                        Circle::new((x + len(10.0), y), len(5.0), equilibrium.stroke_width(w2))
                    });
                }
            }
        }
        Ok(Some(SeriesLabelPosition::UpperRight))
    })
}
