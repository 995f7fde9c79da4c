//! rosrust reports its own transport failures (a publisher it cannot connect to, a message it
//! cannot decode, a subscriber connection that failed its handshake) through the `log` crate,
//! where nothing prints them unless the program installs a logger: they vanished, and a topic
//! that never connected left no trace. `install` prints its warnings and errors on stderr
//! (roslaunch's node log, or the screen), each distinct message at most once per
//! `REPEAT_EVERY_S` (`considerate_vision::throttle`), so a failure repeated at the message
//! rate cannot flood the log.
use considerate_vision::throttle::Throttle;
use std::sync::{Mutex, OnceLock};
use std::time::Instant;

const REPEAT_EVERY_S: f64 = 10.0;

struct TransportLog {
    started: Instant,
    said: Mutex<Throttle>,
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
        let now = self.started.elapsed().as_secs_f64();
        if !crate::node::lock(&self.said).allow(&text, now) {
            return;
        }
        let node = if rosrust::is_initialized() { rosrust::name() } else { String::new() };
        eprintln!("[{} {}] {node}: {text}", record.level(), record.target());
    }

    fn flush(&self) {}
}

/// Print rosrust's warnings and errors (once per process; a logger set before wins).
pub fn install() {
    static LOGGER: OnceLock<TransportLog> = OnceLock::new();
    let logger = LOGGER.get_or_init(|| TransportLog {
        started: Instant::now(),
        said: Mutex::new(Throttle::new(REPEAT_EVERY_S)),
    });
    if log::set_logger(logger).is_ok() {
        log::set_max_level(log::LevelFilter::Warn);
    }
}
