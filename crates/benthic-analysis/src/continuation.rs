//! Pseudo-arclength continuation of fixed points and period-`k` orbits (BifurcationKit's
//! vocabulary: a [`Branch`] of points with stability, and [`SpecialPoint`]s refined by bisection).
//!
//! Everything here works on any one-parameter family of maps through [`ContinuableMap`]
//! ([`CycleProblem`], [`fixed_point_branch`], [`follow_period_doublings`]); the step map of
//! eq. (2) is the [`StepMapFamily`], wrapped by [`OrbitProblem`] and the functions taking it.
//!
//! The unknown is `z = (v_1, ..., v_k, p)`. From a point and its unit tangent the predictor steps
//! `h` along the tangent and Newton corrects on the hyperplane normal to it, so the branch passes
//! through turning points (folds) in `p`. Between consecutive points, sign changes of the test
//! functions locate special points, which are then refined by bisection along the branch (each
//! trial point corrected back onto it) until the parameter bracket is below `1e-12`:
//!
//! | kind | defining equation |
//! |---|---|
//! | fold | multiplier `= 1` where the branch turns back in `p` |
//! | zero-cost fold | a fold at `gamma = 0`: the end of the zero-cost branch, `v = 2 alpha0 - n pi` |
//! | branch point | multiplier `= 1` without a turn |
//! | period doubling | multiplier `= -1` |
//! | kink | `cos d = 0` at a point of the orbit: the map is not smooth there |

pub use crate::orbit::{ContinuableMap, StepMapFamily};

use crate::orbit::{minimal_period, Parameter};
use crate::Stability;
use benthic_model::map::StepMap;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Settings of a continuation run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ContinuationSettings {
    /// First step length (in the `(v, p)` norm).
    pub h_init: f64,
    /// Smallest step before giving up.
    pub h_min: f64,
    /// Largest step.
    pub h_max: f64,
    /// Most points on one branch.
    pub max_points: usize,
    /// Newton tolerance on the residual.
    pub newton_tol: f64,
    /// Parameter range `[p_min, p_max]`.
    pub p_min: f64,
    /// Upper end of the parameter range.
    pub p_max: f64,
    /// Speed range `[v_min, v_max]`.
    pub v_min: f64,
    /// Upper end of the speed range.
    pub v_max: f64,
}

impl Default for ContinuationSettings {
    fn default() -> Self {
        ContinuationSettings {
            h_init: 0.005,
            h_min: 1e-10,
            h_max: 0.02,
            max_points: 50_000,
            newton_tol: 1e-13,
            p_min: 0.0,
            p_max: 1.5,
            v_min: 0.0,
            v_max: 6.0,
        }
    }
}

/// One point of a branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BranchPoint {
    /// Parameter value.
    pub param: f64,
    /// The orbit's post-impact speeds `v_1..v_k` (one for a fixed point).
    pub orbit: Vec<f64>,
    /// Multiplier of the orbit (product over its points).
    pub multiplier: f64,
    /// Stability.
    pub stability: Stability,
}

benthic_model::named_enum! {
    /// The kinds of special point.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    pub enum SpecialKind: "special point kind" {
        /// Saddle-node: the branch turns back in the parameter, multiplier 1.
        Fold = "fold",
        /// The fold at `gamma = 0` where the zero-cost gait is born (a double root).
        ZeroCostFold = "zero_cost_fold",
        /// Multiplier 1 without a turn.
        BranchPoint = "branch_point",
        /// Multiplier -1: a period-`2k` branch emanates.
        PeriodDoubling = "period_doubling",
        /// `cos d = 0` at a point of the orbit: the map is not differentiable there.
        Kink = "kink",
    }
}

impl SpecialKind {
    /// Short label for figures.
    pub fn label(self) -> &'static str {
        match self {
            SpecialKind::Fold => "SN",
            SpecialKind::ZeroCostFold => "SN₀",
            SpecialKind::BranchPoint => "BP",
            SpecialKind::PeriodDoubling => "PD",
            SpecialKind::Kink => "K",
        }
    }
}

