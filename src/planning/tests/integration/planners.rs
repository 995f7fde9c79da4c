//! Behaviour of every planner, including property tests over thousands of
//! random graphs and scenarios (chains and dynamic arrivals included).

use crate::common;

use crate::common::random_case;
use considerate_planning::eval::{random_scenario, RandomSpec};
use considerate_planning::planners::{by_name, AllPending, Jobs, PLANNERS};
use considerate_planning::rng::SplitMix64;
use considerate_planning::{simulate, Outcome, Scenario};
use std::collections::HashMap;

fn run(s: &Scenario, planner: &str, seed: u64) -> Outcome {
    let mut p = by_name(planner, seed).unwrap();
    simulate(s, p.as_mut()).unwrap_or_else(|e| panic!("{planner}: {e}"))
}

/// Checks that hold for any complete run: every instruction exactly once,
/// never before its launch (+ duration), chains in order, rewards by Eq. 4-2.
fn check_complete(s: &Scenario, o: &Outcome) {
    assert_eq!(o.completions.len(), s.len(), "{}: every instruction completed", o.planner);
    let mut at: HashMap<i64, f64> = HashMap::new();
    for c in &o.completions {
        assert!(
            at.insert(c.id, c.completed_at).is_none(),
            "{}: {} completed twice",
            o.planner,
            c.id
        );
    }
    let mut total = 0.0;
    for x in &s.instructions {
        let t = at[&x.id];
        assert!(
            t + 1e-9 >= x.start_time + x.duration,
            "{}: {} done before it could be",
            o.planner,
            x.id
        );
        if let Some(p) = x.previous_id {
            assert!(
                at[&p] <= t - x.duration + 1e-9,
                "{}: {} before its predecessor {}",
                o.planner,
                x.id,
                p
            );
        }
        total += x.reward_at(t);
    }
    assert!((total - o.total_reward).abs() <= 1e-9 * total.max(1.0));
    let makespan = at.values().copied().fold(0.0, f64::max);
    assert!((makespan - o.makespan).abs() < 1e-9);
    assert!(
        (o.processing_time - s.instructions.iter().map(|x| x.duration).sum::<f64>()).abs() < 1e-6
    );
}

#[test]
fn best_completes_everything_on_thousands_of_random_scenarios() {
    for seed in 0..3000 {
        let s = random_case(seed, 30, seed % 2 == 0, if seed % 3 == 0 { 0.3 } else { 0.0 });
        let o = run(&s, "best", seed);
        check_complete(&s, &o);
        assert!(o.livelock.is_none());
    }
}

#[test]
fn every_online_planner_completes_everything() {
    for seed in 0..400 {
        let s = random_case(10_000 + seed, 25, seed % 2 == 1, 0.25);
        for name in ["fcfs", "rand", "pf", "sf", "ls", "best"] {
            check_complete(&s, &run(&s, name, seed));
        }
    }
}

#[test]
fn optimal_is_an_upper_bound_and_best_matches_it_when_small() {
    for seed in 0..300 {
        let s = random_case(20_000 + seed, 9, seed % 2 == 1, 0.3);
        let opt = run(&s, "optimal", 0);
        check_complete(&s, &opt);
        for name in ["fcfs", "rand", "pf", "sf", "ls", "best", "thesis"] {
            let o = run(&s, name, seed);
            assert!(
                o.total_reward <= opt.total_reward * (1.0 + 1e-9),
                "{name} beat the optimum on seed {seed}"
            );
        }
        if s.instructions.iter().all(|x| x.start_time == 0.0) {
            let b = run(&s, "best", 0);
            assert!(
                b.total_reward >= opt.total_reward * (1.0 - 1e-9),
                "best is exact when all is known, seed {seed}"
            );
        }
    }
}

/// Brute force over all orders (chains respected), for n <= 7.
fn brute_force(jobs: &Jobs) -> f64 {
    fn rec(jobs: &Jobs, order: &mut Vec<usize>, used: &mut [bool], best: &mut f64) {
        if order.len() == jobs.n {
            *best = best.max(jobs.evaluate(order));
            return;
        }
        for k in 0..jobs.n {
            if !used[k] && jobs.pred[k].is_none_or(|p| used[p]) {
                used[k] = true;
                order.push(k);
                rec(jobs, order, used, best);
                order.pop();
                used[k] = false;
            }
        }
    }
    let mut best = f64::NEG_INFINITY;
    rec(jobs, &mut Vec::new(), &mut vec![false; jobs.n], &mut best);
    best
}

#[test]
fn exact_solver_equals_brute_force() {
    for seed in 0..400 {
        let s = random_case(30_000 + seed, 7, seed % 2 == 0, 0.35);
        let all = AllPending::new(&s);
        let jobs = Jobs::from_state(&all.at_start(&s, 0.0), all.pending());
        let opt = run(&s, "optimal", 0);
        let bf = brute_force(&jobs);
        assert!(
            (opt.total_reward - bf).abs() <= 1e-9 * bf.max(1.0),
            "seed {seed}: dp {} vs brute force {bf}",
            opt.total_reward
        );
    }
}

