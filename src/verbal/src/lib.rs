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
//! message bytes) with a [`HumanDb`] and an [`IdAllocator`]. A node that owns
//! the database file and an outbox uses [`PeopleStore`] and
//! [`Perception::hear`] (see `ARCHITECTURE.md`).
//!
//! ```
//! use considerate_planning::Priority;
//! use considerate_verbal::{Human, HumanDb, SequentialIds, VerbalAnalyzer};
//!
//! let mut db = HumanDb::new();
//! let mut alex = Human::new("Alex", "192.168.0.21");
//! alex.location = Some(0);
//! db.register(alex).unwrap();
//!
//! let analyzer = VerbalAnalyzer::default();
//! let mut ids = SequentialIds::starting_at(1);
//! let a = analyzer.analyze(&db, "192.168.0.21", "Chat with me, I feel bad.", 12.0, &mut ids).unwrap();
//! assert_eq!(a.reply, "Alex feels bad and may need to chat.");
//! let i = &a.instructions[0];
//! assert_eq!((i.function.as_str(), i.priority, i.gamma, i.beta), ("chat", Some(Priority::Negative), Some(5.0), Some(0.96)));
//! assert!(analyzer.analyze(&db, "10.9.9.9", "Chat with me.", 12.0, &mut ids).is_err());
//! ```

pub mod analyzer;
mod answers;
mod atomic_write;
pub mod clarify;
pub mod dictionary;
pub mod dictionary_spec;
pub mod error;
pub mod eval;
pub mod human;
pub mod human_db;
pub mod ids;
pub mod input;
mod jobs;
pub mod matcher;
pub mod moment;
pub mod outbox;
pub mod people_store;
pub mod perception;
pub mod places;
mod plan;
pub mod reply;
mod resolve;
mod select;
pub mod sentiment;
pub mod text;
pub mod timing;

pub use analyzer::{Analysis, VerbalAnalyzer};
pub use clarify::{Need, Pending};
pub use dictionary::Dictionary;
pub use error::{Result, VerbalError, SPOKEN_INTERNAL_FAILURE};
pub use human::{Gender, Human};
pub use human_db::{HumanDb, Registered};
pub use ids::{IdAllocator, SequentialIds};
pub use input::MAX_TEXT_BYTES;
pub use moment::{LocalTime, Moment};
pub use outbox::Outbox;
pub use people_store::{Note, PeopleStore};
pub use perception::{Accepted, Answer, Perception, Rejected};
pub use places::{load_home_aliases, parse_home_aliases, HomeAliases, Places};
pub use sentiment::{Mood, Sentiment, SentimentAnalyzer};
