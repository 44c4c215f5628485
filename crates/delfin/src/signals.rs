//! Termination signals for a command that runs child processes (`delfin sweep`): once
//! [`catch`] is called, SIGTERM, SIGINT and SIGHUP no longer end the process at once but are
//! recorded ([`received`]), so that the command passes them on to its children
//! ([`terminate`]), waits for them and stops, instead of dying and leaving them running.

use std::process::Child;
use std::sync::atomic::{AtomicI32, Ordering};

/// The last signal caught (0: none).
static RECEIVED: AtomicI32 = AtomicI32::new(0);

#[cfg(unix)]
extern "C" fn record(signal: libc::c_int) {
    // only an atomic store: what a signal handler may do
    RECEIVED.store(signal, Ordering::SeqCst);
}

/// From now on, records SIGTERM, SIGINT and SIGHUP instead of ending the process.
pub fn catch() {
    #[cfg(unix)]
    for signal in [libc::SIGTERM, libc::SIGINT, libc::SIGHUP] {
        let handler = record as extern "C" fn(libc::c_int) as libc::sighandler_t;
        // SAFETY: `record` only stores to an atomic, which is async-signal-safe.
        unsafe {
            libc::signal(signal, handler);
        }
    }
}

/// The signal caught since [`catch`], if one was.
pub fn received() -> Option<i32> {
    match RECEIVED.load(Ordering::SeqCst) {
        0 => None,
        s => Some(s),
    }
}

/// The name of signal `s` as a message gives it.
pub fn name(s: i32) -> String {
    #[cfg(unix)]
    {
        match s {
            libc::SIGTERM => return "SIGTERM".into(),
            libc::SIGINT => return "SIGINT".into(),
            libc::SIGHUP => return "SIGHUP".into(),
            _ => {}
        }
    }
    format!("signal {s}")
}

/// Asks `child` to stop as it would be asked by a SIGTERM of its own (elsewhere than on
/// Unix: kills it).
pub fn terminate(child: &mut Child) {
    #[cfg(unix)]
    {
        if let Ok(pid) = libc::pid_t::try_from(child.id()) {
            // SAFETY: kill(2) with a pid this process started and has not yet waited for.
            unsafe {
                libc::kill(pid, libc::SIGTERM);
            }
        }
    }
    #[cfg(not(unix))]
    {
        let _ = child.kill();
    }
}
