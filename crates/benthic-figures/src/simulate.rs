//! Figures of a simulated walk: the path with footfalls (Fig. 1C), leg angles and speed (Fig. 1D),
//! energy, snapshots (Fig. 2B) and the animated walk.

use crate::style::{self as plot, perr, ACCENT, MUTED, STABLE};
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

impl TrajectoryFigure {
    /// The height of a panel of `width` pixels that shows `path`'s range at equal scales
    /// (between 240 and 640 pixels).
    fn panel_height(&self, i: usize, width: u32) -> u32 {
        let pts = self.paths[i].1.iter().copied();
        let feet = self.feet.get(i).into_iter().flatten().map(|f| (f.0, f.1));
        let all: Vec<(f64, f64)> = pts.chain(feet).collect();
        let fwd = plot::range_of(all.iter().map(|p| p.1), 0.03);
        let lat = plot::range_of(all.iter().map(|p| p.0), 0.15);
        let inner_w = f64::from(width - plot::Y_AREA - 2 * plot::MARGIN);
        let inner_h = inner_w * (lat.end - lat.start) / (fwd.end - fwd.start).max(1e-9);
        let cap = if self.paths[i].0.is_empty() { 0 } else { 26 };
        (inner_h as u32 + plot::X_AREA + plot::MARGIN * 2 + cap).clamp(240, 640)
    }
}

impl Figure for TrajectoryFigure {
    /// 1200 pixels wide, as tall as the paths need at equal scales.
    fn size(&self) -> (u32, u32) {
        let w = 1200;
        let panels: u32 = (0..self.paths.len()).map(|i| self.panel_height(i, w)).sum();
        let title = if self.title.is_empty() { 0 } else { 30 };
        (w, panels + title + plot::LEGEND_ROW + 6)
    }

    /// Drawn as the paper's Fig. 1C: forward along the horizontal axis, lateral up, at equal
    /// scales; several paths get a panel each (one above the other), each with its own tight range.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut legend = plot::Legend::new();
        legend.push(plot::Mark::Line(STABLE), "centre of mass");
        legend.push(plot::Mark::Ring(plot::LEFT), "left footfall");
        legend.push(plot::Mark::Ring(plot::RIGHT), "right footfall");
        let area = plot::title_strip(root, &self.title)?;
        let area = plot::legend_strip(&area, &legend)?;
        // Panels as tall as each path needs, in proportion.
        let (aw, ah) = area.dim_in_pixel();
        let wants: Vec<u32> = (0..self.paths.len())
            .map(|i| self.panel_height(i, aw))
            .collect();
        let total = wants.iter().sum::<u32>().max(1);
        let mut panels = Vec::new();
        let mut rest = area.clone();
        for (k, want) in wants.iter().enumerate() {
            if k + 1 == wants.len() {
                panels.push(rest.clone());
            } else {
                let (a, b) = rest.split_vertically(ah * want / total);
                panels.push(a);
                rest = b;
            }
        }
        for (i, ((label, pts), panel)) in self.paths.iter().zip(panels.iter()).enumerate() {
            let feet = self.feet.get(i).map_or(&[][..], |f| &f[..]);
            // (forward, lateral) = (y, x).
            let fwd = pts.iter().map(|q| q.1).chain(feet.iter().map(|f| f.1));
            let lat = pts.iter().map(|q| q.0).chain(feet.iter().map(|f| f.0));
            let xr = plot::range_of(fwd, 0.03);
            let yr = plot::range_of(lat, 0.15);
            let (w, h) = panel.dim_in_pixel();
            let cap = if label.is_empty() { 0 } else { 26 };
            let inner = (
                w.saturating_sub(plot::Y_AREA + 2 * plot::MARGIN),
                h.saturating_sub(plot::X_AREA + plot::MARGIN + cap),
            );
            let (xr, yr) = plot::equal_ranges(xr, yr, inner);
            let mut b = ChartBuilder::on(panel);
            b.margin(plot::MARGIN)
                .x_label_area_size(plot::X_AREA)
                .y_label_area_size(plot::Y_AREA);
            if !label.is_empty() {
                b.caption(label, plot::text_font());
            }
            let mut chart = b
                .build_cartesian_2d(plot::axis(xr)?, plot::axis(yr)?)
                .map_err(perr)?;
            plot::axes(&mut chart, "forward position y / L", "lateral x / L")?;
            plot::polyline(
                &mut chart,
                pts.iter().map(|q| (q.1, q.0)),
                STABLE.stroke_width(plot::LINE),
            )?;
            // Of the rings on one pixel in one colour only the last shows: a long walk's
            // footfalls fall on a few pixels each, 200 000 rings for 100 000 stances.
            let mut seen = std::collections::HashSet::new();
            let mut rings: Vec<&(f64, f64, Leg)> = feet
                .iter()
                .rev()
                .filter(|f| seen.insert((chart.backend_coord(&(f.1, f.0)), f.2 == Leg::Left)))
                .collect();
            rings.reverse();
            chart
                .draw_series(rings.into_iter().map(|&(x, y, leg)| {
                    Circle::new(
                        (y, x),
                        plot::MARKER,
                        plot::leg_colour(leg).stroke_width(plot::LINE),
                    )
                }))
                .map_err(perr)?;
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
    v_star: f64,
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
            // The last impact's post-impact speed: the steady lower bound of the speed.
            v_star: sim
                .walker
                .stances
                .last()
                .map_or(f64::NAN, |s| s.w_start.abs() / sim.speed_unit),
        }
    }
}

