//! The basins of the slow and fast gaits, and the steps to converge to them.

use crate::style::{self as plot, perr, ACCENT, STABLE, UNSTABLE};
use crate::two_param::HeatMap;
use crate::{Figure, Result};
use benthic_analysis::basins::{BasinCell, Outcome};
use benthic_tasks::basins::BasinResult;
use plotters::coord::Shift;
use plotters::prelude::*;

fn outcome_color(o: Outcome) -> RGBColor {
    match o {
        Outcome::Slow => RGBColor(170, 200, 240),
        Outcome::Fast => RGBColor(250, 200, 120),
        Outcome::Periodic => RGBColor(150, 120, 200),
        Outcome::Aperiodic => RGBColor(120, 40, 60),
    }
}

/// Grey levels for steps to converge on a log scale.
fn steps_color(steps: u32, max: u32) -> RGBColor {
    let x = ((1.0 + steps as f64).ln() / (1.0 + max as f64).ln()).clamp(0.0, 1.0);
    let level = (x * 12.0).round() / 12.0;
    let c = (245.0 - 215.0 * level) as u8;
    RGBColor(c, c, c)
}

/// Fig.: the basins of the two gaits over (gamma, v0), and the steps to converge.
pub struct BasinFigure<'a> {
    /// The result drawn.
    pub r: &'a BasinResult,
}

impl Figure for BasinFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let r = self.r;
        let panels = root.split_evenly((1, 2));
        let maxsteps = r.cells.iter().map(|c| c.steps).max().unwrap_or(1).max(1);
        // Cells are stored gamma-major; the picture has gamma horizontal, v0 vertical.
        let (ng, nv) = (r.gammas.len(), r.v0s.len());
        let transpose = |f: &dyn Fn(&BasinCell) -> RGBColor| -> Vec<RGBColor> {
            let mut out = Vec::with_capacity(ng * nv);
            for j in 0..nv {
                for i in 0..ng {
                    out.push(f(&r.cells[i * nv + j]));
                }
            }
            out
        };
        for (k, panel) in panels.iter().enumerate() {
            let title = if k == 0 {
                format!("Basins, α0 = {}, κ = {}", r.map.alpha0, r.map.kappa)
            } else {
                "Steps to converge (log grey scale)".to_string()
            };
            let (g0, g1) = (r.gammas[0], *r.gammas.last().unwrap());
            let (v0, v1) = (r.v0s[0], *r.v0s.last().unwrap());
            let mut chart = ChartBuilder::on(panel)
                .margin(15)
                .caption(title, plot::label_font(18))
                .x_label_area_size(50)
                .y_label_area_size(65)
                .build_cartesian_2d(g0..g1, v0..v1)
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("γ = T / (ω² L² m)")
                .y_desc("initial speed v0 / (ω L)")
                .axis_desc_style(plot::label_font(18))
                .label_style(plot::label_font(14))
                .draw()
                .map_err(perr)?;
            let colors = if k == 0 {
                transpose(&|c| outcome_color(c.outcome))
            } else {
                transpose(&|c| steps_color(c.steps, maxsteps))
            };
            HeatMap {
                nx: ng,
                ny: nv,
                x_range: (g0, g1),
                y_range: (v0, v1),
                colors,
            }
            .draw(&mut chart)?;
            if k == 0 {
                for o in [
                    Outcome::Slow,
                    Outcome::Fast,
                    Outcome::Periodic,
                    Outcome::Aperiodic,
                ] {
                    if r.cells.iter().any(|c| c.outcome == o) {
                        let c = outcome_color(o);
                        chart
                            .draw_series(std::iter::empty::<Rectangle<(f64, f64)>>())
                            .map_err(perr)?
                            .label(format!("{o:?} gait").to_lowercase())
                            .legend(move |(x, y)| {
                                Rectangle::new([(x, y - 6), (x + 16, y + 6)], c.filled())
                            });
                    }
                }
            }
            let th = &r.thresholds;
            if !th.is_empty() {
                chart
                    .draw_series(LineSeries::new(
                        th.iter()
                            .map(|t| (t.unstable, t.gamma))
                            .map(|(v, g)| (g, v)),
                        UNSTABLE.stroke_width(2),
                    ))
                    .map_err(perr)?
                    .label("threshold: unstable fixed point")
                    .legend(|(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], UNSTABLE.stroke_width(2))
                    });
                chart
                    .draw_series(LineSeries::new(
                        th.iter().map(|t| (t.gamma, t.fast)),
                        STABLE.stroke_width(2),
                    ))
                    .map_err(perr)?
                    .label("stable gaits")
                    .legend(|(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], STABLE.stroke_width(2))
                    });
                chart
                    .draw_series(LineSeries::new(
                        th.iter().map(|t| (t.gamma, t.slow)),
                        STABLE.stroke_width(2),
                    ))
                    .map_err(perr)?;
            }
            if let Some(t) = &r.threshold {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        (t.gamma, t.unstable),
                        5,
                        ACCENT.filled(),
                    )))
                    .map_err(perr)?
                    .label(format!("γ = {}: threshold v0 = {:.4}", t.gamma, t.unstable))
                    .legend(|(x, y)| Circle::new((x + 8, y), 5, ACCENT.filled()));
            }
            plot::draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 13)?;
        }
        Ok(())
    }
}
