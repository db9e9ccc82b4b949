//! `benthic sweep`: the paper's learning studies (Methods: 27 hyperparameter runs, the reward
//! weightings), in parallel over runs, resumable, shardable across cluster nodes, and
//! `benthic sweep merge` to join the shards into one report.

use super::input_error;
use super::reproduce::Entry;
use crate::files::{print_json, write_csv, write_json, write_text, ReportWritten, Written};
use crate::plot::{self, perr, Figure, MUTED, PALETTE, STABLE};
use anyhow::Result;
use benthic_rl::gait::GaitKind;
use benthic_rl::sweep::{
    merge, Event, Group, Plan, Report, RunResult, Shard, Study, Sweep, SweepError, DISCOUNT,
    LEARNING_RATE, NOISE,
};
use benthic_rl::train::TrainConfig;
use indicatif::{ProgressBar, ProgressStyle};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::time::Instant;

/// Runs a learning study (or a shard of it) into a sweep directory; `merge` joins shards.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    args_conflicts_with_subcommands = true,
    after_help = "Examples:\n  benthic sweep --study hyperparameters --out out/sweep-hp\n  benthic sweep --study all --episodes 1000 --threads 2 --out out/sweep\n  benthic sweep --out out/sweep                      (resume: the plan is DIR/sweep.json)\n  benthic sweep --study all --shard 3/8 --out shards/3   (one share of the runs)\n  benthic sweep merge shards/0 shards/1 --out out/sweep"
)]
pub struct Args {
    #[command(subcommand)]
    pub command: Option<SweepCommand>,
    /// Study: hyperparameters (27 runs), reward-weights (3 x K runs) or all. May be left out to
    /// resume the sweep in --out.
    #[arg(long)]
    pub study: Option<String>,
    /// Episodes per run (default: the config's, 5000 as in the paper).
    #[arg(long)]
    pub episodes: Option<i64>,
    /// Runs per reward weighting, K.
    #[arg(long, default_value_t = 20)]
    pub runs_per_weighting: i64,
    /// Base TOML settings of every run (as `benthic train --config`); the study sets the seed,
    /// noise, discount, learning rates and reward weights.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Run only shard I of N: the runs with plan index % N == I.
    #[arg(long)]
    pub shard: Option<String>,
    /// Runs in parallel (each single-threaded; default: all cores).
    #[arg(long)]
    pub threads: Option<i64>,
    /// Sweep directory (results, checkpoints, report).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// `benthic sweep` subcommands.
#[derive(clap::Subcommand, Debug)]
pub enum SweepCommand {
    /// Joins sweep directories of one study (shards) into one with the full report.
    #[command(after_help = "Example:\n  benthic sweep merge shards/0 shards/1 --out out/sweep")]
    Merge(MergeArgs),
}

/// `benthic sweep merge`.
#[derive(clap::Args, Debug)]
pub struct MergeArgs {
    /// Sweep directories (from `benthic sweep --shard`).
    #[arg(required = true)]
    pub dirs: Vec<PathBuf>,
    /// Output sweep directory.
    #[arg(long)]
    pub out: PathBuf,
    /// Print the report as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

fn sweep_err(e: SweepError) -> anyhow::Error {
    match e {
        SweepError::Input(m) => input_error(m),
        SweepError::Rl(benthic_rl::RlError::Config(m)) => input_error(m),
        e => anyhow::Error::new(e),
    }
}

fn base_config(path: Option<&Path>) -> Result<TrainConfig> {
    match path {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| input_error(format!("cannot read config {}: {e}", p.display())))?;
            let c: TrainConfig = toml::from_str(&text).map_err(|e| {
                input_error(format!(
                    "invalid config {}: {}",
                    p.display(),
                    e.message().trim()
                ))
            })?;
            c.validate().map_err(|e| input_error(e.to_string()))?;
            Ok(c)
        }
        None => Ok(TrainConfig::default()),
    }
}

fn positive(name: &str, v: i64, max: i64) -> Result<usize> {
    if (1..=max).contains(&v) {
        Ok(v as usize)
    } else {
        Err(input_error(format!(
            "invalid --{name} {v}: expected an integer from 1 to {max}"
        )))
    }
}

