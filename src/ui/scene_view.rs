//! The central 3D view: the disc on its rotating support, in sync with the selected
//! trajectory. Drag orbits, scroll zooms, double-click resets the camera. Optional overlays
//! (the trail of C, the axes n1 and n2, the angle φ, ω1 and ω2) and an energy bar for the
//! selected trajectory, each a toggle persisted with the view options.

use eframe::egui;
use eframe::egui_wgpu;

use super::theme::Palette;
pub use super::view::SceneGpu;
use crate::physics::geometry::inertia_about_shaft;
use crate::physics::motion::MotionState;
use crate::physics::{Params, PhasePortrait, State};
use crate::scene::camera::Camera;
use crate::scene::egui_adapter::SceneCallback;
use crate::scene::overlays::{Label, OverlayChoice, Overlays, centre_trail_at_angles};
use crate::scene::placement::scene_pose_with_reactions;
use crate::scene::renderer::frame_from_pose;
use crate::sim::Sim;

/// The 3D view's options (persisted with the settings under the keys of today; the frame
/// travels in links).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct SceneOptions {
    /// In the rotating frame of the support (else the inertial frame).
    #[serde(rename = "scene_rotating_frame")]
    pub rotating_frame: bool,
    /// The overlays and the energy bar.
    #[serde(rename = "scene_overlays")]
    pub overlays: SceneOverlays,
}

/// The 3D view's overlays the user chose (persisted with the view options).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(default)]
pub struct SceneOverlays {
    /// The trail of the centre of mass C (as long as the phase plane's trails).
    pub trail: bool,
    /// The axes n1 (the shaft) and n2 (the vertical), labelled.
    pub axes: bool,
    /// The angle φ as an arc about the shaft.
    pub phi_arc: bool,
    /// ω1 = φ' n1 and ω2 n2 as arrows.
    pub omega_arrows: bool,
    /// The energy bar of the selected trajectory.
    pub energy_bar: bool,
}

impl Default for SceneOverlays {
    fn default() -> Self {
        Self {
            trail: false,
            axes: false,
            phi_arc: false,
            omega_arrows: false,
            energy_bar: true,
        }
    }
}

impl SceneOverlays {
    /// The keys of the JSON form, with each flag (for the saved settings' reader).
    pub const KEYS: [&'static str; 5] = ["trail", "axes", "phi_arc", "omega_arrows", "energy_bar"];

    /// The flag stored under `key` (one of [`Self::KEYS`]).
    pub fn flag_mut(&mut self, key: &str) -> Option<&mut bool> {
        match key {
            "trail" => Some(&mut self.trail),
            "axes" => Some(&mut self.axes),
            "phi_arc" => Some(&mut self.phi_arc),
            "omega_arrows" => Some(&mut self.omega_arrows),
            "energy_bar" => Some(&mut self.energy_bar),
            _ => None,
        }
    }
}

/// The energy of a state split for the bar, measured from the lowest point of the potential:
/// of V with a driven support (units 1/s², as E; times I11 they are joules), of U_eff with a
/// free one (joules, as the reduced system's E).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EnergySplit {
    /// φ'²/2 [1/s²] (driven), ½ μ(φ1) φ1'² [J] (free).
    pub kinetic: f64,
    /// V(φ) − min V [1/s²] (driven), U_eff(φ1) − min U_eff [J] (free).
    pub potential: f64,
    /// The top of the potential above its bottom, in the same unit (`None` where it is
    /// constant).
    pub top: Option<f64>,
    /// I11, the moment of inertia about the shaft [kg m²], where the energies are in 1/s²
    /// (I11 · E is in joules); `None` where they are in joules already (a free support).
    pub i11_kg_m2: Option<f64>,
}

