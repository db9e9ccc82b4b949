//! The files of a learning study: `runs.csv` (one row per run, columns in `CsvRow`),
//! `report.json`, `report.md` (the counts beside the paper's) and the study figures.

use crate::paper::{count, data_files, paper, Entry};
use crate::{save_figure, Result, Written};
use benthic_figures::study::{CurvesFigure, TableFigure};
use benthic_io::{write_csv, write_json, write_text};
use benthic_rl::gait::GaitKind;
use benthic_rl::study::{
    AlgorithmReport, Group, Plan, Report, RunResult, Shard, Study, Sweep, FIFTY_RUN_READING_REPEATS,
};
use benthic_rl::train::TrainConfig;
use benthic_tasks::study::{StudyResult, StudySettings, StudyStart};
use serde::Serialize;
use std::path::{Path, PathBuf};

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

/// Writes `runs.csv`, `report.json`, `report.md` and the figures of the results present into
/// the study directory.
pub fn write_outputs(r: &StudyResult) -> Result<Written> {
    write_outputs_to(&r.sweep.dir, &r.sweep.plan, &r.results, &r.report)
}

/// The same files into `dir` (which may be other than the study directory).
pub fn write_outputs_to(
    dir: &Path,
    plan: &Plan,
    results: &[RunResult],
    report: &Report,
) -> Result<Written> {
    let mut w = Written::default();
    let csv = dir.join("runs.csv");
    write_csv(&csv, results.iter().map(csv_row))?;
    w.push(csv);
    let rj = dir.join("report.json");
    write_json(&rj, report)?;
    w.push(rj);
    let md = dir.join("report.md");
    write_text(&md, &markdown(report))?;
    w.push(md);
    for (study, cols, name) in [
        (Study::Hyperparameters, 9, "curves_hyperparameters"),
        (
            Study::RewardWeights,
            plan.runs_per_weighting.min(10),
            "curves_reward_weights",
        ),
        // The rows of one algorithm, then the next, repeat r in column r mod 10: the paired seeds
        // line up.
        (
            Study::Algorithms,
            plan.runs_per_weighting.min(10),
            "curves_algorithms",
        ),
    ] {
        let runs: Vec<&RunResult> = results.iter().filter(|r| r.spec.study == study).collect();
        if runs.is_empty() {
            continue;
        }
        let fig = CurvesFigure::new(study, &runs, cols, plan.episodes);
        let size = fig.pixels();
        save_figure(&mut w, &fig, &dir.join(name), size)?;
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
            episodes: plan.episodes,
        };
        let size = fig.pixels();
        save_figure(&mut w, &fig, &dir.join("table_hyperparameters"), size)?;
    }
    Ok(w)
}

pub fn frac(n: usize, of: usize) -> String {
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
        "| {} | {} | {}/{} | {} | {} | {} | {} | {} | {} | {} | {} | {} |",
        g.parameter,
        g.value,
        g.runs,
        g.planned,
        g.converged,
        g.alternating,
        g.found_alternating,
        g.lost_alternating,
        c(GaitKind::TwoLeggedIrregular),
        c(GaitKind::OneLegged),
        c(GaitKind::NoLocomotion),
        num(g.mean_final_average),
        g.best_greedy
            .as_ref()
            .map_or("-".into(), |(r, id)| format!("{r:.2} ({id})")),
    )
}

const GROUP_HEAD: &str = "| parameter | value | runs | converged | alternating | found alternating | found, then lost | two-legged irregular | one-legged | no locomotion | mean final running average | best greedy reward (run) |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n";

