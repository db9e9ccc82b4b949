//! Deep deterministic policy gradient (Lillicrap et al. 2015), the agent of the paper's Methods,
//! with the defaults of MATLAB's toolbox as far as known (docs/model.md section 5).
//!
//! Per environment step (once the buffer holds a minibatch): sample a minibatch uniformly with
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

/// Agent settings (TOML section `[agent]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct DdpgConfig {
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
    /// (about 140 000 steps). MATLAB's default is 0; measured here (README, "Learning the gait"),
    /// with 0 the greedy policy finds the alternating gait as fast but loses it again after about
    /// 1500 episodes, while with 2e-5 three seeds of three keep it to episode 5000.
    pub noise_decay: f64,
    /// Observation scale: the networks see `(x, y, vx, vy) * obs_scale`.
    ///
    /// Default `[1, 0, 1, 1]`: the forward position `y` is hidden. The dynamics are invariant under
    /// forward translation, so `y` says nothing about the best action, but it grows to about 50 L
    /// over a good episode, far outside the range of the other inputs. Measured (README, "Learning
    /// the gait"): with `y` in view, seed 0's greedy policy walked the alternating gait in at most
    /// 12 of 20 evaluations per 200 episodes and lost it by episode 1600; with `y` hidden, three
    /// seeds of three found it by episode 170 to 280 and kept it in 20 of 20 for a thousand episodes.
    /// `[1, 1, 1, 1]` is the raw state.
    pub obs_scale: [f64; 4],
}

impl Default for DdpgConfig {
    fn default() -> Self {
        DdpgConfig {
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
            obs_scale: [1.0, 0.0, 1.0, 1.0],
        }
    }
}