impl EnergySplit {
    /// The split of `y` for the portrait's coefficients; `i11_kg_m2` converts to joules.
    /// min V is the lowest equilibrium's V (the minimum of V on the circle is one of
    /// them); V(φ) − min V is computed without cancellation.
    pub fn new(portrait: &PhasePortrait, y: State, i11_kg_m2: f64) -> Self {
        let c = &portrait.coefficients;
        let lowest = portrait
            .equilibria
            .iter()
            .min_by(|a, b| a.energy.total_cmp(&b.energy));
        let potential = lowest.map_or(0.0, |eq| c.potential_difference(y.phi_rad, eq.phi_rad));
        let top = lowest
            .zip(portrait.max_potential())
            .map(|(eq, max)| max - eq.energy);
        Self {
            kinetic: 0.5 * y.dphi_rad_per_s * y.dphi_rad_per_s,
            potential: potential.max(0.0),
            top: top.map(|t| t.max(0.0)),
            i11_kg_m2: Some(i11_kg_m2),
        }
    }

    /// The split of the disc's (φ1, φ1') = `y` in the reduced system of a free support:
    /// ½ μ φ1'² + U_eff(φ1) = E [J], from the lowest relative equilibrium.
    pub fn reduced(reduced: &crate::physics::reduced::ReducedSystem, y: State) -> Self {
        let lowest = reduced
            .equilibria()
            .iter()
            .map(|e| e.energy_j)
            .min_by(f64::total_cmp);
        let potential = lowest.map_or(0.0, |min| reduced.u_eff(y.phi_rad) - min);
        let top = lowest
            .zip(reduced.max_potential_j())
            .map(|(min, max)| max - min);
        Self {
            kinetic: 0.5 * reduced.mu(y.phi_rad) * y.dphi_rad_per_s * y.dphi_rad_per_s,
            potential: potential.max(0.0),
            top: top.map(|t| t.max(0.0)),
            i11_kg_m2: None,
        }
    }

    /// E − min V = φ'²/2 + V(φ) − min V [1/s²].
    pub fn total(&self) -> f64 {
        self.kinetic + self.potential
    }

    /// The bar's full length [1/s²]: E − min V, constant along a trajectory (E is
    /// conserved), so that the split moves along a bar of fixed length; the top of V where
    /// the state is at rest at the bottom.
    pub fn full_scale(&self) -> f64 {
        let total = self.total();
        if total > 0.0 {
            total
        } else {
            self.top.unwrap_or(0.0)
        }
    }
}

/// Orbit camera offsets the user chose (not persisted).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Orbit {
    /// Added azimuth [rad].
    pub yaw_rad: f32,
    /// Added elevation [rad].
    pub pitch_rad: f32,
    /// Distance multiplier (zoom).
    pub zoom: f32,
}

impl Default for Orbit {
    fn default() -> Self {
        Self {
            yaw_rad: 0.0,
            pitch_rad: 0.0,
            zoom: 1.0,
        }
    }
}

/// The 3D view's own state: the camera's orbit offsets and where it was drawn.
#[derive(Clone, Debug, Default)]
pub struct SceneView {
    /// The orbit camera's offsets.
    pub orbit: Orbit,
    rect: Option<egui::Rect>,
}

impl SceneView {
    /// The area of the last frame; `None` where not shown.
    pub fn rect(&self) -> Option<egui::Rect> {
        self.rect
    }

    /// Marks the view as not shown this frame.
    pub fn hidden(&mut self) {
        self.rect = None;
    }

    /// The 3D view in the whole of `ui`, where `gpu` allows.
    pub fn ui(&mut self, ui: &mut egui::Ui, input: SceneInput<'_>) {
        let rect = ui.available_rect_before_wrap();
        self.rect = Some(rect);
        scene_ui(ui, rect, input, &mut self.orbit);
    }
}

/// What the 3D view draws with for one frame.
pub struct SceneInput<'a> {
    /// The simulation.
    pub sim: &'a Sim,
    /// Its options.
    pub options: &'a mut SceneOptions,
    /// The length of the trail of C [s] (the phase plane's trail length).
    pub trail_s: f64,
    /// Colours and widths.
    pub palette: &'a Palette,
    /// Whether it can draw.
    pub gpu: SceneGpu,
}

