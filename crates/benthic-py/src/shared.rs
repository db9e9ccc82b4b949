//! The state of a pyclass that Python threads may share (`Env`, `VecEnv`, `Walker`): one call at
//! a time.
//!
//! Some calls release the GIL while they compute (`VecEnv.step`, `Walker.run`, every `render`), so
//! another thread can call the same object meanwhile; PyO3's borrow flag (`&mut self` methods)
//! then raised `RuntimeError: Already borrowed`. Instead that call waits its turn. Why not a
//! clearer error: releasing the GIL is an optimisation and should not change what a call means.
//! `Env.step`, which keeps the GIL, already runs one call at a time, as does every pure-Python
//! Gymnasium environment, so a Gymnasium user expects e.g. rendering from one thread while another
//! steps to work, not an error that comes and goes with timing. Each call sees the object wholly
//! before or after the other. (Which of two steps from two threads comes first is up to the
//! user's program; for parallel stepping, one environment per thread.)
//!
//! No deadlock: a call never waits for the state while holding the GIL (it tries the lock and, if
//! another call has it, waits with the GIL released, then tries again), so the holder can always
//! take the GIL back to finish. A call back into the same object from inside a call on the same
//! thread (a `__del__` run while the first allocates) would wait for itself: it raises
//! `RuntimeError` instead. So does a call that finds another object busy while its thread holds
//! one (a `__del__` inside a call on `A` calling `B` while another thread, inside a call on `B`,
//! calls `A`, would wait in a circle): a thread waits only while it holds nothing.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard, PoisonError, TryLockError};

thread_local! {
    /// How many [`Shared`] states this thread's calls hold (more than one only through callbacks).
    static HELD: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// A number for the current thread (never 0: 0 marks a free state).
fn thread_number() -> u64 {
    static NEXT: AtomicU64 = AtomicU64::new(1);
    thread_local! {
        static NUMBER: u64 = NEXT.fetch_add(1, Ordering::Relaxed);
    }
    NUMBER.with(|n| *n)
}

/// A value used by one call at a time (see the module documentation).
pub struct Shared<T> {
    state: Mutex<T>,
    /// The [`thread_number`] of the thread whose call holds `state`, 0 if none.
    holder: AtomicU64,
    /// The Python class, for messages (`"VecEnv"`).
    class: &'static str,
}

/// The state held by a call; marks the holder's thread while it lives.
struct Held<'a, T> {
    guard: MutexGuard<'a, T>,
    holder: &'a AtomicU64,
}

impl<T> Drop for Held<'_, T> {
    fn drop(&mut self) {
        self.holder.store(0, Ordering::Release);
        HELD.with(|h| h.set(h.get() - 1));
    }
}

impl<T: Send> Shared<T> {
    pub fn new(class: &'static str, value: T) -> Self {
        Shared {
            state: Mutex::new(value),
            holder: AtomicU64::new(0),
            class,
        }
    }

    fn held<'a>(&'a self, guard: MutexGuard<'a, T>) -> Held<'a, T> {
        self.holder.store(thread_number(), Ordering::Release);
        HELD.with(|h| h.set(h.get() + 1));
        Held {
            guard,
            holder: &self.holder,
        }
    }

    /// Refuses to wait when this thread's own call holds the state, or holds another one.
    fn check_may_wait(&self) -> PyResult<()> {
        if self.holder.load(Ordering::Acquire) == thread_number() {
            return Err(PyRuntimeError::new_err(format!(
                "this {} is in use by a call further up this thread (a callback or __del__ \
                 calling it back?): it cannot wait for itself",
                self.class
            )));
        }
        if HELD.with(|h| h.get()) > 0 {
            return Err(PyRuntimeError::new_err(format!(
                "this {} is in use by another thread, and this thread is inside a call on another \
                 object (a callback or __del__?), which may not wait: two such waits could wait \
                 for each other",
                self.class
            )));
        }
        Ok(())
    }

