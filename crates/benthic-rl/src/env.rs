//! The learning environment of the paper (section "Reinforcement Learning of Bipedalism", Methods
//! "Reinforcement learning framework", docs/model.md section 5), on the shared engine
//! [`benthic_model::engine`].
//!
//! * Units: nondimensional body `m = L = 1` (`Body::unit`); time in the units in which
//!   `omega` is given (one stance lasts `1/omega`), so speeds are in `L` per time unit and a step's
//!   nondimensional torque is `gamma = T / omega^2`, its nondimensional speed `v / omega`.
//! * Observation `(x, y, vx, vy)` of the centre of mass at the end of a stance; at reset the body
//!   is at the origin at rest.
//! * Action `(T, omega, alpha0, l)` given as four numbers in `[-1, 1]` (clipped there), mapped
//!   linearly (by default) to `T in [0, Tmax]`, `omega in [1, 1000]`, `alpha0 in [0, pi]`, and
//!   `l = sign` (negative: left; zero and positive: right).
//! * One step is one stance: touchdown (inelastic impact), then `T` for `1/omega`.
//! * Rotation is ignored, as in the paper: the heading is reset to 0 (and its rate to 0) after every
//!   stance, so every foot lands at `(l sin alpha0, -cos alpha0)` from the centre of mass. The
//!   heading never enters the translational motion during a stance, only the next touchdown point.
//! * Reward (paper eq. 8) `R = -w_v |vy - vT| + w_d Delta y (1 - T/Tmax)`.
//! * An episode ends (`terminated`) when `|x|` exceeds the lateral bound, or is `truncated` after
//!   `max_steps` stances.
//!
//! ```
//! use benthic_rl::env::{Env, EnvConfig};
//! let mut env = Env::new(EnvConfig::default()).unwrap();
//! let obs = env.reset(Some(0));
//! assert_eq!(obs, [0.0; 4]);
//! // Full torque, omega = 1, alpha0 = pi/2, right leg.
//! let s = env.step(&[1.0, -1.0, 0.0, 1.0]).unwrap();
//! assert!(s.obs[3] > 0.0 && !s.terminated);
//! ```

use crate::RlError;
use benthic_model::engine::{Body, BodyState, Leg, Stance, StepCommand, Walker};
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// How an action in `[-1, 1]` maps onto a physical range.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Scaling {
    /// `lo + (a + 1)/2 (hi - lo)` (the paper's, and every range's default).
    #[default]
    Linear,
    /// Uniform in `ln`: `lo (hi/lo)^((a+1)/2)` (requires `lo > 0`; useful for `omega`).
    Log,
}

/// A physical range and how `[-1, 1]` maps onto it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Range {
    /// Value at `a = -1`.
    pub lo: f64,
    /// Value at `a = +1`.
    pub hi: f64,
    /// Mapping (default linear, the paper's: a range given as `lo` and `hi` only, as Python's
    /// `Env(torque={"lo": 0, "hi": 1})` takes it).
    #[serde(default)]
    pub scaling: Scaling,
}

impl Range {
    /// A linear range.
    pub const fn linear(lo: f64, hi: f64) -> Self {
        Range {
            lo,
            hi,
            scaling: Scaling::Linear,
        }
    }
    /// The physical value of `a` (clipped to `[-1, 1]`).
    pub fn map(&self, a: f64) -> f64 {
        let u = 0.5 * (a.clamp(-1.0, 1.0) + 1.0);
        match self.scaling {
            Scaling::Linear => self.lo + u * (self.hi - self.lo),
            Scaling::Log => self.lo * (self.hi / self.lo).powf(u),
        }
    }
    /// The action in `[-1, 1]` of a physical value (the inverse of [`Range::map`]).
    pub fn unmap(&self, x: f64) -> f64 {
        let u = match self.scaling {
            Scaling::Linear => (x - self.lo) / (self.hi - self.lo),
            Scaling::Log => (x / self.lo).ln() / (self.hi / self.lo).ln(),
        };
        2.0 * u - 1.0
    }
    fn validate(&self, name: &'static str) -> Result<(), RlError> {
        let ok = self.lo.is_finite()
            && self.hi.is_finite()
            && self.hi > self.lo
            && (self.scaling == Scaling::Linear || self.lo > 0.0);
        if ok {
            Ok(())
        } else {
            Err(RlError::Config(format!(
                "invalid {name} range [{}, {}]: expected finite lo < hi (lo > 0 for log scaling)",
                benthic_model::show(self.lo),
                benthic_model::show(self.hi)
            )))
        }
    }
}

