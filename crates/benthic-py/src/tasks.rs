//! One Python function per CLI subcommand, over the same `benthic-tasks` run function: keywords ->
//! the task's settings (serde) -> `run` (GIL released) -> a [`PyTaskResult`] whose summary is
//! `benthic-report`'s (the CLI's `--json`), whose files are `benthic-report`'s `write_outputs` and
//! whose figures are `benthic-figures`' recipes. Nothing here computes, validates or draws.

use crate::analysis::{branch_dict, fixed_point_dict, special_dict};
use crate::convert::number;
use crate::figure::{render, PyFigure};
use crate::interrupt;
use crate::result::{task_err, PyProgress, PyTaskResult};
use crate::settings::{kwargs_val, to_py, Val};
use crate::walker::{footfalls, samples_dict, stances_dict, PyWalker};
use benthic_analysis::diagram::Diagram;
use benthic_figures::style::SIZE;
use benthic_io::Written;
use benthic_tasks as t;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::path::Path;
use std::sync::Arc;

/// A float64 array from an iterator.
pub fn arr<'py>(py: Python<'py>, it: impl IntoIterator<Item = f64>) -> Bound<'py, PyArray1<f64>> {
    it.into_iter().collect::<Vec<_>>().into_pyarray(py)
}

/// A `(rows, cols)` array of `f(i)` over a row-major grid.
fn grid<'py, T: numpy::Element + Copy>(
    py: Python<'py>,
    rows: usize,
    cols: usize,
    f: impl Fn(usize) -> T,
) -> Bound<'py, numpy::PyArray2<T>> {
    Array2::from_shape_fn((rows, cols), |(i, j)| f(i * cols + j)).into_pyarray(py)
}

/// The branches and special points of a diagram as Python values.
fn diagram_data<'py>(py: Python<'py>, d: &Diagram, data: &Bound<'py, PyDict>) -> PyResult<()> {
    let branches = d
        .branches
        .iter()
        .enumerate()
        .map(|(i, b)| branch_dict(py, i, b))
        .collect::<PyResult<Vec<_>>>()?;
    data.set_item("parameter", d.parameter.name())?;
    data.set_item("branches", PyList::new(py, branches)?)?;
    let sp = d
        .special_points()
        .iter()
        .map(|p| special_dict(py, p.branch, &p.point))
        .collect::<PyResult<Vec<_>>>()?;
    data.set_item("special_points", PyList::new(py, sp)?)?;
    Ok(())
}

/// The settings `T` from the keywords with some defaults given positionally.
pub fn settings_with<T: serde::de::DeserializeOwned + serde::Serialize + Default>(
    what: &str,
    given: Vec<(&str, Val)>,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<T> {
    let Val::Map(mut m) = kwargs_val(kwargs)? else {
        unreachable!("keywords are a map")
    };
    // Python refuses a keyword that repeats a positional argument: no key is here twice.
    m.extend(given.into_iter().map(|(k, v)| (k.to_string(), v)));
    crate::settings::settings_from_val(what, Val::Map(m))
}

/// Every fixed point of the step map at one torque, slowest first (`benthic fixed-points`): a
/// list of dicts with the fields of `benthic fixed-points --json`'s `fixed_points`: `v`,
/// `multiplier`, `stability`, `family`, `multiplicity`, `delta`, `cost_of_transport`,
/// `residual`. Keywords: the settings of `benthic_tasks::fixed_points` (`kappa`, `sweep`,
/// `impact`, `v_min`, `v_max`); `samples` is the search grid (the CLI's is 4000).
#[pyfunction]
#[pyo3(signature = (alpha0 = None, gamma = None, *, samples = 4000, **settings))]
pub fn fixed_points<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = number)] alpha0: Option<f64>,
    #[pyo3(from_py_with = number)] gamma: Option<f64>,
    #[pyo3(from_py_with = number)] samples: usize,
    settings: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyList>> {
    let mut given = Vec::new();
    if let Some(a) = alpha0 {
        given.push(("alpha0", Val::Float(a)));
    }
    if let Some(g) = gamma {
        given.push(("gamma", Val::Float(g)));
    }
    given.push(("samples", Val::UInt(samples as u64)));
    let s: t::fixed_points::FixedPointSettings = settings_with("fixed_points", given, settings)?;
    let fps = py
        .detach(|| t::fixed_points::run(&s))
        .map_err(task_err)?
        .fixed_points;
    let items = fps
        .iter()
        .map(|f| fixed_point_dict(py, f))
        .collect::<PyResult<Vec<_>>>()?;
    PyList::new(py, items)
}

