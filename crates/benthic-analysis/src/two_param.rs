//! Two-parameter continuation of folds and period doublings (curves of codimension-one points in a
//! parameter plane such as (`gamma`, `alpha0`) or (`gamma`, `kappa`)), with cusps detected on the
//! fold curves.
//!
//! A fold (saddle-node) of a period-`k` orbit solves the augmented system
//!
//! `P(v_j) - v_{j+1} = 0` (`j = 1..k`, indices mod `k`),  `prod_j P'(v_j) - sigma = 0`,
//!
//! with `sigma = +1`; a period doubling has `sigma = -1`. That is `k + 1` equations in the `k + 2`
//! unknowns `(v_1..v_k, a, b)`, a curve continued by pseudo-arclength as in
//! [`crate::continuation`]. The Jacobian needs the map's second derivatives `P_vv`, `P_va`,
//! `P_vb`, taken exactly with hyper-dual numbers on
//! [`benthic_model::map::step_map_generic`]. On a period-1 fold curve the cusp is where
//! `P_vv = 0`: the two folds of the walking family meet there and bistability ends; it is located
//! by bisection along the curve ([`crate::critical`] polishes it with Newton on the cusp system).

use crate::continuation::{axpy, dist};
use crate::orbit::Parameter;
use benthic_model::map::{step_map_generic, StepMap};
use benthic_model::Scalar;
use nalgebra::{DMatrix, DVector};
use num_dual::HyperDual64;
use serde::{Deserialize, Serialize};

benthic_model::named_enum! {
    /// Which codimension-one condition a curve follows.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    pub enum CurveKind: "curve kind" {
        /// Multiplier `+1`: saddle-node of a period-`k` orbit.
        Fold = "fold",
        /// Multiplier `-1`: a period-`2k` orbit is born.
        PeriodDoubling = "period_doubling",
    }
}

impl CurveKind {
    /// The multiplier the curve keeps.
    pub fn multiplier(self) -> f64 {
        match self {
            CurveKind::Fold => 1.0,
            CurveKind::PeriodDoubling => -1.0,
        }
    }

    /// Short label for figures and files.
    pub fn label(self) -> &'static str {
        match self {
            CurveKind::Fold => "SN",
            CurveKind::PeriodDoubling => "PD",
        }
    }
}

benthic_model::named_enum! {
    /// Codimension-two and non-smooth events found along a curve.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    pub enum EventKind: "event kind" {
        /// `P_vv = 0` on a period-1 fold curve: two folds meet (cusp).
        Cusp = "cusp",
        /// `cos d = 0` at a point of the orbit: the map has a kink there.
        Kink = "kink",
    }
}

/// An event on a curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurveEvent {
    /// What it is.
    pub kind: EventKind,
    /// First parameter.
    pub a: f64,
    /// Second parameter.
    pub b: f64,
    /// The orbit there.
    pub orbit: Vec<f64>,
}

/// One point of a curve.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CurvePoint {
    /// First parameter.
    pub a: f64,
    /// Second parameter.
    pub b: f64,
    /// The orbit (one speed for a fixed point).
    pub orbit: Vec<f64>,
}

/// A traced curve of folds or period doublings.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Curve {
    /// Fold or period doubling.
    pub kind: CurveKind,
    /// Period `k` of the orbit that folds or doubles.
    pub period: usize,
    /// The two parameters `(a, b)`.
    pub params: [Parameter; 2],
    /// Points in order.
    pub points: Vec<CurvePoint>,
    /// Cusps and kinks, refined by bisection.
    pub events: Vec<CurveEvent>,
}

/// Settings of a two-parameter run.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurveSettings {
    /// First step.
    pub h_init: f64,
    /// Largest step.
    pub h_max: f64,
    /// Smallest step before giving up.
    pub h_min: f64,
    /// Most points in one direction.
    pub max_points: usize,
    /// Range of the first parameter.
    pub a_range: (f64, f64),
    /// Range of the second parameter.
    pub b_range: (f64, f64),
    /// Speed range.
    pub v_range: (f64, f64),
}

