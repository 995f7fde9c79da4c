//! The crate's one error type: everything verbal perception rejects, and the robot's own
//! failures on the way (files, ids, the outbox). Each message is one line that says what
//! was wrong and why, so a ROS node can log it and answer the sender with it; none of
//! these ever comes from a panic.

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
    /// The device address of a message is not UTF-8, so it cannot name anyone.
    #[error("the device address is not valid UTF-8")]
    DeviceNotUtf8,
    /// A message that could not even be parsed (truncated); `problem` says where.
    #[error("{problem}")]
    Malformed { problem: String },
    /// No person of this name in the Human database (an update about someone unknown).
    #[error("no person named {name:?} in the Human database")]
    UnknownPerson { name: String },
    /// A person's location or room is not a node of the household graph; `origin` is
    /// the operation or the file.
    #[error("{origin}: person {person:?}: {field}: {node} is not a node of the graph")]
    NotANode { origin: String, person: String, field: &'static str, node: i64 },
    /// The Human database file could be neither read nor moved aside: a change would
    /// overwrite it, so changes are refused until a person fixes it.
    #[error("the Human database file cannot be used: {why}")]
    DatabaseUnusable { why: String },
    /// Instruction ids could not be reserved (the id file, ids running out, or the
    /// allocator moving under an analysis). The robot's failure, not the request's.
    #[error("{problem}")]
    IdAllocator { problem: String },
    /// An accepted instruction could not be encoded or queued for the planner (the
    /// outbox file). The robot's failure, not the request's.
    #[error("{problem}")]
    Outbox { problem: String },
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
            VerbalError::InvalidUtf8 { .. } | VerbalError::Malformed { .. } => {
                "Sorry, I could not read that message."
            }
            VerbalError::UnknownDevice { .. } | VerbalError::DeviceNotUtf8 => {
                "Sorry, I do not know this phone yet. Please introduce yourself to me first."
            }
            VerbalError::NoDestination { .. } => "Sorry, I do not know where to find that person.",
            VerbalError::Invalid { .. }
            | VerbalError::Parse { .. }
            | VerbalError::Io { .. }
            | VerbalError::Sentiment
            | VerbalError::UnknownPerson { .. }
            | VerbalError::NotANode { .. }
            | VerbalError::DatabaseUnusable { .. }
            | VerbalError::IdAllocator { .. }
            | VerbalError::Outbox { .. } => SPOKEN_INTERNAL_FAILURE,
        }
    }
}

pub type Result<T> = std::result::Result<T, VerbalError>;
