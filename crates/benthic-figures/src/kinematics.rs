//! Fig. 1C (the pelvis path with footfalls) and Fig. 1D (leg angles and speed) of one individual.

use crate::style::{self as plot, perr, ACCENT, MUTED, STABLE};
use crate::{Figure, Result};
use benthic_kinematics::reduce::Analysis;
use benthic_model::engine::Leg;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Fig. 1C: the smoothed pelvis path with the footfalls, nondimensional, travel to the right and
/// the animal's right side up (the model's convention: right footfalls at positive lateral).
pub struct PathFigure {
    title: String,
    path: Vec<(f64, f64)>,
    left: Vec<(f64, f64)>,
    right: Vec<(f64, f64)>,
}

impl PathFigure {
    /// The figure of one individual's reduction.
    pub fn new(name: &str, a: &Analysis) -> Self {
        let s = &a.series;
        let n = s.x.len();
        let (x0, y0) = (s.x[0], s.y[0]);
        let ang = (s.y[n - 1] - y0).atan2(s.x[n - 1] - x0);
        let (sn, cs) = ang.sin_cos();
        // Rotate so the net travel runs along +x, and draw the lateral offset positive to the
        // right of the travel, as the model's `+x` (docs/model.md) in every other path figure.
        // The tracks are in a right-handed frame seen from above (a ventral view mirrored back),
        // where the left of the travel is the positive side: the lateral axis is that side negated.
        let rot = |x: f64, y: f64| {
            let (dx, dy) = (x - x0, y - y0);
            (cs * dx + sn * dy, sn * dx - cs * dy)
        };
        let path = (0..n).map(|k| rot(s.x[k], s.y[k])).collect();
        let pick = |leg: Leg| {
            a.steps
                .iter()
                .filter(|st| st.leg == leg)
                .map(|st| rot(st.footfall[0], st.footfall[1]))
                .collect()
        };
        PathFigure {
            title: format!("Fig. 1C ({name}): pelvis path and footfalls"),
            path,
            left: pick(Leg::Left),
            right: pick(Leg::Right),
        }
    }
}

impl Figure for PathFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let all = self.path.iter().chain(&self.left).chain(&self.right);
        let (mut x0, mut x1, mut y0, mut y1) = (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        );
        for &(x, y) in all {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        let root = root.titled(&self.title, plot::title_font()).map_err(perr)?;
        let mut legend = plot::Legend::new();
        legend.push(plot::Mark::Line(STABLE), "pelvis");
        legend.push(plot::Mark::Ring(plot::LEFT), "left footfalls");
        legend.push(plot::Mark::Ring(plot::RIGHT), "right footfalls");
        let root = plot::legend_strip(&root, &legend)?;
        let xr = plot::padded(x0, x1, 0.03);
        // Equal scales: the plotting area is about 900 x 250 px.
        let half = 0.5 * (xr.end - xr.start) * 250.0 / 900.0;
        let ym = 0.5 * (y0 + y1);
        let yr = (ym - half.max(0.6 * (y1 - y0)))..(ym + half.max(0.6 * (y1 - y0)));
        let mut chart = ChartBuilder::on(&root)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(xr)?, plot::axis(yr)?)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .x_desc("distance along the path / L")
            .y_desc("lateral (right +) / L")
            .axis_desc_style(plot::axis_font())
            .label_style(plot::text_font())
            .draw()
            .map_err(perr)?;
        plot::polyline(
            &mut chart,
            self.path.iter().copied(),
            plot::line(STABLE, plot::LINE),
        )?;
        chart
            .draw_series(
                self.left
                    .iter()
                    .map(|&p| Circle::new(p, plot::MARKER, plot::LEFT.stroke_width(plot::LINE))),
            )
            .map_err(perr)?;
        chart
            .draw_series(
                self.right
                    .iter()
                    .map(|&p| Circle::new(p, plot::MARKER, plot::RIGHT.stroke_width(plot::LINE))),
            )
            .map_err(perr)?;
        Ok(())
    }
}

/// Fig. 1D: leg angles against nondimensional time with the mean placement angle, and an inset of
/// the pelvis speed with the steady-speed line `v*`.
pub struct AngleFigure {
    title: String,
    left: Vec<(f64, f64)>,
    right: Vec<(f64, f64)>,
    speed: Vec<(f64, f64)>,
    alpha0: f64,
    v_star: f64,
    window: (f64, f64),
    /// Whether the speed inset is drawn (the tests draw the figure without it too).
    inset: bool,
}

/// Gap (px) between the inset and the plot's frame, and between the inset and the data below.
const INSET_GAP: i32 = 8;

