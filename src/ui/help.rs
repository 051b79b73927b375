//! The help overlay (F1 or ?): keyboard shortcuts and mouse actions.

use eframe::egui;

/// Keyboard shortcuts, as listed in the overlay.
pub const SHORTCUTS: [(&str, &str); 13] = [
    ("Space", "play / pause"),
    (".", "single step (10 ms) while paused"),
    ("R", "reset every trajectory to its start"),
    ("C", "clear all trajectories"),
    ("Delete", "remove the selected trajectory"),
    ("[ / ]", "slower / faster playback (×1/8 … ×8)"),
    ("U", "toggle unwrapped φ"),
    ("D", "toggle the direction field"),
    (
        "P",
        "presentation mode (large text, thick lines, high contrast)",
    ),
    (
        "Ctrl + / Ctrl − / Ctrl 0",
        "zoom the whole UI in / out / reset",
    ),
    ("F1 or ?", "this help"),
    ("Escape", "close this help"),
    ("1 … 6", "presets, in the order of the preset buttons"),
];

/// The overlay window.
pub fn help_ui(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new("Help")
        .open(open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                for (key, what) in SHORTCUTS {
                    ui.strong(key);
                    ui.label(what);
                    ui.end_row();
                }
            });
            ui.separator();
            ui.label("Phase plane: click starts a trajectory there; drag a square (a start) to move it; right-click removes the nearest trajectory; scroll zooms, double-click fits.");
            ui.label("Potential: click releases a new trajectory from rest at that φ.");
            ui.label("Parameters: drag a slider, or type a value and press Enter.");
            ui.label("Touch: tap starts a trajectory, long-press removes one, a finger drags sliders and turns the 3D view, two fingers zoom.");
            ui.label("In the browser the address carries the whole state (parameters, trajectories, view): share it, or use \"copy link\".");
        });
}
