//! The Human database as its one owner (the verbal perception node) keeps it: the file is
//! opened at start (a corrupt one moved aside, never deleted; a seed file copied when
//! there is none yet), every change is saved before it is answered, and people are checked
//! against the household graph. No ROS: what a person watching should know comes out as
//! [`Note`]s for the caller to log.

use crate::error::{Result, VerbalError};
use crate::human::Human;
use crate::human_db::{HumanDb, Registered};
use considerate_planning::Graph;
use std::path::{Path, PathBuf};

/// A line for the node's log, by severity.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Note {
    Info(String),
    Warn(String),
    Error(String),
}

pub struct PeopleStore {
    db: HumanDb,
    path: PathBuf,
    /// Why the database is empty although a file was given (a corrupt file at start).
    problem: Option<String>,
    /// Set when the file could be neither read nor moved aside: saving would overwrite
    /// it, so changes are refused until it is fixed.
    unusable: Option<String>,
    /// Locations and rooms must be its nodes, when given.
    graph: Option<Graph>,
    notes: Vec<Note>,
}

impl PeopleStore {
    /// Open the database at `path`. An existing file that cannot be loaded is moved to
    /// `NAME.corrupt-UNIX_S` and the store starts empty, which rejects every sender until
    /// people are registered or the file is fixed. With no file yet, `initial` (a seed
    /// file) is loaded and saved as `path`. Never fails: what went wrong is in the notes.
    pub fn open(path: &Path, initial: Option<&Path>, graph: Option<Graph>, unix_s: u64) -> Self {
        let mut store = PeopleStore {
            db: HumanDb::new(),
            path: path.to_path_buf(),
            problem: None,
            unusable: None,
            graph,
            notes: Vec::new(),
        };
        if path.exists() {
            store.load_existing(unix_s);
        } else if let Some(seed) = initial {
            store.load_seed(seed);
        } else {
            store.notes.push(Note::Info(format!(
                "no Human database at {} yet: starting empty (register people with /considerate/register_human)",
                path.display()
            )));
        }
        let origin = path.display().to_string();
        let off_graph: Vec<Note> = (store.db.people().iter())
            .filter_map(|h| store.check_nodes(&origin, h).err())
            .map(|e| {
                Note::Warn(format!("{e}; requests about them will be rejected by the planner"))
            })
            .collect();
        store.notes.extend(off_graph);
        store
    }

    fn load_existing(&mut self, unix_s: u64) {
        let path = &self.path;
        let e = match HumanDb::load(path) {
            Ok(db) => {
                self.notes.push(Note::Info(format!("{} people in {}", db.len(), path.display())));
                self.db = db;
                return;
            }
            Err(e) => e,
        };
        let aside = PathBuf::from(format!("{}.corrupt-{unix_s}", path.display()));
        match std::fs::rename(path, &aside) {
            Ok(()) => {
                self.notes.push(Note::Error(format!(
                    "cannot load the Human database: {e}; moved it to {} and started with an empty database (every sender is rejected until people are registered or the file is fixed and moved back)",
                    aside.display()
                )));
                self.problem = Some(format!("{e}; the file was moved to {}", aside.display()));
            }
            Err(err) => {
                let why = format!("{e}; it could not be moved aside either ({err})");
                self.notes.push(Note::Error(format!(
                    "cannot load the Human database: {why}; started with an empty database and /considerate/register_human refuses until the file is fixed"
                )));
                self.problem = Some(why.clone());
                self.unusable = Some(why);
            }
        }
    }

    fn load_seed(&mut self, seed: &Path) {
        match HumanDb::load(seed) {
            Ok(db) => {
                // Kept in memory even when it cannot be saved: the node still answers.
                match ensure_folder(&self.path).and_then(|()| db.save(&self.path)) {
                    Ok(()) => self.notes.push(Note::Info(format!(
                        "{} people from {}, saved as {}",
                        db.len(),
                        seed.display(),
                        self.path.display()
                    ))),
                    Err(e) => self
                        .notes
                        .push(Note::Error(format!("cannot create the Human database: {e}"))),
                }
                self.db = db;
            }
            Err(e) => {
                self.notes.push(Note::Error(format!(
                    "cannot load the initial Human database: {e}; started with an empty database"
                )));
                self.problem = Some(e.to_string());
            }
        }
    }

    pub fn db(&self) -> &HumanDb {
        &self.db
    }

    pub fn len(&self) -> usize {
        self.db.len()
    }

    pub fn is_empty(&self) -> bool {
        self.db.is_empty()
    }

    /// Why the database is empty although a file was given, if it is.
    pub fn problem(&self) -> Option<&str> {
        self.problem.as_deref()
    }

