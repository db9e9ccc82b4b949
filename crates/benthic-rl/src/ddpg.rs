//! The learning agent: deep deterministic policy gradient (DDPG; Lillicrap et al. 2015), the agent
//! of the paper's Methods, with the defaults of MATLAB's toolbox as far as known (docs/model.md
//! section 5), and its two successors on the same fused kernels: TD3 ([`crate::td3`]) and SAC
//! ([`crate::sac`]), chosen by [`AgentConfig::algorithm`].
//!
//! DDPG, per environment step (once the buffer holds a minibatch): sample a minibatch uniformly with
//! replacement; critic target `y = r + gamma (1 - terminated) Q'(s', mu'(s'))` (a truncated episode
//! still bootstraps); critic loss `mean (Q(s,a) - y)^2`; actor loss `-mean Q(s, mu(s))` through the
//! just-updated critic; Adam on both; soft target updates `theta' <- tau theta + (1 - tau) theta'`.
//! The critic takes `[obs, action]` concatenated at its input.

use crate::mlp::{Adam, Mlp, Output, Shape, Workspace};
use crate::RlError;
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;
use serde::{Deserialize, Serialize};

/// The learning algorithm (`algorithm` of `[agent]`, `--algorithm` of `benthic train`).
#[derive(
    Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize, Default,
)]
#[serde(rename_all = "lowercase")]
pub enum Algorithm {
    /// Deep deterministic policy gradient (Lillicrap et al. 2015), the paper's agent.
    #[default]
    Ddpg,
    /// Twin delayed DDPG (Fujimoto et al. 2018): twin critics, target policy smoothing, delayed
    /// actor and target updates.
    Td3,
    /// Soft actor-critic (Haarnoja et al. 2018): a tanh-Gaussian policy, twin critics, an entropy
    /// bonus with a learned coefficient.
    Sac,
}

impl Algorithm {
    /// Every algorithm, in order.
    pub const ALL: [Algorithm; 3] = [Algorithm::Ddpg, Algorithm::Td3, Algorithm::Sac];
    /// Its name in settings and on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Algorithm::Ddpg => "ddpg",
            Algorithm::Td3 => "td3",
            Algorithm::Sac => "sac",
        }
    }
    /// Whether it learns two critics.
    pub fn twin(self) -> bool {
        self != Algorithm::Ddpg
    }
}

impl std::fmt::Display for Algorithm {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl std::str::FromStr for Algorithm {
    type Err = RlError;
    fn from_str(s: &str) -> Result<Self, RlError> {
        Algorithm::ALL
            .into_iter()
            .find(|a| a.name() == s)
            .ok_or_else(|| {
                RlError::Config(format!(
                    "invalid algorithm = {s:?}: expected \"ddpg\", \"td3\" or \"sac\""
                ))
            })
    }
}

/// A setting that is a number or `"auto"` (SB3's `ent_coef` and `target_entropy`).
///
/// `ent_coef = "auto"` learns the coefficient from 1; `"auto_0.1"` learns it from 0.1; a number
/// fixes it. `target_entropy = "auto"` is `-act_dim`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum AutoOr {
    /// A fixed number.
    Value(f64),
    /// `"auto"` or `"auto_<start>"`.
    Auto(AutoName),
}

/// The text of an [`AutoOr::Auto`]: `"auto"` or `"auto_<number>"`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutoName {
    /// The number after `auto_` (`None` for plain `"auto"`).
    pub start: Option<f64>,
}

impl AutoOr {
    /// `"auto"`.
    pub const AUTO: AutoOr = AutoOr::Auto(AutoName { start: None });
}

/// The binary form (checkpoints): `(kind, number)`, kind 0 a number, 1 `"auto"`, 2
/// `"auto_<number>"`; bincode cannot read the text form, which needs a self-describing format.
impl AutoOr {
    fn binary(self) -> (u8, f64) {
        match self {
            AutoOr::Value(v) => (0, v),
            AutoOr::Auto(AutoName { start: None }) => (1, 0.0),
            AutoOr::Auto(AutoName { start: Some(x) }) => (2, x),
        }
    }
}

impl Serialize for AutoOr {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if !s.is_human_readable() {
            return self.binary().serialize(s);
        }
        match self {
            AutoOr::Value(v) => s.serialize_f64(*v),
            AutoOr::Auto(AutoName { start: None }) => s.serialize_str("auto"),
            AutoOr::Auto(AutoName { start: Some(x) }) => s.serialize_str(&format!("auto_{x}")),
        }
    }
}

