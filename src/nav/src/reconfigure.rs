//! What the navigation nodes offer to dynamic_reconfigure, without ROS: for each of
//! upstream's reconfigure servers (move_base's own, its DWA planner's, each costmap's and
//! each costmap layer's; amcl's), the parameters of ours that can change while running,
//! with upstream's ranges (their .cfg files) and the value in force. A setting names the
//! private parameter the node reads it from (`param`), so a change is written there and
//! the node's parameters are read again by the same code (`NavParams::read`,
//! `AmclParams::read`) with the same clamps; the value shown is then what was read.
//!
//! Only parameters our nodes honour are listed (upstream's string and plugin options,
//! which select code we do not have, are not). Our navigator keeps one costmap, whose
//! rolling window is the local costmap: the local costmap's layers show, and set, the same
//! layer parameters as the global one's.
use crate::amcl::AmclParams;
use crate::navigator::{CostmapPublishing, NavParams};

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Bool,
    Int,
    Double,
}

impl Kind {
    /// dynamic_reconfigure's type name.
    pub fn type_name(self) -> &'static str {
        match self {
            Kind::Bool => "bool",
            Kind::Int => "int",
            Kind::Double => "double",
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Setting {
    /// its name on the server
    pub name: &'static str,
    /// the private parameter it is read from (without the `~`)
    pub param: String,
    pub kind: Kind,
    pub min: f64,
    pub max: f64,
    /// in force now (flags 0 / 1)
    pub value: f64,
    pub description: &'static str,
}

impl Setting {
    /// A requested value within the range, an integer for an int, 0 / 1 for a flag.
    pub fn admit(&self, v: f64) -> f64 {
        match self.kind {
            Kind::Bool => f64::from(v != 0.0),
            Kind::Int => v.round().clamp(self.min, self.max),
            Kind::Double => v.clamp(self.min, self.max),
        }
    }
}

/// One reconfigure server: its namespace under the node (empty: the node's own).
#[derive(Debug, Clone, PartialEq)]
pub struct Server {
    pub ns: String,
    pub settings: Vec<Setting>,
}

impl Server {
    pub fn setting(&self, name: &str) -> Option<&Setting> {
        self.settings.iter().find(|s| s.name == name)
    }
}

/// Builds one server's list: `prefix` is where its parameters are read from.
struct Table {
    prefix: String,
    settings: Vec<Setting>,
}

impl Table {
    fn new(prefix: &str) -> Self {
        Table { prefix: prefix.to_string(), settings: vec![] }
    }
    fn add(
        mut self,
        name: &'static str,
        kind: Kind,
        range: (f64, f64),
        value: f64,
        description: &'static str,
    ) -> Self {
        let param = format!("{}{name}", self.prefix);
        let (min, max) = range;
        self.settings.push(Setting { name, param, kind, min, max, value, description });
        self
    }
    fn double(self, name: &'static str, range: (f64, f64), value: f64, d: &'static str) -> Self {
        self.add(name, Kind::Double, range, value, d)
    }
    fn int(self, name: &'static str, range: (f64, f64), value: f64, d: &'static str) -> Self {
        self.add(name, Kind::Int, range, value, d)
    }
    fn flag(self, name: &'static str, value: bool, d: &'static str) -> Self {
        self.add(name, Kind::Bool, (0.0, 1.0), f64::from(value), d)
    }
    fn server(self, ns: &str) -> Server {
        Server { ns: ns.to_string(), settings: self.settings }
    }
}

const HZ: (f64, f64) = (0.0, 100.0);
const VEL: (f64, f64) = (-20.0, 20.0);
const POS: (f64, f64) = (0.0, 20.0);

/// move_base's ten servers: its own, DWAPlannerROS, and for each costmap the costmap's
/// and its static, obstacle and inflation layers'.
pub fn move_base_servers(p: &NavParams, publishing: &CostmapPublishing) -> Vec<Server> {
    let c = &p.costmap;
    let w = &p.dwa;
    let own = Table::new("")
        .double(
            "planner_frequency",
            HZ,
            p.planner_frequency,
            "global replanning rate while driving, Hz (0: on a new goal or a blocked path only)",
        )
        .double("controller_frequency", HZ, p.controller_frequency, "control loop rate, Hz")
        .double(
            "planner_patience",
            (0.0, 100.0),
            p.planner_patience,
            "how long to try for a plan before recoveries, s",
        )
        .double(
            "controller_patience",
            (0.0, 100.0),
            p.controller_patience,
            "how long to try for a command before recoveries, s",
        )
        .int(
            "max_planning_retries",
            (-1.0, 1000.0),
            p.max_planning_retries as f64,
            "planning attempts before recoveries (-1: planner_patience decides)",
        )
        .double(
            "conservative_reset_dist",
            (0.0, 50.0),
            p.conservative_reset_dist,
            "the conservative reset clears obstacles farther than this, m",
        )
        .flag(
            "recovery_behavior_enabled",
            p.recovery_behavior_enabled,
            "run recovery behaviours when stuck",
        )
        .flag(
            "clearing_rotation_allowed",
            p.clearing_rotation_allowed,
            "rotate in place as a recovery",
        )
        .double(
            "oscillation_timeout",
            (0.0, 60.0),
            p.oscillation_timeout,
            "no progress for this long starts recoveries, s (0: never)",
        )
        .double(
            "oscillation_distance",
            (0.0, 10.0),
            p.oscillation_distance,
            "moving this far is progress, m",
        )
        .server("");
    let dwa = Table::new("DWAPlannerROS/")
        .double("max_vel_trans", POS, w.max_vel_trans, "largest translational speed, m/s")
        .double(
            "min_vel_trans",
            POS,
            w.min_vel_trans,
            "smallest translational speed of a moving command, m/s",
        )
        .double("max_vel_x", VEL, w.max_vel_x, "largest forward speed, m/s")
        .double("min_vel_x", VEL, w.min_vel_x, "smallest forward speed (negative: backwards), m/s")
        .double("max_vel_y", VEL, w.max_vel_y, "largest sideways speed, m/s")
        .double("min_vel_y", VEL, w.min_vel_y, "smallest sideways speed, m/s")
        .double("max_vel_theta", POS, w.max_vel_theta, "largest turn rate, rad/s")
        .double(
            "min_vel_theta",
            POS,
            w.min_vel_theta,
            "smallest turn rate of a turning command, rad/s",
        )
        .double("acc_lim_x", POS, w.acc_lim_x, "forward acceleration limit, m/s^2")
        .double("acc_lim_y", POS, w.acc_lim_y, "sideways acceleration limit, m/s^2")
        .double("acc_lim_theta", POS, w.acc_lim_theta, "turn acceleration limit, rad/s^2")
        .double(
            "xy_goal_tolerance",
            (0.001, 10.0),
            w.xy_goal_tolerance,
            "goal reached within this distance, m",
        )
        .double(
            "yaw_goal_tolerance",
            (0.001, 10.0),
            w.yaw_goal_tolerance,
            "and within this heading, rad",
        )
        .double(
            "trans_stopped_vel",
            (0.0, 10.0),
            w.trans_stopped_vel,
            "slower than this is stopped, m/s",
        )
        .double(
            "theta_stopped_vel",
            (0.0, 10.0),
            w.theta_stopped_vel,
            "turning slower than this is stopped, rad/s",
        )
        .double("sim_time", (0.0, 10.0), w.sim_time, "how far ahead trajectories are simulated, s")
        .double(
            "sim_granularity",
            (0.0, 5.0),
            w.sim_granularity,
            "step between checked points of a trajectory, m",
        )
        .double(
            "angular_sim_granularity",
            (0.0, 10.0),
            w.angular_sim_granularity,
            "angular step between checked points, rad",
        )
        .double(
            "path_distance_bias",
            (0.0, 5.0),
            w.path_distance_bias,
            "weight of staying on the global plan",
        )
        .double(
            "goal_distance_bias",
            (0.0, 5.0),
            w.goal_distance_bias,
            "weight of getting to the goal",
        )
        .double("occdist_scale", (0.0, 5.0), w.occdist_scale, "weight of keeping off obstacles")
        .double(
            "forward_point_distance",
            (-5.0, 5.0),
            w.forward_point_distance,
            "the scored point ahead of the robot, m",
        )
        .int("vx_samples", (1.0, 300.0), w.vx_samples as f64, "forward speeds sampled")
        .int("vy_samples", (1.0, 300.0), w.vy_samples as f64, "sideways speeds sampled")
        .int("vth_samples", (1.0, 300.0), w.vth_samples as f64, "turn rates sampled")
        .server("DWAPlannerROS");
    let global = Table::new("global_costmap/")
        .double(
            "publish_frequency",
            HZ,
            publishing.global_hz,
            "how often the costmap is published, Hz",
        )
        .double(
            "robot_radius",
            (0.0, 10.0),
            c.robot_radius,
            "radius the costmap inflates as lethal, m",
        )
        .server("global_costmap");
    let local = Table::new("local_costmap/")
        .double(
            "publish_frequency",
            HZ,
            publishing.local_hz,
            "how often the window and the footprint are published, Hz",
        )
        .int(
            "width",
            (1.0, 100.0),
            publishing.local_size.round(),
            "side of the published window about the robot, m",
        )
        .double(
            "footprint_padding",
            (0.0, 10.0),
            publishing.footprint_padding,
            "the published footprint is grown by this, m",
        )
        .server("local_costmap");
    let mut servers = vec![own, dwa, global, local];
    for costmap in ["global_costmap", "local_costmap"] {
        // one costmap: both costmaps' layers are read from the global one's names
        let statics = Table::new("global_costmap/static_layer/")
            .flag("enabled", c.static_layer_enabled, "the map's walls are obstacles")
            .server(&format!("{costmap}/static_layer"));
        let obstacles = Table::new("global_costmap/obstacle_layer/")
            .flag(
                "footprint_clearing_enabled",
                c.footprint_clearing_enabled,
                "clear laser obstacles under the robot",
            )
            .double(
                "obstacle_range",
                (0.0, 50.0),
                c.obstacle_range,
                "laser returns within this mark obstacles, m",
            )
            .double(
                "raytrace_range",
                (0.0, 50.0),
                c.raytrace_range,
                "beams clear free space up to this, m",
            )
            .server(&format!("{costmap}/obstacle_layer"));
        let inflation = Table::new("global_costmap/inflation_layer/")
            .double(
                "cost_scaling_factor",
                (0.0, 100.0),
                c.cost_scaling_factor,
                "how fast the cost falls off obstacles",
            )
            .double(
                "inflation_radius",
                (0.0, 50.0),
                c.inflation_radius,
                "costs reach this far from obstacles, m",
            )
            .server(&format!("{costmap}/inflation_layer"));
        servers.extend([statics, obstacles, inflation]);
    }
    servers
}

/// amcl's server.
pub fn amcl_server(p: &AmclParams) -> Server {
    let alpha = (0.0, 10.0);
    Table::new("")
        .int("min_particles", (0.0, 1000.0), p.min_particles as f64, "fewest particles")
        .int("max_particles", (0.0, 10000.0), p.max_particles as f64, "most particles")
        .double("kld_err", (0.0, 1.0), p.kld_err, "KLD sampling: largest error of the estimate")
        .double("kld_z", (0.0, 1.0), p.kld_z, "KLD sampling: upper quantile")
        .double(
            "update_min_d",
            (0.0, 5.0),
            p.update_min_d,
            "the filter runs after moving this far, m",
        )
        .double(
            "update_min_a",
            (0.0, std::f64::consts::TAU),
            p.update_min_a,
            "or turning this far, rad",
        )
        .int(
            "resample_interval",
            (0.0, 20.0),
            p.resample_interval as f64,
            "filter runs between resamplings",
        )
        .double(
            "recovery_alpha_slow",
            (0.0, 0.5),
            p.recovery_alpha_slow,
            "slow average of the weights (0: no random particles)",
        )
        .double(
            "recovery_alpha_fast",
            (0.0, 1.0),
            p.recovery_alpha_fast,
            "fast average of the weights",
        )
        .double(
            "laser_min_range",
            (-1.0, 1000.0),
            p.laser_min_range,
            "shorter beams are ignored, m (-1: the scan's)",
        )
        .double(
            "laser_max_range",
            (-1.0, 1000.0),
            p.laser_max_range,
            "longer beams are ignored, m (-1: the scan's)",
        )
        .int("laser_max_beams", (0.0, 250.0), p.laser_max_beams as f64, "beams of a scan used")
        .double(
            "laser_z_hit",
            (0.0, 10.0),
            p.laser_z_hit,
            "weight of the hit part of the beam model",
        )
        .double("laser_z_rand", (0.0, 10.0), p.laser_z_rand, "weight of the random part")
        .double("laser_sigma_hit", (0.0, 10.0), p.laser_sigma_hit, "spread of a hit, m")
        .double(
            "laser_likelihood_max_dist",
            (0.0, 20.0),
            p.laser_likelihood_max_dist,
            "the likelihood field's reach, m",
        )
        .double("odom_alpha1", alpha, p.odom_alpha1, "rotation noise from rotation")
        .double("odom_alpha2", alpha, p.odom_alpha2, "rotation noise from translation")
        .double("odom_alpha3", alpha, p.odom_alpha3, "translation noise from translation")
        .double("odom_alpha4", alpha, p.odom_alpha4, "translation noise from rotation")
        .double("odom_alpha5", alpha, p.odom_alpha5, "sideways noise (omni model)")
        .server("")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::footprint::Footprint;
    use crate::param_source::{ParamList, ParamSource};

    /// Every setting is read back by the parameter code from its `param`: setting it there
    /// and reading the parameters again shows the new value.
    fn round_trip(servers: impl Fn(&dyn ParamSource) -> Vec<Server>) {
        let before = servers(&ParamList::default());
        for server in &before {
            for s in &server.settings {
                let v = s.admit(if s.kind == Kind::Bool {
                    1.0 - s.value
                } else {
                    s.value * 0.5 + s.min.max(0.0) + 1.0
                });
                let v = s.admit(v);
                let after = servers(&ParamList::new(&[(s.param.as_str(), v)]));
                let got = after
                    .iter()
                    .find(|x| x.ns == server.ns)
                    .and_then(|x| x.setting(s.name))
                    .unwrap();
                assert_eq!(got.value, v, "{}/{} read from {}", server.ns, s.name, s.param);
            }
        }
    }

    #[test]
    fn every_move_base_setting_is_a_parameter_the_navigator_reads() {
        round_trip(|src| {
            let p = NavParams::read(src, Footprint::default());
            move_base_servers(&p, &CostmapPublishing::read(src))
        });
        let names: Vec<_> = move_base_servers(&NavParams::pepper(), &CostmapPublishing::default())
            .iter()
            .map(|s| s.ns.clone())
            .collect();
        assert_eq!(names.len(), 10);
        assert!(names.iter().any(|n| n == "local_costmap/inflation_layer"));
        assert!(names.iter().any(|n| n.is_empty()), "move_base's own");
    }

    #[test]
    fn every_amcl_setting_is_a_parameter_the_localizer_reads() {
        round_trip(|src| vec![amcl_server(&AmclParams::read(src))]);
    }

    #[test]
    fn values_are_admitted_within_range_and_type() {
        let s = amcl_server(&AmclParams::pepper());
        let max = s.setting("max_particles").unwrap();
        assert_eq!(max.admit(1e9), 10000.0);
        assert_eq!(max.admit(12.4), 12.0);
        let z = s.setting("kld_z").unwrap();
        assert_eq!(z.admit(-3.0), 0.0);
        let mb = move_base_servers(&NavParams::pepper(), &CostmapPublishing::default());
        assert_eq!(mb[0].setting("recovery_behavior_enabled").unwrap().admit(5.0), 1.0);
    }
}
