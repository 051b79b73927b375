//! The wgpu renderer of the scene. It draws into its own colour + depth target (egui's render
//! pass has no depth attachment), so one path serves the window, the browser and headless
//! renders; the app composites the colour target into egui's pass. WebGL2 limits: uniform
//! buffers only (no storage buffers, no compute), 256-byte dynamic offsets, 4× MSAA or none.

use std::collections::HashMap;

use eframe::wgpu;
use glam::{DAffine3, DVec3, Mat4, Vec3};
use wgpu::util::DeviceExt as _;

use super::camera::Camera;
use super::mesh::{self, Mesh};
use super::placement::{Part, ScenePose, to_gpu};

/// Colour target format: not sRGB (the shader encodes), as egui's targets are.
pub const COLOR_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;
/// Depth format (available on WebGL2).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth24Plus;
/// Bytes between per-draw uniforms (the dynamic-offset alignment on every backend).
const DRAW_STRIDE: u64 = 256;
/// Multisampling of the scene target (4× is guaranteed for this colour format on every
/// backend, WebGL2 included); resolved into the single-sample colour texture.
pub const SAMPLES: u32 = 4;
/// Most draws per frame.
pub const MAX_DRAWS: usize = 64;

/// Mirrors `Globals` in scene.wgsl (96 bytes, 16-byte aligned members).
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct GlobalsUniform {
    view_proj: [[f32; 4]; 4],
    camera_pos: [f32; 4],
    light_dir: [f32; 4],
}

/// Mirrors `Draw` in scene.wgsl (144 bytes), padded to the 256-byte stride.
#[repr(C)]
#[derive(Clone, Copy, Debug, bytemuck::Pod, bytemuck::Zeroable)]
struct DrawUniform {
    model: [[f32; 4]; 4],
    normal_matrix: [[f32; 4]; 4],
    color: [f32; 4],
    _padding: [f32; 28],
}

/// Which GPU mesh a draw uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MeshKind {
    /// Unit cylinder: radius 1, z from 0 to 1.
    Cylinder,
    /// Unit sphere.
    Sphere,
    /// Unit arrow along z (length 1).
    Arrow,
    /// The disc, radius r, in its body frame.
    Disc,
}

/// One frame's worth of plain data: what to draw and from where.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFrame {
    /// (mesh, target-from-mesh, linear RGBA colour) per draw: placed relative to the
    /// camera's target [m, world axes].
    pub draws: Vec<(MeshKind, Mat4, [f32; 4])>,
    /// The camera.
    pub camera: Camera,
    /// Disc radius [m] (the disc mesh is rebuilt when it changes).
    pub disc_radius_m: f32,
    /// Background colour (sRGB-encoded, as written).
    pub clear: [f64; 4],
}

/// Colours of the parts (linear RGB).
fn color_of(part: Part) -> [f32; 4] {
    match part {
        Part::Post | Part::Arm => [0.35, 0.35, 0.38, 1.0],
        Part::Shaft => [0.6, 0.6, 0.62, 1.0],
        Part::Bearing => [0.15, 0.25, 0.5, 1.0],
        Part::Disc => [0.75, 0.45, 0.12, 1.0],
        Part::Centre => [0.9, 0.1, 0.1, 1.0],
        Part::RimMarker => [0.05, 0.6, 0.9, 1.0],
        Part::Reaction => [0.2, 0.8, 0.2, 1.0],
    }
}

