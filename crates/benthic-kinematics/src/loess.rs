//! LOESS smoothing as MATLAB's `smooth(x, y, span, 'loess')` (Curve Fitting Toolbox), the filter of
//! the paper's Methods ("local regression using weighted linear least squares and a 2nd degree
//! polynomial model using a span of 10% of the total number of data points", docs/model.md section 7).
//!
//! The rules, as MATLAB applies them:
//!
//! * a span below 1 is a fraction of the points: `k = ceil(span n)` points, otherwise `k = floor(span)`,
//!   and never more than `n`;
//! * on uniformly spaced `x` an even `k` is raised to the next odd number (the `k` nearest points of a
//!   uniform grid are symmetric only for odd `k`), and capped at the largest odd number `<= n`;
//! * at each point the `k` nearest neighbours (and any tied with the farthest of them) are fitted by
//!   a quadratic in `x - x_i` with tricube weights `(1 - (d/d_max)^3)^3`, `d_max` the distance to the
//!   farthest neighbour (so it gets weight 0); the smoothed value is the fit at `x_i`;
//! * near the ends the neighbourhood is one-sided (the first or last `k` points).
//!
//! Cost: on a uniformly spaced stretch the fit at `x_i` uses the same offsets and weights for every
//! interior `i`, so it is one fixed linear filter (the fit's equivalent kernel), applied to the whole
//! record at once by FFT convolution (`realfft`): O(n log n) instead of O(n k). Points whose
//! neighbourhood is not a uniform run (the `k` points at the ends, and those around missing frames)
//! are fitted directly, O(k) each, since their weights differ from point to point (their
//! neighbourhoods are found by bisection, eight fits run side by side in vector lanes, and they are
//! shared among the threads; every fit gives the same bits as the one-point definition). With the
//! paper's span (`k` = 10 % of `n`) the ends therefore still cost O(k^2) = O(n^2 / 100), which is
//! what remains of the time on long records (BENCHMARKS.md); a span given in points (`span >= 1`)
//! makes the whole smooth O(n log n). The two paths agree to rounding (tests check 1e-12 of the
//! data's scale against [`smooth_pointwise`], the definition).
//!
//! No robustness iterations (that is `'rloess'`). Written here rather than taken from a crate
//! because the general LOESS crates follow R's `loess` (span rounding `floor(f n)`, no odd-span rule,
//! interpolation on a kd-tree surface by default), which gives different numbers from MATLAB's
//! `smooth` near the ends and for even spans; matching MATLAB exactly is the point.

use rayon::prelude::*;

/// The number of points a MATLAB span covers for `n` points (before the odd-span rule).
pub fn span_points(span: f64, n: usize) -> usize {
    let k = if span < 1.0 {
        (span * n as f64).ceil() as usize
    } else {
        span.floor() as usize
    };
    k.min(n).max(1)
}

/// Whether `x` is uniformly spaced (to rounding).
pub fn is_uniform(x: &[f64]) -> bool {
    if x.len() < 3 {
        return true;
    }
    let h = (x[x.len() - 1] - x[0]) / (x.len() - 1) as f64;
    let tol = 1e-9 * h.abs().max(f64::MIN_POSITIVE);
    x.windows(2).all(|w| ((w[1] - w[0]) - h).abs() <= tol)
}