impl<'de> Deserialize<'de> for AutoOr {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        if !d.is_human_readable() {
            return match <(u8, f64)>::deserialize(d)? {
                (0, v) => Ok(AutoOr::Value(v)),
                (1, _) => Ok(AutoOr::AUTO),
                (2, x) => Ok(AutoOr::Auto(AutoName { start: Some(x) })),
                (k, _) => Err(serde::de::Error::custom(format!(
                    "invalid kind {k} of a number-or-auto setting"
                ))),
            };
        }
        struct Visit;
        impl serde::de::Visitor<'_> for Visit {
            type Value = AutoOr;
            fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str("a number, \"auto\" or \"auto_<number>\"")
            }
            fn visit_f64<E: serde::de::Error>(self, v: f64) -> Result<AutoOr, E> {
                Ok(AutoOr::Value(v))
            }
            fn visit_i64<E: serde::de::Error>(self, v: i64) -> Result<AutoOr, E> {
                Ok(AutoOr::Value(v as f64))
            }
            fn visit_u64<E: serde::de::Error>(self, v: u64) -> Result<AutoOr, E> {
                Ok(AutoOr::Value(v as f64))
            }
            fn visit_str<E: serde::de::Error>(self, s: &str) -> Result<AutoOr, E> {
                if s == "auto" {
                    return Ok(AutoOr::AUTO);
                }
                s.strip_prefix("auto_")
                    .and_then(|x| x.parse::<f64>().ok())
                    .map(|x| AutoOr::Auto(AutoName { start: Some(x) }))
                    .ok_or_else(|| {
                        E::custom(format!(
                            "invalid {s:?}: expected a number, \"auto\" or \"auto_<number>\""
                        ))
                    })
            }
        }
        d.deserialize_any(Visit)
    }
}

/// Agent settings (TOML section `[agent]`). The settings of TD3 and SAC have the names and
/// defaults of Stable-Baselines3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AgentConfig {
    /// The learning algorithm: `"ddpg"` (default, the paper's), `"td3"` or `"sac"`.
    pub algorithm: Algorithm,
    /// Hidden widths of actor and critic (paper: 400, 300).
    pub hidden: Vec<usize>,
    /// Actor learning rate (paper's study: 5e-2, 5e-3, 5e-4; 5e-2 never converged).
    pub actor_lr: f64,
    /// Critic learning rate.
    pub critic_lr: f64,
    /// Adam `beta1`.
    pub beta1: f64,
    /// Adam `beta2`.
    pub beta2: f64,
    /// Adam `eps` (MATLAB: 1e-8).
    pub adam_eps: f64,
    /// L2 regularisation of both networks (MATLAB's `L2RegularizationFactor`, 1e-4).
    pub weight_decay: f64,
    /// Discount factor (paper's study: 0.8, 0.9, 0.99).
    pub discount: f64,
    /// Minibatch size (MATLAB: 64).
    pub batch_size: usize,
    /// Experience buffer length (MATLAB: 1e4).
    pub buffer_size: usize,
    /// Target smoothing factor `tau` (MATLAB: 1e-3, every step).
    pub tau: f64,
    /// Ornstein-Uhlenbeck mean attraction (MATLAB: 0.15).
    pub noise_theta: f64,
    /// Ornstein-Uhlenbeck "variance", in fact the scale of the increments (paper's study: 0.1,
    /// 0.2, 0.3).
    pub noise_sigma: f64,
    /// Decay of the noise scale per step (MATLAB's `VarianceDecayRate`).
    ///
    /// Default 2e-5, so that the scale falls to about 6 % of its start over a 5000-episode run
    /// (about 140 000 steps). MATLAB's default is 0; measured here (docs/learning.md),
    /// with 0 the greedy policy finds the alternating gait as fast but loses it again after about
    /// 1500 episodes, while with 2e-5 three seeds of three keep it to episode 5000.
    pub noise_decay: f64,
    /// Observation scale: the networks see `(x, y, vx, vy) * obs_scale`.
    ///
    /// Default `[1, 0, 1, 1]`: the forward position `y` is hidden. The dynamics are invariant under
    /// forward translation, so `y` says nothing about the best action, but it grows to 50 to 60 L
    /// over a good episode, far outside the range of the other inputs. Measured (docs/learning.md):
    /// with `y` in view, seed 0's greedy policy walked the alternating gait in at most 12 of 20
    /// evaluations per 200 episodes and lost it by episode 1600; with `y` hidden, three seeds of
    /// three found it at episodes 120, 240 and 130 and walked it in 41 to 50 of every 50
    /// evaluations after episode 1000.
    /// `[1, 1, 1, 1]` is the raw state. The Gymnasium environment `benthic/SkateWalk-v0` takes the
    /// same setting with the same default ([`crate::env::DEFAULT_OBS_SCALE`]).
    pub obs_scale: [f64; 4],
    /// TD3: critic updates per actor and target update (SB3: 2).
    pub policy_delay: usize,
    /// TD3: standard deviation of the Gaussian noise added to the target policy's action
    /// (target policy smoothing; SB3: 0.2).
    pub target_policy_noise: f64,
    /// TD3: the target noise is clipped to `+-target_noise_clip` (SB3: 0.5).
    pub target_noise_clip: f64,
    /// SAC: the entropy coefficient `alpha`: a number, or `"auto"` (learned from 1, SB3's
    /// default) or `"auto_<start>"`.
    pub ent_coef: AutoOr,
    /// SAC: the entropy the learned coefficient aims at; `"auto"` is `-act_dim` (SB3's default).
    pub target_entropy: AutoOr,
}

