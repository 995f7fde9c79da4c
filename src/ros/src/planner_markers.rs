//! rviz markers of the task planner on `/considerate/markers` (the graph
//! itself comes from the graph_markers node, namespace "graph"):
//! - "ripple": the expected reward at every node (Fig. 4-6, Eq. 4-4:
//!   sum of gamma * beta^(travel time from the node to the instruction)) as
//!   a cylinder whose height and colour (blue = low, red = high) follow it;
//! - "pending": at each node, its open instructions with their current reward;
//! - "plan": the planned sequence as a line from the robot through the
//!   destinations in order; "target": the instruction driven to or executed;
//! - "done": completed instructions, fading out over a minute;
//! - "travel" + "travel_value": each edge coloured by its speed in the travel model (red when
//!   driving it takes three times its length at the prior speed or more, green at the prior
//!   speed or faster) with its speed and how many times it was measured.
//!
//! Marker ids are fixed per node or per instruction so updates replace
//! markers in place; nothing here deletes the graph's markers.

use considerate_planning::executive::Status;
use considerate_planning::instruction::reward;
use considerate_planning::travel::EdgeEstimate;
use considerate_planning::{Graph, Task, TaskState};
use rosrust_msg::geometry_msgs::{Point, Pose, Quaternion, Vector3};
use rosrust_msg::std_msgs::{ColorRGBA, Header};
use rosrust_msg::visualization_msgs::{Marker, MarkerArray};

pub struct View<'a> {
    pub graph: &'a Graph,
    pub tasks: &'a [Task],
    pub status: &'a Status,
    pub now: f64,
    pub speed: f64,
    pub frame_id: &'a str,
    pub robot: Option<(f64, f64)>,
    /// The travel model's edges (status).
    pub travel: &'a [EdgeEstimate],
}

const DONE_FADE_SECONDS: f64 = 60.0;

fn xy(g: &Graph, i: usize) -> (f64, f64) {
    (g.node(i).x.unwrap_or(0.0), g.node(i).y.unwrap_or(0.0))
}

fn rgba(r: f32, g: f32, b: f32, a: f32) -> ColorRGBA {
    ColorRGBA { r, g, b, a }
}

/// Blue (0) to red (1).
fn heat(v: f64) -> ColorRGBA {
    let v = v.clamp(0.0, 1.0) as f32;
    rgba(v, 0.2 * (1.0 - v), 1.0 - v, 0.7)
}

fn marker(v: &View, ns: &str, id: i32, kind: i32, x: f64, y: f64, z: f64) -> Marker {
    Marker {
        header: Header {
            seq: 0,
            stamp: rosrust::Time::from_nanos((v.now.max(0.0) * 1e9) as i64),
            frame_id: v.frame_id.to_string(),
        },
        ns: ns.into(),
        id,
        type_: kind,
        action: Marker::ADD as i32,
        pose: Pose {
            position: Point { x, y, z },
            orientation: Quaternion { x: 0.0, y: 0.0, z: 0.0, w: 1.0 },
        },
        scale: Vector3 { x: 0.3, y: 0.3, z: 0.3 },
        color: rgba(1.0, 1.0, 1.0, 1.0),
        frame_locked: false,
        ..Default::default()
    }
}

fn delete(v: &View, ns: &str, id: i32) -> Marker {
    Marker {
        action: Marker::DELETE as i32,
        ..marker(v, ns, id, Marker::SPHERE as i32, 0.0, 0.0, 0.0)
    }
}

/// The expected reward at each node (Eq. 4-4 at the nodes).
pub fn ripple(graph: &Graph, tasks: &[Task], speed: f64) -> Vec<f64> {
    let finished: std::collections::HashSet<i64> =
        tasks.iter().filter(|t| t.state == TaskState::Done).map(|t| t.instruction.id).collect();
    let done = |id: i64| finished.contains(&id);
    let eligible: Vec<&Task> = tasks
        .iter()
        .filter(|t| t.is_open() && t.instruction.previous_id.is_none_or(done))
        .collect();
    (0..graph.len())
        .map(|n| {
            eligible
                .iter()
                .filter_map(|t| graph.index(t.instruction.destination).map(|m| (t, m)))
                .map(|(t, m)| {
                    reward(t.instruction.gamma, t.instruction.beta, graph.distance(n, m) / speed)
                })
                .sum()
        })
        .collect()
}