/// Smooths `y(x)` (with `x` increasing) like `smooth(x, y, span, 'loess')`.
///
/// ```
/// // A quadratic is reproduced exactly by a local quadratic fit.
/// let x: Vec<f64> = (0..50).map(|i| i as f64 * 0.1).collect();
/// let y: Vec<f64> = x.iter().map(|&t| 1.0 + 2.0 * t - 0.5 * t * t).collect();
/// let s = benthic_kinematics::loess::smooth(&x, &y, 0.1);
/// for (a, b) in s.iter().zip(&y) {
///     assert!((a - b).abs() < 1e-10);
/// }
/// ```
pub fn smooth(x: &[f64], y: &[f64], span: f64) -> Vec<f64> {
    let n = x.len().min(y.len());
    let k = neighbours(&x[..n], span);
    if k <= 1 || n < 2 {
        return y[..n].to_vec();
    }
    let h = k / 2;
    let every_point = || (0..n).collect::<Vec<usize>>();
    if h < KERNEL_MIN_HALF_WIDTH || n < 2 * h + 1 {
        return direct_fits(x, y, n, k, &every_point());
    }
    let uniform = uniform_windows(&x[..n], h);
    // Values whose sums overflow (near `f64::MAX`) leave no usable spectrum: the direct fits.
    let Some(mut out) = convolve_centred(&y[..n], &equivalent_kernel(h)) else {
        return direct_fits(x, y, n, k, &every_point());
    };
    // The ends and the points around missing frames, fitted directly.
    let others: Vec<usize> = (0..n).filter(|&i| !uniform[i]).collect();
    for (i, fit) in others.iter().zip(direct_fits(x, y, n, k, &others)) {
        out[*i] = fit;
    }
    out
}

/// The direct fits at `points` (increasing), O(k) each: eight neighbours at a time side by side
/// ([`fit_lanes`]), and shared among the threads (every fit is the same arithmetic on any thread
/// and in any lane, so the result depends on neither).
fn direct_fits(x: &[f64], y: &[f64], n: usize, k: usize, points: &[usize]) -> Vec<f64> {
    points
        .par_chunks(LANES)
        .with_min_len(DIRECT_FITS_PER_TASK / LANES)
        .flat_map_iter(|chunk| match <&[usize; LANES]>::try_from(chunk) {
            Ok(lanes) => fit_lanes(x, y, n, k, lanes).to_vec(),
            Err(_) => chunk.iter().map(|&i| fit_at(x, y, n, i, k)).collect(),
        })
        .collect()
}

/// The least number of points a thread takes at once for the direct fits (a fit costs O(k), and a
/// short record is not worth a second thread).
const DIRECT_FITS_PER_TASK: usize = 64;

/// The same smooth computed by its definition, one local fit per point: O(n k). The reference
/// the kernel path of [`smooth`] is tested and benchmarked against.
pub fn smooth_pointwise(x: &[f64], y: &[f64], span: f64) -> Vec<f64> {
    let n = x.len().min(y.len());
    let k = neighbours(&x[..n], span);
    if k <= 1 || n < 2 {
        return y[..n].to_vec();
    }
    (0..n).map(|i| fit_at(x, y, n, i, k)).collect()
}

/// The neighbourhood size `k` of MATLAB's rules (the span, then the odd rule on uniform data).
fn neighbours(x: &[f64], span: f64) -> usize {
    let n = x.len();
    let mut k = span_points(span, n);
    if k > 1 && is_uniform(x) {
        k = 2 * (k / 2) + 1;
        if k > n {
            k = if n % 2 == 1 { n } else { n - 1 };
        }
    }
    k
}

/// Below this half-width the direct fits are cheap, and the tricube leaves too few weighted points
/// for a well-posed quadratic, so the fallbacks of `fit_at` decide.
const KERNEL_MIN_HALF_WIDTH: usize = 3;

/// Whether the neighbourhood of each point is the uniform run `i-h..=i+h`.
///
/// On such a run the `k` nearest points (`k` is `2h` or `2h + 1`) lie inside it, the farthest at
/// `h` steps (with an even `k` the tie brings the other side's point at `h` steps in, and either way
/// points at `h` steps get weight 0), so the fit at `x_i` is the equivalent kernel's.
fn uniform_windows(x: &[f64], h: usize) -> Vec<bool> {
    let n = x.len();
    let steps: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    // The common step is the median one: missing frames make a few steps longer.
    let mut sorted = steps.clone();
    sorted.sort_by(f64::total_cmp);
    let dx = sorted[sorted.len() / 2];
    if dx.is_nan() || dx <= 0.0 {
        return vec![false; n];
    }
    let tol = 1e-9 * dx;
    let good: Vec<bool> = steps.iter().map(|s| (s - dx).abs() <= tol).collect();
    // prefix[j] = number of good steps among the first j.
    let mut prefix = vec![0usize; n];
    for j in 1..n {
        prefix[j] = prefix[j - 1] + usize::from(good[j - 1]);
    }
    (0..n)
        .map(|i| i >= h && i + h < n && prefix[i + h] - prefix[i - h] == 2 * h)
        .collect()
}

