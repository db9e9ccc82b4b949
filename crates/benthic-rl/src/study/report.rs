//! The study report: the convergence rule and the counts, per group of runs, set against the
//! paper's (Methods, "Reinforcement learning framework": 17 of 27 hyperparameter runs converged,
//! none at learning rate 5e-2, 16 of 20 reward-weight runs, about 70 % alternating).
//!
//! # Convergence
//! A run has **converged** ([`ConvergenceRule::converged`]) when both hold:
//! 1. the greedy (noise-free) policy at the end of training walks the alternating periodic gait
//!    (its rollout classified by [`crate::gait::classify`] with the run's gait rules), and
//! 2. learning has not collapsed: the final running average of the episode reward has kept at
//!    least `1 - average_tolerance` of the gain from the lowest running average to the highest,
//!    `final >= best - average_tolerance * (best - lowest)`, `lowest` over the whole curve and
//!    `best` over full windows (episodes `average_window` onwards, so one lucky early episode
//!    does not count; the whole curve if it is shorter). Default tolerance
//!    0.25: a run must end with at least three quarters of its improvement. The rule does not
//!    depend on the scale or offset of the reward, so it means the same under every weighting.
//!
//! "Alternating" in the report's overall share (paper: 70 %) is condition 1 alone.
//!
//! The report is built from the result files alone (no timing, paths or shard), so merged shards
//! give the same report, byte for byte, as one machine.

use super::plan::lr_label;
use super::{
    Plan, RunResult, RunSettings, Study, SweepError, DISCOUNT, LEARNING_RATE, NOISE, WEIGHTINGS,
};
use crate::gait::GaitKind;
use crate::train::TrainConfig;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The convergence rule (module documentation, "Convergence").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ConvergenceRule {
    /// Gait the greedy policy must walk.
    pub gait: GaitKind,
    /// Largest drop of the final running average below the best, as a share of the curve's
    /// range (best minus lowest).
    pub average_tolerance: f64,
}

impl Default for ConvergenceRule {
    fn default() -> Self {
        ConvergenceRule {
            gait: GaitKind::AlternatingPeriodic,
            average_tolerance: 0.25,
        }
    }
}

impl ConvergenceRule {
    /// The rule in words (for reports).
    pub fn describe(&self) -> String {
        format!(
            "greedy policy walks {} AND final running average >= best - {} * (best - lowest), lowest running average over the whole curve, best over full windows",
            self.gait.name(),
            self.average_tolerance
        )
    }

    /// The highest running average over full windows (episodes `window` onwards; the whole
    /// curve if shorter) and whether the final one is within the tolerance of it.
    ///
    /// ```
    /// use benthic_rl::study::ConvergenceRule;
    /// let r = ConvergenceRule::default();
    /// // Rose from 5 to 20 and stayed near it: not collapsed.
    /// assert!(r.settled(&[-5.0, 5.0, 20.0, 19.0], 2));
    /// // Rose from 5 to 20 and fell back to 10: collapsed.
    /// assert!(!r.settled(&[-5.0, 5.0, 20.0, 10.0], 2));
    /// ```
    pub fn settled(&self, averages: &[f64], window: usize) -> bool {
        let Some(&last) = averages.last() else {
            return false;
        };
        let best = best_average(averages, window).0;
        // The lowest over the whole curve: a fast learner has left its starting level before
        // the first window is full.
        let lowest = averages.iter().copied().fold(f64::INFINITY, f64::min);
        last.is_finite() && last >= best - self.average_tolerance * (best - lowest)
    }

    /// Whether a run converged: greedy gait and curve (module documentation).
    pub fn converged(&self, greedy: GaitKind, averages: &[f64], window: usize) -> bool {
        greedy == self.gait && self.settled(averages, window)
    }

    pub(super) fn validate(&self) -> Result<(), SweepError> {
        if self.average_tolerance.is_finite() && self.average_tolerance >= 0.0 {
            Ok(())
        } else {
            Err(SweepError::Input(format!(
                "invalid average_tolerance = {}: expected a finite number >= 0",
                self.average_tolerance
            )))
        }
    }
}

