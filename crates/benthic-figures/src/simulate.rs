//! Figures of a simulated walk: the path with footfalls (Fig. 1C), leg angles and speed (Fig. 1D),
//! energy, snapshots (Fig. 2B) and the animated walk.

use crate::style::{self as plot, perr, ACCENT, MUTED, PALETTE, STABLE, UNSTABLE};
use crate::walker::WalkerScene;
use crate::{Figure, FigureError, Result};
use benthic_model::engine::Leg;
use benthic_tasks::simulate::Simulation;
use plotters::coord::Shift;
use plotters::prelude::*;

/// Equal-aspect ranges around the points for a figure of `size`.
pub fn equal_aspect(
    xs: &[f64],
    ys: &[f64],
    size: (u32, u32),
    margin: f64,
) -> ((f64, f64), (f64, f64)) {
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for (&x, &y) in xs.iter().zip(ys) {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let (cx, cy) = (0.5 * (x0 + x1), 0.5 * (y0 + y1));
    let (w, h) = (
        (x1 - x0).max(1e-9) + 2.0 * margin,
        (y1 - y0).max(1e-9) + 2.0 * margin,
    );
    let aspect = (size.0 as f64 - 120.0) / (size.1 as f64 - 110.0);
    let (w, h) = if w / h > aspect {
        (w, w / aspect)
    } else {
        (h * aspect, h)
    };
    ((cx - w / 2.0, cx + w / 2.0), (cy - h / 2.0, cy + h / 2.0))
}

/// Centre-of-mass path with footfalls (Fig. 1C, Fig. 6 insets), nondimensional.
pub struct TrajectoryFigure {
    /// Paths `(label, points)`.
    pub paths: Vec<(String, Vec<(f64, f64)>)>,
    /// Footfalls per path.
    pub feet: Vec<Vec<(f64, f64, Leg)>>,
    /// Title.
    pub title: String,
}

impl TrajectoryFigure {
    /// The figure of one simulation.
    pub fn of(sim: &Simulation, title: &str) -> Self {
        let l = sim.length_unit;
        TrajectoryFigure {
            paths: vec![(
                String::new(),
                sim.samples.iter().map(|s| (s.x / l, s.y / l)).collect(),
            )],
            feet: vec![sim
                .walker
                .stances
                .iter()
                .map(|s| (s.foot.x / l, s.foot.y / l, s.command.leg))
                .collect()],
            title: title.to_string(),
        }
    }
}

impl Figure for TrajectoryFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let xs: Vec<f64> = self
            .paths
            .iter()
            .flat_map(|p| p.1.iter().map(|q| q.0))
            .chain(self.feet.iter().flatten().map(|f| f.0))
            .collect();
        let ys: Vec<f64> = self
            .paths
            .iter()
            .flat_map(|p| p.1.iter().map(|q| q.1))
            .chain(self.feet.iter().flatten().map(|f| f.1))
            .collect();
        let (xr, yr) = equal_aspect(&xs, &ys, root.dim_in_pixel(), 0.3);
        let mut chart = ChartBuilder::on(root)
            .margin(15)
            .caption(&self.title, plot::label_font(20))
            .x_label_area_size(50)
            .y_label_area_size(60)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("lateral position x / L")
            .y_desc("forward position y / L")
            .axis_desc_style(plot::label_font(18))
            .label_style(plot::label_font(15))
            .draw()
            .map_err(perr)?;
        for (i, (label, pts)) in self.paths.iter().enumerate() {
            let color = if self.paths.len() == 1 {
                STABLE
            } else {
                PALETTE[i % PALETTE.len()]
            };
            let s = chart
                .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))
                .map_err(perr)?;
            if !label.is_empty() {
                s.label(label.as_str()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
            }
            if let Some(feet) = self.feet.get(i) {
                chart
                    .draw_series(feet.iter().map(|&(x, y, leg)| {
                        let c = if leg == Leg::Left { UNSTABLE } else { ACCENT };
                        Circle::new((x, y), 5, c.stroke_width(2))
                    }))
                    .map_err(perr)?;
            }
        }
        if self.paths.iter().any(|p| !p.0.is_empty()) {
            plot::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 15)?;
        }
        Ok(())
    }
}

/// Leg angles against time with the placement angle (Fig. 1D).
pub struct LegAngleFigure {
    t: Vec<f64>,
    left: Vec<f64>,
    right: Vec<f64>,
    alpha0: f64,
    speed: Vec<f64>,
}