    /// What to log since the last call.
    pub fn take_notes(&mut self) -> Vec<Note> {
        std::mem::take(&mut self.notes)
    }

    /// Add a person or replace the record of the person with this name, saved to the file
    /// before this returns; on error nothing changes, in memory or on disk.
    pub fn register(&mut self, person: Human) -> Result<Registered> {
        self.check_usable()?;
        self.check_nodes("register", &person)?;
        ensure_folder(&self.path)?;
        let name = person.name.clone();
        match self.db.register_and_save(person, &self.path) {
            Ok(done) => {
                self.problem = None;
                self.notes.push(Note::Info(format!(
                    "{} {name:?} ({} people), saved to {}",
                    if done == Registered::Added { "registered" } else { "updated" },
                    self.db.len(),
                    self.path.display()
                )));
                Ok(done)
            }
            Err(e) => {
                self.notes.push(Note::Warn(format!("register refused: {e}")));
                Err(e)
            }
        }
    }

    /// Change the record of the person called `name` with `change` (which keeps the name),
    /// then save it; an unchanged record is not written again. On error nothing changes.
    pub fn update<E: From<VerbalError>>(
        &mut self,
        name: &str,
        change: impl FnOnce(&mut Human) -> std::result::Result<(), E>,
    ) -> std::result::Result<(), E> {
        self.check_usable()?;
        let before = self
            .db
            .by_name(name)
            .cloned()
            .ok_or_else(|| VerbalError::UnknownPerson { name: name.to_string() })?;
        let mut after = before.clone();
        change(&mut after)?;
        self.check_nodes("update", &after)?;
        ensure_folder(&self.path)?;
        if after != before {
            self.db.register_and_save(after, &self.path)?;
        }
        Ok(())
    }

    fn check_usable(&self) -> Result<()> {
        match &self.unusable {
            Some(why) => Err(VerbalError::DatabaseUnusable { why: why.clone() }),
            None => Ok(()),
        }
    }

    /// The person's location and room are nodes of the graph (when there is one).
    fn check_nodes(&self, origin: &str, h: &Human) -> Result<()> {
        let Some(graph) = &self.graph else { return Ok(()) };
        for (field, node) in [("location", h.location), ("room", h.room)] {
            if let Some(n) = node.filter(|&n| graph.index(n).is_none()) {
                return Err(VerbalError::NotANode {
                    origin: origin.to_string(),
                    person: h.name.clone(),
                    field,
                    node: n,
                });
            }
        }
        Ok(())
    }
}