/// The columns of step records as arrays.
pub fn records_dict<'py>(
    py: Python<'py>,
    recs: &[benthic_model::map::StepRecord],
) -> PyResult<Bound<'py, PyDict>> {
    use benthic_model::map::StepRecord;
    let d = PyDict::new(py);
    d.set_item(
        "index",
        recs.iter()
            .map(|r| r.index as i64)
            .collect::<Vec<_>>()
            .into_pyarray(py),
    )?;
    type Get = fn(&StepRecord) -> f64;
    let cols: [(&str, Get); 13] = [
        ("v_start", |r| r.v_start),
        ("v_pre", |r| r.v_pre),
        ("v_post", |r| r.v_post),
        ("delta", |r| r.delta),
        ("swept_angle", |r| r.swept_angle),
        ("ke_start", |r| r.ke_start),
        ("ke_pre", |r| r.ke_pre),
        ("ke_post", |r| r.ke_post),
        ("impact_loss", |r| r.impact_loss),
        ("torque_work", |r| r.torque_work),
        ("drag_loss", |r| r.drag_loss),
        ("displacement", |r| r.displacement),
        ("cost_of_transport", |r| r.cost_of_transport),
    ];
    for (name, get) in cols {
        d.set_item(name, arr(py, recs.iter().map(get)))?;
    }
    Ok(d)
}

/// The step map iterated from `v0` (`benthic iterate`). Keywords: `alpha0`, `gamma`, `v0`,
/// `steps`, `kappa`, `sweep`, `impact`. Series: `speeds` (`v_0 .. v_steps`) and `steps` (a dict
/// of arrays, one entry per step: `v_start`, `v_pre`, `v_post`, `impact_loss`, ...).
#[pyfunction]
#[pyo3(signature = (**settings))]
pub fn iterate(py: Python<'_>, settings: Option<&Bound<'_, PyDict>>) -> PyResult<PyTaskResult> {
    let s: t::iterate::IterateSettings = crate::settings::settings("iterate", settings)?;
    let r = Arc::new(py.detach(|| t::iterate::run(&s)).map_err(task_err)?);
    let speeds = r.speeds();
    let summary = benthic_report::maps::iterate_json(&r);
    let data = PyDict::new(py);
    data.set_item("speeds", speeds.into_pyarray(py))?;
    data.set_item("steps", records_dict(py, &r.steps)?)?;
    PyTaskResult::new("iterate", &s, summary, data, r)
}

/// The one-parameter bifurcation diagram (`benthic bifurcation`, Fig. 3). Keywords: the map
/// (`alpha0`, `kappa`, `sweep`, `impact`), `param` (`"gamma"` or `"alpha0"`), `gamma_max`,
/// `gamma`, `range`, `v_max`, `max_period`. Series: `branches` (dicts of arrays: `param`, `v`,
/// `orbit`, `multiplier`, `stable`) and `special_points`. Figure: `"bifurcation"`.
#[pyfunction]
#[pyo3(signature = (**settings))]
pub fn bifurcation(py: Python<'_>, settings: Option<&Bound<'_, PyDict>>) -> PyResult<PyTaskResult> {
    let s: t::bifurcation::BifurcationSettings =
        crate::settings::settings("bifurcation", settings)?;
    let d = Arc::new(py.detach(|| t::bifurcation::run(&s)).map_err(task_err)?);
    let data = PyDict::new(py);
    diagram_data(py, &d, &data)?;
    let summary = benthic_report::bifurcation::summary_json(&d, &Written::default());
    let v_max = s.v_max;
    let fig = diagram_figure(d.clone(), v_max);
    let dd = d.clone();
    Ok(PyTaskResult::new("bifurcation", &s, summary, data, d)?
        .with_save(Arc::new(move |dir: &Path, _| {
            let fig = benthic_figures::bifurcation::DiagramFigure::new(&dd, v_max);
            benthic_report::bifurcation::write_outputs(&dd, dir, &fig)
        }))
        .with_figure(fig))
}

/// The Fig. 3 figure of a diagram.
pub fn diagram_figure(d: Arc<Diagram>, v_max: f64) -> PyFigure {
    PyFigure::new(
        "bifurcation",
        SIZE,
        Arc::new(move |f, size| {
            render(
                &benthic_figures::bifurcation::DiagramFigure::new(&d, v_max),
                f,
                size,
            )
        }),
    )
}

