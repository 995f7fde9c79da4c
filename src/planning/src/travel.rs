//! Travel times learned from driving (issue 14). The planner's travel matrix comes from one
//! time per graph edge plus one overhead per trip:
//!
//! - **edge time**: the median of the edge's recent measured traversals, with the prior
//!   `length / speed` counted as one more sample, so one measurement moves the estimate half
//!   way, many measurements outvote the prior, and an outlier (a recovery behaviour, a person
//!   in the way) moves the median by one rank, not by its size;
//! - **trip overhead**: what a trip costs beyond its edges, the sum of two medians (prior 0):
//!   the *stop* (from coming within the arrival radius of the destination to the goal reached:
//!   slowing down, turning to face it), measured directly, and the *start* (from a standstill:
//!   turning towards the first edge, accelerating), the first leg's time beyond its edge's
//!   estimate, taken only on edges that were also measured while passing through.
//!
//! A leg is the driving from one graph node to the next, ending where the robot comes within
//! the arrival radius of the next node (where it hands over to the following goal when it
//! passes through); partial edges count by the fraction driven. A leg from a standstill has the
//! start estimate taken off before its edge sample is kept, so the two estimates do not both
//! absorb the same seconds. A blocked edge (a closed door) is the executive's block logic,
//! never a slow edge: failed legs are not measured.
//!
//! The model is plain data with a YAML form (`TravelFile`), kept beside the task buffer by the
//! task planner node and read by `considerate plan --travel-times` and the scenario player.

use crate::error::{PlanError, Result};
use crate::graph::{Graph, GraphSpec};
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, VecDeque};

/// Samples kept per estimate: a robot whose home changed (furniture moved) forgets.
pub const KEPT_SAMPLES: usize = 31;
/// Legs shorter than this fraction of their edge are not measured: too little driving to scale
/// to the whole edge.
pub const MIN_FRACTION: f64 = 0.3;

/// Recent samples of one quantity and how many were ever taken.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Samples {
    #[serde(default)]
    pub recent: VecDeque<f64>,
    #[serde(default)]
    pub count: u64,
}

impl Samples {
    fn push(&mut self, v: f64) {
        if self.recent.len() == KEPT_SAMPLES {
            self.recent.pop_front();
        }
        self.recent.push_back(v);
        self.count += 1;
    }

    /// The median of the recent samples and the prior.
    fn median_with(&self, prior: f64) -> f64 {
        let mut v: Vec<f64> = self.recent.iter().copied().chain([prior]).collect();
        v.sort_by(f64::total_cmp);
        let m = v.len() / 2;
        if v.len() % 2 == 1 {
            v[m]
        } else {
            0.5 * (v[m - 1] + v[m])
        }
    }
}

/// One edge's measurements, by node ids (`from` < `to`: edges are undirected).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EdgeRecord {
    pub from: i64,
    pub to: i64,
    /// Seconds for the whole edge while passing through.
    #[serde(flatten)]
    pub seconds: Samples,
    /// How many of the samples were taken while passing through (not from a standstill).
    #[serde(default)]
    pub passing: u64,
}

/// The file form: the prior's speed, the overhead, the edges.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TravelFile {
    /// The prior's driving speed (m/s): an edge never driven takes length / speed.
    pub speed: f64,
    #[serde(default)]
    pub start: Samples,
    #[serde(default)]
    pub stop: Samples,
    #[serde(default)]
    pub edges: Vec<EdgeRecord>,
}

/// One edge's estimate, for the status topic and the markers.
#[derive(Debug, Clone, PartialEq)]
pub struct EdgeEstimate {
    pub from: i64,
    pub to: i64,
    pub length: f64,
    pub seconds: f64,
    pub samples: u64,
}

/// A model's estimates as a planner reports them (its status): what a prediction needs.
#[derive(Debug, Clone, PartialEq)]
pub struct TravelEstimates {
    /// The prior speed: edges not listed take length / speed.
    pub speed: f64,
    pub trip_overhead: f64,
    pub edges: Vec<EdgeEstimate>,
}

impl TravelEstimates {
    /// Traversals measured over all edges (0: nothing learned, the estimates are the prior).
    pub fn measured(&self) -> u64 {
        self.edges.iter().map(|e| e.samples).sum()
    }