/// The lowest frequency an environment may command (its `omega` range's `lo`).
pub const OMEGA_MIN: f64 = 1e-3;

/// Every setting of the environment. The defaults are the paper's where it gives them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct EnvConfig {
    /// Target forward speed `vT` (L per time unit). Not given in the paper. Default 1: with
    /// `omega = 1` (the lowest frequency, where a step covers the most ground) the zero-cost
    /// alternating gait has end-of-stance forward speed `(2 alpha0 - pi) sin alpha0 = 1` at
    /// `alpha0 ~ 2.18`, close to the `alpha0 = 2.25` of the paper's Fig. 3 on which the learned
    /// policy is drawn.
    pub target_speed: f64,
    /// Weight `w_v` of the speed term (paper: 1; also 1:3 and 3:1 runs).
    pub speed_weight: f64,
    /// Weight `w_d` of the distance-times-saving term (paper: 1).
    pub progress_weight: f64,
    /// Torque range: `[0, Tmax]`, `Tmax = 1` (paper). `Tmax` in the reward is `torque.hi`.
    pub torque: Range,
    /// Frequency range `[1, 1000]` (paper).
    pub omega: Range,
    /// Placement-angle range `[0, pi]` (paper).
    pub alpha0: Range,
    /// Lateral bound: the episode terminates when `|x| >` this. The paper writes "the bounds at
    /// `x = +-l`"; read as one leg length, `1` (the alternating gait sways by about 0.1 L, a
    /// one-legged gait drifts out within a few steps).
    pub lateral_bound: f64,
    /// Stances per episode (paper: 30).
    pub max_steps: usize,
}

impl Default for EnvConfig {
    fn default() -> Self {
        EnvConfig {
            target_speed: 1.0,
            speed_weight: 1.0,
            progress_weight: 1.0,
            torque: Range::linear(0.0, 1.0),
            omega: Range::linear(1.0, 1000.0),
            alpha0: Range::linear(0.0, PI),
            lateral_bound: 1.0,
            max_steps: 30,
        }
    }
}

impl EnvConfig {
    /// Checks every setting.
    pub fn validate(&self) -> Result<(), RlError> {
        let within = |name: &str, v: f64, bound: f64| {
            if v.is_finite() && v.abs() <= bound {
                Ok(())
            } else {
                Err(RlError::Config(format!(
                    "invalid {name} = {}: expected a finite number in [-{bound}, {bound}]",
                    benthic_model::show(v)
                )))
            }
        };
        // Speeds are of order 1 (units of omega L); weights of order 1 (the paper's 1:3 to 3:1).
        within("target_speed", self.target_speed, 100.0)?;
        within("speed_weight", self.speed_weight, 1e3)?;
        within("progress_weight", self.progress_weight, 1e3)?;
        self.torque.validate("torque")?;
        self.omega.validate("omega")?;
        self.alpha0.validate("alpha0")?;
        if self.torque.lo < 0.0 || self.torque.hi <= 0.0 {
            return Err(RlError::Config(format!(
                "invalid torque range [{}, {}]: expected 0 <= lo < hi",
                benthic_model::show(self.torque.lo),
                benthic_model::show(self.torque.hi)
            )));
        }
        if self.torque.hi > 1e3 || self.omega.hi > 1e6 {
            return Err(RlError::Config(format!(
                "invalid torque or omega range (torque up to {}, omega up to {}): expected torque <= 1000 and omega <= 1e6 (the paper: T in [0, 1], omega in [1, 1000])",
                benthic_model::show(self.torque.hi),
                benthic_model::show(self.omega.hi)
            )));
        }
        // A step's nondimensional torque is T / omega^2: below this the speeds and positions of
        // an episode overflow to inf and NaN.
        if self.omega.lo < OMEGA_MIN {
            return Err(RlError::Config(format!(
                "invalid omega range lo = {}: expected at least {OMEGA_MIN} (the paper: omega in [1, 1000])",
                benthic_model::show(self.omega.lo)
            )));
        }
        if self.alpha0.lo < 0.0 || self.alpha0.hi > PI {
            return Err(RlError::Config(format!(
                "invalid alpha0 range [{}, {}]: expected within [0, pi]",
                benthic_model::show(self.alpha0.lo),
                benthic_model::show(self.alpha0.hi)
            )));
        }
        if !(self.lateral_bound.is_finite()
            && self.lateral_bound > 0.0
            && self.lateral_bound <= 1e3)
        {
            return Err(RlError::Config(format!(
                "invalid lateral_bound = {}: expected a number in (0, 1000] (leg lengths)",
                benthic_model::show(self.lateral_bound)
            )));
        }
        if self.max_steps == 0 || self.max_steps > 100_000 {
            return Err(RlError::Config(format!(
                "invalid max_steps = {}: expected 1 to 100000",
                self.max_steps
            )));
        }
        Ok(())
    }

