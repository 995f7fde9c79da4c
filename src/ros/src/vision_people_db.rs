//! The vision node's side of the Human database, which verbal_perception owns: the known
//! people's shirt colours and schedules (`/considerate/list_humans`) and the locations and
//! activities it reports (`/considerate/update_human`), with `KnownPeople`'s bookkeeping
//! (when to fetch, what is news). Without verbal_perception it goes on without (said once);
//! every service is probed first, because rosrust's client retries a missing one for
//! seconds, which would stall the frame loop.

use std::time::Duration;

use considerate_vision::known_people::KnownPeople;
use rosrust_msg::considerate_msgs::{ListHumans, ListHumansReq, UpdateHuman, UpdateHumanReq};

use crate::error::{Error, Result};

const LIST: &str = "/considerate/list_humans";
const UPDATE: &str = "/considerate/update_human";

/// Is the service there (within 200 ms)?
pub fn service_up(name: &str) -> bool {
    rosrust::is_ok() && rosrust::wait_for_service(name, Some(Duration::from_millis(200))).is_ok()
}

/// One call of service `name`: the reply, or why there is none.
pub fn call<S: rosrust::ServicePair>(name: &str, req: &S::Request) -> Result<S::Response> {
    let client = rosrust::client::<S>(name).map_err(|e| Error::ros(name, e))?;
    client.req(req).map_err(|e| Error::ros(name, e))?.map_err(|e| Error::ros(name, e))
}

#[derive(Default)]
pub struct PeopleDb {
    known: KnownPeople,
}

impl PeopleDb {
    pub fn known(&self) -> &KnownPeople {
        &self.known
    }

    /// Fetch the people again when that is due at `now` (monotonic seconds).
    pub fn refresh(&mut self, now: f64) {
        if !self.known.fetch_due(now) {
            return;
        }
        if !service_up(LIST) {
            self.unavailable(&format!("{LIST} is not available (verbal_perception owns the Human database); nobody can be recognised until it is"));
            return;
        }
        match call::<ListHumans>(LIST, &ListHumansReq {}) {
            Ok(r) => self.known.fetched(
                r.people
                    .iter()
                    .map(|h| (h.name.as_str(), h.shirt_color.as_slice(), h.schedules.as_slice())),
            ),
            Err(e) => self.unavailable(&format!("{e}; nobody can be recognised until it answers")),
        }
    }

    /// Tell the database where `name` is (`node`: a graph node, None: keep the location) and
    /// what they do, when that is news; a refusal is logged, an absent service retried later.
    pub fn report(&mut self, name: &str, node: Option<i64>, activity: &str, now: f64) {
        if !self.known.report_due(name, node, activity, now) || !service_up(UPDATE) {
            return;
        }
        let req = UpdateHumanReq {
            name: name.to_string(),
            location: node.map_or(UpdateHumanReq::LOCATION_KEEP, |n| n as i32),
            activity: activity.to_string(),
            shirt_color: Vec::new(),
        };
        match call::<UpdateHuman>(UPDATE, &req) {
            Ok(res) if res.ok => self.known.reported(name, node, activity, now),
            Ok(res) => {
                rosrust::ros_warn!("vision_perception: update_human {name}: {}", res.reason);
            }
            // verbal_perception went away meanwhile: the next frame tries again
            Err(_) => {}
        }
    }

    fn unavailable(&mut self, what: &str) {
        if self.known.unavailable() {
            rosrust::ros_warn!("vision_perception: {what}");
        }
    }
}
