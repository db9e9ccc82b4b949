//! The two-parameter picture: fold and period-doubling curves with cusps over a regime map.

use crate::style::{self as plot, perr, ACCENT, STABLE};
use crate::{Figure, Result};
use benthic_analysis::orbit::Parameter;
use benthic_analysis::regime::Regime;
use benthic_analysis::two_param::{CurveKind, EventKind};
use benthic_tasks::two_param::TwoParam;
use plotters::coord::types::RangedCoordf64;
use plotters::coord::Shift;
use plotters::prelude::*;

/// A categorical heat map drawn as run-length merged rectangles (compact in SVG).
pub struct HeatMap {
    /// Columns.
    pub nx: usize,
    /// Rows (row 0 at the bottom).
    pub ny: usize,
    /// Horizontal extent of the cell centres.
    pub x_range: (f64, f64),
    /// Vertical extent of the cell centres.
    pub y_range: (f64, f64),
    /// Row-major colours.
    pub colors: Vec<RGBColor>,
}

impl HeatMap {
    /// Draws the map, downsampled to at most 400 x 300 blocks.
    pub fn draw<DB: DrawingBackend>(
        &self,
        chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (dx, dy) = (self.nx.min(400), self.ny.min(300));
        let hx = (self.x_range.1 - self.x_range.0) / (self.nx - 1).max(1) as f64;
        let hy = (self.y_range.1 - self.y_range.0) / (self.ny - 1).max(1) as f64;
        let (x0, x1) = (self.x_range.0 - hx / 2.0, self.x_range.1 + hx / 2.0);
        let (y0, y1) = (self.y_range.0 - hy / 2.0, self.y_range.1 + hy / 2.0);
        let xe = |i: usize| x0 + (x1 - x0) * i as f64 / dx as f64;
        let ye = |j: usize| y0 + (y1 - y0) * j as f64 / dy as f64;
        let mut rects = Vec::new();
        for j in 0..dy {
            let sj = ((j as f64 + 0.5) * self.ny as f64 / dy as f64) as usize;
            let color_at = |i: usize| {
                let si = ((i as f64 + 0.5) * self.nx as f64 / dx as f64) as usize;
                self.colors[sj.min(self.ny - 1) * self.nx + si.min(self.nx - 1)]
            };
            let mut start = 0;
            for i in 1..=dx {
                if i == dx || color_at(i) != color_at(start) {
                    rects.push(Rectangle::new(
                        [(xe(start), ye(j)), (xe(i), ye(j + 1))],
                        color_at(start).filled(),
                    ));
                    start = i;
                }
            }
        }
        chart.draw_series(rects).map_err(perr)?;
        Ok(())
    }
}

/// The colour of a regime.
pub fn regime_color(r: Regime) -> RGBColor {
    match r {
        Regime::Bistable => plot::PALE[1],
        Regime::FixedPoint => plot::PALE[5],
        Regime::Periodic(2) => plot::ramp(0.3),
        Regime::Periodic(4) => plot::ramp(0.55),
        Regime::Periodic(8) => plot::ramp(0.8),
        Regime::Periodic(_) => plot::PALE[3],
        Regime::Aperiodic => plot::OI_PURPLE,
    }
}

/// Regime heat map with the fold (black) and period-doubling (red) curves and cusps on top.
pub struct RegimeFigure {
    heat: HeatMap,
    legend: Vec<(String, RGBColor)>,
    curves: Vec<(CurveKind, Vec<(f64, f64)>)>,
    cusps: Vec<(f64, f64)>,
    y_label: String,
    title: String,
    marker: Option<(f64, f64)>,
}

impl RegimeFigure {
    /// The figure of a computation.
    pub fn new(t: &TwoParam) -> Self {
        let colors = t.cells.iter().map(|c| regime_color(c.regime())).collect();
        let mut present: Vec<Regime> = Vec::new();
        for c in &t.cells {
            let r = c.regime();
            if !present.contains(&r) {
                present.push(r);
            }
        }
        let order = |r: &Regime| match r {
            Regime::Bistable => 0,
            Regime::FixedPoint => 1,
            Regime::Periodic(k) => 1 + *k as i32,
            Regime::Aperiodic => 1000,
        };
        present.sort_by_key(order);
        let mut legend: Vec<(String, RGBColor)> = Vec::new();
        for &r in &present {
            let name = match r {
                Regime::Bistable => "2 stable fixed points (bistable)".to_string(),
                Regime::FixedPoint => "1 stable fixed point".to_string(),
                Regime::Periodic(k @ (2 | 4 | 8)) => format!("period-{k} attractor"),
                Regime::Periodic(_) => "other periods (3, 5, 6, ... windows)".to_string(),
                Regime::Aperiodic => "aperiodic (chaos) or period > 32".to_string(),
            };
            if !legend.iter().any(|(n, _)| *n == name) {
                legend.push((name, regime_color(r)));
            }
        }
        let curves = t
            .curves
            .iter()
            .map(|c| (c.kind, c.points.iter().map(|p| (p.a, p.b)).collect()))
            .collect();
        let cusps = t
            .curves
            .iter()
            .flat_map(|c| {
                c.events
                    .iter()
                    .filter(|e| e.kind == EventKind::Cusp)
                    .map(|e| (e.a, e.b))
            })
            .collect();
        let (y_label, fixed) = match t.second {
            Parameter::Alpha0 => ("α₀ (rad)".to_string(), format!("κ = {}", t.map.kappa)),
            _ => (
                "κ = ρ Cd A L / (2m)".to_string(),
                format!("α₀ = {}", t.map.alpha0),
            ),
        };
        RegimeFigure {
            heat: HeatMap {
                nx: t.xs.len(),
                ny: t.ys.len(),
                x_range: (t.xs[0], *t.xs.last().unwrap()),
                y_range: (t.ys[0], *t.ys.last().unwrap()),
                colors,
            },
            legend,
            curves,
            cusps,
            y_label,
            marker: None,
            title: format!(
                "Regimes and bifurcation curves, {fixed} (attractor from rest unless v₀ is set)"
            ),
        }
    }