impl Figure for LegAngleFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut legend = plot::Legend::new();
        plot::leg_legend(&mut legend);
        legend.push(
            plot::Mark::Dashed(MUTED),
            format!("placement angle α₀ = {}", plot::num(self.alpha0, 3)),
        );
        legend.push(
            plot::Mark::Dashed(ACCENT),
            format!("v* = {} (post-impact speed)", plot::num(self.v_star, 3)),
        );
        let root = plot::legend_strip(root, &legend)?;
        let (upper, lower) = root.split_vertically((root.dim_in_pixel().1 as f64 * 0.6) as u32);
        let t1 = self.t.last().copied().unwrap_or(1.0);
        let lo = self
            .left
            .iter()
            .chain(&self.right)
            .copied()
            .fold(f64::INFINITY, f64::min);
        let hi = self
            .left
            .iter()
            .chain(&self.right)
            .copied()
            .fold(f64::NEG_INFINITY, f64::max)
            .max(self.alpha0);
        let mut chart = ChartBuilder::on(&upper)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(
                plot::axis(0.0..t1)?,
                plot::axis(plot::padded(lo, hi, 0.05))?,
            )
            .map_err(perr)?;
        plot::axes(&mut chart, "time ω t", "leg angle α (rad)")?;
        for (data, colour) in [(&self.left, plot::LEFT), (&self.right, plot::RIGHT)] {
            plot::polyline(
                &mut chart,
                self.t.iter().copied().zip(data.iter().copied()),
                colour.stroke_width(plot::LINE),
            )?;
        }
        plot::dashed(
            &mut chart,
            &[(0.0, self.alpha0), (t1, self.alpha0)],
            MUTED,
            plot::LINE,
        )?;
        let vr = plot::range_of(self.speed.iter().copied().chain([self.v_star]), 0.1);
        let mut chart = ChartBuilder::on(&lower)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(0.0..t1)?, plot::axis(vr)?)
            .map_err(perr)?;
        plot::axes(&mut chart, "time ω t", "speed v / (ω L)")?;
        plot::polyline(
            &mut chart,
            self.t.iter().copied().zip(self.speed.iter().copied()),
            STABLE.stroke_width(plot::LINE),
        )?;
        plot::dashed(
            &mut chart,
            &[(0.0, self.v_star), (t1, self.v_star)],
            ACCENT,
            plot::LINE,
        )?;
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
        let legend = plot::Legend::new()
            .add(plot::Mark::Line(STABLE), "kinetic energy")
            .add(
                plot::Mark::Line(plot::OI_VERMILLION),
                "work done by the torque",
            )
            .add(plot::Mark::Line(plot::OI_BLUE), "lost at impacts");
        let root = plot::legend_strip(root, &legend)?;
        let mut chart = ChartBuilder::on(&root)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(0.0..t1)?, plot::axis(0.0..(hi * 1.1).max(1e-6))?)
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .x_desc("time ω t")
            .y_desc("energy / (m ω² L²)")
            .axis_desc_style(plot::axis_font())
            .label_style(plot::text_font())
            .draw()
            .map_err(perr)?;
        for (data, color) in [
            (&self.kinetic, STABLE),
            (&self.work, plot::OI_VERMILLION),
            (&self.lost, plot::OI_BLUE),
        ] {
            plot::polyline(
                &mut chart,
                self.t.iter().copied().zip(data.iter().copied()),
                color.stroke_width(plot::LINE),
            )?;
        }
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
    /// Three panels at equal scales around the body, the first annotated with the model's
    /// quantities as in the paper's sketch: mass m and inertia I, leg length L, contact point c,
    /// the placement angle ±α₀ and the torque T.
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let l = self.sim.length_unit;
        let mut legend = plot::Legend::new();
        legend.push(plot::Mark::Line(plot::LEFT), "left leg");
        legend.push(plot::Mark::Line(plot::RIGHT), "right leg");
        legend.push(plot::Mark::Dashed(MUTED), "swing leg dashed");
        legend.push(
            plot::Mark::Dot(MUTED),
            "contact filled, earlier footfalls open",
        );
        legend.push(plot::Mark::Line(MUTED), "path so far");
        let area = plot::legend_strip(root, &legend)?;
        let panels = area.split_evenly((1, self.frames.len().max(1)));
        let alpha0 = self
            .sim
            .walker
            .stances
            .first()
            .map_or(0.0, |s| s.command.alpha0);
        for (k, (panel, &idx)) in panels.iter().zip(&self.frames).enumerate() {
            let s = &self.sim.samples[idx];
            let (cx, cy) = (s.x / l, s.y / l);
            let (w, h) = panel.dim_in_pixel();
            let inner = (
                w.saturating_sub(plot::Y_AREA_SMALL + 20),
                h.saturating_sub(plot::X_AREA_SMALL + 46),
            );
            let (xr, yr) =
                plot::equal_ranges((cx - 1.4)..(cx + 1.4), (cy - 1.4)..(cy + 1.4), inner);
            let mut chart = ChartBuilder::on(panel)
                .margin(plot::MARGIN)
                .caption(
                    format!(
                        "{}ω t = {}",
                        if k == 0 {
                            format!("{}: ", self.title)
                        } else {
                            String::new()
                        },
                        plot::num(s.time / self.sim.time_unit, 2)
                    ),
                    plot::text_font(),
                )
                .x_label_area_size(plot::X_AREA_SMALL)
                .y_label_area_size(plot::Y_AREA_SMALL)
                .build_cartesian_2d(plot::axis(xr)?, plot::axis(yr)?)
                .map_err(perr)?;
            plot::axes_with(
                &mut chart,
                "lateral x / L",
                "forward y / L",
                &plot::tick,
                &plot::tick,
                true,
            )?;
            let scene = WalkerScene::of_simulation(self.sim, idx, true);
            scene.draw(&mut chart)?;
            if k == 0 {
                for (text, at, dir, gap) in snapshot_notes(&scene, alpha0) {
                    let (off, pos) = pushed_off(dir, gap);
                    chart
                        .draw_series(std::iter::once(
                            EmptyElement::at(at) + Text::new(text, off, plot::axis_font().pos(pos)),
                        ))
                        .map_err(perr)?;
                }
            }
        }
        Ok(())
    }
}

