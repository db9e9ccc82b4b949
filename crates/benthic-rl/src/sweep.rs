//! Learning studies of many runs: the paper's hyperparameter grid and reward-weight runs (Methods,
//! "Reinforcement learning framework"; MODEL.md section 5), run in parallel, resumable, shardable
//! across machines, and summarised against the paper's convergence counts.
//!
//! # Studies
//! * **hyperparameters**: noise scale `{0.1, 0.2, 0.3}` x discount `{0.8, 0.9, 0.99}` x learning
//!   rate `{5e-2, 5e-3, 5e-4}` (actor and critic alike): 27 runs, index
//!   `9 i_noise + 3 i_discount + i_lr`. Paper: 17 of 27 converged to the alternating gait, none at
//!   5e-2. The reward weights are the base configuration's (1:1 by default).
//! * **reward-weights**: the two reward terms weighted speed : progress = 1:3, 1:1, 3:1 (that is
//!   `speed_weight : progress_weight`; "1:3" weights the distance-times-saving term three times),
//!   `runs_per_weighting` runs each (default 20), index `K i_weighting + repeat`. The other
//!   settings are the base configuration's (discount 0.99, noise 0.2, learning rate 5e-4 by
//!   default). Paper: "We ran 20 learning routines ... and weighted the terms 1:3, 1:1, and 3:1.
//!   The solution yielding the highest reward was again of the [alternating] type ... and was found
//!   in 16 of 20 cases". Read literally with "about 50 runs in all" (27 + 20 = 47) the 20 are the
//!   whole reward study, about 7 per weighting (`runs_per_weighting = 7` comes closest); read as 20
//!   per weighting (the default here, 60 runs) the 16 of 20 belong to the best weighting. The
//!   report gives both: converged runs of the best weighting out of K, and of the whole reward
//!   study out of 3 K.
//! * **all**: both, hyperparameter runs first. A run's seed and settings do not depend on which
//!   study it was planned in, so `all` repeats exactly the runs of the two studies.
//!
//! # Seeds
//! Run `i` of study `s` has seed `splitmix64(splitmix64(base_seed ^ tag(s)) ^ i)` ([`run_seed`]),
//! `tag` = 1 for hyperparameters and 2 for reward weights, `base_seed` the base configuration's
//! `seed` (0 by default). Each run is single-threaded, so a run gives the same numbers bit for bit
//! whatever the number of runs in parallel, the shard it ran in, or whether it was resumed.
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
//! # Files of a sweep directory
//! * `sweep.json`: the plan (study, episodes, base configuration, rule, every run's id, seed and
//!   settings). A restarted sweep must have the same plan.
//! * `runs/<id>.json`: one [`RunResult`] per finished run, written atomically (temporary file,
//!   rename), so a file that exists is complete.
//! * `checkpoints/<id>.bin`: the [`Trainer`] checkpoint of an unfinished run (every
//!   `checkpoint_every` episodes), removed once the result is written.
//!
//! A restarted sweep skips runs with a result and resumes the others from their checkpoints.
//!
//! # Shards
//! Shard `I/N` holds the runs whose plan index `i` has `i % N == I` (round robin, so each shard
//! gets a mix of learning rates and weightings, which differ in speed). Shards may share a
//! directory or use one each; [`merge`] joins directories into one whose report equals, byte for
//! byte, that of the whole study run on one machine: the report is built from the result files
//! alone and has no timing, paths or shard in it.
//!
//! ```
//! use benthic_rl::sweep::{Plan, Study};
//! use benthic_rl::train::TrainConfig;
//! let plan = Plan::new(Study::Hyperparameters, TrainConfig::default(), Some(100), 20).unwrap();
//! assert_eq!(plan.runs.len(), 27);
//! let cfg = plan.config(&plan.runs[2]);
//! assert_eq!((cfg.agent.noise_sigma, cfg.agent.discount, cfg.agent.actor_lr), (0.1, 0.8, 5e-4));
//! assert_eq!(cfg.episodes, 100);
//! ```

