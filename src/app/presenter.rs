//! The lecture being given: its bookmarks, the one last gone to, the parameters morphing
//! smoothly to a bookmark's, what the bookmarks view and the lecture bar ask for, and what
//! the lecture bar shows ([`crate::ui::bookmarks`] draws both).

use super::lecture::{Bookmark, Lecture};
use super::{GyrorotorApp, Settings};
use crate::physics::Params;
use crate::sim::Intent;
use crate::ui::ViewOptions;
use crate::ui::bookmarks::{BookmarkAction, BookmarkEntry, LectureBar};
use crate::ui::export::{ExportFormat, ExportRequest, ExportTarget};

/// How long the parameters take to reach a bookmark's [s].
pub const MORPH_S: f64 = 0.5;

/// The lecture being given (or prepared).
#[derive(Clone, Debug, Default)]
pub(super) struct Presenter {
    /// The bookmarks to step through.
    pub(super) lecture: Lecture,
    /// The bookmark last gone to.
    pub(super) bookmark: Option<usize>,
    /// The parameters on their way to a bookmark's.
    pub(super) morph: Option<Morph>,
    /// Whether the lecture is being given: opened from a link or stepped through. Its bar
    /// then shows in every mode, and the address carries it (`#lecture=…&bookmark=N`).
    pub(super) active: bool,
    /// The lecture's link value, made again only when the lecture changes.
    link_value: Option<(Lecture, String)>,
}

impl Presenter {
    /// What the bookmarks view lists.
    pub(super) fn entries(&self) -> Vec<BookmarkEntry> {
        self.lecture
            .bookmarks
            .iter()
            .map(|b| BookmarkEntry {
                name: b.name.clone(),
                caption: b.caption.clone(),
            })
            .collect()
    }

    /// What the lecture bar shows: the position and the current bookmark's caption.
    pub(super) fn bar(&self) -> LectureBar {
        let caption = self
            .bookmark
            .and_then(|i| self.lecture.bookmarks.get(i))
            .map_or(String::new(), |b| {
                if b.caption.is_empty() {
                    b.name.clone()
                } else {
                    format!("{}: {}", b.name, b.caption)
                }
            });
        LectureBar {
            title: self.lecture.title.clone(),
            count: self.lecture.bookmarks.len(),
            current: self.bookmark,
            caption,
        }
    }

    /// Whether the lecture bar shows: while the lecture is given, or in presentation mode
    /// where there are bookmarks.
    pub(super) fn bar_shown(&self, presentation: bool) -> bool {
        !self.lecture.bookmarks.is_empty() && (self.active || presentation)
    }

    /// The pairs the address carries for the lecture being given (`lecture=…`, the current
    /// `bookmark=N`, 1-based), in its fragment; none where no lecture is given.
    pub(super) fn address_pairs(&mut self) -> Vec<String> {
        if !self.active || self.lecture.bookmarks.is_empty() {
            return Vec::new();
        }
        if self
            .link_value
            .as_ref()
            .is_none_or(|(l, _)| *l != self.lecture)
        {
            let value = self.lecture.to_link_value();
            self.link_value = Some((self.lecture.clone(), value));
        }
        let value = self.link_value.as_ref().map_or("", |(_, v)| v.as_str());
        let mut pairs = vec![format!("lecture={value}")];
        if let Some(i) = self.bookmark {
            pairs.push(format!("bookmark={}", i + 1));
        }
        pairs
    }
}

/// The parameters moving smoothly from one state to a bookmark's.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Morph {
    from: Params,
    to: Params,
    /// egui time when it started [s]; set by the first frame after it was asked for.
    start_s: Option<f64>,
}

