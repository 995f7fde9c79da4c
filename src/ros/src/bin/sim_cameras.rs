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
use considerate_ros::nav_common::{header, param, param_f64, sec, wait_for_map, yaw_of};
use considerate_ros::node::fail;
use considerate_ros::publish::SendLogged;
use considerate_ros::vision_io::{camera_info_msg, depth_to_msg, rgb_to_msg};
use considerate_vision::sim_camera::{Pose2, Rig, Scene, URDF};
use considerate_vision::sim_localization::{photo_sprite, PHOTO_JACKET};
use considerate_vision::sim_people::{self, clearance, SimPerson};
use rosrust_msg::{geometry_msgs, nav_msgs, sensor_msgs, std_msgs, visualization_msgs};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

fn people_markers(people: &[SimPerson], stamp: rosrust::Time) -> visualization_msgs::MarkerArray {
    let mut markers = vec![visualization_msgs::Marker {
        ns: "sim_people".into(),
        action: visualization_msgs::Marker::DELETEALL as i32,
        ..Default::default()
    }];
    for (i, p) in people.iter().enumerate() {
        let colour = std_msgs::ColorRGBA {
            r: p.shirt[0] as f32 / 255.0,
            g: p.shirt[1] as f32 / 255.0,
            b: p.shirt[2] as f32 / 255.0,
            a: 0.9,
        };
        let mut body = visualization_msgs::Marker {
            header: header("map", stamp),
            ns: "sim_people".into(),
            id: 2 * i as i32,
            ..Default::default()
        };
        body.type_ = visualization_msgs::Marker::CYLINDER as i32;
        body.pose.position = geometry_msgs::Point { x: p.x, y: p.y, z: 0.85 };
        body.pose.orientation.w = 1.0;
        body.scale = geometry_msgs::Vector3 { x: 0.4, y: 0.4, z: 1.7 };
        body.color = colour;
        let mut name = body.clone();
        name.id = 2 * i as i32 + 1;
        name.type_ = visualization_msgs::Marker::TEXT_VIEW_FACING as i32;
        // Beside the body, not on it: rviz's top-down view looks down on the cylinder.
        name.pose.position = geometry_msgs::Point { x: p.x, y: p.y - 0.38, z: 1.8 };
        name.scale = geometry_msgs::Vector3 { x: 0.0, y: 0.0, z: 0.26 };
        name.color = std_msgs::ColorRGBA { r: 0.1, g: 0.1, b: 0.1, a: 1.0 };
        name.text = p.name.clone();
        markers.push(body);
        markers.push(name);
    }
    visualization_msgs::MarkerArray { markers }
}

