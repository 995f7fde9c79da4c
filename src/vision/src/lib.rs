//! Visual perception of Considerate, without ROS (thesis Section 3.2):
//! stitching the two head cameras, YOLO detection and MoveNet keypoints through
//! ONNX Runtime, and the heuristics on top: where a person is (localization),
//! who it is (shirt colours, Algorithm 3-1) and what they are doing
//! (Algorithms 3-2, 3-3). ROS nodes (src/ros) adapt messages to these types.

pub mod activity;
pub mod centernet;
pub mod coco;
pub mod cv;
pub mod detector;
pub mod enrolment;
pub mod error;
pub mod eval;
pub mod files;
pub mod frame_sync;
pub mod frames;
pub mod geometry;
pub mod identify;
pub mod image;
pub mod known_people;
pub mod localize;
pub mod models;
pub mod multipose;
pub mod object_rate;
pub mod photo_eval;
pub mod pipeline;
pub mod pose;
pub mod posture;
pub mod reactions;
pub mod rooms;
pub mod runtime;
pub mod schedule;
pub mod second_look;
pub mod selfgen;
pub mod sim_camera;
pub mod sim_localization;
pub mod sim_people;
pub mod skeleton;
pub mod status;
pub mod stitch;
pub mod throttle;

pub use error::{Error, Result};
