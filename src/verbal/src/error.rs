//! One error type for everything verbal perception rejects. Each message is
//! one line that says what was wrong and why, so a ROS node can log it and
//! answer the sender with it; none of these ever comes from a panic.

use thiserror::Error;

#[derive(Debug, Clone, PartialEq, Error)]
pub enum VerbalError {
    /// The text is empty or holds only whitespace and punctuation.
    #[error("empty text: nothing to analyse")]
    EmptyText,
    /// The text is longer than `input::MAX_TEXT_BYTES`.
    #[error("text too long: {len} bytes (the limit is {limit} bytes)")]
    TextTooLong { len: usize, limit: usize },
    /// The bytes are not UTF-8; `valid_up_to` is where the first bad byte is.
    #[error("text is not valid UTF-8 (first bad byte at offset {valid_up_to})")]
    InvalidUtf8 { valid_up_to: usize },
    /// No person in the Human database owns this device address.
    #[error("unknown device {address:?}: no person in the Human database has this device address")]
    UnknownDevice { address: String },
    /// A person the request is about has neither a last known location nor a room.
    #[error("no destination for {person}: neither a last known location nor a room is known")]
    NoDestination { person: String },
    /// A value in a file (or in a record to register) is wrong: `origin` is the
    /// file or the operation, `field` a path such as `people[2].age`.
    #[error("{origin}: {field}: {problem}")]
    Invalid { origin: String, field: String, problem: String },
    /// The YAML of a file could not be parsed at all.
    #[error("{origin}: {problem}")]
    Parse { origin: String, problem: String },
    /// Reading or writing a file failed.
    #[error("{path}: {problem}")]
    Io { path: String, problem: String },
    /// The sentiment analyser failed on this text (it is caught, not a panic).
    #[error("sentiment analysis failed on this text")]
    Sentiment,
}

/// What the robot says when the failure is its own (a file it cannot write, say), not
/// something about the request.
pub const SPOKEN_INTERNAL_FAILURE: &str = "Sorry, something went wrong on my side.";

impl VerbalError {
    pub fn invalid(
        origin: impl Into<String>,
        field: impl Into<String>,
        problem: impl Into<String>,
    ) -> Self {
        VerbalError::Invalid { origin: origin.into(), field: field.into(), problem: problem.into() }
    }

    pub fn io(path: &std::path::Path, err: impl std::fmt::Display) -> Self {
        VerbalError::Io { path: path.display().to_string(), problem: err.to_string() }
    }

    /// A short sentence the robot can say (or the phone can show) to the sender.
    pub fn spoken(&self) -> &'static str {
        match self {
            VerbalError::EmptyText => "Sorry, I did not hear anything.",
            VerbalError::TextTooLong { .. } => {
                "Sorry, that was too long for me. Please say it in a shorter way."
            }
            VerbalError::InvalidUtf8 { .. } => "Sorry, I could not read that message.",
            VerbalError::UnknownDevice { .. } => {
                "Sorry, I do not know this phone yet. Please introduce yourself to me first."
            }
            VerbalError::NoDestination { .. } => "Sorry, I do not know where to find that person.",
            _ => SPOKEN_INTERNAL_FAILURE,
        }
    }
}

pub type Result<T> = std::result::Result<T, VerbalError>;