/// The planar walker in motion (`benthic simulate`). Keywords: the settings of
/// `benthic_tasks::simulate` (`alpha0`, `gamma`, `v0`, `steps`, `first_leg`, `inertia_ratio`,
/// `decouple`, `kappa`, `mass`, `leg_length`, `frequency`, `torque`, `samples_per_step`).
/// Series: the time series (`time`, `x`, `y`, `vx`, `vy`, `heading`, `stance_leg`, `alpha_left`,
/// `alpha_right`, `foot_x`, `foot_y`, `kinetic_energy`, `rotational_energy`, `torque_work`),
/// `footfalls` `(n, 2)`, `stances` (a dict of arrays), `walker` (a `benthic.Walker`). Figures:
/// `"trajectory"`, `"leg_angles"`, `"energy"`, `"snapshots"`; `benthic.figures.walk_gif(r)`.
#[pyfunction]
#[pyo3(signature = (**settings))]
pub fn simulate(py: Python<'_>, settings: Option<&Bound<'_, PyDict>>) -> PyResult<PyTaskResult> {
    use benthic_figures::simulate::{
        EnergyFigure, LegAngleFigure, SnapshotFigure, TrajectoryFigure,
    };
    let s: t::simulate::SimulateSettings = crate::settings::settings("simulate", settings)?;
    let sim = Arc::new(py.detach(|| t::simulate::run(&s)).map_err(task_err)?);
    let summary = benthic_report::simulate::summary_json(&sim);
    let data = samples_dict(py, &sim.samples)?;
    data.set_item("footfalls", footfalls(py, &sim.walker.stances))?;
    data.set_item("stances", stances_dict(py, &sim.walker.stances)?)?;
    data.set_item(
        "walker",
        PyWalker::of(sim.walker.clone()).into_pyobject(py)?,
    )?;
    let (a, b, c, e, sv) = (
        sim.clone(),
        sim.clone(),
        sim.clone(),
        sim.clone(),
        sim.clone(),
    );
    let n = sim.samples.len();
    let frames: Vec<usize> = (0..4).map(|k| k * (n - 1) / 3).collect();
    Ok(PyTaskResult::new("simulate", &s, summary, data, sim)?
        .with_save(Arc::new(move |dir: &Path, gif| {
            benthic_report::simulate::write_outputs(&sv, dir, gif)
        }))
        .with_figure(PyFigure::new(
            "trajectory",
            SIZE,
            Arc::new(move |f, size| {
                render(
                    &TrajectoryFigure::of(&a, "centre of mass and footfalls"),
                    f,
                    size,
                )
            }),
        ))
        .with_figure(PyFigure::new(
            "leg_angles",
            SIZE,
            Arc::new(move |f, size| render(&LegAngleFigure::of(&b), f, size)),
        ))
        .with_figure(PyFigure::new(
            "energy",
            SIZE,
            Arc::new(move |f, size| render(&EnergyFigure::of(&c), f, size)),
        ))
        .with_figure(PyFigure::new(
            "snapshots",
            (1400, 560),
            Arc::new(move |f, size| {
                let fig = SnapshotFigure {
                    sim: &e,
                    frames: frames.clone(),
                    title: "snapshots".into(),
                };
                render(&fig, f, size)
            }),
        )))
}

/// The walk of a `simulate` result as an animated GIF (bytes): `walk.gif` of `benthic simulate`.
#[pyfunction]
pub fn walk_gif<'py>(
    py: Python<'py>,
    result: &PyTaskResult,
) -> PyResult<Bound<'py, pyo3::types::PyBytes>> {
    let sim = result.inner::<t::simulate::Simulation>().ok_or_else(|| {
        crate::convert::value_err(format!(
            "invalid result of {}: walk_gif needs a benthic.simulate(...) result",
            result.kind
        ))
    })?;
    let bytes = py
        .detach(|| benthic_figures::simulate::walk_gif(&sim))
        .map_err(crate::convert::value_err)?;
    Ok(pyo3::types::PyBytes::new(py, &bytes))
}

