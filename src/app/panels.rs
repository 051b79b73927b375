//! The window's layout (eframe's `ui`): the notice line and the controls on top, the
//! parameters on the left, the lecture bar at the bottom while a lecture is given (or in
//! presentation mode), the views' tiles in the middle, the help over them, the ring round
//! what has the keyboard focus; on a narrow screen the compact form ([`super::compact`]);
//! embedded (`embed=1`) the views alone under one row (play/pause, "open in full"); blanked
//! (B, W) one colour. Each panel is drawn by `crate::ui`; what they ask for is queued as
//! intents or carried out after the frame's drawing.

use eframe::egui;

use super::GyrorotorApp;
use super::compact::Form;
use crate::sim::Intent;
use crate::ui::bookmarks::{self, BookmarkAction};
use crate::ui::export::ExportRequest;
use crate::ui::layout::ViewKind;
use crate::ui::theme::{self, Palette};
use crate::ui::views::{BookmarksInput, ViewsInput};
use crate::ui::{controls, help, keyboard, params};

impl GyrorotorApp {
    /// The window, panel by panel, then what the panels asked for.
    pub(super) fn panels_ui(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.prepare_window(&ctx);
        if let Some(colour) = self.window.blank {
            self.views.begin_frame();
            self.blank_ui(ui, colour);
            return;
        }
        let palette = Palette::new(self.view.theme, self.view.presentation);
        let shown: Vec<ViewKind> = self.views.shown().iter().map(|(k, _)| *k).collect();
        let mut exports = Vec::new();
        let mut actions = Vec::new();
        self.views.begin_frame();
        let mut copy_link = false;
        let mut step = None;
        // A figure (the views without the window's chrome) and an embedded page keep their
        // tiles at any size.
        let form = if self.window.chrome && !self.window.embed {
            Form::of(self.window.screen_size_pt)
        } else {
            Form::Standard
        };
        if form.is_compact() {
            (copy_link, step) = self.compact_ui(ui, form, &palette, &mut exports, &mut actions);
        } else {
            self.window.control_rects.clear();
            if self.window.chrome && self.window.embed {
                self.embed_panel(ui);
            } else if self.window.chrome {
                self.notice_panel(ui);
                copy_link = self.controls_panel(ui, &shown, &mut exports);
                self.parameters_panel(ui, &palette);
                let presentation = self.view.presentation;
                if self.presenter.bar_shown(presentation) {
                    step = bookmarks::lecture_bar_ui(ui, &self.presenter.bar(), presentation);
                }
            }
            self.views_panel(ui, &palette, (&mut exports, &mut actions), None);
        }
        for action in actions {
            self.apply_bookmark_action(action);
        }
        for request in exports {
            self.export(request);
        }
        if let Some(forward) = step {
            self.step_bookmark(forward);
        }
        help::help_ui(&ctx, &mut self.window.help_open);
        keyboard::focus_ring(&ctx);
        if copy_link {
            self.copy_link(&ctx);
        }
    }

    /// The fonts (where no creation context installed them: tests building the app
    /// directly), the theme and the presentation mode, the window's size.
    fn prepare_window(&mut self, ctx: &egui::Context) {
        let window = &mut self.window;
        if !window.fonts_installed {
            ctx.set_fonts(theme::font_definitions());
            window.fonts_installed = true;
        }
        let look = (self.view.theme, self.view.presentation);
        if window.applied_look != Some(look) {
            theme::apply(ctx, look.0, look.1);
            window.applied_look = Some(look);
        }
        window.screen_size_pt = ctx.content_rect().size();
    }

    /// The blanked screen (B, W): one colour over the whole window, as slide software
    /// blanks it; a click or tap brings the views back, as the same key does.
    fn blank_ui(&mut self, ui: &mut egui::Ui, colour: super::Blank) {
        let fill = match colour {
            super::Blank::Theme if ui.visuals().dark_mode => egui::Color32::BLACK,
            super::Blank::Theme | super::Blank::White => egui::Color32::WHITE,
        };
        let clicked = egui::CentralPanel::default()
            .frame(egui::Frame::NONE.fill(fill))
            .show(ui, |ui| {
                let rect = ui.max_rect();
                ui.interact(rect, ui.scope_id().with("blank"), egui::Sense::click())
                    .clicked()
            })
            .inner;
        if clicked {
            self.window.blank = None;
        }
    }

