//! What vision_perception publishes: each frame's detections, skeletons and per-person
//! percepts, the annotated image (on `/considerate/vision/image`, and as PNG files only when
//! `~debug_image_dir` asks for them), its status (latched) and what the robot says.

use std::path::PathBuf;

use considerate_vision::cv::{annotate, write_png};
use considerate_vision::pipeline::FrameResult;
use considerate_vision::status::Report;
use rosrust_msg::considerate_msgs::{BoundingBoxes, PersonPercepts, Skeletons, VisionStatus};
use rosrust_msg::{sensor_msgs, std_msgs};

use crate::error::{Error, Result};
use crate::node::{advertise, advertise_latched};
use crate::publish::SendLogged;
use crate::vision_io::rgb_to_msg;
use crate::vision_percepts::{box_msg, percept_msgs, skeleton_msgs, status_msg};
use crate::vision_settings::Settings;

pub struct Outputs {
    detections: rosrust::Publisher<BoundingBoxes>,
    skeletons: rosrust::Publisher<Skeletons>,
    people: rosrust::Publisher<PersonPercepts>,
    image: rosrust::Publisher<sensor_msgs::Image>,
    status: rosrust::Publisher<VisionStatus>,
    say: rosrust::Publisher<std_msgs::String>,
    /// The frame the percepts' positions are in.
    map_frame: String,
    publish_image: bool,
    debug_image_dir: Option<PathBuf>,
}

impl Outputs {
    /// Advertise every topic; make `~debug_image_dir` (and say that images go there).
    pub fn advertise(s: &Settings) -> Result<Outputs> {
        let debug_image_dir = s.debug_image_dir.clone();
        if let Some(d) = &debug_image_dir {
            std::fs::create_dir_all(d)
                .map_err(|e| Error::io(format!("~debug_image_dir {}", d.display()), e))?;
            rosrust::ros_warn!(
                "vision_perception: ~debug_image_dir is set: annotated camera frames are written to {}",
                d.display()
            );
        }
        Ok(Outputs {
            detections: advertise("/considerate/vision/detections", 10)?,
            skeletons: advertise("/considerate/vision/skeletons", 10)?,
            people: advertise("/considerate/vision/people", 10)?,
            image: advertise("/considerate/vision/image", 2)?,
            status: advertise_latched("/considerate/vision/status", 10)?,
            say: advertise("/considerate/say", 10)?,
            map_frame: s.map_frame.clone(),
            publish_image: s.publish_image,
            debug_image_dir,
        })
    }

    /// One frame's results (`header`: the top image's); frame number `n` names its PNG.
    /// Err: the annotated image could not be drawn or written (the results are out).
    pub fn frame(&self, r: &FrameResult, header: &std_msgs::Header, n: u32) -> Result<()> {
        let det_header =
            std_msgs::Header { seq: 0, stamp: header.stamp, frame_id: header.frame_id.clone() };
        self.detections.send_logged(BoundingBoxes {
            header: det_header.clone(),
            image_header: header.clone(),
            bounding_boxes: r.detections.iter().map(box_msg).collect(),
        });
        self.skeletons.send_logged(Skeletons { header: det_header, skeletons: skeleton_msgs(r) });
        self.people.send_logged(PersonPercepts {
            header: std_msgs::Header {
                seq: 0,
                stamp: header.stamp,
                frame_id: self.map_frame.clone(),
            },
            people: percept_msgs(r),
        });
        if !self.publish_image && self.debug_image_dir.is_none() {
            return Ok(());
        }
        let img = annotate(r).map_err(|e| Error::message("annotated image", e))?;
        if self.publish_image {
            self.image.send_logged(rgb_to_msg(&img, header.clone()));
        }
        if let Some(dir) = &self.debug_image_dir {
            write_png(&dir.join(format!("frame_{n:06}.png")), &img)
                .map_err(|e| Error::message("~debug_image_dir", e))?;
        }
        Ok(())
    }

    pub fn status(&self, report: &Report) {
        self.status.send_logged(status_msg(report, rosrust::now()));
    }

    pub fn say(&self, text: &str) {
        self.say.send_logged(std_msgs::String { data: text.to_string() });
    }
}
