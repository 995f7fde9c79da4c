//! Shared helpers of the Considerate ROS nodes (rosrust).
pub mod costmap_topics;
pub mod deferred;
pub mod error;
pub mod graph_editor_io;
pub mod graph_marker_msgs;
pub mod instruction_msg;
pub mod junit;
pub mod localizer_io;
pub mod lockstep;
pub mod lockstep_stepper;
pub mod map_server_io;
pub mod move_base_client;
pub mod nav_common;
pub mod nav_params;
pub mod navigator_io;
pub mod node;
pub mod params;
pub mod persistent_ids;
pub mod planner_markers;
pub mod publish;
pub mod reconfigure_server;
pub mod ros_rate;
pub mod scenario_io;
pub mod sim_cameras_markers;
pub mod sim_cameras_pubs;
pub mod sim_inputs;
pub mod sim_outputs;
pub mod state_file;
pub mod task_planner_io;
pub mod transport_log;
pub mod verbal_clock;
pub mod verbal_io;
pub mod verbal_params;
pub mod verbal_services;
pub mod verbal_speech;

use considerate_map::OccupancyGrid;
use rosrust_msg::{geometry_msgs, nav_msgs, std_msgs};

/// Command-line arguments without the program name and ROS remappings (`a:=b`, `__name:=`).
pub fn node_args() -> Vec<String> {
    std::env::args().skip(1).filter(|a| !a.contains(":=")).collect()
}

/// Quaternion for a rotation of `yaw` radians about z.
pub fn yaw_quaternion(yaw: f64) -> geometry_msgs::Quaternion {
    geometry_msgs::Quaternion { x: 0.0, y: 0.0, z: (yaw / 2.0).sin(), w: (yaw / 2.0).cos() }
}

/// nav_msgs/OccupancyGrid for a grid, as map_server fills it.
pub fn ros_grid(
    grid: &OccupancyGrid,
    frame_id: &str,
    stamp: rosrust::Time,
) -> nav_msgs::OccupancyGrid {
    let info = nav_msgs::MapMetaData {
        map_load_time: stamp,
        resolution: grid.resolution as f32,
        width: grid.width,
        height: grid.height,
        origin: geometry_msgs::Pose {
            position: geometry_msgs::Point { x: grid.origin[0], y: grid.origin[1], z: 0.0 },
            orientation: yaw_quaternion(grid.origin[2]),
        },
    };
    nav_msgs::OccupancyGrid {
        header: std_msgs::Header { seq: 0, stamp, frame_id: frame_id.to_string() },
        info,
        data: grid.data.clone(),
    }
}
pub mod instruction_outbox;
pub mod outbox_queue;
pub mod vision_enrol;
pub mod vision_frame;
pub mod vision_inbox;
pub mod vision_io;
pub mod vision_models;
pub mod vision_node;
pub mod vision_outputs;
pub mod vision_people_db;
pub mod vision_percepts;
pub mod vision_reactions;
pub mod vision_settings;

/// rosrust's TCPROS sockets keep Nagle's algorithm on: a small message sent while the
/// previous one is unacknowledged waits for the peer's delayed ACK (up to 40 ms). On a
/// simulated clock running N times faster that is N x 40 ms of sim time on every cmd_vel,
/// enough for the base to cut a corner. This thread sets TCP_NODELAY on every socket of the
/// process twice a second (new connections included); on other sockets the call fails
/// harmlessly.
pub fn keep_sockets_low_latency() {
    std::thread::spawn(|| loop {
        if let Ok(dir) = std::fs::read_dir("/proc/self/fd") {
            for e in dir.flatten() {
                let Some(fd) = e.file_name().to_str().and_then(|s| s.parse::<i32>().ok()) else {
                    continue;
                };
                let one: libc::c_int = 1;
                // SAFETY: setsockopt only reads `one`; on a descriptor that is not a TCP
                // socket (or was closed meanwhile) it returns an error and changes nothing.
                unsafe {
                    libc::setsockopt(
                        fd,
                        libc::IPPROTO_TCP,
                        libc::TCP_NODELAY,
                        (&one as *const libc::c_int).cast(),
                        std::mem::size_of::<libc::c_int>() as libc::socklen_t,
                    );
                }
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(500));
    });
}
