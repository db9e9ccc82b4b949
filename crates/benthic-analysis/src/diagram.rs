//! The whole one-parameter bifurcation diagram (Fig. 3): every fixed-point family in the box, and
//! the period-doubled branches born on them.

use crate::continuation::{
    continue_both_ways, fixed_point_tangent, follow_period_doublings, mark_zero_cost_folds, Branch,
    ContinuationSettings, OrbitProblem, SpecialKind, SpecialPoint,
};
use crate::fixed_points::{fixed_points, SearchOptions, SPEED_MAX};
use crate::orbit::Parameter;
use crate::AnalysisError;
use benthic_model::map::StepMap;
use serde::Serialize;

/// What to compute.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DiagramSettings {
    /// The continuation parameter.
    pub parameter: Parameter,
    /// Continuation settings (ranges and steps).
    pub continuation: ContinuationSettings,
    /// Highest period to follow through period doublings (1: fixed points only, 2: Fig. 3).
    pub max_period: usize,
    /// Number of parameter values at which fixed points seed branches (isolated branches are
    /// found only if some seed lies on them).
    pub seeds: usize,
}

impl DiagramSettings {
    /// Fig. 3: `gamma` in `[0, gamma_max]`, speeds in `[0, v_max]`, period-2 branches.
    pub fn gamma(gamma_max: f64, v_max: f64) -> Self {
        DiagramSettings {
            parameter: Parameter::Gamma,
            continuation: ContinuationSettings {
                p_min: 0.0,
                p_max: gamma_max,
                v_max,
                ..Default::default()
            },
            max_period: 2,
            seeds: 16,
        }
    }

    /// Checks every setting, naming the first one out of range: a finite parameter range, speeds
    /// `0 <= v_min < v_max <= SPEED_MAX`, a period 1, 2, 4, ... up to 64, 1 to 10000 seeds, steps
    /// `0 < h_init <= h_max`, 10 to 10^7 points a branch. [`bifurcation_diagram`] calls it.
    pub fn validate(&self) -> Result<(), AnalysisError> {
        let c = &self.continuation;
        let invalid = |name, value: f64, allowed| Err(AnalysisError::invalid(name, value, allowed));
        if !c.p_min.is_finite() {
            return invalid("p_min", c.p_min, "a finite number");
        }
        if !(c.p_max.is_finite() && c.p_max > c.p_min) {
            return invalid("p_max", c.p_max, "a finite number above p_min");
        }
        // -1e308 to 1e308: each end finite, the width not (the seeds came out as NaN parameters).
        if !(c.p_max - c.p_min).is_finite() {
            return Err(AnalysisError::invalid(
                "p_max",
                c.p_max,
                &format!(
                    "a number above p_min = {} by a finite width",
                    benthic_model::show(c.p_min)
                ),
            ));
        }
        if !(c.v_min.is_finite() && c.v_min >= 0.0) {
            return invalid("v_min", c.v_min, "a finite speed >= 0");
        }
        if !(c.v_max.is_finite() && c.v_max > c.v_min && c.v_max <= SPEED_MAX) {
            return invalid(
                "v_max",
                c.v_max,
                &format!("a speed above v_min, at most {SPEED_MAX}"),
            );
        }
        let p = self.max_period;
        if p == 0 || !p.is_power_of_two() || p > 64 {
            return invalid("max_period", p as f64, "1, 2, 4, ... up to 64");
        }
        if !(1..=10_000).contains(&self.seeds) {
            return invalid("seeds", self.seeds as f64, "1 to 10000");
        }
        if !(c.h_init.is_finite() && c.h_init > 0.0) {
            return invalid("h_init", c.h_init, "a finite step > 0");
        }
        if !(c.h_max.is_finite() && c.h_max >= c.h_init) {
            return invalid("h_max", c.h_max, "a finite step >= h_init");
        }
        if !(10..=10_000_000).contains(&c.max_points) {
            return invalid("max_points", c.max_points as f64, "10 to 10000000");
        }
        Ok(())
    }
}

/// A bifurcation diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Diagram {
    /// The map at the base parameters (its value of the continuation parameter is irrelevant).
    pub map: StepMap,
    /// The continuation parameter.
    pub parameter: Parameter,
    /// All branches: fixed points first, then period-doubled ones.
    pub branches: Vec<Branch>,
}

/// A special point with the index of its branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct LocatedSpecialPoint {
    /// Index into [`Diagram::branches`].
    pub branch: usize,
    /// The point.
    #[serde(flatten)]
    pub point: SpecialPoint,
}

impl Diagram {
    /// Every special point, in branch order.
    pub fn special_points(&self) -> Vec<LocatedSpecialPoint> {
        self.branches
            .iter()
            .enumerate()
            .flat_map(|(i, b)| {
                b.special_points.iter().map(move |p| LocatedSpecialPoint {
                    branch: i,
                    point: p.clone(),
                })
            })
            .collect()
    }

    /// Special points of one kind.
    pub fn special_of(&self, kind: SpecialKind) -> Vec<LocatedSpecialPoint> {
        self.special_points()
            .into_iter()
            .filter(|p| p.point.kind == kind)
            .collect()
    }
}

/// Whether the fixed point `(p, v)` lies on a traced period-1 branch: the nearest point of the
/// branch's polyline, corrected back onto the curve at parameter `p`, lands on `v`.
fn lies_on_branch(problem: &OrbitProblem, branch: &Branch, p: f64, v: f64) -> bool {
    let (d, guess) = nearest_on_branch(branch, p, v);
    if d > 0.1 {
        return false;
    }
    let z = [guess, p];
    match problem.correct(&z, &z, &[0.0, 1.0]) {
        Some(c) => (c[0] - v).abs() < 1e-7 * (1.0 + v.abs()),
        None => false,
    }
}

