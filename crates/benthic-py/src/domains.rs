//! The Python counterparts of `benthic robot`, `benthic kinematics`, `benthic train` and
//! `benthic rollout`, over the same `benthic-tasks` functions (see `tasks.rs` for the pattern).

use crate::convert::{as_f64_array, leg_of_number, number, value_err};
use crate::figure::{render, PyFigure};
use crate::interrupt;
use crate::result::{report_err, task_err, PyProgress, PyTaskResult};
use crate::settings::{json_to_py, kwargs_val, to_py, Val};
use benthic_figures::style::SIZE;
use benthic_model::engine::StepCommand;
use benthic_tasks as t;
use numpy::IntoPyArray;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Rows (a serializable list of records) as a dict of columns: NumPy arrays for numbers (int64
/// if every value is an integer, else float64 with NaN for null), bool arrays, lists otherwise.
pub fn columns<'py>(py: Python<'py>, rows: &impl serde::Serialize) -> PyResult<Bound<'py, PyDict>> {
    let v = serde_json::to_value(rows).map_err(value_err)?;
    let d = PyDict::new(py);
    let Some(rows) = v.as_array() else {
        return Ok(d);
    };
    let mut keys: Vec<String> = Vec::new();
    for r in rows {
        if let Some(m) = r.as_object() {
            for k in m.keys() {
                if !keys.contains(k) {
                    keys.push(k.clone());
                }
            }
        }
    }
    for k in keys {
        let col: Vec<&Value> = rows
            .iter()
            .map(|r| r.get(&k).unwrap_or(&Value::Null))
            .collect();
        if col.iter().all(|x| x.is_i64()) {
            let a: Vec<i64> = col.iter().map(|x| x.as_i64().unwrap_or(0)).collect();
            d.set_item(&k, a.into_pyarray(py))?;
        } else if col.iter().all(|x| x.is_number() || x.is_null()) {
            let a: Vec<f64> = col.iter().map(|x| x.as_f64().unwrap_or(f64::NAN)).collect();
            d.set_item(&k, a.into_pyarray(py))?;
        } else if col.iter().all(|x| x.is_boolean()) {
            let a: Vec<bool> = col.iter().map(|x| x.as_bool().unwrap_or(false)).collect();
            d.set_item(&k, a.into_pyarray(py))?;
        } else {
            let items = col
                .iter()
                .map(|x| json_to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            d.set_item(&k, PyList::new(py, items)?)?;
        }
    }
    Ok(d)
}

fn read_text(what: &str, p: &Path) -> PyResult<String> {
    benthic_io::read_text(p)
        .map_err(|e| value_err(format!("cannot read {what} {}: {e}", p.display())))
}

/// The keywords as a map, with some entries taken out first.
fn take(m: &mut Vec<(String, Val)>, key: &str) -> Option<Val> {
    let i = m.iter().position(|(k, _)| k == key)?;
    Some(m.remove(i).1)
}

