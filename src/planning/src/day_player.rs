//! A scripted day played into a running stack, without ROS: the scenario file (the planner
//! contract's format, plus an optional `speech:` list of what people say and when), which
//! instructions and sentences are due at a time of the day, when the day is over, and the
//! run's figures next to what the core's simulator predicts for the same inputs. The
//! scenario_player node sends what this says is due and reports what the stack answered.

use crate::instruction::Instruction;
use crate::travel::TravelEstimates;
use crate::{by_name, simulate, Outcome, PlanError, Result, Scenario};
use serde::Deserialize;

/// One scripted sentence: `time` seconds into the day, the speaker's phone (`device`, as in
/// the Human database), what is said.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct SpeechLine {
    pub time: f64,
    pub device: String,
    pub text: String,
}

#[derive(Deserialize)]
struct SpeechScript {
    #[serde(default)]
    speech: Vec<SpeechLine>,
}

/// The day as scripted: instructions by start time, sentences by time.
pub struct DayScript {
    pub scenario: Scenario,
    /// sorted by time
    pub speech: Vec<SpeechLine>,
}

impl DayScript {
    pub fn from_yaml_str(text: &str) -> Result<DayScript> {
        let scenario = Scenario::from_yaml_str(text)?;
        let mut speech = serde_yaml_ng::from_str::<SpeechScript>(text)
            .map_err(|e| PlanError::invalid("speech", e.to_string()))?
            .speech;
        if let Some((i, l)) =
            speech.iter().enumerate().find(|(_, l)| !(l.time.is_finite() && l.time >= 0.0))
        {
            return Err(PlanError::invalid(
                format!("speech[{i}].time"),
                format!("{} must be a finite number >= 0", l.time),
            ));
        }
        speech.sort_by(|a, b| a.time.total_cmp(&b.time));
        Ok(DayScript { scenario, speech })
    }
}

/// How far the day has got. Times are seconds since the day's start.
pub struct DayPlayer {
    script: DayScript,
    /// instruction indices by start time
    order: Vec<usize>,
    next: usize,
    next_line: usize,
    rejected: Vec<String>,
}

/// What the stack has done with the day so far.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Progress {
    /// instruction ids the planner reports done
    pub done: Vec<i64>,
    /// instructions made from what was said
    pub spoken_ids: Vec<i64>,
    /// sentences answered by verbal perception
    pub answered: usize,
}

impl DayPlayer {
    pub fn new(script: DayScript) -> DayPlayer {
        let x = &script.scenario.instructions;
        let mut order: Vec<usize> = (0..x.len()).collect();
        order.sort_by(|&a, &b| x[a].start_time.total_cmp(&x[b].start_time));
        DayPlayer { script, order, next: 0, next_line: 0, rejected: Vec::new() }
    }

    pub fn script(&self) -> &DayScript {
        &self.script
    }

    /// The instructions due by time `t`, each once, with start times on the stack's clock
    /// (`t0`: the day's start there).
    pub fn due_instructions(&mut self, t: f64, t0: f64) -> Vec<Instruction> {
        let x = &self.script.scenario.instructions;
        let mut due = Vec::new();
        while self.next < self.order.len() && x[self.order[self.next]].start_time <= t {
            let mut i = x[self.order[self.next]].clone();
            i.start_time += t0;
            due.push(i);
            self.next += 1;
        }
        due
    }

    /// The sentences due by time `t`, each once.
    pub fn due_speech(&mut self, t: f64) -> Vec<SpeechLine> {
        let s = &self.script.speech;
        let start = self.next_line;
        while self.next_line < s.len() && s[self.next_line].time <= t {
            self.next_line += 1;
        }
        s[start..self.next_line].to_vec()
    }

    /// An instruction the planner did not take, with why.
    pub fn rejected(&mut self, id: i64, reason: impl std::fmt::Display) {
        self.rejected.push(format!("{id}: {reason}"));
    }

    /// How many scripted and spoken instructions are done.
    pub fn finished(&self, p: &Progress) -> usize {
        let scripted = self.script.scenario.instructions.iter().map(|x| x.id);
        scripted.chain(p.spoken_ids.iter().copied()).filter(|id| p.done.contains(id)).count()
    }

