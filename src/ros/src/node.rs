//! What every node binary needs at start-up and in its loop: failing with a clear message,
//! and the ROS clock as seconds.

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
