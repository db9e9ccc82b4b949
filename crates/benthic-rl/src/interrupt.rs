//! Stopping long runs cleanly: a process-wide flag that a signal handler (SLURM sends SIGTERM
//! before SIGKILL on preemption or `scancel`) or a front end sets. Training loops look at it after
//! every episode; when it is set they write their checkpoint and return
//! [`RlError::Interrupted`](crate::RlError::Interrupted), so no finished episode is lost.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

/// The flag itself, shared with signal handlers (e.g. `signal_hook::flag::register`).
pub fn flag() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
        .clone()
}

/// Asks every running training loop to checkpoint and stop after its current episode.
pub fn request_stop() {
    flag().store(true, Ordering::SeqCst);
}

/// Whether a stop was asked for.
pub fn stop_requested() -> bool {
    flag().load(Ordering::SeqCst)
}

/// Clears the request (for a front end that runs again in the same process).
pub fn clear() {
    flag().store(false, Ordering::SeqCst);
}
