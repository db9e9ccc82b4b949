//! The step map iterated from an initial speed, with each step's energy bookkeeping (eq. 2).

use crate::map::MapSettings;
use crate::{check_count, check_range, Result};
use benthic_model::map::{StepMap, StepRecord};
use serde::{Deserialize, Serialize};

/// The largest number of steps one call returns. A step is a record of 112 bytes, but its JSON
/// (`benthic iterate --json`, and the summary of Python's `benthic.iterate`) holds about 3 kB a
/// step while it is built: 10^6 steps took 3.1 GB. 10^5 (the same as `simulate`'s) is 11 MB of
/// records and about 310 MB of JSON; the map settles on its gait within tens of steps.
pub const MAX_STEPS: usize = 100_000;

/// What to iterate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IterateSettings {
    /// The map.
    #[serde(flatten)]
    pub map: MapSettings,
    /// Nondimensional torque gamma.
    pub gamma: f64,
    /// Initial post-impact speed v0 (0: from rest).
    pub v0: f64,
    /// Number of steps.
    pub steps: usize,
}

impl Default for IterateSettings {
    fn default() -> Self {
        IterateSettings {
            map: MapSettings::default(),
            gamma: 0.1,
            v0: 0.0,
            steps: 30,
        }
    }
}

impl IterateSettings {
    /// Checks every field and returns the map.
    pub fn validate(&self) -> Result<StepMap> {
        let map = self.map.map(self.gamma)?;
        check_range("v0", self.v0, 0.0, 1e4)?;
        check_count("steps", self.steps, 1, MAX_STEPS)?;
        Ok(map)
    }
}

/// The iterated map.
#[derive(Debug, Clone, Serialize)]
pub struct IterateResult {
    /// The map.
    pub map: StepMap,
    /// The initial speed.
    pub v0: f64,
    /// One record per step.
    pub steps: Vec<StepRecord>,
}

impl IterateResult {
    /// The speeds `v_0, v_1, ...`.
    pub fn speeds(&self) -> Vec<f64> {
        std::iter::once(self.v0)
            .chain(self.steps.iter().map(|r| r.v_post))
            .collect()
    }
}

/// Iterates the map.
pub fn run(s: &IterateSettings) -> Result<IterateResult> {
    let map = s.validate()?;
    Ok(IterateResult {
        map,
        v0: s.v0,
        steps: map.run(s.v0, s.steps),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_bounded_by_the_memory_of_their_json() {
        // 10^6 steps built 3.1 GB of JSON in `benthic iterate --json` and Python's `iterate`.
        let s = |steps| IterateSettings {
            steps,
            ..IterateSettings::default()
        };
        assert_eq!(MAX_STEPS, 100_000);
        assert!(s(MAX_STEPS).validate().is_ok());
        for steps in [MAX_STEPS + 1, 1_000_000, usize::MAX, 0] {
            let e = s(steps).validate().unwrap_err().to_string();
            assert_eq!(
                e,
                format!("invalid steps = {steps}: expected an integer in [1, 100000]")
            );
        }
    }
}