/// Fluid drag (`benthic drag`, Fig. S2): one bifurcation diagram per drag value and the critical
/// drag; with `critical=True` only the critical drag (`benthic drag --critical`; the diagrams'
/// `cd`, `kappa`, `gamma_max` and `v_max` are then refused, as there). Keywords: the
/// settings of `benthic_tasks::drag` (`cd`, `kappa`, `rho`, `area`, `mass`, `leg_length`,
/// `alpha0`, `sweep`, `gamma_max`, `v_max`). `progress(done, total, message)` is called per
/// diagram. Series: `cases` (per drag value: `cd`, `kappa`, `branches`, `special_points`).
/// Figure: `"fig_s2"`.
#[pyfunction]
#[pyo3(signature = (*, critical = false, progress = None, **settings))]
pub fn drag(
    py: Python<'_>,
    critical: bool,
    progress: Option<Bound<'_, PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    let s: t::drag::DragSettings = crate::settings::settings("drag", settings)?;
    s.validate().map_err(task_err)?;
    if critical {
        let c = Arc::new(py.detach(|| t::drag::critical(&s)).map_err(task_err)?);
        let summary = benthic_report::drag::critical_json(&c);
        let cc = c.clone();
        return Ok(
            PyTaskResult::new("drag", &s, summary, PyDict::new(py), c)?.with_save(Arc::new(
                move |dir: &Path, _| benthic_report::drag::write_critical(&cc, dir),
            )),
        );
    }
    let progress = PyProgress::new(progress)?;
    let r = interrupt::detach(py, || t::drag::run_with(&s, &progress))?
        .outcome(py, progress, task_err)?;
    let r = Arc::new(r);
    let summary = benthic_report::drag::summary_json(&r);
    let data = PyDict::new(py);
    let cases = r
        .cases
        .iter()
        .map(|c| {
            let d = PyDict::new(py);
            d.set_item("cd", c.cd)?;
            d.set_item("kappa", c.kappa)?;
            diagram_data(py, &c.diagram, &d)?;
            Ok(d)
        })
        .collect::<PyResult<Vec<_>>>()?;
    data.set_item("cases", PyList::new(py, cases)?)?;
    let (rf, rs) = (r.clone(), r.clone());
    let size = benthic_figures::drag::PanelFigure::of(&r).pixels();
    Ok(PyTaskResult::new("drag", &s, summary, data, r)?
        .with_save(Arc::new(move |dir: &Path, _| {
            benthic_report::drag::write_outputs(&rs, dir)
        }))
        .with_figure(PyFigure::new(
            "fig_s2",
            size,
            Arc::new(move |f, size| render(&benthic_figures::drag::PanelFigure::of(&rf), f, size)),
        )))
}

/// Fold and period-doubling curves in two parameters with a regime map (`benthic two-param`).
/// Keywords: `plane` (`"gamma-alpha0"` or `"gamma-kappa"`), `alpha0`, `kappa`, `sweep`,
/// `gamma_range`, `range`, `grid` (`[nx, ny]`), `v0`, `v_max`, `max_period`; `progress` as in
/// `drag`. Series: `gamma` (nx), `second` (ny), the regime grids `fixed_points`,
/// `stable_fixed_points`, `period` (`(ny, nx)`) and `regime` (names, rows of lists), `curves`
/// (dicts: `kind`, `period`, `gamma`, `second`, `orbit` (list of arrays), `events`). Figure:
/// `"two_param"`.
#[pyfunction]
#[pyo3(signature = (*, progress = None, **settings))]
pub fn two_param(
    py: Python<'_>,
    progress: Option<Bound<'_, PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    let s: t::two_param::TwoParamSettings = crate::settings::settings("two_param", settings)?;
    let progress = PyProgress::new(progress)?;
    let t = interrupt::detach(py, || t::two_param::run_with(&s, &progress))?
        .outcome(py, progress, task_err)?;
    let t = Arc::new(t);
    let summary = benthic_report::two_param::summary_json(&t);
    let data = PyDict::new(py);
    let (nx, ny) = (t.xs.len(), t.ys.len());
    data.set_item("second_parameter", t.second.name())?;
    data.set_item("gamma", arr(py, t.xs.iter().copied()))?;
    data.set_item("second", arr(py, t.ys.iter().copied()))?;
    data.set_item(
        "fixed_points",
        grid(py, ny, nx, |i| t.cells[i].fixed_points),
    )?;
    data.set_item(
        "stable_fixed_points",
        grid(py, ny, nx, |i| t.cells[i].stable_fixed_points),
    )?;
    data.set_item("period", grid(py, ny, nx, |i| t.cells[i].period))?;
    let names: Vec<Vec<String>> = (0..ny)
        .map(|r| {
            (0..nx)
                .map(|c| benthic_report::two_param::regime_name(t.cells[r * nx + c].regime()))
                .collect()
        })
        .collect();
    data.set_item("regime", names)?;
    let curves = t
        .curves
        .iter()
        .map(|c| {
            let d = PyDict::new(py);
            d.set_item("kind", to_py(py, &c.kind)?)?;
            d.set_item("period", c.period)?;
            d.set_item("gamma", arr(py, c.points.iter().map(|p| p.a)))?;
            d.set_item("second", arr(py, c.points.iter().map(|p| p.b)))?;
            let orbit = c
                .points
                .iter()
                .map(|p| p.orbit.clone().into_pyarray(py))
                .collect::<Vec<_>>();
            d.set_item("orbit", orbit)?;
            d.set_item("events", to_py(py, &c.events)?)?;
            Ok(d)
        })
        .collect::<PyResult<Vec<_>>>()?;
    data.set_item("curves", PyList::new(py, curves)?)?;
    let (tf, ts) = (t.clone(), t.clone());
    Ok(PyTaskResult::new("two_param", &s, summary, data, t)?
        .with_save(Arc::new(move |dir: &Path, _| {
            benthic_report::two_param::write_outputs(&ts, dir)
        }))
        .with_figure(PyFigure::new(
            "two_param",
            (1000, 720),
            Arc::new(move |f, size| {
                render(&benthic_figures::two_param::RegimeFigure::new(&tf), f, size)
            }),
        )))
}