/// The weights `c_m`, `m = -h..=h`, with which the tricube-weighted quadratic fit at a point of a
/// uniform run is `sum_m c_m y_{i+m}`: the first row of `(X^T W X)^-1 X^T W` for `u_m = m / h`.
fn equivalent_kernel(h: usize) -> Vec<f64> {
    let hf = h as f64;
    let pts: Vec<(f64, f64)> = (-(h as isize)..=h as isize)
        .map(|m| {
            let u = m as f64 / hf;
            (u, (1.0 - u.abs().powi(3)).powi(3))
        })
        .collect();
    // By symmetry the odd moments vanish: the intercept is (s4 t0 - s2 t2) / (s0 s4 - s2^2).
    let moment = |p: i32| pts.iter().map(|&(u, w)| w * u.powi(p)).sum::<f64>();
    let (s0, s2, s4) = (moment(0), moment(2), moment(4));
    let det = s0 * s4 - s2 * s2;
    pts.iter()
        .map(|&(u, w)| w * (s4 - s2 * u * u) / det)
        .collect()
}

/// `out_i = sum_m kernel[m + h] y_{i+m}` for the interior points (the ends are left 0), by FFT;
/// `None` when the transform fails (a spectrum overflowed to inf or NaN: realfft refuses an inverse
/// whose end bins are not real).
fn convolve_centred(y: &[f64], kernel: &[f64]) -> Option<Vec<f64>> {
    use realfft::RealFftPlanner;
    let n = y.len();
    let len = (n + kernel.len() - 1).next_power_of_two();
    let mut planner = RealFftPlanner::<f64>::new();
    let forward = planner.plan_fft_forward(len);
    let inverse = planner.plan_fft_inverse(len);
    let spectrum = |data: &[f64]| {
        let mut buf = vec![0.0; len];
        buf[..data.len()].copy_from_slice(data);
        let mut out = forward.make_output_vec();
        forward.process(&mut buf, &mut out).ok()?;
        Some(out)
    };
    // The kernel is symmetric, so convolution and correlation coincide.
    let mut prod = spectrum(y)?;
    for (a, b) in prod.iter_mut().zip(spectrum(kernel)?) {
        *a *= b;
    }
    let mut full = inverse.make_output_vec();
    inverse.process(&mut prod, &mut full).ok()?;
    let h = kernel.len() / 2;
    let scale = 1.0 / len as f64;
    let mut out = vec![0.0; n];
    for i in h..n.saturating_sub(h) {
        out[i] = full[i + h] * scale;
    }
    Some(out)
}

/// The `k` nearest points of `x[i]` in sorted `x`: a window `lo..=hi` of `k` points holding `i`,
/// and `dmax`, its largest distance from `x[i]` (the `k`-th smallest distance).
///
/// The `k` nearest points of sorted data are contiguous, and over the windows `lo..lo + k` holding
/// `i` the left distance `x_i - x_lo` falls as `lo` grows while the right one rises, so the best
/// window is where they cross: found by bisection, O(log k), where growing the window a point at a
/// time cost O(k) a point and half of a long record's time. The distances are the same float
/// expressions as a point-by-point merge would compare, so `dmax` is the same number bit for bit.
fn nearest_window(x: &[f64], n: usize, i: usize, k: usize) -> (usize, usize, f64) {
    let xi = x[i];
    let left = |lo: usize| xi - x[lo];
    let right = |lo: usize| x[lo + k - 1] - xi;
    let (first, last) = (i.saturating_sub(k - 1), i.min(n - k));
    // The first `lo` whose left distance is no longer the larger (or `last + 1` if none is).
    let (mut a, mut b) = (first, last + 1);
    while a < b {
        let mid = a + (b - a) / 2;
        if left(mid) <= right(mid) {
            b = mid;
        } else {
            a = mid + 1;
        }
    }
    // Left of the crossing the window's reach is its left distance, right of it its right one.
    let from_left = (a > first).then(|| (a - 1, left(a - 1)));
    let from_right = (a <= last).then(|| (a, right(a)));
    let (lo, dmax) = match (from_left, from_right) {
        (Some(l), Some(r)) => {
            if r.1 <= l.1 {
                r
            } else {
                l
            }
        }
        (Some(l), None) => l,
        (None, Some(r)) => r,
        (None, None) => (i, 0.0),
    };
    (lo, lo + k - 1, dmax)
}