/// The plan of the arguments (or of the existing sweep in `out` when no study is given).
fn plan(a: &Args, out: &Path) -> Result<Plan> {
    let Some(study) = &a.study else {
        if a.config.is_some() || a.episodes.is_some() {
            return Err(input_error(
                "--config and --episodes need --study (without it the sweep in --out is resumed)",
            ));
        }
        return Sweep::open(out).map(|s| s.plan).map_err(|e| {
            input_error(format!(
                "--study is required for a new sweep ({})",
                sweep_err(e)
            ))
        });
    };
    let study: Study = study.parse().map_err(sweep_err)?;
    let episodes = a
        .episodes
        .map(|n| positive("episodes", n, 10_000_000))
        .transpose()?;
    let k = positive("runs-per-weighting", a.runs_per_weighting, 100_000)?;
    let base = base_config(a.config.as_deref())?;
    Plan::new(study, base, episodes, k).map_err(sweep_err)
}

/// `benthic sweep` (and `benthic sweep merge`).
pub fn run(a: &Args) -> Result<()> {
    if let Some(SweepCommand::Merge(m)) = &a.command {
        return run_merge(m);
    }
    let out = a
        .out
        .clone()
        .ok_or_else(|| input_error("--out DIR is required"))?;
    let shard: Shard = match &a.shard {
        Some(s) => s.parse().map_err(sweep_err)?,
        None => Shard::ALL,
    };
    let threads = match a.threads {
        Some(t) => positive("threads", t, 4096)?,
        None => std::thread::available_parallelism().map_or(1, |n| n.get()),
    };
    let sweep = if a.study.is_some() {
        Sweep::create(&out, plan(a, &out)?)
    } else {
        plan(a, &out)?;
        Sweep::open(&out)
    }
    .map_err(sweep_err)?;
    let started = Instant::now();
    let n = execute(&sweep, shard, threads)?;
    let secs = started.elapsed().as_secs_f64();
    eprintln!(
        "{n} runs of {} ({} planned, shard {shard}) in {secs:.1} s on {threads} threads",
        sweep.plan.study.name(),
        sweep.plan.runs.len()
    );
    let (w, report) = write_outputs(&sweep)?;
    w.report();
    if !report.complete {
        eprintln!(
            "{} of {} runs finished: merge the other shards with `benthic sweep merge`",
            report.finished, report.planned
        );
    }
    if a.json {
        print_json(&report)?;
    }
    Ok(())
}

fn run_merge(m: &MergeArgs) -> Result<()> {
    let sweep = merge(&m.dirs, &m.out).map_err(sweep_err)?;
    let (w, report) = write_outputs(&sweep)?;
    w.report();
    eprintln!(
        "merged {} directories: {} of {} runs",
        m.dirs.len(),
        report.finished,
        report.planned
    );
    if m.json {
        print_json(&report)?;
    }
    Ok(())
}

