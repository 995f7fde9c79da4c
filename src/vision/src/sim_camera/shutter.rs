//! When the simulated head cameras take a frame and what they render. The rate is one of
//! the wall clock (the CPU a frame takes is real, whatever the simulated clock's speed-up),
//! a frame that falls behind (a slow render, a suspended process) starts the count again
//! from now instead of catching up in a burst, and only the cameras somebody listens to are
//! rendered. Time is explicit seconds on a monotonic clock.

use super::*;

use crate::image::{DepthImage, RgbImage};

/// The fastest camera rate, Hz.
pub const MAX_RATE_HZ: f64 = 30.0;
/// Without a pose after this many seconds, say so (once).
pub const NO_POSE_WARNING_S: f64 = 5.0;
/// Seconds between two reports of the render times.
pub const REPORT_S: f64 = 60.0;

/// The cameras' clock and counters.
#[derive(Debug, Clone)]
pub struct Shutter {
    period: f64,
    next: f64,
    warned_no_pose: bool,
    frames: u64,
    render_s: f64,
    last_report: f64,
}

/// What the render-time report says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderReport {
    pub frames: u64,
    /// Mean milliseconds to render one frame (every camera rendered for it).
    pub mean_ms: f64,
}

impl Shutter {
    /// `rate_hz` frames per second from `now`; None unless the rate is in (0, MAX_RATE_HZ].
    pub fn new(rate_hz: f64, now: f64) -> Option<Shutter> {
        (rate_hz > 0.0 && rate_hz <= MAX_RATE_HZ).then(|| Shutter {
            period: 1.0 / rate_hz,
            next: now,
            warned_no_pose: false,
            frames: 0,
            render_s: 0.0,
            last_report: now,
        })
    }

    /// Seconds to wait at `now` before the next frame is due.
    pub fn wait(&self, now: f64) -> f64 {
        (self.next - now).max(0.0)
    }

    /// The frame due is being taken at `now`: the next one is a period after it was due,
    /// or `now` when that is past already.
    pub fn open(&mut self, now: f64) {
        self.next = (self.next + self.period).max(now);
    }

    /// No pose to render from at `now`; true the one time that is worth a warning.
    pub fn no_pose(&mut self, now: f64) -> bool {
        if self.warned_no_pose || now - self.last_report <= NO_POSE_WARNING_S {
            return false;
        }
        self.warned_no_pose = true;
        true
    }

    /// The number of the frame to render next (its noise seeds come from it).
    pub fn frame(&self) -> u64 {
        self.frames
    }

    /// A frame was rendered in `render_s` seconds, at `now`; the report when one is due.
    pub fn rendered(&mut self, render_s: f64, now: f64) -> Option<RenderReport> {
        self.frames += 1;
        self.render_s += render_s;
        if now - self.last_report <= REPORT_S {
            return None;
        }
        self.last_report = now;
        Some(RenderReport {
            frames: self.frames,
            mean_ms: 1000.0 * self.render_s / self.frames as f64,
        })
    }
}

/// Which cameras somebody listens to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Wanted {
    pub top: bool,
    pub bottom: bool,
    pub depth: bool,
}

/// One frame of the cameras that were wanted.
#[derive(Debug, Clone)]
pub struct Shots {
    pub top: Option<RgbImage>,
    pub bottom: Option<RgbImage>,
    pub depth: Option<DepthImage>,
}

/// Frame `n` from the robot at `pose`: each wanted camera rendered, with noise seeds of
/// its own (3n + 1, 3n + 2, 3n + 3 for top, bottom, depth), so a frame rendered again is
/// the same.
pub fn shoot(scene: &Scene, rig: &Rig, pose: &Pose2, n: u64, wanted: Wanted) -> Shots {
    let base = pose.isometry();
    let seed = n as i64 * 3;
    let colour =
        |c: &Camera, k: i64| scene.render_colour(&c.k, &(base * c.optical_in_base), seed + k);
    Shots {
        top: wanted.top.then(|| colour(&rig.top, 1)),
        bottom: wanted.bottom.then(|| colour(&rig.bottom, 2)),
        depth: wanted.depth.then(|| {
            scene.render_depth(&rig.depth.k, &(base * rig.depth.optical_in_base), seed + 3)
        }),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rate_is_kept_without_bursts() {
        assert!(Shutter::new(0.0, 0.0).is_none() && Shutter::new(31.0, 0.0).is_none());
        let mut s = Shutter::new(2.0, 100.0).unwrap();
        assert_eq!(s.wait(100.0), 0.0);
        s.open(100.0);
        assert!((s.wait(100.1) - 0.4).abs() < 1e-9);
        s.open(100.5);
        // A render that took 3 s: the next frame is now, not six frames at once.
        s.open(103.5);
        assert_eq!(s.wait(103.5), 0.0);
        s.open(103.5);
        assert!((s.wait(103.5) - 0.5).abs() < 1e-9);
    }

    #[test]
    fn no_pose_is_said_once_after_five_seconds_and_render_times_every_minute() {
        let mut s = Shutter::new(2.0, 0.0).unwrap();
        assert!(!s.no_pose(4.0));
        assert!(s.no_pose(5.5));
        assert!(!s.no_pose(6.0));
        assert_eq!(s.frame(), 0);
        assert_eq!(s.rendered(0.02, 10.0), None);
        assert_eq!(s.rendered(0.04, 60.5), Some(RenderReport { frames: 2, mean_ms: 30.0 }));
        assert_eq!(s.rendered(0.03, 61.0), None);
        assert_eq!(s.frame(), 3);
    }

    #[test]
    fn only_wanted_cameras_are_rendered_and_a_frame_again_is_the_same() {
        let mut g = considerate_map::OccupancyGrid::new(40, 40, 0.1, [0.0, 0.0, 0.0], 0);
        for i in 0..40 {
            let k = g.index(i, 39);
            g.data[k] = 100;
        }
        let scene = Scene::new(g);
        let rig = Rig::pepper();
        let pose = Pose2::new(2.0, 1.0, std::f64::consts::FRAC_PI_2);
        let wanted = Wanted { top: true, bottom: false, depth: true };
        let a = shoot(&scene, &rig, &pose, 7, wanted);
        assert!(a.top.is_some() && a.bottom.is_none() && a.depth.is_some());
        let b = shoot(&scene, &rig, &pose, 7, wanted);
        assert_eq!(a.top, b.top);
        assert_eq!(a.depth, b.depth);
    }
}
