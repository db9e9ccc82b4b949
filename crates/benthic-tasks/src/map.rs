//! The map options every map-based task shares (the step map of paper eq. 2 and its drag form).

use crate::{check_range, Result};
use benthic_model::map::{ImpactRule, StepMap};
use benthic_model::stance::SweepModel;
use serde::{Deserialize, Serialize};

/// Placement angle, drag, swept-angle model and impact rule (docs/model.md sections 1 and 4).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MapSettings {
    /// Foot placement angle alpha0 (rad), in (0, pi).
    pub alpha0: f64,
    /// Nondimensional drag kappa = rho Cd A L / (2 m) (0: no drag).
    pub kappa: f64,
    /// Swept angle under drag: `consistent` (the integral of the speed) or `velocity-only`.
    pub sweep: SweepModel,
    /// Impact rule: `magnitude` (paper eq. 2, |cos d|) or `signed` (the planar engine's cos d).
    pub impact: ImpactRule,
}

impl Default for MapSettings {
    fn default() -> Self {
        MapSettings {
            alpha0: 2.25,
            kappa: 0.0,
            sweep: SweepModel::Consistent,
            impact: ImpactRule::Magnitude,
        }
    }
}

/// The largest drag and torque accepted: the model's own bounds (`benthic_model::params`), defined
/// once there so that the tasks and the library refuse the same values.
pub use benthic_model::params::{GAMMA_MAX, KAPPA_MAX};

/// The largest post-impact speed a search or diagram covers (the analysis library's bound).
pub use benthic_analysis::fixed_points::SPEED_MAX;

/// A speed the map (or a stance) is taken at from outside: within [`SPEED_MAX`] of 0 either way
/// (the signed map's speeds may be negative). At 1e300 the map's arithmetic overflowed to NaN.
///
/// ```
/// assert_eq!(benthic_tasks::map::check_speed("v", -2.5).unwrap(), -2.5);
/// let e = benthic_tasks::map::check_speed("w0", 1e300).unwrap_err();
/// assert_eq!(e.to_string(), "invalid w0 = 1e300: expected a finite number in [-10000, 10000]");
/// ```
pub fn check_speed(name: &str, v: f64) -> Result<f64> {
    check_range(name, v, -SPEED_MAX, SPEED_MAX)
}

impl MapSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        benthic_model::params::validate_alpha0(self.alpha0)?;
        check_range("kappa", self.kappa, 0.0, KAPPA_MAX)?;
        Ok(())
    }

    /// The validated map at torque `gamma`.
    pub fn map(&self, gamma: f64) -> Result<StepMap> {
        self.validate()?;
        check_range("gamma", gamma, 0.0, GAMMA_MAX)?;
        Ok(StepMap::new(
            self.alpha0,
            gamma,
            self.kappa,
            self.sweep,
            self.impact,
        )?)
    }
}