    /// Everything was sent and said, and every instruction is done or rejected.
    pub fn is_over(&self, p: &Progress) -> bool {
        let all_said =
            self.next_line == self.script.speech.len() && p.answered >= self.script.speech.len();
        self.next == self.order.len()
            && all_said
            && self.finished(p) + self.rejected.len()
                >= self.script.scenario.len() + p.spoken_ids.len()
    }

    /// Whether `id` is one of the day's instructions (scripted or spoken).
    pub fn is_ours(&self, id: i64, p: &Progress) -> bool {
        self.script.scenario.instructions.iter().any(|x| x.id == id) || p.spoken_ids.contains(&id)
    }
}

/// One instruction as the planner lists it at the end.
#[derive(Debug, Clone, PartialEq)]
pub struct Reported {
    pub instruction: Instruction,
    pub done: bool,
    pub reward: f64,
    pub completed_at: f64,
}

/// The planner's own totals from its status.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct StatusTotals {
    pub navigation_time: f64,
    pub processing_time: f64,
    pub time_ratio: f64,
}

/// The day's figures and the core's prediction for the same inputs.
pub struct DaySummary {
    pub completed: usize,
    pub total: usize,
    pub reward: f64,
    pub makespan: f64,
    pub status: StatusTotals,
    /// The core's prediction at the scenario's fixed speed.
    pub predicted: Result<Outcome>,
    /// The core's prediction with the robot's learned travel times, when it has some.
    pub predicted_learned: Option<Result<Outcome>>,
    pub rejected: Vec<String>,
    pub spoken_sentences: usize,
    pub progress: Progress,
}

impl DayPlayer {
    /// Sum up the run. `listed`: the day's instructions as the planner lists them, start and
    /// completion times on the stack's clock (`t0`: the day's start there). The prediction
    /// replays exactly what the robot was given, spoken requests with the launch times they
    /// had; the scripted day alone when the list is incomplete. `learned`: the travel times the
    /// planner had learned when the day began, for a second prediction beside the fixed speed.
    pub fn summary(
        &self,
        planner: &str,
        listed: &[Reported],
        status: StatusTotals,
        progress: Progress,
        t0: f64,
        learned: Option<&TravelEstimates>,
    ) -> Result<DaySummary> {
        by_name(planner, 0).map_err(|e| PlanError::invalid("~planner", e.to_string()))?;
        let done: Vec<&Reported> = listed.iter().filter(|r| r.done).collect();
        let total = self.script.scenario.len() + progress.spoken_ids.len();
        let sc = &self.script.scenario;
        let inputs = if listed.len() == total {
            let same_inputs = listed
                .iter()
                .map(|r| {
                    let mut x = r.instruction.clone();
                    x.start_time = (x.start_time - t0).max(0.0);
                    x
                })
                .collect();
            Scenario::new(sc.graph.clone(), sc.start, sc.speed, same_inputs)
        } else {
            sc.clone()
        };
        let predict = |s: &Scenario| simulate(s, by_name(planner, 0)?.as_mut());
        let predicted = predict(&inputs);
        let predicted_learned = learned.map(|m| predict(&inputs.clone().with_travel_estimates(m)));
        Ok(DaySummary {
            completed: done.len(),
            total,
            reward: done.iter().map(|r| r.reward).sum(),
            makespan: done.iter().map(|r| r.completed_at - t0).fold(0.0, f64::max),
            status,
            predicted,
            predicted_learned,
            rejected: self.rejected.clone(),
            spoken_sentences: self.script.speech.len(),
            progress,
        })
    }
}

