//! Conversions and small helpers shared by the navigation nodes (pepper_sim, localizer,
//! navigator, odom_tf_relay): considerate_nav's 2-D types <-> ROS messages, parameters with
//! defaults, tf messages, the map, the footprint, and the map -> odom transform as a tf
//! listener would keep it.
use crate::error::{Error, Result};
use crate::node::lock;
use considerate_map::OccupancyGrid;
use considerate_nav::{LaserScan, Pose2D, Twist};
use rosrust_msg::{geometry_msgs, nav_msgs, sensor_msgs, std_msgs, tf2_msgs};
use std::sync::{Arc, Mutex};

pub use crate::params::{param, param_f64};

pub fn header(frame: &str, stamp: rosrust::Time) -> std_msgs::Header {
    std_msgs::Header { seq: 0, stamp, frame_id: frame.to_string() }
}

pub fn time_from_sec(t: f64) -> rosrust::Time {
    // to the nearest nanosecond: truncating made 45.3 s read 45.299999999 s, and periods
    // measured between such stamps then fell short of their length by a nanosecond
    let ns = considerate_nav::time::to_nanos(t.max(0.0))
        .min(u32::MAX as i64 * 1_000_000_000 + 999_999_999);
    rosrust::Time { sec: (ns / 1_000_000_000) as u32, nsec: (ns % 1_000_000_000) as u32 }
}

pub fn sec(t: &rosrust::Time) -> f64 {
    t.sec as f64 + t.nsec as f64 * 1e-9
}

/// Yaw of a quaternion, normalised first as move_base does; None when it is not finite, of
/// length close to zero or tilted (move_base refuses such goals): `planar_yaw`.
pub fn yaw_of(q: &geometry_msgs::Quaternion) -> Option<f64> {
    considerate_nav::geometry::planar_yaw(q.x, q.y, q.z, q.w)
}

/// Pose2D of a geometry_msgs/Pose (None for NaN or an invalid quaternion).
pub fn pose2d(p: &geometry_msgs::Pose) -> Option<Pose2D> {
    let yaw = yaw_of(&p.orientation)?;
    let pose = Pose2D::new(p.position.x, p.position.y, yaw);
    pose.is_finite().then_some(pose)
}

pub fn ros_pose(p: &Pose2D, z: f64) -> geometry_msgs::Pose {
    geometry_msgs::Pose {
        position: geometry_msgs::Point { x: p.x, y: p.y, z },
        orientation: crate::yaw_quaternion(p.theta),
    }
}

pub fn ros_twist(t: &Twist) -> geometry_msgs::Twist {
    geometry_msgs::Twist {
        linear: geometry_msgs::Vector3 { x: t.vx, y: t.vy, z: 0.0 },
        angular: geometry_msgs::Vector3 { x: 0.0, y: 0.0, z: t.wz },
    }
}

pub fn twist2d(t: &geometry_msgs::Twist) -> Twist {
    Twist { vx: t.linear.x, vy: t.linear.y, wz: t.angular.z }
}

pub fn transform(
    parent: &str,
    child: &str,
    stamp: rosrust::Time,
    p: &Pose2D,
    z: f64,
) -> geometry_msgs::TransformStamped {
    geometry_msgs::TransformStamped {
        header: header(parent, stamp),
        child_frame_id: child.to_string(),
        transform: geometry_msgs::Transform {
            translation: geometry_msgs::Vector3 { x: p.x, y: p.y, z },
            rotation: crate::yaw_quaternion(p.theta),
        },
    }
}

pub fn tf_message(t: geometry_msgs::TransformStamped) -> tf2_msgs::TFMessage {
    tf2_msgs::TFMessage { transforms: vec![t] }
}

pub fn ros_scan(
    s: &LaserScan,
    frame: &str,
    stamp: rosrust::Time,
    scan_time: f64,
) -> sensor_msgs::LaserScan {
    let n = s.ranges.len();
    sensor_msgs::LaserScan {
        header: header(frame, stamp),
        angle_min: s.angle_min as f32,
        angle_max: (s.angle_min + s.angle_increment * n as f64) as f32,
        angle_increment: s.angle_increment as f32,
        time_increment: 0.0,
        scan_time: scan_time as f32,
        range_min: s.range_min as f32,
        range_max: s.range_max as f32,
        ranges: s.ranges.clone(),
        intensities: vec![],
    }
}

pub fn nav_scan(s: &sensor_msgs::LaserScan) -> LaserScan {
    LaserScan {
        angle_min: s.angle_min as f64,
        angle_increment: s.angle_increment as f64,
        range_min: s.range_min as f64,
        range_max: s.range_max as f64,
        ranges: s.ranges.clone(),
    }
}

/// considerate_map grid of a nav_msgs/OccupancyGrid.
pub fn grid_of(m: &nav_msgs::OccupancyGrid) -> OccupancyGrid {
    let yaw = yaw_of(&m.info.origin.orientation).unwrap_or(0.0);
    OccupancyGrid {
        width: m.info.width,
        height: m.info.height,
        resolution: m.info.resolution as f64,
        origin: [m.info.origin.position.x, m.info.origin.position.y, yaw],
        data: m.data.clone(),
    }
}

/// Subscribe `topic`, or an error that names it.
pub fn subscribe<T: rosrust::Message>(
    topic: &str,
    queue: usize,
    callback: impl Fn(T) + Send + 'static,
) -> Result<rosrust::Subscriber> {
    rosrust::subscribe(topic, queue, callback)
        .map_err(|e| Error::ros(format!("subscribe {topic}"), e))
}

