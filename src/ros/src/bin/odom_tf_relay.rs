//! odom_tf_relay: on the real Pepper, naoqi_driver broadcasts odom -> base_link, while the
//! URDF (and REP 105) root the robot at base_footprint. pepper.launch moves the driver's
//! /tf into its own namespace and this node turns its odometry into tf
//! odom -> base_footprint instead.
//!
//!     rosrun considerate odom_tf_relay
//!
//! Subscribes `odom` (nav_msgs/Odometry, child base_link). base_link is 0.82 m above
//! base_footprint at the zero pose (the URDF's fixed joint), so the footprint is the
//! odometry's position projected to the floor (z = 0) with its yaw only: the URDF then
//! puts base_link back 0.82 m above it. Publishes tf
//! `~odom_frame_id` (odom) -> `~base_frame_id` (base_footprint) with the message's stamp.
use considerate_nav::Pose2D;
use considerate_ros::nav_common::*;
use considerate_ros::node::{advertise, fail};
use considerate_ros::publish::SendLogged;
use rosrust_msg::{nav_msgs, tf2_msgs};

fn main() {
    let _registration = considerate_ros::node::init("odom_tf_relay");
    considerate_ros::keep_sockets_low_latency();
    let odom_frame: String = param("~odom_frame_id", "odom".to_string());
    let base_frame: String = param("~base_frame_id", "base_footprint".to_string());
    let tf_pub: rosrust::Publisher<tf2_msgs::TFMessage> =
        advertise("/tf", 100).unwrap_or_else(|e| fail(e));
    let _sub = subscribe("odom", 50, move |m: nav_msgs::Odometry| {
        let p = &m.pose.pose;
        let yaw = match yaw_of(&p.orientation) {
            Some(y) => y,
            None => {
                rosrust::ros_warn!("odom_tf_relay: odometry with an invalid quaternion ignored");
                return;
            }
        };
        let pose = Pose2D::new(p.position.x, p.position.y, yaw);
        if !pose.is_finite() {
            rosrust::ros_warn!("odom_tf_relay: odometry with NaN ignored");
            return;
        }
        tf_pub.send_logged(tf_message(transform(
            &odom_frame,
            &base_frame,
            m.header.stamp,
            &pose,
            0.0,
        )));
    })
    .unwrap_or_else(|e| fail(e));
    rosrust::spin();
}
