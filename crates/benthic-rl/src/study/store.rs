//! A study directory on disk: the plan, one result file per finished run, checkpoints of the
//! unfinished ones; resume, parallel runs and the merge of shards.
//!
//! # Files of a study directory
//! * `sweep.json`: the plan (study, episodes, base configuration, rule, every run's id, seed and
//!   settings). A restarted study must have the same plan.
//! * `runs/<id>.json`: one [`RunResult`] per finished run, written atomically (temporary file,
//!   rename), so a file that exists is complete.
//! * `checkpoints/<id>.bin`: the [`Trainer`] checkpoint of an unfinished run (every
//!   `checkpoint_every` episodes), removed once the result is written.
//!
//! A restarted study skips runs with a result and resumes the others from their checkpoints;
//! [`merge`] joins the directories of shards ([`Shard`]) into one, and [`Sweep::reuse`] takes the
//! finished runs of another plan that are runs of this one too (a study grown from a smaller one).
//!
//! # Damaged files
//! * `sweep.json` that does not parse, is of another format, or whose runs are not the ones its
//!   own settings plan, is refused ([`Sweep::open`]).
//! * A result file counts only if it parses, belongs to its run and is whole (one reward per
//!   episode, finite numbers); otherwise the run is not finished and runs again, overwriting it
//!   ([`Sweep::is_finished`]), and reading the results names it ([`Sweep::results`]).
//! * A checkpoint that is truncated, corrupt (its CRC-32) or of another version stops the resume
//!   with an error naming the file ("delete it to restart the run from scratch"): the run is
//!   never silently restarted, so no finished work is thrown away unasked. [`merge`] copies only
//!   checkpoints that load.
//! * Temporaries left by a writer killed mid-write are removed when a study starts
//!   ([`Sweep::run`]).

use super::report::best_average;
use super::{io_err, read_err, report, Plan, Report, RunSpec, Shard, SweepError, FORMAT};
use crate::gait::{classify, GaitKind, StepSummary};
use crate::train::Trainer;
use crate::RlError;
use benthic_model::engine::StepCommand;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// The greedy policy's episode at the end of a run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Greedy {
    /// Cumulative reward.
    pub reward: f64,
    /// Gait class.
    pub gait: GaitKind,
    /// Stances taken.
    pub steps: usize,
    /// Consecutive stances on different legs.
    pub leg_switches: usize,
    /// Final forward position (L).
    pub distance: f64,
    /// Final lateral position (L).
    pub final_x: f64,
    /// The commands, to replay it with [`crate::train::replay`].
    pub commands: Vec<StepCommand>,
}

/// The result of a finished run (`runs/<id>.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunResult {
    /// Its plan entry.
    pub spec: RunSpec,
    /// Episodes run.
    pub episodes: usize,
    /// Environment steps (stances) taken in training.
    pub env_steps: u64,
    /// Reward of the last training episode.
    pub final_reward: f64,
    /// Running average at the last episode.
    pub final_average: f64,
    /// Highest running average over full windows.
    pub best_average: f64,
    /// Its episode.
    pub best_average_episode: usize,
    /// Highest training-episode reward.
    pub best_reward: f64,
    /// First episode of each gait kind in training.
    pub first_seen: BTreeMap<GaitKind, usize>,
    /// First greedy evaluation (training episodes done) at which the noise-free policy showed each
    /// gait kind ([`Trainer::first_seen_greedy`]; empty for runs without evaluations).
    #[serde(default)]
    pub first_seen_greedy: BTreeMap<GaitKind, usize>,
    /// The greedy policy's episode.
    pub greedy: Greedy,
    /// Whether the run converged (the plan's rule).
    pub converged: bool,
    /// Episode rewards.
    pub rewards: Vec<f64>,
    /// Running averages (window `average_window`).
    pub averages: Vec<f64>,
    /// Wall seconds of the invocation that finished the run (from its start or resume point).
    /// Never part of the report.
    pub seconds: f64,
}