pub fn build(v: &View) -> MarkerArray {
    let g = v.graph;
    let mut out = Vec::new();
    let values = ripple(g, v.tasks, v.speed);
    let top = values.iter().copied().fold(0.0, f64::max);
    for (n, &r) in values.iter().enumerate() {
        let (x, y) = xy(g, n);
        let id = n as i32;
        if r <= 0.0 {
            out.push(delete(v, "ripple", id));
            out.push(delete(v, "ripple_value", id));
            continue;
        }
        let h = 0.05 + 0.9 * r / top;
        let mut c = marker(v, "ripple", id, Marker::CYLINDER as i32, x, y, h / 2.0);
        c.scale = Vector3 { x: 0.45, y: 0.45, z: h };
        c.color = heat(r / top);
        out.push(c);
        let mut t = marker(v, "ripple_value", id, Marker::TEXT_VIEW_FACING as i32, x, y, h + 0.15);
        t.scale.z = 0.18;
        t.text = format!("{r:.2}");
        out.push(t);
    }
    // Open instructions listed at their node, with their current reward.
    for n in 0..g.len() {
        let node_id = g.node(n).id;
        let here: Vec<String> = v
            .tasks
            .iter()
            .filter(|t| t.is_open() && t.instruction.destination == node_id)
            .map(|t| {
                format!(
                    "#{} {} {} {:.2}",
                    t.instruction.id,
                    t.instruction.function,
                    t.instruction.target,
                    t.instruction.reward_at(v.now)
                )
            })
            .collect();
        if here.is_empty() {
            out.push(delete(v, "pending", n as i32));
        } else {
            let (x, y) = xy(g, n);
            let mut t =
                marker(v, "pending", n as i32, Marker::TEXT_VIEW_FACING as i32, x, y - 0.35, 0.6);
            t.scale.z = 0.16;
            t.color = rgba(1.0, 0.85, 0.2, 1.0);
            t.text = here.join("\n");
            out.push(t);
        }
    }
    // The planned sequence.
    let dest_of: std::collections::HashMap<i64, i64> =
        v.tasks.iter().map(|t| (t.instruction.id, t.instruction.destination)).collect();
    let dest_xy = |id: i64| dest_of.get(&id).and_then(|&d| g.index(d)).map(|i| xy(g, i));
    let mut pts: Vec<Point> = Vec::new();
    if let Some((x, y)) = v.robot {
        pts.push(Point { x, y, z: 0.05 });
    }
    pts.extend(v.status.plan.iter().filter_map(|&id| dest_xy(id)).map(|(x, y)| Point {
        x,
        y,
        z: 0.05,
    }));
    if pts.len() >= 2 {
        let mut l = marker(v, "plan", 0, Marker::LINE_STRIP as i32, 0.0, 0.0, 0.0);
        l.scale = Vector3 { x: 0.06, y: 0.0, z: 0.0 };
        l.color = rgba(0.1, 0.9, 0.3, 0.9);
        l.points = pts;
        out.push(l);
    } else {
        out.push(delete(v, "plan", 0));
    }
    match v.status.target.and_then(dest_xy) {
        Some((x, y)) => {
            let mut s = marker(v, "target", 0, Marker::SPHERE as i32, x, y, 1.2);
            s.scale = Vector3 { x: 0.35, y: 0.35, z: 0.35 };
            s.color = rgba(1.0, 0.9, 0.0, 0.95);
            out.push(s);
        }
        None => out.push(delete(v, "target", 0)),
    }
    // Completed ones fade out.
    for t in v.tasks.iter().filter(|t| t.state == TaskState::Done) {
        let age = v.now - t.completed_at.unwrap_or(v.now);
        let id = t.instruction.id as i32;
        match g.index(t.instruction.destination) {
            Some(i) if age < DONE_FADE_SECONDS => {
                let (x, y) = xy(g, i);
                let mut s = marker(v, "done", id, Marker::SPHERE as i32, x + 0.25, y + 0.25, 0.3);
                s.scale = Vector3 { x: 0.2, y: 0.2, z: 0.2 };
                s.color = rgba(0.2, 1.0, 0.2, (1.0 - age / DONE_FADE_SECONDS) as f32);
                out.push(s);
            }
            _ => out.push(delete(v, "done", id)),
        }
    }
    travel(v, &mut out);
    MarkerArray { markers: out }
}

