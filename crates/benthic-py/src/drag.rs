//! Fluid drag (paper eqs. 6-7, supplementary Fig. S2, docs/model.md section 4): a body's `kappa`
//! (`benthic_model::drag`), the stance in closed form with drag (`benthic_model::stance`) and the
//! critical drag where bistability vanishes (`benthic_analysis::critical`).

use crate::convert::{as_f64_array, elementwise, number, parse_sweep, scalar_bool, value_err};
use benthic_model::drag::DragBody;
use benthic_model::stance::motion_with_sweep;
use numpy::{IntoPyArray, PyArrayDyn};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A body moving through a fluid, in SI units: `kappa = rho Cd A L / (2 m)`. The defaults are the
/// juvenile little skate of `benthic_model::drag` (seawater, `Cd = 0.5`, `A = 4 cm^2`,
/// `m = 12 g`, `L = 1.15 cm`).
#[pyclass(name = "DragBody", module = "benthic._benthic", frozen)]
#[derive(Clone)]
pub struct PyDragBody {
    pub inner: DragBody,
}

#[pymethods]
impl PyDragBody {
    /// `DragBody(rho=1025, cd=0.5, area=4e-4, mass=0.012, leg_length=0.0115)` (SI units).
    #[new]
    #[pyo3(signature = (*, rho = benthic_model::drag::SEAWATER_DENSITY, cd = benthic_model::drag::SPHERE_CD, area = benthic_model::drag::SKATE_FRONTAL_AREA, mass = benthic_model::drag::SKATE_MASS, leg_length = benthic_model::drag::SKATE_LEG_LENGTH))]
    fn new(
        #[pyo3(from_py_with = number)] rho: f64,
        #[pyo3(from_py_with = number)] cd: f64,
        #[pyo3(from_py_with = number)] area: f64,
        #[pyo3(from_py_with = number)] mass: f64,
        #[pyo3(from_py_with = number)] leg_length: f64,
    ) -> PyResult<Self> {
        Ok(PyDragBody {
            inner: benthic_tasks::drag::checked_body(rho, cd, area, mass, leg_length)
                .map_err(crate::result::task_err)?,
        })
    }

    /// Fluid density (kg/m^3).
    #[getter]
    fn rho(&self) -> f64 {
        self.inner.fluid_density
    }
    /// Drag coefficient.
    #[getter]
    fn cd(&self) -> f64 {
        self.inner.drag_coefficient
    }
    /// Frontal area (m^2).
    #[getter]
    fn area(&self) -> f64 {
        self.inner.frontal_area
    }
    /// Mass (kg).
    #[getter]
    fn mass(&self) -> f64 {
        self.inner.mass
    }
    /// Leg length (m).
    #[getter]
    fn leg_length(&self) -> f64 {
        self.inner.leg_length
    }
    /// `kappa = rho Cd A L / (2 m)`.
    #[getter]
    fn kappa(&self) -> f64 {
        self.inner.kappa()
    }
    /// `rho A L / (2 m)`: `kappa` per unit `Cd`.
    #[getter]
    fn kappa_per_cd(&self) -> f64 {
        self.inner.kappa_per_cd()
    }

    /// The same body with another drag coefficient.
    fn with_cd(&self, #[pyo3(from_py_with = number)] cd: f64) -> PyResult<Self> {
        let b = self.inner;
        Self::new(b.fluid_density, cd, b.frontal_area, b.mass, b.leg_length)
    }

    /// The drag coefficient that gives `kappa` for this body (float or array).
    fn cd_for_kappa<'py>(
        &self,
        py: Python<'py>,
        kappa: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        elementwise(
            py,
            "kappa",
            kappa,
            |k| {
                benthic_model::params::validate_kappa(k)
                    .map(|_| ())
                    .map_err(|e| e.to_string())
            },
            |k| self.inner.cd_for_kappa(k),
        )
    }

    /// The drag force `rho Cd A v^2 / 2` (N) at speed `v` (m/s; float or array).
    fn force<'py>(
        &self,
        py: Python<'py>,
        speed: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyAny>> {
        let b = self.inner;
        let check = |v: f64| {
            benthic_tasks::drag::drag_force(&b, v)
                .map(|_| ())
                .map_err(|e| e.to_string())
        };
        elementwise(py, "speed", speed, check, |v| b.force(v))
    }

    fn __repr__(&self) -> String {
        let b = self.inner;
        format!(
            "DragBody(rho={}, cd={}, area={}, mass={}, leg_length={})",
            b.fluid_density, b.drag_coefficient, b.frontal_area, b.mass, b.leg_length
        )
    }
}