/// Summarises a finished trainer.
pub fn summarize(
    plan: &Plan,
    spec: &RunSpec,
    t: &Trainer,
    seconds: f64,
) -> Result<RunResult, RlError> {
    let steps = t.policy().rollout()?;
    let summaries: Vec<StepSummary> = steps.iter().map(|s| StepSummary::of(&s.stance)).collect();
    let gait = classify(&summaries, &t.config.gait);
    let last = steps.last().map(|s| s.obs).unwrap_or([0.0; 4]);
    let greedy = Greedy {
        reward: steps.iter().map(|s| s.reward).sum(),
        gait,
        steps: steps.len(),
        leg_switches: steps
            .windows(2)
            .filter(|w| w[0].stance.command.leg != w[1].stance.command.leg)
            .count(),
        distance: last[1],
        final_x: last[0],
        commands: steps.iter().map(|s| s.stance.command).collect(),
    };
    let rewards: Vec<f64> = t.curve.iter().map(|e| e.reward).collect();
    let averages: Vec<f64> = t.curve.iter().map(|e| e.average).collect();
    let window = t.config.average_window;
    let (best_average, best_average_episode) = best_average(&averages, window);
    Ok(RunResult {
        spec: spec.clone(),
        episodes: t.episode,
        env_steps: t.env_steps,
        final_reward: rewards.last().copied().unwrap_or(f64::NAN),
        final_average: averages.last().copied().unwrap_or(f64::NAN),
        best_average,
        best_average_episode,
        best_reward: rewards.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        first_seen: t.first_seen.clone(),
        first_seen_greedy: t.first_seen_greedy.clone(),
        converged: plan.rule.converged(gait, &averages, window),
        greedy,
        rewards,
        averages,
        seconds,
    })
}

/// What a running study reports (from several threads at once).
#[derive(Debug, Clone, PartialEq)]
pub enum Event<'a> {
    /// A run starts (`from_episode > 0`: resumed from its checkpoint).
    Started {
        /// The run.
        spec: &'a RunSpec,
        /// Episodes already done.
        from_episode: usize,
    },
    /// A run finished an episode.
    Episode {
        /// The run.
        spec: &'a RunSpec,
        /// Its episode number.
        episode: usize,
    },
    /// A run finished and its result is written.
    Finished {
        /// The result.
        result: &'a RunResult,
    },
}

/// A study directory and its plan (module documentation).
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The directory.
    pub dir: PathBuf,
    /// The plan.
    pub plan: Plan,
}

/// Writes `bytes` to `path` atomically with the one writer of `benthic-io` (a unique temporary
/// file in the same folder, synced, renamed).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    benthic_io::write_atomic(path, bytes).map_err(|e| SweepError::Io(e.to_string()))
}

impl Sweep {
    /// Opens `dir` for `plan`: writes `sweep.json` in a new directory, or checks that an existing
    /// one holds the same plan.
    pub fn create(dir: &Path, plan: Plan) -> Result<Sweep, SweepError> {
        let manifest = dir.join("sweep.json");
        let text = plan.to_json();
        match benthic_io::read_text(&manifest) {
            Ok(old) if old == text => {}
            Ok(old) => {
                let what = benthic_io::settings::from_json::<Plan>(&old)
                    .map(|p| format!("study {}, {} episodes", p.study.name(), p.episodes))
                    .unwrap_or_else(|_| "something else".into());
                return Err(SweepError::Input(format!(
                    "{} holds another sweep ({what}): use another --out or the same settings",
                    dir.display()
                )));
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                write_atomic(&manifest, text.as_bytes())?;
            }
            Err(e) => return Err(read_err(&manifest)(e)),
        }
        Ok(Sweep {
            dir: dir.to_path_buf(),
            plan,
        })
    }

    /// Opens an existing study directory.
    pub fn open(dir: &Path) -> Result<Sweep, SweepError> {
        let manifest = dir.join("sweep.json");
        let text = benthic_io::read_text(&manifest).map_err(|e| {
            SweepError::Input(format!(
                "{} is not a sweep directory (cannot read {}: {e})",
                dir.display(),
                manifest.display()
            ))
        })?;
        // `from_json`'s messages are one line already.
        let plan: Plan = benthic_io::settings::from_json(&text)
            .map_err(|e| SweepError::Input(format!("invalid {}: {e}", manifest.display())))?;
        // Settings added to the configuration since the sweep was planned take their defaults,
        // so finished sweeps stay readable; `create` still refuses to mix plans.
        if plan.format != FORMAT {
            return Err(SweepError::Input(format!(
                "{}: format {} of another version (expected {FORMAT})",
                manifest.display(),
                plan.format
            )));
        }
        // The runs (their ids name files) must be the ones the plan's own settings give.
        let rebuilt = Plan::with_rule(
            plan.study,
            plan.base.clone(),
            Some(plan.episodes),
            plan.runs_per_weighting,
            plan.rule.clone(),
        )
        .map_err(|e| SweepError::Input(format!("invalid {}: {e}", manifest.display())))?;
        if rebuilt != plan {
            return Err(SweepError::Input(format!(
                "invalid {}: its runs are not the ones its settings plan (edited or corrupt); delete the directory or restore the file",
                manifest.display()
            )));
        }
        Ok(Sweep {
            dir: dir.to_path_buf(),
            plan,
        })
    }

