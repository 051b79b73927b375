//! The app rendered offscreen (natively), by egui's own wgpu renderer with the 3D scene's
//! paint callback — the same draw path as the window: `gyrorotor snapshot --view app`,
//! `gyrorotor figure … --out FILE.png` and the app's PNG export.

use std::sync::Arc;

use eframe::egui;
use eframe::egui_wgpu;
use eframe::wgpu;

use super::{GyrorotorApp, Settings};
use crate::physics::{Params, State};
use crate::scene::gpu_errors::capture;
use crate::scene::renderer::{headless_adapter, read_texture};
use crate::sim::Intent;
use crate::ui::layout::Layout;

/// Frames run before the picture (layout settles, fonts load).
const WARM_UP_FRAMES: usize = 4;
/// Most frames run: enough for the regime atlas to complete within its time budget per
/// frame (it takes about 300 frames here), where the layout shows it.
const MAX_FRAMES: usize = 5000;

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
}

impl AppPicture {
    /// The picture's size [px].
    pub fn size_px(&self) -> [u32; 2] {
        [self.size_pt[0] * self.scale, self.size_pt[1] * self.scale]
    }
}

/// Renders the app in `layout` at `params`, with the first trajectory started at `start` (if
/// given) and the simulation advanced by `t_s` seconds, then paused. Returns RGBA rows.
pub fn render_app(
    params: &Params,
    start: Option<State>,
    t_s: f64,
    layout: &Layout,
    size_px: [u32; 2],
) -> Result<Vec<u8>, String> {
    let mut settings = Settings::showcase(*params);
    settings.view.layout = layout.clone();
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
    })
}

/// Renders what `picture` asks for. Returns RGBA rows of [`AppPicture::size_px`].
pub fn render(picture: &AppPicture) -> Result<Vec<u8>, String> {
    let (instance, adapter, device, queue) = headless_adapter()?;
    // Every GPU error of the render ends as one line (not wgpu's default panic).
    let gpu_device = device.clone();
    capture(&gpu_device, move || {
        render_on(instance, adapter, device, queue, picture)
    })?
}

/// [`render`] on the given device.
fn render_on(
    instance: wgpu::Instance,
    adapter: wgpu::Adapter,
    device: wgpu::Device,
    queue: wgpu::Queue,
    picture: &AppPicture,
) -> Result<Vec<u8>, String> {
    let size_px = picture.size_px();
    let format = wgpu::TextureFormat::Rgba8Unorm;
    let renderer = egui_wgpu::Renderer::new(&device, format, egui_wgpu::RendererOptions::default());
    let render_state = egui_wgpu::RenderState {
        adapter: adapter.clone(),
        available_adapters: vec![adapter],
        instance,
        device: device.clone(),
        queue: queue.clone(),
        target_format: format,
        renderer: Arc::new(egui::mutex::RwLock::new(renderer)),
    };
    let ctx = egui::Context::default();
    let mut cc = eframe::CreationContext::_new_kittest(ctx.clone());
    cc.wgpu_render_state = Some(render_state.clone());
    let mut frame = eframe::Frame::_new_kittest();
    frame.wgpu_render_state = Some(render_state.clone());

    let mut app = GyrorotorApp::from_settings(picture.settings.clone(), None);
    app.set_chrome(picture.chrome);
    app.attach(&cc);
    if let Some(i) = picture.selected {
        app.push_intent(Intent::Select(i));
    }
    if let Some(field) = picture.bifurcation_field {
        app.set_bifurcation_field(field);
    }
    app.push_intent(Intent::SetRunning(false));
    // Advance in whole steps while paused: the Step intent is 10 ms.
    let steps =
        (picture.t_s / (crate::sim::SINGLE_STEP_STEPS as f64 * crate::sim::DT_S)).round() as usize;
    for _ in 0..steps {
        app.push_intent(Intent::Step);
    }
    let scale = picture.scale as f32;
    ctx.set_pixels_per_point(scale);
    let screen = egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(picture.size_pt[0] as f32, picture.size_pt[1] as f32),
    );
    let mut output = egui::FullOutput::default();
    // Frames since a shown atlas last was incomplete (the one after it completes draws it
    // as complete).
    let mut settled_frames = 0;
    for frame_index in 0..MAX_FRAMES {
        // After the warm-up, frames go on only while a shown atlas is filling in.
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
        if atlas.transform().is_some() && !atlas.is_complete() {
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
        label: Some("app snapshot"),
        size: wgpu::Extent3d {
            width: size_px[0],
            height: size_px[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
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
                label: Some("app snapshot"),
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
    drop(renderer);
    read_texture(&device, &queue, &texture, size_px[0], size_px[1])
        .ok_or_else(|| "cannot read the rendered image back".to_owned())
}
