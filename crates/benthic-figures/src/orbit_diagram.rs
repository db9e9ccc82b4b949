//! The orbit diagram with the Lyapunov exponent and the cascade marked.

use crate::style::{self as plot, perr, ACCENT, MUTED, STABLE, UNSTABLE};
use crate::{Figure, Result};
use benthic_tasks::orbit_diagram::{cascade_rows, OrbitResult};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The orbit diagram over the Lyapunov exponent.
pub struct OrbitFigure<'a> {
    /// The result drawn.
    pub r: &'a OrbitResult,
}

impl Figure for OrbitFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let cols = &self.r.columns;
        let (g0, g1) = (cols[0].gamma, cols.last().unwrap().gamma);
        let vmax = cols
            .iter()
            .flat_map(|c| c.attractor.points.iter().copied())
            .filter(|v| v.is_finite())
            .fold(0.0f64, f64::max)
            * 1.05;
        let (top, bottom) = root.split_vertically((root.dim_in_pixel().1 as f64 * 0.62) as u32);
        let mut chart = ChartBuilder::on(&top)
            .margin(plot::MARGIN)
            .caption(
                format!(
                    "Orbit diagram, α₀ = {}, κ = {} (from v₀, after the transient)",
                    plot::num(self.r.map.alpha0, 3),
                    plot::num(self.r.map.kappa, 3)
                ),
                plot::axis_font(),
            )
            .x_label_area_size(plot::X_AREA_SMALL)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(
                plot::axis(g0..g1)?,
                plot::axis(0.0..(1.32 * vmax).max(0.1))?,
            )
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .x_desc("γ = T / (ω² L² m)")
            .y_desc("attractor speed v / (ω L)")
            .axis_desc_style(plot::axis_font())
            .label_style(plot::text_font())
            .draw()
            .map_err(perr)?;
        // At most ~800 columns and 80 distinct pixel rows per column keep the SVG small.
        let stride = cols.len().div_ceil(800);
        let mut pts = Vec::new();
        for c in cols.iter().step_by(stride) {
            let mut seen = std::collections::HashSet::new();
            for &v in c.attractor.points.iter().take(400) {
                let key = (v / vmax * 500.0) as i64;
                if seen.len() < 80 && seen.insert(key) {
                    pts.push((c.gamma, v));
                }
            }
        }
        chart
            .draw_series(pts.iter().map(|&p| Pixel::new(p, STABLE)))
            .map_err(perr)?;
        let rows = cascade_rows(&self.r.cascade);
        let marks: Vec<(f64, String)> = rows
            .iter()
            .filter(|c| c.gamma >= g0 && c.gamma <= g1)
            .map(|c| (c.gamma, format!("PD {}→{}", c.from_period, c.to_period)))
            .collect();
        for (i, (g, label)) in marks.iter().enumerate() {
            chart
                .draw_series(LineSeries::new(
                    vec![(*g, 0.0), (*g, 1.3 * vmax)],
                    ACCENT.mix(0.5).stroke_width(plot::THIN),
                ))
                .map_err(perr)?;
            if i < 3 {
                chart
                    .draw_series(std::iter::once(Text::new(
                        label.clone(),
                        // In the band above the attractors, never over them.
                        (*g, vmax * (1.28 - 0.07 * i as f64)),
                        plot::small_font().color(&ACCENT),
                    )))
                    .map_err(perr)?;
            }
        }
        if let Some(on) = self.r.summary.chaos_onset {
            chart
                .draw_series(LineSeries::new(
                    vec![(on, 0.0), (on, 1.12 * vmax)],
                    UNSTABLE.mix(0.6).stroke_width(plot::THIN),
                ))
                .map_err(perr)?;
            chart
                .draw_series(std::iter::once(Text::new(
                    format!("chaos γ ≈ {}", plot::num(on, 3)),
                    (on, vmax * 1.08),
                    plot::small_font().color(&UNSTABLE),
                )))
                .map_err(perr)?;
        }
        for w in &self.r.summary.windows {
            if let Some(p) = w.period {
                chart
                    .draw_series(std::iter::once(Text::new(
                        format!("P{p}"),
                        (w.gamma_start, vmax * 1.02),
                        plot::small_font().color(&UNSTABLE),
                    )))
                    .map_err(perr)?;
            }
        }
        let lmin = cols
            .iter()
            .map(|c| c.attractor.lyapunov)
            .filter(|x| x.is_finite())
            .fold(0.0f64, f64::min)
            .max(-4.0);
        let lmax = cols
            .iter()
            .map(|c| c.attractor.lyapunov)
            .filter(|x| x.is_finite())
            .fold(0.0f64, f64::max);
        let mut lc = ChartBuilder::on(&bottom)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(g0..g1)?, plot::axis(lmin..(lmax + 0.1))?)
            .map_err(perr)?;
        lc.configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .x_desc("γ = T / (ω² L² m)")
            .y_desc("Lyapunov exponent λ")
            .axis_desc_style(plot::axis_font())
            .label_style(plot::text_font())
            .draw()
            .map_err(perr)?;
        lc.draw_series(LineSeries::new(
            vec![(g0, 0.0), (g1, 0.0)],
            MUTED.stroke_width(plot::THIN),
        ))
        .map_err(perr)?;
        lc.draw_series(LineSeries::new(
            cols.iter()
                .map(|c| (c.gamma, c.attractor.lyapunov.max(lmin))),
            STABLE.stroke_width(plot::THIN),
        ))
        .map_err(perr)?;
        for (g, _) in &marks {
            lc.draw_series(LineSeries::new(
                vec![(*g, lmin), (*g, lmax + 0.1)],
                ACCENT.stroke_width(plot::THIN),
            ))
            .map_err(perr)?;
        }
        Ok(())
    }
}
