//! The window on a narrow screen (a phone, a tablet in portrait): where the standard form (the
//! parameters beside the views' tiles, one row of controls) cannot fit, one view at a time
//! fills the width under a row of view tabs, the controls go into a menu (play/pause stays
//! out), the parameters slide in from the left over the views (collapsed at first, one tap
//! to open, the sliders across the whole panel), and every control is at least 28 points
//! high (WCAG 2.5.8 asks for 24 × 24 CSS px). A phone on its side and a tall tablet show two
//! views, side by side or one above the other.

use eframe::egui;

use super::GyrorotorApp;
use crate::sim::Intent;
use crate::ui::bookmarks;
use crate::ui::export::ExportRequest;
use crate::ui::layout::ViewKind;
use crate::ui::theme::{self, Palette};
use crate::ui::{controls, params};

/// Narrower than this [points], the window takes the compact form: the standard form's
/// parameters (250 points at least) and its tiles (two columns of at least 270 points) do
/// not fit beside each other.
pub const COMPACT_BELOW_WIDTH_PT: f32 = 800.0;
/// Lower than this [points] (a phone on its side), the compact form too.
pub const COMPACT_BELOW_HEIGHT_PT: f32 = 500.0;
/// At least this tall [points] in portrait (a tablet), the compact form shows two views,
/// one above the other.
pub const TWO_STACKED_FROM_HEIGHT_PT: f32 = 900.0;
/// The least height of a control in the compact form [points].
pub const TOUCH_TARGET_PT: f32 = 28.0;

/// How the window is laid out.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Form {
    /// The parameters on the left, the controls' row on top, the views' tiles.
    Standard,
    /// A narrow or low screen: `views` views (1 or 2) without tiles, `stacked` one above
    /// the other (else side by side).
    Compact {
        /// How many views are shown at once.
        views: usize,
        /// One above the other.
        stacked: bool,
    },
}

impl Form {
    /// The form of a window of `size_pt` [points].
    pub fn of(size_pt: egui::Vec2) -> Self {
        let (w, h) = (size_pt.x, size_pt.y);
        if w >= COMPACT_BELOW_WIDTH_PT && h >= COMPACT_BELOW_HEIGHT_PT {
            Self::Standard
        } else if w > h {
            Self::Compact {
                views: 2,
                stacked: false,
            }
        } else if h >= TWO_STACKED_FROM_HEIGHT_PT {
            Self::Compact {
                views: 2,
                stacked: true,
            }
        } else {
            Self::Compact {
                views: 1,
                stacked: false,
            }
        }
    }

    /// Whether it is the compact form.
    pub fn is_compact(self) -> bool {
        matches!(self, Self::Compact { .. })
    }
}

/// The views of the compact form: the current one (the phase plane where the layout has it,
/// until a tab is tapped) and the next ones of the layout, `count` in all.
pub fn compact_views(
    layout: &[ViewKind],
    current: Option<ViewKind>,
    count: usize,
) -> Vec<ViewKind> {
    if layout.is_empty() {
        return Vec::new();
    }
    let first = current
        .filter(|k| layout.contains(k))
        .or_else(|| layout.iter().copied().find(|&k| k == ViewKind::PhasePlane))
        .unwrap_or(layout[0]);
    let start = layout.iter().position(|&k| k == first).unwrap_or(0);
    (0..count.min(layout.len()))
        .map(|i| layout[(start + i) % layout.len()])
        .collect()
}

/// Larger controls for fingers: every button, field and slider at least
/// [`TOUCH_TARGET_PT`] high, check boxes' boxes and the gaps between controls larger.
fn touch_spacing(style: &mut egui::Style) {
    let s = &mut style.spacing;
    s.interact_size = egui::vec2(s.interact_size.x.max(TOUCH_TARGET_PT), TOUCH_TARGET_PT);
    s.button_padding = egui::vec2(10.0, 6.0);
    s.icon_width = 20.0;
    s.icon_width_inner = 12.0;
    s.item_spacing = egui::vec2(8.0, 8.0);
}

impl GyrorotorApp {
    /// The compact form's window: the controls' bar, the view tabs, the lecture's bar while
    /// a lecture is given, the sliding parameters and the views. Returns whether "copy link"
    /// was tapped and the lecture's step asked for (forward or back).
    pub(super) fn compact_ui(
        &mut self,
        ui: &mut egui::Ui,
        form: Form,
        palette: &Palette,
        exports: &mut Vec<ExportRequest>,
        actions: &mut Vec<crate::ui::bookmarks::BookmarkAction>,
    ) -> (bool, Option<bool>) {
        let Form::Compact { views, stacked } = form else {
            return (false, None);
        };
        touch_spacing(ui.style_mut());
        self.window.control_rects.clear();
        let layout = self.view.layout.views();
        let shown = compact_views(&layout, self.window.compact_view, views);
        let mut copy_link = false;
        let mut step = None;
        if self.window.chrome {
            self.notice_panel(ui);
            copy_link = self.compact_bar(ui, &shown, exports);
            self.compact_tabs(ui, &layout, &shown);
            let presentation = self.view.presentation;
            if self.presenter.bar_shown(presentation) {
                step = bookmarks::lecture_bar_ui(ui, &self.presenter.bar(), presentation);
            }
            self.compact_parameters(ui, palette);
        }
        self.views_panel(ui, palette, (exports, actions), Some((&shown, stacked)));
        (copy_link, step)
    }

