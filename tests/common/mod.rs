//! Shared test helpers: the one place that decides snapshot tolerances.

#![allow(dead_code)] // each test binary uses a part of it

pub mod cli;
pub mod orbits;
pub mod params;

use egui_kittest::SnapshotOptions;

/// Snapshot tolerance for every snapshot test, decided here only.
///
/// References are rendered on the software Vulkan adapter (lavapipe) that CI uses, and
/// repeated renders there are byte-identical; the tolerance only absorbs what differs between
/// Mesa builds (anti-aliased edges of glyphs and lines, ~1 colour unit): a per-pixel
/// threshold of 0.6 (kittest's perceptual default) and at most 0.1 % of the pixels beyond it.
/// Anything larger — a panel moved, a curve changed — fails.
pub fn snapshot_options(width_px: u32, height_px: u32) -> SnapshotOptions {
    let pixels = (width_px as usize) * (height_px as usize);
    SnapshotOptions::new()
        .threshold(0.6)
        .max_failed_pixels(pixels / 1000)
}
