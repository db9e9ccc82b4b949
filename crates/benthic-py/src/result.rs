//! `benthic.Result`: what every capability returns. It holds the task's Rust result and offers
//! its main series as NumPy arrays (attributes and items: `d.branches`, `sim.time`), its summary
//! (`.summary`, `.to_dict()`: the content of the CLI's `--json`), its files (`.save(folder)`:
//! `benthic_report`'s `write_outputs`, the files the CLI writes) and its figures (`.figure()`).

use crate::convert::value_err;
use crate::figure::PyFigure;
use crate::settings::json_to_py;
use benthic_io::Written;
use benthic_report::ReportError;
use pyo3::exceptions::{PyAttributeError, PyKeyError, PyKeyboardInterrupt, PyRuntimeError};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::any::Any;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

/// Writes a result's files into a folder (`gif`: the simulation's animation too).
pub type SaveFn = Arc<dyn Fn(&Path, bool) -> Result<Written, ReportError> + Send + Sync>;

/// A task's error as a Python exception: `ValueError` for bad input (the one-line message of the
/// settings' `validate()`), `RuntimeError` for a failure, `KeyboardInterrupt` (with the task's
/// message: what was kept, how to resume) for a run stopped on request (`crate::interrupt`).
pub fn task_err(e: benthic_tasks::TaskError) -> PyErr {
    if e.is_interrupted() {
        PyKeyboardInterrupt::new_err(benthic_io::message_line(&e.to_string()))
    } else if e.is_input() {
        value_err(e)
    } else {
        PyRuntimeError::new_err(benthic_io::message_line(&e.to_string()))
    }
}

/// A report's error as a Python exception (see [`task_err`]).
pub fn report_err(e: ReportError) -> PyErr {
    if e.is_interrupted() {
        PyKeyboardInterrupt::new_err(benthic_io::message_line(&e.to_string()))
    } else if e.is_input() {
        value_err(e)
    } else {
        PyRuntimeError::new_err(benthic_io::message_line(&e.to_string()))
    }
}

/// The result of a capability (`benthic.bifurcation(...)`, `benthic.simulate(...)`, ...).
///
/// * `r.kind`: the capability (`"bifurcation"`); `r.settings`: the settings run, as keywords;
/// * `r.summary` / `r.to_dict()`: the CLI's `--json` content (without its `files`);
/// * `r.keys()`, `r[key]`, `r.key`: the main series as NumPy float64 arrays, then the summary;
/// * `r.save(folder)`: the files the CLI writes, returns their paths;
/// * `r.figure(name=None)`, `r.figures`: the figures of `benthic.figures`.
#[pyclass(name = "Result", module = "benthic._benthic", frozen)]
pub struct PyTaskResult {
    pub kind: &'static str,
    pub settings: serde_json::Value,
    pub summary: serde_json::Value,
    pub data: Py<PyDict>,
    pub save: Option<SaveFn>,
    pub figures: Vec<PyFigure>,
    /// The Rust result, for the functions that need it (`benthic.figures.walk_gif`).
    pub inner: Arc<dyn Any + Send + Sync>,
}

impl PyTaskResult {
    /// A result of `kind` run with `settings`, summarised by `summary` (its `files` key dropped).
    pub fn new<T: Any + Send + Sync>(
        kind: &'static str,
        settings: &impl serde::Serialize,
        mut summary: serde_json::Value,
        data: Bound<'_, PyDict>,
        inner: Arc<T>,
    ) -> PyResult<Self> {
        if let Some(m) = summary.as_object_mut() {
            m.remove("files");
        }
        Ok(PyTaskResult {
            kind,
            settings: serde_json::to_value(settings).map_err(value_err)?,
            summary,
            data: data.unbind(),
            save: None,
            figures: Vec::new(),
            inner,
        })
    }

    /// With files.
    pub fn with_save(mut self, save: SaveFn) -> Self {
        self.save = Some(save);
        self
    }

    /// With a figure (the first is the default of `figure()`).
    pub fn with_figure(mut self, fig: PyFigure) -> Self {
        self.figures.push(fig);
        self
    }

    /// The Rust result, if it is a `T`.
    pub fn inner<T: Any + Send + Sync>(&self) -> Option<Arc<T>> {
        self.inner.clone().downcast::<T>().ok()
    }

    fn lookup<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Option<Bound<'py, PyAny>>> {
        if let Some(v) = self.data.bind(py).get_item(key)? {
            return Ok(Some(v));
        }
        match self.summary.get(key) {
            Some(v) => Ok(Some(json_to_py(py, v)?)),
            None => Ok(None),
        }
    }

    fn key_list(&self, py: Python<'_>) -> PyResult<Vec<String>> {
        let mut keys: Vec<String> = self
            .data
            .bind(py)
            .keys()
            .iter()
            .map(|k| k.extract())
            .collect::<PyResult<_>>()?;
        if let Some(m) = self.summary.as_object() {
            for k in m.keys() {
                if !keys.contains(k) {
                    keys.push(k.clone());
                }
            }
        }
        Ok(keys)
    }
}