    /// Runs `f` on the value with the GIL held, after any other thread's call on it has ended
    /// (waiting with the GIL released).
    pub fn with<R>(&self, py: Python<'_>, f: impl FnOnce(&mut T) -> PyResult<R>) -> PyResult<R> {
        loop {
            match self.state.try_lock() {
                Ok(guard) => return f(&mut self.held(guard).guard),
                // A panic in an earlier call (a bug, raised then as PanicException): carry on
                // with the value as that call left it, as PyO3's borrow flag did.
                Err(TryLockError::Poisoned(p)) => return f(&mut self.held(p.into_inner()).guard),
                Err(TryLockError::WouldBlock) => {
                    self.check_may_wait()?;
                    // Wait for the other call to end without the GIL, which it may need to end;
                    // then try again with the GIL (a third thread may have come first).
                    py.detach(|| drop(self.state.lock()));
                }
            }
        }
    }

    /// Runs `f` on the value with the GIL released, after any other thread's call on it has
    /// ended.
    pub fn detached<R: Send>(
        &self,
        py: Python<'_>,
        f: impl FnOnce(&mut T) -> R + Send,
    ) -> PyResult<R> {
        if HELD.with(|h| h.get()) > 0 {
            // Inside a call on an object (a callback): run here, with the GIL, as `with` does,
            // which refuses to wait.
            return self.with(py, |v| Ok(f(v)));
        }
        Ok(py.detach(|| {
            let guard = self.state.lock().unwrap_or_else(PoisonError::into_inner);
            f(&mut self.held(guard).guard)
        }))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_call_back_from_inside_a_call_raises_instead_of_waiting_for_itself() {
        Python::initialize();
        Python::attach(|py| {
            let s = Shared::new("Walker", 0);
            let inner = s.with(py, |_| Ok(s.with(py, |_| Ok(()))));
            let e = inner.unwrap().unwrap_err().to_string();
            assert!(
                e.contains("this Walker is in use by a call further up this thread"),
                "{e}"
            );
            assert!(s.with(py, |_| Ok(s.detached(py, |_| ()))).unwrap().is_err());
            // Free again afterwards, from this thread and from another one.
            assert_eq!(s.with(py, |v| Ok(*v + 1)).unwrap(), 1);
            assert_eq!(s.detached(py, |v| *v + 2).unwrap(), 2);
            let other = py.detach(|| {
                std::thread::scope(|t| {
                    t.spawn(|| Python::attach(|py| s.with(py, |v| Ok(*v + 3)).unwrap()))
                        .join()
                        .unwrap()
                })
            });
            assert_eq!(other, 3);
        });
    }

    #[test]
    fn a_call_inside_a_call_does_not_wait_for_an_object_another_thread_holds() {
        use std::sync::Barrier;
        Python::initialize();
        Python::attach(|py| {
            let (a, b) = (Shared::new("Env", 0), Shared::new("VecEnv", 0));
            let (held, done) = (Barrier::new(2), Barrier::new(2));
            py.detach(|| {
                std::thread::scope(|t| {
                    // Another thread holds `b` (a long GIL-free call) until told to finish.
                    t.spawn(|| {
                        Python::attach(|py| {
                            b.detached(py, |_| {
                                held.wait();
                                done.wait();
                            })
                            .unwrap()
                        })
                    });
                    held.wait();
                    Python::attach(|py| {
                        // Inside a call on `a`, a call on the busy `b` is refused, not waited
                        // for (the other thread might be about to wait for `a`)...
                        let inner = a.with(py, |_| Ok(b.with(py, |_| Ok(()))));
                        let e = inner.unwrap().unwrap_err().to_string();
                        assert!(e.contains("this VecEnv is in use by another thread"), "{e}");
                        let inner = a.with(py, |_| Ok(b.detached(py, |_| ())));
                        assert!(inner.unwrap().is_err());
                        // ...while outside any call it waits its turn.
                        py.detach(|| done.wait());
                        assert_eq!(b.with(py, |v| Ok(*v + 1)).unwrap(), 1);
                    });
                })
            });
        });
    }
}
