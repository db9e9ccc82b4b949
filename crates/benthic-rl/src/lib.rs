//! Learning the benthic gait: the paper's stepping environment on the shared engine and a fast,
//! deterministic DDPG, TD3 or SAC agent with hand-fused network kernels.
//!
//! * [`env`](mod@env): the environment of the paper's Methods ("Reinforcement learning framework", docs/model.md
//!   section 5) with a Gymnasium-style `reset` / `step`.
//! * [`mlp`]: the 400/300 ReLU networks, forward/backward, Adam and soft updates as fused loops over
//!   `faer`'s GEMM, allocation-free.
//! * [`ddpg`]: the agent and DDPG (Lillicrap et al. 2015): replay buffer, target networks,
//!   Ornstein-Uhlenbeck noise; [`td3`] (Fujimoto et al. 2018) and [`sac`] (Haarnoja et al. 2018)
//!   beside it on the same kernels (`algorithm` of `[agent]`).
//! * [`gait`]: the gait classifier (no locomotion, one-legged, two-legged irregular, alternating).
//! * [`train`]: the training loop, learning curve, checkpoints and resume (paper Fig. 5, S3, S4).
//! * [`study`] (also [`sweep`]): the paper's learning studies (Methods: the 27-run hyperparameter
//!   grid, the reward weightings): plan, resumable and shardable runs, convergence report.
//!
//! ```
//! use benthic_rl::train::{TrainConfig, Trainer};
//! let mut cfg = TrainConfig { episodes: 2, ..TrainConfig::default() };
//! cfg.agent.hidden = vec![16, 16];
//! let mut t = Trainer::new(cfg).unwrap();
//! t.run(None, |_, _| {}).unwrap();
//! assert_eq!(t.curve.len(), 2);
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]
// Index loops over several parallel minibatch buffers read better than nested zips.
#![allow(clippy::needless_range_loop)]

pub mod ddpg;
pub mod env;
pub mod gait;
pub use benthic_interrupt as interrupt;
pub mod mlp;
pub mod real;
pub mod sac;
pub mod study;
/// The learning studies under their former name (`benthic_rl::sweep::X` = `benthic_rl::study::X`).
pub use study as sweep;
pub mod td3;
pub mod train;

/// Errors of the learning crate.
#[derive(Debug, thiserror::Error)]
pub enum RlError {
    /// A setting is out of range.
    #[error("{0}")]
    Config(String),
    /// An action or command is invalid (or the episode has ended).
    #[error("{0}")]
    Action(String),
    /// The engine rejected a command.
    #[error(transparent)]
    Model(benthic_model::ModelError),
    /// A checkpoint could not be read or written.
    #[error("checkpoint: {0}")]
    Checkpoint(String),
    /// The networks diverged: the policy's action is not a number. A setting's doing (learning
    /// rates too high for the Adam moments, `beta2` or `adam_eps` too small), so it is reported
    /// with the settings to change rather than as the environment's refusal of a NaN action.
    #[error("training diverged in episode {episode}: the policy's action is {action} (the networks' weights overflowed): lower actor_lr or critic_lr, or raise adam_eps, or take beta2 nearer 1")]
    Diverged {
        /// The episode it happened in.
        episode: usize,
        /// The action, as printed.
        action: String,
    },
    /// A stop was requested ([`interrupt`]): the run wrote its checkpoint after this episode.
    #[error("stopped at episode {episode} on request; the checkpoint is written, resume to go on")]
    Interrupted {
        /// Episodes done.
        episode: usize,
    },
}