impl DaySummary {
    /// The table printed at the end: this run beside the core's predictions (learned travel
    /// times, when the robot has them, and the fixed speed), with the run's error against each.
    pub fn table(&self, path: &str) -> String {
        let mut s = format!("\n=== Considerate: the day in {path} ===\n");
        let learned = self.predicted_learned.as_ref();
        let mut columns: Vec<(&str, &str, &Outcome)> = Vec::new();
        match learned {
            Some(Ok(o)) => columns.push(("core: learned", "learned times", o)),
            Some(Err(e)) => s += &format!("core prediction with learned times failed: {e}\n"),
            None => {}
        }
        match &self.predicted {
            Ok(o) => columns.push(("core: fixed", "fixed speed", o)),
            Err(e) => s += &format!("core prediction failed: {e}\n"),
        }
        s += &format!("{:<26} {:>14}", "", "this run");
        for (header, _, _) in &columns {
            s += &format!(" {header:>14}");
        }
        s += "\n";
        let st = &self.status;
        let done = format!("{} / {}", self.completed, self.total);
        s += &format!("{:<26} {:>14}", "instructions completed", done);
        for (_, _, o) in &columns {
            s += &format!(" {:>14}", o.completions.len());
        }
        s += "\n";
        type Pick = fn(&Outcome) -> f64;
        let rows: [(&str, f64, Pick, usize); 5] = [
            ("accumulated reward", self.reward, |o| o.total_reward, 4),
            ("completion time (s)", self.makespan, |o| o.makespan, 1),
            ("navigation time (s)", st.navigation_time, |o| o.navigation_time, 1),
            ("processing time (s)", st.processing_time, |o| o.processing_time, 1),
            ("time ratio (Eq. 5-2)", st.time_ratio, |o| o.time_ratio, 3),
        ];
        for (name, run, pick, digits) in rows {
            s += &format!("{name:<26} {run:>14.digits$}");
            for (_, _, o) in &columns {
                s += &format!(" {:>14.digits$}", pick(o));
            }
            s += "\n";
        }
        for (_, name, o) in &columns {
            s += &format!(
                "run vs core ({name}): reward {:+.1} %, navigation time {:+.1} %\n",
                percent(self.reward, o.total_reward),
                percent(st.navigation_time, o.navigation_time)
            );
        }
        let p = &self.progress;
        if self.spoken_sentences > 0 {
            s += &format!(
                "spoken: {} sentences, {} answered, {} instructions made from them: {:?}\n",
                self.spoken_sentences,
                p.answered,
                p.spoken_ids.len(),
                p.spoken_ids
            );
        }
        if !self.rejected.is_empty() {
            s += &format!("rejected: {:?}\n", self.rejected);
        }
        s
    }

    /// The summary file's JSON.
    pub fn to_json(&self, path: &str, scripted: usize) -> serde_json::Value {
        let p = &self.progress;
        serde_json::json!({
            "scenario": path,
            "completed": self.completed,
            "instructions": self.total,
            "scripted": scripted,
            "reward": self.reward,
            "makespan": self.makespan,
            "navigation_time": self.status.navigation_time,
            "processing_time": self.status.processing_time,
            "time_ratio": self.status.time_ratio,
            "spoken_sentences": self.spoken_sentences,
            "spoken_instructions": p.spoken_ids,
            "spoken_done": p.spoken_ids.iter().filter(|id| p.done.contains(id)).count(),
            "predicted": self.predicted.as_ref().ok().map(outcome_json),
            "predicted_learned": self.predicted_learned.as_ref().and_then(|p| p.as_ref().ok()).map(outcome_json),
        })
    }
}

/// How far `run` is from `predicted`, in percent of the prediction.
pub fn percent(run: f64, predicted: f64) -> f64 {
    if predicted.abs() > 1e-12 {
        100.0 * (run - predicted) / predicted
    } else {
        0.0
    }
}

fn outcome_json(o: &Outcome) -> serde_json::Value {
    serde_json::json!({
        "reward": o.total_reward, "makespan": o.makespan, "time_ratio": o.time_ratio,
        "navigation_time": o.navigation_time, "processing_time": o.processing_time,
        "order": o.order })
}

#[cfg(test)]
mod tests {
    use super::*;

    const HOUSEHOLD_DAY: &str = include_str!("../../../scenarios/household_day.yaml");

    /// The household day without its scripted speech, to add other speech to.
    fn day() -> String {
        HOUSEHOLD_DAY.split("\nspeech:").next().unwrap().to_string()
    }

    fn with_speech(lines: &str) -> String {
        format!("{}\nspeech:\n{lines}", day())
    }