/// A special point, refined by bisection along its branch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SpecialPoint {
    /// What it is.
    pub kind: SpecialKind,
    /// Parameter value.
    pub param: f64,
    /// Speed of the first point of the orbit (the fixed point itself for period 1).
    pub v: f64,
    /// The whole orbit.
    pub orbit: Vec<f64>,
    /// Multiplier at the point (one-sided at a kink).
    pub multiplier: f64,
    /// Period of the orbit.
    pub period: usize,
    /// Width of the final parameter bracket of the bisection.
    pub param_tolerance: f64,
    /// Width of the final speed bracket.
    pub v_tolerance: f64,
}

benthic_model::named_enum! {
    /// How a branch ended.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    pub enum BranchEnd: "branch end" {
        /// It left the parameter range.
        ParameterBound = "parameter_bound",
        /// It left the speed range.
        SpeedBound = "speed_bound",
        /// It came back to its start.
        Closed = "closed",
        /// The orbit collapsed to a lower period (it ended on a period doubling of that orbit).
        Collapsed = "collapsed",
        /// The step length fell below `h_min`.
        StepTooSmall = "step_too_small",
        /// `max_points` reached.
        MaxPoints = "max_points",
    }
}

/// A branch of fixed points or periodic orbits.
///
/// `P` labels the continuation parameter: a [`Parameter`] for the step map, `()` for the branches
/// of any other [`ContinuableMap`] (see [`Branch::with_parameter`]).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Branch<P = Parameter> {
    /// The continuation parameter.
    pub parameter: P,
    /// Period `k` of the orbits.
    pub period: usize,
    /// Points in order along the branch.
    pub points: Vec<BranchPoint>,
    /// Special points on it, in order along the branch.
    pub special_points: Vec<SpecialPoint>,
    /// How each end of the branch ended: (start, finish).
    pub ends: (BranchEnd, BranchEnd),
}

impl<P> Branch<P> {
    /// The same branch with another parameter label.
    pub fn with_parameter<Q>(self, parameter: Q) -> Branch<Q> {
        Branch {
            parameter,
            period: self.period,
            points: self.points,
            special_points: self.special_points,
            ends: self.ends,
        }
    }
}

/// The system being continued: a period-`k` orbit of any [`ContinuableMap`].
///
/// The unknown is `z = (x_1, ..., x_k, p)`; the residual is `f(x_j; p) - x_{j+1}` (indices mod `k`),
/// eq. (4) for a fixed point of the step map.
#[derive(Debug, Clone, Copy)]
pub struct CycleProblem<M> {
    /// The map.
    pub map: M,
    /// The period.
    pub period: usize,
}

impl<M: ContinuableMap> CycleProblem<M> {
    /// Period-`period` orbits of `map`.
    pub fn new(map: M, period: usize) -> Self {
        CycleProblem { map, period }
    }

    /// Residual and Jacobian `[dG/dx dG/dp]` at `z`.
    fn residual_jacobian(&self, z: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        let k = self.period;
        let (x, p) = (&z[..k], z[k]);
        let g = DVector::from_iterator(k, (0..k).map(|j| self.map.value(x[j], p) - x[(j + 1) % k]));
        let mut j = DMatrix::zeros(k, k + 1);
        for i in 0..k {
            let (mu, dp) = (self.map.d_state(x[i], p), self.map.d_param(x[i], p));
            j[(i, i)] += mu;
            j[(i, (i + 1) % k)] -= 1.0;
            j[(i, k)] = dp;
        }
        (g, j)
    }

    /// Newton on `G(z) = 0`, `normal . (z - anchor) = 0`, from `guess`.
    pub fn correct(&self, guess: &[f64], anchor: &[f64], normal: &[f64]) -> Option<Vec<f64>> {
        bordered_newton(|z| self.residual_jacobian(z), guess, anchor, normal, 16)
    }

    /// Unit tangent at `z`, oriented along `previous`.
    pub fn tangent(&self, z: &[f64], previous: &[f64]) -> Option<Vec<f64>> {
        bordered_tangent(&self.residual_jacobian(z).1, previous)
    }