/// The neighbourhood of point `i` (its `k` nearest points and any tied with the farthest) as
/// `lo..=hi`, and `1 / d_max`, the scale of the fit's variable `u = (x - x_i) / d_max`.
fn neighbourhood(x: &[f64], n: usize, i: usize, k: usize) -> (usize, usize, f64) {
    let xi = x[i];
    let (mut lo, mut hi, mut dmax) = nearest_window(x, n, i, k);
    // Points tied with the farthest neighbour belong to the neighbourhood too (MATLAB's `<=`).
    while lo > 0 && xi - x[lo - 1] <= dmax {
        lo -= 1;
    }
    while hi + 1 < n && x[hi + 1] - xi <= dmax {
        hi += 1;
    }
    if dmax == 0.0 {
        dmax = 1.0;
    }
    (lo, hi, 1.0 / dmax)
}

/// The tricube weight `(1 - |u|^3)^3` (0 from `|u| = 1` on).
fn tricube(u: f64) -> f64 {
    let a = u.abs().min(1.0);
    let c = 1.0 - a * a * a;
    c * c * c
}

/// The fit's value at `u = 0` from its moments: the quadratic, or a line or a constant where the
/// points with weight are too few for it, or `y_i` where even that fails.
fn intercept(s: &[f64; 5], t: &[f64; 3], y_i: f64) -> f64 {
    (0..=2usize)
        .rev()
        .find_map(|degree| weighted_poly_intercept(s, t, degree))
        .unwrap_or(y_i)
}

/// The local quadratic fit at point `i` over its `k` nearest neighbours.
fn fit_at(x: &[f64], y: &[f64], n: usize, i: usize, k: usize) -> f64 {
    let xi = x[i];
    let (lo, hi, inv) = neighbourhood(x, n, i, k);
    // Weighted least squares in the scaled, centred variable u, from the weighted moments, in
    // one pass without allocation.
    let moments = |unit_weights: bool| {
        let (mut s, mut t, mut w_max) = ([0.0f64; 5], [0.0f64; 3], 0.0f64);
        for j in lo..=hi {
            let u = (x[j] - xi) * inv;
            let w = if unit_weights { 1.0 } else { tricube(u) };
            w_max = w_max.max(w);
            let (u2, wy) = (u * u, w * y[j]);
            s[0] += w;
            s[1] += w * u;
            s[2] += w * u2;
            s[3] += w * u2 * u;
            s[4] += w * u2 * u2;
            t[0] += wy;
            t[1] += wy * u;
            t[2] += wy * u2;
        }
        (s, t, w_max)
    };
    let (mut s, mut t, w_max) = moments(false);
    if w_max < f64::EPSILON {
        (s, t, _) = moments(true);
    }
    intercept(&s, &t, y[i])
}

/// How many points [`fit_lanes`] fits side by side.
const LANES: usize = 8;