/// Runs the shard's unfinished runs with a progress bar over their episodes.
fn execute(sweep: &Sweep, shard: Shard, threads: usize) -> Result<usize> {
    let todo = sweep.todo(shard);
    let episodes = sweep.plan.episodes;
    let left: u64 = todo
        .iter()
        .map(|s| (episodes - sweep.done_episodes(s).min(episodes)) as u64)
        .sum();
    let resumed = todo
        .iter()
        .filter(|s| sweep.checkpoint_path(s).is_file())
        .count();
    let finished0 = sweep
        .plan
        .runs
        .iter()
        .filter(|s| shard.contains(s.index) && sweep.is_finished(s))
        .count();
    if finished0 > 0 || resumed > 0 {
        eprintln!(
            "{finished0} runs already finished, {resumed} resume from checkpoints, {} to start",
            todo.len() - resumed
        );
    }
    let pb = ProgressBar::new(left);
    pb.set_style(
        ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} episodes, {msg} (left {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let total = todo.len();
    let done = AtomicUsize::new(0);
    let conv = AtomicUsize::new(0);
    pb.set_message(format!("runs 0/{total}"));
    let n = sweep
        .run(shard, threads, &|e| match e {
            Event::Episode { .. } => pb.inc(1),
            Event::Finished { result } => {
                let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                let c = conv.fetch_add(usize::from(result.converged), Ordering::Relaxed)
                    + usize::from(result.converged);
                pb.set_message(format!("runs {d}/{total}, {c} converged"));
            }
            Event::Started { .. } => {}
        })
        .map_err(sweep_err)?;
    pb.finish_and_clear();
    Ok(n)
}

/// A row of `runs.csv`.
#[derive(Serialize)]
struct CsvRow<'a> {
    id: &'a str,
    study: &'static str,
    index: usize,
    study_index: usize,
    label: &'a str,
    seed: u64,
    noise_sigma: f64,
    discount: f64,
    actor_lr: f64,
    critic_lr: f64,
    speed_weight: f64,
    progress_weight: f64,
    repeat: usize,
    episodes: usize,
    env_steps: u64,
    final_reward: f64,
    final_average: f64,
    best_average: f64,
    best_average_episode: usize,
    best_reward: f64,
    greedy_reward: f64,
    greedy_gait: &'static str,
    greedy_steps: usize,
    greedy_leg_switches: usize,
    greedy_distance: f64,
    greedy_final_x: f64,
    first_no_locomotion: Option<usize>,
    first_one_legged: Option<usize>,
    first_two_legged_irregular: Option<usize>,
    first_alternating_periodic: Option<usize>,
    first_greedy_alternating_periodic: Option<usize>,
    converged: bool,
    seconds: f64,
}

fn csv_row(r: &RunResult) -> CsvRow<'_> {
    let s = &r.spec.settings;
    let f = |k| r.first_seen.get(&k).copied();
    CsvRow {
        id: &r.spec.id,
        study: r.spec.study.name(),
        index: r.spec.index,
        study_index: r.spec.study_index,
        label: &r.spec.label,
        seed: r.spec.seed,
        noise_sigma: s.noise_sigma,
        discount: s.discount,
        actor_lr: s.actor_lr,
        critic_lr: s.critic_lr,
        speed_weight: s.speed_weight,
        progress_weight: s.progress_weight,
        repeat: s.repeat,
        episodes: r.episodes,
        env_steps: r.env_steps,
        final_reward: r.final_reward,
        final_average: r.final_average,
        best_average: r.best_average,
        best_average_episode: r.best_average_episode,
        best_reward: r.best_reward,
        greedy_reward: r.greedy.reward,
        greedy_gait: r.greedy.gait.name(),
        greedy_steps: r.greedy.steps,
        greedy_leg_switches: r.greedy.leg_switches,
        greedy_distance: r.greedy.distance,
        greedy_final_x: r.greedy.final_x,
        first_no_locomotion: f(GaitKind::NoLocomotion),
        first_one_legged: f(GaitKind::OneLegged),
        first_two_legged_irregular: f(GaitKind::TwoLeggedIrregular),
        first_alternating_periodic: f(GaitKind::AlternatingPeriodic),
        first_greedy_alternating_periodic: r
            .first_seen_greedy
            .get(&GaitKind::AlternatingPeriodic)
            .copied(),
        converged: r.converged,
        seconds: r.seconds,
    }
}

/// Writes `runs.csv`, `report.json`, `report.md` and the figures of the results present.
pub fn write_outputs(sweep: &Sweep) -> Result<(Written, Report)> {
    let results = sweep.results().map_err(sweep_err)?;
    let report = benthic_rl::sweep::report(&sweep.plan, &results);
    let dir = &sweep.dir;
    let mut w = Written::default();
    let csv = dir.join("runs.csv");
    write_csv(&csv, results.iter().map(csv_row))?;
    w.push(csv);
    let rj = dir.join("report.json");
    write_json(&rj, &report)?;
    w.push(rj);
    let md = dir.join("report.md");
    write_text(&md, &markdown(&report))?;
    w.push(md);
    for (study, cols, name) in [
        (Study::Hyperparameters, 9, "curves_hyperparameters"),
        (
            Study::RewardWeights,
            sweep.plan.runs_per_weighting.min(10),
            "curves_reward_weights",
        ),
    ] {
        let runs: Vec<&RunResult> = results.iter().filter(|r| r.spec.study == study).collect();
        if runs.is_empty() {
            continue;
        }
        let fig = CurvesFigure::new(study, &runs, cols, sweep.plan.episodes);
        let size = fig.size();
        w.extend(plot::save(&fig, &dir.join(name), size)?);
    }
    if let Some(hp) = &report.hyperparameters {
        let fig = TableFigure {
            runs: results
                .iter()
                .filter(|r| r.spec.study == Study::Hyperparameters)
                .collect(),
            by_lr: hp
                .by_value
                .iter()
                .filter(|g| g.parameter == "learning_rate")
                .cloned()
                .collect(),
            episodes: sweep.plan.episodes,
        };
        w.extend(plot::save(
            &fig,
            &dir.join("table_hyperparameters"),
            (1350, 500),
        )?);
    }
    Ok((w, report))
}

