//! The orbit diagram: the attractor of the step map after a transient, over `gamma`, with its
//! largest (here: only) Lyapunov exponent `lambda = <ln |P'(v_i)|>` along the orbit.
//!
//! Past the first period doubling of Fig. 3 (`gamma ~ 0.75` in the paper, 0.6949 here for
//! `alpha0 = 2.25`) the period-2 gait doubles again; [`cascade`] follows the doublings by
//! continuation and [`summarize`] finds where the exponent first turns positive (chaos) and the
//! periodic windows inside the chaotic range.

use crate::continuation::{SpecialKind, SpecialPoint};
use crate::diagram::{bifurcation_diagram, DiagramSettings};
use crate::AnalysisError;
use benthic_model::map::StepMap;
use rayon::prelude::*;
use serde::Serialize;

/// How an attractor is sampled.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AttractorSettings {
    /// Steps discarded before sampling.
    pub transient: usize,
    /// Steps sampled (points kept, and the Lyapunov average).
    pub samples: usize,
    /// Largest period recognised.
    pub max_period: usize,
    /// Tolerance (relative to `1 + |v|`) for two points of a periodic orbit to be equal.
    pub tol: f64,
}

impl Default for AttractorSettings {
    fn default() -> Self {
        AttractorSettings {
            transient: 3000,
            samples: 1000,
            max_period: 64,
            tol: 1e-8,
        }
    }
}

/// The attractor reached from one initial speed.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Attractor {
    /// Period of the attractor, if it is periodic with period `<= max_period`.
    pub period: Option<usize>,
    /// Lyapunov exponent `mean ln |P'(v_i)|` over the sampled steps.
    pub lyapunov: f64,
    /// The sampled speeds (the distinct points for a periodic orbit).
    pub points: Vec<f64>,
}

/// Smallest `p <= max_period` with `|x_{i+p} - x_i| <= tol (1 + |x_i|)` over the last
/// `2 max_period` points.
pub fn period_of(points: &[f64], max_period: usize, tol: f64) -> Option<usize> {
    let n = points.len();
    let window = (2 * max_period).min(n);
    let tail = &points[n - window..];
    (1..=max_period.min(window / 2)).find(|&p| {
        (0..window - p).all(|i| (tail[i + p] - tail[i]).abs() <= tol * (1.0 + tail[i].abs()))
    })
}

/// Iterates up to `transient` steps from `v0`. The transient ends early once the orbit repeats to
/// rounding (a fixed point at once, a periodic orbit checked every 64 steps), which makes regime
/// maps fast without changing where the orbit ends up.
pub fn run_transient(map: &StepMap, v0: f64, transient: usize) -> f64 {
    let mut v = v0;
    let mut buf = [0.0f64; 64];
    let mut done = 0;
    while done < transient {
        let chunk = (transient - done).min(64);
        for slot in buf.iter_mut().take(chunk) {
            let next = map.next(v);
            let settled = (next - v).abs() <= 1e-13 * (1.0 + v.abs());
            v = next;
            *slot = v;
            done += 1;
            if settled || !v.is_finite() {
                return v;
            }
        }
        if chunk == 64 && period_of(&buf, 32, 1e-11).is_some() {
            break;
        }
    }
    v
}

/// The period of the attractor reached from `v0` (no Lyapunov exponent: cheaper than
/// [`attractor`]).
pub fn attractor_period(map: &StepMap, v0: f64, s: &AttractorSettings) -> Option<usize> {
    let mut v = run_transient(map, v0, s.transient);
    let n = (2 * s.max_period).max(2);
    let mut points = Vec::with_capacity(n);
    for _ in 0..n {
        v = map.next(v);
        points.push(v);
    }
    period_of(&points, s.max_period, s.tol)
}

/// Iterates `map` from `v0` and describes the attractor.
///
/// ```
/// use benthic_analysis::orbit_diagram::{attractor, AttractorSettings};
/// use benthic_model::map::StepMap;
/// // gamma = 0.9 lies past the first period doubling (0.6949): a period-2 gait.
/// let a = attractor(&StepMap::ideal(2.25, 0.9).unwrap(), 2.4, &AttractorSettings::default());
/// assert_eq!(a.period, Some(2));
/// assert!(a.lyapunov < 0.0);
/// ```
pub fn attractor(map: &StepMap, v0: f64, s: &AttractorSettings) -> Attractor {
    let mut v = run_transient(map, v0, s.transient);
    let mut points = Vec::with_capacity(s.samples);
    let mut sum = 0.0;
    for _ in 0..s.samples {
        sum += map.multiplier(v).abs().ln();
        v = map.next(v);
        points.push(v);
    }
    let lyapunov = sum / s.samples.max(1) as f64;
    let period = if points.is_empty() {
        None
    } else {
        period_of(&points, s.max_period, s.tol)
    };
    if let Some(p) = period {
        points.truncate(p);
        points.sort_by(f64::total_cmp);
    }
    Attractor {
        period,
        lyapunov,
        points,
    }
}

/// One column of the orbit diagram.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrbitColumn {
    /// Torque.
    pub gamma: f64,
    /// The attractor there.
    #[serde(flatten)]
    pub attractor: Attractor,
}