/// The 3D view in `rect`, where `gpu` allows: the camera's input, the scene with its
/// overlays, the energy bar, the controls above it.
fn scene_ui(ui: &mut egui::Ui, rect: egui::Rect, input: SceneInput<'_>, orbit: &mut Orbit) {
    let SceneInput {
        sim,
        options: view,
        trail_s,
        palette,
        gpu,
    } = input;
    if !gpu_ready_ui(ui, gpu) {
        return;
    }
    orbit_input(ui, rect, orbit);
    let (p, state) = scene_inputs(sim, view.rotating_frame);
    let reactions = sim.reactions_now();
    let pose = scene_pose_with_reactions(&p, state.disc, state.phi2_rad, &reactions);
    let mut camera = Camera::for_scene(&p, &pose);
    camera.yaw_rad += f64::from(orbit.yaw_rad);
    camera.pitch_rad = (camera.pitch_rad + f64::from(orbit.pitch_rad)).clamp(-1.45, 1.45);
    camera.distance_m *= f64::from(orbit.zoom);
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round().max(1.0) as u32,
        (rect.height() * ppp).round().max(1.0) as u32,
    ];
    let mut frame = frame_from_pose(&pose, p.r_m(), camera);
    let overlays = scene_overlays(sim, view, trail_s, &p, state, palette);
    overlays.add_to(&mut frame);
    let frame = frame.in_theme(palette.theme);
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback { frame, size_px },
    ));
    labels_ui(ui, rect, &camera, &overlays.labels());
    if view.overlays.energy_bar
        && let Some(t) = sim.selected_trajectory()
    {
        let split = match (sim.free_mode(), sim.selected_free()) {
            (Some(mode), Some(f)) => {
                let y = f.state();
                EnergySplit::reduced(mode.reduced(), State::new(y.phi1_rad, y.dphi1_rad_per_s))
            }
            _ => EnergySplit::new(sim.portrait(), t.state(), inertia_about_shaft(&p)),
        };
        energy_bar_ui(ui, rect, &split, palette);
    }
    scene_controls_ui(ui, rect, sim, view, orbit, &pose);
}

/// What the 3D view draws: the parameters and the motion's state (the disc's (φ, φ') or
/// (φ1, φ1'), the support's φ2 and φ2', `Sim::motion_state_now`), with φ2 = 0 in the rotating
/// frame. The bearing reaction is [`Sim::reactions_now`]'s.
pub fn scene_inputs(sim: &Sim, rotating_frame: bool) -> (Params, MotionState) {
    let state = sim.motion_state_now();
    let state = if rotating_frame {
        state.in_rotating_frame()
    } else {
        state
    };
    (*sim.params(), state)
}

/// Where the renderer is missing or off, says so in the view and returns false.
fn gpu_ready_ui(ui: &mut egui::Ui, gpu: SceneGpu) -> bool {
    let why_not = match gpu {
        SceneGpu::Ready => return true,
        SceneGpu::Absent => "The 3D view needs the wgpu renderer, which is not available here.",
        SceneGpu::Failed => "The 3D view is off after a GPU error (see the notice above).",
    };
    ui.centered_and_justified(|ui| {
        ui.weak(why_not);
    });
    false
}

/// The orbit camera's input over `rect`: drag orbits, scroll or pinch zooms, double-click
/// resets.
fn orbit_input(ui: &mut egui::Ui, rect: egui::Rect, orbit: &mut Orbit) {
    let response = ui.allocate_rect(rect, egui::Sense::click_and_drag());
    if response.dragged() {
        let d = response.drag_delta();
        orbit.yaw_rad -= 0.01 * d.x;
        orbit.pitch_rad = (orbit.pitch_rad + 0.01 * d.y).clamp(-1.2, 1.1);
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        let pinch = ui.input(|i| i.zoom_delta());
        orbit.zoom = (orbit.zoom * (-0.002 * scroll).exp() / pinch).clamp(0.2, 5.0);
    }
    if response.double_clicked() {
        *orbit = Orbit::default();
    }
}