/// Basins of the slow and fast gaits over (gamma, initial speed) and the threshold between them
/// (`benthic basins`). Keywords: the map, `gamma`, `gamma_range`, `v0_range`, `grid`
/// (`[ng, nv]`), `max_steps`, `tol`. Series: `gamma` (ng), `v0` (nv), the cell grids `outcome`
/// (names, rows of lists), `period`, `steps`, `final_speed` (`(ng, nv)`), `thresholds` (a dict of
/// arrays `gamma`, `slow`, `unstable`, `fast`). Figure: `"basins"`.
#[pyfunction]
#[pyo3(signature = (**settings))]
pub fn basins(py: Python<'_>, settings: Option<&Bound<'_, PyDict>>) -> PyResult<PyTaskResult> {
    let s: t::basins::BasinsSettings = crate::settings::settings("basins", settings)?;
    let r = interrupt::detach(py, || t::basins::run(&s))?.outcome(
        py,
        PyProgress::new(None)?,
        task_err,
    )?;
    let r = Arc::new(r);
    let summary = benthic_report::basins::summary_json(&r);
    let data = PyDict::new(py);
    let (ng, nv) = (r.gammas.len(), r.v0s.len());
    data.set_item("gamma", arr(py, r.gammas.iter().copied()))?;
    data.set_item("v0", arr(py, r.v0s.iter().copied()))?;
    let outcome: Vec<Vec<String>> = (0..ng)
        .map(|i| {
            (0..nv)
                .map(|j| r.cells[i * nv + j].outcome.to_string())
                .collect()
        })
        .collect();
    data.set_item("outcome", outcome)?;
    data.set_item("period", grid(py, ng, nv, |i| r.cells[i].period))?;
    data.set_item("steps", grid(py, ng, nv, |i| r.cells[i].steps))?;
    data.set_item("final_speed", grid(py, ng, nv, |i| r.cells[i].final_speed))?;
    let th = PyDict::new(py);
    th.set_item("gamma", arr(py, r.thresholds.iter().map(|t| t.gamma)))?;
    th.set_item("slow", arr(py, r.thresholds.iter().map(|t| t.slow)))?;
    th.set_item("unstable", arr(py, r.thresholds.iter().map(|t| t.unstable)))?;
    th.set_item("fast", arr(py, r.thresholds.iter().map(|t| t.fast)))?;
    data.set_item("thresholds", th)?;
    let (rf, rs) = (r.clone(), r.clone());
    Ok(PyTaskResult::new("basins", &s, summary, data, r)?
        .with_save(Arc::new(move |dir: &Path, _| {
            benthic_report::basins::write_outputs(&rs, dir)
        }))
        .with_figure(PyFigure::new(
            "basins",
            (1400, 640),
            Arc::new(move |f, size| {
                render(&benthic_figures::basins::BasinFigure { r: &rf }, f, size)
            }),
        )))
}

