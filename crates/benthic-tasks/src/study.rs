//! The paper's learning studies (Methods: 27 hyperparameter runs, the reward weightings 1:3, 1:1
//! and 3:1), in parallel over runs, resumable, shardable across cluster nodes and merged, over
//! `benthic_rl::study` (plan, store, report).

use crate::{check_count, input, Result};
pub use benthic_rl::study::{
    merge as merge_dirs, Event, Plan, Report, RunResult, Shard, Study, Sweep, SweepError,
    MAX_EPISODES, MAX_RUNS_PER_WEIGHTING, MAX_STUDY_EPISODES,
};
use benthic_rl::train::TrainConfig;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

/// A new study.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StudySettings {
    /// `hyperparameters` (27 runs), `reward-weights` (3 x K runs), `all`, or `algorithms` (DDPG,
    /// TD3 and SAC, K runs each).
    pub study: Study,
    /// Episodes per run (none: the base's, 5000 as in the paper).
    pub episodes: Option<usize>,
    /// Runs per reward weighting, K.
    pub runs_per_weighting: usize,
    /// The settings of every run; the study sets the seed, noise, discount, learning rates and
    /// reward weights.
    pub base: TrainConfig,
}

impl Default for StudySettings {
    fn default() -> Self {
        StudySettings {
            study: Study::Hyperparameters,
            episodes: None,
            runs_per_weighting: 20,
            base: TrainConfig::default(),
        }
    }
}

impl StudySettings {
    /// Checks every field and returns the plan.
    pub fn plan(&self) -> Result<Plan> {
        if let Some(n) = self.episodes {
            check_count("episodes", n, 1, MAX_EPISODES)?;
        }
        check_count(
            "runs_per_weighting",
            self.runs_per_weighting,
            1,
            MAX_RUNS_PER_WEIGHTING,
        )?;
        // The 27 hyperparameter runs are fixed; a K given for them would be stored and ignored.
        let k_default = StudySettings::default().runs_per_weighting;
        if self.study == Study::Hyperparameters && self.runs_per_weighting != k_default {
            return Err(input(format!(
                "invalid runs_per_weighting = {} for the hyperparameters study: its 27 runs are fixed (K applies to reward-weights, all and algorithms; leave it at {k_default})",
                self.runs_per_weighting
            )));
        }
        self.base.validate().map_err(|e| input(e.to_string()))?;
        Ok(Plan::new(
            self.study,
            self.base.clone(),
            self.episodes,
            self.runs_per_weighting,
        )?)
    }
}

/// Where a run of a study starts.
pub enum StudyStart {
    /// A new study directory with this plan.
    New(Box<StudySettings>),
    /// The study already in the directory (its `sweep.json`).
    Resume,
}

/// What is left of a shard when it starts.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct ShardState {
    /// Runs of the shard already finished.
    pub finished: usize,
    /// Unfinished runs that resume from a checkpoint.
    pub resumed: usize,
    /// Unfinished runs in all.
    pub todo: usize,
    /// Episodes left over all unfinished runs.
    pub episodes_left: u64,
    /// Why each result file that does not count does not (its run is among those to do).
    pub damaged: Vec<String>,
}

/// The state of a shard of a study directory.
pub fn shard_state(sweep: &Sweep, shard: Shard) -> ShardState {
    let todo = sweep.todo(shard);
    let episodes = sweep.plan.episodes;
    ShardState {
        finished: sweep
            .plan
            .runs
            .iter()
            .filter(|s| shard.contains(s.index) && sweep.is_finished(s))
            .count(),
        resumed: todo
            .iter()
            .filter(|s| sweep.checkpoint_path(s).is_file())
            .count(),
        todo: todo.len(),
        episodes_left: todo
            .iter()
            .map(|s| (episodes - sweep.done_episodes(s).min(episodes)) as u64)
            .sum(),
        damaged: todo
            .iter()
            .filter_map(|s| sweep.damaged_result(s))
            .collect(),
    }
}

/// A study directory after a run or a merge, with its results and report.
pub struct StudyResult {
    /// The directory and its plan.
    pub sweep: Sweep,
    /// Runs done by this invocation.
    pub runs_done: usize,
    /// Wall time of this invocation (s).
    pub seconds: f64,
    /// Every finished run's result.
    pub results: Vec<RunResult>,
    /// The statistics beside the paper's.
    pub report: Report,
}

/// The largest thread count accepted (each run is single-threaded).
pub const MAX_THREADS: usize = 256;

/// Opens (or creates) the study directory `dir`.
pub fn open(dir: &Path, start: StudyStart) -> Result<Sweep> {
    Ok(match start {
        StudyStart::New(s) => Sweep::create(dir, s.plan()?)?,
        StudyStart::Resume => {
            let manifest = dir.join("sweep.json");
            if !manifest.exists() {
                return Err(input(format!(
                    "no study to resume in {} (no sweep.json): a new study needs its name",
                    dir.display()
                )));
            }
            Sweep::open(dir).map_err(|e| {
                input(format!(
                    "cannot resume the study in {}: {e} (delete {} to start anew)",
                    dir.display(),
                    manifest.display()
                ))
            })?
        }
    })
}

/// Opens the study directories whose finished runs a new or resumed study may take
/// ([`reuse`]); checked before the study's own directory is touched.
pub fn reuse_sources(dirs: &[PathBuf]) -> Result<Vec<Sweep>> {
    dirs.iter()
        .map(|d| Sweep::open(d).map_err(|e| input(format!("cannot reuse {}: {e}", d.display()))))
        .collect()
}

/// Copies into `sweep` the finished runs of `from` that are runs of its plan too (same seed,
/// settings and episodes; [`Sweep::reuse`]), so a study grows from a smaller one without
/// rerunning what is done. Returns the number of runs taken.
pub fn reuse(sweep: &Sweep, from: &[Sweep]) -> Result<usize> {
    if let Some(same) = from.iter().find(|f| same_dir(&f.dir, &sweep.dir)) {
        return Err(input(format!(
            "cannot reuse {} in itself: give another study directory",
            same.dir.display()
        )));
    }
    Ok(sweep.reuse(from)?)
}

fn same_dir(a: &Path, b: &Path) -> bool {
    match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    }
}

/// Runs the shard's unfinished runs on `threads` threads, reporting every event.
pub fn run(
    sweep: Sweep,
    shard: Shard,
    threads: usize,
    on_event: &(dyn Fn(Event) + Sync),
) -> Result<StudyResult> {
    check_count("threads", threads, 1, MAX_THREADS)?;
    let started = Instant::now();
    let runs_done = sweep.run(shard, threads, on_event)?;
    let seconds = started.elapsed().as_secs_f64();
    finish(sweep, runs_done, seconds)
}

/// Joins study directories of one study (shards) into `out`.
pub fn merge(dirs: &[PathBuf], out: &Path) -> Result<StudyResult> {
    // A folder given twice merged with itself and was counted twice ("merged 2 directories").
    for (i, d) in dirs.iter().enumerate() {
        if dirs[..i].iter().any(|e| same_dir(e, d)) {
            return Err(input(format!(
                "cannot merge {} twice: give each study directory once",
                d.display()
            )));
        }
    }
    let sweep = merge_dirs(dirs, out)?;
    finish(sweep, 0, 0.0)
}

fn finish(sweep: Sweep, runs_done: usize, seconds: f64) -> Result<StudyResult> {
    let results = sweep.results()?;
    let report = benthic_rl::study::report(&sweep.plan, &results);
    Ok(StudyResult {
        sweep,
        runs_done,
        seconds,
        results,
        report,
    })
}
