//! The files of a two-parameter study: `curves.csv`, `regime.csv` (the second parameter's column
//! named after it), `two_param.json` and the figure.

use crate::{save_figure, Result, Written};
use benthic_analysis::regime::{Regime, RegimeCell};
use benthic_analysis::two_param::CurveKind;
use benthic_figures::two_param::RegimeFigure;
use benthic_io::write_json;
use benthic_tasks::two_param::TwoParam;
use serde::Serialize;
use serde_json::json;
use std::path::Path;

#[derive(Serialize)]
struct CurveRow {
    curve: usize,
    kind: CurveKind,
    period: usize,
    gamma: f64,
    second: f64,
    orbit_index: usize,
    v: f64,
}

#[derive(Serialize)]
struct RegimeRow {
    gamma: f64,
    second: f64,
    fixed_points: u8,
    stable_fixed_points: u8,
    period: u8,
    regime: String,
}

/// A regime's name in files.
pub fn regime_name(r: Regime) -> String {
    match r {
        Regime::Bistable => "bistable".into(),
        Regime::FixedPoint => "fixed_point".into(),
        Regime::Periodic(k) => format!("period_{k}"),
        Regime::Aperiodic => "aperiodic".into(),
    }
}

/// Cusp events of all curves, as JSON.
pub fn events_json(t: &TwoParam) -> Vec<serde_json::Value> {
    t.curves
        .iter()
        .enumerate()
        .flat_map(|(i, c)| {
            c.events.iter().map(move |e| {
                json!({"curve": i, "kind": e.kind, "curve_kind": c.kind, "period": c.period,
                       "gamma": e.a, "second": e.b, "v": e.orbit[0]})
            })
        })
        .collect()
}

/// Writes CSV, JSON and the figure.
pub fn write_outputs(t: &TwoParam, out: &Path) -> Result<Written> {
    let mut w = Written::default();
    let name = t.second.name();
    let mut rows = Vec::new();
    for (i, c) in t.curves.iter().enumerate() {
        for p in &c.points {
            for (j, &v) in p.orbit.iter().enumerate() {
                rows.push(CurveRow {
                    curve: i,
                    kind: c.kind,
                    period: c.period,
                    gamma: p.a,
                    second: p.b,
                    orbit_index: j,
                    v,
                });
            }
        }
    }
    let f = out.join("curves.csv");
    write_csv_named(&f, rows, name)?;
    w.push(f);
    let f = out.join("regime.csv");
    let rows = t.cells.iter().enumerate().map(|(i, c)| RegimeRow {
        gamma: t.xs[i % t.xs.len()],
        second: t.ys[i / t.xs.len()],
        fixed_points: c.fixed_points,
        stable_fixed_points: c.stable_fixed_points,
        period: c.period,
        regime: regime_name(c.regime()),
    });
    write_csv_named(&f, rows, name)?;
    w.push(f);
    let f = out.join("two_param.json");
    write_json(
        &f,
        &json!({
            "map": t.map,
            "second_parameter": t.second,
            "events": events_json(t),
            "curves": t.curves.iter().map(|c| json!({"kind": c.kind, "period": c.period, "points": c.points.len(),
                "gamma_range": [c.points.iter().map(|p| p.a).fold(f64::INFINITY, f64::min), c.points.iter().map(|p| p.a).fold(f64::NEG_INFINITY, f64::max)],
                "second_range": [c.points.iter().map(|p| p.b).fold(f64::INFINITY, f64::min), c.points.iter().map(|p| p.b).fold(f64::NEG_INFINITY, f64::max)]})).collect::<Vec<_>>(),
            "regime_counts": regime_counts(&t.cells),
        }),
    )?;
    w.push(f);
    let fig = RegimeFigure::new(t);
    save_figure(&mut w, &fig, &out.join("two_param"), (1000, 720))?;
    Ok(w)
}

pub fn regime_counts(cells: &[RegimeCell]) -> serde_json::Value {
    let mut m = std::collections::BTreeMap::new();
    for c in cells {
        *m.entry(regime_name(c.regime())).or_insert(0usize) += 1;
    }
    json!(m)
}

/// Writes rows as CSV with the `second` column named after the plane's second parameter.
fn write_csv_named<T: Serialize>(
    f: &Path,
    rows: impl IntoIterator<Item = T>,
    name: &str,
) -> Result<()> {
    let bytes = benthic_io::csv_bytes(rows).map_err(|message| benthic_io::IoError::Serialise {
        path: f.to_path_buf(),
        message,
    })?;
    let text = String::from_utf8_lossy(&bytes);
    let (head, rest) = text.split_once('\n').unwrap_or((&text, ""));
    let head = head.replace("second", name);
    Ok(benthic_io::write_text(f, &format!("{head}\n{rest}"))?)
}

/// `benthic two-param --json` (without the file list).
pub fn summary_json(t: &TwoParam) -> serde_json::Value {
    json!({
        "map": t.map,
        "second_parameter": t.second,
        "events": events_json(t),
        "curves": t.curves.iter().map(|c| json!({"kind": c.kind, "period": c.period, "points": c.points.len()})).collect::<Vec<_>>(),
        "regime_counts": regime_counts(&t.cells),
    })
}
