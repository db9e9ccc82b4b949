//! Fig. 6: the simulated robot's speeds over the model's diagram (6C) and two trials from rest
//! seen from below (6B).

use crate::bifurcation::DiagramFigure;
use crate::style::{self as plot, perr, ACCENT, MUTED, STABLE, UNSTABLE};
use crate::{Figure, Result};
use benthic_robot::rig::Trial;
use benthic_tasks::robot::RobotResult;
use plotters::coord::Shift;
use plotters::prelude::*;

/// The little skate's steady speeds (paper Discussion: v* in [1.1, 1.26]).
fn skate_band() -> (f64, f64) {
    (
        benthic_paper::paper("skate_speed_low"),
        benthic_paper::paper("skate_speed_high"),
    )
}

/// A trajectory for an inset: centre of mass and footsteps in leg lengths.
struct Inset {
    label: String,
    path: Vec<(f64, f64)>,
    feet: Vec<(f64, f64)>,
}

fn inset_of(t: &Trial, len: f64, label: String) -> Inset {
    let p0 = t.frames.first().map(|f| (f.x, f.y)).unwrap_or((0.0, 0.0));
    let path = t
        .frames
        .iter()
        .filter(|f| f.in_view)
        .map(|f| ((f.y_tracked - p0.1) / len, (f.x_tracked - p0.0) / len))
        .collect();
    let feet = t
        .walker
        .stances
        .iter()
        .map(|s| ((s.foot.y - p0.1) / len, (s.foot.x - p0.0) / len))
        .collect();
    Inset { label, path, feet }
}

/// Fig. 6C: measured speeds with error bars over the model's diagram at the rig's alpha0.
pub struct Fig6c {
    base: DiagramFigure,
    rest: Vec<(f64, f64, f64)>,
    flying: Vec<(f64, f64, f64)>,
    insets: Vec<Inset>,
    title: String,
}

impl Fig6c {
    /// The figure of a robot result.
    pub fn new(r: &RobotResult) -> Result<Self> {
        let e = &r.experiment;
        let c = &e.rig.config;
        let gmax = r.gamma_max;
        let mut base = DiagramFigure::new(&r.model, 3.0);
        base.x_range = (0.0, gmax);
        let pick = |kind: &str| -> Vec<(f64, f64, f64)> {
            e.summaries
                .iter()
                .filter(|s| s.start == kind && s.n > 0)
                .map(|s| (s.gamma, s.mean, s.sd))
                .collect()
        };
        // Insets: a slow start from rest, a fast one from rest, a flying start.
        let len = c.body.leg_length;
        let g = &c.protocol.gammas;
        let lo = g.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = g.iter().copied().fold(0.0, f64::max);
        let mid = g
            .iter()
            .copied()
            .min_by(|a, b| (a - 0.1).abs().total_cmp(&(b - 0.1).abs()))
            .unwrap_or(lo);
        let mut insets = Vec::new();
        let near = |x: f64| {
            g.iter()
                .copied()
                .min_by(|a, b| (a - x).abs().total_cmp(&(b - x).abs()))
                .unwrap_or(lo)
        };
        for (gamma, kind) in [(near(0.123), "rest"), (hi, "rest"), (mid, "flying")] {
            if let Some((_, t)) = e
                .trials
                .iter()
                .find(|(gg, t)| *gg == gamma && t.start.kind() == kind)
            {
                insets.push(inset_of(
                    t,
                    len,
                    format!("γ = {gamma}, {kind}: x/L against y/L"),
                ));
            }
        }
        Ok(Fig6c {
            base,
            rest: pick("rest"),
            flying: pick("flying"),
            insets,
            title: format!(
                "simulated robot, α0 = {}, {} trials per bar, back-EMF {}",
                c.body.alpha_touchdown,
                c.protocol.trials,
                if c.motor.back_emf { "on" } else { "off" }
            ),
        })
    }
}

