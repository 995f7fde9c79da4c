//! rostest node (test/msgs_exchange.test): exchanges a message of every considerate_msgs
//! type with the Python node test/msgs_echo.py (Debian's rospy on /usr/bin/python3), and
//! calls the three task-buffer services it serves. Writes JUnit XML to the path given by
//! `--gtest_output=xml:PATH`.
use considerate_ros::junit::{finish, run, Case};
use rosrust_msg::considerate_msgs::{
    AddInstruction, AddInstructionReq, CancelInstruction, CancelInstructionReq, Human, Instruction,
    ListInstructions, ListInstructionsReq, PlannerStatus,
};
use rosrust_msg::std_msgs::Header;
use std::sync::{mpsc, Mutex};
use std::time::{Duration, Instant};

const TIMEOUT: Duration = Duration::from_secs(10);

fn instruction() -> Instruction {
    Instruction {
        id: 7,
        previous_id: Instruction::NONE,
        gamma: 8.5,
        beta: 0.98,
        type_: Instruction::TYPE_HUMAN,
        start_time: 12.25,
        duration: 5.0,
        source: "alex".into(),
        target: "bob".into(),
        status: "negative".into(),
        function: "chat".into(),
        destination: 4,
        state: Instruction::PENDING,
        reward: 0.0,
        reason: "from rust".into(),
        completed_at: 0.0,
    }
}

fn human() -> Human {
    Human {
        name: "Alex".into(),
        device_address: "192.168.1.23".into(),
        gender: true,
        age: 78,
        shirt_color: vec![215, 250, 220, 32, 77, 238, 29, 74, 219],
        location: 4,
        activity: Human::ACTIVITY_UNKNOWN,
        schedules: vec!["08:00 breakfast".into(), "14:00 nap".into()],
    }
}

fn status() -> PlannerStatus {
    PlannerStatus {
        header: Header {
            seq: 0,
            stamp: rosrust::Time { sec: 100, nsec: 5 },
            frame_id: "map".into(),
        },
        pending: vec![3, 4],
        active: vec![2],
        done: vec![1],
        accumulated_reward: 11.87,
        navigation_time: 80.1,
        processing_time: 64.0,
        decision_time: 0.25,
        decision_latency: 0.002,
        time_ratio: 64.0 / (64.0 + 0.25 + 80.1),
        last_error: String::new(),
        planner: "best".into(),
        plan: vec![3, 4],
        target: 2,
        goal_node: 5,
    }
}

/// Publish `msg` on /exchange/rust/NAME until the echo arrives on /exchange/python/NAME.
fn exchange<T: rosrust::Message + Clone>(name: &str, msg: T) -> Result<T, String> {
    let (tx, rx) = mpsc::channel::<T>();
    let tx = Mutex::new(tx);
    let sub = rosrust::subscribe(&format!("/exchange/python/{name}"), 10, move |m: T| {
        let _ = tx.lock().unwrap().send(m);
    })
    .map_err(|e| format!("subscribe: {e}"))?;
    let publisher = rosrust::publish::<T>(&format!("/exchange/rust/{name}"), 10)
        .map_err(|e| format!("advertise: {e}"))?;
    let start = Instant::now();
    while publisher.subscriber_count() == 0 || sub.publisher_count() == 0 {
        if start.elapsed() > TIMEOUT {
            return Err(format!("python echo node did not connect on /exchange/*/{name}"));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    loop {
        publisher.send(msg.clone()).map_err(|e| format!("publish: {e}"))?;
        match rx.recv_timeout(Duration::from_millis(500)) {
            Ok(m) => return Ok(m),
            Err(_) if start.elapsed() < TIMEOUT => continue,
            Err(_) => return Err(format!("no echo on /exchange/python/{name} within {TIMEOUT:?}")),
        }
    }
}

fn check(what: &str, ok: bool, detail: String) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(format!("{what}: {detail}"))
    }
}

fn call_err<E: std::fmt::Display>(e: E) -> String {
    format!("service call failed: {e}")
}

fn wait_service(name: &str) -> Result<(), String> {
    rosrust::wait_for_service(name, Some(TIMEOUT))
        .map_err(|e| format!("service {name} not available: {e}"))
}

