//! The ROS crate's one error type. A node reports it (rate-limited on its runtime path) and
//! keeps running, or fails with it at start-up; the text names what is wrong and where.

/// What went wrong in a node's adapter code, or in a library it called.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// A ROS parameter is missing, of the wrong type or out of range.
    #[error("parameter {name}: {reason}")]
    Param { name: String, reason: String },
    /// A received message (or service request) cannot be used as it is.
    #[error("{what}: {reason}")]
    Message { what: String, reason: String },
    /// A file could not be read or written.
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    /// A file was read but its content is not what it should be.
    #[error("{path}: {reason}")]
    File { path: String, reason: String },
    /// A call into ROS (advertise, subscribe, a service, a lookup) failed.
    #[error("{what}: {reason}")]
    Ros { what: String, reason: String },
    /// Instruction ids ran out (a node's range, or int32).
    #[error("{0}")]
    IdsExhausted(String),
    #[error(transparent)]
    Planning(#[from] considerate_planning::PlanError),
    #[error(transparent)]
    Verbal(#[from] considerate_verbal::VerbalError),
    #[error(transparent)]
    Nav(#[from] considerate_nav::Error),
    #[error(transparent)]
    Vision(#[from] considerate_vision::Error),
}

impl Error {
    pub fn message(what: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        Error::Message { what: what.into(), reason: reason.to_string() }
    }
    pub fn file(path: impl std::fmt::Display, reason: impl std::fmt::Display) -> Self {
        Error::File { path: path.to_string(), reason: reason.to_string() }
    }
    pub fn io(path: impl std::fmt::Display, source: std::io::Error) -> Self {
        Error::Io { path: path.to_string(), source }
    }
    pub fn ros(what: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        Error::Ros { what: what.into(), reason: reason.to_string() }
    }
    pub fn param(name: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        Error::Param { name: name.into(), reason: reason.to_string() }
    }
}

pub type Result<T, E = Error> = std::result::Result<T, E>;
