//! The lecture's two pieces of UI: the bookmarks view (the lecture's states in order, to
//! open, rename, reorder or delete, and the current state saved under a name) and the lecture
//! bar under the views while a lecture is given or in presentation mode (its title, previous, next, the caption). Both show what the
//! app gives them and return what the user asked for; the app owns the lecture.

use eframe::egui;

use super::help::{self, Action};

pub use super::view::{BookmarkAction, BookmarkEntry};

/// The view's own state: the name being typed for a new bookmark, the row being renamed.
#[derive(Clone, Debug, Default)]
pub struct BookmarksView {
    new_name: String,
    renaming: Option<(usize, String)>,
}

impl BookmarksView {
    /// The list; pushes what the user asks for onto `actions`.
    pub fn ui(
        &mut self,
        ui: &mut egui::Ui,
        title: &str,
        entries: &[BookmarkEntry],
        current: Option<usize>,
        actions: &mut Vec<BookmarkAction>,
    ) {
        ui.horizontal_wrapped(|ui| {
            ui.strong(if title.is_empty() { "Lecture" } else { title });
            ui.weak(format!(
                "{} bookmarks · {}/{} or the arrow keys step",
                entries.len(),
                help::key_name(Action::NextBookmark),
                help::key_name(Action::PreviousBookmark)
            ));
        });
        self.save_row_ui(ui, entries, actions);
        files_row_ui(ui, entries, actions);
        ui.separator();
        egui::ScrollArea::vertical().show(ui, |ui| {
            for i in 0..entries.len() {
                ui.horizontal(|ui| self.entry_row_ui(ui, i, entries, current, actions));
            }
            if entries.is_empty() {
                ui.weak("No bookmarks yet: save the current state, or load the built-in lecture.");
            }
        });
    }

    /// The name for a new bookmark, "save current state", the built-in lecture, "clear".
    fn save_row_ui(
        &mut self,
        ui: &mut egui::Ui,
        entries: &[BookmarkEntry],
        actions: &mut Vec<BookmarkAction>,
    ) {
        ui.horizontal_wrapped(|ui| {
            let field = ui.add(
                egui::TextEdit::singleline(&mut self.new_name)
                    .hint_text("name of this state")
                    .desired_width(180.0),
            );
            let enter = field.lost_focus() && ui.input(|i| i.key_pressed(egui::Key::Enter));
            if ui.button("save current state").clicked() || enter {
                let name = match self.new_name.trim() {
                    "" => format!("state {}", entries.len() + 1),
                    name => name.to_owned(),
                };
                actions.push(BookmarkAction::SaveCurrent(name));
                self.new_name.clear();
            }
            if ui
                .button("the paper in ten states")
                .on_hover_text("Replace the bookmarks by the built-in lecture")
                .clicked()
            {
                actions.push(BookmarkAction::LoadBuiltIn);
            }
            if !entries.is_empty() && ui.button("clear").clicked() {
                actions.push(BookmarkAction::ClearAll);
            }
        });
    }

    /// Bookmark `i`'s row: its name (to open; a double click or "rename" edits it), up,
    /// down, rename, delete.
    fn entry_row_ui(
        &mut self,
        ui: &mut egui::Ui,
        i: usize,
        entries: &[BookmarkEntry],
        current: Option<usize>,
        actions: &mut Vec<BookmarkAction>,
    ) {
        let entry = &entries[i];
        let renaming = self.renaming.as_mut().filter(|(k, _)| *k == i);
        if let Some((_, text)) = renaming {
            let edit = ui.text_edit_singleline(text);
            if edit.lost_focus() {
                let name = text.trim().to_owned();
                if !name.is_empty() {
                    actions.push(BookmarkAction::Rename(i, name));
                }
                self.renaming = None;
            }
        } else {
            let label = format!("{}. {}", i + 1, entry.name);
            let open = ui
                .selectable_label(current == Some(i), label)
                .on_hover_text(&entry.caption);
            if open.clicked() {
                actions.push(BookmarkAction::Open(i));
            }
            if open.double_clicked() {
                self.renaming = Some((i, entry.name.clone()));
            }
        }
        if ui
            .add_enabled(i > 0, egui::Button::new("up").small())
            .clicked()
        {
            actions.push(BookmarkAction::MoveUp(i));
        }
        if ui
            .add_enabled(i + 1 < entries.len(), egui::Button::new("down").small())
            .clicked()
        {
            actions.push(BookmarkAction::MoveUp(i + 1));
        }
        if ui.small_button("rename").clicked() {
            self.renaming = Some((i, entry.name.clone()));
        }
        if ui.small_button("delete").clicked() {
            actions.push(BookmarkAction::Delete(i));
        }
    }
}

