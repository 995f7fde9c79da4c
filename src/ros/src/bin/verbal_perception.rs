//! verbal_perception: spoken requests become prioritised instructions (Sections 3.3-3.4
//! of the thesis). A thin adapter around `considerate_verbal::Perception`.
//!
//!     rosrun considerate verbal_perception _people:=PEOPLE.yaml [_initial_people:=FILE]
//!         [_keywords:=KEYWORDS.yaml] [_graph:=GRAPH.yaml] [_places:=PLACES.yaml]
//!         [_clock_start:="YYYY-MM-DD HH:MM"] [_id_file:=FILE] [_outbox_file:=FILE]
//!
//! Topics in:  /speech (considerate_msgs/SpokenText), and std_msgs/String on each
//!             per-device topic of `~device_topics` (e.g. /speech/alex_phone)
//! Topics out: /instructions (considerate_msgs/Instruction, kept in an outbox file and sent
//!             again until the task planner answers on /considerate/accepted|rejected),
//!             /considerate/say (std_msgs/String), /considerate/verbal/result
//!             (considerate_msgs/SpeechResult)
//! Services:   /considerate/register_human, /considerate/list_humans, /considerate/update_human
//! See docs/ros.md for the parameters and what happens on bad input.
//!
//! Messages are received as raw bytes (`Raw<T>`) and parsed here, so text that is not
//! UTF-8 reaches the analyser and is answered, where rosrust's own decoder would drop it.

use considerate_planning::PriorityTable;
use considerate_ros::instruction_outbox::Outbox;
use considerate_ros::node::{fail, lock, now_s};
use considerate_ros::persistent_ids::PersistentIds;
use considerate_ros::verbal_clock::Clock;
use considerate_ros::verbal_io::{parse_spoken_text, parse_string, Raw};
use considerate_ros::verbal_params::Params;
use considerate_ros::verbal_services::{self as services, log_notes};
use considerate_ros::verbal_speech::{PlannerOutbox, SpeechOutputs};
use considerate_verbal::{PeopleStore, Perception, VerbalAnalyzer};
use rosrust_msg::considerate_msgs::{ListHumans, RegisterHuman, SpokenText, UpdateHuman};
use rosrust_msg::std_msgs::String as StringMsg;
use std::sync::{Arc, Mutex};

/// Inputs queued per topic while one is analysed (a few ms each). Bounds the memory a
/// flood of large messages can take: rosrust holds each queued message whole.
const QUEUE: usize = 20;

struct State {
    perception: Perception,
    /// Local time for "at eight" and "what time is it".
    clock: Clock,
    /// Accepted instructions until the planner answers; also the id allocator.
    outbox: PlannerOutbox,
}

fn unix_s() -> u64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs())
}

fn hear(state: &Mutex<State>, out: &SpeechOutputs, topic: &str, device: &[u8], text: &[u8]) {
    let answer = {
        let s = &mut *lock(state);
        let moment = s.clock.moment(now_s());
        s.perception.hear_at(&mut s.outbox, device, text, &moment)
    };
    out.answer(topic, device, text, &answer);
}

/// The Human database and the analyser, or why the node cannot start.
fn open(p: &Params, ids: PersistentIds) -> considerate_ros::error::Result<State> {
    let graph = p.graph()?;
    let mut analyzer = VerbalAnalyzer::new(p.dictionary()?, PriorityTable::default());
    p.add_places(&mut analyzer, graph.as_ref());
    let clock = Clock::new(&p.clock_start, now_s(), unix_s() as f64)
        .map_err(|e| considerate_ros::error::Error::param("~clock_start", e))?;
    let mut people = PeopleStore::open(&p.people, p.initial_people.as_deref(), graph, unix_s());
    log_notes(&mut people);
    let outbox = Outbox::new(ids, 0, p.outbox_file.clone(), "verbal_perception")?;
    Ok(State {
        perception: Perception::new(people, analyzer),
        clock,
        outbox: PlannerOutbox(outbox),
    })
}

fn main() {
    let _registration = considerate_ros::node::init("verbal_perception");
    let p = Params::read().unwrap_or_else(|e| fail(e));
    let ids = PersistentIds::open(p.id_file.clone(), unix_s()).unwrap_or_else(|e| fail(e));
    let state = Arc::new(Mutex::new(open(&p, ids).unwrap_or_else(|e| fail(e))));
    let out = Arc::new(SpeechOutputs::advertise().unwrap_or_else(|e| fail(e)));

    let (st, o) = (Arc::clone(&state), Arc::clone(&out));
    let _speech = rosrust::subscribe("/speech", QUEUE, move |m: Raw<SpokenText>| {
        match parse_spoken_text(&m.bytes) {
            Ok(p) => hear(&st, &o, "/speech", &p.device_address, &p.text),
            Err(e) => o.unreadable("/speech", "", &e),
        }
    })
    .unwrap_or_else(|e| fail(format!("subscribe /speech: {e}")));
    let mut per_device = Vec::new();
    for (topic, device) in p.device_topics {
        let (st, o, t) = (Arc::clone(&state), Arc::clone(&out), topic.clone());
        let sub = rosrust::subscribe(&topic, QUEUE, move |m: Raw<StringMsg>| {
            match parse_string(&m.bytes) {
                Ok(text) => hear(&st, &o, &t, device.as_bytes(), text),
                Err(e) => o.unreadable(&t, &device, &e),
            }
        })
        .unwrap_or_else(|e| fail(format!("subscribe {topic}: {e}")));
        rosrust::ros_info!("verbal_perception: listening on {topic} (std_msgs/String)");
        per_device.push(sub);
    }

    let st = Arc::clone(&state);
    let _register = rosrust::service::<RegisterHuman, _>("/considerate/register_human", move |r| {
        Ok(services::register(lock(&st).perception.people_mut(), &r))
    })
    .unwrap_or_else(|e| fail(format!("advertise /considerate/register_human: {e}")));
    let st = Arc::clone(&state);
    let _list = rosrust::service::<ListHumans, _>("/considerate/list_humans", move |_| {
        Ok(services::list(lock(&st).perception.people()))
    })
    .unwrap_or_else(|e| fail(format!("advertise /considerate/list_humans: {e}")));
    let st = Arc::clone(&state);
    let _update = rosrust::service::<UpdateHuman, _>("/considerate/update_human", move |r| {
        Ok(services::update(lock(&st).perception.people_mut(), &r))
    })
    .unwrap_or_else(|e| fail(format!("advertise /considerate/update_human: {e}")));

    let next = lock(&state).outbox.0.ids().peek();
    rosrust::ros_info!("verbal_perception: ready (next instruction id {next})");
    // Answers are settled and unanswered instructions re-sent between inputs too.
    while rosrust::is_ok() {
        lock(&state).outbox.0.flush();
        std::thread::sleep(std::time::Duration::from_millis(250));
    }
}
