//! Gait metrics from sampled motion (Table 1's columns and more), with one set of definitions for
//! the simulator and the kinematics pipeline.
//!
//! All inputs are nondimensional (lengths in leg lengths, time in stances). Definitions:
//!
//! * **mean speed** `v_m`: mean of the centre-of-mass speed samples over the window;
//! * **peak leg angle** `alpha_p`: the local maxima of each leg's angle (touchdown, where the leg
//!   is furthest forward), averaged over both legs;
//! * **phase difference** `phi` (deg): for each left peak, `360 (t_R - t_L) / (t_L' - t_L)` with
//!   `t_R` the first right peak after it and `t_L'` the next left peak (180 for strict alternation);
//! * **step length**: distance between consecutive footfalls;
//! * **lateral undulation**: half the peak-to-peak distance of the centre of mass from the
//!   least-squares line through the path;
//! * **cost of transport**: torque work divided by the net displacement (where work is known);
//! * **slip per step**: how far a foot moves while it is on the ground (where it is tracked).
//!
//! Standard deviations are sample standard deviations (`n - 1`).

use serde::{Deserialize, Serialize};

/// Mean, standard deviation and count of a set of values.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Mean (NaN when empty).
    pub mean: f64,
    /// Sample standard deviation (0 for one value, NaN when empty).
    pub sd: f64,
    /// Number of values.
    pub n: usize,
}

/// The [`Summary`] of `values`.
///
/// ```
/// let s = benthic_model::metrics::summarize(&[1.0, 2.0, 3.0]);
/// assert_eq!((s.mean, s.sd, s.n), (2.0, 1.0, 3));
/// ```
pub fn summarize(values: &[f64]) -> Summary {
    let n = values.len();
    if n == 0 {
        return Summary {
            mean: f64::NAN,
            sd: f64::NAN,
            n,
        };
    }
    let mean = values.iter().sum::<f64>() / n as f64;
    let sd = if n > 1 {
        (values.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / (n - 1) as f64).sqrt()
    } else {
        0.0
    };
    Summary { mean, sd, n }
}

/// Local maxima `(time, value)` of a sampled signal that stand at least `prominence` above the
/// lowest value on each side before a higher peak (endpoints excluded).
pub fn peaks(time: &[f64], signal: &[f64], prominence: f64) -> Vec<(f64, f64)> {
    let n = signal.len().min(time.len());
    // Local maxima, a plateau counting once, at its first sample.
    let mut candidates = Vec::new();
    let mut i = 1;
    while i + 1 < n {
        let mut j = i;
        while j + 1 < n && signal[j + 1] == signal[i] {
            j += 1;
        }
        if signal[i] > signal[i - 1] && j + 1 < n && signal[i] > signal[j + 1] {
            candidates.push(i);
        }
        i = j + 1;
    }
    if candidates.is_empty() {
        return Vec::new();
    }
    // Each side's lowest value before a higher sample (or a NaN, or the end of the signal, even
    // past the last time), found for every candidate in one pass per side (a walk out from each
    // peak crossed every lower or equal peak: quadratic in the length of a steady gait, whose
    // peaks are all alike).
    let left_min = mins_before_higher(signal.iter().copied(), candidates.iter().copied());
    let last = signal.len() - 1;
    let mut right_min = mins_before_higher(
        signal.iter().rev().copied(),
        candidates.iter().rev().map(|&i| last - i),
    );
    right_min.reverse();
    candidates
        .iter()
        .zip(left_min.iter().zip(&right_min))
        .filter(|&(&i, (&l, &r))| signal[i] - l.max(r) >= prominence)
        .map(|(&i, _)| (time[i], signal[i]))
        .collect()
}

/// For each position `q` of `queries` (increasing, each less than the number of `values`), the
/// least of `values[q]` and the values just before it back to (not including) the nearest earlier
/// one that is not `<= values[q]` (higher, or NaN) or to the start: in all `O(values.len())`.
fn mins_before_higher(
    mut values: impl Iterator<Item = f64>,
    queries: impl Iterator<Item = usize>,
) -> Vec<f64> {
    // A stack of values each higher than every later one (or NaN), each with the least value from
    // just after the one below it up to itself.
    let mut stack: Vec<(f64, f64)> = Vec::new();
    let mut out = Vec::new();
    let mut next = 0;
    for q in queries {
        for v in values.by_ref().take(q + 1 - next) {
            let mut low = v;
            while let Some(&(top, top_low)) = stack.last() {
                if top <= v {
                    low = low.min(top_low);
                    stack.pop();
                } else {
                    break;
                }
            }
            stack.push((v, low));
        }
        next = q + 1;
        out.push(stack.last().map_or(f64::NAN, |e| e.1));
    }
    out
}

