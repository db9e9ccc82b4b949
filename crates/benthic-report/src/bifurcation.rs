//! The files of a bifurcation diagram: `branches.csv`, `special_points.csv`, `diagram.json` and the
//! Fig. 3 figure.

use crate::{save_figure, Result, Written};
use benthic_analysis::diagram::Diagram;
use benthic_analysis::Stability;
use benthic_figures::bifurcation::DiagramFigure;
use benthic_io::{write_csv, write_json, write_text};
use serde::Serialize;
use serde_json::{json, Value};
use std::path::Path;

/// A row of `branches.csv`.
#[derive(Serialize)]
struct BranchRow {
    branch: usize,
    period: usize,
    point: usize,
    param: f64,
    orbit_index: usize,
    v: f64,
    multiplier: f64,
    stability: Stability,
}

/// One orbit point of one branch point: a row of `branches.csv`.
pub struct OrbitPoint {
    /// Branch index.
    pub branch: usize,
    /// The branch's orbit period.
    pub period: usize,
    /// Point index along the branch.
    pub point: usize,
    /// The continuation parameter's value.
    pub param: f64,
    /// Index within the orbit.
    pub orbit_index: usize,
    /// Post-impact speed.
    pub v: f64,
    /// The orbit's multiplier.
    pub multiplier: f64,
    /// Its stability.
    pub stability: Stability,
}

/// Every orbit point of every branch point of a diagram, in file order.
pub fn orbit_points(d: &Diagram) -> impl Iterator<Item = OrbitPoint> + '_ {
    d.branches.iter().enumerate().flat_map(|(branch, b)| {
        b.points.iter().enumerate().flat_map(move |(point, p)| {
            p.orbit
                .iter()
                .enumerate()
                .map(move |(orbit_index, &v)| OrbitPoint {
                    branch,
                    period: b.period,
                    point,
                    param: p.param,
                    orbit_index,
                    v,
                    multiplier: p.multiplier,
                    stability: p.stability,
                })
        })
    })
}

/// The special points as JSON objects (`kind`, the parameter by name, `v`, `multiplier`, ...).
pub fn special_points_json(d: &Diagram) -> Vec<Value> {
    d.special_points()
        .iter()
        .map(|s| {
            let p = &s.point;
            json!({
                "kind": p.kind,
                d.parameter.name(): p.param,
                "param": p.param,
                "v": p.v,
                "orbit": p.orbit,
                "multiplier": p.multiplier,
                "period": p.period,
                "branch": s.branch,
                "param_tolerance": p.param_tolerance,
                "v_tolerance": p.v_tolerance,
            })
        })
        .collect()
}

/// Writes `branches.csv`, `special_points.csv`, `diagram.json` and the figure into `out`.
pub fn write_outputs(d: &Diagram, out: &Path, fig: &DiagramFigure) -> Result<Written> {
    let mut written = Written::default();
    let rows = orbit_points(d).map(|o| BranchRow {
        branch: o.branch,
        period: o.period,
        point: o.point,
        param: o.param,
        orbit_index: o.orbit_index,
        v: o.v,
        multiplier: o.multiplier,
        stability: o.stability,
    });
    let f = out.join("branches.csv");
    write_csv(&f, rows)?;
    written.push(f);
    let f = out.join("special_points.csv");
    let mut text = format!(
        "branch,kind,period,{},v,multiplier,param_tolerance\n",
        d.parameter.name()
    );
    for s in d.special_points() {
        text.push_str(&format!(
            "{},{},{},{},{},{},{:e}\n",
            s.branch,
            crate::serde_name(s.point.kind),
            s.point.period,
            s.point.param,
            s.point.v,
            s.point.multiplier,
            s.point.param_tolerance
        ));
    }
    write_text(&f, &text)?;
    written.push(f);
    let f = out.join("diagram.json");
    write_json(
        &f,
        &json!({
            "map": d.map,
            "parameter": d.parameter,
            "special_points": special_points_json(d),
            "branches": d.branches,
        }),
    )?;
    written.push(f);
    save_figure(
        &mut written,
        fig,
        &out.join("bifurcation"),
        benthic_figures::style::SIZE,
    )?;
    Ok(written)
}

/// The `--json` summary of a diagram: special points, and per branch its period, size, ends and
/// parameter range.
pub fn summary_json(d: &Diagram, written: &Written) -> Value {
    json!({
        "alpha0": d.map.alpha0,
        "parameter": d.parameter,
        "special_points": special_points_json(d),
        "branches": d.branches.iter().map(|b| json!({
            "period": b.period,
            "points": b.points.len(),
            "ends": b.ends,
            "param_range": [
                b.points.iter().map(|p| p.param).fold(f64::INFINITY, f64::min),
                b.points.iter().map(|p| p.param).fold(f64::NEG_INFINITY, f64::max)
            ],
        })).collect::<Vec<_>>(),
        "files": written,
    })
}

/// Writes the files of a diagram with the Fig. 3 figure drawn up to speed `v_max`.
pub fn write(d: &Diagram, out: &Path, v_max: f64) -> Result<Written> {
    write_outputs(d, out, &DiagramFigure::new(d, v_max))
}
