//! Stopping long runs cleanly: a process-wide flag that a signal handler (SLURM sends SIGTERM
//! before SIGKILL on preemption or `scancel`; Ctrl-C is SIGINT) or a front end (Python's Ctrl-C,
//! a progress callback that raises) sets, and that every long loop looks at:
//!
//! * training loops (`benthic_rl`, re-exported there as `benthic_rl::interrupt`) after every
//!   episode: they write their checkpoint and return `RlError::Interrupted`, so no finished
//!   episode is lost;
//! * the grids of `benthic_analysis` (basins, regime maps, iterated grids, orbit diagrams) before
//!   each cell: the cells not yet computed are left blank, and the task that asked for the grid
//!   (`benthic_tasks`) sees the request and returns its interruption instead of the grid;
//! * `benthic reproduce` between items.
//!
//! A crate of its own because the analysis, the learning and the tasks all look at it and none of
//! them depends on another for it.
//!
//! ```
//! benthic_interrupt::request_stop();
//! assert!(benthic_interrupt::stop_requested());
//! benthic_interrupt::clear();
//! assert!(!benthic_interrupt::stop_requested());
//! ```

#![forbid(unsafe_code)]

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

/// The flag itself, shared with signal handlers (e.g. `signal_hook::flag::register`).
pub fn flag() -> Arc<AtomicBool> {
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
        .clone()
}

/// Asks every running long loop to stop at its next stop point.
pub fn request_stop() {
    flag().store(true, Ordering::SeqCst);
}

/// Whether a stop was asked for.
pub fn stop_requested() -> bool {
    // Looked at once per grid cell: `flag()` would clone the `Arc` each time.
    static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();
    FLAG.get_or_init(flag).load(Ordering::Relaxed)
}

/// Clears the request (for a front end that runs again in the same process).
pub fn clear() {
    flag().store(false, Ordering::SeqCst);
}
