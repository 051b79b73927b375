//! The atlas' colours: one per kind of portrait (numbers of centres and saddles, sign of Ω²,
//! symmetric or not), and the legend that names them and the lines' styles.

use eframe::egui::{self, Color32};

use crate::physics::Regime;

/// The kinds of portrait the atlas tells apart, with their colours and names.
const CLASSES: [(Color32, &str); 11] = [
    (Color32::from_rgb(110, 110, 110), "constant potential"),
    (
        Color32::from_rgb(235, 60, 170),
        "degenerate (on a transition)",
    ),
    (
        Color32::from_rgb(165, 125, 205),
        "tilted pendulum (Ω² = 0): 1 centre, 1 saddle",
    ),
    (
        Color32::from_rgb(150, 190, 235),
        "pendulum, Ω² > 0: 1 centre, 1 saddle",
    ),
    (
        Color32::from_rgb(70, 125, 190),
        "one-sided separatrix, Ω² > 0: 1 centre, 1 saddle",
    ),
    (
        Color32::from_rgb(120, 215, 205),
        "pendulum, Ω² < 0: 1 centre, 1 saddle",
    ),
    (
        Color32::from_rgb(40, 150, 140),
        "one-sided separatrix, Ω² < 0: 1 centre, 1 saddle",
    ),
    (
        Color32::from_rgb(250, 205, 90),
        "figure eight, Ω² > 0: 2 centres, 2 saddles",
    ),
    (
        Color32::from_rgb(225, 130, 55),
        "tilted eight, Ω² > 0: 2 centres, 2 saddles",
    ),
    (
        Color32::from_rgb(170, 225, 110),
        "double figure eight, Ω² < 0: 2 centres, 2 saddles",
    ),
    (
        Color32::from_rgb(85, 165, 65),
        "tilted double eight, Ω² < 0: 2 centres, 2 saddles",
    ),
];

/// The index in [`CLASSES`] of a regime.
pub(super) fn class(r: &Regime) -> usize {
    if r.potential_constant {
        return 0;
    }
    if r.degenerate > 0 {
        return 1;
    }
    match (r.equilibria(), r.omega_sq_sign, r.symmetric) {
        (_, 0, _) => 2,
        (4, 1, true) => 7,
        (4, 1, false) => 8,
        (4, _, true) => 9,
        (4, _, false) => 10,
        (_, 1, true) => 3,
        (_, 1, false) => 4,
        (_, _, true) => 5,
        _ => 6,
    }
}

/// The colour of a regime's cells.
pub fn regime_color(r: &Regime) -> Color32 {
    CLASSES[class(r)].0
}

/// The legend's name of a regime's colour (the portrait, the sign of Ω², the equilibria).
pub fn regime_label(r: &Regime) -> &'static str {
    CLASSES[class(r)].1
}

/// The colours of the classes in `seen` (a bit per class), each named, and the lines' styles
/// (the symmetric line's where `symmetric`). Each entry (its swatch and its name) is kept
/// whole on one row, so that the rows of a narrow tile wrap between entries and never
/// overlap.
pub(super) fn classes_ui(ui: &mut egui::Ui, seen: u32, symmetric: bool) {
    let side = ui.text_style_height(&egui::TextStyle::Small);
    let square = egui::vec2(side, side);
    for (k, (color, name)) in CLASSES.iter().enumerate() {
        if seen & (1 << k) == 0 {
            continue;
        }
        entry_ui(ui, square, name, |painter, rect| {
            painter.rect_filled(rect, 2.0, *color);
        });
    }
    let lines = [
        ("fold", false, Color32::from_gray(15)),
        ("pitchfork", true, Color32::WHITE),
        ("a = 0: symmetric", true, Color32::from_gray(200)),
    ];
    for (name, dashed, color) in lines.into_iter().take(if symmetric { 3 } else { 2 }) {
        entry_ui(ui, egui::vec2(2.0 * side, side), name, |painter, rect| {
            let y = rect.center().y;
            // A light backing, so that the dark fold line shows on the dark panel.
            painter.rect_filled(rect.shrink2(egui::vec2(0.0, 2.0)), 2.0, CLASSES[8].0);
            let stroke = egui::Stroke::new(2.0, color);
            let (a, b) = (rect.left(), rect.right());
            if dashed {
                let mut x = a;
                while x < b {
                    painter
                        .line_segment([egui::pos2(x, y), egui::pos2((x + 3.0).min(b), y)], stroke);
                    x += 6.0;
                }
            } else {
                painter.line_segment([egui::pos2(a, y), egui::pos2(b, y)], stroke);
            }
        });
    }
    entry_ui(ui, square, "pitchfork point", |painter, rect| {
        let (c, r) = (rect.center(), 0.45 * side);
        painter.add(egui::Shape::convex_polygon(
            vec![
                c + egui::vec2(0.0, -r),
                c + egui::vec2(r, 0.0),
                c + egui::vec2(0.0, r),
                c + egui::vec2(-r, 0.0),
            ],
            Color32::WHITE,
            egui::Stroke::NONE,
        ));
    });
}

/// One legend entry, allocated whole (a wrapping row moves it to the next row entire): a
/// swatch of size `swatch` drawn by `paint`, then `name` in small text, never wrapped.
fn entry_ui(
    ui: &mut egui::Ui,
    swatch: egui::Vec2,
    name: &str,
    paint: impl FnOnce(&egui::Painter, egui::Rect),
) {
    let font = egui::TextStyle::Small.resolve(ui.style());
    let color = ui.visuals().text_color();
    let galley = ui.painter().layout_no_wrap(name.to_owned(), font, color);
    let gap = ui.spacing().item_spacing.x;
    let size = egui::vec2(
        swatch.x + gap + galley.size().x,
        swatch.y.max(galley.size().y),
    );
    let (rect, _) = ui.allocate_exact_size(size, egui::Sense::hover());
    let swatch_rect = egui::Rect::from_min_size(
        egui::pos2(rect.left(), rect.center().y - 0.5 * swatch.y),
        swatch,
    );
    paint(ui.painter(), swatch_rect);
    let text_at = egui::pos2(
        swatch_rect.right() + gap,
        rect.center().y - 0.5 * galley.size().y,
    );
    ui.painter().galley(text_at, galley, color);
}