impl Morph {
    /// The parameters at egui time `now_s`, and whether they have arrived.
    pub(super) fn at(&mut self, now_s: f64) -> (Params, bool) {
        let start_s = *self.start_s.get_or_insert(now_s);
        let t = ((now_s - start_s) / MORPH_S).clamp(0.0, 1.0);
        if t >= 1.0 {
            return (self.to, true);
        }
        // Smoothstep: no jump in the rate at either end.
        let s = t * t * (3.0 - 2.0 * t);
        let (a, b) = (self.from.values(), self.to.values());
        let mix = |x: f64, y: f64| x + (y - x) * s;
        let values = crate::physics::ParamValues {
            e_m: mix(a.e_m, b.e_m),
            r_m: mix(a.r_m, b.r_m),
            beta_deg: mix(a.beta_deg, b.beta_deg),
            a_m: mix(a.a_m, b.a_m),
            omega2_rad_per_s: mix(a.omega2_rad_per_s, b.omega2_rad_per_s),
            g_m_per_s2: mix(a.g_m_per_s2, b.g_m_per_s2),
            m_kg: mix(a.m_kg, b.m_kg),
            x0_m: mix(a.x0_m, b.x0_m),
        };
        // Each range is an interval, so a mix of two valid values is valid.
        (Params::new(values).unwrap_or(self.to), false)
    }
}

impl GyrorotorApp {
    /// The lecture being given (or prepared).
    pub fn lecture(&self) -> &Lecture {
        &self.presenter.lecture
    }

    /// The bookmark last gone to.
    pub fn current_bookmark(&self) -> Option<usize> {
        self.presenter.bookmark
    }

    /// Whether the parameters are still on their way to a bookmark's.
    pub fn is_morphing(&self) -> bool {
        self.presenter.morph.is_some()
    }

    /// Replaces the lecture (and goes to its first bookmark where `open_first`).
    pub fn set_lecture(&mut self, lecture: Lecture, open_first: bool) {
        self.presenter.lecture = lecture;
        self.presenter.bookmark = None;
        self.presenter.active = false;
        if open_first && !self.presenter.lecture.bookmarks.is_empty() {
            self.go_to_bookmark(0);
        }
    }

    /// Saves the current state as a bookmark after the current one (or at the end).
    pub fn save_bookmark(&mut self, name: &str) {
        let n = self.presenter.lecture.bookmarks.len();
        let at = self.presenter.bookmark.map_or(n, |i| i + 1).min(n);
        let bookmark = Bookmark::of(name, "", &self.link_state());
        self.presenter.lecture.bookmarks.insert(at, bookmark);
        self.presenter.bookmark = Some(at);
    }

    /// Goes to bookmark `index`: its view options, layout, rate and trajectories at once, its
    /// parameters smoothly over [`MORPH_S`] (they arrive exactly). Warnings of a bookmark
    /// that could not be read whole go to the notice line.
    pub fn go_to_bookmark(&mut self, index: usize) {
        let Some(bookmark) = self.presenter.lecture.bookmarks.get(index) else {
            return;
        };
        let (state, warnings) = bookmark.link_state(&Settings::default());
        if !warnings.is_empty() {
            self.post_notice(format!(
                "Bookmark \"{}\": {}.",
                bookmark.name,
                warnings.joined()
            ));
        }
        let target = state.settings;
        // The presentation mode and the theme are the lecturer's display, not the state.
        let (presentation, theme) = (self.view.presentation, self.view.theme);
        self.view = ViewOptions {
            presentation,
            theme,
            ..target.view
        };
        self.pending.push(Intent::SetRate(target.rate));
        self.pending.push(Intent::SetSupport(target.support));
        self.pending.push(Intent::SetDrive(target.drive));
        self.pending.push(Intent::Clear);
        self.pending.extend(
            target
                .initial_conditions
                .iter()
                .copied()
                .map(Intent::AddTrajectory),
        );
        if !target.initial_conditions.is_empty() {
            self.pending.push(Intent::Select(0));
        }
        self.pending.push(Intent::SetRunning(state.running));
        let from = *self.sim.params();
        self.presenter.morph = (from != target.params).then_some(Morph {
            from,
            to: target.params,
            start_s: None,
        });
        self.presenter.bookmark = Some(index);
        self.presenter.active = true;
    }