/// An annotation of the Fig. 2B sketch: its text, the point it names, the direction (in data
/// units, equal scales) it is pushed off that point along, and by how many pixels.
type Note = (String, (f64, f64), (f64, f64), f64);

/// The annotations of the first snapshot, each placed off the lines it could touch: `m, I` and
/// `T` at the body in the two widest gaps between the heading, the legs and the path behind;
/// `L` beside the stance leg's middle on its front side, and `±α₀` (the angle that leg was placed
/// at) on its rear side; `c` beyond the foot, on the leg's line.
fn snapshot_notes(scene: &WalkerScene, alpha0: f64) -> Vec<Note> {
    let b = scene.body;
    let unit = |x: f64, y: f64| {
        let r = x.hypot(y);
        if r > 1e-12 {
            (x / r, y / r)
        } else {
            (0.0, 1.0)
        }
    };
    let forward = (-scene.heading.sin(), scene.heading.cos());
    let mut rays = vec![forward];
    if let Some((_, foot)) = scene.stance {
        rays.push(unit(foot.0 - b.0, foot.1 - b.1));
    }
    if let Some((_, tip)) = scene.swing {
        rays.push(unit(tip.0 - b.0, tip.1 - b.1));
    }
    if let Some(p) = scene
        .trail
        .iter()
        .rev()
        .find(|p| (p.0 - b.0).hypot(p.1 - b.1) > 0.2)
    {
        rays.push(unit(p.0 - b.0, p.1 - b.1));
    }
    // The gaps between consecutive rays round the body, widest first, by their bisectors.
    let mut angles: Vec<f64> = rays.iter().map(|r| r.1.atan2(r.0)).collect();
    angles.sort_by(f64::total_cmp);
    let mut gaps: Vec<(f64, f64)> = (0..angles.len())
        .map(|i| {
            let a = angles[i];
            let next = if i + 1 < angles.len() {
                angles[i + 1]
            } else {
                angles[0] + std::f64::consts::TAU
            };
            (next - a, a + 0.5 * (next - a))
        })
        .collect();
    gaps.sort_by(|x, y| y.0.total_cmp(&x.0));
    let gap_dir = |i: usize| gaps.get(i).map_or((1.0, 0.0), |g| (g.1.cos(), g.1.sin()));
    let body_gap = f64::from(plot::MARKER_LARGE) + 6.0;
    let mut notes: Vec<Note> = vec![
        ("m, I".into(), b, gap_dir(0), body_gap),
        ("T".into(), b, gap_dir(1), body_gap),
    ];
    if let Some((_, foot)) = scene.stance {
        let d = unit(foot.0 - b.0, foot.1 - b.1);
        let mid = (0.5 * (b.0 + foot.0), 0.5 * (b.1 + foot.1));
        let n = if -d.1 * forward.0 + d.0 * forward.1 >= 0.0 {
            (-d.1, d.0)
        } else {
            (d.1, -d.0)
        };
        notes.push(("L".into(), mid, n, 6.0));
        notes.push((
            format!("±α₀ = ±{}", plot::num(alpha0, 2)),
            mid,
            (-n.0, -n.1),
            6.0,
        ));
        notes.push(("c".into(), foot, d, f64::from(plot::MARKER) + 5.0));
    }
    notes
}