impl Default for AgentConfig {
    fn default() -> Self {
        AgentConfig {
            algorithm: Algorithm::Ddpg,
            hidden: vec![400, 300],
            actor_lr: 5e-4,
            critic_lr: 5e-4,
            beta1: 0.9,
            beta2: 0.999,
            adam_eps: 1e-8,
            weight_decay: 1e-4,
            discount: 0.99,
            batch_size: 64,
            buffer_size: 10_000,
            tau: 1e-3,
            noise_theta: 0.15,
            noise_sigma: 0.2,
            noise_decay: 2e-5,
            obs_scale: crate::env::DEFAULT_OBS_SCALE,
            policy_delay: 2,
            target_policy_noise: 0.2,
            target_noise_clip: 0.5,
            ent_coef: AutoOr::AUTO,
            target_entropy: AutoOr::AUTO,
        }
    }
}

impl AgentConfig {
    /// The most memory an agent may take (bytes).
    pub const MEMORY_BUDGET: u64 = 2_000_000_000;

    /// The memory an agent of these settings takes (bytes, an upper estimate): actor and critic
    /// with their targets, gradients and Adam moments (6 copies of the f32 parameters), the
    /// activations of a minibatch, and the replay buffer.
    pub fn memory_bytes(&self, obs_dim: usize, act_dim: usize) -> u64 {
        let params = |sizes: &[usize]| -> u64 {
            sizes
                .windows(2)
                .map(|w| (w[0] as u64 + 1) * w[1] as u64)
                .sum()
        };
        let mut actor = vec![obs_dim];
        actor.extend(&self.hidden);
        actor.push(act_dim);
        let mut critic = vec![obs_dim + act_dim];
        critic.extend(&self.hidden);
        critic.push(1);
        if self.algorithm == Algorithm::Sac {
            // Mean and log standard deviation of each action.
            *actor.last_mut().unwrap() = 2 * act_dim;
        }
        let critics = if self.algorithm.twin() { 2 } else { 1 };
        let weights = params(&actor) + critics * params(&critic);
        let widest = self.hidden.iter().copied().max().unwrap_or(1) as u64;
        let activations = 4 * self.batch_size as u64 * widest * self.hidden.len() as u64;
        let transition = (2 * obs_dim + act_dim + 2) as u64;
        4 * (6 * weights + activations + self.buffer_size as u64 * transition)
    }

    /// Checks every setting.
    pub fn validate(&self) -> Result<(), RlError> {
        let bad = |name: &str, v: f64, want: &str| {
            Err(RlError::Config(format!(
                "invalid {name} = {}: expected {want}",
                benthic_model::show(v)
            )))
        };
        let pos = |v: f64| v.is_finite() && v > 0.0;
        // At most 998 hidden layers: a network has at most 1000 widths with its input and output
        // (`Shape::check`), and a longer list is refused before the networks are built.
        if self.hidden.is_empty()
            || self.hidden.len() > 998
            || self.hidden.iter().any(|&h| h == 0 || h > 100_000)
        {
            let shown = if self.hidden.len() <= 12 {
                format!("{:?}", self.hidden)
            } else {
                format!("{:?}... ({} layers)", &self.hidden[..12], self.hidden.len())
            };
            return Err(RlError::Config(format!(
                "invalid hidden = {shown}: expected 1 to 998 widths in 1..=100000"
            )));
        }
        for (n, v) in [("actor_lr", self.actor_lr), ("critic_lr", self.critic_lr)] {
            // Adam's step is about the learning rate: past 1 every update throws the weights
            // across the whole range of the tanh/ReLU units and training ends in NaN.
            if !(pos(v) && v <= 1.0) {
                return bad(n, v, "a learning rate in (0, 1]");
            }
        }
        // Adam divides by `sqrt(v) + eps`: past 1 the step no longer follows the gradient's scale.
        if !(pos(self.adam_eps) && self.adam_eps <= 1.0) {
            return bad("adam_eps", self.adam_eps, "a number in (0, 1]");
        }
        for (n, v) in [
            ("beta1", self.beta1),
            ("beta2", self.beta2),
            ("discount", self.discount),
            ("noise_decay", self.noise_decay),
        ] {
            if !(v.is_finite() && (0.0..1.0).contains(&v)) {
                return bad(n, v, "a number in [0, 1)");
            }
        }
        if !(self.tau.is_finite() && self.tau > 0.0 && self.tau <= 1.0) {
            return bad("tau", self.tau, "a number in (0, 1]");
        }
        if !(self.noise_theta.is_finite() && (0.0..=1.0).contains(&self.noise_theta)) {
            return bad("noise_theta", self.noise_theta, "a number in [0, 1]");
        }
        // The exploration noise is added to actions in [-1, 1] (the paper's study: 0.1 to 0.3): a
        // scale past 10 only saturates them, and an absurd one (1e308) overflowed to a NaN action.
        if !(self.noise_sigma.is_finite() && (0.0..=10.0).contains(&self.noise_sigma)) {
            return bad("noise_sigma", self.noise_sigma, "a number in [0, 10]");
        }
        // The L2 factor (MATLAB's default 1e-4) scales the weights in every gradient: past 1 it
        // outweighs the loss, and an absurd one (1e300) overflowed the weights to NaN mid-run.
        if !(self.weight_decay.is_finite() && (0.0..=1.0).contains(&self.weight_decay)) {
            return bad("weight_decay", self.weight_decay, "a number in [0, 1]");
        }
        if self.batch_size == 0 || self.batch_size > 100_000 {
            return bad("batch_size", self.batch_size as f64, "1 to 100000");
        }
        if self.buffer_size < self.batch_size || self.buffer_size > 10_000_000 {
            return bad(
                "buffer_size",
                self.buffer_size as f64,
                "at least batch_size and at most 1e7 (about 600 MB)",
            );
        }
        let bytes = self.memory_bytes(4, 4);
        if bytes > Self::MEMORY_BUDGET {
            return Err(RlError::Config(format!(
                "invalid hidden = {:?} with batch_size = {} and buffer_size = {}: the agent would need about {:.1} GB, at most {:.0} GB",
                self.hidden,
                self.batch_size,
                self.buffer_size,
                bytes as f64 / 1e9,
                Self::MEMORY_BUDGET as f64 / 1e9
            )));
        }
        crate::env::check_obs_scale(&self.obs_scale)?;
        if self.policy_delay == 0 || self.policy_delay > 1000 {
            return bad("policy_delay", self.policy_delay as f64, "1 to 1000");
        }
        for (n, v) in [
            ("target_policy_noise", self.target_policy_noise),
            ("target_noise_clip", self.target_noise_clip),
        ] {
            if !(v.is_finite() && (0.0..=10.0).contains(&v)) {
                return bad(n, v, "a number in [0, 10]");
            }
        }
        match self.ent_coef {
            AutoOr::Value(v) | AutoOr::Auto(AutoName { start: Some(v) })
                if !(v.is_finite() && v > 0.0 && v <= 1e6) =>
            {
                return Err(RlError::Config(format!(
                    "invalid ent_coef = {}: expected a number in (0, 1e6], \"auto\" or \"auto_<number in (0, 1e6]>\"",
                    benthic_model::show(v)
                )));
            }
            _ => {}
        }
        match self.target_entropy {
            AutoOr::Value(v) if !(v.is_finite() && v.abs() <= 1e3) => {
                return bad("target_entropy", v, "a number in [-1000, 1000] or \"auto\"");
            }
            AutoOr::Auto(AutoName { start: Some(v) }) => {
                return Err(RlError::Config(format!(
                    "invalid target_entropy = \"auto_{}\": expected a number in [-1000, 1000] or \"auto\"",
                    benthic_model::show(v)
                )));
            }
            _ => {}
        }
        Ok(())
    }
}

