//! map_saver: map_server's map_saver over considerate_map::mapsave.
//!
//!     rosrun considerate map_saver [-f NAME] [--occ 65] [--free 25] [map:=/other_map]
//!
//! Waits for one message on `map` (nav_msgs/OccupancyGrid, latched by the map server or the
//! SLAM node), writes NAME.pgm and NAME.yaml (default NAME: `map`, relative to the working
//! directory) in map_saver's format and exits; map_server (either one) loads the pair back.
//! Bad arguments or an unwritable file: one line naming what is wrong, exit status 1.
use considerate_map::mapsave::{save_map, FREE, OCCUPIED};
use considerate_ros::nav_common::{grid_of, subscribe};
use considerate_ros::node::fail;
use rosrust_msg::nav_msgs;
use std::path::PathBuf;
use std::sync::mpsc::channel;
use std::sync::Mutex;

struct Args {
    base: PathBuf,
    occupied: i8,
    free: i8,
}

fn parse(args: &[String]) -> Result<Args, String> {
    let mut a = Args { base: PathBuf::from("map"), occupied: OCCUPIED, free: FREE };
    let mut it = args.iter();
    while let Some(flag) = it.next() {
        let mut value = |what: &str| it.next().ok_or(format!("{flag} needs {what}"));
        let threshold = |v: &str| {
            v.parse::<i8>()
                .ok()
                .filter(|t| (0..=100).contains(t))
                .ok_or(format!("{flag} {v}: a cell value from 0 to 100 expected"))
        };
        match flag.as_str() {
            "-f" => a.base = PathBuf::from(value("a file name")?),
            "--occ" => a.occupied = threshold(value("a threshold")?)?,
            "--free" => a.free = threshold(value("a threshold")?)?,
            other => {
                return Err(format!(
                    "unknown argument {other} (usage: map_saver [-f NAME] [--occ N] [--free N])"
                ))
            }
        }
    }
    Ok(a)
}

fn main() {
    // ROS remappings (name:=value) are rosrust's; the rest are ours
    let ours: Vec<String> = std::env::args().skip(1).filter(|a| !a.contains(":=")).collect();
    let args = parse(&ours).unwrap_or_else(|e| fail(format!("map_saver: {e}")));
    let _registration = considerate_ros::node::init("map_saver");
    let (tx, rx) = channel();
    let tx = Mutex::new(tx);
    let _sub = subscribe("map", 1, move |m: nav_msgs::OccupancyGrid| {
        let _ = considerate_ros::node::lock(&tx).send(m);
    })
    .unwrap_or_else(|e| fail(e));
    rosrust::ros_info!("map_saver: waiting for the map");
    let Ok(m) = rx.recv() else { return };
    let grid = grid_of(&m);
    let yaml = save_map(&grid, &args.base, args.occupied, args.free)
        .unwrap_or_else(|e| fail(format!("map_saver: {e}")));
    rosrust::ros_info!(
        "map_saver: {} x {} cells at {} m/cell saved to {}",
        grid.width,
        grid.height,
        grid.resolution,
        yaml.display()
    );
}
