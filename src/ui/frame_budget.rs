//! The time a computation filled in over frames (the regime atlas, the Poincaré section) may
//! take in one frame, and what it took in the last one.

/// Time such a computation may take in one frame [s] (natively; its slices are shared among
/// the cores).
#[cfg(not(target_arch = "wasm32"))]
pub const FRAME_BUDGET_S: f64 = 0.004;
/// Time such a computation may take in one frame [s] (on the web: one core, frames of
/// ~30 ms).
#[cfg(target_arch = "wasm32")]
pub const FRAME_BUDGET_S: f64 = 0.002;

/// A view's time budget per frame and its last frame's work.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameBudget {
    budget_s: f64,
    last_work_s: f64,
}

impl Default for FrameBudget {
    fn default() -> Self {
        Self {
            budget_s: FRAME_BUDGET_S,
            last_work_s: 0.0,
        }
    }
}

impl FrameBudget {
    /// The time the computation may take per frame [s] ([`FRAME_BUDGET_S`] unless set).
    pub fn budget_s(&self) -> f64 {
        self.budget_s
    }

    /// Sets the time the computation may take per frame [s] (at least 0.1 ms).
    pub fn set_budget_s(&mut self, budget_s: f64) {
        self.budget_s = budget_s.max(1e-4);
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
