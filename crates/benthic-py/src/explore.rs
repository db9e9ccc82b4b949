//! The Python counterpart of `benthic explore`: `benthic.explore()` serves the browser explorer
//! (`benthic_tasks::explore`) from a background thread and returns an `Explorer` that shows the
//! page inline in Jupyter and stops when asked, when its `with` block ends, or when it is dropped.

use crate::convert::{number, value_err};
use crate::result::task_err;
use crate::settings::Val;
use benthic_tasks::explore::Explorer;
use benthic_tasks::explore::{start, ExploreSettings};
use pyo3::exceptions::PyOverflowError;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::sync::{Arc, Mutex};

/// The explorer being served (`benthic.explore()`): `url`, `port`, `dir`, `stop()`; a context
/// manager; in Jupyter it displays the page in an iframe.
#[pyclass(name = "Explorer", module = "benthic._benthic", frozen)]
pub struct PyExplorer {
    url: String,
    port: u16,
    dir: String,
    /// The server and its thread while serving; taken by `stop`, which closes the socket.
    serving: Mutex<Option<(Arc<Explorer>, std::thread::JoinHandle<()>)>>,
}

impl PyExplorer {
    fn shut(&self) {
        let serving = self.serving.lock().map(|mut h| h.take()).unwrap_or(None);
        if let Some((explorer, thread)) = serving {
            explorer.stop();
            // The loop returns once unblocked; a panic in it has nothing left to report.
            let _ = thread.join();
            // The last reference: the listening socket closes here.
            drop(explorer);
        }
    }
}

#[pymethods]
impl PyExplorer {
    /// The page's address (`http://127.0.0.1:<port>/`); add `?alpha0=2.25&gamma=0.1` to start
    /// from a view.
    #[getter]
    fn url(&self) -> String {
        self.url.clone()
    }

    /// The port it listens on.
    #[getter]
    fn port(&self) -> u16 {
        self.port
    }

    /// The page's directory.
    #[getter]
    fn dir(&self) -> String {
        self.dir.clone()
    }

    /// Whether it is still serving.
    #[getter]
    fn serving(&self) -> bool {
        self.serving.lock().is_ok_and(|h| h.is_some())
    }

    /// Stops serving (again: nothing).
    fn stop(&self, py: Python<'_>) {
        py.detach(|| self.shut());
    }

    fn __enter__(slf: Py<Self>) -> Py<Self> {
        slf
    }

    #[pyo3(signature = (*_args))]
    fn __exit__(&self, py: Python<'_>, _args: &Bound<'_, pyo3::types::PyTuple>) -> bool {
        py.detach(|| self.shut());
        false
    }

    /// Jupyter shows the page itself.
    fn _repr_html_(&self) -> String {
        format!(
            "<iframe src=\"{url}\" width=\"100%\" height=\"900\" style=\"border:0\"></iframe><p><a href=\"{url}\" target=\"_blank\">{url}</a></p>",
            url = self.url
        )
    }

    fn __repr__(&self) -> String {
        format!(
            "Explorer(url={:?}, serving={})",
            self.url,
            if self.serving() { "True" } else { "False" }
        )
    }
}

impl Drop for PyExplorer {
    fn drop(&mut self) {
        self.shut();
    }
}

/// `port`: an integer as every integer argument takes it ([`number`]: a bool or a float raises
/// `TypeError`). One that does not fit 64 bits (`2**63`, `-2**70`), for which PyO3's conversion
/// raised an `OverflowError` naming nothing, gets the `ValueError` that the settings give one
/// outside `u16` (`70000`, `-1`): "explore: port: invalid value: integer `70000`, expected u16".
fn port_number(v: &Bound<'_, PyAny>) -> PyResult<i64> {
    number::<i64>(v).or_else(|e| {
        if !e.is_instance_of::<PyOverflowError>(v.py()) {
            return Err(e);
        }
        let n = v.py().import("operator")?.call_method1("index", (v,))?;
        Err(value_err(format!(
            "explore: port: invalid value: integer `{n}`, expected u16"
        )))
    })
}

/// Serves the interactive explorer (`benthic explore`; docs/explore.md) on 127.0.0.1 from a
/// background thread and returns an `Explorer` (its `url`; displayed inline in Jupyter; `stop()`,
/// or use it in a `with` block). Keywords: the settings of `benthic_tasks::explore`: `port` (here
/// 0 by default, any free port, so that several notebooks do not collide; the CLI's is 8000),
/// `dir` (the page's folder; default `web/` of the source tree the package was built from) and
/// `build` (`"if-missing"`, the default, builds the WebAssembly module with `scripts/build-web`
/// on first use, a few minutes; `"always"`; `"never"` refuses if it is missing).
#[pyfunction]
#[pyo3(signature = (*, port = 0, **settings))]
pub fn explore(
    py: Python<'_>,
    #[pyo3(from_py_with = port_number)] port: i64,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyExplorer> {
    let s: ExploreSettings =
        crate::tasks::settings_with("explore", vec![("port", Val::Int(port))], settings)?;
    let explorer = py
        .detach(|| {
            start(&s, &|script| {
                eprintln!("building the explorer: {}", script.display())
            })
        })
        .map_err(task_err)?;
    let explorer = Arc::new(explorer);
    let serving = {
        let e = explorer.clone();
        std::thread::Builder::new()
            .name("benthic-explorer".into())
            .spawn(move || e.serve())
            .map_err(|e| {
                pyo3::exceptions::PyRuntimeError::new_err(format!(
                    "cannot start the explorer's thread: {e}"
                ))
            })?
    };
    Ok(PyExplorer {
        url: explorer.url(),
        port: explorer.port(),
        dir: explorer.dir().display().to_string(),
        serving: Mutex::new(Some((explorer, serving))),
    })
}
