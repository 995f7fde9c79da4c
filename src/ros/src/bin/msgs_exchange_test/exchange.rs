//! Talking to the Python echo node: a message out and its echo back, services, checks that
//! fail with what was seen.
use std::sync::{mpsc, Mutex};
use std::time::{Duration, Instant};

pub const TIMEOUT: Duration = Duration::from_secs(10);

/// Publish `msg` on /exchange/rust/NAME until the echo arrives on /exchange/python/NAME.
pub fn exchange<T: rosrust::Message + Clone>(name: &str, msg: T) -> Result<T, String> {
    let (tx, rx) = mpsc::channel::<T>();
    let tx = Mutex::new(tx);
    let sub = rosrust::subscribe(&format!("/exchange/python/{name}"), 10, move |m: T| {
        // the receiver is gone once the case is over
        let _ = tx.lock().unwrap_or_else(|e| e.into_inner()).send(m);
    })
    .map_err(|e| format!("subscribe: {e}"))?;
    let publisher = rosrust::publish::<T>(&format!("/exchange/rust/{name}"), 10)
        .map_err(|e| format!("advertise: {e}"))?;
    let start = Instant::now();
    while publisher.subscriber_count() == 0 || sub.publisher_count() == 0 {
        if start.elapsed() > TIMEOUT {
            return Err(format!("python echo node did not connect on /exchange/*/{name}"));
        }
        std::thread::sleep(Duration::from_millis(50));
    }
    loop {
        publisher.send(msg.clone()).map_err(|e| format!("publish: {e}"))?;
        match rx.recv_timeout(Duration::from_millis(500)) {
            Ok(m) => return Ok(m),
            Err(_) if start.elapsed() < TIMEOUT => continue,
            Err(_) => return Err(format!("no echo on /exchange/python/{name} within {TIMEOUT:?}")),
        }
    }
}

pub fn check(what: &str, ok: bool, detail: String) -> Result<(), String> {
    if ok {
        Ok(())
    } else {
        Err(format!("{what}: {detail}"))
    }
}

pub fn call_err<E: std::fmt::Display>(e: E) -> String {
    format!("service call failed: {e}")
}

pub fn wait_service(name: &str) -> Result<(), String> {
    rosrust::wait_for_service(name, Some(TIMEOUT))
        .map_err(|e| format!("service {name} not available: {e}"))
}
