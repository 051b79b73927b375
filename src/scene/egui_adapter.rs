//! The thin adapter between the scene renderer and egui: GPU objects live in egui-wgpu's
//! callback resources; each frame a small callback carrying plain data renders the scene into
//! its own target in `prepare` and composites it in `paint`.

use eframe::egui_wgpu::{self, CallbackResources, CallbackTrait, ScreenDescriptor};
use eframe::wgpu;

use super::renderer::{SAMPLES, SceneFrame, SceneRenderer};

/// Samples per pixel of the app's 3D view on this adapter: 4× MSAA, except in a browser
/// whose WebGL or WebGPU is drawn by the CPU (SwiftShader, a school laptop without a usable
/// GPU): there 1, smoothed by FXAA when composited. On SwiftShader 4× multisampling took a
/// fifth to a third of the whole page's frame, FXAA's nine texture reads per pixel of the view
/// a small part of that (README, "Web build"). Natively (lavapipe included: the snapshots)
/// always 4×.
pub fn app_samples(adapter: &wgpu::AdapterInfo) -> u32 {
    if cfg!(target_arch = "wasm32") && adapter.device_type == wgpu::DeviceType::Cpu {
        1
    } else {
        SAMPLES
    }
}

/// Everything on the GPU for the scene in the app (stored in the callback resources).
pub struct SceneResources {
    renderer: SceneRenderer,
    /// Copies the scene's (multisampled and resolved) colour target.
    composite: wgpu::RenderPipeline,
    /// Copies it with FXAA: for a target drawn without multisampling.
    composite_fxaa: wgpu::RenderPipeline,
    composite_layout: wgpu::BindGroupLayout,
    sampler: wgpu::Sampler,
    composite_group: Option<(u64, wgpu::BindGroup)>,
    /// Flat fills without blending ([`FillCallback`]).
    fill: FillPipeline,
}

/// A pipeline that fills a callback's rectangle with one colour, and its uniform.
struct FillPipeline {
    pipeline: wgpu::RenderPipeline,
    color: wgpu::Buffer,
    group: wgpu::BindGroup,
}

impl FillPipeline {
    fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("fill.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../assets/fill.wgsl").into()),
        });
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("fill"),
            entries: &[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Buffer {
                    ty: wgpu::BufferBindingType::Uniform,
                    has_dynamic_offset: false,
                    min_binding_size: wgpu::BufferSize::new(16),
                },
                count: None,
            }],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("fill"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("fill"),
            layout: Some(&pipeline_layout),
            vertex: wgpu::VertexState {
                module: &shader,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: Default::default(),
            depth_stencil: None,
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &shader,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(target_format.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        let color = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("fill colour"),
            size: 16,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("fill"),
            layout: &layout,
            entries: &[wgpu::BindGroupEntry {
                binding: 0,
                resource: color.as_entire_binding(),
            }],
        });
        Self {
            pipeline,
            color,
            group,
        }
    }
}

/// Fills its rectangle with an opaque colour by a draw without blending: on a software
/// rasterizer (SwiftShader) several times cheaper per pixel than egui's blended, textured
/// rectangles (`ui::plot_background`). One colour per frame: every fill callback of a frame
/// shares the uniform, so all must carry the same colour.
pub struct FillCallback {
    /// The colour (opaque, gamma-encoded as egui's target is) [0, 1].
    pub color: [f32; 4],
}

impl CallbackTrait for FillCallback {
    fn prepare(
        &self,
        _device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &ScreenDescriptor,
        _egui_encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(res) = resources.get::<SceneResources>() {
            queue.write_buffer(&res.fill.color, 0, bytemuck::cast_slice(&self.color));
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: eframe::egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(res) = resources.get::<SceneResources>() else {
            return;
        };
        render_pass.set_pipeline(&res.fill.pipeline);
        render_pass.set_bind_group(0, &res.fill.group, &[]);
        render_pass.draw(0..3, 0..1);
    }
}

impl SceneResources {
    /// Creates the renderer (`samples` per pixel: 1 or 4) and the composite pipelines for
    /// egui's target format.
    pub fn new(device: &wgpu::Device, target_format: wgpu::TextureFormat, samples: u32) -> Self {
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("composite.wgsl"),
            source: wgpu::ShaderSource::Wgsl(include_str!("../../assets/composite.wgsl").into()),
        });
        let composite_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("scene composite"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: true },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::FRAGMENT,
                    ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Filtering),
                    count: None,
                },
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene composite"),
            bind_group_layouts: &[Some(&composite_layout)],
            immediate_size: 0,
        });
        let pipeline = |entry_point: &str| {
            device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some("scene composite"),
                layout: Some(&layout),
                vertex: wgpu::VertexState {
                    module: &shader,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers: &[],
                },
                primitive: Default::default(),
                depth_stencil: None,
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module: &shader,
                    entry_point: Some(entry_point),
                    compilation_options: Default::default(),
                    targets: &[Some(target_format.into())],
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let composite = pipeline("fs_main");
        let composite_fxaa = pipeline("fs_fxaa");
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("scene composite"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            ..Default::default()
        });
        Self {
            renderer: SceneRenderer::with_samples(device, samples),
            composite,
            composite_fxaa,
            composite_layout,
            sampler,
            composite_group: None,
            fill: FillPipeline::new(device, target_format),
        }
    }
}

/// Installs the scene's GPU objects into eframe's wgpu renderer (once, at start-up), with
/// [`app_samples`] per pixel.
pub fn install(render_state: &egui_wgpu::RenderState) {
    let resources = SceneResources::new(
        &render_state.device,
        render_state.target_format,
        app_samples(&render_state.adapter.get_info()),
    );
    render_state
        .renderer
        .write()
        .callback_resources
        .insert(resources);
}

/// One frame of the scene: plain data only.
pub struct SceneCallback {
    /// What to draw.
    pub frame: SceneFrame,
    /// Size of the target in physical pixels.
    pub size_px: [u32; 2],
}

impl CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen_descriptor: &ScreenDescriptor,
        egui_encoder: &mut wgpu::CommandEncoder,
        resources: &mut CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        let Some(res) = resources.get_mut::<SceneResources>() else {
            return Vec::new();
        };
        res.renderer
            .render(device, queue, egui_encoder, &self.frame, self.size_px);
        let generation = res.renderer.target_generation();
        if res.composite_group.as_ref().map(|(g, _)| *g) != Some(generation)
            && let Some(view) = res.renderer.color_view()
        {
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("scene composite"),
                layout: &res.composite_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: wgpu::BindingResource::TextureView(view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: wgpu::BindingResource::Sampler(&res.sampler),
                    },
                ],
            });
            res.composite_group = Some((generation, group));
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: eframe::egui::PaintCallbackInfo,
        render_pass: &mut wgpu::RenderPass<'static>,
        resources: &CallbackResources,
    ) {
        let Some(res) = resources.get::<SceneResources>() else {
            return;
        };
        let Some((_, group)) = &res.composite_group else {
            return;
        };
        let fxaa = res.renderer.samples() == 1;
        render_pass.set_pipeline(if fxaa {
            &res.composite_fxaa
        } else {
            &res.composite
        });
        render_pass.set_bind_group(0, group, &[]);
        render_pass.draw(0..3, 0..1);
    }
}