    /// Blanks the views in `colour`, or brings them back where they are blanked (the same
    /// key, as slide software does; the other blank key changes the colour).
    pub fn toggle_blank(&mut self, colour: super::Blank) {
        self.window.blank = match self.window.blank {
            Some(c) if c == colour => None,
            _ => Some(colour),
        };
    }

    /// Whether the lecture is being given (opened from a link, or a bookmark gone to): its
    /// bar shows in every mode.
    pub fn lecture_active(&self) -> bool {
        self.presenter.active
    }

    /// Makes bookmark `index` the current one without going to its state (a link that
    /// gives the lecture, the bookmark and the state it was at); `false` where there is no
    /// such bookmark.
    pub(super) fn resume_at_bookmark(&mut self, index: usize) -> bool {
        if index >= self.presenter.lecture.bookmarks.len() {
            return false;
        }
        self.presenter.bookmark = Some(index);
        self.presenter.active = true;
        true
    }

    /// Goes to the next (or previous) bookmark, if there is one.
    pub fn step_bookmark(&mut self, forward: bool) {
        let n = self.presenter.lecture.bookmarks.len();
        if n == 0 {
            return;
        }
        let current = self.presenter.bookmark;
        let next = match (current, forward) {
            (None, _) => 0,
            (Some(i), true) => (i + 1).min(n - 1),
            (Some(i), false) => i.saturating_sub(1),
        };
        if Some(next) != current || current.is_none() {
            self.go_to_bookmark(next);
        }
    }

    /// Carries out what the bookmarks view asked for.
    pub(super) fn apply_bookmark_action(&mut self, action: BookmarkAction) {
        use BookmarkAction as A;
        match action {
            A::Open(i) => self.go_to_bookmark(i),
            A::SaveCurrent(name) => self.save_bookmark(&name),
            A::Rename(i, name) => {
                if let Some(b) = self.presenter.lecture.bookmarks.get_mut(i) {
                    b.name = name;
                }
            }
            A::MoveUp(i) => self.presenter.move_up(i),
            A::Delete(i) => self.presenter.delete(i),
            A::LoadBuiltIn => self.set_lecture(Lecture::paper(), true),
            A::ClearAll => self.set_lecture(Lecture::default(), false),
            A::OpenFile => self.exports.ask_open_lecture(),
            A::SaveFile => self.export(ExportRequest {
                target: ExportTarget::Lecture,
                format: ExportFormat::LectureJson,
            }),
        }
    }

    /// The parameters of this frame on their way to a bookmark's (at egui time `now_s`);
    /// returns whether they are still moving.
    pub(super) fn advance_morph(&mut self, now_s: f64) -> bool {
        let Some(morph) = &mut self.presenter.morph else {
            return false;
        };
        let (params, arrived) = morph.at(now_s);
        self.pending.push(Intent::SetParams(params));
        if arrived {
            self.presenter.morph = None;
        }
        !arrived
    }
}

impl Presenter {
    /// Moves bookmark `i` one place up (the current one moving with it).
    fn move_up(&mut self, i: usize) {
        if i == 0 || i >= self.lecture.bookmarks.len() {
            return;
        }
        self.lecture.bookmarks.swap(i - 1, i);
        self.bookmark = self.bookmark.map(|b| match b {
            b if b == i => i - 1,
            b if b == i - 1 => i,
            b => b,
        });
    }

    /// Deletes bookmark `i` (the current one is forgotten where it is deleted).
    fn delete(&mut self, i: usize) {
        if i >= self.lecture.bookmarks.len() {
            return;
        }
        self.lecture.bookmarks.remove(i);
        self.bookmark = match self.bookmark {
            Some(b) if b == i => None,
            Some(b) if b > i => Some(b - 1),
            other => other,
        };
    }
}
