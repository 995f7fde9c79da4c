//! map_server for Considerate: the interface of ROS map_server (Debian ships none).
//!
//!     rosrun considerate map_server MAP.yaml [_frame_id:=map]
//!
//! Publishes latched `map` (nav_msgs/OccupancyGrid) and `map_metadata`
//! (nav_msgs/MapMetaData) and serves `static_map` (nav_msgs/GetMap) and `change_map`
//! (nav_msgs/LoadMap: another map YAML, by path, file:// or package:// URL). The YAML keys and pixel
//! semantics are map_server's (see considerate_map::mapfile). A bad map gives one line on
//! stderr naming the file, field and problem, and exit status 1, before touching ROS.
use considerate_map::{load_map, OccupancyGrid};
use considerate_ros::map_server_io::MapServer;
use considerate_ros::node::fail;
use considerate_ros::{node_args, ros_grid};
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

    let _registration = considerate_ros::node::init("map_server");
    let frame_id: String =
        rosrust::param("~frame_id").and_then(|p| p.get().ok()).unwrap_or_else(|| "map".into());
    let msg = ros_grid(&grid, &frame_id, rosrust::now());

    let _server = MapServer::serve(msg, &frame_id).unwrap_or_else(|e| fail(e));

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