fn frac(n: usize, of: usize) -> String {
    if of == 0 {
        "-".into()
    } else {
        format!("{n} of {of} ({:.0} %)", 100.0 * n as f64 / of as f64)
    }
}

fn num(x: f64) -> String {
    if x.is_finite() {
        format!("{x:.2}")
    } else {
        "-".into()
    }
}

fn first(g: &Group, k: GaitKind) -> String {
    first_in(&g.median_first_seen, k)
}

fn first_in(m: &std::collections::BTreeMap<GaitKind, (f64, usize)>, k: GaitKind) -> String {
    m.get(&k)
        .map_or("never".into(), |(m, n)| format!("{m:.0} ({n} runs)"))
}

fn group_row(g: &Group) -> String {
    let c = |k| g.gaits.get(&k).copied().unwrap_or(0);
    format!(
        "| {} | {} | {}/{} | {} | {} | {} | {} | {} | {} | {} |",
        g.parameter,
        g.value,
        g.runs,
        g.planned,
        g.converged,
        g.alternating,
        c(GaitKind::TwoLeggedIrregular),
        c(GaitKind::OneLegged),
        c(GaitKind::NoLocomotion),
        num(g.mean_final_average),
        g.best_greedy
            .as_ref()
            .map_or("-".into(), |(r, id)| format!("{r:.2} ({id})")),
    )
}

const GROUP_HEAD: &str = "| parameter | value | runs | converged | alternating | two-legged irregular | one-legged | no locomotion | mean final running average | best greedy reward (run) |\n|---|---|---|---|---|---|---|---|---|---|\n";

/// The report as Markdown.
pub fn markdown(r: &Report) -> String {
    let mut s = format!(
        "# Learning study `{}`: {} episodes per run\n\n{} of {} runs finished{}.\n\n**Converged** = {}.\n\n",
        r.study.name(),
        r.episodes,
        r.finished,
        r.planned,
        if r.complete { "" } else { " (incomplete: merge or resume the rest)" },
        r.convergence_rule
    );
    s += "## Beside the paper\n\n| quantity | here | paper |\n|---|---|---|\n";
    if let Some(hp) = &r.hyperparameters {
        s += &format!(
            "| hyperparameter runs converged | {} | 17 of 27 (63 %) |\n| converged at learning rate 5e-2 | {} | 0 of 9 |\n",
            frac(hp.total.converged, hp.total.runs),
            frac(hp.at_lr_5e_2.converged, hp.at_lr_5e_2.runs)
        );
    }
    if let Some(rw) = &r.reward_weights {
        if let Some(b) = &rw.best_weighting {
            s += &format!(
                "| runs converged, best weighting ({}) | {} | 16 of 20 (80 %) |\n",
                b.value,
                frac(b.converged, b.runs)
            );
        }
        s += &format!(
            "| runs converged, all weightings | {} | 16 of 20 if the 20 are the whole reward study |\n",
            frac(rw.total.converged, rw.total.runs)
        );
    }
    s += &format!(
        "| greedy policy alternating, all runs | {} | 70 % of ~50 |\n| runs converged, all | {} | - |\n",
        frac(r.overall.alternating, r.overall.runs),
        frac(r.overall.converged, r.overall.runs)
    );
    s += &format!(
        "| median first episode: one-legged / two-legged irregular / alternating periodic | {} / {} / {} | ~4 / ~200 / ~600 (typical run) |\n\n",
        first(&r.overall, GaitKind::OneLegged),
        first(&r.overall, GaitKind::TwoLeggedIrregular),
        first(&r.overall, GaitKind::AlternatingPeriodic)
    );
    s.truncate(s.len() - 1);
    s += &format!(
        "| median first greedy evaluation: one-legged / two-legged irregular / alternating periodic | {} / {} / {} | ~4 / ~200 / ~600 (typical run) |\n\n",
        first_in(&r.overall.median_first_seen_greedy, GaitKind::OneLegged),
        first_in(&r.overall.median_first_seen_greedy, GaitKind::TwoLeggedIrregular),
        first_in(&r.overall.median_first_seen_greedy, GaitKind::AlternatingPeriodic)
    );
    s += "Counts by the greedy (noise-free) policy's gait at the end of each run; \"alternating\" is the gait alone, \"converged\" adds the curve condition.\n\n";
    if let Some(hp) = &r.hyperparameters {
        s += "## By hyperparameter value\n\n";
        s += GROUP_HEAD;
        s += &(group_row(&hp.total) + "\n");
        for g in &hp.by_value {
            s += &(group_row(g) + "\n");
        }
        s += "\n";
    }
    if let Some(rw) = &r.reward_weights {
        s += "## By reward weighting (speed : progress)\n\n";
        s += GROUP_HEAD;
        s += &(group_row(&rw.total) + "\n");
        for g in &rw.by_weighting {
            s += &(group_row(g) + "\n");
        }
        s += "\n";
    }
    s += "## Runs\n\n| id | settings | seed | greedy gait | greedy reward | final running average | best running average | first one-legged | first two-legged irregular | first alternating periodic | converged |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    for x in &r.runs {
        let f = |k| {
            x.first_seen
                .get(&k)
                .map_or("-".to_string(), |e| e.to_string())
        };
        s += &format!(
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n",
            x.id,
            x.label,
            x.seed,
            x.greedy_gait.name(),
            num(x.greedy_reward),
            num(x.final_average),
            num(x.best_average),
            f(GaitKind::OneLegged),
            f(GaitKind::TwoLeggedIrregular),
            f(GaitKind::AlternatingPeriodic),
            if x.converged { "yes" } else { "no" }
        );
    }
    s
}

