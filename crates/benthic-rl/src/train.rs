//! The training loop: episodes of the environment, one DDPG update per step, the learning curve,
//! the gait of every episode and the first episode of each kind, checkpoints and resume.
//!
//! Determinism: one `ChaCha8Rng` seeded from the run's seed drives initialisation, minibatches and
//! noise; the networks run on one thread (`faer` with `Par::Seq`), so the same seed gives the same
//! learning curve bit for bit on any machine thread count. A checkpoint holds the whole state
//! (networks, targets, Adam moments, buffer, noise, RNG, curve) at an episode boundary, so a resumed
//! run continues exactly as if it had never stopped.

use crate::ddpg::{Agent, AgentConfig, ACT_DIM, OBS_DIM};
use crate::env::{Env, EnvConfig, StepResult};
use crate::gait::{classify, GaitKind, GaitRules, StepSummary};
use crate::mlp::Mlp;
use crate::RlError;
use benthic_model::engine::StepCommand;
use bincode::Options;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

/// The largest checkpoint read back: an agent takes at most
/// [`AgentConfig::MEMORY_BUDGET`](crate::ddpg::AgentConfig::MEMORY_BUDGET), and its curves and kept
/// episodes far less; a longer file (or a device) is not a checkpoint.
pub const MAX_CHECKPOINT_BYTES: u64 = 4 << 30;

/// A whole run's settings (the TOML file of `benthic train --config`).
///
/// ```
/// let cfg: benthic_rl::train::TrainConfig = toml::from_str(r#"
///     episodes = 50
///     [env]
///     target_speed = 1.2
///     [agent]
///     noise_sigma = 0.3
/// "#).unwrap();
/// assert_eq!(cfg.agent.batch_size, 64);
/// assert_eq!(cfg.env.max_steps, 30);
/// ```
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrainConfig {
    /// Seed of the run.
    #[serde(with = "benthic_io::seed")]
    pub seed: u64,
    /// Episodes (paper: 5000).
    pub episodes: usize,
    /// Episodes between checkpoints (0: none).
    pub checkpoint_every: usize,
    /// Running-average window of the learning curve (episodes).
    pub average_window: usize,
    /// Episodes between greedy (noise-free) evaluations of the policy (0: none). An evaluation
    /// neither learns nor draws random numbers, so it does not change the run.
    pub eval_every: usize,
    /// Environment.
    pub env: EnvConfig,
    /// Agent.
    pub agent: AgentConfig,
    /// Gait classification.
    pub gait: GaitRules,
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            seed: 0,
            episodes: 5000,
            checkpoint_every: 250,
            average_window: 50,
            eval_every: 10,
            env: EnvConfig::default(),
            agent: AgentConfig::default(),
            gait: GaitRules::default(),
        }
    }
}

impl TrainConfig {
    /// Checks every setting.
    pub fn validate(&self) -> Result<(), RlError> {
        self.env.validate()?;
        self.agent.validate()?;
        if self.episodes == 0 || self.episodes > 10_000_000 {
            return Err(RlError::Config(format!(
                "invalid episodes = {}: expected 1 to 10000000",
                self.episodes
            )));
        }
        if self.average_window == 0 {
            return Err(RlError::Config(
                "invalid average_window = 0: expected at least 1".into(),
            ));
        }
        // Each rule named with its value (the whole struct's debug print named none).
        let g = &self.gait;
        let bad = |name: &str, v: String, expected: &str| {
            Err(RlError::Config(format!(
                "invalid gait {name} = {v}: expected {expected}"
            )))
        };
        let show = benthic_model::show;
        if !g.min_distance.is_finite() {
            return bad(
                "min_distance",
                show(g.min_distance),
                "a finite distance (L)",
            );
        }
        if !(g.one_leg_fraction > 0.5 && g.one_leg_fraction <= 1.0) {
            return bad(
                "one_leg_fraction",
                show(g.one_leg_fraction),
                "a fraction in (0.5, 1]",
            );
        }
        if !(g.periodic_tolerance.is_finite() && g.periodic_tolerance >= 0.0) {
            return bad(
                "periodic_tolerance",
                show(g.periodic_tolerance),
                "a finite number >= 0",
            );
        }
        if g.tail < 2 {
            return bad("tail", g.tail.to_string(), "at least 2 stances");
        }
        Ok(())
    }
}