/// Index of the first full window (0 if the curve is shorter than a window).
fn full_windows(len: usize, window: usize) -> usize {
    if len >= window {
        window.max(1) - 1
    } else {
        0
    }
}

/// Highest running average over full windows and its episode (from 1).
pub(super) fn best_average(averages: &[f64], window: usize) -> (f64, usize) {
    let from = full_windows(averages.len(), window);
    let mut best = (f64::NEG_INFINITY, 0);
    for (i, &a) in averages.iter().enumerate().skip(from) {
        if a > best.0 {
            best = (a, i + 1);
        }
    }
    best
}

/// The largest fall of a running average from an earlier best: the steadiness of a run that found
/// something and lost it (DDPG's overestimation collapse) in one number, with no threshold.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Fall {
    /// The best running average before the fall minus the lowest after it (0 for a curve that
    /// never falls).
    pub size: f64,
    /// Episode (from 1) of that best.
    pub from_episode: usize,
    /// Episode (from 1) of the lowest point after it.
    pub to_episode: usize,
}

/// The largest fall of `averages` over full windows (the maximum drawdown); the best before each
/// point is over full windows too. As in [`best_average`], a curve shorter than its window is read
/// whole; `None` only for an empty one.
pub fn largest_fall(averages: &[f64], window: usize) -> Option<Fall> {
    let from = full_windows(averages.len(), window);
    let mut peak: Option<(f64, usize)> = None;
    let mut fall: Option<Fall> = None;
    for (i, &a) in averages.iter().enumerate().skip(from) {
        let (p, pi) = match peak {
            Some((p, pi)) if p >= a => (p, pi),
            _ => (a, i),
        };
        peak = Some((p, pi));
        if fall.is_none_or(|f| p - a > f.size) {
            fall = Some(Fall {
                size: p - a,
                from_episode: pi + 1,
                to_episode: i + 1,
            });
        }
    }
    fall
}

/// A run in the report: its settings, seed, outcome; no curve, no timing.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RunRow {
    /// Run id.
    pub id: String,
    /// Plan index.
    pub index: usize,
    /// Its study.
    pub study: Study,
    /// Label.
    pub label: String,
    /// Seed.
    pub seed: u64,
    /// Settings.
    pub settings: RunSettings,
    /// Episodes.
    pub episodes: usize,
    /// Environment steps in training.
    pub env_steps: u64,
    /// Last episode's reward.
    pub final_reward: f64,
    /// Final running average.
    pub final_average: f64,
    /// Best running average (full windows).
    pub best_average: f64,
    /// Greedy policy's reward.
    pub greedy_reward: f64,
    /// Greedy policy's gait.
    pub greedy_gait: GaitKind,
    /// First episode of each gait kind.
    pub first_seen: BTreeMap<GaitKind, usize>,
    /// First greedy evaluation of each gait kind.
    pub first_seen_greedy: BTreeMap<GaitKind, usize>,
    /// Converged (the plan's rule).
    pub converged: bool,
}

impl From<&RunResult> for RunRow {
    fn from(r: &RunResult) -> Self {
        RunRow {
            id: r.spec.id.clone(),
            index: r.spec.index,
            study: r.spec.study,
            label: r.spec.label.clone(),
            seed: r.spec.seed,
            settings: r.spec.settings.clone(),
            episodes: r.episodes,
            env_steps: r.env_steps,
            final_reward: r.final_reward,
            final_average: r.final_average,
            best_average: r.best_average,
            greedy_reward: r.greedy.reward,
            greedy_gait: r.greedy.gait,
            first_seen: r.first_seen.clone(),
            first_seen_greedy: r.first_seen_greedy.clone(),
            converged: r.converged,
        }
    }
}

