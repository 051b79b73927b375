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
    /// Unit cone along z: base radius 1 at z = 0, tip at z = 1 (the overlays' arrowheads).
    Cone,
    /// Unit bearing housing along z (flanges of radius 1, length 1).
    Bearing,
    /// The disc's even sectors (radius [`RIM_INNER`] r), in its body frame.
    DiscEven,
    /// The disc's odd sectors, in its body frame.
    DiscOdd,
    /// The disc's rim (radii [`RIM_INNER`] r to r, thicker than the sectors), in its body frame.
    DiscRim,
    /// The soft shadow on the ground: a flat unit disc facing up, drawn blended and faded
    /// towards its edge (`fs_shadow`).
    Shadow,
}

impl MeshKind {
    /// Drawn blended, after every opaque part, without writing depth.
    pub fn is_blended(self) -> bool {
        self == Self::Shadow
    }
}

/// Sectors of the disc face (alternating in two colours): 8, so that a turn by 45° swaps
/// the colours and a turn of a few degrees shows at the back of a hall.
pub const DISC_SECTORS: u32 = 8;
/// Segments of the rim per sector (96 round the disc).
const SEGMENTS_PER_SECTOR: u32 = 12;
/// Thickness of the disc's sectors, of r.
pub const DISC_THICKNESS: f32 = 0.04;
/// Inner radius of the rim (where the sectors end), of r.
pub const RIM_INNER: f32 = 0.88;
/// Thickness of the rim, of r (it stands out of both faces, as a tyre does).
pub const RIM_THICKNESS: f32 = 0.07;
/// Shadow lifted this far above the ground plate [of the scene size] (over the grid bars).
const SHADOW_LIFT: f64 = 0.008;
/// Darkness at the shadow's centre (alpha of black).
pub const SHADOW_ALPHA: f32 = 0.6;

/// Colours of the parts and overlays (linear RGB, opaque).
pub mod colors {
    /// The disc's even sectors (orange).
    pub const DISC_EVEN: [f32; 4] = [0.80, 0.33, 0.03, 1.0];
    /// The disc's odd sectors (cream).
    pub const DISC_ODD: [f32; 4] = [0.80, 0.78, 0.68, 1.0];
    /// The rim (teal).
    pub const RIM: [f32; 4] = [0.02, 0.42, 0.40, 1.0];
    /// The post and the arm (dark grey).
    pub const SUPPORT: [f32; 4] = [0.35, 0.35, 0.38, 1.0];
    /// The shaft (light steel).
    pub const SHAFT: [f32; 4] = [0.62, 0.63, 0.66, 1.0];
    /// The bearings (blue-violet housings).
    pub const BEARING: [f32; 4] = [0.16, 0.12, 0.75, 1.0];
    /// The centre of mass C (red).
    pub const CENTRE: [f32; 4] = [0.9, 0.1, 0.1, 1.0];
    /// The rim marker (yellow).
    pub const RIM_MARKER: [f32; 4] = [0.95, 0.80, 0.05, 1.0];
    /// The bearing reaction (green).
    pub const REACTION: [f32; 4] = [0.2, 0.8, 0.2, 1.0];
    /// The axes n1, n2 (near white).
    pub const AXES: [f32; 4] = [0.85, 0.85, 0.88, 1.0];
    /// ω1 = φ' n1 (magenta).
    pub const OMEGA1: [f32; 4] = [0.85, 0.05, 0.65, 1.0];
    /// ω2 n2 (yellow).
    pub const OMEGA2: [f32; 4] = [0.95, 0.75, 0.02, 1.0];
    /// The angle φ: its arc and the line from the shaft to C (cyan).
    pub const PHI: [f32; 4] = [0.02, 0.65, 0.95, 1.0];
    /// The angle φ's reference, straight down from the shaft (pale cyan).
    pub const PHI_REFERENCE: [f32; 4] = [0.40, 0.72, 0.90, 1.0];
    /// The ground plate.
    pub const GROUND: [f32; 4] = [0.05, 0.05, 0.055, 1.0];
    /// The ground's grid.
    pub const GRID: [f32; 4] = [0.3, 0.3, 0.32, 1.0];