/// The overlays the user chose at the motion's `state`, with the selected trajectory's
/// trail of C (the support turned as it was at each point, or not in the rotating frame).
fn scene_overlays(
    sim: &Sim,
    view: &SceneOptions,
    trail_s: f64,
    p: &crate::physics::Params,
    state: MotionState,
    palette: &Palette,
) -> Overlays {
    let chosen = view.overlays;
    let selected = sim.selected_trajectory();
    let trail = match selected {
        Some(t) if chosen.trail => {
            let since_s = t.t_s() - trail_s;
            let samples: Vec<(f64, f64)> = t
                .history()
                .iter()
                .filter(|h| h.t_s >= since_s)
                .map(|h| {
                    let phi2 = if view.rotating_frame {
                        0.0
                    } else {
                        sim.support_angle_of(t, h.t_s)
                    };
                    (phi2, h.phi_rad)
                })
                .collect();
            centre_trail_at_angles(p, &samples)
        }
        _ => Vec::new(),
    };
    let trail_color = selected.map_or([1.0; 4], |t| {
        let c = egui::Rgba::from(palette.trajectory(t.color_index));
        [c.r(), c.g(), c.b(), 1.0]
    });
    Overlays::of_motion(
        p,
        state,
        OverlayChoice {
            axes: chosen.axes,
            phi_arc: chosen.phi_arc,
            omega_arrows: chosen.omega_arrows,
        },
        trail,
        trail_color,
    )
}

/// The controls over the scene: the reaction's size, the frame choice, the overlays'
/// toggles, the camera's reset.
fn scene_controls_ui(
    ui: &mut egui::Ui,
    rect: egui::Rect,
    sim: &Sim,
    view: &mut SceneOptions,
    orbit: &mut Orbit,
    pose: &crate::scene::placement::ScenePose,
) {
    // Overlay: the reaction's size, the frame choice, the overlays' toggles.
    let overlay = egui::Rect::from_min_size(
        rect.min + egui::vec2(8.0, 8.0),
        egui::vec2(rect.width() - 16.0, 48.0),
    );
    ui.scope_builder(egui::UiBuilder::new().max_rect(overlay), |ui| {
        ui.horizontal_wrapped(|ui| {
            ui.label(reaction_label(pose.reaction_n, pose.weight_n))
                .on_hover_text(if sim.free_mode().is_some() {
                    "The bearing reaction at P, with the support turning at φ2' and \
                     speeding up at φ2'' (from the free motion). The arrow's length is \
                     linear up to the weight m g, logarithmic above it."
                } else if sim
                    .selected_trajectory()
                    .is_some_and(|t| t.drive().is_some())
                {
                    "The bearing reaction at P, with the support at the programme's ω2(t) and \
                     speeding up at its ω2'(t). The arrow's length is linear up to the weight \
                     m g, logarithmic above it."
                } else {
                    "The bearing reaction at P. The arrow's length is linear up to the \
                     weight m g, logarithmic above it."
                });
            ui.checkbox(
                &mut view.rotating_frame,
                "follow the support (rotating frame)",
            );
            ui.menu_button("overlays", |ui| overlays_menu_ui(ui, &mut view.overlays))
                .response
                .on_hover_text("Trail of C, axes, the angle φ, ω1 and ω2, the energy bar");
            if ui.small_button("reset camera").clicked() {
                *orbit = Orbit::default();
            }
        });
    });
}

/// The overlays' toggles.
fn overlays_menu_ui(ui: &mut egui::Ui, o: &mut SceneOverlays) {
    ui.checkbox(&mut o.trail, "trail of C")
        .on_hover_text("Where the centre of mass C was, as long as the phase plane's trails");
    ui.checkbox(&mut o.axes, "axes n1, n2")
        .on_hover_text("n1 along the shaft, n2 the vertical axis of the support");
    ui.checkbox(&mut o.phi_arc, "angle φ")
        .on_hover_text("φ about the shaft, from straight down (φ = 0) to C");
    ui.checkbox(&mut o.omega_arrows, "ω1, ω2 arrows")
        .on_hover_text(
            "ω1 = φ' along the shaft (at P), ω2 along the vertical; lengths linear up to the \
         natural rate √(|k_g| + |k_c| + |k_a|), logarithmic above",
        );
    ui.checkbox(&mut o.energy_bar, "energy bar").on_hover_text(
        "φ'²/2 and V(φ) − min V of the selected trajectory, in 1/s² and J (with a free \
             support ½μφ1'² and U_eff(φ1) − min U_eff, in J)",
    );
}

