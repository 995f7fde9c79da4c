//! Scoring the analyser on a labelled sentence set (`eval/LABELS.md` gives the
//! format): per sentence, the functions, their destinations, their classes and
//! reminders' times, each compared on its own, as the issue asks.

use crate::analyzer::{Analysis, VerbalAnalyzer};
use crate::clarify::Pending;
use crate::dictionary::Dictionary;
use crate::human_db::HumanDb;
use crate::ids::SequentialIds;
use crate::moment::{LocalTime, Moment};
use crate::places::load_home_aliases;
use considerate_planning::{Graph, PriorityTable};
use std::collections::HashMap;
use std::path::Path;

/// The sets, in `src/verbal/eval/`: two the rules were written from, one never tuned on.
pub const SETS: [&str; 3] = ["dev", "dev2", "heldout"];

/// The labels' clock: 10:00 on Tuesday 10 March 2026 (LABELS.md).
pub fn labels_moment() -> Moment {
    Moment {
        planner_s: 1000.0,
        local: Some(LocalTime { year: 2026, month: 3, day: 10, day_s: 10.0 * 3600.0 }),
    }
}

/// The simulated household the labels are written for, from the repository at `root`:
/// maps/household_graph.yaml, maps/household_places.yaml, maps/household_people.yaml.
pub fn household(root: &Path) -> Result<(VerbalAnalyzer, HumanDb), String> {
    let file = |name: &str| root.join("maps").join(name);
    let graph_path = file("household_graph.yaml");
    let text = std::fs::read_to_string(&graph_path)
        .map_err(|e| format!("{}: {e}", graph_path.display()))?;
    let graph =
        Graph::from_yaml_str(&text).map_err(|e| format!("{}: {e}", graph_path.display()))?;
    let nodes: Vec<(i64, String)> = graph.nodes().iter().map(|n| (n.id, n.name.clone())).collect();
    let places = file("household_places.yaml");
    let home = load_home_aliases(&places).map_err(|e| e.to_string())?;
    let analyzer = VerbalAnalyzer::new(Dictionary::default_dictionary(), PriorityTable::default())
        .with_places(&nodes, &home, &places.display().to_string())
        .map_err(|e| e.to_string())?;
    let db = HumanDb::load(&file("household_people.yaml")).map_err(|e| e.to_string())?;
    Ok((analyzer, db))
}

/// Read and run one set of `root/src/verbal/eval/`.
pub fn run_set(
    root: &Path,
    set: &str,
    analyzer: &VerbalAnalyzer,
    db: &HumanDb,
) -> Result<Vec<Outcome>, String> {
    let path = root.join("src/verbal/eval").join(format!("{set}.txt"));
    let text = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let cases = parse_set(&text).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(run(analyzer, db, &cases, &labels_moment()))
}

/// One labelled line.
#[derive(Debug, Clone, PartialEq)]
pub struct Case {
    pub line: usize,
    pub device: String,
    pub sentence: String,
    /// Answers the robot's question after the line before (`> ` in the file).
    pub continues: bool,
    pub expected: Vec<Item>,
}

/// What the robot should do: `function@node/class[/+minutes]`, `function`
/// (answered at once), `ask`, or nothing (an empty list).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct Item {
    pub function: String,
    pub node: Option<i64>,
    pub class: Option<String>,
    pub minutes: Option<i64>,
}

impl std::fmt::Display for Item {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", self.function)?;
        if let (Some(n), Some(c)) = (self.node, &self.class) {
            write!(f, "@{n}/{c}")?;
        }
        if let Some(m) = self.minutes {
            write!(f, "/+{m}")?;
        }
        Ok(())
    }
}

fn parse_item(text: &str, line: usize) -> Result<Item, String> {
    let bad = || format!("line {line}: cannot read {text:?} (function@node/class[/+minutes])");
    let Some((function, rest)) = text.split_once('@') else {
        return Ok(Item { function: text.to_string(), node: None, class: None, minutes: None });
    };
    let parts: Vec<&str> = rest.split('/').collect();
    let node = parts.first().and_then(|n| n.parse().ok()).ok_or_else(bad)?;
    let class = parts.get(1).filter(|c| !c.is_empty()).ok_or_else(bad)?.to_string();
    let minutes = match parts.get(2) {
        Some(m) => Some(m.trim_start_matches('+').parse().map_err(|_| bad())?),
        None => None,
    };
    Ok(Item { function: function.to_string(), node: Some(node), class: Some(class), minutes })
}

/// Read a set: `device | sentence | expected` lines, `#` comments.
pub fn parse_set(text: &str) -> Result<Vec<Case>, String> {
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let l = l.trim();
        if l.is_empty() || l.starts_with('#') {
            continue;
        }
        let cols: Vec<&str> = l.split('|').map(str::trim).collect();
        let [device, sentence, expected] = cols[..] else {
            return Err(format!("line {}: need 3 columns: {l}", i + 1));
        };
        let (continues, sentence) = match sentence.strip_prefix('>') {
            Some(s) => (true, s.trim()),
            None => (false, sentence),
        };
        let expected = if expected == "-" {
            Vec::new()
        } else {
            expected.split(';').map(|x| parse_item(x.trim(), i + 1)).collect::<Result<_, _>>()?
        };
        out.push(Case {
            line: i + 1,
            device: device.to_string(),
            sentence: sentence.to_string(),
            continues,
            expected,
        });
    }
    Ok(out)
}