/// Counts over a group of runs.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Group {
    /// Which parameter (`noise_sigma`, `discount`, `learning_rate`, `weighting`) or `all`.
    pub parameter: String,
    /// Its value as text (`0.1`, `5e-2`, `1:3`, ...).
    pub value: String,
    /// Runs planned.
    pub planned: usize,
    /// Runs finished.
    pub runs: usize,
    /// Converged runs.
    pub converged: usize,
    /// Runs whose greedy policy walks the alternating periodic gait.
    pub alternating: usize,
    /// Runs whose greedy policy walked the alternating periodic gait at some evaluation during
    /// training (the paper's "found in 16 of 20 cases" may count these).
    #[serde(default)]
    pub found_alternating: usize,
    /// Of them, runs whose final greedy policy no longer walks it (learnt, then lost).
    #[serde(default)]
    pub lost_alternating: usize,
    /// Greedy gait counts by kind.
    pub gaits: BTreeMap<GaitKind, usize>,
    /// Mean final running average (NaN if no run).
    pub mean_final_average: f64,
    /// Median first episode of each gait kind, over runs that reached it (and how many did).
    pub median_first_seen: BTreeMap<GaitKind, (f64, usize)>,
    /// The same for the greedy evaluations.
    pub median_first_seen_greedy: BTreeMap<GaitKind, (f64, usize)>,
    /// Highest greedy reward and its run.
    pub best_greedy: Option<(f64, String)>,
}

fn median(mut xs: Vec<f64>) -> f64 {
    if xs.is_empty() {
        return f64::NAN;
    }
    xs.sort_by(f64::total_cmp);
    let n = xs.len();
    if n % 2 == 1 {
        xs[n / 2]
    } else {
        0.5 * (xs[n / 2 - 1] + xs[n / 2])
    }
}

/// Whether a greedy evaluation of the run walked the alternating periodic gait.
fn found(r: &RunRow) -> bool {
    r.first_seen_greedy
        .contains_key(&GaitKind::AlternatingPeriodic)
}

fn group(parameter: &str, value: String, planned: usize, rows: &[&RunRow]) -> Group {
    let mut gaits = BTreeMap::new();
    for r in rows {
        *gaits.entry(r.greedy_gait).or_insert(0) += 1;
    }
    let medians = |first: fn(&RunRow) -> &BTreeMap<GaitKind, usize>| {
        let mut out = BTreeMap::new();
        for k in GaitKind::ALL {
            let xs: Vec<f64> = rows
                .iter()
                .filter_map(|r| first(r).get(&k).map(|&e| e as f64))
                .collect();
            if !xs.is_empty() {
                let n = xs.len();
                out.insert(k, (median(xs), n));
            }
        }
        out
    };
    let median_first_seen = medians(|r| &r.first_seen);
    let median_first_seen_greedy = medians(|r| &r.first_seen_greedy);
    let best_greedy = rows
        .iter()
        .filter(|r| r.greedy_reward.is_finite())
        .max_by(|a, b| a.greedy_reward.total_cmp(&b.greedy_reward))
        .map(|r| (r.greedy_reward, r.id.clone()));
    Group {
        parameter: parameter.into(),
        value,
        planned,
        runs: rows.len(),
        converged: rows.iter().filter(|r| r.converged).count(),
        alternating: rows
            .iter()
            .filter(|r| r.greedy_gait == GaitKind::AlternatingPeriodic)
            .count(),
        found_alternating: rows.iter().filter(|r| found(r)).count(),
        lost_alternating: rows
            .iter()
            .filter(|r| found(r) && r.greedy_gait != GaitKind::AlternatingPeriodic)
            .count(),
        gaits,
        mean_final_average: if rows.is_empty() {
            f64::NAN
        } else {
            rows.iter().map(|r| r.final_average).sum::<f64>() / rows.len() as f64
        },
        median_first_seen,
        median_first_seen_greedy,
        best_greedy,
    }
}

/// The paper's numbers (Methods; "Reinforcement Learning of Bipedalism").
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PaperNumbers {
    /// Hyperparameter runs converged to the alternating gait: 17 of 27.
    pub hyperparameters_converged: (usize, usize),
    /// Of them at learning rate 5e-2: 0 of 9.
    pub converged_at_lr_5e_2: (usize, usize),
    /// Reward-weight runs that found the best (alternating) solution: 16 of 20.
    pub reward_weights_best: (usize, usize),
    /// Share of all (~50) runs with the alternating gait: 0.70.
    pub alternating_share: f64,
    /// Typical first episodes: one-legged ~4, two-legged ~200, periodic alternating ~600.
    pub typical_first_episode: BTreeMap<String, usize>,
    /// Episodes per run: 5000.
    pub episodes: usize,
}