impl LegAngleFigure {
    /// The figure of one simulation.
    pub fn of(sim: &Simulation) -> Self {
        LegAngleFigure {
            t: sim.samples.iter().map(|s| s.time / sim.time_unit).collect(),
            left: sim.samples.iter().map(|s| s.alpha_left).collect(),
            right: sim.samples.iter().map(|s| s.alpha_right).collect(),
            alpha0: sim.walker.stances.first().map_or(0.0, |s| s.command.alpha0),
            speed: sim
                .samples
                .iter()
                .map(|s| s.vx.hypot(s.vy) / sim.speed_unit)
                .collect(),
        }
    }
}

impl Figure for LegAngleFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let (upper, lower) = root.split_vertically((root.dim_in_pixel().1 as f64 * 0.62) as u32);
        let t1 = self.t.last().copied().unwrap_or(1.0);
        let lo = self
            .left
            .iter()
            .chain(&self.right)
            .copied()
            .fold(f64::INFINITY, f64::min)
            .min(0.0);
        let hi = self
            .left
            .iter()
            .chain(&self.right)
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
            .max(self.alpha0);
        let mut chart = ChartBuilder::on(&upper)
            .margin(15)
            .x_label_area_size(35)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t1, plot::padded(lo, hi, 0.05))
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .y_desc("leg angle α (rad)")
            .axis_desc_style(plot::label_font(18))
            .label_style(plot::label_font(14))
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                self.t.iter().copied().zip(self.left.iter().copied()),
                UNSTABLE.stroke_width(2),
            ))
            .map_err(perr)?
            .label("left")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], UNSTABLE.stroke_width(2)));
        chart
            .draw_series(LineSeries::new(
                self.t.iter().copied().zip(self.right.iter().copied()),
                ACCENT.stroke_width(2),
            ))
            .map_err(perr)?
            .label("right")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], ACCENT.stroke_width(2)));
        chart
            .draw_series(DashedLineSeries::new(
                vec![(0.0, self.alpha0), (t1, self.alpha0)],
                8,
                6,
                MUTED.stroke_width(2),
            ))
            .map_err(perr)?
            .label(format!("α0 = {}", self.alpha0))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], MUTED.stroke_width(2)));
        plot::draw_legend(&mut chart, SeriesLabelPosition::LowerRight, 14)?;
        let vmax = self.speed.iter().copied().fold(0.0, f64::max);
        let mut chart = ChartBuilder::on(&lower)
            .margin(15)
            .x_label_area_size(45)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t1, 0.0..(vmax * 1.1).max(1e-6))
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("time ω t")
            .y_desc("speed v/(ωL)")
            .axis_desc_style(plot::label_font(18))
            .label_style(plot::label_font(14))
            .draw()
            .map_err(perr)?;
        chart
            .draw_series(LineSeries::new(
                self.t.iter().copied().zip(self.speed.iter().copied()),
                STABLE.stroke_width(2),
            ))
            .map_err(perr)?;
        Ok(())
    }
}

/// Energies against time.
pub struct EnergyFigure {
    t: Vec<f64>,
    kinetic: Vec<f64>,
    work: Vec<f64>,
    lost: Vec<f64>,
}

impl EnergyFigure {
    /// The figure of one simulation (nondimensional energies, `m omega^2 L^2`).
    pub fn of(sim: &Simulation) -> Self {
        let e = sim.speed_unit * sim.speed_unit * sim.walker.body.mass;
        let mut lost = Vec::new();
        let mut acc = 0.0;
        let per = if sim.walker.stances.is_empty() {
            1
        } else {
            (sim.samples.len() - 1) / sim.walker.stances.len()
        };
        for (i, _) in sim.samples.iter().enumerate() {
            let k = (i / per.max(1)).min(sim.walker.stances.len().saturating_sub(1));
            if i % per.max(1) == 0 && i / per.max(1) < sim.walker.stances.len() {
                acc += sim.walker.stances[k].impact_loss;
            }
            lost.push(acc / e);
        }
        EnergyFigure {
            t: sim.samples.iter().map(|s| s.time / sim.time_unit).collect(),
            kinetic: sim.samples.iter().map(|s| s.kinetic_energy / e).collect(),
            work: sim.samples.iter().map(|s| s.torque_work / e).collect(),
            lost,
        }
    }
}