/// The pixel offset and text anchor that put a label `gap` pixels from its point along `dir`
/// (data units, y up), its near side towards the point.
fn pushed_off(dir: (f64, f64), gap: f64) -> ((i32, i32), plotters::style::text_anchor::Pos) {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let r = dir.0.hypot(dir.1).max(1e-12);
    let (x, y) = (dir.0 / r, dir.1 / r);
    let h = if x > 0.35 {
        HPos::Left
    } else if x < -0.35 {
        HPos::Right
    } else {
        HPos::Center
    };
    // Pixel rows run down: a label pushed up (y > 0) hangs from its bottom.
    let v = if y > 0.35 {
        VPos::Bottom
    } else if y < -0.35 {
        VPos::Top
    } else {
        VPos::Center
    };
    (
        ((gap * x).round() as i32, (-gap * y).round() as i32),
        Pos::new(h, v),
    )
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
        for idx in (0..sim.samples.len()).step_by(stride) {
            let frame = crate::walker::WalkerFrame {
                scene: WalkerScene::of_simulation(sim, idx, true),
                x_range: xr,
                y_range: yr,
                title: format!(
                    "ω t = {}",
                    plot::num(sim.samples[idx].time / sim.time_unit, 2)
                ),
                size,
            };
            // Rasterised like every PNG (anti-aliased, text on its baseline), at 1x.
            let (buf, _) = crate::to_rgb_scaled(&frame, 1.0)?;
            let mut f = gif::Frame::from_rgb_speed(size.0 as u16, size.1 as u16, &buf, 10);
            f.delay = 6;
            enc.write_frame(&f).map_err(gif_err)?;
        }
    }
    Ok(bytes)
}

