//! The reduction of a [`Track`] to Fig. 1C-D and a row of Table 1 (paper Methods, "Animal data";
//! docs/model.md sections 2 and 7).
//!
//! 1. **Nondimensionalise**: lengths by the leg length `L` (default 1.15 cm), time by the
//!    leg-switching frequency `omega` (default 1.1 Hz): `tau = omega t`, speeds in `omega L`.
//! 2. **Centreline and leg angles**: the centreline runs pelvis -> mouth; a leg's angle is that of
//!    the vector pelvis -> leg tip measured from the rear centreline, positive toward the leg's own
//!    side ([`benthic_model::engine::leg_angle_in_body`], the simulator's own definition), from the
//!    tracked (unsmoothed) points as the paper measured them.
//! 3. **Velocity**: the pelvis track is smoothed by LOESS ([`crate::loess`], span 10 % of the
//!    points by default, as MATLAB's `smooth(..., 'loess')`) and differentiated.
//! 4. **Stance and swing**: a leg tip is on the ground while its speed (after a short LOESS of
//!    `tip_span` points) stays below `stance_threshold` times the median pelvis speed for at least
//!    `min_stance` stances. The footfall is where the tip is at touchdown; the slip of a step is the
//!    tip's drift over the stance, from a straight-line fit to the tracked tip over the stance
//!    (less `edge` frames at each end, where smoothing blurs touchdown and lift-off), times the step
//!    period.
//! 5. **Steady part**: per-step mean speeds; the steady part begins at the first step that, with
//!    the step after it, lies within `steady_tolerance` (2 %) of the median speed of the last half
//!    of the steps (this excludes the initial acceleration). Statistics use the first `steps` (10) steady
//!    steps, over a window from a quarter step period before the first touchdown to a quarter
//!    before the touchdown that follows the last step.
//! 6. **Metrics**: [`benthic_model::metrics::gait_metrics`] on that window, the definitions the
//!    simulator uses: `v_m` the mean (sd) of the speed samples, `phi` from the leg-angle peak times,
//!    `alpha_p` the peak leg angles, slip per step in leg lengths.

use crate::loess::{derivative, smooth};
use crate::track::Track;
use crate::KinematicsError;
use benthic_model::engine::{leg_angle_in_body, Leg};
use benthic_model::metrics::{gait_metrics, summarize, GaitMetrics, GaitSeries, Summary};
use benthic_model::vec2::Vec2;
use serde::{Deserialize, Serialize};

/// Settings of the reduction.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct AnalysisOptions {
    /// Leg length (cm); `None`: the file's, else 1.15.
    pub leg_length_cm: Option<f64>,
    /// Leg-switching frequency (Hz); `None`: the file's, else 1.1.
    pub frequency_hz: Option<f64>,
    /// LOESS span for the pelvis: a fraction of the points (< 1) or a number of points.
    pub span: f64,
    /// LOESS span for the leg tips before stance detection (points, or a fraction).
    pub tip_span: f64,
    /// A tip is on the ground while its speed is below this fraction of the median pelvis speed.
    pub stance_threshold: f64,
    /// Shortest stance (in stances, `1/omega`).
    pub min_stance: f64,
    /// Frames left out at each end of a stance for the slip fit.
    pub edge: usize,
    /// Relative band of per-step speeds that counts as steady.
    pub steady_tolerance: f64,
    /// Steps in the statistics (Table 1: 10).
    pub steps: usize,
    /// Smallest prominence (rad) of a leg-angle peak.
    pub prominence: f64,
}

impl Default for AnalysisOptions {
    fn default() -> Self {
        AnalysisOptions {
            leg_length_cm: None,
            frequency_hz: None,
            span: 0.1,
            tip_span: 7.0,
            stance_threshold: 0.3,
            min_stance: 0.3,
            edge: 2,
            steady_tolerance: 0.02,
            steps: 10,
            prominence: 0.3,
        }
    }
}