    /// Each colour above (the dark theme's) with its light themes' counterpart: darker
    /// shades that hold 3:1 against the light background (the ground lighter).
    pub const LIGHT: [([f32; 4], [f32; 4]); 17] = [
        (DISC_EVEN, [0.45, 0.12, 0.005, 1.0]),
        (DISC_ODD, [0.05, 0.06, 0.12, 1.0]),
        (RIM, [0.0, 0.20, 0.19, 1.0]),
        (SUPPORT, [0.12, 0.12, 0.13, 1.0]),
        (SHAFT, [0.20, 0.20, 0.22, 1.0]),
        (BEARING, [0.16, 0.12, 0.75, 1.0]),
        (CENTRE, [0.60, 0.0, 0.0, 1.0]),
        (RIM_MARKER, [0.30, 0.18, 0.0, 1.0]),
        (REACTION, [0.02, 0.25, 0.02, 1.0]),
        (AXES, [0.05, 0.05, 0.06, 1.0]),
        (OMEGA1, [0.50, 0.0, 0.35, 1.0]),
        (OMEGA2, [0.30, 0.18, 0.0, 1.0]),
        (PHI, [0.0, 0.15, 0.45, 1.0]),
        (PHI_REFERENCE, [0.05, 0.20, 0.35, 1.0]),
        (GROUND, [0.62, 0.63, 0.66, 1.0]),
        (GRID, [0.38, 0.38, 0.40, 1.0]),
        // The shadow stays black.
        (
            [0.0, 0.0, 0.0, super::SHADOW_ALPHA],
            [0.0, 0.0, 0.0, super::SHADOW_ALPHA],
        ),
    ];

    /// A part's colour in `theme` (a colour not in the table, such as a trajectory's trail
    /// in the palette's colour, as it is).
    pub fn in_theme(color: [f32; 4], theme: crate::plots::Theme) -> [f32; 4] {
        if !theme.is_light() {
            return color;
        }
        LIGHT
            .iter()
            .find(|(dark, _)| *dark == color)
            .map_or(color, |&(_, light)| light)
    }
}

/// One frame's worth of plain data: what to draw and from where.
#[derive(Clone, Debug, PartialEq)]
pub struct SceneFrame {
    /// (mesh, target-from-mesh, linear RGBA colour) per draw: placed relative to the
    /// camera's target [m, world axes].
    pub draws: Vec<(MeshKind, Mat4, [f32; 4])>,
    /// Meshes built for this frame (the trail of C, the arc of φ), already relative to the
    /// camera's target [m, world axes], with their colours; drawn opaque after `draws`.
    pub tubes: Vec<(Mesh, [f32; 4])>,
    /// The camera.
    pub camera: Camera,
    /// Disc radius [m] (the disc mesh is rebuilt when it changes).
    pub disc_radius_m: f32,
    /// Background colour (sRGB-encoded, as written).
    pub clear: [f64; 4],
}

impl SceneFrame {
    /// The frame in `theme`'s colours: each part's ([`colors::in_theme`]) and the
    /// background's.
    pub fn in_theme(mut self, theme: crate::plots::Theme) -> Self {
        if !theme.is_light() {
            // The frame's own colours and background are the dark theme's.
            return self;
        }
        for (_, _, color) in &mut self.draws {
            *color = colors::in_theme(*color, theme);
        }
        for (_, color) in &mut self.tubes {
            *color = colors::in_theme(*color, theme);
        }
        let (r, g, b) = theme.colors().scene_background;
        self.clear = [
            f64::from(r) / 255.0,
            f64::from(g) / 255.0,
            f64::from(b) / 255.0,
            1.0,
        ];
        self
    }
}

