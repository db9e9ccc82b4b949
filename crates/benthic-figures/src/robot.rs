//! Fig. 6: the simulated robot's speeds over the model's diagram (6C) and two trials from rest
//! seen from below (6B).

use crate::bifurcation::DiagramFigure;
use crate::style::{self as plot, perr, ACCENT, MUTED, STABLE};
use crate::{Figure, Result};
use benthic_robot::rig::Trial;
use benthic_tasks::robot::{RobotResult, TrialPoint};
use plotters::coord::Shift;
use plotters::prelude::*;

/// The little skate's steady speeds (paper Discussion: `skate_speed_low`, `skate_speed_high`).
fn skate_band() -> (f64, f64) {
    (
        benthic_paper::paper("skate_speed_low"),
        benthic_paper::paper("skate_speed_high"),
    )
}

/// A trajectory panel: centre of mass and footsteps in leg lengths (along the rod, across it).
struct Track {
    label: String,
    path: Vec<(f64, f64)>,
    feet: Vec<(f64, f64, benthic_model::engine::Leg)>,
}

fn track_of(t: &Trial, len: f64, label: String) -> Track {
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
        .zip(&t.stances)
        .map(|(s, r)| ((s.foot.y - p0.1) / len, (s.foot.x - p0.0) / len, r.leg))
        .collect();
    Track { label, path, feet }
}

/// Fig. 6C: every trial's measured speed at the gamma the rig applied, over the model's diagram
/// at the rig's alpha0, with trajectories of three trials below at one scale.
pub struct Fig6c {
    base: DiagramFigure,
    points: Vec<TrialPoint>,
    tracks: Vec<Track>,
    title: String,
    note: String,
    /// The legend of the flying starts: the rig's mean and spread of their speeds.
    flying: String,
    /// Top of the speed axis: the fastest trial or the skate's band, with room for the note.
    v_top: f64,
}

/// The smallest target gamma at which most trials from rest end on the fast gait.
pub fn jump_from_rest(points: &[TrialPoint]) -> Option<f64> {
    let mut gammas: Vec<f64> = points
        .iter()
        .filter(|p| p.from_rest)
        .map(|p| p.gamma)
        .collect();
    gammas.sort_by(f64::total_cmp);
    gammas.dedup();
    gammas.into_iter().find(|&g| {
        let at: Vec<&TrialPoint> = points
            .iter()
            .filter(|p| p.from_rest && p.gamma == g)
            .collect();
        2 * at.iter().filter(|p| p.fast).count() > at.len()
    })
}

impl Fig6c {
    /// The figure of a robot result.
    pub fn new(r: &RobotResult) -> Result<Self> {
        let e = &r.experiment;
        let c = &e.rig.config;
        let mut base = DiagramFigure::new(&r.model, 3.0);
        base.x_range = (0.0, r.gamma_max);
        let len = c.body.leg_length;
        let g = &c.protocol.gammas;
        let near = |x: f64| {
            g.iter()
                .copied()
                .min_by(|a, b| (a - x).abs().total_cmp(&(b - x).abs()))
                .unwrap_or(x)
        };
        let jump = jump_from_rest(&r.points);
        // Three trajectories: slow from rest at the paper's slow Fig. 6B torque, fast from rest
        // (at the jump), and a flying start at the slow one's torque (the two coexisting gaits).
        let slow = near(benthic_tasks::robot::fig6b_gammas()[0]);
        let mut picks = vec![(slow, "rest")];
        if let Some(j) = jump {
            picks.push((j, "rest"));
        }
        picks.push((slow, "flying"));
        let mut tracks = Vec::new();
        for (gamma, kind) in picks {
            if let Some((_, t)) = e
                .trials
                .iter()
                .find(|(gg, t)| *gg == gamma && t.start.kind() == kind)
            {
                let start = if kind == "rest" {
                    "from rest"
                } else {
                    "flying start"
                };
                tracks.push(track_of(
                    t,
                    len,
                    format!(
                        "target γ = {}, applied {}, {start}",
                        plot::num(gamma, 3),
                        plot::num(t.mean_gamma(), 3)
                    ),
                ));
            }
        }
        let paper_jump = plot::num(benthic_paper::paper("robot_fold_gamma"), 3);
        let note = match jump {
            Some(j) => format!(
                "from rest the rig reaches the fast gait from target γ = {} (paper: above {paper_jump})",
                plot::num(j, 3)
            ),
            None => format!(
                "from rest the rig never reaches the fast gait here (paper: above γ = {paper_jump})"
            ),
        };
        let v_top = r
            .points
            .iter()
            .map(|p| p.speed)
            .fold(skate_band().1, f64::max)
            * 1.2;
        Ok(Fig6c {
            v_top,
            base,
            points: r.points.clone(),
            tracks,
            title: format!(
                "Simulated robot, α₀ = {}, {} trials per γ and start, back-EMF {}",
                plot::num(c.body.alpha_touchdown, 3),
                c.protocol.trials,
                if c.motor.back_emf { "on" } else { "off" }
            ),
            note,
            flying: format!(
                "flying start {} ± {}",
                plot::num(c.noise.flying_mean, 3),
                plot::num(c.noise.flying_sd, 3)
            ),
        })
    }
}

