//! The learning environment (`benthic_rl::env`, paper Methods "Reinforcement learning framework",
//! docs/model.md section 5) and a vector of them stepped in one call.

use crate::convert::{extract_f64, extract_leg, is_bool, number, repr, value_err};
use crate::shared::Shared;
use crate::walker::{
    check_size, footfalls, frame_array, frame_pixels, render_shared, sample_dict, stance_dict,
    stances_dict,
};
use benthic_model::engine::StepCommand;
use benthic_rl::env::{scale_observation, Env, EnvConfig, Range, Scaling, StepResult};
use numpy::ndarray::{Array1, Array2};
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

/// Every setting of the environment: those of `EnvConfig` by their field names (the keys of the
/// `[env]` TOML section), and `obs_scale`, the agent's observation scale (`[agent]`, same default).
pub const SETTINGS: [&str; 9] = [
    "target_speed",
    "speed_weight",
    "progress_weight",
    "torque",
    "omega",
    "alpha0",
    "lateral_bound",
    "max_steps",
    "obs_scale",
];

/// Most environments in one vector.
const MAX_ENVS: usize = 1_000_000;

/// Most bytes of frames one `VecEnv.render` call returns (about 1400 frames of 600 x 400).
const MAX_RENDER_BYTES: u64 = 1_000_000_000;

fn scaling_name(s: Scaling) -> &'static str {
    match s {
        Scaling::Linear => "linear",
        Scaling::Log => "log",
    }
}

fn parse_scaling(name: &str, v: &Bound<'_, PyAny>) -> PyResult<Scaling> {
    match v.extract::<String>().ok().as_deref() {
        Some("linear") => Ok(Scaling::Linear),
        Some("log") => Ok(Scaling::Log),
        _ => Err(value_err(format!(
            "invalid {name} scaling = {}: expected \"linear\" or \"log\"",
            repr(v)
        ))),
    }
}

/// A range from `(lo, hi)`, `(lo, hi, scaling)` or a dict with some of `lo`, `hi`, `scaling`.
fn parse_range(name: &str, v: &Bound<'_, PyAny>, default: Range) -> PyResult<Range> {
    let allowed = "a finite number";
    let what = || {
        value_err(format!(
            "invalid {name} = {}: expected (lo, hi), (lo, hi, \"linear\" | \"log\") or a dict with keys lo, hi, scaling",
            repr(v)
        ))
    };
    let mut r = default;
    if let Ok(d) = v.cast::<PyDict>() {
        for (k, x) in d.iter() {
            match k.extract::<String>().ok().as_deref() {
                Some("lo") => r.lo = extract_f64(&format!("{name} lo"), &x, allowed)?,
                Some("hi") => r.hi = extract_f64(&format!("{name} hi"), &x, allowed)?,
                Some("scaling") => r.scaling = parse_scaling(name, &x)?,
                _ => {
                    return Err(value_err(format!(
                        "invalid {name} key {}: expected lo, hi or scaling",
                        repr(&k)
                    )))
                }
            }
        }
        return Ok(r);
    }
    if v.is_instance_of::<PyTuple>() || v.is_instance_of::<PyList>() {
        let items: Vec<Bound<'_, PyAny>> = v.try_iter()?.collect::<PyResult<_>>()?;
        if !(2..=3).contains(&items.len()) {
            return Err(what());
        }
        r.lo = extract_f64(&format!("{name} lo"), &items[0], allowed)?;
        r.hi = extract_f64(&format!("{name} hi"), &items[1], allowed)?;
        r.scaling = match items.get(2) {
            Some(s) => parse_scaling(name, s)?,
            None => Scaling::Linear,
        };
        return Ok(r);
    }
    Err(what())
}

