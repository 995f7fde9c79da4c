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
    if rosrust::is_initialized() {
        leave_master();
    }
    std::process::exit(1);
}

/// `rosrust::init(name)`, and a guard that takes the node off the master when it drops
/// (main returning after Ctrl-C / roslaunch's SIGINT): rosrust unregisters a publisher,
/// subscriber or service only when its last handle drops, and handles held by callbacks
/// or threads never do, which left the node in `rosnode list` refusing pings. Hold it in
/// main's first binding (`let _registration = node::init(..)`) so it drops last. rosrust's
/// own transport errors are printed from here on (`transport_log`).
pub fn init(name: &str) -> Registration {
    crate::transport_log::install();
    rosrust::init(name);
    Registration
}

pub struct Registration;

impl Drop for Registration {
    fn drop(&mut self) {
        leave_master();
    }
}

/// Unregister every publication, subscription, service and parameter subscription the
/// master holds for this node (what roscpp does at shutdown). Best effort: a master that
/// is gone has nothing to undo.
pub fn leave_master() {
    let (name, api) = (rosrust::name(), rosrust::uri());
    let Ok(master) = rosrust::api::Master::new(&master_uri(), &name, &api) else { return };
    let Ok(state) = master.get_system_state() else { return };
    let state = rosrust::api::SystemState::from(state);
    let ours = |nodes: &[String]| nodes.contains(&name);
    // the results say whether there was anything to undo; either way it is gone
    for t in &state.publishers {
        if ours(&t.connections) {
            let _ = master.unregister_publisher(&t.name);
        }
    }
    for t in &state.subscribers {
        if ours(&t.connections) {
            let _ = master.unregister_subscriber(&t.name);
        }
    }
    for t in &state.services {
        if ours(&t.connections) {
            if let Ok(uri) = master.lookup_service(&t.name) {
                let _ = master.unregister_service(&t.name, &uri);
            }
        }
    }
    // rosrust subscribes to every parameter ("/") at its first parameter read and never
    // unsubscribes; the master then sends paramUpdate to this node's old XML-RPC port at
    // every parameter change, for ever. Once another node's TCPROS listener gets that port,
    // rosrust's listener reads the HTTP request as a 1.4 GB header and stops accepting
    // subscribers to that topic (a new_home day whose /odom never connected).
    let _ = master.unsubscribe_param("/");
}

/// The master's URI as rosrust resolved it: `__master:=` on the command line, else
/// ROS_MASTER_URI, else the default.
fn master_uri() -> String {
    let from_args = std::env::args().find_map(|a| a.strip_prefix("__master:=").map(str::to_string));
    from_args
        .or_else(|| std::env::var("ROS_MASTER_URI").ok())
        .unwrap_or_else(|| "http://localhost:11311/".to_string())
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
