//! One error type for everything the core rejects. Every message names the
//! field that is wrong and why, so a command-line tool or a ROS node can show
//! it as one line (prefixed with the file it came from).

use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum PlanError {
    /// A value in the input is wrong: `field` is a path such as
    /// `instructions[3].beta` and `problem` says what is wrong with it.
    #[error("{field}: {problem}")]
    Invalid { field: String, problem: String },
    /// The YAML could not be parsed at all (syntax or type errors).
    #[error("{0}")]
    Parse(String),
    /// A planner cannot handle this input (for example too many
    /// instructions for the exact planner).
    #[error("planner {planner}: {problem}")]
    Planner { planner: String, problem: String },
}

impl PlanError {
    pub fn invalid(field: impl Into<String>, problem: impl Into<String>) -> Self {
        PlanError::Invalid { field: field.into(), problem: problem.into() }
    }
}

pub type Result<T> = std::result::Result<T, PlanError>;