    /// The branch point at `z`; its multiplier is the product of `df/dx` along the orbit (eq. 5
    /// for the `k`-th iterate of the step map).
    pub fn point(&self, z: &[f64]) -> BranchPoint {
        let k = self.period;
        let multiplier = z[..k].iter().map(|&x| self.map.d_state(x, z[k])).product();
        BranchPoint {
            param: z[k],
            orbit: z[..k].to_vec(),
            multiplier,
            stability: Stability::of(multiplier),
        }
    }

    /// Continues the orbit `z0 = (x_1..x_k, p)` in both directions from the tangent `t0`.
    pub fn continue_both_ways(
        &self,
        z0: &[f64],
        t0: &[f64],
        settings: &ContinuationSettings,
    ) -> Branch<()> {
        let fwd = trace(self, z0, t0, settings, None);
        let back_t: Vec<f64> = t0.iter().map(|x| -x).collect();
        let bwd = if fwd.end == BranchEnd::Closed {
            None
        } else {
            Some(trace(self, z0, &back_t, settings, None))
        };
        let mut zs: Vec<Vec<f64>> = Vec::new();
        let mut ts: Vec<Vec<f64>> = Vec::new();
        let start_end = match &bwd {
            Some(b) => {
                for (z, t) in b.z.iter().zip(&b.t).skip(1).rev() {
                    zs.push(z.clone());
                    ts.push(t.iter().map(|x| -x).collect());
                }
                b.end
            }
            None => BranchEnd::Closed,
        };
        zs.extend(fwd.z.iter().cloned());
        ts.extend(fwd.t.iter().cloned());
        assemble(self, zs, ts, (start_end, fwd.end))
    }

    /// Continues from `z0` in the direction `t0` only (used for branches born at a bifurcation).
    pub fn continue_one_way(
        &self,
        z0: &[f64],
        t0: &[f64],
        settings: &ContinuationSettings,
    ) -> Branch<()> {
        let tr = trace(self, z0, t0, settings, Some(settings.h_init));
        assemble(self, tr.z, tr.t, (BranchEnd::Collapsed, tr.end))
    }

    /// The period-`2k` branch born at a period doubling `pd` of this problem's period-`k` orbits.
    ///
    /// The start is the doubled orbit; the first step leaves it along the flip eigenvector
    /// `(e, -e)` with `e_{j+1} = f'(x_j) e_j`, which is orthogonal to the doubled old branch, so
    /// the corrector lands on the new one.
    pub fn period_doubled_branch(
        &self,
        pd: &SpecialPoint,
        settings: &ContinuationSettings,
    ) -> Branch<()> {
        let k = pd.period;
        let mut e = vec![1.0; k];
        for j in 1..k {
            e[j] = e[j - 1] * self.map.d_state(pd.orbit[j - 1], pd.param);
        }
        let mut z0: Vec<f64> = pd.orbit.iter().chain(pd.orbit.iter()).copied().collect();
        z0.push(pd.param);
        let mut t0: Vec<f64> = e
            .iter()
            .chain(e.iter().map(|x| -x).collect::<Vec<_>>().iter())
            .copied()
            .collect();
        t0.push(0.0);
        let n = t0.iter().map(|x| x * x).sum::<f64>().sqrt();
        t0.iter_mut().for_each(|x| *x /= n);
        let problem = CycleProblem::new(&self.map, 2 * k);
        // Leave the doubled orbit with a step large enough to be clearly off it.
        let h = settings.h_init.max(1e-3);
        let pred = axpy(&z0, h, &t0);
        let z1 = match problem.correct(&pred, &pred, &t0) {
            Some(z) => z,
            None => {
                return Branch {
                    parameter: (),
                    period: 2 * k,
                    points: vec![],
                    special_points: vec![],
                    ends: (BranchEnd::StepTooSmall, BranchEnd::StepTooSmall),
                }
            }
        };
        let t1 = problem.tangent(&z1, &t0).unwrap_or(t0.clone());
        // Orient the branch away from the bifurcation.
        let away: f64 = t1
            .iter()
            .zip(z1.iter().zip(&z0))
            .map(|(t, (a, b))| t * (a - b))
            .sum();
        let t1: Vec<f64> = if away < 0.0 {
            t1.iter().map(|x| -x).collect()
        } else {
            t1
        };
        let mut branch = problem.continue_one_way(&z1, &t1, settings);
        // Prepend the bifurcation point itself so the branch starts where it is born.
        branch.points.insert(0, problem.point(&z0));
        branch
    }
}

