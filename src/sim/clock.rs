//! The fixed-step clock: turns wall time and playback rate into a whole number of physics
//! steps, so that a trajectory does not depend on the frame rate or the playback rate.

/// The physics step of the live simulation [s]. The fourth-order force-gradient integrator
/// at 1 ms keeps the relative energy error below 1e-12 for the presets' orbits (periods ~1 s).
pub const DT_S: f64 = 1e-3;

/// Most steps one frame may take (a stalled frame must not freeze the app catching up):
/// 0.25 s of physics time at ×8 playback.
pub const MAX_STEPS_PER_FRAME: u64 = 2_000;

/// Playback rates offered, slowest first (×1/8 … ×8).
pub const RATES: [f64; 7] = [0.125, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0];

/// Accumulates scaled wall time and pays it out in whole steps of [`DT_S`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Clock {
    /// Physics time owed but not yet stepped [s], in [0, DT_S).
    owed_s: f64,
    /// Playback rate (physics seconds per wall second), one of [`RATES`].
    pub rate: f64,
}

impl Default for Clock {
    fn default() -> Self {
        Self {
            owed_s: 0.0,
            rate: 1.0,
        }
    }
}

impl Clock {
    /// Steps to take for `wall_dt_s` seconds of wall time at the current rate.
    /// Negative or non-finite frame times count as zero.
    pub fn steps_for(&mut self, wall_dt_s: f64) -> u64 {
        let dt = if wall_dt_s.is_finite() && wall_dt_s > 0.0 {
            wall_dt_s
        } else {
            0.0
        };
        self.owed_s += dt * self.rate;
        // The small tolerance keeps e.g. 1/60 s × 60 frames from ending one step short.
        let steps = ((self.owed_s + 1e-9 * DT_S) / DT_S).floor();
        let steps = if steps > 0.0 { steps as u64 } else { 0 };
        self.owed_s = (self.owed_s - steps as f64 * DT_S).max(0.0);
        if steps > MAX_STEPS_PER_FRAME {
            self.owed_s = 0.0;
            return MAX_STEPS_PER_FRAME;
        }
        steps
    }

    /// Forgets owed time (after a pause or a reset).
    pub fn reset(&mut self) {
        self.owed_s = 0.0;
    }
}

/// The playback rate one notch faster (`faster = true`) or slower than `rate`.
pub fn next_rate(rate: f64, faster: bool) -> f64 {
    let i = RATES
        .iter()
        .position(|&r| r >= rate)
        .unwrap_or(RATES.len() - 1);
    let j = if faster {
        (i + 1).min(RATES.len() - 1)
    } else {
        i.saturating_sub(1)
    };
    RATES[j]
}
