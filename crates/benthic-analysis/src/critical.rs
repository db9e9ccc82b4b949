//! The critical drag at which bistability vanishes (paper: "Around Cd ~ 1.08 the bistable region
//! disappears completely", supplementary Fig. S2; docs/model.md section 4).
//!
//! With drag `kappa` the walking family has two folds in `gamma` (the upper one, at `gamma = 0`
//! when `kappa = 0`, where the fast gait is born, and the lower one where the slow gait dies);
//! between them three walking fixed points coexist. As `kappa` grows the folds approach and meet
//! in a cusp, the solution of
//!
//! `F = P(v) - v = 0`,  `F_v = P'(v) - 1 = 0`,  `F_vv = P''(v) = 0`
//!
//! in `(v, gamma, kappa)`. The cusp is found on the fold curve traced in the (`gamma`, `kappa`)
//! plane ([`crate::two_param`]) and polished by Newton on this system, whose Jacobian (third
//! derivatives of the map included) is exact with hyper-hyper-dual numbers.

use crate::continuation::SpecialKind;
use crate::diagram::{bifurcation_diagram, DiagramSettings};
use crate::orbit::Parameter;
use crate::two_param::{trace_curve, Curve, CurveKind, CurveProblem, CurveSettings, EventKind};
use crate::AnalysisError;
use benthic_model::map::{step_map_generic, StepMap};
use nalgebra::{Matrix3, Vector3};
use num_dual::HyperHyperDual64;
use serde::Serialize;

/// A cusp of the walking family in the (`gamma`, `kappa`) plane.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Cusp {
    /// Placement angle the cusp was computed for.
    pub alpha0: f64,
    /// Critical drag `kappa_c`: bistability exists for `kappa < kappa_c` only.
    pub kappa: f64,
    /// Torque at the cusp.
    pub gamma: f64,
    /// Fixed-point speed at the cusp.
    pub v: f64,
    /// `|F|, |F_v|, |F_vv|` at the returned point.
    pub residual: [f64; 3],
    /// Size of the last Newton step in `kappa` (an upper bound on the error once converged).
    pub kappa_step: f64,
    /// The cusp as located by bisection along the fold curve, before Newton (a cross-check).
    pub kappa_bisection: f64,
}

/// The values `F, F_v, F_vv` and their Jacobian in `(v, gamma, kappa)`.
fn cusp_system(map: &StepMap, v: f64) -> (Vector3<f64>, Matrix3<f64>) {
    let eval = |seed: usize| {
        let mut x = [v, map.gamma, map.kappa].map(HyperHyperDual64::from_re);
        x[0] = x[0].derivative1().derivative2();
        x[seed] = x[seed].derivative3();
        step_map_generic(x[0], x[1], map.alpha0.into(), x[2], map.sweep, map.impact)
    };
    let rows: Vec<HyperHyperDual64> = (0..3).map(eval).collect();
    let p = rows[0];
    let f = Vector3::new(p.re - v, p.eps1 - 1.0, p.eps1eps2);
    let mut j = Matrix3::zeros();
    for (c, r) in rows.iter().enumerate() {
        j[(0, c)] = r.eps3 - if c == 0 { 1.0 } else { 0.0 };
        j[(1, c)] = r.eps1eps3;
        j[(2, c)] = r.eps1eps2eps3;
    }
    (f, j)
}

/// Newton on the cusp system from `(v, gamma, kappa)`.
pub fn polish_cusp(
    map: &StepMap,
    v: f64,
    gamma: f64,
    kappa: f64,
) -> Option<(f64, f64, f64, [f64; 3], f64)> {
    let mut x = Vector3::new(v, gamma, kappa);
    let mut last = f64::INFINITY;
    for _ in 0..40 {
        let m = map.with_gamma(x[1]).with_kappa(x[2]);
        let (f, j) = cusp_system(&m, x[0]);
        let dx = j.lu().solve(&f)?;
        x -= dx;
        last = dx[2].abs();
        if dx.amax() < 1e-15 * (1.0 + x.amax()) {
            break;
        }
    }
    let m = map.with_gamma(x[1]).with_kappa(x[2]);
    let (f, _) = cusp_system(&m, x[0]);
    let res = [f[0].abs(), f[1].abs(), f[2].abs()];
    (res.iter().all(|r| *r < 1e-11) && x.iter().all(|y| y.is_finite()))
        .then_some((x[0], x[1], x[2], res, last))
}

/// The fold curve of the walking family in (`gamma`, `kappa`) traced from the fold of the drag-free
/// diagram of `map.alpha0` (the lower fold, where the slow gait dies), with its cusp events.
pub fn walking_fold_curve(
    map: &StepMap,
    kappa_max: f64,
    gamma_max: f64,
) -> Result<Curve, AnalysisError> {
    let base = map.with_kappa(0.0).with_gamma(0.0);
    let d = bifurcation_diagram(
        &base,
        &DiagramSettings {
            max_period: 1,
            ..DiagramSettings::gamma(gamma_max.min(1.5), 3.0)
        },
    )?;
    let fold = d
        .special_of(SpecialKind::Fold)
        .into_iter()
        .find(|s| s.point.period == 1 && s.point.param > 0.0)
        .ok_or_else(|| {
            AnalysisError::invalid(
                "alpha0",
                map.alpha0,
                "a placement angle whose drag-free diagram has a fold (bistability)",
            )
        })?;
    let problem = CurveProblem {
        map: base,
        params: [Parameter::Gamma, Parameter::Kappa],
        period: 1,
        kind: CurveKind::Fold,
    };
    let s = CurveSettings {
        a_range: (0.0, gamma_max),
        b_range: (0.0, kappa_max),
        v_range: (0.0, 6.0),
        h_max: 0.005,
        ..Default::default()
    };
    trace_curve(&problem, &[fold.point.v, fold.point.param, 0.0], &s).ok_or_else(|| {
        AnalysisError::invalid(
            "alpha0",
            map.alpha0,
            "a fold that can be continued in kappa",
        )
    })
}

/// The critical drag of `map` (its `alpha0`, sweep model and impact rule; its `gamma` and `kappa`
/// are ignored).
///
/// ```
/// use benthic_analysis::critical::critical_drag;
/// use benthic_model::map::StepMap;
/// let c = critical_drag(&StepMap::ideal(2.25, 0.0).unwrap()).unwrap();
/// assert!(c.kappa > 0.0 && c.kappa_step < 1e-8);
/// ```
pub fn critical_drag(map: &StepMap) -> Result<Cusp, AnalysisError> {
    let curve = walking_fold_curve(map, 5.0, 5.0)?;
    let ev = curve
        .events
        .iter()
        .find(|e| e.kind == EventKind::Cusp)
        .ok_or_else(|| {
            AnalysisError::invalid(
                "alpha0",
                map.alpha0,
                "a fold curve with a cusp for kappa <= 5",
            )
        })?;
    let (v, gamma, kappa, residual, kappa_step) =
        polish_cusp(&map.with_kappa(0.0), ev.orbit[0], ev.a, ev.b).ok_or_else(|| {
            AnalysisError::invalid("alpha0", map.alpha0, "a cusp on which Newton converges")
        })?;
    Ok(Cusp {
        alpha0: map.alpha0,
        kappa,
        gamma,
        v,
        residual,
        kappa_step,
        kappa_bisection: ev.b,
    })
}