/// The paper's leg length (cm).
pub const DEFAULT_LEG_LENGTH_CM: f64 = 1.15;
/// The paper's leg-switching frequency (Hz).
pub const DEFAULT_FREQUENCY_HZ: f64 = 1.1;

/// One stance of one leg (nondimensional).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// The leg.
    pub leg: Leg,
    /// Touchdown time.
    pub touchdown: f64,
    /// Lift-off time.
    pub liftoff: f64,
    /// Footfall position.
    pub footfall: [f64; 2],
    /// Slip over the stance (leg lengths).
    pub slip: f64,
    /// Mean pelvis speed from this touchdown to the next later one (or, for the last, to its
    /// lift-off).
    pub mean_speed: f64,
    /// Lowest pelvis speed over the same interval.
    pub min_speed: f64,
}

/// A row of Table 1: mean and standard deviation over the steady steps.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct TableRow {
    /// Mean nondimensional speed `v_m`.
    pub v_m: Summary,
    /// Phase difference of the legs `phi` (deg).
    pub phi: Summary,
    /// Peak leg angle `alpha_p` (rad).
    pub alpha_p: Summary,
    /// Slip per step normalised by the leg length.
    pub slip_per_step: Summary,
}

/// Everything the reduction finds for one file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Analysis {
    /// The file.
    pub file: String,
    /// Leg length used (cm).
    pub leg_length_cm: f64,
    /// Frequency used (Hz).
    pub frequency_hz: f64,
    /// LOESS span used for the pelvis (points).
    pub span_points: usize,
    /// The whole record (nondimensional): smoothed pelvis path and speed, leg angles, footfalls.
    pub series: GaitSeries,
    /// Every stance found, in time order.
    pub steps: Vec<Step>,
    /// Index in `steps` of the first steady step.
    pub steady_start: usize,
    /// Steps used for the statistics.
    pub used_steps: usize,
    /// The statistics window `(from, to)` (nondimensional time).
    pub window: (f64, f64),
    /// Step period (median touchdown interval, nondimensional).
    pub step_period: f64,
    /// The metrics of the window (shared definitions).
    pub metrics: GaitMetrics,
    /// The Table 1 row.
    pub table: TableRow,
    /// Approximate lower bound of the steady speed `v*` (mean of the per-step minima).
    pub v_star: f64,
}

fn check(name: &str, value: f64, ok: bool, allowed: &str) -> Result<f64, KinematicsError> {
    if value.is_finite() && ok {
        Ok(value)
    } else {
        Err(KinematicsError::Invalid {
            name: name.into(),
            value,
            allowed: allowed.into(),
        })
    }
}

impl AnalysisOptions {
    /// Checks every setting.
    pub fn validate(&self) -> Result<(), KinematicsError> {
        if let Some(l) = self.leg_length_cm {
            crate::track::check_calibration("leg_length_cm", l)?;
        }
        if let Some(f) = self.frequency_hz {
            crate::track::check_calibration("frequency_hz", f)?;
        }
        check(
            "span",
            self.span,
            self.span > 0.0,
            "a fraction in (0, 1) or a number of points >= 1",
        )?;
        check(
            "tip_span",
            self.tip_span,
            self.tip_span > 0.0,
            "a fraction in (0, 1) or a number of points >= 1",
        )?;
        check(
            "stance_threshold",
            self.stance_threshold,
            self.stance_threshold > 0.0 && self.stance_threshold < 1.0,
            "a fraction in (0, 1)",
        )?;
        check(
            "min_stance",
            self.min_stance,
            self.min_stance > 0.0 && self.min_stance < 1.0,
            "a fraction of a stance in (0, 1)",
        )?;
        check(
            "steady_tolerance",
            self.steady_tolerance,
            self.steady_tolerance > 0.0 && self.steady_tolerance < 1.0,
            "a fraction in (0, 1)",
        )?;
        check(
            "steps",
            self.steps as f64,
            self.steps >= 2,
            "at least 2 steps",
        )?;
        check(
            "prominence",
            self.prominence,
            self.prominence >= 0.0,
            "an angle >= 0 (rad)",
        )?;
        Ok(())
    }
}