/// Colour of a converged run's curve.
const CONVERGED: RGBColor = PALETTE[3];

fn gait_short(k: GaitKind) -> &'static str {
    match k {
        GaitKind::NoLocomotion => "none",
        GaitKind::OneLegged => "one leg",
        GaitKind::TwoLeggedIrregular => "irregular",
        GaitKind::AlternatingPeriodic => "alternating",
    }
}

/// One panel: label, (episode, running average) points, converged, greedy gait.
type CurvePanel = (String, Vec<(f64, f64)>, bool, GaitKind);

/// Small multiples of the learning curves (running average), one panel per run.
struct CurvesFigure {
    title: String,
    panels: Vec<CurvePanel>,
    cols: usize,
    episodes: usize,
    y: (f64, f64),
}

impl CurvesFigure {
    fn new(study: Study, runs: &[&RunResult], cols: usize, episodes: usize) -> Self {
        let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
        let panels = runs
            .iter()
            .map(|r| {
                let n = r.averages.len();
                let stride = n.div_ceil(400).max(1);
                let pts: Vec<(f64, f64)> = r
                    .averages
                    .iter()
                    .enumerate()
                    .filter(|(i, a)| (i % stride == 0 || *i + 1 == n) && a.is_finite())
                    .map(|(i, &a)| ((i + 1) as f64, a))
                    .collect();
                for p in &pts {
                    lo = lo.min(p.1);
                    hi = hi.max(p.1);
                }
                (r.spec.label.clone(), pts, r.converged, r.greedy.gait)
            })
            .collect::<Vec<_>>();
        let conv = runs.iter().filter(|r| r.converged).count();
        if !lo.is_finite() {
            (lo, hi) = (-1.0, 1.0);
        }
        CurvesFigure {
            title: format!(
                "{}: running average of the episode reward, {} runs, {conv} converged (green; grey: not converged; greedy gait in brackets)",
                study.name(),
                runs.len()
            ),
            panels,
            cols: cols.max(1),
            episodes,
            y: (lo, hi),
        }
    }
    fn rows(&self) -> usize {
        self.panels.len().div_ceil(self.cols)
    }
    fn size(&self) -> (u32, u32) {
        (
            (self.cols as u32 * 210).max(900),
            self.rows() as u32 * 170 + 40,
        )
    }
}

