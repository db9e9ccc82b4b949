//! The planar stance-and-impact engine (`benthic_model::engine`, docs/model.md sections 2-3): a walker
//! stepped by commands, its stances and its sampled trajectory as NumPy arrays.

use crate::convert::{
    as_f64_array, extract_leg, finite, leg_of_number, number, parse_sweep, sweep_name, value_err,
};
use crate::shared::Shared;
use benthic_figures::walker::{WalkerFrame, WalkerScene};
use benthic_model::engine::{
    alternating_commands, state_entering_gait, Body, BodyState, Leg, MotionSample, Stance,
    StepCommand, Walker,
};
use benthic_model::vec2::Vec2;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray2, PyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Most samples per stance (a guard against a typo allocating gigabytes).
const MAX_PER_STANCE: usize = 100_000;

/// Most samples of one call to `sample` (those of `benthic simulate`; about 150 bytes each).
const MAX_SAMPLES: usize = benthic_tasks::simulate::MAX_SAMPLES;

/// Most stances of `Walker.alternating` (the `--steps` limit of `benthic simulate`).
const MAX_STEPS: usize = benthic_tasks::simulate::MAX_STEPS;

/// A dict describing one stance (the engine's `Stance`).
pub fn stance_dict<'py>(py: Python<'py>, s: &Stance) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let c = s.command;
    d.set_item("leg", c.leg.sign() as i64)?;
    d.set_item("torque", c.torque)?;
    d.set_item("frequency", c.frequency)?;
    d.set_item("alpha0", c.alpha0)?;
    d.set_item("foot", (s.foot.x, s.foot.y))?;
    d.set_item("start", state_dict(py, &s.start)?)?;
    d.set_item("end", state_dict(py, &s.end)?)?;
    d.set_item("w_start", s.w_start)?;
    d.set_item("w_end", s.w_end)?;
    d.set_item("swept_angle", s.swept_angle)?;
    d.set_item("impact_loss", s.impact_loss)?;
    d.set_item("torque_work", s.torque_work)?;
    d.set_item("drag_loss", s.drag_loss)?;
    Ok(d)
}

/// A dict of a body state.
pub fn state_dict<'py>(py: Python<'py>, s: &BodyState) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("time", s.time)?;
    d.set_item("position", (s.position.x, s.position.y))?;
    d.set_item("velocity", (s.velocity.x, s.velocity.y))?;
    d.set_item("heading", s.heading)?;
    d.set_item("heading_rate", s.heading_rate)?;
    Ok(d)
}

/// Columns of the stances as arrays.
pub fn stances_dict<'py>(py: Python<'py>, st: &[Stance]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    type Get = fn(&Stance) -> f64;
    let cols: [(&str, Get); 17] = [
        ("leg", |s| s.command.leg.sign()),
        ("torque", |s| s.command.torque),
        ("frequency", |s| s.command.frequency),
        ("alpha0", |s| s.command.alpha0),
        ("foot_x", |s| s.foot.x),
        ("foot_y", |s| s.foot.y),
        ("x_start", |s| s.start.position.x),
        ("y_start", |s| s.start.position.y),
        ("x_end", |s| s.end.position.x),
        ("y_end", |s| s.end.position.y),
        ("vx_end", |s| s.end.velocity.x),
        ("vy_end", |s| s.end.velocity.y),
        ("w_start", |s| s.w_start),
        ("w_end", |s| s.w_end),
        ("swept_angle", |s| s.swept_angle),
        ("impact_loss", |s| s.impact_loss),
        ("torque_work", |s| s.torque_work),
    ];
    for (name, get) in cols {
        d.set_item(
            name,
            st.iter().map(get).collect::<Vec<_>>().into_pyarray(py),
        )?;
    }
    d.set_item(
        "drag_loss",
        st.iter()
            .map(|s| s.drag_loss)
            .collect::<Vec<_>>()
            .into_pyarray(py),
    )?;
    Ok(d)
}

/// Columns of the sampled motion as arrays.
pub fn samples_dict<'py>(py: Python<'py>, s: &[MotionSample]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    type Get = fn(&MotionSample) -> f64;
    let cols: [(&str, Get); 14] = [
        ("time", |m| m.time),
        ("x", |m| m.x),
        ("y", |m| m.y),
        ("vx", |m| m.vx),
        ("vy", |m| m.vy),
        ("heading", |m| m.heading),
        ("stance_leg", |m| m.stance_leg.sign()),
        ("alpha_left", |m| m.alpha_left),
        ("alpha_right", |m| m.alpha_right),
        ("foot_x", |m| m.foot_x),
        ("foot_y", |m| m.foot_y),
        ("kinetic_energy", |m| m.kinetic_energy),
        ("rotational_energy", |m| m.rotational_energy),
        ("torque_work", |m| m.torque_work),
    ];
    for (name, get) in cols {
        d.set_item(name, s.iter().map(get).collect::<Vec<_>>().into_pyarray(py))?;
    }
    Ok(d)
}