fn median(v: &[f64]) -> f64 {
    let mut s: Vec<f64> = v.iter().copied().filter(|x| x.is_finite()).collect();
    if s.is_empty() {
        return f64::NAN;
    }
    s.sort_by(f64::total_cmp);
    let n = s.len();
    if n % 2 == 1 {
        s[n / 2]
    } else {
        0.5 * (s[n / 2 - 1] + s[n / 2])
    }
}

/// Least-squares line through `(t, p)`: value at `t_eval` and velocity.
fn line_fit(t: &[f64], p: &[[f64; 2]], t_eval: f64) -> ([f64; 2], [f64; 2]) {
    let n = t.len() as f64;
    let mt = t.iter().sum::<f64>() / n;
    let stt = t.iter().map(|x| (x - mt).powi(2)).sum::<f64>();
    let mut pos = [0.0; 2];
    let mut vel = [0.0; 2];
    for d in 0..2 {
        let mp = p.iter().map(|q| q[d]).sum::<f64>() / n;
        let stp = t
            .iter()
            .zip(p)
            .map(|(x, q)| (x - mt) * (q[d] - mp))
            .sum::<f64>();
        let slope = if stt > 0.0 { stp / stt } else { 0.0 };
        vel[d] = slope;
        pos[d] = mp + slope * (t_eval - mt);
    }
    (pos, vel)
}