use crate::gait::{classify, GaitKind, StepSummary};
use crate::train::{TrainConfig, Trainer};
use crate::RlError;
use benthic_model::engine::StepCommand;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Noise scales of the hyperparameter study (the OU "variance" setting).
pub const NOISE: [f64; 3] = [0.1, 0.2, 0.3];
/// Discount factors of the hyperparameter study.
pub const DISCOUNT: [f64; 3] = [0.8, 0.9, 0.99];
/// Learning rates (actor and critic) of the hyperparameter study.
pub const LEARNING_RATE: [f64; 3] = [5e-2, 5e-3, 5e-4];
/// Reward weightings `(speed_weight, progress_weight)`: 1:3, 1:1, 3:1.
pub const WEIGHTINGS: [(f64, f64); 3] = [(1.0, 3.0), (1.0, 1.0), (3.0, 1.0)];
/// Version of the files of a sweep directory.
pub const FORMAT: u32 = 1;

/// Errors of a sweep.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// Bad input: a setting, a shard, or a directory that holds another sweep.
    #[error("{0}")]
    Input(String),
    /// A file could not be read or written.
    #[error("{0}")]
    Io(String),
    /// A run failed.
    #[error(transparent)]
    Rl(#[from] RlError),
}

fn io_err(path: &Path) -> impl Fn(std::io::Error) -> SweepError + '_ {
    move |e| SweepError::Io(format!("{}: {e}", path.display()))
}

/// Which study.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Study {
    /// 27 runs over noise x discount x learning rate.
    Hyperparameters,
    /// Three reward weightings, `runs_per_weighting` runs each.
    RewardWeights,
    /// Both.
    All,
}

impl Study {
    /// Its name on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Study::Hyperparameters => "hyperparameters",
            Study::RewardWeights => "reward-weights",
            Study::All => "all",
        }
    }
    fn tag(self) -> u64 {
        match self {
            Study::Hyperparameters => 1,
            Study::RewardWeights => 2,
            Study::All => 3,
        }
    }
}

impl std::str::FromStr for Study {
    type Err = SweepError;
    fn from_str(s: &str) -> Result<Self, SweepError> {
        match s {
            "hyperparameters" => Ok(Study::Hyperparameters),
            "reward-weights" => Ok(Study::RewardWeights),
            "all" => Ok(Study::All),
            _ => Err(SweepError::Input(format!(
                "unknown study {s:?}: expected hyperparameters, reward-weights or all"
            ))),
        }
    }
}

fn splitmix64(mut z: u64) -> u64 {
    z = z.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The seed of run `index` of `study` (see the module documentation).
///
/// ```
/// use benthic_rl::sweep::{run_seed, Study};
/// assert_ne!(run_seed(0, Study::Hyperparameters, 0), run_seed(0, Study::RewardWeights, 0));
/// assert_ne!(run_seed(0, Study::Hyperparameters, 0), run_seed(0, Study::Hyperparameters, 1));
/// ```
pub fn run_seed(base_seed: u64, study: Study, index: usize) -> u64 {
    splitmix64(splitmix64(base_seed ^ study.tag()) ^ index as u64)
}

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
    /// use benthic_rl::sweep::ConvergenceRule;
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

    fn validate(&self) -> Result<(), SweepError> {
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
fn best_average(averages: &[f64], window: usize) -> (f64, usize) {
    let from = full_windows(averages.len(), window);
    let mut best = (f64::NEG_INFINITY, 0);
    for (i, &a) in averages.iter().enumerate().skip(from) {
        if a > best.0 {
            best = (a, i + 1);
        }
    }
    best
}

/// The settings a run varies (the rest are the base configuration's).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSettings {
    /// Ornstein-Uhlenbeck noise scale.
    pub noise_sigma: f64,
    /// Discount factor.
    pub discount: f64,
    /// Actor learning rate.
    pub actor_lr: f64,
    /// Critic learning rate.
    pub critic_lr: f64,
    /// Weight of the speed term of the reward.
    pub speed_weight: f64,
    /// Weight of the distance-times-saving term.
    pub progress_weight: f64,
    /// Repeat number within a reward weighting (0 for hyperparameter runs).
    pub repeat: usize,
}

/// One planned run.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RunSpec {
    /// Position in the plan (what shards split).
    pub index: usize,
    /// File name stem, `<study>-<study_index>`.
    pub id: String,
    /// The study the run belongs to (never `all`).
    pub study: Study,
    /// Index within its study.
    pub study_index: usize,
    /// Short label for figures.
    pub label: String,
    /// Seed ([`run_seed`]).
    pub seed: u64,
    /// Varied settings.
    pub settings: RunSettings,
}