/// The system being continued: a period-`k` orbit of the step map `map` in `parameter`
/// (the [`CycleProblem`] of the [`StepMapFamily`]).
#[derive(Debug, Clone, Copy)]
pub struct OrbitProblem {
    /// The map (its value of `parameter` is overridden by `z`).
    pub map: StepMap,
    /// The continuation parameter.
    pub parameter: Parameter,
    /// The period.
    pub period: usize,
}

impl OrbitProblem {
    /// The step map as a family in the continuation parameter.
    pub fn family(&self) -> StepMapFamily {
        StepMapFamily {
            map: self.map,
            parameter: self.parameter,
        }
    }

    /// The generic problem this one is.
    pub fn cycles(&self) -> CycleProblem<StepMapFamily> {
        CycleProblem::new(self.family(), self.period)
    }

    /// Newton on `G(z) = 0`, `normal . (z - anchor) = 0`, from `guess`.
    pub fn correct(&self, guess: &[f64], anchor: &[f64], normal: &[f64]) -> Option<Vec<f64>> {
        self.cycles().correct(guess, anchor, normal)
    }

    /// Unit tangent at `z`, oriented along `previous`.
    pub fn tangent(&self, z: &[f64], previous: &[f64]) -> Option<Vec<f64>> {
        self.cycles().tangent(z, previous)
    }

    /// The branch point at `z`.
    pub fn point(&self, z: &[f64]) -> BranchPoint {
        self.cycles().point(z)
    }

    /// A generic branch labelled with this problem's parameter; a fold at `gamma = 0` is the
    /// zero-cost fold (docs/model.md section 1), which only the step map has.
    fn label(&self, branch: Branch<()>) -> Branch {
        let mut branch = branch.with_parameter(self.parameter);
        mark_zero_cost_folds(&mut branch);
        branch
    }
}

/// Relabels the folds of a `gamma` branch that lie at `gamma = 0` as [`SpecialKind::ZeroCostFold`].
pub(crate) fn mark_zero_cost_folds(branch: &mut Branch) {
    if branch.parameter != Parameter::Gamma {
        return;
    }
    for sp in &mut branch.special_points {
        if sp.kind == SpecialKind::Fold && sp.param.abs() < 1e-9 {
            sp.kind = SpecialKind::ZeroCostFold;
        }
    }
}
/// The bordered matrix `[J; t^T]` of pseudo-arclength continuation (`J` is `n-1` by `n`).
fn bordered(j: &DMatrix<f64>, t: &[f64]) -> DMatrix<f64> {
    let n = j.ncols();
    let mut m = DMatrix::zeros(n, n);
    m.view_mut((0, 0), (n - 1, n)).copy_from(j);
    for (c, &tc) in t.iter().enumerate() {
        m[(n - 1, c)] = tc;
    }
    m
}