/// An observation scale from a sequence of four numbers, checked by the agent's own rule.
fn parse_obs_scale(v: &Bound<'_, PyAny>) -> PyResult<[f64; 4]> {
    let bad = || {
        value_err(format!(
            "invalid obs_scale = {}: expected four finite numbers (x, y, vx, vy)",
            repr(v)
        ))
    };
    if !(v.is_instance_of::<PyTuple>() || v.is_instance_of::<PyList>() || v.hasattr("__array__")?) {
        return Err(bad());
    }
    let items: Vec<Bound<'_, PyAny>> = v.try_iter()?.collect::<PyResult<_>>()?;
    if items.len() != 4 {
        return Err(bad());
    }
    let mut out = [0.0; 4];
    for (o, x) in out.iter_mut().zip(&items) {
        if is_bool(x) {
            return Err(bad());
        }
        *o = x.extract::<f64>().map_err(|_| bad())?;
    }
    benthic_rl::env::check_obs_scale(&out).map_err(value_err)?;
    Ok(out)
}

/// An `EnvConfig` and an observation scale from keyword arguments named as their fields; unknown
/// names and bad values raise `ValueError` naming the value and what is allowed.
pub fn config_from_kwargs(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<(EnvConfig, [f64; 4])> {
    let mut c = EnvConfig::default();
    let mut scale = benthic_rl::env::DEFAULT_OBS_SCALE;
    let Some(kwargs) = kwargs else {
        return Ok((c, scale));
    };
    for (k, v) in kwargs.iter() {
        let key: String = k.extract()?;
        let num = |name: &str| extract_f64(name, &v, "a finite number");
        match key.as_str() {
            "target_speed" => c.target_speed = num(&key)?,
            "speed_weight" => c.speed_weight = num(&key)?,
            "progress_weight" => c.progress_weight = num(&key)?,
            "lateral_bound" => c.lateral_bound = num(&key)?,
            "torque" => c.torque = parse_range(&key, &v, c.torque)?,
            "omega" => c.omega = parse_range(&key, &v, c.omega)?,
            "alpha0" => c.alpha0 = parse_range(&key, &v, c.alpha0)?,
            "obs_scale" => scale = parse_obs_scale(&v)?,
            "max_steps" => {
                let bad = || {
                    value_err(format!(
                        "invalid max_steps = {}: expected an integer 1 to 100000",
                        repr(&v)
                    ))
                };
                if is_bool(&v) {
                    return Err(bad());
                }
                let n: i64 = v.extract().map_err(|_| bad())?;
                c.max_steps = usize::try_from(n).map_err(|_| bad())?;
            }
            _ => {
                return Err(value_err(format!(
                    "unknown keyword argument {key:?}: expected one of {}",
                    SETTINGS.join(", ")
                )))
            }
        }
    }
    c.validate().map_err(value_err)?;
    Ok((c, scale))
}

fn range_dict<'py>(py: Python<'py>, r: &Range) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("lo", r.lo)?;
    d.set_item("hi", r.hi)?;
    d.set_item("scaling", scaling_name(r.scaling))?;
    Ok(d)
}

/// Every setting as a dict (accepted back as keyword arguments).
pub fn config_dict<'py>(
    py: Python<'py>,
    c: &EnvConfig,
    obs_scale: &[f64; 4],
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("target_speed", c.target_speed)?;
    d.set_item("speed_weight", c.speed_weight)?;
    d.set_item("progress_weight", c.progress_weight)?;
    d.set_item("torque", range_dict(py, &c.torque)?)?;
    d.set_item("omega", range_dict(py, &c.omega)?)?;
    d.set_item("alpha0", range_dict(py, &c.alpha0)?)?;
    d.set_item("lateral_bound", c.lateral_bound)?;
    d.set_item("max_steps", c.max_steps)?;
    d.set_item("obs_scale", obs_scale.to_vec())?;
    Ok(d)
}

fn obs_array<'py>(py: Python<'py>, obs: [f64; 4]) -> Bound<'py, PyArray1<f64>> {
    Array1::from(obs.to_vec()).into_pyarray(py)
}

/// An action whose components are all finite (what `Env.step` accepts), for `command`.
fn finite_action_of(py: Python<'_>, action: &Bound<'_, PyAny>) -> PyResult<[f64; 4]> {
    let a = action_of(py, action)?;
    benthic_rl::env::check_action(&a).map_err(value_err)?;
    Ok(a)
}