impl Figure for Fig6c {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let rest = plot::title_strip(root, &self.title)?;
        let (_, h) = rest.dim_in_pixel();
        let (top, bottom) = rest.split_vertically(h * 64 / 100);
        let mut legend = plot::Legend::new();
        let (b0, b1) = skate_band();
        legend.push(
            plot::Mark::Patch(plot::BAND),
            format!(
                "little skate v* ∈ [{}, {}]",
                plot::num(b0, 3),
                plot::num(b1, 3)
            ),
        );
        plot::branch_legend(&mut legend);
        legend.push(plot::Mark::Dot(STABLE), "from rest");
        legend.push(plot::Mark::Triangle(ACCENT), self.flying.clone());
        legend.push(plot::Mark::Ring(MUTED), "open: speed not settled");
        legend.push(plot::Mark::Line(MUTED), "line: back to the target γ");
        let area = plot::legend_strip(&top, &legend)?;
        let (x0, x1) = self.base.x_range;
        let mut chart = ChartBuilder::on(&area)
            .margin_right(plot::MARGIN)
            .margin_left(plot::MARGIN)
            .x_label_area_size(plot::X_AREA)
            .y_label_area_size(plot::Y_AREA)
            .build_cartesian_2d(plot::axis(x0..x1)?, plot::axis(0.0..self.v_top)?)
            .map_err(perr)?;
        plot::axes(&mut chart, "γ = T / (ω² L² m), applied", "speed v / (ω L)")?;
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x0, b0), (x1, b1)],
                plot::BAND.filled(),
            )))
            .map_err(perr)?;
        for (stable, pts) in &self.base.curves {
            plot::branch(&mut chart, pts, *stable)?;
        }
        // Each trial at the torque it got, with a line back to the torque asked for.
        for p in &self.points {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(p.gamma, p.speed), (p.applied_gamma, p.speed)],
                    MUTED.mix(0.6).stroke_width(plot::THIN),
                )))
                .map_err(perr)?;
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(p.gamma, p.speed - 0.04), (p.gamma, p.speed + 0.04)],
                    MUTED.stroke_width(plot::THIN),
                )))
                .map_err(perr)?;
        }
        for p in &self.points {
            let at = (p.applied_gamma, p.speed);
            let (col, r) = if p.from_rest {
                (STABLE, plot::MARKER)
            } else {
                (ACCENT, plot::MARKER + 1)
            };
            let style = if p.converged {
                col.filled()
            } else {
                col.stroke_width(plot::LINE)
            };
            if p.from_rest {
                chart
                    .draw_series(std::iter::once(Circle::new(at, r, style)))
                    .map_err(perr)?;
            } else if p.converged {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(at, r, style)))
                    .map_err(perr)?;
            } else {
                // An open triangle (plotters fills its triangle markers).
                let (h, w) = (r, (f64::from(r) * 0.87) as i32);
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at(at)
                            + PathElement::new(
                                vec![(0, -h), (w, h / 2), (-w, h / 2), (0, -h)],
                                style,
                            ),
                    ))
                    .map_err(perr)?;
            }
        }
        chart
            .draw_series(std::iter::once(Text::new(
                self.note.clone(),
                (x0 + 0.02 * (x1 - x0), 0.97 * self.v_top),
                plot::text_font(),
            )))
            .map_err(perr)?;
        // The trajectories, one scale for all.
        self.draw_tracks(&bottom)
    }
}