/// A study's runs and everything they share (the `sweep.json` of a sweep directory).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Plan {
    /// File format version.
    pub format: u32,
    /// The study.
    pub study: Study,
    /// Episodes per run.
    pub episodes: usize,
    /// Runs per reward weighting.
    pub runs_per_weighting: usize,
    /// Convergence rule.
    pub rule: ConvergenceRule,
    /// Base settings (episodes already set; seed is the base seed).
    pub base: TrainConfig,
    /// The runs.
    pub runs: Vec<RunSpec>,
}

fn lr_label(x: f64) -> String {
    format!("{x:e}")
}

impl Plan {
    /// The plan of `study` on `base`, with `episodes` per run (the base's if `None`).
    pub fn new(
        study: Study,
        base: TrainConfig,
        episodes: Option<usize>,
        runs_per_weighting: usize,
    ) -> Result<Plan, SweepError> {
        Self::with_rule(
            study,
            base,
            episodes,
            runs_per_weighting,
            ConvergenceRule::default(),
        )
    }

    /// As [`Plan::new`] with another convergence rule.
    pub fn with_rule(
        study: Study,
        mut base: TrainConfig,
        episodes: Option<usize>,
        runs_per_weighting: usize,
        rule: ConvergenceRule,
    ) -> Result<Plan, SweepError> {
        if let Some(n) = episodes {
            if n == 0 || n > 10_000_000 {
                return Err(SweepError::Input(format!(
                    "invalid episodes = {n}: expected 1 to 10000000"
                )));
            }
            base.episodes = n;
        }
        if runs_per_weighting == 0 || runs_per_weighting > 100_000 {
            return Err(SweepError::Input(format!(
                "invalid runs-per-weighting = {runs_per_weighting}: expected 1 to 100000"
            )));
        }
        base.validate()
            .map_err(|e| SweepError::Input(e.to_string()))?;
        rule.validate()?;
        let mut runs = Vec::new();
        let a = &base.agent;
        let e = &base.env;
        if matches!(study, Study::Hyperparameters | Study::All) {
            for (i_n, &noise) in NOISE.iter().enumerate() {
                for (i_d, &discount) in DISCOUNT.iter().enumerate() {
                    for (i_l, &lr) in LEARNING_RATE.iter().enumerate() {
                        let k = 9 * i_n + 3 * i_d + i_l;
                        runs.push(RunSpec {
                            index: runs.len(),
                            id: format!("hyperparameters-{k:03}"),
                            study: Study::Hyperparameters,
                            study_index: k,
                            label: format!("σ {noise} γ {discount} lr {}", lr_label(lr)),
                            seed: run_seed(base.seed, Study::Hyperparameters, k),
                            settings: RunSettings {
                                noise_sigma: noise,
                                discount,
                                actor_lr: lr,
                                critic_lr: lr,
                                speed_weight: e.speed_weight,
                                progress_weight: e.progress_weight,
                                repeat: 0,
                            },
                        });
                    }
                }
            }
        }
        if matches!(study, Study::RewardWeights | Study::All) {
            for (i_w, &(sw, pw)) in WEIGHTINGS.iter().enumerate() {
                for rep in 0..runs_per_weighting {
                    let k = runs_per_weighting * i_w + rep;
                    runs.push(RunSpec {
                        index: runs.len(),
                        id: format!("reward-weights-{k:03}"),
                        study: Study::RewardWeights,
                        study_index: k,
                        label: format!("{}:{} #{rep}", sw, pw),
                        seed: run_seed(base.seed, Study::RewardWeights, k),
                        settings: RunSettings {
                            noise_sigma: a.noise_sigma,
                            discount: a.discount,
                            actor_lr: a.actor_lr,
                            critic_lr: a.critic_lr,
                            speed_weight: sw,
                            progress_weight: pw,
                            repeat: rep,
                        },
                    });
                }
            }
        }
        Ok(Plan {
            format: FORMAT,
            study,
            episodes: base.episodes,
            runs_per_weighting,
            rule,
            base,
            runs,
        })
    }

