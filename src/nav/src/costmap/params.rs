//! Costmap parameters, named as costmap_2d's (and its layers').
use crate::pepper;

#[derive(Debug, Clone, PartialEq)]
pub struct CostmapParams {
    /// the inscribed radius of the (round) robot, m (costmap_2d: robot_radius)
    pub robot_radius: f64,
    pub inflation_radius: f64,
    pub cost_scaling_factor: f64,
    /// laser endpoints farther than this do not mark, m
    pub obstacle_range: f64,
    /// rays clear free space up to this range, m
    pub raytrace_range: f64,
    pub track_unknown_space: bool,
    /// static layer: map values at or above this are lethal
    pub lethal_threshold: i8,
    /// clear the obstacle layer under the robot's footprint (footprint_clearing_enabled)
    pub footprint_clearing_enabled: bool,
    /// the map's walls count (static_layer/enabled); off: only what the laser sees
    pub static_layer_enabled: bool,
}

impl Default for CostmapParams {
    /// costmap_2d's defaults, except the radius: Pepper's (with a 5 cm margin) instead of
    /// 0.46 m, which would close the household's 0.9 m doors.
    fn default() -> Self {
        CostmapParams {
            robot_radius: pepper::INSCRIBED_RADIUS,
            inflation_radius: 0.55,
            cost_scaling_factor: 10.0,
            obstacle_range: 2.5,
            raytrace_range: 3.0,
            track_unknown_space: false,
            lethal_threshold: 100,
            footprint_clearing_enabled: true,
            static_layer_enabled: true,
        }
    }
}
