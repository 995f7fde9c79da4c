//! What vision_perception hears: the newest message of each camera topic (naoqi_driver's
//! names, as pepper.launch remaps them) and the tf tree, filled by subscription callbacks;
//! and waiting for the next frame. A frame starts with a new top image; its other messages
//! come on other connections and may still be on their way, so they get a moment before
//! the frame is judged incomplete.

use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::Duration;

use considerate_vision::frame_sync::{Stamps, SyncPolicy};
use considerate_vision::frames::FrameTree;
use rosrust_msg::{sensor_msgs, tf2_msgs};

use crate::error::{Error, Result};
use crate::nav_common::sec;
use crate::vision_io::iso;

/// How long to wait for a new top image before the loop goes round (status, retries).
const WAIT_FOR_TOP: Duration = Duration::from_millis(500);
/// How long the rest of a frame may come after its top image.
const WAIT_FOR_REST: Duration = Duration::from_millis(300);

/// The newest message of each camera topic.
#[derive(Debug, Clone, Default)]
pub struct Frame {
    pub top: Option<sensor_msgs::Image>,
    pub bottom: Option<sensor_msgs::Image>,
    pub depth: Option<sensor_msgs::Image>,
    pub top_info: Option<sensor_msgs::CameraInfo>,
    pub depth_info: Option<sensor_msgs::CameraInfo>,
}

impl Frame {
    pub fn stamps(&self) -> Stamps {
        Stamps {
            top: self.top.as_ref().map(|m| sec(&m.header.stamp)),
            bottom: self.bottom.as_ref().map(|m| sec(&m.header.stamp)),
            depth: self.depth.as_ref().map(|m| sec(&m.header.stamp)),
            top_info: self.top_info.is_some(),
            depth_info: self.depth_info.is_some(),
        }
    }
}

#[derive(Default)]
struct Latest {
    frame: Frame,
    /// A top image came since the last frame was taken.
    fresh: bool,
}

type Shared = Arc<(Mutex<Latest>, Condvar)>;

fn lock(m: &Mutex<Latest>) -> MutexGuard<'_, Latest> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

pub struct CameraInbox {
    shared: Shared,
    _subscribers: Vec<rosrust::Subscriber>,
}

fn subscribe<T: rosrust::Message>(
    shared: &Shared,
    topic: &str,
    store: fn(&mut Latest, T),
) -> Result<rosrust::Subscriber> {
    let s = Arc::clone(shared);
    rosrust::subscribe(topic, 2, move |m: T| {
        let (latest, woken) = &*s;
        store(&mut lock(latest), m);
        woken.notify_one();
    })
    .map_err(|e| Error::ros(format!("subscribe {topic}"), e))
}

impl CameraInbox {
    pub fn subscribe() -> Result<CameraInbox> {
        let s: Shared = Arc::default();
        let subscribers = vec![
            subscribe(&s, "/camera/front/image_raw", |l, m: sensor_msgs::Image| {
                l.frame.top = Some(m);
                l.fresh = true;
            })?,
            subscribe(&s, "/camera/bottom/image_raw", |l, m: sensor_msgs::Image| {
                l.frame.bottom = Some(m)
            })?,
            subscribe(&s, "/camera/depth/image_raw", |l, m: sensor_msgs::Image| {
                l.frame.depth = Some(m)
            })?,
            subscribe(&s, "/camera/front/camera_info", |l, m: sensor_msgs::CameraInfo| {
                l.frame.top_info = Some(m)
            })?,
            subscribe(&s, "/camera/depth/camera_info", |l, m: sensor_msgs::CameraInfo| {
                l.frame.depth_info = Some(m)
            })?,
        ];
        Ok(CameraInbox { shared: s, _subscribers: subscribers })
    }

    /// The next frame: the messages as they are once a new top image has come and the rest
    /// of its frame too (or its time is up); None when no new top image came for a while.
    pub fn next(&self, sync: &SyncPolicy) -> Option<Frame> {
        let (latest, woken) = &*self.shared;
        let l = lock(latest);
        let (l, _) = woken
            .wait_timeout_while(l, WAIT_FOR_TOP, |l| !l.fresh)
            .unwrap_or_else(|e| e.into_inner());
        let (mut l, _) = woken
            .wait_timeout_while(l, WAIT_FOR_REST, |l| l.fresh && !sync.complete(&l.frame.stamps()))
            .unwrap_or_else(|e| e.into_inner());
        if !l.fresh {
            return None;
        }
        l.fresh = false;
        Some(l.frame.clone())
    }
}

/// The tf tree of `/tf` and `/tf_static`, with history (`FrameTree`).
pub struct TfListener {
    tree: Arc<Mutex<FrameTree>>,
    _subscribers: Vec<rosrust::Subscriber>,
}

impl TfListener {
    pub fn subscribe() -> Result<TfListener> {
        let tree: Arc<Mutex<FrameTree>> = Arc::default();
        let mut subscribers = Vec::new();
        for (topic, is_static) in [("/tf", false), ("/tf_static", true)] {
            let t = Arc::clone(&tree);
            let sub = rosrust::subscribe(topic, 100, move |m: tf2_msgs::TFMessage| {
                let mut tree = t.lock().unwrap_or_else(|e| e.into_inner());
                for x in &m.transforms {
                    // A transform that is not finite is no transform: left out.
                    if let Some(i) = iso(&x.transform) {
                        let stamp = sec(&x.header.stamp);
                        tree.set(&x.header.frame_id, &x.child_frame_id, i, stamp, is_static);
                    }
                }
            })
            .map_err(|e| Error::ros(format!("subscribe {topic}"), e))?;
            subscribers.push(sub);
        }
        Ok(TfListener { tree, _subscribers: subscribers })
    }

    pub fn tree(&self) -> MutexGuard<'_, FrameTree> {
        self.tree.lock().unwrap_or_else(|e| e.into_inner())
    }
}
