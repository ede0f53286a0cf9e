//! SIGINT and SIGTERM: the handler only raises a flag; the time loop reads it after each step,
//! writes the outputs and stops with exit 130, so a run is never cut mid-write.

use std::sync::atomic::{AtomicI32, Ordering};

static SIGNAL: AtomicI32 = AtomicI32::new(0);

#[cfg(unix)]
extern "C" fn on_signal(sig: libc::c_int) {
    SIGNAL.store(sig, Ordering::SeqCst);
}

/// Installs the handlers (once per process; later calls change nothing).
pub fn install() {
    #[cfg(unix)]
    unsafe {
        // The handler stores one integer: async-signal-safe.
        let h = on_signal as extern "C" fn(libc::c_int) as libc::sighandler_t;
        libc::signal(libc::SIGINT, h);
        libc::signal(libc::SIGTERM, h);
    }
}

/// The signal received since the start, if any: "SIGINT" or "SIGTERM".
pub fn received() -> Option<&'static str> {
    match SIGNAL.load(Ordering::SeqCst) {
        0 => None,
        #[cfg(unix)]
        libc::SIGTERM => Some("SIGTERM"),
        _ => Some("SIGINT"),
    }
}
