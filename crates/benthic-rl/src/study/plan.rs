//! The plan of a study: which runs, with which settings and seeds, and how shards split them
//! (paper, Methods, "Reinforcement learning framework"; docs/model.md section 5).
//!
//! # Studies
//! * **hyperparameters**: noise scale `{0.1, 0.2, 0.3}` x discount `{0.8, 0.9, 0.99}` x learning
//!   rate `{5e-2, 5e-3, 5e-4}` (actor and critic alike): 27 runs, index
//!   `9 i_noise + 3 i_discount + i_lr`. Paper: 17 of 27 converged to the alternating gait, none at
//!   5e-2. The reward weights are the base configuration's (1:1 by default).
//! * **reward-weights**: the two reward terms weighted speed : progress = 1:3, 1:1, 3:1 (that is
//!   `speed_weight : progress_weight`; "1:3" weights the distance-times-saving term three times),
//!   `runs_per_weighting` runs each (default 20), index `K i_weighting + repeat`; repeat `r` has
//!   the same seed for the three weightings, so they are compared paired and a study with fewer
//!   repeats is the first repeats of one with more (K = 7 is the first 7 of K = 20). The other
//!   settings are the base configuration's (discount 0.99, noise 0.2, learning rate 5e-4 by
//!   default). Paper: "We ran 20 learning routines ... and weighted the terms 1:3, 1:1, and 3:1.
//!   The solution yielding the highest reward was again of the \[alternating\] type ... and was found
//!   in 16 of 20 cases". Read literally with "about 50 runs in all" (27 + 20 = 47) the 20 are the
//!   whole reward study, about 7 per weighting (`runs_per_weighting = 7` comes closest); read as 20
//!   per weighting (the default here, 60 runs) the 16 of 20 belong to the best weighting. The
//!   report gives both: with K > 7 the runs of the best weighting out of K, and the counts over
//!   the first 7 repeats (`first_repeats`, the runs of a K = 7 study); with K <= 7 those of the
//!   whole reward study out of 3 K.
//! * **all**: both, hyperparameter runs first. A run's seed and settings do not depend on which
//!   study it was planned in, so `all` repeats exactly the runs of the two studies.
//! * **algorithms** (not in `all`; a question the paper could not ask): DDPG, TD3 and SAC
//!   ([`crate::ddpg::Algorithm`]) with `runs_per_weighting` (K) seeds each, index
//!   `K i_algorithm + repeat`, the other settings the base configuration's. Repeat `r` has the same
//!   seed for every algorithm, so the comparison is paired.
//!
//! # Seeds
//! Run `i` of study `s` has seed `splitmix64(splitmix64(base_seed ^ tag(s)) ^ i)` ([`run_seed`]),
//! `tag` = 1 for hyperparameters, 2 for reward weights and 4 for algorithms (for the last two `i`
//! is the repeat, shared by the weightings or the algorithms), `base_seed` the base configuration's
//! `seed` (0 by default). Each run is single-threaded, so a run gives the same numbers bit for bit
//! whatever the number of runs in parallel, the shard it ran in, or whether it was resumed.
//!
//! # Shards
//! Shard `I/N` holds the runs whose plan index `i` has `i % N == I` (round robin, so each shard
//! gets a mix of learning rates and weightings, which differ in speed). Shards may share a
//! directory or use one each; [`merge`](super::merge) joins directories into one whose report
//! equals, byte for byte, that of the whole study run on one machine: the report is built from the
//! result files alone and has no timing, paths or shard in it.

use super::{ConvergenceRule, SweepError};
use crate::ddpg::Algorithm;
use crate::train::TrainConfig;
use serde::{Deserialize, Serialize};

/// Noise scales of the hyperparameter study (the OU "variance" setting).
pub const NOISE: [f64; 3] = [0.1, 0.2, 0.3];
/// Discount factors of the hyperparameter study.
pub const DISCOUNT: [f64; 3] = [0.8, 0.9, 0.99];
/// Learning rates (actor and critic) of the hyperparameter study.
pub const LEARNING_RATE: [f64; 3] = [5e-2, 5e-3, 5e-4];
/// Reward weightings `(speed_weight, progress_weight)`: 1:3, 1:1, 3:1.
pub const WEIGHTINGS: [(f64, f64); 3] = [(1.0, 3.0), (1.0, 1.0), (3.0, 1.0)];
/// Version of the files of a study directory ([`super::store`]). 2: the reward-weight runs'
/// seeds are per repeat (version 1 numbered them through the weightings).
pub const FORMAT: u32 = 2;

