//! Basins of the two gaits: which initial (post-impact) speed leads to the slow and which to the
//! fast gait, the threshold between them, and how many steps convergence takes (the robot's
//! "flying starts" of paper Fig. 6 and docs/model.md section 6).
//!
//! In the bistable range the walking family has three fixed points, slow (stable) < middle
//! (unstable) < fast (stable). The map is increasing below the middle one, so every start below it
//! stays below it and ends on the slow gait: the middle fixed point is the smallest initial speed
//! that reaches the fast gait ([`fast_gait_threshold`]); [`smallest_fast_start`] checks that by
//! iterating.

use crate::fixed_points::{fixed_points, SearchOptions};
use crate::orbit_diagram::period_of;
use benthic_model::map::StepMap;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// The three walking fixed points of a bistable torque.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Threshold {
    /// Torque.
    pub gamma: f64,
    /// The slow stable gait.
    pub slow: f64,
    /// The unstable gait between: the smallest initial speed that reaches the fast gait.
    pub unstable: f64,
    /// The fast stable gait.
    pub fast: f64,
    /// Multipliers of the three.
    pub multipliers: [f64; 3],
}

/// The slow / unstable / fast triple of `map` in `[0, v_max]`, if the map is bistable there.
///
/// ```
/// use benthic_analysis::basins::fast_gait_threshold;
/// use benthic_model::map::StepMap;
/// let t = fast_gait_threshold(&StepMap::ideal(2.25, 0.1).unwrap(), 3.0).unwrap();
/// assert!(t.slow < t.unstable && t.unstable < t.fast);
/// assert!((t.fast - 1.648269625020).abs() < 1e-9);
/// ```
pub fn fast_gait_threshold(map: &StepMap, v_max: f64) -> Option<Threshold> {
    let fps = fixed_points(
        map,
        SearchOptions {
            v_min: 0.0,
            v_max,
            samples: 4000,
        },
    );
    fps.windows(3).find_map(|w| {
        let st = |i: usize| w[i].multiplier.abs() < 1.0;
        (st(0) && !st(1) && st(2) && w[1].multiplier > 1.0).then_some(Threshold {
            gamma: map.gamma,
            slow: w[0].v,
            unstable: w[1].v,
            fast: w[2].v,
            multipliers: [w[0].multiplier, w[1].multiplier, w[2].multiplier],
        })
    })
}

/// Whether iterating from `v0` for `steps` steps ends nearer `fast` than `slow`.
pub fn reaches_fast(map: &StepMap, v0: f64, t: &Threshold, steps: usize) -> bool {
    let mut v = v0;
    for _ in 0..steps {
        v = map.next(v);
    }
    (v - t.fast).abs() < (v - t.slow).abs()
}

/// The smallest initial speed in `[0, v_hi]` that reaches the fast gait, by iterating: a scan of
/// `n` starts, then bisection between the last slow and the first fast start to `tol`.
pub fn smallest_fast_start(
    map: &StepMap,
    t: &Threshold,
    v_hi: f64,
    n: usize,
    tol: f64,
) -> Option<f64> {
    let steps = 20_000;
    let grid: Vec<f64> = (0..=n).map(|i| v_hi * i as f64 / n as f64).collect();
    let first = grid.iter().position(|&v| reaches_fast(map, v, t, steps))?;
    if first == 0 {
        return Some(0.0);
    }
    let (mut lo, mut hi) = (grid[first - 1], grid[first]);
    while hi - lo > tol {
        let m = 0.5 * (lo + hi);
        if reaches_fast(map, m, t, steps) {
            hi = m;
        } else {
            lo = m;
        }
    }
    Some(0.5 * (lo + hi))
}

