//! Considerate's task-planning core (Chapter 4 of the thesis): instructions
//! whose rewards decay while they wait (Table 4-1, Eq. 4-2), a semantic
//! graph with shortest paths, planners that order the instructions, and an
//! online simulator that executes a plan the way the robot would.
//!
//! Plain Rust: no ROS, OpenCV or ONNX. The ROS task-planner node and the
//! `considerate` command are thin layers over this crate.

pub mod buffer;
pub mod day_player;
pub mod error;
pub mod eval;
pub mod executive;
pub mod graph;
pub mod instruction;
pub mod persist;
pub mod planner_node;
pub mod planners;
pub mod position;
pub mod priority;
pub mod rng;
pub mod scenario;
pub mod sim;
pub mod store;
pub mod travel;
pub mod travel_file;

pub use buffer::{Task, TaskBuffer, TaskState};
pub use error::{PlanError, Result};
pub use graph::{Graph, GraphSpec};
pub use instruction::{Instruction, InstructionSpec, InstructionType};
pub use planners::{by_name, Planner, PLANNERS};
pub use priority::{Priority, PriorityTable};
pub use scenario::{Scenario, ScenarioSpec};
pub use sim::{simulate, Outcome};
pub use travel::TravelModel;
