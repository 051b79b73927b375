//! gyrorotor: the nonlinear dynamics of a heavy gyrorotor, made visible.
//!
//! Layers, lowest first; each knows only those below it (`tests/layering.rs` checks it):
//! [`physics`] (pure maths: parameters, coefficients, integrators, equilibria, orbits,
//! geometry) → [`sim`] (the live experiment: trajectories, clock, intents, background jobs)
//! → [`scene`] (the 3D view's wgpu renderer) → [`ui`] (the panels and views, egui) →
//! [`app`] (eframe: settings, links, scripts, lectures, exports). [`figure`] draws the
//! plots without a window (SVG, CSV) for the command line and the app's exports. Front
//! ends: `cli` natively (`src/main.rs`), `web` in the browser (wasm). See `README.md`.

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