impl Default for CurveSettings {
    fn default() -> Self {
        CurveSettings {
            h_init: 0.002,
            h_max: 0.01,
            h_min: 1e-10,
            max_points: 20_000,
            a_range: (0.0, 1.5),
            b_range: (0.0, 1.0),
            v_range: (0.0, 6.0),
        }
    }
}

fn index(p: Parameter) -> usize {
    match p {
        Parameter::Gamma => 0,
        Parameter::Alpha0 => 1,
        Parameter::Kappa => 2,
    }
}

/// The map with `(gamma, alpha0, kappa)` as generic scalars.
fn eval<S: Scalar>(map: &StepMap, v: S, p: [S; 3]) -> S {
    step_map_generic(v, p[0], p[1], p[2], map.sweep, map.impact)
}

/// The map's value and first and second derivatives needed by the augmented systems.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SecondPartials {
    /// `P(v)`.
    pub value: f64,
    /// `P_v`.
    pub d_v: f64,
    /// `(P_a, P_b)`.
    pub d_p: [f64; 2],
    /// `P_vv`.
    pub d_vv: f64,
    /// `(P_va, P_vb)`.
    pub d_vp: [f64; 2],
}

/// Exact `P, P_v, P_a, P_b, P_vv, P_va, P_vb` at `v` (hyper-dual numbers).
///
/// ```
/// use benthic_analysis::orbit::Parameter;
/// use benthic_analysis::two_param::second_partials;
/// use benthic_model::map::StepMap;
/// let map = StepMap::ideal(2.25, 0.3).unwrap();
/// let d = second_partials(&map, 0.8, [Parameter::Gamma, Parameter::Alpha0]);
/// // Ideal map: P = |cos d| (v + gamma), d = 2 alpha0 - v - gamma/2 - pi, here cos d > 0.
/// let dd: f64 = 4.5 - 0.8 - 0.15 - std::f64::consts::PI;
/// let pvv = 2.0 * dd.sin() - 1.1 * dd.cos();
/// assert!((d.d_vv - pvv).abs() < 1e-14);
/// ```
pub fn second_partials(map: &StepMap, v: f64, params: [Parameter; 2]) -> SecondPartials {
    let base = [map.gamma, map.alpha0, map.kappa];
    let lift = |seed: Option<usize>| -> [HyperDual64; 3] {
        let mut p = base.map(HyperDual64::from_re);
        if let Some(i) = seed {
            p[i] = p[i].derivative2();
        }
        p
    };
    let vv = eval(
        map,
        HyperDual64::from_re(v).derivative1().derivative2(),
        lift(None),
    );
    let va = eval(
        map,
        HyperDual64::from_re(v).derivative1(),
        lift(Some(index(params[0]))),
    );
    let vb = eval(
        map,
        HyperDual64::from_re(v).derivative1(),
        lift(Some(index(params[1]))),
    );
    SecondPartials {
        value: vv.re,
        d_v: vv.eps1,
        d_p: [va.eps2, vb.eps2],
        d_vv: vv.eps1eps2,
        d_vp: [va.eps1eps2, vb.eps1eps2],
    }
}

/// The augmented system of one curve.
#[derive(Debug, Clone, Copy)]
pub struct CurveProblem {
    /// The map (its values of the two parameters are overridden by the unknowns).
    pub map: StepMap,
    /// The two parameters `(a, b)`.
    pub params: [Parameter; 2],
    /// Period of the orbit.
    pub period: usize,
    /// Fold or period doubling.
    pub kind: CurveKind,
}

impl CurveProblem {
    /// The map at the parameters of `z = (v_1..v_k, a, b)`.
    pub fn map_at(&self, z: &[f64]) -> StepMap {
        let k = self.period;
        let m = self.params[0].set(&self.map, z[k]);
        self.params[1].set(&m, z[k + 1])
    }

