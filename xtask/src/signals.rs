//! Ctrl-C and SIGTERM: the children get them too (same process group) and end; xtask notes
//! the signal, stops at the next step and still cleans up (temporary folders, processes a
//! test left running) instead of dying on the spot as the default action would.

use std::sync::atomic::{AtomicI32, Ordering};

use crate::error::{Error, Result};

static CAUGHT: AtomicI32 = AtomicI32::new(0);

extern "C" fn note(signal: libc::c_int) {
    CAUGHT.store(signal, Ordering::SeqCst);
}

/// Installs the handler. A handler (unlike "ignore") is reset to the default in every
/// program we start, so roslaunch and the nodes still end on SIGINT.
pub fn install() {
    let handler = note as extern "C" fn(libc::c_int) as libc::sighandler_t;
    // SAFETY: the handler only stores into an atomic, which is async-signal-safe
    unsafe {
        libc::signal(libc::SIGINT, handler);
        libc::signal(libc::SIGTERM, handler);
    }
}

/// Err(Interrupted) once a signal came.
pub fn check() -> Result<()> {
    if CAUGHT.load(Ordering::SeqCst) != 0 {
        Err(Error::Interrupted)
    } else {
        Ok(())
    }
}