impl Figure for Fig6c {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (x0, x1) = self.base.x_range;
        let mut chart = ChartBuilder::on(root)
            .margin(20)
            .caption(&self.title, plot::label_font(20))
            .x_label_area_size(55)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, 0.0..3.0f64)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(&self.base.x_label)
            .y_desc("speed v / (ω L)")
            .axis_desc_style(plot::label_font(20))
            .label_style(plot::label_font(16))
            .draw()
            .map_err(perr)?;
        let band = RGBColor(120, 170, 230);
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x0, skate_band().0), (x1, skate_band().1)],
                band.mix(0.3).filled(),
            )))
            .map_err(perr)?
            .label("little skate v* ∈ [1.1, 1.26]")
            .legend(move |(x, y)| {
                Rectangle::new([(x, y - 5), (x + 20, y + 5)], band.mix(0.3).filled())
            });
        let mut ls = false;
        let mut lu = false;
        for (stable, pts) in &self.base.curves {
            let color = if *stable { STABLE } else { UNSTABLE };
            let s = chart
                .draw_series(LineSeries::new(pts.iter().copied(), plot::line(color, 2)))
                .map_err(perr)?;
            if *stable && !ls {
                ls = true;
                s.label("model: stable").legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], STABLE.stroke_width(2))
                });
            } else if !*stable && !lu {
                lu = true;
                s.label("model: unstable").legend(|(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], UNSTABLE.stroke_width(2))
                });
            }
        }
        let dx = 0.004 * (x1 - x0);
        chart
            .draw_series(self.rest.iter().map(|&(g, m, s)| {
                ErrorBar::new_vertical(g - dx, m - s, m, m + s, STABLE.filled(), 8)
            }))
            .map_err(perr)?;
        chart
            .draw_series(
                self.rest
                    .iter()
                    .map(|&(g, m, _)| Circle::new((g - dx, m), 5, STABLE.filled())),
            )
            .map_err(perr)?
            .label("rig, from rest (mean ± sd)")
            .legend(|(x, y)| Circle::new((x + 10, y), 5, STABLE.filled()));
        chart
            .draw_series(self.flying.iter().map(|&(g, m, s)| {
                ErrorBar::new_vertical(g + dx, m - s, m, m + s, ACCENT.stroke_width(2), 8)
            }))
            .map_err(perr)?;
        chart
            .draw_series(
                self.flying
                    .iter()
                    .map(|&(g, m, _)| TriangleMarker::new((g + dx, m), 7, ACCENT.filled())),
            )
            .map_err(perr)?
            .label("rig, flying start 2.4 ± 0.4")
            .legend(|(x, y)| TriangleMarker::new((x + 10, y), 7, ACCENT.filled()));
        plot::draw_legend(&mut chart, SeriesLabelPosition::LowerRight, 15)?;
        // Insets along the top of the plot, where the diagram is empty.
        let (w, h) = root.dim_in_pixel();
        let n = self.insets.len().max(1) as u32;
        let iw = ((w - 200) / n).min(300);
        let ih = (h as f64 * 0.26) as u32;
        for (k, inset) in self.insets.iter().enumerate() {
            let area = root
                .clone()
                .shrink((100 + k as u32 * (iw + 10), 50), (iw, ih));
            area.fill(&WHITE).map_err(perr)?;
            let xs = inset.path.iter().chain(&inset.feet).map(|p| p.0);
            let ys = inset.path.iter().chain(&inset.feet).map(|p| p.1);
            let (xa, xb) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                (a.min(x), b.max(x))
            });
            let (ya, yb) = ys.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
                (a.min(y), b.max(y))
            });
            if !xa.is_finite() {
                continue;
            }
            let yr = (yb - ya).max(2.0);
            let yc = 0.5 * (ya + yb);
            let mut ch = ChartBuilder::on(&area)
                .margin(4)
                .caption(&inset.label, plot::label_font(13))
                .x_label_area_size(22)
                .y_label_area_size(30)
                .build_cartesian_2d(
                    plot::padded(xa, xb.max(xa + 1.0), 0.05),
                    (yc - 0.6 * yr)..(yc + 0.6 * yr),
                )
                .map_err(perr)?;
            ch.configure_mesh()
                .disable_mesh()
                .x_labels(4)
                .y_labels(3)
                .label_style(plot::label_font(11))
                .draw()
                .map_err(perr)?;
            ch.draw_series(LineSeries::new(
                inset.path.iter().copied(),
                plot::line(STABLE, 1),
            ))
            .map_err(perr)?;
            ch.draw_series(
                inset
                    .feet
                    .iter()
                    .map(|&p| Circle::new(p, 3, MUTED.stroke_width(1))),
            )
            .map_err(perr)?;
        }
        Ok(())
    }
}

/// Fig. 6B: bottom view of two trials from rest, snapshots of body, legs and contacts.
pub struct Fig6b {
    panels: Vec<(String, Trial)>,
    leg_length: f64,
}