/// One stance in closed form (`dw/dtau = gamma - kappa w|w|`): the tangential speed `w(tau)` and
/// the swept angle `s(tau)` at the times `tau` (float or array, fractions of the stance), from
/// `w0`; `tau` in `[0, 1]`. Returns `(speed, angle)`.
#[pyfunction]
#[pyo3(signature = (w0, gamma, kappa, tau, sweep = "consistent"))]
pub fn stance_motion<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = number)] w0: f64,
    #[pyo3(from_py_with = number)] gamma: f64,
    #[pyo3(from_py_with = number)] kappa: f64,
    tau: &Bound<'py, PyAny>,
    sweep: &str,
) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyAny>)> {
    benthic_tasks::map::check_speed("w0", w0).map_err(crate::result::task_err)?;
    benthic_model::params::validate_gamma(gamma).map_err(value_err)?;
    benthic_model::params::validate_kappa(kappa).map_err(value_err)?;
    let sweep = parse_sweep(sweep).map_err(value_err)?;
    let check_tau = |t: f64| benthic_model::params::validate_tau(t).map_err(value_err);
    scalar_bool("tau", tau)?;
    if let Ok(t) = tau.extract::<f64>() {
        let m = motion_with_sweep(w0, gamma, kappa, check_tau(t)?, sweep);
        return Ok((
            m.speed.into_pyobject(py)?.into_any(),
            m.angle.into_pyobject(py)?.into_any(),
        ));
    }
    let t = as_f64_array(py, tau)?;
    let t = t.as_array();
    t.iter().try_for_each(|&x| check_tau(x).map(|_| ()))?;
    let speed = t.mapv(|t| motion_with_sweep(w0, gamma, kappa, t, sweep).speed);
    let angle = t.mapv(|t| motion_with_sweep(w0, gamma, kappa, t, sweep).angle);
    let speed: Bound<'py, PyArrayDyn<f64>> = speed.into_pyarray(py);
    let angle: Bound<'py, PyArrayDyn<f64>> = angle.into_pyarray(py);
    Ok((speed.into_any(), angle.into_any()))
}

/// Terminal speed `sqrt(gamma / kappa)` (infinite without drag).
#[pyfunction]
pub fn terminal_speed(
    #[pyo3(from_py_with = number)] gamma: f64,
    #[pyo3(from_py_with = number)] kappa: f64,
) -> PyResult<f64> {
    benthic_model::params::validate_gamma(gamma).map_err(value_err)?;
    benthic_model::params::validate_kappa(kappa).map_err(value_err)?;
    Ok(benthic_model::stance::terminal_speed(gamma, kappa))
}

/// The critical drag at placement `alpha0` (the cusp where the two folds of the walking family
/// meet and bistability vanishes, Fig. S2): a dict with `alpha0`, `kappa`, `gamma`, `v`,
/// `residual`, `kappa_step`, `kappa_bisection`, and `cd`, the drag coefficient of `body` (default
/// the little skate) that gives that `kappa`.
#[pyfunction]
#[pyo3(signature = (alpha0 = 2.25, *, sweep = "consistent", body = None))]
pub fn critical_drag<'py>(
    py: Python<'py>,
    #[pyo3(from_py_with = number)] alpha0: f64,
    sweep: &str,
    body: Option<PyRef<'_, PyDragBody>>,
) -> PyResult<Bound<'py, PyDict>> {
    let body = body.map_or_else(DragBody::little_skate, |b| b.inner);
    // The task of `benthic drag --critical`: both sweep models, the chosen one reported here.
    let settings = benthic_tasks::drag::DragSettings {
        alpha0,
        sweep: parse_sweep(sweep).map_err(value_err)?,
        rho: body.fluid_density,
        area: body.frontal_area,
        mass: body.mass,
        leg_length: body.leg_length,
        ..benthic_tasks::drag::DragSettings::default()
    };
    let crit = py
        .detach(|| benthic_tasks::drag::critical(&settings))
        .map_err(crate::result::task_err)?;
    let c = crit.chosen.1;
    let d = PyDict::new(py);
    d.set_item("alpha0", c.alpha0)?;
    d.set_item("kappa", c.kappa)?;
    d.set_item("gamma", c.gamma)?;
    d.set_item("v", c.v)?;
    d.set_item("residual", c.residual.to_vec())?;
    d.set_item("kappa_step", c.kappa_step)?;
    d.set_item("kappa_bisection", c.kappa_bisection)?;
    d.set_item("cd", body.cd_for_kappa(c.kappa))?;
    Ok(d)
}