/// The robot experiment of Fig. 6 on the simulated rig (`benthic robot`). Keywords: the rig's
/// sections as dicts (`body`, `motor`, `stops`, `servo`, `pads`, `bearing`, `camera`, `noise`,
/// `protocol`; the serde form of `benthic_robot::config::RigConfig`, the `--config` TOML's), or
/// `config` (a path to that TOML); the CLI's shortcuts `gammas`, `trials`, `seed` and `back_emf`
/// override them. `progress(done, total, message)` is called per trial. Series: `results` (per
/// gamma and start) and `trials` (per trial and stance) as dicts of arrays. Figures: `"fig6c"`,
/// `"fig6b"`.
#[pyfunction]
#[pyo3(signature = (*, progress = None, **settings))]
pub fn robot(
    py: Python<'_>,
    progress: Option<Bound<'_, PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    let Val::Map(mut m) = kwargs_val(settings)? else {
        unreachable!("keywords are a map")
    };
    let config = take(&mut m, "config");
    let gammas = take(&mut m, "gammas");
    let trials = take(&mut m, "trials");
    let seed = take(&mut m, "seed");
    let back_emf = take(&mut m, "back_emf");
    let mut c: t::robot::RobotSettings = match config {
        Some(Val::Str(p)) => {
            if !m.is_empty() {
                return Err(value_err(
                    "robot: give config (a TOML file) or the sections as keywords, not both",
                ));
            }
            // Validated as run, with the shortcuts below applied (as `benthic robot --config
            // rig.toml --trials 1`): a file may be refused only as it is run.
            t::robot::RobotSettings::parse_toml(&read_text("config", Path::new(&p))?)
                .map_err(value_err)?
        }
        None | Some(Val::None) => crate::settings::from_val("robot", Val::Map(m))?,
        Some(other) => {
            let given = match other {
                Val::Bool(b) => b.to_string(),
                Val::Int(i) => i.to_string(),
                Val::UInt(u) => u.to_string(),
                Val::Float(f) => f.to_string(),
                Val::Seq(_) => "a list".into(),
                Val::Map(_) => "a dict".into(),
                Val::None | Val::Str(_) => unreachable!("matched above"),
            };
            return Err(value_err(format!(
                "invalid config = {given}: expected the path of a rig TOML file"
            )));
        }
    };
    if let Some(g) = gammas {
        c.protocol.gammas = crate::settings::from_val("robot gammas", g)?;
    }
    if let Some(n) = trials {
        c.protocol.trials = crate::settings::from_val("robot trials", n)?;
    }
    if let Some(s) = seed {
        c.protocol.seed = crate::settings::from_val("robot seed", s)?;
    }
    if let Some(b) = back_emf {
        c.motor.back_emf = crate::settings::from_val("robot back_emf", b)?;
    }
    let progress = PyProgress::new(progress)?;
    let r = interrupt::detach(py, || t::robot::run_with(&c, &progress))?
        .outcome(py, progress, task_err)?;
    let r = Arc::new(r);
    let summary = benthic_report::robot::summary_json(&r.experiment);
    let data = PyDict::new(py);
    if let Some(rows) = summary.get("results") {
        data.set_item("results", columns(py, rows)?)?;
    }
    data.set_item("trials", columns(py, &r.experiment.rows)?)?;
    let (rs, r6c, r6b) = (r.clone(), r.clone(), r.clone());
    Ok(PyTaskResult::new("robot", &c, summary, data, r)?
        .with_save(Arc::new(move |dir: &Path, _| {
            benthic_report::robot::write_outputs(&rs, dir)
        }))
        .with_figure(PyFigure::new(
            "fig6c",
            (1100, 760),
            Arc::new(move |f, size| render(&benthic_figures::robot::Fig6c::new(&r6c)?, f, size)),
        ))
        .with_figure(PyFigure::new(
            "fig6b",
            (1100, 700),
            Arc::new(move |f, size| render(&benthic_figures::robot::Fig6b::new(&r6b), f, size)),
        )))
}

/// Animal tracking data to Fig. 1C-D and Table 1 (`benthic kinematics`). Keywords: `files` (the
/// tracked CSV files, one individual each) and the settings of `benthic_tasks::kinematics`
/// (`format`, `px_per_cm`, `fps`, `leg_length_cm`, `frequency_hz`, `parts`, `span`, `steps`,
/// `max_gap`, `pcutoff`, `y_axis`, `view`, `stance_threshold`, `steady_tolerance`). Summary:
/// `individuals` (the list `benthic kinematics --json` prints) and `warnings`. Figures:
/// `"fig1c_NAME"` and `"fig1d_NAME"` per individual.
#[pyfunction]
#[pyo3(signature = (files = None, **settings))]
pub fn kinematics(
    py: Python<'_>,
    files: Option<Bound<'_, PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    let Val::Map(mut m) = kwargs_val(settings)? else {
        unreachable!("keywords are a map")
    };
    if let Some(f) = files {
        let v = crate::settings::to_val("files", &f)?;
        // One path or a list of them.
        let v = match v {
            Val::Str(s) => Val::Seq(vec![Val::Str(s)]),
            other => other,
        };
        m.push(("files".into(), v));
    }
    let s: t::kinematics::KinematicsSettings =
        crate::settings::from_val("kinematics", Val::Map(m))?;
    let r = py.detach(|| t::kinematics::run(&s)).map_err(task_err)?;
    kinematics_result(py, &s, r)
}