/// Newton on an underdetermined system `G(z) = 0` (`residual_jacobian` gives `G` and its `n-1` by
/// `n` Jacobian) bordered by the hyperplane `normal . (z - anchor) = 0`: the corrector of
/// pseudo-arclength continuation, shared by every continued system (orbits, two-parameter curves).
pub fn bordered_newton(
    residual_jacobian: impl Fn(&[f64]) -> (DVector<f64>, DMatrix<f64>),
    guess: &[f64],
    anchor: &[f64],
    normal: &[f64],
    max_iter: usize,
) -> Option<Vec<f64>> {
    let mut z = DVector::from_column_slice(guess);
    let a = DVector::from_column_slice(anchor);
    let t = DVector::from_column_slice(normal);
    let n = z.len();
    for _ in 0..max_iter {
        let (g, j) = residual_jacobian(z.as_slice());
        let res_norm = g.amax();
        if !res_norm.is_finite() {
            return None;
        }
        let mut rhs = DVector::zeros(n);
        rhs.rows_mut(0, n - 1).copy_from(&g);
        rhs[n - 1] = t.dot(&(&z - &a));
        let dz = bordered(&j, normal).lu().solve(&rhs)?;
        z -= &dz;
        let small_step =
            dz.amax() < 1e-15 * (1.0 + z.amax()) || (res_norm < 1e-13 && dz.amax() < 1e-11);
        if small_step && residual_jacobian(z.as_slice()).0.amax() < 1e-11 {
            return Some(z.as_slice().to_vec());
        }
    }
    (residual_jacobian(z.as_slice()).0.amax() < 1e-12).then(|| z.as_slice().to_vec())
}

/// The unit null vector of the Jacobian `j` (`n-1` by `n`), oriented along `previous`.
pub fn bordered_tangent(j: &DMatrix<f64>, previous: &[f64]) -> Option<Vec<f64>> {
    let n = j.ncols();
    let mut rhs = DVector::zeros(n);
    rhs[n - 1] = 1.0;
    let t = bordered(j, previous).lu().solve(&rhs)?.normalize();
    t.iter()
        .all(|x| x.is_finite())
        .then(|| t.as_slice().to_vec())
}

/// `a + h t`.
pub(crate) fn axpy(a: &[f64], h: f64, t: &[f64]) -> Vec<f64> {
    a.iter().zip(t).map(|(x, y)| x + h * y).collect()
}