fn main() {
    rosrust::init("sim_cameras");
    let default_people = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../catkin_ws/src/considerate/maps/household_people_sim.yaml"
    );
    let people_file: String = param("~people", default_people.to_string());
    let rate = param_f64("~camera_rate", 2.0);
    if !(rate > 0.0 && rate <= 30.0) {
        fail(format!("~camera_rate {rate}: must be in (0, 30] Hz"));
    }
    let depth_encoding: String = param("~depth_encoding", "16UC1".to_string());
    if depth_encoding != "16UC1" && depth_encoding != "32FC1" {
        fail(format!("~depth_encoding {depth_encoding:?}: must be 16UC1 (mm) or 32FC1 (m)"));
    }
    let depth_noise: bool = param("~depth_noise", true);
    let pose_topic: String = param("~pose_topic", "base_pose_ground_truth".to_string());
    let urdf: String = param("robot_description", String::new());
    let rig = if urdf.is_empty() { Rig::from_urdf(URDF) } else { Rig::from_urdf(&urdf) }
        .unwrap_or_else(|e| fail(format!("robot_description: {e}")));

    let people = sim_people::load(std::path::Path::new(&people_file))
        .unwrap_or_else(|e| fail(format!("~people: {e}")));
    let sprite = photo_sprite().unwrap_or_else(|e| fail(format!("the person photo: {e}")));
    let grid = match wait_for_map(param("~use_map_topic", false)) {
        Some(g) => g,
        None => return,
    };
    let mut scene = Scene::new(grid);
    scene.depth_noise = depth_noise;
    sim_people::dress(&mut scene, &sprite, &PHOTO_JACKET, &people)
        .unwrap_or_else(|e| fail(format!("~people: {e}")));
    for p in &people {
        let c = clearance(&scene, p.x, p.y, 1.0);
        if c < 0.3 {
            rosrust::ros_warn!(
                "sim_cameras: {} at ({:.2}, {:.2}) is only {c:.2} m from a wall (or inside one)",
                p.name,
                p.x,
                p.y
            );
        }
    }

    let pose: Arc<Mutex<Option<(Pose2, rosrust::Time)>>> = Arc::default();
    let slot = pose.clone();
    let _pose_sub = rosrust::subscribe(&pose_topic, 2, move |m: nav_msgs::Odometry| {
        let p = &m.pose.pose;
        if let Some(yaw) =
            yaw_of(&p.orientation).filter(|_| p.position.x.is_finite() && p.position.y.is_finite())
        {
            *slot.lock().unwrap_or_else(|e| e.into_inner()) =
                Some((Pose2::new(p.position.x, p.position.y, yaw), m.header.stamp));
        }
    })
    .unwrap_or_else(|e| fail(format!("subscribe {pose_topic}: {e}")));
    let advertise_image = |topic: &str| {
        rosrust::publish::<sensor_msgs::Image>(topic, 2)
            .unwrap_or_else(|e| fail(format!("advertise {topic}: {e}")))
    };
    let advertise_info = |topic: &str| {
        rosrust::publish::<sensor_msgs::CameraInfo>(topic, 2)
            .unwrap_or_else(|e| fail(format!("advertise {topic}: {e}")))
    };
    let top_pub = advertise_image("/camera/front/image_raw");
    let bottom_pub = advertise_image("/camera/bottom/image_raw");
    let depth_pub = advertise_image("/camera/depth/image_raw");
    let top_info_pub = advertise_info("/camera/front/camera_info");
    let bottom_info_pub = advertise_info("/camera/bottom/camera_info");
    let depth_info_pub = advertise_info("/camera/depth/camera_info");
    let mut markers_pub = rosrust::publish::<visualization_msgs::MarkerArray>("~people", 1)
        .unwrap_or_else(|e| fail(format!("advertise ~people: {e}")));
    markers_pub.set_latching(true);
    markers_pub.send_logged(people_markers(&people, rosrust::now()));
    rosrust::ros_info!(
        "sim_cameras: {} people from {}, {:.1} Hz wall clock, depth {depth_encoding}, pose from {pose_topic}",
        people.len(),
        people_file,
        rate
    );

    let period = Duration::from_secs_f64(1.0 / rate);
    let mut next = Instant::now();
    let (mut frames, mut render_s, mut report) = (0u64, 0.0f64, Instant::now());
    let mut warned_pose = false;
    while rosrust::is_ok() {
        let now = Instant::now();
        if next > now {
            std::thread::sleep(next - now);
        }
        // Behind (a slow render, a suspended process): start again from now, no burst.
        next = (next + period).max(Instant::now());
        let Some((p, stamp)) = *pose.lock().unwrap_or_else(|e| e.into_inner()) else {
            if !warned_pose && report.elapsed() > Duration::from_secs(5) {
                rosrust::ros_warn!("sim_cameras: no pose on {pose_topic} yet; nothing rendered");
                warned_pose = true;
            }
            continue;
        };
        let t = Instant::now();
        let base = p.isometry();
        let mk = |frame: &str| std_msgs::Header { seq: 0, stamp, frame_id: frame.to_string() };
        // Render every camera somebody listens to, then publish them together, so
        // the three images of a frame arrive close to one another.
        let seed = frames as i64 * 3;
        let top = (top_pub.subscriber_count() > 0)
            .then(|| scene.render_colour(&rig.top.k, &(base * rig.top.optical_in_base), seed + 1));
        let bottom = (bottom_pub.subscriber_count() > 0).then(|| {
            scene.render_colour(&rig.bottom.k, &(base * rig.bottom.optical_in_base), seed + 2)
        });
        let depth = (depth_pub.subscriber_count() > 0).then(|| {
            scene.render_depth(&rig.depth.k, &(base * rig.depth.optical_in_base), seed + 3)
        });
        let depth = depth.map(|d| {
            depth_to_msg(&d, &depth_encoding, mk("CameraDepth_optical_frame"))
                .unwrap_or_else(|e| fail(e))
        });
        if let Some(d) = depth {
            depth_info_pub
                .send_logged(camera_info_msg(&rig.depth.k, mk("CameraDepth_optical_frame")));
            depth_pub.send_logged(d);
        }
        if let Some(img) = bottom {
            bottom_info_pub
                .send_logged(camera_info_msg(&rig.bottom.k, mk("CameraBottom_optical_frame")));
            bottom_pub.send_logged(rgb_to_msg(&img, mk("CameraBottom_optical_frame")));
        }
        // The top image last: vision_perception takes a frame when its top image comes.
        if let Some(img) = top {
            top_info_pub.send_logged(camera_info_msg(&rig.top.k, mk("CameraTop_optical_frame")));
            top_pub.send_logged(rgb_to_msg(&img, mk("CameraTop_optical_frame")));
        }
        frames += 1;
        render_s += t.elapsed().as_secs_f64();
        if report.elapsed() > Duration::from_secs(60) {
            rosrust::ros_info!(
                "sim_cameras: {frames} frames, {:.1} ms to render each, robot at ({:.2}, {:.2}), stamp {:.2}",
                1000.0 * render_s / frames as f64,
                p.x,
                p.y,
                sec(&stamp)
            );
            report = Instant::now();
        }
    }
}