/// The edges by learned speed: 1 at the prior speed or faster, 0 at a third of it or slower.
fn travel(v: &View, out: &mut Vec<Marker>) {
    let g = v.graph;
    for (k, e) in v.travel.iter().enumerate() {
        let (Some(a), Some(b)) = (g.index(e.from), g.index(e.to)) else { continue };
        let ((ax, ay), (bx, by)) = (xy(g, a), xy(g, b));
        let speed = if e.seconds > 0.0 { e.length / e.seconds } else { v.speed };
        let fast = ((speed / v.speed - 1.0 / 3.0) * 1.5).clamp(0.0, 1.0) as f32;
        let mut l = marker(v, "travel", k as i32, Marker::LINE_LIST as i32, 0.0, 0.0, 0.0);
        l.scale = Vector3 { x: 0.04, y: 0.0, z: 0.0 };
        l.color = rgba(1.0 - fast, fast, 0.1, if e.samples > 0 { 0.9 } else { 0.35 });
        l.points = vec![Point { x: ax, y: ay, z: 0.02 }, Point { x: bx, y: by, z: 0.02 }];
        out.push(l);
        let (mx, my) = (0.5 * (ax + bx), 0.5 * (ay + by));
        let mut t =
            marker(v, "travel_value", k as i32, Marker::TEXT_VIEW_FACING as i32, mx, my, 0.15);
        t.scale.z = 0.13;
        t.color = rgba(0.9, 0.9, 0.9, 0.9);
        t.text = format!("{speed:.2} m/s ({})", e.samples);
        out.push(t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use considerate_planning::instruction::{Instruction, InstructionType};

    fn graph() -> Graph {
        Graph::from_yaml_str("nodes: [{id: 0, x: 0, y: 0}, {id: 1, x: 2, y: 0}, {id: 2, x: 4, y: 0}]\nedges: [{from: 0, to: 1, length: 2}, {from: 1, to: 2, length: 2}]\n").unwrap()
    }

    fn task(id: i64, dest: i64, state: TaskState) -> Task {
        Task {
            instruction: Instruction {
                id,
                previous_id: None,
                gamma: 8.0,
                beta: 0.9,
                kind: InstructionType::Human,
                start_time: 0.0,
                duration: 1.0,
                source: "a".into(),
                target: "b".into(),
                status: String::new(),
                function: "chat".into(),
                destination: dest,
            },
            state,
            reward: 0.0,
            completed_at: (state == TaskState::Done).then_some(5.0),
            reason: String::new(),
        }
    }

    #[test]
    fn ripple_peaks_at_the_instruction_and_decays_with_distance() {
        let r =
            ripple(&graph(), &[task(1, 2, TaskState::Pending), task(2, 0, TaskState::Done)], 1.0);
        assert_eq!(r[2], 8.0);
        assert!((r[1] - 8.0 * 0.9f64.powi(2)).abs() < 1e-12);
        assert!(r[0] < r[1]);
    }

    #[test]
    fn markers_cover_ripple_pending_plan_target_done_and_travel() {
        let g = graph();
        let tasks = vec![
            task(1, 2, TaskState::Active),
            task(2, 1, TaskState::Pending),
            task(3, 0, TaskState::Done),
        ];
        let status = Status {
            plan: vec![1, 2],
            target: Some(1),
            ..Status {
                pending: vec![],
                active: vec![],
                done: vec![],
                accumulated_reward: 0.0,
                navigation_time: 0.0,
                processing_time: 0.0,
                decision_time: 0.0,
                time_ratio: 0.0,
                last_error: String::new(),
                plan: vec![],
                goal_node: None,
                target: None,
                travel: vec![],
                trip_overhead: 0.0,
            }
        };
        let mut model = considerate_planning::TravelModel::prior(1.0).unwrap();
        for _ in 0..3 {
            model.observe_leg(0, 1, 2.0, 1.0, 8.0, false);
        }
        let travel = model.estimates(&g);
        let v = View {
            graph: &g,
            tasks: &tasks,
            status: &status,
            now: 10.0,
            speed: 1.0,
            frame_id: "map",
            robot: Some((0.0, 0.0)),
            travel: &travel,
        };
        let m = build(&v).markers;
        let added =
            |ns: &str| m.iter().filter(|x| x.ns == ns && x.action == Marker::ADD as i32).count();
        assert_eq!(added("ripple"), 3);
        assert_eq!(added("pending"), 2);
        assert_eq!(added("plan"), 1);
        assert_eq!(m.iter().find(|x| x.ns == "plan").unwrap().points.len(), 3);
        assert_eq!(added("target"), 1);
        assert_eq!(added("done"), 1);
        assert!(m.iter().find(|x| x.ns == "done").unwrap().color.a < 1.0);
        assert_eq!(added("travel"), 2);
        let slow = m.iter().find(|x| x.ns == "travel" && x.id == 0).unwrap();
        assert!(slow.color.r > slow.color.g, "a quarter of the prior speed is red");
        let label = m.iter().find(|x| x.ns == "travel_value" && x.id == 0).unwrap();
        assert_eq!(label.text, "0.25 m/s (3)");
    }
}