impl Fig6c {
    fn draw_tracks<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let n = self.tracks.len().max(1);
        let panels = area.split_evenly((1, n));
        let all = || {
            self.tracks.iter().flat_map(|t| {
                t.path
                    .iter()
                    .copied()
                    .chain(t.feet.iter().map(|f| (f.0, f.1)))
            })
        };
        // One scale: the longest walk sets it; each panel starts at its own origin.
        let xr = plot::range_of(all().map(|p| p.0).chain([0.0]), 0.04);
        let yr = plot::range_of(all().map(|p| p.1), 0.15);
        let (pw, ph) = panels
            .first()
            .map(|p| p.dim_in_pixel())
            .unwrap_or((300, 200));
        let inner = (
            pw.saturating_sub(plot::Y_AREA_SMALL + 2 * plot::MARGIN),
            ph.saturating_sub(plot::X_AREA_SMALL + 30 + plot::MARGIN),
        );
        let (xr, yr) = plot::equal_ranges(xr, yr, inner);
        for (t, p) in self.tracks.iter().zip(panels.iter()) {
            let mut ch = ChartBuilder::on(p)
                .margin(plot::MARGIN)
                .caption(&t.label, plot::small_font())
                .x_label_area_size(plot::X_AREA_SMALL)
                .y_label_area_size(plot::Y_AREA_SMALL)
                .build_cartesian_2d(plot::axis(xr.clone())?, plot::axis(yr.clone())?)
                .map_err(perr)?;
            plot::axes_with(
                &mut ch,
                "along the rod x / L",
                "across y / L",
                &plot::tick,
                &plot::tick,
                true,
            )?;
            plot::polyline(
                &mut ch,
                t.path.iter().copied(),
                plot::line(STABLE, plot::LINE),
            )?;
            ch.draw_series(t.feet.iter().map(|&(x, y, leg)| {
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

/// Fig. 6B: bottom view of two trials from rest, snapshots of body, legs and contacts: one that
/// stays on the slow gait and one that reaches the fast gait.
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
                .map(|(g, t)| {
                    let v = t.measured_speed.unwrap_or(f64::NAN);
                    let gait = if v > r.fast_threshold {
                        "reaches the fast gait"
                    } else {
                        "stays on the slow gait"
                    };
                    (
                        format!(
                            "target γ = {}, applied {}, from rest: {gait}, v = {}",
                            plot::num(*g, 3),
                            plot::num(t.mean_gamma(), 3),
                            plot::num(v, 2)
                        ),
                        t.clone(),
                    )
                })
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
        let mut legend = plot::Legend::new();
        legend.push(plot::Mark::Line(STABLE), "centre of mass");
        legend.push(
            plot::Mark::Line(plot::LEFT),
            "left leg (stance thick, contact filled; swing thin)",
        );
        legend.push(plot::Mark::Line(plot::RIGHT), "right leg");
        legend.push(plot::Mark::Patch(plot::LIGHT), "body plate 10 × 6 cm");
        let rest = plot::legend_strip(root, &legend)?;
        let areas = rest.split_evenly((self.panels.len(), 1));
        let len_cm = self.leg_length * 100.0;
        // One scale for both panels: the longer walk sets it.
        let paths: Vec<Vec<(f64, f64)>> = self
            .panels
            .iter()
            .map(|(_, t)| {
                let p0 = t.frames.first().map(|f| (f.x, f.y)).unwrap_or((0.0, 0.0));
                t.frames
                    .iter()
                    .filter(|f| f.in_view)
                    .map(|f| ((f.y - p0.1) * 100.0, (f.x - p0.0) * 100.0))
                    .collect()
            })
            .collect();
        let xmax = paths.iter().flatten().map(|p| p.0).fold(10.0, f64::max) + len_cm + 6.0;
        let xmin = -len_cm - 6.0;
        for (((label, t), area), path) in self.panels.iter().zip(areas.iter()).zip(&paths) {
            let p0 = t.frames.first().map(|f| (f.x, f.y)).unwrap_or((0.0, 0.0));
            let cm = |x: f64, y: f64| ((y - p0.1) * 100.0, (x - p0.0) * 100.0);
            let (w, h) = area.dim_in_pixel();
            let inner = (
                w.saturating_sub(plot::Y_AREA + 2 * plot::MARGIN),
                h.saturating_sub(plot::X_AREA + 34 + plot::MARGIN),
            );
            let (xr, yr) = plot::equal_ranges(xmin..xmax, -(len_cm + 4.0)..(len_cm + 4.0), inner);
            let mut ch = ChartBuilder::on(area)
                .margin(plot::MARGIN)
                .caption(label, plot::text_font())
                .x_label_area_size(plot::X_AREA)
                .y_label_area_size(plot::Y_AREA)
                .build_cartesian_2d(plot::axis(xr.clone())?, plot::axis(yr.clone())?)
                .map_err(perr)?;
            plot::axes(&mut ch, "along the rod (cm)", "across (cm)")?;
            // Snapshots every few stances: body, stance leg to its contact, swing leg forward.
            // An odd stride so that both legs appear.
            let n = t.walker.stances.len();
            let every = (n / 6).max(1) | 1;
            // Bodies first (under everything), then the path, then legs and contacts.
            let snaps: Vec<usize> = (0..n).step_by(every).collect();
            let centre = |k: usize| {
                let mid = t.walker.state_during(&t.walker.stances[k], 0.5);
                cm(mid.position.x, mid.position.y)
            };
            for &k in &snaps {
                // Body: a 10 cm x 6 cm plate (heading locked along the rod).
                let c = centre(k);
                ch.draw_series(std::iter::once(Rectangle::new(
                    [(c.0 - 5.0, c.1 - 3.0), (c.0 + 5.0, c.1 + 3.0)],
                    plot::LIGHT.mix(0.6).filled(),
                )))
                .map_err(perr)?;
            }
            plot::polyline(
                &mut ch,
                path.iter().copied(),
                plot::line(STABLE, plot::LINE),
            )?;
            for &k in &snaps {
                let st = &t.walker.stances[k];
                let rec = &t.stances[k];
                let c = centre(k);
                let foot = cm(st.foot.x, st.foot.y);
                let color = plot::leg_colour(rec.leg);
                let swing_colour = plot::leg_colour(rec.leg.other());
                ch.draw_series(std::iter::once(PathElement::new(
                    vec![c, foot],
                    color.stroke_width(plot::HEAVY),
                )))
                .map_err(perr)?;
                let other = -rec.leg.sign();
                let a = rec.alpha_touchdown;
                let swing = (c.0 - len_cm * a.cos(), c.1 + other * len_cm * a.sin());
                ch.draw_series(std::iter::once(PathElement::new(
                    vec![c, swing],
                    swing_colour.stroke_width(plot::THIN),
                )))
                .map_err(perr)?;
                ch.draw_series(std::iter::once(Circle::new(
                    foot,
                    plot::MARKER,
                    color.filled(),
                )))
                .map_err(perr)?;
                ch.draw_series(std::iter::once(Circle::new(
                    c,
                    plot::MARKER_SMALL,
                    STABLE.filled(),
                )))
                .map_err(perr)?;
            }
            // Scale bar 5 cm, bottom right.
            let sy = yr.start + 0.12 * (yr.end - yr.start);
            let sx = xr.end - 0.04 * (xr.end - xr.start);
            ch.draw_series(std::iter::once(PathElement::new(
                vec![(sx - 5.0, sy), (sx, sy)],
                STABLE.stroke_width(plot::HEAVY),
            )))
            .map_err(perr)?;
            ch.draw_series(std::iter::once(Text::new(
                "5 cm",
                (sx - 5.0, sy + 0.1 * (yr.end - yr.start)),
                plot::text_font(),
            )))
            .map_err(perr)?;
        }
        Ok(())
    }
}
