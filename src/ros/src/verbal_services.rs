//! verbal_perception's Human-database services (register, list, update) over the
//! library's `PeopleStore`: request in, response out; the store's notes are logged.

use crate::verbal_io::{apply_update, human_from_request, human_to_msg};
use considerate_verbal::{Note, PeopleStore, Registered};
use rosrust_msg::considerate_msgs::{
    ListHumansRes, RegisterHumanReq, RegisterHumanRes, UpdateHumanReq, UpdateHumanRes,
};

/// Log what the store has to say, under the node's name.
pub fn log_notes(people: &mut PeopleStore) {
    for note in people.take_notes() {
        match note {
            Note::Info(s) => {
                rosrust::ros_info!("verbal_perception: {s}");
            }
            Note::Warn(s) => {
                rosrust::ros_warn!("verbal_perception: {s}");
            }
            Note::Error(s) => {
                rosrust::ros_err!("verbal_perception: {s}");
            }
        }
    }
}

/// /considerate/register_human: add or replace a person, saved before the answer.
pub fn register(people: &mut PeopleStore, req: &RegisterHumanReq) -> RegisterHumanRes {
    let done = people.register(human_from_request(req));
    log_notes(people);
    let n = people.len() as i32;
    match done {
        Ok(d) => RegisterHumanRes {
            ok: true,
            reason: String::new(),
            added: d == Registered::Added,
            people: n,
        },
        Err(e) => RegisterHumanRes { ok: false, reason: e.to_string(), added: false, people: n },
    }
}

/// /considerate/list_humans: every record, with its room and activity by name.
pub fn list(people: &PeopleStore) -> ListHumansRes {
    let people = people.db().people();
    ListHumansRes {
        people: people.iter().map(human_to_msg).collect(),
        rooms: people
            .iter()
            .map(|h| h.room.map_or(RegisterHumanReq::ROOM_UNKNOWN, |r| r as i32))
            .collect(),
        activities: people.iter().map(|h| h.activity.clone().unwrap_or_default()).collect(),
    }
}

/// /considerate/update_human: visual perception's news about a known person (location,
/// activity, shirt colours), saved before the answer; nothing changes on error.
pub fn update(people: &mut PeopleStore, req: &UpdateHumanReq) -> UpdateHumanRes {
    let done = people.update(&req.name, |h| apply_update(req, h));
    log_notes(people);
    match done {
        Ok(()) => UpdateHumanRes { ok: true, reason: String::new() },
        Err(e) => UpdateHumanRes { ok: false, reason: e.to_string() },
    }
}
