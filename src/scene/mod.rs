//! The 3D scene of the disc on its rotating support. This layer reads the physics geometry
//! (`world_from_disc`) and knows nothing of panels: meshes, the parts' drawn sizes and their
//! placement, the default camera (CPU, tested), the optional overlays (trail of C, axes, the
//! angle φ, the angular velocities), the wgpu renderer with its own colour + depth target,
//! GPU errors as values, and the egui paint-callback adapter.

pub mod camera;
pub mod dimensions;
pub mod egui_adapter;
pub mod gpu_errors;
pub mod mesh;
pub mod overlays;
pub mod placement;
pub mod renderer;
