//! The time series, as `ui::time_series` draws it: the panels of
//! [`crate::plots::time_series`] stacked — φ(t) of the selected trajectory (φ'(t) where asked)
//! and, by the support's motion, φ2'(t) under it (free support) or ω2(t) and E(t)
//! (programme).

use super::{Figure, FigureError, FigureOptions, model_caption};
use crate::plots::time_series;
use crate::sim::Sim;

/// The figure; [`FigureError::NoTrajectory`] without a selected trajectory.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let plots = time_series::model(
        sim,
        &time_series::Options {
            show_dphi: options.show_dphi,
            window_s: options.time_window_s,
        },
    )
    .map_err(|_| FigureError::NoTrajectory)?;
    super::model::render(&model_caption(sim, &plots), options, &plots)
}
