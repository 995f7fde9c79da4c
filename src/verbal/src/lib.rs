//! Verbal perception for Considerate (Sections 3.3-3.4 and 4.2.1 of the
//! thesis), in plain Rust with no ROS: a phone's speech-to-text app sends a
//! recognised sentence with its device address; the sender is looked up in
//! the Human database, the sentence scored with VADER (thresholds +-0.05),
//! requested functions found with a YAML keyword dictionary, and the result
//! turned into `considerate_planning::InstructionSpec`s with the priorities
//! of Table 5-5, chained with `previous_id` for multi-step requests, plus a
//! short reply for the robot to say.
//!
//! Entry point: [`VerbalAnalyzer::analyze`] (or `analyze_bytes` for raw
//! message bytes) with a [`HumanDb`] and an [`IdAllocator`].

pub mod analyzer;
mod atomic_write;
pub mod dictionary;
pub mod error;
pub mod human;
pub mod human_db;
pub mod ids;
pub mod input;
pub mod matcher;
pub mod reply;
mod select;
pub mod sentiment;
pub mod text;

pub use analyzer::{Analysis, VerbalAnalyzer};
pub use dictionary::Dictionary;
pub use error::{Result, VerbalError};
pub use human::{Gender, Human};
pub use human_db::{HumanDb, Registered};
pub use ids::{IdAllocator, SequentialIds};
pub use input::MAX_TEXT_BYTES;
pub use sentiment::{Mood, Sentiment, SentimentAnalyzer};
