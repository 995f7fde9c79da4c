//! A costmap_2d-style layered costmap on the map's grid.
//!
//! * static layer: the map's occupied cells are lethal; unknown cells are NO_INFORMATION
//!   with track_unknown_space, free otherwise;
//! * obstacle layer: laser endpoints within obstacle_range mark cells, the rays up to them
//!   (within raytrace_range) clear cells; only this layer's own cells are ever cleared;
//! * inflation layer: the cost of a cell falls with its distance d from the nearest lethal
//!   cell: LETHAL at 0, INSCRIBED within the robot's inscribed radius r, then
//!   `252 * exp(-cost_scaling_factor * (d - r))` up to inflation_radius, FREE beyond.
//!
//! Both move_base planners read this one costmap; the "local costmap" that the ROS node
//! publishes is a rolling window of it ([`Costmap::window`]).

pub mod grid_diff;
pub mod layered;
pub mod params;
pub mod raytrace;

pub use grid_diff::{costmap_grid, window_grid, GridDiff, GridSend};
pub use layered::Costmap;
pub use params::CostmapParams;

/// costmap_2d's cost values.
pub const FREE_SPACE: u8 = 0;
pub const INSCRIBED_INFLATED_OBSTACLE: u8 = 253;
pub const LETHAL_OBSTACLE: u8 = 254;
pub const NO_INFORMATION: u8 = 255;

/// How costmap_2d's publisher writes a cost into a nav_msgs/OccupancyGrid cell.
pub fn occupancy_value(cost: u8) -> i8 {
    match cost {
        FREE_SPACE => 0,
        INSCRIBED_INFLATED_OBSTACLE => 99,
        LETHAL_OBSTACLE => 100,
        NO_INFORMATION => -1,
        c => (1 + (97 * (c as u32 - 1)) / 251) as i8,
    }
}