/// Where a world point appears in the view's rectangle, if in front of the camera.
pub fn project_to_rect(
    camera: &Camera,
    rect: egui::Rect,
    world_m: glam::DVec3,
) -> Option<egui::Pos2> {
    let aspect = f64::from(rect.width().max(1.0)) / f64::from(rect.height().max(1.0));
    let clip = camera.clip_from_world(aspect) * world_m.extend(1.0);
    if clip.w <= 0.0 {
        return None;
    }
    let ndc = clip.truncate() / clip.w;
    if !(ndc.x.abs() <= 1.0 && ndc.y.abs() <= 1.0 && (0.0..=1.0).contains(&ndc.z)) {
        return None;
    }
    Some(egui::pos2(
        rect.left() + (0.5 * (ndc.x + 1.0)) as f32 * rect.width(),
        rect.top() + (0.5 * (1.0 - ndc.y)) as f32 * rect.height(),
    ))
}

/// The overlays' labels, each on a dark plate at its anchor's projection.
fn labels_ui(ui: &egui::Ui, rect: egui::Rect, camera: &Camera, labels: &[Label]) {
    let painter = ui.painter_at(rect);
    let font = egui::TextStyle::Body.resolve(ui.style());
    for label in labels {
        let Some(at) = project_to_rect(camera, rect, label.anchor_m) else {
            continue;
        };
        let [r, g, b, _] = label.color;
        let color = egui::Color32::from(egui::Rgba::from_rgb(r, g, b));
        let galley = painter.layout_no_wrap(label.text.clone(), font.clone(), color);
        let text_rect =
            egui::Align2::LEFT_CENTER.anchor_size(at + egui::vec2(4.0, 0.0), galley.size());
        painter.rect_filled(
            text_rect.expand(2.0),
            3.0,
            egui::Color32::from_black_alpha(170),
        );
        painter.galley(text_rect.min, galley, color);
    }
}

/// The energy bar in the view's bottom-left corner: V(φ) − min V and φ'²/2 side by side on
/// a bar of fixed length E − min V (the top of V marked where it is below E), the values in
/// 1/s² and, times I11, the total in joules.
fn energy_bar_ui(ui: &egui::Ui, rect: egui::Rect, split: &EnergySplit, palette: &Palette) {
    let painter = ui.painter_at(rect);
    let font = egui::TextStyle::Body.resolve(ui.style());
    let small = egui::TextStyle::Small.resolve(ui.style());
    let text_color = ui.visuals().text_color();
    let potential_color = palette.potential;
    let kinetic_color = egui::Color32::from_rgb(255, 150, 30);
    let full = split.full_scale();
    let text = |t: String, f: &egui::FontId, c| painter.layout_no_wrap(t, f.clone(), c);
    // The names and unit of the potential the other views show: V [1/s²] with a driven
    // support, U_eff [J] of the reduced system with a free one.
    let (v, kinetic, unit) = match split.i11_kg_m2 {
        Some(_) => ("V", "φ'²/2", "1/s²"),
        None => ("U_eff", "½μφ1'²", "J"),
    };
    let title = text(
        format!("energy from the bottom of {v} [{unit}]"),
        &font,
        text_color,
    );
    let values = [
        text(
            format!("{v} − min {v} = {}", significant(split.potential)),
            &font,
            potential_color,
        ),
        text(
            format!("   {kinetic} = {}", significant(split.kinetic)),
            &font,
            kinetic_color,
        ),
        text(
            format!("   E − min {v} = {}", significant(split.total())),
            &font,
            text_color,
        ),
    ];
    let top = match split.top {
        Some(t) if t <= full => format!("top of {v} {} (white mark)", significant(t)),
        Some(t) => format!("top of {v} {} (above E: it swings)", significant(t)),
        None => String::new(),
    };
    let small_line = match split.i11_kg_m2 {
        Some(i11) => {
            let top = if top.is_empty() {
                top
            } else {
                format!(" · {top}")
            };
            format!(
                "× I11 = {} kg m²: {} J{top}",
                significant(i11),
                significant(i11 * split.total())
            )
        }
        None if top.is_empty() => "reduced at the support's p2".to_owned(),
        None => format!("{top} · reduced at the support's p2"),
    };
    let joules = text(small_line, &small, ui.visuals().weak_text_color());
    let values_width: f32 = values.iter().map(|g| g.size().x).sum();
    let line_h = font.size * 1.3;
    let bar_h = font.size * 0.9;
    let width = title
        .size()
        .x
        .max(values_width)
        .max(joules.size().x)
        .min(rect.width() - 28.0)
        .max(40.0);
    let height = 2.0 * line_h + bar_h + small.size * 1.3 + 12.0;
    let panel = egui::Rect::from_min_size(
        egui::pos2(rect.left() + 8.0, rect.bottom() - 8.0 - height),
        egui::vec2(width + 12.0, height),
    );
    painter.rect_filled(panel, 4.0, egui::Color32::from_black_alpha(170));
    let left = panel.left() + 6.0;
    let mut y = panel.top() + 4.0;
    painter.galley(egui::pos2(left, y), title, text_color);
    y += line_h;
    let bar = egui::Rect::from_min_size(egui::pos2(left, y), egui::vec2(width, bar_h));
    painter.rect_filled(bar, 2.0, egui::Color32::from_gray(40));
    if full > 0.0 && full.is_finite() {
        let x_of = |v: f64| bar.left() + (v / full).clamp(0.0, 1.0) as f32 * width;
        let potential_end = x_of(split.potential);
        painter.rect_filled(
            egui::Rect::from_x_y_ranges(bar.left()..=potential_end, bar.y_range()),
            0.0,
            potential_color,
        );
        painter.rect_filled(
            egui::Rect::from_x_y_ranges(potential_end..=x_of(split.total()), bar.y_range()),
            0.0,
            kinetic_color,
        );
        if let Some(top) = split.top.filter(|&t| t <= full) {
            let x = x_of(top);
            painter.line_segment(
                [
                    egui::pos2(x, bar.top() - 3.0),
                    egui::pos2(x, bar.bottom() + 3.0),
                ],
                egui::Stroke::new(2.0, egui::Color32::WHITE),
            );
        }
    }
    y += bar_h + 4.0;
    let mut x = left;
    for galley in values {
        let w = galley.size().x;
        painter.galley(egui::pos2(x, y), galley, text_color);
        x += w;
    }
    y += line_h;
    painter.galley(egui::pos2(left, y), joules, text_color);
}

