//! The app rendered offscreen, by egui's own wgpu renderer with the 3D scene's paint callback
//! — the same draw path as the window: `gyrorotor snapshot --view app`, `gyrorotor figure …
//! --out FILE.png` and the app's PNG export (natively and on the web).
//!
//! The picture is laid out at its size in points and drawn `scale` times finer (egui's
//! pixels per point): text and lines are sharp at every scale, never an upscaled image.

use std::sync::Arc;

use eframe::egui;
use eframe::egui_wgpu;
use eframe::wgpu;

use super::{GyrorotorApp, Settings};
#[cfg(not(target_arch = "wasm32"))]
use crate::physics::{Params, State};
use crate::sim::Intent;
#[cfg(not(target_arch = "wasm32"))]
use crate::ui::layout::Layout;

/// Frames run before the picture (layout settles, fonts load).
const WARM_UP_FRAMES: usize = 4;
/// Most frames run: enough for the regime atlas (about 300 frames here) or the Poincaré
/// section to complete within its time budget per frame, where the layout shows it.
const MAX_FRAMES: usize = 5000;
/// The texture format of every offscreen picture (RGBA rows, as PNG wants them).
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// What to render of the app.
#[derive(Clone, Debug, PartialEq)]
pub struct AppPicture {
    /// The state: parameters, trajectories' starts, view options (the layout among them).
    pub settings: Settings,
    /// The selected trajectory (default the first).
    pub selected: Option<usize>,
    /// The bifurcation diagram's parameter (default ω2).
    pub bifurcation_field: Option<crate::physics::ParamField>,
    /// How long the simulation has run [s] (then paused).
    pub t_s: f64,
    /// The whole window (controls, parameters) or the views alone (a figure).
    pub chrome: bool,
    /// The size laid out [points].
    pub size_pt: [u32; 2],
    /// Pixels per point: the picture has `size_pt · scale` pixels, the layout of `size_pt`
    /// drawn `scale` times finer.
    pub scale: u32,
    /// The Poincaré section's starts along φ' = 0 and periods (default: the view's).
    pub poincare_counts: Option<(usize, u64)>,
}

impl AppPicture {
    /// The picture's size [px].
    pub fn size_px(&self) -> [u32; 2] {
        [self.size_pt[0] * self.scale, self.size_pt[1] * self.scale]
    }

    /// The app this picture shows: built from the settings, the simulation advanced by
    /// `t_s` in whole paused steps.
    pub fn app(&self) -> GyrorotorApp {
        let mut app = GyrorotorApp::from_settings(self.settings.clone(), None);
        app.set_chrome(self.chrome);
        if let Some(i) = self.selected {
            app.push_intent(Intent::Select(i));
        }
        if let Some(field) = self.bifurcation_field {
            app.set_bifurcation_field(field);
        }
        if let Some((starts, periods)) = self.poincare_counts {
            app.poincare_view_mut().set_counts(starts, periods);
        }
        app.push_intent(Intent::SetRunning(false));
        // Advance in whole steps while paused: the Step intent is 10 ms.
        let steps =
            (self.t_s / (crate::sim::SINGLE_STEP_STEPS as f64 * crate::sim::DT_S)).round() as usize;
        for _ in 0..steps {
            app.push_intent(Intent::Step);
        }
        app
    }
}

/// The GPU an offscreen picture is drawn on: a headless device (the command line), or the
/// window's own (the app's export).
#[derive(Clone)]
pub struct Gpu {
    /// The instance.
    pub instance: wgpu::Instance,
    /// The adapter.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

impl Gpu {
    /// The GPU of a window's renderer.
    pub fn of(render_state: &egui_wgpu::RenderState) -> Self {
        Self {
            instance: render_state.instance.clone(),
            adapter: render_state.adapter.clone(),
            device: render_state.device.clone(),
            queue: render_state.queue.clone(),
        }
    }

    /// A headless device (the software Vulkan adapter where there is no GPU).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn headless() -> Result<Self, String> {
        let (instance, adapter, device, queue) = crate::scene::renderer::headless_adapter()?;
        Ok(Self {
            instance,
            adapter,
            device,
            queue,
        })
    }

    /// The largest picture side the device takes [px].
    pub fn max_side_px(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }
}

/// Renders the app in `layout` and theme at `params`, with the first trajectory started at `start` (if
/// given) and the simulation advanced by `t_s` seconds, then paused. Returns RGBA rows.
#[cfg(not(target_arch = "wasm32"))]
pub fn render_app(
    params: &Params,
    drive: crate::physics::Drive,
    start: Option<State>,
    t_s: f64,
    (layout, theme): (&Layout, crate::plots::Theme),
    size_px: [u32; 2],
) -> Result<Vec<u8>, String> {
    let mut settings = Settings::showcase(*params);
    settings.view.layout = layout.clone();
    settings.view.theme = theme;
    settings.drive = drive;
    if let Some(s) = start {
        settings.initial_conditions.insert(0, s);
    }
    render(&AppPicture {
        settings,
        selected: None,
        bifurcation_field: None,
        t_s,
        chrome: true,
        size_pt: size_px,
        scale: 1,
        poincare_counts: None,
    })
}

