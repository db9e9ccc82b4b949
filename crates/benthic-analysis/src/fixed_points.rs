//! Every fixed point of the step map in a speed range (eq. 4) with its stability (eq. 5).
//!
//! The residual `F(v) = P(v) - v` is piecewise smooth: `|cos d|` has kinks where `cos d = 0`.
//! The range is cut at those kinks and at the zeros of `F'` (the extrema of `F`), so that `F` is
//! monotone on every piece and each piece holds at most one root, found by bisection. An extremum
//! where `F` vanishes is a double root: the `gamma = 0` zero-cost gaits are of this kind, and a
//! search for sign changes alone misses them (docs/model.md section 1).

use crate::roots::{bisect, bisect_root};
use crate::Stability;
use benthic_model::map::StepMap;
use serde::Serialize;
use std::f64::consts::PI;

/// A fixed point `v*` of the step map: a periodic gait of period `2/omega` (one stance per leg).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FixedPoint {
    /// Post-impact speed `v*`.
    pub v: f64,
    /// Multiplier `dv_i/dv_{i-1}` at `v*` (eq. 5).
    pub multiplier: f64,
    /// Stability from the multiplier.
    pub stability: Stability,
    /// Family `n`: the integer with `d` nearest `(n - 1) pi`. `n = 1` is directed walking, the
    /// others pirouettes; at `gamma = 0` the family's zero-cost gait is `v = 2 alpha0 - n pi`.
    pub family: i64,
    /// 1 for a simple root, 2 for a double root (a fold: the multiplier is 1).
    pub multiplicity: u8,
    /// Impact angle `d` (rad).
    pub delta: f64,
    /// Torque work per unit displacement over one step.
    pub cost_of_transport: f64,
    /// `|F(v*)|`, the residual of eq. (4) at the returned speed.
    pub residual: f64,
}

/// Options of the fixed-point search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SearchOptions {
    /// Lower end of the speed range.
    pub v_min: f64,
    /// Upper end of the speed range.
    pub v_max: f64,
    /// Number of samples used to cut the range into monotone pieces.
    pub samples: usize,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            v_min: 0.0,
            v_max: 6.0,
            samples: 4000,
        }
    }
}

/// The largest speed a search covers: the map has a fixed point about every pi of speed, so a
/// larger range is a list without bound.
pub const SPEED_MAX: f64 = 1e4;

impl SearchOptions {
    /// Checks the range and the sampling: `0 <= v_min < v_max <= SPEED_MAX`, `samples` in
    /// `16..=10_000_000`.
    ///
    /// ```
    /// use benthic_analysis::fixed_points::SearchOptions;
    /// assert!(SearchOptions::default().validate().is_ok());
    /// let far = SearchOptions { v_max: 1e12, ..Default::default() };
    /// assert_eq!(far.validate().unwrap_err().to_string(), "invalid v_max = 1e12: expected at most 10000");
    /// ```
    pub fn validate(&self) -> Result<(), crate::AnalysisError> {
        use crate::AnalysisError;
        for (name, v) in [("v_min", self.v_min), ("v_max", self.v_max)] {
            if !v.is_finite() {
                return Err(AnalysisError::invalid(name, v, "a finite number"));
            }
        }
        if self.v_max > SPEED_MAX {
            return Err(AnalysisError::invalid(
                "v_max",
                self.v_max,
                &format!("at most {SPEED_MAX}"),
            ));
        }
        if self.v_min < 0.0 || self.v_max <= self.v_min {
            return Err(AnalysisError::invalid(
                "v_min",
                self.v_min,
                &format!(
                    "0 <= v_min < v_max (v_max = {})",
                    benthic_model::show(self.v_max)
                ),
            ));
        }
        if !(16..=10_000_000).contains(&self.samples) {
            return Err(AnalysisError::invalid(
                "samples",
                self.samples as f64,
                "16 to 10000000",
            ));
        }
        Ok(())
    }
}

/// The family index `n` of an impact angle `d`: `d` is nearest `(n - 1) pi`.
pub fn family_of(delta: f64) -> i64 {
    1 + (delta / PI).round() as i64
}

fn describe(map: &StepMap, v: f64, multiplicity: u8) -> FixedPoint {
    let multiplier = map.multiplier(v);
    let delta = map.impact_angle(v);
    let rec = map.step_record(1, v);
    FixedPoint {
        v,
        multiplier,
        stability: if multiplicity == 2 {
            Stability::Neutral
        } else {
            Stability::of(multiplier)
        },
        family: family_of(delta),
        multiplicity,
        delta,
        cost_of_transport: rec.cost_of_transport,
        residual: (map.next(v) - v).abs(),
    }
}

