//! Basins of the slow and fast gaits over (gamma, initial speed), the threshold speed between
//! them (the unstable fixed point of eq. 4), and the number of steps to converge.

use crate::map::{MapSettings, GAMMA_MAX};
use crate::{check_count, check_interval, check_range, Result};
use benthic_analysis::basins::{
    basin_grid, fast_gait_threshold, smallest_fast_start, steps_to_converge, BasinCell,
    BasinSettings, Threshold,
};
use benthic_analysis::continuation::SpecialKind;
use benthic_analysis::diagram::{bifurcation_diagram, DiagramSettings};
use benthic_analysis::grid::linspace;
use benthic_model::map::StepMap;
use serde::{Deserialize, Serialize};

/// The picture's grid and the torque at which the threshold is reported.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct BasinsSettings {
    /// The map.
    #[serde(flatten)]
    pub map: MapSettings,
    /// Torque at which the threshold and convergence times are reported.
    pub gamma: f64,
    /// Torque range of the picture.
    pub gamma_range: [f64; 2],
    /// Initial-speed range of the picture.
    pub v0_range: [f64; 2],
    /// Grid: gamma rows by initial-speed columns.
    pub grid: [usize; 2],
    /// Most steps per start.
    pub max_steps: usize,
    /// Convergence tolerance on the speed.
    pub tol: f64,
}

impl Default for BasinsSettings {
    fn default() -> Self {
        BasinsSettings {
            map: MapSettings::default(),
            gamma: 0.1,
            gamma_range: [0.0, 0.35],
            v0_range: [0.0, 3.0],
            grid: [400, 400],
            max_steps: 3000,
            tol: 1e-6,
        }
    }
}

/// The most map evaluations one picture may take (grid cells x steps).
pub use crate::MAX_EVALUATIONS;

impl BasinsSettings {
    /// Checks every field and returns the map at `gamma`.
    pub fn validate(&self) -> Result<StepMap> {
        let map = self.map.map(self.gamma)?;
        let a = self;
        check_interval("gamma_range", a.gamma_range, 0.0, GAMMA_MAX, 1e-9)?;
        check_interval("v0_range", a.v0_range, 0.0, 1e3, 1e-9)?;
        check_count("max_steps", a.max_steps, 10, 10_000_000)?;
        check_range("tol", a.tol, 1e-14, 1.0)?;
        check_count("grid NG", a.grid[0], 2, 4000)?;
        check_count("grid NV", a.grid[1], 2, 4000)?;
        crate::check_evaluations("grid x max_steps", &[a.grid[0], a.grid[1], a.max_steps])?;
        Ok(map)
    }
}

/// Everything computed.
pub struct BasinResult {
    /// The map at `--gamma`.
    pub map: StepMap,
    /// Threshold at `--gamma`, if bistable.
    pub threshold: Option<Threshold>,
    /// The same threshold found by iterating starts (scan + bisection).
    pub threshold_by_iteration: Option<f64>,
    /// Steps from rest and from a few starts at `--gamma`: (v0, attractor, steps).
    pub convergence: Vec<(f64, f64, Option<usize>)>,
    /// Thresholds along the gamma axis of the picture.
    pub thresholds: Vec<Threshold>,
    /// Picture rows.
    pub gammas: Vec<f64>,
    /// Picture columns.
    pub v0s: Vec<f64>,
    /// Cells.
    pub cells: Vec<BasinCell>,
    /// Speed separating slow from fast fixed points (the lower fold's).
    pub split_speed: f64,
}

/// The speed of the fold where the slow gait ends (the lowest fold speed of the walking family).
pub fn split_speed(map: &StepMap, gamma_max: f64) -> Result<f64> {
    let d = bifurcation_diagram(
        &map.with_gamma(0.0),
        &DiagramSettings {
            max_period: 1,
            ..DiagramSettings::gamma(gamma_max.max(0.5), 3.0)
        },
    )?;
    Ok(d.special_of(SpecialKind::Fold)
        .iter()
        .filter(|s| s.point.period == 1)
        .map(|s| s.point.v)
        .fold(f64::NAN, f64::min)
        .max(-1.0))
}

/// Computes the basins, the threshold and the convergence times (docs/model.md section 1).
pub fn run(a: &BasinsSettings) -> Result<BasinResult> {
    let map = a.validate()?;
    let threshold = fast_gait_threshold(&map, 3.5);
    let threshold_by_iteration =
        threshold.and_then(|t| smallest_fast_start(&map, &t, t.fast, 2000, 1e-12));
    let mut convergence = Vec::new();
    let starts = [0.0, threshold.map_or(0.5, |t| t.unstable + 0.01), 2.4];
    for v0 in starts {
        let end = *map.iterate(v0, a.max_steps).last().unwrap_or(&v0);
        convergence.push((
            v0,
            end,
            steps_to_converge(&map, v0, end, a.tol, a.max_steps),
        ));
    }
    let gammas = linspace(a.gamma_range[0], a.gamma_range[1], a.grid[0]);
    let v0s = linspace(a.v0_range[0], a.v0_range[1], a.grid[1]);
    let thresholds: Vec<Threshold> = linspace(a.gamma_range[0], a.gamma_range[1], 300)
        .iter()
        .filter_map(|&g| fast_gait_threshold(&map.with_gamma(g), 3.5))
        .collect();
    let split = split_speed(&map, a.gamma_range[1])?;
    let settings = BasinSettings {
        max_steps: a.max_steps,
        tol: a.tol,
        split_speed: split,
    };
    let cells = basin_grid(&map, &gammas, &v0s, &settings);
    crate::stop_point("basins")?;
    Ok(BasinResult {
        map,
        threshold,
        threshold_by_iteration,
        convergence,
        thresholds,
        gammas,
        v0s,
        cells,
        split_speed: split,
    })
}