    /// The full training configuration of a run.
    pub fn config(&self, spec: &RunSpec) -> TrainConfig {
        let mut c = self.base.clone();
        let s = &spec.settings;
        c.seed = spec.seed;
        c.episodes = self.episodes;
        c.agent.noise_sigma = s.noise_sigma;
        c.agent.discount = s.discount;
        c.agent.actor_lr = s.actor_lr;
        c.agent.critic_lr = s.critic_lr;
        c.env.speed_weight = s.speed_weight;
        c.env.progress_weight = s.progress_weight;
        c
    }

    /// The plan as the JSON of `sweep.json`.
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("a plan serialises");
        s.push('\n');
        s
    }
}

/// One share of a study: the runs with plan index `i % count == index`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shard {
    /// This shard, `0 <= index < count`.
    pub index: usize,
    /// Number of shards.
    pub count: usize,
}

impl Shard {
    /// The whole study.
    pub const ALL: Shard = Shard { index: 0, count: 1 };
    /// Whether the run at plan index `i` is in this shard.
    pub fn contains(&self, i: usize) -> bool {
        i % self.count == self.index
    }
}

impl std::str::FromStr for Shard {
    type Err = SweepError;
    /// Parses `I/N`.
    ///
    /// ```
    /// use benthic_rl::sweep::Shard;
    /// let s: Shard = "1/4".parse().unwrap();
    /// assert!(s.contains(5) && !s.contains(4));
    /// assert!("3/2".parse::<Shard>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, SweepError> {
        let bad = || {
            SweepError::Input(format!(
                "invalid shard {s:?}: expected I/N with integers 0 <= I < N"
            ))
        };
        let (i, n) = s.split_once('/').ok_or_else(bad)?;
        let index: usize = i.trim().parse().map_err(|_| bad())?;
        let count: usize = n.trim().parse().map_err(|_| bad())?;
        if count == 0 || index >= count {
            return Err(bad());
        }
        Ok(Shard { index, count })
    }
}

impl std::fmt::Display for Shard {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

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

/// What a running sweep reports (from several threads at once).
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

/// A sweep directory and its plan.
#[derive(Debug, Clone)]
pub struct Sweep {
    /// The directory.
    pub dir: PathBuf,
    /// The plan.
    pub plan: Plan,
}

/// Writes `bytes` to `path` through a temporary file in the same folder and a rename.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), SweepError> {
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(io_err(parent))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let tmp = parent.join(format!(".{name}.{}.tmp", std::process::id()));
    {
        let mut f = std::fs::File::create(&tmp).map_err(io_err(&tmp))?;
        f.write_all(bytes).map_err(io_err(&tmp))?;
        f.sync_all().map_err(io_err(&tmp))?;
    }
    std::fs::rename(&tmp, path).map_err(io_err(path))
}

