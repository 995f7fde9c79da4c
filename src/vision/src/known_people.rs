//! The perception node's copy of the Human database, which another node owns: the known
//! people's shirt colours (whom it can recognise) and schedules, fetched again every
//! REFRESH_S; and what it last told the database about each person, so it tells only
//! changes, at most every MIN_UPDATE_INTERVAL_S per person. A database that cannot be read
//! is said once until it can. The bookkeeping only; the node makes the calls. Time is
//! explicit seconds on a monotonic clock.

use std::collections::HashMap;

use crate::identify::{colors_from_flat, KnownShirt};

/// Seconds between two fetches of the people.
pub const REFRESH_S: f64 = 5.0;
/// Seconds between two reports about one person.
pub const MIN_UPDATE_INTERVAL_S: f64 = 2.0;

#[derive(Debug, Clone, Default)]
pub struct KnownPeople {
    shirts: Vec<KnownShirt>,
    schedules: HashMap<String, Vec<String>>,
    last_fetch: Option<f64>,
    said_unavailable: bool,
    /// What was last told about each person: (graph node, activity, when).
    told: HashMap<String, (Option<i64>, String, f64)>,
}

impl KnownPeople {
    /// The people with shirt colours, as recognition needs them.
    pub fn shirts(&self) -> &[KnownShirt] {
        &self.shirts
    }

    pub fn schedule(&self, name: &str) -> Option<&[String]> {
        self.schedules.get(name).map(Vec::as_slice)
    }

    /// Whether to fetch the people at `now` (the last try REFRESH_S ago or never); a fetch
    /// that is due counts as tried.
    pub fn fetch_due(&mut self, now: f64) -> bool {
        if self.last_fetch.is_some_and(|t| now - t < REFRESH_S) {
            return false;
        }
        self.last_fetch = Some(now);
        true
    }

    /// The database's people: (name, shirt colours as flat RGB triples, schedule entries).
    /// Someone without valid shirt colours cannot be recognised but keeps their schedule.
    pub fn fetched<'a>(
        &mut self,
        people: impl IntoIterator<Item = (&'a str, &'a [u8], &'a [String])>,
    ) {
        self.shirts.clear();
        self.schedules.clear();
        for (name, shirt, schedule) in people {
            if let Some(colors) = colors_from_flat(shirt) {
                self.shirts.push(KnownShirt { name: name.to_string(), colors });
            }
            self.schedules.insert(name.to_string(), schedule.to_vec());
        }
        self.said_unavailable = false;
    }

    /// The database could not be read; true when that is news (to be said).
    pub fn unavailable(&mut self) -> bool {
        !std::mem::replace(&mut self.said_unavailable, true)
    }

    /// Whether to tell the database at `now` that `name` is at `node` doing `activity`:
    /// never told, or something changed and the last report is MIN_UPDATE_INTERVAL_S old.
    pub fn report_due(&self, name: &str, node: Option<i64>, activity: &str, now: f64) -> bool {
        self.told.get(name).is_none_or(|(n, a, t)| {
            (*n != node || a != activity) && now - t > MIN_UPDATE_INTERVAL_S
        })
    }

    /// The database took the report.
    pub fn reported(&mut self, name: &str, node: Option<i64>, activity: &str, now: f64) {
        self.told.insert(name.to_string(), (node, activity.to_string(), now));
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fetches_every_five_seconds_and_keeps_who_can_be_recognised() {
        let mut k = KnownPeople::default();
        assert!(k.fetch_due(0.0));
        assert!(!k.fetch_due(4.9));
        assert!(k.fetch_due(5.0));
        let nap = vec!["14:00 nap".to_string()];
        let shirt: Vec<u8> = (0..9).collect();
        k.fetched([("Frida", shirt.as_slice(), nap.as_slice()), ("Bob", &[1, 2][..], &[][..])]);
        assert_eq!(k.shirts().len(), 1);
        assert_eq!(k.shirts()[0].name, "Frida");
        assert_eq!(k.schedule("Frida"), Some(nap.as_slice()));
        assert_eq!(k.schedule("Bob"), Some(&[][..]));
        assert_eq!(k.schedule("Eve"), None);
    }

    #[test]
    fn unavailable_is_said_once_until_a_fetch_works() {
        let mut k = KnownPeople::default();
        assert!(k.unavailable());
        assert!(!k.unavailable());
        k.fetched([]);
        assert!(k.unavailable());
    }

    #[test]
    fn reports_only_changes_at_most_every_two_seconds() {
        let mut k = KnownPeople::default();
        assert!(k.report_due("Frida", Some(4), "standing", 0.0));
        k.reported("Frida", Some(4), "standing", 0.0);
        assert!(!k.report_due("Frida", Some(4), "standing", 100.0), "nothing changed");
        assert!(!k.report_due("Frida", Some(8), "standing", 1.5), "too soon");
        assert!(k.report_due("Frida", Some(8), "standing", 2.5));
        assert!(k.report_due("Frida", None, "standing", 2.5));
        assert!(k.report_due("Frida", Some(4), "sitting", 2.5));
        assert!(k.report_due("Bob", None, "eat", 0.1));
    }
}
