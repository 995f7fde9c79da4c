//! pepper_sim's inputs from tests and the navigator: cmd_vel and the movable obstacles and
//! teleports of `~obstacle` / `~teleport` (visualization_msgs/Marker, PoseStamped), applied
//! to the simulator between steps, and the obstacles as rviz markers.
use crate::nav_common::*;
use crate::sim_outputs::warn_err;
use considerate_nav::sim::{Shape, Simulator};
use considerate_nav::{Pose2D, Twist};
use rosrust_msg::{geometry_msgs, visualization_msgs};
use std::collections::BTreeMap;

pub enum Command {
    Cmd(Twist),
    Add(i32, Shape),
    Delete(i32),
    DeleteAll,
    Teleport(Pose2D),
}

pub fn shape_of(m: &visualization_msgs::Marker) -> Option<Shape> {
    let yaw = yaw_of(&m.pose.orientation).unwrap_or(0.0);
    let (x, y) = (m.pose.position.x, m.pose.position.y);
    let s = match m.type_ as u8 {
        visualization_msgs::Marker::CYLINDER | visualization_msgs::Marker::SPHERE => {
            Shape::Circle { x, y, radius: m.scale.x / 2.0 }
        }
        visualization_msgs::Marker::CUBE => {
            Shape::Box { x, y, half_x: m.scale.x / 2.0, half_y: m.scale.y / 2.0, yaw }
        }
        _ => return None,
    };
    s.is_valid().then_some(s)
}

pub fn marker_of(id: i32, s: &Shape, stamp: rosrust::Time) -> visualization_msgs::Marker {
    let mut m = visualization_msgs::Marker {
        header: header("map", stamp),
        ns: "pepper_sim_obstacles".into(),
        id,
        action: 0,
        ..Default::default()
    };
    m.color = rosrust_msg::std_msgs::ColorRGBA { r: 0.9, g: 0.4, b: 0.1, a: 0.9 };
    match *s {
        Shape::Circle { x, y, radius } => {
            m.type_ = visualization_msgs::Marker::CYLINDER as i32;
            m.pose = ros_pose(&Pose2D::new(x, y, 0.0), 0.4);
            m.scale = geometry_msgs::Vector3 { x: 2.0 * radius, y: 2.0 * radius, z: 0.8 };
        }
        Shape::Box { x, y, half_x, half_y, yaw } => {
            m.type_ = visualization_msgs::Marker::CUBE as i32;
            m.pose = ros_pose(&Pose2D::new(x, y, yaw), 0.4);
            m.scale = geometry_msgs::Vector3 { x: 2.0 * half_x, y: 2.0 * half_y, z: 0.8 };
        }
    }
    m
}

/// The movable obstacles by the ids tests give them.
#[derive(Default)]
pub struct Obstacles {
    ids: BTreeMap<i32, u32>,
    shapes: BTreeMap<i32, Shape>,
}

impl Obstacles {
    pub fn apply(
        &mut self,
        sim: &mut Simulator,
        c: Command,
        markers: &rosrust::Publisher<visualization_msgs::MarkerArray>,
        stamp: rosrust::Time,
    ) {
        match c {
            Command::Cmd(t) => {
                if let Err(e) = sim.set_cmd_vel(t) {
                    rosrust::ros_warn!(
                        "pepper_sim: cmd_vel ({}, {}, {}) refused ({e:?}); stopping",
                        t.vx,
                        t.vy,
                        t.wz
                    );
                }
                return;
            }
            Command::Add(id, s) => {
                if let Some(old) = self.ids.remove(&id) {
                    sim.remove_obstacle(old);
                }
                match sim.add_obstacle(s) {
                    Ok(h) => {
                        self.ids.insert(id, h);
                        self.shapes.insert(id, s);
                    }
                    Err(e) => {
                        rosrust::ros_warn!("pepper_sim: obstacle {id} refused ({e:?})");
                    }
                }
            }
            Command::Delete(id) => {
                if let Some(h) = self.ids.remove(&id) {
                    sim.remove_obstacle(h);
                }
                self.shapes.remove(&id);
            }
            Command::DeleteAll => {
                for (_, h) in std::mem::take(&mut self.ids) {
                    sim.remove_obstacle(h);
                }
                self.shapes.clear();
            }
            Command::Teleport(p) => {
                sim.teleport(p);
                rosrust::ros_info!(
                    "pepper_sim: teleported to ({:.2}, {:.2}, {:.2})",
                    p.x,
                    p.y,
                    p.theta
                );
                return;
            }
        }
        let mut list = vec![visualization_msgs::Marker {
            ns: "pepper_sim_obstacles".into(),
            action: visualization_msgs::Marker::DELETEALL as i32,
            ..Default::default()
        }];
        list.extend(self.shapes.iter().map(|(id, s)| marker_of(*id, s, stamp)));
        warn_err("~obstacles", markers.send(visualization_msgs::MarkerArray { markers: list }));
    }
}
