//! pepper_sim's inputs from tests and the navigator: cmd_vel and the movable obstacles and
//! teleports of `~obstacle` / `~teleport` (visualization_msgs/Marker, PoseStamped), turned
//! into considerate_nav::sim::SimCommand and queued for the next step; the obstacles as
//! rviz markers.
use crate::error::{Error, Result};
use crate::lockstep::Loop;
use crate::nav_common::*;
use crate::node::lock;
use considerate_nav::sim::{Shape, SimCommand};
use considerate_nav::Pose2D;
use rosrust_msg::visualization_msgs::{Marker, MarkerArray};
use rosrust_msg::{geometry_msgs, std_msgs};
use std::sync::{Arc, Mutex};

/// The commands that arrived since the last step, in order.
pub type Inbox = Arc<Mutex<Vec<SimCommand>>>;

pub fn shape_of(m: &Marker) -> Option<Shape> {
    let yaw = yaw_of(&m.pose.orientation).unwrap_or(0.0);
    let (x, y) = (m.pose.position.x, m.pose.position.y);
    let s = match m.type_ as u8 {
        Marker::CYLINDER | Marker::SPHERE => Shape::Circle { x, y, radius: m.scale.x / 2.0 },
        Marker::CUBE => Shape::Box { x, y, half_x: m.scale.x / 2.0, half_y: m.scale.y / 2.0, yaw },
        _ => return None,
    };
    s.is_valid().then_some(s)
}

/// An `~obstacle` marker as a command: ADD a shape, DELETE by id, DELETEALL.
pub fn obstacle_command(m: &Marker) -> Result<SimCommand> {
    match m.action as u8 {
        Marker::ADD => shape_of(m).map(|s| SimCommand::Add(m.id, s)).ok_or_else(|| {
            Error::message(
                format!("obstacle {} refused", m.id),
                "type must be CYLINDER, SPHERE or CUBE with finite positive sizes",
            )
        }),
        Marker::DELETE => Ok(SimCommand::Delete(m.id)),
        Marker::DELETEALL => Ok(SimCommand::DeleteAll),
        a => {
            Err(Error::message(format!("obstacle {}", m.id), format!("action {a} not understood")))
        }
    }
}

/// A `~teleport` pose as a command: finite, in the map frame.
pub fn teleport_command(m: &geometry_msgs::PoseStamped) -> Result<SimCommand> {
    match pose2d(&m.pose) {
        Some(p) if m.header.frame_id.trim_start_matches('/') == "map" => {
            Ok(SimCommand::Teleport(p))
        }
        _ => Err(Error::message(
            "teleport refused",
            format!("needs a finite pose in frame 'map' (got '{}')", m.header.frame_id),
        )),
    }
}

/// cmd_vel (counted for the lockstep loop), `~obstacle` and `~teleport` into `inbox`; a
/// message that makes no command is refused with a warning.
pub fn subscribe_inputs(lp: &Loop, inbox: &Inbox) -> Result<Vec<rosrust::Subscriber>> {
    fn queue<T>(inbox: &Inbox, what: T, to_command: fn(&T) -> Result<SimCommand>) {
        match to_command(&what) {
            Ok(c) => lock(inbox).push(c),
            Err(e) => {
                rosrust::ros_warn!("pepper_sim: {e}");
            }
        }
    }
    let q = inbox.clone();
    let cmd = lp.subscribe("cmd_vel", 100, move |m: geometry_msgs::Twist| {
        lock(&q).push(SimCommand::Cmd(twist2d(&m)));
    })?;
    let q = inbox.clone();
    let obstacle = subscribe("~obstacle", 20, move |m: Marker| queue(&q, m, obstacle_command))?;
    let q = inbox.clone();
    let teleport = subscribe("~teleport", 5, move |m: geometry_msgs::PoseStamped| {
        queue(&q, m, teleport_command)
    })?;
    Ok(vec![cmd, obstacle, teleport])
}

pub fn marker_of(id: i32, s: &Shape, stamp: rosrust::Time) -> Marker {
    let mut m = Marker {
        header: header("map", stamp),
        ns: "pepper_sim_obstacles".into(),
        id,
        action: 0,
        ..Default::default()
    };
    m.color = std_msgs::ColorRGBA { r: 0.9, g: 0.4, b: 0.1, a: 0.9 };
    match *s {
        Shape::Circle { x, y, radius } => {
            m.type_ = Marker::CYLINDER as i32;
            m.pose = ros_pose(&Pose2D::new(x, y, 0.0), 0.4);
            m.scale = geometry_msgs::Vector3 { x: 2.0 * radius, y: 2.0 * radius, z: 0.8 };
        }
        Shape::Box { x, y, half_x, half_y, yaw } => {
            m.type_ = Marker::CUBE as i32;
            m.pose = ros_pose(&Pose2D::new(x, y, yaw), 0.4);
            m.scale = geometry_msgs::Vector3 { x: 2.0 * half_x, y: 2.0 * half_y, z: 0.8 };
        }
    }
    m
}

/// `~obstacles`: every movable obstacle now (the old markers deleted first).
pub fn markers(obstacles: &[(i32, Shape)], stamp: rosrust::Time) -> MarkerArray {
    let mut list = vec![Marker {
        ns: "pepper_sim_obstacles".into(),
        action: Marker::DELETEALL as i32,
        ..Default::default()
    }];
    list.extend(obstacles.iter().map(|(id, s)| marker_of(*id, s, stamp)));
    MarkerArray { markers: list }
}