/// Checks `per_stance` and the memory the samples need (at most the `benthic simulate` limit,
/// `benthic_tasks::simulate::MAX_SAMPLES`), and samples the walker.
pub fn sample(walker: &Walker, per_stance: usize) -> PyResult<Vec<MotionSample>> {
    if !(1..=MAX_PER_STANCE).contains(&per_stance) {
        return Err(value_err(format!(
            "invalid per_stance = {per_stance}: expected 1 to {MAX_PER_STANCE}"
        )));
    }
    let stances = walker.stances.len();
    let samples = stances.saturating_mul(per_stance).saturating_add(1);
    if samples > MAX_SAMPLES {
        return Err(value_err(format!(
            "invalid per_stance = {per_stance} for {stances} stances: {samples} samples, at most {MAX_SAMPLES}"
        )));
    }
    Ok(walker.sample(per_stance))
}

/// An `(n, 2)` array of the feet of the stances.
pub fn footfalls<'py>(py: Python<'py>, st: &[Stance]) -> Bound<'py, PyArray2<f64>> {
    let mut a = Array2::<f64>::zeros((st.len(), 2));
    for (i, s) in st.iter().enumerate() {
        a[[i, 0]] = s.foot.x;
        a[[i, 1]] = s.foot.y;
    }
    a.into_pyarray(py)
}

/// Checks the render size.
pub fn check_size(width: u32, height: u32) -> PyResult<()> {
    if !(16..=4096).contains(&width) || !(16..=4096).contains(&height) {
        return Err(value_err(format!(
            "invalid render size {width} x {height}: expected 16 to 4096 pixels each"
        )));
    }
    Ok(())
}

/// The RGB pixels of a frame, row by row: the walker scene of `benthic-figures` (the one
/// renderer of the figures, `walk.gif` and `render()`), following the body. Pure Rust, run
/// without the GIL; [`frame_array`] makes the array.
pub fn frame_pixels(
    walker: &Walker,
    lateral_bound: Option<f64>,
    width: u32,
    height: u32,
) -> PyResult<Vec<u8>> {
    check_size(width, height)?;
    let scene = WalkerScene::of_walker(walker, lateral_bound);
    let title = format!("stance {}", walker.stances.len());
    let fig = WalkerFrame::following(scene, title, (width, height));
    let (rgb, _) = benthic_figures::to_rgb(&fig).map_err(value_err)?;
    Ok(rgb)
}

/// A frame's pixels ([`frame_pixels`]) as an `(height, width, 3)` uint8 array.
pub fn frame_array(
    py: Python<'_>,
    rgb: Vec<u8>,
    width: u32,
    height: u32,
) -> PyResult<Bound<'_, PyArray3<u8>>> {
    let a = numpy::ndarray::Array3::from_shape_vec((height as usize, width as usize, 3), rgb)
        .map_err(value_err)?;
    Ok(a.into_pyarray(py))
}

/// The motion sampled at `per_stance` points per stance as a dict of arrays (`Walker.sample`,
/// `Env.sample`).
pub fn sample_dict<'py>(
    py: Python<'py>,
    walker: &Walker,
    per_stance: usize,
) -> PyResult<Bound<'py, PyDict>> {
    samples_dict(py, &sample(walker, per_stance)?)
}

/// The picture of the walker that `walker` finds in a shared state (`Walker.render`,
/// `Env.render`), drawn with the GIL released: [`frame_pixels`] as an array.
pub fn render_shared<'py, T: Send>(
    py: Python<'py>,
    state: &Shared<T>,
    walker: fn(&T) -> &Walker,
    lateral_bound: Option<f64>,
    width: u32,
    height: u32,
) -> PyResult<Bound<'py, PyArray3<u8>>> {
    check_size(width, height)?;
    let rgb = state.detached(py, |s| {
        frame_pixels(walker(s), lateral_bound, width, height)
    })??;
    frame_array(py, rgb, width, height)
}

/// The planar walker of docs/model.md sections 2-3: a point mass with moment of inertia on massless
/// legs, stepped one stance per command (inelastic impact at touchdown, then the torque for
/// `1/frequency`, drag included). Units are those of `mass`, `leg_length` and time; with
/// `mass = leg_length = 1` and `frequency = 1` everything is nondimensional.
// Python threads may share a walker: calls on it run one at a time (`crate::shared`).
#[pyclass(name = "Walker", module = "benthic._benthic", frozen)]
pub struct PyWalker {
    walker: Shared<Walker>,
}

impl PyWalker {
    pub fn of(walker: Walker) -> Self {
        PyWalker {
            walker: Shared::new("Walker", walker),
        }
    }
}

