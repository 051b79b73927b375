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
    /// In a focused view: move its cursor one step (the arrow keys; [`Scope::FocusedView`]).
    Cursor,
    /// In a focused view: move its cursor ten steps (Shift and the arrow keys).
    CursorFar,
    /// In the focused phase plane: start a trajectory at the crosshair (Enter).
    CursorStart,
    /// Done by egui itself (listed for the user).
    Egui,
}

/// Who a key's action is for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Scope {
    /// The app's shortcuts ([`crate::app`]'s `shortcuts`, read with [`presses`]).
    App,
    /// The view that has the keyboard focus (it reads them with [`view_presses`]).
    FocusedView,
}

impl Action {
    /// Who the action is for.
    pub fn scope(self) -> Scope {
        match self {
            Self::Cursor | Self::CursorFar | Self::CursorStart => Scope::FocusedView,
            _ => Scope::App,
        }
    }

    /// Whether the action's keys act only with Shift held (`Some(true)`), only without it
    /// (`Some(false)`), or either way (`None`).
    fn shift(self) -> Option<bool> {
        match self {
            Self::Cursor => Some(false),
            Self::CursorFar => Some(true),
            _ => None,
        }
    }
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
pub const KEYMAP: [Binding; 27] = [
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
        "close this help; leave the focused view or control",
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
        "Tab / Shift + Tab",
        "move the keyboard focus to the next / previous control or view (a ring shows it); \
         Space or Enter presses a focused button",
        Action::Egui,
    ),
    bind(
        &[
            Key::ArrowLeft,
            Key::ArrowRight,
            Key::ArrowUp,
            Key::ArrowDown,
        ],
        "Left, Right, Up or Down arrow (a view focused)",
        "move the focused view's cursor one step: the phase plane's crosshair, the \
         bifurcation diagram's value, the (λ, ψ) point, the atlas' point (as a click there; \
         the arrows step the lecture only while nothing has focus)",
        Action::Cursor,
    ),
    bind(
        &[
            Key::ArrowLeft,
            Key::ArrowRight,
            Key::ArrowUp,
            Key::ArrowDown,
        ],
        "Shift + Left, Right, Up or Down arrow",
        "move the focused view's cursor ten steps",
        Action::CursorFar,
    ),
    bind(
        &[Key::Enter],
        "Enter",
        "the phase plane focused: start a trajectory at the crosshair; in a typed field: take \
         the value (in \"Start a trajectory at\": start it)",
        Action::CursorStart,
    ),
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

/// One key pressed this frame, as the keymap binds it: what it does and which key it was.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Press {
    /// What it does.
    pub action: Action,
    /// The key (the rule of who gets a key looks at it: an arrow goes to a focused view
    /// before the lecture).
    pub key: egui::Key,
}

/// Every key pressed this frame with what the keymap binds it to, in the order pressed (a
/// key bound twice, as the arrows are, gives both; Shift picks between [`Action::Cursor`] and
/// [`Action::CursorFar`]). Who gets each is the app's rule (`app::logic`).
pub fn presses(ctx: &egui::Context) -> Vec<Press> {
    ctx.input(|i| {
        let mut presses = Vec::new();
        for event in &i.events {
            let egui::Event::Key {
                key,
                pressed: true,
                modifiers,
                ..
            } = event
            else {
                continue;
            };
            for b in KEYMAP.iter().filter(|b| b.keys.contains(key)) {
                if b.action
                    .shift()
                    .is_none_or(|shift| shift == modifiers.shift)
                {
                    presses.push(Press {
                        action: b.action,
                        key: *key,
                    });
                }
            }
        }
        presses
    })
}

/// The actions of the keys pressed this frame, in the order pressed (every scope).
pub fn pressed_actions(ctx: &egui::Context) -> Vec<Action> {
    presses(ctx).into_iter().map(|p| p.action).collect()
}

/// What the keys pressed this frame ask of the focused view: its cursor's moves and
/// whether Enter was pressed. Only the view that has the focus calls it.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct CursorKeys {
    /// Steps along x (Right positive, Left negative; ten for each with Shift).
    pub steps_x: f64,
    /// Steps along y (Up positive, Down negative; ten for each with Shift).
    pub steps_y: f64,
    /// Whether Enter asks for a trajectory at the cursor.
    pub start: bool,
}

/// The focused view's keys pressed this frame ([`Scope::FocusedView`] of the keymap).
pub fn view_presses(ctx: &egui::Context) -> CursorKeys {
    let mut keys = CursorKeys::default();
    for p in presses(ctx) {
        let steps = match p.action {
            Action::Cursor => 1.0,
            Action::CursorFar => 10.0,
            Action::CursorStart => {
                keys.start = true;
                continue;
            }
            _ => continue,
        };
        match p.key {
            egui::Key::ArrowRight => keys.steps_x += steps,
            egui::Key::ArrowLeft => keys.steps_x -= steps,
            egui::Key::ArrowUp => keys.steps_y += steps,
            egui::Key::ArrowDown => keys.steps_y -= steps,
            _ => {}
        }
    }
    keys
}

/// Whether a typed field of `response` was left with Enter this frame (the value is taken:
/// egui leaves a one-line field on Enter; Tab or a click elsewhere leave it too). The
/// keymap's Enter ([`Action::CursorStart`]) says so in the help.
pub fn text_field_submitted(response: &egui::Response) -> bool {
    response.lost_focus()
        && binding(Action::CursorStart).is_some_and(|b| {
            response
                .ctx
                .input(|i| b.keys.iter().any(|&k| i.key_pressed(k)))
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
            ui.label("Keyboard: Tab to a view (or click it), then the arrows move its cursor; in the phase plane Enter starts a trajectory at the crosshair and Delete removes the selected one. The parameters panel's \"Start a trajectory at\" row starts one at a typed (φ0, φ'0).");
            ui.label("Phase plane: click starts a trajectory there; drag a square (a start) to move it; right-click removes the nearest trajectory; scroll zooms, double-click fits.");
            ui.label("Lecture: PageDown/PageUp step it and B or . blanks the views (W or , white) whatever has the keyboard focus but a text field; the arrow keys step it only while nothing has the focus (Tab gives focus, Escape takes it away).");
            ui.label("Potential: click releases a new trajectory from rest at that φ.");
            ui.label("Parameters: drag a slider, or type a value and press Enter.");
            ui.label("Touch: tap starts a trajectory, long-press removes one, a finger drags sliders and turns the 3D view, two fingers zoom.");
            ui.label("In the browser the address carries the whole state (parameters, trajectories, view): share it, or use \"copy link\".");
        });
}