fn action_of(py: Python<'_>, action: &Bound<'_, PyAny>) -> PyResult<[f64; 4]> {
    let a = crate::convert::as_f64_array(py, action)?;
    let a = a.as_array();
    if a.shape() != [4] {
        return Err(value_err(format!(
            "invalid action shape {:?}: expected (4,) = (torque, omega, alpha0, leg) in [-1, 1]",
            a.shape()
        )));
    }
    Ok([a[0], a[1], a[2], a[3]])
}

/// The physical command `(torque, omega, alpha0, leg)` of an action in `[-1, 1]^4` (`Env.command`,
/// `VecEnv.command`).
fn command_of_action(
    config: &EnvConfig,
    py: Python<'_>,
    action: &Bound<'_, PyAny>,
) -> PyResult<(f64, f64, f64, i64)> {
    let c = config.command(&finite_action_of(py, action)?);
    Ok((c.torque, c.frequency, c.alpha0, c.leg.sign() as i64))
}

/// The command of `Env.step_command` and `Env.action` (checked against the ranges by the
/// environment).
fn physical_command(
    torque: f64,
    omega: f64,
    alpha0: f64,
    leg: &Bound<'_, PyAny>,
) -> PyResult<StepCommand> {
    Ok(StepCommand {
        leg: extract_leg(leg)?,
        torque,
        frequency: omega,
        alpha0,
    })
}

/// The Gymnasium `info` of a step: the physical command, the stance and the unscaled state.
fn info_dict<'py>(py: Python<'py>, r: &StepResult, steps: usize) -> PyResult<Bound<'py, PyDict>> {
    let c = r.stance.command;
    let d = PyDict::new(py);
    d.set_item("step", steps)?;
    d.set_item("state", r.obs.to_vec())?;
    d.set_item("leg", c.leg.sign() as i64)?;
    d.set_item("torque", c.torque)?;
    d.set_item("omega", c.frequency)?;
    d.set_item("alpha0", c.alpha0)?;
    d.set_item("gamma", c.torque / (c.frequency * c.frequency))?;
    d.set_item("v", r.stance.w_start / c.frequency)?;
    d.set_item("foot", (r.stance.foot.x, r.stance.foot.y))?;
    d.set_item(
        "delta_y",
        r.stance.end.position.y - r.stance.before.position.y,
    )?;
    d.set_item("swept_angle", r.stance.swept_angle)?;
    d.set_item("impact_loss", r.stance.impact_loss)?;
    d.set_item("torque_work", r.stance.torque_work)?;
    Ok(d)
}

type StepTuple<'py> = (
    Bound<'py, PyArray1<f64>>,
    f64,
    bool,
    bool,
    Bound<'py, PyDict>,
);

/// The stepping environment of the paper on the shared engine: observation `(x, y, vx, vy)` of the
/// centre of mass after each stance, action `(T, omega, alpha0, l)` in `[-1, 1]^4`, reward (eq. 8)
/// `-w_v |vy - vT| + w_d dy (1 - T/Tmax)`. Keyword arguments are the `EnvConfig` settings and
/// `obs_scale`: the observation is `(x, y, vx, vy) * obs_scale`, by default `[1, 0, 1, 1]` (the
/// forward position hidden, as the Rust agent sees it); `info["state"]` is the unscaled state.
// Python threads may share an environment: calls on it run one at a time (`crate::shared`).
#[pyclass(name = "Env", module = "benthic._benthic", frozen)]
pub struct PyEnv {
    env: Shared<Env>,
    /// The environment's settings (fixed when it is made), read without waiting for `env`.
    config: EnvConfig,
    obs_scale: [f64; 4],
}

#[pymethods]
impl PyEnv {
    /// `Env(**settings)`: `target_speed`, `speed_weight`, `progress_weight`, `torque`, `omega`,
    /// `alpha0` (ranges: `(lo, hi)`, `(lo, hi, "linear" | "log")` or a dict), `lateral_bound`,
    /// `max_steps`, `obs_scale` (four numbers; default `[1, 0, 1, 1]`).
    #[new]
    #[pyo3(signature = (**kwargs))]
    fn new(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Self> {
        let (c, obs_scale) = config_from_kwargs(kwargs)?;
        Ok(PyEnv {
            env: Shared::new("Env", Env::new(c.clone()).map_err(value_err)?),
            config: c,
            obs_scale,
        })
    }

    /// Every setting as a dict.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        config_dict(py, &self.config, &self.obs_scale)
    }