#[pymethods]
impl PyTaskResult {
    /// The capability (`"bifurcation"`, `"simulate"`, ...).
    #[getter]
    fn kind(&self) -> &'static str {
        self.kind
    }

    /// The settings run, in their serde form (accepted back as keywords).
    #[getter]
    fn settings<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_py(py, &self.settings)
    }

    /// The summary: the content of the CLI's `--json` (without the list of files written).
    #[getter]
    fn summary<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_py(py, &self.summary)
    }

    /// The summary as a new dict (see `summary`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        json_to_py(py, &self.summary)
    }

    /// The names of the series and summary entries.
    fn keys(&self, py: Python<'_>) -> PyResult<Vec<String>> {
        self.key_list(py)
    }

    /// The names of the figures (`figure(name)`); the first is the default.
    #[getter]
    fn figures(&self) -> Vec<String> {
        self.figures.iter().map(|f| f.name.clone()).collect()
    }

    /// A figure of the result (`name` one of `figures`; default the first), as
    /// `benthic.figures.Figure`.
    #[pyo3(signature = (name = None))]
    fn figure(&self, name: Option<&str>) -> PyResult<PyFigure> {
        let names = self.figures();
        let found = match name {
            None => self.figures.first(),
            Some(n) => self.figures.iter().find(|f| f.name == n),
        };
        found.cloned().ok_or_else(|| {
            if names.is_empty() {
                value_err(format!("{} has no figure", self.kind))
            } else {
                value_err(format!(
                    "invalid figure = {:?}: expected one of {}",
                    name.unwrap_or(""),
                    names.join(", ")
                ))
            }
        })
    }

    /// Writes the files the CLI writes for this result into `folder` (created if needed;
    /// `gif=False` skips a simulation's `walk.gif`). Returns the paths written.
    #[pyo3(signature = (folder, *, gif = true))]
    fn save(&self, py: Python<'_>, folder: PathBuf, gif: bool) -> PyResult<Vec<PathBuf>> {
        let Some(save) = self.save.clone() else {
            return Err(value_err(format!(
                "{} writes no files (the CLI only prints it): use to_dict()",
                self.kind
            )));
        };
        let w = py.detach(move || save(&folder, gif)).map_err(report_err)?;
        Ok(w.0)
    }

    fn __getitem__<'py>(&self, py: Python<'py>, key: &str) -> PyResult<Bound<'py, PyAny>> {
        self.lookup(py, key)?
            .ok_or_else(|| PyKeyError::new_err(key.to_string()))
    }

    fn __contains__(&self, py: Python<'_>, key: &str) -> PyResult<bool> {
        Ok(self.lookup(py, key)?.is_some())
    }

    fn __getattr__<'py>(&self, py: Python<'py>, name: &str) -> PyResult<Bound<'py, PyAny>> {
        self.lookup(py, name)?.ok_or_else(|| {
            PyAttributeError::new_err(format!("'{}' result has no attribute {name:?}", self.kind))
        })
    }

    fn __dir__(&self, py: Python<'_>) -> PyResult<Vec<String>> {
        let mut names = self.key_list(py)?;
        for m in [
            "kind", "settings", "summary", "to_dict", "keys", "figures", "figure", "save",
        ] {
            names.push(m.to_string());
        }
        Ok(names)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        Ok(format!(
            "benthic.Result({:?}, keys=[{}], figures=[{}])",
            self.kind,
            self.key_list(py)?.join(", "),
            self.figures().join(", ")
        ))
    }
}

/// Progress reports of a task sent to a Python callable `progress(done, total, message)`, called
/// with the GIL from whichever thread reports. The first exception it raises is kept, asks the
/// task to stop at its next stop point (`crate::interrupt`: a training run after its current
/// episode, with its checkpoint written) and is raised when the task returns; later reports are
/// not sent.
pub struct PyProgress {
    callback: Option<Py<PyAny>>,
    error: Mutex<Option<PyErr>>,
}

impl PyProgress {
    /// Reports to `callback` (or nowhere).
    pub fn new(callback: Option<Bound<'_, PyAny>>) -> PyResult<Self> {
        if let Some(c) = &callback {
            if !c.is_callable() {
                return Err(value_err(format!(
                    "invalid progress = {}: expected a callable progress(done, total, message)",
                    crate::convert::repr(c)
                )));
            }
        }
        Ok(PyProgress {
            callback: callback.map(Bound::unbind),
            error: Mutex::new(None),
        })
    }

    /// Raises the callback's first error, if any.
    pub fn finish(self) -> PyResult<()> {
        match self.error.into_inner() {
            Ok(Some(e)) => Err(e),
            _ => Ok(()),
        }
    }

    /// Calls the callback with `args` (GIL taken), keeping its first error.
    pub fn call<A>(&self, args: A)
    where
        A: for<'py> pyo3::call::PyCallArgs<'py>,
    {
        let Some(cb) = &self.callback else { return };
        if self.error.lock().map(|e| e.is_some()).unwrap_or(true) {
            return;
        }
        Python::attach(|py| {
            if let Err(e) = cb.call1(py, args) {
                self.keep(e);
            }
        });
    }

    /// Keeps the callback's first error and asks the task to stop.
    fn keep(&self, e: PyErr) {
        if let Ok(mut slot) = self.error.lock() {
            slot.get_or_insert(e);
        }
        benthic_rl::interrupt::request_stop();
    }
}

impl PyProgress {
    /// Calls the callback with the arguments `args` builds (GIL taken), keeping its first error.
    pub fn call_with<F>(&self, args: F)
    where
        F: for<'py> FnOnce(Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyTuple>>,
    {
        let Some(cb) = &self.callback else { return };
        if self.error.lock().map(|e| e.is_some()).unwrap_or(true) {
            return;
        }
        Python::attach(|py| {
            if let Err(e) = args(py).and_then(|a| cb.bind(py).call1(a)) {
                self.keep(e);
            }
        });
    }
}

impl benthic_tasks::Progress for PyProgress {
    fn update(&self, done: u64, total: u64, message: &str) {
        self.call((done, total, message.to_string()));
    }
}
