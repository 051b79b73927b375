//! The potential, as `ui::potential` draws it: the model of [`crate::plots::potential`] (V(φ),
//! the instantaneous V under a programme, U_eff(φ1) of a free support; its equilibria, the
//! selected trajectory's energy and ball, the overlay family where asked).

use super::{Figure, FigureError, FigureOptions, model_caption};
use crate::plots::potential;
use crate::sim::Sim;

/// The figure.
pub(super) fn figure(sim: &Sim, options: &FigureOptions) -> Result<Figure, FigureError> {
    let plots = [potential::model(sim, options.overlay)];
    super::model::render(&model_caption(sim, &plots), options, &plots)
}
