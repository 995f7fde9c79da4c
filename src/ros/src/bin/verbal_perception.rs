//! verbal_perception: spoken requests become prioritised instructions (Sections 3.3-3.4
//! of the thesis). A thin adapter around `considerate_verbal`.
//!
//!     rosrun considerate verbal_perception _people:=PEOPLE.yaml [_initial_people:=FILE]
//!         [_keywords:=KEYWORDS.yaml] [_graph:=GRAPH.yaml] [_id_file:=FILE] [_outbox_file:=FILE]
//!
//! Topics in:  /speech (considerate_msgs/SpokenText), and std_msgs/String on each
//!             per-device topic of `~device_topics` (e.g. /speech/alex_phone)
//! Topics out: /instructions (considerate_msgs/Instruction, kept in an outbox file and sent
//!             again until the task planner answers on /considerate/accepted|rejected),
//!             /considerate/say (std_msgs/String), /considerate/verbal/result
//!             (considerate_msgs/SpeechResult)
//! Services:   /considerate/register_human (considerate_msgs/RegisterHuman)
//! See docs/ros.md for the parameters and what happens on bad input.
//!
//! Messages are received as raw bytes (`Raw<T>`) and parsed here, so text that is not
//! UTF-8 reaches the analyser and is answered, where rosrust's own decoder would drop it.

use considerate_planning::{Graph, PriorityTable};
use considerate_ros::instruction_outbox::{outbox_path, Outbox};
use considerate_ros::node::{fail, now_s};
use considerate_ros::params::param;
use considerate_ros::persistent_ids::PersistentIds;
use considerate_ros::publish::SendLogged;
use considerate_ros::verbal_io::{
    device_topic, excerpt, human_from_request, human_to_msg, instruction_msg, parse_spoken_text,
    parse_string, Raw,
};
use considerate_verbal::{
    Dictionary, HumanDb, Registered, SequentialIds, VerbalAnalyzer, VerbalError,
    SPOKEN_INTERNAL_FAILURE,
};
use rosrust_msg::considerate_msgs::{
    Instruction as InstructionMsg, ListHumans, ListHumansRes, RegisterHuman, RegisterHumanReq,
    RegisterHumanRes, SpeechResult, SpokenText, UpdateHuman, UpdateHumanReq, UpdateHumanRes,
};
use rosrust_msg::std_msgs::{Header, String as StringMsg};
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Inputs queued per topic while one is analysed (a few ms each). Bounds the memory a
/// flood of large messages can take: rosrust holds each queued message whole.
const QUEUE: usize = 20;

fn unix_s() -> u64 {
    std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_secs())
}

struct State {
    db: HumanDb,
    db_path: PathBuf,
    /// Why the database is empty although a file was given (a corrupt file at start).
    db_problem: Option<String>,
    /// Set when the database file could not be read nor moved aside: registering
    /// would overwrite it, so the service refuses until it is fixed.
    db_locked: Option<String>,
    analyzer: VerbalAnalyzer,
    /// Accepted instructions until the planner answers; also the id allocator.
    outbox: Outbox,
    graph: Option<Graph>,
}

struct Outputs {
    say: rosrust::Publisher<StringMsg>,
    result: rosrust::Publisher<SpeechResult>,
}