/// The result of `benthic kinematics` (files) and `benthic.kinematics.reduce` (arrays).
pub fn kinematics_result(
    py: Python<'_>,
    s: &t::kinematics::KinematicsSettings,
    r: t::kinematics::KinematicsResult,
) -> PyResult<PyTaskResult> {
    let r = Arc::new(r);
    let summary = json!({
        "individuals": r.individuals.iter().map(benthic_report::kinematics::individual_json).collect::<Vec<_>>(),
        "warnings": r.warnings,
    });
    let data = PyDict::new(py);
    data.set_item(
        "names",
        r.individuals
            .iter()
            .map(|i| i.name.clone())
            .collect::<Vec<_>>(),
    )?;
    data.set_item(
        "table",
        benthic_report::kinematics::table_markdown(&r.individuals),
    )?;
    let rs = r.clone();
    let mut out =
        PyTaskResult::new("kinematics", s, summary, data, r.clone())?.with_save(Arc::new(
            move |dir: &Path, _| benthic_report::kinematics::write_outputs(&rs.individuals, dir),
        ));
    for (k, i) in r.individuals.iter().enumerate() {
        let (rc, rd) = (r.clone(), r.clone());
        out = out
            .with_figure(PyFigure::new(
                &format!("fig1c_{}", i.name),
                (1000, 380),
                Arc::new(move |f, size| {
                    let i = &rc.individuals[k];
                    render(
                        &benthic_figures::kinematics::PathFigure::new(&i.name, &i.analysis),
                        f,
                        size,
                    )
                }),
            ))
            .with_figure(PyFigure::new(
                &format!("fig1d_{}", i.name),
                SIZE,
                Arc::new(move |f, size| {
                    let i = &rd.individuals[k];
                    render(
                        &benthic_figures::kinematics::AngleFigure::new(&i.name, &i.analysis),
                        f,
                        size,
                    )
                }),
            ));
    }
    Ok(out)
}

/// Writes the synthetic tracking data set of `benthic kinematics --synth DIR` into `folder`;
/// returns the paths.
#[pyfunction]
pub fn synthetic_tracks(folder: PathBuf) -> PyResult<Vec<PathBuf>> {
    let mut out = Vec::new();
    for (name, text) in benthic_kinematics::synth::dataset() {
        let p = folder.join(name);
        benthic_io::write_text(&p, &text).map_err(value_err)?;
        out.push(p);
    }
    Ok(out)
}