/// Fig. 2A: the inelastic impact at a leg transition. The post-impact velocity `v⁺` is the
/// projection of the pre-impact velocity `v⁻` onto the line perpendicular to the new leg.
pub struct ImpactFigure {
    body: (f64, f64),
    old_foot: (f64, f64, Leg),
    new_foot: (f64, f64, Leg),
    v_minus: (f64, f64),
    v_plus: (f64, f64),
    title: String,
}

impl ImpactFigure {
    /// The transition that starts stance `k` (at least 1) of `sim`, in units of L and ω L.
    pub fn of(sim: &Simulation, k: usize) -> Result<Self> {
        let st = &sim.walker.stances;
        if k == 0 || k >= st.len() {
            return Err(FigureError::Data {
                what: "impact figure",
                why: format!("no transition before stance {k} of {}", st.len()),
            });
        }
        let (l, u) = (sim.length_unit, sim.speed_unit);
        let (old, new) = (&st[k - 1], &st[k]);
        let p = new.start.position;
        let mut fig = ImpactFigure {
            body: (p.x / l, p.y / l),
            old_foot: (old.foot.x / l, old.foot.y / l, old.command.leg),
            new_foot: (new.foot.x / l, new.foot.y / l, new.command.leg),
            v_minus: (new.before.velocity.x / u, new.before.velocity.y / u),
            v_plus: (new.start.velocity.x / u, new.start.velocity.y / u),
            title: String::new(),
        };
        let (delta, _, _) = fig.delta_arc(DELTA_ARC_RADIUS);
        fig.title = format!(
            "Fig. 2A, transition {k}: δ = {}, |v⁻| = {}, |v⁺| = {} (ω L)",
            plot::num(delta.abs(), 2),
            plot::num(new.before.velocity.norm() / u, 3),
            plot::num(new.start.velocity.norm() / u, 3)
        );
        Ok(fig)
    }
}

/// Radius of the arc marking δ in Fig. 2A, in leg lengths.
const DELTA_ARC_RADIUS: f64 = 0.5;

impl ImpactFigure {
    /// The angle δ between the new leg and the old leg's line through the body (signed, in
    /// `(-π, π]`: `α₀ − α⁻ − π` of the paper), the arc of radius `r` round the body from that line
    /// to the new leg, and where its label goes (past the arc's middle).
    pub fn delta_arc(&self, r: f64) -> (f64, Vec<(f64, f64)>, (f64, f64)) {
        let b = self.body;
        let from = (b.1 - self.old_foot.1).atan2(b.0 - self.old_foot.0);
        let to = (self.new_foot.1 - b.1).atan2(self.new_foot.0 - b.0);
        let mut delta = to - from;
        while delta > std::f64::consts::PI {
            delta -= std::f64::consts::TAU;
        }
        while delta <= -std::f64::consts::PI {
            delta += std::f64::consts::TAU;
        }
        let at = |a: f64, r: f64| (b.0 + r * a.cos(), b.1 + r * a.sin());
        // Few segments: plotters rounds vertices to whole pixels, and a dense short arc zigzags.
        let n = (delta.abs() * 16.0).ceil().max(2.0) as usize;
        let arc = (0..=n)
            .map(|i| at(from + delta * i as f64 / n as f64, r))
            .collect();
        // Inside the wedge, far enough out for the letter to fit between the two lines.
        let label_r = (r + 0.14).max(0.12 / delta.abs().max(1e-3)).min(0.9);
        (delta, arc, at(from + 0.5 * delta, label_r))
    }
}