/// What happened to one input: the result message, and the instructions to publish.
fn analyse(
    s: &mut State,
    topic: &str,
    device: &[u8],
    text: &[u8],
) -> (SpeechResult, Vec<InstructionMsg>) {
    let mut result = SpeechResult {
        header: Header { seq: 0, stamp: rosrust::now(), frame_id: String::new() },
        device_address: String::from_utf8_lossy(device).into_owned(),
        topic: topic.to_string(),
        ..Default::default()
    };
    let reject = |mut r: SpeechResult, reason: String, spoken: &str| {
        r.accepted = false;
        r.reason = reason;
        r.reply = spoken.to_string();
        (r, Vec::new())
    };
    let Ok(device) = std::str::from_utf8(device) else {
        let e = VerbalError::UnknownDevice { address: result.device_address.clone() };
        return reject(result, "the device address is not valid UTF-8".into(), e.spoken());
    };
    if let Ok(h) = s.db.by_device(device) {
        result.speaker = h.name.clone();
    }
    let first = s.outbox.ids().peek();
    let mut seq = SequentialIds::starting_at(first);
    let a = match s.analyzer.analyze_bytes(&s.db, device, text, now_s(), &mut seq) {
        Ok(a) => a,
        Err(e) => {
            let mut reason = e.to_string();
            if let (VerbalError::UnknownDevice { .. }, Some(p)) = (&e, &s.db_problem) {
                reason = format!("{reason} (the Human database is empty: {p})");
            }
            return reject(result, reason, e.spoken());
        }
    };
    let msgs: Result<Vec<InstructionMsg>, String> =
        a.instructions.iter().map(instruction_msg).collect();
    let msgs = match msgs {
        Ok(m) => m,
        Err(e) => return reject(result, e, SPOKEN_INTERNAL_FAILURE),
    };
    // The ids are recorded as used before anything is published.
    if !msgs.is_empty() {
        match s.outbox.ids().reserve(msgs.len()) {
            Ok(f) if f == first => {}
            Ok(f) => {
                return reject(
                    result,
                    format!("id allocator moved from {first} to {f}"),
                    SPOKEN_INTERNAL_FAILURE,
                )
            }
            Err(e) => return reject(result, e, SPOKEN_INTERNAL_FAILURE),
        }
    }
    // Queued (on disk) before the speaker is told yes; a chain goes out in order.
    for m in &msgs {
        if let Err(e) = s.outbox.push(m.clone()) {
            return reject(result, e, SPOKEN_INTERNAL_FAILURE);
        }
    }
    s.outbox.flush();
    result.accepted = true;
    result.speaker = a.source.clone();
    result.reply = a.reply.clone();
    result.mood = a.sentiment.mood.name().to_string();
    result.compound = a.sentiment.compound;
    result.functions = a.functions.clone();
    result.conditions = a.conditions.clone();
    result.instruction_ids = msgs.iter().map(|m| m.id).collect();
    (result, msgs)
}

fn describe(m: &InstructionMsg) -> String {
    let chain = if m.previous_id == InstructionMsg::NONE {
        String::new()
    } else {
        format!(" after #{}", m.previous_id)
    };
    format!(
        "#{} {} {}->{} @{} {} γ{} β{}{}",
        m.id, m.function, m.source, m.target, m.destination, m.status, m.gamma, m.beta, chain
    )
}

fn handle(state: &Mutex<State>, out: &Outputs, topic: &str, device: &[u8], text: &[u8]) {
    let (result, msgs) = {
        let mut s = state.lock().unwrap_or_else(|p| p.into_inner());
        analyse(&mut s, topic, device, text)
    };
    let said = format!("{:?} ({} bytes)", excerpt(text, 80), text.len());
    if result.accepted {
        let list: Vec<String> = msgs.iter().map(describe).collect();
        rosrust::ros_info!(
            "verbal_perception: {} ({}) on {topic}: {said}: {} {:+.4} -> [{}]; says {:?}",
            result.speaker,
            result.device_address,
            result.mood,
            result.compound,
            list.join(", "),
            result.reply
        );
    } else {
        rosrust::ros_warn!(
            "verbal_perception: rejected {:?} on {topic}: {said}: {}",
            excerpt(result.device_address.as_bytes(), 64),
            result.reason
        );
    }
    if let Err(e) = out.say.send(StringMsg { data: result.reply.clone() }) {
        rosrust::ros_err!("verbal_perception: cannot publish on /considerate/say: {e}");
    }
    if let Err(e) = out.result.send(result) {
        rosrust::ros_err!("verbal_perception: cannot publish on /considerate/verbal/result: {e}");
    }
}

/// A message that could not even be parsed (truncated): answered like a rejection.
fn malformed(out: &Outputs, topic: &str, device: &str, problem: String) {
    rosrust::ros_warn!("verbal_perception: rejected a message on {topic}: {problem}");
    let spoken = VerbalError::InvalidUtf8 { valid_up_to: 0 }.spoken().to_string();
    out.say.send_logged(StringMsg { data: spoken.clone() });
    out.result.send_logged(SpeechResult {
        header: Header { seq: 0, stamp: rosrust::now(), frame_id: String::new() },
        device_address: device.to_string(),
        topic: topic.to_string(),
        accepted: false,
        reason: problem,
        reply: spoken,
        ..Default::default()
    });
}

