//! The evaluation of Section 5.3: seeded random scenarios, the similarity
//! cost of Eq. 5-1, and per-planner statistics (Tables 5-7 and 5-9,
//! Figs. 5-8 and 5-9). The `considerate eval` command prints and plots these.

use crate::error::Result;
use crate::graph::{EdgeSpec, Graph, GraphSpec, NodeSpec};
use crate::instruction::{Instruction, InstructionType};
use crate::planners::by_name;
use crate::priority::{Priority, PriorityTable};
use crate::rng::SplitMix64;
use crate::scenario::Scenario;
use crate::sim::simulate;

/// How random instructions are drawn.
#[derive(Debug, Clone)]
pub struct RandomSpec {
    pub instructions: usize,
    /// Mean seconds between launches (exponential gaps); `None`: all at time 0.
    pub mean_gap: Option<f64>,
    /// Chance that an instruction continues an earlier one (`previous_id`).
    pub chain_probability: f64,
    /// Durations are whole seconds drawn uniformly from this range.
    pub duration: (u32, u32),
    pub priorities: PriorityTable,
}

impl RandomSpec {
    /// The Section 5.3 setting: all instructions known at once, priority
    /// classes equally likely, durations 2..=8 s, no chains.
    pub fn thesis(instructions: usize) -> RandomSpec {
        RandomSpec {
            instructions,
            mean_gap: None,
            chain_probability: 0.0,
            duration: (2, 8),
            priorities: PriorityTable::default(),
        }
    }
}

/// Functions a request of each class typically asks for (for readable output).
fn function_for(p: Priority, rng: &mut SplitMix64) -> &'static str {
    let choices: &[&str] = match p {
        Priority::Physical => &["check_status", "bring_medicine", "call_caregiver"],
        Priority::Negative => &["chat", "encourage"],
        Priority::Neutral => &["chat", "remind"],
        Priority::Positive => &["chat", "play_music"],
        Priority::SelfGenerated => &["play_music", "remind"],
    };
    choices[rng.below(choices.len())]
}

/// Random instructions with ids 1..=n on random nodes of `graph`.
pub fn random_instructions(
    graph: &Graph,
    spec: &RandomSpec,
    rng: &mut SplitMix64,
) -> Vec<Instruction> {
    const PEOPLE: [&str; 5] = ["alex", "bob", "carol", "dana", "eli"];
    let mut t = 0.0;
    let mut out: Vec<Instruction> = Vec::with_capacity(spec.instructions);
    for k in 0..spec.instructions {
        if let Some(gap) = spec.mean_gap {
            if k > 0 {
                t += -gap * (1.0 - rng.unit()).ln();
            }
        }
        let p = Priority::ALL[rng.below(Priority::ALL.len())];
        let m = spec.priorities.get(p);
        let previous_id =
            (k > 0 && rng.unit() < spec.chain_probability).then(|| 1 + rng.below(k) as i64);
        let (lo, hi) = spec.duration;
        let person = PEOPLE[rng.below(PEOPLE.len())];
        out.push(Instruction {
            id: k as i64 + 1,
            previous_id,
            gamma: m.gamma,
            beta: m.beta,
            kind: if p == Priority::SelfGenerated {
                InstructionType::Robot
            } else {
                InstructionType::Human
            },
            start_time: (t * 1000.0).round() / 1000.0,
            duration: (lo + rng.below((hi - lo + 1) as usize) as u32) as f64,
            source: if p == Priority::SelfGenerated { "robot".into() } else { person.into() },
            target: person.into(),
            status: p.name().into(),
            function: function_for(p, rng).into(),
            destination: graph.node(rng.below(graph.len())).id,
        });
    }
    out
}

/// A random connected planar-ish graph: points in a square of side
/// `sqrt(nodes) * 4` metres, each joined to its nearest earlier point (a
/// spanning tree) and to one more near neighbour; lengths are distances.
pub fn random_graph(nodes: usize, rng: &mut SplitMix64) -> GraphSpec {
    let side = (nodes as f64).sqrt() * 4.0;
    let pts: Vec<(f64, f64)> =
        (0..nodes).map(|_| (rng.range(0.0, side), rng.range(0.0, side))).collect();
    let d =
        |a: usize, b: usize| ((pts[a].0 - pts[b].0).powi(2) + (pts[a].1 - pts[b].1).powi(2)).sqrt();
    let mut edges: Vec<(usize, usize)> = Vec::new();
    for b in 1..nodes {
        let a = (0..b).min_by(|&x, &y| d(x, b).total_cmp(&d(y, b))).expect("b >= 1");
        edges.push((a, b));
    }
    for a in 0..nodes {
        let mut near: Vec<usize> = (0..nodes).filter(|&b| b != a).collect();
        near.sort_by(|&x, &y| d(a, x).total_cmp(&d(a, y)));
        if let Some(&b) = near.get(1 + rng.below(2)) {
            if !edges.contains(&(a.min(b), a.max(b))) && !edges.contains(&(a.max(b), a.min(b))) {
                edges.push((a.min(b), a.max(b)));
            }
        }
    }
    let r = |v: f64| (v * 100.0).round() / 100.0;
    GraphSpec {
        nodes: pts
            .iter()
            .enumerate()
            .map(|(i, p)| NodeSpec {
                id: i as i64,
                name: format!("n{i}"),
                x: Some(r(p.0)),
                y: Some(r(p.1)),
            })
            .collect(),
        edges: edges
            .iter()
            .map(|&(a, b)| EdgeSpec {
                from: a as i64,
                to: b as i64,
                length: Some(r(d(a, b)).max(0.01)),
            })
            .collect(),
    }
}

