//! The *Human* data structure of Table 3-1, as one entry of the YAML
//! database. Field types follow `considerate_msgs/Human` where they can
//! (age fits an int8; shirt colours are RGB bytes), plus `room`: the node where
//! the person can be looked for when their last location is unknown.

use crate::error::{Result, VerbalError};
use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Gender {
    Male,
    Female,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Human {
    /// Unique (case-insensitively), as the robot says it.
    pub name: String,
    /// The phone's address (IP address in the thesis); unique.
    pub device_address: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gender: Option<Gender>,
    /// Years, 0..=127 (int8 in the message).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub age: Option<u8>,
    /// Shirt colours as RGB triples 0..=255 (chest, right shoulder, left
    /// shoulder: Algorithm 3-1), as uint8[] in considerate_msgs/Human.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub shirt_color: Vec<u8>,
    /// Last known location: a node id of the household graph.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub location: Option<i64>,
    /// The person's own room (node id): where to go when `location` is unknown.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub room: Option<i64>,
    /// Current activity as visual perception names it ("reading").
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub activity: Option<String>,
    /// Predefined schedules, one free-text entry each ("08:00 breakfast").
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub schedules: Vec<String>,
}

/// Longest name or device address accepted; both travel in messages and replies.
pub const MAX_NAME_CHARS: usize = 64;

impl Human {
    /// A person with only the two fields needed to talk to them.
    pub fn new(name: impl Into<String>, device_address: impl Into<String>) -> Human {
        Human {
            name: name.into(),
            device_address: device_address.into(),
            gender: None,
            age: None,
            shirt_color: Vec::new(),
            location: None,
            room: None,
            activity: None,
            schedules: Vec::new(),
        }
    }

    /// Where to look for the person: the last known location, else the room.
    pub fn whereabouts(&self) -> Option<i64> {
        self.location.or(self.room)
    }

    /// Check every field on its own; `origin` names the file or operation,
    /// `field` is this record's path (`people[2]`).
    pub fn validate(&self, origin: &str, field: &str) -> Result<()> {
        let bad = |f: &str, problem: String| {
            Err(VerbalError::invalid(origin, format!("{field}.{f}"), problem))
        };
        check_label(&self.name, "name", origin, &format!("{field}.name"))?;
        check_label(
            &self.device_address,
            "device address",
            origin,
            &format!("{field}.device_address"),
        )?;
        if self.device_address.chars().any(char::is_whitespace) {
            return bad(
                "device_address",
                format!("{:?} must not contain whitespace", self.device_address),
            );
        }
        if let Some(age) = self.age {
            if age > 127 {
                return bad("age", format!("{age} must be 0..=127"));
            }
        }
        for (name, node) in [("location", self.location), ("room", self.room)] {
            if let Some(n) = node {
                if n < 0 {
                    return bad(
                        name,
                        format!("{n} must be a node id >= 0 (leave it out when unknown)"),
                    );
                }
            }
        }
        if let Some(a) = &self.activity {
            if a.trim().is_empty() || a.contains('\n') {
                return bad(
                    "activity",
                    "must be a one-line name (leave it out when unknown)".into(),
                );
            }
        }
        if let Some(i) = self.schedules.iter().position(|s| s.trim().is_empty()) {
            return bad(&format!("schedules[{i}]"), "must not be empty".into());
        }
        Ok(())
    }
}

/// A name or device address (`what`) at `origin`/`field`: one line, trimmed, not too long.
fn check_label(s: &str, what: &str, origin: &str, field: &str) -> Result<()> {
    let problem = if s.trim().is_empty() {
        format!("the {what} must not be empty")
    } else if s.trim() != s {
        format!("{s:?}: the {what} must not start or end with whitespace")
    } else if s.chars().count() > MAX_NAME_CHARS {
        format!("the {what} is longer than {MAX_NAME_CHARS} characters")
    } else if s.chars().any(char::is_control) {
        format!("{s:?}: the {what} must not contain control characters")
    } else {
        return Ok(());
    };
    Err(VerbalError::invalid(origin, field, problem))
}
