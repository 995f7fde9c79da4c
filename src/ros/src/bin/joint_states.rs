//! Joint state publisher: reads the URDF from the `robot_description` parameter and
//! publishes every movable joint (revolute, continuous, prismatic) on `joint_states`, so
//! robot_state_publisher can complete the tf tree. Positions are 0 unless set in the
//! private parameter `~positions` (a dict joint -> radians). Rate: `~rate` Hz (default 10).
use considerate_ros::publish::SendLogged;
use rosrust_msg::{sensor_msgs, std_msgs};
use std::collections::HashMap;

fn movable_joints(urdf: &str) -> Result<Vec<String>, String> {
    // urdf-rs, the project's one URDF reader
    let robot = urdf_rs::read_from_string(urdf)
        .map_err(|e| format!("robot_description is not a valid URDF: {e}"))?;
    Ok(robot
        .joints
        .iter()
        .filter(|j| {
            matches!(
                j.joint_type,
                urdf_rs::JointType::Revolute
                    | urdf_rs::JointType::Continuous
                    | urdf_rs::JointType::Prismatic
            )
        })
        .map(|j| j.name.clone())
        .collect())
}

fn main() {
    let _registration = considerate_ros::node::init("joint_state_publisher");
    let urdf: String = match rosrust::param("robot_description").and_then(|p| p.get().ok()) {
        Some(u) => u,
        None => {
            eprintln!("joint_states: parameter 'robot_description': missing or not a string");
            std::process::exit(1);
        }
    };
    let joints = match movable_joints(&urdf) {
        Ok(j) => j,
        Err(e) => {
            eprintln!("joint_states: {e}");
            std::process::exit(1);
        }
    };
    let positions: HashMap<String, f64> =
        rosrust::param("~positions").and_then(|p| p.get().ok()).unwrap_or_default();
    for name in positions.keys() {
        if !joints.contains(name) {
            eprintln!("joint_states: parameter '~positions': unknown joint '{name}'");
            std::process::exit(1);
        }
    }
    let rate_hz: f64 = rosrust::param("~rate").and_then(|p| p.get().ok()).unwrap_or(10.0);
    let publisher = considerate_ros::node::advertise::<sensor_msgs::JointState>("joint_states", 10)
        .unwrap_or_else(|e| considerate_ros::node::fail(e));
    rosrust::ros_info!("joint_states: publishing {} joints at {} Hz", joints.len(), rate_hz);
    let mut rate = considerate_ros::ros_rate::Rate::new(rate_hz.max(0.1));
    let position: Vec<f64> =
        joints.iter().map(|j| positions.get(j).copied().unwrap_or(0.0)).collect();
    while rosrust::is_ok() {
        let msg = sensor_msgs::JointState {
            header: std_msgs::Header { seq: 0, stamp: rosrust::now(), frame_id: String::new() },
            name: joints.clone(),
            position: position.clone(),
            velocity: vec![0.0; joints.len()],
            effort: vec![0.0; joints.len()],
        };
        publisher.send_logged(msg);
        if !rate.sleep() {
            break;
        }
    }
}