/// All fixed points of `map` in `[v_min, v_max]`, sorted by speed.
///
/// ```
/// use benthic_analysis::fixed_points::{fixed_points, SearchOptions};
/// use benthic_model::map::StepMap;
/// // Bistable torque of Fig. 3: slow stable, unstable, fast stable.
/// let fps = fixed_points(&StepMap::ideal(2.25, 0.1).unwrap(), SearchOptions::default());
/// let walking: Vec<_> = fps.iter().filter(|f| f.family == 1).collect();
/// assert_eq!(walking.len(), 3);
/// assert!(walking[0].stability.is_stable() && !walking[1].stability.is_stable());
/// ```
pub fn fixed_points(map: &StepMap, opts: SearchOptions) -> Vec<FixedPoint> {
    let f = |v: f64| map.next(v) - v;
    let df = |v: f64| map.multiplier(v) - 1.0;
    let cosd = |v: f64| map.impact_angle(v).cos();
    let n = opts.samples.max(16);
    let h = (opts.v_max - opts.v_min) / n as f64;
    let grid: Vec<f64> = (0..=n).map(|i| opts.v_min + i as f64 * h).collect();
    // Cut points: kinks (cos d = 0) and extrema of F (F' = 0), each refined by bisection.
    let mut cuts = vec![opts.v_min];
    let mut extrema = Vec::new();
    for w in grid.windows(2) {
        let (a, b) = (w[0], w[1]);
        let mut local = Vec::new();
        if (cosd(a) < 0.0) != (cosd(b) < 0.0) {
            local.push(bisect_root(cosd, a, b, 1e-15));
        }
        // F' is discontinuous at kinks: look for its sign changes on each smooth side.
        let mut pieces = vec![(a, df(a))];
        for &kink in &local {
            let eps = 1e-14 * (1.0 + kink.abs());
            pieces.push((kink - eps, df(kink - eps)));
            pieces.push((kink + eps, df(kink + eps)));
        }
        pieces.push((b, df(b)));
        let mut found = Vec::new();
        for p in pieces.chunks(2) {
            let [(pa, da), (pb, db)] = [p[0], p[1]];
            if da == 0.0 {
                found.push(pa);
            } else if pb > pa && (da < 0.0) != (db < 0.0) && db != 0.0 {
                found.push(bisect_root(df, pa, pb, 1e-15));
            }
        }
        extrema.extend(found.iter().copied());
        local.extend(found);
        local.sort_by(f64::total_cmp);
        cuts.extend(local);
    }
    cuts.push(opts.v_max);
    cuts.dedup();

    let mut roots: Vec<FixedPoint> = Vec::new();
    let tol_double = |v: f64| 1e-13 * (1.0 + v.abs());
    for &e in &extrema {
        if f(e).abs() <= tol_double(e) {
            roots.push(describe(map, e, 2));
        }
    }
    for c in cuts.windows(2) {
        let (a, b) = (c[0], c[1]);
        let (fa, fb) = (f(a), f(b));
        if fa == 0.0 {
            roots.push(describe(map, a, 1));
            continue;
        }
        if (fa < 0.0) != (fb < 0.0) && fb != 0.0 {
            let (lo, hi) = bisect(f, a, b, 1e-15);
            let v = if f(lo).abs() <= f(hi).abs() { lo } else { hi };
            roots.push(describe(map, v, 1));
        }
    }
    if f(opts.v_max) == 0.0 {
        roots.push(describe(map, opts.v_max, 1));
    }
    roots.sort_by(|a, b| a.v.total_cmp(&b.v));
    // A double root may also be found as a sign change of rounding noise next to it.
    let mut out: Vec<FixedPoint> = Vec::new();
    for r in roots {
        if let Some(last) = out.last_mut() {
            if (r.v - last.v).abs() < 1e-7 {
                if r.multiplicity > last.multiplicity {
                    *last = r;
                }
                continue;
            }
        }
        out.push(r);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use benthic_model::map::zero_cost_gaits;

    #[test]
    fn zero_cost_double_roots_are_found() {
        let a = 2.25;
        let map = StepMap::ideal(a, 0.0).unwrap();
        let fps = fixed_points(
            &map,
            SearchOptions {
                v_max: 15.0,
                ..Default::default()
            },
        );
        // v = 0 (trivial) and every zero-cost gait 2 alpha0 - n pi.
        assert!(fps[0].v.abs() < 1e-15);
        let doubles: Vec<_> = fps.iter().filter(|f| f.multiplicity == 2).collect();
        let expected = zero_cost_gaits(a, 15.0);
        assert_eq!(doubles.len(), expected.len());
        for (d, (n, v)) in doubles.iter().zip(expected) {
            assert_eq!(d.family, n);
            assert!((d.v - v).abs() < 1e-7, "{} vs {v}", d.v);
            assert!((d.multiplier - 1.0).abs() < 1e-7);
        }
    }

    #[test]
    fn residuals_are_tiny_and_stability_matches_multiplier() {
        for &g in &[0.01, 0.1, 0.19, 0.3, 0.7, 0.9, 1.3] {
            let map = StepMap::ideal(2.25, g).unwrap();
            for fp in fixed_points(&map, SearchOptions::default()) {
                assert!(fp.residual <= 1e-12, "gamma {g}: {fp:?}");
                assert_eq!(fp.stability.is_stable(), fp.multiplier.abs() < 1.0);
            }
        }
    }

    #[test]
    fn brute_force_scan_agrees() {
        // Every sign change of F on a fine grid is within a grid cell of a reported root.
        for &g in &[0.05, 0.15, 0.5, 1.0] {
            let map = StepMap::ideal(2.25, g).unwrap();
            let fps = fixed_points(&map, SearchOptions::default());
            let n = 200_000;
            let h = 6.0 / n as f64;
            let f = |v: f64| map.next(v) - v;
            let mut count = 0;
            for i in 0..n {
                let (a, b) = (i as f64 * h, (i + 1) as f64 * h);
                if (f(a) < 0.0) != (f(b) < 0.0) {
                    count += 1;
                    assert!(fps.iter().any(|p| p.v >= a - 1e-12 && p.v <= b + 1e-12));
                }
            }
            assert_eq!(count, fps.len(), "gamma {g}");
        }
    }
}
