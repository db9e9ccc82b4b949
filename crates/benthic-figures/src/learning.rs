//! Learning figures: the learning curve with greedy evaluations (Fig. 5 / S3), the paths of kept
//! episodes (the insets of Fig. 5), the learned controls per step (Fig. S4) and the learned steps
//! on the bifurcation diagram (the circles of Fig. 3).

use crate::bifurcation::DiagramFigure;
use crate::style::{self as plot, perr, MUTED, STABLE};
use crate::{Figure, Result};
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
        let mut legend = plot::Legend::new();
        legend.push(plot::Mark::Line(MUTED), "episode reward");
        legend.push(
            plot::Mark::Line(STABLE),
            format!("running average ({} episodes)", self.window),
        );
        if !self.greedy.is_empty() {
            legend.push(plot::Mark::Dot(plot::OI_BLUE), "greedy policy (no noise)");
        }
        // The milestones: dashed verticals in colours no other series uses.
        let milestone = [
            plot::OI_VERMILLION,
            plot::OI_GREEN,
            plot::OI_PURPLE,
            plot::OI_ORANGE,
        ];
        for (i, (label, e)) in self.firsts.iter().enumerate() {
            legend.push(
                plot::Mark::Dashed(milestone[i % milestone.len()]),
                format!("first {label}: episode {}", plot::num(*e, 0)),
            );
        }
        let area = plot::legend_strip(root, &legend)?;
        let mut chart = ChartBuilder::on(&area)
            .margin(plot::MARGIN)
            .margin_right(plot::MARGIN_RIGHT)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(0.0..n)?, plot::axis(plot::padded(lo, hi, 0.05))?)
            .map_err(perr)?;
        plot::axes_with(
            &mut chart,
            "episode",
            "episode reward",
            &plot::tick_int,
            &plot::tick,
            false,
        )?;
        plot::polyline(
            &mut chart,
            self.points.iter().map(|p| (p.0, p.1)),
            plot::line(MUTED, plot::THIN),
        )?;
        plot::polyline(
            &mut chart,
            self.points.iter().map(|p| (p.0, p.2)),
            plot::line(STABLE, plot::LINE),
        )?;
        if !self.greedy.is_empty() {
            chart
                .draw_series(
                    self.greedy
                        .iter()
                        .map(|&p| Circle::new(p, plot::MARKER_SMALL, plot::OI_BLUE.filled())),
                )
                .map_err(perr)?;
        }
        // Milestones a few episodes apart (the first one-legged and two-legged episodes of a
        // 5000-episode run) stand on one pixel column: they share the dashes, every colour shown.
        let markers: Vec<(f64, RGBColor)> = self
            .firsts
            .iter()
            .enumerate()
            .map(|(i, (_, e))| (*e, milestone[i % milestone.len()]))
            .collect();
        plot::vertical_markers(&mut chart, &markers, plot::padded(lo, hi, 0.05), plot::LINE)?;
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
        let mut legend = plot::Legend::new();
        legend.push(plot::Mark::Line(STABLE), "centre of mass");
        legend.push(plot::Mark::Ring(plot::LEFT), "left footfall");
        legend.push(plot::Mark::Ring(plot::RIGHT), "right footfall");
        let rest = plot::legend_strip(root, &legend)?;
        let areas = rest.split_evenly((1, self.panels.len().max(1)));
        for (area, (title, path, feet)) in areas.iter().zip(&self.panels) {
            // Each panel its own tight range, at equal scales (an episode may barely move).
            let xr = plot::range_of(
                path.iter()
                    .map(|q| q.0)
                    .chain(feet.iter().map(|f| f.0))
                    .chain([-1.0, 1.0]),
                0.1,
            );
            let yr = plot::range_of(
                path.iter()
                    .map(|q| q.1)
                    .chain(feet.iter().map(|f| f.1))
                    .chain([0.0, 1.0]),
                0.05,
            );
            let (w, h) = area.dim_in_pixel();
            let inner = (
                w.saturating_sub(plot::Y_AREA_SMALL + 20),
                h.saturating_sub(plot::X_AREA_SMALL + 40),
            );
            let (xr, yr) = plot::equal_ranges(xr, yr, inner);
            let mut chart = ChartBuilder::on(area)
                .margin(plot::MARGIN)
                .caption(
                    title.replace("reward -", "reward \u{2212}"),
                    plot::small_font(),
                )
                .x_label_area_size(plot::X_AREA_SMALL)
                .y_label_area_size(plot::Y_AREA_SMALL)
                .build_cartesian_2d(plot::axis(xr)?, plot::axis(yr)?)
                .map_err(perr)?;
            plot::axes_with(&mut chart, "x / L", "y / L", &plot::tick, &plot::tick, true)?;
            plot::polyline(
                &mut chart,
                path.iter().copied(),
                plot::line(STABLE, plot::LINE),
            )?;
            chart
                .draw_series(feet.iter().map(|&(x, y, leg)| {
                    Circle::new(
                        (x, y),
                        plot::MARKER_SMALL,
                        plot::leg_colour(leg).stroke_width(plot::LINE),
                    )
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
        top.draw(&Text::new(self.title.clone(), (20, 5), plot::text_font()))
            .map_err(perr)?;
        let areas = rest.split_evenly((4, 1));
        let n = self.rows.len().max(2) as f64 + 0.5;
        // The environment's units: m, L and its time unit τ (the paper's Tmax = 1).
        let series: [(&str, StepField); 4] = [
            ("T (m L² / τ²)", |r| r.torque),
            ("ω (1 / τ)", |r| r.omega),
            ("α₀ (rad)", |r| r.alpha0),
            ("leg (−1 L, +1 R)", |r| r.leg as f64),
        ];
        let last = series.len() - 1;
        for (k, (area, (name, f))) in areas.iter().zip(series.iter()).enumerate() {
            let vals: Vec<f64> = self.rows.iter().map(f).collect();
            let (lo, hi) = vals
                .iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
                    (a.min(v), b.max(v))
                });
            let range = if k == last {
                -1.4..1.4
            } else {
                plot::padded(lo.min(0.0), hi, 0.1)
            };
            // Only the bottom panel carries the step axis's label; the others have its ticks.
            let (x_area, x_desc) = if k == last {
                (plot::X_AREA + 30, "step")
            } else {
                (plot::X_AREA_SMALL - 12, "")
            };
            let mut chart = ChartBuilder::on(area)
                .margin(plot::MARGIN_INSET)
                .margin_right(plot::MARGIN)
                .x_label_area_size(x_area)
                .y_label_area_size(plot::Y_AREA + 20)
                .build_cartesian_2d(plot::axis(0.5..n)?, plot::axis(range)?)
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_label_formatter(&plot::tick_int)
                .y_label_formatter(&plot::tick)
                .y_desc(*name)
                .x_desc(x_desc)
                .axis_desc_style(plot::text_font())
                .label_style(plot::small_font())
                .y_labels(4)
                .draw()
                .map_err(perr)?;
            let pts: Vec<(f64, f64)> = vals
                .iter()
                .enumerate()
                .map(|(i, &v)| (i as f64 + 1.0, v))
                .collect();
            plot::polyline(
                &mut chart,
                pts.iter().copied(),
                plot::line(MUTED, plot::THIN),
            )?;
            chart
                .draw_series(
                    pts.iter()
                        .map(|&p| Circle::new(p, plot::MARKER_SMALL, STABLE.filled())),
                )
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

/// The greedy episode's steps `(γ, v)` with their legend, the overlay of both diagrams below.
fn learned_steps(a: &TrainAnalysis) -> (String, Vec<(f64, f64)>) {
    (
        format!(
            "learned policy, episode {}: one circle a step",
            a.evaluated_at
        ),
        a.greedy.iter().map(|r| (r.gamma, r.v)).collect(),
    )
}

/// The learned steps as circles on the diagram at the policy's median placement angle.
pub fn learned_on_diagram(a: &TrainAnalysis) -> Option<DiagramFigure> {
    let (d, gmax, vmax) = a.diagram.as_ref().ok()?;
    let mut fig = DiagramFigure::new(d, *vmax);
    fig.x_range = (0.0, *gmax);
    fig.title = format!(
        "Learned steps on the diagram at the policy's own α₀ = {} (median, second half)",
        plot::num(a.median_alpha0, 3)
    );
    fig.overlay = Some(learned_steps(a));
    Some(fig)
}

/// The paper's view (Fig. 3): the learned steps over the diagram at `d`'s placement angle
/// (the paper's α₀ = 2.25), whatever angle the policy itself chose, which the title states.
pub fn learned_on_paper_diagram(
    a: &TrainAnalysis,
    d: &benthic_analysis::diagram::Diagram,
    gamma_max: f64,
    v_max: f64,
) -> DiagramFigure {
    let mut fig = DiagramFigure::new(d, v_max);
    fig.x_range = (0.0, gamma_max);
    fig.title = format!(
        "Learned steps over the α₀ = {} diagram (the policy's own α₀ = {})",
        plot::num(d.map.alpha0, 3),
        plot::num(a.median_alpha0, 3)
    );
    fig.overlay = Some(learned_steps(a));
    fig
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 5000-episode learning curve with its first gaits at episodes 1, 12, 9 and 1071.
    fn curve() -> CurveFigure {
        CurveFigure {
            points: (1..=5000)
                .map(|e| {
                    let e = e as f64;
                    (
                        e,
                        -30.0 + 0.008 * e + 10.0 * (e * 0.7).sin(),
                        -30.0 + 0.008 * e,
                    )
                })
                .collect(),
            greedy: (1..=50).map(|k| (100.0 * k as f64, 40.0)).collect(),
            firsts: [
                ("no-locomotion", 1.0),
                ("one-legged", 12.0),
                ("two-legged-irregular", 9.0),
                ("alternating-periodic", 1071.0),
            ]
            .iter()
            .map(|&(k, e)| (k.to_string(), e))
            .collect(),
            window: 50,
        }
    }

    #[test]
    fn the_last_tick_label_is_not_cut_at_the_right_edge() {
        let (rgb, (w, h)) = crate::to_rgb(&curve()).unwrap();
        // Nothing is drawn in the last four pixel columns (a cut "5000" inks them).
        for x in w - 4..w {
            for y in 0..h {
                let i = 3 * (y * w + x) as usize;
                assert!(
                    rgb[i..i + 3].iter().all(|&c| c > 240),
                    "ink at ({x}, {y}) of {w} x {h}"
                );
            }
        }
        let svg = crate::to_svg(&curve()).unwrap();
        let last = svg.lines().position(|l| l.trim() == "5000");
        assert!(last.is_some(), "the label is written");
    }

    #[test]
    fn coincident_milestones_all_show_their_colour() {
        let (rgb, (w, h)) = crate::to_rgb(&curve()).unwrap();
        // Episodes 1, 9 and 12 of 5000 lie within three pixels; each colour is seen there.
        let near = |c: RGBColor| {
            (0..h)
                .flat_map(|y| (0..w / 4).map(move |x| 3 * (y * w + x) as usize))
                .filter(|&i| {
                    (rgb[i] as i32 - c.0 as i32).abs() < 12
                        && (rgb[i + 1] as i32 - c.1 as i32).abs() < 12
                        && (rgb[i + 2] as i32 - c.2 as i32).abs() < 12
                })
                .count()
        };
        for (name, c) in [
            ("vermillion", plot::OI_VERMILLION),
            ("green", plot::OI_GREEN),
            ("purple", plot::OI_PURPLE),
        ] {
            // The legend's mark is about 20 pixels; the line some hundreds.
            assert!(near(c) > 150, "{name}: {} pixels", near(c));
        }
    }
}