    /// Checks that a physical command is within the configured ranges (what `Env::step_command`
    /// accepts).
    pub fn check_command(&self, c: &StepCommand) -> Result<(), RlError> {
        use benthic_model::show;
        let in_range = |x: f64, r: &Range| x >= r.lo.min(r.hi) - 1e-12 && x <= r.hi + 1e-12;
        if !(in_range(c.torque, &self.torque)
            && in_range(c.frequency, &self.omega)
            && in_range(c.alpha0, &self.alpha0))
        {
            return Err(RlError::Action(format!(
                "command torque = {}, omega = {}, alpha0 = {}: expected within [{}, {}], [{}, {}], [{}, {}]",
                show(c.torque), show(c.frequency), show(c.alpha0), self.torque.lo, self.torque.hi,
                self.omega.lo, self.omega.hi, self.alpha0.lo, self.alpha0.hi
            )));
        }
        Ok(())
    }

    /// The physical command of an action in `[-1, 1]^4`.
    pub fn command(&self, action: &[f64; 4]) -> StepCommand {
        StepCommand {
            torque: self.torque.map(action[0]),
            frequency: self.omega.map(action[1]),
            alpha0: self.alpha0.map(action[2]).clamp(0.0, PI),
            leg: Leg::from_signum(action[3]),
        }
    }

    /// The action in `[-1, 1]^4` of a physical command (leg as `-1` / `+1`).
    pub fn action(&self, c: &StepCommand) -> [f64; 4] {
        [
            self.torque.unmap(c.torque),
            self.omega.unmap(c.frequency),
            self.alpha0.unmap(c.alpha0),
            c.leg.sign(),
        ]
    }

    /// The reward of one stance (paper eq. 8): `-w_v |vy - vT| + w_d Delta y (1 - T/Tmax)`.
    pub fn reward(&self, vy_end: f64, delta_y: f64, torque: f64) -> f64 {
        -self.speed_weight * (vy_end - self.target_speed).abs()
            + self.progress_weight * delta_y * (1.0 - torque / self.torque.hi)
    }
}

/// The result of one environment step.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct StepResult {
    /// `(x, y, vx, vy)` at the end of the stance.
    pub obs: [f64; 4],
    /// The step's reward.
    pub reward: f64,
    /// `|x|` exceeded the lateral bound.
    pub terminated: bool,
    /// The episode reached `max_steps` (and did not terminate).
    pub truncated: bool,
    /// The stance taken (command, foot, states, speeds, energies).
    pub stance: Stance,
}

/// The default observation scale of the agent and of the Gymnasium environment: the networks see
/// `(x, 0 y, vx, vy)`, the forward position hidden (why: [`crate::ddpg::AgentConfig::obs_scale`]).
pub const DEFAULT_OBS_SCALE: [f64; 4] = [1.0, 0.0, 1.0, 1.0];

/// Checks that every component of an action is finite (values outside `[-1, 1]` are clipped).
pub fn check_action(action: &[f64; 4]) -> Result<(), RlError> {
    if let Some(a) = action.iter().find(|a| !a.is_finite()) {
        return Err(RlError::Action(format!(
            "action component {a}: expected a finite number in [-1, 1]"
        )));
    }
    Ok(())
}

