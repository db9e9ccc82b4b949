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

/// The note under Fig. S4's title: the units of the environment's controls.
pub const CONTROLS_UNITS: &str =
    "units of the environment: m = L = 1, time t₀ (ω in 1/t₀, T in m L²/t₀²); \
     a step's nondimensional torque γ = T / (m ω² L²) = T / ω²";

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
        let rest = plot::title_strip(root, &self.title)?;
        // What the environment's numbers are (docs/model.md section 5): m = L = 1 and a time unit
        // t₀ in which ω is given; the torque T is the commanded one, not γ unless ω = 1.
        let (note, rest) = rest.split_vertically(plot::LEGEND_ROW);
        note.draw(&Text::new(
            CONTROLS_UNITS,
            (plot::Y_AREA as i32, 4),
            plot::small_font(),
        ))
        .map_err(perr)?;
        // The step axis's label in a strip of its own under the last panel, so that the four
        // panels' plots are of one height.
        let (panels, bottom) = rest.split_vertically(rest.dim_in_pixel().1.saturating_sub(24));
        let areas = panels.split_evenly((4, 1));
        let n = self.rows.len().max(2) as f64 + 0.5;
        let series: [(&str, StepField); 4] = [
            ("torque T", |r| r.torque),
            ("frequency ω", |r| r.omega),
            ("α₀ (rad)", |r| r.alpha0),
            ("leg (−1 L, +1 R)", |r| r.leg as f64),
        ];
        let last = series.len() - 1;
        let y_area = plot::Y_AREA + 20;
        let (w, _) = bottom.dim_in_pixel();
        let plot_mid = (plot::MARGIN_INSET + y_area + w.saturating_sub(plot::MARGIN)) as i32 / 2;
        bottom
            .draw(&Text::new(
                "step",
                (plot_mid, 0),
                plot::text_font().pos(plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Center,
                    plotters::style::text_anchor::VPos::Top,
                )),
            ))
            .map_err(perr)?;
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
            let x_area = plot::X_AREA_SMALL - 12;
            let mut chart = ChartBuilder::on(area)
                .margin(plot::MARGIN_INSET)
                .margin_right(plot::MARGIN)
                .x_label_area_size(x_area)
                .y_label_area_size(y_area)
                .build_cartesian_2d(plot::axis(0.5..n)?, plot::axis(range)?)
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_label_formatter(&plot::tick_int)
                .y_label_formatter(&plot::tick)
                .y_desc(*name)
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

    /// The `y` of the SVG text elements whose content is `content`, in document order.
    fn text_ys(svg: &str, content: &str) -> Vec<f64> {
        let lines: Vec<&str> = svg.lines().collect();
        (1..lines.len())
            .filter(|&i| lines[i].trim() == content)
            .map(|i| {
                let tag = lines[i - 1];
                let at = tag.find(" y=\"").unwrap() + 4;
                tag[at..].split('"').next().unwrap().parse().unwrap()
            })
            .collect()
    }

    #[test]
    fn the_controls_are_labelled_in_the_environments_units_and_step_sits_under_its_axis() {
        let rows = (1..=30)
            .map(|k| StepRow {
                step: k,
                leg: if k % 2 == 0 { 1 } else { -1 },
                torque: 0.05,
                omega: 1.0,
                alpha0: 2.5,
                gamma: 0.05,
                v: 2.0,
                x: 0.0,
                y: k as f64,
                vx: 0.0,
                vy: 1.0,
                foot_x: 0.0,
                foot_y: 0.0,
                reward: 1.0,
            })
            .collect();
        let fig = crate::Sized(
            &ControlsFigure {
                rows,
                title: "learned policy".into(),
            },
            (900, 900),
        );
        let svg = crate::to_svg(&fig).unwrap();
        // The controls are T, ω, α₀ and the leg, with the units of the environment spelled out
        // (docs/learning.md: m = L = 1, time in the units of ω), no unexplained τ.
        for label in ["torque T", "frequency ω", "α₀ (rad)"] {
            assert_eq!(text_ys(&svg, label).len(), 1, "{label}");
        }
        assert!(svg.contains("m = L = 1, time t₀ (ω in 1/t₀, T in m L²/t₀²)"));
        assert!(CONTROLS_UNITS.contains("γ = T / (m ω² L²) = T / ω²"));
        assert!(!svg.contains('τ'));
        // "step" just under the last panel's tick labels, not floating below them.
        let step = text_ys(&svg, "step")[0];
        let ticks = text_ys(&svg, "30");
        assert_eq!(ticks.len(), 4, "a step axis a panel");
        let bottom = ticks.iter().copied().fold(f64::MIN, f64::max);
        assert!(
            step > bottom && step - bottom < 36.0,
            "step at {step}, ticks at {bottom}"
        );
        // The four step axes equally spaced: the panels' plots are of one height.
        let gaps: Vec<f64> = ticks.windows(2).map(|w| w[1] - w[0]).collect();
        assert!(gaps.iter().all(|g| (g - gaps[0]).abs() <= 1.0), "{gaps:?}");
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
