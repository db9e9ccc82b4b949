//! Dynamics of the benthic step map: fixed points, stability, continuation, special points, grids.
//!
//! * [`fixed_points`]: every fixed point of the map in a speed range (eq. 4), with its multiplier
//!   (eq. 5), stability, family `n` and multiplicity; double roots included.
//! * [`continuation`]: pseudo-arclength continuation of fixed points and period-`k` orbits in
//!   `gamma`, `alpha0` or `kappa` (or the parameter of any [`ContinuableMap`]), with folds, period
//!   doublings and kinks refined by bisection, and the branches born at period doublings.
//! * [`orbit`]: periodic orbits as zeros, the continuation parameters, and [`ContinuableMap`], the
//!   trait through which continuation sees any one-parameter family of maps ([`examples`]).
//! * [`diagram`]: the whole bifurcation diagram of Fig. 3 (all families, period-doubled branches).
//! * [`grid`]: iteration of the map over grids of (`gamma`, initial speed), in parallel.
//! * [`two_param`]: fold and period-doubling curves in a parameter plane, cusps on them.
//! * [`critical`]: the critical drag where bistability vanishes (the cusp, Fig. S2).
//! * [`regime`]: regime maps over parameter grids (stable fixed points, attractor period).
//! * [`basins`]: basins of the slow and fast gaits and the threshold speed between them.
//! * [`orbit_diagram`]: attractors after a transient and the Lyapunov exponent over `gamma`.
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod basins;
pub mod continuation;
pub mod critical;
pub mod diagram;
pub mod examples;
pub mod fixed_points;
pub mod grid;
pub mod orbit;
pub mod orbit_diagram;
pub mod regime;
pub mod roots;
pub mod two_param;

pub use orbit::ContinuableMap;

use serde::{Deserialize, Serialize};

benthic_model::named_enum! {
    /// Stability of a fixed point or periodic orbit from its multiplier `mu` (eq. 5).
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "lowercase")]
    pub enum Stability: "stability" {
        /// `|mu| < 1`.
        Stable = "stable",
        /// `|mu| > 1`.
        Unstable = "unstable",
        /// `|mu| = 1` to rounding: a bifurcation point.
        Neutral = "neutral",
    }
}

impl Stability {
    /// Classifies a multiplier; `|mu|` within `1e-9` of 1 is neutral.
    pub fn of(multiplier: f64) -> Stability {
        let m = multiplier.abs();
        if (m - 1.0).abs() <= 1e-9 {
            Stability::Neutral
        } else if m < 1.0 {
            Stability::Stable
        } else {
            Stability::Unstable
        }
    }

    /// Whether the orbit attracts.
    pub fn is_stable(self) -> bool {
        self == Stability::Stable
    }
}

/// Errors of the analysis.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// A model parameter is invalid.
    #[error(transparent)]
    Model(#[from] benthic_model::ModelError),
    /// An analysis setting is out of range.
    #[error("invalid {name} = {}: expected {allowed}", benthic_model::show(*.value))]
    InvalidSetting {
        /// The setting.
        name: &'static str,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
}

impl AnalysisError {
    /// An [`AnalysisError::InvalidSetting`].
    pub fn invalid(name: &'static str, value: f64, allowed: &str) -> Self {
        AnalysisError::InvalidSetting {
            name,
            value,
            allowed: allowed.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::basins::Outcome;
    use crate::continuation::{BranchEnd, SpecialKind};
    use crate::orbit::Parameter;
    use crate::two_param::{CurveKind, EventKind};

    #[test]
    fn enum_names_round_trip() {
        benthic_model::assert_names_round_trip!(Stability, "stability");
        benthic_model::assert_names_round_trip!(Parameter, "parameter");
        benthic_model::assert_names_round_trip!(SpecialKind, "special point kind");
        benthic_model::assert_names_round_trip!(BranchEnd, "branch end");
        benthic_model::assert_names_round_trip!(CurveKind, "curve kind");
        benthic_model::assert_names_round_trip!(EventKind, "event kind");
        benthic_model::assert_names_round_trip!(Outcome, "outcome");
        assert_eq!(
            Parameter::NAMES,
            &["gamma", "alpha0", "kappa"],
            "the CLI and Python spellings"
        );
        assert_eq!(
            "beta".parse::<Parameter>().unwrap_err().to_string(),
            r#"invalid parameter "beta": expected one of gamma, alpha0, kappa"#
        );
        // The special kinds keep their snake_case serde names (JSON outputs, Python dicts).
        assert_eq!(SpecialKind::ZeroCostFold.to_string(), "zero_cost_fold");
    }
}
