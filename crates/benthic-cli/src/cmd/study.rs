//! `benthic study` (alias `sweep`): the paper's learning studies (Methods: 27 hyperparameter runs,
//! the reward weightings), in parallel over runs, resumable, shardable across cluster nodes, and
//! `benthic study merge` to join the shards into one report.

use super::input_error;
use crate::output::{print_json, report};
use anyhow::Result;
use benthic_tasks::study::{self as task, Event, Shard, StudySettings, StudyStart};
use benthic_tasks::train::TrainSettings;
use indicatif::{ProgressBar, ProgressStyle};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

/// Runs a learning study (or a shard of it) into a study directory; `merge` joins shards.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    args_conflicts_with_subcommands = true,
    after_help = "Examples:\n  benthic study --study hyperparameters --out out/sweep-hp\n  benthic study --study all --episodes 1000 --threads 2 --out out/sweep\n  benthic study --out out/sweep                      (resume: the plan is DIR/sweep.json)\n  benthic study --study all --shard 3/8 --out shards/3   (one share of the runs)\n  benthic study --study all --runs-per-weighting 20 --reuse data/study-paper-scale --out out/k20   (grow a study)\n  benthic study merge shards/0 shards/1 --out out/sweep"
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<StudyCommand>,
    /// Study: hyperparameters (27 runs), reward-weights (3 x K runs), all, or algorithms (DDPG, TD3,
    /// SAC x K runs). May be left out to resume the sweep in --out.
    #[arg(long)]
    pub study: Option<String>,
    /// Episodes per run (default: the config's, 5000 as in the paper).
    #[arg(long)]
    pub episodes: Option<i64>,
    /// Runs per reward weighting (or per algorithm), K.
    #[arg(long, default_value_t = default_runs_per_weighting())]
    pub runs_per_weighting: i64,
    /// Base TOML settings of every run (as `benthic train --config`); the study sets the seed,
    /// noise, discount, learning rates and reward weights.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Run only shard I of N: the runs with plan index % N == I.
    #[arg(long, allow_hyphen_values = true)]
    pub shard: Option<String>,
    /// Runs in parallel (each single-threaded; default: all cores).
    #[arg(long)]
    pub threads: Option<i64>,
    /// Sweep directory (results, checkpoints, report).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Take the finished runs of this study directory that are runs of this plan too (same seed,
    /// settings and episodes), to grow a study from a smaller one; may be repeated.
    #[arg(long, value_name = "DIR")]
    pub reuse: Vec<PathBuf>,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `benthic study` subcommands.
#[derive(clap::Subcommand, Debug)]
pub enum StudyCommand {
    /// Joins sweep directories of one study (shards) into one with the full report.
    #[command(after_help = "Example:\n  benthic study merge shards/0 shards/1 --out out/sweep")]
    Merge(MergeArgs),
}

/// `benthic study merge`.
#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// Sweep directories (from `benthic study --shard`).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output sweep directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The library's runs per weighting, as `--runs-per-weighting` takes them (a signed integer, so
/// that a negative one is refused by name rather than by clap).
fn default_runs_per_weighting() -> i64 {
    i64::try_from(StudySettings::default().runs_per_weighting).unwrap_or(i64::MAX)
}

fn count(name: &str, v: i64, max: i64) -> Result<usize> {
    if (1..=max).contains(&v) {
        Ok(v as usize)
    } else {
        Err(input_error(format!(
            "invalid --{name} {v}: expected an integer from 1 to {max}"
        )))
    }
}

fn base_config(path: Option<&Path>) -> Result<TrainSettings> {
    match path {
        Some(p) => {
            let text = benthic_io::read_text(p)
                .map_err(|e| input_error(format!("cannot read config {}: {e}", p.display())))?;
            Ok(benthic_tasks::from_toml(
                &format!("invalid config {}", p.display()),
                &text,
            )?)
        }
        None => Ok(TrainSettings::default()),
    }
}