/// The frame for a pose, seen by `camera`. The draws are placed relative to the camera's
/// target (in f64, before the f32 the GPU takes), so that precision follows the camera.
pub fn frame_from_pose(pose: &ScenePose, disc_radius_m: f64, camera: Camera) -> SceneFrame {
    let target_from_world = DAffine3::from_translation(-camera.target_m);
    let relative = |world_from_mesh: &DAffine3| to_gpu(&(target_from_world * *world_from_mesh));
    let mut draws: Vec<(MeshKind, Mat4, [f32; 4])> = pose
        .parts
        .iter()
        .map(|placed| {
            let kind = match placed.part {
                Part::Post | Part::Arm | Part::Shaft | Part::Bearing => MeshKind::Cylinder,
                Part::Disc => MeshKind::Disc,
                Part::Centre | Part::RimMarker => MeshKind::Sphere,
                Part::Reaction => MeshKind::Arrow,
            };
            (
                kind,
                relative(&placed.world_from_mesh),
                color_of(placed.part),
            )
        })
        .collect();
    // The ground: a dark plate under the support with a grid of thin bars on it.
    let size = pose.extent_m;
    let z = pose.ground_z_m;
    let ground = DAffine3::from_translation(DVec3::new(0.0, 0.0, z - 0.004 * size))
        * DAffine3::from_scale(DVec3::new(2.5 * size, 2.5 * size, 0.004 * size));
    draws.push((
        MeshKind::Cylinder,
        relative(&ground),
        [0.05, 0.05, 0.055, 1.0],
    ));
    let half = 2.0 * size;
    let width = 0.004 * size;
    let lines = 9;
    for k in 0..lines {
        let u = -half + 2.0 * half * f64::from(k) / f64::from(lines - 1);
        // Along x at y = u, and along y at x = u (the unit cylinder runs along z).
        let along_x = DAffine3::from_translation(DVec3::new(-half, u, z + 0.5 * width))
            * DAffine3::from_rotation_y(std::f64::consts::FRAC_PI_2)
            * DAffine3::from_scale(DVec3::new(width, width, 2.0 * half));
        let along_y = DAffine3::from_translation(DVec3::new(u, -half, z + 0.5 * width))
            * DAffine3::from_rotation_x(-std::f64::consts::FRAC_PI_2)
            * DAffine3::from_scale(DVec3::new(width, width, 2.0 * half));
        for m in [along_x, along_y] {
            draws.push((MeshKind::Cylinder, relative(&m), [0.3, 0.3, 0.32, 1.0]));
        }
    }
    SceneFrame {
        draws,
        camera,
        disc_radius_m: disc_radius_m as f32,
        clear: [0.08, 0.08, 0.09, 1.0],
    }
}

/// The mesh drawn for each kind (`disc_radius_m` for the disc), as uploaded: the one source
/// for the renderer and for tests that check where the drawn vertices go.
pub fn mesh_of(kind: MeshKind, disc_radius_m: f32) -> Mesh {
    match kind {
        MeshKind::Cylinder => mesh::cylinder(1.0, 0.0, 1.0, 48),
        MeshKind::Sphere => mesh::sphere(1.0, 16, 32),
        // Unit arrow; its cross-section is scaled by the scene size, its length by the force.
        MeshKind::Arrow => mesh::arrow(1.0, 0.02, 0.06, 0.15, 24),
        MeshKind::Disc => mesh::disc(disc_radius_m, 0.04 * disc_radius_m, 96),
    }
}

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    count: u32,
}

fn upload(device: &wgpu::Device, m: &Mesh, label: &str) -> GpuMesh {
    let interleaved: Vec<[f32; 6]> = m
        .positions
        .iter()
        .zip(&m.normals)
        .map(|(p, n)| [p[0], p[1], p[2], n[0], n[1], n[2]])
        .collect();
    GpuMesh {
        vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(&interleaved),
            usage: wgpu::BufferUsages::VERTEX,
        }),
        indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(&m.indices),
            usage: wgpu::BufferUsages::INDEX,
        }),
        count: m.indices.len() as u32,
    }
}

struct Target {
    /// The resolved (single-sample) colour: composited, read back.
    color: wgpu::Texture,
    color_view: wgpu::TextureView,
    /// The multisampled colour the pass draws into (none without multisampling: the pass
    /// then draws into `color` itself).
    msaa_view: Option<wgpu::TextureView>,
    depth_view: wgpu::TextureView,
    size: [u32; 2],
}

/// GPU objects of the scene, created once (and the target when the size changes).
pub struct SceneRenderer {
    pipeline: wgpu::RenderPipeline,
    globals: wgpu::Buffer,
    globals_group: wgpu::BindGroup,
    draws: wgpu::Buffer,
    draws_group: wgpu::BindGroup,
    meshes: HashMap<MeshKind, GpuMesh>,
    disc_radius_m: f32,
    target: Option<Target>,
    /// Bumped whenever the target is recreated (views into it must be rebuilt).
    target_generation: u64,
    /// Samples per pixel of the colour and depth targets (1: no multisampling).
    samples: u32,
}

impl SceneRenderer {
    /// Creates the pipeline, buffers and the fixed meshes, multisampled [`SAMPLES`]×.
    pub fn new(device: &wgpu::Device) -> Self {
        Self::with_samples(device, SAMPLES)
    }

