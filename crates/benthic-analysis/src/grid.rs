//! Iterating the map over grids of (`gamma`, initial speed), in parallel with rayon.
//!
//! Every cell is independent; rows are distributed over the thread pool and each cell's result
//! depends only on its inputs, so the output is the same bit for bit whatever the thread count.

use benthic_model::map::StepMap;
use rayon::prelude::*;
use serde::Serialize;

/// An evenly spaced axis of `n` values from `lo` to `hi` inclusive.
///
/// ```
/// assert_eq!(benthic_analysis::grid::linspace(0.0, 1.0, 3), vec![0.0, 0.5, 1.0]);
/// ```
pub fn linspace(lo: f64, hi: f64, n: usize) -> Vec<f64> {
    match n {
        0 => vec![],
        1 => vec![lo],
        _ => (0..n)
            .map(|i| lo + (hi - lo) * i as f64 / (n - 1) as f64)
            .collect(),
    }
}

/// The result of iterating one cell.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CellOutcome {
    /// Speed after the last step.
    pub final_speed: f64,
    /// First step after which the speed stayed within `tol` of the final speed, or `steps + 1`
    /// if it never settled (a periodic or chaotic attractor).
    pub settle_step: usize,
}

/// Iterates `map` at every `gamma` (rows) from every `v0` (columns) for `steps` steps.
/// Returns row-major outcomes (`gammas.len() * v0s.len()`). After a stop request
/// ([`benthic_interrupt`]) the cells not yet computed stay blank (speed 0, step 0): the caller
/// looks at the request and discards the grid.
pub fn iterate_grid(
    map: &StepMap,
    gammas: &[f64],
    v0s: &[f64],
    steps: usize,
    tol: f64,
) -> Vec<CellOutcome> {
    let mut out = vec![
        CellOutcome {
            final_speed: 0.0,
            settle_step: 0
        };
        gammas.len() * v0s.len()
    ];
    out.par_chunks_mut(v0s.len().max(1))
        .zip(gammas.par_iter())
        .for_each(|(row, &g)| {
            let m = map.with_gamma(g);
            let mut trace = vec![0.0; steps + 1];
            for (cell, &v0) in row.iter_mut().zip(v0s) {
                // After a stop request the rest stay blank; the caller discards the grid.
                if benthic_interrupt::stop_requested() {
                    return;
                }
                let mut v = v0;
                trace[0] = v;
                for t in trace.iter_mut().skip(1) {
                    v = m.next(v);
                    *t = v;
                }
                let settle = trace
                    .iter()
                    .rposition(|&x| (x - v).abs() > tol)
                    .map_or(0, |i| i + 1);
                *cell = CellOutcome {
                    final_speed: v,
                    settle_step: settle,
                };
            }
        });
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_matches_serial_iteration() {
        let map = StepMap::ideal(2.25, 0.0).unwrap();
        let g = linspace(0.0, 0.5, 7);
        let v = linspace(0.0, 3.0, 5);
        let out = iterate_grid(&map, &g, &v, 60, 1e-9);
        for (i, &gi) in g.iter().enumerate() {
            for (j, &vj) in v.iter().enumerate() {
                let m = map.with_gamma(gi);
                let last = *m.iterate(vj, 60).last().unwrap();
                assert_eq!(out[i * v.len() + j].final_speed, last);
            }
        }
    }

    #[test]
    fn bistable_torque_has_two_attractors() {
        // gamma = 0.1, alpha0 = 2.25: from rest slow, from a flying start fast.
        let map = StepMap::ideal(2.25, 0.1).unwrap();
        let out = iterate_grid(&map, &[0.1], &[0.0, 2.4], 200, 1e-10);
        assert!(out[0].final_speed < 0.1);
        assert!((out[1].final_speed - 1.648269625020).abs() < 1e-9);
    }
}
