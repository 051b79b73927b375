//! Where a frame's time goes, as the web page reports it (`window.gyrorotor.timing()`, the
//! means since its previous call): the
//! interval between frames against eframe's `cpu_usage` (the main thread's time for the frame:
//! the app's `logic` and `ui`, egui's tessellation and the painter's WebGL calls) and against
//! the app's own part of it. What the interval holds beyond `cpu_usage` is time the main
//! thread waited: for the browser's next animation frame or for the GPU (on a software
//! rasterizer such as SwiftShader, the drawing itself).
//!
//! Plain data and arithmetic, so it is tested natively; the web front end feeds it.

use std::collections::VecDeque;

/// Frames the summary averages over (the newest).
pub const WINDOW_FRAMES: usize = 600;

/// One frame's times [ms].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameSample {
    /// From this frame's start to the next one's [ms].
    pub interval_ms: f64,
    /// eframe's `cpu_usage` for this frame: logic, ui, tessellation and paint [ms].
    pub cpu_ms: f64,
    /// The app's `logic` and `ui` (building the widgets and plot items) [ms].
    pub app_ms: f64,
}

/// Means over the last frames [ms], and the frame rate they give.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct TimingSummary {
    /// Frames averaged over.
    pub frames: usize,
    /// Frames per second: 1000 / `interval_ms`.
    pub frames_per_s: f64,
    /// Mean interval between frame starts [ms].
    pub interval_ms: f64,
    /// Mean of eframe's `cpu_usage` [ms].
    pub cpu_usage_ms: f64,
    /// Mean time of the app's `logic` + `ui` [ms].
    pub app_ms: f64,
    /// Mean `cpu_usage` − app: egui's end of frame, tessellation and the painter [ms].
    pub tessellate_paint_ms: f64,
    /// Mean interval − `cpu_usage`: waiting for the animation frame or the GPU [ms].
    pub wait_ms: f64,
}

/// A rolling record of the last [`WINDOW_FRAMES`] frames.
#[derive(Clone, Debug, Default)]
pub struct FrameTimings {
    samples: VecDeque<FrameSample>,
    /// The previous frame's start and app time, waiting for its `cpu_usage` and its end
    /// [ms, ms].
    pending: Option<(f64, f64)>,
}

impl FrameTimings {
    /// Records a frame that started at `start_ms` (any fixed origin) and whose app part took
    /// `app_ms`; `previous_cpu_ms` is eframe's `cpu_usage` of the previous frame (what
    /// `Frame::info` holds during this one; `None` before it is known).
    pub fn record(&mut self, start_ms: f64, app_ms: f64, previous_cpu_ms: Option<f64>) {
        if let (Some((previous_start_ms, previous_app_ms)), Some(cpu_ms)) =
            (self.pending, previous_cpu_ms)
        {
            let interval_ms = start_ms - previous_start_ms;
            if interval_ms > 0.0 {
                self.push(FrameSample {
                    interval_ms,
                    cpu_ms,
                    app_ms: previous_app_ms,
                });
            }
        }
        self.pending = Some((start_ms, app_ms));
    }

    /// Forgets the frames so far (e.g. before a measurement, or after the app went idle: an
    /// idle gap is no frame interval).
    pub fn clear(&mut self) {
        self.samples.clear();
        self.pending = None;
    }

    fn push(&mut self, sample: FrameSample) {
        if self.samples.len() == WINDOW_FRAMES {
            self.samples.pop_front();
        }
        self.samples.push_back(sample);
    }

    /// The means over the recorded frames (all zero before two frames), then starts anew.
    pub fn take_summary(&mut self) -> TimingSummary {
        let summary = self.summary();
        let pending = self.pending;
        self.clear();
        self.pending = pending;
        summary
    }

    /// The means over the recorded frames (all zero before two frames).
    pub fn summary(&self) -> TimingSummary {
        let n = self.samples.len();
        if n == 0 {
            return TimingSummary::default();
        }
        let mean = |f: fn(&FrameSample) -> f64| self.samples.iter().map(f).sum::<f64>() / n as f64;
        let interval_ms = mean(|s| s.interval_ms);
        let cpu_usage_ms = mean(|s| s.cpu_ms);
        let app_ms = mean(|s| s.app_ms);
        TimingSummary {
            frames: n,
            frames_per_s: 1000.0 / interval_ms,
            interval_ms,
            cpu_usage_ms,
            app_ms,
            tessellate_paint_ms: cpu_usage_ms - app_ms,
            wait_ms: interval_ms - cpu_usage_ms,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_split_adds_up_to_the_interval() {
        let mut t = FrameTimings::default();
        // Frames every 50 ms; each used 30 ms of CPU, 10 of them in the app.
        t.record(0.0, 10.0, None);
        for k in 1..=5 {
            t.record(50.0 * f64::from(k), 10.0, Some(30.0));
        }
        let s = t.summary();
        assert_eq!(s.frames, 5);
        assert!((s.frames_per_s - 20.0).abs() < 1e-12);
        assert!((s.interval_ms - 50.0).abs() < 1e-12);
        assert!((s.tessellate_paint_ms - 20.0).abs() < 1e-12);
        assert!((s.wait_ms - 20.0).abs() < 1e-12);
        assert!((s.app_ms + s.tessellate_paint_ms + s.wait_ms - s.interval_ms).abs() < 1e-12);
    }

    #[test]
    fn it_keeps_the_newest_window_and_forgets_on_clear() {
        let mut t = FrameTimings::default();
        for k in 0..(WINDOW_FRAMES + 20) {
            // The first frames are slow (100 ms), the last WINDOW_FRAMES fast (10 ms).
            let start = if k <= 10 {
                100.0 * k as f64
            } else {
                1000.0 + 10.0 * (k - 10) as f64
            };
            t.record(start, 1.0, Some(2.0));
        }
        let s = t.summary();
        assert_eq!(s.frames, WINDOW_FRAMES);
        assert!((s.interval_ms - 10.0).abs() < 1e-9, "{s:?}");
        t.clear();
        assert_eq!(t.summary(), TimingSummary::default());
        // After a clear the first frame only opens an interval.
        t.record(5000.0, 1.0, Some(2.0));
        assert_eq!(t.summary().frames, 0);
    }
}
