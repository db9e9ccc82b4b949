//! Fig. 3: the bifurcation diagram, stable branches solid, unstable dashed, special points marked.

use crate::style::{self as plot, perr, ACCENT};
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
                format!("α₀ = {}", plot::num(d.map.alpha0, 4)),
            ),
            Parameter::Alpha0 => (
                "α₀ (rad)".to_string(),
                format!("γ = {}", plot::num(d.map.gamma, 4)),
            ),
            Parameter::Kappa => ("κ = ρ Cd A L / (2m)".to_string(), String::new()),
        };
        let title = if d.map.kappa > 0.0 {
            format!("{title}, κ = {}", plot::num(d.map.kappa, 4))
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

impl DiagramFigure {
    /// The top of the speed axis: a tenth above the highest point shown, at most the asked range.
    fn top(&self) -> f64 {
        let (x0, x1) = self.x_range;
        let hi = self
            .curves
            .iter()
            .flat_map(|c| c.1.iter())
            .chain(self.overlay.iter().flat_map(|o| o.1.iter()))
            .filter(|p| p.0 >= x0 && p.0 <= x1 && p.1.is_finite())
            .map(|p| p.1)
            .fold(0.0f64, f64::max);
        if hi > 0.0 {
            (hi * 1.1).min(self.y_range.1 * 1.02)
        } else {
            self.y_range.1 * 1.02
        }
    }

    /// The legend entry of the special points: only the kinds drawn within the axes, in the order
    /// SN, SN₀, BP, PD, each with its name; none if no special point is drawn.
    pub fn special_legend(&self) -> Option<String> {
        let (x0, x1) = self.x_range;
        let (y0, y1) = (self.y_range.0, self.top());
        let mut shown: Vec<&str> = Vec::new();
        // A period-k point is k marks, its label on the first only.
        let mut kind = "";
        for (label, x, y) in &self.marks {
            if !label.is_empty() {
                kind = label;
            }
            // On the axes counts (the zero-cost fold sits at γ = 0, a round-off either side).
            let (ex, ey) = (1e-3 * (x1 - x0).abs(), 1e-3 * (y1 - y0).abs());
            let inside = *x >= x0 - ex && *x <= x1 + ex && *y >= y0 - ey && *y <= y1 + ey;
            if inside && !kind.is_empty() && !shown.contains(&kind) {
                shown.push(kind);
            }
        }
        const NAMES: [(&str, &str); 4] = [
            ("SN", "SN fold"),
            ("SN₀", "SN₀ zero-cost fold"),
            ("BP", "BP branch point"),
            ("PD", "PD period doubling"),
        ];
        let mut parts: Vec<String> = NAMES
            .iter()
            .filter(|(l, _)| shown.contains(l))
            .map(|(_, n)| n.to_string())
            .collect();
        parts.extend(
            shown
                .iter()
                .filter(|l| !NAMES.iter().any(|(n, _)| n == *l))
                .map(|l| l.to_string()),
        );
        if parts.is_empty() {
            None
        } else {
            Some(parts.join(", "))
        }
    }

    /// Where a special point's label goes (pixels from the point): beside it, on the side its
    /// branches leave empty.
    fn label_offset(label: &str) -> (i32, i32) {
        match label {
            // Branches leave a fold to the left: label to the right.
            "SN" => (10, -4),
            // Branches leave the zero-cost fold to the right, up and down: label in the wedge.
            "SN₀" => (14, -9),
            // The period-2 branch opens to the right: label above left.
            _ => (-34, -30),
        }
    }
}

impl Figure for DiagramFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut legend = plot::Legend::new();
        plot::branch_legend(&mut legend);
        if let Some((label, _)) = &self.overlay {
            legend.push(plot::Mark::Ring(plot::OVERLAY), label.clone());
        }
        if let Some(kinds) = self.special_legend() {
            legend.push(plot::Mark::Dot(ACCENT), kinds);
        }
        let area = plot::title_strip(root, &self.title)?;
        let area = plot::legend_strip(&area, &legend)?;
        let mut chart = ChartBuilder::on(&area)
            .margin_left(plot::MARGIN)
            .margin_right(plot::MARGIN)
            .margin_bottom(plot::MARGIN / 2)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(
                plot::axis(self.x_range.0..self.x_range.1)?,
                plot::axis(self.y_range.0..self.top())?,
            )
            .map_err(perr)?;
        plot::axes(&mut chart, &self.x_label, "fixed-point speed v* / (ω L)")?;
        for (stable, pts) in &self.curves {
            plot::branch(&mut chart, pts, *stable)?;
        }
        if let Some((_, pts)) = &self.overlay {
            // Points far outside the axes (a learned step at an absurd torque) are not drawn:
            // their pixel coordinates would overflow.
            let (x0, x1) = self.x_range;
            let (y0, y1) = (self.y_range.0, self.top());
            let near = |v: f64, lo: f64, hi: f64| {
                let span = (hi - lo).abs();
                v >= lo - 1e3 * span && v <= hi + 1e3 * span
            };
            chart
                .draw_series(
                    pts.iter()
                        .filter(|&&(x, y)| near(x, x0, x1) && near(y, y0, y1))
                        .map(|&(x, y)| {
                            Circle::new(
                                (x, y),
                                plot::MARKER,
                                plot::OVERLAY.stroke_width(plot::LINE),
                            )
                        }),
                )
                .map_err(perr)?;
        }
        chart
            .draw_series(
                self.marks
                    .iter()
                    .map(|(_, x, y)| Circle::new((*x, *y), plot::MARKER, ACCENT.filled())),
            )
            .map_err(perr)?;
        for (label, x, y) in &self.marks {
            if !label.is_empty() {
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at((*x, *y))
                            + Text::new(
                                label.clone(),
                                Self::label_offset(label),
                                plot::axis_font().color(&ACCENT),
                            ),
                    ))
                    .map_err(perr)?;
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn figure(marks: &[(&str, f64, f64)]) -> DiagramFigure {
        DiagramFigure {
            curves: vec![(true, vec![(0.0, 0.0), (1.5, 1.7)])],
            marks: marks
                .iter()
                .map(|&(l, x, y)| (l.to_string(), x, y))
                .collect(),
            overlay: None,
            x_range: (0.0, 1.5),
            y_range: (0.0, 3.0),
            x_label: "γ".into(),
            title: "Cd = 1".into(),
        }
    }

    #[test]
    fn the_legend_names_only_the_special_points_drawn() {
        // The Cd = 1 panel: two folds and nothing else.
        let fig = figure(&[("SN", 0.25, 0.8), ("SN", 0.26, 0.5)]);
        assert_eq!(fig.special_legend().as_deref(), Some("SN fold"));
        let svg = crate::to_svg(&fig).unwrap();
        assert!(svg.contains("SN fold"));
        assert!(!svg.contains("period doubling") && !svg.contains("zero-cost"));
        // The learned policy's diagram: a zero-cost fold and a period-2 doubling (two marks, the
        // label on the first), plus a fold beyond the axes that is not drawn.
        let fig = figure(&[
            ("PD", 0.55, 1.6),
            ("", 0.55, 1.7),
            ("SN₀", -1e-12, 1.5),
            ("SN", 2.5, 1.0),
        ]);
        assert_eq!(
            fig.special_legend().as_deref(),
            Some("SN₀ zero-cost fold, PD period doubling")
        );
        // No special point, no entry.
        let fig = figure(&[]);
        assert_eq!(fig.special_legend(), None);
        assert!(!crate::to_svg(&fig).unwrap().contains(" fold"));
    }
}