/// Create the database's folder (mode 0700: it holds personal data) if it is missing.
fn ensure_folder(path: &Path) -> Result<(), String> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => considerate_planning::persist::create_private_dir(dir)
            .map_err(|e| format!("{}: cannot create the folder: {e}", dir.display())),
        None => Ok(()),
    }
}

/// Open the Human database. An existing file that cannot be loaded is moved aside
/// (`NAME.corrupt-UNIXTIME`, nothing is deleted) and the node starts with an empty
/// database, which rejects every sender until people are registered or the file is fixed.
fn open_db(path: &Path, initial: &str) -> (HumanDb, Option<String>, Option<String>) {
    if path.exists() {
        return match HumanDb::load(path) {
            Ok(db) => {
                rosrust::ros_info!("verbal_perception: {} people in {}", db.len(), path.display());
                (db, None, None)
            }
            Err(e) => {
                let aside = PathBuf::from(format!("{}.corrupt-{}", path.display(), unix_s()));
                match std::fs::rename(path, &aside) {
                    Ok(()) => {
                        rosrust::ros_err!(
                            "verbal_perception: cannot load the Human database: {e}; moved it to {} and started with an empty database (every sender is rejected until people are registered or the file is fixed and moved back)",
                            aside.display()
                        );
                        (
                            HumanDb::new(),
                            Some(format!("{e}; the file was moved to {}", aside.display())),
                            None,
                        )
                    }
                    Err(err) => {
                        let why = format!("{e}; it could not be moved aside either ({err})");
                        rosrust::ros_err!(
                            "verbal_perception: cannot load the Human database: {why}; started with an empty database and /considerate/register_human refuses until the file is fixed"
                        );
                        (HumanDb::new(), Some(why.clone()), Some(why))
                    }
                }
            }
        };
    }
    if initial.is_empty() {
        rosrust::ros_info!(
            "verbal_perception: no Human database at {} yet: starting empty (register people with /considerate/register_human)",
            path.display()
        );
        return (HumanDb::new(), None, None);
    }
    match HumanDb::load(Path::new(initial)) {
        Ok(db) => {
            if let Err(e) =
                ensure_folder(path).and_then(|_| db.save(path).map_err(|e| e.to_string()))
            {
                rosrust::ros_err!("verbal_perception: cannot create the Human database: {e}");
                return (db, None, None);
            }
            rosrust::ros_info!(
                "verbal_perception: {} people from {initial}, saved as {}",
                db.len(),
                path.display()
            );
            (db, None, None)
        }
        Err(e) => {
            rosrust::ros_err!("verbal_perception: cannot load the initial Human database: {e}; started with an empty database");
            (HumanDb::new(), Some(e.to_string()), None)
        }
    }
}

fn check_nodes(graph: &Graph, h: &considerate_verbal::Human) -> Result<(), String> {
    for (field, node) in [("location", h.location), ("room", h.room)] {
        if let Some(n) = node {
            if graph.index(n).is_none() {
                return Err(format!(
                    "person {:?}: {field}: {n} is not a node of the graph",
                    h.name
                ));
            }
        }
    }
    Ok(())
}

fn register(
    state: &Mutex<State>,
    req: &rosrust_msg::considerate_msgs::RegisterHumanReq,
) -> RegisterHumanRes {
    let mut s = state.lock().unwrap_or_else(|p| p.into_inner());
    let refuse = |reason: String, n: usize| RegisterHumanRes {
        ok: false,
        reason,
        added: false,
        people: n as i32,
    };
    if let Some(why) = &s.db_locked {
        return refuse(format!("the Human database file cannot be used: {why}"), s.db.len());
    }
    let human = human_from_request(req);
    if let Some(g) = &s.graph {
        if let Err(e) = check_nodes(g, &human) {
            return refuse(format!("register: {e}"), s.db.len());
        }
    }
    let name = human.name.clone();
    let path = s.db_path.clone();
    if let Err(e) = ensure_folder(&path) {
        return refuse(e, s.db.len());
    }
    match s.db.register_and_save(human, &path) {
        Ok(done) => {
            s.db_problem = None;
            rosrust::ros_info!(
                "verbal_perception: {} {name:?} ({} people), saved to {}",
                if done == Registered::Added { "registered" } else { "updated" },
                s.db.len(),
                path.display()
            );
            RegisterHumanRes {
                ok: true,
                reason: String::new(),
                added: done == Registered::Added,
                people: s.db.len() as i32,
            }
        }
        Err(e) => {
            rosrust::ros_warn!("verbal_perception: register refused: {e}");
            refuse(e.to_string(), s.db.len())
        }
    }
}