/// Offer the service `name`, or an error that names it.
pub fn service<T: rosrust::ServicePair>(
    name: &str,
    handler: impl Fn(T::Request) -> std::result::Result<T::Response, String> + Send + Sync + 'static,
) -> Result<rosrust::Service> {
    rosrust::service::<T, _>(name, handler).map_err(|e| Error::ros(format!("advertise {name}"), e))
}

/// The simulator's world: the map file `~world` (map_server's YAML) when it is set, else the
/// map server's map (`~use_map_topic` as amcl). Read from the file, the simulator needs no map
/// server: upstream's answers `static_map` only once `/clock` runs, and under simulated time
/// the simulator is the one that publishes `/clock`; with SLAM there is no map server at all.
pub fn simulated_world() -> Result<Option<OccupancyGrid>> {
    let world: String = crate::params::param("~world", String::new());
    if world.is_empty() {
        return Ok(wait_for_map(crate::params::param("~use_map_topic", false)));
    }
    let (_, grid) = considerate_map::load_map(std::path::Path::new(&world))
        .map_err(|e| Error::param("~world", e))?;
    Ok(Some(grid))
}

/// The map, from the `map` topic when `use_map_topic` is true, else from the `static_map`
/// service (amcl's and move_base's behaviour); waits until it is there.
pub fn wait_for_map(use_map_topic: bool) -> Option<OccupancyGrid> {
    if use_map_topic {
        let slot: Arc<Mutex<Option<nav_msgs::OccupancyGrid>>> = Arc::default();
        let s = slot.clone();
        let _sub = rosrust::subscribe("map", 1, move |m: nav_msgs::OccupancyGrid| {
            *lock(&s) = Some(m);
        })
        .ok()?;
        while rosrust::is_ok() {
            if let Some(m) = lock(&slot).take() {
                return Some(grid_of(&m));
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        None
    } else {
        while rosrust::is_ok() {
            if rosrust::wait_for_service("static_map", Some(std::time::Duration::from_secs(5)))
                .is_ok()
            {
                if let Ok(client) = rosrust::client::<nav_msgs::GetMap>("static_map") {
                    if let Ok(Ok(res)) = client.req(&nav_msgs::GetMapReq {}) {
                        return Some(grid_of(&res.map));
                    }
                }
            }
            rosrust::ros_info!("waiting for the static_map service");
        }
        None
    }
}

/// A /tf (or /tf_static) callback handing every `parent` -> `child` transform in a message to
/// `f` as a planar pose with its stamp (frame names with or without a leading slash).
pub fn planar_transforms(
    parent: &str,
    child: &str,
    f: impl Fn(Pose2D, f64) + Send + 'static,
) -> impl Fn(tf2_msgs::TFMessage) + Send + 'static {
    let (parent, child) = (parent.to_string(), child.to_string());
    move |m: tf2_msgs::TFMessage| {
        for t in &m.transforms {
            if t.header.frame_id.trim_start_matches('/') == parent
                && t.child_frame_id.trim_start_matches('/') == child
            {
                if let Some(yaw) = yaw_of(&t.transform.rotation) {
                    let p = Pose2D::new(t.transform.translation.x, t.transform.translation.y, yaw);
                    f(p, sec(&t.header.stamp));
                }
            }
        }
    }
}

/// The newest map -> odom transform seen on /tf or /tf_static (what a tf listener would
/// give for "now"; a static one is what a fixed localization publishes).
#[derive(Clone, Default)]
pub struct MapToOdom(Arc<Mutex<Option<(Pose2D, f64)>>>);

impl MapToOdom {
    /// Subscribes /tf, counted for the lockstep loop, and /tf_static (latched, not
    /// counted), and keeps the transform from `global_frame` to `odom_frame`.
    pub fn listen_in(
        lp: &crate::lockstep::Loop,
        global_frame: &str,
        odom_frame: &str,
    ) -> Result<(Self, [rosrust::Subscriber; 2])> {
        let me = MapToOdom::default();
        let dynamic = lp.subscribe("/tf", 1000, me.updater(global_frame, odom_frame))?;
        let fixed = subscribe("/tf_static", 100, me.updater(global_frame, odom_frame))?;
        Ok((me, [dynamic, fixed]))
    }

    /// A /tf or /tf_static callback that keeps the newest `global_frame` -> `odom_frame`.
    fn updater(
        &self,
        global_frame: &str,
        odom_frame: &str,
    ) -> impl Fn(tf2_msgs::TFMessage) + Send + 'static {
        let slot = self.0.clone();
        planar_transforms(global_frame, odom_frame, move |p, stamp| {
            *lock(&slot) = Some((p, stamp));
        })
    }

    /// The transform and its stamp.
    pub fn get(&self) -> Option<(Pose2D, f64)> {
        *lock(&self.0)
    }

    /// The transform.
    pub fn pose(&self) -> Option<Pose2D> {
        self.get().map(|(p, _)| p)
    }
}

/// The robot's footprint from the `robot_description` URDF (considerate_nav::footprint), or
/// Pepper's built-in numbers when there is none or it cannot be read (said once, by `node`).
pub fn robot_footprint(node: &str) -> considerate_nav::footprint::Footprint {
    use considerate_nav::footprint::{from_urdf, Footprint};
    let urdf: String = param("robot_description", String::new());
    if urdf.is_empty() {
        return Footprint::default();
    }
    match from_urdf(&urdf) {
        Ok(f) => f,
        Err(e) => {
            rosrust::ros_err!("{node}: robot_description: {e}; using Pepper's built-in footprint");
            Footprint::default()
        }
    }
}
