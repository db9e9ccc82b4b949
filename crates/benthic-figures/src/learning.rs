//! Learning figures: the learning curve with greedy evaluations (Fig. 5 / S3), the paths of kept
//! episodes (the insets of Fig. 5), the learned controls per step (Fig. S4) and the learned steps
//! on the bifurcation diagram (the circles of Fig. 3).

use crate::bifurcation::DiagramFigure;
use crate::style::{self as plot, perr, ACCENT, MUTED, PALETTE, STABLE};
use crate::{Figure, Result};
use benthic_model::engine::Leg;
use benthic_rl::gait::GaitKind;
use benthic_rl::train::Trainer;
use benthic_tasks::train::{PathPanel, StepRow, TrainAnalysis};
use plotters::coord::Shift;
use plotters::prelude::*;

/// Learning curve (Fig. 5, S3): episode reward (grey) and running average (black).
pub struct CurveFigure {
    pub points: Vec<(f64, f64, f64)>,
    /// Greedy evaluations: (episode, reward).
    pub greedy: Vec<(f64, f64)>,
    pub firsts: Vec<(String, f64)>,
    pub window: usize,
}

impl Figure for CurveFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let n = self.points.len().max(2) as f64;
        let (lo, hi) = self
            .points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), p| {
                (a.min(p.1), b.max(p.1))
            });
        let (lo, hi) = self
            .greedy
            .iter()
            .fold((lo, hi), |(a, b), p| (a.min(p.1), b.max(p.1)));
        let mut chart = ChartBuilder::on(root)
            .margin(20)
            .x_label_area_size(55)
            .y_label_area_size(70)
            .build_cartesian_2d(0.0..n, plot::padded(lo, hi, 0.05))
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("episode")
            .y_desc("episode reward")
            .axis_desc_style(plot::label_font(20))
            .label_style(plot::label_font(16))
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                self.points.iter().map(|p| (p.0, p.1)),
                plot::line(MUTED, 1),
            ))
            .map_err(perr)?
            .label("episode reward")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], MUTED.stroke_width(1)));
        chart
            .draw_series(LineSeries::new(
                self.points.iter().map(|p| (p.0, p.2)),
                plot::line(STABLE, 2),
            ))
            .map_err(perr)?
            .label(format!("running average ({} episodes)", self.window))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], STABLE.stroke_width(2)));
        if !self.greedy.is_empty() {
            chart
                .draw_series(
                    self.greedy
                        .iter()
                        .map(|&p| Circle::new(p, 2, ACCENT.filled())),
                )
                .map_err(perr)?
                .label("greedy policy (no noise)")
                .legend(|(x, y)| Circle::new((x + 10, y), 3, ACCENT.filled()));
        }
        let yr = plot::padded(lo, hi, 0.05);
        for (i, (label, e)) in self.firsts.iter().enumerate() {
            let c = PALETTE[(i + 1) % PALETTE.len()];
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(*e, yr.start), (*e, yr.end)],
                    c.stroke_width(1),
                )))
                .map_err(perr)?
                .label(format!("first {label}: episode {e}"))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], c.stroke_width(2))
                });
        }
        plot::draw_legend(&mut chart, SeriesLabelPosition::LowerRight, 15)?;
        Ok(())
    }
}

/// A control parameter of a step, for Fig. S4.
type StepField = fn(&StepRow) -> f64;

/// Centre-of-mass paths with footfalls (the insets of Fig. 5), one panel per episode.
pub struct PathsFigure {
    pub panels: Vec<PathPanel>,
}

impl Figure for PathsFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let areas = root.split_evenly((1, self.panels.len().max(1)));
        let ymax = self
            .panels
            .iter()
            .flat_map(|p| p.1.iter().map(|q| q.1).chain(p.2.iter().map(|f| f.1)))
            .fold(1.0f64, f64::max);
        let ymin = self
            .panels
            .iter()
            .flat_map(|p| p.1.iter().map(|q| q.1).chain(p.2.iter().map(|f| f.1)))
            .fold(-0.5f64, f64::min);
        let xmax = self
            .panels
            .iter()
            .flat_map(|p| {
                p.1.iter()
                    .map(|q| q.0.abs())
                    .chain(p.2.iter().map(|f| f.0.abs()))
            })
            .fold(1.5f64, f64::max);
        for (area, (title, path, feet)) in areas.iter().zip(&self.panels) {
            let mut chart = ChartBuilder::on(area)
                .margin(10)
                .caption(title, plot::label_font(15))
                .x_label_area_size(35)
                .y_label_area_size(45)
                .build_cartesian_2d(-xmax..xmax, ymin..ymax)
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("x / L")
                .y_desc("y / L")
                .x_labels(3)
                .axis_desc_style(plot::label_font(15))
                .label_style(plot::label_font(13))
                .draw()
                .map_err(perr)?;
            chart
                .draw_series(LineSeries::new(path.iter().copied(), plot::line(STABLE, 2)))
                .map_err(perr)?;
            chart
                .draw_series(feet.iter().map(|&(x, y, leg)| {
                    let c = if leg == Leg::Left {
                        ACCENT
                    } else {
                        plot::UNSTABLE
                    };
                    Circle::new((x, y), 4, c.stroke_width(2))
                }))
                .map_err(perr)?;
        }
        Ok(())
    }
}