/// The meshes a part is drawn with, and their colours (linear RGB): the disc as its two sets
/// of sectors and its rim, every other part as one mesh.
pub fn meshes_of(part: Part) -> &'static [(MeshKind, [f32; 4])] {
    match part {
        Part::Post | Part::Arm => &[(MeshKind::Cylinder, colors::SUPPORT)],
        Part::Shaft => &[(MeshKind::Cylinder, colors::SHAFT)],
        Part::Bearing => &[(MeshKind::Bearing, colors::BEARING)],
        Part::Disc => &[
            (MeshKind::DiscEven, colors::DISC_EVEN),
            (MeshKind::DiscOdd, colors::DISC_ODD),
            (MeshKind::DiscRim, colors::RIM),
        ],
        Part::Centre => &[(MeshKind::Sphere, colors::CENTRE)],
        Part::RimMarker => &[(MeshKind::Sphere, colors::RIM_MARKER)],
        Part::Reaction => &[(MeshKind::Arrow, colors::REACTION)],
    }
}

/// Where the disc's soft shadow lies on the ground: a flat unit disc mapped onto an ellipse
/// round the vertical projection of C, its axes those of the disc's own vertical projection
/// (r along the disc's horizontal diameter, r |n_z| across it) widened by a penumbra of 0.3 r.
/// `None` where the disc is off the ground plate (a disc far out on the shaft).
pub fn shadow_on_ground(pose: &ScenePose, disc_radius_m: f64) -> Option<DAffine3> {
    let disc = pose.parts.iter().find(|placed| placed.part == Part::Disc)?;
    let centre = disc.world_from_mesh.translation;
    let normal = disc.world_from_mesh.matrix3.z_axis.normalize_or_zero();
    let plate_radius_m = 2.5 * pose.extent_m;
    let penumbra_m = 0.3 * disc_radius_m;
    if centre.truncate().length() + disc_radius_m > plate_radius_m || normal == DVec3::ZERO {
        return None;
    }
    let across = DVec3::Z.cross(normal);
    let major = if across.length() > 1e-12 {
        across.normalize()
    } else {
        DVec3::X
    };
    let minor = DVec3::Z.cross(major);
    let lift_m = SHADOW_LIFT * pose.extent_m;
    Some(DAffine3::from_mat3_translation(
        glam::DMat3::from_cols(
            major * (disc_radius_m + penumbra_m),
            minor * (disc_radius_m * normal.z.abs() + penumbra_m),
            DVec3::Z,
        ),
        DVec3::new(centre.x, centre.y, pose.ground_z_m + lift_m),
    ))
}

/// The frame for a pose, seen by `camera`. The draws are placed relative to the camera's
/// target (in f64, before the f32 the GPU takes), so that precision follows the camera.
pub fn frame_from_pose(pose: &ScenePose, disc_radius_m: f64, camera: Camera) -> SceneFrame {
    let target_from_world = DAffine3::from_translation(-camera.target_m);
    let relative = |world_from_mesh: &DAffine3| to_gpu(&(target_from_world * *world_from_mesh));
    let mut draws: Vec<(MeshKind, Mat4, [f32; 4])> = pose
        .parts
        .iter()
        .flat_map(|placed| {
            let m = relative(&placed.world_from_mesh);
            meshes_of(placed.part)
                .iter()
                .map(move |&(kind, color)| (kind, m, color))
        })
        .collect();
    // The ground: a dark plate under the support with a grid of thin bars on it.
    let size = pose.extent_m;
    let z = pose.ground_z_m;
    let ground = DAffine3::from_translation(DVec3::new(0.0, 0.0, z - 0.004 * size))
        * DAffine3::from_scale(DVec3::new(2.5 * size, 2.5 * size, 0.004 * size));
    draws.push((MeshKind::Cylinder, relative(&ground), colors::GROUND));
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
            draws.push((MeshKind::Cylinder, relative(&m), colors::GRID));
        }
    }
    if let Some(shadow) = shadow_on_ground(pose, disc_radius_m) {
        draws.push((
            MeshKind::Shadow,
            relative(&shadow),
            [0.0, 0.0, 0.0, SHADOW_ALPHA],
        ));
    }
    SceneFrame {
        draws,
        tubes: Vec::new(),
        camera,
        disc_radius_m: disc_radius_m as f32,
        clear: [0.08, 0.08, 0.09, 1.0],
    }
}