/// The paper's typical first episodes, "~4 / ~200 / ~600".
fn typical_first() -> String {
    format!(
        "~{} / ~{} / ~{}",
        count("episode_one_legged"),
        count("episode_two_legged"),
        count("episode_alternating")
    )
}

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
            "| hyperparameter runs converged | {} | {} |\n| converged at learning rate 5e-2 | {} | {} of {} |\n",
            frac(hp.total.converged, hp.total.runs),
            frac(count("hyperparameter_converged"), count("hyperparameter_runs")),
            frac(hp.at_lr_5e_2.converged, hp.at_lr_5e_2.runs),
            count("lr_5e-2_converged"),
            count("lr_5e-2_runs")
        );
    }
    // "found at some evaluation" means nothing without evaluations.
    let found = |g: &Group| {
        if r.base.eval_every == 0 {
            "-".to_string()
        } else {
            frac(g.found_alternating, g.runs)
        }
    };
    if let Some(rw) = &r.reward_weights {
        // The paper's "16 of 20": one weighting's 20 runs, or the whole reward study's ~20
        // (docs/studies.md). Each group is shown beside the reading it matches.
        let paper_16 = |reading: &str| {
            format!(
                "{} of {} ({reading})",
                count("weights_best_converged"),
                count("weights_runs")
            )
        };
        let mut beside = |what: &str, g: &Group, theirs: &str| {
            s += &format!(
                "| reward runs converged, {what} | {} | {theirs} |\n| reward runs whose final greedy gait is alternating, {what} | {} | {theirs} |\n| reward runs whose greedy policy walked it at some evaluation, {what} | {} | {theirs} |\n",
                frac(g.converged, g.runs),
                frac(g.alternating, g.runs),
                found(g),
            );
        };
        if rw.repeats > FIFTY_RUN_READING_REPEATS {
            if let Some(b) = &rw.best_weighting {
                // A tie is said: the first of the tied weightings is only the first.
                let tied: Vec<&str> = rw
                    .by_weighting
                    .iter()
                    .filter(|g| g.value != b.value && g.runs > 0 && g.converged == b.converged)
                    .map(|g| g.value.as_str())
                    .collect();
                let tie = if tied.is_empty() {
                    String::new()
                } else {
                    format!("; tied with {}", tied.join(" and "))
                };
                beside(
                    &format!("best weighting ({}, {} runs{tie})", b.value, b.planned),
                    b,
                    &paper_16(&format!("{} per weighting", count("weights_runs"))),
                );
            }
            if let Some(f) = &rw.first_repeats {
                beside(
                    &format!("first {} repeats of each weighting", f.repeats),
                    &f.total,
                    &paper_16("the whole reward study"),
                );
                if let Some(hp) = &r.hyperparameters {
                    s += &format!(
                        "| greedy policy alternating, the 27 + 3 x {} runs of the ~{}-run reading | {} | {:.0} % of ~{} |\n",
                        f.repeats,
                        count("total_runs"),
                        frac(
                            hp.total.alternating + f.total.alternating,
                            hp.total.runs + f.total.runs
                        ),
                        100.0 * paper("alternating_fraction"),
                        count("total_runs")
                    );
                }
            }
        } else {
            beside(
                &format!("all weightings ({} runs)", rw.total.planned),
                &rw.total,
                &paper_16("the whole reward study"),
            );
        }
    }
    s += &format!(
        "| greedy policy alternating, all runs | {} | {:.0} % of ~{} |\n| runs converged, all | {} | - |\n",
        frac(r.overall.alternating, r.overall.runs),
        100.0 * paper("alternating_fraction"),
        count("total_runs"),
        frac(r.overall.converged, r.overall.runs)
    );
    s += &format!(
        "| greedy policy walked the alternating gait at some evaluation, all runs | {} | - |\n| of them, lost it by the end | {} | - |\n",
        found(&r.overall),
        frac(r.overall.lost_alternating, r.overall.found_alternating)
    );
    s += &format!(
        "| median first episode: one-legged / two-legged irregular / alternating periodic | {} / {} / {} | {} (typical run) |\n\n",
        first(&r.overall, GaitKind::OneLegged),
        first(&r.overall, GaitKind::TwoLeggedIrregular),
        first(&r.overall, GaitKind::AlternatingPeriodic),
        typical_first()
    );
    s.truncate(s.len() - 1);
    s += &format!(
        "| median first greedy evaluation: one-legged / two-legged irregular / alternating periodic | {} / {} / {} | {} (typical run) |\n\n",
        first_in(&r.overall.median_first_seen_greedy, GaitKind::OneLegged),
        first_in(&r.overall.median_first_seen_greedy, GaitKind::TwoLeggedIrregular),
        first_in(&r.overall.median_first_seen_greedy, GaitKind::AlternatingPeriodic),
        typical_first()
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
        if let Some(f) = &rw.first_repeats {
            s += &format!(
                "\nThe first {} repeats of each weighting (the runs of a study with K = {}: seeds are per repeat):\n\n",
                f.repeats, f.repeats
            );
            s += GROUP_HEAD;
            s += &(group_row(&f.total) + "\n");
            for g in &f.by_weighting {
                s += &(group_row(g) + "\n");
            }
        }
        s += "\n";
    }
    if let Some(al) = &r.algorithms {
        s += &algorithms_markdown(al);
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

/// The median of `xs` (the mean of the middle two for an even count), if any.
fn median(mut xs: Vec<f64>) -> Option<f64> {
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    (n > 0).then(|| {
        if n % 2 == 1 {
            xs[n / 2]
        } else {
            0.5 * (xs[n / 2 - 1] + xs[n / 2])
        }
    })
}

/// The algorithms study's section: counts per algorithm, the two distributions the issue compares
/// (first greedy alternating evaluation, final greedy reward) by their medians and ranges, and the
/// most reliable algorithm with any tie said.
fn algorithms_markdown(al: &AlgorithmReport) -> String {
    let mut s = String::from("## By algorithm (the same seeds for each)\n\n");
    s += GROUP_HEAD;
    for g in &al.by_algorithm {
        s += &(group_row(&g.group) + "\n");
    }
    s += "\n| algorithm | runs that walked it at some greedy evaluation | first greedy alternating evaluation: median (range) | final greedy reward: median (range) | largest fall of the running average: median (range) |\n|---|---|---|---|---|\n";
    let range = |xs: &[f64], show: fn(f64) -> String| {
        let lo = xs.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = xs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        match median(xs.to_vec()) {
            Some(m) => format!("{} ({} to {})", show(m), show(lo), show(hi)),
            None => "-".into(),
        }
    };
    // Episodes are whole (a median of two may end in .5).
    let episode: fn(f64) -> String = |x| format!("{x}");
    for g in &al.by_algorithm {
        let first: Vec<f64> = g
            .first_alternating_greedy
            .iter()
            .flatten()
            .map(|&e| e as f64)
            .collect();
        let falls: Vec<f64> = g.largest_falls.iter().flatten().map(|f| f.size).collect();
        s += &format!(
            "| {} | {} | {} | {} | {} |\n",
            g.group.value,
            frac(first.len(), g.first_alternating_greedy.len()),
            range(&first, episode),
            range(&g.greedy_rewards, num),
            range(&falls, num)
        );
    }
    // The steadiest and the least steady run, by name: a collapse shows as one large fall.
    let worst = al
        .by_algorithm
        .iter()
        .flat_map(|g| {
            g.largest_falls
                .iter()
                .enumerate()
                .filter_map(move |(repeat, f)| f.map(|f| (g.group.value.as_str(), repeat, f)))
        })
        .max_by(|a, b| a.2.size.total_cmp(&b.2.size));
    if let Some((alg, repeat, f)) = worst {
        s += &format!(
            "\nLargest fall of a running average (the best before it minus the lowest after it, over \
             full windows): {alg} repeat {repeat}, {} from episode {} to episode {}.\n",
            num(f.size),
            f.from_episode,
            f.to_episode
        );
    }
    if let Some(best) = &al.most_reliable {
        let top = al
            .by_algorithm
            .iter()
            .find(|g| &g.group.value == best)
            .map_or(0, |g| g.group.converged);
        let tied: Vec<&str> = al
            .by_algorithm
            .iter()
            .filter(|g| &g.group.value != best && g.group.runs > 0 && g.group.converged == top)
            .map(|g| g.group.value.as_str())
            .collect();
        s += &format!(
            "\nMost converged runs: **{best}** ({top}){}.\n\n",
            if tied.is_empty() {
                String::new()
            } else {
                format!(", tied with {}", tied.join(" and "))
            }
        );
    } else {
        s += "\n";
    }
    s
}

/// The part of the report Markdown `md` from heading `from` to heading `to`, its headings moved
/// down to fit under an index entry.
fn section_of(md: &str, from: &str, to: &str) -> String {
    let start = md.find(from).unwrap_or(md.len());
    let rest = &md[start..];
    let end = rest.find(to).unwrap_or(rest.len());
    let body = rest[..end].replace("\n## ", "\n#### ");
    match body.strip_prefix("## ") {
        Some(tail) => format!("#### {tail}"),
        None => body.replace("# Learning study", "### Learning study"),
    }
}

/// Runs per reward weighting of the stored paper-scale study: 20, the paper's "16 of 20" read as
/// one weighting's 20 runs. Its first 7 repeats are the K = 7 study of the "about 50 runs in all"
/// reading (the report's `first_repeats`), so one stored study answers both readings.
pub const STORED_RUNS_PER_WEIGHTING: usize = 20;

/// The command that makes the stored study again (docs/studies.md; about 2.7 h on 2 cores, or
/// less with `--reuse` of a smaller study of the same settings).
pub const STORED_STUDY_COMMAND: &str =
    "benthic study --study all --runs-per-weighting 20 --out data/study-paper-scale";

/// The paper-scale study kept with the repository: [`STORED_STUDY_COMMAND`] (27 + 3 x 20 runs of
/// 5000 episodes) at the default settings; its `README.md` says how and where it was made.
pub fn stored_dir() -> PathBuf {
    stored_study_dir("study-paper-scale")
}

/// A study folder kept with the repository, `data/<name>`.
pub fn stored_study_dir(name: &str) -> PathBuf {
    crate::repository_data(name)
}

/// The plan the stored study must have: `all`, [`STORED_RUNS_PER_WEIGHTING`] runs per weighting,
/// 5000 episodes, the current defaults.
pub fn paper_scale_plan() -> Plan {
    Plan::new(
        Study::All,
        TrainConfig::default(),
        None,
        STORED_RUNS_PER_WEIGHTING,
    )
    .expect("the default plan is valid")
}

/// The index entry of the stored paper-scale study: its counts beside the paper's and its
/// figures, drawn into `out/study-paper-scale` from the stored result files (nothing is trained;
/// retraining takes about 2.7 hours on 2 cores).
fn stored_entry(out: &Path) -> Result<Entry> {
    let title = "Methods: both learning studies at paper scale (5000 episodes; stored results)";
    let paper_text = format!(
        "{} {}",
        crate::paper::caption("study-hyperparameters"),
        crate::paper::caption("study-reward-weights")
    );
    let src = stored_dir();
    let remake =
        format!("Make it with `{STORED_STUDY_COMMAND}` (about 2.7 h on 2 cores; docs/studies.md).");
    let (sweep, results) = match open_stored(&src, &paper_scale_plan())? {
        Ok(found) => found,
        Err(why) => {
            return Ok(Entry {
                title: title.into(),
                paper: paper_text,
                images: vec![],
                body: format!("{why} {remake}"),
                data: vec![],
            })
        }
    };
    let report = benthic_rl::study::report(&sweep.plan, &results);
    let dir = out.join("study-paper-scale");
    let w = write_outputs_to(&dir, &sweep.plan, &results, &report)?;
    let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
    let md = markdown(&report);
    let made = made_paragraph(&src);
    Ok(Entry {
        title: title.into(),
        paper: paper_text,
        images: vec![
            rel(&dir.join("table_hyperparameters.png")),
            rel(&dir.join("curves_hyperparameters.png")),
            rel(&dir.join("curves_reward_weights.png")),
        ],
        body: format!(
            "Read from the result files in data/study-paper-scale (drawn here, not retrained). {made}\n\n{}{}{}",
            section_of(&md, "# Learning study", "## By hyperparameter value"),
            section_of(&md, "## By hyperparameter value", "## By reward weighting"),
            section_of(&md, "## By reward weighting", "## Runs").trim_end()
        ),
        data: data_files(out, &w),
    })
}

/// A stored study folder (`data/<name>`) opened with its results, or why the index cannot use it:
/// missing, of another version, or planned with other settings than `expected` (the current
/// defaults), so that its counts are not this version's.
fn open_stored(
    src: &Path,
    expected: &Plan,
) -> Result<std::result::Result<(Sweep, Vec<RunResult>), String>> {
    let name = src.file_name().map_or_else(
        || src.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    if !src.join("sweep.json").exists() {
        return Ok(Err(format!(
            "The stored study is not in this checkout (data/{name})."
        )));
    }
    let sweep = match Sweep::open(src) {
        Ok(s) => s,
        // A folder of another version: say so in the index and go on with the rest.
        Err(e) => {
            return Ok(Err(format!(
                "This version cannot read the stored study (data/{name}): {e}."
            )))
        }
    };
    if &sweep.plan != expected {
        return Ok(Err(format!(
            "The stored study (data/{name}) was planned with other settings than the current defaults, so its counts are not this version's."
        )));
    }
    // A damaged stored folder is the repository's fault, not the user's input.
    let results = sweep.results().map_err(|e| {
        crate::ReportError::Read(format!("the stored study in {}: {e}", src.display()))
    })?;
    Ok(Ok((sweep, results)))
}

/// The paragraph of a stored study's README that starts "Made", as one line (how it was made).
fn made_paragraph(src: &Path) -> String {
    let readme = std::fs::read_to_string(src.join("README.md")).unwrap_or_default();
    readme
        .split("\n\n")
        .find(|p| p.starts_with("Made "))
        .unwrap_or("")
        .split_whitespace()
        .collect::<Vec<_>>()
        .join(" ")
}

/// The stored algorithms studies: folder under `data/`, runs per algorithm, episodes (`None`: the
/// default 5000). Each folder's README says how it was made; `reproduce` draws them, in this
/// order, without training.
pub const STORED_ALGORITHM_STUDIES: &[(&str, usize, Option<usize>)] = &[
    ("study-algorithms-600", 10, Some(600)),
    ("study-algorithms-5000", 20, None),
];

/// The index entries of the stored algorithms studies (not in the paper, which trained DDPG
/// only): per algorithm the counts, the first greedy alternating evaluation and the final greedy
/// reward, and the learning curves, ten paired seeds a row, one algorithm after another.
pub fn algorithms_entries(out: &Path, _quick: bool) -> Result<Vec<Entry>> {
    let mut entries = Vec::new();
    for &(name, k, episodes) in STORED_ALGORITHM_STUDIES {
        let plan = Plan::new(Study::Algorithms, TrainConfig::default(), episodes, k)
            .expect("the stored algorithms plans are valid");
        let title = format!(
            "Beyond the paper: DDPG, TD3 and SAC over {k} paired seeds, {} episodes (stored results)",
            plan.episodes
        );
        let paper_text = crate::paper::caption("algorithms").to_string();
        let src = stored_study_dir(name);
        let command = format!(
            "benthic study --study algorithms --runs-per-weighting {k}{} --out data/{name}",
            episodes.map_or(String::new(), |n| format!(" --episodes {n}"))
        );
        let (sweep, results) = match open_stored(&src, &plan)? {
            Ok(found) => found,
            Err(why) => {
                entries.push(Entry {
                    title,
                    paper: paper_text,
                    images: vec![],
                    body: format!("{why} Make it with `{command}` (docs/studies.md)."),
                    data: vec![],
                });
                continue;
            }
        };
        let report = benthic_rl::study::report(&sweep.plan, &results);
        let dir = out.join(name);
        let w = write_outputs_to(&dir, &sweep.plan, &results, &report)?;
        let md = markdown(&report);
        entries.push(Entry {
            title,
            paper: paper_text,
            images: vec![Path::new(name).join("curves_algorithms.png")],
            body: format!(
                "Read from the result files in data/{name} (drawn here, not retrained; `{command}` makes it again). {}\n\n{}",
                made_paragraph(&src),
                section_of(&md, "## By algorithm", "## Runs").trim_end()
            ),
            data: data_files(out, &w),
        });
    }
    Ok(entries)
}

/// Runs per reward weighting in `benthic reproduce`: 7, the literal reading of the paper's "20
/// learning routines" over three weightings (docs/studies.md); the study at paper scale is
/// stored (`stored_entry`).
const REPRODUCE_RUNS_PER_WEIGHTING: usize = 7;

/// `benthic reproduce`: both learning studies of the Methods, the hyperparameter study (27 runs)
/// and the reward-weight study (3 x 7 runs), in one `all` sweep at reduced scale (500 episodes
/// per run; with `quick`, 20 episodes and 2 runs per weighting, which only checks the machinery:
/// no run can converge that early). A run's seed and settings do not depend on the study it was
/// planned in, so the hyperparameter rows equal those of `--study hyperparameters`.
pub fn entries(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    // Separate folders: a sweep directory holds one plan.
    let dir = out.join(if quick { "sweep-quick" } else { "sweep" });
    let episodes = if quick { 20 } else { 500 };
    let settings = StudySettings {
        study: Study::All,
        episodes: Some(episodes),
        runs_per_weighting: if quick {
            2
        } else {
            REPRODUCE_RUNS_PER_WEIGHTING
        },
        ..StudySettings::default()
    };
    let sweep = benthic_tasks::study::open(&dir, StudyStart::New(Box::new(settings)))?;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let r = benthic_tasks::study::run(sweep, Shard::ALL, threads, &|_| {})?;
    let k = r.sweep.plan.runs_per_weighting;
    let w = write_outputs(&r)?;
    let report = &r.report;
    let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
    let data = data_files(out, &w);
    let md = markdown(report);
    // The index shows the comparison and the grouped tables; the per-run table is in report.md.
    let section = |from: &str, to: &str| section_of(&md, from, to);
    let comparison = section("# Learning study", "## By hyperparameter value");
    let by_hyperparameter = section("## By hyperparameter value", "## By reward weighting");
    let by_weighting = section("## By reward weighting", "## Runs");
    let scale = format!(
        "Reduced scale: {episodes} episodes per run (paper: 5000), {k} runs per reward weighting; the study at 5000 episodes is the entry \"at paper scale\" (stored results; `{STORED_STUDY_COMMAND}` makes it again)."
    );
    let stored = stored_entry(out)?;
    Ok(vec![
        stored,
        Entry {
            title: "Methods: the hyperparameter study (noise x discount x learning rate)".into(),
            paper: crate::paper::caption("study-hyperparameters").into(),
            images: vec![
                rel(&dir.join("table_hyperparameters.png")),
                rel(&dir.join("curves_hyperparameters.png")),
            ],
            body: format!("{scale}\n\n{comparison}{}", by_hyperparameter.trim_end()),
            data: data.clone(),
        },
        Entry {
            title: "Methods: the reward-weight study (speed : progress = 1:3, 1:1, 3:1)".into(),
            paper: crate::paper::caption("study-reward-weights").into(),
            images: vec![rel(&dir.join("curves_reward_weights.png"))],
            body: format!(
                "{scale} The comparison with the paper's 16 of 20 is in the table of the hyperparameter study above (same sweep).\n\n{}",
                by_weighting.trim_end()
            ),
            data,
        },
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tiny_study(repeats: usize, eval_every: usize) -> (Report, Vec<RunResult>) {
        tiny(Study::RewardWeights, repeats, eval_every)
    }

    /// A study of four-episode runs on small networks.
    fn tiny(study: Study, repeats: usize, eval_every: usize) -> (Report, Vec<RunResult>) {
        let mut base = TrainConfig {
            episodes: 4,
            checkpoint_every: 2,
            average_window: 3,
            eval_every,
            ..TrainConfig::default()
        };
        base.agent.hidden = vec![8, 8];
        base.agent.batch_size = 8;
        base.agent.buffer_size = 200;
        let tmp = tempfile::tempdir().unwrap();
        let plan = Plan::new(study, base, None, repeats).unwrap();
        let s = Sweep::create(tmp.path(), plan).unwrap();
        s.run(Shard::ALL, 2, &|_| {}).unwrap();
        (s.report().unwrap(), s.results().unwrap())
    }

    #[test]
    fn the_algorithms_section_gives_each_algorithm_and_says_a_tie() {
        let (r, _) = tiny(Study::Algorithms, 2, 2);
        let md = markdown(&r);
        let al = r.algorithms.as_ref().unwrap();
        for g in &al.by_algorithm {
            let walked = g.first_alternating_greedy.iter().flatten().count();
            let row = format!("| {} | {} | ", g.group.value, frac(walked, 2));
            assert!(md.contains(&row), "{row} in\n{md}");
        }
        for g in &al.by_algorithm {
            assert_eq!(g.largest_falls.len(), 2);
            assert!(g
                .largest_falls
                .iter()
                .all(|f| f.is_some_and(|f| f.size >= 0.0)));
        }
        assert!(md.contains("Largest fall of a running average"), "{md}");
        // Four episodes learn nothing: every algorithm converges 0 times, all tied.
        let best = al.most_reliable.as_deref().unwrap();
        let top = al
            .by_algorithm
            .iter()
            .map(|g| g.group.converged)
            .max()
            .unwrap();
        let tied: Vec<&str> = al
            .by_algorithm
            .iter()
            .filter(|g| g.group.converged == top && g.group.value != best)
            .map(|g| g.group.value.as_str())
            .collect();
        let line = if tied.is_empty() {
            format!("Most converged runs: **{best}** ({top}).")
        } else {
            format!(
                "Most converged runs: **{best}** ({top}), tied with {}.",
                tied.join(" and ")
            )
        };
        assert!(md.contains(&line), "{line} in\n{md}");
        assert_eq!(median(vec![3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(vec![4.0, 1.0, 2.0, 3.0]), Some(2.5));
        assert_eq!(median(vec![]), None);
    }

    #[test]
    fn the_comparison_puts_each_count_beside_the_reading_it_matches() {
        // K = 8 > 7: the best weighting beside "20 per weighting", the first 7 repeats beside "the
        // whole reward study"; the counts recomputed here from the result files.
        let (r, results) = tiny_study(8, 2);
        let md = markdown(&r);
        let first: Vec<&RunResult> = results
            .iter()
            .filter(|x| x.spec.settings.repeat < 7)
            .collect();
        let alternating = first
            .iter()
            .filter(|x| x.greedy.gait == GaitKind::AlternatingPeriodic)
            .count();
        let found = first
            .iter()
            .filter(|x| {
                x.first_seen_greedy
                    .contains_key(&GaitKind::AlternatingPeriodic)
            })
            .count();
        assert!(md.contains(&format!(
            "| reward runs whose final greedy gait is alternating, first 7 repeats of each weighting | {} | 16 of 20 (the whole reward study) |",
            frac(alternating, 21)
        )));
        assert!(md.contains(&format!(
            "| reward runs whose greedy policy walked it at some evaluation, first 7 repeats of each weighting | {} |",
            frac(found, 21)
        )));
        let b = r
            .reward_weights
            .as_ref()
            .unwrap()
            .best_weighting
            .as_ref()
            .unwrap();
        // Converged per weighting, from the files, and the ones tied with the best.
        let converged_of = |sw: f64, pw: f64| {
            results
                .iter()
                .filter(|x| {
                    x.converged
                        && x.spec.settings.speed_weight == sw
                        && x.spec.settings.progress_weight == pw
                })
                .count()
        };
        let counts: Vec<(String, usize)> = benthic_rl::study::WEIGHTINGS
            .iter()
            .map(|&(sw, pw)| (format!("{sw}:{pw}"), converged_of(sw, pw)))
            .collect();
        let most = counts.iter().map(|c| c.1).max().unwrap();
        assert_eq!(b.converged, most);
        let tied: Vec<&str> = counts
            .iter()
            .filter(|c| c.1 == most && c.0 != b.value)
            .map(|c| c.0.as_str())
            .collect();
        let tie = if tied.is_empty() {
            String::new()
        } else {
            format!("; tied with {}", tied.join(" and "))
        };
        assert!(md.contains(&format!(
            "| reward runs converged, best weighting ({}, 8 runs{tie}) | {} | 16 of 20 (20 per weighting) |",
            b.value,
            frac(b.converged, 8)
        )));
        // K <= 7: only the whole reward study is beside the paper's 16 of 20; without
        // evaluations "found" is not a count.
        let (r, _) = tiny_study(2, 0);
        let md = markdown(&r);
        assert!(!md.contains("best weighting ("));
        assert!(md.contains("| reward runs converged, all weightings (6 runs) |"));
        assert!(md.contains(
            "| reward runs whose greedy policy walked it at some evaluation, all weightings (6 runs) | - |"
        ));
    }

    #[test]
    fn fractions_and_numbers() {
        assert_eq!(frac(17, 27), "17 of 27 (63 %)");
        assert_eq!(frac(0, 0), "-");
        assert_eq!(num(f64::NAN), "-");
    }
}
