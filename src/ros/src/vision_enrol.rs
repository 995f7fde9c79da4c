//! `/considerate/vision/enrol` (considerate_msgs/EnrolPerson): names the stranger seen last
//! (`enrolment::Strangers`) and asks verbal_perception, the Human database's owner, to
//! register them (`/considerate/register_human`). A refusal says why.

use std::sync::{Arc, Mutex};
use std::time::Instant;

use considerate_vision::enrolment::{Enrolee, Strangers};
use rosrust_msg::considerate_msgs::{
    EnrolPerson, EnrolPersonRes, Human, RegisterHuman, RegisterHumanReq,
};

use crate::error::{Error, Result};
use crate::vision_people_db::service_up;

const REGISTER: &str = "/considerate/register_human";

/// Serve enrolment from `strangers`, whose times are seconds since `clock`.
pub fn advertise(strangers: Arc<Mutex<Strangers>>, clock: Instant) -> Result<rosrust::Service> {
    rosrust::service::<EnrolPerson, _>("/considerate/vision/enrol", move |req| {
        let now = clock.elapsed().as_secs_f64();
        // The lock is let go before the call: the frame loop must not wait for it.
        let enrolee = strangers.lock().unwrap_or_else(|e| e.into_inner()).enrol(
            &req.name,
            &req.device_address,
            req.gender,
            req.age,
            now,
        );
        Ok(register(enrolee))
    })
    .map_err(|e| Error::ros("advertise /considerate/vision/enrol", e))
}

fn register(enrolee: considerate_vision::Result<Enrolee>) -> EnrolPersonRes {
    let refuse = |reason: String| EnrolPersonRes { ok: false, reason, shirt_color: Vec::new() };
    let e = match enrolee {
        Ok(e) => e,
        Err(why) => return refuse(why.to_string()),
    };
    let human = Human {
        name: e.name,
        device_address: e.device_address,
        gender: e.gender,
        age: e.age,
        shirt_color: e.shirt_color.clone(),
        location: Human::LOCATION_UNKNOWN,
        activity: Human::ACTIVITY_UNKNOWN,
        schedules: Vec::new(),
    };
    let reg =
        RegisterHumanReq { human, room: RegisterHumanReq::ROOM_UNKNOWN, activity: String::new() };
    if !service_up(REGISTER) {
        return refuse(format!(
            "{REGISTER} is not available (verbal_perception owns the Human database)"
        ));
    }
    match rosrust::client::<RegisterHuman>(REGISTER).map(|c| c.req(&reg)) {
        Ok(Ok(Ok(r))) if r.ok => {
            EnrolPersonRes { ok: true, reason: String::new(), shirt_color: e.shirt_color }
        }
        Ok(Ok(Ok(r))) => refuse(format!("register_human refused: {}", r.reason)),
        Ok(Ok(Err(e))) => refuse(format!("register_human: {e}")),
        Ok(Err(e)) => refuse(format!("register_human is not reachable: {e}")),
        Err(e) => refuse(format!("register_human is not reachable: {e}")),
    }
}
