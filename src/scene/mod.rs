//! The 3D scene of the disc on its rotating support. This layer reads the physics geometry
//! (`world_from_disc`) and knows nothing of panels. So far: the CPU side — meshes and the
//! placement of every part; the wgpu renderer comes next.

pub mod mesh;
pub mod placement;