/// The overlay's line on the bearing reaction at P: the magnitude, and how it compares with
/// the weight m g (the arrow's length is linear up to m g and logarithmic above).
pub fn reaction_label(reaction_n: f64, weight_n: f64) -> String {
    let magnitude = format_si(reaction_n);
    if weight_n > 0.0 {
        format!(
            "reaction |F| = {magnitude} N = {} m g",
            format_si(reaction_n / weight_n)
        )
    } else {
        format!("reaction |F| = {magnitude} N")
    }
}

/// Three significant figures: plain from 0.01 to 10⁵ (0.0102, 1.36, 93.3, 12345), with an
/// exponent outside (6.47e-3).
pub fn significant(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude == 0.0 {
        return "0".to_owned();
    }
    if !(0.01..1e5).contains(&magnitude) {
        return format!("{value:.2e}");
    }
    let decimals = (2 - magnitude.log10().floor() as i32).clamp(0, 4) as usize;
    format!("{value:.decimals$}")
}

/// Three significant figures, in plain notation from 0.01 to 10⁵ and scientific outside.
fn format_si(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude == 0.0 || (0.01..1e5).contains(&magnitude) {
        let decimals = if magnitude >= 100.0 {
            0
        } else if magnitude >= 10.0 {
            1
        } else {
            2
        };
        format!("{value:.decimals$}")
    } else {
        format!("{value:.2e}")
    }
}