    /// Path of a run's result.
    pub fn result_path(&self, spec: &RunSpec) -> PathBuf {
        self.dir.join("runs").join(format!("{}.json", spec.id))
    }

    /// Path of a run's checkpoint.
    pub fn checkpoint_path(&self, spec: &RunSpec) -> PathBuf {
        self.dir
            .join("checkpoints")
            .join(format!("{}.bin", spec.id))
    }

    /// Whether a run has its result: a result file that parses and belongs to the run (a
    /// truncated or corrupt one does not count, and the run is run again).
    pub fn is_finished(&self, spec: &RunSpec) -> bool {
        matches!(self.read_result(spec), Ok(Some(_)))
    }

    /// Why a run's result file, present, does not count (so that the run is run again), or
    /// `None` when it counts or there is none: a resumed study says so rather than rerun it
    /// without a word.
    pub fn damaged_result(&self, spec: &RunSpec) -> Option<String> {
        match self.result_file(spec) {
            Ok(ResultFile::Damaged(why)) => Some(why),
            Err(e) => Some(e.to_string()),
            Ok(_) => None,
        }
    }

    /// The unfinished runs of a shard, in plan order.
    pub fn todo(&self, shard: Shard) -> Vec<&RunSpec> {
        self.plan
            .runs
            .iter()
            .filter(|s| shard.contains(s.index) && !self.is_finished(s))
            .collect()
    }

    /// Episodes already done by a run (from its checkpoint; 0 if none).
    pub fn done_episodes(&self, spec: &RunSpec) -> usize {
        Trainer::load(&self.checkpoint_path(spec)).map_or(0, |t| t.episode)
    }

    /// Runs (or resumes) one run and writes its result.
    pub fn run_one(
        &self,
        spec: &RunSpec,
        on: &(dyn Fn(Event) + Sync),
    ) -> Result<RunResult, SweepError> {
        let ck = self.checkpoint_path(spec);
        let cfg = self.plan.config(spec);
        let mut t = if ck.is_file() {
            let t = Trainer::load(&ck)?;
            if t.config != cfg {
                return Err(SweepError::Input(format!(
                    "checkpoint {} belongs to other settings: remove it",
                    ck.display()
                )));
            }
            t
        } else {
            Trainer::new(cfg)?
        };
        on(Event::Started {
            spec,
            from_episode: t.episode,
        });
        let started = Instant::now();
        t.run(Some(&ck), |rec, _| {
            on(Event::Episode {
                spec,
                episode: rec.episode,
            })
        })?;
        let result = summarize(&self.plan, spec, &t, started.elapsed().as_secs_f64())?;
        let mut text = serde_json::to_string(&result)
            .map_err(|e| SweepError::Io(format!("{}: {e}", spec.id)))?;
        text.push('\n');
        write_atomic(&self.result_path(spec), text.as_bytes())?;
        match std::fs::remove_file(&ck) {
            Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(io_err(&ck)(e)),
            _ => {}
        }
        on(Event::Finished { result: &result });
        Ok(result)
    }