/// One row of the learning curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EpisodeRecord {
    /// Episode number (from 1).
    pub episode: usize,
    /// Cumulative reward.
    pub reward: f64,
    /// Running average of `reward` over the last `average_window` episodes.
    pub average: f64,
    /// Stances taken.
    pub steps: usize,
    /// Whether it ended at the lateral bound.
    pub terminated: bool,
    /// Final forward position `y` (L).
    pub distance: f64,
    /// Final lateral position `x` (L).
    pub final_x: f64,
    /// Its gait.
    pub gait: GaitKind,
    /// Mean critic loss over the episode's updates (NaN before learning starts; an empty cell
    /// in the CSV, `null` in JSON).
    #[serde(with = "benthic_io::undefined")]
    pub critic_loss: f64,
}

/// A greedy evaluation: one noise-free episode of the current policy.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct EvalRecord {
    /// Training episodes done before it.
    pub episode: usize,
    /// Cumulative reward.
    pub reward: f64,
    /// Stances taken.
    pub steps: usize,
    /// Final forward position `y` (L).
    pub distance: f64,
    /// Mean torque over the stances (m L^2 / time^2).
    pub mean_torque: f64,
    /// Its gait.
    pub gait: GaitKind,
}

/// An episode kept for the figures: its commands, so the deterministic environment replays it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct KeptEpisode {
    /// Episode number.
    pub episode: usize,
    /// Cumulative reward.
    pub reward: f64,
    /// Gait.
    pub gait: GaitKind,
    /// The commands taken.
    pub commands: Vec<StepCommand>,
}

/// The trained policy, saved for `benthic rollout`. Unknown keys are refused, so a misspelt or
/// foreign file is refused, naming the key, instead of read without it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Policy {
    /// Environment it was trained on.
    pub env: EnvConfig,
    /// Observation scale of the agent.
    pub obs_scale: [f64; 4],
    /// The actor network.
    pub actor: Mlp<f32>,
}

impl Policy {
    /// Checks a policy read from a file: its environment, a finite observation scale, and an
    /// actor that fits the environment (4 observations in; 4 actions out through `tanh`, or for a
    /// SAC policy 8 outputs, the Gaussian's means and log standard deviations), with one finite
    /// parameter per weight and bias.
    pub fn check(&self) -> Result<(), RlError> {
        use crate::mlp::Output;
        self.env.validate()?;
        crate::env::check_obs_scale(&self.obs_scale)?;
        let outputs = match self.actor.shape.output {
            Output::Tanh => ACT_DIM,
            Output::Identity => 2 * ACT_DIM,
        };
        self.actor
            .check("actor", OBS_DIM, outputs, self.actor.shape.output)
            .map_err(RlError::Config)
    }

    /// The greedy action of an observation: `mu(s)`, or for a SAC policy `tanh` of the Gaussian's
    /// mean. `ws` is a workspace of the actor's shape.
    pub fn action(&self, obs: &[f64; 4], ws: &mut crate::mlp::Workspace<f32>) -> [f64; 4] {
        let x = crate::env::scale_observation(obs, &self.obs_scale).map(|v| v as f32);
        let y = self.actor.forward(&x, 1, ws);
        let squash = self.actor.shape.output == crate::mlp::Output::Identity;
        std::array::from_fn(|i| {
            if squash {
                y[i].tanh() as f64
            } else {
                y[i] as f64
            }
        })
    }

    /// Runs one greedy (noise-free) episode ([`Policy::check`]ed first).
    pub fn rollout(&self) -> Result<Vec<StepResult>, RlError> {
        self.check()?;
        let mut ws = crate::mlp::Workspace::new(&self.actor.shape, 1);
        let mut env = Env::new(self.env.clone())?;
        let mut obs = env.reset(None);
        let mut out = Vec::new();
        loop {
            let a = self.action(&obs, &mut ws);
            let r = env.step(&a)?;
            obs = r.obs;
            out.push(r);
            if r.terminated || r.truncated {
                break;
            }
        }
        Ok(out)
    }
}

