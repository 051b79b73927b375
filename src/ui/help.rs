//! The keymap (every key of the app and what it does, one table for the shortcuts and the
//! help) and the help overlay (F1 or ?): the keys and the mouse actions.

use eframe::egui;

/// What a key does: the app carries it out ([`crate::app`]'s `shortcuts`), the overlay lists
/// it, both from [`KEYMAP`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    /// Play or pause.
    PlayPause,
    /// One step of 10 ms while paused.
    Step,
    /// Every trajectory back to its start.
    Reset,
    /// Remove every trajectory.
    Clear,
    /// Remove the selected trajectory.
    RemoveSelected,
    /// Slower playback.
    Slower,
    /// Faster playback.
    Faster,
    /// Toggle the unwrapped φ.
    ToggleUnwrapped,
    /// Toggle the direction field.
    ToggleDirectionField,
    /// Toggle presentation mode.
    TogglePresentation,
    /// The next bookmark of the lecture.
    NextBookmark,
    /// The previous bookmark of the lecture.
    PreviousBookmark,
    /// Blank the views in the theme's background (black in a dark theme), or bring them
    /// back.
    Blank,
    /// Blank the views white, or bring them back.
    BlankWhite,
    /// Open or close the help.
    ToggleHelp,
    /// Close the help.
    CloseHelp,
    /// The preset of this index (in the order of the preset buttons).
    Preset(usize),
    /// Done by egui itself (listed for the user).
    Egui,
}

/// One line of the keymap: the keys, as the help writes them, and what they do.
#[derive(Clone, Copy, Debug)]
pub struct Binding {
    /// The keys that do it (without modifiers; empty for egui's own).
    pub keys: &'static [egui::Key],
    /// The keys as the help writes them.
    pub label: &'static str,
    /// What they do, for the help.
    pub what: &'static str,
    /// What the app does.
    pub action: Action,
}

const fn bind(
    keys: &'static [egui::Key],
    label: &'static str,
    what: &'static str,
    action: Action,
) -> Binding {
    Binding {
        keys,
        label,
        what,
        action,
    }
}

use egui::Key;

/// Every key of the app, in the order the help lists them: the one table the shortcuts and
/// the help overlay are made from.
pub const KEYMAP: [Binding; 23] = [
    bind(&[Key::Space], "Space", "play / pause", Action::PlayPause),
    bind(
        &[Key::S],
        "S",
        "single step (10 ms) while paused",
        Action::Step,
    ),
    bind(
        &[Key::R],
        "R",
        "reset every trajectory to its start",
        Action::Reset,
    ),
    bind(&[Key::C], "C", "clear all trajectories", Action::Clear),
    bind(
        &[Key::Delete],
        "Delete",
        "remove the selected trajectory",
        Action::RemoveSelected,
    ),
    bind(
        &[Key::OpenBracket],
        "[",
        "slower playback (down to ×1/8)",
        Action::Slower,
    ),
    bind(
        &[Key::CloseBracket],
        "]",
        "faster playback (up to ×8)",
        Action::Faster,
    ),
    bind(
        &[Key::U],
        "U",
        "toggle unwrapped φ",
        Action::ToggleUnwrapped,
    ),
    bind(
        &[Key::D],
        "D",
        "toggle the direction field",
        Action::ToggleDirectionField,
    ),
    bind(
        &[Key::P],
        "P",
        "presentation mode (large text, thick lines, high contrast)",
        Action::TogglePresentation,
    ),
    bind(
        &[Key::PageDown, Key::ArrowRight, Key::ArrowDown],
        "PageDown, Right or Down arrow",
        "next bookmark of the lecture (a presenter's clicker sends these; the arrows while nothing has keyboard focus)",
        Action::NextBookmark,
    ),
    bind(
        &[Key::PageUp, Key::ArrowLeft, Key::ArrowUp],
        "PageUp, Left or Up arrow",
        "previous bookmark of the lecture (the arrows as for the next)",
        Action::PreviousBookmark,
    ),
    bind(
        &[Key::B, Key::Period],
        "B or .",
        "blank the views (black in a dark theme, white in a light one) or bring them back",
        Action::Blank,
    ),
    bind(
        &[Key::W, Key::Comma],
        "W or ,",
        "blank the views white or bring them back",
        Action::BlankWhite,
    ),
    bind(
        &[Key::F1, Key::Questionmark],
        "F1 or ?",
        "this help",
        Action::ToggleHelp,
    ),
    bind(
        &[Key::Escape],
        "Escape",
        "close this help",
        Action::CloseHelp,
    ),
    bind(&[Key::Num1], "1", "preset", Action::Preset(0)),
    bind(&[Key::Num2], "2", "preset", Action::Preset(1)),
    bind(&[Key::Num3], "3", "preset", Action::Preset(2)),
    bind(&[Key::Num4], "4", "preset", Action::Preset(3)),
    bind(&[Key::Num5], "5", "preset", Action::Preset(4)),
    bind(&[Key::Num6], "6", "preset", Action::Preset(5)),
    bind(
        &[],
        "Ctrl + / Ctrl − / Ctrl 0",
        "zoom the whole UI in / out / reset",
        Action::Egui,
    ),
];