/// The fits at the points `points`, each the number [`fit_at`] gives bit for bit, computed side
/// by side: one pass over the union of their neighbourhoods with a lane per point.
///
/// A single fit's sums are chains of dependent additions, one term a point; eight fits at once
/// keep eight independent chains in flight (and in vector registers), several times the
/// throughput. Each lane adds its own terms in the order `fit_at` does; outside its
/// neighbourhood it adds exact zeros, which change no sum (a sum that starts at `+0` never
/// becomes `-0`, and `s + 0 = s` otherwise). Points whose neighbourhoods lie far apart, or with
/// no weighted neighbour, are fitted one by one.
fn fit_lanes(x: &[f64], y: &[f64], n: usize, k: usize, points: &[usize; LANES]) -> [f64; LANES] {
    let mut lo = [0usize; LANES];
    let mut hi = [0usize; LANES];
    let mut xi = [0.0f64; LANES];
    let mut inv = [0.0f64; LANES];
    for (l, &i) in points.iter().enumerate() {
        (lo[l], hi[l], inv[l]) = neighbourhood(x, n, i, k);
        xi[l] = x[i];
    }
    let (first, last) = (
        *lo.iter().min().unwrap_or(&0),
        *hi.iter().max().unwrap_or(&0),
    );
    let widest = (0..LANES).map(|l| hi[l] - lo[l] + 1).max().unwrap_or(0);
    if last - first + 1 > widest + 2 * LANES {
        return points.map(|i| fit_at(x, y, n, i, k));
    }
    let (s, t, w_max) = pulp::Arch::new().dispatch(LaneMoments {
        x,
        y,
        first,
        last,
        lo: lo.map(|v| v as f64),
        hi: hi.map(|v| v as f64),
        xi,
        inv,
    });
    let mut out = [0.0f64; LANES];
    for (l, &i) in points.iter().enumerate() {
        out[l] = if w_max[l] < f64::EPSILON {
            fit_at(x, y, n, i, k)
        } else {
            intercept(&s.map(|p| p[l]), &t.map(|p| p[l]), y[i])
        };
    }
    out
}

/// The weighted moments of [`LANES`] fits over `first..=last`, lane `l` over its neighbourhood
/// `lo[l]..=hi[l]` (bounds as floats: exact, and compared in vector registers on every core).
///
/// A `pulp::WithSimd` operation so that the loop is compiled for the widest vectors the core has
/// (eight lanes are one AVX-512 register, two AVX2 ones) with the moments held lane by lane
/// (`s[p][l]`); the lanes' bodies are selects, not branches, so that they vectorise. The
/// arithmetic is [`fit_at`]'s, operation by operation (no fused multiply-add is introduced).
struct LaneMoments<'a> {
    x: &'a [f64],
    y: &'a [f64],
    first: usize,
    last: usize,
    lo: [f64; LANES],
    hi: [f64; LANES],
    xi: [f64; LANES],
    inv: [f64; LANES],
}

impl pulp::WithSimd for LaneMoments<'_> {
    type Output = ([[f64; LANES]; 5], [[f64; LANES]; 3], [f64; LANES]);

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, _simd: S) -> Self::Output {
        let mut s = [[0.0f64; LANES]; 5];
        let mut t = [[0.0f64; LANES]; 3];
        let mut w_max = [0.0f64; LANES];
        for j in self.first..=self.last {
            let (xj, yj, at) = (self.x[j], self.y[j], j as f64);
            for l in 0..LANES {
                let inside = self.lo[l] <= at && at <= self.hi[l];
                let u = (xj - self.xi[l]) * self.inv[l];
                let w = tricube(u);
                // Outside its neighbourhood a lane adds exact zeros.
                let (u, w, y_l) = if inside { (u, w, yj) } else { (0.0, 0.0, 0.0) };
                w_max[l] = w_max[l].max(w);
                let (u2, wy) = (u * u, w * y_l);
                s[0][l] += w;
                s[1][l] += w * u;
                s[2][l] += w * u2;
                s[3][l] += w * u2 * u;
                s[4][l] += w * u2 * u2;
                t[0][l] += wy;
                t[1][l] += wy * u;
                t[2][l] += wy * u2;
            }
        }
        (s, t, w_max)
    }
}

