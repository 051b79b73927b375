//! What a screen reader gets from the native app through AccessKit (eframe's `accesskit`
//! feature, native only): each slider's value with its unit ("40 rad/s", read after its
//! label "ω2 [rad/s]"), and each view a node of its own, named after the view and described
//! in words by [`crate::plots::describe`] (the same text the web page's description has).
//! Where AccessKit is off (no screen reader asked for it) nothing here costs anything:
//! egui hands out no node to write.

use eframe::egui;

use super::layout::ViewKind;
use crate::plots::describe::{Description, SectionKind, number};

/// A value with its unit, as a screen reader reads it: "40 rad/s", "60°" (degrees), "0.1"
/// (no unit).
pub fn value_text(value: f64, unit: &str) -> String {
    match unit {
        "" | "(relative)" => number(value),
        "deg" => format!("{}°", number(value)),
        _ => format!("{} {unit}", number(value)),
    }
}

/// Gives the widget of `response` (a slider, a drag value) the value text `text`, which a
/// screen reader reads instead of the bare number.
pub fn set_value_text(response: &egui::Response, text: String) {
    response.ctx.accesskit_node_builder(response.id, |node| {
        node.set_value(text);
    });
}

/// The accessible name of the typed box beside a slider: "ω2 [rad/s], typed".
pub fn typed_label(label: &str) -> String {
    format!("{label}, typed")
}

/// The name of a view's node: its title and "view" ("Phase plane (φ, φ') view"; the 3D view
/// "3D view of the rotor"), apart from its tab's name, the bare title.
pub fn view_label(kind: ViewKind, title: &str) -> String {
    match kind {
        ViewKind::Scene => format!("{title} of the rotor"),
        _ => format!("{title} view"),
    }
}

/// The description of what `kind` shows, from the parts of `description` that it draws
/// (empty for the bookmarks, which are their own buttons).
pub fn view_description(kind: ViewKind, description: &Description) -> String {
    use SectionKind::{Parameters, Portrait, Support, Trajectories};
    let sections: &[SectionKind] = match kind {
        ViewKind::PhasePlane | ViewKind::Potential => &[Portrait, Trajectories],
        ViewKind::TimeSeries => &[Trajectories, Support],
        ViewKind::Scene => &[Support, Parameters],
        ViewKind::LambdaPsi => &[Parameters, Portrait],
        ViewKind::PeriodEnergy | ViewKind::Bifurcation | ViewKind::Atlas | ViewKind::Poincare => {
            &[Portrait]
        }
        ViewKind::Bookmarks => &[],
    };
    description.text_of(sections)
}

/// Describes the view drawn in the `Ui` with id `view_ui_id`, where AccessKit is on; makes
/// `description` (once a frame, for every view) only then.
pub fn describe_view(
    ctx: &egui::Context,
    view_ui_id: egui::Id,
    kind: ViewKind,
    description: &mut Option<Description>,
    make: impl FnOnce() -> Description,
) {
    ctx.accesskit_node_builder(view_ui_id, |node| {
        let d = description.get_or_insert_with(make);
        let text = view_description(kind, d);
        if !text.is_empty() {
            node.set_description(text);
        }
    });
}
