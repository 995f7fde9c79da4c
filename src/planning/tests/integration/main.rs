//! The planning core's integration tests, one binary (one link, one run): the public API
//! driven as the node and the command-line tool drive it.
mod common;

mod buffer;
mod executive;
mod graph;
mod household;
mod model;
mod planners;
mod properties;
mod store;