/// The mesh drawn for each kind (`disc_radius_m` for the disc), as uploaded: the one source
/// for the renderer and for tests that check where the drawn vertices go.
pub fn mesh_of(kind: MeshKind, disc_radius_m: f32) -> Mesh {
    let r = disc_radius_m;
    let sectors = |parity| {
        mesh::disc_sectors(
            RIM_INNER * r,
            DISC_THICKNESS * r,
            DISC_SECTORS,
            parity,
            SEGMENTS_PER_SECTOR,
        )
    };
    match kind {
        MeshKind::Cylinder => mesh::cylinder(1.0, 0.0, 1.0, 48),
        MeshKind::Sphere => mesh::sphere(1.0, 16, 32),
        // Unit arrow; its cross-section is scaled by the scene size, its length by the force.
        MeshKind::Arrow => mesh::arrow(1.0, 0.02, 0.06, 0.15, 24),
        MeshKind::Cone => mesh::arrow(1.0, 0.0, 1.0, 1.0, 24),
        MeshKind::Bearing => mesh::bearing(32),
        MeshKind::DiscEven => sectors(0),
        MeshKind::DiscOdd => sectors(1),
        MeshKind::DiscRim => mesh::ring(
            RIM_INNER * r,
            r,
            -0.5 * RIM_THICKNESS * r,
            0.5 * RIM_THICKNESS * r,
            DISC_SECTORS * SEGMENTS_PER_SECTOR,
        ),
        MeshKind::Shadow => mesh::flat_disc(32),
    }
}

/// The meshes rebuilt when the disc's radius changes.
const DISC_MESHES: [MeshKind; 3] = [MeshKind::DiscEven, MeshKind::DiscOdd, MeshKind::DiscRim];

/// Interleaved position + normal of every vertex, as the vertex buffers hold them.
fn interleaved(m: &Mesh) -> Vec<[f32; 6]> {
    m.positions
        .iter()
        .zip(&m.normals)
        .map(|(p, n)| [p[0], p[1], p[2], n[0], n[1], n[2]])
        .collect()
}

struct GpuMesh {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    count: u32,
}

fn upload(device: &wgpu::Device, m: &Mesh, label: &str) -> GpuMesh {
    GpuMesh {
        vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some(label),
            contents: bytemuck::cast_slice(&interleaved(m)),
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

/// The layout of one uniform buffer of `size` bytes at binding 0 (with a dynamic offset where
/// `dynamic`), seen by both stages.
fn uniform_layout(device: &wgpu::Device, dynamic: bool, size: u64) -> wgpu::BindGroupLayout {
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
}

/// A uniform buffer of `size` bytes, written each frame.
fn uniform_buffer(device: &wgpu::Device, label: &str, size: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// The bind group of `buffer`'s first `size` bytes in `layout`.
fn uniform_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    buffer: &wgpu::Buffer,
    size: u64,
) -> wgpu::BindGroup {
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
}

/// The shadow's blending: black at its alpha over what is drawn (the target's alpha stays 1).
fn shadow_blend() -> wgpu::BlendState {
    wgpu::BlendState {
        color: wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::SrcAlpha,
            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
            operation: wgpu::BlendOperation::Add,
        },
        alpha: wgpu::BlendComponent {
            src_factor: wgpu::BlendFactor::One,
            dst_factor: wgpu::BlendFactor::OneMinusSrcAlpha,
            operation: wgpu::BlendOperation::Add,
        },
    }
}

/// The fixed meshes (unit sizes, scaled per draw), uploaded once.
fn fixed_meshes(device: &wgpu::Device) -> HashMap<MeshKind, GpuMesh> {
    let mut meshes = HashMap::new();
    for (kind, label) in [
        (MeshKind::Cylinder, "cylinder"),
        (MeshKind::Sphere, "sphere"),
        (MeshKind::Arrow, "arrow"),
        (MeshKind::Cone, "cone"),
        (MeshKind::Bearing, "bearing"),
        (MeshKind::Shadow, "shadow"),
    ] {
        meshes.insert(kind, upload(device, &mesh_of(kind, 1.0), label));
    }
    meshes
}

/// What the scene's two pipelines share: the device, the layout, the shader, the samples.
struct PipelineParts<'a> {
    device: &'a wgpu::Device,
    layout: &'a wgpu::PipelineLayout,
    shader: &'a wgpu::ShaderModule,
    samples: u32,
}

