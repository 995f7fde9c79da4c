//! What vision_perception does about the people of a frame (`reactions::Reactor` decides):
//! tells the Human database where the known ones are, puts the robot's own suggestions into
//! its outbox for the task planner (self-generated ids from VISION_ID_BASE up, kept in
//! `~id_file`), and greets a stranger.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};

use considerate_planning::priority::{PriorityTable, RewardModel};
use considerate_vision::enrolment::{biggest_stranger, Strangers};
use considerate_vision::pipeline::FrameResult;
use considerate_vision::reactions::{Reaction, Reactor};
use considerate_vision::selfgen::Suggestion;

use crate::error::Result;
use crate::instruction_outbox::Outbox;
use crate::persistent_ids::PersistentIds;
use crate::vision_outputs::Outputs;
use crate::vision_people_db::PeopleDb;
use crate::vision_percepts::suggestion_msg;
use crate::vision_settings::Settings;

/// Self-generated instruction ids start here, apart from verbal perception's clock-based
/// ids; someone else's duplicate is retried with the next id.
pub const VISION_ID_BASE: i64 = 1_000_000_000;

const GREETING: &str = "Hello! I don't think we have met. What is your name?";

pub struct Reactions {
    reactor: Reactor,
    outbox: Outbox,
    priority: RewardModel,
    suggestion_duration: f64,
    strangers: Arc<Mutex<Strangers>>,
}

/// The times a frame is reacted to at.
pub struct Now {
    /// The ROS clock: suggestions are stamped and rate-limited by it.
    pub ros: f64,
    /// Seconds on the node's monotonic clock: strangers are timed by it.
    pub wall: f64,
    pub minute_of_day: u32,
}

impl Reactions {
    pub fn new(s: &Settings, strangers: Arc<Mutex<Strangers>>) -> Result<Reactions> {
        let unix = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map_or(0, |d| d.as_secs());
        let id_file = Some(PathBuf::from(&s.id_file)).filter(|_| !s.id_file.is_empty());
        let ids = PersistentIds::open(id_file, unix)?;
        let outbox = Outbox::new(ids, VISION_ID_BASE, s.outbox_file.clone(), "vision_perception")?;
        Ok(Reactions {
            reactor: Reactor::new(s.suggestions, s.self_instructions, s.schedule_window_min),
            outbox,
            priority: PriorityTable::default().self_generated,
            suggestion_duration: s.suggestion_duration,
            strangers,
        })
    }

    /// React to one frame's results, then send what the outbox holds.
    pub fn act(&mut self, r: &FrameResult, people: &mut PeopleDb, out: &Outputs, now: &Now) {
        let known = people.known();
        let reactions = self.reactor.react(r, now.ros, now.minute_of_day, |n| known.schedule(n));
        for reaction in reactions {
            match reaction {
                Reaction::Report { name, node, activity } => {
                    people.report(&name, node, &activity, now.wall)
                }
                Reaction::Suggest { suggestion, node } => self.suggest(&suggestion, node, now.ros),
                Reaction::Unplaced(s) => {
                    rosrust::ros_warn!(
                        "vision_perception: {} for {}: the person is in no known room; not sent",
                        s.function(),
                        s.person()
                    );
                }
            }
        }
        if let Some(shirt) = biggest_stranger(r) {
            let mut strangers = self.strangers.lock().unwrap_or_else(|e| e.into_inner());
            if strangers.seen(shirt, now.wall) {
                out.say(GREETING);
            }
        }
        self.outbox.flush();
    }

    /// Send what the outbox holds (again, when unanswered).
    pub fn flush(&mut self) {
        self.outbox.flush();
    }

    fn suggest(&mut self, s: &Suggestion, node: i64, now: f64) {
        let id = match self.outbox.next_id() {
            Ok(i) => i,
            Err(e) => {
                rosrust::ros_err!("vision_perception: {e}");
                return;
            }
        };
        let msg = suggestion_msg(s, id, node, now, self.priority, self.suggestion_duration);
        rosrust::ros_info!(
            "vision_perception: suggestion {} for {} ({})",
            s.function(),
            s.person(),
            msg.status
        );
        if let Err(e) = self.outbox.push(msg) {
            rosrust::ros_err!(
                "vision_perception: suggestion {} for {} not queued: {e}",
                s.function(),
                s.person()
            );
        }
    }
}