impl DdpgConfig {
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
        let weights = params(&actor) + params(&critic);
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
        if self.hidden.is_empty() || self.hidden.iter().any(|&h| h == 0 || h > 100_000) {
            return Err(RlError::Config(format!(
                "invalid hidden = {:?}: expected one or more widths in 1..=100000",
                self.hidden
            )));
        }
        for (n, v) in [("actor_lr", self.actor_lr), ("critic_lr", self.critic_lr)] {
            // Adam's step is about the learning rate: past 1 every update throws the weights
            // across the whole range of the tanh/ReLU units and training ends in NaN.
            if !(pos(v) && v <= 1.0) {
                return bad(n, v, "a learning rate in (0, 1]");
            }
        }
        if !pos(self.adam_eps) {
            return bad("adam_eps", self.adam_eps, "a finite number > 0");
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
        for (n, v) in [
            ("noise_sigma", self.noise_sigma),
            ("weight_decay", self.weight_decay),
        ] {
            if !(v.is_finite() && v >= 0.0) {
                return bad(n, v, "a finite number >= 0");
            }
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
        if self.obs_scale.iter().any(|s| !s.is_finite()) {
            return Err(RlError::Config(format!(
                "invalid obs_scale = {:?}: expected finite numbers",
                self.obs_scale
            )));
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

/// The learner's state that must survive a checkpoint.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct AgentState {
    /// Policy `mu(s)`.
    pub actor: Mlp<f32>,
    /// `Q(s, a)`.
    pub critic: Mlp<f32>,
    /// Target policy.
    pub actor_target: Mlp<f32>,
    /// Target critic.
    pub critic_target: Mlp<f32>,
    /// Actor optimiser.
    pub actor_opt: Adam<f32>,
    /// Critic optimiser.
    pub critic_opt: Adam<f32>,
    /// Experience.
    pub replay: Replay,
    /// Exploration.
    pub noise: OuNoise,
    /// Gradient updates done.
    pub updates: u64,
}

/// Buffers for one update (allocated once).
#[derive(Debug, Clone)]
struct Scratch {
    s: Vec<f32>,
    a: Vec<f32>,
    r: Vec<f32>,
    s2: Vec<f32>,
    done: Vec<f32>,
    sa: Vec<f32>,
    y: Vec<f32>,
    dq: Vec<f32>,
    da: Vec<f32>,
    actor_grad: Vec<f32>,
    critic_grad: Vec<f32>,
    actor_ws: Workspace<f32>,
    critic_ws: Workspace<f32>,
    actor_one: Workspace<f32>,
    obs_one: Vec<f32>,
}

/// The DDPG agent.
#[derive(Debug, Clone)]
pub struct Ddpg {
    /// Settings.
    pub config: DdpgConfig,
    /// Learned state.
    pub state: AgentState,
    scratch: Scratch,
}

/// Observation and action sizes of the benthic environment.
pub const OBS_DIM: usize = 4;
/// Action size.
pub const ACT_DIM: usize = 4;

impl Ddpg {
    /// A fresh agent for observations of `obs_dim` and actions of `act_dim`.
    pub fn new(
        config: DdpgConfig,
        obs_dim: usize,
        act_dim: usize,
        rng: &mut ChaCha8Rng,
    ) -> Result<Self, RlError> {
        config.validate()?;
        let mut a_sizes = vec![obs_dim];
        a_sizes.extend(&config.hidden);
        a_sizes.push(act_dim);
        let mut c_sizes = vec![obs_dim + act_dim];
        c_sizes.extend(&config.hidden);
        c_sizes.push(1);
        let actor = Mlp::new(
            Shape {
                sizes: a_sizes,
                output: Output::Tanh,
            },
            rng,
        );
        let critic = Mlp::new(
            Shape {
                sizes: c_sizes,
                output: Output::Identity,
            },
            rng,
        );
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
        };
        Ok(Self::from_state(config, state))
    }

    /// An agent around a saved state.
    pub fn from_state(config: DdpgConfig, state: AgentState) -> Self {
        let b = config.batch_size;
        let od = state.actor.shape.inputs();
        let ad = state.actor.shape.outputs();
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
        };
        Ddpg {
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

    /// The policy's action (no noise), in `[-1, 1]^act_dim`.
    pub fn act(&mut self, obs: &[f64; 4], out: &mut [f64]) {
        let mut o = std::mem::take(&mut self.scratch.obs_one);
        self.scaled(obs, &mut o);
        let y = self.state.actor.forward(&o, 1, &mut self.scratch.actor_one);
        for (a, &y) in out.iter_mut().zip(y) {
            *a = y as f64;
        }
        self.scratch.obs_one = o;
    }

    /// The exploring action: policy plus OU noise, clipped to `[-1, 1]`.
    pub fn explore(&mut self, obs: &[f64; 4], rng: &mut ChaCha8Rng, out: &mut [f64]) {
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

    /// One gradient update of critic and actor and the soft target updates; does nothing until
    /// the buffer holds a minibatch. Returns the critic loss when it updated.
    pub fn update(&mut self, rng: &mut ChaCha8Rng) -> Option<f64> {
        let b = self.config.batch_size;
        if self.state.replay.len() < b {
            return None;
        }
        let st = &mut self.state;
        let sc = &mut self.scratch;
        let od = st.actor.shape.inputs();
        let ad = st.actor.shape.outputs();
        let cd = od + ad;
        // Minibatch.
        let rp = &st.replay;
        for k in 0..b {
            let i = rng.random_range(0..rp.len);
            sc.s[k * od..(k + 1) * od].copy_from_slice(&rp.obs[i * od..(i + 1) * od]);
            sc.a[k * ad..(k + 1) * ad].copy_from_slice(&rp.act[i * ad..(i + 1) * ad]);
            sc.s2[k * od..(k + 1) * od].copy_from_slice(&rp.next[i * od..(i + 1) * od]);
            sc.r[k] = rp.reward[i];
            sc.done[k] = rp.done[i];
        }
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
        let mut loss = 0.0f64;
        for k in 0..b {
            let e = q[k] - sc.y[k];
            loss += (e as f64) * (e as f64);
            sc.dq[k] = 2.0 * e / b as f32;
        }
        st.critic.backward(
            &sc.sa,
            b,
            &mut sc.critic_ws,
            &sc.dq,
            Some(&mut sc.critic_grad),
            false,
        );
        let tau = self.config.tau as f32;
        st.critic_opt.step_tracked(
            &mut st.critic.params,
            &sc.critic_grad,
            Some((&mut st.critic_target.params, tau)),
        );
        // Actor: maximise mean Q(s, mu(s)) through the updated critic.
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
        st.actor.backward(
            &sc.s,
            b,
            &mut sc.actor_ws,
            &sc.da,
            Some(&mut sc.actor_grad),
            false,
        );
        st.actor_opt.step_tracked(
            &mut st.actor.params,
            &sc.actor_grad,
            Some((&mut st.actor_target.params, tau)),
        );
        st.updates += 1;
        Some(loss / b as f64)
    }
}
