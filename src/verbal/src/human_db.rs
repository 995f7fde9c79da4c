//! The Human database of Section 3.4: one YAML file (`people: [...]`),
//! loaded at start, updated live, saved atomically with mode 0600.
//! Lookups by device address (who is speaking) and by name (who is meant).

use crate::atomic_write::write_private;
use crate::error::{Result, VerbalError};
use crate::human::Human;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::Path;

/// Largest database file read; a household is a few dozen people at most,
/// so anything bigger is a wrong file, not a database.
pub const MAX_DB_BYTES: u64 = 4 * 1024 * 1024;

#[derive(Debug, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
struct DbFile {
    #[serde(default)]
    people: Vec<Human>,
}

/// What `register` did.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Registered {
    Added,
    Updated,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct HumanDb {
    people: Vec<Human>,
    by_device: HashMap<String, usize>,
    by_name: HashMap<String, usize>,
}

/// Device addresses and names compare without case and outer whitespace.
fn key(s: &str) -> String {
    s.trim().to_lowercase()
}

impl HumanDb {
    pub fn new() -> HumanDb {
        HumanDb::default()
    }

    /// Read and validate a database file. A missing file is an error: pass
    /// `HumanDb::new()` explicitly to start empty.
    pub fn load(path: &Path) -> Result<HumanDb> {
        let meta = std::fs::metadata(path).map_err(|e| VerbalError::io(path, e))?;
        if meta.len() > MAX_DB_BYTES {
            return Err(VerbalError::io(
                path,
                format!("{} bytes is larger than the {MAX_DB_BYTES}-byte limit", meta.len()),
            ));
        }
        let bytes = std::fs::read(path).map_err(|e| VerbalError::io(path, e))?;
        let origin = path.display().to_string();
        let text = std::str::from_utf8(&bytes).map_err(|e| VerbalError::Parse {
            origin: origin.clone(),
            problem: format!("not UTF-8 text: {e}"),
        })?;
        HumanDb::from_yaml_str(text, &origin)
    }

    /// Parse and validate YAML; `origin` names the source in errors.
    pub fn from_yaml_str(text: &str, origin: &str) -> Result<HumanDb> {
        let file: DbFile = if text.trim().is_empty() {
            DbFile::default()
        } else {
            serde_yaml_ng::from_str(text).map_err(|e| VerbalError::Parse {
                origin: origin.to_string(),
                problem: e.to_string(),
            })?
        };
        let mut db = HumanDb::new();
        for (i, person) in file.people.into_iter().enumerate() {
            db.insert(person, origin, &format!("people[{i}]"), true)?;
        }
        Ok(db)
    }

    pub fn to_yaml_string(&self) -> String {
        let file = DbFile { people: self.people.clone() };
        let body = serde_yaml_ng::to_string(&file).expect("plain data always serialises");
        format!("# Human database (Table 3-1 of the thesis). Personal data: keep this file mode 0600.\n{body}")
    }

    /// Write the whole database atomically, mode 0600.
    pub fn save(&self, path: &Path) -> Result<()> {
        write_private(path, self.to_yaml_string().as_bytes())
    }

    pub fn people(&self) -> &[Human] {
        &self.people
    }

    pub fn len(&self) -> usize {
        self.people.len()
    }

    pub fn is_empty(&self) -> bool {
        self.people.is_empty()
    }

    /// The person who owns a device; an unknown device is an error value
    /// that says so (the request must be rejected, not executed).
    pub fn by_device(&self, address: &str) -> Result<&Human> {
        self.device_index(address).map(|i| &self.people[i])
    }

    /// Like `by_device`, as a position in `people()`.
    pub fn device_index(&self, address: &str) -> Result<usize> {
        self.by_device
            .get(&key(address))
            .copied()
            .ok_or_else(|| VerbalError::UnknownDevice { address: address.to_string() })
    }

    pub fn by_name(&self, name: &str) -> Option<&Human> {
        self.by_name.get(&key(name)).map(|&i| &self.people[i])
    }

    /// Add a person, or replace the record of the person with this name.
    /// Rejected: an invalid record, or a device address that another
    /// person already owns.
    pub fn register(&mut self, person: Human) -> Result<Registered> {
        let field = format!("person {:?}", person.name);
        self.insert(person, "register", &field, false)
    }

    /// `register`, then save to `path`; the database in memory changes only
    /// when the file was written, so the two never disagree (what a
    /// register service should call).
    pub fn register_and_save(&mut self, person: Human, path: &Path) -> Result<Registered> {
        let mut next = self.clone();
        let done = next.register(person)?;
        next.save(path)?;
        *self = next;
        Ok(done)
    }

    /// Record where a person was last seen (visual perception), or forget it.
    pub fn set_location(&mut self, name: &str, location: Option<i64>) -> Result<()> {
        self.update(name, |h| h.location = location)
    }

    /// Record what a person is doing now, or forget it.
    pub fn set_activity(&mut self, name: &str, activity: Option<String>) -> Result<()> {
        self.update(name, |h| h.activity = activity)
    }

    fn update(&mut self, name: &str, change: impl FnOnce(&mut Human)) -> Result<()> {
        let i = *self.by_name.get(&key(name)).ok_or_else(|| {
            VerbalError::invalid("update", "name", format!("no person named {name:?}"))
        })?;
        let mut h = self.people[i].clone();
        change(&mut h);
        self.insert(h, "update", &format!("person {name:?}"), false).map(|_| ())
    }

    /// Validate and store; `strict` (loading a file) also refuses a repeated
    /// name, where `register` treats it as an update.
    fn insert(
        &mut self,
        person: Human,
        origin: &str,
        field: &str,
        strict: bool,
    ) -> Result<Registered> {
        person.validate(origin, field)?;
        let existing = self.by_name.get(&key(&person.name)).copied();
        if strict {
            if let Some(j) = existing {
                return Err(VerbalError::invalid(
                    origin,
                    format!("{field}.name"),
                    format!("{:?} is already used by people[{j}]", person.name),
                ));
            }
        }
        if let Some(&owner) = self.by_device.get(&key(&person.device_address)) {
            if Some(owner) != existing {
                return Err(VerbalError::invalid(
                    origin,
                    format!("{field}.device_address"),
                    format!(
                        "{:?} already belongs to {}",
                        person.device_address, self.people[owner].name
                    ),
                ));
            }
        }
        match existing {
            Some(i) => {
                self.by_device.remove(&key(&self.people[i].device_address));
                self.by_device.insert(key(&person.device_address), i);
                self.people[i] = person;
                Ok(Registered::Updated)
            }
            None => {
                let i = self.people.len();
                self.by_device.insert(key(&person.device_address), i);
                self.by_name.insert(key(&person.name), i);
                self.people.push(person);
                Ok(Registered::Added)
            }
        }
    }
}
