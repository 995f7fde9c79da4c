//! map_server for Considerate: the interface of ROS map_server (Debian ships none).
//!
//!     rosrun considerate map_server MAP.yaml [_frame_id:=map]
//!
//! Publishes latched `map` (nav_msgs/OccupancyGrid) and `map_metadata`
//! (nav_msgs/MapMetaData) and serves `static_map` (nav_msgs/GetMap). The YAML keys and pixel
//! semantics are map_server's (see considerate_map::mapfile). A bad map gives one line on
//! stderr naming the file, field and problem, and exit status 1, before touching ROS.
use considerate_map::{load_map, OccupancyGrid};
use considerate_ros::node::{advertise_latched, fail};
use considerate_ros::publish::SendLogged;
use considerate_ros::{node_args, ros_grid};
use rosrust_msg::nav_msgs;
use std::path::Path;

fn main() {
    let args = node_args();
    let yaml = match args.as_slice() {
        [yaml] => yaml.clone(),
        _ => {
            eprintln!("map_server: usage: map_server MAP.yaml [_frame_id:=map]");
            std::process::exit(2);
        }
    };
    let grid: OccupancyGrid = match load_map(Path::new(&yaml)) {
        Ok((_, grid)) => grid,
        Err(e) => {
            eprintln!("map_server: {e}");
            std::process::exit(1);
        }
    };

    rosrust::init("map_server");
    let frame_id: String =
        rosrust::param("~frame_id").and_then(|p| p.get().ok()).unwrap_or_else(|| "map".into());
    let msg = ros_grid(&grid, &frame_id, rosrust::now());

    let map_pub =
        advertise_latched::<nav_msgs::OccupancyGrid>("map", 1).unwrap_or_else(|e| fail(e));
    let meta_pub =
        advertise_latched::<nav_msgs::MapMetaData>("map_metadata", 1).unwrap_or_else(|e| fail(e));
    map_pub.send_logged(msg.clone());
    meta_pub.send_logged(msg.info.clone());

    let served = msg.clone();
    let _srv = rosrust::service::<nav_msgs::GetMap, _>("static_map", move |_req| {
        Ok(nav_msgs::GetMapRes { map: served.clone() })
    })
    .unwrap_or_else(|e| fail(format!("advertise static_map: {e}")));

    rosrust::ros_info!(
        "map_server: {} ({} x {} cells at {} m/cell, frame '{}')",
        yaml,
        grid.width,
        grid.height,
        grid.resolution,
        frame_id
    );
    rosrust::spin();
}