/// What the help says a binding does (a preset's key names the preset).
pub fn binding_text(b: &Binding) -> String {
    match b.action {
        Action::Preset(i) => match crate::physics::Preset::ALL.get(i) {
            Some(p) => format!("{} {}", b.what, p.name()),
            None => b.what.to_owned(),
        },
        _ => b.what.to_owned(),
    }
}

/// The binding of `action` in the keymap (every action but egui's own has one).
fn binding(action: Action) -> Option<&'static Binding> {
    KEYMAP.iter().find(|b| b.action == action)
}

/// The keys of `action` as the help writes them (`"Space"`, `"F1 or ?"`), for the hover texts
/// of the buttons that do the same.
pub fn key_label(action: Action) -> &'static str {
    binding(action).map_or("", |b| b.label)
}

/// The name of the first key of `action` (`"PageDown"`), for hover texts with room for one.
pub fn key_name(action: Action) -> &'static str {
    binding(action)
        .and_then(|b| b.keys.first())
        .map_or("", |k| k.name())
}

/// The keys of a presenter's clicker (next, previous, blank): they act while a view or a
/// control has keyboard focus too (not while a text field has it). Every other key of the
/// keymap acts only while nothing has keyboard focus (`ctx.memory(|m| m.focused())` is
/// `None`; Escape clears it): the arrows are then the focused widget's (a view's cursor,
/// egui's moves of the focus).
pub const CLICKER_KEYS: [Key; 4] = [Key::PageDown, Key::PageUp, Key::B, Key::Period];

/// The actions of the keys pressed this frame, in the keymap's order: every key while
/// nothing has keyboard focus, only [`CLICKER_KEYS`] while a view or control has it, none
/// while a text field has it.
pub fn pressed_actions(ctx: &egui::Context) -> Vec<Action> {
    let focused = ctx.memory(|m| m.focused()).is_some();
    let typing = ctx.text_edit_focused();
    let acts = |k: Key| !focused || (!typing && CLICKER_KEYS.contains(&k));
    ctx.input(|i| {
        KEYMAP
            .iter()
            .filter(|b| b.keys.iter().any(|&k| i.key_pressed(k) && acts(k)))
            .map(|b| b.action)
            .collect()
    })
}

/// The overlay window.
pub fn help_ui(ctx: &egui::Context, open: &mut bool) {
    egui::Window::new("Help")
        .open(open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            egui::Grid::new("shortcuts").striped(true).show(ui, |ui| {
                for b in KEYMAP {
                    ui.strong(b.label);
                    ui.label(binding_text(&b));
                    ui.end_row();
                }
            });
            ui.separator();
            ui.label("Phase plane: click starts a trajectory there; drag a square (a start) to move it; right-click removes the nearest trajectory; scroll zooms, double-click fits.");
            ui.label("Lecture: PageDown/PageUp step and B or . blanks whatever has keyboard focus (a text field aside); the arrow keys only while no view or control has keyboard focus, as every other key (Tab gives focus, Escape takes it away).");
            ui.label("Potential: click releases a new trajectory from rest at that φ.");
            ui.label("Parameters: drag a slider, or type a value and press Enter.");
            ui.label("Touch: tap starts a trajectory, long-press removes one, a finger drags sliders and turns the 3D view, two fingers zoom.");
            ui.label("In the browser the address carries the whole state (parameters, trajectories, view): share it, or use \"copy link\".");
        });
}
