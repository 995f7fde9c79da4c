//! rosrust reports its own transport failures (a publisher it cannot connect to, a message it
//! cannot decode, a subscriber connection that failed its handshake) through the `log` crate,
//! where nothing prints them unless the program installs a logger: they vanished, and a topic
//! that never connected left no trace. `install` prints its warnings and errors on stderr
//! (roslaunch's node log, or the screen), each distinct message at most once per
//! `REPEAT_EVERY`, so a failure repeated at the message rate cannot flood the log.
use std::collections::HashMap;
use std::sync::{Mutex, OnceLock};
use std::time::{Duration, Instant};

const REPEAT_EVERY: Duration = Duration::from_secs(10);

struct TransportLog {
    /// when each distinct message was last printed
    last: Mutex<HashMap<String, Instant>>,
}

impl log::Log for TransportLog {
    fn enabled(&self, meta: &log::Metadata) -> bool {
        // a full queue dropping its oldest message is what a queue size asks for (the
        // simulator's /clock keeps only the newest tick); rosrust logs the race in it
        meta.level() <= log::Level::Warn && meta.target() != "rosrust::util::lossy_channel"
    }

    fn log(&self, record: &log::Record) {
        if !self.enabled(record.metadata()) {
            return;
        }
        let text = record.args().to_string();
        if !self.first_in_a_while(&text, Instant::now()) {
            return;
        }
        let node = if rosrust::is_initialized() { rosrust::name() } else { String::new() };
        eprintln!("[{} {}] {node}: {text}", record.level(), record.target());
    }

    fn flush(&self) {}
}

impl TransportLog {
    /// Whether `text` was not printed within `REPEAT_EVERY` before `now` (it counts as
    /// printed at `now` from here on).
    fn first_in_a_while(&self, text: &str, now: Instant) -> bool {
        let mut last = crate::node::lock(&self.last);
        if last.len() >= 1000 {
            // messages that differ every time (a byte count, a port) must not grow it for ever
            last.clear();
        }
        if last.get(text).is_some_and(|t| now.duration_since(*t) < REPEAT_EVERY) {
            return false;
        }
        last.insert(text.to_string(), now);
        true
    }
}

/// Print rosrust's warnings and errors (once per process; a logger set before wins).
pub fn install() {
    static LOGGER: OnceLock<TransportLog> = OnceLock::new();
    let logger = LOGGER.get_or_init(|| TransportLog { last: Mutex::new(HashMap::new()) });
    if log::set_logger(logger).is_ok() {
        log::set_max_level(log::LevelFilter::Warn);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_message_at_most_once_per_interval() {
        let log = TransportLog { last: Mutex::new(HashMap::new()) };
        let t0 = Instant::now();
        assert!(log.first_in_a_while("Failed to connect to topic '/map'", t0));
        assert!(!log.first_in_a_while("Failed to connect to topic '/map'", t0 + REPEAT_EVERY / 2));
        assert!(log.first_in_a_while("Failed to connect to topic '/odom'", t0 + REPEAT_EVERY / 2));
        assert!(log.first_in_a_while("Failed to connect to topic '/map'", t0 + REPEAT_EVERY));
    }
}