impl AngleFigure {
    /// The figure of one individual's reduction.
    pub fn new(name: &str, a: &Analysis) -> Self {
        let s = &a.series;
        let z = |v: &[f64]| {
            s.time
                .iter()
                .copied()
                .zip(v.iter().copied())
                .collect::<Vec<_>>()
        };
        AngleFigure {
            title: format!("Fig. 1D ({name}): leg angles"),
            left: z(&s.alpha_left),
            right: z(&s.alpha_right),
            speed: z(&s.speed),
            alpha0: a.table.alpha_p.mean,
            v_star: a.v_star,
            window: a.window,
            inset: true,
        }
    }
}

fn range_of(v: &[(f64, f64)]) -> (f64, f64, f64, f64) {
    v.iter().fold(
        (
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ),
        |(a, b, c, d), &(x, y)| (a.min(x), b.max(x), c.min(y), d.max(y)),
    )
}

impl Figure for AngleFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (t0, t1, a0, a1) = {
            let (t0, t1, a0, a1) = range_of(&self.left);
            let (_, _, b0, b1) = range_of(&self.right);
            (t0, t1, a0.min(b0), a1.max(b1))
        };
        let root = root.titled(&self.title, plot::title_font()).map_err(perr)?;
        let mut legend = plot::Legend::new();
        plot::leg_legend(&mut legend);
        legend.push(
            plot::Mark::Dashed(STABLE),
            format!("mean placement angle α₀ = {}", plot::num(self.alpha0, 2)),
        );
        legend.push(plot::Mark::Dashed(MUTED), "window of the table");
        let root = plot::legend_strip(&root, &legend)?;
        let chart_on = |area: &DrawingArea<DB, Shift>, y: std::ops::Range<f64>| {
            ChartBuilder::on(area)
                .margin(plot::MARGIN)
                .x_label_area_size(plot::X_AREA)
                .y_label_area_size(plot::Y_AREA)
                .build_cartesian_2d(plot::axis(t0..t1)?, plot::axis(y)?)
                .map_err(perr)
        };
        // The inset sits in the upper part of the plot (as the paper's), and the y range reaches
        // above the data far enough that the highest curve (the peaks, or the dashed α₀) passes
        // below the inset's lower edge: the inset covers no data.
        let (px, py) = chart_on(&root, 0.0..1.0)?.plotting_area().get_pixel_range();
        let (bx, by) = root.get_base_pixel();
        let (pw, ph) = (px.end - px.start, py.end - py.start);
        let inset_at = (px.start - bx + pw * 2 / 5, py.start - by + INSET_GAP);
        let inset_size = (
            (px.end - bx - INSET_GAP - inset_at.0).max(1) as u32,
            (ph * 2 / 5).max(1) as u32,
        );
        let lo = a0 - 0.05 * (a1 - a0);
        let high = a1.max(self.alpha0);
        // The fraction of the plot's height above the highest curve: the inset, a gap, and half
        // a line's width.
        let f = f64::from(inset_size.1 as i32 + 2 * INSET_GAP + plot::LINE as i32)
            / f64::from(ph.max(1));
        let top = (high - f * lo) / (1.0 - f).max(0.05);
        let mut chart = chart_on(&root, lo..top)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .x_desc("nondimensional time ω t")
            .y_desc("leg angle α (rad)")
            .axis_desc_style(plot::axis_font())
            .label_style(plot::text_font())
            .draw()
            .map_err(perr)?;
        let (w0, w1) = self.window;
        for wx in [w0, w1] {
            plot::dashed(&mut chart, &[(wx, a0), (wx, a1)], MUTED, plot::THIN)?;
        }
        plot::polyline(
            &mut chart,
            self.left.iter().copied(),
            plot::line(plot::LEFT, plot::LINE),
        )?;
        plot::polyline(
            &mut chart,
            self.right.iter().copied(),
            plot::line(plot::RIGHT, plot::LINE),
        )?;
        plot::dashed(
            &mut chart,
            &[(t0, self.alpha0), (t1, self.alpha0)],
            STABLE,
            plot::LINE,
        )?;
        if !self.inset {
            return Ok(());
        }
        // Inset: speed with v*.
        let inset = root.clone().shrink(
            (inset_at.0.max(0) as u32, inset_at.1.max(0) as u32),
            inset_size,
        );
        inset.fill(&plot::PAPER).map_err(perr)?;
        let (_, _, s0, s1) = range_of(&self.speed);
        let mut ic = ChartBuilder::on(&inset)
            .margin(plot::MARGIN_INSET)
            .x_label_area_size(plot::X_AREA_SMALL)
            .y_label_area_size(plot::Y_AREA_SMALL)
            .build_cartesian_2d(
                plot::axis(t0..t1)?,
                plot::axis((s0.min(self.v_star) * 0.95)..(s1 * 1.05))?,
            )
            .map_err(perr)?;
        ic.configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .x_desc("ω t")
            .y_desc("v / (ω L)")
            .axis_desc_style(plot::small_font())
            .label_style(plot::small_font())
            .draw()
            .map_err(perr)?;
        plot::polyline(
            &mut ic,
            self.speed.iter().copied(),
            plot::line(STABLE, plot::THIN),
        )?;
        plot::dashed(
            &mut ic,
            &[(t0, self.v_star), (t1, self.v_star)],
            ACCENT,
            plot::LINE,
        )?;
        ic.draw_series(std::iter::once(
            EmptyElement::at((t0 + 0.7 * (t1 - t0), self.v_star))
                + Text::new(
                    format!("v* = {}", plot::num(self.v_star, 2)),
                    (0, 6),
                    plot::small_font().color(&ACCENT),
                ),
        ))
        .map_err(perr)?;
        inset
            .draw(&Rectangle::new(
                [
                    (0, 0),
                    (
                        inset.dim_in_pixel().0 as i32 - 1,
                        inset.dim_in_pixel().1 as i32 - 1,
                    ),
                ],
                STABLE.stroke_width(plot::THIN),
            ))
            .map_err(perr)?;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A figure as the synthetic skates give it: legs swinging between 0.55 and 2.25 rad in
    /// antiphase, peaks at α₀, the speed rising to a steady oscillation.
    fn skate(inset: bool) -> AngleFigure {
        let ts: Vec<f64> = (0..720).map(|k| k as f64 * 26.0 / 719.0).collect();
        let leg = |phase: f64| {
            ts.iter()
                .map(|&t| (t, 1.4 + 0.85 * (std::f64::consts::PI * t + phase).cos()))
                .collect()
        };
        AngleFigure {
            title: "Fig. 1D (test): leg angles".into(),
            left: leg(0.0),
            right: leg(std::f64::consts::PI),
            speed: ts
                .iter()
                .map(|&t| (t, 1.0 + 0.5 * (t / 8.0).min(1.0) + 0.1 * (6.0 * t).sin()))
                .collect(),
            alpha0: 2.25,
            v_star: 1.46,
            window: (8.8, 18.8),
            inset,
        }
    }

    #[test]
    fn the_path_has_the_right_footfalls_on_the_positive_side() {
        // A synthetic skate of the engine, through the reader and the pipeline as a tracked file.
        use benthic_kinematics::{synth, AnalysisOptions, PrepareOptions, ReadOptions};
        let rig = synth::Rig::default();
        let ind = &synth::default_individuals()[0];
        let text = synth::write_plain(&synth::simulate(ind, &rig, true), &rig);
        let raw = benthic_kinematics::read_str("skate.csv", &text, None, &ReadOptions::default())
            .unwrap();
        let track = benthic_kinematics::prepare(&raw, &PrepareOptions::default()).unwrap();
        let a = benthic_kinematics::analyze(&track, &AnalysisOptions::default()).unwrap();
        let fig = PathFigure::new("skate", &a);
        let mean = |v: &[(f64, f64)]| v.iter().map(|p| p.1).sum::<f64>() / v.len() as f64;
        assert!(fig.left.len() > 5 && fig.right.len() > 5);
        assert!(mean(&fig.right) > 0.3, "right {}", mean(&fig.right));
        assert!(mean(&fig.left) < -0.3, "left {}", mean(&fig.left));
        // Travel to the right.
        assert!(fig.path.last().unwrap().0 > fig.path[0].0 + 10.0);
    }

    #[test]
    fn the_speed_inset_covers_no_data() {
        let (bare, size) = crate::to_rgb(&skate(false)).unwrap();
        let (full, _) = crate::to_rgb(&skate(true)).unwrap();
        let px = |buf: &[u8], i: usize| [buf[3 * i], buf[3 * i + 1], buf[3 * i + 2]];
        let n = (size.0 * size.1) as usize;
        // Every pixel the figure without the inset inks (the curves, the dashed α₀, the window,
        // the axes) is the same with it.
        let inked = (0..n).filter(|&i| px(&bare, i).iter().any(|&c| c < 245));
        let covered: Vec<usize> = inked.filter(|&i| px(&bare, i) != px(&full, i)).collect();
        assert!(
            covered.is_empty(),
            "the inset covers {} inked pixels, the first at {:?}",
            covered.len(),
            covered
                .first()
                .map(|&i| (i as u32 % size.0, i as u32 / size.0))
        );
        // The inset is there, and in the upper half of the figure.
        let changed: Vec<u32> = (0..n)
            .filter(|&i| px(&bare, i) != px(&full, i))
            .map(|i| i as u32 / size.0)
            .collect();
        assert!(
            changed.len() > 1000,
            "the inset draws {} pixels",
            changed.len()
        );
        assert!(changed.iter().all(|&row| row < size.1 / 2));
    }
}
