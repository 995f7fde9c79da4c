//! `considerate eval`: the evaluation of Section 5.3 on seeded random
//! scenarios. Prints Markdown tables (also written to DIR/eval.md) and
//! writes the figures as PNG files into DIR.
use crate::error::{CliError, Result};

use crate::args::Args;
use crate::plot::{line_chart, Series};
use considerate_planning::eval::{
    compare, random_graph, random_scenario, PlannerStats, RandomSpec,
};
use considerate_planning::graph::thesis_graph_spec;
use considerate_planning::rng::SplitMix64;
use considerate_planning::{Graph, Scenario};
use std::fmt::Write as _;
use std::path::PathBuf;

const SMALL_PLANNERS: &[&str] = &["optimal", "fcfs", "rand", "pf", "sf", "thesis", "ls", "best"];
const LARGE_PLANNERS: &[&str] = &["fcfs", "rand", "pf", "sf", "thesis", "best"];

fn thesis_graph() -> Graph {
    Graph::from_spec(&thesis_graph_spec(), "graph").expect("the thesis graph is valid")
}

fn scenarios_on(
    graphs: &mut dyn FnMut(&mut SplitMix64) -> Graph,
    spec: &RandomSpec,
    runs: usize,
    seed: u64,
) -> Vec<Scenario> {
    let mut rng = SplitMix64::new(seed);
    (0..runs)
        .map(|_| {
            let g = graphs(&mut rng);
            random_scenario(&g, spec, &mut rng)
        })
        .collect()
}

fn opt(v: Option<f64>, digits: usize) -> String {
    v.map_or("-".into(), |x| format!("{x:.digits$}"))
}

fn table(title: &str, stats: &[PlannerStats], out: &mut String) {
    let _ = writeln!(out, "\n### {title}\n");
    let _ = writeln!(out, "| planner | reward | completion time (s) | reward / optimal (mean) | reward / optimal (worst) | similarity cost (Eq. 5-1) | time ratio (Eq. 5-2) | decision ms / run | livelocked runs |");
    let _ = writeln!(out, "|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for s in stats {
        let _ = writeln!(
            out,
            "| {} | {:.2} | {:.2} | {} | {} | {} | {:.3} | {:.3} | {} |",
            s.planner,
            s.reward_mean,
            s.makespan_mean,
            opt(s.ratio_mean, 4),
            opt(s.ratio_worst, 4),
            opt(s.similarity_mean, 2),
            s.time_ratio_mean,
            s.decision_ms_mean,
            if s.planner == "thesis" || s.livelocked_runs > 0 {
                format!("{} (incomplete {})", s.livelocked_runs, s.incomplete_runs)
            } else {
                "-".into()
            },
        );
    }
}