    /// Residual (`k + 1`) and Jacobian (`(k + 1) x (k + 2)`) at `z`.
    pub fn residual_jacobian(&self, z: &[f64]) -> (DVector<f64>, DMatrix<f64>) {
        let k = self.period;
        let map = self.map_at(z);
        let d: Vec<SecondPartials> = (0..k)
            .map(|j| second_partials(&map, z[j], self.params))
            .collect();
        let mut g = DVector::zeros(k + 1);
        let mut jac = DMatrix::zeros(k + 1, k + 2);
        for j in 0..k {
            g[j] = d[j].value - z[(j + 1) % k];
            jac[(j, j)] += d[j].d_v;
            jac[(j, (j + 1) % k)] -= 1.0;
            jac[(j, k)] = d[j].d_p[0];
            jac[(j, k + 1)] = d[j].d_p[1];
        }
        let others = |j: usize| -> f64 {
            (0..k)
                .filter(|&i| i != j)
                .map(|i| d[i].d_v)
                .product::<f64>()
        };
        let product: f64 = d.iter().map(|x| x.d_v).product();
        g[k] = product - self.kind.multiplier();
        for j in 0..k {
            let o = others(j);
            jac[(k, j)] = d[j].d_vv * o;
            jac[(k, k)] += d[j].d_vp[0] * o;
            jac[(k, k + 1)] += d[j].d_vp[1] * o;
        }
        (g, jac)
    }

    /// Newton on the system plus `normal . (z - anchor) = 0`.
    pub fn correct(&self, guess: &[f64], anchor: &[f64], normal: &[f64]) -> Option<Vec<f64>> {
        crate::continuation::bordered_newton(
            |z| self.residual_jacobian(z),
            guess,
            anchor,
            normal,
            25,
        )
    }

    /// Unit tangent at `z` oriented along `previous`.
    pub fn tangent(&self, z: &[f64], previous: &[f64]) -> Option<Vec<f64>> {
        crate::continuation::bordered_tangent(&self.residual_jacobian(z).1, previous)
    }

    /// `P_vv` at the fixed point (the cusp test function of a period-1 fold curve).
    pub fn cusp_test(&self, z: &[f64]) -> f64 {
        second_partials(&self.map_at(z), z[0], self.params).d_vv
    }

    fn cos_deltas(&self, z: &[f64]) -> Vec<f64> {
        let map = self.map_at(z);
        z[..self.period]
            .iter()
            .map(|&v| map.impact_angle(v).cos())
            .collect()
    }

    fn inside(&self, z: &[f64], s: &CurveSettings) -> Option<(usize, f64)> {
        let k = self.period;
        let tol = 1e-12;
        let checks = [(k, s.a_range), (k + 1, s.b_range)];
        for (i, (lo, hi)) in checks {
            if z[i] < lo - tol {
                return Some((i, lo));
            }
            if z[i] > hi + tol {
                return Some((i, hi));
            }
        }
        None
    }
}

fn trace_one_way(
    problem: &CurveProblem,
    z0: &[f64],
    t0: &[f64],
    s: &CurveSettings,
) -> Vec<Vec<f64>> {
    let k = problem.period;
    let mut zs = vec![z0.to_vec()];
    let mut t = t0.to_vec();
    let mut h = s.h_init;
    while zs.len() < s.max_points {
        let z = zs.last().unwrap().clone();
        let pred = axpy(&z, h, &t);
        let accepted = problem.correct(&pred, &pred, &t).and_then(|zn| {
            let tn = problem.tangent(&zn, &t)?;
            let turn: f64 = tn.iter().zip(&t).map(|(a, b)| a * b).sum();
            (dist(&zn, &z) < 2.0 * h && turn > 0.95).then_some((zn, tn))
        });
        let Some((zn, tn)) = accepted else {
            h *= 0.5;
            if h < s.h_min {
                break;
            }
            continue;
        };
        if let Some((i, bound)) = problem.inside(&zn, s) {
            // Land on the bound of the parameter that left the box.
            let frac = (bound - z[i]) / (zn[i] - z[i]);
            let guess: Vec<f64> = z.iter().zip(&zn).map(|(a, b)| a + frac * (b - a)).collect();
            let mut e = vec![0.0; k + 2];
            e[i] = 1.0;
            if let Some(zb) = problem.correct(&guess, &guess, &e) {
                if problem.inside(&zb, s).is_none() && dist(&zb, &z) < 2.0 * h {
                    zs.push(zb);
                }
            }
            break;
        }
        if zn[..k]
            .iter()
            .any(|&v| v < s.v_range.0 - 1e-12 || v > s.v_range.1)
        {
            break;
        }
        let closed = zs.len() > 10 && dist(&zn, z0) < 0.75 * h;
        zs.push(zn);
        t = tn;
        if closed {
            zs.push(z0.to_vec());
            break;
        }
        h = (h * 1.5).min(s.h_max);
    }
    zs
}