/// Create the database's folder (mode 0700: it holds personal data) if it is missing.
fn ensure_folder(path: &Path) -> Result<()> {
    match path.parent().filter(|d| !d.as_os_str().is_empty()) {
        Some(dir) => considerate_planning::persist::create_private_dir(dir)
            .map_err(|e| VerbalError::io(dir, format!("cannot create the folder: {e}"))),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use considerate_planning::graph::{EdgeSpec, NodeSpec};
    use considerate_planning::GraphSpec;
    use std::os::unix::fs::PermissionsExt;

    const ALEX: &str = "people:\n  - name: Alex\n    device_address: 10.0.0.11\n    location: 1\n";

    fn graph() -> Graph {
        let nodes =
            (0..=2).map(|id| NodeSpec { id, name: format!("n{id}"), x: None, y: None }).collect();
        let edges = (0..2).map(|id| EdgeSpec { from: id, to: id + 1, length: Some(1.0) }).collect();
        Graph::from_spec(&GraphSpec { nodes, edges }, "graph").unwrap()
    }

    fn fay(location: Option<i64>) -> Human {
        Human { location, ..Human::new("Fay", "10.0.0.16") }
    }

    #[test]
    fn an_existing_file_is_loaded_and_checked_against_the_graph() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("people.yaml");
        std::fs::write(&path, ALEX.replace("location: 1", "location: 7")).unwrap();
        let mut s = PeopleStore::open(&path, None, Some(graph()), 5);
        assert_eq!(s.len(), 1);
        let notes = s.take_notes();
        assert_eq!(notes[0], Note::Info(format!("1 people in {}", path.display())));
        let Note::Warn(w) = &notes[1] else { panic!("{notes:?}") };
        assert!(w.ends_with("person \"Alex\": location: 7 is not a node of the graph; requests about them will be rejected by the planner"), "{w}");
        assert!(s.take_notes().is_empty());
    }

    #[test]
    fn a_corrupt_file_is_moved_aside_and_registering_starts_afresh() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("people.yaml");
        let bad = "people:\n  - name: Alex\n    device_address: 10.0.0.11\n    age: 300\n";
        std::fs::write(&path, bad).unwrap();
        let mut s = PeopleStore::open(&path, None, None, 1234);
        let aside = dir.path().join("people.yaml.corrupt-1234");
        assert_eq!(std::fs::read_to_string(&aside).unwrap(), bad);
        assert!(!path.exists() && s.is_empty());
        assert!(s.problem().unwrap().contains("people[0].age"), "{:?}", s.problem());
        assert!(
            matches!(&s.take_notes()[..], [Note::Error(e)] if e.starts_with("cannot load the Human database"))
        );
        assert_eq!(s.register(fay(None)), Ok(Registered::Added));
        assert_eq!(s.problem(), None);
        assert_eq!(std::fs::metadata(&path).unwrap().permissions().mode() & 0o777, 0o600);
    }

    #[test]
    fn a_seed_is_copied_into_a_private_folder() {
        let dir = tempfile::tempdir().unwrap();
        let seed = dir.path().join("seed.yaml");
        std::fs::write(&seed, ALEX).unwrap();
        let path = dir.path().join("state/people.yaml");
        let mut s = PeopleStore::open(&path, Some(&seed), None, 0);
        assert_eq!(HumanDb::load(&path).unwrap().len(), 1);
        assert_eq!(std::fs::read_to_string(&seed).unwrap(), ALEX, "the seed is not written");
        let mode = |p: &Path| std::fs::metadata(p).unwrap().permissions().mode() & 0o777;
        assert_eq!((mode(&path), mode(path.parent().unwrap())), (0o600, 0o700));
        assert!(matches!(&s.take_notes()[..], [Note::Info(i)] if i.starts_with("1 people from")));
        // no file and no seed: empty, and said so
        let mut none = PeopleStore::open(&dir.path().join("none.yaml"), None, None, 0);
        assert!(none.is_empty() && none.problem().is_none());
        assert!(
            matches!(&none.take_notes()[..], [Note::Info(i)] if i.starts_with("no Human database"))
        );
    }

    #[test]
    fn register_checks_nodes_and_saves_before_answering() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("people.yaml");
        let mut s = PeopleStore::open(&path, None, Some(graph()), 0);
        s.take_notes();
        let e = s.register(fay(Some(42))).unwrap_err();
        assert_eq!(
            e.to_string(),
            "register: person \"Fay\": location: 42 is not a node of the graph"
        );
        assert!(!path.exists() && s.take_notes().is_empty());
        assert_eq!(s.register(fay(Some(2))), Ok(Registered::Added));
        assert_eq!(s.register(fay(Some(1))), Ok(Registered::Updated));
        assert_eq!(HumanDb::load(&path).unwrap().by_name("fay").unwrap().location, Some(1));
        let notes = s.take_notes();
        assert!(matches!(&notes[1], Note::Info(i) if i.starts_with("updated \"Fay\" (1 people)")));
        let taken = Human::new("Gus", "10.0.0.16");
        assert!(s.register(taken).unwrap_err().to_string().contains("already belongs to Fay"));
        assert!(
            matches!(&s.take_notes()[..], [Note::Warn(w)] if w.starts_with("register refused"))
        );
    }

    #[test]
    fn update_changes_a_known_person_or_nothing() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("people.yaml");
        std::fs::write(&path, ALEX).unwrap();
        let mut s = PeopleStore::open(&path, None, Some(graph()), 0);
        let set = |l: i64| {
            move |h: &mut Human| -> Result<()> {
                h.location = Some(l);
                Ok(())
            }
        };
        assert_eq!(
            s.update("Bob", set(2)).unwrap_err().to_string(),
            "no person named \"Bob\" in the Human database"
        );
        assert_eq!(
            s.update("alex", set(9)).unwrap_err().to_string(),
            "update: person \"Alex\": location: 9 is not a node of the graph"
        );
        let refused = s.update("Alex", |_| Err(VerbalError::invalid("x", "y", "no")));
        assert!(refused.is_err());
        assert_eq!(s.db().by_name("Alex").unwrap().location, Some(1));
        s.update("Alex", set(2)).unwrap();
        assert_eq!(HumanDb::load(&path).unwrap().by_name("Alex").unwrap().location, Some(2));
    }

    #[test]
    fn an_unusable_file_refuses_every_change() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("people.yaml");
        std::fs::write(&path, "people: [").unwrap();
        let mut s = PeopleStore::open(&path, None, None, 0);
        s.unusable = Some("it could not be moved aside".into());
        let e = s.register(fay(None)).unwrap_err();
        assert_eq!(
            e.to_string(),
            "the Human database file cannot be used: it could not be moved aside"
        );
        assert!(s.update("Fay", |_| Ok::<(), VerbalError>(())).is_err());
    }
}
