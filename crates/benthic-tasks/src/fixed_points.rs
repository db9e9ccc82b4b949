//! Every fixed point of the step map at one torque (paper eqs. 4-5).

use crate::map::{MapSettings, SPEED_MAX};
use crate::{check_range, Result};
use benthic_analysis::fixed_points::{fixed_points, FixedPoint, SearchOptions};
use benthic_model::map::StepMap;
use serde::{Deserialize, Serialize};

/// Which fixed points to find.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct FixedPointSettings {
    /// The map.
    #[serde(flatten)]
    pub map: MapSettings,
    /// Nondimensional torque gamma = T / (omega^2 L^2 m).
    pub gamma: f64,
    /// Lowest speed searched.
    pub v_min: f64,
    /// Highest speed searched (raise it to see more pirouette families).
    pub v_max: f64,
    /// Samples of the speed range between which roots are bracketed.
    pub samples: usize,
}

impl Default for FixedPointSettings {
    fn default() -> Self {
        FixedPointSettings {
            map: MapSettings::default(),
            gamma: 0.1,
            v_min: 0.0,
            v_max: 10.0,
            samples: 4000,
        }
    }
}

impl FixedPointSettings {
    /// Checks every field.
    pub fn validate(&self) -> Result<StepMap> {
        let map = self.map.map(self.gamma)?;
        check_range("v_min", self.v_min, 0.0, SPEED_MAX)?;
        check_range("v_max", self.v_max, self.v_min + 1e-9, SPEED_MAX)?;
        crate::check_count("samples", self.samples, 16, 10_000_000)?;
        Ok(map)
    }
}

/// The fixed points found, with the map they belong to.
#[derive(Debug, Clone, Serialize)]
pub struct FixedPointResult {
    /// The map.
    pub map: StepMap,
    /// The speed range searched.
    pub v_range: [f64; 2],
    /// Every fixed point in the range, slowest first.
    pub fixed_points: Vec<FixedPoint>,
}

/// Finds every fixed point in the range, double roots included (docs/model.md section 1).
pub fn run(s: &FixedPointSettings) -> Result<FixedPointResult> {
    let map = s.validate()?;
    let fixed_points = fixed_points(
        &map,
        SearchOptions {
            v_min: s.v_min,
            v_max: s.v_max,
            samples: s.samples,
        },
    );
    Ok(FixedPointResult {
        map,
        v_range: [s.v_min, s.v_max],
        fixed_points,
    })
}