    /// `graph` with each listed edge as long as the speed covers in its time (see
    /// `TravelModel::time_graph`).
    pub fn time_graph(&self, graph: &Graph) -> Graph {
        let times: BTreeMap<(i64, i64), f64> =
            self.edges.iter().map(|e| (key(e.from, e.to), e.seconds)).collect();
        let mut spec: GraphSpec = graph.to_spec();
        for e in &mut spec.edges {
            if let Some(t) = times.get(&key(e.from, e.to)).filter(|t| t.is_finite() && **t >= 0.0) {
                e.length = Some(t * self.speed);
            }
        }
        // Same nodes, lengths finite and >= 0: cannot fail; fall back to the graph if it did.
        Graph::from_spec(&spec, "").unwrap_or_else(|_| graph.clone())
    }
}

/// The learned model.
#[derive(Debug, Clone, PartialEq)]
pub struct TravelModel {
    speed: f64,
    start: Samples,
    stop: Samples,
    edges: BTreeMap<(i64, i64), EdgeSamples>,
}

#[derive(Debug, Clone, Default, PartialEq)]
struct EdgeSamples {
    seconds: Samples,
    passing: u64,
}

fn key(a: i64, b: i64) -> (i64, i64) {
    (a.min(b), a.max(b))
}

fn check_speed(speed: f64, field: &str) -> Result<()> {
    if speed.is_finite() && speed > 0.0 {
        Ok(())
    } else {
        Err(PlanError::invalid(field, format!("{speed} must be a finite number > 0")))
    }
}

impl TravelModel {
    /// Nothing measured yet: every edge at `speed`, no overhead.
    pub fn prior(speed: f64) -> Result<TravelModel> {
        check_speed(speed, "speed")?;
        Ok(TravelModel {
            speed,
            start: Samples::default(),
            stop: Samples::default(),
            edges: BTreeMap::new(),
        })
    }

