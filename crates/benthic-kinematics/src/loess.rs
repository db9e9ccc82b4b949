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
//! No robustness iterations (that is `'rloess'`). Written here rather than taken from a crate
//! because the general LOESS crates follow R's `loess` (span rounding `floor(f n)`, no odd-span rule,
//! interpolation on a kd-tree surface by default), which gives different numbers from MATLAB's
//! `smooth` near the ends and for even spans; matching MATLAB exactly is the point.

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
    let mut k = span_points(span, n);
    if k <= 1 || n < 2 {
        return y[..n].to_vec();
    }
    if is_uniform(&x[..n]) {
        k = 2 * (k / 2) + 1;
        if k > n {
            k = if n % 2 == 1 { n } else { n - 1 };
        }
    }
    (0..n).map(|i| fit_at(x, y, n, i, k)).collect()
}

/// The local quadratic fit at point `i` over its `k` nearest neighbours.
fn fit_at(x: &[f64], y: &[f64], n: usize, i: usize, k: usize) -> f64 {
    let xi = x[i];
    // The k nearest points of sorted data are contiguous: grow a window from i.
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
    let mut dmax = (xi - x[lo]).max(x[hi] - xi);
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
    let mut w: Vec<f64> = (lo..=hi)
        .map(|j| {
            let u = ((x[j] - xi).abs() / dmax).min(1.0);
            (1.0 - u * u * u).powi(3)
        })
        .collect();
    if w.iter().all(|&v| v < f64::EPSILON) {
        w.iter_mut().for_each(|v| *v = 1.0);
    }
    // Weighted least squares in the scaled, centred variable u = (x - x_i) / d_max.
    let pts: Vec<(f64, f64, f64)> = (lo..=hi)
        .zip(&w)
        .map(|(j, &wj)| ((x[j] - xi) / dmax, y[j], wj))
        .collect();
    for degree in (0..=2usize).rev() {
        if let Some(c0) = weighted_poly_intercept(&pts, degree) {
            return c0;
        }
    }
    y[i]
}

/// Intercept of the weighted least-squares polynomial of `degree` through `(u, y, w)`, or `None`
/// when the fit is rank-deficient (too few points with weight).
fn weighted_poly_intercept(pts: &[(f64, f64, f64)], degree: usize) -> Option<f64> {
    let m = degree + 1;
    let mut a = [[0.0f64; 3]; 3];
    let mut b = [0.0f64; 3];
    for &(u, y, w) in pts {
        let p = [1.0, u, u * u];
        for r in 0..m {
            b[r] += w * p[r] * y;
            for c in 0..m {
                a[r][c] += w * p[r] * p[c];
            }
        }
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

    #[test]
    fn even_span_is_made_odd_on_uniform_data() {
        // span 0.08 of 50 -> 4 points -> 5 on a uniform grid: same as span 0.1.
        let x: Vec<f64> = (0..50).map(|i| i as f64).collect();
        let y: Vec<f64> = x.iter().map(|&t| (0.3 * t).sin()).collect();
        assert_eq!(smooth(&x, &y, 0.08), smooth(&x, &y, 0.1));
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