    /// Creates the pipeline, buffers and the fixed meshes, with `samples` per pixel (1 or 4:
    /// the counts every backend, WebGL2 included, supports for these formats).
    pub fn with_samples(device: &wgpu::Device, samples: u32) -> Self {
        let samples = if samples >= 4 { 4 } else { 1 };
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../assets/scene.wgsl").into()),
        });
        let uniform_layout = |dynamic: bool, size: u64| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("scene uniforms"),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX | wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: dynamic,
                        min_binding_size: wgpu::BufferSize::new(size),
                    },
                    count: None,
                }],
            })
        };
        let globals_layout = uniform_layout(false, std::mem::size_of::<GlobalsUniform>() as u64);
        let draws_layout = uniform_layout(true, 144);
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&globals_layout), Some(&draws_layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("scene"),
            layout: Some(&layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: 24,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3],
                })],
            },
            primitive: wgpu::PrimitiveState {
                cull_mode: Some(wgpu::Face::Back),
                ..Default::default()
            },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: DEPTH_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: Default::default(),
            }),
            multisample: wgpu::MultisampleState {
                count: samples,
                ..Default::default()
            },
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(COLOR_FORMAT.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        let globals = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("scene globals"),
            size: std::mem::size_of::<GlobalsUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let draws = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("scene draws"),
            size: DRAW_STRIDE * MAX_DRAWS as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = |layout: &wgpu::BindGroupLayout, buffer: &wgpu::Buffer, size: u64| {
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("scene uniforms"),
                layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::Buffer(wgpu::BufferBinding {
                        buffer,
                        offset: 0,
                        size: wgpu::BufferSize::new(size),
                    }),
                }],
            })
        };
        let globals_group = group(
            &globals_layout,
            &globals,
            std::mem::size_of::<GlobalsUniform>() as u64,
        );
        let draws_group = group(&draws_layout, &draws, 144);
        let mut meshes = HashMap::new();
        for (kind, label) in [
            (MeshKind::Cylinder, "cylinder"),
            (MeshKind::Sphere, "sphere"),
            (MeshKind::Arrow, "arrow"),
        ] {
            meshes.insert(kind, upload(device, &mesh_of(kind, 1.0), label));
        }
        Self {
            pipeline,
            globals,
            globals_group,
            draws,
            draws_group,
            meshes,
            disc_radius_m: f32::NAN,
            target: None,
            target_generation: 0,
            samples,
        }
    }

    /// Samples per pixel (1: no multisampling).
    pub fn samples(&self) -> u32 {
        self.samples
    }

    fn ensure_target(&mut self, device: &wgpu::Device, size: [u32; 2]) {
        if self.target.as_ref().is_some_and(|t| t.size == size) {
            return;
        }
        let extent = wgpu::Extent3d {
            width: size[0].max(1),
            height: size[1].max(1),
            depth_or_array_layers: 1,
        };
        let texture = |format, usage, samples, label| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: extent,
                mip_level_count: 1,
                sample_count: samples,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let color = texture(
            COLOR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
            1,
            "scene colour",
        );
        let msaa = (self.samples > 1).then(|| {
            texture(
                COLOR_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
                self.samples,
                "scene colour (MSAA)",
            )
        });
        let depth = texture(
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
            self.samples,
            "scene depth",
        );
        self.target_generation += 1;
        self.target = Some(Target {
            color_view: color.create_view(&Default::default()),
            msaa_view: msaa.map(|m| m.create_view(&Default::default())),
            depth_view: depth.create_view(&Default::default()),
            color,
            size,
        });
    }

    /// Renders the frame into the renderer's own target of `size` pixels.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        frame: &SceneFrame,
        size: [u32; 2],
    ) {
        self.ensure_target(device, size);
        if frame.disc_radius_m != self.disc_radius_m {
            let r = frame.disc_radius_m;
            self.meshes.insert(
                MeshKind::Disc,
                upload(device, &mesh_of(MeshKind::Disc, r), "disc"),
            );
            self.disc_radius_m = r;
        }
        let aspect = f64::from(size[0].max(1)) / f64::from(size[1].max(1));
        // Relative to the target, as the draws are.
        let eye = (frame.camera.eye_m() - frame.camera.target_m).as_vec3();
        let light = Vec3::new(0.4, -0.6, 1.0).normalize();
        let globals = GlobalsUniform {
            view_proj: frame.camera.clip_from_target(aspect).to_cols_array_2d(),
            camera_pos: [eye.x, eye.y, eye.z, 1.0],
            light_dir: [light.x, light.y, light.z, 0.0],
        };
        queue.write_buffer(&self.globals, 0, bytemuck::bytes_of(&globals));
        let draws: Vec<_> = frame.draws.iter().take(MAX_DRAWS).collect();
        let mut bytes = vec![0u8; DRAW_STRIDE as usize * draws.len()];
        for (i, (_, model, color)) in draws.iter().enumerate() {
            let normal = model.inverse().transpose();
            let u = DrawUniform {
                model: model.to_cols_array_2d(),
                normal_matrix: normal.to_cols_array_2d(),
                color: *color,
                _padding: [0.0; 28],
            };
            let at = i * DRAW_STRIDE as usize;
            bytes[at..at + std::mem::size_of::<DrawUniform>()]
                .copy_from_slice(bytemuck::bytes_of(&u));
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.draws, 0, &bytes);
        }
        let Some(target) = &self.target else {
            return;
        };
        let [r, g, b, a] = frame.clear;
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene"),
            color_attachments: &[Some(match &target.msaa_view {
                Some(msaa_view) => wgpu::RenderPassColorAttachment {
                    view: msaa_view,
                    depth_slice: None,
                    resolve_target: Some(&target.color_view),
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                        store: wgpu::StoreOp::Discard,
                    },
                },
                None => wgpu::RenderPassColorAttachment {
                    view: &target.color_view,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                        store: wgpu::StoreOp::Store,
                    },
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_pipeline(&self.pipeline);
        pass.set_bind_group(0, &self.globals_group, &[]);
        for (i, (kind, _, _)) in draws.iter().enumerate() {
            let Some(m) = self.meshes.get(kind) else {
                continue;
            };
            pass.set_bind_group(1, &self.draws_group, &[(i as u64 * DRAW_STRIDE) as u32]);
            pass.set_vertex_buffer(0, m.vertices.slice(..));
            pass.set_index_buffer(m.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..m.count, 0, 0..1);
        }
    }

    /// Changes whenever the colour target is recreated.
    pub fn target_generation(&self) -> u64 {
        self.target_generation
    }

    /// The colour target's view (for compositing into egui).
    pub fn color_view(&self) -> Option<&wgpu::TextureView> {
        self.target.as_ref().map(|t| &t.color_view)
    }

    /// Copies the colour target to RGBA8 rows (top row first), blocking (headless use).
    pub fn read_pixels(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
    ) -> Option<(u32, u32, Vec<u8>)> {
        let target = self.target.as_ref()?;
        let [w, h] = target.size;
        read_texture(device, queue, &target.color, w, h).map(|p| (w, h, p))
    }
}