/// The orbit diagram of `map` over `gammas` from the initial speed `v0` (in parallel; each column
/// depends only on its own inputs, so the result does not depend on the thread count). After a
/// stop request ([`benthic_interrupt`]) the columns not yet computed are empty (no period, no
/// points, Lyapunov exponent NaN): the caller looks at the request and discards the diagram.
pub fn orbit_diagram(
    map: &StepMap,
    gammas: &[f64],
    v0: f64,
    s: &AttractorSettings,
) -> Vec<OrbitColumn> {
    gammas
        .par_iter()
        .map(|&g| OrbitColumn {
            gamma: g,
            attractor: if benthic_interrupt::stop_requested() {
                Attractor {
                    period: None,
                    lyapunov: f64::NAN,
                    points: Vec::new(),
                }
            } else {
                attractor(&map.with_gamma(g), v0, s)
            },
        })
        .collect()
}

/// The period-doubling cascade of the walking family, by continuation: the period doublings of the
/// periods `1, 2, 4, ..., max_period / 2` in `[0, gamma_max]`, sorted by `gamma`.
pub fn cascade(
    map: &StepMap,
    gamma_max: f64,
    v_max: f64,
    max_period: usize,
) -> Result<Vec<SpecialPoint>, AnalysisError> {
    let mut s = DiagramSettings::gamma(gamma_max, v_max);
    s.max_period = max_period;
    let d = bifurcation_diagram(&map.with_gamma(0.0), &s)?;
    let mut pds: Vec<SpecialPoint> = d
        .special_of(SpecialKind::PeriodDoubling)
        .into_iter()
        .map(|p| p.point)
        .collect();
    pds.sort_by(|a, b| a.param.total_cmp(&b.param));
    // One point per period (a period-k branch may be traced from both ends).
    pds.dedup_by(|a, b| a.period == b.period && (a.param - b.param).abs() < 1e-9);
    Ok(pds)
}

/// A range of `gamma` where the exponent is negative inside the chaotic range: a periodic window.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Window {
    /// First column of the window.
    pub gamma_start: f64,
    /// Last column of the window.
    pub gamma_end: f64,
    /// The most common period detected in it.
    pub period: Option<usize>,
}

/// What the orbit diagram shows past the first period doubling.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct OrbitSummary {
    /// First column where the exponent exceeds `chaos_threshold` (onset of chaos), if any.
    pub chaos_onset: Option<f64>,
    /// Fraction of the columns past the onset with a positive exponent.
    pub chaotic_fraction: f64,
    /// Periodic windows past the onset (runs of at least `min_columns` non-chaotic columns).
    pub windows: Vec<Window>,
    /// Largest exponent in the diagram and where.
    pub max_lyapunov: (f64, f64),
}

/// Summarises an orbit diagram: onset of chaos and periodic windows.
pub fn summarize(
    columns: &[OrbitColumn],
    chaos_threshold: f64,
    min_columns: usize,
) -> OrbitSummary {
    let onset = columns
        .iter()
        .position(|c| c.attractor.lyapunov > chaos_threshold);
    let max = columns
        .iter()
        .map(|c| (c.gamma, c.attractor.lyapunov))
        .fold(
            (f64::NAN, f64::NEG_INFINITY),
            |a, b| if b.1 > a.1 { b } else { a },
        );
    let mut windows = Vec::new();
    let mut chaotic = 0usize;
    if let Some(i0) = onset {
        let rest = &columns[i0..];
        chaotic = rest
            .iter()
            .filter(|c| c.attractor.lyapunov > chaos_threshold)
            .count();
        let mut i = 0;
        while i < rest.len() {
            if rest[i].attractor.lyapunov < -chaos_threshold {
                let j0 = i;
                while i < rest.len() && rest[i].attractor.lyapunov < -chaos_threshold {
                    i += 1;
                }
                if i - j0 >= min_columns {
                    let mut periods: Vec<usize> = rest[j0..i]
                        .iter()
                        .filter_map(|c| c.attractor.period)
                        .collect();
                    periods.sort_unstable();
                    let period = mode(&periods);
                    windows.push(Window {
                        gamma_start: rest[j0].gamma,
                        gamma_end: rest[i - 1].gamma,
                        period,
                    });
                }
            } else {
                i += 1;
            }
        }
    }
    OrbitSummary {
        chaos_onset: onset.map(|i| columns[i].gamma),
        chaotic_fraction: onset.map_or(0.0, |i0| chaotic as f64 / (columns.len() - i0) as f64),
        windows,
        max_lyapunov: max,
    }
}

fn mode(sorted: &[usize]) -> Option<usize> {
    let mut best: Option<(usize, usize)> = None;
    let mut i = 0;
    while i < sorted.len() {
        let j = sorted[i..].iter().take_while(|&&x| x == sorted[i]).count();
        if best.is_none_or(|(_, n)| j > n) {
            best = Some((sorted[i], j));
        }
        i += j;
    }
    best.map(|b| b.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn period_detection() {
        let x: Vec<f64> = (0..100)
            .map(|i| if i % 2 == 0 { 1.0 } else { 2.0 })
            .collect();
        assert_eq!(period_of(&x, 8, 1e-12), Some(2));
        let y: Vec<f64> = (0..100).map(|i| (i as f64 * 0.7).sin()).collect();
        assert_eq!(period_of(&y, 8, 1e-12), None);
        assert_eq!(mode(&[1, 2, 2, 3]), Some(2));
    }
}
