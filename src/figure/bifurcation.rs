//! The bifurcation diagram φ*(p) over one parameter's slider range, the app's own diagram
//! (`ui::bifurcation::diagram`): centres solid, saddles dashed, every transition (fold,
//! pitchfork) marked ◆ and labelled with its kind and value (7 significant digits), and the current value as a line.

use std::f64::consts::PI;

use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::chart::{Axes, colored, label_style, legend_line, len, render, rgb, themed_width};
use super::{Figure, FigureError, FigureOptions};
use crate::physics::{EquilibriumKind, ParamField};
use crate::plots::bifurcation::diagram;
use crate::plots::ranges::{field_label, slider_range};
use crate::plots::{Role, significant};
use crate::sim::Sim;

/// Half the size of a transition's ◆ [px].
const DIAMOND_PX: f64 = 6.0;

/// The figure.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let field = options.bifurcation_field;
    if !ParamField::MOTION.contains(&field) {
        return Err(FigureError::NotAMotionParameter(field));
    }
    let params = *sim.params();
    let (lo, hi) = slider_range(field);
    let others = params
        .with(field, lo)
        .map_err(|e| FigureError::Draw(e.to_string()))?;
    let Some(d) = diagram(others, field) else {
        return Err(FigureError::Draw(format!(
            "no diagram over the slider range of {field}"
        )));
    };
    let label = field_label(field);
    let title = format!("Equilibria φ* against {label}");
    let axes = Axes {
        title: &title,
        x_desc: label,
        y_desc: "φ* [rad]",
        x_range: (lo, hi),
        y_range: (-PI, PI),
    };
    let current = params.get(field);
    let theme = options.theme;
    let (separatrix, equilibrium, current_color) = (
        rgb(theme, Role::Separatrix),
        rgb(theme, Role::Equilibrium),
        rgb(theme, Role::Current),
    );
    let w2 = themed_width(theme, 2.0);
    render(&crate::plots::caption_lines(sim), options, &axes, |chart| {
        let mut named = [false; 3];
        for b in &d.branches {
            let points = b.points.iter().map(|p| (p[0], p[1]));
            let (slot, name) = match b.kind {
                EquilibriumKind::Center => (0, "centres"),
                EquilibriumKind::Saddle => (1, "saddles"),
                EquilibriumKind::Degenerate => (2, "degenerate"),
            };
            let anno = match b.kind {
                EquilibriumKind::Center => {
                    chart.draw_series(LineSeries::new(points, separatrix.stroke_width(w2)))?
                }
                EquilibriumKind::Saddle => chart.draw_series(DashedLineSeries::new(
                    points,
                    len(7.0),
                    len(5.0),
                    separatrix.stroke_width(w2),
                ))?,
                EquilibriumKind::Degenerate => {
                    chart.draw_series(LineSeries::new(points, equilibrium.stroke_width(w2)))?
                }
            };
            if !named[slot] {
                named[slot] = true;
                let color = if slot == 2 { equilibrium } else { separatrix };
                anno.label(name).legend(legend_line(color, 2.0));
            }
        }
        let r = len(DIAMOND_PX);
        for t in &d.transitions {
            // The label above the ◆, on the side away from the nearer end of the axis.
            let h_pos = if t.value - lo < 0.3 * (hi - lo) {
                HPos::Left
            } else {
                HPos::Right
            };
            let text_style =
                colored(label_style(theme), equilibrium).pos(Pos::new(h_pos, VPos::Bottom));
            let at = (t.value, t.phi_rad);
            let diamond = vec![(0, -r), (r, 0), (0, r), (-r, 0)];
            chart.draw_series(std::iter::once(
                EmptyElement::at(at) + Polygon::new(diamond, equilibrium.filled()),
            ))?;
            chart.draw_series(std::iter::once(Text::new(
                format!("{} {}", t.kind.name(), significant(t.value, 7)),
                (t.value, t.phi_rad + 0.15),
                text_style,
            )))?;
        }
        if (lo..=hi).contains(&current) {
            chart
                .draw_series(LineSeries::new(
                    [(current, -PI), (current, PI)],
                    current_color.stroke_width(w2),
                ))?
                .label(format!("current {label} = {current}"))
                .legend(legend_line(current_color, 2.0));
        }
        Ok(Some(SeriesLabelPosition::LowerRight))
    })
}