/// Replays commands in a fresh environment (stops early if the episode ends).
pub fn replay(env_cfg: &EnvConfig, commands: &[StepCommand]) -> Result<Vec<StepResult>, RlError> {
    let mut env = Env::new(env_cfg.clone())?;
    env.reset(None);
    let mut out = Vec::with_capacity(commands.len());
    for c in commands {
        let r = env.step_command(c)?;
        out.push(r);
        if r.terminated || r.truncated {
            break;
        }
    }
    Ok(out)
}

/// The state of a run that a checkpoint saves.
#[derive(Debug, Clone, Serialize, Deserialize)]
struct Saved {
    config: TrainConfig,
    episode: usize,
    rng: ChaCha8Rng,
    agent: crate::ddpg::AgentState,
    curve: Vec<EpisodeRecord>,
    first_seen: BTreeMap<GaitKind, usize>,
    kept: Vec<KeptEpisode>,
    best: Option<KeptEpisode>,
    env_steps: u64,
    evaluations: Vec<EvalRecord>,
    first_seen_greedy: BTreeMap<GaitKind, usize>,
    best_greedy: Option<(EvalRecord, Mlp<f32>)>,
}

/// A message on one line: what a parser quotes of a file may hold line breaks.
pub(crate) fn one_line(e: &impl std::fmt::Display) -> String {
    e.to_string().replace('\n', "\\n").replace('\r', "\\r")
}

/// The first bytes of a checkpoint file.
pub const CHECKPOINT_MAGIC: [u8; 8] = *b"BNTHCKPT";

/// The version of the checkpoint format (1: the header of [`Trainer::to_bytes`]; files written
/// before it, without a header, are refused; 2: the agent's algorithm and the second critic and
/// entropy coefficient of TD3 and SAC; version 1 files are refused with a message saying so).
pub const CHECKPOINT_VERSION: u32 = 2;

/// Bytes of the checkpoint header: magic, version (u32), payload length (u64), CRC-32 (u32),
/// little endian.
pub const CHECKPOINT_HEADER: usize = 8 + 4 + 8 + 4;

/// A checkpoint file around `payload`: the header of [`Trainer::to_bytes`], then the payload.
pub fn seal_checkpoint(payload: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(CHECKPOINT_HEADER + payload.len());
    out.extend_from_slice(&CHECKPOINT_MAGIC);
    out.extend_from_slice(&CHECKPOINT_VERSION.to_le_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&crc32fast::hash(payload).to_le_bytes());
    out.extend_from_slice(payload);
    out
}

/// The payload of a checkpoint file, after checking its header, length and checksum.
fn open_checkpoint(bytes: &[u8]) -> Result<&[u8], String> {
    let magic = bytes.len().min(8);
    if bytes[..magic] != CHECKPOINT_MAGIC[..magic] {
        return Err(
            "not a benthic-rl checkpoint (or one written before checkpoints had a version)".into(),
        );
    }
    if bytes.len() < CHECKPOINT_HEADER {
        return Err(format!(
            "truncated ({} bytes, not even a header)",
            bytes.len()
        ));
    }
    let u32_at =
        |a: usize| u32::from_le_bytes([bytes[a], bytes[a + 1], bytes[a + 2], bytes[a + 3]]);
    let version = u32_at(8);
    if version != CHECKPOINT_VERSION {
        let why = if version < CHECKPOINT_VERSION {
            " (written by an older benthic, before TD3 and SAC)"
        } else {
            " (written by a newer benthic)"
        };
        return Err(format!(
            "checkpoint format version {version}, this program reads version {CHECKPOINT_VERSION}{why}"
        ));
    }
    let length = u64::from(u32_at(12)) | (u64::from(u32_at(16)) << 32);
    let crc = u32_at(20);
    let have = (bytes.len() - CHECKPOINT_HEADER) as u64;
    if have < length {
        return Err(format!("truncated ({have} of {length} bytes of state)"));
    }
    if have > length {
        return Err(format!(
            "{} bytes of trailing garbage after the state",
            have - length
        ));
    }
    let payload = &bytes[CHECKPOINT_HEADER..];
    if crc32fast::hash(payload) != crc {
        return Err("corrupt (its checksum does not match)".into());
    }
    Ok(payload)
}

