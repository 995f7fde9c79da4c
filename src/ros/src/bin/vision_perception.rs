//! Visual perception node (thesis Section 3.2, Fig. 3-7): Pepper's top and
//! bottom camera images (naoqi_driver's names, remapped by pepper.launch), the
//! depth image and camera_info in; detections (darknet_ros-shaped), OpenPose-18
//! skeletons, per-person results (location, identity, activity) and an
//! annotated image out. Identified people's locations and activities go to the
//! Human database (verbal_perception owns it); the robot's own suggestions
//! (reading -> music, off schedule -> reminder) go to the task planner.
//!
//! Everything is checked: a bad frame is skipped with a warning naming why, a
//! missing or corrupt model leaves the node up, publishing `seeing: false` with
//! the reason on /considerate/vision/status and retrying. No image is written to disk unless
//! ~debug_image_dir is set.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use considerate_ros::node::fail;
use considerate_ros::vision_enrol;
use considerate_ros::vision_inbox::{CameraInbox, TfListener};
use considerate_ros::vision_models::Models;
use considerate_ros::vision_node::{Node, STATUS_EVERY_S};
use considerate_ros::vision_outputs::Outputs;
use considerate_ros::vision_people_db::PeopleDb;
use considerate_ros::vision_reactions::Reactions;
use considerate_ros::vision_settings::{Knowledge, Settings};
use considerate_vision::status::FrameStats;
use considerate_vision::throttle::Throttle;

fn main() {
    let _registration = considerate_ros::node::init("vision_perception");
    let settings = Settings::read().unwrap_or_else(|e| fail(e));
    let knowledge = Knowledge::load().unwrap_or_else(|e| fail(e));
    let outputs = Outputs::advertise(&settings).unwrap_or_else(|e| fail(e));
    let cameras = CameraInbox::subscribe().unwrap_or_else(|e| fail(e));
    let tf = TfListener::subscribe().unwrap_or_else(|e| fail(e));
    let clock = Instant::now();
    let strangers = Arc::new(Mutex::default());
    let _enrol = vision_enrol::advertise(Arc::clone(&strangers), clock).unwrap_or_else(|e| fail(e));
    let reactions = Reactions::new(&settings, strangers).unwrap_or_else(|e| fail(e));
    let models = Models::new(&settings);
    let mut node = Node {
        settings,
        knowledge,
        models,
        people: PeopleDb::default(),
        reactions,
        outputs,
        tf,
        stats: FrameStats::default(),
        warnings: Throttle::new(5.0),
        said_colocated: false,
        clock,
    };
    node.models.try_load(node.wall(), &node.knowledge);
    node.status();
    rosrust::ros_info!(
        "vision_perception: ready ({}), models {}",
        if node.models.perception.is_some() { "seeing" } else { "not seeing" },
        node.models.dir().display()
    );
    let mut last_status = node.wall();
    while rosrust::is_ok() {
        let frame = cameras.next(&node.settings.sync);
        node.models.try_load(node.wall(), &node.knowledge);
        node.people.refresh(node.wall());
        if let Some(f) = frame {
            let seeing = node.models.perception.is_some();
            node.perceive(&f);
            if seeing {
                last_status = node.wall();
            }
        }
        if node.wall() - last_status > STATUS_EVERY_S {
            node.reactions.flush();
            node.status();
            last_status = node.wall();
        }
    }
}
