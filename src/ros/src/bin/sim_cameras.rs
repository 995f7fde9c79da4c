//! sim_cameras: Pepper's head cameras in the simulated household, so visual perception runs
//! end to end in the simulator. A thin node over considerate_vision's camera simulator
//! (sim_camera: ray-cast walls, floor and people) and its people (sim_people: the person of
//! Debian's darknet photo, anorak re-tinted to each person's shirt colour).
//!
//!     rosrun considerate sim_cameras _people:=maps/household_people_sim.yaml [_camera_rate:=2]
//!
//! Renders the top and bottom colour cameras and the depth camera from the robot's true pose
//! (`base_pose_ground_truth`, nav_msgs/Odometry in map, as pepper_sim publishes it) on the map
//! of the `static_map` service, with the camera frames of `robot_description` (the project's
//! URDF when unset) at zero joint angles, and publishes naoqi_driver's topics as pepper.launch
//! remaps them: `/camera/front/image_raw`, `/camera/bottom/image_raw` (rgb8, 320x240),
//! `/camera/depth/image_raw` (16UC1 millimetres, or 32FC1 metres with `~depth_encoding`), and
//! `/camera/{front,bottom,depth}/camera_info`, frame ids CameraTop_optical_frame,
//! CameraBottom_optical_frame and CameraDepth_optical_frame (robot_state_publisher connects
//! them to base_footprint). All of one frame carry the same stamp: that of the pose it is
//! rendered from (the moment the simulated shutter opened), as a camera driver stamps
//! capture. The rate is `~camera_rate` Hz of WALL clock (default 2)
//! whatever the simulated clock's speed-up, so the CPU it takes stays bounded; a camera
//! nobody subscribes to is not rendered. Also publishes `~people` (visualization_msgs/
//! MarkerArray, latched, in map): each simulated person as a cylinder of their shirt colour
//! with their name beside it, for rviz.
use considerate_ros::nav_common::{param, param_f64, sec, wait_for_map, yaw_of};
use considerate_ros::node::{advertise_latched, fail};
use considerate_ros::publish::SendLogged;
use considerate_ros::sim_cameras_markers::people_markers;
use considerate_ros::sim_cameras_pubs::CameraPubs;
use considerate_ros::vision_io::DepthEncoding;
use considerate_vision::sim_camera::shutter::{shoot, Shutter};
use considerate_vision::sim_camera::{Pose2, Rig, Scene, URDF};
use considerate_vision::sim_localization::{photo_sprite, PHOTO_JACKET};
use considerate_vision::sim_people::{self, too_near_walls, SimPerson};
use rosrust_msg::nav_msgs;
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// The robot's newest true pose and its stamp.
type PoseSlot = Arc<Mutex<Option<(Pose2, rosrust::Time)>>>;

/// The household the cameras look at: the map of `static_map` with `people` in it, each in
/// the photo's person re-tinted to their shirt colour. None: the node is shutting down.
fn household(people: &[SimPerson]) -> Option<Scene> {
    let sprite = photo_sprite().unwrap_or_else(|e| fail(format!("the person photo: {e}")));
    let mut scene = Scene::new(wait_for_map(param("~use_map_topic", false))?);
    scene.depth_noise = param("~depth_noise", true);
    sim_people::dress(&mut scene, &sprite, &PHOTO_JACKET, people)
        .unwrap_or_else(|e| fail(format!("~people: {e}")));
    for (p, c) in too_near_walls(&scene, people) {
        rosrust::ros_warn!(
            "sim_cameras: {} at ({:.2}, {:.2}) is only {c:.2} m from a wall (or inside one)",
            p.name,
            p.x,
            p.y
        );
    }
    Some(scene)
}

/// The robot's true pose from `topic`, as it comes.
fn subscribe_pose(topic: &str) -> (rosrust::Subscriber, PoseSlot) {
    let pose: PoseSlot = Arc::default();
    let slot = pose.clone();
    let sub = rosrust::subscribe(topic, 2, move |m: nav_msgs::Odometry| {
        let p = &m.pose.pose;
        // A pose that is not finite is no pose: the last good one stays.
        if let Some(yaw) =
            yaw_of(&p.orientation).filter(|_| p.position.x.is_finite() && p.position.y.is_finite())
        {
            *slot.lock().unwrap_or_else(|e| e.into_inner()) =
                Some((Pose2::new(p.position.x, p.position.y, yaw), m.header.stamp));
        }
    })
    .unwrap_or_else(|e| fail(format!("subscribe {topic}: {e}")));
    (sub, pose)
}

fn main() {
    let _registration = considerate_ros::node::init("sim_cameras");
    let default_people = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../catkin_ws/src/considerate/maps/household_people_sim.yaml"
    );
    let people_file: String = param("~people", default_people.to_string());
    let rate = param_f64("~camera_rate", 2.0);
    let clock = Instant::now();
    let wall = || clock.elapsed().as_secs_f64();
    let mut shutter = Shutter::new(rate, wall())
        .unwrap_or_else(|| fail(format!("~camera_rate {rate}: must be in (0, 30] Hz")));
    let encoding: String = param("~depth_encoding", "16UC1".to_string());
    let depth_encoding = DepthEncoding::parse(&encoding).unwrap_or_else(|| {
        fail(format!("~depth_encoding {encoding:?}: must be 16UC1 (mm) or 32FC1 (m)"))
    });
    let pose_topic: String = param("~pose_topic", "base_pose_ground_truth".to_string());
    let urdf: String = param("robot_description", String::new());
    let rig = Rig::from_urdf(if urdf.is_empty() { URDF } else { &urdf })
        .unwrap_or_else(|e| fail(format!("robot_description: {e}")));
    let people = sim_people::load(std::path::Path::new(&people_file))
        .unwrap_or_else(|e| fail(format!("~people: {e}")));
    let Some(scene) = household(&people) else { return };
    let (_pose_sub, pose) = subscribe_pose(&pose_topic);
    let cameras = CameraPubs::advertise(depth_encoding).unwrap_or_else(|e| fail(e));
    let markers = advertise_latched("~people", 1).unwrap_or_else(|e| fail(e));
    markers.send_logged(people_markers(&people, rosrust::now()));
    rosrust::ros_info!(
        "sim_cameras: {} people from {}, {:.1} Hz wall clock, depth {}, pose from {pose_topic}",
        people.len(),
        people_file,
        rate,
        depth_encoding.name()
    );

    while rosrust::is_ok() {
        std::thread::sleep(Duration::from_secs_f64(shutter.wait(wall())));
        shutter.open(wall());
        let Some((p, stamp)) = *pose.lock().unwrap_or_else(|e| e.into_inner()) else {
            if shutter.no_pose(wall()) {
                rosrust::ros_warn!("sim_cameras: no pose on {pose_topic} yet; nothing rendered");
            }
            continue;
        };
        let t = Instant::now();
        // Every camera somebody listens to rendered, then published together, so the
        // three images of a frame arrive close to one another.
        let shots = shoot(&scene, &rig, &p, shutter.frame(), cameras.wanted());
        cameras.publish(shots, &rig, stamp);
        if let Some(r) = shutter.rendered(t.elapsed().as_secs_f64(), wall()) {
            rosrust::ros_info!(
                "sim_cameras: {} frames, {:.1} ms to render each, robot at ({:.2}, {:.2}), stamp {:.2}",
                r.frames,
                r.mean_ms,
                p.x,
                p.y,
                sec(&stamp)
            );
        }
    }
}