    #[test]
    fn instructions_come_due_by_start_time_once_on_the_stack_clock() {
        let mut d = DayPlayer::new(DayScript::from_yaml_str(&day()).unwrap());
        let n = d.script().scenario.len();
        let first = d.due_instructions(0.0, 100.0);
        assert!(first.iter().all(|x| x.start_time >= 100.0));
        let rest = d.due_instructions(1e9, 100.0);
        assert_eq!(first.len() + rest.len(), n);
        assert!(d.due_instructions(1e9, 100.0).is_empty(), "each once");
        let starts: Vec<f64> = first.iter().chain(&rest).map(|x| x.start_time).collect();
        assert!(starts.windows(2).all(|w| w[0] <= w[1]), "{starts:?}");
    }

    #[test]
    fn speech_is_sorted_and_its_times_checked() {
        let text = with_speech(
            "  - {time: 9, device: 'aa', text: 'later'}\n  - {time: 2, device: 'bb', text: 'first'}\n",
        );
        let mut d = DayPlayer::new(DayScript::from_yaml_str(&text).unwrap());
        assert!(d.due_speech(1.0).is_empty());
        assert_eq!(d.due_speech(5.0)[0].text, "first");
        assert_eq!(d.due_speech(20.0)[0].text, "later");
        let household = DayScript::from_yaml_str(HOUSEHOLD_DAY).unwrap();
        assert!(household.speech.windows(2).all(|w| w[0].time <= w[1].time));
        let bad = with_speech("  - {time: -1, device: 'aa', text: 'x'}\n");
        let e = DayScript::from_yaml_str(&bad).err().unwrap().to_string();
        assert!(e.starts_with("speech[0].time: -1 must be"), "{e}");
    }

    #[test]
    fn the_day_is_over_when_everything_is_done_or_rejected() {
        let mut d = DayPlayer::new(DayScript::from_yaml_str(&day()).unwrap());
        let ids: Vec<i64> = d.script().scenario.instructions.iter().map(|x| x.id).collect();
        let mut p = Progress::default();
        assert!(!d.is_over(&p), "nothing sent yet");
        d.due_instructions(1e9, 0.0);
        p.done = ids[1..].to_vec();
        assert!(!d.is_over(&p));
        d.rejected(ids[0], "unknown room");
        assert!(d.is_over(&p));
        p.spoken_ids.push(999);
        assert!(!d.is_over(&p), "a spoken request still open");
        assert!(d.is_ours(999, &p) && d.is_ours(ids[0], &p) && !d.is_ours(12345, &p));
    }

    #[test]
    fn the_summary_replays_what_the_robot_was_given() {
        let d = DayPlayer::new(DayScript::from_yaml_str(&day()).unwrap());
        let t0 = 50.0;
        let listed: Vec<Reported> = d
            .script()
            .scenario
            .instructions
            .iter()
            .map(|x| Reported {
                instruction: Instruction { start_time: x.start_time + t0, ..x.clone() },
                done: true,
                reward: 0.5,
                completed_at: t0 + 10.0,
            })
            .collect();
        let slow = {
            let mut m = crate::TravelModel::prior(d.script().scenario.speed / 2.0).unwrap();
            m.observe_stop(1.0);
            m.snapshot(&d.script().scenario.graph)
        };
        let s = d
            .summary("best", &listed, StatusTotals::default(), Progress::default(), t0, Some(&slow))
            .unwrap();
        let alone = simulate(&d.script().scenario, by_name("best", 0).unwrap().as_mut()).unwrap();
        let o = s.predicted.as_ref().unwrap();
        assert!((o.total_reward - alone.total_reward).abs() < 1e-9, "same inputs, same day");
        assert_eq!((s.completed, s.total), (listed.len(), listed.len()));
        assert!((s.makespan - 10.0).abs() < 1e-9);
        let table = s.table("day.yaml");
        assert!(table.contains("accumulated reward") && table.contains("learned times"), "{table}");
        let learned = s.predicted_learned.as_ref().unwrap().as_ref().unwrap();
        assert!(learned.navigation_time > 1.9 * o.navigation_time, "half the speed: {table}");
        assert!(table.contains("run vs core (fixed speed)"), "{table}");
        assert_eq!(s.to_json("day.yaml", listed.len())["completed"], listed.len());
        assert!(d
            .summary("nope", &listed, StatusTotals::default(), Progress::default(), t0, None)
            .is_err());
    }
}
