//! The step map (paper eqs. 1-5), its fixed points (eq. 4) and bifurcation diagram (Fig. 3), from
//! `benthic_model::map` and `benthic_analysis`.

use crate::convert::{
    elementwise, impact_name, number, parse_impact, parse_sweep, sweep_name, value_err,
};
use benthic_analysis::continuation::{Branch, ContinuationSettings, SpecialPoint};
use benthic_analysis::diagram::{self, DiagramSettings};
use benthic_analysis::fixed_points::{self as fp, FixedPoint, SearchOptions};
use benthic_analysis::orbit::Parameter;
use benthic_analysis::Stability;
use benthic_model::map::{self as bmap, StepMap};
use benthic_tasks::map::SPEED_MAX as MAX_SPEED;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The post-impact speed map `v_i = |cos d_i| (v_{i-1} + gamma)`, `d_i = 2 alpha0 - v_{i-1} -
/// gamma/2 - pi` (paper eq. 2), with optional fluid drag `kappa` (docs/model.md section 4).
#[pyclass(name = "StepMap", module = "benthic._benthic", frozen, eq)]
#[derive(Clone, PartialEq)]
pub struct PyStepMap {
    pub inner: StepMap,
}

fn stability_name(s: Stability) -> &'static str {
    match s {
        Stability::Stable => "stable",
        Stability::Unstable => "unstable",
        Stability::Neutral => "neutral",
    }
}

pub fn fixed_point_dict<'py>(py: Python<'py>, f: &FixedPoint) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("v", f.v)?;
    d.set_item("multiplier", f.multiplier)?;
    d.set_item("stability", stability_name(f.stability))?;
    d.set_item("family", f.family)?;
    d.set_item("multiplicity", f.multiplicity)?;
    d.set_item("delta", f.delta)?;
    d.set_item("cost_of_transport", f.cost_of_transport)?;
    d.set_item("residual", f.residual)?;
    Ok(d)
}

fn search(map: &StepMap, v_min: f64, v_max: f64, samples: usize) -> PyResult<Vec<FixedPoint>> {
    let options = SearchOptions {
        v_min,
        v_max,
        samples,
    };
    options.validate().map_err(value_err)?;
    Ok(fp::fixed_points(map, options))
}

impl PyStepMap {
    /// The iterate task's settings for this map.
    fn iterate_settings(&self, v0: f64, steps: usize) -> benthic_tasks::iterate::IterateSettings {
        let m = self.inner;
        benthic_tasks::iterate::IterateSettings {
            map: benthic_tasks::map::MapSettings {
                alpha0: m.alpha0,
                kappa: m.kappa,
                sweep: m.sweep,
                impact: m.impact,
            },
            gamma: m.gamma,
            v0,
            steps,
        }
    }
}