impl Sweep {
    /// Opens `dir` for `plan`: writes `sweep.json` in a new directory, or checks that an existing
    /// one holds the same plan.
    pub fn create(dir: &Path, plan: Plan) -> Result<Sweep, SweepError> {
        let manifest = dir.join("sweep.json");
        let text = plan.to_json();
        match std::fs::read_to_string(&manifest) {
            Ok(old) if old == text => {}
            Ok(old) => {
                let what = serde_json::from_str::<Plan>(&old)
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
            Err(e) => return Err(io_err(&manifest)(e)),
        }
        Ok(Sweep {
            dir: dir.to_path_buf(),
            plan,
        })
    }

    /// Opens an existing sweep directory.
    pub fn open(dir: &Path) -> Result<Sweep, SweepError> {
        let manifest = dir.join("sweep.json");
        let text = std::fs::read_to_string(&manifest).map_err(|e| {
            SweepError::Input(format!(
                "{} is not a sweep directory (cannot read {}: {e})",
                dir.display(),
                manifest.display()
            ))
        })?;
        let plan: Plan = serde_json::from_str(&text)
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

    /// Whether a run has its result.
    pub fn is_finished(&self, spec: &RunSpec) -> bool {
        self.result_path(spec).is_file()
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

    fn read_result(&self, spec: &RunSpec) -> Result<Option<RunResult>, SweepError> {
        let p = self.result_path(spec);
        let text = match std::fs::read_to_string(&p) {
            Ok(t) => t,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(io_err(&p)(e)),
        };
        let mut r: RunResult = serde_json::from_str(&text)
            .map_err(|e| SweepError::Input(format!("invalid {}: {e}", p.display())))?;
        // The report applies the plan's rule to the stored curve and gait, so it never depends
        // on which version of the rule wrote the file.
        r.converged =
            self.plan
                .rule
                .converged(r.greedy.gait, &r.averages, self.plan.base.average_window);
        if &r.spec != spec {
            return Err(SweepError::Input(format!(
                "{} is not the result of run {} of this plan",
                p.display(),
                spec.id
            )));
        }
        Ok(Some(r))
    }

    /// The study report of the results present.
    pub fn report(&self) -> Result<Report, SweepError> {
        Ok(report(&self.plan, &self.results()?))
    }
}

/// Joins sweep directories of one plan (shards) into `out`: copies each finished run's result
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
    let target = Sweep::create(out, base.plan.clone())?;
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
        match found {
            Some((_, s)) if s.dir != target.dir => {
                let src = s.result_path(spec);
                let bytes = std::fs::read(&src).map_err(io_err(&src))?;
                write_atomic(&target.result_path(spec), &bytes)?;
                let _ = std::fs::remove_file(target.checkpoint_path(spec));
            }
            Some(_) => {}
            None => {
                // The most advanced checkpoint, if any.
                let best = sweeps
                    .iter()
                    .filter(|s| s.dir != target.dir && s.checkpoint_path(spec).is_file())
                    .max_by_key(|s| s.done_episodes(spec));
                if let Some(s) = best {
                    let src = s.checkpoint_path(spec);
                    let bytes = std::fs::read(&src).map_err(io_err(&src))?;
                    write_atomic(&target.checkpoint_path(spec), &bytes)?;
                }
            }
        }
    }
    Ok(target)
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
        PaperNumbers {
            hyperparameters_converged: (17, 27),
            converged_at_lr_5e_2: (0, 9),
            reward_weights_best: (16, 20),
            alternating_share: 0.70,
            typical_first_episode: [
                ("one-legged".to_string(), 4),
                ("two-legged".to_string(), 200),
                ("alternating-periodic".to_string(), 600),
            ]
            .into_iter()
            .collect(),
            episodes: 5000,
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
    /// All `3 K` runs.
    pub total: Group,
    /// Per weighting (1:3, 1:1, 3:1).
    pub by_weighting: Vec<Group>,
    /// The weighting with the most converged runs (ties: the first), with its count out of K.
    pub best_weighting: Option<Group>,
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

/// Builds the report of `plan` from the results present (any order; each run once).
pub fn report(plan: &Plan, results: &[RunResult]) -> Report {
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
    let planned_rw = plan.runs.len() - planned_hp;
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
        let best_weighting = by_weighting
            .iter()
            .filter(|g| g.runs > 0)
            .fold(None::<&Group>, |best, g| match best {
                Some(b) if b.converged >= g.converged => Some(b),
                _ => Some(g),
            })
            .cloned();
        RewardWeightReport {
            total: group("all", "all".into(), planned_rw, &rw),
            by_weighting,
            best_weighting,
        }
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
        overall: group("all", "all".into(), plan.runs.len(), &all),
        paper: PaperNumbers::default(),
        runs: rows,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_are_fixed_and_distinct() {
        // Changing the derivation would silently change every study: pin one value.
        assert_eq!(run_seed(0, Study::Hyperparameters, 0), {
            splitmix64(splitmix64(1))
        });
        let plan = Plan::new(Study::All, TrainConfig::default(), Some(10), 20).unwrap();
        assert_eq!(plan.runs.len(), 27 + 60);
        let mut seeds: Vec<u64> = plan.runs.iter().map(|r| r.seed).collect();
        seeds.sort();
        seeds.dedup();
        assert_eq!(seeds.len(), 87);
        // `all` repeats the runs of the two studies exactly.
        let hp = Plan::new(Study::Hyperparameters, TrainConfig::default(), Some(10), 20).unwrap();
        let rw = Plan::new(Study::RewardWeights, TrainConfig::default(), Some(10), 20).unwrap();
        for (a, b) in plan.runs.iter().zip(hp.runs.iter().chain(&rw.runs)) {
            assert_eq!((&a.id, a.seed, &a.settings), (&b.id, b.seed, &b.settings));
        }
    }

    #[test]
    fn grid_covers_every_combination() {
        let plan = Plan::new(Study::Hyperparameters, TrainConfig::default(), None, 20).unwrap();
        assert_eq!(plan.episodes, 5000);
        let mut combos: Vec<(u64, u64, u64)> = plan
            .runs
            .iter()
            .map(|r| {
                let s = &r.settings;
                assert_eq!(s.actor_lr, s.critic_lr);
                (
                    s.noise_sigma.to_bits(),
                    s.discount.to_bits(),
                    s.actor_lr.to_bits(),
                )
            })
            .collect();
        combos.sort();
        combos.dedup();
        assert_eq!(combos.len(), 27);
        let rw = Plan::new(Study::RewardWeights, TrainConfig::default(), None, 2).unwrap();
        let w: Vec<(f64, f64)> = rw
            .runs
            .iter()
            .map(|r| (r.settings.speed_weight, r.settings.progress_weight))
            .collect();
        assert_eq!(
            w,
            vec![
                (1.0, 3.0),
                (1.0, 3.0),
                (1.0, 1.0),
                (1.0, 1.0),
                (3.0, 1.0),
                (3.0, 1.0)
            ]
        );
        let c = rw.config(&rw.runs[5]);
        assert_eq!((c.env.speed_weight, c.env.progress_weight), (3.0, 1.0));
        assert_eq!(c.seed, rw.runs[5].seed);
    }

    #[test]
    fn shards_partition_the_plan() {
        for n in 1..6 {
            let mut seen = [0; 30];
            for i in 0..n {
                let s: Shard = format!("{i}/{n}").parse().unwrap();
                for (k, c) in seen.iter_mut().enumerate() {
                    if s.contains(k) {
                        *c += 1;
                    }
                }
            }
            assert!(seen.iter().all(|&c| c == 1));
        }
        for bad in ["3/2", "2/2", "0/0", "1", "a/2", "-1/2", "1/2/3", ""] {
            assert!(bad.parse::<Shard>().is_err(), "{bad}");
        }
    }

    #[test]
    fn bad_settings_are_input_errors() {
        let b = TrainConfig::default();
        assert!(matches!(
            Plan::new(Study::All, b.clone(), Some(0), 20),
            Err(SweepError::Input(_))
        ));
        assert!(matches!(
            Plan::new(Study::All, b, Some(5), 0),
            Err(SweepError::Input(_))
        ));
        assert!("everything".parse::<Study>().is_err());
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
