//! The phase plane, as `ui::phase_plane` draws it: the model of [`crate::plots::phase_plane`]
//! (the portrait of the motion's phase plane, the equilibria, each trajectory's kept history
//! broken at the seam ±π, its state now ● and its start □).

use super::{Figure, FigureError, FigureOptions, model_caption};
use crate::plots::phase_plane;
use crate::sim::Sim;

/// The figure.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let plot = phase_plane::model(
        sim,
        &phase_plane::Options {
            trail_s: options.trail_s,
            contours: options.show_contours,
            unwrapped: false,
        },
    );
    let plots = [plot];
    super::model::render(&model_caption(sim, &plots), options, &plots)
}