impl Figure for EnergyFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let t1 = self.t.last().copied().unwrap_or(1.0);
        let hi = self
            .kinetic
            .iter()
            .chain(&self.work)
            .chain(&self.lost)
            .copied()
            .fold(0.0, f64::max);
        let mut chart = ChartBuilder::on(root)
            .margin(15)
            .caption("energy (nondimensional, m ω² L²)", plot::label_font(20))
            .x_label_area_size(50)
            .y_label_area_size(60)
            .build_cartesian_2d(0.0..t1, 0.0..(hi * 1.1).max(1e-6))
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("time ω t")
            .y_desc("energy")
            .axis_desc_style(plot::label_font(18))
            .label_style(plot::label_font(14))
            .draw()
            .map_err(perr)?;
        for (data, color, label) in [
            (&self.kinetic, STABLE, "kinetic energy"),
            (&self.work, ACCENT, "work done by the torque"),
            (&self.lost, UNSTABLE, "lost at impacts"),
        ] {
            chart
                .draw_series(LineSeries::new(
                    self.t.iter().copied().zip(data.iter().copied()),
                    color.stroke_width(2),
                ))
                .map_err(perr)?
                .label(label)
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        plot::draw_legend(&mut chart, SeriesLabelPosition::UpperLeft, 14)?;
        Ok(())
    }
}

/// Snapshots of the body at several times on one path (Fig. 2B).
pub struct SnapshotFigure<'a> {
    /// The simulation.
    pub sim: &'a Simulation,
    /// Sample indices to draw.
    pub frames: Vec<usize>,
    /// Title.
    pub title: String,
}

impl Figure for SnapshotFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let l = self.sim.length_unit;
        let xs: Vec<f64> = self
            .frames
            .iter()
            .map(|&i| self.sim.samples[i].x / l)
            .collect();
        let ys: Vec<f64> = self
            .frames
            .iter()
            .map(|&i| self.sim.samples[i].y / l)
            .collect();
        let panels = root.split_evenly((1, self.frames.len().max(1)));
        let _ = (&xs, &ys);
        for (k, (panel, &idx)) in panels.iter().zip(&self.frames).enumerate() {
            let s = &self.sim.samples[idx];
            let (cx, cy) = (s.x / l, s.y / l);
            let mut chart = ChartBuilder::on(panel)
                .margin(10)
                .caption(
                    format!(
                        "{}ω t = {:.2}",
                        if k == 0 {
                            format!("{}: ", self.title)
                        } else {
                            String::new()
                        },
                        s.time / self.sim.time_unit
                    ),
                    plot::label_font(16),
                )
                .x_label_area_size(30)
                .y_label_area_size(35)
                .build_cartesian_2d((cx - 1.6)..(cx + 1.6), (cy - 2.2)..(cy + 2.2))
                .map_err(perr)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .label_style(plot::label_font(11))
                .draw()
                .map_err(perr)?;
            WalkerScene::of_simulation(self.sim, idx, true).draw(&mut chart)?;
        }
        Ok(())
    }
}

/// The walk as an animated GIF (Fig. 2B in motion): at most about 150 frames of 600 x 600 pixels.
pub fn walk_gif(sim: &Simulation) -> Result<Vec<u8>> {
    plot::register_fonts();
    let l = sim.length_unit;
    let xs: Vec<f64> = sim.samples.iter().map(|s| s.x / l).collect();
    let ys: Vec<f64> = sim.samples.iter().map(|s| s.y / l).collect();
    let size = (600u32, 600u32);
    let (xr, yr) = equal_aspect(&xs, &ys, size, 1.2);
    let gif_err = |e: gif::EncodingError| FigureError::Output(format!("GIF: {e}"));
    let mut bytes = Vec::new();
    {
        let mut enc =
            gif::Encoder::new(&mut bytes, size.0 as u16, size.1 as u16, &[]).map_err(gif_err)?;
        enc.set_repeat(gif::Repeat::Infinite).map_err(gif_err)?;
        let stride = (sim.samples.len() / 150).max(1);
        let mut buf = vec![0u8; (size.0 * size.1 * 3) as usize];
        for idx in (0..sim.samples.len()).step_by(stride) {
            let frame = crate::walker::WalkerFrame {
                scene: WalkerScene::of_simulation(sim, idx, true),
                x_range: xr,
                y_range: yr,
                title: format!("ω t = {:.2}", sim.samples[idx].time / sim.time_unit),
                size,
            };
            {
                let root = BitMapBackend::with_buffer(&mut buf, size).into_drawing_area();
                root.fill(&WHITE).map_err(perr)?;
                frame.draw(&root)?;
                root.present().map_err(perr)?;
            }
            let mut f = gif::Frame::from_rgb_speed(size.0 as u16, size.1 as u16, &buf, 10);
            f.delay = 6;
            enc.write_frame(&f).map_err(gif_err)?;
        }
    }
    Ok(bytes)
}
