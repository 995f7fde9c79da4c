//! The robot's own instructions from what it sees (Section 4.2.1): someone
//! reading is offered music; someone doing something other than their
//! schedule says is reminded. An activity must hold for a few frames in a row
//! (one misread frame is not a reason to interrupt anyone), and each person
//! gets each kind of suggestion at most once per interval, so one long
//! observation never floods the planner.

use std::collections::HashMap;

use crate::schedule::{agrees, ScheduleEntry};

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Policy {
    /// Consecutive frames with the same activity before it counts.
    pub stable_frames: u32,
    /// Seconds between two suggestions of one kind to one person.
    pub min_interval_s: f64,
}

impl Default for Policy {
    fn default() -> Self {
        Policy { stable_frames: 3, min_interval_s: 600.0 }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub enum Suggestion {
    /// Reading: offer music (function "play_music").
    OfferMusic { person: String },
    /// Off schedule: remind (function "remind") of the entry.
    Remind { person: String, observed: String, entry: ScheduleEntry },
}

impl Suggestion {
    pub fn function(&self) -> &'static str {
        match self {
            Suggestion::OfferMusic { .. } => "play_music",
            Suggestion::Remind { .. } => "remind",
        }
    }
    pub fn person(&self) -> &str {
        match self {
            Suggestion::OfferMusic { person } | Suggestion::Remind { person, .. } => person,
        }
    }
}

#[derive(Debug, Default)]
pub struct Generator {
    pub policy: Policy,
    streak: HashMap<String, (String, u32)>,
    last: HashMap<(String, &'static str), f64>,
}

impl Generator {
    pub fn new(policy: Policy) -> Generator {
        Generator { policy, ..Generator::default() }
    }

    /// One frame's observation of a known person at time `now_s`.
    /// `scheduled`: the person's schedule entry in force now, if any.
    pub fn observe(
        &mut self,
        now_s: f64,
        person: &str,
        activity: &str,
        scheduled: Option<&ScheduleEntry>,
    ) -> Vec<Suggestion> {
        let s = self.streak.entry(person.to_string()).or_insert_with(|| (activity.to_string(), 0));
        if s.0 == activity {
            s.1 += 1;
        } else {
            *s = (activity.to_string(), 1);
        }
        if s.1 < self.policy.stable_frames {
            return Vec::new();
        }
        let mut out = Vec::new();
        if activity == "read" {
            out.push(Suggestion::OfferMusic { person: person.to_string() });
        }
        if let Some(e) = scheduled {
            if e.activity.is_some_and(|a| !agrees(activity, a)) {
                out.push(Suggestion::Remind {
                    person: person.to_string(),
                    observed: activity.to_string(),
                    entry: e.clone(),
                });
            }
        }
        out.retain(|sug| {
            let key = (person.to_string(), sug.function());
            match self.last.get(&key) {
                Some(&t) if now_s - t < self.policy.min_interval_s => false,
                _ => {
                    self.last.insert(key, now_s);
                    true
                }
            }
        });
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::schedule::parse;

    #[test]
    fn reading_offers_music_once_per_interval() {
        let mut g = Generator::new(Policy { stable_frames: 3, min_interval_s: 600.0 });
        assert!(g.observe(0.0, "Dana", "read", None).is_empty());
        assert!(g.observe(0.2, "Dana", "read", None).is_empty());
        assert_eq!(
            g.observe(0.4, "Dana", "read", None),
            [Suggestion::OfferMusic { person: "Dana".into() }]
        );
        for k in 0..1000 {
            assert!(g.observe(1.0 + k as f64 * 0.2, "Dana", "read", None).is_empty());
        }
        assert_eq!(g.observe(700.0, "Dana", "read", None).len(), 1);
        // A flicker restarts the count.
        let mut g = Generator::new(Policy::default());
        for a in ["read", "read", "sitting", "read", "read"] {
            assert!(g.observe(0.0, "Dana", a, None).is_empty());
        }
    }

    #[test]
    fn off_schedule_reminds() {
        let nap = parse("14:00 nap").unwrap();
        let mut g = Generator::new(Policy { stable_frames: 1, min_interval_s: 600.0 });
        let s = g.observe(0.0, "Bob", "watch_tv", Some(&nap));
        assert_eq!(s.len(), 1);
        assert!(
            matches!(&s[0], Suggestion::Remind { person, observed, .. } if person == "Bob" && observed == "watch_tv")
        );
        assert!(g.observe(10.0, "Bob", "watch_tv", Some(&nap)).is_empty());
        assert!(g.observe(0.0, "Eli", "lying", Some(&nap)).is_empty());
        // Another person is rate-limited on their own.
        assert_eq!(g.observe(11.0, "Alex", "eat", Some(&nap)).len(), 1);
    }
}