    /// Runs every unfinished run of `shard` on a pool of `threads` threads, one run per thread.
    /// Returns the number of runs it ran.
    pub fn run(
        &self,
        shard: Shard,
        threads: usize,
        on: &(dyn Fn(Event) + Sync),
    ) -> Result<usize, SweepError> {
        // Temporaries of writers killed mid-write (this process is the directory's only writer).
        for d in [
            self.dir.clone(),
            self.dir.join("runs"),
            self.dir.join("checkpoints"),
        ] {
            benthic_io::remove_stale_temporaries(&d);
        }
        let todo = self.todo(shard);
        // Leftovers of a run finished just before a kill.
        for s in &self.plan.runs {
            if self.is_finished(s) {
                let _ = std::fs::remove_file(self.checkpoint_path(s));
            }
        }
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads.max(1))
            .build()
            .map_err(|e| SweepError::Io(format!("thread pool: {e}")))?;
        pool.install(|| {
            todo.par_iter()
                .with_max_len(1)
                .try_for_each(|s| self.run_one(s, on).map(|_| ()))
        })?;
        Ok(todo.len())
    }

    /// The results present, in plan order (each checked against its plan entry).
    pub fn results(&self) -> Result<Vec<RunResult>, SweepError> {
        let mut out = Vec::new();
        for s in &self.plan.runs {
            if let Some(r) = self.read_result(s)? {
                out.push(r);
            }
        }
        Ok(out)
    }

    /// A run's result, refusing a damaged file with its reason and the advice to delete it.
    fn read_result(&self, spec: &RunSpec) -> Result<Option<RunResult>, SweepError> {
        match self.result_file(spec)? {
            ResultFile::Missing => Ok(None),
            ResultFile::Whole(r) => Ok(Some(*r)),
            ResultFile::Damaged(why) => Err(SweepError::Input(format!("{why}; {DELETE_TO_RERUN}"))),
        }
    }

    /// What a run's result file holds; an error only when it cannot be read.
    fn result_file(&self, spec: &RunSpec) -> Result<ResultFile, SweepError> {
        let p = self.result_path(spec);
        let text = match benthic_io::read_text(&p) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(ResultFile::Missing),
            Err(e) => return Err(read_err(&p)(e)),
        };
        let damaged = |what: String| {
            Ok(ResultFile::Damaged(format!(
                "invalid {}: {what}",
                p.display()
            )))
        };
        let mut r: RunResult = match benthic_io::settings::from_json(&text) {
            Ok(r) => r,
            Err(e) => return damaged(e),
        };
        if let Err(what) = check_result(&r, self.plan.episodes) {
            return damaged(what);
        }
        // The report applies the plan's rule to the stored curve and gait, so it never depends
        // on which version of the rule wrote the file.
        r.converged =
            self.plan
                .rule
                .converged(r.greedy.gait, &r.averages, self.plan.base.average_window);
        if &r.spec != spec {
            return Ok(ResultFile::Damaged(format!(
                "{} is not the result of run {} of this plan",
                p.display(),
                spec.id
            )));
        }
        Ok(ResultFile::Whole(Box::new(r)))
    }

    /// Takes the finished runs of other study directories that are runs of this plan too: a run
    /// of `from` whose full training configuration (seed, varied settings, base, episodes) is
    /// the one this plan gives a still unfinished run is that run, since training depends on
    /// nothing else. Its result is copied with this plan's entry (id, index) and any checkpoint of
    /// the run here is removed. So a study can grow (more repeats, or `all` after one study)
    /// without rerunning what is done. Returns the number of runs taken.
    ///
    /// Every result taken must be whole ([`Sweep::results`]'s checks); a damaged one stops with
    /// an error naming its file.
    pub fn reuse(&self, from: &[Sweep]) -> Result<usize, SweepError> {
        let mut taken = 0;
        for spec in &self.plan.runs {
            if self.is_finished(spec) {
                continue;
            }
            let cfg = self.plan.config(spec);
            let found = from.iter().find_map(|o| {
                o.plan
                    .runs
                    .iter()
                    .find(|s| o.plan.config(s) == cfg)
                    .map(|s| (o, s))
            });
            let Some((o, s)) = found else { continue };
            let Some(mut r) = o.read_result(s)? else {
                continue;
            };
            r.spec = spec.clone();
            r.converged =
                self.plan
                    .rule
                    .converged(r.greedy.gait, &r.averages, self.plan.base.average_window);
            let mut text = serde_json::to_string(&r)
                .map_err(|e| SweepError::Io(format!("{}: {e}", spec.id)))?;
            text.push('\n');
            write_atomic(&self.result_path(spec), text.as_bytes())?;
            let ck = self.checkpoint_path(spec);
            match std::fs::remove_file(&ck) {
                Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(io_err(&ck)(e)),
                _ => {}
            }
            taken += 1;
        }
        Ok(taken)
    }

    /// The study report of the results present.
    pub fn report(&self) -> Result<Report, SweepError> {
        Ok(report(&self.plan, &self.results()?))
    }
}

/// Checks that a result read from a file is whole: `episodes` episodes, one reward and one
/// running average per episode, finite numbers, the greedy episode's commands.
/// The advice at the end of a damaged result's message.
const DELETE_TO_RERUN: &str = "delete it to run the run again";

/// What a run's result file holds.
enum ResultFile {
    /// No file: the run is not finished.
    Missing,
    /// A whole result of the run.
    Whole(Box<RunResult>),
    /// A file that does not hold a whole result of the run, and why.
    Damaged(String),
}