    /// The same figure with a point marked (the explorer's current parameters).
    pub fn with_marker(mut self, at: (f64, f64)) -> Self {
        self.marker = Some(at);
        self
    }
}

impl Figure for RegimeFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let h = &self.heat;
        let (w, _) = root.dim_in_pixel();
        // The legend column as wide as its longest label in this backend's font.
        let widest = self
            .legend
            .iter()
            .map(|(n, _)| n.as_str())
            .chain(["period-doubling (PD) curves", "cusp (two folds meet)"])
            .filter_map(|n| root.estimate_text_size(n, &plot::text_font()).ok())
            .map(|(tw, _)| tw)
            .max()
            .unwrap_or(240);
        // The title in a strip of its own across the figure, clear of the top tick label.
        let rest = plot::title_strip(root, &self.title)?;
        let (left, right) = rest.split_horizontally(w.saturating_sub(widest + 44).max(w / 2));
        let mut chart = ChartBuilder::on(&left)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(
                plot::axis(h.x_range.0..h.x_range.1)?,
                plot::axis(h.y_range.0..h.y_range.1)?,
            )
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .x_desc("γ = T / (ω² L² m)")
            .y_desc(&self.y_label)
            .axis_desc_style(plot::axis_font())
            .label_style(plot::text_font())
            .draw()
            .map_err(perr)?;
        h.draw(&mut chart)?;
        let mut y = plot::MARGIN as i32 + 10;
        for (name, c) in &self.legend {
            right
                .draw(&Rectangle::new([(5, y - 7), (23, y + 7)], c.filled()))
                .map_err(perr)?;
            right
                .draw(&Text::new(name.clone(), (30, y - 8), plot::text_font()))
                .map_err(perr)?;
            y += 24;
        }
        for (name, c) in [
            ("fold (SN) curves", STABLE),
            ("period-doubling (PD) curves", ACCENT),
        ] {
            right
                .draw(&PathElement::new(
                    vec![(5, y), (23, y)],
                    c.stroke_width(plot::HEAVY),
                ))
                .map_err(perr)?;
            right
                .draw(&Text::new(name, (30, y - 8), plot::text_font()))
                .map_err(perr)?;
            y += 24;
        }
        if !self.cusps.is_empty() {
            right
                .draw(&Circle::new((14, y), plot::MARKER, STABLE.filled()))
                .map_err(perr)?;
            right
                .draw(&Text::new(
                    "cusp (two folds meet)",
                    (30, y - 8),
                    plot::text_font(),
                ))
                .map_err(perr)?;
        }
        for (kind, pts) in &self.curves {
            let color = match kind {
                CurveKind::Fold => STABLE,
                CurveKind::PeriodDoubling => ACCENT,
            };
            chart
                .draw_series(LineSeries::new(
                    pts.iter().copied(),
                    plot::line(color, plot::LINE),
                ))
                .map_err(perr)?;
        }
        if !self.cusps.is_empty() {
            chart
                .draw_series(
                    self.cusps
                        .iter()
                        .map(|&p| Circle::new(p, plot::MARKER, STABLE.filled())),
                )
                .map_err(perr)?;
            for &(x, y) in &self.cusps {
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((x, y))
                            + Text::new(
                                format!("cusp ({}, {})", plot::num(x, 4), plot::num(y, 4)),
                                (8, -20),
                                plot::text_font(),
                            ),
                    ))
                    .map_err(perr)?;
            }
        }
        if let Some(p) = self.marker {
            chart
                .draw_series(std::iter::once(Cross::new(
                    p,
                    plot::MARKER_LARGE,
                    ACCENT.stroke_width(plot::HEAVY),
                )))
                .map_err(perr)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The `y` and `font-size` of the SVG text element whose content is `content`.
    fn text_at(svg: &str, content: &str) -> (f64, f64) {
        let lines: Vec<&str> = svg.lines().collect();
        let i = lines
            .iter()
            .position(|l| l.trim() == content)
            .unwrap_or_else(|| panic!("no text {content:?}"));
        let attr = |name: &str| -> f64 {
            let tag = lines[i - 1];
            let at = tag.find(&format!(" {name}=\"")).unwrap() + name.len() + 3;
            tag[at..].split('"').next().unwrap().parse().unwrap()
        };
        (attr("y"), attr("font-size"))
    }

    #[test]
    fn the_title_clears_the_top_tick_label() {
        let fig = RegimeFigure {
            heat: HeatMap {
                nx: 2,
                ny: 2,
                x_range: (0.0, 1.5),
                y_range: (1.8, 2.7),
                colors: vec![plot::PALE[0]; 4],
            },
            legend: vec![("1 stable fixed point".into(), plot::PALE[0])],
            curves: Vec::new(),
            cusps: Vec::new(),
            y_label: "α₀ (rad)".into(),
            title: "Regimes and bifurcation curves, κ = 0".into(),
            marker: None,
        };
        let svg = crate::to_svg(&fig).unwrap();
        // The title hangs from its y; the tick label is centred on its y.
        let (ty, ts) = text_at(&svg, "Regimes and bifurcation curves, κ = 0");
        let (ky, ks) = text_at(&svg, "2.7");
        assert!(
            ty + 1.2 * ts + 4.0 <= ky - 0.5 * ks,
            "title {ty} + {ts} px against the tick label at {ky}"
        );
    }
}