fn main() {
    rosrust::init("msgs_exchange_test");
    let mut cases: Vec<Case> = vec![];

    cases.push(run("constants_match_the_msg_files", || {
        check("NONE", Instruction::NONE == -1, format!("{}", Instruction::NONE))?;
        check("TYPE", (Instruction::TYPE_HUMAN, Instruction::TYPE_ROBOT) == (0, 1), String::new())?;
        let states = [
            Instruction::PENDING,
            Instruction::ACTIVE,
            Instruction::DONE,
            Instruction::REJECTED,
            Instruction::CANCELLED,
        ];
        check("states", states == [0, 1, 2, 3, 4], format!("{states:?}"))?;
        check(
            "Human unknowns",
            (Human::LOCATION_UNKNOWN, Human::ACTIVITY_UNKNOWN) == (-1, -1),
            String::new(),
        )
    }));

    cases.push(run("instruction_round_trip", || {
        let sent = instruction();
        let got = exchange("instruction", sent.clone())?;
        // the echo node marks it done, with the reward of Eq. (4-2) computed in Python
        let mut want = sent.clone();
        want.state = Instruction::DONE;
        want.completed_at = sent.start_time + 10.0;
        want.reward = sent.gamma * sent.beta.powf(10.0);
        want.reason = "python saw: from rust".into();
        check(
            "reward",
            (got.reward - want.reward).abs() < 1e-9,
            format!("{} vs {}", got.reward, want.reward),
        )?;
        want.reward = got.reward;
        check("echo", got == want, format!("got {got:?}, want {want:?}"))
    }));

    cases.push(run("human_round_trip", || {
        let sent = human();
        let got = exchange("human", sent.clone())?;
        let mut want = sent.clone();
        want.age += 1;
        want.shirt_color.reverse();
        want.schedules.push("seen by python".into());
        check("echo", got == want, format!("got {got:?}, want {want:?}"))
    }));

    cases.push(run("planner_status_round_trip", || {
        let sent = status();
        let got = exchange("planner_status", sent.clone())?;
        let mut want = sent.clone();
        want.done.push(99);
        want.accumulated_reward *= 2.0;
        want.last_error = "python: ok".into();
        want.header.seq = got.header.seq; // set by the publisher
        check("echo", got == want, format!("got {got:?}, want {want:?}"))
    }));

    cases.push(run("task_buffer_services", || {
        for s in [
            "/exchange/add_instruction",
            "/exchange/cancel_instruction",
            "/exchange/list_instructions",
        ] {
            wait_service(s)?;
        }
        let add = rosrust::client::<AddInstruction>("/exchange/add_instruction")
            .map_err(|e| e.to_string())?;
        let cancel = rosrust::client::<CancelInstruction>("/exchange/cancel_instruction")
            .map_err(|e| e.to_string())?;
        let list = rosrust::client::<ListInstructions>("/exchange/list_instructions")
            .map_err(|e| e.to_string())?;

        let first = instruction();
        let r = add.req(&AddInstructionReq { instruction: first.clone() }).map_err(call_err)??;
        check("add first", r.accepted && r.id == 7 && r.reason.is_empty(), format!("{r:?}"))?;
        let mut second = instruction();
        second.id = 8;
        second.previous_id = 7;
        second.type_ = Instruction::TYPE_ROBOT;
        second.function = "report".into();
        let r = add.req(&AddInstructionReq { instruction: second.clone() }).map_err(call_err)??;
        check("add second", r.accepted && r.id == 8, format!("{r:?}"))?;
        let mut bad = instruction();
        bad.id = 9;
        bad.beta = 1.5;
        let r = add.req(&AddInstructionReq { instruction: bad }).map_err(call_err)??;
        check("reject bad beta", !r.accepted && r.reason.contains("beta"), format!("{r:?}"))?;

        let r = cancel
            .req(&CancelInstructionReq { id: 8, reason: "not needed".into() })
            .map_err(call_err)??;
        check("cancel", r.cancelled, format!("{r:?}"))?;
        let r = cancel
            .req(&CancelInstructionReq { id: 42, reason: String::new() })
            .map_err(call_err)??;
        check("cancel unknown", !r.cancelled && r.reason.contains("42"), format!("{r:?}"))?;

        let r = list.req(&ListInstructionsReq { include_finished: false }).map_err(call_err)??;
        check(
            "list pending",
            r.instructions == vec![first.clone()],
            format!("{:?}", r.instructions),
        )?;
        let r = list.req(&ListInstructionsReq { include_finished: true }).map_err(call_err)??;
        let mut cancelled = second.clone();
        cancelled.state = Instruction::CANCELLED;
        cancelled.reason = "not needed".into();
        check("list all", r.instructions == vec![first, cancelled], format!("{:?}", r.instructions))
    }));

    std::process::exit(finish("msgs_exchange", &cases));
}
