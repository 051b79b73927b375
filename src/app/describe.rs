//! When the page's text description and its live announcements change (the web page's
//! screen-reader support; README "Screen readers"): [`Announcer`] turns the
//! [`Description`] of each frame into what the page writes, and when.
//!
//! - The **description** (every section, with its numbers) is rewritten at once where a
//!   section's key changed, else at most every [`NUMBERS_EVERY_S`] while its numbers move
//!   (a slider dragged changes them every frame).
//! - The **announcement** (the page's `aria-live="polite"` region) is rewritten only where a
//!   section's key changed: it then holds the sections whose key changed. A pitchfork crossed
//!   while ω2 is dragged is announced once, when it is crossed; dragging on within the same
//!   portrait announces nothing. The first update announces every section (the page's
//!   summary on opening).
//!
//! The description is made at most every [`DESCRIBE_EVERY_S`] (each trajectory's period is
//! a quadrature): a transition is announced within that time.
//!
//! Pure and platform-independent: the page (`src/web.rs`) calls it each frame with the
//! frame's time; tests call it natively.

use crate::plots::describe::{Description, SectionKind};
use crate::sim::Sim;

/// The description is made again at most this often [s].
pub const DESCRIBE_EVERY_S: f64 = 0.1;
/// Numbers that change without a transition are rewritten at most this often [s] (twice a
/// second: a screen reader's user reading the description meets numbers that are at most
/// this old, and the page does not rewrite its text every frame).
pub const NUMBERS_EVERY_S: f64 = 0.5;

/// What the page writes this frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Update {
    /// The description's paragraphs to write (each section's name and text), where due.
    pub description: Option<Vec<(&'static str, String)>>,
    /// The live region's new text, where a section's key changed.
    pub announcement: Option<String>,
    /// Call again after this long [s] even if nothing else asks for a frame: this frame's
    /// changes were not described yet (made too soon after the last description), or numbers
    /// wait for their turn to be written.
    pub again_in_s: Option<f64>,
}

/// Decides, frame by frame, what the page's description and live region say.
#[derive(Clone, Debug, Default)]
pub struct Announcer {
    /// The last description made, and when [s].
    last: Option<Description>,
    made_at_s: f64,
    /// The description last written to the page, and when [s].
    written: Option<Description>,
    written_at_s: f64,
}

impl Announcer {
    /// What to write at time `now_s` [s] (any monotonic clock: the frame's time).
    pub fn update(&mut self, sim: &Sim, now_s: f64) -> Update {
        let since_made_s = now_s - self.made_at_s;
        if self.last.is_some() && since_made_s < DESCRIBE_EVERY_S {
            return Update {
                again_in_s: Some(DESCRIBE_EVERY_S - since_made_s),
                ..Update::default()
            };
        }
        let description = Description::of(sim);
        self.made_at_s = now_s;
        self.last = Some(description.clone());
        self.next(description, now_s)
    }

    /// What to write for a description made at `now_s`.
    fn next(&mut self, description: Description, now_s: f64) -> Update {
        let changed: Vec<SectionKind> = match &self.written {
            None => SectionKind::ALL.to_vec(),
            Some(old) => SectionKind::ALL
                .into_iter()
                .filter(|&k| old.section(k).key != description.section(k).key)
                .collect(),
        };
        let numbers_moved = self.written.as_ref() != Some(&description);
        let due =
            !changed.is_empty() || (numbers_moved && now_s - self.written_at_s >= NUMBERS_EVERY_S);
        if !due {
            return Update {
                again_in_s: numbers_moved.then_some(NUMBERS_EVERY_S - (now_s - self.written_at_s)),
                ..Update::default()
            };
        }
        let announcement = (!changed.is_empty()).then(|| description.text_of(&changed));
        let paragraphs = description
            .sections
            .iter()
            .map(|s| (s.kind.name(), s.text.clone()))
            .collect();
        self.written = Some(description);
        self.written_at_s = now_s;
        Update {
            description: Some(paragraphs),
            announcement,
            again_in_s: None,
        }
    }

    /// The description last made (`None` before the first update).
    pub fn description(&self) -> Option<&Description> {
        self.last.as_ref()
    }
}