fn list_humans(state: &Mutex<State>) -> ListHumansRes {
    let s = state.lock().unwrap_or_else(|p| p.into_inner());
    let people = s.db.people();
    ListHumansRes {
        people: people.iter().map(human_to_msg).collect(),
        rooms: people
            .iter()
            .map(|h| h.room.map_or(RegisterHumanReq::ROOM_UNKNOWN, |r| r as i32))
            .collect(),
        activities: people.iter().map(|h| h.activity.clone().unwrap_or_default()).collect(),
    }
}

/// Visual perception's news about a known person: location, activity and/or
/// shirt colours, saved (atomically) before the answer. Nothing changes on error.
fn update_human(state: &Mutex<State>, req: &UpdateHumanReq) -> UpdateHumanRes {
    let mut s = state.lock().unwrap_or_else(|p| p.into_inner());
    let refuse = |reason: String| UpdateHumanRes { ok: false, reason };
    if let Some(why) = &s.db_locked {
        return refuse(format!("the Human database file cannot be used: {why}"));
    }
    let Some(mut h) = s.db.by_name(&req.name).cloned() else {
        return refuse(format!("no person named {:?} in the Human database", req.name));
    };
    match req.location {
        UpdateHumanReq::LOCATION_KEEP => {}
        l if l == rosrust_msg::considerate_msgs::Human::LOCATION_UNKNOWN => h.location = None,
        l if l >= 0 => h.location = Some(l as i64),
        l => {
            return refuse(format!(
                "location: {l} is neither a node id, -1 (unknown) nor -2 (keep)"
            ))
        }
    }
    if !req.activity.trim().is_empty() {
        h.activity = Some(req.activity.trim().to_string());
    }
    if !req.shirt_color.is_empty() {
        if req.shirt_color.len() % 3 != 0 {
            return refuse(format!(
                "shirt_color: {} values are not RGB triples",
                req.shirt_color.len()
            ));
        }
        h.shirt_color = req.shirt_color.clone();
    }
    if let Some(g) = &s.graph {
        if let Err(e) = check_nodes(g, &h) {
            return refuse(format!("update: {e}"));
        }
    }
    let path = s.db_path.clone();
    if let Err(e) = ensure_folder(&path) {
        return refuse(e);
    }
    let before = s.db.by_name(&req.name).cloned();
    if before.as_ref() == Some(&h) {
        return UpdateHumanRes { ok: true, reason: String::new() };
    }
    match s.db.register_and_save(h, &path) {
        Ok(_) => UpdateHumanRes { ok: true, reason: String::new() },
        Err(e) => {
            if let Some(b) = before {
                let _ = s.db.register(b); // keep memory and file in step
            }
            refuse(e.to_string())
        }
    }
}

