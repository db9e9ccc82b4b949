//! The orbit diagram: the attractor after a transient over gamma, the largest Lyapunov exponent
//! beside it, and the period-doubling cascade past the paper's period doubling.

use crate::map::{MapSettings, GAMMA_MAX};
use crate::{check_count, check_interval, check_range, input, Progress, Result};
use benthic_analysis::continuation::SpecialPoint;
use benthic_analysis::grid::linspace;
use benthic_analysis::orbit_diagram::{
    cascade, orbit_diagram, summarize, AttractorSettings, OrbitColumn, OrbitSummary,
};
use benthic_model::map::StepMap;
use serde::{Deserialize, Serialize};

/// The most attractor points one diagram keeps (columns x samples; 8 bytes each).
pub const MAX_POINTS: usize = 20_000_000;

/// The gamma columns and how each is sampled.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct OrbitDiagramSettings {
    /// The map.
    #[serde(flatten)]
    pub map: MapSettings,
    /// Torque range.
    pub gamma_range: [f64; 2],
    /// Number of gamma columns.
    pub columns: usize,
    /// Initial post-impact speed of every column (2.4: the robot's flying start).
    pub v0: f64,
    /// Steps discarded before sampling.
    pub transient: usize,
    /// Steps sampled per column (points and Lyapunov average).
    pub samples: usize,
    /// Highest period followed by continuation for the cascade (power of two, up to 64).
    pub max_period: usize,
}

impl Default for OrbitDiagramSettings {
    fn default() -> Self {
        OrbitDiagramSettings {
            map: MapSettings::default(),
            gamma_range: [0.0, 1.6],
            columns: 1600,
            v0: 2.4,
            transient: 3000,
            samples: 1000,
            max_period: 32,
        }
    }
}

impl OrbitDiagramSettings {
    /// Checks every field, the memory the points need and the total work included, and returns the
    /// map.
    pub fn validate(&self) -> Result<StepMap> {
        let a = self;
        let map = a.map.map(0.0)?;
        check_interval("gamma_range", a.gamma_range, 0.0, GAMMA_MAX, 1e-9)?;
        check_count("columns", a.columns, 2, 100_000)?;
        check_range("v0", a.v0, 0.0, 1e3)?;
        check_count("transient", a.transient, 0, 10_000_000)?;
        check_count("samples", a.samples, 16, 1_000_000)?;
        let points = a.columns.saturating_mul(a.samples);
        if points > MAX_POINTS {
            return Err(input(format!(
                "invalid columns x samples = {} x {} = {points} points (about {} MB): at most {MAX_POINTS}",
                a.columns,
                a.samples,
                points / 125_000
            )));
        }
        crate::check_evaluations(
            "columns x (transient + samples)",
            &[a.columns, a.transient + a.samples],
        )?;
        if a.max_period == 0 || !a.max_period.is_power_of_two() || a.max_period > 64 {
            return Err(input(format!(
                "invalid max_period = {}: expected 1, 2, 4, ... up to 64",
                a.max_period
            )));
        }
        Ok(map)
    }
}

/// Everything computed.
pub struct OrbitResult {
    /// The map.
    pub map: StepMap,
    /// Columns.
    pub columns: Vec<OrbitColumn>,
    /// Period doublings found by continuation.
    pub cascade: Vec<SpecialPoint>,
    /// Chaos onset and windows.
    pub summary: OrbitSummary,
}

/// The orbit diagram, with no progress reports.
pub fn run(a: &OrbitDiagramSettings) -> Result<OrbitResult> {
    run_with(a, &crate::Silent)
}

/// The orbit diagram and the cascade, reporting progress (2 stages).
pub fn run_with(a: &OrbitDiagramSettings, progress: &dyn Progress) -> Result<OrbitResult> {
    let map = a.validate()?;
    progress.update(0, 2, "orbit diagram");
    let gammas = linspace(a.gamma_range[0], a.gamma_range[1], a.columns);
    let s = AttractorSettings {
        transient: a.transient,
        samples: a.samples,
        ..Default::default()
    };
    let columns = orbit_diagram(&map, &gammas, a.v0, &s);
    crate::stop_point("orbit diagram")?;
    progress.update(1, 2, "period-doubling cascade by continuation");
    let cascade = cascade(&map, a.gamma_range[1].max(0.1), 4.0, a.max_period)?;
    let summary = summarize(&columns, 1e-3, 3);
    progress.update(2, 2, "done");
    Ok(OrbitResult {
        map,
        columns,
        cascade,
        summary,
    })
}

/// One period doubling of the cascade, with the Feigenbaum ratio of successive gaps.
#[derive(Debug, Clone, Serialize)]
pub struct CascadeRow {
    pub from_period: usize,
    pub to_period: usize,
    pub gamma: f64,
    pub v: f64,
    pub multiplier: f64,
    pub feigenbaum_ratio: Option<f64>,
}

/// The main cascade of the walking family: one doubling per period, increasing gamma.
pub fn cascade_rows(c: &[SpecialPoint]) -> Vec<CascadeRow> {
    // Only the main cascade of the walking family: one doubling per period, increasing gamma.
    let mut main: Vec<&SpecialPoint> = Vec::new();
    for p in c {
        let want = main.last().map_or(1, |q| 2 * q.period);
        if p.period == want && main.last().is_none_or(|q| p.param > q.param) {
            main.push(p);
        }
    }
    (0..main.len())
        .map(|i| CascadeRow {
            from_period: main[i].period,
            to_period: 2 * main[i].period,
            gamma: main[i].param,
            v: main[i].v,
            multiplier: main[i].multiplier,
            feigenbaum_ratio: (i >= 2).then(|| {
                (main[i - 1].param - main[i - 2].param) / (main[i].param - main[i - 1].param)
            }),
        })
        .collect()
}

/// The accumulation point of the cascade, estimated geometrically from its last three doublings.
pub fn accumulation(rows: &[CascadeRow]) -> Option<f64> {
    let n = rows.len();
    if n < 3 {
        return None;
    }
    let (g1, g2, g3) = (rows[n - 3].gamma, rows[n - 2].gamma, rows[n - 1].gamma);
    let r = (g3 - g2) / (g2 - g1);
    Some(g3 + (g3 - g2) * r / (1.0 - r))
}
