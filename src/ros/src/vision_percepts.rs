//! Perception results as considerate_msgs: detections (darknet_ros-shaped boxes),
//! OpenPose-18 skeletons, per-person percepts, the node's status, and the robot's own
//! suggestions as instructions for the task planner.

use considerate_planning::priority::RewardModel;
use considerate_vision::activity::ACTIVITIES;
use considerate_vision::detector::Detection;
use considerate_vision::pipeline::FrameResult;
use considerate_vision::selfgen::Suggestion;
use considerate_vision::status::Report;
use rosrust_msg::considerate_msgs::{
    BoundingBox, Instruction, PersonPercept, Skeleton as SkeletonMsg, VisionStatus,
};
use rosrust_msg::{geometry_msgs, std_msgs};

pub fn box_msg(d: &Detection) -> BoundingBox {
    BoundingBox {
        probability: d.confidence as f64,
        xmin: d.bbox.xmin.round() as i64,
        ymin: d.bbox.ymin.round() as i64,
        xmax: d.bbox.xmax.round() as i64,
        ymax: d.bbox.ymax.round() as i64,
        id: d.class_id as i16,
        Class: d.class.to_string(),
    }
}

pub fn skeleton_msgs(r: &FrameResult) -> Vec<SkeletonMsg> {
    r.people
        .iter()
        .filter_map(|p| {
            let s = p.skeleton.as_ref()?;
            Some(SkeletonMsg {
                box_: p.detection as i32,
                x: s.joints.iter().map(|j| j.x).collect(),
                y: s.joints.iter().map(|j| j.y).collect(),
                score: s.joints.iter().map(|j| j.score).collect(),
            })
        })
        .collect()
}

pub fn percept_msgs(r: &FrameResult) -> Vec<PersonPercept> {
    r.people
        .iter()
        .map(|p| {
            let d = &r.detections[p.detection];
            let classes = |v: &[usize]| {
                v.iter().map(|&i| r.detections[i].class.to_string()).collect::<Vec<_>>()
            };
            let pos = p
                .position
                .map(|q| geometry_msgs::Point { x: q.x, y: q.y, z: q.z })
                .unwrap_or_default();
            PersonPercept {
                box_: box_msg(d),
                name: p.identity.as_ref().map(|i| i.name.clone()).unwrap_or_default(),
                identity_distance: p.identity.as_ref().map_or(-1.0, |i| i.distance as f32),
                shirt_color: p
                    .shirt
                    .map(|s| s.iter().flatten().copied().collect())
                    .unwrap_or_default(),
                localized: p.position.is_some(),
                position: pos,
                room: p.place.as_ref().map(|pl| pl.room.clone()).unwrap_or_default(),
                location: p.place.as_ref().and_then(|pl| pl.node).map_or(-1, |n| n as i32),
                activity: p.activity.label.clone(),
                detailed: p.activity.detailed,
                activity_labels: ACTIVITIES.iter().map(|a| a.to_string()).collect(),
                activity_probabilities: p
                    .activity
                    .probabilities
                    .iter()
                    .map(|&v| v as f32)
                    .collect(),
                near_hands: classes(&p.activity.relations.near_hands),
                in_sight: classes(&p.activity.relations.in_sight),
                looking_at_hands: p.activity.relations.looking_at_hands,
            }
        })
        .collect()
}

/// The instruction for one of the robot's own suggestions (4.2.1): priority
/// "self-generated" (`model`), TYPE_ROBOT, at the room node where the person is.
pub fn suggestion_msg(
    s: &Suggestion,
    id: i32,
    node: i64,
    now: f64,
    model: RewardModel,
    duration: f64,
) -> Instruction {
    let status = match s {
        Suggestion::OfferMusic { .. } => "reading".to_string(),
        Suggestion::Remind { observed, entry, .. } => format!(
            "{observed}; schedule: {:02}:{:02} {}",
            entry.minute / 60,
            entry.minute % 60,
            entry.text
        ),
    };
    Instruction {
        id,
        previous_id: Instruction::NONE,
        gamma: model.gamma,
        beta: model.beta,
        type_: Instruction::TYPE_ROBOT,
        start_time: now,
        duration,
        source: "robot".into(),
        target: s.person().to_string(),
        status,
        function: s.function().to_string(),
        destination: node as i32,
        ..Default::default()
    }
}

/// The node's status report, stamped now.
pub fn status_msg(r: &Report, stamp: rosrust::Time) -> VisionStatus {
    let t = r.times;
    VisionStatus {
        header: std_msgs::Header { seq: 0, stamp, frame_id: String::new() },
        seeing: r.seeing,
        reason: r.reason.clone(),
        frames: r.frames,
        skipped: r.skipped,
        fps: r.fps,
        stitch_ms: t.stitch_ms as f32,
        detect_ms: t.detect_ms as f32,
        keypoints_ms: t.keypoints_ms as f32,
        heuristics_ms: t.heuristics_ms as f32,
        total_ms: r.total_ms as f32,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn suggestions_become_self_generated_robot_instructions() {
        use considerate_vision::schedule::ScheduleEntry;
        let model = RewardModel { gamma: 1.0, beta: 0.9 };
        let m = suggestion_msg(
            &Suggestion::OfferMusic { person: "Alex".into() },
            1_000_000_007,
            0,
            50.0,
            model,
            30.0,
        );
        assert_eq!(
            (m.id, m.previous_id, m.type_, m.destination),
            (1_000_000_007, Instruction::NONE, Instruction::TYPE_ROBOT, 0)
        );
        assert_eq!(
            (m.function.as_str(), m.status.as_str(), m.target.as_str(), m.source.as_str()),
            ("play_music", "reading", "Alex", "robot")
        );
        assert_eq!((m.gamma, m.beta, m.start_time, m.duration), (1.0, 0.9, 50.0, 30.0));
        let entry = ScheduleEntry { minute: 14 * 60, text: "nap".into(), activity: Some("sleep") };
        let r = suggestion_msg(
            &Suggestion::Remind { person: "Dana".into(), observed: "standing".into(), entry },
            9,
            1,
            0.0,
            model,
            30.0,
        );
        assert_eq!(
            (r.function.as_str(), r.status.as_str(), r.destination),
            ("remind", "standing; schedule: 14:00 nap", 1)
        );
    }
}