impl Figure for ImpactFigure {
    fn size(&self) -> (u32, u32) {
        (800, 720)
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let b = self.body;
        let at = |v: (f64, f64)| (b.0 + v.0, b.1 + v.1);
        let (vm, vp) = (at(self.v_minus), at(self.v_plus));
        let legend = plot::Legend::new()
            .add(plot::Mark::Line(STABLE), "v⁻ before the impact")
            .add(plot::Mark::Line(ACCENT), "v⁺ after it")
            .add(plot::Mark::Dashed(MUTED), "perpendicular to the new leg")
            .add(
                plot::Mark::Line(MUTED),
                "projection v⁻ → v⁺, along the new leg",
            )
            .add(
                plot::Mark::Line(plot::leg_colour(self.new_foot.2)),
                "new stance leg",
            )
            .add(
                plot::Mark::Dashed(plot::leg_colour(self.old_foot.2)),
                "leg lifting off",
            )
            .add(
                plot::Mark::Line(plot::leg_colour(self.old_foot.2)),
                "its line through the body",
            );
        let rest = plot::title_strip(root, &self.title)?;
        let area = plot::legend_strip(&rest, &legend)?;
        let pts = [
            b,
            vm,
            vp,
            (self.old_foot.0, self.old_foot.1),
            (self.new_foot.0, self.new_foot.1),
        ];
        let (w, h) = area.dim_in_pixel();
        let (xr, yr) = plot::equal_ranges(
            plot::range_of(pts.iter().map(|p| p.0), 0.15),
            plot::range_of(pts.iter().map(|p| p.1), 0.15),
            (
                w.saturating_sub(plot::Y_AREA + 2 * plot::MARGIN),
                h.saturating_sub(plot::X_AREA + 2 * plot::MARGIN),
            ),
        );
        let mut chart = ChartBuilder::on(&area)
            .margin(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(xr)?, plot::axis(yr)?)
            .map_err(perr)?;
        plot::axes(&mut chart, "lateral x / L", "forward y / L")?;
        // The line perpendicular to the new leg through the body: where v⁺ must lie.
        let (nx, ny) = (self.new_foot.0 - b.0, self.new_foot.1 - b.1);
        let n = nx.hypot(ny).max(1e-12);
        let (px, py) = (-ny / n, nx / n);
        plot::dashed(
            &mut chart,
            &[
                (b.0 - 1.5 * px, b.1 - 1.5 * py),
                (b.0 + 1.5 * px, b.1 + 1.5 * py),
            ],
            MUTED,
            plot::THIN,
        )?;
        // The projection: from the tip of v⁻ to the tip of v⁺, along the new leg.
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![vm, vp],
                MUTED.stroke_width(plot::THIN),
            )))
            .map_err(perr)?;
        let old = (self.old_foot.0, self.old_foot.1);
        let new = (self.new_foot.0, self.new_foot.1);
        // δ: the angle between the new leg and the line of the old one through the body.
        let (_, arc, label_at) = self.delta_arc(DELTA_ARC_RADIUS);
        let through = (2.0 * b.0 - old.0, 2.0 * b.1 - old.1);
        chart
            .draw_series([
                PathElement::new(
                    vec![b, through],
                    plot::leg_colour(self.old_foot.2).stroke_width(plot::THIN),
                ),
                PathElement::new(arc, STABLE.stroke_width(plot::LINE)),
            ])
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(
                EmptyElement::at(label_at)
                    + Text::new(
                        "δ",
                        (0, 0),
                        plot::axis_font().pos(plotters::style::text_anchor::Pos::new(
                            plotters::style::text_anchor::HPos::Center,
                            plotters::style::text_anchor::VPos::Center,
                        )),
                    ),
            ))
            .map_err(perr)?;
        plot::dashed(
            &mut chart,
            &[b, old],
            plot::leg_colour(self.old_foot.2),
            plot::LINE,
        )?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![b, new],
                plot::leg_colour(self.new_foot.2).stroke_width(plot::HEAVY),
            )))
            .map_err(perr)?;
        for (f, leg) in [(old, self.old_foot.2), (new, self.new_foot.2)] {
            chart
                .draw_series(std::iter::once(Circle::new(
                    f,
                    plot::MARKER,
                    plot::leg_colour(leg).filled(),
                )))
                .map_err(perr)?;
        }
        for (tip, colour) in [(vm, STABLE), (vp, ACCENT)] {
            arrow(&mut chart, b, tip, colour)?;
        }
        chart
            .draw_series(std::iter::once(Circle::new(
                b,
                plot::MARKER_LARGE,
                STABLE.filled(),
            )))
            .map_err(perr)?;
        let notes = [
            ("v⁻", vm, (-12, -34)),
            ("v⁺", vp, (-12, -34)),
            ("m", b, (10, 6)),
            ("cᵢ₋₁", old, (8, 4)),
            ("cᵢ", new, (8, 4)),
        ];
        for (text, p, off) in notes {
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at(p) + Text::new(text, off, plot::axis_font()),
                ))
                .map_err(perr)?;
        }
        Ok(())
    }
}

