//! The period–energy view T(E): for the current parameters, the period of every orbit family
//! against its energy (librations in each well, round a whole eight, rotations each way), the
//! separatrix energies where T diverges (dashed), the small-oscillation limit 2π/√V'' at each
//! centre (○) and the selected trajectory's energy. A click starts a trajectory of that energy
//! in the family under the cursor (from its upper turning point, or from the top for a
//! rotation).

use eframe::egui::{self, Pos2};
use egui_plot::{Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, VLine};

use crate::physics::{Coefficients, OrbitFamily, PhasePortrait};
use crate::sim::{Intent, Sim};

use super::theme::Palette;

pub use crate::plots::period_energy::{SAMPLES_PER_FAMILY, family_curves, family_name};

/// Samples per family while the parameters change from frame to frame (a slider being
/// dragged): a coarser curve, refined on the first frame they rest.
const SAMPLES_WHILE_CHANGING: usize = 12;
/// How near a curve [px] a click must be to start a trajectory in its family.
const PICK_RADIUS_PX: f32 = 24.0;

/// One family as drawn: the family and its (E, T) points.
#[derive(Clone, Debug)]
struct DrawnFamily {
    family: OrbitFamily,
    points: Vec<[f64; 2]>,
}

/// The view's own state: the families of the current parameters, and the last transform.
#[derive(Clone, Debug, Default)]
pub struct PeriodEnergyView {
    computed_for: Option<Coefficients>,
    /// Whether the curves are the coarse ones (to refine once the parameters rest).
    coarse: bool,
    families: Vec<DrawnFamily>,
    separatrix_energies: Vec<f64>,
    transform: Option<egui_plot::PlotTransform>,
}

impl PeriodEnergyView {
    /// The last frame's transform between the plot (E, T) and the screen.
    pub fn transform(&self) -> Option<egui_plot::PlotTransform> {
        self.transform
    }

    /// Marks the view as not shown this frame (it has no place on screen then).
    pub fn hidden(&mut self) {
        self.transform = None;
    }

    /// The families with their drawn points (E [1/s²], T [s]).
    pub fn curves(&self) -> impl Iterator<Item = (&OrbitFamily, &[[f64; 2]])> {
        self.families
            .iter()
            .map(|d| (&d.family, d.points.as_slice()))
    }

    fn update(&mut self, portrait: &PhasePortrait) {
        let changed = self.computed_for != Some(portrait.coefficients);
        if !changed && !self.coarse {
            return;
        }
        // A change while the last one is fresh: coarse now, fine when they rest.
        let samples = if changed && self.computed_for.is_some() {
            SAMPLES_WHILE_CHANGING
        } else {
            SAMPLES_PER_FAMILY
        };
        self.coarse = samples < SAMPLES_PER_FAMILY;
        self.computed_for = Some(portrait.coefficients);
        self.separatrix_energies = portrait.separatrix_energies.as_slice().to_vec();
        self.families = family_curves(portrait, samples)
            .into_iter()
            .map(|(family, points)| DrawnFamily { family, points })
            .collect();
    }

    /// The view; pushes `AddTrajectory` on a click near a curve.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        sim: &Sim,
        palette: &Palette,
        intents: &mut Vec<Intent>,
    ) {
        self.update(sim.portrait());
        ui.label("T(E) [s] of every orbit family: click a curve to start an orbit of that energy");
        let selected_energy = sim
            .selected_trajectory()
            .map(|t| sim.portrait().coefficients.energy(t.initial));
        let families = &self.families;
        let separatrices = &self.separatrix_energies;
        let response = Plot::new("period_energy")
            .allow_drag(false)
            .allow_boxed_zoom(false)
            .x_axis_label("E [1/s²]")
            .y_axis_label("T [s]")
            .show(ui, |plot_ui| {
                super::plot_items::two_finger_pan(plot_ui);
                for &e in separatrices {
                    plot_ui.vline(
                        VLine::new("separatrix energy", e)
                            .color(palette.separatrix)
                            .style(LineStyle::dashed_loose()),
                    );
                }
                for (k, d) in families.iter().enumerate() {
                    let points: PlotPoints<'_> = d.points.iter().copied().collect();
                    plot_ui.line(
                        Line::new(family_name(&d.family), points)
                            .color(palette.trajectory(k))
                            .width(palette.line_width),
                    );
                    if let Some(t0) = d.family.small_oscillation_period_s {
                        plot_ui.points(
                            Points::new("2π/√V''", vec![[d.family.energy_min, t0]])
                                .shape(MarkerShape::Circle)
                                .radius(5.0)
                                .color(palette.equilibrium),
                        );
                    }
                }
                if let Some(e) = selected_energy {
                    plot_ui.vline(
                        VLine::new("selected trajectory", e)
                            .color(palette.current)
                            .width(1.5),
                    );
                }
            });
        let transform = response.transform;
        self.transform = Some(transform);
        let r = &response.response;
        if r.clicked()
            && let Some(pos) = r.interact_pointer_pos()
            && let Some(start) = self.pick(pos)
        {
            intents.push(Intent::AddTrajectory(start));
        }
    }

    /// The start state of the orbit under a screen position: of the families whose range holds
    /// the clicked energy, the one whose curve passes nearest to the point on screen.
    fn pick(&self, pos: Pos2) -> Option<crate::physics::State> {
        let transform = self.transform?;
        let energy = transform.value_from_position(pos).x;
        let screen = |p: [f64; 2]| transform.position_from_point(&PlotPoint::new(p[0], p[1]));
        self.families
            .iter()
            .filter(|d| d.family.contains_energy(energy))
            .filter_map(|d| {
                let distance = d
                    .points
                    .windows(2)
                    .map(|w| segment_distance(pos, screen(w[0]), screen(w[1])))
                    .fold(f32::INFINITY, f32::min);
                (distance <= PICK_RADIUS_PX).then_some((d, distance))
            })
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .and_then(|(d, _)| d.family.start_state(energy))
    }
}

/// Distance [px] from p to the segment a–b.
fn segment_distance(p: Pos2, a: Pos2, b: Pos2) -> f32 {
    let ab = b - a;
    let t = if ab.length_sq() > 0.0 {
        ((p - a).dot(ab) / ab.length_sq()).clamp(0.0, 1.0)
    } else {
        0.0
    };
    p.distance(a + ab * t)
}

impl super::view::View for PeriodEnergyView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::PeriodEnergy
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        PeriodEnergyView::ui(self, ui, ctx.sim, ctx.palette, ctx.intents);
    }

    fn hidden(&mut self) {
        PeriodEnergyView::hidden(self);
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.transform.map(|t| *t.frame())
    }

    fn driven_only(&self) -> bool {
        true
    }
}