fn main() {
    rosrust::init("verbal_perception");
    let ros_home = std::env::var("ROS_HOME").unwrap_or_else(|_| {
        format!("{}/.ros", std::env::var("HOME").unwrap_or_else(|_| ".".into()))
    });
    let people: String = param("~people", String::new());
    let db_path = PathBuf::from(if people.is_empty() {
        format!("{ros_home}/considerate/people.yaml")
    } else {
        people
    });
    let initial: String = param("~initial_people", String::new());
    let keywords: String = param("~keywords", String::new());
    let graph_path: String = param("~graph", String::new());
    let id_file: String = param("~id_file", format!("{ros_home}/considerate/verbal_next_id"));

    let dictionary = if keywords.is_empty() {
        Dictionary::default_dictionary()
    } else {
        Dictionary::load(Path::new(&keywords)).unwrap_or_else(|e| fail(e.to_string()))
    };
    let graph = if graph_path.is_empty() {
        None
    } else {
        let text = std::fs::read_to_string(&graph_path)
            .unwrap_or_else(|e| fail(format!("{graph_path}: cannot read the graph: {e}")));
        Some(Graph::from_yaml_str(&text).unwrap_or_else(|e| fail(format!("{graph_path}: {e}"))))
    };
    let ids = PersistentIds::open(
        if id_file.is_empty() { None } else { Some(PathBuf::from(&id_file)) },
        unix_s(),
    )
    .unwrap_or_else(|e| fail(e));
    let outbox_file =
        outbox_path(param("~outbox_file", None::<String>), &id_file, &ros_home, "verbal");
    let device_topics: HashMap<String, String> = match rosrust::param("~device_topics") {
        Some(p) if p.exists().unwrap_or(false) => p.get().unwrap_or_else(|e| {
            fail(format!("~device_topics: must be a dictionary {{topic: device address}}: {e}"))
        }),
        _ => HashMap::new(),
    };

    let (db, db_problem, db_locked) = open_db(&db_path, &initial);
    if let Some(g) = &graph {
        for h in db.people() {
            if let Err(e) = check_nodes(g, h) {
                rosrust::ros_warn!("verbal_perception: {}: {e}; requests about them will be rejected by the planner", db_path.display());
            }
        }
    }
    let state = Arc::new(Mutex::new(State {
        db,
        db_path,
        db_problem,
        db_locked,
        analyzer: VerbalAnalyzer::new(dictionary, PriorityTable::default()),
        outbox: Outbox::new(ids, 0, outbox_file, "verbal_perception").unwrap_or_else(|e| fail(e)),
        graph,
    }));
    let out = Arc::new(Outputs {
        say: rosrust::publish("/considerate/say", 10)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/say: {e}"))),
        result: rosrust::publish("/considerate/verbal/result", 50)
            .unwrap_or_else(|e| fail(format!("advertise /considerate/verbal/result: {e}"))),
    });

    let (st, o) = (Arc::clone(&state), Arc::clone(&out));
    let _speech = rosrust::subscribe("/speech", QUEUE, move |m: Raw<SpokenText>| {
        match parse_spoken_text(&m.bytes) {
            Ok(p) => handle(&st, &o, "/speech", &p.device_address, &p.text),
            Err(e) => malformed(&o, "/speech", "", e),
        }
    })
    .unwrap_or_else(|e| fail(format!("subscribe /speech: {e}")));

    let mut per_device = Vec::new();
    let mut names: Vec<_> = device_topics.into_iter().collect();
    names.sort();
    for (name, device) in names {
        let topic = device_topic(&name).unwrap_or_else(|e| fail(format!("~device_topics: {e}")));
        let (st, o, t) = (Arc::clone(&state), Arc::clone(&out), topic.clone());
        let sub = rosrust::subscribe(&topic, QUEUE, move |m: Raw<StringMsg>| {
            match parse_string(&m.bytes) {
                Ok(text) => handle(&st, &o, &t, device.as_bytes(), text),
                Err(e) => malformed(&o, &t, &device, e),
            }
        })
        .unwrap_or_else(|e| fail(format!("subscribe {topic}: {e}")));
        rosrust::ros_info!("verbal_perception: listening on {topic} (std_msgs/String)");
        per_device.push(sub);
    }

    let st = Arc::clone(&state);
    let _register =
        rosrust::service::<RegisterHuman, _>("/considerate/register_human", move |req| {
            Ok(register(&st, &req))
        })
        .unwrap_or_else(|e| fail(format!("advertise /considerate/register_human: {e}")));

    let st = Arc::clone(&state);
    let _list = rosrust::service::<ListHumans, _>("/considerate/list_humans", move |_| {
        Ok(list_humans(&st))
    })
    .unwrap_or_else(|e| fail(format!("advertise /considerate/list_humans: {e}")));
    let st = Arc::clone(&state);
    let _update = rosrust::service::<UpdateHuman, _>("/considerate/update_human", move |req| {
        Ok(update_human(&st, &req))
    })
    .unwrap_or_else(|e| fail(format!("advertise /considerate/update_human: {e}")));

    rosrust::ros_info!(
        "verbal_perception: ready (next instruction id {})",
        state.lock().map(|mut s| s.outbox.ids().peek()).unwrap_or(0)
    );
    // Answers are settled and unanswered instructions re-sent between inputs too.
    while rosrust::is_ok() {
        state.lock().unwrap_or_else(|p| p.into_inner()).outbox.flush();
        std::thread::sleep(std::time::Duration::from_millis(250));
    }
}