fn check_result(r: &RunResult, episodes: usize) -> Result<(), String> {
    if r.episodes != episodes || r.rewards.len() != episodes || r.averages.len() != episodes {
        return Err(format!(
            "{} episodes, {} rewards and {} running averages where the plan has {episodes} episodes",
            r.episodes,
            r.rewards.len(),
            r.averages.len()
        ));
    }
    let g = &r.greedy;
    let numbers = [
        r.final_reward,
        r.final_average,
        r.best_average,
        r.best_reward,
        r.seconds,
        g.reward,
        g.distance,
        g.final_x,
    ];
    if !numbers
        .iter()
        .chain(&r.rewards)
        .chain(&r.averages)
        .all(|x| x.is_finite())
    {
        return Err("a number is not finite".into());
    }
    // Weights of at most 1e3 on speeds of order 1 over at most 1e5 stances: no episode earns
    // this much (and the curves could not be drawn).
    const MOST_REWARD: f64 = 1e12;
    let rewards = [
        r.final_reward,
        r.final_average,
        r.best_average,
        r.best_reward,
        g.reward,
    ];
    if let Some(x) = rewards
        .iter()
        .chain(&r.rewards)
        .chain(&r.averages)
        .find(|x| x.abs() > MOST_REWARD)
    {
        return Err(format!(
            "a reward of {}, beyond the +-1e12 any episode can earn",
            benthic_model::show(*x)
        ));
    }
    if g.steps != g.commands.len() || g.leg_switches >= g.steps.max(1) {
        return Err(format!(
            "greedy episode of {} steps with {} commands and {} leg switches",
            g.steps,
            g.commands.len(),
            g.leg_switches
        ));
    }
    Ok(())
}

/// Joins study directories of one plan (shards) into `out`: copies each finished run's result
/// (and the checkpoint of a run finished nowhere, so `out` can be resumed). Two copies of one run
/// must agree in everything but timing.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<Sweep, SweepError> {
    let first = dirs
        .first()
        .ok_or_else(|| SweepError::Input("merge: expected at least one directory".into()))?;
    let base = Sweep::open(first)?;
    let mut sweeps = vec![base.clone()];
    for d in &dirs[1..] {
        let s = Sweep::open(d)?;
        if s.plan != base.plan {
            return Err(SweepError::Input(format!(
                "{} holds another sweep than {} (study, episodes, settings or rule differ)",
                d.display(),
                first.display()
            )));
        }
        sweeps.push(s);
    }
    // Every result is read and checked before anything is written: a damaged one stops the
    // merge with its name and no half-made folder.
    let mut holders: Vec<Option<&Sweep>> = Vec::with_capacity(base.plan.runs.len());
    for spec in &base.plan.runs {
        let mut found: Option<(RunResult, &Sweep)> = None;
        for s in &sweeps {
            if let Some(r) = s.read_result(spec)? {
                match &found {
                    Some((f, fs)) => {
                        let (mut a, mut b) = (f.clone(), r.clone());
                        a.seconds = 0.0;
                        b.seconds = 0.0;
                        if a != b {
                            return Err(SweepError::Input(format!(
                                "run {} differs between {} and {}",
                                spec.id,
                                fs.dir.display(),
                                s.dir.display()
                            )));
                        }
                    }
                    None => found = Some((r, s)),
                }
            }
        }
        holders.push(found.map(|(_, s)| s));
    }
    let target = Sweep::create(out, base.plan.clone())?;
    for (spec, found) in base.plan.runs.iter().zip(holders) {
        match found {
            Some(s) if s.dir != target.dir => {
                let src = s.result_path(spec);
                let bytes = benthic_io::read_limited(&src, benthic_io::MAX_TEXT_INPUT)
                    .map_err(read_err(&src))?;
                write_atomic(&target.result_path(spec), &bytes)?;
                let _ = std::fs::remove_file(target.checkpoint_path(spec));
            }
            Some(_) => {}
            None => {
                // The most advanced checkpoint that loads, if any.
                let best = sweeps
                    .iter()
                    .filter(|s| s.dir != target.dir && s.checkpoint_path(spec).is_file())
                    .filter_map(|s| Trainer::load(&s.checkpoint_path(spec)).ok().map(|t| (s, t)))
                    .max_by_key(|(_, t)| t.episode)
                    .map(|(s, _)| s);
                if let Some(s) = best {
                    let src = s.checkpoint_path(spec);
                    let bytes = benthic_io::read_limited(&src, crate::train::MAX_CHECKPOINT_BYTES)
                        .map_err(read_err(&src))?;
                    write_atomic(&target.checkpoint_path(spec), &bytes)?;
                }
            }
        }
    }
    Ok(target)
}