fn pair(name: &str, v: (f64, f64)) -> PyResult<Vec2> {
    finite(name, v.0)?;
    finite(name, v.1)?;
    Ok(Vec2::new(v.0, v.1))
}

fn command(torque: f64, frequency: f64, alpha0: f64, leg: Leg) -> PyResult<StepCommand> {
    let c = StepCommand {
        leg,
        torque,
        frequency,
        alpha0,
    };
    c.validate().map_err(value_err)?;
    Ok(c)
}

#[pymethods]
impl PyWalker {
    /// `Walker(mass=1, inertia=1, leg_length=1, kappa=0, sweep="consistent", position=(0, 0),
    /// velocity=(0, 0), heading=0, heading_rate=0)`.
    #[new]
    #[pyo3(signature = (*, mass = 1.0, inertia = 1.0, leg_length = 1.0, kappa = 0.0, sweep = "consistent", position = (0.0, 0.0), velocity = (0.0, 0.0), heading = 0.0, heading_rate = 0.0))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        #[pyo3(from_py_with = number)] mass: f64,
        #[pyo3(from_py_with = number)] inertia: f64,
        #[pyo3(from_py_with = number)] leg_length: f64,
        #[pyo3(from_py_with = number)] kappa: f64,
        sweep: &str,
        #[pyo3(from_py_with = number)] position: (f64, f64),
        #[pyo3(from_py_with = number)] velocity: (f64, f64),
        #[pyo3(from_py_with = number)] heading: f64,
        #[pyo3(from_py_with = number)] heading_rate: f64,
    ) -> PyResult<Self> {
        let mut body = Body::new(mass, inertia, leg_length, kappa).map_err(value_err)?;
        body.sweep = parse_sweep(sweep).map_err(value_err)?;
        let state = BodyState {
            time: 0.0,
            position: pair("position", position)?,
            velocity: pair("velocity", velocity)?,
            heading: finite("heading", heading)?,
            heading_rate: finite("heading_rate", heading_rate)?,
        };
        state.validate().map_err(value_err)?;
        Ok(PyWalker::of(Walker::new(body, state)))
    }

    /// The open-loop bipedal gait of the paper, as `benthic.simulate` runs it: `steps` stances
    /// alternating legs from `first_leg` with constant `torque`, `frequency`, `alpha0`, entered at
    /// post-impact speed `v0` (in `frequency * leg_length`); `decouple` starts the heading rate so
    /// that rotation decouples from translation (docs/model.md section 3). `alpha0`, `steps`,
    /// `v0`, `first_leg`, `decouple`, `kappa`, `mass`, `leg_length` and `frequency` are the
    /// settings of `benthic.simulate` (`benthic_tasks::simulate`) by name and default; `torque`
    /// and `inertia` are in the units of `mass`, `leg_length` and `frequency` (nondimensional
    /// with the default 1s). Returns the walker after the run.
    #[staticmethod]
    #[pyo3(signature = (alpha0, torque, steps, *, frequency = 1.0, v0 = 0.0, first_leg = None, decouple = true, mass = 1.0, inertia = 1.0, leg_length = 1.0, kappa = 0.0, sweep = "consistent"))]
    #[allow(clippy::too_many_arguments)]
    fn alternating(
        #[pyo3(from_py_with = number)] alpha0: f64,
        #[pyo3(from_py_with = number)] torque: f64,
        #[pyo3(from_py_with = number)] steps: usize,
        #[pyo3(from_py_with = number)] frequency: f64,
        #[pyo3(from_py_with = number)] v0: f64,
        first_leg: Option<&Bound<'_, PyAny>>,
        decouple: bool,
        #[pyo3(from_py_with = number)] mass: f64,
        #[pyo3(from_py_with = number)] inertia: f64,
        #[pyo3(from_py_with = number)] leg_length: f64,
        #[pyo3(from_py_with = number)] kappa: f64,
        sweep: &str,
    ) -> PyResult<Self> {
        if steps > MAX_STEPS {
            return Err(value_err(format!(
                "invalid steps = {steps}: expected 0 to {MAX_STEPS}"
            )));
        }
        let first = match first_leg {
            Some(v) => extract_leg(v)?,
            None => Leg::Right,
        };
        let mut body = Body::new(mass, inertia, leg_length, kappa).map_err(value_err)?;
        body.sweep = parse_sweep(sweep).map_err(value_err)?;
        let c0 = command(torque, frequency, alpha0, first)?;
        finite("v0", v0)?;
        let cmds = alternating_commands(first, torque, frequency, alpha0, steps);
        // In the speed unit omega L of `benthic simulate` (`PhysicalParams::speed_unit`).
        let state = state_entering_gait(&body, &c0, v0 * (frequency * leg_length), decouple);
        let mut w = Walker::new(body, state);
        w.run(&cmds).map_err(value_err)?;
        Ok(PyWalker::of(w))
    }

    /// Takes one stance; returns it as a dict (`leg`, `torque`, `frequency`, `alpha0`, `foot`,
    /// `start`, `end`, `w_start`, `w_end`, `swept_angle`, `impact_loss`, `torque_work`,
    /// `drag_loss`). `leg` is -1 / 1 or "left" / "right".
    fn step<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] torque: f64,
        #[pyo3(from_py_with = number)] frequency: f64,
        #[pyo3(from_py_with = number)] alpha0: f64,
        leg: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let c = command(torque, frequency, alpha0, extract_leg(leg)?)?;
        let s = self.walker.with(py, |w| w.step(&c).map_err(value_err))?;
        stance_dict(py, &s)
    }

    /// Takes one stance per row of an `(n, 4)` array with columns `torque, frequency, alpha0,
    /// leg` (the columns of `benthic rollout --actions`; leg -1 left, 1 right). All rows are
    /// checked before any is taken, and if a stance fails the walker is left as it was; at most
    /// 100 000 stances a walker in all.
    fn run(&self, py: Python<'_>, commands: &Bound<'_, PyAny>) -> PyResult<()> {
        let a = as_f64_array(py, commands)?;
        let a = a.as_array();
        if a.ndim() != 2 || a.shape()[1] != 4 {
            return Err(value_err(format!(
                "invalid commands shape {:?}: expected (n, 4) with columns torque, frequency, alpha0, leg",
                a.shape()
            )));
        }
        let n = a.shape()[0];
        let check = |stances: usize| {
            benthic_tasks::simulate::check_stances(stances, n).map_err(crate::result::task_err)
        };
        // Too many rows are refused before they are copied, and checked again where no other
        // thread's call can add stances meanwhile.
        check(self.walker.with(py, |w| Ok(w.stances.len()))?)?;
        let rows: Vec<[f64; 4]> = a.outer_iter().map(|r| [r[0], r[1], r[2], r[3]]).collect();
        self.walker.detached(py, |w| {
            check(w.stances.len())?;
            let cmds = rows
                .iter()
                .map(|r| command(r[0], r[1], r[2], leg_of_number(r[3]).map_err(value_err)?))
                .collect::<PyResult<Vec<_>>>()?;
            w.run(&cmds).map_err(value_err)
        })?
    }

    /// The motion sampled at `per_stance` points per stance plus the final state: a dict of
    /// arrays `time, x, y, vx, vy, heading, stance_leg, alpha_left, alpha_right, foot_x, foot_y,
    /// kinetic_energy, rotational_energy, torque_work`.
    #[pyo3(signature = (per_stance = 20))]
    fn sample<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] per_stance: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.walker.with(py, |w| sample_dict(py, w, per_stance))
    }

    /// Every stance so far as a dict of arrays.
    fn stances<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.walker.with(py, |w| stances_dict(py, &w.stances))
    }

    /// The feet of the stances, `(n, 2)`.
    fn footfalls<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.walker.with(py, |w| Ok(footfalls(py, &w.stances)))
    }

    /// Number of stances taken.
    fn __len__(&self, py: Python<'_>) -> PyResult<usize> {
        self.walker.with(py, |w| Ok(w.stances.len()))
    }

    /// The current state (`time`, `position`, `velocity`, `heading`, `heading_rate`).
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let s = self.walker.with(py, |w| Ok(w.state))?;
        state_dict(py, &s)
    }

    /// The body (`mass`, `inertia`, `leg_length`, `kappa`, `sweep`).
    #[getter]
    fn body<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let b = self.walker.with(py, |w| Ok(w.body))?;
        let d = PyDict::new(py);
        d.set_item("mass", b.mass)?;
        d.set_item("inertia", b.inertia)?;
        d.set_item("leg_length", b.leg_length)?;
        d.set_item("kappa", b.kappa)?;
        d.set_item("sweep", sweep_name(b.sweep))?;
        Ok(d)
    }

    /// A picture of the walk: footfalls, the path of the centre of mass, body and legs, as an
    /// `(height, width, 3)` uint8 array.
    #[pyo3(signature = (width = 600, height = 400))]
    fn render<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] width: u32,
        #[pyo3(from_py_with = number)] height: u32,
    ) -> PyResult<Bound<'py, PyArray3<u8>>> {
        render_shared(py, &self.walker, |w| w, None, width, height)
    }

    fn __repr__(&self, py: Python<'_>) -> PyResult<String> {
        let (n, s) = self.walker.with(py, |w| Ok((w.stances.len(), w.state)))?;
        Ok(format!(
            "Walker(stances={n}, position=({:.6}, {:.6}), velocity=({:.6}, {:.6}))",
            s.position.x, s.position.y, s.velocity.x, s.velocity.y
        ))
    }
}
