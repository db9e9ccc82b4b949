//! The files of an orbit diagram: `lyapunov.csv`, `orbit.csv` (at most 200 points per column),
//! `cascade.csv`, `orbit_diagram.json` and the figure.

use crate::{save_figure, Result, Written};
use benthic_figures::orbit_diagram::OrbitFigure;
use benthic_io::{write_csv, write_json};
use benthic_tasks::orbit_diagram::OrbitResult;
pub use benthic_tasks::orbit_diagram::{accumulation, cascade_rows, CascadeRow};
use serde::Serialize;
use serde_json::json;
use std::path::Path;

#[derive(Serialize)]
struct LyapRow {
    gamma: f64,
    lyapunov: f64,
    period: usize,
}

#[derive(Serialize)]
struct PointRow {
    gamma: f64,
    index: usize,
    v: f64,
}

/// JSON summary.
pub fn summary_json(r: &OrbitResult) -> serde_json::Value {
    let rows = cascade_rows(&r.cascade);
    json!({
        "map": r.map,
        "cascade": rows,
        "cascade_accumulation_estimate": accumulation(&rows),
        "feigenbaum_delta": 4.669_201_609_102_99,
        "chaos_onset_gamma": r.summary.chaos_onset,
        "chaotic_fraction_past_onset": r.summary.chaotic_fraction,
        "windows": r.summary.windows,
        "max_lyapunov": {"gamma": r.summary.max_lyapunov.0, "lyapunov": r.summary.max_lyapunov.1},
    })
}

/// Writes CSV, JSON and the figure.
pub fn write_outputs(r: &OrbitResult, out: &Path) -> Result<Written> {
    let mut w = Written::default();
    let f = out.join("lyapunov.csv");
    write_csv(
        &f,
        r.columns.iter().map(|c| LyapRow {
            gamma: c.gamma,
            lyapunov: c.attractor.lyapunov,
            period: c.attractor.period.unwrap_or(0),
        }),
    )?;
    w.push(f);
    let f = out.join("orbit.csv");
    write_csv(
        &f,
        r.columns.iter().flat_map(|c| {
            c.attractor
                .points
                .iter()
                .take(200)
                .enumerate()
                .map(move |(i, &v)| PointRow {
                    gamma: c.gamma,
                    index: i,
                    v,
                })
        }),
    )?;
    w.push(f);
    let f = out.join("cascade.csv");
    write_csv(&f, cascade_rows(&r.cascade))?;
    w.push(f);
    let f = out.join("orbit_diagram.json");
    write_json(&f, &summary_json(r))?;
    w.push(f);
    save_figure(
        &mut w,
        &OrbitFigure { r },
        &out.join("orbit_diagram"),
        (1000, 900),
    )?;
    Ok(w)
}
