//! The keyboard in whole-app tests: Tab until a view has the focus.

use eframe::egui;
use egui_kittest::Harness;
use gyrorotor::app::GyrorotorApp;
use gyrorotor::ui::keyboard::focused_view;
use gyrorotor::ui::layout::ViewKind;

/// Most Tab presses a test makes before it gives up (more than the window's controls).
pub const MAX_TABS: usize = 400;

/// Presses Tab, a frame each, until `view` has the keyboard focus; returns how many presses
/// it took. Two more frames follow, after which the plot keeps the arrow keys.
pub fn tab_to(h: &mut Harness<'_, GyrorotorApp>, view: ViewKind) -> usize {
    for n in 1..=MAX_TABS {
        h.key_press(egui::Key::Tab);
        h.run_steps(1);
        if focused_view(&h.ctx) == Some(view) {
            h.run_steps(2);
            return n;
        }
    }
    panic!("Tab did not reach {view:?} in {MAX_TABS} presses");
}

/// Presses `key` (with `modifiers`) and runs two frames.
pub fn press(h: &mut Harness<'_, GyrorotorApp>, modifiers: egui::Modifiers, key: egui::Key) {
    h.key_press_modifiers(modifiers, key);
    h.run_steps(2);
}