/// The orbit diagram: the attractor over gamma, Lyapunov exponents and the period-doubling
/// cascade (`benthic orbit-diagram`). Keywords: the map, `gamma_range`, `columns`, `v0`,
/// `transient`, `samples`, `max_period`; `progress` as in `drag`. Series: `gamma`, `lyapunov`,
/// `period` (0: aperiodic) per column, `points` (a list of arrays, one per column) and the
/// flattened scatter `points_gamma`, `points_v`. Figure: `"orbit_diagram"`.
#[pyfunction]
#[pyo3(signature = (*, progress = None, **settings))]
pub fn orbit_diagram(
    py: Python<'_>,
    progress: Option<Bound<'_, PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    let s: t::orbit_diagram::OrbitDiagramSettings =
        crate::settings::settings("orbit_diagram", settings)?;
    let progress = PyProgress::new(progress)?;
    let r = interrupt::detach(py, || t::orbit_diagram::run_with(&s, &progress))?
        .outcome(py, progress, task_err)?;
    let r = Arc::new(r);
    let summary = benthic_report::orbit_diagram::summary_json(&r);
    let data = PyDict::new(py);
    let cols = &r.columns;
    data.set_item("gamma", arr(py, cols.iter().map(|c| c.gamma)))?;
    data.set_item(
        "lyapunov",
        arr(py, cols.iter().map(|c| c.attractor.lyapunov)),
    )?;
    data.set_item(
        "period",
        cols.iter()
            .map(|c| c.attractor.period.unwrap_or(0) as i64)
            .collect::<Vec<_>>()
            .into_pyarray(py),
    )?;
    data.set_item(
        "points",
        cols.iter()
            .map(|c| c.attractor.points.clone().into_pyarray(py))
            .collect::<Vec<_>>(),
    )?;
    data.set_item(
        "points_gamma",
        arr(
            py,
            cols.iter()
                .flat_map(|c| c.attractor.points.iter().map(move |_| c.gamma)),
        ),
    )?;
    data.set_item(
        "points_v",
        arr(
            py,
            cols.iter().flat_map(|c| c.attractor.points.iter().copied()),
        ),
    )?;
    let (rf, rs) = (r.clone(), r.clone());
    Ok(PyTaskResult::new("orbit_diagram", &s, summary, data, r)?
        .with_save(Arc::new(move |dir: &Path, _| {
            benthic_report::orbit_diagram::write_outputs(&rs, dir)
        }))
        .with_figure(PyFigure::new(
            "orbit_diagram",
            (1000, 900),
            Arc::new(move |f, size| {
                render(
                    &benthic_figures::orbit_diagram::OrbitFigure { r: &rf },
                    f,
                    size,
                )
            }),
        )))
}

/// The table of capabilities (`benthic_tasks::capabilities`): dicts with `cli`, `python`, `what`.
#[pyfunction]
pub fn _capabilities(py: Python<'_>) -> PyResult<Bound<'_, PyList>> {
    let rows = benthic_tasks::capabilities::CAPABILITIES
        .iter()
        .map(|c| {
            let d = PyDict::new(py);
            d.set_item("cli", c.cli)?;
            d.set_item("python", c.python)?;
            d.set_item("what", c.what)?;
            Ok(d)
        })
        .collect::<PyResult<Vec<_>>>()?;
    PyList::new(py, rows)
}

/// The default settings of a capability as keywords (`benthic.defaults("bifurcation")`).
#[pyfunction]
pub fn defaults<'py>(py: Python<'py>, capability: &str) -> PyResult<Bound<'py, PyAny>> {
    macro_rules! of {
        ($t:ty) => {
            crate::settings::settings_dict(py, &<$t>::default())
        };
    }
    match capability.replace('-', "_").as_str() {
        "fixed_points" => of!(t::fixed_points::FixedPointSettings),
        "iterate" => of!(t::iterate::IterateSettings),
        "bifurcation" => of!(t::bifurcation::BifurcationSettings),
        "simulate" => of!(t::simulate::SimulateSettings),
        "drag" => of!(t::drag::DragSettings),
        "two_param" => of!(t::two_param::TwoParamSettings),
        "basins" => of!(t::basins::BasinsSettings),
        "orbit_diagram" => of!(t::orbit_diagram::OrbitDiagramSettings),
        "robot" => of!(t::robot::RobotSettings),
        "train" => of!(t::train::TrainSettings),
        "kinematics" => of!(t::kinematics::KinematicsSettings),
        "study" | "sweep" => of!(t::study::StudySettings),
        "rollout" => Err(crate::convert::value_err(
            "invalid capability = \"rollout\": it has no defaults (it replays a policy file or a list of commands)",
        )),
        other => Err(crate::convert::value_err(format!(
            "invalid capability = {other:?}: expected fixed_points, iterate, bifurcation, simulate, drag, two_param, basins, orbit_diagram, robot, train, kinematics or study"
        ))),
    }
}