    /// Puts the body at the origin at rest; returns the observation. The dynamics are
    /// deterministic: `seed` is accepted for the Gymnasium interface.
    #[pyo3(signature = (seed = None))]
    fn reset<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let o = self.env.with(py, |e| Ok(e.reset(seed)))?;
        Ok(obs_array(py, scale_observation(&o, &self.obs_scale)))
    }

    /// One stance from an action in `[-1, 1]^4` (clipped): `(obs, reward, terminated, truncated,
    /// info)`.
    fn step<'py>(&self, py: Python<'py>, action: &Bound<'py, PyAny>) -> PyResult<StepTuple<'py>> {
        let a = action_of(py, action)?;
        let (r, steps) = self.env.with(py, |e| {
            let r = e.step(&a).map_err(value_err)?;
            Ok((r, e.steps()))
        })?;
        self.result(py, &r, steps)
    }

    /// One stance from a physical command (as in `benthic rollout --actions`): torque `T`,
    /// frequency `omega`, placement `alpha0` (rad) within the configured ranges, leg -1 / 1 or
    /// "left" / "right".
    fn step_command<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] torque: f64,
        #[pyo3(from_py_with = number)] omega: f64,
        #[pyo3(from_py_with = number)] alpha0: f64,
        leg: &Bound<'py, PyAny>,
    ) -> PyResult<StepTuple<'py>> {
        let c = physical_command(torque, omega, alpha0, leg)?;
        let (r, steps) = self.env.with(py, |e| {
            let r = e.step_command(&c).map_err(value_err)?;
            Ok((r, e.steps()))
        })?;
        self.result(py, &r, steps)
    }

    /// The physical command `(torque, omega, alpha0, leg)` of an action in `[-1, 1]^4`.
    fn command(&self, py: Python<'_>, action: &Bound<'_, PyAny>) -> PyResult<(f64, f64, f64, i64)> {
        command_of_action(&self.config, py, action)
    }

    /// The action in `[-1, 1]^4` of a physical command (inverse of `command`).
    fn action<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] torque: f64,
        #[pyo3(from_py_with = number)] omega: f64,
        #[pyo3(from_py_with = number)] alpha0: f64,
        leg: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let c = physical_command(torque, omega, alpha0, leg)?;
        self.config.check_command(&c).map_err(value_err)?;
        Ok(obs_array(py, self.config.action(&c)))
    }

    /// The current observation (scaled by `obs_scale`).
    #[getter]
    fn observation<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let o = self.env.with(py, |e| Ok(e.observation()))?;
        Ok(obs_array(py, scale_observation(&o, &self.obs_scale)))
    }

    /// The current unscaled state `(x, y, vx, vy)`.
    #[getter]
    fn state<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let o = self.env.with(py, |e| Ok(e.observation()))?;
        Ok(obs_array(py, o))
    }

    /// Stances taken in this episode.
    #[getter]
    fn steps(&self, py: Python<'_>) -> PyResult<usize> {
        self.env.with(py, |e| Ok(e.steps()))
    }

    /// The episode's stances as a dict of arrays.
    fn stances<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        self.env.with(py, |e| stances_dict(py, &e.walker.stances))
    }

    /// The feet of the episode's stances, `(n, 2)`.
    fn footfalls<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        self.env.with(py, |e| Ok(footfalls(py, &e.walker.stances)))
    }

    /// The episode's motion sampled at `per_stance` points per stance (see `Walker.sample`).
    #[pyo3(signature = (per_stance = 20))]
    fn sample<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] per_stance: usize,
    ) -> PyResult<Bound<'py, PyDict>> {
        self.env
            .with(py, |e| sample_dict(py, &e.walker, per_stance))
    }

    /// The last stance as a dict (`None` right after reset).
    fn last_stance<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        self.env.with(py, |e| {
            e.walker
                .stances
                .last()
                .map(|s| stance_dict(py, s))
                .transpose()
        })
    }

    /// The episode drawn as an `(height, width, 3)` uint8 array: the lateral bounds, footfalls
    /// (left blue, right orange), the path of the centre of mass, the body and both legs.
    #[pyo3(signature = (width = 600, height = 400))]
    fn render<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] width: u32,
        #[pyo3(from_py_with = number)] height: u32,
    ) -> PyResult<Bound<'py, PyArray3<u8>>> {
        let bound = Some(self.config.lateral_bound);
        render_shared(py, &self.env, |e| &e.walker, bound, width, height)
    }
}

