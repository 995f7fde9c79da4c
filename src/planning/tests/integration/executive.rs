//! The executive driven by a simulated navigation stack that moves along
//! graph edges, the way the task planner node drives move_base.

use considerate_planning::eval::{random_instructions, RandomSpec};
use considerate_planning::executive::{Command, Executive, ExecutiveConfig};
use considerate_planning::instruction::Instruction;
use considerate_planning::position::Position;
use considerate_planning::rng::SplitMix64;
use considerate_planning::{by_name, simulate, Graph, Scenario, TaskState};
use std::collections::HashMap;

fn household() -> Graph {
    let text = std::fs::read_to_string(format!(
        "{}/../../maps/household_graph.yaml",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap();
    Graph::from_yaml_str(&text).unwrap()
}

/// Navigation stand-in: drives to the commanded node along edges at `speed`.
struct FakeNav {
    pos: Position,
    goal: Option<usize>,
    speed: f64,
    /// Node ids whose goals fail (always).
    failing: Vec<i64>,
    /// Seconds a goal takes to settle after the robot is at its node (slowing down, turning).
    settle: f64,
    /// When the robot got to its goal node.
    arrived: Option<f64>,
    /// Goals sent and goals reached (a goal replaced on the way is passed through).
    goals_sent: usize,
    goals_reached: usize,
    /// Seconds with a goal to drive to.
    driving: f64,
}

fn pose(g: &Graph, p: Position) -> (f64, f64) {
    let xy = |i: usize| (g.node(i).x.unwrap(), g.node(i).y.unwrap());
    match p {
        Position::Node(n) => xy(n),
        Position::Edge { a, b, from_a } => {
            let f = from_a / g.edge(a, b).unwrap();
            let ((ax, ay), (bx, by)) = (xy(a), xy(b));
            (ax + f * (bx - ax), ay + f * (by - ay))
        }
    }
}

struct World {
    exec: Executive,
    nav: FakeNav,
    t: f64,
    completions: Vec<(i64, f64)>,
    performed: Vec<i64>,
    warnings: Vec<String>,
}

impl World {
    fn apply(&mut self, cmds: Vec<Command>) {
        for c in cmds {
            match c {
                Command::Goal { node, .. } => {
                    let idx = self.exec.graph().index(node).unwrap();
                    self.nav.goal = Some(idx);
                    self.nav.goals_sent += 1;
                    self.nav.arrived = None;
                }
                Command::CancelGoal => self.nav.goal = None,
                Command::Perform(x) => self.performed.push(x.id),
                Command::Completed { id, at, .. } => self.completions.push((id, at)),
                Command::Warn(w) => self.warnings.push(w),
            }
        }
    }

    fn step(&mut self, dt: f64) {
        self.t += dt;
        let g = self.exec.graph().clone();
        if let Some(goal) = self.nav.goal {
            self.nav.driving += dt;
            if self.nav.failing.contains(&g.node(goal).id) {
                self.nav.goal = None;
                let c = self.exec.goal_failed("blocked", self.t);
                self.apply(c);
            } else {
                let (p, _) = self.nav.pos.advance(&g, goal, dt * self.nav.speed);
                self.nav.pos = p;
                let (x, y) = pose(&g, p);
                self.exec.set_pose(x, y);
                if p == Position::Node(goal) {
                    let at = *self.nav.arrived.get_or_insert(self.t);
                    if self.t - at >= self.nav.settle - 1e-9 {
                        self.nav.goal = None;
                        self.nav.goals_reached += 1;
                        let c = self.exec.goal_reached(self.t);
                        self.apply(c);
                    }
                }
            }
        }
        let c = self.exec.tick(self.t);
        self.apply(c);
    }
}

fn world(start: i64, path: Option<std::path::PathBuf>, speed: f64) -> World {
    world_with(start, path, ExecutiveConfig { speed, ..Default::default() }, speed)
}

/// The executive as the core's simulator models the robot: a stop at every node, the fixed
/// speed, nothing learned.
fn exact(speed: f64) -> ExecutiveConfig {
    ExecutiveConfig { speed, pass_radius: 0.0, learn_travel: false, ..Default::default() }
}

fn world_with(
    start: i64,
    path: Option<std::path::PathBuf>,
    cfg: ExecutiveConfig,
    nav_speed: f64,
) -> World {
    world_on(household(), start, path, cfg, nav_speed)
}

/// The household's nodes with straight edges: the fake navigation's pose (interpolated between
/// the nodes) then agrees with its distance along the edge, as a real robot's does.
fn straight_household() -> Graph {
    let mut spec = household().to_spec();
    for e in &mut spec.edges {
        e.length = None;
    }
    Graph::from_spec(&spec, "").unwrap()
}

fn world_on(
    g: Graph,
    start: i64,
    path: Option<std::path::PathBuf>,
    cfg: ExecutiveConfig,
    nav_speed: f64,
) -> World {
    let s = g.index(start).unwrap();
    World {
        exec: Executive::new(g, start, cfg, path.as_deref()).unwrap(),
        nav: FakeNav {
            pos: Position::Node(s),
            goal: None,
            speed: nav_speed,
            failing: vec![],
            settle: 0.0,
            arrived: None,
            goals_sent: 0,
            goals_reached: 0,
            driving: 0.0,
        },
        t: 0.0,
        completions: vec![],
        performed: vec![],
        warnings: vec![],
    }
}

/// Feed instructions at their start times and run until all are done.
fn run(w: &mut World, mut todo: Vec<Instruction>, limit: f64) {
    todo.sort_by(|a, b| a.start_time.total_cmp(&b.start_time));
    let mut next = 0;
    while w.t < limit {
        while next < todo.len() && todo[next].start_time <= w.t {
            let c = w.exec.add(todo[next].clone()).unwrap();
            w.apply(c);
            next += 1;
        }
        if next == todo.len() && w.exec.buffer().open().count() == 0 {
            return;
        }
        w.step(0.05);
    }
    panic!("not finished by t = {limit}: {:?}", w.exec.status());
}

fn instructions(seed: u64, n: usize, gap: Option<f64>, chains: f64) -> Vec<Instruction> {
    let mut spec = RandomSpec::thesis(n);
    spec.mean_gap = gap;
    spec.chain_probability = chains;
    random_instructions(&household(), &spec, &mut SplitMix64::new(seed))
}

#[test]
fn completes_everything_once_in_the_order_the_core_plans() {
    for seed in 0..20 {
        let xs = instructions(seed, 10, None, 0.2);
        let mut w = world_with(2, None, exact(0.35), 0.35);
        run(&mut w, xs.clone(), 20_000.0);
        let order: Vec<i64> = w.completions.iter().map(|c| c.0).collect();
        assert_eq!(order.len(), 10);
        // The core's simulator on the same inputs.
        let g = household();
        let s = Scenario::new(g.clone(), g.index(2).unwrap(), 0.35, xs.clone());
        let mut p = by_name("best", 0).unwrap();
        let o = simulate(&s, p.as_mut()).unwrap();
        assert_eq!(order, o.order, "seed {seed}");
        let reward: f64 = w.exec.status().accumulated_reward;
        assert!(
            (reward - o.total_reward).abs() <= 0.02 * o.total_reward,
            "seed {seed}: {reward} vs {}",
            o.total_reward
        );
    }
}

#[test]
fn dynamic_arrivals_and_chains_are_all_served() {
    for seed in 0..20 {
        let xs = instructions(100 + seed, 12, Some(15.0), 0.3);
        let mut w = world(0, None, 0.35);
        run(&mut w, xs.clone(), 50_000.0);
        let at: HashMap<i64, f64> = w.completions.iter().copied().collect();
        assert_eq!(at.len(), 12);
        for x in &xs {
            if let Some(p) = x.previous_id {
                assert!(at[&p] <= at[&x.id] - x.duration + 1e-9, "chain {p} -> {}", x.id);
            }
        }
        assert_eq!(w.performed.len(), 12);
    }
}

#[test]
fn a_restart_loses_nothing_and_does_nothing_twice() {
    let dir = std::env::temp_dir().join(format!("considerate-exec-{}", std::process::id()));
    let path = dir.join("tasks.json");
    let _ = std::fs::remove_file(&path);
    let xs = instructions(7, 8, None, 0.25);
    let mut w = world(2, Some(path.clone()), 0.35);
    for x in &xs {
        let c = w.exec.add(x.clone()).unwrap();
        w.apply(c);
    }
    while w.completions.len() < 3 {
        w.step(0.05);
    }
    // "SIGKILL": drop the executive; a new one loads the file.
    let (t, pos, first) = (w.t, w.nav.pos, w.completions.clone());
    let g = household();
    let near = match pos {
        Position::Node(n) => n,
        Position::Edge { a, .. } => a,
    };
    let mut w2 = world(g.node(near).id, Some(path.clone()), 0.35);
    w2.t = t;
    w2.nav.pos = Position::Node(near);
    let reloaded = w2.exec.buffer().tasks().iter().filter(|t| t.state == TaskState::Done).count();
    assert_eq!(reloaded, 3);
    let c = w2.exec.tick(t);
    w2.apply(c);
    run(&mut w2, vec![], 50_000.0);
    let mut all: Vec<i64> = first.iter().chain(&w2.completions).map(|c| c.0).collect();
    all.sort();
    assert_eq!(all, (1..=8).collect::<Vec<i64>>(), "each exactly once");
}

#[test]
fn a_node_that_cannot_be_reached_is_reported_and_served_later() {
    let g = household();
    let kitchen = g.nodes().iter().find(|n| n.name == "kitchen").map(|n| n.id).unwrap_or(7);
    let mut xs = instructions(3, 4, None, 0.0);
    for x in xs.iter_mut() {
        x.destination = kitchen;
    }
    let mut w = world(0, None, 0.35);
    w.nav.failing = vec![kitchen];
    for x in &xs {
        let c = w.exec.add(x.clone()).unwrap();
        w.apply(c);
    }
    for _ in 0..6000 {
        w.step(0.05);
    }
    assert!(w.warnings.iter().any(|m| m.contains("stay pending")), "{:?}", w.warnings);
    assert_eq!(w.exec.buffer().open().count(), 4, "nothing dropped");
    assert!(w.exec.status().last_error.contains("failed"));
    // The way clears; once the deferral expires everything is done.
    w.nav.failing.clear();
    run(&mut w, vec![], 50_000.0);
    assert_eq!(w.completions.len(), 4);
}

#[test]
fn a_blocked_edge_is_driven_around() {
    let g = household();
    // Fail every goal to node 3 (the alley) reached from node 0 (office) ...
    let mut w = world(0, None, 0.35);
    let mut x = instructions(1, 1, None, 0.0).remove(0);
    x.destination = 4; // living room, behind the alley
    let c = w.exec.add(x).unwrap();
    w.apply(c);
    let mut failures = 0;
    while w.completions.is_empty() && w.t < 5_000.0 {
        if let Some(goal) = w.nav.goal {
            if g.node(goal).id == 3 && w.nav.pos == Position::Node(0) && failures < 3 {
                failures += 1;
                w.nav.goal = None;
                let c = w.exec.goal_failed("obstacle", w.t);
                w.apply(c);
                continue;
            }
        }
        w.step(0.05);
    }
    assert_eq!(w.completions.len(), 1);
    assert!(w.warnings.iter().any(|m| m.contains("avoiding edge 0-3")), "{:?}", w.warnings);
}

#[test]
fn bad_input_is_rejected_and_changes_nothing() {
    let mut w = world(0, None, 0.35);
    let good = instructions(5, 1, None, 0.0).remove(0);
    w.exec.add(good.clone()).unwrap();
    let bad = [
        Instruction { destination: 99, id: 50, ..good.clone() },
        Instruction { gamma: f64::NAN, id: 51, ..good.clone() },
        Instruction { gamma: -2.0, id: 52, ..good.clone() },
        Instruction { beta: 1.5, id: 53, ..good.clone() },
        Instruction { previous_id: Some(77), id: 54, ..good.clone() },
        good.clone(),
    ];
    for b in bad {
        assert!(w.exec.add(b).is_err());
    }
    assert_eq!(w.exec.buffer().tasks().len(), 1);
    assert!(w.exec.status().last_error.starts_with("rejected"));
}

#[test]
fn cancelling_stops_the_work_and_its_chain() {
    let mut w = world(0, None, 0.35);
    let mut a = instructions(9, 3, None, 0.0);
    a[1].previous_id = Some(a[0].id);
    for x in &a {
        let c = w.exec.add(x.clone()).unwrap();
        w.apply(c);
    }
    let c = w.exec.cancel(a[0].id, "not needed", 0.0).unwrap();
    w.apply(c);
    run(&mut w, vec![], 20_000.0);
    let done: Vec<i64> = w.completions.iter().map(|c| c.0).collect();
    assert_eq!(done, vec![a[2].id]);
    assert_eq!(w.exec.buffer().get(a[1].id).unwrap().state, TaskState::Cancelled);
}

#[test]
fn an_instruction_launched_in_the_future_waits_for_its_time() {
    let mut w = world(0, None, 0.35);
    let mut later = instructions(11, 1, None, 0.0).remove(0);
    later.start_time = 500.0;
    later.destination = 0; // right here: it would run at once if planned early
    let c = w.exec.add(later.clone()).unwrap();
    w.apply(c);
    for _ in 0..2000 {
        w.step(0.05); // 100 s
    }
    assert!(w.performed.is_empty(), "not before its launch");
    run(&mut w, vec![], 2_000.0);
    assert_eq!(w.completions.len(), 1);
    assert!(w.completions[0].1 >= 500.0 + later.duration - 1e-9);
}

#[test]
fn waypoints_are_passed_through_and_instructions_done_only_at_their_destination() {
    for seed in 0..10 {
        let xs = instructions(300 + seed, 10, Some(20.0), 0.2);
        let mut w = world(0, None, 0.35);
        w.nav.settle = 2.0;
        run(&mut w, xs.clone(), 50_000.0);
        assert_eq!(w.completions.len(), 10, "seed {seed}");
        // A goal is reached (a stop) only where something is done, and not always then
        // (the robot may already stand at the next destination).
        assert!(w.nav.goals_reached <= 10, "seed {seed}: {} stops", w.nav.goals_reached);
        assert!(w.nav.goals_sent > w.nav.goals_reached, "seed {seed}: waypoints were passed");
        let (x, y) = pose(w.exec.graph(), w.nav.pos);
        let last = xs.iter().find(|x| x.id == w.completions.last().unwrap().0).unwrap();
        let n = w.exec.graph().node(w.exec.graph().index(last.destination).unwrap());
        assert!((x - n.x.unwrap()).hypot(y - n.y.unwrap()) < 1e-6, "done where it stopped");
    }
}

#[test]
fn learned_travel_times_make_the_prediction_hold() {
    // The robot is slower than the planner's prior and loses seconds at every stop.
    let (prior, actual, settle) = (0.5, 0.25, 3.0);
    let cfg = ExecutiveConfig { speed: prior, ..Default::default() };
    let mut w = world_on(straight_household(), 2, None, cfg.clone(), actual);
    w.nav.settle = settle;
    run(&mut w, instructions(400, 40, Some(10.0), 0.1), 50_000.0);
    let model = w.exec.travel_model().clone();
    assert!(model.measured() > 10, "{model:?}");
    let g = straight_household();
    let est = model.estimates(&g);
    let measured: Vec<_> = est.iter().filter(|e| e.samples >= 1).collect();
    assert!(!measured.is_empty());
    for e in &measured {
        let speed = e.length / e.seconds;
        eprintln!("edge {}-{}: {speed:.3} m/s, {} samples", e.from, e.to, e.samples);
        assert!((speed - actual).abs() < 0.2 * actual, "edge {}-{}: {speed:.3} m/s", e.from, e.to);
    }
    eprintln!("start {:.2} s, stop {:.2} s", model.start_seconds(), model.stop_seconds());
    assert!((model.trip_overhead() - settle).abs() < 0.5 * settle, "{}", model.trip_overhead());
    assert!(w.exec.take_travel_changed());

    // Other days: the core's prediction with the learned model against the run. A day's
    // order can differ from the prediction's (a few seconds' difference changes a close
    // decision), so the errors are taken on the mean of the days.
    let (mut nav_err, mut reward_err, mut fixed_err) = (0.0, 0.0, 0.0);
    let days = 6;
    for seed in 0..days {
        let xs = instructions(500 + seed, 10, Some(30.0), 0.1);
        let mut day = world_on(g.clone(), 2, None, cfg.clone(), actual);
        day.nav.settle = settle;
        day.exec.set_travel_model(model.clone());
        run(&mut day, xs.clone(), 50_000.0);
        let st = day.exec.status();
        let s = Scenario::new(g.clone(), g.index(2).unwrap(), prior, xs.clone());
        let best = || by_name("best", 0).unwrap();
        let learned = simulate(&s.clone().with_travel_model(&model), best().as_mut()).unwrap();
        let fixed = simulate(&s, best().as_mut()).unwrap();
        let err = |run: f64, core: f64| (run - core).abs() / core;
        eprintln!(
            "day {seed}: navigation {:.1} s, learned {:.1} s, fixed {:.1} s; reward {:.3}, learned {:.3}",
            st.navigation_time,
            learned.navigation_time,
            fixed.navigation_time,
            st.accumulated_reward,
            learned.total_reward
        );
        nav_err += err(st.navigation_time, learned.navigation_time) / days as f64;
        reward_err += err(st.accumulated_reward, learned.total_reward) / days as f64;
        fixed_err += err(st.navigation_time, fixed.navigation_time) / days as f64;
    }
    assert!(nav_err < 0.15, "navigation time off by {:.1} % on the mean", 100.0 * nav_err);
    assert!(reward_err < 0.10, "reward off by {:.1} % on the mean", 100.0 * reward_err);
    assert!(fixed_err > 0.5, "the fixed speed is far off: {:.1} %", 100.0 * fixed_err);
}