impl Default for PaperNumbers {
    fn default() -> Self {
        use benthic_paper::{count, paper};
        PaperNumbers {
            hyperparameters_converged: (
                count("hyperparameter_converged"),
                count("hyperparameter_runs"),
            ),
            converged_at_lr_5e_2: (count("lr_5e-2_converged"), count("lr_5e-2_runs")),
            reward_weights_best: (count("weights_best_converged"), count("weights_runs")),
            alternating_share: paper("alternating_fraction"),
            typical_first_episode: [
                ("one-legged".to_string(), count("episode_one_legged")),
                ("two-legged".to_string(), count("episode_two_legged")),
                (
                    "alternating-periodic".to_string(),
                    count("episode_alternating"),
                ),
            ]
            .into_iter()
            .collect(),
            episodes: count("episodes_per_run"),
        }
    }
}

/// The hyperparameter study's counts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct HyperparameterReport {
    /// All 27.
    pub total: Group,
    /// At learning rate 5e-2.
    pub at_lr_5e_2: Group,
    /// By value of each parameter (noise, discount, learning rate; 3 values each).
    pub by_value: Vec<Group>,
}

/// The reward-weight study's counts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RewardWeightReport {
    /// Repeats per weighting counted, K.
    #[serde(default)]
    pub repeats: usize,
    /// All `3 K` runs.
    pub total: Group,
    /// Per weighting (1:3, 1:1, 3:1).
    pub by_weighting: Vec<Group>,
    /// The weighting with the most converged runs (ties: the first), with its count out of K.
    pub best_weighting: Option<Group>,
    /// With K > 7: the same counts over the first 7 repeats of each weighting, the paper's "about
    /// 50 runs" reading ([`FIFTY_RUN_READING_REPEATS`]). Seeds are per repeat, so these are the
    /// runs of the K = 7 study.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_repeats: Option<Box<RewardWeightReport>>,
}

/// One algorithm's runs in the algorithms study: counts and the distributions of the first greedy
/// alternating evaluation and the final greedy reward (one entry per run, in repeat order).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmGroup {
    /// Counts over its runs (`parameter` = `algorithm`, `value` its name).
    pub group: Group,
    /// Per run: the first greedy evaluation (episode) that walked the alternating gait, if any.
    pub first_alternating_greedy: Vec<Option<usize>>,
    /// Per run: the final greedy policy's reward.
    pub greedy_rewards: Vec<f64>,
    /// Per run: the largest fall of its running average from an earlier best ([`largest_fall`];
    /// `None` for a run without episodes). Reports written before it read as empty.
    #[serde(default)]
    pub largest_falls: Vec<Option<Fall>>,
}

/// The algorithms study's counts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AlgorithmReport {
    /// DDPG, TD3, SAC.
    pub by_algorithm: Vec<AlgorithmGroup>,
    /// The algorithm with the most converged runs (ties: the first), if any run finished.
    pub most_reliable: Option<String>,
}

/// The study report (`report.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Report {
    /// Study.
    pub study: Study,
    /// Episodes per run.
    pub episodes: usize,
    /// Runs per weighting.
    pub runs_per_weighting: usize,
    /// Runs planned.
    pub planned: usize,
    /// Runs finished.
    pub finished: usize,
    /// Whether every planned run has finished.
    pub complete: bool,
    /// The convergence rule in words.
    pub convergence_rule: String,
    /// Its parameters.
    pub rule: ConvergenceRule,
    /// Base settings of the runs.
    pub base: TrainConfig,
    /// Hyperparameter study (if planned).
    pub hyperparameters: Option<HyperparameterReport>,
    /// Reward-weight study (if planned).
    pub reward_weights: Option<RewardWeightReport>,
    /// Algorithms study (if planned).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub algorithms: Option<AlgorithmReport>,
    /// Every finished run.
    pub overall: Group,
    /// The paper's numbers.
    pub paper: PaperNumbers,
    /// Every finished run, in plan order.
    pub runs: Vec<RunRow>,
}

