//! Regime maps: over a grid of two parameters, the number of (stable) fixed points in a speed range
//! and the period of the attractor reached from a given start, computed in parallel.
//!
//! Fixed points are counted from sign changes of `F(v) = P(v) - v` on `samples` points (refined by
//! bisection, stability from the exact multiplier), so two fixed points closer than one sample
//! (within a hair of a fold) count as none: the fold curves of [`crate::two_param`] drawn on top
//! give the exact boundaries.

use crate::orbit::Parameter;
use crate::orbit_diagram::{attractor_period, AttractorSettings};
use benthic_model::map::StepMap;
use rayon::prelude::*;
use serde::Serialize;

/// Settings of a regime map.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RegimeSettings {
    /// Speed range searched for fixed points.
    pub v_range: (f64, f64),
    /// Samples of `F` over the range.
    pub samples: usize,
    /// Initial speed of the attractor run (0: from rest).
    pub v0: f64,
    /// Attractor sampling.
    pub attractor: AttractorSettings,
}

impl Default for RegimeSettings {
    fn default() -> Self {
        RegimeSettings {
            v_range: (0.0, 3.0),
            samples: 64,
            v0: 0.0,
            attractor: AttractorSettings {
                transient: 1000,
                samples: 64,
                max_period: 32,
                tol: 1e-7,
            },
        }
    }
}

/// The regime of one cell.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub struct RegimeCell {
    /// Fixed points found in the speed range.
    pub fixed_points: u8,
    /// Of which stable.
    pub stable_fixed_points: u8,
    /// Period of the attractor from `v0` (0: not periodic up to `max_period`, e.g. chaotic).
    pub period: u8,
}

/// A regime category for the heat map.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Regime {
    /// Two or more stable fixed points: bistability of the slow and fast gait.
    Bistable,
    /// Exactly one stable fixed point, reached from `v0`.
    FixedPoint,
    /// A stable period-`k` orbit (`k > 1`) from `v0`.
    Periodic(u8),
    /// No period up to the maximum: chaos or a very long period.
    Aperiodic,
}

impl RegimeCell {
    /// The cell's category.
    pub fn regime(&self) -> Regime {
        if self.stable_fixed_points >= 2 {
            Regime::Bistable
        } else if self.period == 1 {
            Regime::FixedPoint
        } else if self.period == 0 {
            Regime::Aperiodic
        } else {
            Regime::Periodic(self.period)
        }
    }
}

/// Root of `f` in a bracket by the Illinois variant of regula falsi (superlinear, bracketing).
fn illinois(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, mut fa: f64, mut fb: f64) -> f64 {
    if fa == 0.0 {
        return a;
    }
    let mut side = 0i8;
    for _ in 0..60 {
        let c = (a * fb - b * fa) / (fb - fa);
        if !(c > a.min(b) && c < a.max(b)) || (b - a).abs() < 1e-15 * (1.0 + a.abs()) {
            break;
        }
        let fc = f(c);
        if fc == 0.0 {
            return c;
        }
        if (fc < 0.0) == (fb < 0.0) {
            b = c;
            fb = fc;
            if side == -1 {
                fa *= 0.5;
            }
            side = -1;
        } else {
            a = c;
            fa = fc;
            if side == 1 {
                fb *= 0.5;
            }
            side = 1;
        }
    }
    if fa.abs() < fb.abs() {
        a
    } else {
        b
    }
}

/// Counts fixed points and stable fixed points of `map` in `v_range`.
pub fn count_fixed_points(map: &StepMap, v_range: (f64, f64), samples: usize) -> (u8, u8) {
    let n = samples.max(2);
    let h = (v_range.1 - v_range.0) / n as f64;
    let f = |v: f64| map.next(v) - v;
    let (mut all, mut stable) = (0u8, 0u8);
    let mut a = v_range.0;
    let mut fa = f(a);
    for i in 1..=n {
        let b = v_range.0 + i as f64 * h;
        let fb = f(b);
        if fa == 0.0 || (fa < 0.0) != (fb < 0.0) && fb != 0.0 {
            let v = illinois(&f, a, b, fa, fb);
            all = all.saturating_add(1);
            if map.multiplier(v).abs() < 1.0 {
                stable = stable.saturating_add(1);
            }
        }
        a = b;
        fa = fb;
    }
    (all, stable)
}

/// The regime of one map.
pub fn regime_of(map: &StepMap, s: &RegimeSettings) -> RegimeCell {
    let (fixed_points, stable_fixed_points) = count_fixed_points(map, s.v_range, s.samples);
    // With two stable fixed points the regime is bistable whatever the start: skip the run.
    let period = if stable_fixed_points >= 2 {
        1
    } else {
        attractor_period(map, s.v0, &s.attractor).map_or(0, |p| p.min(255) as u8)
    };
    RegimeCell {
        fixed_points,
        stable_fixed_points,
        period,
    }
}

/// The regime map over `xs` (columns, parameter `x`) by `ys` (rows, parameter `y`), row-major.
/// After a stop request ([`benthic_interrupt`]) the cells not yet computed stay blank (no fixed
/// points, period 0): the caller looks at the request and discards the map.
///
/// ```
/// use benthic_analysis::orbit::Parameter;
/// use benthic_analysis::regime::{regime_map, Regime, RegimeSettings};
/// use benthic_model::map::StepMap;
/// let map = StepMap::ideal(2.25, 0.0).unwrap();
/// let cells = regime_map(&map, Parameter::Gamma, &[0.1, 0.5, 0.9], Parameter::Alpha0, &[2.25], &RegimeSettings::default());
/// assert_eq!(cells[0].regime(), Regime::Bistable);
/// assert_eq!(cells[1].regime(), Regime::FixedPoint);
/// assert_eq!(cells[2].regime(), Regime::Periodic(2));
/// ```
pub fn regime_map(
    map: &StepMap,
    x: Parameter,
    xs: &[f64],
    y: Parameter,
    ys: &[f64],
    s: &RegimeSettings,
) -> Vec<RegimeCell> {
    let mut out = vec![
        RegimeCell {
            fixed_points: 0,
            stable_fixed_points: 0,
            period: 0
        };
        xs.len() * ys.len()
    ];
    out.par_chunks_mut(xs.len().max(1))
        .zip(ys.par_iter())
        .for_each(|(row, &yv)| {
            let my = y.set(map, yv);
            for (cell, &xv) in row.iter_mut().zip(xs) {
                // After a stop request the rest stay blank; the caller discards the map.
                if benthic_interrupt::stop_requested() {
                    return;
                }
                *cell = regime_of(&x.set(&my, xv), s);
            }
        });
    out
}
