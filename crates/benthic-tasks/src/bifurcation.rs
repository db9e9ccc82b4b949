//! One-parameter bifurcation diagrams in gamma (Fig. 3) or alpha0, special points refined.

use crate::map::{MapSettings, GAMMA_MAX, SPEED_MAX};
use crate::{check_range, input, show, Result};
use benthic_analysis::diagram::{bifurcation_diagram, Diagram, DiagramSettings};
use benthic_analysis::orbit::Parameter;
use serde::{Deserialize, Serialize};

/// The upper end of the gamma range when `gamma_max` is not given (Fig. 3).
pub const DEFAULT_GAMMA_MAX: f64 = 1.2;
/// The fixed torque of an alpha0 continuation when `gamma` is not given.
pub const DEFAULT_GAMMA: f64 = 0.1;

/// What to continue.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BifurcationSettings {
    /// The map (its alpha0 is the fixed angle when `param` is gamma).
    #[serde(flatten)]
    pub map: MapSettings,
    /// The continuation parameter: `gamma` or `alpha0`.
    pub param: Parameter,
    /// Upper end of the gamma range (with `param = gamma`; default [`DEFAULT_GAMMA_MAX`]). Given
    /// with `param = alpha0`, where it has no effect, it is refused.
    pub gamma_max: Option<f64>,
    /// Fixed torque (with `param = alpha0`; default [`DEFAULT_GAMMA`]). Given with
    /// `param = gamma`, where it has no effect, it is refused.
    pub gamma: Option<f64>,
    /// Parameter range `[lo, hi]` (with `param = alpha0`; default `[1.65, 3.1]`).
    pub range: Option<[f64; 2]>,
    /// Highest speed followed (3 keeps the walking family; raise it for pirouettes).
    pub v_max: f64,
    /// Highest orbit period followed through period doublings (1, 2, 4, ...).
    pub max_period: usize,
}

impl Default for BifurcationSettings {
    fn default() -> Self {
        BifurcationSettings {
            map: MapSettings::default(),
            param: Parameter::Gamma,
            gamma_max: None,
            gamma: None,
            range: None,
            v_max: 3.0,
            max_period: 2,
        }
    }
}

impl BifurcationSettings {
    /// Fig. 3 at placement angle `alpha0`: gamma in `[0, gamma_max]`, period 1 and 2.
    pub fn fig3(alpha0: f64, gamma_max: f64) -> Self {
        BifurcationSettings {
            map: MapSettings {
                alpha0,
                ..MapSettings::default()
            },
            gamma_max: Some(gamma_max),
            ..BifurcationSettings::default()
        }
    }

    /// The upper end of the gamma range continued (with `param = gamma`).
    pub fn gamma_max(&self) -> f64 {
        self.gamma_max.unwrap_or(DEFAULT_GAMMA_MAX)
    }

    /// The fixed torque (with `param = alpha0`).
    pub fn gamma(&self) -> f64 {
        self.gamma.unwrap_or(DEFAULT_GAMMA)
    }

    /// The alpha0 range continued (with `param = alpha0`).
    pub fn alpha0_range(&self) -> [f64; 2] {
        self.range.unwrap_or([1.65, 3.1])
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        self.map.validate()?;
        check_range("v_max", self.v_max, 1e-6, SPEED_MAX)?;
        if self.max_period == 0 || !self.max_period.is_power_of_two() || self.max_period > 64 {
            return Err(input(format!(
                "invalid max_period = {}: expected 1, 2, 4, ... up to 64",
                self.max_period
            )));
        }
        match self.param {
            Parameter::Gamma => {
                check_range("gamma_max", self.gamma_max(), 1e-6, GAMMA_MAX)?;
                if let Some([lo, hi]) = self.range {
                    return Err(input(format!(
                        "invalid range = {} {} with param = gamma: the range is for param = alpha0 (use gamma-max)",
                        show(lo),
                        show(hi)
                    )));
                }
                if let Some(g) = self.gamma {
                    return Err(input(format!(
                        "invalid gamma = {} with param = gamma: the fixed gamma is for param = alpha0 (use gamma-max for the range of gamma)",
                        show(g)
                    )));
                }
            }
            Parameter::Alpha0 => {
                if let Some(g) = self.gamma_max {
                    return Err(input(format!(
                        "invalid gamma_max = {} with param = alpha0: gamma-max is for param = gamma (use gamma for the fixed torque, range for alpha0)",
                        show(g)
                    )));
                }
                check_range("gamma", self.gamma(), 0.0, GAMMA_MAX)?;
                let pi = std::f64::consts::PI;
                crate::check_interval("range", self.alpha0_range(), 1e-6, pi - 1e-6, 1e-6)?;
            }
            Parameter::Kappa => return Err(input(
                "invalid param = kappa: expected gamma or alpha0 (kappa is continued by two-param)",
            )),
        }
        Ok(())
    }
}

/// Builds the diagram: pseudo-arclength continuation through the turning points, special points
/// refined by bisection to better than 1e-12 in the parameter.
pub fn run(s: &BifurcationSettings) -> Result<Diagram> {
    s.validate()?;
    let (map, mut settings) = match s.param {
        Parameter::Alpha0 => {
            let mut d = DiagramSettings::gamma(1.0, s.v_max);
            d.parameter = Parameter::Alpha0;
            let [lo, hi] = s.alpha0_range();
            d.continuation.p_min = lo;
            d.continuation.p_max = hi;
            (s.map.map(s.gamma())?.with_alpha0(lo), d)
        }
        _ => (
            s.map.map(0.0)?,
            DiagramSettings::gamma(s.gamma_max(), s.v_max),
        ),
    };
    settings.max_period = s.max_period;
    Ok(bifurcation_diagram(&map, &settings)?)
}
