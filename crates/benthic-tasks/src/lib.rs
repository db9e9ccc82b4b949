//! Every capability of benthic as a library function from a validated settings type to a result
//! type (the problem / settings / result split of BifurcationKit).
//!
//! Each module is one capability. Its `Settings` derive serde with `deny_unknown_fields` and
//! defaults, so the same type is the TOML file, the JSON object and the Python keywords; its
//! `validate()` refuses a bad value with one line naming the value and what is allowed; its `run`
//! returns a result type that the figures (`benthic-figures`) and the files (`benthic-report`) are
//! made from. Front ends (the CLI, Python, the browser) only translate to and from these types.
//!
//! ```
//! use benthic_tasks::bifurcation::{self, BifurcationSettings};
//! let settings = BifurcationSettings::default(); // Fig. 3: alpha0 = 2.25, gamma in [0, 1.2]
//! let diagram = bifurcation::run(&settings).unwrap();
//! let fold = &diagram.special_of(benthic_analysis::continuation::SpecialKind::Fold)[0];
//! assert!((fold.point.param - 0.216029181063).abs() < 1e-9);
//! ```

#![forbid(unsafe_code)]

pub mod basins;
pub mod bifurcation;
pub mod capabilities;
pub mod drag;
mod error;
#[cfg(feature = "serve")]
pub mod explore;
pub mod fixed_points;
pub mod iterate;
#[cfg(feature = "kinematics")]
pub mod kinematics;
pub mod map;
pub mod orbit_diagram;
#[cfg(feature = "robot")]
pub mod robot;
#[cfg(feature = "learning")]
pub mod rollout;
pub mod simulate;
#[cfg(feature = "learning")]
pub mod study;
#[cfg(feature = "learning")]
pub mod train;
pub mod two_param;

pub use error::{
    check_count, check_evaluations, check_interval, check_range, input, stop_point, TaskError,
    MAX_EVALUATIONS,
};

/// The result type of every task.
pub type Result<T, E = TaskError> = std::result::Result<T, E>;

pub use benthic_model::show;

/// Parses a settings type from TOML text, naming the key and line of an error on one line; a
/// list where a section is expected is refused (`benthic_io::settings`).
pub fn from_toml<T: serde::de::DeserializeOwned>(what: &str, text: &str) -> Result<T> {
    benthic_io::settings::from_toml(text).map_err(|e| input(format!("{what}: {e}")))
}

/// Something a long task reports its progress to (a CLI progress bar, a Python callback).
pub trait Progress: Sync {
    /// `done` of `total` units finished; `message` says what is being done.
    fn update(&self, done: u64, total: u64, message: &str);
}

/// Progress that goes nowhere.
pub struct Silent;

impl Progress for Silent {
    fn update(&self, _: u64, _: u64, _: &str) {}
}