impl Figure for CurvesFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (top, rest) = root.split_vertically(40);
        top.draw(&Text::new(
            self.title.clone(),
            (15, 12),
            plot::label_font(16),
        ))
        .map_err(perr)?;
        let areas = rest.split_evenly((self.rows(), self.cols));
        let yr = plot::padded(self.y.0, self.y.1, 0.05);
        for (area, (label, pts, conv, gait)) in areas.iter().zip(&self.panels) {
            let colour = if *conv { CONVERGED } else { MUTED };
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .caption(
                    format!("{label} ({})", gait_short(*gait)),
                    plot::label_font(12).color(if *conv { &CONVERGED } else { &STABLE }),
                )
                .x_label_area_size(22)
                .y_label_area_size(38)
                .build_cartesian_2d(0.0..self.episodes.max(2) as f64, yr.clone())
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(3)
                .y_labels(4)
                .x_label_formatter(&|x| format!("{x:.0}"))
                .y_label_formatter(&|y| format!("{y:.0}"))
                .label_style(plot::label_font(10))
                .draw()
                .map_err(perr)?;
            chart
                .draw_series(LineSeries::new(
                    pts.iter().copied(),
                    plot::line(colour, if *conv { 2 } else { 1 }),
                ))
                .map_err(perr)?;
        }
        Ok(())
    }
}

/// The hyperparameter grid as a table: one 3 x 3 block (noise x discount) per learning rate,
/// each cell the run's greedy gait and final running average.
struct TableFigure<'a> {
    runs: Vec<&'a RunResult>,
    by_lr: Vec<Group>,
    episodes: usize,
}

fn gait_colour(converged: bool, gait: GaitKind) -> RGBColor {
    if converged {
        return RGBColor(150, 215, 165);
    }
    match gait {
        GaitKind::AlternatingPeriodic => RGBColor(215, 240, 200),
        GaitKind::TwoLeggedIrregular => RGBColor(200, 215, 240),
        GaitKind::OneLegged => RGBColor(245, 220, 180),
        GaitKind::NoLocomotion => RGBColor(225, 225, 225),
    }
}

fn cell_colour(r: Option<&RunResult>) -> RGBColor {
    r.map_or(WHITE, |r| gait_colour(r.converged, r.greedy.gait))
}