/// The experience buffer: a ring of `(s, a, r, s', terminated)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Replay {
    capacity: usize,
    obs_dim: usize,
    act_dim: usize,
    len: usize,
    head: usize,
    obs: Vec<f32>,
    act: Vec<f32>,
    reward: Vec<f32>,
    next: Vec<f32>,
    done: Vec<f32>,
}

impl Replay {
    /// An empty buffer.
    pub fn new(capacity: usize, obs_dim: usize, act_dim: usize) -> Self {
        Replay {
            capacity,
            obs_dim,
            act_dim,
            len: 0,
            head: 0,
            obs: vec![0.0; capacity * obs_dim],
            act: vec![0.0; capacity * act_dim],
            reward: vec![0.0; capacity],
            next: vec![0.0; capacity * obs_dim],
            done: vec![0.0; capacity],
        }
    }
    /// Transitions stored.
    pub fn len(&self) -> usize {
        self.len
    }
    /// Whether empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    /// Stores a transition, overwriting the oldest when full.
    pub fn push(&mut self, s: &[f32], a: &[f32], r: f32, s2: &[f32], terminated: bool) {
        let i = self.head;
        let (od, ad) = (self.obs_dim, self.act_dim);
        self.obs[i * od..(i + 1) * od].copy_from_slice(s);
        self.act[i * ad..(i + 1) * ad].copy_from_slice(a);
        self.reward[i] = r;
        self.next[i * od..(i + 1) * od].copy_from_slice(s2);
        self.done[i] = if terminated { 1.0 } else { 0.0 };
        self.head = (self.head + 1) % self.capacity;
        self.len = (self.len + 1).min(self.capacity);
    }
}

/// Ornstein-Uhlenbeck exploration noise, MATLAB's discretisation with sample time 1:
/// `x <- x + theta (mu - x) + sigma N(0, 1)`, `mu = 0`, reset to 0 at each episode.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct OuNoise {
    /// State.
    pub x: Vec<f64>,
    /// Mean attraction.
    pub theta: f64,
    /// Scale.
    pub sigma: f64,
    /// Decay of `sigma` per sample.
    pub decay: f64,
}

impl OuNoise {
    /// Advances and returns the noise.
    pub fn sample(&mut self, rng: &mut ChaCha8Rng) -> &[f64] {
        for x in &mut self.x {
            let n: f64 = rng.sample(StandardNormal);
            *x += self.theta * (0.0 - *x) + self.sigma * n;
        }
        self.sigma *= 1.0 - self.decay;
        &self.x
    }
    /// Back to 0 (start of an episode).
    pub fn reset(&mut self) {
        self.x.iter_mut().for_each(|x| *x = 0.0);
    }
}