impl Fig6b {
    /// The figure of the result's Fig. 6B trials.
    pub fn new(r: &RobotResult) -> Self {
        Fig6b {
            panels: r
                .snapshots
                .iter()
                .map(|(g, t)| (format!("γ = {g}, from rest"), t.clone()))
                .collect(),
            leg_length: r.experiment.rig.config.body.leg_length,
        }
    }
}

impl Figure for Fig6b {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let areas = root.split_evenly((self.panels.len(), 1));
        let len_cm = self.leg_length * 100.0;
        for ((label, t), area) in self.panels.iter().zip(areas.iter()) {
            let p0 = t.frames.first().map(|f| (f.x, f.y)).unwrap_or((0.0, 0.0));
            let cm = |x: f64, y: f64| ((y - p0.1) * 100.0, (x - p0.0) * 100.0);
            // The true centre of mass: a thick polyline through noisy points draws miter spikes.
            let path: Vec<(f64, f64)> = t
                .frames
                .iter()
                .filter(|f| f.in_view)
                .map(|f| cm(f.x, f.y))
                .collect();
            let xmax = path.iter().map(|p| p.0).fold(10.0, f64::max) + len_cm + 6.0;
            let xmin = -len_cm - 6.0;
            let (w, h) = area.dim_in_pixel();
            // Equal scales: the lateral range follows the panel's aspect.
            let span_y = (xmax - xmin) * (h as f64 - 80.0) / (w as f64 - 100.0);
            let mut ch = ChartBuilder::on(area)
                .margin(12)
                .caption(format!("{label}: bottom view (cm)"), plot::label_font(18))
                .x_label_area_size(35)
                .y_label_area_size(50)
                .build_cartesian_2d(xmin..xmax, (-0.5 * span_y)..(0.5 * span_y))
                .map_err(perr)?;
            ch.configure_mesh()
                .disable_mesh()
                .x_desc("along the rod (cm)")
                .label_style(plot::label_font(13))
                .axis_desc_style(plot::label_font(14))
                .draw()
                .map_err(perr)?;
            ch.draw_series(LineSeries::new(path.iter().copied(), plot::line(STABLE, 2)))
                .map_err(perr)?;
            // Snapshots every few stances: body, stance leg to its contact, swing leg forward.
            // An odd stride so that both legs appear.
            let n = t.walker.stances.len();
            let every = (n / 5).max(1) | 1;
            for (k, st) in t.walker.stances.iter().enumerate().step_by(every) {
                let rec = &t.stances[k];
                let mid = t.walker.state_during(st, 0.5);
                let c = cm(mid.position.x, mid.position.y);
                let foot = cm(st.foot.x, st.foot.y);
                let color = plot::PALETTE[1 + (k / every) % 5];
                // Body: a 10 cm x 6 cm plate (heading locked along the rod).
                ch.draw_series(std::iter::once(Rectangle::new(
                    [(c.0 - 5.0, c.1 - 3.0), (c.0 + 5.0, c.1 + 3.0)],
                    color.mix(0.15).filled(),
                )))
                .map_err(perr)?;
                ch.draw_series(std::iter::once(PathElement::new(
                    vec![c, foot],
                    color.stroke_width(3),
                )))
                .map_err(perr)?;
                let other = -rec.leg.sign();
                let a = rec.alpha_touchdown;
                let swing = (c.0 - len_cm * a.cos(), c.1 + other * len_cm * a.sin());
                ch.draw_series(std::iter::once(PathElement::new(
                    vec![c, swing],
                    color.mix(0.6).stroke_width(1),
                )))
                .map_err(perr)?;
                ch.draw_series(std::iter::once(Circle::new(foot, 5, color.filled())))
                    .map_err(perr)?;
                ch.draw_series(std::iter::once(Circle::new(c, 3, BLACK.filled())))
                    .map_err(perr)?;
            }
            // Scale bar 5 cm.
            let sy = -0.42 * span_y;
            ch.draw_series(std::iter::once(PathElement::new(
                vec![(xmax - 9.0, sy), (xmax - 4.0, sy)],
                BLACK.stroke_width(3),
            )))
            .map_err(perr)?;
            ch.draw_series(std::iter::once(Text::new(
                "5 cm",
                (xmax - 9.0, sy + 0.06 * span_y),
                plot::label_font(13),
            )))
            .map_err(perr)?;
        }
        Ok(())
    }
}
