//! What the perception node says about itself (`VisionStatus`): frames processed and
//! skipped, the frame rate over the last 10 s, the last stage times, whether it can see and
//! why not; and when it tries its models again after a failed load. Time is explicit
//! seconds on a monotonic clock.

use std::collections::VecDeque;

use crate::pipeline::StageTimes;

/// The window of the frame rate, seconds.
pub const FPS_WINDOW_S: f64 = 10.0;
/// Seconds between two tries to load the models.
pub const MODEL_RETRY_S: f64 = 10.0;

/// One status report.
#[derive(Debug, Clone, PartialEq)]
pub struct Report {
    /// The models are loaded.
    pub seeing: bool,
    /// Why the node cannot see, or why the last frame was skipped ("" when it was used).
    pub reason: String,
    pub frames: u32,
    pub skipped: u32,
    pub fps: f32,
    /// The last processed frame's stage times, except `detect_ms`: the last object pass's
    /// (with MultiPose most frames have none; 0 before the first)
    pub times: StageTimes,
    /// The last processed frame's total time, ms
    pub total_ms: f64,
}

#[derive(Debug, Clone, Default)]
pub struct FrameStats {
    frames: u32,
    skipped: u32,
    /// When the frames of the last FPS_WINDOW_S were processed.
    recent: VecDeque<f64>,
    last_reason: String,
    last_times: StageTimes,
    last_detect_ms: f64,
}

impl FrameStats {
    /// Frames processed so far.
    pub fn frames(&self) -> u32 {
        self.frames
    }

    fn forget_before(&mut self, now: f64) {
        while self.recent.front().is_some_and(|t| now - t > FPS_WINDOW_S) {
            self.recent.pop_front();
        }
    }

    /// A frame went through the pipeline at `now`.
    pub fn processed(&mut self, now: f64, times: StageTimes) {
        self.frames += 1;
        self.forget_before(now);
        self.recent.push_back(now);
        self.last_reason.clear();
        self.last_times = times;
        if times.detect_ms > 0.0 {
            self.last_detect_ms = times.detect_ms;
        }
    }

    /// A frame was skipped for `why`.
    pub fn skipped(&mut self, why: String) {
        self.skipped += 1;
        self.last_reason = why;
    }

    /// A frame came while the models are not loaded (the model error is the reason).
    pub fn skipped_unseeing(&mut self) {
        self.skipped += 1;
    }

    /// The report at `now`, with the models' state.
    pub fn report(&mut self, now: f64, models: &ModelRetry) -> Report {
        self.forget_before(now);
        let fps = match (self.recent.front(), self.recent.len()) {
            (Some(first), n) if n >= 2 => ((n - 1) as f64 / (now - first).max(1e-3)) as f32,
            _ => 0.0,
        };
        Report {
            seeing: models.seeing(),
            reason: models.error().map_or_else(|| self.last_reason.clone(), str::to_string),
            frames: self.frames,
            skipped: self.skipped,
            fps,
            times: StageTimes { detect_ms: self.last_detect_ms, ..self.last_times },
            total_ms: self.last_times.total_ms(),
        }
    }
}

/// Whether the models are loaded, when to try loading them again and what to say: a failed
/// load is retried every MODEL_RETRY_S; its error is worth logging only when it differs
/// from the last one.
#[derive(Debug, Clone, Default)]
pub struct ModelRetry {
    loaded: bool,
    last_try: Option<f64>,
    error: Option<String>,
}

impl ModelRetry {
    /// Whether to try at `now` (not loaded, and never tried or the last try MODEL_RETRY_S
    /// ago); a try that is due counts as made.
    pub fn due(&mut self, now: f64) -> bool {
        if self.loaded || self.last_try.is_some_and(|t| now - t < MODEL_RETRY_S) {
            return false;
        }
        self.last_try = Some(now);
        true
    }

    /// The try failed; true when `error` is new (to be logged).
    pub fn failed(&mut self, error: String) -> bool {
        let new = self.error.as_deref() != Some(error.as_str());
        self.error = Some(error);
        new
    }

    pub fn loaded(&mut self) {
        self.loaded = true;
        self.error = None;
    }

    /// The models are loaded and work.
    pub fn seeing(&self) -> bool {
        self.loaded && self.error.is_none()
    }

    /// Why the models are not loaded (None once they are, or before the first try).
    pub fn error(&self) -> Option<&str> {
        self.error.as_deref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_skips_and_the_rate_over_ten_seconds() {
        let mut s = FrameStats::default();
        let mut models = ModelRetry::default();
        assert!(!s.report(0.0, &models).seeing, "not seeing before the models are loaded");
        models.loaded();
        assert_eq!(s.report(0.0, &models).fps, 0.0);
        let times = StageTimes { detect_ms: 20.0, ..Default::default() };
        for k in 0..5 {
            s.processed(k as f64 * 0.5, times);
        }
        s.skipped("stale frame".into());
        let r = s.report(2.0, &models);
        assert_eq!((r.frames, r.skipped, r.reason.as_str()), (5, 1, "stale frame"));
        assert!((r.fps - 2.0).abs() < 1e-6, "{}", r.fps);
        assert_eq!(r.times.detect_ms, 20.0);
        assert!(r.seeing);
        s.processed(2.5, times);
        assert_eq!(s.report(2.5, &models).reason, "", "a processed frame clears the reason");
        // Ten seconds later only the newest frames count; a lone frame has no rate.
        assert_eq!(s.report(12.4, &models).fps, 0.0);
        s.skipped_unseeing();
        let mut missing = ModelRetry::default();
        assert!(missing.due(13.0));
        missing.failed("models missing".into());
        let r = s.report(13.0, &missing);
        assert_eq!((r.seeing, r.reason.as_str(), r.skipped), (false, "models missing", 2));
        assert_eq!(s.frames(), 6);
        // a frame without an object pass reports the last pass's time, and its own total
        let no_objects = StageTimes { keypoints_ms: 7.0, ..Default::default() };
        s.processed(14.0, no_objects);
        let r = s.report(14.0, &models);
        assert_eq!((r.times.detect_ms, r.times.keypoints_ms, r.total_ms), (20.0, 7.0, 7.0));
    }

    #[test]
    fn models_are_retried_every_ten_seconds_and_a_new_error_is_said() {
        let mut m = ModelRetry::default();
        assert!(m.due(0.0));
        assert!(m.failed("missing".into()));
        assert!(!m.due(9.9));
        assert!(m.due(10.0));
        assert!(!m.failed("missing".into()), "the same error again is not news");
        assert!(m.due(20.0));
        assert!(m.failed("corrupt".into()));
        assert_eq!(m.error(), Some("corrupt"));
        assert!(!m.seeing());
        m.loaded();
        assert_eq!(m.error(), None);
        assert!(m.seeing() && !m.due(100.0), "loaded models are not loaded again");
    }
}