/// The second critic of TD3 and SAC, with its target and optimiser.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TwinCritic {
    /// `Q2(s, a)`.
    pub critic: Mlp<f32>,
    /// Its target.
    pub target: Mlp<f32>,
    /// Its optimiser.
    pub opt: Adam<f32>,
}

/// SAC's entropy coefficient `alpha = exp(log_alpha)`, and its optimiser when it is learned.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct EntropyCoefficient {
    /// `ln alpha`.
    pub log_alpha: f64,
    /// The entropy the learned coefficient aims at.
    pub target_entropy: f64,
    /// Adam on `ln alpha` (`None`: the coefficient is fixed).
    pub opt: Option<Adam<f64>>,
}

/// The learner's state that must survive a checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AgentState {
    /// Policy: `mu(s)` (DDPG, TD3), or the mean and log standard deviation of the Gaussian
    /// before the tanh (SAC).
    pub actor: Mlp<f32>,
    /// `Q(s, a)` (TD3 and SAC: `Q1`).
    pub critic: Mlp<f32>,
    /// Target policy (SAC has none; this stays a copy of the initial actor).
    pub actor_target: Mlp<f32>,
    /// Target critic.
    pub critic_target: Mlp<f32>,
    /// Actor optimiser.
    pub actor_opt: Adam<f32>,
    /// Critic optimiser.
    pub critic_opt: Adam<f32>,
    /// Experience.
    pub replay: Replay,
    /// Exploration (DDPG and TD3).
    pub noise: OuNoise,
    /// Gradient updates done.
    pub updates: u64,
    /// TD3 and SAC: the second critic.
    pub twin: Option<TwinCritic>,
    /// SAC: the entropy coefficient.
    pub entropy: Option<EntropyCoefficient>,
}

/// Buffers for one update (allocated once).
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    pub(crate) s: Vec<f32>,
    pub(crate) a: Vec<f32>,
    pub(crate) r: Vec<f32>,
    pub(crate) s2: Vec<f32>,
    pub(crate) done: Vec<f32>,
    pub(crate) sa: Vec<f32>,
    pub(crate) y: Vec<f32>,
    pub(crate) dq: Vec<f32>,
    pub(crate) da: Vec<f32>,
    pub(crate) actor_grad: Vec<f32>,
    pub(crate) critic_grad: Vec<f32>,
    pub(crate) actor_ws: Workspace<f32>,
    pub(crate) critic_ws: Workspace<f32>,
    pub(crate) actor_one: Workspace<f32>,
    pub(crate) obs_one: Vec<f32>,
    /// TD3 and SAC: the second critic's gradient and buffers, a second actor pass, per-sample
    /// values.
    pub(crate) critic2_grad: Vec<f32>,
    pub(crate) critic2_ws: Workspace<f32>,
    pub(crate) actor2_ws: Workspace<f32>,
    pub(crate) q1: Vec<f32>,
    pub(crate) dq2: Vec<f32>,
    pub(crate) eps: Vec<f32>,
    pub(crate) eps2: Vec<f32>,
    pub(crate) a_pi: Vec<f32>,
    pub(crate) logp: Vec<f32>,
    pub(crate) d_actor: Vec<f32>,
}

/// The agent: DDPG, TD3 or SAC ([`AgentConfig::algorithm`]).
#[derive(Debug, Clone)]
pub struct Agent {
    /// Settings.
    pub config: AgentConfig,
    /// Learned state.
    pub state: AgentState,
    pub(crate) scratch: Scratch,
}

/// Observation and action sizes of the benthic environment.
pub const OBS_DIM: usize = 4;
/// Action size.
pub const ACT_DIM: usize = 4;

impl Agent {
    /// A fresh agent for observations of `obs_dim` and actions of `act_dim`.
    ///
    /// The random draws are: the actor, the critic, then (TD3, SAC) the second critic, so a
    /// DDPG agent is the same as before TD3 and SAC existed.
    pub fn new(
        config: AgentConfig,
        obs_dim: usize,
        act_dim: usize,
        rng: &mut ChaCha8Rng,
    ) -> Result<Self, RlError> {
        config.validate()?;
        let sac = config.algorithm == Algorithm::Sac;
        let mut a_sizes = vec![obs_dim];
        a_sizes.extend(&config.hidden);
        a_sizes.push(if sac { 2 * act_dim } else { act_dim });
        let mut c_sizes = vec![obs_dim + act_dim];
        c_sizes.extend(&config.hidden);
        c_sizes.push(1);
        let actor = Mlp::new(
            Shape {
                sizes: a_sizes,
                output: if sac { Output::Identity } else { Output::Tanh },
            },
            rng,
        );
        let c_shape = Shape {
            sizes: c_sizes,
            output: Output::Identity,
        };
        let critic = Mlp::new(c_shape.clone(), rng);
        let opt = |n: usize, lr: f64| {
            Adam::new(
                n,
                lr,
                config.beta1,
                config.beta2,
                config.adam_eps,
                config.weight_decay,
            )
        };
        let twin = config.algorithm.twin().then(|| {
            let critic = Mlp::new(c_shape, rng);
            TwinCritic {
                opt: opt(critic.params.len(), config.critic_lr),
                target: critic.clone(),
                critic,
            }
        });
        let entropy = sac.then(|| {
            let target_entropy = match config.target_entropy {
                AutoOr::Value(v) => v,
                AutoOr::Auto(_) => -(act_dim as f64),
            };
            let (log_alpha, opt) = match config.ent_coef {
                AutoOr::Value(v) => (v.ln(), None),
                // SB3: Adam on log alpha at the (actor's) learning rate, PyTorch's defaults.
                AutoOr::Auto(AutoName { start }) => (
                    start.unwrap_or(1.0).ln(),
                    Some(Adam::new(1, config.actor_lr, 0.9, 0.999, 1e-8, 0.0)),
                ),
            };
            EntropyCoefficient {
                log_alpha,
                target_entropy,
                opt,
            }
        });
        let state = AgentState {
            actor_opt: opt(actor.params.len(), config.actor_lr),
            critic_opt: opt(critic.params.len(), config.critic_lr),
            actor_target: actor.clone(),
            critic_target: critic.clone(),
            actor,
            critic,
            replay: Replay::new(config.buffer_size, obs_dim, act_dim),
            noise: OuNoise {
                x: vec![0.0; act_dim],
                theta: config.noise_theta,
                sigma: config.noise_sigma,
                decay: config.noise_decay,
            },
            updates: 0,
            twin,
            entropy,
        };
        Ok(Self::from_state(config, state))
    }