/// Bisection along the curve between `za` and `zb` on the sign of `test`.
fn refine(
    problem: &CurveProblem,
    za: &[f64],
    zb: &[f64],
    test: &dyn Fn(&[f64]) -> f64,
) -> Option<Vec<f64>> {
    let chord: Vec<f64> = zb.iter().zip(za).map(|(b, a)| b - a).collect();
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    let (mut z_lo, mut z_hi) = (za.to_vec(), zb.to_vec());
    let f_lo = test(za);
    for _ in 0..200 {
        if dist(&z_lo, &z_hi) < 1e-14 || hi - lo < 1e-16 {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let guess: Vec<f64> = z_lo.iter().zip(&z_hi).map(|(a, b)| 0.5 * (a + b)).collect();
        let zm = problem.correct(&guess, &axpy(za, mid, &chord), &chord)?;
        let fm = test(&zm);
        if fm == 0.0 {
            return Some(zm);
        }
        if fm.signum() == f_lo.signum() {
            lo = mid;
            z_lo = zm;
        } else {
            hi = mid;
            z_hi = zm;
        }
    }
    Some(z_lo.iter().zip(&z_hi).map(|(a, b)| 0.5 * (a + b)).collect())
}

/// Traces the curve through `z0 = (v_1..v_k, a, b)` (a point of it) in both directions.
///
/// ```
/// use benthic_analysis::orbit::Parameter;
/// use benthic_analysis::two_param::{trace_curve, CurveKind, CurveProblem, CurveSettings};
/// use benthic_model::map::StepMap;
/// // The fold of Fig. 3 (alpha0 = 2.25) continued in (gamma, alpha0).
/// let problem = CurveProblem {
///     map: StepMap::ideal(2.25, 0.0).unwrap(),
///     params: [Parameter::Gamma, Parameter::Alpha0],
///     period: 1,
///     kind: CurveKind::Fold,
/// };
/// let mut s = CurveSettings::default();
/// s.b_range = (2.0, 2.5);
/// let c = trace_curve(&problem, &[0.3, 0.216, 2.25], &s).unwrap();
/// assert!(c.points.len() > 10);
/// ```
pub fn trace_curve(problem: &CurveProblem, z0: &[f64], s: &CurveSettings) -> Option<Curve> {
    let k = problem.period;
    let mut e = vec![0.0; k + 2];
    e[k + 1] = 1.0;
    // Put the start on the curve at its own value of the second parameter.
    let z0 = problem.correct(z0, z0, &e)?;
    let t0 = problem.tangent(&z0, &e).or_else(|| {
        let mut ea = vec![0.0; k + 2];
        ea[k] = 1.0;
        problem.tangent(&z0, &ea)
    })?;
    let fwd = trace_one_way(problem, &z0, &t0, s);
    let back: Vec<f64> = t0.iter().map(|x| -x).collect();
    let closed = fwd.len() > 2 && dist(fwd.last().unwrap(), &z0) == 0.0;
    let mut zs: Vec<Vec<f64>> = Vec::new();
    if !closed {
        let bwd = trace_one_way(problem, &z0, &back, s);
        zs.extend(bwd.into_iter().skip(1).rev());
    }
    zs.extend(fwd);
    let mut events = Vec::new();
    for w in zs.windows(2) {
        let (za, zb) = (&w[0], &w[1]);
        if dist(za, zb) == 0.0 {
            continue;
        }
        if k == 1 && problem.kind == CurveKind::Fold {
            let test = |z: &[f64]| problem.cusp_test(z);
            if test(za).signum() != test(zb).signum() {
                if let Some(z) = refine(problem, za, zb, &test) {
                    events.push(event(EventKind::Cusp, &z, k));
                }
            }
        }
        let (ca, cb) = (problem.cos_deltas(za), problem.cos_deltas(zb));
        for j in 0..k {
            if ca[j].signum() != cb[j].signum() {
                if let Some(z) = refine(problem, za, zb, &|z| problem.cos_deltas(z)[j]) {
                    events.push(event(EventKind::Kink, &z, k));
                }
            }
        }
    }
    Some(Curve {
        kind: problem.kind,
        period: k,
        params: problem.params,
        points: zs
            .iter()
            .map(|z| CurvePoint {
                a: z[k],
                b: z[k + 1],
                orbit: z[..k].to_vec(),
            })
            .collect(),
        events,
    })
}

fn event(kind: EventKind, z: &[f64], k: usize) -> CurveEvent {
    CurveEvent {
        kind,
        a: z[k],
        b: z[k + 1],
        orbit: z[..k].to_vec(),
    }
}

impl Curve {
    /// Whether `(a, b, v)` lies within `tol` of the curve's polyline (in the first orbit point).
    pub fn passes_near(&self, a: f64, b: f64, v: f64, tol: f64) -> bool {
        self.points.windows(2).any(|w| {
            let p = [w[0].a, w[0].b, w[0].orbit[0]];
            let q = [w[1].a, w[1].b, w[1].orbit[0]];
            let x = [a, b, v];
            let d: Vec<f64> = (0..3).map(|i| q[i] - p[i]).collect();
            let l2: f64 = d.iter().map(|y| y * y).sum();
            let t = if l2 > 0.0 {
                ((0..3).map(|i| (x[i] - p[i]) * d[i]).sum::<f64>() / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (0..3)
                .map(|i| (p[i] + t * d[i] - x[i]).powi(2))
                .sum::<f64>()
                .sqrt()
                < tol
        })
    }

    /// Every point of the curve where the second parameter crosses `b`, refined onto the curve
    /// (Newton with `b` fixed): the one-parameter special points at that `b`.
    pub fn crossings(&self, problem: &CurveProblem, b: f64) -> Vec<CurvePoint> {
        let k = self.period;
        let mut out: Vec<CurvePoint> = self
            .points
            .iter()
            .filter(|p| (p.b - b).abs() <= 1e-12 * (1.0 + b.abs()))
            .cloned()
            .collect();
        let side = |x: f64| {
            let d = x - b;
            if d.abs() <= 1e-12 * (1.0 + b.abs()) {
                0
            } else if d > 0.0 {
                1
            } else {
                -1
            }
        };
        for w in self.points.windows(2) {
            let (p, q) = (&w[0], &w[1]);
            if side(p.b) * side(q.b) >= 0 {
                continue;
            }
            let f = (b - p.b) / (q.b - p.b);
            let mut guess: Vec<f64> = p
                .orbit
                .iter()
                .zip(&q.orbit)
                .map(|(x, y)| x + f * (y - x))
                .collect();
            guess.push(p.a + f * (q.a - p.a));
            guess.push(b);
            let mut e = vec![0.0; k + 2];
            e[k + 1] = 1.0;
            if let Some(z) = problem.correct(&guess, &guess, &e) {
                out.push(CurvePoint {
                    a: z[k],
                    b: z[k + 1],
                    orbit: z[..k].to_vec(),
                });
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn second_partials_match_finite_differences() {
        let map = StepMap::new(
            2.25,
            0.3,
            0.2,
            benthic_model::stance::SweepModel::Consistent,
            benthic_model::map::ImpactRule::Magnitude,
        )
        .unwrap();
        let ps = [Parameter::Gamma, Parameter::Kappa];
        let v = 0.9;
        let d = second_partials(&map, v, ps);
        let h = 1e-5;
        let mv = |m: &StepMap, x: f64| m.multiplier(x);
        assert!((d.d_vv - (mv(&map, v + h) - mv(&map, v - h)) / (2.0 * h)).abs() < 1e-8);
        for (i, p) in ps.iter().enumerate() {
            let up = p.set(&map, p.get(&map) + h);
            let dn = p.set(&map, p.get(&map) - h);
            assert!((d.d_vp[i] - (mv(&up, v) - mv(&dn, v)) / (2.0 * h)).abs() < 1e-8);
            assert!((d.d_p[i] - (up.next(v) - dn.next(v)) / (2.0 * h)).abs() < 1e-8);
        }
    }
}