impl TryFrom<&Args> for StudyStart {
    type Error = anyhow::Error;
    fn try_from(a: &Args) -> Result<Self> {
        let Some(study) = &a.study else {
            if a.config.is_some() || a.episodes.is_some() {
                return Err(input_error(
                    "--config and --episodes need --study (without it the study in --out is resumed)",
                ));
            }
            return Ok(StudyStart::Resume);
        };
        let s = StudySettings {
            study: study.parse()?,
            episodes: a
                .episodes
                .map(|n| count("episodes", n, task::MAX_EPISODES as i64))
                .transpose()?,
            runs_per_weighting: count(
                "runs-per-weighting",
                a.runs_per_weighting,
                task::MAX_RUNS_PER_WEIGHTING as i64,
            )?,
            base: base_config(a.config.as_deref())?,
        };
        s.plan()?;
        Ok(StudyStart::New(Box::new(s)))
    }
}

/// `benthic study` (and `benthic study merge`).
pub fn run(a: &Args) -> Result<()> {
    if let Some(StudyCommand::Merge(m)) = &a.command {
        super::output_folder(&m.out)?;
        let r = task::merge(&m.dirs, &m.out)?;
        let w = benthic_report::study::write_outputs(&r)?;
        report(&w);
        crate::errln!(
            "merged {} directories: {} of {} runs",
            m.dirs.len(),
            r.report.finished,
            r.report.planned
        );
        if m.json {
            print_json(&r.report)?;
        }
        return Ok(());
    }
    let out = a
        .out
        .clone()
        .ok_or_else(|| input_error("--out DIR is required"))?;
    let shard: Shard = match &a.shard {
        Some(s) => s.parse()?,
        None => Shard::ALL,
    };
    let threads = match a.threads {
        Some(t) => count("threads", t, task::MAX_THREADS as i64)?,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let start = StudyStart::try_from(a)?;
    let sources = task::reuse_sources(&a.reuse)?;
    if matches!(start, StudyStart::New(_)) {
        super::output_folder(&out)?;
    }
    let sweep = task::open(&out, start)?;
    if !sources.is_empty() {
        let n = task::reuse(&sweep, &sources)?;
        crate::errln!(
            "took {n} finished run{} from {}",
            if n == 1 { "" } else { "s" },
            a.reuse
                .iter()
                .map(|d| d.display().to_string())
                .collect::<Vec<_>>()
                .join(", ")
        );
    }
    let state = task::shard_state(&sweep, shard);
    for why in &state.damaged {
        crate::errln!("warning: {why}: running the run again");
    }
    if state.finished > 0 || state.resumed > 0 {
        crate::errln!(
            "{} runs already finished, {} resume from checkpoints, {} to start",
            state.finished,
            state.resumed,
            state.todo - state.resumed
        );
    }
    let pb = ProgressBar::new(state.episodes_left);
    pb.set_style(
        ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} episodes, {msg} (left {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let total = state.todo;
    let (done, conv) = (AtomicUsize::new(0), AtomicUsize::new(0));
    pb.set_message(format!("runs 0/{total}"));
    let (study, planned) = (sweep.plan.study, sweep.plan.runs.len());
    let r = task::run(sweep, shard, threads, &|e| match e {
        Event::Episode { .. } => pb.inc(1),
        Event::Finished { result } => {
            let d = done.fetch_add(1, Ordering::Relaxed) + 1;
            let c = conv.fetch_add(usize::from(result.converged), Ordering::Relaxed)
                + usize::from(result.converged);
            pb.set_message(format!("runs {d}/{total}, {c} converged"));
        }
        Event::Started { .. } => {}
    })?;
    pb.finish_and_clear();
    crate::errln!(
        "{} runs of {} ({planned} planned, shard {shard}) in {:.1} s on {threads} thread{}",
        r.runs_done,
        study.name(),
        r.seconds,
        if threads == 1 { "" } else { "s" }
    );
    let w = benthic_report::study::write_outputs(&r)?;
    report(&w);
    if !r.report.complete {
        crate::errln!(
            "{} of {} runs finished: merge the other shards with `benthic study merge`",
            r.report.finished,
            r.report.planned
        );
    }
    if a.json {
        print_json(&r.report)?;
    }
    Ok(())
}