impl PyEnv {
    /// A step's tuple; `steps`: the stances of the episode after it.
    fn result<'py>(
        &self,
        py: Python<'py>,
        r: &StepResult,
        steps: usize,
    ) -> PyResult<StepTuple<'py>> {
        Ok((
            obs_array(py, scale_observation(&r.obs, &self.obs_scale)),
            r.reward,
            r.terminated,
            r.truncated,
            info_dict(py, r, steps)?,
        ))
    }
}

type VecStep<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
);

/// `num_envs` environments with the same settings, stepped in one call (Gymnasium's
/// "next-step" autoreset: the step after an episode ends resets that environment and returns
/// its first observation with reward 0).
// Python threads may share a vector: calls on it run one at a time (`crate::shared`).
#[pyclass(name = "VecEnv", module = "benthic._benthic", frozen)]
pub struct PyVecEnv {
    state: Shared<VecState>,
    /// The number of environments and their settings (fixed when it is made).
    num_envs: usize,
    config: EnvConfig,
    obs_scale: [f64; 4],
}

/// The environments of a [`PyVecEnv`] and which of them the next step resets.
struct VecState {
    envs: Vec<Env>,
    needs_reset: Vec<bool>,
}

fn obs_matrix<'py>(
    py: Python<'py>,
    rows: &[[f64; 4]],
    scale: &[f64; 4],
) -> Bound<'py, PyArray2<f64>> {
    let mut a = Array2::<f64>::zeros((rows.len(), 4));
    for (i, r) in rows.iter().enumerate() {
        let r = scale_observation(r, scale);
        for k in 0..4 {
            a[[i, k]] = r[k];
        }
    }
    a.into_pyarray(py)
}

