//! The messages exchanged with the Python echo node, one of each considerate_msgs type with
//! every field set.
use rosrust_msg::considerate_msgs::{Human, Instruction, PlannerStatus};
use rosrust_msg::std_msgs::Header;

pub fn instruction() -> Instruction {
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

pub fn human() -> Human {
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

pub fn status() -> PlannerStatus {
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
        trip_overhead: 4.5,
        edge_from: vec![0, 3],
        edge_to: vec![3, 4],
        edge_seconds: vec![9.25, 12.0],
        edge_samples: vec![4, 0],
    }
}