/// Control parameters of the best episode per step (Fig. S4).
pub struct ControlsFigure {
    pub rows: Vec<StepRow>,
    pub title: String,
}

impl Figure for ControlsFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (top, rest) = root.split_vertically(30);
        top.draw(&Text::new(
            self.title.clone(),
            (20, 5),
            plot::label_font(16),
        ))
        .map_err(perr)?;
        let areas = rest.split_evenly((4, 1));
        let n = self.rows.len().max(2) as f64 + 0.5;
        let series: [(&str, StepField); 4] = [
            ("T", |r| r.torque),
            ("ω", |r| r.omega),
            ("α0 (rad)", |r| r.alpha0),
            ("leg l", |r| r.leg as f64),
        ];
        for (area, (name, f)) in areas.iter().zip(series.iter()) {
            let vals: Vec<f64> = self.rows.iter().map(f).collect();
            let (lo, hi) = vals
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                });
            let range = if *name == "leg l" {
                -1.4..1.4
            } else {
                plot::padded(lo.min(0.0), hi, 0.1)
            };
            let mut chart = ChartBuilder::on(area)
                .margin(6)
                .x_label_area_size(30)
                .y_label_area_size(70)
                .build_cartesian_2d(0.5..n, range)
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .y_desc(*name)
                .x_desc("step")
                .axis_desc_style(plot::label_font(15))
                .label_style(plot::label_font(13))
                .y_labels(4)
                .draw()
                .map_err(perr)?;
            let pts: Vec<(f64, f64)> = vals
                .iter()
                .enumerate()
                .map(|(i, &v)| (i as f64 + 1.0, v))
                .collect();
            chart
                .draw_series(LineSeries::new(pts.iter().copied(), plot::line(MUTED, 1)))
                .map_err(perr)?;
            chart
                .draw_series(pts.iter().map(|&p| Circle::new(p, 4, STABLE.filled())))
                .map_err(perr)?;
        }
        Ok(())
    }
}

impl CurveFigure {
    /// The learning curve of a run.
    pub fn of(t: &Trainer) -> Self {
        CurveFigure {
            points: t
                .curve
                .iter()
                .map(|e| (e.episode as f64, e.reward, e.average))
                .collect(),
            greedy: t
                .evaluations
                .iter()
                .map(|e| (e.episode as f64, e.reward))
                .collect(),
            firsts: GaitKind::ALL
                .iter()
                .filter_map(|k| {
                    t.first_seen
                        .get(k)
                        .map(|&e| (k.name().to_string(), e as f64))
                })
                .collect(),
            window: t.config.average_window,
        }
    }
}

impl PathsFigure {
    /// The kept episodes' paths, and the figure's size (300 pixels a panel).
    pub fn of(a: &TrainAnalysis) -> (Self, (u32, u32)) {
        let n = a.panels.len().max(1) as u32;
        (
            PathsFigure {
                panels: a.panels.clone(),
            },
            (300 * n, 640),
        )
    }
}

impl ControlsFigure {
    /// Fig. S4 of the learned policy's noise-free episode.
    pub fn of(a: &TrainAnalysis) -> Self {
        ControlsFigure {
            rows: a.greedy.clone(),
            title: format!(
                "learned policy (best evaluation, episode {}): reward {:.2}, {}",
                a.evaluated_at,
                a.greedy_reward,
                a.greedy_gait.name()
            ),
        }
    }
}

/// The learned steps as circles on the diagram at the policy's median placement angle.
pub fn learned_on_diagram(a: &TrainAnalysis) -> Option<DiagramFigure> {
    let (d, gmax, vmax) = a.diagram.as_ref().ok()?;
    let mut fig = DiagramFigure::new(d, *vmax);
    fig.x_range = (0.0, *gmax);
    fig.title = format!(
        "α0 = {:.3} (median of the learned episode's second half)",
        a.median_alpha0
    );
    fig.overlay = Some((
        format!("learned policy, episode {} (steps)", a.evaluated_at),
        a.greedy.iter().map(|r| (r.gamma, r.v)).collect(),
    ));
    Some(fig)
}
