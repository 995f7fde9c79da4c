//! sim_cameras' camera topics, as naoqi_driver publishes them and pepper.launch remaps them:
//! `/camera/{front,bottom,depth}/image_raw` and their camera_info, each frame's messages
//! stamped alike and in the optical frames robot_state_publisher connects to base_footprint.

use considerate_vision::sim_camera::shutter::{Shots, Wanted};
use considerate_vision::sim_camera::{Camera, Rig};
use rosrust_msg::{sensor_msgs, std_msgs};

use crate::error::Result;
use crate::node::advertise;
use crate::publish::SendLogged;
use crate::vision_io::{camera_info_msg, depth_to_msg, rgb_to_msg, DepthEncoding};

type Image = rosrust::Publisher<sensor_msgs::Image>;
type Info = rosrust::Publisher<sensor_msgs::CameraInfo>;

pub struct CameraPubs {
    top: (Image, Info),
    bottom: (Image, Info),
    depth: (Image, Info),
    depth_encoding: DepthEncoding,
}

fn pair(camera: &str) -> Result<(Image, Info)> {
    Ok((
        advertise(&format!("/camera/{camera}/image_raw"), 2)?,
        advertise(&format!("/camera/{camera}/camera_info"), 2)?,
    ))
}

fn header(frame: &str, stamp: rosrust::Time) -> std_msgs::Header {
    std_msgs::Header { seq: 0, stamp, frame_id: frame.to_string() }
}

fn info(p: &Info, c: &Camera, frame: &str, stamp: rosrust::Time) {
    p.send_logged(camera_info_msg(&c.k, header(frame, stamp)));
}

impl CameraPubs {
    pub fn advertise(depth_encoding: DepthEncoding) -> Result<CameraPubs> {
        Ok(CameraPubs {
            top: pair("front")?,
            bottom: pair("bottom")?,
            depth: pair("depth")?,
            depth_encoding,
        })
    }

    /// The cameras somebody listens to.
    pub fn wanted(&self) -> Wanted {
        Wanted {
            top: self.top.0.subscriber_count() > 0,
            bottom: self.bottom.0.subscriber_count() > 0,
            depth: self.depth.0.subscriber_count() > 0,
        }
    }

    /// One frame, every message stamped `stamp` (when its pose was). The top image goes
    /// last: vision_perception takes a frame when its top image comes.
    pub fn publish(&self, shots: Shots, rig: &Rig, stamp: rosrust::Time) {
        if let Some(d) = shots.depth {
            let frame = "CameraDepth_optical_frame";
            info(&self.depth.1, &rig.depth, frame, stamp);
            self.depth.0.send_logged(depth_to_msg(&d, self.depth_encoding, header(frame, stamp)));
        }
        if let Some(img) = shots.bottom {
            let frame = "CameraBottom_optical_frame";
            info(&self.bottom.1, &rig.bottom, frame, stamp);
            self.bottom.0.send_logged(rgb_to_msg(&img, header(frame, stamp)));
        }
        if let Some(img) = shots.top {
            let frame = "CameraTop_optical_frame";
            info(&self.top.1, &rig.top, frame, stamp);
            self.top.0.send_logged(rgb_to_msg(&img, header(frame, stamp)));
        }
    }
}