/// Learning the gait with DDPG (`benthic train`, Fig. 5, S3, S4), the fast Rust trainer, into
/// the folder `out` (its checkpoint, policy, curves and figures, as the CLI writes them).
/// Keywords: the train settings (`seed`, `episodes`, `checkpoint_every`, `average_window`,
/// `eval_every` and the sections `env`, `agent`, `gait` as dicts: the serde form of the train
/// TOML), or `config` (a path to that TOML; `seed` and `episodes` still override it);
/// `algorithm="ddpg" | "td3" | "sac"` overrides the agent's, as `benthic train --algorithm` does;
/// `resume=True` continues from `out/checkpoint.bin` (only `episodes` may extend it).
/// `progress(episode, total, stats)` is called after every episode with the GIL held (`stats`:
/// `reward`, `average`, `gait`, `steps_per_second`); the training itself runs without the GIL.
/// Summary: the one `benthic train` prints. Series: `curve`, `evaluations` and `greedy` (the
/// learned policy's episode) as dicts of arrays, `files`, and `env_steps` and `seconds` (the
/// environment steps and wall time of this call, a resumed run's own part). Figures: `"learning_curve"`, `"paths"`,
/// `"controls"` and, if the policy walks, `"learned_on_diagram"`.
#[pyfunction]
#[pyo3(signature = (out, *, resume = false, config = None, progress = None, **settings))]
pub fn train(
    py: Python<'_>,
    out: PathBuf,
    resume: bool,
    config: Option<PathBuf>,
    progress: Option<Bound<'_, PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    let Val::Map(mut m) = kwargs_val(settings)? else {
        unreachable!("keywords are a map")
    };
    let (s, start) = if resume {
        let episodes = match take(&mut m, "episodes") {
            Some(v) => Some(crate::settings::from_val::<usize>("train episodes", v)?),
            None => None,
        };
        if config.is_some() || !m.is_empty() {
            return Err(value_err(
                "invalid settings with resume: a resumed run keeps the checkpoint's settings (only episodes may extend it)",
            ));
        }
        (
            t::train::TrainSettings::default(),
            t::train::Start::Resume(episodes),
        )
    } else {
        // `benthic train --algorithm`: overrides the agent's (the file's or the keywords').
        let algorithm = take(&mut m, "algorithm");
        let mut s = match config {
            Some(p) => {
                let seed = take(&mut m, "seed");
                let episodes = take(&mut m, "episodes");
                if !m.is_empty() {
                    return Err(value_err(
                        "train: give config (a TOML file) or the settings as keywords, not both (seed, episodes and algorithm may override the file)",
                    ));
                }
                let mut s: t::train::TrainSettings = t::from_toml(
                    &format!("invalid config {}", p.display()),
                    &read_text("config", &p)?,
                )
                .map_err(task_err)?;
                if let Some(v) = seed {
                    s.seed = crate::settings::from_val("train seed", v)?;
                }
                if let Some(v) = episodes {
                    s.episodes = crate::settings::from_val("train episodes", v)?;
                }
                s
            }
            None => crate::settings::from_val("train", Val::Map(m))?,
        };
        if let Some(v) = algorithm {
            s.agent.algorithm = crate::settings::from_val("train algorithm", v)?;
        }
        t::check_count("episodes", s.episodes, 1, 10_000_000).map_err(task_err)?;
        s.validate().map_err(value_err)?;
        (s, t::train::Start::Fresh)
    };
    let progress = PyProgress::new(progress)?;
    let r = interrupt::detach(py, || {
        t::train::run(&s, &out, start, &mut |p| {
            progress.call_with(|py| {
                let stats = PyDict::new(py);
                stats.set_item("reward", p.reward)?;
                stats.set_item("average", p.average)?;
                stats.set_item("gait", p.gait.name())?;
                stats.set_item("steps_per_second", p.steps_per_second)?;
                (p.episode, p.episodes, stats).into_pyobject(py)
            })
        })
    })?
    .outcome(py, progress, task_err)?;
    let (written, summary) = py
        .detach(|| benthic_report::learning::write_outputs(&r, &out))
        .map_err(report_err)?;
    let r = Arc::new(r);
    let data = PyDict::new(py);
    data.set_item("curve", columns(py, &r.trainer.curve)?)?;
    data.set_item("evaluations", columns(py, &r.trainer.evaluations)?)?;
    data.set_item("greedy", columns(py, &r.analysis.greedy)?)?;
    data.set_item("files", written.0.clone())?;
    data.set_item("out", out.clone())?;
    // What `benthic train` says when it ends: "N episodes, M env steps in S s".
    data.set_item("env_steps", r.env_steps)?;
    data.set_item("seconds", r.seconds)?;
    let settings = r.trainer.config.clone();
    let rs = r.clone();
    let (rc, rp, rk) = (r.clone(), r.clone(), r.clone());
    let paths_size = benthic_figures::learning::PathsFigure::of(&r.analysis).1;
    let mut res = PyTaskResult::new("train", &settings, summary, data, r.clone())?
        .with_save(Arc::new(move |dir: &Path, _| {
            benthic_report::learning::write_outputs(&rs, dir).map(|(w, _)| w)
        }))
        .with_figure(PyFigure::new(
            "learning_curve",
            SIZE,
            Arc::new(move |f, size| {
                render(
                    &benthic_figures::learning::CurveFigure::of(&rc.trainer),
                    f,
                    size,
                )
            }),
        ))
        .with_figure(PyFigure::new(
            "paths",
            paths_size,
            Arc::new(move |f, size| {
                render(
                    &benthic_figures::learning::PathsFigure::of(&rp.analysis).0,
                    f,
                    size,
                )
            }),
        ))
        .with_figure(PyFigure::new(
            "controls",
            SIZE,
            Arc::new(move |f, size| {
                render(
                    &benthic_figures::learning::ControlsFigure::of(&rk.analysis),
                    f,
                    size,
                )
            }),
        ));
    if benthic_figures::learning::learned_on_diagram(&r.analysis).is_some() {
        let rd = r.clone();
        res = res.with_figure(PyFigure::new(
            "learned_on_diagram",
            SIZE,
            Arc::new(move |f, size| {
                match benthic_figures::learning::learned_on_diagram(&rd.analysis) {
                    Some(fig) => render(&fig, f, size),
                    None => Err(benthic_figures::FigureError::Data {
                        what: "learned_on_diagram",
                        why: "the policy does not walk".into(),
                    }),
                }
            }),
        ));
    }
    Ok(res)
}

