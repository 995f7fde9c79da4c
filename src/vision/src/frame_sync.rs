//! Which camera messages make one frame: the newest top image, the bottom image and the
//! depth image within `sync_slop` of it, and a camera_info for the top and the depth camera;
//! a top image older than `max_age` is stale. The checks come in a fixed order, so a frame
//! set with several problems is always skipped for the same (first) one. Stamps are seconds
//! on the clock that stamps the images (the ROS clock in the node); no I/O here.

use crate::error::{Error, Result};

/// How close the messages of one frame must be, and whether a frame needs depth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SyncPolicy {
    /// Oldest usable top image, seconds (<= 0: any age).
    pub max_age: f64,
    /// Largest stamp difference between the top image and the bottom or depth image.
    pub sync_slop: f64,
    /// Without depth a frame is skipped (true) or processed without positions (false).
    pub require_depth: bool,
}

impl Default for SyncPolicy {
    fn default() -> Self {
        SyncPolicy { max_age: 1.0, sync_slop: 0.15, require_depth: true }
    }
}

/// What has come of each message of a frame: the images' stamps, whether a camera_info has.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Stamps {
    pub top: Option<f64>,
    pub bottom: Option<f64>,
    pub depth: Option<f64>,
    pub top_info: bool,
    pub depth_info: bool,
}

impl SyncPolicy {
    fn near(&self, top: f64, other: Option<f64>) -> bool {
        other.is_some_and(|t| (t - top).abs() <= self.sync_slop)
    }

    /// Every message of the newest top frame is here: no reason to wait for more.
    pub fn complete(&self, s: &Stamps) -> bool {
        let Some(top) = s.top else { return false };
        self.near(top, s.bottom) && self.near(top, s.depth) && s.top_info && s.depth_info
    }

    /// The colour images at `now`: both there, the top one fresh, the bottom one near it.
    pub fn check_colour(&self, s: &Stamps, now: f64) -> Result<()> {
        let top = s.top.ok_or(Error::Missing("top camera image"))?;
        let bottom = s.bottom.ok_or(Error::Missing("bottom camera image yet"))?;
        if self.max_age > 0.0 && now - top > self.max_age {
            return Err(Error::Stale { age: now - top, max_age: self.max_age });
        }
        let dt = (bottom - top).abs();
        if dt > self.sync_slop {
            return Err(Error::ColourOutOfSync { dt, slop: self.sync_slop });
        }
        Ok(())
    }

    /// The depth image and its camera_info are there, the image near the top one.
    pub fn check_depth(&self, s: &Stamps) -> Result<()> {
        let depth = s.depth.ok_or(Error::Missing("depth image"))?;
        if !s.depth_info {
            return Err(Error::Missing("camera_info for the depth camera"));
        }
        let dt = (depth - s.top.unwrap_or(depth)).abs();
        if dt > self.sync_slop {
            return Err(Error::DepthOutOfSync { dt, slop: self.sync_slop });
        }
        Ok(())
    }

    /// The frame's depth part, or why there is none: a problem skips the frame only when
    /// depth is required, else the frame goes on without it.
    pub fn depth_or_skip<T, E>(&self, depth: Result<T, E>) -> Result<Option<T>, E> {
        match depth {
            Ok(d) => Ok(Some(d)),
            Err(e) if self.require_depth => Err(e),
            Err(_) => Ok(None),
        }
    }
}

/// Top and bottom images of one size (width, height), as stitching needs.
pub fn check_sizes(top: (usize, usize), bottom: (usize, usize)) -> Result<()> {
    if top == bottom {
        Ok(())
    } else {
        Err(Error::SizeMismatch { top, bottom })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn all(top: f64) -> Stamps {
        Stamps {
            top: Some(top),
            bottom: Some(top + 0.05),
            depth: Some(top - 0.1),
            top_info: true,
            depth_info: true,
        }
    }

    #[test]
    fn a_frame_is_complete_with_every_message_near_the_top_image() {
        let p = SyncPolicy::default();
        assert!(p.complete(&all(10.0)));
        assert!(!p.complete(&Stamps { depth: Some(9.8), ..all(10.0) }));
        assert!(!p.complete(&Stamps { bottom: None, ..all(10.0) }));
        assert!(!p.complete(&Stamps { depth_info: false, ..all(10.0) }));
        assert!(!p.complete(&Stamps { top: None, ..all(10.0) }));
    }

    #[test]
    fn colour_checks_say_what_is_wrong_first() {
        let p = SyncPolicy::default();
        assert!(p.check_colour(&all(10.0), 10.5).is_ok());
        let say = |s: Stamps, now: f64| p.check_colour(&s, now).unwrap_err().to_string();
        assert_eq!(say(Stamps::default(), 0.0), "no top camera image");
        assert_eq!(say(Stamps { bottom: None, ..all(10.0) }, 30.0), "no bottom camera image yet");
        assert_eq!(
            say(all(10.0), 11.25),
            "stale frame: the top image is 1.25 s old (~max_age 1.00 s)"
        );
        assert_eq!(
            say(Stamps { bottom: Some(10.2), ..all(10.0) }, 10.0),
            "top and bottom images are 0.200 s apart (~sync_slop 0.150 s)"
        );
        // max_age 0: any age
        let any = SyncPolicy { max_age: 0.0, ..p };
        assert!(any.check_colour(&all(10.0), 1e6).is_ok());
    }

    #[test]
    fn depth_problems_skip_the_frame_only_when_depth_is_required() {
        let p = SyncPolicy::default();
        assert!(p.check_depth(&all(10.0)).is_ok());
        let say = |s: Stamps| p.check_depth(&s).unwrap_err().to_string();
        assert_eq!(say(Stamps { depth: None, depth_info: false, ..all(10.0) }), "no depth image");
        assert_eq!(
            say(Stamps { depth_info: false, ..all(10.0) }),
            "no camera_info for the depth camera"
        );
        assert_eq!(
            say(Stamps { depth: Some(10.3), ..all(10.0) }),
            "depth image is 0.300 s from the colour images (~sync_slop 0.150 s)"
        );
        let bad = || p.check_depth(&Stamps { depth: None, ..all(1.0) });
        assert!(p.depth_or_skip(bad()).is_err());
        let optional = SyncPolicy { require_depth: false, ..p };
        assert!(optional.depth_or_skip(bad()).unwrap().is_none());
        assert_eq!(optional.depth_or_skip(Ok::<_, Error>(3)).unwrap(), Some(3));
    }

    #[test]
    fn sizes_must_match() {
        assert!(check_sizes((320, 240), (320, 240)).is_ok());
        assert_eq!(
            check_sizes((320, 240), (160, 120)).unwrap_err().to_string(),
            "top image is 320x240, bottom 160x120: mismatched sizes"
        );
    }
}