fn fmt_value(x: f64) -> String {
    if x != 0.0 && x.abs() < 1e-2 {
        lr_label(x)
    } else {
        format!("{x}")
    }
}

/// The item whose group has the most converged runs (ties: the first), among those with runs.
fn most_converged<T>(items: &[T], group: impl Fn(&T) -> &Group) -> Option<&T> {
    items
        .iter()
        .filter(|x| group(x).runs > 0)
        .fold(None, |best: Option<&T>, x| match best {
            Some(b) if group(b).converged >= group(x).converged => Some(b),
            _ => Some(x),
        })
}

/// Repeats per weighting in the paper's "about 50 runs in all" reading of the reward study
/// (27 + 3 x 7 = 48; docs/studies.md).
pub const FIFTY_RUN_READING_REPEATS: usize = 7;

/// Counts of the reward-weight runs `rw` (each weighting planned `k` times).
fn reward_weight_report(rw: &[&RunRow], k: usize) -> RewardWeightReport {
    let by_weighting: Vec<Group> = WEIGHTINGS
        .iter()
        .map(|&(sw, pw)| {
            let sel: Vec<&RunRow> = rw
                .iter()
                .copied()
                .filter(|r| r.settings.speed_weight == sw && r.settings.progress_weight == pw)
                .collect();
            group("weighting", format!("{sw}:{pw}"), k, &sel)
        })
        .collect();
    let best_weighting = most_converged(&by_weighting, |g| g).cloned();
    RewardWeightReport {
        repeats: k,
        total: group("all", "all".into(), WEIGHTINGS.len() * k, rw),
        by_weighting,
        best_weighting,
        first_repeats: None,
    }
}

