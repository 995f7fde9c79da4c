//! The scenario player's connections to the running stack: the task planner's services and
//! status, verbal perception's /speech and results, move_base's status (for the day's
//! start). The day's bookkeeping is `considerate_planning::day_player`.

use crate::error::{Error, Result};
use crate::instruction_msg::{from_msg, to_msg};
use crate::node::{advertise, lock, now_s};
use crate::publish::SendLogged;
use considerate_planning::day_player::{Progress, Reported, SpeechLine, StatusTotals};
use considerate_planning::instruction::Instruction;
use considerate_planning::travel::{EdgeEstimate, TravelEstimates};
use rosrust_msg::actionlib_msgs::GoalStatusArray;
use rosrust_msg::considerate_msgs::{
    AddInstruction, AddInstructionReq, Instruction as InstructionMsg, ListInstructions,
    ListInstructionsReq, PlannerStatus, SpeechResult, SpokenText,
};
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex};
use std::time::{Duration, Instant};

/// How long the stack may take to come up.
const START_WAIT: Duration = Duration::from_secs(60);

pub struct StackLink {
    add: rosrust::Client<AddInstruction>,
    list: rosrust::Client<ListInstructions>,
    status: Arc<Mutex<Option<PlannerStatus>>>,
    /// instructions made from what was said, and how many sentences were answered
    spoken: Arc<Mutex<(Vec<i64>, usize)>>,
    nav_up: Arc<AtomicBool>,
    speech: rosrust::Publisher<SpokenText>,
    move_base_ns: String,
    _subs: Vec<rosrust::Subscriber>,
}

fn subscribe<T: rosrust::Message>(
    topic: &str,
    f: impl Fn(T) + Send + 'static,
) -> Result<rosrust::Subscriber> {
    rosrust::subscribe(topic, 100, f).map_err(|e| Error::ros(format!("subscribe {topic}"), e))
}

impl StackLink {
    /// Connect, waiting up to a minute for the task planner's services.
    pub fn connect(move_base_ns: &str) -> Result<StackLink> {
        let services = ["/considerate/add_instruction", "/considerate/list_instructions"];
        for srv in services {
            rosrust::wait_for_service(srv, Some(START_WAIT))
                .map_err(|e| Error::ros(format!("no task planner ({srv})"), e))?;
        }
        let client = |srv: &str| Error::ros(format!("{srv} client"), "cannot connect");
        let add = rosrust::client(services[0]).map_err(|_| client(services[0]))?;
        let list = rosrust::client(services[1]).map_err(|_| client(services[1]))?;
        let status: Arc<Mutex<Option<PlannerStatus>>> = Arc::default();
        let spoken: Arc<Mutex<(Vec<i64>, usize)>> = Arc::default();
        let nav_up = Arc::new(AtomicBool::new(false));
        let (st, sp, up) = (status.clone(), spoken.clone(), nav_up.clone());
        let subs = vec![
            subscribe("/considerate/status", move |m: PlannerStatus| *lock(&st) = Some(m))?,
            subscribe("/considerate/verbal/result", move |m: SpeechResult| {
                let mut s = lock(&sp);
                s.0.extend(m.instruction_ids.iter().map(|&id| id as i64));
                s.1 += 1;
                rosrust::ros_info!(
                    "scenario_player: {} said something -> {:?} ({})",
                    m.speaker,
                    m.instruction_ids,
                    if m.accepted { &m.reply } else { &m.reason }
                );
            })?,
            subscribe(&format!("{move_base_ns}/status"), move |_: GoalStatusArray| {
                up.store(true, Ordering::SeqCst)
            })?,
        ];
        Ok(StackLink {
            add,
            list,
            status,
            spoken,
            nav_up,
            speech: advertise("/speech", 100)?,
            move_base_ns: move_base_ns.to_string(),
            _subs: subs,
        })
    }

    /// Wait until verbal perception listens on /speech (a day that speaks needs it).
    pub fn wait_for_listener(&self) -> Result<()> {
        let wall = Instant::now();
        while self.speech.subscriber_count() == 0 && wall.elapsed() < Duration::from_secs(30) {
            std::thread::sleep(Duration::from_millis(50));
        }
        if self.speech.subscriber_count() == 0 {
            return Err(Error::ros(
                "/speech",
                "the scenario speaks but nothing listens (is verbal_perception running?)",
            ));
        }
        Ok(())
    }

