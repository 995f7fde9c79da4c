//! `considerate generate`: write a seeded random scenario as YAML, in the
//! contract's format, so planners can be compared on shareable files.
use crate::error::{CliError, Result};

use crate::args::Args;
use considerate_planning::eval::{random_graph, random_instructions, RandomSpec};
use considerate_planning::graph::thesis_graph_spec;
use considerate_planning::instruction::InstructionSpec;
use considerate_planning::rng::SplitMix64;
use considerate_planning::scenario::RobotSpec;
use considerate_planning::{Graph, GraphSpec, ScenarioSpec};

/// `thesis` (Fig. 4-7), `random:N`, or a graph YAML file.
pub fn graph_arg(arg: &str, rng: &mut SplitMix64) -> Result<GraphSpec> {
    if arg == "thesis" {
        return Ok(thesis_graph_spec());
    }
    if let Some(n) = arg.strip_prefix("random:") {
        let n: usize = n.parse().map_err(|_| {
            CliError::usage(format!("--graph: {arg:?}: random:N needs a node count"))
        })?;
        if n < 2 {
            return Err(CliError::usage(format!(
                "--graph: {arg:?}: a random graph needs at least 2 nodes"
            )));
        }
        return Ok(random_graph(n, rng));
    }
    let text = std::fs::read_to_string(arg)
        .map_err(|e| CliError::file(arg, format!("cannot read the graph file: {e}")))?;
    let g = Graph::from_yaml_str(&text).map_err(|e| CliError::file(arg, e))?;
    Ok(g.to_spec())
}

pub fn run(argv: &[String]) -> Result<()> {
    let args = Args::parse(
        argv,
        &[
            "--graph",
            "--instructions",
            "--seed",
            "--mean-gap",
            "--chains",
            "--start-node",
            "--speed",
        ],
        &[],
    )?;
    let seed: u64 = args.get("--seed", 1)?;
    let mut rng = SplitMix64::new(seed);
    let spec_graph = graph_arg(args.string("--graph").unwrap_or("thesis"), &mut rng)?;
    let graph = Graph::from_spec(&spec_graph, "graph")?;
    let n: usize = args.get("--instructions", 10)?;
    if n == 0 {
        return Err(CliError::usage("--instructions: must be at least 1"));
    }
    let mut spec = RandomSpec::thesis(n);
    let gap: f64 = args.get("--mean-gap", 0.0)?;
    if gap < 0.0 || !gap.is_finite() {
        return Err(CliError::usage("--mean-gap: must be a number >= 0"));
    }
    spec.mean_gap = (gap > 0.0).then_some(gap);
    spec.chain_probability = args.get("--chains", 0.0)?;
    if !(0.0..=1.0).contains(&spec.chain_probability) {
        return Err(CliError::usage("--chains: must be a probability in [0, 1]"));
    }
    let random_start = graph.node(rng.below(graph.len())).id;
    let instructions = random_instructions(&graph, &spec, &mut rng);
    // where a real robot stands and how fast it drives, for days played through the stack
    let start = match args.string("--start-node") {
        None => random_start,
        Some(v) => {
            let id: i64 = v
                .parse()
                .map_err(|_| CliError::usage(format!("--start-node: {v:?} is not a node id")))?;
            if graph.index(id).is_none() {
                return Err(CliError::usage(format!("--start-node: the graph has no node {id}")));
            }
            id
        }
    };
    let speed: f64 = args.get("--speed", 1.0)?;
    if !(speed.is_finite() && speed > 0.0) {
        return Err(CliError::usage("--speed: must be a number > 0 (m/s)"));
    }
    let out = ScenarioSpec {
        graph: spec_graph,
        robot: RobotSpec { start_node: start, speed },
        instructions: instructions
            .into_iter()
            .map(|x| InstructionSpec {
                id: x.id,
                previous_id: x.previous_id,
                gamma: Some(x.gamma),
                beta: Some(x.beta),
                priority: None,
                kind: x.kind,
                start_time: x.start_time,
                duration: x.duration,
                source: x.source,
                target: x.target,
                status: x.status,
                function: x.function,
                destination: x.destination,
            })
            .collect(),
        priorities: None,
    };
    print!("{}", serde_yaml_ng::to_string(&out).map_err(|e| CliError::Output(e.to_string()))?);
    Ok(())
}