/// Reduces a track (see the module documentation).
pub fn analyze(track: &Track, o: &AnalysisOptions) -> Result<Analysis, KinematicsError> {
    o.validate()?;
    let file = track.file.as_str();
    let leg_cm = o
        .leg_length_cm
        .or(track.meta.leg_length_cm)
        .unwrap_or(DEFAULT_LEG_LENGTH_CM);
    let freq = o
        .frequency_hz
        .or(track.meta.frequency_hz)
        .unwrap_or(DEFAULT_FREQUENCY_HZ);
    let n = track.time.len();
    let tau: Vec<f64> = track
        .time
        .iter()
        .map(|t| (t - track.time[0]) * freq)
        .collect();
    let nd = |v: &Vec<[f64; 2]>| -> Vec<[f64; 2]> {
        v.iter().map(|p| [p[0] / leg_cm, p[1] / leg_cm]).collect()
    };
    let [pelvis, mouth, left, right] = [
        nd(&track.points[0]),
        nd(&track.points[1]),
        nd(&track.points[2]),
        nd(&track.points[3]),
    ];
    let comp = |v: &[[f64; 2]], d: usize| v.iter().map(|p| p[d]).collect::<Vec<f64>>();
    // Pelvis: LOESS, then the derivative.
    let px = smooth(&tau, &comp(&pelvis, 0), o.span);
    let py = smooth(&tau, &comp(&pelvis, 1), o.span);
    let vx = derivative(&tau, &px);
    let vy = derivative(&tau, &py);
    let speed: Vec<f64> = vx.iter().zip(&vy).map(|(a, b)| a.hypot(*b)).collect();
    // Leg angles from the tracked points.
    let heading: Vec<f64> = (0..n)
        .map(|k| {
            let h = [mouth[k][0] - pelvis[k][0], mouth[k][1] - pelvis[k][1]];
            (-h[0]).atan2(h[1])
        })
        .collect();
    let angle = |leg: Leg, tip: &[[f64; 2]]| -> Vec<f64> {
        (0..n)
            .map(|k| {
                let r = Vec2::new(tip[k][0] - pelvis[k][0], tip[k][1] - pelvis[k][1]);
                leg_angle_in_body(leg, r, heading[k])
            })
            .collect()
    };
    let alpha_left = angle(Leg::Left, &left);
    let alpha_right = angle(Leg::Right, &right);
    // Stance detection.
    let ref_speed = median(&speed);
    if ref_speed.is_nan() || ref_speed <= 0.0 {
        return Err(KinematicsError::format(file, "the pelvis does not move"));
    }
    let dt = if n > 1 { tau[1] - tau[0] } else { 1.0 };
    let min_frames = ((o.min_stance / dt).ceil() as usize).max(3);
    let mut steps: Vec<Step> = Vec::new();
    for (leg, tip) in [(Leg::Left, &left), (Leg::Right, &right)] {
        let sx = smooth(&tau, &comp(tip, 0), o.tip_span);
        let sy = smooth(&tau, &comp(tip, 1), o.tip_span);
        let tvx = derivative(&tau, &sx);
        let tvy = derivative(&tau, &sy);
        let mut still: Vec<bool> = (0..n)
            .map(|k| tvx[k].hypot(tvy[k]) < o.stance_threshold * ref_speed)
            .collect();
        // Close one- and two-frame dropouts inside a stance (noise).
        let mut k = 1;
        while k < n {
            if !still[k] && still[k - 1] {
                let mut j = k;
                while j < n && !still[j] {
                    j += 1;
                }
                if j < n && j - k <= 2 {
                    still[k..j].iter_mut().for_each(|s| *s = true);
                }
                k = j;
            } else {
                k += 1;
            }
        }
        let mut k = 0;
        while k < n {
            if !still[k] {
                k += 1;
                continue;
            }
            let a = k;
            while k < n && still[k] {
                k += 1;
            }
            let b = k - 1;
            // A stance cut by the start or the end of the record has no known touchdown/lift-off.
            if b + 1 - a >= min_frames && a > 0 && b + 1 < n {
                let (ca, cb) = if b - a + 1 >= 2 * o.edge + 4 {
                    (a + o.edge, b - o.edge)
                } else {
                    (a, b)
                };
                let (foot, vel) = line_fit(&tau[ca..=cb], &tip[ca..=cb], tau[a]);
                steps.push(Step {
                    leg,
                    touchdown: tau[a],
                    liftoff: tau[b],
                    footfall: foot,
                    slip: vel[0].hypot(vel[1]), // times the step period below
                    mean_speed: f64::NAN,
                    min_speed: f64::NAN,
                });
            }
        }
    }
    steps.sort_by(|a, b| a.touchdown.total_cmp(&b.touchdown));
    if steps.len() < 4 {
        return Err(KinematicsError::TooFew {
            file: file.into(),
            what: "stances (leg tips at rest on the ground; see --stance-threshold)".into(),
            found: steps.len(),
            needed: 4,
        });
    }
    let period = median(
        &steps
            .windows(2)
            .map(|w| w[1].touchdown - w[0].touchdown)
            .collect::<Vec<_>>(),
    );
    let last_t = tau[n - 1];
    for i in 0..steps.len() {
        steps[i].slip *= period;
        let from = steps[i].touchdown;
        // The next touchdown after this one: a step that touches down in the same frame (both
        // legs at once) would leave an empty interval, and a NaN speed in the result.
        let to = steps[i + 1..]
            .iter()
            .map(|s| s.touchdown)
            .find(|&t| t > from)
            .unwrap_or(steps[i].liftoff)
            .min(last_t);
        // The frames with `from <= tau < to`: the times increase (the readers refuse a record
        // whose times do not), so they are one run, found by bisection rather than by a scan of
        // the whole record for each of its steps (quadratic on a long record).
        let start = tau.partition_point(|&t| t < from);
        let end = tau.partition_point(|&t| t < to).max(start);
        let seg = &speed[start..end];
        if !seg.is_empty() {
            steps[i].mean_speed = seg.iter().sum::<f64>() / seg.len() as f64;
            steps[i].min_speed = seg.iter().copied().fold(f64::INFINITY, f64::min);
        }
    }
    // Steady part: the first step after which all per-step speeds stay near the final level.
    let ns = steps.len();
    let reference = median(
        &steps[ns / 2..]
            .iter()
            .map(|s| s.mean_speed)
            .collect::<Vec<_>>(),
    );
    let within = |s: &Step| (s.mean_speed - reference).abs() <= o.steady_tolerance * reference;
    // The first step that enters the band and is followed by another in it: the end of the
    // initial acceleration. The last step is left out: the record ends inside it.
    let steady_start = (0..ns.saturating_sub(2))
        .find(|&i| within(&steps[i]) && within(&steps[i + 1]))
        .unwrap_or(ns - 1);
    let available = ns - 1 - steady_start;
    if available < 4 {
        return Err(KinematicsError::TooFew {
            file: file.into(),
            what: "steady steps (per-step speeds within --steady-tolerance of the final speed)"
                .into(),
            found: available,
            needed: 4,
        });
    }
    let used = available.min(o.steps);
    let delta = 0.25 * period;
    let t_a = steps[steady_start].touchdown - delta;
    let t_b = steps
        .get(steady_start + used)
        .map(|s| s.touchdown)
        .unwrap_or(steps[steady_start + used - 1].touchdown + period)
        - delta;
    let idx: Vec<usize> = (0..n)
        .filter(|&k| tau[k] >= t_a && tau[k] <= t_b.min(last_t))
        .collect();
    let win = &steps[steady_start..steady_start + used];
    let pick = |v: &[f64]| idx.iter().map(|&k| v[k]).collect::<Vec<f64>>();
    let window_series = GaitSeries {
        time: pick(&tau),
        x: pick(&px),
        y: pick(&py),
        speed: pick(&speed),
        alpha_left: pick(&alpha_left),
        alpha_right: pick(&alpha_right),
        footfalls: win.iter().map(|s| s.footfall).collect(),
        slips: win.iter().map(|s| s.slip).collect(),
        torque_work: None,
    };
    let metrics = gait_metrics(&window_series, o.prominence);
    // Table 1's peak angle and phase difference are means over the leg angles' peaks: with none
    // they would be NaN in a result that looks whole.
    for (summary, what) in [
        (
            &metrics.peak_angle,
            format!(
                "leg-angle peaks in the steady steps (rises and falls of at least the prominence, {} rad)",
                benthic_model::show(o.prominence)
            ),
        ),
        (
            &metrics.phase_deg,
            "right leg-angle peaks between two successive left ones in the steady steps (for the phase difference)"
                .to_string(),
        ),
    ] {
        if summary.n == 0 {
            return Err(KinematicsError::TooFew {
                file: file.into(),
                what,
                found: 0,
                needed: 1,
            });
        }
    }
    let table = TableRow {
        v_m: metrics.mean_speed,
        phi: metrics.phase_deg,
        alpha_p: metrics.peak_angle,
        slip_per_step: metrics.slip_per_step.unwrap_or_else(|| summarize(&[])),
    };
    let v_star = win.iter().map(|s| s.min_speed).sum::<f64>() / used as f64;
    let series = GaitSeries {
        time: tau,
        x: px,
        y: py,
        speed,
        alpha_left,
        alpha_right,
        footfalls: steps.iter().map(|s| s.footfall).collect(),
        slips: steps.iter().map(|s| s.slip).collect(),
        torque_work: None,
    };
    Ok(Analysis {
        file: file.into(),
        leg_length_cm: leg_cm,
        frequency_hz: freq,
        span_points: crate::loess::span_points(o.span, n),
        series,
        steps,
        steady_start,
        used_steps: used,
        window: (t_a, t_b),
        step_period: period,
        metrics,
        table,
        v_star,
    })
}
