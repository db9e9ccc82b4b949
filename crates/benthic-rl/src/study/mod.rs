//! Learning studies of many runs: the paper's hyperparameter grid and reward-weight runs (Methods,
//! "Reinforcement learning framework"; docs/model.md section 5), run in parallel, resumable, shardable
//! across machines, and summarised against the paper's convergence counts.
//!
//! Called "study" rather than "sweep" so it is not confused with the swept-angle model
//! (`SweepModel`); `benthic_rl::sweep` is the same module under its former name, and the study
//! directory keeps its `sweep.json`.
//!
//! * [`plan`]: the studies, the grid, the seeds and the shards (what runs, with which settings).
//! * [`store`]: a study directory: run files, checkpoints, resume, parallel runs, [`merge`].
//! * [`report`](mod@report): the convergence rule, counts per group, the [`Report`].
//!
//! ```
//! use benthic_rl::study::{Plan, Study};
//! use benthic_rl::train::TrainConfig;
//! let plan = Plan::new(Study::Hyperparameters, TrainConfig::default(), Some(100), 20).unwrap();
//! assert_eq!(plan.runs.len(), 27);
//! let cfg = plan.config(&plan.runs[2]);
//! assert_eq!((cfg.agent.noise_sigma, cfg.agent.discount, cfg.agent.actor_lr), (0.1, 0.8, 5e-4));
//! assert_eq!(cfg.episodes, 100);
//! ```

use crate::RlError;
use std::path::Path;

pub mod plan;
pub mod report;
pub mod store;

pub use plan::*;
pub use report::*;
pub use store::*;

/// Errors of a study.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// Bad input: a setting, a shard, or a directory that holds another study.
    #[error("{0}")]
    Input(String),
    /// A file could not be read or written.
    #[error("{0}")]
    Io(String),
    /// A run failed.
    #[error(transparent)]
    Rl(#[from] RlError),
}

/// The error of a failed file operation on `path`.
fn io_err(path: &Path) -> impl Fn(std::io::Error) -> SweepError + '_ {
    move |e| SweepError::Io(format!("{}: {e}", path.display()))
}

/// A file of a study folder the user gave that cannot be read (a directory where a file should
/// be, a symlink loop, no permission): the folder is bad input, not a failure of the run.
fn read_err(path: &Path) -> impl Fn(std::io::Error) -> SweepError + '_ {
    move |e| SweepError::Input(format!("cannot read {}: {e}", path.display()))
}