/// Checks that a decoded state fits its settings (see [`Trainer::from_bytes`]).
fn check_state(s: &Saved) -> Result<(), String> {
    use crate::ddpg::Algorithm;
    use crate::mlp::Output;
    let a = &s.agent;
    let cfg = &s.config.agent;
    let sac = cfg.algorithm == Algorithm::Sac;
    let (actor_out, actor_act) = if sac {
        (2 * ACT_DIM, Output::Identity)
    } else {
        (ACT_DIM, Output::Tanh)
    };
    let hidden = |m: &Mlp<f32>| m.shape.sizes[1..m.shape.sizes.len() - 1].to_vec();
    let fits = |what: &str, m: &Mlp<f32>, inputs, outputs, act| -> Result<(), String> {
        m.check(what, inputs, outputs, act)?;
        if hidden(m) != cfg.hidden {
            return Err(format!(
                "{what}: hidden layers do not match the settings' hidden"
            ));
        }
        Ok(())
    };
    for (what, m) in [("actor", &a.actor), ("target actor", &a.actor_target)] {
        fits(what, m, OBS_DIM, actor_out, actor_act)?;
    }
    let critic_in = OBS_DIM + ACT_DIM;
    for (what, m) in [("critic", &a.critic), ("target critic", &a.critic_target)] {
        fits(what, m, critic_in, 1, Output::Identity)?;
    }
    a.actor_opt.check("actor optimiser", a.actor.params.len())?;
    a.critic_opt
        .check("critic optimiser", a.critic.params.len())?;
    match (&a.twin, cfg.algorithm.twin()) {
        (Some(t), true) => {
            fits("second critic", &t.critic, critic_in, 1, Output::Identity)?;
            fits(
                "second target critic",
                &t.target,
                critic_in,
                1,
                Output::Identity,
            )?;
            t.opt
                .check("second critic optimiser", t.critic.params.len())?;
        }
        (None, false) => {}
        _ => {
            return Err(format!(
                "a second critic does not fit algorithm = {}",
                cfg.algorithm
            ))
        }
    }
    match (&a.entropy, sac) {
        (Some(e), true) => {
            if !(e.log_alpha.is_finite() && e.target_entropy.is_finite()) {
                return Err("entropy coefficient: not finite".into());
            }
            if let Some(o) = &e.opt {
                o.check("entropy coefficient optimiser", 1)?;
            }
        }
        (None, false) => {}
        _ => {
            return Err(format!(
                "an entropy coefficient does not fit algorithm = {}",
                cfg.algorithm
            ))
        }
    }
    if let Some((_, m)) = &s.best_greedy {
        m.check("best evaluated actor", OBS_DIM, actor_out, actor_act)?;
    }
    let n = &a.noise;
    if n.x.len() != ACT_DIM
        || !n
            .x
            .iter()
            .chain([&n.theta, &n.sigma, &n.decay])
            .all(|v| v.is_finite())
    {
        return Err(format!(
            "exploration noise: expected {ACT_DIM} finite components and finite settings"
        ));
    }
    check_replay(&a.replay, cfg.buffer_size)
}

/// Checks the experience buffer's sizes. Its fields are private to the agent; their layout is
/// read from its own encoding (sizes, then five vectors, in declaration order), which a unit test
/// pins.
fn check_replay(r: &crate::ddpg::Replay, capacity: usize) -> Result<(), String> {
    let bytes = bincode::serialize(r).map_err(|e| format!("experience buffer: {e}"))?;
    let fields = replay_layout(&bytes).ok_or("experience buffer: unreadable")?;
    let [cap, od, ad, len, head, obs, act, reward, next, done] = fields;
    let c = capacity as u64;
    let ok = cap == c
        && od == OBS_DIM as u64
        && ad == ACT_DIM as u64
        && len <= c
        && head < c
        && obs == c * od
        && act == c * ad
        && reward == c
        && next == c * od
        && done == c;
    if !ok {
        return Err(format!(
            "experience buffer of capacity {cap}, {len} stored, head {head}, observations {od}, actions {ad}: does not fit buffer_size = {capacity} and the environment's {OBS_DIM} and {ACT_DIM}"
        ));
    }
    Ok(())
}