    /// An agent around a saved state.
    pub fn from_state(config: AgentConfig, state: AgentState) -> Self {
        let b = config.batch_size;
        let od = state.actor.shape.inputs();
        let ad = state.critic.shape.inputs() - od;
        let twin = state.twin.is_some();
        let twin_n = if twin { b } else { 0 };
        let critic2_ws = match &state.twin {
            Some(t) => Workspace::new(&t.critic.shape, b),
            None => Workspace::new(&state.critic.shape, 0),
        };
        let scratch = Scratch {
            s: vec![0.0; b * od],
            a: vec![0.0; b * ad],
            r: vec![0.0; b],
            s2: vec![0.0; b * od],
            done: vec![0.0; b],
            sa: vec![0.0; b * (od + ad)],
            y: vec![0.0; b],
            dq: vec![0.0; b],
            da: vec![0.0; b * ad],
            actor_grad: vec![0.0; state.actor.params.len()],
            critic_grad: vec![0.0; state.critic.params.len()],
            actor_ws: Workspace::new(&state.actor.shape, b),
            critic_ws: Workspace::new(&state.critic.shape, b),
            actor_one: Workspace::new(&state.actor.shape, 1),
            obs_one: vec![0.0; od],
            critic2_grad: vec![0.0; state.twin.as_ref().map_or(0, |t| t.critic.params.len())],
            critic2_ws,
            actor2_ws: Workspace::new(&state.actor.shape, twin_n),
            q1: vec![0.0; twin_n],
            dq2: vec![0.0; twin_n],
            eps: vec![0.0; twin_n * ad],
            eps2: vec![0.0; twin_n * ad],
            a_pi: vec![0.0; twin_n * ad],
            logp: vec![0.0; twin_n],
            d_actor: vec![0.0; twin_n * state.actor.shape.outputs()],
        };
        Agent {
            config,
            state,
            scratch,
        }
    }

    /// Scales an observation for the networks.
    pub fn scaled(&self, obs: &[f64; 4], out: &mut [f32]) {
        for ((o, &x), &s) in out.iter_mut().zip(obs).zip(&self.config.obs_scale) {
            *o = (x * s) as f32;
        }
    }

    /// The policy's action (no noise), in `[-1, 1]^act_dim`: `mu(s)`, or for SAC `tanh` of the
    /// Gaussian's mean (SB3's `deterministic=True`).
    pub fn act(&mut self, obs: &[f64; 4], out: &mut [f64]) {
        let mut o = std::mem::take(&mut self.scratch.obs_one);
        self.scaled(obs, &mut o);
        let y = self.state.actor.forward(&o, 1, &mut self.scratch.actor_one);
        let squash = self.config.algorithm == Algorithm::Sac;
        for (a, &y) in out.iter_mut().zip(y) {
            *a = if squash { y.tanh() as f64 } else { y as f64 };
        }
        self.scratch.obs_one = o;
    }

    /// The exploring action: DDPG and TD3, the policy plus OU noise, clipped to `[-1, 1]`; SAC, a
    /// sample of the tanh-Gaussian policy.
    pub fn explore(&mut self, obs: &[f64; 4], rng: &mut ChaCha8Rng, out: &mut [f64]) {
        if self.config.algorithm == Algorithm::Sac {
            let mut o = std::mem::take(&mut self.scratch.obs_one);
            self.scaled(obs, &mut o);
            let y = self.state.actor.forward(&o, 1, &mut self.scratch.actor_one);
            let ad = out.len();
            let mut eps = [0f32; 8];
            for e in &mut eps[..ad] {
                *e = rng.sample::<f64, _>(StandardNormal) as f32;
            }
            let mut a = [0f32; 8];
            crate::sac::squashed_sample(&y[..ad], &y[ad..2 * ad], &eps[..ad], &mut a[..ad]);
            for (o, &a) in out.iter_mut().zip(&a) {
                *o = a as f64;
            }
            self.scratch.obs_one = o;
            return;
        }
        self.act(obs, out);
        let n = self.state.noise.sample(rng);
        for (a, &n) in out.iter_mut().zip(n) {
            *a = (*a + n).clamp(-1.0, 1.0);
        }
    }

