//! Ctrl-C during a long task.
//!
//! Python handles SIGINT by setting a flag that only the main thread acts on, and only when it
//! runs Python code (`PyErr_CheckSignals`). A task that runs in Rust with the GIL released never
//! does, so a Ctrl-C used to be raised only when the task returned, minutes later for `train`.
//! [`detach`] runs the task on a worker thread instead, while the calling thread waits without
//! the GIL and looks at the signals every [`POLL`]. When one raises (Ctrl-C: `KeyboardInterrupt`),
//! it asks the libraries' long loops to stop (`benthic_interrupt`, the flag the CLI's SIGINT
//! and SIGTERM handlers set): training writes its checkpoint after the current episode,
//! `reproduce` stops between items, the analysis grids at their next cell; then it waits for the
//! task to return and raises.
//!
//! The stop request is process-wide, as the CLI's is: a Ctrl-C, or a progress callback that
//! raises, stops every task running in the process at the time (other threads' tasks raise their
//! interruption too). Tasks with no stop points (simulations, the kinematics, the bifurcation
//! diagrams: seconds at their defaults) finish first.

use std::sync::mpsc;
use std::time::Duration;

use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError};
use pyo3::prelude::*;

use crate::result::PyProgress;

/// How often the waiting thread looks at Python's signals.
pub const POLL: Duration = Duration::from_millis(50);

/// The worker's stack: as large as a main thread's (Linux's default 8 MiB), where the tasks used
/// to run.
const STACK: usize = 8 << 20;

/// What a task run by [`detach`] gave, and the signal's exception if one was raised meanwhile.
pub struct Ran<R> {
    /// The task's own return value.
    pub value: R,
    /// A `KeyboardInterrupt` (or what a signal handler raised) during the run.
    pub signal: Option<PyErr>,
}

/// Runs `task` without the GIL on a worker thread, honouring Ctrl-C (module docs). A panic in the
/// task is resumed on this thread, as it would have unwound here before.
pub fn detach<R: Send>(py: Python<'_>, task: impl FnOnce() -> R + Send) -> PyResult<Ran<R>> {
    // A stop asked for by an earlier call (that ended before the flag was cleared) is not this one's.
    benthic_rl::interrupt::clear();
    let ran = std::thread::scope(|scope| {
        let (done, mut finished) = mpsc::channel();
        let worker = std::thread::Builder::new()
            .name("benthic-task".into())
            .stack_size(STACK)
            .spawn_scoped(scope, move || {
                let _ = done.send(task());
            })
            .map_err(|e| PyRuntimeError::new_err(format!("cannot start the task's thread: {e}")))?;
        let mut signal = None;
        let value = loop {
            // The receiver is not `Sync`: it goes into the GIL-free wait and comes back.
            let got;
            (got, finished) = py.detach(move || (finished.recv_timeout(POLL), finished));
            match got {
                Ok(v) => break Some(v),
                Err(mpsc::RecvTimeoutError::Disconnected) => break None,
                Err(mpsc::RecvTimeoutError::Timeout) => {
                    if signal.is_none() {
                        if let Err(e) = py.check_signals() {
                            signal = Some(e);
                            benthic_rl::interrupt::request_stop();
                        }
                    }
                }
            }
        };
        match (value, worker.join()) {
            (Some(value), _) => Ok(Ran { value, signal }),
            (None, Err(panic)) => std::panic::resume_unwind(panic),
            (None, Ok(())) => Err(PyRuntimeError::new_err(
                "the task's thread ended without a result",
            )),
        }
    });
    benthic_rl::interrupt::clear();
    ran
}

impl<T, E> Ran<Result<T, E>> {
    /// The outcome in the order a user expects: a signal first (the task's own interruption
    /// message if it stopped on it, as a `KeyboardInterrupt`), then an exception the progress
    /// callback raised, then the task's result, its error made a Python exception by `err`.
    pub fn outcome(
        self,
        py: Python<'_>,
        progress: PyProgress,
        err: impl FnOnce(E) -> PyErr,
    ) -> PyResult<T> {
        if let Some(signal) = self.signal {
            return Err(match self.value {
                Err(e) => {
                    let e = err(e);
                    if e.is_instance_of::<PyKeyboardInterrupt>(py) {
                        e
                    } else {
                        signal
                    }
                }
                Ok(_) => signal,
            });
        }
        progress.finish()?;
        self.value.map_err(err)
    }
}