    /// The travel times the planner plans with, from its latest status; None while it has
    /// not measured anything (its estimates are then the fixed speed).
    pub fn travel_estimates(&self, speed: f64) -> Option<TravelEstimates> {
        let s = lock(&self.status).clone()?;
        let n = s.edge_from.len();
        if [s.edge_to.len(), s.edge_seconds.len(), s.edge_samples.len()] != [n; 3] {
            rosrust::ros_warn!("scenario_player: the planner's status lists its edges unevenly");
            return None;
        }
        let edges = (0..n)
            .map(|i| EdgeEstimate {
                from: s.edge_from[i] as i64,
                to: s.edge_to[i] as i64,
                length: 0.0,
                seconds: s.edge_seconds[i],
                samples: s.edge_samples[i].max(0) as u64,
            })
            .collect();
        let t = TravelEstimates { speed, trip_overhead: s.trip_overhead, edges };
        (t.measured() > 0 || t.trip_overhead > 0.0).then_some(t)
    }

    /// Wait for the planner's status, move_base's status and the clock: on a sped-up clock a
    /// navigation stack that comes up late would otherwise hold the first requests back
    /// for simulated minutes and change the whole day. Returns the day's start (ROS time).
    pub fn wait_for_start(&self) -> Result<f64> {
        let wall = Instant::now();
        loop {
            let planner_up = lock(&self.status).is_some();
            let navigation_up = self.nav_up.load(Ordering::SeqCst);
            if !rosrust::is_ok() || (planner_up && navigation_up && now_s() > 0.0) {
                return Ok(now_s());
            }
            if wall.elapsed() > START_WAIT {
                let missing = if !planner_up {
                    "no status from the task planner on /considerate/status".to_string()
                } else if !navigation_up {
                    format!(
                        "no status from the move_base action server on {}/status",
                        self.move_base_ns
                    )
                } else {
                    "the clock is still at 0 (use_sim_time without /clock?)".to_string()
                };
                return Err(Error::ros("the stack", format!("{missing} after 60 s")));
            }
            std::thread::sleep(Duration::from_millis(50));
        }
    }

    /// Give the planner one instruction; Err: why it was not taken.
    pub fn add(&self, x: &Instruction) -> Result<()> {
        let req =
            AddInstructionReq { instruction: to_msg(x, InstructionMsg::PENDING, 0.0, 0.0, "") };
        match self.add.req(&req) {
            Ok(Ok(r)) if r.accepted => Ok(()),
            Ok(Ok(r)) => Err(Error::message("rejected by the planner", r.reason)),
            Ok(Err(e)) => Err(Error::ros("add_instruction", e)),
            Err(e) => Err(Error::ros("add_instruction", format!("the call failed: {e}"))),
        }
    }

    pub fn say(&self, l: &SpeechLine) {
        let text = SpokenText {
            header: Default::default(),
            device_address: l.device.clone(),
            text: l.text.clone(),
        };
        self.speech.send_logged(text);
    }

    pub fn progress(&self) -> Progress {
        let (spoken_ids, answered) = lock(&self.spoken).clone();
        let done = lock(&self.status)
            .as_ref()
            .map_or(Vec::new(), |s| s.done.iter().map(|&id| id as i64).collect());
        Progress { done, spoken_ids, answered }
    }

    pub fn totals(&self) -> StatusTotals {
        let st = lock(&self.status).clone().unwrap_or_default();
        StatusTotals {
            navigation_time: st.navigation_time,
            processing_time: st.processing_time,
            time_ratio: st.time_ratio,
        }
    }

    /// Every instruction the planner holds, finished ones included.
    pub fn list(&self) -> Result<Vec<Reported>> {
        let r = match self.list.req(&ListInstructionsReq { include_finished: true }) {
            Ok(Ok(r)) => r,
            Ok(Err(e)) => return Err(Error::ros("list_instructions", e)),
            Err(e) => return Err(Error::ros("list_instructions", e)),
        };
        Ok(r.instructions
            .iter()
            .filter_map(|m| {
                Some(Reported {
                    instruction: from_msg(m, 0.0).ok()?,
                    done: m.state == InstructionMsg::DONE,
                    reward: m.reward,
                    completed_at: m.completed_at,
                })
            })
            .collect())
    }
}

/// The day's summary as JSON in `file` and the printed table beside it (`.txt`), the JSON
/// first: whoever waits for the table (`./demo.sh`) finds both.
pub fn write_summary(file: &Path, json: &serde_json::Value, table: &str) -> Result<()> {
    let text = serde_json::to_string_pretty(json).map_err(|e| Error::file(file.display(), e))?;
    std::fs::write(file, text).map_err(|e| Error::file(file.display(), e))?;
    let beside = file.with_extension("txt");
    std::fs::write(&beside, table).map_err(|e| Error::file(beside.display(), e))
}
