//! gyrorotor: the nonlinear dynamics of a heavy gyrorotor, made visible.
//!
//! Layers, lowest first: [`physics`] (pure maths) → [`app`] (eframe) → front ends
//! (`cli` natively).
//! See `README.md` and `../shared/ARCHITECTURE.md`.

pub mod app;
#[cfg(not(target_arch = "wasm32"))]
pub mod atomic_file;
pub mod figure;
pub mod frame_timing;
pub mod physics;
pub mod plots;
pub mod scene;
pub mod sim;
pub mod ui;

#[cfg(target_arch = "wasm32")]
pub mod web;

#[cfg(not(target_arch = "wasm32"))]
pub mod cli;