/// Phase differences (deg) between two legs from the times of their angle peaks.
///
/// ```
/// let left = [0.0, 2.0, 4.0, 6.0];
/// let right = [1.0, 3.0, 5.0];
/// let phi = benthic_model::metrics::phase_differences(&left, &right);
/// assert_eq!(phi, vec![180.0, 180.0, 180.0]);
/// ```
pub fn phase_differences(left_peak_times: &[f64], right_peak_times: &[f64]) -> Vec<f64> {
    // Right peak times in order (as `peaks` gives them): the first after `t0` by bisection (a scan
    // from the first right peak for each left one was quadratic in the number of steps); in any
    // other order, that scan.
    let sorted = right_peak_times.windows(2).all(|w| w[0] <= w[1]);
    let first_after = |t0: f64, t1: f64| {
        let inside = |t: f64| t > t0 && t <= t1;
        if sorted {
            let k = right_peak_times.partition_point(|&t| t <= t0);
            right_peak_times.get(k).copied().filter(|&t| inside(t))
        } else {
            right_peak_times.iter().copied().find(|&t| inside(t))
        }
    };
    let mut out = Vec::new();
    for w in left_peak_times.windows(2) {
        let (t0, t1) = (w[0], w[1]);
        if let Some(tr) = first_after(t0, t1) {
            out.push(360.0 * (tr - t0) / (t1 - t0));
        }
    }
    out
}

/// Half the peak-to-peak lateral distance of a path from its least-squares line.
pub fn lateral_undulation(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len().min(y.len());
    if n < 3 {
        return 0.0;
    }
    let (mx, my) = (
        x[..n].iter().sum::<f64>() / n as f64,
        y[..n].iter().sum::<f64>() / n as f64,
    );
    // Principal direction of the point cloud: the line of least perpendicular distance.
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for i in 0..n {
        let (dx, dy) = (x[i] - mx, y[i] - my);
        sxx += dx * dx;
        syy += dy * dy;
        sxy += dx * dy;
    }
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let (s, c) = angle.sin_cos();
    let d: Vec<f64> = (0..n).map(|i| -(x[i] - mx) * s + (y[i] - my) * c).collect();
    let (lo, hi) = d
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    0.5 * (hi - lo)
}

/// Distances between consecutive footfalls.
pub fn step_lengths(footfalls: &[[f64; 2]]) -> Vec<f64> {
    footfalls
        .windows(2)
        .map(|w| (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]))
        .collect()
}

/// Sampled motion of a walker (nondimensional).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct GaitSeries {
    /// Sample times.
    pub time: Vec<f64>,
    /// Centre of mass, lateral.
    pub x: Vec<f64>,
    /// Centre of mass, forward.
    pub y: Vec<f64>,
    /// Centre-of-mass speed at each sample.
    pub speed: Vec<f64>,
    /// Left leg angle relative to the body (rad).
    pub alpha_left: Vec<f64>,
    /// Right leg angle relative to the body (rad).
    pub alpha_right: Vec<f64>,
    /// Footfall positions in order.
    pub footfalls: Vec<[f64; 2]>,
    /// Slip of each stance foot (distance it moved while on the ground), if known.
    pub slips: Vec<f64>,
    /// Torque work over the series, if known.
    pub torque_work: Option<f64>,
}

/// The metrics of a [`GaitSeries`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct GaitMetrics {
    /// Mean speed `v_m` (over the samples).
    pub mean_speed: Summary,
    /// Phase difference between the legs (deg).
    pub phase_deg: Summary,
    /// Peak leg angle `alpha_p` (rad).
    pub peak_angle: Summary,
    /// Step length.
    pub step_length: Summary,
    /// Lateral undulation amplitude.
    pub lateral_amplitude: f64,
    /// Cost of transport (torque work per net displacement), if the work is known.
    pub cost_of_transport: Option<f64>,
    /// Slip per step, if slips are known.
    pub slip_per_step: Option<Summary>,
}

