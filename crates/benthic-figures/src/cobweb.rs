//! The cobweb of the step map (paper eq. 2): `v_{i+1} = P(v_i)` against the diagonal, iterates
//! from given starts, and the fixed points (eq. 4) marked by their stability (eq. 5).

use crate::style::{self as plot, perr, Legend, Mark, MUTED, PALETTE, STABLE, UNSTABLE};
use crate::{Figure, Result};
use benthic_analysis::grid::linspace;
use benthic_analysis::Stability;
use benthic_tasks::fixed_points::FixedPointResult;
use benthic_tasks::iterate::IterateResult;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The step map's graph, cobweb paths and fixed points.
pub struct CobwebFigure {
    /// The graph `(v, P(v))`.
    pub curve: Vec<(f64, f64)>,
    /// Cobweb paths with their legend labels.
    pub paths: Vec<(String, Vec<(f64, f64)>)>,
    /// Fixed points `(v*, stable)`.
    pub fixed: Vec<(f64, bool)>,
    /// Both axes run over `[0, v_max]`.
    pub v_max: f64,
    /// Title line.
    pub title: String,
}

impl CobwebFigure {
    /// The cobweb of the fixed points' map over `[0, v_max]` with the iterated runs.
    pub fn new(fixed: &FixedPointResult, runs: &[(&str, &IterateResult)], v_max: f64) -> Self {
        let map = fixed.map;
        let curve = linspace(0.0, v_max, 400)
            .into_iter()
            .map(|v| (v, map.next(v)))
            .collect();
        let paths = runs
            .iter()
            .map(|(label, r)| {
                let v = r.speeds();
                let mut pts = vec![(v[0], 0.0)];
                for w in v.windows(2) {
                    pts.push((w[0], w[1]));
                    pts.push((w[1], w[1]));
                }
                (label.to_string(), pts)
            })
            .collect();
        CobwebFigure {
            curve,
            paths,
            fixed: fixed
                .fixed_points
                .iter()
                .filter(|f| f.v <= v_max)
                .map(|f| (f.v, f.stability == Stability::Stable))
                .collect(),
            v_max,
            title: format!(
                "Step map, α₀ = {}, γ = {}, κ = {}",
                plot::num(map.alpha0, 4),
                plot::num(map.gamma, 4),
                plot::num(map.kappa, 4)
            ),
        }
    }
}

impl Figure for CobwebFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let top = self
            .curve
            .iter()
            .map(|p| p.1)
            .filter(|y| y.is_finite())
            .fold(self.v_max, f64::max);
        let path_colour = |k: usize| PALETTE[2 + k % (PALETTE.len() - 2)];
        let mut legend = Legend::new()
            .add(Mark::Line(STABLE), "step map P(v)")
            .add(Mark::Line(MUTED), "vᵢ₊₁ = vᵢ (diagonal)");
        for (k, (label, _)) in self.paths.iter().enumerate() {
            legend.push(Mark::Line(path_colour(k)), label.as_str());
        }
        for (stable, mark, label) in [
            (true, Mark::Dot(STABLE), "stable fixed point"),
            (false, Mark::Ring(UNSTABLE), "unstable fixed point"),
        ] {
            if self.fixed.iter().any(|f| f.1 == stable) {
                legend.push(mark, label);
            }
        }
        let area = root.titled(&self.title, plot::title_font()).map_err(perr)?;
        let area = plot::legend_strip(&area, &legend)?;
        let mut chart = ChartBuilder::on(&area)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(0.0..self.v_max)?, plot::axis(0.0..top * 1.02)?)
            .map_err(perr)?;
        plot::axes(
            &mut chart,
            "post-impact speed vᵢ / (ω L)",
            "next speed vᵢ₊₁ / (ω L)",
        )?;
        chart
            .draw_series(LineSeries::new(
                [(0.0, 0.0), (self.v_max, self.v_max)],
                plot::line(MUTED, plot::THIN),
            ))
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                self.curve.iter().copied(),
                plot::line(STABLE, plot::LINE),
            ))
            .map_err(perr)?;
        for (k, (_, pts)) in self.paths.iter().enumerate() {
            chart
                .draw_series(LineSeries::new(
                    pts.iter().copied(),
                    plot::line(path_colour(k), plot::THIN),
                ))
                .map_err(perr)?;
        }
        for &(v, stable) in &self.fixed {
            let style = if stable {
                STABLE.filled()
            } else {
                UNSTABLE.stroke_width(plot::LINE)
            };
            chart
                .draw_series(std::iter::once(Circle::new((v, v), plot::MARKER, style)))
                .map_err(perr)?;
        }
        Ok(())
    }
}