    /// The embedded page's one row (`embed=1`): play/pause and, where the front end has an
    /// address (the web page), "open in full", the same state in a new tab without
    /// `embed=1`.
    fn embed_panel(&mut self, ui: &mut egui::Ui) {
        let running = self.sim.is_running();
        let full = self.link();
        egui::Panel::top("embed")
            .frame(theme::panel_frame(ui.style()))
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    let side = bookmarks::BAR_BUTTON_MIN_PT;
                    let play = egui::Button::new(if running { "Pause" } else { "Play" })
                        .min_size(egui::vec2(side, side));
                    if ui
                        .add(play)
                        .on_hover_text(help::key_label(help::Action::PlayPause))
                        .clicked()
                    {
                        self.pending.push(Intent::SetRunning(!running));
                    }
                    if let Some(url) = full {
                        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                            ui.add(
                                egui::Hyperlink::from_label_and_url("open in full", url)
                                    .open_in_new_tab(true),
                            )
                            .on_hover_text("The same state in a new tab, with every control");
                        });
                    }
                });
            });
    }

    /// The notice line on top, where there is a notice, with its "dismiss" button.
    pub(super) fn notice_panel(&mut self, ui: &mut egui::Ui) {
        let Some(text) = self.notice().map(str::to_owned) else {
            return;
        };
        egui::Panel::top("notice")
            .frame(theme::panel_frame(ui.style()))
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    ui.colored_label(ui.visuals().warn_fg_color, text);
                    if ui.small_button("dismiss").clicked() {
                        self.notice = None;
                        self.pending.push(Intent::DismissNotice);
                    }
                });
            });
    }

    /// The controls row on top (with the views, export and link menus); returns whether
    /// "copy link" was clicked.
    fn controls_panel(
        &mut self,
        ui: &mut egui::Ui,
        shown: &[ViewKind],
        exports: &mut Vec<ExportRequest>,
    ) -> bool {
        let mut copy_link = false;
        egui::Panel::top("controls")
            .frame(theme::panel_frame(ui.style()))
            .show(ui, |ui| {
                let now_s = ui.input(|i| i.time);
                let link = controls::LinkControl {
                    available: self.sharing.base.is_some(),
                    just_copied: self.sharing.copied_at_s.is_some_and(|t| now_s - t < 2.0),
                };
                let menus = controls::Menus {
                    link,
                    shown_views: shown,
                    exports,
                };
                copy_link =
                    controls::controls_ui(ui, &self.sim, &mut self.view, &mut self.pending, menus);
            });
        copy_link
    }

    /// The parameters on the left, with the (λ, ψ) map unless the layout gives it a tile.
    fn parameters_panel(&mut self, ui: &mut egui::Ui, palette: &Palette) {
        let width = ui.available_width();
        let (sim, view, intents) = (&self.sim, &self.view, &mut self.pending);
        let (editors, states) = (&mut self.param_editors, &mut self.views.states);
        egui::Panel::left("parameters")
            .frame(theme::panel_frame(ui.style()))
            .resizable(true)
            .default_size((0.21 * width).clamp(250.0, 340.0))
            .min_size(250.0)
            .show(ui, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    params::params_ui(ui, sim, editors, intents);
                    if sim.free_mode().is_some() {
                        ui.weak("(λ, ψ) map: driven support only.");
                    } else if !view.layout.contains(ViewKind::LambdaPsi) {
                        states.lambda_psi.ui(ui, sim, palette, intents, 170.0);
                    }
                });
            });
    }

    /// The views, filling the rest of the window: in their tiles, or (`untiled`: the compact
    /// form's views, stacked or not) without.
    pub(super) fn views_panel(
        &mut self,
        ui: &mut egui::Ui,
        palette: &Palette,
        (exports, actions): (&mut Vec<ExportRequest>, &mut Vec<BookmarkAction>),
        untiled: Option<(&[ViewKind], bool)>,
    ) {
        let entries = self.presenter.entries();
        let input = ViewsInput {
            sim: &self.sim,
            view: &mut self.view,
            palette,
            intents: &mut self.pending,
            gpu: self.gpu.scene,
            closable: self.window.chrome && !self.window.embed && untiled.is_none(),
            exports,
            bookmarks: BookmarksInput {
                title: &self.presenter.lecture.title,
                entries: &entries,
                current: self.presenter.bookmark,
                actions,
            },
        };
        let views = &mut self.views;
        egui::CentralPanel::default()
            .frame(theme::central_frame(ui.style()).inner_margin(2))
            .show(ui, |ui| match untiled {
                Some((kinds, stacked)) => views.untiled_ui(ui, input, kinds, stacked),
                None => views.ui(ui, input),
            });
    }

    /// Copies the link to the state, and shows "copied" for two seconds.
    fn copy_link(&mut self, ctx: &egui::Context) {
        if let Some(url) = self.link() {
            ctx.copy_text(url);
            self.sharing.copied_at_s = Some(ctx.input(|i| i.time));
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(2.1));
        }
    }
}
