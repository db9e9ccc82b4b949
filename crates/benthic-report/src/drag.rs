//! The files of Fig. S2: `branches.csv`, `drag_cases.csv` (the folds and the period doubling of each
//! drag value), `drag.json`, `critical.json` and the figure.

use crate::{save_figure, Result, Written};
use benthic_analysis::continuation::SpecialKind;
use benthic_analysis::critical::Cusp;
use benthic_analysis::Stability;
use benthic_figures::drag::PanelFigure;
use benthic_io::{write_csv, write_json};
use benthic_model::drag::DragBody;
use benthic_model::stance::SweepModel;
use benthic_tasks::drag::{CriticalDrag, DragCase, DragResult};
use serde::Serialize;
use serde_json::{json, Value};
use std::path::Path;

/// The paper's critical drag coefficient ("Around Cd ~ 1.08 the bistable region disappears").
pub use crate::paper::PAPER_CRITICAL_CD;

/// One sweep model's cusp as JSON, with the Cd of `body`.
pub fn cusp_json(sweep: SweepModel, c: &Cusp, body: &DragBody) -> Value {
    json!({
        "sweep": sweep.to_string(),
        "kappa_critical": c.kappa,
        "cd_critical": body.cd_for_kappa(c.kappa),
        "gamma_cusp": c.gamma,
        "v_cusp": c.v,
        "residual": c.residual,
        "kappa_newton_last_step": c.kappa_step,
        "kappa_by_bisection_on_fold_curve": c.kappa_bisection,
        "kappa_per_cd_implied_by_paper_cd_1.08": c.kappa / PAPER_CRITICAL_CD,
    })
}

/// The critical drag as JSON (`critical.json`).
pub fn critical_json(c: &CriticalDrag) -> Value {
    let body = &c.body;
    let (sweep, cusp) = &c.chosen;
    let mut by_sweep = serde_json::Map::new();
    for (m, k) in &c.by_sweep {
        by_sweep.insert(m.to_string(), cusp_json(*m, k, body));
    }
    json!({
        "alpha0": c.alpha0,
        "sweep": sweep.to_string(),
        "kappa_critical": cusp.kappa,
        "cd_critical": body.cd_for_kappa(cusp.kappa),
        "gamma_cusp": cusp.gamma,
        "v_cusp": cusp.v,
        "body": {"rho": body.fluid_density, "area": body.frontal_area, "mass": body.mass,
                 "leg_length": body.leg_length, "kappa_per_cd": body.kappa_per_cd()},
        "paper_cd_critical": PAPER_CRITICAL_CD,
        "by_sweep": by_sweep,
    })
}

/// Writes `critical.json` into `out`.
pub fn write_critical(c: &CriticalDrag, out: &Path) -> Result<Written> {
    let f = out.join("critical.json");
    write_json(&f, &critical_json(c))?;
    Ok(Written(vec![f]))
}

#[derive(Serialize)]
/// The summary of one drag value: where bistability is and where the period doubling is.
pub struct CaseRow {
    pub cd: f64,
    pub kappa: f64,
    pub upper_fold_gamma: Option<f64>,
    pub lower_fold_gamma: Option<f64>,
    pub bistable_width: Option<f64>,
    pub period_doubling_gamma: Option<f64>,
    pub period_doubling_v: Option<f64>,
}

pub fn case_row(c: &DragCase) -> CaseRow {
    let mut folds: Vec<f64> = c
        .diagram
        .special_points()
        .iter()
        .filter(|s| {
            s.point.period == 1
                && matches!(s.point.kind, SpecialKind::Fold | SpecialKind::ZeroCostFold)
        })
        .map(|s| s.point.param.max(0.0)) // the zero-cost fold sits at gamma = 0 to rounding
        .collect();
    folds.sort_by(f64::total_cmp);
    folds.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let pd = c
        .diagram
        .special_of(SpecialKind::PeriodDoubling)
        .into_iter()
        .filter(|s| s.point.period == 1)
        .map(|s| (s.point.param, s.point.v))
        .next();
    let (up, lo) = if folds.len() >= 2 {
        (Some(folds[0]), Some(folds[folds.len() - 1]))
    } else {
        (None, None)
    };
    CaseRow {
        cd: c.cd,
        kappa: c.kappa,
        upper_fold_gamma: up,
        lower_fold_gamma: lo,
        bistable_width: up.zip(lo).map(|(u, l)| l - u),
        period_doubling_gamma: pd.map(|p| p.0),
        period_doubling_v: pd.map(|p| p.1),
    }
}

#[derive(Serialize)]
struct BranchRow {
    cd: f64,
    kappa: f64,
    branch: usize,
    period: usize,
    point: usize,
    gamma: f64,
    orbit_index: usize,
    v: f64,
    multiplier: f64,
    stability: Stability,
}

/// Writes the Fig. S2 outputs.
pub fn write_outputs(r: &DragResult, out: &Path) -> Result<Written> {
    let cases = &r.cases;
    let mut w = Written::default();
    let rows = cases.iter().flat_map(|c| {
        crate::bifurcation::orbit_points(&c.diagram).map(move |o| BranchRow {
            cd: c.cd,
            kappa: c.kappa,
            branch: o.branch,
            period: o.period,
            point: o.point,
            gamma: o.param,
            orbit_index: o.orbit_index,
            v: o.v,
            multiplier: o.multiplier,
            stability: o.stability,
        })
    });
    let f = out.join("branches.csv");
    write_csv(&f, rows)?;
    w.push(f);
    let f = out.join("drag_cases.csv");
    write_csv(&f, cases.iter().map(case_row))?;
    w.push(f);
    let f = out.join("drag.json");
    write_json(&f, &summary_json(r))?;
    w.push(f);
    let fig = PanelFigure::of(r);
    save_figure(&mut w, &fig, &out.join("fig_s2"), fig.pixels())?;
    Ok(w)
}

/// `drag.json`, and `benthic drag --json` without the file list: the body, one row per drag
/// value, the cusp.
pub fn summary_json(r: &DragResult) -> Value {
    let critical = critical_json(&r.critical);
    json!({
        "body": critical["body"],
        "cases": r.cases.iter().map(case_row).collect::<Vec<_>>(),
        "critical": critical,
    })
}