impl Figure for TableFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (w, h) = root.dim_in_pixel();
        let (w, h) = (w as i32, h as i32);
        let font = |s| plot::label_font(s);
        root.draw(&Text::new(
            format!(
                "Hyperparameter study, {} episodes per run: greedy gait and final running average of each run",
                self.episodes
            ),
            (20, 12),
            font(17),
        ))
        .map_err(perr)?;
        let block_w = (w - 60) / 3;
        let (cell_w, cell_h) = ((block_w - 90) / 3, 105);
        let y0 = 100;
        for (b, &lr) in LEARNING_RATE.iter().enumerate() {
            let x0 = 30 + b as i32 * block_w + 80;
            let g = self.by_lr.get(b);
            let paper = if b == 0 { " (paper: 0 of 9)" } else { "" };
            root.draw(&Text::new(
                format!(
                    "learning rate {lr:e}: {} of {} converged{paper}",
                    g.map_or(0, |g| g.converged),
                    g.map_or(0, |g| g.runs)
                ),
                (x0 - 40, y0 - 50),
                font(15),
            ))
            .map_err(perr)?;
            for (j, d) in DISCOUNT.iter().enumerate() {
                root.draw(&Text::new(
                    format!("γ = {d}"),
                    (x0 + j as i32 * cell_w + cell_w / 2 - 25, y0 - 22),
                    font(13),
                ))
                .map_err(perr)?;
            }
            for (i, n) in NOISE.iter().enumerate() {
                let yc = y0 + i as i32 * cell_h;
                root.draw(&Text::new(
                    format!("σ = {n}"),
                    (x0 - 70, yc + cell_h / 2 - 7),
                    font(13),
                ))
                .map_err(perr)?;
                for (j, d) in DISCOUNT.iter().enumerate() {
                    let run = self.runs.iter().copied().find(|r| {
                        let s = &r.spec.settings;
                        s.noise_sigma == *n && s.discount == *d && s.actor_lr == lr
                    });
                    let xc = x0 + j as i32 * cell_w;
                    let rect = [(xc, yc), (xc + cell_w, yc + cell_h)];
                    root.draw(&Rectangle::new(rect, cell_colour(run).filled()))
                        .map_err(perr)?;
                    root.draw(&Rectangle::new(rect, STABLE.stroke_width(1)))
                        .map_err(perr)?;
                    let lines = match run {
                        Some(r) => vec![
                            gait_short(r.greedy.gait).to_string(),
                            format!("avg {}", num(r.final_average)),
                            if r.converged {
                                "converged".into()
                            } else {
                                String::new()
                            },
                        ],
                        None => vec!["not run".into()],
                    };
                    for (k, l) in lines.iter().enumerate() {
                        root.draw(&Text::new(
                            l.clone(),
                            (xc + 8, yc + 14 + 26 * k as i32),
                            font(13),
                        ))
                        .map_err(perr)?;
                    }
                }
            }
        }
        let legend = [
            ("converged", Some(true), GaitKind::AlternatingPeriodic),
            (
                "alternating, not settled",
                Some(false),
                GaitKind::AlternatingPeriodic,
            ),
            (
                "two-legged irregular",
                Some(false),
                GaitKind::TwoLeggedIrregular,
            ),
            ("one-legged", Some(false), GaitKind::OneLegged),
            ("no locomotion", Some(false), GaitKind::NoLocomotion),
        ];
        let ly = h - 45;
        for (k, &(name, conv, gait)) in legend.iter().enumerate() {
            let c = gait_colour(conv == Some(true), gait);
            let lx = 30 + k as i32 * 250;
            root.draw(&Rectangle::new([(lx, ly), (lx + 22, ly + 18)], c.filled()))
                .map_err(perr)?;
            root.draw(&Rectangle::new(
                [(lx, ly), (lx + 22, ly + 18)],
                STABLE.stroke_width(1),
            ))
            .map_err(perr)?;
            root.draw(&Text::new(name.to_string(), (lx + 30, ly + 2), font(13)))
                .map_err(perr)?;
        }
        Ok(())
    }
}

/// `benthic reproduce`: the hyperparameter study at reduced scale (500 episodes per run; with
/// `quick`, 20 episodes, which only checks the machinery: no run can converge that early).
pub fn reproduce_entries(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    // Separate folders: a sweep directory holds one plan.
    let dir = out.join(if quick { "sweep-quick" } else { "sweep" });
    let episodes = if quick { 20 } else { 500 };
    let plan = Plan::new(
        Study::Hyperparameters,
        TrainConfig::default(),
        Some(episodes),
        20,
    )
    .map_err(sweep_err)?;
    let sweep = Sweep::create(&dir, plan).map_err(sweep_err)?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    execute(&sweep, Shard::ALL, threads)?;
    let (w, report) = write_outputs(&sweep)?;
    let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
    let data = super::reproduce::data_files(out, &w);
    let md = markdown(&report);
    // The index shows the comparison and the by-value table; the per-run table is in report.md.
    let body = md
        .split("## Runs")
        .next()
        .unwrap_or("")
        .replace("# Learning study", "### Learning study")
        .replace("\n## ", "\n#### ");
    Ok(vec![Entry {
        title: "Methods: the hyperparameter study (noise x discount x learning rate)".into(),
        paper: "To test the effects of learning parameters on the converged solution we ran combinations of values for noise variance {0.1,0.2,0.3}, discount factor {0.8,0.9,0.99} and learning rates {5e-2,5e-3,5e-4}. We ran the RL routine for 5000 episodes ... and found convergence to the optimal bipedal gait in 17 of 27 cases ... (all routines with learning rates of 5e-2 did not converge).".into(),
        images: vec![
            rel(&dir.join("table_hyperparameters.png")),
            rel(&dir.join("curves_hyperparameters.png")),
        ],
        body: format!(
            "Reduced scale: {episodes} episodes per run (paper: 5000); the full study is `benthic sweep --study hyperparameters`.\n\n{body}"
        ),
        data,
    }])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fractions_and_numbers() {
        assert_eq!(frac(17, 27), "17 of 27 (63 %)");
        assert_eq!(frac(0, 0), "-");
        assert_eq!(num(f64::NAN), "-");
    }
}
