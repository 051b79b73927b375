//! Shared test helpers: the one place that decides snapshot tolerances.

#![allow(dead_code)] // each test binary uses a part of it

pub mod cli;
pub mod keys;
pub mod orbits;
pub mod params;

use eframe::egui;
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

/// A mouse drag from `from` to `to`: press, `steps` moves along the straight line (a frame
/// each), release, and two frames for the app to take the drop.
pub fn drag<S>(
    h: &mut egui_kittest::Harness<'_, S>,
    from: egui::Pos2,
    to: egui::Pos2,
    steps: usize,
) {
    h.drag_at(from);
    h.run_steps(1);
    for k in 1..=steps {
        h.hover_at(from + (to - from) * (k as f32 / steps as f32));
        h.run_steps(1);
    }
    h.drop_at(to);
    h.run_steps(2);
}

/// A click of `button` at `pos`: the pointer moves there (a frame), the button goes down and
/// up, and three frames let the app take it.
pub fn click<S>(
    h: &mut egui_kittest::Harness<'_, S>,
    pos: egui::Pos2,
    button: egui::PointerButton,
) {
    h.hover_at(pos);
    h.run_steps(1);
    for pressed in [true, false] {
        h.event(egui::Event::PointerButton {
            pos,
            button,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
    }
    h.run_steps(3);
}