/// Renders what `picture` asks for on a headless device. Returns RGBA rows of
/// [`AppPicture::size_px`].
#[cfg(not(target_arch = "wasm32"))]
pub fn render(picture: &AppPicture) -> Result<Vec<u8>, String> {
    let gpu = Gpu::headless()?;
    // Every GPU error of the render ends as one line (not wgpu's default panic).
    let device = gpu.device.clone();
    crate::scene::gpu_errors::capture(&device, move || {
        let texture = draw(&gpu, picture.app(), picture.size_pt, picture.scale)?;
        let [w, h] = picture.size_px();
        crate::scene::renderer::read_texture(&gpu.device, &gpu.queue, &texture, w, h)
            .ok_or_else(|| "cannot read the rendered image back".to_owned())
    })?
}

/// Runs `app` in a context of its own, laid out at `size_pt` and drawn at `scale` pixels per
/// point on `gpu`, until it settles (a shown atlas or Poincaré section complete); returns the picture's texture
/// ([`FORMAT`], `size_pt · scale` pixels, readable by a copy).
///
/// `app` is installed on its own egui renderer (its fonts, its 3D scene resources), so that
/// drawing it on the window's device leaves the window's renderer as it was.
pub fn draw(
    gpu: &Gpu,
    mut app: GyrorotorApp,
    size_pt: [u32; 2],
    scale: u32,
) -> Result<wgpu::Texture, String> {
    let size_px = [size_pt[0] * scale, size_pt[1] * scale];
    let max = gpu.max_side_px();
    if size_px[0] == 0 || size_px[1] == 0 || size_px[0] > max || size_px[1] > max {
        return Err(format!(
            "a picture of {} × {} px: this graphics device draws at most {max} px a side",
            size_px[0], size_px[1]
        ));
    }
    let Gpu {
        instance,
        adapter,
        device,
        queue,
    } = gpu.clone();
    let renderer = egui_wgpu::Renderer::new(&device, FORMAT, egui_wgpu::RendererOptions::default());
    let render_state = egui_wgpu::RenderState {
        #[cfg(not(target_arch = "wasm32"))]
        available_adapters: vec![adapter.clone()],
        adapter,
        instance,
        device: device.clone(),
        queue: queue.clone(),
        target_format: FORMAT,
        renderer: Arc::new(egui::mutex::RwLock::new(renderer)),
    };
    let ctx = egui::Context::default();
    app.attach_offscreen(&ctx, &render_state);
    let mut frame = eframe::Frame::_new_kittest();
    frame.wgpu_render_state = Some(render_state.clone());

    let scale_f = scale as f32;
    ctx.set_pixels_per_point(scale_f);
    let screen = egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(size_pt[0] as f32, size_pt[1] as f32),
    );
    let mut output = egui::FullOutput::default();
    // Frames since a shown atlas or section last was incomplete (the one after it completes
    // draws it as complete).
    let mut settled_frames = 0;
    for frame_index in 0..MAX_FRAMES {
        // After the warm-up, frames go on only while a shown atlas or section is filling in.
        if frame_index >= WARM_UP_FRAMES && settled_frames >= 2 {
            break;
        }
        let input = egui::RawInput {
            screen_rect: Some(screen),
            ..Default::default()
        };
        output = ctx.run_ui(input, |ui| {
            eframe::App::logic(&mut app, ui.ctx(), &mut frame);
            eframe::App::ui(&mut app, ui, &mut frame);
        });
        let mut renderer = render_state.renderer.write();
        for (id, deltas) in output.textures_delta.set.drain() {
            for delta in deltas {
                renderer.update_texture(&device, &queue, id, &delta);
            }
        }
        for id in output.textures_delta.free.drain() {
            renderer.free_texture(&id);
        }
        let atlas = app.atlas_view();
        let section = app.poincare_view();
        let filling = (atlas.transform().is_some() && !atlas.is_complete())
            || (section.transform().is_some() && !section.is_complete());
        if filling {
            settled_frames = 0;
        } else {
            settled_frames += 1;
        }
    }
    let ppp = ctx.pixels_per_point();
    let descriptor = egui_wgpu::ScreenDescriptor {
        size_in_pixels: size_px,
        pixels_per_point: ppp,
    };
    let primitives = ctx.tessellate(output.shapes, ppp);
    let texture = device.create_texture(&wgpu::TextureDescriptor {
        label: Some("app picture"),
        size: wgpu::Extent3d {
            width: size_px[0],
            height: size_px[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        view_formats: &[],
    });
    let view = texture.create_view(&Default::default());
    let mut encoder = device.create_command_encoder(&Default::default());
    let mut renderer = render_state.renderer.write();
    let user_buffers =
        renderer.update_buffers(&device, &queue, &mut encoder, &primitives, &descriptor);
    {
        let mut pass = encoder
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("app picture"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: &view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                ..Default::default()
            })
            .forget_lifetime();
        renderer.render(&mut pass, &primitives, &descriptor);
    }
    queue.submit(
        user_buffers
            .into_iter()
            .chain(std::iter::once(encoder.finish())),
    );
    Ok(texture)
}
