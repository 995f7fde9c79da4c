//! A costmap on costmap_2d's topics: `<ns>/costmap` (nav_msgs/OccupancyGrid, latched; the
//! whole grid when it is first sent, when its window moved, and again when someone new
//! subscribed, as costmap_2d sends a new subscriber the whole grid), `<ns>/costmap_updates`
//! (map_msgs/OccupancyGridUpdate: the box that changed) and `<ns>/footprint`
//! (geometry_msgs/PolygonStamped).
use crate::error::Result;
use crate::nav_common::header;
use crate::node::{advertise, advertise_latched};
use crate::publish::SendLogged;
use crate::ros_grid;
use considerate_nav::costmap::GridSend;
use rosrust_msg::{geometry_msgs, map_msgs, nav_msgs};
use std::sync::atomic::{AtomicUsize, Ordering};

pub struct CostmapTopics {
    costmap: rosrust::Publisher<nav_msgs::OccupancyGrid>,
    updates: rosrust::Publisher<map_msgs::OccupancyGridUpdate>,
    footprint: rosrust::Publisher<geometry_msgs::PolygonStamped>,
    frame: String,
    /// costmap subscribers at the last send
    subscribers: AtomicUsize,
}

impl CostmapTopics {
    /// `ns`: e.g. "move_base/global_costmap"; `frame`: the grid's frame.
    pub fn advertise(ns: &str, frame: &str) -> Result<CostmapTopics> {
        Ok(CostmapTopics {
            costmap: advertise_latched(&format!("{ns}/costmap"), 1)?,
            updates: advertise(&format!("{ns}/costmap_updates"), 10)?,
            footprint: advertise(&format!("{ns}/footprint"), 1)?,
            frame: frame.to_string(),
            subscribers: AtomicUsize::new(0),
        })
    }

    /// Did someone subscribe to `costmap` since the last call? (Then the next send must be
    /// the whole grid.)
    pub fn new_subscriber(&self) -> bool {
        let now = self.costmap.subscriber_count();
        self.subscribers.swap(now, Ordering::Relaxed) < now
    }

    pub fn send(&self, g: GridSend, stamp: rosrust::Time) {
        match g {
            GridSend::Full(g) => self.costmap.send_logged(ros_grid(&g, &self.frame, stamp)),
            GridSend::Update { x, y, width, height, data } => {
                self.updates.send_logged(map_msgs::OccupancyGridUpdate {
                    header: header(&self.frame, stamp),
                    x: x as i32,
                    y: y as i32,
                    width: width as u32,
                    height: height as u32,
                    data,
                })
            }
        }
    }

    pub fn send_footprint(&self, corners: &[(f64, f64)], stamp: rosrust::Time) {
        let point =
            |&(x, y): &(f64, f64)| geometry_msgs::Point32 { x: x as f32, y: y as f32, z: 0.0 };
        self.footprint.send_logged(geometry_msgs::PolygonStamped {
            header: header(&self.frame, stamp),
            polygon: geometry_msgs::Polygon { points: corners.iter().map(point).collect() },
        })
    }
}