/// Builds the report of `plan` from the results present (any order; each run once).
pub fn report(plan: &Plan, results: &[RunResult]) -> Report {
    let falls: BTreeMap<usize, Option<Fall>> = results
        .iter()
        .map(|r| {
            let window = plan.config(&r.spec).average_window;
            (r.spec.index, largest_fall(&r.averages, window))
        })
        .collect();
    let mut rows: Vec<RunRow> = results.iter().map(RunRow::from).collect();
    rows.sort_by_key(|r| r.index);
    rows.dedup_by_key(|r| r.index);
    let hp: Vec<&RunRow> = rows
        .iter()
        .filter(|r| r.study == Study::Hyperparameters)
        .collect();
    let rw: Vec<&RunRow> = rows
        .iter()
        .filter(|r| r.study == Study::RewardWeights)
        .collect();
    let planned_hp = plan
        .runs
        .iter()
        .filter(|s| s.study == Study::Hyperparameters)
        .count();
    let planned_rw = plan
        .runs
        .iter()
        .filter(|s| s.study == Study::RewardWeights)
        .count();
    let al: Vec<&RunRow> = rows
        .iter()
        .filter(|r| r.study == Study::Algorithms)
        .collect();
    let algorithms = plan
        .runs
        .iter()
        .any(|s| s.study == Study::Algorithms)
        .then(|| {
            let k = plan.runs_per_weighting;
            let by_algorithm: Vec<AlgorithmGroup> = crate::ddpg::Algorithm::ALL
                .iter()
                .map(|&alg| {
                    let sel: Vec<&RunRow> = al
                        .iter()
                        .copied()
                        .filter(|r| r.settings.algorithm == alg)
                        .collect();
                    AlgorithmGroup {
                        group: group("algorithm", alg.name().into(), k, &sel),
                        first_alternating_greedy: sel
                            .iter()
                            .map(|r| {
                                r.first_seen_greedy
                                    .get(&GaitKind::AlternatingPeriodic)
                                    .copied()
                            })
                            .collect(),
                        greedy_rewards: sel.iter().map(|r| r.greedy_reward).collect(),
                        largest_falls: sel.iter().map(|r| falls[&r.index]).collect(),
                    }
                })
                .collect();
            let most_reliable =
                most_converged(&by_algorithm, |g| &g.group).map(|g| g.group.value.clone());
            AlgorithmReport {
                by_algorithm,
                most_reliable,
            }
        });
    let hyperparameters = (planned_hp > 0).then(|| {
        let mut by_value = Vec::new();
        type Get = fn(&RunSettings) -> f64;
        let params: [(&str, &[f64; 3], Get); 3] = [
            ("noise_sigma", &NOISE, |s| s.noise_sigma),
            ("discount", &DISCOUNT, |s| s.discount),
            ("learning_rate", &LEARNING_RATE, |s| s.actor_lr),
        ];
        for (name, values, get) in params {
            for &v in values {
                let sel: Vec<&RunRow> = hp
                    .iter()
                    .copied()
                    .filter(|r| get(&r.settings) == v)
                    .collect();
                let label = if name == "learning_rate" {
                    lr_label(v)
                } else {
                    fmt_value(v)
                };
                by_value.push(group(name, label, planned_hp / 3, &sel));
            }
        }
        let at: Vec<&RunRow> = hp
            .iter()
            .copied()
            .filter(|r| r.settings.actor_lr == 5e-2)
            .collect();
        HyperparameterReport {
            total: group("all", "all".into(), planned_hp, &hp),
            at_lr_5e_2: group("learning_rate", "5e-2".into(), planned_hp / 3, &at),
            by_value,
        }
    });
    let reward_weights = (planned_rw > 0).then(|| {
        let k = plan.runs_per_weighting;
        let mut r = reward_weight_report(&rw, k);
        // Seeds are per repeat, so the first repeats are exactly the runs of a smaller study.
        if k > FIFTY_RUN_READING_REPEATS {
            let first: Vec<&RunRow> = rw
                .iter()
                .copied()
                .filter(|r| r.settings.repeat < FIFTY_RUN_READING_REPEATS)
                .collect();
            r.first_repeats = Some(Box::new(reward_weight_report(
                &first,
                FIFTY_RUN_READING_REPEATS,
            )));
        }
        r
    });
    let all: Vec<&RunRow> = rows.iter().collect();
    Report {
        study: plan.study,
        episodes: plan.episodes,
        runs_per_weighting: plan.runs_per_weighting,
        planned: plan.runs.len(),
        finished: rows.len(),
        complete: rows.len() == plan.runs.len(),
        convergence_rule: plan.rule.describe(),
        rule: plan.rule.clone(),
        base: plan.base.clone(),
        hyperparameters,
        reward_weights,
        algorithms,
        overall: group("all", "all".into(), plan.runs.len(), &all),
        paper: PaperNumbers::default(),
        runs: rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn largest_fall_is_the_maximum_drawdown_over_full_windows() {
        // Window 2: the first entry (a partial window) is neither a peak nor a trough.
        let a = [90.0, 5.0, 8.0, -30.0, 2.0, 10.0, 4.0];
        let f = largest_fall(&a, 2).unwrap();
        assert_eq!((f.size, f.from_episode, f.to_episode), (38.0, 3, 4));
        // A later, higher peak with a smaller fall does not replace it.
        let b = [0.0, 1.0, 20.0, 15.0, 40.0, 39.0];
        let f = largest_fall(&b, 1).unwrap();
        assert_eq!((f.size, f.from_episode, f.to_episode), (5.0, 3, 4));
        // A rising curve never falls; a curve shorter than its window is read whole.
        let f = largest_fall(&[1.0, 2.0, 3.0], 1).unwrap();
        assert_eq!((f.size, f.from_episode, f.to_episode), (0.0, 1, 1));
        assert_eq!(largest_fall(&[1.0, 2.0], 3).map(|f| f.size), Some(0.0));
        assert_eq!(largest_fall(&[], 3), None);
    }

    #[test]
    fn best_average_uses_full_windows() {
        // A lucky first episode (window not yet full) does not count as the best.
        let a = [50.0, 10.0, 12.0, 11.0, 12.0];
        assert_eq!(best_average(&a, 3), (12.0, 3));
        assert_eq!(best_average(&a, 10), (50.0, 1));
        assert_eq!(median(vec![3.0, 1.0, 2.0, 10.0]), 2.5);
    }
}