/// Computes every metric; peaks lower than `prominence` (rad) above their surroundings are ignored.
pub fn gait_metrics(s: &GaitSeries, prominence: f64) -> GaitMetrics {
    let left = peaks(&s.time, &s.alpha_left, prominence);
    let right = peaks(&s.time, &s.alpha_right, prominence);
    let lt: Vec<f64> = left.iter().map(|p| p.0).collect();
    let rt: Vec<f64> = right.iter().map(|p| p.0).collect();
    let peak_values: Vec<f64> = left.iter().chain(right.iter()).map(|p| p.1).collect();
    let n = s.x.len().min(s.y.len());
    let net = if n >= 2 {
        (s.x[n - 1] - s.x[0]).hypot(s.y[n - 1] - s.y[0])
    } else {
        0.0
    };
    GaitMetrics {
        mean_speed: summarize(&s.speed),
        phase_deg: summarize(&phase_differences(&lt, &rt)),
        peak_angle: summarize(&peak_values),
        step_length: summarize(&step_lengths(&s.footfalls)),
        lateral_amplitude: lateral_undulation(&s.x, &s.y),
        cost_of_transport: s
            .torque_work
            .map(|w| if net > 0.0 { w / net } else { f64::INFINITY }),
        slip_per_step: (!s.slips.is_empty()).then(|| summarize(&s.slips)),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// `peaks` as first written, walking out from each peak (quadratic for a steady gait).
    fn peaks_by_walking(time: &[f64], signal: &[f64], prominence: f64) -> Vec<(f64, f64)> {
        let n = signal.len().min(time.len());
        let mut out = Vec::new();
        let mut i = 1;
        while i + 1 < n {
            let mut j = i;
            while j + 1 < n && signal[j + 1] == signal[i] {
                j += 1;
            }
            if signal[i] > signal[i - 1] && j + 1 < n && signal[i] > signal[j + 1] {
                let v = signal[i];
                let left_min = signal[..i]
                    .iter()
                    .rev()
                    .take_while(|&&s| s <= v)
                    .fold(v, |m, &s| m.min(s));
                let right_min = signal[j + 1..]
                    .iter()
                    .take_while(|&&s| s <= v)
                    .fold(v, |m, &s| m.min(s));
                if v - left_min.max(right_min) >= prominence {
                    out.push((time[i], v));
                }
            }
            i = j + 1;
        }
        out
    }

    proptest::proptest! {
        #[test]
        fn peaks_match_the_walk_from_each_peak(
            // Few levels, so that plateaus and equal peaks are common; 9 stands for NaN.
            levels in proptest::collection::vec(0u8..10, 0..60),
            // Times one or two fewer or more than samples (the shorter decides).
            time_offset in -2i64..3,
            prominence in 0.0f64..4.0,
        ) {
            let signal: Vec<f64> = levels
                .iter()
                .map(|&l| if l == 9 { f64::NAN } else { f64::from(l) * 0.5 })
                .collect();
            let times = (signal.len() as i64 + time_offset).max(0);
            let time: Vec<f64> = (0..times).map(|i| i as f64).collect();
            proptest::prop_assert_eq!(
                peaks(&time, &signal, prominence),
                peaks_by_walking(&time, &signal, prominence)
            );
        }

        #[test]
        fn phase_differences_match_a_scan(
            left in proptest::collection::vec(0u8..20, 0..12),
            right in proptest::collection::vec(0u8..20, 0..12),
            sort in proptest::bool::ANY,
        ) {
            let left: Vec<f64> = left.iter().map(|&t| f64::from(t)).collect();
            let mut right: Vec<f64> = right.iter().map(|&t| f64::from(t)).collect();
            if sort {
                right.sort_by(f64::total_cmp);
            }
            let mut scan = Vec::new();
            for w in left.windows(2) {
                if let Some(&tr) = right.iter().find(|&&t| t > w[0] && t <= w[1]) {
                    scan.push(360.0 * (tr - w[0]) / (w[1] - w[0]));
                }
            }
            proptest::prop_assert_eq!(phase_differences(&left, &right), scan);
        }
    }

    #[test]
    fn peaks_of_a_long_steady_gait() {
        // 100 000 stances of 20 samples with every peak alike: a walk out from each peak crossed
        // all the peaks before it, and a scan for each left peak all the right ones.
        let t: Vec<f64> = (0..2_000_000).map(|i| i as f64).collect();
        let a: Vec<f64> = (0..2_000_000)
            .map(|i| 2.2 - 1.2 * f64::from(i % 20) / 20.0)
            .collect();
        let p = peaks(&t, &a, 0.5);
        assert_eq!(p.len(), 99_999);
        assert!(p
            .iter()
            .enumerate()
            .all(|(k, &(tp, v))| tp == (20 * (k + 1)) as f64 && v == 2.2));
        let left: Vec<f64> = p.iter().map(|p| p.0).collect();
        let right: Vec<f64> = left.iter().map(|t| t + 10.0).collect();
        let phi = phase_differences(&left, &right);
        assert_eq!(phi.len(), 99_998);
        assert!(phi.iter().all(|&phi| phi == 180.0));
    }

    #[test]
    fn peaks_of_a_sawtooth() {
        // A leg angle that jumps up at touchdown and sweeps back: peaks at each touchdown.
        let t: Vec<f64> = (0..400).map(|i| i as f64 * 0.01).collect();
        let a: Vec<f64> = t.iter().map(|&t| 2.2 - 1.2 * (t % 1.0)).collect();
        let p = peaks(&t, &a, 0.5);
        assert_eq!(p.len(), 3);
        for (k, (tp, v)) in p.iter().enumerate() {
            assert!((tp - (k + 1) as f64).abs() < 1e-9 && (v - 2.2).abs() < 1e-12);
        }
    }

    #[test]
    fn undulation_of_a_sine_path() {
        // A cosine over whole periods is uncorrelated with y, so the fitted line is the y axis.
        let y: Vec<f64> = (0..=1000).map(|i| i as f64 * 0.01).collect();
        let x: Vec<f64> = y
            .iter()
            .map(|&y| 0.3 * (y * std::f64::consts::PI).cos())
            .collect();
        assert!((lateral_undulation(&x, &y) - 0.3).abs() < 1e-3);
    }
}