/// Checks an observation scale (`obs_scale` of `[agent]` and of `benthic/SkateWalk-v0`): four
/// finite numbers of magnitude at most 1e6.
pub fn check_obs_scale(scale: &[f64; 4]) -> Result<(), RlError> {
    if scale.iter().any(|s| !(s.is_finite() && s.abs() <= 1e6)) {
        return Err(RlError::Config(format!(
            "invalid obs_scale = [{}]: expected four finite numbers in [-1e6, 1e6]",
            scale
                .iter()
                .map(|&v| benthic_model::show(v))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    Ok(())
}

/// What the agent sees of an observation: `(x, y, vx, vy) * scale`, component by component.
pub fn scale_observation(obs: &[f64; 4], scale: &[f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| obs[i] * scale[i])
}

/// The environment (Gymnasium-style `reset` / `step`).
#[derive(Debug, Clone)]
pub struct Env {
    /// Its settings.
    pub config: EnvConfig,
    /// The engine, holding the episode's stances so far.
    pub walker: Walker,
    steps: usize,
    done: bool,
}

impl Env {
    /// A validated environment, reset.
    pub fn new(config: EnvConfig) -> Result<Self, RlError> {
        config.validate()?;
        // m = L = 1; the inertia is irrelevant because the heading is reset after each stance.
        let body = Body::unit(1.0).map_err(RlError::Model)?;
        let mut walker = Walker::new(body, BodyState::at_rest());
        walker.stances.reserve(config.max_steps);
        Ok(Env {
            config,
            walker,
            steps: 0,
            done: false,
        })
    }

    /// Puts the body at the origin at rest and returns the observation. The dynamics are
    /// deterministic; `seed` is accepted for the Gymnasium interface and not used.
    pub fn reset(&mut self, _seed: Option<u64>) -> [f64; 4] {
        self.walker.state = BodyState::at_rest();
        self.walker.stances.clear();
        self.steps = 0;
        self.done = false;
        self.observation()
    }

    /// The current observation `(x, y, vx, vy)`.
    pub fn observation(&self) -> [f64; 4] {
        let s = &self.walker.state;
        [s.position.x, s.position.y, s.velocity.x, s.velocity.y]
    }

    /// Stances taken in this episode.
    pub fn steps(&self) -> usize {
        self.steps
    }

    /// One step from an action in `[-1, 1]^4` (values outside are clipped).
    pub fn step(&mut self, action: &[f64; 4]) -> Result<StepResult, RlError> {
        check_action(action)?;
        let c = self.config.command(action);
        self.step_command(&c)
    }

    /// One step from a physical command (e.g. replayed from another implementation).
    pub fn step_command(&mut self, c: &StepCommand) -> Result<StepResult, RlError> {
        if self.done {
            return Err(RlError::Action(
                "step after the episode ended: call reset first".into(),
            ));
        }
        self.config.check_command(c)?;
        let cfg = &self.config;
        let y0 = self.walker.state.position.y;
        let stance = self.walker.step(c).map_err(RlError::Model)?;
        // Rotation ignored (paper Methods): the next foot lands relative to heading +y.
        self.walker.state.heading = 0.0;
        self.walker.state.heading_rate = 0.0;
        self.steps += 1;
        let obs = self.observation();
        let reward = cfg.reward(obs[3], obs[1] - y0, c.torque);
        let terminated = obs[0].abs() > cfg.lateral_bound;
        let truncated = !terminated && self.steps >= cfg.max_steps;
        self.done = terminated || truncated;
        Ok(StepResult {
            obs,
            reward,
            terminated,
            truncated,
            stance,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use benthic_model::map::{ImpactRule, StepMap};

    #[test]
    fn a_range_without_its_scaling_is_linear() {
        // As Python's Env takes it; TOML and policy JSON refused it (missing field `scaling`).
        let c: EnvConfig =
            benthic_io::settings::from_toml("[torque]\nlo = 0.0\nhi = 0.5\n").unwrap();
        assert_eq!(c.torque, Range::linear(0.0, 0.5));
        let c: EnvConfig = benthic_io::settings::from_json(
            r#"{"omega": {"lo": 1.0, "hi": 100.0, "scaling": "log"}}"#,
        )
        .unwrap();
        assert_eq!(c.omega.scaling, Scaling::Log);
    }

    #[test]
    fn ranges_map_and_unmap() {
        let c = EnvConfig::default();
        assert_eq!(c.torque.map(-1.0), 0.0);
        assert_eq!(c.torque.map(1.0), 1.0);
        assert_eq!(c.omega.map(-1.0), 1.0);
        assert_eq!(c.omega.map(1.0), 1000.0);
        assert!((c.omega.map(0.0) - 500.5).abs() < 1e-12);
        assert!((c.alpha0.map(0.0) - PI / 2.0).abs() < 1e-15);
        assert_eq!(c.alpha0.map(7.0), PI);
        let log = Range {
            lo: 1.0,
            hi: 1000.0,
            scaling: Scaling::Log,
        };
        assert!((log.map(0.0) - 1000f64.sqrt()).abs() < 1e-9);
        assert!((log.unmap(log.map(0.3)) - 0.3).abs() < 1e-12);
        assert_eq!(c.command(&[0.0, 0.0, 0.0, 0.0]).leg, Leg::Right);
        assert_eq!(c.command(&[0.0, 0.0, 0.0, -1e-9]).leg, Leg::Left);
    }

    /// Fixed alternating actions from rest: the engine's post-impact speeds are the step map's
    /// (signed impact rule; magnitude rule wherever cos d >= 0), step by step, in units of omega L.
    #[test]
    fn alternating_actions_follow_the_step_map() {
        for &(torque, omega, alpha0) in &[
            (0.3, 1.0, 2.25),
            (1.0, 1.0, 2.25),
            (0.8, 2.0, 2.0),
            (0.05, 1.0, 2.6),
            (0.6, 1.5, 1.2),
        ] {
            let cfg = EnvConfig {
                lateral_bound: 1e3,
                max_steps: 40,
                ..EnvConfig::default()
            };
            let mut env = Env::new(cfg).unwrap();
            env.reset(None);
            let gamma = torque / (omega * omega);
            let signed = StepMap {
                impact: ImpactRule::Signed,
                ..StepMap::ideal(alpha0, gamma).unwrap()
            };
            let paper = StepMap::ideal(alpha0, gamma).unwrap();
            let mut prev: Option<f64> = None;
            for i in 0..40 {
                let c = StepCommand {
                    leg: Leg::alternating(Leg::Right, i),
                    torque,
                    frequency: omega,
                    alpha0,
                };
                let r = env.step_command(&c).unwrap();
                let v = r.stance.w_start / omega;
                match prev {
                    None => assert!(v.abs() < 1e-15, "from rest"),
                    Some(p) => {
                        let want = signed.next(p);
                        assert!((v - want).abs() < 1e-11, "step {i}: {v} vs {want}");
                        if signed.impact_angle(p).cos() >= 0.0 {
                            assert!((v - paper.next(p)).abs() < 1e-11);
                        }
                    }
                }
                // End-of-stance speed: v + gamma (no drag).
                assert!((r.stance.w_end / omega - (v + gamma)).abs() < 1e-11);
                prev = Some(v);
            }
        }
    }

    #[test]
    fn reward_by_hand() {
        let cfg = EnvConfig::default();
        let mut env = Env::new(cfg.clone()).unwrap();
        env.reset(None);
        // From rest, alpha0 = pi/2 (foot straight to the side at (1, 0)), T = 0.5, omega = 1,
        // right leg: the body circles the foot clockwise, sweeping s = gamma/2 = 0.25 rad, ending
        // at (1 - cos s, sin s) with speed 0.5 along (sin s, cos s).
        let c = StepCommand {
            leg: Leg::Right,
            torque: 0.5,
            frequency: 1.0,
            alpha0: PI / 2.0,
        };
        let r = env.step_command(&c).unwrap();
        let s: f64 = 0.25;
        let want_obs = [1.0 - s.cos(), s.sin(), 0.5 * s.sin(), 0.5 * s.cos()];
        for k in 0..4 {
            assert!((r.obs[k] - want_obs[k]).abs() < 1e-12, "{k}: {:?}", r.obs);
        }
        let want = -(0.5 * s.cos() - 1.0).abs() + s.sin() * (1.0 - 0.5);
        assert!((r.reward - want).abs() < 1e-12);
        // Weights 3:1 and vT = 0.
        let cfg2 = EnvConfig {
            speed_weight: 3.0,
            target_speed: 0.0,
            ..cfg
        };
        assert!((cfg2.reward(0.4, 2.0, 0.25) - (-1.2 + 1.5)).abs() < 1e-15);
        assert!(!r.terminated && !r.truncated);
    }

    #[test]
    fn termination_and_truncation() {
        // alpha0 = pi/2, right leg every stance, gamma = 1: each foot lands one leg length to the
        // right of the body, (-1, 0) from the foot, and the body swings clockwise round it. A
        // stance entered at speed w sweeps s = w + 1/2 and moves the body by (1 - cos s, sin s),
        // ending at speed w + 1 along (sin s, cos s); the next impact keeps only the component
        // along y (perpendicular to the new leg), (w + 1) cos s.
        let cfg = EnvConfig {
            max_steps: 3,
            ..EnvConfig::default()
        };
        let mut env = Env::new(cfg.clone()).unwrap();
        env.reset(None);
        let c = StepCommand {
            leg: Leg::Right,
            torque: 1.0,
            frequency: 1.0,
            alpha0: PI / 2.0,
        };
        let (mut x, mut y, mut w) = (0.0f64, 0.0f64, 0.0f64);
        let mut by_hand = || {
            let s = w + 0.5;
            x += 1.0 - s.cos();
            y += s.sin();
            w = (w + 1.0) * s.cos();
            (x, y)
        };
        let check = |r: &StepResult, (x, y): (f64, f64)| {
            assert!(
                (r.obs[0] - x).abs() < 1e-12 && (r.obs[1] - y).abs() < 1e-12,
                "{:?} vs ({x}, {y})",
                r.obs
            );
        };
        // First: s = 0.5, x = 1 - cos 0.5 = 0.122, inside the bound.
        let r = env.step_command(&c).unwrap();
        check(&r, by_hand());
        assert!(!r.terminated && !r.truncated);
        // Second: entered at cos 0.5 = 0.878, s = 1.378, x = 0.931: still inside, and 2 < 3 steps.
        let r2 = env.step_command(&c).unwrap();
        let at = by_hand();
        assert!(at.0 > 0.9 && at.0 < 1.0, "{at:?}");
        check(&r2, at);
        assert!(!r2.terminated && !r2.truncated);
        // Third: entered at 1.878 cos 1.378 = 0.360, s = 0.860, x = 1.278: out of the bound on the
        // last allowed step. Termination wins: the episode is terminated, not truncated.
        let r3 = env.step_command(&c).unwrap();
        let at = by_hand();
        assert!(at.0 > 1.2, "{at:?}");
        check(&r3, at);
        assert!(r3.terminated && !r3.truncated);
        // The episode is over.
        assert!(env.step_command(&c).is_err());
        // A hand-made exit: alpha0 = pi/2 with omega small enough to sweep past pi/2 from rest.
        // gamma = T / omega^2 = 4 -> s = 2 rad: x = 1 - cos 2 = 1.416 > 1.
        let cfg = EnvConfig {
            omega: Range::linear(0.5, 1000.0),
            ..EnvConfig::default()
        };
        let mut env = Env::new(cfg).unwrap();
        env.reset(None);
        let r = env
            .step_command(&StepCommand {
                frequency: 0.5,
                ..c
            })
            .unwrap();
        assert!((r.obs[0] - (1.0 - 2f64.cos())).abs() < 1e-12);
        assert!(r.terminated && !r.truncated);
        // Truncation exactly at max_steps with a straight, bounded gait.
        let mut env = Env::new(EnvConfig {
            max_steps: 2,
            ..EnvConfig::default()
        })
        .unwrap();
        env.reset(None);
        let a = [0.0, -1.0, 0.4, 1.0];
        assert!(!env.step(&a).unwrap().truncated);
        let mut b = a;
        b[3] = -1.0;
        let r = env.step(&b).unwrap();
        assert!(r.truncated && !r.terminated);
    }

    #[test]
    fn rejects_bad_input() {
        let mut env = Env::new(EnvConfig::default()).unwrap();
        env.reset(None);
        assert!(env.step(&[f64::NAN, 0.0, 0.0, 0.0]).is_err());
        let bad = StepCommand {
            leg: Leg::Left,
            torque: 2.0,
            frequency: 1.0,
            alpha0: 1.0,
        };
        assert!(env.step_command(&bad).is_err());
        assert!(Env::new(EnvConfig {
            lateral_bound: -1.0,
            ..EnvConfig::default()
        })
        .is_err());
    }
}
