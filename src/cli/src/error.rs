//! The command's one error type: what the user gave that is wrong (the option or file named),
//! or what the core rejected. `main` prints it as one line.
use considerate_planning::PlanError;

#[derive(Debug, Clone, thiserror::Error)]
pub enum CliError {
    /// The command line: an option and what is wrong with it.
    #[error("{0}")]
    Usage(String),
    /// A file that cannot be read or written, or holds something else than it should.
    #[error("{path}: {reason}")]
    File { path: String, reason: String },
    /// The planning core rejected the input.
    #[error(transparent)]
    Plan(#[from] PlanError),
    /// A result that cannot be written out (a plot, JSON, YAML).
    #[error("{0}")]
    Output(String),
}

impl CliError {
    pub fn usage(msg: impl Into<String>) -> Self {
        CliError::Usage(msg.into())
    }
    pub fn file(path: impl std::fmt::Display, reason: impl std::fmt::Display) -> Self {
        CliError::File { path: path.to_string(), reason: reason.to_string() }
    }
}

pub type Result<T, E = CliError> = std::result::Result<T, E>;