/// Steps until the orbit from `v0` stays within `tol` of `target` (None if not within `max_steps`).
///
/// ```
/// use benthic_analysis::basins::steps_to_converge;
/// use benthic_model::map::StepMap;
/// let map = StepMap::ideal(2.25, 0.3).unwrap();
/// let gait = *map.iterate(0.0, 2000).last().unwrap(); // the fast gait, v* = 1.755...
/// let n = steps_to_converge(&map, 0.0, gait, 1e-6, 1000).unwrap();
/// assert!(n > 1 && n < 100);
/// assert!((map.iterate(0.0, n)[n] - gait).abs() <= 1e-6);
/// ```
pub fn steps_to_converge(
    map: &StepMap,
    v0: f64,
    target: f64,
    tol: f64,
    max_steps: usize,
) -> Option<usize> {
    let mut v = v0;
    let mut last_out = if (v - target).abs() > tol {
        Some(0)
    } else {
        None
    };
    for i in 1..=max_steps {
        v = map.next(v);
        if (v - target).abs() > tol {
            last_out = Some(i);
        } else if (map.next(v) - v).abs() < 1e-15 * (1.0 + v.abs()) {
            break;
        }
    }
    match last_out {
        None => Some(0),
        Some(i) if i < max_steps => Some(i + 1),
        Some(_) => None,
    }
}

benthic_model::named_enum! {
    /// Where a start ends.
    #[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
    #[serde(rename_all = "snake_case")]
    pub enum Outcome: "outcome" {
        /// The slow stable gait.
        Slow = "slow",
        /// The fast stable gait.
        Fast = "fast",
        /// A stable periodic gait of period > 1.
        Periodic = "periodic",
        /// No periodic attractor recognised.
        Aperiodic = "aperiodic",
    }
}

/// One cell of a basin picture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BasinCell {
    /// Where the start ended.
    pub outcome: Outcome,
    /// Period of the attractor (0 if aperiodic).
    pub period: u8,
    /// Steps until the orbit stayed within `tol` of its attractor.
    pub steps: u32,
    /// Speed after the last step.
    pub final_speed: f64,
}

/// Settings of a basin picture.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct BasinSettings {
    /// Most steps per start.
    pub max_steps: usize,
    /// Convergence tolerance on the speed.
    pub tol: f64,
    /// A stable fixed point faster than this is the fast gait, slower the slow one (the speed of
    /// the fold where the slow gait ends is a natural choice).
    pub split_speed: f64,
}

/// The basin picture over `gammas` (rows) by initial speeds `v0s` (columns), row-major, in
/// parallel (bit-for-bit independent of the thread count). After a stop request
/// ([`benthic_interrupt`]) the cells not yet computed stay blank (aperiodic, 0 steps): the caller
/// looks at the request and discards the grid.
pub fn basin_grid(map: &StepMap, gammas: &[f64], v0s: &[f64], s: &BasinSettings) -> Vec<BasinCell> {
    let blank = BasinCell {
        outcome: Outcome::Aperiodic,
        period: 0,
        steps: 0,
        final_speed: 0.0,
    };
    let mut out = vec![blank; gammas.len() * v0s.len()];
    out.par_chunks_mut(v0s.len().max(1))
        .zip(gammas.par_iter())
        .for_each(|(row, &g)| {
            let m = map.with_gamma(g);
            let mut trace = Vec::with_capacity(s.max_steps + 1);
            for (cell, &v0) in row.iter_mut().zip(v0s) {
                if benthic_interrupt::stop_requested() {
                    return;
                }
                *cell = basin_cell(&m, v0, s, &mut trace);
            }
        });
    out
}

fn basin_cell(map: &StepMap, v0: f64, s: &BasinSettings, trace: &mut Vec<f64>) -> BasinCell {
    trace.clear();
    let mut v = v0;
    trace.push(v);
    for _ in 0..s.max_steps {
        let next = map.next(v);
        let settled = (next - v).abs() <= 1e-15 * (1.0 + v.abs());
        v = next;
        trace.push(v);
        if settled {
            break;
        }
    }
    let max_period = 32;
    let period = if trace.len() < s.max_steps {
        Some(1)
    } else {
        period_of(trace, max_period, 1e-9)
    };
    let p = period.unwrap_or(0);
    let steps = if p == 0 {
        trace.len() - 1
    } else {
        // The orbit has converged once every later point repeats within tol.
        let n = trace.len();
        (0..n - p)
            .rposition(|i| (trace[i + p] - trace[i]).abs() > s.tol)
            .map_or(0, |i| i + 1)
    };
    let outcome = match p {
        0 => Outcome::Aperiodic,
        1 if v <= s.split_speed => Outcome::Slow,
        1 => Outcome::Fast,
        _ => Outcome::Periodic,
    };
    BasinCell {
        outcome,
        period: p.min(255) as u8,
        steps: steps as u32,
        final_speed: v,
    }
}