#[test]
fn optimal_refuses_too_many_instructions_clearly() {
    let g = common::thesis_graph();
    let s = random_scenario(&g, &RandomSpec::thesis(40), &mut SplitMix64::new(1));
    let mut p = by_name("optimal", 0).unwrap();
    let e = simulate(&s, p.as_mut()).unwrap_err().to_string();
    assert!(e.contains("optimal") && e.contains("40") && e.contains("limited"), "{e}");
}

#[test]
fn planners_are_selectable_by_name_and_unknown_names_are_rejected() {
    for (name, _) in PLANNERS {
        assert_eq!(by_name(name, 0).unwrap().name(), *name);
    }
    let e = by_name("astar", 0).err().unwrap().to_string();
    assert!(e.contains("astar") && e.contains("fcfs"), "{e}");
}

#[test]
fn seeded_runs_are_reproducible() {
    let s = random_case(77, 30, true, 0.2);
    for name in ["rand", "ls", "best"] {
        assert_eq!(run(&s, name, 5).order, run(&s, name, 5).order, "{name}");
    }
}

#[test]
fn baselines_follow_their_rules() {
    let g = common::thesis_graph();
    let s = random_scenario(&g, &RandomSpec::thesis(10), &mut SplitMix64::new(3));
    // FCFS with everything launched at 0 goes by id.
    assert_eq!(run(&s, "fcfs", 0).order, (1..=10).collect::<Vec<i64>>());
    // PF completes in non-increasing gamma.
    let pf = run(&s, "pf", 0);
    let gam: Vec<f64> = pf
        .order
        .iter()
        .map(|id| s.instructions.iter().find(|x| x.id == *id).unwrap().gamma)
        .collect();
    assert!(gam.windows(2).all(|w| w[0] >= w[1]), "{gam:?}");
}

/// Ten instructions at each of three leaves of a star: the literal
/// Algorithm 4-2 steps out of the centre and straight back, forever.
#[test]
fn thesis_livelock_at_a_junction_is_detected_not_hung() {
    let yaml = "graph:\n  nodes: [{id: 0, name: hub}, {id: 1}, {id: 2}, {id: 3}]\n  edges: [{from: 0, to: 1, length: 6}, {from: 0, to: 2, length: 6}, {from: 0, to: 3, length: 6}]\nrobot: {start_node: 0, speed: 1}\ninstructions:\n  - {id: 1, gamma: 3, beta: 0.9, duration: 2, destination: 1}\n  - {id: 2, gamma: 3, beta: 0.9, duration: 2, destination: 2}\n  - {id: 3, gamma: 3, beta: 0.9, duration: 2, destination: 3}\n";
    let s = Scenario::from_yaml_str(yaml).unwrap();
    let o = run(&s, "thesis", 0);
    let l = o.livelock.expect("livelock reported");
    assert_eq!(l.stuck_ids.len(), 3);
    assert!(l.near_nodes.contains(&0), "oscillating next to the hub: {:?}", l.near_nodes);
    assert!(o.completions.is_empty());
    // best serves all three.
    check_complete(&s, &run(&s, "best", 0));
}

#[test]
fn thesis_planner_terminates_on_random_scenarios() {
    let mut livelocked = 0;
    for seed in 0..300 {
        let s = random_case(40_000 + seed, 12, seed % 2 == 0, 0.2);
        let o = run(&s, "thesis", 0);
        match &o.livelock {
            Some(l) if !l.stuck_ids.is_empty() => {
                livelocked += 1;
                assert_eq!(o.completions.len() + l.stuck_ids.len(), s.len());
            }
            _ => check_complete(&s, &o),
        }
    }
    assert!(livelocked > 0, "the defect shows up on random scenarios");
}

#[test]
fn new_arrivals_preempt_travel_mid_edge() {
    // Robot heads for node 1 (far); at t = 1 an urgent request appears at
    // node 2 behind it; best turns back instead of finishing the edge.
    let yaml = "graph:\n  nodes: [{id: 0}, {id: 1}, {id: 2}]\n  edges: [{from: 0, to: 1, length: 20}, {from: 0, to: 2, length: 2}]\nrobot: {start_node: 0, speed: 1}\ninstructions:\n  - {id: 1, gamma: 1, beta: 0.99, duration: 1, destination: 1}\n  - {id: 2, gamma: 8, beta: 0.9, start_time: 1, duration: 1, destination: 2}\n";
    let s = Scenario::from_yaml_str(yaml).unwrap();
    let o = run(&s, "best", 0);
    assert_eq!(o.order, vec![2, 1]);
    // 1 s out, 1 s back, 2 s to node 2, 1 s work.
    assert!((o.completions[0].completed_at - 5.0).abs() < 1e-9, "{:?}", o.completions);
}
