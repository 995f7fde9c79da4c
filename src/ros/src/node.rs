//! What every node binary needs at start-up and in its loop: failing with a clear message,
//! the ROS clock as seconds, the ROS home, advertising with errors that name the topic.
//! (Parameters: `params`; publishing without dropping failures: `publish`.)

/// Stop the node at start-up with `msg`, prefixed by the program's name (a node that
/// cannot read its parameters or files has nothing to run). Not for the runtime path:
/// there a node reports and keeps running.
pub fn fail(msg: impl std::fmt::Display) -> ! {
    let program = std::env::args().next().unwrap_or_default();
    let name =
        std::path::Path::new(&program).file_name().and_then(|n| n.to_str()).unwrap_or("node");
    eprintln!("{name}: {msg}");
    std::process::exit(1);
}

/// The ROS clock (simulated when /use_sim_time is true) in seconds.
pub fn now_s() -> f64 {
    crate::nav_common::sec(&rosrust::now())
}

/// `$ROS_HOME`, or `~/.ros` as roslaunch uses when it is unset: where a node keeps its
/// state (`<ros_home>/considerate/...`).
pub fn ros_home() -> String {
    std::env::var("ROS_HOME").unwrap_or_else(|_| {
        format!("{}/.ros", std::env::var("HOME").unwrap_or_else(|_| ".".to_string()))
    })
}

/// Advertise `topic`, or an error that names it.
pub fn advertise<T: rosrust::Message>(
    topic: &str,
    queue: usize,
) -> crate::error::Result<rosrust::Publisher<T>> {
    rosrust::publish(topic, queue)
        .map_err(|e| crate::error::Error::ros(format!("advertise {topic}"), e))
}

/// Advertise a latched `topic` (late subscribers get the last message), or an error naming it.
pub fn advertise_latched<T: rosrust::Message>(
    topic: &str,
    queue: usize,
) -> crate::error::Result<rosrust::Publisher<T>> {
    let mut p = advertise(topic, queue)?;
    p.set_latching(true);
    Ok(p)
}

/// Lock a mutex shared with callbacks; a callback that panicked while holding it leaves the
/// state as it was at the panic, which the node keeps using rather than panicking too.
pub fn lock<T>(m: &std::sync::Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}
