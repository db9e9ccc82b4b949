//! The files of the basins: `basins.csv` (one row per grid cell), `thresholds.csv`, `basins.json`
//! and the figure.

use crate::{save_figure, Result, Written};
use benthic_analysis::basins::{Outcome, Threshold};
use benthic_figures::basins::BasinFigure;
use benthic_io::{write_csv, write_json};
use benthic_tasks::basins::BasinResult;
use serde::Serialize;
use serde_json::json;
use std::path::Path;

#[derive(Serialize)]
struct CellRow {
    gamma: f64,
    v0: f64,
    outcome: Outcome,
    period: u8,
    steps: u32,
    final_speed: f64,
}

pub fn summary_json(r: &BasinResult) -> serde_json::Value {
    json!({
        "map": r.map,
        "threshold": r.threshold,
        "threshold_by_iteration": r.threshold_by_iteration,
        "convergence": r.convergence.iter().map(|(v0, end, n)| json!({"v0": v0, "attractor_speed": end, "steps": n})).collect::<Vec<_>>(),
        "split_speed": r.split_speed,
        "bistable_gamma_range": [r.thresholds.first().map(|t| t.gamma), r.thresholds.last().map(|t| t.gamma)],
    })
}

/// Writes CSV, JSON and the figure.
pub fn write_outputs(r: &BasinResult, out: &Path) -> Result<Written> {
    let mut w = Written::default();
    let f = out.join("basins.csv");
    let nv = r.v0s.len();
    write_csv(
        &f,
        r.cells.iter().enumerate().map(|(i, c)| CellRow {
            gamma: r.gammas[i / nv],
            v0: r.v0s[i % nv],
            outcome: c.outcome,
            period: c.period,
            steps: c.steps,
            final_speed: c.final_speed,
        }),
    )?;
    w.push(f);
    let f = out.join("thresholds.csv");
    write_csv(&f, r.thresholds.iter().map(json_row))?;
    w.push(f);
    let f = out.join("basins.json");
    write_json(&f, &summary_json(r))?;
    w.push(f);
    save_figure(&mut w, &BasinFigure { r }, &out.join("basins"), (1400, 640))?;
    Ok(w)
}

#[derive(Serialize)]
struct ThresholdRow {
    gamma: f64,
    slow: f64,
    unstable: f64,
    fast: f64,
}

fn json_row(t: &Threshold) -> ThresholdRow {
    ThresholdRow {
        gamma: t.gamma,
        slow: t.slow,
        unstable: t.unstable,
        fast: t.fast,
    }
}