pub fn run(argv: &[String]) -> Result<()> {
    let args = Args::parse(argv, &["--runs", "--seed", "--out"], &["--quick"])?;
    let quick = args.flag("--quick");
    let runs: usize = args.get("--runs", if quick { 5 } else { 30 })?;
    if runs == 0 {
        return Err(CliError::usage("--runs: must be at least 1"));
    }
    let seed: u64 = args.get("--seed", 2019)?;
    let out_dir = PathBuf::from(args.string("--out").unwrap_or("docs/eval"));
    std::fs::create_dir_all(&out_dir).map_err(|e| CliError::file(out_dir.display(), e))?;
    let mut md = String::new();
    let _ = writeln!(
        md,
        "## Evaluation (Section 5.3), seed {seed}, {runs} random scenarios per row set"
    );

    // Table 5-7 / 5-9: ten instructions, all known at once, Fig. 4-7 graph.
    let thesis = thesis_graph();
    let spec10 = RandomSpec::thesis(10);
    let s = scenarios_on(&mut |_| thesis.clone(), &spec10, runs, seed);
    let stats = compare(&s, SMALL_PLANNERS, seed)?;
    table(
        "Tables 5-7 and 5-9: 10 instructions on the thesis graph (Fig. 4-7), all launched at t = 0",
        &stats,
        &mut md,
    );

    let s = scenarios_on(
        &mut |r| Graph::from_spec(&random_graph(12, r), "graph").expect("valid"),
        &spec10,
        runs,
        seed + 1,
    );
    let stats = compare(&s, SMALL_PLANNERS, seed)?;
    table("10 instructions on random 12-node graphs, all launched at t = 0", &stats, &mut md);

    let mut dynamic = RandomSpec::thesis(10);
    dynamic.mean_gap = Some(8.0);
    dynamic.chain_probability = 0.2;
    let s = scenarios_on(&mut |_| thesis.clone(), &dynamic, runs, seed + 2);
    let stats = compare(&s, SMALL_PLANNERS, seed)?;
    table(
        "10 instructions on the thesis graph arriving over time (mean gap 8 s, 20 % chained); optimal is clairvoyant, the others learn of each at its launch",
        &stats,
        &mut md,
    );

    // Figs. 5-8 / 5-9: scaling with the number of instructions.
    let sizes: &[usize] = if quick { &[10, 50, 100] } else { &[10, 25, 50, 100, 150, 200] };
    let big_runs = if quick { 2 } else { runs.min(10) };
    let mut completion: Vec<Series> =
        LARGE_PLANNERS.iter().map(|p| Series { name: p.to_string(), points: vec![] }).collect();
    let mut ratio: Vec<Series> =
        LARGE_PLANNERS.iter().map(|p| Series { name: p.to_string(), points: vec![] }).collect();
    let mut reward: Vec<Series> =
        LARGE_PLANNERS.iter().map(|p| Series { name: p.to_string(), points: vec![] }).collect();
    let _ = writeln!(md, "\n### Figs. 5-8 and 5-9: completion time and time ratio against the number of instructions (thesis graph, all launched at t = 0, {big_runs} runs each)\n");
    let _ = writeln!(
        md,
        "| instructions | {} |",
        LARGE_PLANNERS
            .iter()
            .map(|p| format!("{p} time (s) / ratio / reward"))
            .collect::<Vec<_>>()
            .join(" | ")
    );
    let _ = writeln!(md, "|---:|{}", "---|".repeat(LARGE_PLANNERS.len()));
    let mut stuck = vec![false; LARGE_PLANNERS.len()];
    for &n in sizes {
        let s = scenarios_on(
            &mut |_| thesis.clone(),
            &RandomSpec::thesis(n),
            big_runs,
            seed + 10 + n as u64,
        );
        let stats = compare(&s, LARGE_PLANNERS, seed)?;
        let mut row = format!("| {n} |");
        for (k, st) in stats.iter().enumerate() {
            completion[k].points.push((n as f64, st.makespan_mean));
            ratio[k].points.push((n as f64, st.time_ratio_mean));
            reward[k].points.push((n as f64, st.reward_mean));
            stuck[k] |= st.incomplete_runs > 0;
            let _ = write!(
                row,
                " {:.0} / {:.3} / {:.2}{} |",
                st.makespan_mean,
                st.time_ratio_mean,
                st.reward_mean,
                if st.incomplete_runs > 0 {
                    format!(" ({} livelocked)", st.incomplete_runs)
                } else {
                    String::new()
                }
            );
        }
        let _ = writeln!(md, "{row}");
    }
    // A planner that livelocked stops early: its "completion time" is only
    // that of what it finished, so say so on the plot.
    for series in [&mut completion, &mut ratio, &mut reward] {
        for (k, sr) in series.iter_mut().enumerate() {
            if stuck[k] {
                sr.name = format!("{} (livelocked, incomplete)", LARGE_PLANNERS[k]);
            }
        }
    }
    line_chart(
        &out_dir.join("fig5-8_completion_time.png"),
        "Fig. 5-8: completion time of all instructions",
        "instructions",
        "completion time (s)",
        &completion,
    )?;
    line_chart(
        &out_dir.join("fig5-9_time_ratio.png"),
        "Fig. 5-9: time ratio (Eq. 5-2)",
        "instructions",
        "processing / (processing + navigation + decision)",
        &ratio,
    )?;
    line_chart(
        &out_dir.join("reward_vs_instructions.png"),
        "Accumulated reward",
        "instructions",
        "reward",
        &reward,
    )?;

    // The scale target: 200 instructions arriving over time on 40-node graphs.
    let mut scale = RandomSpec::thesis(200);
    scale.mean_gap = Some(6.0);
    scale.chain_probability = 0.1;
    let s = scenarios_on(
        &mut |r| Graph::from_spec(&random_graph(40, r), "graph").expect("valid"),
        &scale,
        big_runs,
        seed + 3,
    );
    let stats = compare(&s, &["fcfs", "pf", "sf", "thesis", "best"], seed)?;
    table(&format!("200 instructions arriving over time (mean gap 6 s, 10 % chained) on random 40-node graphs, {big_runs} runs"), &stats, &mut md);
    let baseline = stats
        .iter()
        .filter(|s| ["fcfs", "pf", "sf"].contains(&s.planner.as_str()))
        .map(|s| s.reward_mean)
        .fold(0.0, f64::max);
    let best = stats.iter().find(|s| s.planner == "best").expect("best ran");
    let _ = writeln!(
        md,
        "\n`best` / max(fcfs, pf, sf) reward: **{:.3}**; `best` decision time per instruction: **{:.3} ms**",
        best.reward_mean / baseline,
        best.decision_ms_mean / 200.0
    );
    let _ = writeln!(md, "\nA livelocked run (planner `thesis`) counts with what it completed before the loop; its completion time is that of its last completion.");
    let _ = writeln!(md, "\nPlots: `{0}/fig5-8_completion_time.png`, `{0}/fig5-9_time_ratio.png`, `{0}/reward_vs_instructions.png`.", out_dir.display());
    print!("{md}");
    std::fs::write(out_dir.join("eval.md"), &md)
        .map_err(|e| CliError::file(out_dir.display(), e))?;
    Ok(())
}