/// [`benthic_tasks::map::check_speed`] for [`elementwise`].
fn post_impact_speed(v: f64) -> Result<(), String> {
    benthic_tasks::map::check_speed("v", v)
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[pymethods]
impl PyStepMap {
    /// `StepMap(alpha0, gamma, kappa=0.0, sweep="consistent", impact="magnitude")`.
    #[new]
    #[pyo3(signature = (alpha0, gamma, kappa = 0.0, sweep = "consistent", impact = "magnitude"))]
    fn new(
        #[pyo3(from_py_with = number)] alpha0: f64,
        #[pyo3(from_py_with = number)] gamma: f64,
        #[pyo3(from_py_with = number)] kappa: f64,
        sweep: &str,
        impact: &str,
    ) -> PyResult<Self> {
        let sweep = parse_sweep(sweep).map_err(value_err)?;
        let impact = parse_impact(impact).map_err(value_err)?;
        let inner = StepMap::new(alpha0, gamma, kappa, sweep, impact).map_err(value_err)?;
        Ok(PyStepMap { inner })
    }

    /// Foot placement angle (rad).
    #[getter]
    fn alpha0(&self) -> f64 {
        self.inner.alpha0
    }
    /// Nondimensional torque `gamma = T / (m omega^2 L^2)`.
    #[getter]
    fn gamma(&self) -> f64 {
        self.inner.gamma
    }
    /// Nondimensional drag `kappa = rho Cd A L / (2 m)`.
    #[getter]
    fn kappa(&self) -> f64 {
        self.inner.kappa
    }
    /// Swept-angle model under drag.
    #[getter]
    fn sweep(&self) -> &'static str {
        sweep_name(self.inner.sweep)
    }
    /// Impact rule.
    #[getter]
    fn impact(&self) -> &'static str {
        impact_name(self.inner.impact)
    }

    /// A copy with some parameters changed (validated).
    #[pyo3(signature = (*, alpha0 = None, gamma = None, kappa = None, sweep = None, impact = None))]
    fn replace(
        &self,
        #[pyo3(from_py_with = number)] alpha0: Option<f64>,
        #[pyo3(from_py_with = number)] gamma: Option<f64>,
        #[pyo3(from_py_with = number)] kappa: Option<f64>,
        sweep: Option<&str>,
        impact: Option<&str>,
    ) -> PyResult<Self> {
        let m = self.inner;
        let sweep = sweep.map_or(Ok(m.sweep), parse_sweep).map_err(value_err)?;
        let impact = impact
            .map_or(Ok(m.impact), parse_impact)
            .map_err(value_err)?;
        let inner = StepMap::new(
            alpha0.unwrap_or(m.alpha0),
            gamma.unwrap_or(m.gamma),
            kappa.unwrap_or(m.kappa),
            sweep,
            impact,
        )
        .map_err(value_err)?;
        Ok(PyStepMap { inner })
    }

    /// `P(v)`: the post-impact speed after one stance begun at post-impact speed `v` (float or
    /// array).
    fn next<'py>(&self, py: Python<'py>, v: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        elementwise(py, "v", v, post_impact_speed, |x| self.inner.next(x))
    }

    /// The multiplier `dv_i / dv_{i-1}` (eq. 5), exact (dual numbers); float or array.
    fn multiplier<'py>(
        &self,
        py: Python<'py>,
        v: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        elementwise(py, "v", v, post_impact_speed, |x| self.inner.multiplier(x))
    }

    /// The impact angle `d = 2 alpha0 - s - pi` at the end of a stance begun at `v`.
    fn impact_angle<'py>(
        &self,
        py: Python<'py>,
        v: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        elementwise(py, "v", v, post_impact_speed, |x| {
            self.inner.impact_angle(x)
        })
    }

    /// The value and first derivatives of the map at `v`: `value`, `d_speed`, `d_gamma`,
    /// `d_alpha0`, `d_kappa`.
    fn partials<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] v: f64,
    ) -> PyResult<Bound<'py, PyDict>> {
        post_impact_speed(v).map_err(value_err)?;
        let p = self.inner.partials(v);
        let d = PyDict::new(py);
        d.set_item("value", p.value)?;
        d.set_item("d_speed", p.d_speed)?;
        d.set_item("d_gamma", p.d_gamma)?;
        d.set_item("d_alpha0", p.d_alpha0)?;
        d.set_item("d_kappa", p.d_kappa)?;
        Ok(d)
    }

    /// Post-impact speeds `v_0, v_1, ..., v_steps` (an array of `steps + 1`), through the
    /// library's iterate task (the same limits and messages as `benthic iterate`).
    fn iterate<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] v0: f64,
        #[pyo3(from_py_with = number)] steps: usize,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let s = self.iterate_settings(v0, steps);
        let r = py
            .detach(|| benthic_tasks::iterate::run(&s))
            .map_err(crate::result::task_err)?;
        Ok(r.speeds().into_pyarray(py))
    }

    /// `steps` steps from `v0` with their energy bookkeeping: a dict of arrays (`index`,
    /// `v_start`, `v_pre`, `v_post`, `delta`, `swept_angle`, `ke_start`, `ke_pre`, `ke_post`,
    /// `impact_loss`, `torque_work`, `drag_loss`, `displacement`, `cost_of_transport`).
    fn run<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] v0: f64,
        #[pyo3(from_py_with = number)] steps: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        let s = self.iterate_settings(v0, steps);
        let r = py
            .detach(|| benthic_tasks::iterate::run(&s))
            .map_err(crate::result::task_err)?;
        crate::tasks::records_dict(py, &r.steps)
    }

    /// Every fixed point in `[v_min, v_max]` (see `benthic.fixed_points`).
    #[pyo3(signature = (v_min = 0.0, v_max = 10.0, samples = 4000))]
    fn fixed_points<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] v_min: f64,
        #[pyo3(from_py_with = number)] v_max: f64,
        #[pyo3(from_py_with = number)] samples: usize,
    ) -> PyResult<Bound<'py, PyList>> {
        let fps = search(&self.inner, v_min, v_max, samples)?;
        let items = fps
            .iter()
            .map(|f| fixed_point_dict(py, f))
            .collect::<PyResult<Vec<_>>>()?;
        PyList::new(py, items)
    }

    fn __repr__(&self) -> String {
        let m = self.inner;
        format!(
            "StepMap(alpha0={}, gamma={}, kappa={}, sweep={:?}, impact={:?})",
            m.alpha0,
            m.gamma,
            m.kappa,
            sweep_name(m.sweep),
            impact_name(m.impact)
        )
    }
}

