//! What the perception node does about the people it recognised in a frame: it tells the
//! Human database where each one is and what they do, and (with `self_instructions`) turns
//! what it sees into the robot's own suggestions (`selfgen`, Section 4.2.1), each to be
//! carried out at the graph node of the room where the person is. Events in (a frame's
//! results, the time), decisions out; the node carries them out.

use crate::pipeline::FrameResult;
use crate::schedule;
use crate::selfgen::{Generator, Policy, Suggestion};

#[derive(Debug, Clone, PartialEq)]
pub enum Reaction {
    /// Tell the Human database that `name` is at graph node `node` (None: in no known room,
    /// keep the location it has) doing `activity`.
    Report { name: String, node: Option<i64>, activity: String },
    /// A suggestion for the planner, to be carried out at graph node `node`.
    Suggest { suggestion: Suggestion, node: i64 },
    /// A suggestion for a person in no known room: it cannot be sent.
    Unplaced(Suggestion),
}

#[derive(Debug)]
pub struct Reactor {
    generator: Generator,
    self_instructions: bool,
    /// A schedule entry is in force this many minutes after its time.
    schedule_window_min: u32,
}

impl Reactor {
    pub fn new(policy: Policy, self_instructions: bool, schedule_window_min: u32) -> Reactor {
        Reactor { generator: Generator::new(policy), self_instructions, schedule_window_min }
    }

    /// The reactions to one frame, person by person in the frame's order: `now_s` is the
    /// clock suggestions are stamped and rate-limited by, `minute` the minute of the day the
    /// schedules are read at, `schedule(name)` a person's schedule entries.
    pub fn react<'s>(
        &mut self,
        r: &FrameResult,
        now_s: f64,
        minute: u32,
        schedule: impl Fn(&str) -> Option<&'s [String]>,
    ) -> Vec<Reaction> {
        let mut out = Vec::new();
        for p in &r.people {
            let Some(id) = &p.identity else { continue };
            let node = p.place.as_ref().and_then(|pl| pl.node);
            let activity = &p.activity.label;
            out.push(Reaction::Report { name: id.name.clone(), node, activity: activity.clone() });
            if !self.self_instructions {
                continue;
            }
            let entry = schedule(&id.name)
                .and_then(|s| schedule::current(s, minute, self.schedule_window_min));
            for s in self.generator.observe(now_s, &id.name, activity, entry.as_ref()) {
                out.push(match node {
                    Some(node) => Reaction::Suggest { suggestion: s, node },
                    None => Reaction::Unplaced(s),
                });
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::BBox;
    use crate::pipeline::testing::{frame, Seen};

    fn seen<'a>(name: Option<&'a str>, node: Option<i64>, activity: &'a str) -> Seen<'a> {
        Seen { bbox: BBox::new(0.0, 0.0, 10.0, 10.0), name, shirt: None, node, activity }
    }

    #[test]
    fn known_people_are_reported_and_suggested_to_where_they_are() {
        let mut r = Reactor::new(Policy { stable_frames: 1, min_interval_s: 600.0 }, true, 60);
        let nap = vec!["14:00 nap".to_string()];
        let schedules = |n: &str| (n == "Frida").then_some(nap.as_slice());
        let f = frame(&[
            seen(None, Some(3), "read"),
            seen(Some("Dana"), Some(4), "read"),
            seen(Some("Frida"), None, "standing"),
        ]);
        let out = r.react(&f, 50.0, 14 * 60 + 10, schedules);
        assert_eq!(out.len(), 4, "{out:?}");
        assert_eq!(
            out[0],
            Reaction::Report { name: "Dana".into(), node: Some(4), activity: "read".into() }
        );
        assert_eq!(
            out[1],
            Reaction::Suggest {
                suggestion: Suggestion::OfferMusic { person: "Dana".into() },
                node: 4
            }
        );
        assert_eq!(
            out[2],
            Reaction::Report { name: "Frida".into(), node: None, activity: "standing".into() }
        );
        assert!(
            matches!(&out[3], Reaction::Unplaced(Suggestion::Remind { person, .. }) if person == "Frida")
        );
        // Rate-limited: the same frame again only reports.
        let again = r.react(&f, 51.0, 14 * 60 + 11, schedules);
        assert!(again.iter().all(|x| matches!(x, Reaction::Report { .. })), "{again:?}");
        // Off the schedule window: no reminder; without self_instructions: reports only.
        let mut quiet = Reactor::new(Policy { stable_frames: 1, min_interval_s: 600.0 }, false, 60);
        assert_eq!(quiet.react(&f, 0.0, 14 * 60 + 10, schedules).len(), 2);
        let mut late = Reactor::new(Policy { stable_frames: 1, min_interval_s: 600.0 }, true, 60);
        let f = frame(&[seen(Some("Frida"), Some(5), "standing")]);
        assert_eq!(late.react(&f, 0.0, 15 * 60 + 30, schedules).len(), 1);
    }
}