/// A random scenario on `graph` with the robot at a random node, speed 1.
pub fn random_scenario(graph: &Graph, spec: &RandomSpec, rng: &mut SplitMix64) -> Scenario {
    let start = rng.below(graph.len());
    let instructions = random_instructions(graph, spec, rng);
    Scenario::new(graph.clone(), start, 1.0, instructions)
}

/// Eq. 5-1: sum over instructions of |position in a - position in b|.
/// Ids missing from one order count as placed after its end.
pub fn similarity_cost(a: &[i64], b: &[i64]) -> usize {
    let pos = |o: &[i64], id: i64| o.iter().position(|&x| x == id).unwrap_or(o.len());
    a.iter().map(|&id| pos(a, id).abs_diff(pos(b, id))).sum()
}

/// One planner's results over a set of scenarios.
#[derive(Debug, Clone, Default)]
pub struct PlannerStats {
    pub planner: String,
    pub reward_mean: f64,
    pub makespan_mean: f64,
    pub time_ratio_mean: f64,
    pub decision_ms_mean: f64,
    /// Against `optimal`, when it was run: mean and worst reward ratio and
    /// mean similarity cost (Eq. 5-1).
    pub ratio_mean: Option<f64>,
    pub ratio_worst: Option<f64>,
    pub similarity_mean: Option<f64>,
    /// Runs in which a livelock was detected, and runs left incomplete.
    pub livelocked_runs: usize,
    pub incomplete_runs: usize,
}

/// Run every planner on every scenario. If "optimal" is among the planners,
/// ratios and similarity costs are computed against it.
pub fn compare(scenarios: &[Scenario], planners: &[&str], seed: u64) -> Result<Vec<PlannerStats>> {
    let mut outcomes = Vec::with_capacity(planners.len());
    for &name in planners {
        let mut runs = Vec::with_capacity(scenarios.len());
        for (k, s) in scenarios.iter().enumerate() {
            let mut p = by_name(name, seed.wrapping_add(k as u64))?;
            runs.push(simulate(s, p.as_mut())?);
        }
        outcomes.push(runs);
    }
    let opt = planners.iter().position(|&p| p == "optimal");
    let m = scenarios.len().max(1) as f64;
    Ok(planners
        .iter()
        .zip(&outcomes)
        .map(|(&name, runs)| {
            let mean =
                |f: &dyn Fn(&crate::sim::Outcome) -> f64| runs.iter().map(f).sum::<f64>() / m;
            let mut st = PlannerStats {
                planner: name.to_string(),
                reward_mean: mean(&|o| o.total_reward),
                makespan_mean: mean(&|o| o.makespan),
                time_ratio_mean: mean(&|o| o.time_ratio),
                decision_ms_mean: mean(&|o| o.decision_time_ms),
                livelocked_runs: runs.iter().filter(|o| o.livelock.is_some()).count(),
                incomplete_runs: runs
                    .iter()
                    .zip(scenarios)
                    .filter(|(o, s)| o.completions.len() < s.len())
                    .count(),
                ..Default::default()
            };
            if let Some(oi) = opt {
                let ratios: Vec<f64> = runs
                    .iter()
                    .zip(&outcomes[oi])
                    .map(|(o, best)| o.total_reward / best.total_reward)
                    .collect();
                st.ratio_mean = Some(ratios.iter().sum::<f64>() / m);
                st.ratio_worst = Some(ratios.iter().copied().fold(f64::INFINITY, f64::min));
                st.similarity_mean = Some(
                    runs.iter()
                        .zip(&outcomes[oi])
                        .map(|(o, best)| similarity_cost(&best.order, &o.order) as f64)
                        .sum::<f64>()
                        / m,
                );
            }
            st
        })
        .collect())
}