/// Distance from `(p, v)` to the polyline of a period-1 branch, and the speed of the nearest point.
fn nearest_on_branch(branch: &Branch, p: f64, v: f64) -> (f64, f64) {
    let mut best = (f64::INFINITY, v);
    for w in branch.points.windows(2) {
        let (a, b) = ((w[0].param, w[0].orbit[0]), (w[1].param, w[1].orbit[0]));
        let (dx, dy) = (b.0 - a.0, b.1 - a.1);
        let l2 = dx * dx + dy * dy;
        let t = if l2 > 0.0 {
            (((p - a.0) * dx + (v - a.1) * dy) / l2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        let (x, y) = (a.0 + t * dx, a.1 + t * dy);
        let d = (x - p).hypot(y - v);
        if d < best.0 {
            best = (d, y);
        }
    }
    best
}

/// Simple roots of `P(v) - v` in `[lo, hi]` found as sign changes on `n` cells.
fn bracketed_roots(map: &StepMap, lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let f = |v: f64| map.next(v) - v;
    let h = (hi - lo) / n as f64;
    let mut out = Vec::new();
    let mut a = lo;
    let mut fa = f(a);
    for i in 1..=n {
        let b = lo + i as f64 * h;
        let fb = f(b);
        if (fa < 0.0) != (fb < 0.0) {
            out.push(crate::roots::bisect_root(f, a, b, 1e-14));
        }
        a = b;
        fa = fb;
    }
    out
}

/// Computes the diagram of `map` in `settings.parameter`.
///
/// ```
/// use benthic_analysis::diagram::{bifurcation_diagram, DiagramSettings};
/// use benthic_analysis::continuation::SpecialKind;
/// use benthic_model::map::StepMap;
/// let d = bifurcation_diagram(&StepMap::ideal(2.25, 0.0).unwrap(), &DiagramSettings::gamma(1.0, 3.0)).unwrap();
/// let fold = &d.special_of(SpecialKind::Fold)[0].point;
/// assert!((fold.param - 0.2).abs() < 0.03); // "for gamma <= 0.2 two solution branches coexist"
/// ```
pub fn bifurcation_diagram(
    map: &StepMap,
    settings: &DiagramSettings,
) -> Result<Diagram, AnalysisError> {
    settings.validate()?;
    let c = settings.continuation;
    let param = settings.parameter;
    let base = OrbitProblem {
        map: *map,
        parameter: param,
        period: 1,
    };
    let mut branches: Vec<Branch> = Vec::new();
    let seeds = settings.seeds.max(1);
    // Seeds at evenly spaced parameter values, both ends included, so that branches entering the
    // box through its speed bounds are caught too.
    for s in 0..=seeds {
        let p = c.p_min + (c.p_max - c.p_min) * s as f64 / seeds as f64;
        let m = param.set(map, p);
        // Validate the map at the seed (e.g. alpha0 within (0, pi)).
        StepMap::new(m.alpha0, m.gamma, m.kappa, m.sweep, m.impact)?;
        // The first seed gets the full search (double roots such as the gamma = 0 zero-cost
        // gaits live on the boundary); later seeds only need the simple roots a scan brackets.
        let fps: Vec<f64> = if s == 0 {
            fixed_points(
                &m,
                SearchOptions {
                    v_min: c.v_min,
                    v_max: c.v_max,
                    samples: 1500,
                },
            )
            .iter()
            .map(|f| f.v)
            .collect()
        } else {
            bracketed_roots(&m, c.v_min, c.v_max, 1500)
        };
        for v in fps {
            if branches
                .iter()
                .any(|b| b.period == 1 && lies_on_branch(&base, b, p, v))
            {
                continue;
            }
            let t0 = fixed_point_tangent(&base, v, p);
            let b = continue_both_ways(&base, &[v, p], &t0, &c);
            if b.points.len() > 1 {
                branches.push(b);
            }
        }
    }
    // Period-doubled branches, period by period: the same cascade as for any continuable map.
    let first_doubled = branches.len();
    follow_period_doublings(&base.family(), &mut branches, settings.max_period, &c);
    branches[first_doubled..]
        .iter_mut()
        .for_each(mark_zero_cost_folds);
    Ok(Diagram {
        map: *map,
        parameter: param,
        branches,
    })
}

#[cfg(test)]
mod tests {
    use super::DiagramSettings;

    /// Each setting out of range is refused by name (before any continuation), and the defaults
    /// pass.
    #[test]
    fn settings_out_of_range_are_refused_by_name() {
        type Case = (&'static str, fn(&mut DiagramSettings));
        let cases: [Case; 10] = [
            ("p_min", |s| s.continuation.p_min = f64::NAN),
            ("p_max", |s| s.continuation.p_max = s.continuation.p_min),
            ("p_max", |s| {
                s.continuation.p_min = -1e308;
                s.continuation.p_max = 1e308;
            }),
            ("v_min", |s| s.continuation.v_min = -1.0),
            ("v_max", |s| s.continuation.v_max = 1e300),
            ("max_period", |s| s.max_period = 3),
            ("seeds", |s| s.seeds = 0),
            ("h_init", |s| s.continuation.h_init = f64::NAN),
            ("h_max", |s| {
                s.continuation.h_max = s.continuation.h_init / 2.0
            }),
            ("max_points", |s| s.continuation.max_points = usize::MAX),
        ];
        for (name, set) in cases {
            let mut s = DiagramSettings::gamma(1.2, 3.0);
            set(&mut s);
            let e = s.validate().unwrap_err().to_string();
            assert!(e.contains(&format!("invalid {name} = ")), "{name}: {e}");
        }
        DiagramSettings::gamma(1.2, 3.0).validate().unwrap();
    }
}