/// "open lecture file…" and "save lecture file…".
fn files_row_ui(ui: &mut egui::Ui, entries: &[BookmarkEntry], actions: &mut Vec<BookmarkAction>) {
    ui.horizontal_wrapped(|ui| {
        if ui
            .button("open lecture file…")
            .on_hover_text(
                "Replace the bookmarks by a lecture file's (or drop one onto the window)",
            )
            .clicked()
        {
            actions.push(BookmarkAction::OpenFile);
        }
        if ui
            .add_enabled(!entries.is_empty(), egui::Button::new("save lecture file…"))
            .on_hover_text("The bookmarks as a lecture file (JSON), to open again or share")
            .clicked()
        {
            actions.push(BookmarkAction::SaveFile);
        }
    });
}

/// What the lecture bar shows.
#[derive(Clone, Debug, PartialEq)]
pub struct LectureBar {
    /// The lecture's title.
    pub title: String,
    /// How many bookmarks the lecture has.
    pub count: usize,
    /// The bookmark last gone to.
    pub current: Option<usize>,
    /// The current bookmark's name and caption.
    pub caption: String,
}

/// Smallest side of the lecture bar's buttons [points]: above WCAG 2.5.8's 24 × 24 CSS px
/// (a point is a CSS pixel at zoom 1), and larger in presentation mode, where the bar is
/// read and tapped from further away.
pub const BAR_BUTTON_MIN_PT: f32 = 32.0;
/// The same in presentation mode [points].
pub const BAR_BUTTON_MIN_PRESENTATION_PT: f32 = 44.0;

/// The lecture bar under the views: the title, "< previous", the position, "next >", the
/// caption; larger in presentation mode. Returns `Some(forward)` where a step was clicked.
pub fn lecture_bar_ui(ui: &mut egui::Ui, bar: &LectureBar, presentation: bool) -> Option<bool> {
    let mut step = None;
    let (n, current) = (bar.count, bar.current);
    let side = if presentation {
        BAR_BUTTON_MIN_PRESENTATION_PT
    } else {
        BAR_BUTTON_MIN_PT
    };
    let text = |t: &str| {
        let t = egui::RichText::new(t);
        if presentation { t.size(24.0) } else { t }
    };
    let button = |t: &str| egui::Button::new(text(t)).min_size(egui::vec2(side, side));
    egui::Panel::bottom("lecture")
        .frame(super::theme::panel_frame(ui.style()))
        .show(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                if !bar.title.is_empty() {
                    ui.label(text(&bar.title).weak());
                    ui.separator();
                }
                if ui
                    .add_enabled(current.is_some_and(|i| i > 0), button("< previous"))
                    .on_hover_text(help::key_name(Action::PreviousBookmark))
                    .clicked()
                {
                    step = Some(false);
                }
                ui.label(text(&format!(
                    "{} / {n}",
                    current.map_or("–".to_owned(), |i| (i + 1).to_string())
                )));
                if ui
                    .add_enabled(current.is_none_or(|i| i + 1 < n), button("next >"))
                    .on_hover_text(help::key_name(Action::NextBookmark))
                    .clicked()
                {
                    step = Some(true);
                }
                ui.label(text(bar.caption.as_str()).strong());
            });
        });
    step
}

impl super::view::View for BookmarksView {
    fn kind(&self) -> super::layout::ViewKind {
        super::layout::ViewKind::Bookmarks
    }

    fn ui(&mut self, ui: &mut egui::Ui, ctx: &mut super::view::ViewContext<'_>) {
        let b = &mut ctx.bookmarks;
        BookmarksView::ui(self, ui, b.title, b.entries, b.current, b.actions);
    }

    fn hidden(&mut self) {}

    fn rect(&self) -> Option<egui::Rect> {
        None
    }

    fn reports_rect(&self) -> bool {
        false
    }
}