/// Intercept of the weighted least-squares polynomial of `degree` whose normal equations have the
/// moments `s[p] = sum w u^p` and `t[p] = sum w u^p y`, or `None` when the fit is rank-deficient
/// (too few points with weight).
fn weighted_poly_intercept(s: &[f64; 5], t: &[f64; 3], degree: usize) -> Option<f64> {
    let m = degree + 1;
    let mut a = [[0.0f64; 3]; 3];
    let mut b = [0.0f64; 3];
    b[..m].copy_from_slice(&t[..m]);
    for (r, row) in a.iter_mut().enumerate().take(m) {
        row[..m].copy_from_slice(&s[r..r + m]);
    }
    let scale = a[0][0].abs().max(f64::MIN_POSITIVE);
    // Gaussian elimination with partial pivoting on the m x m normal equations.
    for col in 0..m {
        let piv = (col..m).max_by(|&p, &q| a[p][col].abs().total_cmp(&a[q][col].abs()))?;
        if a[piv][col].abs() < 1e-12 * scale {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        for r in col + 1..m {
            let f = a[r][col] / a[col][col];
            let pivot_row = a[col];
            for (x, p) in a[r][col..m].iter_mut().zip(&pivot_row[col..m]) {
                *x -= f * p;
            }
            b[r] -= f * b[col];
        }
    }
    let mut sol = [0.0f64; 3];
    for r in (0..m).rev() {
        let mut s = b[r];
        for c in r + 1..m {
            s -= a[r][c] * sol[c];
        }
        sol[r] = s / a[r][r];
    }
    Some(sol[0])
}

/// Numerical derivative `dy/dx`: central differences inside, one-sided at the ends (MATLAB's
/// `gradient` on the sample points).
pub fn derivative(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len().min(y.len());
    if n < 2 {
        return vec![0.0; n];
    }
    (0..n)
        .map(|i| {
            let (a, b) = if i == 0 {
                (0, 1)
            } else if i == n - 1 {
                (n - 2, n - 1)
            } else {
                (i - 1, i + 1)
            };
            (y[b] - y[a]) / (x[b] - x[a])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The tricube-weighted quadratic fit at one point, written out by hand for a 5-point
    /// neighbourhood: the normal equations solved by Cramer's rule.
    fn hand_fit(u: &[f64], y: &[f64], w: &[f64]) -> f64 {
        let s = |p: i32| u.iter().zip(w).map(|(u, w)| w * u.powi(p)).sum::<f64>();
        let t = |p: i32| {
            u.iter()
                .zip(w)
                .zip(y)
                .map(|((u, w), y)| w * u.powi(p) * y)
                .sum::<f64>()
        };
        let m = [[s(0), s(1), s(2)], [s(1), s(2), s(3)], [s(2), s(3), s(4)]];
        let r = [t(0), t(1), t(2)];
        let det = |m: [[f64; 3]; 3]| {
            m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
                - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
                + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
        };
        let mut m0 = m;
        for k in 0..3 {
            m0[k][0] = r[k];
        }
        det(m0) / det(m)
    }

    /// The `k` nearest points by the definition: merge outwards from `i`, a point at a time, taking
    /// the nearer side (the left one on a tie); the largest distance taken.
    fn merged_window(x: &[f64], i: usize, k: usize) -> f64 {
        let (xi, n) = (x[i], x.len());
        let (mut lo, mut hi) = (i, i);
        while hi - lo + 1 < k {
            let left = if lo > 0 {
                xi - x[lo - 1]
            } else {
                f64::INFINITY
            };
            let right = if hi + 1 < n {
                x[hi + 1] - xi
            } else {
                f64::INFINITY
            };
            if left <= right {
                lo -= 1;
            } else {
                hi += 1;
            }
        }
        (xi - x[lo]).max(x[hi] - xi)
    }

    #[test]
    fn the_bisected_window_reaches_as_far_as_the_merge() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for trial in 0..300 {
            let n = rng.random_range(2..60);
            // Sorted times with repeated values and gaps, so that ties and one-sided ends occur.
            let mut x: Vec<f64> = (0..n)
                .map(|_| f64::from(rng.random_range(0..(n as u32 + 3))) * 0.1)
                .collect();
            x.sort_by(f64::total_cmp);
            for k in 1..=n {
                for i in 0..n {
                    let (lo, hi, dmax) = nearest_window(&x, n, i, k);
                    assert_eq!(hi - lo + 1, k, "trial {trial}, n {n}, i {i}, k {k}");
                    assert!(lo <= i && i <= hi);
                    let want = merged_window(&x, i, k);
                    assert_eq!(
                        dmax.to_bits(),
                        want.to_bits(),
                        "trial {trial}, i {i}, k {k}"
                    );
                    assert_eq!(dmax, (x[i] - x[lo]).max(x[hi] - x[i]));
                }
            }
        }
    }

    #[test]
    fn side_by_side_fits_equal_single_fits_bit_for_bit() {
        use rand::{Rng, SeedableRng};
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        for trial in 0..200 {
            let n = rng.random_range(LANES..120);
            // Uneven, sometimes tied times with a few long gaps; values of mixed sign and scale,
            // and a NaN far from some of the points (it must reach only the fits it is part of).
            let mut x: Vec<f64> = (0..n)
                .map(|_| f64::from(rng.random_range(0..4 * n as u32)) * 0.01)
                .collect();
            x.sort_by(f64::total_cmp);
            let mut y: Vec<f64> = (0..n)
                .map(|_| rng.random_range(-1.0..1.0) * 10f64.powi(rng.random_range(-3..4)))
                .collect();
            if trial % 5 == 0 {
                y[n - 1] = f64::NAN;
            }
            let k = rng.random_range(2..=n);
            let start = rng.random_range(0..=n - LANES);
            // Neighbouring points (as at the ends), and scattered ones (as around missing frames).
            let mut points: [usize; LANES] = std::array::from_fn(|l| start + l);
            if trial % 2 == 1 {
                points = std::array::from_fn(|_| rng.random_range(0..n));
                points.sort_unstable();
            }
            let side = fit_lanes(&x, &y, n, k, &points);
            for (l, &i) in points.iter().enumerate() {
                let one = fit_at(&x, &y, n, i, k);
                assert_eq!(
                    side[l].to_bits(),
                    one.to_bits(),
                    "trial {trial}: n {n}, k {k}, i {i}"
                );
            }
        }
    }

    #[test]
    fn span_rules_follow_matlab() {
        assert_eq!(span_points(0.1, 95), 10); // ceil(9.5)
        assert_eq!(span_points(0.1, 100), 10);
        assert_eq!(span_points(7.0, 100), 7);
        assert_eq!(span_points(0.1, 5), 1);
    }

    #[test]
    fn interior_and_end_points_match_a_hand_computed_fit() {
        // 50 uniform points, span 0.2 -> 10 points -> 11 (odd rule): interior neighbourhoods are
        // i-5..i+5 with d_max = 5; point j < 5 uses points 0..10 with d_max = 10 - j.
        // (With 5 points the two outer ones get weight 0 and a quadratic through the other three
        // reproduces the data: MATLAB's smooth(y, 5, 'loess') is the identity inside.)
        let h = 0.5;
        let x: Vec<f64> = (0..50).map(|i| h * i as f64).collect();
        let y: Vec<f64> = x
            .iter()
            .map(|&t| (0.7 * t).sin() + 0.1 * (3.1 * t).cos())
            .collect();
        let s = smooth(&x, &y, 0.2);
        let tri = |d: f64| (1.0 - d.abs().powi(3)).powi(3);
        let check = |i: usize, lo: usize, dmax: f64| {
            let idx: Vec<usize> = (lo..lo + 11).collect();
            let u: Vec<f64> = idx.iter().map(|&j| (j as f64 - i as f64) * h).collect();
            let w: Vec<f64> = idx
                .iter()
                .map(|&j| tri((j as f64 - i as f64) / dmax))
                .collect();
            let yy: Vec<f64> = idx.iter().map(|&j| y[j]).collect();
            let want = hand_fit(&u, &yy, &w);
            assert!((s[i] - want).abs() < 1e-12, "point {i}: {} vs {want}", s[i]);
        };
        check(20, 15, 5.0);
        check(0, 0, 10.0);
        check(1, 0, 9.0);
        check(4, 0, 6.0);
        check(5, 0, 5.0);
        check(49, 39, 10.0);
        check(47, 39, 8.0);
        // The smooth differs from the data (it is not the identity).
        assert!((s[20] - y[20]).abs() > 1e-3);
        for (a, b) in smooth(&x, &y, 5.0)[2..48].iter().zip(&y[2..48]) {
            assert!((a - b).abs() < 1e-12);
        }
    }

    fn signal(x: &[f64]) -> Vec<f64> {
        x.iter()
            .map(|&t| 3.0 * (0.7 * t).sin() + 0.4 * (5.3 * t).cos() + 0.02 * t * t)
            .collect()
    }

    fn assert_close(a: &[f64], b: &[f64]) {
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (i, (p, q)) in a.iter().zip(b).enumerate() {
            assert!((p - q).abs() <= 1e-12 * scale, "point {i}: {p} vs {q}");
        }
    }

    #[test]
    fn kernel_path_matches_the_direct_fits_on_uniform_data() {
        for n in [70usize, 401, 1000] {
            let x: Vec<f64> = (0..n).map(|i| 0.01 * i as f64).collect();
            let y = signal(&x);
            let s = smooth(&x, &y, 0.1);
            assert!(neighbours(&x, 0.1) / 2 >= KERNEL_MIN_HALF_WIDTH);
            assert_close(&s, &smooth_pointwise(&x, &y, 0.1));
        }
    }

    #[test]
    fn kernel_path_matches_the_direct_fits_around_missing_frames() {
        // Frames 300-309 and 612 dropped: x is not uniform, k stays even, and the windows that
        // straddle a gap are fitted one by one.
        let x: Vec<f64> = (0..1000usize)
            .filter(|i| !(300..310).contains(i) && *i != 612)
            .map(|i| 0.01 * i as f64)
            .collect();
        assert!(!is_uniform(&x));
        let y = signal(&x);
        assert_close(&smooth(&x, &y, 0.1), &smooth_pointwise(&x, &y, 0.1));
        // An even k on uniform windows: the tie rule gives the same fit as 2h + 1.
        assert_eq!(neighbours(&x, 40.0), 40);
        assert_close(&smooth(&x, &y, 40.0), &smooth_pointwise(&x, &y, 40.0));
    }

    #[test]
    fn the_equivalent_kernel_reproduces_quadratics_and_sums_to_one() {
        for h in [3usize, 10, 57] {
            let c = equivalent_kernel(h);
            assert_eq!(c.len(), 2 * h + 1);
            assert!((c.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            // First and second moments vanish: a local quadratic is passed through unchanged.
            let m1: f64 = c
                .iter()
                .enumerate()
                .map(|(j, c)| c * (j as f64 - h as f64))
                .sum();
            let m2: f64 = c
                .iter()
                .enumerate()
                .map(|(j, c)| c * (j as f64 - h as f64).powi(2))
                .sum();
            assert!(m1.abs() < 1e-12 && m2.abs() < 1e-10, "h = {h}: {m1} {m2}");
            assert_eq!(c[0], 0.0);
        }
    }

    #[test]
    fn even_span_is_made_odd_on_uniform_data() {
        // span 0.08 of 50 -> 4 points -> 5 on a uniform grid: same as span 0.1.
        let x: Vec<f64> = (0..50).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|&t| (0.3 * t).sin()).collect();
        assert_eq!(smooth(&x, &y, 0.08), smooth(&x, &y, 0.1));
    }

    #[test]
    fn values_near_the_largest_float_do_not_panic() {
        // The FFT's sums overflow to inf and NaN: realfft refused the spectrum (a panic in
        // `benthic kinematics`); the smooth falls back to the direct fits.
        let x: Vec<f64> = (0..200).map(|i| i as f64 * 0.01).collect();
        let mut y: Vec<f64> = x.iter().map(|t| t.sin()).collect();
        y[100] = 1.5e308;
        y[101] = 1.5e308;
        assert_eq!(smooth(&x, &y, 0.1).len(), 200);
        y[50] = f64::INFINITY;
        assert_eq!(smooth(&x, &y, 0.1).len(), 200);
    }

    #[test]
    fn derivative_of_a_quadratic_is_exact_inside() {
        let x: Vec<f64> = (0..10).map(|i| i as f64 * 0.25).collect();
        let y: Vec<f64> = x.iter().map(|&t| t * t).collect();
        let d = derivative(&x, &y);
        for i in 1..9 {
            assert!((d[i] - 2.0 * x[i]).abs() < 1e-12);
        }
    }
}
