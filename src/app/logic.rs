//! What the app does each frame before anything is drawn (eframe's `logic`): the exports'
//! jobs, the keys of the keymap, the morph to a bookmark, the frame's intents applied to the
//! simulation and time advanced, the views' jobs (the atlas, the Poincaré section) advanced
//! within their budgets; the intents of scripts queued; the notice line.

use eframe::egui;

use super::{AppNotice, GyrorotorApp, script, warnings};
use crate::physics::Preset;
use crate::sim::Intent;
use crate::ui::help::{self, Action};
use crate::ui::params;

/// Most characters of a GPU error shown in the notice line (wgpu's can run to paragraphs).
const NOTICE_ERROR_CHARS: usize = 300;

/// `text` cut to at most `max_chars` characters, with "…" where it was cut.
fn shortened(text: &str, max_chars: usize) -> String {
    match text.char_indices().nth(max_chars) {
        Some((at, _)) => format!("{}…", &text[..at]),
        None => text.to_owned(),
    }
}

/// What has the keyboard this frame: the one input of the rule [`reaches_app`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum KeyboardFocus {
    /// Nothing: every key is the app's.
    Nothing,
    /// A plot view (Tab or a click gave it the focus): the arrows move its cursor.
    View,
    /// A text field: it takes the keys typed.
    TextField,
    /// Another control (a button, a slider, a tab): Space and Enter press it, the arrows
    /// are its own (a slider's value) or move the focus.
    Control,
}

impl KeyboardFocus {
    fn of(ctx: &egui::Context) -> Self {
        if ctx.memory(|m| m.focused()).is_none() {
            Self::Nothing
        } else if ctx.text_edit_focused() {
            Self::TextField
        } else if crate::ui::keyboard::focused_view(ctx).is_some() {
            Self::View
        } else {
            Self::Control
        }
    }
}

/// Whether a key pressed reaches the app's shortcuts: the one rule of who gets a key. The
/// arrows go to what has the focus first (a view's cursor, a slider) and step the lecture
/// only while nothing has it; Space and Enter press a focused control (a focused view lets
/// Space play and pause); a text field keeps every key but F1 and Escape (no single-letter
/// shortcut fires while typing). The focused view's own keys ([`help::Scope::FocusedView`])
/// never reach the app: the view reads them.
fn reaches_app(press: &help::Press, focus: KeyboardFocus) -> bool {
    use egui::Key;
    if press.action.scope() != help::Scope::App {
        return false;
    }
    let arrow = matches!(
        press.key,
        Key::ArrowLeft | Key::ArrowRight | Key::ArrowUp | Key::ArrowDown
    );
    match focus {
        KeyboardFocus::Nothing => true,
        KeyboardFocus::View => !arrow,
        KeyboardFocus::Control => !arrow && !matches!(press.key, Key::Space | Key::Enter),
        KeyboardFocus::TextField => matches!(press.key, Key::F1 | Key::Escape),
    }
}

impl GyrorotorApp {
    /// The frame's logic: exports, keys, the morph, the intents, then time.
    pub(super) fn frame_logic(&mut self, ctx: &egui::Context, frame: &mut eframe::Frame) {
        self.check_gpu_errors();
        self.run_exports(ctx, frame);
        self.shortcuts(ctx);
        if self.advance_morph(ctx.input(|i| i.time)) {
            ctx.request_repaint();
        }
        for intent in self.pending.drain(..) {
            self.sim.apply(intent);
        }
        self.script_target = None;
        // Wall time of the frame; a long stall counts as at most 0.1 s.
        let dt = f64::from(ctx.input(|i| i.stable_dt)).clamp(0.0, 0.1);
        self.sim.advance(dt);
        // The portrait of the instantaneous potential, at most once a frame.
        self.sim.refresh_instantaneous();
        // The views' jobs (the atlas, the Poincaré section; they idle while not shown).
        let frame_interval_s = f64::from(ctx.input(|i| i.stable_dt));
        if self.views.logic(&self.sim, frame_interval_s) {
            ctx.request_repaint();
        }
        if self.sim.is_running() {
            ctx.request_repaint();
        }
    }

    /// Queues an intent (applied in the next `logic`).
    pub fn push_intent(&mut self, intent: Intent) {
        self.pending.push(intent);
    }