    /// Stores a transition (observations unscaled).
    pub fn remember(&mut self, s: &[f64; 4], a: &[f64], r: f64, s2: &[f64; 4], terminated: bool) {
        let mut so = [0f32; 4];
        let mut s2o = [0f32; 4];
        self.scaled(s, &mut so);
        self.scaled(s2, &mut s2o);
        let mut ao = [0f32; 8];
        for (o, &x) in ao.iter_mut().zip(a) {
            *o = x as f32;
        }
        self.state
            .replay
            .push(&so, &ao[..a.len()], r as f32, &s2o, terminated);
    }

    /// One gradient update of the algorithm ([`Agent::update_ddpg`], [`crate::td3`],
    /// [`crate::sac`]); does nothing until the buffer holds a minibatch. Returns the critic loss
    /// (the mean squared TD error; with two critics, the mean of their two) when it updated.
    pub fn update(&mut self, rng: &mut ChaCha8Rng) -> Option<f64> {
        if self.state.replay.len() < self.config.batch_size {
            return None;
        }
        match self.config.algorithm {
            Algorithm::Ddpg => self.update_ddpg(rng),
            Algorithm::Td3 => Some(self.update_td3(rng)),
            Algorithm::Sac => Some(self.update_sac(rng)),
        }
    }

    /// Draws a minibatch (uniform, with replacement) into the scratch buffers.
    pub(crate) fn sample_minibatch(&mut self, rng: &mut ChaCha8Rng) {
        let b = self.config.batch_size;
        let rp = &self.state.replay;
        let sc = &mut self.scratch;
        let (od, ad) = (rp.obs_dim, rp.act_dim);
        for k in 0..b {
            let i = rng.random_range(0..rp.len);
            sc.s[k * od..(k + 1) * od].copy_from_slice(&rp.obs[i * od..(i + 1) * od]);
            sc.a[k * ad..(k + 1) * ad].copy_from_slice(&rp.act[i * ad..(i + 1) * ad]);
            sc.s2[k * od..(k + 1) * od].copy_from_slice(&rp.next[i * od..(i + 1) * od]);
            sc.r[k] = rp.reward[i];
            sc.done[k] = rp.done[i];
        }
    }

    /// One DDPG update of critic and actor and the soft target updates (module documentation);
    /// does nothing until the buffer holds a minibatch. Returns the critic loss when it updated.
    pub fn update_ddpg(&mut self, rng: &mut ChaCha8Rng) -> Option<f64> {
        let b = self.config.batch_size;
        if self.state.replay.len() < b {
            return None;
        }
        self.sample_minibatch(rng);
        let st = &mut self.state;
        let sc = &mut self.scratch;
        let od = st.actor.shape.inputs();
        let ad = st.actor.shape.outputs();
        let cd = od + ad;
        // Targets y = r + gamma (1 - done) Q'(s', mu'(s')).
        let a2 = st.actor_target.forward(&sc.s2, b, &mut sc.actor_ws);
        for k in 0..b {
            sc.sa[k * cd..k * cd + od].copy_from_slice(&sc.s2[k * od..(k + 1) * od]);
            sc.sa[k * cd + od..(k + 1) * cd].copy_from_slice(&a2[k * ad..(k + 1) * ad]);
        }
        let q2 = st.critic_target.forward(&sc.sa, b, &mut sc.critic_ws);
        let g = self.config.discount as f32;
        for k in 0..b {
            sc.y[k] = sc.r[k] + g * (1.0 - sc.done[k]) * q2[k];
        }
        // Critic: loss = mean (Q - y)^2.
        for k in 0..b {
            sc.sa[k * cd..k * cd + od].copy_from_slice(&sc.s[k * od..(k + 1) * od]);
            sc.sa[k * cd + od..(k + 1) * cd].copy_from_slice(&sc.a[k * ad..(k + 1) * ad]);
        }
        let q = st.critic.forward(&sc.sa, b, &mut sc.critic_ws);
        let loss = td_errors(q, &sc.y, &mut sc.dq, b, 2.0, 0.0);
        let tau = self.config.tau as f32;
        st.critic.backward_step(
            &sc.sa,
            b,
            &mut sc.critic_ws,
            &sc.dq,
            &mut sc.critic_grad,
            &mut st.critic_opt,
            Some((&mut st.critic_target, tau)),
        );
        // Actor: maximise mean Q(s, mu(s)) through the updated critic.
        actor_step_through_critic(st, sc, b, tau);
        st.updates += 1;
        Some(loss / b as f64)
    }
}