impl PipelineParts<'_> {
    /// A pipeline of the shader's `vs` and `fs`. Opaque parts (`blend` none) write depth; the
    /// shadow is blended over them and tested against depth without writing it.
    fn pipeline(
        &self,
        label: &str,
        vs: &str,
        fs: &str,
        blend: Option<wgpu::BlendState>,
    ) -> wgpu::RenderPipeline {
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(label),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: self.shader,
                    entry_point: Some(vs),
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
                    depth_write_enabled: Some(blend.is_none()),
                    depth_compare: Some(if blend.is_none() {
                        wgpu::CompareFunction::Less
                    } else {
                        wgpu::CompareFunction::LessEqual
                    }),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: self.samples,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: self.shader,
                    entry_point: Some(fs),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: COLOR_FORMAT,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }
}

/// Vertex and index buffers for the meshes built each frame, with their capacities [bytes].
struct TubeBuffers {
    vertices: wgpu::Buffer,
    indices: wgpu::Buffer,
    vertex_bytes: u64,
    index_bytes: u64,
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
    /// The blended pipeline of the shadow.
    shadow_pipeline: wgpu::RenderPipeline,
    /// The frame's tubes, concatenated (grown as needed, rewritten each frame).
    tubes: Option<TubeBuffers>,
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
        let globals_size = std::mem::size_of::<GlobalsUniform>() as u64;
        let globals_layout = uniform_layout(device, false, globals_size);
        let draws_layout = uniform_layout(device, true, 144);
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&globals_layout), Some(&draws_layout)],
            immediate_size: 0,
        });
        let parts = PipelineParts {
            device,
            layout: &layout,
            shader: &shader,
            samples,
        };
        let shadow_pipeline = parts.pipeline(
            "scene shadow",
            "vs_shadow",
            "fs_shadow",
            Some(shadow_blend()),
        );
        let pipeline = parts.pipeline("scene", "vs_main", "fs_main", None);
        let globals = uniform_buffer(device, "scene globals", globals_size);
        let draws = uniform_buffer(device, "scene draws", DRAW_STRIDE * MAX_DRAWS as u64);
        let globals_group = uniform_group(device, &globals_layout, &globals, globals_size);
        let draws_group = uniform_group(device, &draws_layout, &draws, 144);
        Self {
            pipeline,
            shadow_pipeline,
            tubes: None,
            globals,
            globals_group,
            draws,
            draws_group,
            meshes: fixed_meshes(device),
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
            for kind in DISC_MESHES {
                self.meshes
                    .insert(kind, upload(device, &mesh_of(kind, r), "disc"));
            }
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
        // Uniform slots: the draws, then the tubes (identity model), MAX_DRAWS in all.
        let draws: Vec<_> = frame.draws.iter().take(MAX_DRAWS).collect();
        let tubes: Vec<_> = frame
            .tubes
            .iter()
            .filter(|(m, _)| !m.indices.is_empty())
            .take(MAX_DRAWS - draws.len())
            .collect();
        let slots = draws
            .iter()
            .map(|(_, model, color)| (*model, *color))
            .chain(tubes.iter().map(|(_, color)| (Mat4::IDENTITY, *color)));
        self.write_draw_uniforms(queue, slots, draws.len() + tubes.len());
        let tube_meshes: Vec<&Mesh> = tubes.iter().map(|(m, _)| m).collect();
        let tube_ranges = self.upload_tubes(device, queue, &tube_meshes);
        let Some(target) = &self.target else {
            return;
        };
        let mut pass = begin_pass(encoder, target, frame.clear);
        pass.set_bind_group(0, &self.globals_group, &[]);
        // Opaque draws, then the tubes, then the blended draws over them.
        let draw = |pass: &mut wgpu::RenderPass<'_>, i: usize, kind: &MeshKind| {
            let Some(m) = self.meshes.get(kind) else {
                return;
            };
            pass.set_bind_group(1, &self.draws_group, &[(i as u64 * DRAW_STRIDE) as u32]);
            pass.set_vertex_buffer(0, m.vertices.slice(..));
            pass.set_index_buffer(m.indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..m.count, 0, 0..1);
        };
        pass.set_pipeline(&self.pipeline);
        for (i, (kind, _, _)) in draws.iter().enumerate() {
            if !kind.is_blended() {
                draw(&mut pass, i, kind);
            }
        }
        if let Some(t) = self.tubes.as_ref().filter(|_| !tube_ranges.is_empty()) {
            pass.set_vertex_buffer(0, t.vertices.slice(..));
            pass.set_index_buffer(t.indices.slice(..), wgpu::IndexFormat::Uint32);
            for (k, range) in tube_ranges.into_iter().enumerate() {
                let slot = (draws.len() + k) as u64 * DRAW_STRIDE;
                pass.set_bind_group(1, &self.draws_group, &[slot as u32]);
                pass.draw_indexed(range, 0, 0..1);
            }
        }
        if draws.iter().any(|(kind, _, _)| kind.is_blended()) {
            pass.set_pipeline(&self.shadow_pipeline);
            for (i, (kind, _, _)) in draws.iter().enumerate() {
                if kind.is_blended() {
                    draw(&mut pass, i, kind);
                }
            }
        }
    }

    /// Writes each draw's uniforms (its model and normal matrices and colour) into its slot
    /// of the draws' buffer: `count` slots from `slots`.
    fn write_draw_uniforms(
        &self,
        queue: &wgpu::Queue,
        slots: impl Iterator<Item = (Mat4, [f32; 4])>,
        count: usize,
    ) {
        let mut bytes = vec![0u8; DRAW_STRIDE as usize * count];
        for (i, (model, color)) in slots.enumerate() {
            let normal = model.inverse().transpose();
            let u = DrawUniform {
                model: model.to_cols_array_2d(),
                normal_matrix: normal.to_cols_array_2d(),
                color,
                _padding: [0.0; 28],
            };
            let at = i * DRAW_STRIDE as usize;
            bytes[at..at + std::mem::size_of::<DrawUniform>()]
                .copy_from_slice(bytemuck::bytes_of(&u));
        }
        if !bytes.is_empty() {
            queue.write_buffer(&self.draws, 0, &bytes);
        }
    }

    /// Uploads the tubes' vertices and indices (each tube's indices offset to its vertices)
    /// into buffers that grow as needed; returns each tube's index range.
    fn upload_tubes(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        tubes: &[&Mesh],
    ) -> Vec<std::ops::Range<u32>> {
        // The tubes' vertices and indices, each tube's indices offset to its vertices.
        let mut tube_vertices: Vec<[f32; 6]> = Vec::new();
        let mut tube_indices: Vec<u32> = Vec::new();
        let mut tube_ranges = Vec::with_capacity(tubes.len());
        for m in tubes {
            let base = tube_vertices.len() as u32;
            let first = tube_indices.len() as u32;
            tube_vertices.extend(interleaved(m));
            tube_indices.extend(m.indices.iter().map(|i| i + base));
            tube_ranges.push(first..tube_indices.len() as u32);
        }
        if !tube_indices.is_empty() {
            let vertex_bytes: &[u8] = bytemuck::cast_slice(&tube_vertices);
            let index_bytes: &[u8] = bytemuck::cast_slice(&tube_indices);
            let fits = self.tubes.as_ref().is_some_and(|t| {
                t.vertex_bytes >= vertex_bytes.len() as u64
                    && t.index_bytes >= index_bytes.len() as u64
            });
            if !fits {
                let buffer = |size: u64, usage, label| {
                    device.create_buffer(&wgpu::BufferDescriptor {
                        label: Some(label),
                        size,
                        usage: usage | wgpu::BufferUsages::COPY_DST,
                        mapped_at_creation: false,
                    })
                };
                // Room to grow: powers of two, at least 64 KiB.
                let vertex_capacity = (vertex_bytes.len() as u64).next_power_of_two().max(1 << 16);
                let index_capacity = (index_bytes.len() as u64).next_power_of_two().max(1 << 16);
                self.tubes = Some(TubeBuffers {
                    vertices: buffer(vertex_capacity, wgpu::BufferUsages::VERTEX, "scene tubes"),
                    indices: buffer(index_capacity, wgpu::BufferUsages::INDEX, "scene tubes"),
                    vertex_bytes: vertex_capacity,
                    index_bytes: index_capacity,
                });
            }
            if let Some(t) = &self.tubes {
                queue.write_buffer(&t.vertices, 0, vertex_bytes);
                queue.write_buffer(&t.indices, 0, index_bytes);
            }
        }
        tube_ranges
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

/// Copies a 4-byte-per-pixel texture to tightly packed rows (top row first), blocking
/// (headless use; a web device cannot wait: there [`Readback::poll`] over frames).
pub fn read_texture(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    texture: &wgpu::Texture,
    w: u32,
    h: u32,
) -> Option<Vec<u8>> {
    Readback::start(device, queue, texture, [w, h])
        .wait(device)
        .ok()
}

/// A picture on its way back from the GPU without blocking a frame (on the web the device
/// cannot be waited for): started by [`Readback::start`], polled by [`Readback::poll`].
pub struct Readback {
    buffer: wgpu::Buffer,
    done: std::sync::mpsc::Receiver<Result<(), wgpu::BufferAsyncError>>,
    padded_row_bytes: u32,
    size_px: [u32; 2],
}

impl Readback {
    /// Copies `texture` (`size_px`, [`FORMAT`]) into a buffer and asks for it to be mapped.
    pub fn start(
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        texture: &wgpu::Texture,
        size_px: [u32; 2],
    ) -> Self {
        let [w, h] = size_px;
        let padded = (4 * w).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("picture readback"),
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
        let (tx, done) = std::sync::mpsc::channel();
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            let _ = tx.send(r);
        });
        Self {
            buffer,
            done,
            padded_row_bytes: padded,
            size_px,
        }
    }

    /// The picture's RGBA rows once the GPU has them (`None`: not yet; poll again next
    /// frame), or why they cannot be read.
    pub fn poll(&self, device: &wgpu::Device) -> Option<Result<Vec<u8>, String>> {
        // Not waiting: on the web this only lets finished work report.
        let _ = device.poll(wgpu::PollType::Poll);
        match self.done.try_recv() {
            Err(std::sync::mpsc::TryRecvError::Empty) => None,
            Err(std::sync::mpsc::TryRecvError::Disconnected) => {
                Some(Err("the graphics device dropped the picture".to_owned()))
            }
            Ok(Err(e)) => Some(Err(format!("cannot read the picture back ({e})"))),
            Ok(Ok(())) => Some(self.rows()),
        }
    }

    /// The picture's RGBA rows, waiting for the GPU (natively; a web device cannot wait).
    pub fn wait(&self, device: &wgpu::Device) -> Result<Vec<u8>, String> {
        device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| format!("cannot read the picture back ({e})"))?;
        self.poll(device)
            .unwrap_or_else(|| Err("the graphics device did not finish the picture".to_owned()))
    }

    fn rows(&self) -> Result<Vec<u8>, String> {
        let [w, h] = self.size_px;
        let slice = self.buffer.slice(..);
        let data = slice
            .get_mapped_range()
            .map_err(|e| format!("cannot read the picture back ({e})"))?;
        let row_bytes = (4 * w) as usize;
        let mut out = Vec::with_capacity(row_bytes * h as usize);
        for row in data.chunks(self.padded_row_bytes as usize).take(h as usize) {
            out.extend_from_slice(&row[..row_bytes]);
        }
        drop(data);
        self.buffer.unmap();
        Ok(out)
    }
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