/// The zero-cost gaits at `gamma = 0`, `v = 2 alpha0 - n pi` in `(0, v_max]`, as `(n, v)` pairs.
#[pyfunction]
#[pyo3(signature = (alpha0, v_max = 10.0))]
pub fn zero_cost_gaits(
    #[pyo3(from_py_with = number)] alpha0: f64,
    #[pyo3(from_py_with = number)] v_max: f64,
) -> PyResult<Vec<(i64, f64)>> {
    benthic_model::params::validate_alpha0(alpha0).map_err(value_err)?;
    // One gait per pi of speed: the speed limit of `benthic fixed-points` bounds the list.
    benthic_tasks::check_range("v_max", v_max, 0.0, MAX_SPEED).map_err(crate::result::task_err)?;
    Ok(bmap::zero_cost_gaits(alpha0, v_max))
}

fn parse_parameter(s: &str) -> PyResult<Parameter> {
    match s {
        "gamma" => Ok(Parameter::Gamma),
        "alpha0" => Ok(Parameter::Alpha0),
        "kappa" => Ok(Parameter::Kappa),
        _ => Err(value_err(format!(
            "invalid parameter = {s:?}: expected \"gamma\", \"alpha0\" or \"kappa\""
        ))),
    }
}

pub fn special_dict<'py>(
    py: Python<'py>,
    branch: usize,
    p: &SpecialPoint,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("branch", branch)?;
    let kind = serde_name(&p.kind);
    d.set_item("kind", kind)?;
    d.set_item("label", p.kind.label())?;
    d.set_item("param", p.param)?;
    d.set_item("v", p.v)?;
    d.set_item("orbit", p.orbit.clone().into_pyarray(py))?;
    d.set_item("multiplier", p.multiplier)?;
    d.set_item("period", p.period)?;
    d.set_item("param_tolerance", p.param_tolerance)?;
    d.set_item("v_tolerance", p.v_tolerance)?;
    Ok(d)
}

/// The name serde gives an enum variant (the names of the CLI's JSON).
fn serde_name<T: serde::Serialize + std::fmt::Debug>(x: &T) -> String {
    match serde_json::to_value(x) {
        Ok(serde_json::Value::String(s)) => s,
        _ => format!("{x:?}"),
    }
}

pub fn branch_dict<'py>(py: Python<'py>, index: usize, b: &Branch) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let n = b.points.len();
    d.set_item("period", b.period)?;
    d.set_item(
        "param",
        b.points
            .iter()
            .map(|p| p.param)
            .collect::<Vec<_>>()
            .into_pyarray(py),
    )?;
    d.set_item(
        "v",
        b.points
            .iter()
            .map(|p| p.orbit[0])
            .collect::<Vec<_>>()
            .into_pyarray(py),
    )?;
    let mut orbit = Array2::<f64>::zeros((n, b.period));
    for (i, p) in b.points.iter().enumerate() {
        for (j, v) in p.orbit.iter().enumerate().take(b.period) {
            orbit[[i, j]] = *v;
        }
    }
    d.set_item("orbit", orbit.into_pyarray(py))?;
    d.set_item(
        "multiplier",
        b.points
            .iter()
            .map(|p| p.multiplier)
            .collect::<Vec<_>>()
            .into_pyarray(py),
    )?;
    d.set_item(
        "stable",
        b.points
            .iter()
            .map(|p| p.stability.is_stable())
            .collect::<Vec<_>>()
            .into_pyarray(py),
    )?;
    d.set_item("ends", (serde_name(&b.ends.0), serde_name(&b.ends.1)))?;
    let sp = b
        .special_points
        .iter()
        .map(|p| special_dict(py, index, p))
        .collect::<PyResult<Vec<_>>>()?;
    d.set_item("special_points", PyList::new(py, sp)?)?;
    Ok(d)
}