/// Commands from an `(n, 4)` array (columns torque, omega, alpha0, leg) or a CSV file of them.
fn commands_of(py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<Vec<StepCommand>> {
    if let Ok(p) = v.extract::<PathBuf>() {
        if !v.hasattr("shape")? {
            let name = p.display().to_string();
            return t::rollout::parse_actions(&name, &read_text("actions", &p)?).map_err(task_err);
        }
    }
    let a = as_f64_array(py, v)?;
    let a = a.as_array();
    if a.ndim() != 2 || a.shape()[1] != 4 {
        return Err(value_err(format!(
            "invalid actions shape {:?}: expected (n, 4) with columns torque, omega, alpha0, leg",
            a.shape()
        )));
    }
    a.outer_iter()
        .map(|r| {
            Ok(StepCommand {
                torque: r[0],
                frequency: r[1],
                alpha0: r[2],
                leg: leg_of_number(r[3]).map_err(value_err)?,
            })
        })
        .collect()
}

/// Replays a trained policy (greedy, no noise) or a list of physical actions in the learning
/// environment (`benthic rollout`). Give `policy` (the path of a `policy.json` written by
/// `benthic.train`/`benthic train`, or its content as a dict) or `actions` (a CSV file with
/// columns torque, omega, alpha0, leg, or an `(n, 4)` array), with `env` (the `[env]` settings as
/// a dict) or `config` (a train TOML whose `[env]` is used). Summary: `benthic rollout --json`'s.
/// Series: `steps` (a dict of arrays: `step`, `leg`, `torque`, `omega`, `alpha0`, `gamma`, `v`,
/// `x`, `y`, `vx`, `vy`, `foot_x`, `foot_y`, `reward`) and `footfalls` `(n, 2)`.
#[pyfunction]
#[pyo3(signature = (*, policy = None, actions = None, env = None, config = None))]
pub fn rollout(
    py: Python<'_>,
    policy: Option<Bound<'_, PyAny>>,
    actions: Option<Bound<'_, PyAny>>,
    env: Option<Bound<'_, PyAny>>,
    config: Option<PathBuf>,
) -> PyResult<PyTaskResult> {
    let s = match (policy, actions) {
        (Some(p), None) => {
            if env.is_some() || config.is_some() {
                return Err(value_err(
                    "invalid env/config with policy: a policy carries its own environment",
                ));
            }
            let policy = if let Ok(path) = p.extract::<PathBuf>() {
                let name = path.display().to_string();
                t::rollout::parse_policy(&name, &read_text("policy", &path)?).map_err(task_err)?
            } else {
                let v: benthic_rl::train::Policy = crate::settings::from_val(
                    "invalid policy",
                    crate::settings::to_val("policy", &p)?,
                )?;
                v
            };
            t::rollout::RolloutSettings::Policy(policy)
        }
        (None, Some(a)) => {
            let env_config = match (env, config) {
                (Some(_), Some(_)) => {
                    return Err(value_err("rollout: give env or config, not both"))
                }
                (Some(e), None) => {
                    crate::settings::from_val("rollout env", crate::settings::to_val("env", &e)?)?
                }
                (None, Some(p)) => {
                    // The whole train config is checked, as `benthic rollout --config` checks it.
                    let train: t::train::TrainSettings = t::from_toml(
                        &format!("invalid config {}", p.display()),
                        &read_text("config", &p)?,
                    )
                    .map_err(task_err)?;
                    train.validate().map_err(value_err)?;
                    train.env
                }
                (None, None) => benthic_rl::env::EnvConfig::default(),
            };
            t::rollout::RolloutSettings::Actions {
                env: env_config,
                commands: commands_of(py, &a)?,
            }
        }
        _ => return Err(value_err("rollout: give policy or actions (one of them)")),
    };
    let r = Arc::new(py.detach(|| t::rollout::run(&s)).map_err(task_err)?);
    let summary = benthic_report::learning::rollout_json(&r);
    let data = PyDict::new(py);
    data.set_item("steps", columns(py, &r.rows)?)?;
    let feet: Vec<f64> = r.rows.iter().flat_map(|s| [s.foot_x, s.foot_y]).collect();
    let feet =
        numpy::ndarray::Array2::from_shape_vec((r.rows.len(), 2), feet).map_err(value_err)?;
    data.set_item("footfalls", feet.into_pyarray(py))?;
    data.set_item("env", to_py(py, &r.env)?)?;
    let settings = match &s {
        t::rollout::RolloutSettings::Policy(p) => json!({"policy": {"env": p.env}}),
        t::rollout::RolloutSettings::Actions { env, commands } => {
            json!({"env": env, "actions": commands.len()})
        }
    };
    PyTaskResult::new("rollout", &settings, summary, data, r)
}

/// The paper's learning studies (`benthic study`, alias `sweep`): the 27 hyperparameter runs or
/// the reward weightings, in parallel over runs, resumable, sharded, into the study folder `out`.
/// Keywords: the study settings (`study`: `"hyperparameters"`, `"reward-weights"`, `"all"` or
/// `"algorithms"` (DDPG, TD3 and SAC, `runs_per_weighting` seeds each);
/// `episodes`; `runs_per_weighting`; `base`, the train settings of every run as a dict), or
/// `config` (a train TOML for `base`). With no `study` the study already in `out` is resumed.
/// `shard="I/N"` runs one share of the runs; `threads` (default: all cores); `merge=[dirs]`
/// joins finished shards into `out` instead (`benthic study merge`); `reuse=[dirs]` first takes
/// the finished runs of those study folders that are runs of this plan too (same seed, settings
/// and episodes), to grow a study from a smaller one (`benthic study --reuse`). `progress(event, run,
/// info)` is called with the GIL held for every run started (`"started"`, info `from_episode`),
/// episode (`"episode"`, info `episode`) and finished run (`"finished"`, info the run's result).
/// Summary: the study's report (`benthic study --json`). Series: `runs` (one row per finished
/// run, a dict of arrays), `files` and `shard_state`: the shard when it started, as `benthic
/// study` reports it before running (`finished`, `resumed` from checkpoints, `todo`,
/// `episodes_left`, and `damaged`: why each result file that does not count does not, the CLI's
/// `warning:` lines; `None` after a merge).
#[pyfunction]
#[pyo3(signature = (out, *, config = None, shard = None, threads = None, merge = None, reuse = None, progress = None, **settings))]
#[allow(clippy::too_many_arguments)]
pub fn study(
    py: Python<'_>,
    out: PathBuf,
    config: Option<PathBuf>,
    shard: Option<String>,
    #[pyo3(from_py_with = number)] threads: Option<usize>,
    merge: Option<Vec<PathBuf>>,
    reuse: Option<Vec<PathBuf>>,
    progress: Option<Bound<'_, PyAny>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    use t::study::{Event, Shard, StudySettings, StudyStart};
    let Val::Map(mut m) = kwargs_val(settings)? else {
        unreachable!("keywords are a map")
    };
    let progress = PyProgress::new(progress)?;
    let mut shard_state = None;
    let (r, settings) = if let Some(dirs) = merge {
        if !m.is_empty() || config.is_some() || shard.is_some() || reuse.is_some() {
            return Err(value_err(
                "study: merge takes only the folders to merge and out",
            ));
        }
        let r = py
            .detach(|| t::study::merge(&dirs, &out))
            .map_err(task_err)?;
        (r, json!({"merge": dirs, "out": out}))
    } else {
        let start = if m.is_empty() && config.is_none() {
            StudyStart::Resume
        } else {
            if !m.iter().any(|(k, _)| k == "study") {
                return Err(value_err(
                    "study: settings and config need study (without them the study in out is resumed)",
                ));
            }
            if let Some(p) = &config {
                if m.iter().any(|(k, _)| k == "base") {
                    return Err(value_err("study: give base or config, not both"));
                }
                let base: t::train::TrainSettings = t::from_toml(
                    &format!("invalid config {}", p.display()),
                    &read_text("config", p)?,
                )
                .map_err(task_err)?;
                let base = crate::settings::to_val("base", &to_py(py, &base)?)?;
                m.push(("base".into(), base));
            }
            let s: StudySettings = crate::settings::from_val("study", Val::Map(m))?;
            s.plan().map_err(task_err)?;
            StudyStart::New(Box::new(s))
        };
        let shard: Shard = match &shard {
            Some(s) => s.parse().map_err(value_err)?,
            None => Shard::ALL,
        };
        let threads =
            threads.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()));
        let reuse = reuse.unwrap_or_default();
        let sources = t::study::reuse_sources(&reuse).map_err(task_err)?;
        let sweep = t::study::open(&out, start).map_err(task_err)?;
        let reused = t::study::reuse(&sweep, &sources).map_err(task_err)?;
        // What `benthic study` reports before it runs (its `warning:` lines are `damaged`).
        shard_state = Some(t::study::shard_state(&sweep, shard));
        let settings = json!({"plan": sweep.plan, "shard": shard.to_string(), "threads": threads, "reuse": reuse, "reused": reused});
        let on_event = |e: Event| {
            progress.call_with(|py| {
                let info = PyDict::new(py);
                let (name, run) = match e {
                    Event::Started { spec, from_episode } => {
                        info.set_item("from_episode", from_episode)?;
                        ("started", spec.index)
                    }
                    Event::Episode { spec, episode } => {
                        info.set_item("episode", episode)?;
                        ("episode", spec.index)
                    }
                    Event::Finished { result } => {
                        let d = to_py(py, result)?;
                        return ("finished", result.spec.index, d).into_pyobject(py);
                    }
                };
                (name, run, info).into_pyobject(py)
            })
        };
        let r = interrupt::detach(py, || t::study::run(sweep, shard, threads, &on_event))?
            .outcome(py, progress, task_err)?;
        (r, settings)
    };
    let written = py
        .detach(|| benthic_report::study::write_outputs(&r))
        .map_err(report_err)?;
    let summary = serde_json::to_value(&r.report).map_err(value_err)?;
    let data = PyDict::new(py);
    data.set_item("runs", columns(py, &r.results)?)?;
    data.set_item("files", written.0)?;
    data.set_item("out", r.sweep.dir.clone())?;
    data.set_item("runs_done", r.runs_done)?;
    data.set_item("shard_state", to_py(py, &shard_state)?)?;
    data.set_item("seconds", r.seconds)?;
    PyTaskResult::new("study", &settings, summary, data, Arc::new(r))
}