/// Copies a 4-byte-per-pixel texture to tightly packed rows (top row first), blocking.
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    w: u32,
    h: u32,
) -> Option<Vec<u8>> {
    let padded =
        (4 * w).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("readback"),
        size: u64::from(padded) * u64::from(h),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(padded),
                rows_per_image: Some(h),
            },
        },
        wgpu::Extent3d {
            width: w,
            height: h,
            depth_or_array_layers: 1,
        },
    );
    queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    let (tx, rx) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |r| {
        let _ = tx.send(r);
    });
    device.poll(wgpu::PollType::wait_indefinitely()).ok()?;
    rx.recv().ok()?.ok()?;
    let data = slice.get_mapped_range().ok()?;
    let mut out = Vec::with_capacity((4 * w * h) as usize);
    for row in data.chunks(padded as usize).take(h as usize) {
        out.extend_from_slice(&row[..(4 * w) as usize]);
    }
    drop(data);
    buffer.unmap();
    Some(out)
}

/// A device for rendering without a window (the software Vulkan adapter where there is no
/// GPU), with WebGL2-level limits so that what works here works in the browser.
#[cfg(not(target_arch = "wasm32"))]
pub fn headless_device() -> Result<(wgpu::Device, wgpu::Queue), String> {
    headless_adapter().map(|(_, _, device, queue)| (device, queue))
}

/// Instance, adapter, device and queue for headless rendering.
#[cfg(not(target_arch = "wasm32"))]
pub fn headless_adapter()
-> Result<(wgpu::Instance, wgpu::Adapter, wgpu::Device, wgpu::Queue), String> {
    let instance =
        wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env());
    let adapter =
        pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions::default()))
            .map_err(|e| format!("no graphics adapter: {e}"))?;
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        label: Some("gyrorotor headless"),
        required_limits:
            wgpu::Limits::downlevel_webgl2_defaults().using_resolution(adapter.limits()),
        ..Default::default()
    }))
    .map_err(|e| format!("no graphics device: {e}"))?;
    Ok((instance, adapter, device, queue))
}