/// `loss` plus the squared TD errors `(q - y)^2` of a minibatch of `b` (in f64, added in order),
/// with their gradient `factor (q - y) / b` written to `dq`: `factor` 2 for the loss
/// `mean (Q - y)^2`, 1 for SB3's SAC, which halves it.
pub(crate) fn td_errors(
    q: &[f32],
    y: &[f32],
    dq: &mut [f32],
    b: usize,
    factor: f32,
    mut loss: f64,
) -> f64 {
    for k in 0..b {
        let e = q[k] - y[k];
        loss += (e as f64) * (e as f64);
        dq[k] = factor * e / b as f32;
    }
    loss
}

/// One critic of TD3 or SAC with its optimiser, and its target network when this update moves
/// the targets (by `tau`).
pub(crate) struct CriticStep<'a> {
    pub(crate) net: &'a mut Mlp<f32>,
    pub(crate) opt: &'a mut Adam<f32>,
    pub(crate) target: Option<(&'a mut Mlp<f32>, f32)>,
}

/// The two critics' TD steps of TD3 and SAC on the minibatch `(s, a)` against the targets in
/// `sc.y`: each critic's gradient (into `sc.critic_grad` and `sc.critic2_grad`; `ad` the action
/// size, `factor` as in [`td_errors`]) and its Adam step, with its target's soft update when
/// given. Returns the sum of both critics' squared TD errors.
pub(crate) fn twin_critic_steps(
    first: CriticStep,
    second: CriticStep,
    sc: &mut Scratch,
    b: usize,
    ad: usize,
    factor: f32,
) -> f64 {
    let cd = first.net.shape.inputs();
    let od = cd - ad;
    for k in 0..b {
        sc.sa[k * cd..k * cd + od].copy_from_slice(&sc.s[k * od..(k + 1) * od]);
        sc.sa[k * cd + od..(k + 1) * cd].copy_from_slice(&sc.a[k * ad..(k + 1) * ad]);
    }
    let q = first.net.forward(&sc.sa, b, &mut sc.critic_ws);
    let loss = td_errors(q, &sc.y, &mut sc.dq, b, factor, 0.0);
    let q = second.net.forward(&sc.sa, b, &mut sc.critic2_ws);
    let loss = td_errors(q, &sc.y, &mut sc.dq2, b, factor, loss);
    let (ws, dq, grad) = (&mut sc.critic_ws, &sc.dq, &mut sc.critic_grad);
    first
        .net
        .backward_step(&sc.sa, b, ws, dq, grad, first.opt, first.target);
    let (ws, dq, grad) = (&mut sc.critic2_ws, &sc.dq2, &mut sc.critic2_grad);
    second
        .net
        .backward_step(&sc.sa, b, ws, dq, grad, second.opt, second.target);
    loss
}

/// The deterministic actor's step of DDPG and TD3: the gradient of `-mean Q1(s, mu(s))` through
/// the (first) critic just updated, one Adam step, and the actor target's soft update by `tau`.
/// `sc.s` holds the minibatch's states and `sc.sa` its `(s, a)` rows, whose action part is
/// overwritten with `mu(s)`.
pub(crate) fn actor_step_through_critic(st: &mut AgentState, sc: &mut Scratch, b: usize, tau: f32) {
    let od = st.actor.shape.inputs();
    let ad = st.actor.shape.outputs();
    let cd = od + ad;
    let mu = st.actor.forward(&sc.s, b, &mut sc.actor_ws);
    for k in 0..b {
        sc.sa[k * cd + od..(k + 1) * cd].copy_from_slice(&mu[k * ad..(k + 1) * ad]);
    }
    st.critic.forward(&sc.sa, b, &mut sc.critic_ws);
    sc.dq.iter_mut().for_each(|d| *d = -1.0 / b as f32);
    st.critic
        .backward(&sc.sa, b, &mut sc.critic_ws, &sc.dq, None, true);
    for k in 0..b {
        sc.da[k * ad..(k + 1) * ad]
            .copy_from_slice(&sc.critic_ws.d_input[k * cd + od..(k + 1) * cd]);
    }
    st.actor.backward_step(
        &sc.s,
        b,
        &mut sc.actor_ws,
        &sc.da,
        &mut sc.actor_grad,
        &mut st.actor_opt,
        Some((&mut st.actor_target, tau)),
    );
}

#[cfg(test)]
mod tests {
    use super::AgentConfig;

    /// Absurd agent settings are refused by name before training (they once passed and training
    /// failed mid-run with a NaN action).
    #[test]
    fn absurd_agent_settings_are_refused_by_name() {
        type Case = (&'static str, fn(&mut AgentConfig));
        let cases: [Case; 5] = [
            ("weight_decay = 1e300", |c| c.weight_decay = 1e300),
            ("noise_sigma = 1.7e308", |c| c.noise_sigma = 1.7e308),
            ("adam_eps = 1e300", |c| c.adam_eps = 1e300),
            ("actor_lr = 1e30", |c| c.actor_lr = 1e30),
            ("tau = 2", |c| c.tau = 2.0),
        ];
        for (want, set) in cases {
            let mut c = AgentConfig::default();
            set(&mut c);
            let e = c.validate().unwrap_err().to_string();
            assert!(e.contains(&format!("invalid {want}")), "{want}: {e}");
        }
        AgentConfig::default().validate().unwrap();
    }
}