/// The five sizes and the five vector lengths of an encoded [`crate::ddpg::Replay`].
fn replay_layout(bytes: &[u8]) -> Option<[u64; 10]> {
    let mut out = [0u64; 10];
    let mut at = 0usize;
    let next = |at: &mut usize| -> Option<u64> {
        let w = bytes.get(*at..*at + 8)?;
        *at += 8;
        Some(u64::from_le_bytes(w.try_into().ok()?))
    };
    for v in out.iter_mut().take(5) {
        *v = next(&mut at)?;
    }
    for v in out.iter_mut().skip(5) {
        *v = next(&mut at)?;
        at = at.checked_add(usize::try_from(*v).ok()?.checked_mul(4)?)?;
    }
    (at == bytes.len()).then_some(out)
}

/// A training run.
pub struct Trainer {
    /// Settings.
    pub config: TrainConfig,
    /// Episodes done.
    pub episode: usize,
    rng: ChaCha8Rng,
    /// The agent.
    pub agent: Agent,
    env: Env,
    /// Learning curve so far.
    pub curve: Vec<EpisodeRecord>,
    /// First episode of each gait kind.
    pub first_seen: BTreeMap<GaitKind, usize>,
    /// The first episode of each kind, kept for the figures.
    pub kept: Vec<KeptEpisode>,
    /// The episode with the highest reward.
    pub best: Option<KeptEpisode>,
    /// Environment steps taken.
    pub env_steps: u64,
    /// The greedy evaluations so far.
    pub evaluations: Vec<EvalRecord>,
    /// First evaluation at which the greedy policy showed each gait kind.
    pub first_seen_greedy: BTreeMap<GaitKind, usize>,
    /// The evaluation with the highest reward and the actor that earned it.
    pub best_greedy: Option<(EvalRecord, Mlp<f32>)>,
    commands: Vec<StepCommand>,
    summaries: Vec<StepSummary>,
}

impl Trainer {
    /// A fresh run.
    pub fn new(config: TrainConfig) -> Result<Self, RlError> {
        config.validate()?;
        let mut rng = ChaCha8Rng::seed_from_u64(config.seed);
        let agent = Agent::new(config.agent.clone(), OBS_DIM, ACT_DIM, &mut rng)?;
        let env = Env::new(config.env.clone())?;
        Ok(Trainer {
            episode: 0,
            rng,
            agent,
            env,
            curve: Vec::new(),
            first_seen: BTreeMap::new(),
            kept: Vec::new(),
            best: None,
            env_steps: 0,
            evaluations: Vec::new(),
            first_seen_greedy: BTreeMap::new(),
            best_greedy: None,
            commands: Vec::with_capacity(config.env.max_steps),
            summaries: Vec::with_capacity(config.env.max_steps),
            config,
        })
    }

