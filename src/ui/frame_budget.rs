//! The time a computation filled in over frames (the regime atlas, the Poincaré section) may
//! take in one frame, and what it took in the last one.
//!
//! Where frames are slow anyway (a software rasterizer: 130 ms a frame on SwiftShader), a
//! fixed few milliseconds would make the computation crawl while adding little to the frame:
//! unless a budget was set explicitly, it grows to [`SLOW_FRAME_SHARE`] of the frame's
//! interval, at most [`MAX_BUDGET_S`]. At 60 frames/s that is 1.7 ms, under the default, so
//! nothing changes there.

/// Time such a computation may take in one frame [s] (natively; its slices are shared among
/// the cores).
#[cfg(not(target_arch = "wasm32"))]
pub const FRAME_BUDGET_S: f64 = 0.004;
/// Time such a computation may take in one frame [s] (on the web: one core, frames of
/// ~30 ms).
#[cfg(target_arch = "wasm32")]
pub const FRAME_BUDGET_S: f64 = 0.002;

/// The share of a slow frame's interval the computation may take.
pub const SLOW_FRAME_SHARE: f64 = 0.1;
/// The most a frame's budget grows to on slow frames [s].
pub const MAX_BUDGET_S: f64 = 0.012;

/// A view's time budget per frame and its last frame's work.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameBudget {
    budget_s: f64,
    /// Whether the budget follows slow frames (not once it was set).
    follows_frames: bool,
    last_work_s: f64,
}

impl Default for FrameBudget {
    fn default() -> Self {
        Self {
            budget_s: FRAME_BUDGET_S,
            follows_frames: true,
            last_work_s: 0.0,
        }
    }
}

impl FrameBudget {
    /// The time the computation may take per frame [s] ([`FRAME_BUDGET_S`] unless set).
    pub fn budget_s(&self) -> f64 {
        self.budget_s
    }

    /// Sets the time the computation may take per frame [s] (at least 0.1 ms), whatever the
    /// frames' interval.
    pub fn set_budget_s(&mut self, budget_s: f64) {
        self.budget_s = budget_s.max(1e-4);
        self.follows_frames = false;
    }

    /// The budget for a frame that comes `frame_interval_s` after the last one [s]: the
    /// budget, or on slow frames [`SLOW_FRAME_SHARE`] of the interval (at most
    /// [`MAX_BUDGET_S`]) where it was not set.
    pub fn for_frame_s(&self, frame_interval_s: f64) -> f64 {
        if !self.follows_frames || !frame_interval_s.is_finite() {
            return self.budget_s;
        }
        (SLOW_FRAME_SHARE * frame_interval_s)
            .min(MAX_BUDGET_S)
            .max(self.budget_s)
    }

    /// The time the computation took in the last frame it worked [s].
    pub fn last_work_s(&self) -> f64 {
        self.last_work_s
    }

    /// Records the time this frame's work took [s].
    pub fn worked(&mut self, work_s: f64) {
        self.last_work_s = work_s;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_budget_grows_on_slow_frames_only_unless_set() {
        let b = FrameBudget::default();
        assert_eq!(b.for_frame_s(1.0 / 60.0), FRAME_BUDGET_S);
        assert_eq!(b.for_frame_s(0.08), 0.008_f64.max(FRAME_BUDGET_S));
        assert_eq!(b.for_frame_s(0.5), MAX_BUDGET_S);
        assert_eq!(b.for_frame_s(f64::NAN), FRAME_BUDGET_S);
        let mut set = b;
        set.set_budget_s(5e-4);
        assert_eq!(set.for_frame_s(0.5), 5e-4);
    }
}
