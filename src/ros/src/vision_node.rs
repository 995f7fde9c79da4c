//! vision_perception's state between frames and one frame through the pipeline to its
//! outputs (the node binary wires topics and loops).
use std::time::Instant;

use crate::node::now_s;
use crate::vision_frame::{images, Frames};
use crate::vision_inbox::{Frame, TfListener};
use crate::vision_models::Models;
use crate::vision_outputs::Outputs;
use crate::vision_people_db::PeopleDb;
use crate::vision_reactions::{Now, Reactions};
use crate::vision_settings::{Knowledge, Settings};
use considerate_vision::status::FrameStats;
use considerate_vision::throttle::Throttle;

/// Seconds between two status reports while no frame comes.
pub const STATUS_EVERY_S: f64 = 2.0;

/// The node's state between frames.
pub struct Node {
    pub settings: Settings,
    pub knowledge: Knowledge,
    pub models: Models,
    pub people: PeopleDb,
    pub reactions: Reactions,
    pub outputs: Outputs,
    pub tf: TfListener,
    pub stats: FrameStats,
    /// A bad frame's reason is logged at most once per 5 s.
    pub warnings: Throttle,
    pub said_colocated: bool,
    /// The node's monotonic clock (`wall()`).
    pub clock: Instant,
}

impl Node {
    pub fn wall(&self) -> f64 {
        self.clock.elapsed().as_secs_f64()
    }

    pub fn warn(&mut self, why: &str) {
        if self.warnings.allow(why, self.wall()) {
            rosrust::ros_warn!("vision_perception: frame skipped: {why}");
        }
    }

    pub fn status(&mut self) {
        let report = self.stats.report(self.wall(), &self.models.retry);
        self.outputs.status(&report);
    }

    /// One frame through the pipeline, its results out; a bad one skipped, saying why.
    pub fn perceive(&mut self, f: &Frame) {
        let Some(p) = self.models.perception.as_mut() else {
            self.stats.skipped_unseeing();
            return;
        };
        let frames = Frames {
            tf: &self.tf,
            map_frame: &self.settings.map_frame,
            said_colocated: &mut self.said_colocated,
        };
        let k = &self.knowledge;
        let result = images(f, &self.settings.sync, now_s(), frames).and_then(|i| {
            let known = self.people.known().shirts();
            Ok(p.process(&i.top, &i.bottom, i.depth_view().as_ref(), known, &|id| k.node_xy(id))?)
        });
        let r = match result {
            Ok(r) => r,
            Err(e) => {
                let why = e.to_string();
                self.stats.skipped(why.clone());
                self.warn(&why);
                return self.status();
            }
        };
        self.stats.processed(self.wall(), r.times);
        let header = f.top.as_ref().map(|m| m.header.clone()).unwrap_or_default();
        if let Err(e) = self.outputs.frame(&r, &header, self.stats.frames()) {
            self.warn(&e.to_string());
        }
        let now =
            Now { ros: now_s(), wall: self.wall(), minute_of_day: self.settings.minute_now() };
        self.reactions.act(&r, &mut self.people, &self.outputs, &now);
        self.status();
    }
}
