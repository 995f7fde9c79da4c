//! verbal_perception's parameters (docs/ros.md) and the configuration files they name.

use crate::error::{Error, Result};
use crate::instruction_outbox::outbox_path;
use crate::node::ros_home;
use crate::params::param;
use crate::verbal_io::device_topic;
use considerate_planning::Graph;
use considerate_verbal::{load_home_aliases, Dictionary, HomeAliases, VerbalAnalyzer};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub struct Params {
    /// `~people`: the Human database file this node owns.
    pub people: PathBuf,
    /// `~initial_people`: the seed copied to `people` when there is no database yet.
    pub initial_people: Option<PathBuf>,
    /// `~keywords`: the keyword dictionary (none: the built-in one).
    pub keywords: Option<PathBuf>,
    /// `~graph`: the household graph, to check locations and rooms and to know the
    /// place names (none: unchecked, no places).
    pub graph: Option<PathBuf>,
    /// `~places`: what the home's people call its places (default: the graph's file with
    /// `_graph` replaced by `_places`, when there is one; "": none).
    pub places: Option<PathBuf>,
    /// `~clock_start`: the local date and time at ROS time 0 ("YYYY-MM-DD HH:MM"); empty:
    /// ROS time is wall time, or, when it is plainly not (a simulated clock from 0), the
    /// wall time when the node started plus the ROS time since.
    pub clock_start: String,
    /// `~id_file`: the next instruction id (none: ids from the clock alone).
    pub id_file: Option<PathBuf>,
    /// `~outbox_file` (none: in memory only).
    pub outbox_file: Option<PathBuf>,
    /// `~device_topics` as (topic, device address), sorted by topic.
    pub device_topics: Vec<(String, String)>,
}

impl Params {
    pub fn read() -> Result<Params> {
        let home = ros_home();
        let path = |name: &str, default: String| {
            Some(PathBuf::from(param(name, default))).filter(|p| !p.as_os_str().is_empty())
        };
        let id_file: String = param("~id_file", format!("{home}/considerate/verbal_next_id"));
        Ok(Params {
            people: path("~people", String::new())
                .unwrap_or_else(|| format!("{home}/considerate/people.yaml").into()),
            initial_people: path("~initial_people", String::new()),
            keywords: path("~keywords", String::new()),
            graph: path("~graph", String::new()),
            places: places_path(param("~places", None::<String>), path("~graph", String::new())),
            clock_start: param("~clock_start", String::new()),
            outbox_file: outbox_path(
                param("~outbox_file", None::<String>),
                &id_file,
                &home,
                "verbal",
            ),
            id_file: Some(PathBuf::from(id_file)).filter(|p| !p.as_os_str().is_empty()),
            device_topics: device_topics()?,
        })
    }

    pub fn dictionary(&self) -> Result<Dictionary> {
        match &self.keywords {
            Some(path) => Ok(Dictionary::load(path)?),
            None => Ok(Dictionary::default_dictionary()),
        }
    }

    /// Give the analyser the graph's places and the home's names for them. A broken
    /// places file is logged and left out (the graph's own names still work): the node
    /// keeps running.
    pub fn add_places(&self, analyzer: &mut VerbalAnalyzer, graph: Option<&Graph>) {
        let Some(graph) = graph else { return };
        let nodes: Vec<(i64, String)> =
            graph.nodes().iter().map(|n| (n.id, n.name.clone())).collect();
        let home = match &self.places {
            Some(path) => load_home_aliases(path).unwrap_or_else(|e| {
                rosrust::ros_err!(
                    "verbal_perception: ~places: {e}; using the graph's node names only"
                );
                HomeAliases::new()
            }),
            None => HomeAliases::new(),
        };
        let origin = self.places.as_ref().map_or(String::new(), |p| p.display().to_string());
        if let Err(e) = analyzer.set_places(&nodes, &home, &origin) {
            rosrust::ros_err!("verbal_perception: ~places: {e}; using the graph's node names only");
            let _ = analyzer.set_places(&nodes, &HomeAliases::new(), &origin);
        }
        rosrust::ros_info!(
            "verbal_perception: {} places known ({})",
            analyzer.places().all_spoken().len(),
            self.places.as_ref().map_or("graph names only".into(), |p| p.display().to_string())
        );
    }

    pub fn graph(&self) -> Result<Option<Graph>> {
        self.graph.as_deref().map(load_graph).transpose()
    }
}

/// `~places` as given, else the file beside the graph when it exists.
fn places_path(given: Option<String>, graph: Option<PathBuf>) -> Option<PathBuf> {
    match given {
        Some(p) => Some(PathBuf::from(p)).filter(|p| !p.as_os_str().is_empty()),
        None => {
            let graph = graph?;
            let name = graph.file_name()?.to_str()?.replace("_graph", "_places");
            Some(graph.with_file_name(name)).filter(|p| p.exists() && *p != graph)
        }
    }
}

fn load_graph(path: &Path) -> Result<Graph> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| Error::file(path.display(), format!("cannot read the graph: {e}")))?;
    Graph::from_yaml_str(&text).map_err(|e| Error::file(path.display(), e))
}

fn device_topics() -> Result<Vec<(String, String)>> {
    let names: BTreeMap<String, String> = match rosrust::param("~device_topics") {
        Some(p) if p.exists().unwrap_or(false) => p.get().map_err(|e| {
            let why = format!("must be a dictionary {{topic: device address}}: {e}");
            Error::param("~device_topics", why)
        })?,
        _ => BTreeMap::new(),
    };
    names.into_iter().map(|(name, device)| Ok((device_topic(&name)?, device))).collect()
}
