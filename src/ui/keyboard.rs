//! The keyboard in the views (WCAG 2.2, 2.5.7: every click or drag on a plot has a keyboard
//! alternative). A plot view takes the focus by Tab or by a click; while it has it, it keeps
//! the arrow keys (egui would move the focus with them) and reads the keymap's keys for a
//! focused view ([`help::view_presses`]); Escape leaves it (egui's). The app asks
//! [`focused_view`] whether a view has the keyboard (the arrows then go to it, not to the
//! lecture). Also the steps a cursor moves by ([`Step`]) and the ring drawn round whatever
//! has the focus ([`focus_ring`]).

use eframe::egui;

use super::help::{self, CursorKeys};
use super::layout::ViewKind;

/// A cursor crosses the visible range in at least this many steps (at most ten times as
/// many).
const STEPS_PER_RANGE: f64 = 50.0;

/// The step a keyboard cursor moves by along one axis: a power of ten, 10^exponent, so that
/// the values it reaches read as typed ones (0.3, 41, 0.07).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Step {
    /// The step is 10^exponent (in the axis' unit).
    pub exponent: i32,
}

impl Step {
    /// The largest power of ten that crosses `span` (the visible range, in the axis' unit) in
    /// at least 50 steps; 1 for a span that is not a positive finite number.
    pub fn across(span: f64) -> Self {
        let exponent = if span.is_finite() && span > 0.0 {
            (span / STEPS_PER_RANGE).log10().floor()
        } else {
            0.0
        };
        Self {
            // Within f64's exact powers of ten either way (the spans shown are far inside).
            exponent: exponent.clamp(-300.0, 300.0) as i32,
        }
    }

    /// The step (10^exponent).
    pub fn size(self) -> f64 {
        10f64.powi(self.exponent)
    }

    /// `value` moved by `steps` steps, on the step's grid: a value off the grid goes to its
    /// nearest grid point first. Computed as an integer over (or times) a power of ten, so
    /// that 7 steps of 0.1 give 0.7 as typed, not 0.7000000000000001.
    pub fn moved(self, value: f64, steps: f64) -> f64 {
        let scale = 10f64.powi(self.exponent.abs());
        if self.exponent < 0 {
            ((value * scale).round() + steps) / scale
        } else {
            ((value / scale).round() + steps) * scale
        }
    }
}

/// The focused view: its plot's widget id and its kind, kept in egui's memory.
#[derive(Clone, Copy, Debug)]
struct FocusedView {
    id: egui::Id,
    kind: ViewKind,
}

fn focused_view_key() -> egui::Id {
    egui::Id::unique("gyrorotor_focused_view")
}

/// Makes the plot of `response` a keyboard view of `kind`: a click (or the start of a drag)
/// gives it the focus (Tab does anyway: a plot senses clicks, so it is focusable); while it
/// has the focus the arrow keys stay with it. Returns the keys it gets this frame where it
/// has the focus, `None` where it has not.
pub fn plot_keys(response: &egui::Response, kind: ViewKind) -> Option<CursorKeys> {
    if response.clicked_by(egui::PointerButton::Primary)
        || response.drag_started_by(egui::PointerButton::Primary)
    {
        response.request_focus();
    }
    if !response.has_focus() {
        return None;
    }
    let ctx = &response.ctx;
    ctx.memory_mut(|m| {
        m.set_focus_lock_filter(
            response.id,
            egui::EventFilter {
                horizontal_arrows: true,
                vertical_arrows: true,
                tab: false,
                escape: false,
            },
        );
    });
    ctx.data_mut(|d| {
        d.insert_temp(
            focused_view_key(),
            FocusedView {
                id: response.id,
                kind,
            },
        );
    });
    Some(help::view_presses(ctx))
}

/// The view whose plot has the keyboard focus, if one has.
pub fn focused_view(ctx: &egui::Context) -> Option<ViewKind> {
    let focused = ctx.memory(|m| m.focused())?;
    ctx.data(|d| d.get_temp::<FocusedView>(focused_view_key()))
        .filter(|v| v.id == focused)
        .map(|v| v.kind)
}

/// Width of the focus ring [points].
pub const FOCUS_RING_WIDTH: f32 = 2.0;

/// A ring round the widget that has the keyboard focus, on top of its layer, in the theme's
/// selection colour (WCAG 2.4.7, 2.4.11): egui marks a focused button only by a lighter
/// frame, and a plot, a tab or the 3D view not at all. Call once a frame, after the panels.
pub fn focus_ring(ctx: &egui::Context) {
    let Some(id) = ctx.memory(|m| m.focused()) else {
        return;
    };
    let Some(response) = ctx.read_response(id) else {
        return;
    };
    let rect = response.interact_rect;
    if !(rect.is_positive() && rect.is_finite()) {
        return;
    }
    let color = ctx.global_style().visuals.selection.stroke.color;
    ctx.layer_painter(response.layer_id).rect_stroke(
        rect.expand(1.0),
        2.0,
        egui::Stroke::new(FOCUS_RING_WIDTH, color),
        egui::StrokeKind::Outside,
    );
}

#[cfg(test)]
mod tests {
    use super::Step;

    #[test]
    fn steps_are_powers_of_ten_that_cross_the_range_in_50_to_500_steps() {
        for span in [
            0.013,
            1.0,
            2.0 * std::f64::consts::PI,
            49.9,
            50.0,
            80.0,
            3.2e4,
        ] {
            let step = Step::across(span).size();
            let n = span / step;
            assert!(
                (50.0..=500.0).contains(&n),
                "span {span}: step {step}, {n} steps"
            );
        }
        assert_eq!(Step::across(6.4).exponent, -1);
        assert_eq!(Step::across(80.0).exponent, 0);
        assert_eq!(Step::across(f64::NAN).exponent, 0);
    }

    #[test]
    fn moving_lands_on_the_grid_as_typed() {
        let tenth = Step { exponent: -1 };
        assert_eq!(tenth.moved(0.0, 7.0), 0.7);
        assert_eq!(tenth.moved(0.64, 1.0), 0.7);
        assert_eq!(tenth.moved(-0.3, -10.0), -1.3);
        assert_eq!(Step { exponent: 0 }.moved(40.0, 1.0), 41.0);
        assert_eq!(Step { exponent: 1 }.moved(40.0, -10.0), -60.0);
    }
}