/// Euclidean distance.
pub(crate) fn dist(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// A traced curve: points and unit tangents.
struct Trace {
    z: Vec<Vec<f64>>,
    t: Vec<Vec<f64>>,
    end: BranchEnd,
}

fn trace<M: ContinuableMap>(
    problem: &CycleProblem<M>,
    z0: &[f64],
    t0: &[f64],
    s: &ContinuationSettings,
    first_step: Option<f64>,
) -> Trace {
    let k = problem.period;
    let mut zs = vec![z0.to_vec()];
    let mut ts = vec![t0.to_vec()];
    let mut h = first_step.unwrap_or(s.h_init);
    let end;
    loop {
        if zs.len() >= s.max_points {
            end = BranchEnd::MaxPoints;
            break;
        }
        let z = zs.last().unwrap().clone();
        let t = ts.last().unwrap().clone();
        let pred = axpy(&z, h, &t);
        let accepted = problem.correct(&pred, &pred, &t).and_then(|zn| {
            let step = dist(&zn, &z);
            let tn = problem.tangent(&zn, &t)?;
            let turn: f64 = tn.iter().zip(&t).map(|(a, b)| a * b).sum();
            // Reject steps that jumped (too far from the predictor) or turned too sharply.
            (step < 2.0 * h && turn > 0.9).then_some((zn, tn))
        });
        match accepted {
            None => {
                h *= 0.5;
                if h < s.h_min {
                    end = BranchEnd::StepTooSmall;
                    break;
                }
            }
            Some((zn, tn)) => {
                let p = zn[k];
                if p < s.p_min || p > s.p_max {
                    // Land exactly on the parameter bound.
                    let bound = if p < s.p_min { s.p_min } else { s.p_max };
                    let mut e = vec![0.0; k + 1];
                    e[k] = 1.0;
                    let frac = (bound - z[k]) / (p - z[k]);
                    let guess: Vec<f64> =
                        z.iter().zip(&zn).map(|(a, b)| a + frac * (b - a)).collect();
                    if let Some(zb) = problem.correct(&guess, &guess, &e) {
                        if zb[..k].iter().all(|&v| v >= s.v_min && v <= s.v_max)
                            && dist(&zb, &z) > 0.0
                        {
                            let tb = problem.tangent(&zb, &t).unwrap_or(t.clone());
                            zs.push(zb);
                            ts.push(tb);
                        }
                    }
                    end = BranchEnd::ParameterBound;
                    break;
                }
                if let Some(j) = zn[..k]
                    .iter()
                    .position(|&v| v < s.v_min - 1e-12 || v > s.v_max)
                {
                    // Land exactly on the speed bound crossed by coordinate j.
                    let bound = if zn[j] > s.v_max { s.v_max } else { s.v_min };
                    let mut e = vec![0.0; k + 1];
                    e[j] = 1.0;
                    let frac = (bound - z[j]) / (zn[j] - z[j]);
                    let mut guess: Vec<f64> =
                        z.iter().zip(&zn).map(|(a, b)| a + frac * (b - a)).collect();
                    guess[j] = bound;
                    if let Some(zb) = problem.correct(&guess, &guess, &e) {
                        let inside = zb[k] >= s.p_min && zb[k] <= s.p_max;
                        if inside && dist(&zb, &z) > 0.0 {
                            let tb = problem.tangent(&zb, &t).unwrap_or(t.clone());
                            zs.push(zb);
                            ts.push(tb);
                        }
                    }
                    end = BranchEnd::SpeedBound;
                    break;
                }
                if k > 1 && minimal_period(&zn[..k], 1e-7) < k {
                    end = BranchEnd::Collapsed;
                    break;
                }
                let closed = zs.len() > 10 && dist(&zn, z0) < 0.75 * h;
                zs.push(zn);
                ts.push(tn);
                if closed {
                    zs.push(z0.to_vec());
                    ts.push(t0.to_vec());
                    end = BranchEnd::Closed;
                    break;
                }
                h = (h * 1.5).min(s.h_max);
            }
        }
    }
    Trace { z: zs, t: ts, end }
}

/// Continues the period-`k` orbit `z0 = (v_1..v_k, p)` in both directions from the tangent `t0`.
pub fn continue_both_ways(
    problem: &OrbitProblem,
    z0: &[f64],
    t0: &[f64],
    settings: &ContinuationSettings,
) -> Branch {
    problem.label(problem.cycles().continue_both_ways(z0, t0, settings))
}

/// Continues from `z0` in the direction `t0` only (used for branches born at a bifurcation).
pub fn continue_one_way(
    problem: &OrbitProblem,
    z0: &[f64],
    t0: &[f64],
    settings: &ContinuationSettings,
) -> Branch {
    problem.label(problem.cycles().continue_one_way(z0, t0, settings))
}

/// The points of a branch and, between consecutive points, the special points where a test
/// function changes sign: `mu - 1` (fold or branch point), `mu + 1` (period doubling), and the
/// map's kink test at each point of the orbit.
fn assemble<M: ContinuableMap>(
    problem: &CycleProblem<M>,
    zs: Vec<Vec<f64>>,
    ts: Vec<Vec<f64>>,
    ends: (BranchEnd, BranchEnd),
) -> Branch<()> {
    let k = problem.period;
    let points: Vec<BranchPoint> = zs.iter().map(|z| problem.point(z)).collect();
    let kink = |z: &[f64], j: usize| problem.map.kink_test(z[j], z[k]);
    let mut special = Vec::new();
    for i in 1..zs.len() {
        let (a, b) = (&points[i - 1], &points[i]);
        let (za, zb) = (&zs[i - 1], &zs[i]);
        if dist(za, zb) == 0.0 {
            continue;
        }
        let refine =
            |kind, test: &dyn Fn(&[f64]) -> f64| refine_on_segment(problem, za, zb, kind, test);
        if (a.multiplier - 1.0).signum() != (b.multiplier - 1.0).signum() {
            // A fold turns back in the parameter; a branch point crosses multiplier 1 without.
            let turned = ts[i - 1][k].signum() != ts[i][k].signum();
            let kind = if turned {
                SpecialKind::Fold
            } else {
                SpecialKind::BranchPoint
            };
            if let Some(sp) = refine(kind, &|z| problem.point(z).multiplier - 1.0) {
                special.push(sp);
            }
        }
        if (a.multiplier + 1.0).signum() != (b.multiplier + 1.0).signum() {
            if let Some(sp) = refine(SpecialKind::PeriodDoubling, &|z| {
                problem.point(z).multiplier + 1.0
            }) {
                special.push(sp);
            }
        }
        for j in 0..k {
            if let (Some(ca), Some(cb)) = (kink(za, j), kink(zb, j)) {
                if ca.signum() != cb.signum() {
                    let test = |z: &[f64]| kink(z, j).unwrap_or(f64::NAN);
                    if let Some(sp) = refine(SpecialKind::Kink, &test) {
                        special.push(sp);
                    }
                }
            }
        }
    }
    Branch {
        parameter: (),
        period: k,
        points,
        special_points: special,
        ends,
    }
}

/// Bisection along the branch between `za` and `zb` on the sign of `test`.
fn refine_on_segment<M: ContinuableMap>(
    problem: &CycleProblem<M>,
    za: &[f64],
    zb: &[f64],
    kind: SpecialKind,
    test: &dyn Fn(&[f64]) -> f64,
) -> Option<SpecialPoint> {
    let k = problem.period;
    let chord: Vec<f64> = zb.iter().zip(za).map(|(b, a)| b - a).collect();
    let on_branch = |sigma: f64, from: &[f64]| -> Option<Vec<f64>> {
        let anchor = axpy(za, sigma, &chord);
        problem.correct(from, &anchor, &chord)
    };
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let (mut z_lo, mut z_hi) = (za.to_vec(), zb.to_vec());
    let f_lo = test(za);
    if test(zb) == 0.0 {
        return Some(special_at(problem, zb, kind, 0.0, 0.0));
    }
    for _ in 0..200 {
        let dp = (z_hi[k] - z_lo[k]).abs();
        let dv = (z_hi[0] - z_lo[0]).abs();
        if (dp < 1e-13 && dv < 1e-12) || hi - lo < 1e-16 {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let guess: Vec<f64> = z_lo.iter().zip(&z_hi).map(|(a, b)| 0.5 * (a + b)).collect();
        let zm = on_branch(mid, &guess)?;
        let fm = test(&zm);
        if fm == 0.0 {
            return Some(special_at(problem, &zm, kind, 0.0, 0.0));
        }
        if fm.signum() == f_lo.signum() {
            lo = mid;
            z_lo = zm;
        } else {
            hi = mid;
            z_hi = zm;
        }
    }
    let zm: Vec<f64> = z_lo.iter().zip(&z_hi).map(|(a, b)| 0.5 * (a + b)).collect();
    let zm = on_branch(0.5 * (lo + hi), &zm).unwrap_or(zm);
    Some(special_at(
        problem,
        &zm,
        kind,
        (z_hi[k] - z_lo[k]).abs(),
        (z_hi[0] - z_lo[0]).abs(),
    ))
}

fn special_at<M: ContinuableMap>(
    problem: &CycleProblem<M>,
    z: &[f64],
    kind: SpecialKind,
    param_tolerance: f64,
    v_tolerance: f64,
) -> SpecialPoint {
    let p = problem.point(z);
    SpecialPoint {
        kind,
        param: p.param,
        v: p.orbit[0],
        orbit: p.orbit.clone(),
        multiplier: p.multiplier,
        period: problem.period,
        param_tolerance,
        v_tolerance,
    }
}

/// The unit tangent of a fixed-point branch at `(v, p)`: the null vector of `[P_v - 1, P_p]`.
pub fn fixed_point_tangent(problem: &OrbitProblem, v: f64, p: f64) -> Vec<f64> {
    fixed_point_tangent_of(&problem.family(), v, p)
}

/// The unit tangent of the fixed-point branch of any [`ContinuableMap`] at `(x, p)`: the null
/// vector of `[f_x - 1, f_p]`, in the direction of increasing parameter.
pub fn fixed_point_tangent_of<M: ContinuableMap>(map: &M, x: f64, p: f64) -> Vec<f64> {
    let fv = map.d_state(x, p) - 1.0;
    let fp = map.d_param(x, p);
    let n = fv.hypot(fp);
    let (tv, tp) = (fp / n, -fv / n);
    if tp < 0.0 || (tp == 0.0 && tv < 0.0) {
        vec![-tv, -tp]
    } else {
        vec![tv, tp]
    }
}

/// The fixed-point branch of `map` through the fixed point `x` at parameter `p`, continued both
/// ways, with its folds, branch points, period doublings and kinks.
pub fn fixed_point_branch<M: ContinuableMap>(
    map: &M,
    x: f64,
    p: f64,
    settings: &ContinuationSettings,
) -> Branch<()> {
    let t0 = fixed_point_tangent_of(map, x, p);
    CycleProblem::new(map, 1).continue_both_ways(&[x, p], &t0, settings)
}

/// The period-`2k` branch born at a period doubling of a period-`k` orbit
/// (see [`CycleProblem::period_doubled_branch`]).
pub fn period_doubled_branch(
    base: &OrbitProblem,
    pd: &SpecialPoint,
    settings: &ContinuationSettings,
) -> Branch {
    base.label(base.cycles().period_doubled_branch(pd, settings))
}

/// Follows the period-doubling cascade: the period-`2k` branches born at every period doubling
/// of `branches`, then theirs, up to period `max_period`, appended to `branches` (labelled like
/// the branch they are born on). A branch that joins two period doublings is traced once.
pub fn follow_period_doublings<M: ContinuableMap, P: Clone>(
    map: &M,
    branches: &mut Vec<Branch<P>>,
    max_period: usize,
    settings: &ContinuationSettings,
) {
    let mut frontier: Vec<usize> = (0..branches.len()).collect();
    while !frontier.is_empty() {
        let mut next = Vec::new();
        for &bi in &frontier {
            let period = branches[bi].period;
            if 2 * period > max_period {
                continue;
            }
            let pds: Vec<SpecialPoint> = branches[bi]
                .special_points
                .iter()
                .filter(|p| p.kind == SpecialKind::PeriodDoubling)
                .cloned()
                .collect();
            for pd in pds {
                let seen = branches.iter().any(|b| {
                    b.period == 2 * period
                        && b.points.last().is_some_and(|q| {
                            (q.param - pd.param).abs() < 1e-6 && (q.orbit[0] - pd.v).abs() < 1e-3
                        })
                });
                if seen {
                    continue;
                }
                let b = CycleProblem::new(map, period).period_doubled_branch(&pd, settings);
                if b.points.len() > 1 {
                    next.push(branches.len());
                    let label = branches[bi].parameter.clone();
                    branches.push(b.with_parameter(label));
                }
            }
        }
        frontier = next;
    }
}
#[cfg(test)]
mod tests {
    use super::*;

    fn problem(alpha0: f64) -> OrbitProblem {
        OrbitProblem {
            map: StepMap::ideal(alpha0, 0.0).unwrap(),
            parameter: Parameter::Gamma,
            period: 1,
        }
    }

    #[test]
    fn one_branch_through_both_folds() {
        let pr = problem(2.25);
        let s = ContinuationSettings::default();
        let t0 = fixed_point_tangent(&pr, 0.0, 0.0);
        let b = continue_both_ways(&pr, &[0.0, 0.0], &t0, &s);
        let kinds: Vec<SpecialKind> = b.special_points.iter().map(|p| p.kind).collect();
        assert!(kinds.contains(&SpecialKind::Fold));
        assert!(kinds.contains(&SpecialKind::ZeroCostFold));
        assert!(kinds.contains(&SpecialKind::PeriodDoubling));
        for sp in &b.special_points {
            assert!(sp.param_tolerance < 1e-10, "{sp:?}");
        }
        let zc = b
            .special_points
            .iter()
            .find(|p| p.kind == SpecialKind::ZeroCostFold)
            .unwrap();
        assert!((zc.v - (4.5 - std::f64::consts::PI)).abs() < 1e-5);
        assert!(zc.param.abs() < 1e-10);
    }
}
