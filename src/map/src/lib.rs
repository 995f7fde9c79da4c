//! Occupancy grids for Considerate, without ROS.
//!
//! * [`mapfile`]: map_server-format YAML + PGM/PPM loading with map_server's exact pixel
//!   semantics (trinary / scale / raw, negate, thresholds, rows flipped so that cell (0,0) is
//!   the lower-left corner).
//! * [`mapsave`]: saving a grid as map_saver does (PGM + YAML that map_server reads back).
//! * [`grid`]: the occupancy grid type.
//! * [`pnm`]: a small PGM/PPM reader and PGM writer.
//! * [`inflate`] and [`astar`]: obstacle inflation by the robot radius and shortest
//!   free-space paths on the grid.
//! * [`raycast`]: a ray's walk through the grid's cells (the simulated laser and depth camera).
//! * [`graph`]: the topological graph YAML (nodes + undirected edges) with validation.
//! * [`household`]: the generator of the thesis household (Section 5.1, Fig. 4-4, Fig. 4-7);
//!   [`flat`]: a second home (a flat along a long corridor); [`canvas`]: what both draw on.

pub mod astar;
pub mod canvas;
pub mod distance;
pub mod editor;
pub mod error;
pub mod flat;
pub mod graph;
pub mod grid;
pub mod household;
pub mod inflate;
pub mod mapfile;
pub mod mapsave;
pub mod outline;
pub mod pnm;
pub mod propose;
pub mod raycast;
pub mod segment;

pub use error::MapError;
pub use grid::OccupancyGrid;
pub use mapfile::{load_map, load_map_yaml, MapMeta, Mode};
