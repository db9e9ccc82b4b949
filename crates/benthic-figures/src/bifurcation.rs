//! Fig. 3: the bifurcation diagram, stable branches solid, unstable dashed, special points marked.

use crate::style::{self as plot, perr, ACCENT, STABLE, UNSTABLE};
use crate::{Figure, Result};
use benthic_analysis::continuation::SpecialKind;
use benthic_analysis::diagram::Diagram;
use benthic_analysis::orbit::Parameter;
use benthic_analysis::Stability;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The Fig. 3 look: stable black, unstable blue, special points marked and labelled.
pub struct DiagramFigure {
    /// Polylines `(stable, points)` in (parameter, speed).
    pub curves: Vec<(bool, Vec<(f64, f64)>)>,
    /// Special points `(label, parameter, speed)`.
    pub marks: Vec<(String, f64, f64)>,
    /// Extra points drawn as open circles (e.g. a learned policy's steps), with a legend label.
    pub overlay: Option<(String, Vec<(f64, f64)>)>,
    /// Axis ranges.
    pub x_range: (f64, f64),
    /// Speed axis range.
    pub y_range: (f64, f64),
    /// Horizontal-axis label.
    pub x_label: String,
    /// Title line (small, top left).
    pub title: String,
}

impl DiagramFigure {
    /// The figure of a diagram.
    pub fn new(d: &Diagram, v_max: f64) -> Self {
        let mut curves = Vec::new();
        for b in &d.branches {
            let k = b.period;
            for j in 0..k {
                let pts: Vec<(f64, f64, bool)> = b
                    .points
                    .iter()
                    .map(|p| (p.param, p.orbit[j], p.stability == Stability::Stable))
                    .collect();
                for (st, run) in plot::runs(&pts) {
                    curves.push((st, run));
                }
            }
        }
        let mut marks = Vec::new();
        for s in d.special_points() {
            let p = &s.point;
            let label = p.kind.label().to_string();
            if p.kind == SpecialKind::Kink {
                continue;
            }
            for (j, &v) in p.orbit.iter().enumerate() {
                marks.push((
                    if j == 0 { label.clone() } else { String::new() },
                    p.param,
                    v,
                ));
            }
        }
        let xs = d
            .branches
            .iter()
            .flat_map(|b| b.points.iter().map(|p| p.param));
        let (xmin, xmax) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(x), b.max(x))
        });
        let (xmin, xmax) = if xmin.is_finite() {
            (xmin, xmax)
        } else {
            (0.0, 1.0)
        };
        let (x_label, title) = match d.parameter {
            Parameter::Gamma => (
                "γ = T / (ω² L² m)".to_string(),
                format!("α0 = {}", d.map.alpha0),
            ),
            Parameter::Alpha0 => ("α0 (rad)".to_string(), format!("γ = {}", d.map.gamma)),
            Parameter::Kappa => ("κ = ρ Cd A L / (2m)".to_string(), String::new()),
        };
        let title = if d.map.kappa > 0.0 {
            format!("{title}, κ = {}", d.map.kappa)
        } else {
            title
        };
        DiagramFigure {
            curves,
            marks,
            overlay: None,
            x_range: (xmin, xmax),
            y_range: (0.0, v_max),
            x_label,
            title,
        }
    }
}

impl Figure for DiagramFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = ChartBuilder::on(root)
            .margin(20)
            .caption(&self.title, plot::label_font(20))
            .x_label_area_size(55)
            .y_label_area_size(70)
            .build_cartesian_2d(
                self.x_range.0..self.x_range.1,
                self.y_range.0..self.y_range.1 * 1.02,
            )
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.x_label)
            .y_desc("fixed-point speed v* / (ω L)")
            .axis_desc_style(plot::label_font(20))
            .label_style(plot::label_font(16))
            .draw()
            .map_err(perr)?;
        let mut legend_stable = false;
        let mut legend_unstable = false;
        for (stable, pts) in &self.curves {
            let color = if *stable { STABLE } else { UNSTABLE };
            let s = chart
                .draw_series(LineSeries::new(pts.iter().copied(), plot::line(color, 2)))
                .map_err(perr)?;
            if *stable && !legend_stable {
                legend_stable = true;
                s.label("stable").legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], STABLE.stroke_width(2))
                });
            } else if !*stable && !legend_unstable {
                legend_unstable = true;
                s.label("unstable").legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], UNSTABLE.stroke_width(2))
                });
            }
        }
        if let Some((label, pts)) = &self.overlay {
            chart
                .draw_series(
                    pts.iter()
                        .map(|&(x, y)| Circle::new((x, y), 5, BLACK.stroke_width(2))),
                )
                .map_err(perr)?
                .label(label.as_str())
                .legend(|(x, y)| Circle::new((x + 10, y), 5, BLACK.stroke_width(2)));
        }
        chart
            .draw_series(
                self.marks
                    .iter()
                    .map(|(_, x, y)| Circle::new((*x, *y), 5, ACCENT.filled())),
            )
            .map_err(perr)?
            .label("SN fold, SN₀ zero-cost fold, PD period doubling")
            .legend(|(x, y)| Circle::new((x + 10, y), 5, ACCENT.filled()));
        for (label, x, y) in &self.marks {
            if !label.is_empty() {
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((*x, *y))
                            + Text::new(
                                label.clone(),
                                (8, -20),
                                plot::label_font(16).color(&ACCENT),
                            ),
                    ))
                    .map_err(perr)?;
            }
        }
        plot::draw_legend(&mut chart, SeriesLabelPosition::UpperRight, 15)?;
        Ok(())
    }
}
