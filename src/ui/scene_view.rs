//! The central 3D view: the disc on its rotating support, in sync with the selected
//! trajectory. Drag orbits, scroll zooms, double-click resets the camera.

use eframe::egui;
use eframe::egui_wgpu;

use super::ViewOptions;
use crate::scene::camera::Camera;
use crate::scene::egui_adapter::SceneCallback;
use crate::scene::placement::scene_pose;
use crate::scene::renderer::frame_from_pose;
use crate::sim::Sim;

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

/// Whether the 3D view can draw.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SceneGpu {
    /// The scene's GPU objects are installed.
    Ready,
    /// No wgpu renderer (e.g. a test without one).
    Absent,
    /// Turned off after a GPU error (the notice line says which).
    Failed,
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
    pub fn ui(&mut self, ui: &mut egui::Ui, sim: &Sim, view: &mut ViewOptions, gpu: SceneGpu) {
        let rect = ui.available_rect_before_wrap();
        self.rect = Some(rect);
        scene_ui(ui, rect, sim, view, &mut self.orbit, gpu);
    }
}

/// The 3D view in `rect`, where `gpu` allows.
fn scene_ui(
    ui: &mut egui::Ui,
    rect: egui::Rect,
    sim: &Sim,
    view: &mut ViewOptions,
    orbit: &mut Orbit,
    gpu: SceneGpu,
) {
    let why_not = match gpu {
        SceneGpu::Ready => None,
        SceneGpu::Absent => {
            Some("The 3D view needs the wgpu renderer, which is not available here.")
        }
        SceneGpu::Failed => Some("The 3D view is off after a GPU error (see the notice above)."),
    };
    if let Some(text) = why_not {
        ui.centered_and_justified(|ui| {
            ui.weak(text);
        });
        return;
    }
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
    let (p, y, phi2) = super::free_support::scene_inputs(sim, view.scene_rotating_frame);
    let pose = scene_pose(&p, y, phi2);
    let mut camera = Camera::for_scene(&p, &pose);
    camera.yaw_rad += f64::from(orbit.yaw_rad);
    camera.pitch_rad = (camera.pitch_rad + f64::from(orbit.pitch_rad)).clamp(-1.45, 1.45);
    camera.distance_m *= f64::from(orbit.zoom);
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        (rect.width() * ppp).round().max(1.0) as u32,
        (rect.height() * ppp).round().max(1.0) as u32,
    ];
    let frame = frame_from_pose(&pose, p.r_m(), camera);
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback { frame, size_px },
    ));
    // Overlay: the reaction's size and the frame choice.
    let overlay = egui::Rect::from_min_size(
        rect.min + egui::vec2(8.0, 8.0),
        egui::vec2(rect.width() - 16.0, 24.0),
    );
    ui.scope_builder(egui::UiBuilder::new().max_rect(overlay), |ui| {
        ui.horizontal(|ui| {
            ui.label(reaction_label(pose.reaction_n, pose.weight_n))
                .on_hover_text(if sim.free_mode().is_some() {
                    "The bearing reaction at P, by the driven support's formula at ω2 = φ2' \
                     (the support's angular acceleration left out). The arrow's length is \
                     linear up to the weight m g, logarithmic above it."
                } else {
                    "The bearing reaction at P. The arrow's length is linear up to the \
                     weight m g, logarithmic above it."
                });
            ui.checkbox(
                &mut view.scene_rotating_frame,
                "follow the support (rotating frame)",
            );
            if ui.small_button("reset camera").clicked() {
                *orbit = Orbit::default();
            }
        });
    });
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

#[cfg(test)]
mod tests {
    use super::*;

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