/// What an analysis did, as items: chains by their first step.
pub fn items(a: &Analysis, now: f64) -> Vec<Item> {
    let mut out: Vec<Item> = a
        .instructions
        .iter()
        .filter(|x| x.previous_id.is_none())
        .map(|x| Item {
            function: x.function.clone(),
            node: Some(x.destination),
            class: x.priority.map(|p| p.name().to_string()),
            minutes: (x.function == "remind").then(|| ((x.start_time - now) / 60.0).round() as i64),
        })
        .collect();
    out.extend(a.answered.iter().map(|f| Item {
        function: f.clone(),
        node: None,
        class: None,
        minutes: None,
    }));
    if a.asking {
        out.push(Item { function: "ask".into(), node: None, class: None, minutes: None });
    }
    out.sort();
    out
}

/// One sentence's outcome.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub case: Case,
    pub got: Vec<Item>,
    pub function_ok: bool,
    /// None when the label has no instruction to place.
    pub destination_ok: Option<bool>,
    pub class_ok: Option<bool>,
    pub time_ok: Option<bool>,
}

impl Outcome {
    /// Every measure right.
    pub fn all_ok(&self) -> bool {
        let ok = |x: Option<bool>| x != Some(false);
        self.function_ok && ok(self.destination_ok) && ok(self.class_ok) && ok(self.time_ok)
    }
}

fn sorted<T: Ord + Clone>(v: impl Iterator<Item = T>) -> Vec<T> {
    let mut v: Vec<T> = v.collect();
    v.sort();
    v
}

fn score(case: Case, got: Vec<Item>) -> Outcome {
    let e = &case.expected;
    let function_ok = sorted(e.iter().map(|x| x.function.clone()))
        == sorted(got.iter().map(|x| x.function.clone()));
    let placed = |v: &[Item]| sorted(v.iter().filter(|x| x.node.is_some()).map(|x| x.node));
    let classes =
        |v: &[Item]| sorted(v.iter().filter(|x| x.node.is_some()).map(|x| x.class.clone()));
    let times = |v: &[Item]| sorted(v.iter().filter(|x| x.minutes.is_some()).map(|x| x.minutes));
    let any = |f: &dyn Fn(&Item) -> bool| e.iter().any(f);
    Outcome {
        destination_ok: any(&|x| x.node.is_some()).then(|| placed(e) == placed(&got)),
        class_ok: any(&|x| x.node.is_some()).then(|| classes(e) == classes(&got)),
        time_ok: any(&|x| x.minutes.is_some()).then(|| times(e) == times(&got)),
        function_ok,
        got,
        case,
    }
}

/// Run every case through `analyzer` at `moment`; a `> ` case answers the
/// question left by its speaker's sentence before.
pub fn run(
    analyzer: &VerbalAnalyzer,
    db: &HumanDb,
    cases: &[Case],
    moment: &Moment,
) -> Vec<Outcome> {
    let mut pending: HashMap<String, Pending> = HashMap::new();
    let mut out = Vec::new();
    for case in cases {
        let waiting = if case.continues { pending.get(&case.device) } else { None };
        let mut ids = SequentialIds::starting_at(1);
        let got = match analyzer.analyze_in(
            db,
            &case.device,
            case.sentence.as_bytes(),
            moment,
            waiting,
            &mut ids,
        ) {
            Ok(a) => {
                match &a.pending {
                    Some(p) => pending.insert(case.device.clone(), p.clone()),
                    None => pending.remove(&case.device),
                };
                items(&a, moment.planner_s)
            }
            Err(e) => vec![Item {
                function: format!("error: {e}"),
                node: None,
                class: None,
                minutes: None,
            }],
        };
        out.push(score(case.clone(), got));
    }
    out
}

/// Accuracy of each measure: (right, counted).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Summary {
    pub sentences: usize,
    pub function: (usize, usize),
    pub destination: (usize, usize),
    pub class: (usize, usize),
    pub time: (usize, usize),
}

pub fn summarise(outcomes: &[Outcome]) -> Summary {
    let mut s = Summary { sentences: outcomes.len(), ..Default::default() };
    let add = |acc: &mut (usize, usize), ok: Option<bool>| {
        if let Some(ok) = ok {
            acc.0 += usize::from(ok);
            acc.1 += 1;
        }
    };
    for o in outcomes {
        add(&mut s.function, Some(o.function_ok));
        add(&mut s.destination, o.destination_ok);
        add(&mut s.class, o.class_ok);
        add(&mut s.time, o.time_ok);
    }
    s
}

/// A fraction of (right, counted); 1 for nothing counted.
pub fn ratio((right, n): (usize, usize)) -> f64 {
    if n == 0 {
        1.0
    } else {
        right as f64 / n as f64
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_items_read_back() {
        let set = parse_set("# c\n10.0.0.11 | go there | ask\n10.0.0.11 | > the kitchen | go_to@7/neutral\n10.0.0.11 | hi | -\n10.0.0.11 | x | remind@0/neutral/+600;tell_time\n").unwrap();
        assert_eq!(set.len(), 4);
        assert!(set[1].continues && set[1].sentence == "the kitchen");
        assert!(set[2].expected.is_empty());
        assert_eq!(set[3].expected[0].minutes, Some(600));
        assert_eq!(set[3].expected[0].to_string(), "remind@0/neutral/+600");
        assert!(parse_set("a | b").is_err());
        assert!(parse_set("a | b | go@x/neutral").is_err());
    }
}
