//! Python bindings of the benthic walker (`import benthic`): the step map and its analysis, the
//! stance-and-impact engine, fluid drag and the learning environment, all computed by the
//! workspace's Rust crates (no second implementation of the physics), returning NumPy arrays.
//!
//! The compiled module is `benthic._benthic`; the Python package (`python/benthic/`) re-exports it
//! and adds the Gymnasium environments (`benthic.envs`). Built by maturin (`pyproject.toml`);
//! the stable ABI (`abi3-py39`) gives one wheel for Python 3.9 and later.
#![forbid(unsafe_code)]

mod analysis;
mod convert;
mod domains;
mod drag;
mod env;
mod explore;
mod figure;
mod interrupt;
mod kinematics;
mod result;
mod settings;
mod shared;
mod tasks;
mod walker;

use pyo3::prelude::*;

/// The compiled module `benthic._benthic`.
#[pymodule]
fn _benthic(m: &Bound<'_, PyModule>) -> PyResult<()> {
    // rust-numpy reads NumPy's C API on first use, running Python code; a Ctrl-C pending then
    // (after a long task released the GIL) made that read fail, and rust-numpy panicked.
    let _ = numpy::PyArray1::<f64>::zeros(m.py(), 0usize, false);
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_class::<analysis::PyStepMap>()?;
    m.add_function(wrap_pyfunction!(tasks::fixed_points, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::bifurcation_diagram, m)?)?;
    m.add_function(wrap_pyfunction!(analysis::zero_cost_gaits, m)?)?;
    m.add_class::<walker::PyWalker>()?;
    m.add_class::<drag::PyDragBody>()?;
    m.add_function(wrap_pyfunction!(drag::stance_motion, m)?)?;
    m.add_function(wrap_pyfunction!(drag::terminal_speed, m)?)?;
    m.add_function(wrap_pyfunction!(drag::critical_drag, m)?)?;
    m.add_class::<env::PyEnv>()?;
    m.add_class::<env::PyVecEnv>()?;
    m.add("ENV_SETTINGS", env::SETTINGS.to_vec())?;
    m.add_class::<result::PyTaskResult>()?;
    m.add_class::<figure::PyFigure>()?;
    m.add_function(wrap_pyfunction!(tasks::iterate, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::bifurcation, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::drag, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::two_param, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::basins, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::orbit_diagram, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::walk_gif, m)?)?;
    m.add_function(wrap_pyfunction!(domains::robot, m)?)?;
    m.add_function(wrap_pyfunction!(domains::kinematics, m)?)?;
    m.add_function(wrap_pyfunction!(domains::synthetic_tracks, m)?)?;
    m.add_function(wrap_pyfunction!(kinematics::kinematics_arrays, m)?)?;
    m.add_function(wrap_pyfunction!(domains::train, m)?)?;
    m.add_function(wrap_pyfunction!(domains::rollout, m)?)?;
    m.add_function(wrap_pyfunction!(domains::study, m)?)?;
    m.add_function(wrap_pyfunction!(domains::reproduce, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::defaults, m)?)?;
    m.add_function(wrap_pyfunction!(tasks::_capabilities, m)?)?;
    m.add_class::<explore::PyExplorer>()?;
    m.add_function(wrap_pyfunction!(explore::explore, m)?)?;
    Ok(())
}