impl super::view::View for SceneView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::Scene
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        let input = SceneInput {
            sim: ctx.sim,
            options: &mut ctx.options.scene,
            trail_s: ctx.options.phase_plane.trail_s,
            palette: ctx.palette,
            gpu: ctx.gpu,
        };
        SceneView::ui(self, ui, input);
    }

    fn hidden(&mut self) {
        SceneView::hidden(self);
    }

    fn rect(&self) -> Option<egui::Rect> {
        self.rect
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Coefficients, Preset};

    #[test]
    fn the_energy_split_adds_up_and_starts_at_the_bottom_of_v() {
        for preset in Preset::ALL {
            let p = preset.params();
            let portrait = PhasePortrait::new(Coefficients::from(&p));
            let c = portrait.coefficients;
            let lowest = portrait
                .equilibria
                .iter()
                .min_by(|a, b| a.energy.total_cmp(&b.energy))
                .unwrap();
            // V − min V ≥ 0 everywhere (min V is the minimum), and 0 at the lowest point.
            for k in 0..720 {
                let phi = -std::f64::consts::PI + std::f64::consts::TAU * f64::from(k) / 720.0;
                let y = State::new(phi, 1.5);
                let split = EnergySplit::new(&portrait, y, 2.0);
                assert!(split.potential >= 0.0);
                let e = c.energy(y) - lowest.energy;
                let tolerance = 1e-12 * c.scale();
                assert!(
                    (split.total() - e).abs() <= tolerance,
                    "{preset:?} φ = {phi}"
                );
                assert_eq!(split.kinetic, 1.125);
                let top = split.top.unwrap();
                assert!(
                    split.potential <= top + tolerance,
                    "{preset:?}: above the top"
                );
                assert_eq!(
                    split.full_scale(),
                    split.total(),
                    "E − min V: the whole bar"
                );
            }
            let rest = EnergySplit::new(&portrait, State::new(lowest.phi_rad, 0.0), 2.0);
            assert!(rest.total().abs() <= 1e-12 * c.scale(), "{preset:?}");
            // Exactly at rest at the bottom, the bar's scale is the top of V.
            let exactly = EnergySplit {
                kinetic: 0.0,
                potential: 0.0,
                ..rest
            };
            assert_eq!(exactly.full_scale(), exactly.top.unwrap());
        }
        // A constant potential (no gravity, no support rate): everything from zero, no top.
        let p = Preset::FigureEight
            .params()
            .with(crate::physics::ParamField::G, 0.0)
            .and_then(|p| p.with(crate::physics::ParamField::Omega2, 0.0))
            .unwrap();
        let portrait = PhasePortrait::new(Coefficients::from(&p));
        let split = EnergySplit::new(&portrait, State::new(1.0, 2.0), 1.0);
        assert_eq!(
            (split.potential, split.top, split.kinetic),
            (0.0, None, 2.0)
        );
    }

    #[test]
    fn values_keep_three_significant_figures() {
        assert_eq!(significant(0.0102), "0.0102");
        assert_eq!(significant(1.3649), "1.36");
        assert_eq!(significant(93.34), "93.3");
        assert_eq!(significant(12345.6), "12346");
        assert_eq!(significant(6.47e-3), "6.47e-3");
        assert_eq!(significant(-2.5e7), "-2.50e7");
        assert_eq!(significant(0.0), "0");
    }

    #[test]
    fn the_overlays_read_back_by_key() {
        let mut o = SceneOverlays::default();
        for key in SceneOverlays::KEYS {
            let flag = o.flag_mut(key).unwrap();
            *flag = !*flag;
        }
        assert_eq!(
            o,
            SceneOverlays {
                trail: true,
                axes: true,
                phi_arc: true,
                omega_arrows: true,
                energy_bar: false,
            }
        );
        let json = serde_json::to_value(SceneOverlays::default()).unwrap();
        let mut keys: Vec<&str> = json
            .as_object()
            .unwrap()
            .keys()
            .map(String::as_str)
            .collect();
        keys.sort_unstable();
        let mut expected = SceneOverlays::KEYS.to_vec();
        expected.sort_unstable();
        assert_eq!(keys, expected);
        assert!(o.flag_mut("nonsense").is_none());
    }

    #[test]
    fn the_label_carries_the_magnitude() {
        assert_eq!(
            reaction_label(490.4, 9.81),
            "reaction |F| = 490 N = 50.0 m g"
        );
        assert_eq!(
            reaction_label(3.2e9, 9.81),
            "reaction |F| = 3.20e9 N = 3.26e8 m g"
        );
        assert_eq!(reaction_label(1.5, 0.0), "reaction |F| = 1.50 N");
    }
}