/// An arrow from `a` to `b` in data coordinates (equal scales), its head a fifth of its length.
fn arrow<DB: DrawingBackend>(
    chart: &mut ChartContext<
        '_,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    a: (f64, f64),
    b: (f64, f64),
    colour: RGBColor,
) -> Result<()>
where
    DB::ErrorType: 'static,
{
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let len = dx.hypot(dy).max(1e-12);
    let (ux, uy) = (dx / len, dy / len);
    let head = 0.2 * len.min(1.0);
    let side = |s: f64| {
        (
            b.0 - head * ux + s * 0.5 * head * uy,
            b.1 - head * uy - s * 0.5 * head * ux,
        )
    };
    chart
        .draw_series([
            PathElement::new(vec![a, b], colour.stroke_width(plot::HEAVY)),
            PathElement::new(
                vec![side(1.0), b, side(-1.0)],
                colour.stroke_width(plot::HEAVY),
            ),
        ])
        .map_err(perr)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use benthic_tasks::simulate::{run, SimulateSettings};

    fn walk() -> Simulation {
        run(&SimulateSettings {
            alpha0: 2.25,
            gamma: 0.1,
            v0: 1.2,
            steps: 12,
            ..SimulateSettings::default()
        })
        .unwrap()
    }

    #[test]
    fn the_marked_delta_is_the_angle_of_the_impact_law() {
        let sim = walk();
        for k in 1..10 {
            let fig = ImpactFigure::of(&sim, k).unwrap();
            let (delta, arc, label) = fig.delta_arc(DELTA_ARC_RADIUS);
            // v⁺ = |cos δ| v⁻ (the paper's eq. 1), with δ read off the drawn legs.
            let (vm, vp) = (
                fig.v_minus.0.hypot(fig.v_minus.1),
                fig.v_plus.0.hypot(fig.v_plus.1),
            );
            assert!(
                (delta.cos().abs() * vm - vp).abs() < 1e-6 * vm.max(1.0),
                "transition {k}: |cos {delta}| {vm} vs {vp}"
            );
            assert!(fig
                .title
                .contains(&format!("δ = {}", plot::num(delta.abs(), 2))));
            // The arc runs at its radius from the old leg's line through the body to the new leg.
            let b = fig.body;
            let dir = |p: (f64, f64)| {
                let (x, y) = (p.0 - b.0, p.1 - b.1);
                let r = x.hypot(y);
                assert!((r - DELTA_ARC_RADIUS).abs() < 1e-9);
                (x / r, y / r)
            };
            let unit = |x: f64, y: f64| (x / x.hypot(y), y / x.hypot(y));
            let (s, e) = (dir(arc[0]), dir(*arc.last().unwrap()));
            let through = unit(b.0 - fig.old_foot.0, b.1 - fig.old_foot.1);
            let leg = unit(fig.new_foot.0 - b.0, fig.new_foot.1 - b.1);
            assert!((s.0 - through.0).abs() < 1e-9 && (s.1 - through.1).abs() < 1e-9);
            assert!((e.0 - leg.0).abs() < 1e-9 && (e.1 - leg.1).abs() < 1e-9);
            // The label sits inside the wedge, past the arc.
            let (lx, ly) = (label.0 - b.0, label.1 - b.1);
            assert!(lx.hypot(ly) > DELTA_ARC_RADIUS);
            let cross = |a: (f64, f64), c: (f64, f64)| a.0 * c.1 - a.1 * c.0;
            assert!(cross(through, (lx, ly)) * cross((lx, ly), leg) > 0.0);
        }
    }

    #[test]
    fn the_placement_angle_is_written_at_the_leg_placed_at_it() {
        let sim = walk();
        // A sample at the start of a stance: the stance leg was just placed at α₀.
        let per = (sim.samples.len() - 1) / sim.walker.stances.len();
        let idx = 5 * per;
        let scene = WalkerScene::of_simulation(&sim, idx, true);
        let (b, (_, foot)) = (scene.body, scene.stance.unwrap());
        let (_, swing_tip) = scene.swing.unwrap();
        let rear = (scene.heading.sin(), -scene.heading.cos());
        let angle = |p: (f64, f64)| {
            let (x, y) = (p.0 - b.0, p.1 - b.1);
            ((x * rear.0 + y * rear.1) / x.hypot(y)).acos()
        };
        assert!((angle(foot) - 2.25).abs() < 1e-6, "{}", angle(foot));
        assert!((angle(swing_tip) - 2.25).abs() > 0.1);
        let notes = snapshot_notes(&scene, 2.25);
        let find = |t: &str| notes.iter().find(|n| n.0.starts_with(t)).unwrap().clone();
        let (text, at, dir, _) = find("±α₀");
        assert_eq!(text, "±α₀ = ±2.25");
        let mid = (0.5 * (b.0 + foot.0), 0.5 * (b.1 + foot.1));
        assert!((at.0 - mid.0).abs() < 1e-12 && (at.1 - mid.1).abs() < 1e-12);
        // Pushed off the leg square to it, opposite to L.
        let leg = (foot.0 - b.0, foot.1 - b.1);
        assert!((dir.0 * leg.0 + dir.1 * leg.1).abs() < 1e-9);
        let (_, _, l_dir, _) = find("L");
        assert!(l_dir.0 * dir.0 + l_dir.1 * dir.1 < -0.99);
        // c beyond the foot, on the leg's line, away from the body.
        let (_, c_at, c_dir, _) = find("c");
        assert_eq!(c_at, foot);
        assert!((c_dir.0 * leg.0 + c_dir.1 * leg.1) / leg.0.hypot(leg.1) > 0.999);
        // m, I and T at the body, off every line there: not along the heading, legs or path.
        for t in ["m, I", "T"] {
            let (_, at, d, _) = find(t);
            assert_eq!(at, b);
            let a = d.1.atan2(d.0);
            let f = (-scene.heading.sin(), scene.heading.cos());
            for p in [foot, swing_tip, (b.0 + f.0, b.1 + f.1)] {
                let e = (p.1 - b.1).atan2(p.0 - b.0);
                let gap = (a - e).rem_euclid(std::f64::consts::TAU);
                assert!(gap.min(std::f64::consts::TAU - gap) > 0.3, "{t}: {gap}");
            }
        }
        let (off, _) = pushed_off((0.0, 1.0), 10.0);
        assert_eq!(off, (0, -10), "up in data is up in pixels");
    }
}