#[pymethods]
impl PyVecEnv {
    /// `VecEnv(num_envs, **settings)` (the settings of `Env`).
    #[new]
    #[pyo3(signature = (num_envs, **kwargs))]
    fn new(
        #[pyo3(from_py_with = number)] num_envs: usize,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        if !(1..=MAX_ENVS).contains(&num_envs) {
            return Err(value_err(format!(
                "invalid num_envs = {num_envs}: expected 1 to {MAX_ENVS}"
            )));
        }
        let (c, obs_scale) = config_from_kwargs(kwargs)?;
        let env = Env::new(c.clone()).map_err(value_err)?;
        let state = VecState {
            envs: vec![env; num_envs],
            needs_reset: vec![false; num_envs],
        };
        Ok(PyVecEnv {
            state: Shared::new("VecEnv", state),
            num_envs,
            config: c,
            obs_scale,
        })
    }

    /// Number of environments.
    #[getter]
    fn num_envs(&self) -> usize {
        self.num_envs
    }

    /// Every setting as a dict.
    #[getter]
    fn config<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        config_dict(py, &self.config, &self.obs_scale)
    }

    /// Resets every environment; returns the `(num_envs, 4)` observations.
    #[pyo3(signature = (seed = None))]
    fn reset<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] seed: Option<u64>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let obs = self.state.with(py, |v| {
            let obs: Vec<[f64; 4]> = v
                .envs
                .iter_mut()
                .enumerate()
                .map(|(i, e)| e.reset(seed.map(|s| s.wrapping_add(i as u64))))
                .collect();
            v.needs_reset.iter_mut().for_each(|r| *r = false);
            Ok(obs)
        })?;
        Ok(obs_matrix(py, &obs, &self.obs_scale))
    }

    /// Steps every environment with a row of `actions` (`(num_envs, 4)` in `[-1, 1]`): returns
    /// `(obs, rewards, terminated, truncated, reset)` arrays; `reset[i]` marks an environment that
    /// was reset by this call instead of stepped.
    fn step<'py>(&self, py: Python<'py>, actions: &Bound<'py, PyAny>) -> PyResult<VecStep<'py>> {
        let a = crate::convert::as_f64_array(py, actions)?;
        let a = a.as_array();
        let n = self.num_envs;
        if a.shape() != [n, 4] {
            let shape: Vec<String> = a.shape().iter().map(usize::to_string).collect();
            return Err(value_err(format!(
                "invalid actions shape ({}{}): expected ({n}, 4)",
                shape.join(", "),
                if shape.len() == 1 { "," } else { "" }
            )));
        }
        let acts: Vec<[f64; 4]> = a.outer_iter().map(|r| [r[0], r[1], r[2], r[3]]).collect();
        if let Some((i, _)) = acts
            .iter()
            .enumerate()
            .find(|(_, r)| r.iter().any(|x| !x.is_finite()))
        {
            return Err(value_err(format!(
                "invalid actions row {i} = {:?}: expected finite numbers in [-1, 1]",
                acts[i]
            )));
        }
        let out = self.state.detached(py, |v| {
            let (envs, needs) = (&mut v.envs, &mut v.needs_reset);
            let mut obs = vec![[0.0; 4]; n];
            let mut rew = vec![0.0; n];
            let mut term = vec![false; n];
            let mut trunc = vec![false; n];
            let mut reset = vec![false; n];
            for i in 0..n {
                if needs[i] {
                    obs[i] = envs[i].reset(None);
                    needs[i] = false;
                    reset[i] = true;
                    continue;
                }
                let r = envs[i].step(&acts[i])?;
                obs[i] = r.obs;
                rew[i] = r.reward;
                term[i] = r.terminated;
                trunc[i] = r.truncated;
                needs[i] = r.terminated || r.truncated;
            }
            Ok::<_, benthic_rl::RlError>((obs, rew, term, trunc, reset))
        })?;
        let (obs, rew, term, trunc, reset) = out.map_err(value_err)?;
        Ok((
            obs_matrix(py, &obs, &self.obs_scale),
            rew.into_pyarray(py),
            term.into_pyarray(py),
            trunc.into_pyarray(py),
            reset.into_pyarray(py),
        ))
    }

    /// Frames of every environment (see `Env.render`).
    #[pyo3(signature = (width = 600, height = 400))]
    fn render<'py>(
        &self,
        py: Python<'py>,
        #[pyo3(from_py_with = number)] width: u32,
        #[pyo3(from_py_with = number)] height: u32,
    ) -> PyResult<Vec<Bound<'py, PyArray3<u8>>>> {
        let bytes = (self.num_envs as u64) * u64::from(width) * u64::from(height) * 3;
        if bytes > MAX_RENDER_BYTES {
            return Err(value_err(format!(
                "invalid render of {} environments at {width} x {height}: {} MB of frames, at most {} MB (render fewer or smaller frames)",
                self.num_envs,
                bytes / 1_000_000,
                MAX_RENDER_BYTES / 1_000_000
            )));
        }
        check_size(width, height)?;
        let bound = self.config.lateral_bound;
        let frames = self.state.detached(py, |v| {
            v.envs
                .iter()
                .map(|e| frame_pixels(&e.walker, Some(bound), width, height))
                .collect::<PyResult<Vec<_>>>()
        })??;
        frames
            .into_iter()
            .map(|rgb| frame_array(py, rgb, width, height))
            .collect()
    }

    /// The physical command of an action (see `Env.command`).
    fn command(&self, py: Python<'_>, action: &Bound<'_, PyAny>) -> PyResult<(f64, f64, f64, i64)> {
        command_of_action(&self.config, py, action)
    }
}
