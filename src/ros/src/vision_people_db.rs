//! The vision node's side of the Human database, which verbal_perception owns: the known
//! people's shirt colours and schedules (`/considerate/list_humans`, refreshed every 5 s) and
//! the locations and activities it reports (`/considerate/update_human`, when they change, at
//! most every 2 s per person). Without verbal_perception it goes on without (said once);
//! every service is probed first, because rosrust's client retries a missing one for seconds,
//! which would stall the frame loop.

use std::collections::HashMap;
use std::time::{Duration, Instant};

use considerate_vision::identify::{colors_from_flat, KnownShirt};
use rosrust_msg::considerate_msgs::{ListHumans, ListHumansReq, UpdateHuman, UpdateHumanReq};

const LIST: &str = "/considerate/list_humans";
const UPDATE: &str = "/considerate/update_human";
const REFRESH: Duration = Duration::from_secs(5);
const MIN_UPDATE_INTERVAL: Duration = Duration::from_secs(2);

/// Is the service there (within 200 ms)?
pub fn service_up(name: &str) -> bool {
    rosrust::is_ok() && rosrust::wait_for_service(name, Some(Duration::from_millis(200))).is_ok()
}

#[derive(Default)]
pub struct PeopleDb {
    pub shirts: Vec<KnownShirt>,
    schedules: HashMap<String, Vec<String>>,
    fetched: Option<Instant>,
    warned: bool,
    /// What was last told about each person: (room node, activity, when).
    sent: HashMap<String, (i32, String, Instant)>,
}

impl PeopleDb {
    pub fn schedule(&self, name: &str) -> Option<&[String]> {
        self.schedules.get(name).map(Vec::as_slice)
    }

    /// Fetch the people again when the last fetch is older than 5 s.
    pub fn refresh(&mut self) {
        if self.fetched.is_some_and(|t| t.elapsed() < REFRESH) {
            return;
        }
        self.fetched = Some(Instant::now());
        if !service_up(LIST) {
            self.warn_once(&format!("{LIST} is not available (verbal_perception owns the Human database); nobody can be recognised until it is"));
            return;
        }
        let res = rosrust::client::<ListHumans>(LIST)
            .map_err(|e| e.to_string())
            .and_then(|c| c.req(&ListHumansReq {}).map_err(|e| e.to_string()));
        match res.and_then(|r| r) {
            Ok(r) => {
                self.shirts = r
                    .people
                    .iter()
                    .filter_map(|h| {
                        Some(KnownShirt {
                            name: h.name.clone(),
                            colors: colors_from_flat(&h.shirt_color)?,
                        })
                    })
                    .collect();
                self.schedules =
                    r.people.iter().map(|h| (h.name.clone(), h.schedules.clone())).collect();
                self.warned = false;
            }
            Err(e) => {
                self.warn_once(&format!("{LIST}: {e}; nobody can be recognised until it answers"))
            }
        }
    }

    /// Tell the database where `name` is (`location`: a graph node, or LOCATION_KEEP) and
    /// what they do, when that changed; a refusal is logged, an absent service retried later.
    pub fn report(&mut self, name: &str, location: i32, activity: &str) {
        let changed = self.sent.get(name).is_none_or(|(l, a, t)| {
            (*l != location || a != activity) && t.elapsed() > MIN_UPDATE_INTERVAL
        });
        if !changed || !service_up(UPDATE) {
            return;
        }
        let req = UpdateHumanReq {
            name: name.to_string(),
            location,
            activity: activity.to_string(),
            shirt_color: Vec::new(),
        };
        match rosrust::client::<UpdateHuman>(UPDATE).map(|c| c.req(&req)) {
            Ok(Ok(Ok(res))) if res.ok => {
                self.sent
                    .insert(name.to_string(), (location, activity.to_string(), Instant::now()));
            }
            Ok(Ok(Ok(res))) => {
                rosrust::ros_warn!("vision_perception: update_human {name}: {}", res.reason);
            }
            _ => {} // verbal_perception went away: try again next frame
        }
    }

    fn warn_once(&mut self, what: &str) {
        if !self.warned {
            rosrust::ros_warn!("vision_perception: {what}");
            self.warned = true;
        }
    }
}