    /// The bar on top: the menu with every control, play/pause, the parameters' toggle and
    /// the help. Returns whether "copy link" was tapped (in the menu).
    fn compact_bar(
        &mut self,
        ui: &mut egui::Ui,
        shown: &[ViewKind],
        exports: &mut Vec<ExportRequest>,
    ) -> bool {
        let mut copy_link = false;
        let width = ui.available_width();
        let rects = &mut self.window.control_rects;
        egui::Panel::top("compact_controls")
            .frame(theme::panel_frame(ui.style()))
            .show(ui, |ui| {
                ui.horizontal(|ui| {
                    let menu = ui.menu_button("Menu", |ui| {
                        ui.set_max_width((width - 24.0).max(200.0));
                        let now_s = ui.input(|i| i.time);
                        let menus = controls::Menus {
                            link: controls::LinkControl {
                                available: self.sharing.base.is_some(),
                                just_copied: self
                                    .sharing
                                    .copied_at_s
                                    .is_some_and(|t| now_s - t < 2.0),
                            },
                            shown_views: shown,
                            exports,
                        };
                        copy_link = controls::controls_ui(
                            ui,
                            &self.sim,
                            &mut self.view,
                            &mut self.pending,
                            menus,
                        );
                    });
                    rects.push(("menu", menu.response.rect));
                    let running = self.sim.is_running();
                    let play = ui.button(if running { "Pause" } else { "Play" });
                    if play.clicked() {
                        self.pending.push(Intent::SetRunning(!running));
                    }
                    rects.push(("play", play.rect));
                    let open = self.window.parameters_open;
                    let parameters = ui.selectable_label(open, "Parameters");
                    if parameters.clicked() {
                        self.window.parameters_open = !open;
                    }
                    rects.push(("parameters", parameters.rect));
                    let help = ui.button("?").on_hover_text("Keys and gestures");
                    if help.clicked() {
                        self.window.help_open = !self.window.help_open;
                    }
                    rects.push(("help", help.rect));
                });
            });
        copy_link
    }

    /// The row of view tabs: one per view of the layout (the link's where it fits), the
    /// shown ones selected; with a note that the screen is too narrow for the layout's tiles.
    fn compact_tabs(&mut self, ui: &mut egui::Ui, layout: &[ViewKind], shown: &[ViewKind]) {
        egui::Panel::top("compact_tabs")
            .frame(theme::panel_frame(ui.style()))
            .show(ui, |ui| {
                egui::ScrollArea::horizontal().show(ui, |ui| {
                    ui.horizontal(|ui| self.tab_row_ui(ui, layout, shown));
                });
            });
    }

    /// The tabs in one row (scrolled sideways where they do not fit), then the note.
    fn tab_row_ui(&mut self, ui: &mut egui::Ui, layout: &[ViewKind], shown: &[ViewKind]) {
        let free = self.sim.free_mode().is_some();
        let size = self.window.screen_size_pt;
        for &kind in layout {
            let tab = ui.selectable_label(shown.contains(&kind), kind.tab_title(free));
            if tab.clicked() {
                self.window.compact_view = Some(kind);
            }
            self.window.control_rects.push((kind.name(), tab.rect));
        }
        if layout.len() > shown.len() {
            ui.weak(format!(
                "compact: {} of the layout's {} views",
                shown.len(),
                layout.len()
            ))
            .on_hover_text(format!(
                "The screen is {:.0} × {:.0} points; the layout's tiles need \
                     {COMPACT_BELOW_WIDTH_PT:.0} × {COMPACT_BELOW_HEIGHT_PT:.0}",
                size.x, size.y
            ));
        }
    }

    /// The parameters, sliding in from the left over the views (the panel's width is the
    /// window's up to 440 points), the sliders across it.
    fn compact_parameters(&mut self, ui: &mut egui::Ui, palette: &Palette) {
        let width = ui.available_width().min(440.0);
        let (sim, intents) = (&self.sim, &mut self.pending);
        let (editors, states) = (&mut self.param_editors, &mut self.views.states);
        let mut open = self.window.parameters_open;
        egui::Panel::left("compact_parameters")
            .frame(theme::panel_frame(ui.style()))
            .resizable(false)
            .exact_size(width)
            .show_collapsible(ui, &mut open, |ui| {
                egui::ScrollArea::vertical().show(ui, |ui| {
                    // The rail takes what the value box, the name and the typed field leave.
                    let rest = ui.available_width() - 230.0;
                    ui.spacing_mut().slider_width = rest.max(120.0);
                    params::params_ui(ui, sim, editors, intents);
                    if sim.free_mode().is_none() {
                        states.lambda_psi.ui(ui, sim, palette, intents, 170.0);
                    }
                });
            });
        self.window.parameters_open = open;
    }
}