    /// Runs one episode with exploration and learning; returns its record.
    pub fn run_episode(&mut self) -> Result<EpisodeRecord, RlError> {
        let mut obs = self.env.reset(None);
        self.agent.state.noise.reset();
        self.commands.clear();
        self.summaries.clear();
        let (mut total, mut loss_sum, mut loss_n) = (0.0, 0.0, 0usize);
        let mut action = [0.0f64; ACT_DIM];
        let last = loop {
            self.agent.explore(&obs, &mut self.rng, &mut action);
            if !action.iter().all(|a| a.is_finite()) {
                return Err(RlError::Diverged {
                    episode: self.episode + 1,
                    action: format!("{action:?}"),
                });
            }
            let r = self.env.step(&action)?;
            self.agent
                .remember(&obs, &action, r.reward, &r.obs, r.terminated);
            if let Some(l) = self.agent.update(&mut self.rng) {
                loss_sum += l;
                loss_n += 1;
            }
            self.env_steps += 1;
            total += r.reward;
            self.commands.push(r.stance.command);
            self.summaries.push(StepSummary::of(&r.stance));
            obs = r.obs;
            if r.terminated || r.truncated {
                break r;
            }
        };
        self.episode += 1;
        let gait = classify(&self.summaries, &self.config.gait);
        let w = self.config.average_window;
        let start = self.curve.len().saturating_sub(w - 1);
        let window = &self.curve[start..];
        let average =
            (window.iter().map(|e| e.reward).sum::<f64>() + total) / (window.len() + 1) as f64;
        let rec = EpisodeRecord {
            episode: self.episode,
            reward: total,
            average,
            steps: self.summaries.len(),
            terminated: last.terminated,
            distance: obs[1],
            final_x: obs[0],
            gait,
            critic_loss: if loss_n > 0 {
                loss_sum / loss_n as f64
            } else {
                f64::NAN
            },
        };
        self.curve.push(rec);
        let keep = || KeptEpisode {
            episode: rec.episode,
            reward: total,
            gait,
            commands: self.commands.clone(),
        };
        if let std::collections::btree_map::Entry::Vacant(e) = self.first_seen.entry(gait) {
            e.insert(rec.episode);
            self.kept.push(keep());
        }
        if self.best.as_ref().is_none_or(|b| total > b.reward) {
            self.best = Some(keep());
        }
        Ok(rec)
    }

    /// Runs until `config.episodes`, calling `on_episode` after each episode and writing a
    /// checkpoint to `checkpoint` every `config.checkpoint_every` episodes (and at the end).
    pub fn run(
        &mut self,
        checkpoint: Option<&Path>,
        mut on_episode: impl FnMut(&EpisodeRecord, &Trainer),
    ) -> Result<(), RlError> {
        while self.episode < self.config.episodes {
            let rec = self.run_episode()?;
            let every = self.config.eval_every;
            if every > 0 && self.episode.is_multiple_of(every) {
                self.evaluate()?;
            }
            on_episode(&rec, self);
            let stop = crate::interrupt::stop_requested();
            if let Some(p) = checkpoint {
                let every = self.config.checkpoint_every;
                if stop
                    || (every > 0 && self.episode.is_multiple_of(every))
                    || self.episode == self.config.episodes
                {
                    self.save(p)?;
                }
            }
            if stop && self.episode < self.config.episodes {
                return Err(RlError::Interrupted {
                    episode: self.episode,
                });
            }
        }
        Ok(())
    }

    /// Runs one greedy evaluation of the current policy and records it.
    pub fn evaluate(&mut self) -> Result<EvalRecord, RlError> {
        let steps = self.policy().rollout()?;
        let summaries: Vec<StepSummary> =
            steps.iter().map(|r| StepSummary::of(&r.stance)).collect();
        let last = steps.last().expect("an episode has at least one step");
        let rec = EvalRecord {
            episode: self.episode,
            reward: steps.iter().map(|r| r.reward).sum(),
            steps: steps.len(),
            distance: last.obs[1],
            mean_torque: steps.iter().map(|r| r.stance.command.torque).sum::<f64>()
                / steps.len() as f64,
            gait: classify(&summaries, &self.config.gait),
        };
        self.evaluations.push(rec);
        self.first_seen_greedy
            .entry(rec.gait)
            .or_insert(rec.episode);
        if self
            .best_greedy
            .as_ref()
            .is_none_or(|(b, _)| rec.reward > b.reward)
        {
            self.best_greedy = Some((rec, self.agent.state.actor.clone()));
        }
        Ok(rec)
    }

    /// The trained policy (the actor as it is now).
    pub fn policy(&self) -> Policy {
        Policy {
            env: self.config.env.clone(),
            obs_scale: self.config.agent.obs_scale,
            actor: self.agent.state.actor.clone(),
        }
    }

