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
        Outcome::Slow => plot::PALE[0],
        Outcome::Fast => plot::PALE[1],
        Outcome::Periodic => plot::PALE[3],
        Outcome::Aperiodic => plot::OI_PURPLE,
    }
}

/// Where `steps` sits on the log colour scale up to `max`, in `[0, 1]`.
fn steps_level(steps: f64, max: u32) -> f64 {
    ((1.0 + steps).ln() / (1.0 + max as f64).ln()).clamp(0.0, 1.0)
}

/// The colour of a number of steps to converge (log scale, 12 levels).
fn steps_color(steps: u32, max: u32) -> RGBColor {
    plot::ramp((steps_level(steps as f64, max) * 12.0).round() / 12.0)
}

/// A vertical colour bar of the steps scale in `area`, with ticks at 0, 1, 10, 100, ... and max.
fn colour_bar<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, max: u32) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (_, h) = area.dim_in_pixel();
    let (top, bottom) = (60i32, h as i32 - 60);
    let span = (bottom - top).max(1);
    let n = 48;
    for i in 0..n {
        let t0 = i as f64 / n as f64;
        let y0 = bottom - (t0 * span as f64) as i32;
        let y1 = bottom - ((i + 1) as f64 / n as f64 * span as f64) as i32;
        area.draw(&Rectangle::new(
            [(8, y1), (26, y0)],
            plot::ramp((t0 * 12.0).round() / 12.0).filled(),
        ))
        .map_err(perr)?;
    }
    area.draw(&Rectangle::new(
        [(8, top), (26, bottom)],
        STABLE.stroke_width(plot::THIN),
    ))
    .map_err(perr)?;
    let mut ticks = vec![0u32];
    let mut t = 1u32;
    while t < max {
        ticks.push(t);
        t = t.saturating_mul(10);
    }
    ticks.push(max);
    for t in ticks {
        let y = bottom - (steps_level(t as f64, max) * span as f64) as i32;
        area.draw(&Text::new(
            plot::num(t as f64, 0),
            (30, y - 7),
            plot::small_font(),
        ))
        .map_err(perr)?;
    }
    area.draw(&Text::new("steps", (4, top - 24), plot::small_font()))
        .map_err(perr)?;
    Ok(())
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
        let mut legend = plot::Legend::new();
        for o in [
            Outcome::Slow,
            Outcome::Fast,
            Outcome::Periodic,
            Outcome::Aperiodic,
        ] {
            if r.cells.iter().any(|c| c.outcome == o) {
                legend.push(
                    plot::Mark::Patch(outcome_color(o)),
                    format!("{o:?} gait").to_lowercase(),
                );
            }
        }
        if !r.thresholds.is_empty() {
            legend.push(
                plot::Mark::Dashed(UNSTABLE),
                "threshold: unstable fixed point",
            );
            legend.push(plot::Mark::Line(STABLE), "stable gaits");
        }
        if let Some(t) = &r.threshold {
            legend.push(
                plot::Mark::Dot(ACCENT),
                format!(
                    "γ = {}: threshold v₀ = {}",
                    plot::num(t.gamma, 3),
                    plot::num(t.unstable, 4)
                ),
            );
        }
        // One legend strip over both panels, so that they line up.
        let root = plot::legend_strip(root, &legend)?;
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
                format!(
                    "Basins, α₀ = {}, κ = {}",
                    plot::num(r.map.alpha0, 3),
                    plot::num(r.map.kappa, 3)
                )
            } else {
                "Steps to converge (log scale)".to_string()
            };
            let panel = if k == 0 {
                panel.clone()
            } else {
                let (w, _) = panel.dim_in_pixel();
                let (left, bar) = panel.split_horizontally(w.saturating_sub(80));
                colour_bar(&bar, maxsteps)?;
                left
            };
            let panel = &panel;
            let (g0, g1) = (r.gammas[0], *r.gammas.last().unwrap());
            let (v0, v1) = (r.v0s[0], *r.v0s.last().unwrap());
            let mut chart = ChartBuilder::on(panel)
                .margin(plot::MARGIN)
                .caption(title, plot::axis_font())
                .x_label_area_size(plot::X_AREA)
                .y_label_area_size(plot::Y_AREA)
                .build_cartesian_2d(plot::axis(g0..g1)?, plot::axis(v0..v1)?)
                .map_err(perr)?;
            let x_ticks = plot::ticks_for(chart.plotting_area().dim_in_pixel().0);
            chart
                .configure_mesh()
                .disable_mesh()
                .x_labels(x_ticks)
                .x_label_formatter(&plot::tick)
                .y_label_formatter(&plot::tick)
                .x_desc("γ = T / (ω² L² m)")
                .y_desc("initial speed v₀ / (ω L)")
                .axis_desc_style(plot::axis_font())
                .label_style(plot::text_font())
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
            let th = &r.thresholds;
            if !th.is_empty() {
                let unstable: Vec<(f64, f64)> = th.iter().map(|t| (t.gamma, t.unstable)).collect();
                plot::dashed(&mut chart, &unstable, UNSTABLE, plot::LINE)?;
                chart
                    .draw_series(LineSeries::new(
                        th.iter().map(|t| (t.gamma, t.fast)),
                        STABLE.stroke_width(plot::LINE),
                    ))
                    .map_err(perr)?;
                chart
                    .draw_series(LineSeries::new(
                        th.iter().map(|t| (t.gamma, t.slow)),
                        STABLE.stroke_width(plot::LINE),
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
                    .map_err(perr)?;
            }
        }
        Ok(())
    }
}