/// The bifurcation diagram (Fig. 3) of the map at `(alpha0, gamma, kappa)` in one parameter
/// (`"gamma"`, `"alpha0"` or `"kappa"`; the map's own value of it is irrelevant): every fixed-point
/// family, and period-doubled branches up to `max_period`, by pseudo-arclength continuation, with
/// folds, period doublings and kinks refined by bisection.
///
/// Returns a dict: `parameter`, `alpha0`, `gamma`, `kappa`, `branches` (each a dict with `period`,
/// `param`, `v`, `orbit` (n x period), `multiplier`, `stable` arrays, `ends` and its
/// `special_points`) and `special_points` (all of them, each with `branch`, `kind` (`"fold"`,
/// `"zero_cost_fold"`, `"branch_point"`, `"period_doubling"`, `"kink"`), `label`, `param`, `v`,
/// `orbit`, `multiplier`, `period`, `param_tolerance`, `v_tolerance`).
#[pyfunction]
#[pyo3(signature = (alpha0 = 2.25, gamma = 0.0, *, kappa = 0.0, sweep = "consistent", impact = "magnitude", parameter = "gamma", p_min = None, p_max = None, v_min = 0.0, v_max = 3.0, max_period = 2, seeds = 16, h_init = 0.005, h_max = 0.02, max_points = 50_000))]
#[allow(clippy::too_many_arguments)]
pub fn bifurcation_diagram<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = number)] alpha0: f64,
    #[pyo3(from_py_with = number)] gamma: f64,
    #[pyo3(from_py_with = number)] kappa: f64,
    sweep: &str,
    impact: &str,
    parameter: &str,
    #[pyo3(from_py_with = number)] p_min: Option<f64>,
    #[pyo3(from_py_with = number)] p_max: Option<f64>,
    #[pyo3(from_py_with = number)] v_min: f64,
    #[pyo3(from_py_with = number)] v_max: f64,
    #[pyo3(from_py_with = number)] max_period: usize,
    #[pyo3(from_py_with = number)] seeds: usize,
    #[pyo3(from_py_with = number)] h_init: f64,
    #[pyo3(from_py_with = number)] h_max: f64,
    #[pyo3(from_py_with = number)] max_points: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let map = PyStepMap::new(alpha0, gamma, kappa, sweep, impact)?.inner;
    let param = parse_parameter(parameter)?;
    // The CLI's ranges (`benthic bifurcation`); kappa, which only Python continues here, up to 1.
    let task = benthic_tasks::bifurcation::BifurcationSettings::default();
    let (lo, hi) = match param {
        Parameter::Gamma => (0.0, task.gamma_max()),
        Parameter::Alpha0 => (task.alpha0_range()[0], task.alpha0_range()[1]),
        Parameter::Kappa => (0.0, 1.0),
    };
    let (p_min, p_max) = (p_min.unwrap_or(lo), p_max.unwrap_or(hi));
    let settings = DiagramSettings {
        parameter: param,
        continuation: ContinuationSettings {
            p_min,
            p_max,
            v_min,
            v_max,
            h_init,
            h_max,
            max_points,
            ..ContinuationSettings::default()
        },
        max_period,
        seeds,
    };
    let dia = py
        .detach(|| diagram::bifurcation_diagram(&map, &settings))
        .map_err(value_err)?;
    let out = PyDict::new(py);
    out.set_item("parameter", param.name())?;
    out.set_item("alpha0", map.alpha0)?;
    out.set_item("gamma", map.gamma)?;
    out.set_item("kappa", map.kappa)?;
    let branches = dia
        .branches
        .iter()
        .enumerate()
        .map(|(i, b)| branch_dict(py, i, b))
        .collect::<PyResult<Vec<_>>>()?;
    out.set_item("branches", PyList::new(py, branches)?)?;
    let sp = dia
        .special_points()
        .iter()
        .map(|p| special_dict(py, p.branch, &p.point))
        .collect::<PyResult<Vec<_>>>()?;
    out.set_item("special_points", PyList::new(py, sp)?)?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use benthic_analysis::continuation::{BranchEnd, SpecialKind};

    #[test]
    fn serde_names_match_the_cli_json() {
        // The CLI's JSON uses serde's snake_case names; the Python dicts must use the same ones.
        assert_eq!(serde_name(&SpecialKind::ZeroCostFold), "zero_cost_fold");
        assert_eq!(serde_name(&SpecialKind::PeriodDoubling), "period_doubling");
        assert_eq!(serde_name(&SpecialKind::Fold), "fold");
        assert_eq!(serde_name(&BranchEnd::StepTooSmall), "step_too_small");
        assert_eq!(serde_name(&BranchEnd::ParameterBound), "parameter_bound");
    }
}