/// Every figure and table of the paper (`benthic reproduce`), from the paper registry
/// (`benthic_report::paper::ITEMS`) into `out`, with `index.md` and `index.html`. `only`: a list
/// of item ids (`reproduce --only`); `quick`: shorter learning runs; `list=True` returns the
/// items (`reproduce --list --json`: `id`, `title`, `paper_numbers`, `entries` with the paper's
/// captions) without making them.
/// `progress(done, total, message)` is called per item. Summary: `entries` (title, the paper's
/// caption, images, body, data) and `index`.
#[pyfunction]
#[pyo3(signature = (out = None, *, quick = false, only = None, list = false, progress = None))]
pub fn reproduce<'py>(
    py: Python<'py>,
    out: Option<PathBuf>,
    quick: bool,
    only: Option<Bound<'py, PyAny>>,
    list: bool,
    progress: Option<Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    use benthic_report::reproduce::ReproduceSettings;
    let only = match only {
        None => None,
        Some(o) => Some(match crate::settings::to_val("only", &o)? {
            Val::Str(s) => s.split(',').map(|x| x.trim().to_string()).collect(),
            v => crate::settings::from_val::<Vec<String>>("reproduce only", v)?,
        }),
    };
    let mut s = ReproduceSettings {
        quick,
        only,
        ..ReproduceSettings::default()
    };
    if let Some(o) = out {
        s.out = o;
    }
    if list {
        let items = s.listed().map_err(report_err)?;
        let rows = benthic_report::paper::items_json(&items);
        return json_to_py(py, &Value::Array(rows));
    }
    s.items().map_err(report_err)?;
    let progress = PyProgress::new(progress)?;
    let r = interrupt::detach(py, || benthic_report::reproduce::run(&s, &progress))?
        .outcome(py, progress, report_err)?;
    let summary = json!({"entries": r.entries, "index": r.index});
    let data = PyDict::new(py);
    data.set_item("index", r.index.clone())?;
    let res = PyTaskResult::new("reproduce", &s, summary, data, Arc::new(r))?;
    Ok(res.into_pyobject(py)?.into_any())
}