    /// Queues what a script asked for (applied in the next `logic`, against that frame's
    /// state, after the earlier calls of the frame). What cannot apply to that state is left
    /// out ([`script::SetCommand::refuse_for`]); those warnings are returned, and shown with
    /// `earlier` (the warnings of reading the call) in the notice line.
    pub fn apply_script(
        &mut self,
        command: &script::SetCommand,
        earlier: &[String],
    ) -> Vec<String> {
        let mut command = command.clone();
        let target = self
            .script_target
            .unwrap_or_else(|| script::SetTarget::of(&self.sim));
        let mut refused = warnings::Warnings::new();
        self.script_target = Some(command.refuse_for(&target, &mut refused));
        let refused = refused.lines();
        let shown: Vec<&str> = earlier.iter().chain(&refused).map(String::as_str).collect();
        if shown.is_empty() {
            // What an earlier call refused is not news after this one.
            if self.notice.as_ref().is_some_and(|n| n.from_script) {
                self.notice = None;
            }
        } else {
            self.post_notice(format!("{}.", shown.join("; ")));
            if let Some(n) = &mut self.notice {
                n.from_script = true;
            }
        }
        let intents = command.intents(self.sim.params());
        self.pending
            .extend(command.support_intent(self.sim.support()));
        self.pending.extend(intents);
        if let Some(layout) = &command.layout {
            self.view.layout = layout.clone();
        }
        if let Some(theme) = command.theme {
            self.view.theme = theme;
        }
        refused
    }

    /// The keys pressed this frame, as the keymap ([`help::KEYMAP`]) binds them, each where
    /// [`reaches_app`] lets it (a focused view reads its own keys in its `ui`).
    fn shortcuts(&mut self, ctx: &egui::Context) {
        let focus = KeyboardFocus::of(ctx);
        for press in help::presses(ctx) {
            if reaches_app(&press, focus) {
                self.perform(press.action);
            }
        }
    }

    /// Carries out what a key asks for.
    fn perform(&mut self, action: Action) {
        match action {
            Action::PlayPause => self
                .pending
                .push(Intent::SetRunning(!self.sim.is_running())),
            Action::Step if !self.sim.is_running() => self.pending.push(Intent::Step),
            Action::Step => {}
            Action::Reset => self.pending.push(Intent::Reset),
            Action::Clear => self.pending.push(Intent::Clear),
            Action::RemoveSelected => {
                if let Some(i) = self.sim.selected() {
                    self.pending.push(Intent::Remove(i));
                }
            }
            Action::Slower | Action::Faster => {
                let rate = crate::sim::next_rate(self.sim.rate(), action == Action::Faster);
                self.pending.push(Intent::SetRate(rate));
            }
            Action::ToggleUnwrapped => {
                let p = &mut self.view.phase_plane;
                p.unwrapped = !p.unwrapped;
            }
            Action::ToggleDirectionField => {
                let p = &mut self.view.phase_plane;
                p.direction_field = !p.direction_field;
            }
            Action::TogglePresentation => self.view.presentation = !self.view.presentation,
            Action::NextBookmark => self.step_bookmark(true),
            Action::PreviousBookmark => self.step_bookmark(false),
            Action::Blank => self.toggle_blank(super::Blank::Theme),
            Action::BlankWhite => self.toggle_blank(super::Blank::White),
            Action::ToggleHelp => self.window.help_open = !self.window.help_open,
            Action::CloseHelp => self.window.help_open = false,
            Action::Preset(i) => {
                if let Some(&preset) = Preset::ALL.get(i) {
                    params::apply_preset(preset, &mut self.pending);
                }
            }
            // A focused view's keys, read by the view (`reaches_app` keeps them away).
            Action::Cursor | Action::CursorFar | Action::CursorStart | Action::Egui => {}
        }
    }

    /// The notice line, if any (load failures, limits, refused input): the newest of the
    /// app's and the sim's.
    pub fn notice(&self) -> Option<&str> {
        let sim = self.sim.notice();
        match &self.notice {
            Some(n) if sim.is_none() || n.over_sim >= self.sim.notices_posted() => Some(&n.text),
            _ => sim,
        }
    }

    /// Shows `text` in the notice line (until replaced, dismissed or outranked by a newer
    /// notice of the sim's).
    pub(super) fn post_notice(&mut self, text: String) {
        self.notice = Some(AppNotice {
            text,
            over_sim: self.sim.notices_posted(),
            from_script: false,
        });
    }

    /// Turns the GPU errors recorded since the last frame into the notice, and the 3D view
    /// off (its GPU objects may be unusable after one).
    fn check_gpu_errors(&mut self) {
        let Some(log) = &self.gpu.errors else {
            return;
        };
        let errors = log.take();
        let Some(first) = errors.first() else {
            return;
        };
        let more = match errors.len() {
            1 => String::new(),
            n => format!(" (and {} more)", n - 1),
        };
        self.post_notice(format!(
            "The 3D view is off after a GPU error{more}: {}",
            shortened(first, NOTICE_ERROR_CHARS)
        ));
        if self.gpu.scene == crate::ui::scene_view::SceneGpu::Ready {
            self.gpu.scene = crate::ui::scene_view::SceneGpu::Failed;
        }
    }
}
