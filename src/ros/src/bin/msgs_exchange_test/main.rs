//! rostest node (test/msgs_exchange.test): exchanges a message of every considerate_msgs
//! type with the Python node test/msgs_echo.py (Debian's rospy on /usr/bin/python3), and
//! calls the three task-buffer services it serves. Writes JUnit XML to the path given by
//! `--gtest_output=xml:PATH`.
mod exchange;
mod samples;

use considerate_ros::junit::{finish, run, Case};
use exchange::{call_err, check, exchange, wait_service};
use rosrust_msg::considerate_msgs::{
    AddInstruction, AddInstructionReq, CancelInstruction, CancelInstructionReq, Human, Instruction,
    ListInstructions, ListInstructionsReq,
};
use samples::{human, instruction, status};

/// One named test case: passes or says what differed.
type TestCase = (&'static str, fn() -> Result<(), String>);

fn main() {
    let _registration = considerate_ros::node::init("msgs_exchange_test");
    let cases: [TestCase; 5] = [
        ("constants_match_the_msg_files", constants_match_the_msg_files),
        ("instruction_round_trip", instruction_round_trip),
        ("human_round_trip", human_round_trip),
        ("planner_status_round_trip", planner_status_round_trip),
        ("task_buffer_services", task_buffer_services),
    ];
    let results: Vec<Case> = cases.into_iter().map(|(name, f)| run(name, f)).collect();
    std::process::exit(finish("msgs_exchange", &results));
}

fn constants_match_the_msg_files() -> Result<(), String> {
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
}

fn instruction_round_trip() -> Result<(), String> {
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
}

fn human_round_trip() -> Result<(), String> {
    let sent = human();
    let got = exchange("human", sent.clone())?;
    let mut want = sent.clone();
    want.age += 1;
    want.shirt_color.reverse();
    want.schedules.push("seen by python".into());
    check("echo", got == want, format!("got {got:?}, want {want:?}"))
}

fn planner_status_round_trip() -> Result<(), String> {
    let sent = status();
    let got = exchange("planner_status", sent.clone())?;
    let mut want = sent.clone();
    want.done.push(99);
    want.accumulated_reward *= 2.0;
    want.last_error = "python: ok".into();
    want.header.seq = got.header.seq; // set by the publisher
    check("echo", got == want, format!("got {got:?}, want {want:?}"))
}

fn task_buffer_services() -> Result<(), String> {
    for s in
        ["/exchange/add_instruction", "/exchange/cancel_instruction", "/exchange/list_instructions"]
    {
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
    let r =
        cancel.req(&CancelInstructionReq { id: 42, reason: String::new() }).map_err(call_err)??;
    check("cancel unknown", !r.cancelled && r.reason.contains("42"), format!("{r:?}"))?;

    let r = list.req(&ListInstructionsReq { include_finished: false }).map_err(call_err)??;
    check("list pending", r.instructions == vec![first.clone()], format!("{:?}", r.instructions))?;
    let r = list.req(&ListInstructionsReq { include_finished: true }).map_err(call_err)??;
    let mut cancelled = second.clone();
    cancelled.state = Instruction::CANCELLED;
    cancelled.reason = "not needed".into();
    check("list all", r.instructions == vec![first, cancelled], format!("{:?}", r.instructions))
}
