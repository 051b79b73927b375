//! The Poincaré section, as `ui::poincare` draws it: the model of [`crate::plots::poincare`]
//! (the section's points, one colour per start, over the separatrices at constant ω2; the
//! added starts), with a caption naming the parameters, the programme and the section's size.

use super::{Figure, FigureError, FigureOptions, check_size};
use crate::plots::{describe_drive, params_caption, poincare};
use crate::sim::{PoincareJob, Sim};

/// The SVG figure of `job` (computed for `sim`'s parameters and modulated programme; its last
/// `added_starts` starts were added by clicks).
pub fn section_svg(
    sim: &Sim,
    job: &PoincareJob,
    added_starts: usize,
    options: &FigureOptions,
) -> Result<Figure, FigureError> {
    check_size(options)?;
    let plots = [poincare::model(sim, Some(job), added_starts)];
    let mut caption = params_caption(sim.params()).to_vec();
    caption.push(format!(
        "programmed support speed ω2(t): {}",
        describe_drive(&job.equation().drive(), sim.params().omega2_rad_per_s())
    ));
    caption.extend(plots[0].note.clone());
    super::model::render(&caption, options, &plots)
}
