//! The cobweb of the step map (paper eq. 2): `v_{i+1} = P(v_i)` against the diagonal, iterates
//! from given starts, and the fixed points (eq. 4) marked by their stability (eq. 5).

use crate::style::{self as plot, perr, MUTED, PALETTE, STABLE, UNSTABLE};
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
                "Step map, α0 = {}, γ = {}, κ = {}",
                map.alpha0, map.gamma, map.kappa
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
        let mut chart = ChartBuilder::on(root)
            .margin(20)
            .caption(&self.title, plot::label_font(20))
            .x_label_area_size(55)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..self.v_max, 0.0..top * 1.02)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("post-impact speed v_i / (ω L)")
            .y_desc("next speed v_(i+1)")
            .axis_desc_style(plot::label_font(20))
            .label_style(plot::label_font(16))
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                [(0.0, 0.0), (self.v_max, self.v_max)],
                plot::line(MUTED, 1),
            ))
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                self.curve.iter().copied(),
                plot::line(STABLE, 2),
            ))
            .map_err(perr)?
            .label("step map P(v)")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], STABLE.stroke_width(2)));
        for (k, (label, pts)) in self.paths.iter().enumerate() {
            let c = PALETTE[2 + k % (PALETTE.len() - 2)];
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), plot::line(c, 1)))
                .map_err(perr)?
                .label(label.as_str())
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        for stable in [true, false] {
            let pts: Vec<f64> = self
                .fixed
                .iter()
                .filter(|f| f.1 == stable)
                .map(|f| f.0)
                .collect();
            if pts.is_empty() {
                continue;
            }
            let (label, style) = if stable {
                ("stable fixed point", STABLE.filled())
            } else {
                ("unstable fixed point", UNSTABLE.stroke_width(2))
            };
            chart
                .draw_series(pts.iter().map(|&v| Circle::new((v, v), 6, style)))
                .map_err(perr)?
                .label(label)
                .legend(move |(x, y)| Circle::new((x + 10, y), 5, style));
        }
        plot::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 15)
    }
}