/// Most episodes per run.
pub const MAX_EPISODES: usize = 10_000_000;
/// Most runs per reward weighting (or seeds per algorithm): 30 000 runs at most in a study.
pub const MAX_RUNS_PER_WEIGHTING: usize = 10_000;
/// Most training episodes in a whole study (runs x episodes): each bound alone still admits a
/// study of 3e11 episodes, which would plan (and write a `sweep.json`) for ever. 1e8 is 20 000
/// runs at the paper's 5000 episodes, about 1700 core-hours.
pub const MAX_STUDY_EPISODES: u64 = 100_000_000;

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
    /// DDPG, TD3 and SAC, `runs_per_weighting` seeds each.
    Algorithms,
}

impl Study {
    /// Its name on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            Study::Hyperparameters => "hyperparameters",
            Study::RewardWeights => "reward-weights",
            Study::All => "all",
            Study::Algorithms => "algorithms",
        }
    }
    fn tag(self) -> u64 {
        match self {
            Study::Hyperparameters => 1,
            Study::RewardWeights => 2,
            Study::All => 3,
            Study::Algorithms => 4,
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
            "algorithms" => Ok(Study::Algorithms),
            _ => Err(SweepError::Input(format!(
                "unknown study {s:?}: expected hyperparameters, reward-weights, all or algorithms"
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

/// The seed of run `index` of `study` (module documentation, "Seeds").
///
/// ```
/// use benthic_rl::study::{run_seed, Study};
/// assert_ne!(run_seed(0, Study::Hyperparameters, 0), run_seed(0, Study::RewardWeights, 0));
/// assert_ne!(run_seed(0, Study::Hyperparameters, 0), run_seed(0, Study::Hyperparameters, 1));
/// ```
pub fn run_seed(base_seed: u64, study: Study, index: usize) -> u64 {
    splitmix64(splitmix64(base_seed ^ study.tag()) ^ index as u64)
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
    /// Repeat number within a reward weighting or algorithm (0 for hyperparameter runs).
    pub repeat: usize,
    /// The learning algorithm (plans written before TD3 and SAC: DDPG).
    #[serde(default)]
    pub algorithm: Algorithm,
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

/// A study's runs and everything they share (the `sweep.json` of a study directory).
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

pub(super) fn lr_label(x: f64) -> String {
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
            if n == 0 || n > MAX_EPISODES {
                return Err(SweepError::Input(format!(
                    "invalid episodes = {n}: expected 1 to {MAX_EPISODES}"
                )));
            }
            base.episodes = n;
        }
        if runs_per_weighting == 0 || runs_per_weighting > MAX_RUNS_PER_WEIGHTING {
            return Err(SweepError::Input(format!(
                "invalid runs_per_weighting = {runs_per_weighting}: expected 1 to {MAX_RUNS_PER_WEIGHTING}"
            )));
        }
        base.validate()
            .map_err(|e| SweepError::Input(e.to_string()))?;
        let hyperparameter_runs = NOISE.len() * DISCOUNT.len() * LEARNING_RATE.len();
        let planned = match study {
            Study::Hyperparameters => hyperparameter_runs,
            Study::RewardWeights => WEIGHTINGS.len() * runs_per_weighting,
            Study::All => hyperparameter_runs + WEIGHTINGS.len() * runs_per_weighting,
            Study::Algorithms => Algorithm::ALL.len() * runs_per_weighting,
        };
        let total = planned as u64 * base.episodes as u64;
        if total > MAX_STUDY_EPISODES {
            return Err(SweepError::Input(format!(
                "invalid study size: {planned} runs of {} episodes are {total} episodes: expected at most {MAX_STUDY_EPISODES} in all (fewer runs per weighting or episodes)",
                base.episodes
            )));
        }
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
                                algorithm: a.algorithm,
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
                        seed: run_seed(base.seed, Study::RewardWeights, rep),
                        settings: RunSettings {
                            noise_sigma: a.noise_sigma,
                            discount: a.discount,
                            actor_lr: a.actor_lr,
                            critic_lr: a.critic_lr,
                            speed_weight: sw,
                            progress_weight: pw,
                            repeat: rep,
                            algorithm: a.algorithm,
                        },
                    });
                }
            }
        }
        if study == Study::Algorithms {
            for (i_a, &algorithm) in Algorithm::ALL.iter().enumerate() {
                for rep in 0..runs_per_weighting {
                    let k = runs_per_weighting * i_a + rep;
                    runs.push(RunSpec {
                        index: runs.len(),
                        id: format!("algorithms-{k:03}"),
                        study: Study::Algorithms,
                        study_index: k,
                        label: format!("{algorithm} #{rep}"),
                        seed: run_seed(base.seed, Study::Algorithms, rep),
                        settings: RunSettings {
                            noise_sigma: a.noise_sigma,
                            discount: a.discount,
                            actor_lr: a.actor_lr,
                            critic_lr: a.critic_lr,
                            speed_weight: e.speed_weight,
                            progress_weight: e.progress_weight,
                            repeat: rep,
                            algorithm,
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
        c.agent.algorithm = s.algorithm;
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
    /// use benthic_rl::study::Shard;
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
        // Repeat r of the three weightings shares a seed (paired comparison).
        assert_eq!(seeds.len(), 27 + 20);
        // `all` repeats the runs of the two studies exactly.
        let hp = Plan::new(Study::Hyperparameters, TrainConfig::default(), Some(10), 20).unwrap();
        let rw = Plan::new(Study::RewardWeights, TrainConfig::default(), Some(10), 20).unwrap();
        for (a, b) in plan.runs.iter().zip(hp.runs.iter().chain(&rw.runs)) {
            assert_eq!((&a.id, a.seed, &a.settings), (&b.id, b.seed, &b.settings));
        }
    }

    #[test]
    fn fewer_repeats_are_the_first_repeats_of_more() {
        // The paper's "~50 runs" reading (K = 7) is nested in its "20 per weighting" one.
        let short = Plan::new(Study::RewardWeights, TrainConfig::default(), Some(10), 7).unwrap();
        let long = Plan::new(Study::RewardWeights, TrainConfig::default(), Some(10), 20).unwrap();
        for s in &short.runs {
            let l = long
                .runs
                .iter()
                .find(|l| l.settings == s.settings)
                .expect("same weighting and repeat");
            assert_eq!(l.seed, s.seed);
        }
        // Repeat r of weightings 1:1 and 3:1 has the seed of repeat r of 1:3.
        for w in long.runs[20..].chunks(20) {
            for (a, b) in w.iter().zip(&long.runs[..20]) {
                assert_eq!((a.seed, a.settings.repeat), (b.seed, b.settings.repeat));
                assert_ne!(
                    (a.settings.speed_weight, a.settings.progress_weight),
                    (b.settings.speed_weight, b.settings.progress_weight)
                );
            }
        }
        assert_ne!(long.runs[0].seed, long.runs[1].seed);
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
    fn algorithms_share_seeds_per_repeat() {
        let plan = Plan::new(Study::Algorithms, TrainConfig::default(), Some(10), 3).unwrap();
        assert_eq!(plan.runs.len(), 9);
        for (i, r) in plan.runs.iter().enumerate() {
            let (alg, rep) = (Algorithm::ALL[i / 3], i % 3);
            assert_eq!((r.settings.algorithm, r.settings.repeat), (alg, rep));
            assert_eq!(r.seed, plan.runs[rep].seed);
            assert_eq!(plan.config(r).agent.algorithm, alg);
        }
        assert_ne!(plan.runs[0].seed, plan.runs[1].seed);
        // The other studies keep the base's algorithm.
        let mut base = TrainConfig::default();
        base.agent.algorithm = Algorithm::Td3;
        let hp = Plan::new(Study::Hyperparameters, base, Some(10), 3).unwrap();
        assert!(hp
            .runs
            .iter()
            .all(|r| hp.config(r).agent.algorithm == Algorithm::Td3));
        assert_eq!("algorithms".parse::<Study>().unwrap(), Study::Algorithms);
    }
}