    /// The policy of the best greedy evaluation (the current one if there was none). DDPG's
    /// policy can get worse late in a run; keeping the best evaluated actor is the usual remedy.
    pub fn best_policy(&self) -> Policy {
        match &self.best_greedy {
            Some((_, actor)) => Policy {
                env: self.config.env.clone(),
                obs_scale: self.config.agent.obs_scale,
                actor: actor.clone(),
            },
            None => self.policy(),
        }
    }

    /// The whole state as bytes: a [`CHECKPOINT_MAGIC`] header with the format version
    /// ([`CHECKPOINT_VERSION`]), the payload's length and its CRC-32, then the payload (bincode).
    pub fn to_bytes(&self) -> Result<Vec<u8>, RlError> {
        let saved = Saved {
            config: self.config.clone(),
            episode: self.episode,
            rng: self.rng.clone(),
            agent: self.agent.state.clone(),
            curve: self.curve.clone(),
            first_seen: self.first_seen.clone(),
            kept: self.kept.clone(),
            best: self.best.clone(),
            env_steps: self.env_steps,
            evaluations: self.evaluations.clone(),
            first_seen_greedy: self.first_seen_greedy.clone(),
            best_greedy: self.best_greedy.clone(),
        };
        let payload = bincode::serialize(&saved).map_err(|e| RlError::Checkpoint(e.to_string()))?;
        Ok(seal_checkpoint(&payload))
    }

    /// A run from [`Trainer::to_bytes`]. Refuses (with one line saying what is wrong) anything
    /// else: another format or version, a truncated or extended file, a flipped byte (the
    /// checksum), and a state that does not fit its own settings (network shapes, parameter
    /// counts, optimiser moments, the buffer, the noise), so that nothing read is ever indexed
    /// out of range or allocated without bound.
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, RlError> {
        Self::decode(bytes).map_err(RlError::Checkpoint)
    }

    fn decode(bytes: &[u8]) -> Result<Self, String> {
        let payload = open_checkpoint(bytes)?;
        // The limit keeps reads within the payload, and serde preallocates at most 1 MiB per
        // vector from a length prefix, so what is allocated follows the bytes present.
        let s: Saved = bincode::DefaultOptions::new()
            .with_fixint_encoding()
            .with_limit(payload.len() as u64)
            .deserialize(payload)
            .map_err(|e| format!("unreadable state ({})", one_line(&e)))?;
        s.config
            .validate()
            .map_err(|e| format!("its settings: {e}"))?;
        check_state(&s)?;
        let agent = Agent::from_state(s.config.agent.clone(), s.agent);
        Ok(Trainer {
            env: Env::new(s.config.env.clone()).map_err(|e| format!("its settings: {e}"))?,
            episode: s.episode,
            rng: s.rng,
            agent,
            curve: s.curve,
            first_seen: s.first_seen,
            kept: s.kept,
            best: s.best,
            env_steps: s.env_steps,
            evaluations: s.evaluations,
            first_seen_greedy: s.first_seen_greedy,
            best_greedy: s.best_greedy,
            commands: Vec::with_capacity(s.config.env.max_steps),
            summaries: Vec::with_capacity(s.config.env.max_steps),
            config: s.config,
        })
    }

    /// Writes a checkpoint atomically (temporary file in the same folder, synced, renamed).
    pub fn save(&self, path: &Path) -> Result<(), RlError> {
        let bytes = self.to_bytes()?;
        benthic_io::write_atomic(path, &bytes).map_err(|e| RlError::Checkpoint(e.to_string()))
    }

    /// Loads a checkpoint; an error names the file and says how to go on.
    pub fn load(path: &Path) -> Result<Self, RlError> {
        let bytes = benthic_io::read_limited(path, MAX_CHECKPOINT_BYTES)
            .map_err(|e| RlError::Checkpoint(format!("{}: {e}", path.display())))?;
        Self::decode(&bytes).map_err(|e| {
            RlError::Checkpoint(format!(
                "{}: {e}; delete it to restart the run from scratch",
                path.display()
            ))
        })
    }
}
