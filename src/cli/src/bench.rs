//! `considerate bench`: decision latency per planner at 10, 50, 200 and
//! 1000 pending instructions, and the exact solver's time for 8 to 14.
//! Build with --release; figures are medians of repeated runs.
use crate::error::Result;

use crate::args::Args;
use considerate_planning::eval::{random_graph, random_scenario, RandomSpec};
use considerate_planning::executive::{Executive, ExecutiveConfig};
use considerate_planning::graph::thesis_graph_spec;
use considerate_planning::planners::{by_name, AllPending, Decision, State};
use considerate_planning::position::Position;
use considerate_planning::rng::SplitMix64;
use considerate_planning::{simulate, Graph, Scenario};
use std::time::Instant;

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Mid-way along an edge out of the start node, so that no planner can
/// answer "execute what is here" and every one has to really decide.
fn mid_edge(s: &Scenario) -> Position {
    let a = s.start;
    let b = s.graph.neighbours(a)[0];
    Position::Edge { a, b, from_a: s.graph.edge(a, b).expect("neighbour") / 2.0 }
}

/// Time one cold decision (a fresh planner, everything pending at t = 0).
fn decision_ms(s: &Scenario, planner: &str, reps: usize) -> Result<f64> {
    let all = AllPending::new(s);
    let mut times = Vec::with_capacity(reps);
    for r in 0..reps {
        let mut p = by_name(planner, r as u64)?;
        let state = State { position: mid_edge(s), ..all.at_start(s, 0.0) };
        let t = Instant::now();
        let d = p.decide(&state)?;
        times.push(t.elapsed().as_secs_f64() * 1e3);
        std::hint::black_box(matches!(d, Decision::Go(_)));
    }
    Ok(median(times))
}

pub fn run(argv: &[String]) -> Result<()> {
    let args = Args::parse(argv, &[], &["--quick"])?;
    let quick = args.flag("--quick");
    if cfg!(debug_assertions) {
        eprintln!("warning: this is a debug build; run `cargo run --release --bin considerate -- bench` for real figures");
    }
    let mut rng = SplitMix64::new(7);
    let graph = Graph::from_spec(&random_graph(40, &mut rng), "graph").expect("valid");
    let reps = if quick { 3 } else { 15 };

    println!("## Cold decision latency (ms, median of {reps}): a fresh planner, robot mid-edge, all pending at once, random 40-node graph\n");
    let planners = ["fcfs", "rand", "pf", "sf", "thesis", "ls", "best"];
    println!("| pending | {} |", planners.join(" | "));
    println!("|---:|{}", "---:|".repeat(planners.len()));
    for &n in &[10usize, 50, 200, 1000] {
        let s = random_scenario(&graph, &RandomSpec::thesis(n), &mut rng);
        let mut row = format!("| {n} |");
        for p in planners {
            row += &format!(
                " {:.3} |",
                decision_ms(&s, p, if n >= 1000 { reps.min(5) } else { reps })?
            );
        }
        println!("{row}");
    }

    println!("\n## Warm decisions in a whole run: 200 instructions arriving over time (mean gap 6 s), 40-node graph\n");
    println!("| planner | decisions | total decision ms | ms per decision | ms per instruction |");
    println!("|---|---:|---:|---:|---:|");
    let mut spec = RandomSpec::thesis(200);
    spec.mean_gap = Some(6.0);
    let s = random_scenario(&graph, &spec, &mut rng);
    for p in ["fcfs", "pf", "sf", "thesis", "best"] {
        let mut planner = by_name(p, 1)?;
        let o = simulate(&s, planner.as_mut())?;
        println!(
            "| {p} | {} | {:.2} | {:.4} | {:.4} |",
            o.decisions,
            o.decision_time_ms,
            o.decision_time_ms / o.decisions as f64,
            o.decision_time_ms / 200.0
        );
    }

    println!("\n## Executive (the task planner node's core): a new instruction arrives with N pending; time from `add` to the move_base goal (ms, median)\n");
    println!("| pending | add + replan ms |");
    println!("|---:|---:|");
    let household =
        Graph::from_spec(&considerate_planning::eval::random_graph(9, &mut rng), "graph")
            .expect("valid");
    for &n in &[10usize, 200, 1000, 3000] {
        // None at the start node, so the robot is driving (not executing, which
        // is never interrupted) when the new instruction arrives.
        let mut xs = considerate_planning::eval::random_instructions(
            &household,
            &RandomSpec::thesis(n + 20),
            &mut rng,
        );
        for (k, x) in xs.iter_mut().enumerate() {
            x.destination = household.node(1 + k % (household.len() - 1)).id;
        }
        let cfg = ExecutiveConfig { replan_interval: 0.0, ..Default::default() };
        let mut exec = Executive::new(household.clone(), household.node(0).id, cfg, None)?;
        for x in &xs[..n] {
            exec.add(x.clone())?;
        }
        exec.tick(0.0);
        let mut times = Vec::new();
        for (k, x) in xs[n..].iter().enumerate() {
            let now = 0.01 * (k + 1) as f64;
            let t = Instant::now();
            exec.add(x.clone())?;
            let cmds = exec.tick(now);
            times.push(t.elapsed().as_secs_f64() * 1e3);
            std::hint::black_box(cmds);
        }
        println!("| {n} | {:.3} |", median(times));
    }

    println!(
        "\n## Exact solver (`optimal`) time, thesis graph, all launched at t = 0 (ms, median)\n"
    );
    println!("| instructions | median ms | max ms |");
    println!("|---:|---:|---:|");
    let thesis = Graph::from_spec(&thesis_graph_spec(), "graph").expect("valid");
    let top = if quick { 12 } else { 14 };
    for n in 8..=top {
        let mut times = Vec::new();
        for _ in 0..(if quick { 3 } else { 9 }) {
            let s = random_scenario(&thesis, &RandomSpec::thesis(n), &mut rng);
            let all = AllPending::new(&s);
            let state = all.at_start(&s, 0.0);
            let t = Instant::now();
            let mut p = by_name("optimal", 0)?;
            p.decide(&state)?;
            times.push(t.elapsed().as_secs_f64() * 1e3);
        }
        let max = times.iter().copied().fold(0.0, f64::max);
        println!("| {n} | {:.2} | {:.2} |", median(times), max);
    }
    Ok(())
}
