//! The places of a home that people name in requests: every graph node by its
//! own name ("living_room" is "living room"), the generic names of its kind of
//! room from the dictionary's `place_aliases` ("lounge", "sofa"), and what this
//! home's people call it, from the home's places file:
//!
//! ```yaml
//! places:
//!   caregiver_place: [carol's desk, nurse's corner]
//! ```
//!
//! A name that fits several nodes stays ambiguous: the robot asks which.

use crate::error::{Result, VerbalError};
use crate::text::words;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::Path;

/// One name of one or more places, as stemmed words.
#[derive(Debug, Clone, PartialEq)]
struct PlaceName {
    words: Vec<String>,
    nodes: Vec<i64>,
}

/// The home's place names, ready for matching.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Places {
    names: Vec<PlaceName>,
    /// Indices into `names` by first word (a sentence is matched word by word).
    by_first: BTreeMap<String, Vec<usize>>,
    /// How the robot says each node: "the living room".
    spoken: BTreeMap<i64, String>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct HomeFile {
    places: BTreeMap<String, Vec<String>>,
}

/// A home's own place names: node name -> names people use.
pub type HomeAliases = BTreeMap<String, Vec<String>>;

/// Read a home's places file (`origin` names it in errors).
pub fn parse_home_aliases(text: &str, origin: &str) -> Result<HomeAliases> {
    let file: HomeFile = serde_yaml_ng::from_str(text)
        .map_err(|e| VerbalError::Parse { origin: origin.to_string(), problem: e.to_string() })?;
    Ok(file.places)
}

pub fn load_home_aliases(path: &Path) -> Result<HomeAliases> {
    let text = std::fs::read_to_string(path).map_err(|e| VerbalError::io(path, e))?;
    parse_home_aliases(&text, &path.display().to_string())
}

fn stems(text: &str) -> Vec<String> {
    words(text).into_iter().map(|w| w.stem).collect()
}

/// "living_room" -> "living room".
fn spoken(node_name: &str) -> String {
    node_name.replace(['_', '-'], " ").trim().to_string()
}

impl Places {
    /// `nodes`: (id, name) of every graph node. `groups`: the dictionary's
    /// generic room names; `ignore`: stems never part of a name ("the").
    /// `home`: the home's own names (`origin` names its file in errors).
    pub fn new(
        nodes: &[(i64, String)],
        groups: &[Vec<String>],
        home: &HomeAliases,
        origin: &str,
        ignore: &dyn Fn(&str) -> bool,
    ) -> Result<Places> {
        let clean = |text: &str| -> Vec<String> {
            stems(text).into_iter().filter(|w| !ignore(w)).collect()
        };
        let mut by_words: BTreeMap<Vec<String>, Vec<i64>> = BTreeMap::new();
        let mut add = |ws: Vec<String>, node: i64| {
            if ws.is_empty() {
                return;
            }
            let nodes = by_words.entry(ws).or_default();
            if !nodes.contains(&node) {
                nodes.push(node);
            }
        };
        let mut spoken_names = BTreeMap::new();
        for (id, name) in nodes {
            let own = clean(&spoken(name));
            spoken_names.insert(*id, format!("the {}", spoken(name)));
            for group in groups {
                if group.iter().any(|g| clean(g) == own) {
                    for g in group {
                        add(clean(g), *id);
                    }
                }
            }
            add(own, *id);
        }
        for (node_name, aliases) in home {
            let Some((id, _)) = nodes.iter().find(|(_, n)| n == node_name) else {
                let known: Vec<&str> = nodes.iter().map(|(_, n)| n.as_str()).collect();
                return Err(VerbalError::invalid(
                    origin,
                    format!("places.{node_name}"),
                    format!("no graph node is named {node_name:?} (nodes: {})", known.join(", ")),
                ));
            };
            for (k, alias) in aliases.iter().enumerate() {
                let ws = clean(alias);
                if ws.is_empty() {
                    return Err(VerbalError::invalid(
                        origin,
                        format!("places.{node_name}[{k}]"),
                        format!("{alias:?} has no words"),
                    ));
                }
                // The home's own word for a place overrides a generic one.
                by_words.insert(ws, vec![*id]);
            }
        }
        let names: Vec<PlaceName> =
            by_words.into_iter().map(|(words, nodes)| PlaceName { words, nodes }).collect();
        let mut by_first: BTreeMap<String, Vec<usize>> = BTreeMap::new();
        for (k, p) in names.iter().enumerate() {
            by_first.entry(p.words[0].clone()).or_default().push(k);
        }
        Ok(Places { names, by_first, spoken: spoken_names })
    }

    /// The longest place name that starts at `stems[i]`: its length in words
    /// and the nodes it may mean (several: ambiguous).
    pub fn longest_at(&self, stems: &[&str], i: usize) -> Option<(usize, &[i64])> {
        self.by_first
            .get(*stems.get(i)?)?
            .iter()
            .map(|&k| &self.names[k])
            .filter(|p| {
                i + p.words.len() <= stems.len()
                    && p.words.iter().zip(&stems[i..]).all(|(a, b)| a == b)
            })
            .max_by_key(|p| p.words.len())
            .map(|p| (p.words.len(), p.nodes.as_slice()))
    }

    /// "the kitchen" for a node; its id when the graph did not name it.
    pub fn spoken_name(&self, node: i64) -> String {
        self.spoken.get(&node).cloned().unwrap_or_else(|| format!("node {node}"))
    }

    /// Every node's spoken name, for "I know ...".
    pub fn all_spoken(&self) -> Vec<String> {
        self.spoken.values().cloned().collect()
    }

    pub fn is_empty(&self) -> bool {
        self.spoken.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn places(home: &str) -> Result<Places> {
        let nodes = vec![(4, "living_room".to_string()), (7, "kitchen".into()), (8, "desk".into())];
        let groups = vec![vec!["living room".to_string(), "lounge".into(), "sofa".into()]];
        let home = parse_home_aliases(home, "home.yaml")?;
        Places::new(&nodes, &groups, &home, "home.yaml", &|w| w == "the")
    }

    #[test]
    fn node_names_groups_and_home_names_all_match() {
        let p = places("places: {kitchen: [the cooker corner]}").unwrap();
        let at = |text: &str, i: usize| {
            let s = stems(text);
            let s: Vec<&str> = s.iter().map(String::as_str).collect();
            p.longest_at(&s, i).map(|(n, nodes)| (n, nodes.to_vec()))
        };
        assert_eq!(at("the Lounge", 1), Some((1, vec![4])));
        assert_eq!(at("living room", 0), Some((2, vec![4])));
        assert_eq!(at("cooker corner", 0), Some((2, vec![7])));
        assert_eq!(at("garage", 0), None);
        assert_eq!(p.spoken_name(4), "the living room");
    }

    #[test]
    fn a_home_name_for_an_unknown_node_is_an_error_naming_it() {
        let e = places("places: {garage: [car port]}").unwrap_err().to_string();
        assert!(e.contains("home.yaml") && e.contains("garage") && e.contains("kitchen"), "{e}");
        assert!(places("places: [oops]").is_err());
    }
}