/// The scene's render pass into `target`, cleared to `clear` (multisampled and resolved
/// where the target has a multisampled view).
fn begin_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    target: &'e Target,
    clear: [f64; 4],
) -> wgpu::RenderPass<'e> {
    let [r, g, b, a] = clear;
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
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
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Preset, State};
    use crate::scene::placement::scene_pose;

    #[test]
    fn the_shadow_lies_on_the_ground_under_c_as_wide_as_the_disc_seen_from_above() {
        let p = Preset::TiltedEight.params();
        let r = p.r_m();
        for (phi, phi2) in [(0.0, 0.0), (0.9, 0.4), (-2.5, 3.0)] {
            let pose = scene_pose(&p, State::new(phi, 0.0), phi2);
            let shadow = shadow_on_ground(&pose, r).unwrap();
            let centre = shadow.transform_point3(DVec3::ZERO);
            assert!((centre.truncate() - pose.centre_world.truncate()).length() < 1e-12);
            assert!((centre.z - pose.ground_z_m - SHADOW_LIFT * pose.extent_m).abs() < 1e-12);
            // Its axes: horizontal, r + penumbra along the disc's level diameter and
            // r |n_z| + penumbra across it.
            let disc = pose.parts.iter().find(|x| x.part == Part::Disc).unwrap();
            let n = disc.world_from_mesh.matrix3.z_axis.normalize();
            let major = shadow.transform_vector3(DVec3::X);
            let minor = shadow.transform_vector3(DVec3::Y);
            assert!(major.z == 0.0 && minor.z == 0.0);
            assert!((major.length() - 1.3 * r).abs() < 1e-12);
            assert!((minor.length() - (r * n.z.abs() + 0.3 * r)).abs() < 1e-12);
            assert!(
                major.dot(n).abs() < 1e-12,
                "along the disc's horizontal diameter"
            );
            // Every rim point of the disc, dropped to the ground, is inside the ellipse.
            let to_unit = shadow.inverse();
            for k in 0..64 {
                let a = std::f64::consts::TAU * f64::from(k) / 64.0;
                let rim = disc.world_from_mesh.transform_point3(DVec3::new(
                    r * a.cos(),
                    r * a.sin(),
                    0.0,
                ));
                let dropped = DVec3::new(rim.x, rim.y, centre.z);
                assert!(to_unit.transform_point3(dropped).length() < 1.0);
            }
        }
        // A disc 1000 m out on the shaft is off the ground plate: no shadow.
        let far = p.with(crate::physics::ParamField::X0, 1000.0).unwrap();
        let pose = scene_pose(&far, State::new(0.0, 0.0), 0.0);
        assert!(shadow_on_ground(&pose, r).is_none());
    }

    #[test]
    fn the_disc_is_drawn_as_sectors_and_a_rim_and_the_shadow_last() {
        let p = Preset::FigureEight.params();
        let pose = scene_pose(&p, State::new(0.3, 0.0), 0.0);
        let frame = frame_from_pose(
            &pose,
            p.r_m(),
            crate::scene::camera::Camera::for_scene(&p, &pose),
        );
        let kinds: Vec<MeshKind> = frame.draws.iter().map(|(k, _, _)| *k).collect();
        for kind in DISC_MESHES {
            assert_eq!(kinds.iter().filter(|&&k| k == kind).count(), 1, "{kind:?}");
        }
        assert_eq!(kinds.iter().filter(|&&k| k == MeshKind::Bearing).count(), 2);
        assert_eq!(kinds.last(), Some(&MeshKind::Shadow));
        assert!(
            kinds.len() <= MAX_DRAWS / 2,
            "room for the overlays: {}",
            kinds.len()
        );
    }
}
