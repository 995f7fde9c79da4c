//! Property tests (proptest, with shrinking) of the core's building blocks.

use considerate_planning::eval::random_graph;
use considerate_planning::instruction::{reward, Instruction, InstructionType};
use considerate_planning::planners::by_name;
use considerate_planning::position::Position;
use considerate_planning::rng::SplitMix64;
use considerate_planning::{simulate, Graph, Scenario};
use proptest::prelude::*;

fn graph(seed: u64, nodes: usize) -> Graph {
    Graph::from_spec(&random_graph(nodes, &mut SplitMix64::new(seed)), "").unwrap()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn shortest_paths_are_metric(seed in any::<u64>(), nodes in 2usize..25) {
        let g = graph(seed, nodes);
        for a in 0..nodes {
            prop_assert_eq!(g.distance(a, a), 0.0);
            for b in 0..nodes {
                prop_assert!((g.distance(a, b) - g.distance(b, a)).abs() < 1e-9);
                for c in 0..nodes {
                    prop_assert!(g.distance(a, c) <= g.distance(a, b) + g.distance(b, c) + 1e-9);
                }
            }
        }
    }

    #[test]
    fn advancing_closes_the_distance_exactly(seed in any::<u64>(), nodes in 2usize..15, from in 0usize..15, to in 0usize..15, step in 0.0f64..30.0, first in 0.0f64..1.0) {
        let g = graph(seed, nodes);
        let (from, to) = (from % nodes, to % nodes);
        // Start somewhere along an edge out of `from`.
        let nb = g.neighbours(from)[0];
        let start = Position::Edge { a: from, b: nb, from_a: first * g.edge(from, nb).unwrap() }.normalised(&g);
        let before = start.distance_to(&g, to);
        let (after, moved) = start.advance(&g, to, step);
        prop_assert!((moved - step.min(before)).abs() < 1e-9);
        prop_assert!((after.distance_to(&g, to) - (before - moved)).abs() < 1e-9);
    }

    #[test]
    fn reward_decays_monotonically(gamma in 0.001f64..100.0, beta in 0.01f64..0.999, t in 0.0f64..500.0, dt in 0.0f64..100.0) {
        let r0 = reward(gamma, beta, t);
        prop_assert!(r0 > 0.0 || t > 0.0);
        prop_assert!(r0 <= gamma);
        prop_assert!(reward(gamma, beta, t + dt) <= r0);
    }

    #[test]
    fn best_completes_arbitrary_instruction_sets(
        seed in any::<u64>(),
        nodes in 2usize..12,
        raw in proptest::collection::vec((0.1f64..10.0, 0.5f64..0.999, 0.0f64..200.0, 0.0f64..20.0, 0usize..12, proptest::option::of(0usize..40)), 1..40),
        speed in 0.1f64..3.0,
    ) {
        let g = graph(seed, nodes);
        let instructions: Vec<Instruction> = raw.iter().enumerate().map(|(k, &(gamma, beta, start, dur, dest, prev))| Instruction {
            id: k as i64,
            // Chains only point backwards, so they cannot cycle.
            previous_id: prev.filter(|&p| p < k).map(|p| p as i64),
            gamma, beta,
            kind: InstructionType::Human,
            start_time: start, duration: dur,
            source: String::new(), target: String::new(), status: String::new(), function: String::new(),
            destination: g.node(dest % nodes).id,
        }).collect();
        let n = instructions.len();
        let s = Scenario::new(g, 0, speed, instructions);
        let mut p = by_name("best", seed).unwrap();
        let o = simulate(&s, p.as_mut()).unwrap();
        prop_assert_eq!(o.completions.len(), n);
        prop_assert!(o.livelock.is_none());
    }
}
