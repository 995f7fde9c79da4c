//! Our message and service definitions are visible to the ROS tools (rosmsg/rossrv find them
//! through the generated Python modules and the package path).

use std::process::Command;

use crate::cmd;
use crate::error::{Error, Result};

/// (tool, type, a line the definition must contain; empty: it only has to be shown)
pub const DEFINITIONS: &[(&str, &str, &str)] = &[
    ("rosmsg", "Instruction", "int32 previous_id"),
    ("rosmsg", "Human", "string[] schedules"),
    ("rosmsg", "PlannerStatus", "float64 time_ratio"),
    ("rosmsg", "BoundingBoxes", "string Class"),
    ("rosmsg", "PersonPercepts", "float32[] activity_probabilities"),
    ("rosmsg", "Skeletons", ""),
    ("rosmsg", "VisionStatus", ""),
    ("rossrv", "AddInstruction", ""),
    ("rossrv", "CancelInstruction", ""),
    ("rossrv", "ListInstructions", ""),
    ("rossrv", "RegisterHuman", ""),
    ("rossrv", "ListHumans", ""),
    ("rossrv", "UpdateHuman", ""),
    ("rossrv", "EnrolPerson", ""),
];

pub fn run() -> Result<()> {
    for (tool, name, needle) in DEFINITIONS {
        let ty = format!("considerate_msgs/{name}");
        let shown = cmd::stdout(Command::new(tool).args(["show", &ty]));
        if !shown.is_ok_and(|text| text.contains(needle)) {
            return Err(Error::failed(format!("{tool} cannot show {ty}")));
        }
    }
    Ok(())
}