    pub fn from_file(f: &TravelFile) -> Result<TravelModel> {
        check_speed(f.speed, "speed")?;
        let finite = |s: &Samples, field: &str| -> Result<()> {
            match s.recent.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                Some(v) => Err(PlanError::invalid(field, format!("{v} is not a time >= 0"))),
                None => Ok(()),
            }
        };
        finite(&f.start, "start.recent")?;
        finite(&f.stop, "stop.recent")?;
        let mut edges = BTreeMap::new();
        for (i, e) in f.edges.iter().enumerate() {
            finite(&e.seconds, &format!("edges[{i}].recent"))?;
            if e.from == e.to {
                return Err(PlanError::invalid(
                    format!("edges[{i}].to"),
                    format!("edge joins node {} to itself", e.from),
                ));
            }
            let samples = EdgeSamples { seconds: e.seconds.clone(), passing: e.passing };
            if edges.insert(key(e.from, e.to), samples).is_some() {
                return Err(PlanError::invalid(
                    format!("edges[{i}]"),
                    format!("edge {}-{} listed twice", e.from, e.to),
                ));
            }
        }
        Ok(TravelModel { speed: f.speed, start: f.start.clone(), stop: f.stop.clone(), edges })
    }

    pub fn from_yaml_str(text: &str) -> Result<TravelModel> {
        let f: TravelFile =
            serde_yaml_ng::from_str(text).map_err(|e| PlanError::Parse(e.to_string()))?;
        TravelModel::from_file(&f)
    }

    pub fn to_file(&self) -> TravelFile {
        TravelFile {
            speed: self.speed,
            start: self.start.clone(),
            stop: self.stop.clone(),
            edges: self
                .edges
                .iter()
                .map(|(&(from, to), s)| EdgeRecord {
                    from,
                    to,
                    seconds: s.seconds.clone(),
                    passing: s.passing,
                })
                .collect(),
        }
    }

    pub fn to_yaml(&self) -> String {
        serde_yaml_ng::to_string(&self.to_file()).unwrap_or_default()
    }

    pub fn speed(&self) -> f64 {
        self.speed
    }

    /// The same measurements with another prior speed (for edges never driven).
    pub fn with_speed(mut self, speed: f64) -> Result<TravelModel> {
        check_speed(speed, "speed")?;
        self.speed = speed;
        Ok(self)
    }

    /// Seconds to drive the edge a–b (node ids) of `length` metres while passing through.
    pub fn edge_seconds(&self, a: i64, b: i64, length: f64) -> f64 {
        let prior = length / self.speed;
        self.edges.get(&key(a, b)).map_or(prior, |s| s.seconds.median_with(prior))
    }

    /// Seconds a trip costs beyond its edges: starting from a standstill and stopping.
    pub fn trip_overhead(&self) -> f64 {
        self.start_seconds() + self.stop_seconds()
    }

    pub fn start_seconds(&self) -> f64 {
        self.start.median_with(0.0).max(0.0)
    }

    pub fn stop_seconds(&self) -> f64 {
        self.stop.median_with(0.0).max(0.0)
    }

    /// How many traversals were ever measured, over all edges.
    pub fn measured(&self) -> u64 {
        self.edges.values().map(|s| s.seconds.count).sum()
    }

    /// A measured leg over the edge a–b (node ids, `length` metres): `fraction` of it driven in
    /// `seconds`, from a standstill or passing through. Returns whether it was kept.
    pub fn observe_leg(
        &mut self,
        a: i64,
        b: i64,
        length: f64,
        fraction: f64,
        seconds: f64,
        from_rest: bool,
    ) -> bool {
        if a == b || !(MIN_FRACTION..=1.0 + 1e-9).contains(&fraction) {
            return false;
        }
        if !(seconds.is_finite() && seconds > 0.0 && length.is_finite() && length > 0.0) {
            return false;
        }
        let fraction = fraction.min(1.0);
        let edge = self.edges.entry(key(a, b)).or_default();
        let prior = length / self.speed;
        if from_rest {
            if edge.passing > 0 {
                let expected = edge.seconds.median_with(prior) * fraction;
                self.start.push((seconds - expected).max(0.0));
            }
            let start = self.start.median_with(0.0).max(0.0);
            edge.seconds.push((seconds - start).max(0.2 * seconds) / fraction);
        } else {
            edge.seconds.push(seconds / fraction);
            edge.passing += 1;
        }
        true
    }

    /// A stop at a destination took `seconds` from coming within the arrival radius to the
    /// goal reached.
    pub fn observe_stop(&mut self, seconds: f64) -> bool {
        if !(seconds.is_finite() && seconds >= 0.0) {
            return false;
        }
        self.stop.push(seconds);
        true
    }

    /// Every edge of `graph` with its estimate.
    pub fn estimates(&self, graph: &Graph) -> Vec<EdgeEstimate> {
        graph
            .to_spec()
            .edges
            .iter()
            .filter_map(|e| {
                let length = e.length?;
                Some(EdgeEstimate {
                    from: e.from,
                    to: e.to,
                    length,
                    seconds: self.edge_seconds(e.from, e.to, length),
                    samples: self.edges.get(&key(e.from, e.to)).map_or(0, |s| s.seconds.count),
                })
            })
            .collect()
    }

    /// The estimates for `graph`'s edges.
    pub fn snapshot(&self, graph: &Graph) -> TravelEstimates {
        TravelEstimates {
            speed: self.speed,
            trip_overhead: self.trip_overhead(),
            edges: self.estimates(graph),
        }
    }

    /// `graph` with each edge's length replaced by the metres the prior's speed covers in the
    /// edge's learned time, so `distance / speed` is the learned travel time everywhere the
    /// planners and the simulator already use it.
    pub fn time_graph(&self, graph: &Graph) -> Graph {
        self.snapshot(graph).time_graph(graph)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line() -> Graph {
        Graph::from_yaml_str(
            "nodes: [{id: 1}, {id: 2}, {id: 3}]\nedges: [{from: 1, to: 2, length: 3.0}, {from: 2, to: 3, length: 6.0}]\n",
        )
        .unwrap()
    }

    #[test]
    fn prior_is_length_over_speed() {
        let m = TravelModel::prior(0.3).unwrap();
        assert!((m.edge_seconds(1, 2, 3.0) - 10.0).abs() < 1e-12);
        assert_eq!(m.trip_overhead(), 0.0);
        assert!(TravelModel::prior(0.0).is_err());
        assert!(TravelModel::prior(f64::NAN).is_err());
    }

    #[test]
    fn measurements_outvote_the_prior_and_outliers_move_little() {
        let mut m = TravelModel::prior(0.3).unwrap();
        assert!(m.observe_leg(2, 1, 3.0, 1.0, 20.0, false));
        // median of {10 prior, 20}: half way
        assert!((m.edge_seconds(1, 2, 3.0) - 15.0).abs() < 1e-12);
        for _ in 0..4 {
            m.observe_leg(1, 2, 3.0, 1.0, 20.0, false);
        }
        m.observe_leg(1, 2, 3.0, 1.0, 500.0, false); // a recovery behaviour
        assert!((m.edge_seconds(1, 2, 3.0) - 20.0).abs() < 1e-12);
        assert_eq!(m.measured(), 6);
    }

    #[test]
    fn partial_legs_scale_and_short_or_bad_ones_are_ignored() {
        let mut m = TravelModel::prior(1.0).unwrap();
        assert!(m.observe_leg(1, 2, 3.0, 0.5, 4.0, false));
        assert!(!m.observe_leg(1, 2, 3.0, 0.1, 1.0, false));
        assert!(!m.observe_leg(1, 2, 3.0, 1.0, f64::INFINITY, false));
        assert!(!m.observe_leg(1, 1, 3.0, 1.0, 1.0, false));
        assert!(!m.observe_stop(f64::NAN));
        // samples {3 prior, 8}
        assert!((m.edge_seconds(1, 2, 3.0) - 5.5).abs() < 1e-12);
    }

    #[test]
    fn start_and_stop_are_learned_apart_from_the_edges() {
        let mut m = TravelModel::prior(1.0).unwrap();
        for _ in 0..3 {
            m.observe_leg(1, 2, 3.0, 1.0, 6.0, false);
            m.observe_stop(2.0);
        }
        for _ in 0..3 {
            // from a standstill: 2 s of start beyond the 6 s edge
            m.observe_leg(1, 2, 3.0, 1.0, 8.0, true);
        }
        assert!((m.edge_seconds(1, 2, 3.0) - 6.0).abs() < 1e-12);
        assert!((m.start_seconds() - 2.0).abs() < 1e-12);
        assert!((m.stop_seconds() - 2.0).abs() < 1e-12);
        assert!((m.trip_overhead() - 4.0).abs() < 1e-12);
    }

    #[test]
    fn the_time_graph_gives_learned_times_as_distance_over_speed() {
        let g = line();
        let mut m = TravelModel::prior(0.5).unwrap();
        for _ in 0..3 {
            m.observe_leg(2, 3, 6.0, 1.0, 30.0, false);
        }
        let t = m.time_graph(&g);
        let (a, c) = (g.index(1).unwrap(), g.index(3).unwrap());
        assert!((t.distance(a, c) / 0.5 - (6.0 + 30.0)).abs() < 1e-9);
        let est = m.estimates(&g);
        assert_eq!(est.len(), 2);
        assert_eq!(est[1].samples, 3);
    }

    #[test]
    fn the_file_round_trips_and_bad_files_name_the_field() {
        let mut m = TravelModel::prior(0.3).unwrap();
        m.observe_leg(1, 2, 3.0, 1.0, 12.0, false);
        m.observe_leg(1, 2, 3.0, 1.0, 14.0, true);
        m.observe_stop(2.5);
        let back = TravelModel::from_yaml_str(&m.to_yaml()).unwrap();
        assert_eq!(back, m);
        let e = TravelModel::from_yaml_str("speed: -1\n").unwrap_err().to_string();
        assert!(e.contains("speed"), "{e}");
        let e = TravelModel::from_yaml_str(
            "speed: 1\nedges: [{from: 1, to: 2, recent: [1.0]}, {from: 2, to: 1}]\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("edges[1]") && e.contains("twice"), "{e}");
        let e = TravelModel::from_yaml_str("speed: 1\nedges: [{from: 1, to: 2, recent: [-3]}]\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("edges[0].recent"), "{e}");
        assert!(TravelModel::from_yaml_str("speed: [").is_err());
    }
}
