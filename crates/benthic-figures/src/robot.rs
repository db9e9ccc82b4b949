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

/// Fig. 6C: for each target gamma and start kind the mean measured speed with a bar of ± one
/// standard deviation ([`trial_groups`]), at the mean gamma the rig applied, over the model's
/// diagram at the rig's alpha0; every trial as a faint small mark behind; trajectories of three
/// trials below at one scale.
pub struct Fig6c {
    base: DiagramFigure,
    points: Vec<TrialPoint>,
    groups: Vec<TrialGroup>,
    tracks: Vec<Track>,
    title: String,
    note: String,
    /// The legend of the flying starts: the rig's mean and spread of their speeds.
    flying: String,
    /// The legend of the bars: what they are and of how many trials (none if no group has two).
    bars: Option<String>,
    /// Top of the speed axis: the fastest trial or the skate's band, with room for the note.
    v_top: f64,
}

/// The trials of one target gamma and start kind, as Fig. 6C summarises them (the paper's "5
/// independent robot experiments per error bar").
#[derive(Debug, Clone, PartialEq)]
pub struct TrialGroup {
    /// Target `gamma`.
    pub gamma: f64,
    /// From rest (else flying starts).
    pub from_rest: bool,
    /// Trials with a measured speed.
    pub n: usize,
    /// Mean measured speed.
    pub mean: f64,
    /// Sample standard deviation of the speeds (0 for one trial), as `summary.csv` writes it.
    pub sd: f64,
    /// Mean applied `gamma`: where the group is drawn.
    pub applied_gamma: f64,
    /// Every trial's speed had settled.
    pub settled: bool,
}

impl TrialGroup {
    /// The error bar, `mean ± sd`; none for a single trial, whose spread is unknown.
    pub fn bar(&self) -> Option<(f64, f64)> {
        (self.n > 1).then_some((self.mean - self.sd, self.mean + self.sd))
    }
}

/// The trials grouped by target gamma and start kind, in the order each group first appears
/// (the protocol's: gamma, then rest before flying), with the mean and sample standard deviation
/// of their speeds ([`benthic_robot::protocol::mean_sd`], the numbers of `summary.csv`).
pub fn trial_groups(points: &[TrialPoint]) -> Vec<TrialGroup> {
    let mut keys: Vec<(f64, bool)> = Vec::new();
    for p in points {
        if !keys.contains(&(p.gamma, p.from_rest)) {
            keys.push((p.gamma, p.from_rest));
        }
    }
    keys.into_iter()
        .map(|(gamma, from_rest)| {
            let at: Vec<&TrialPoint> = points
                .iter()
                .filter(|p| p.gamma == gamma && p.from_rest == from_rest)
                .collect();
            let speeds: Vec<f64> = at.iter().map(|p| p.speed).collect();
            let applied: Vec<f64> = at.iter().map(|p| p.applied_gamma).collect();
            let (mean, sd) = benthic_robot::protocol::mean_sd(&speeds);
            TrialGroup {
                gamma,
                from_rest,
                n: at.len(),
                mean,
                sd,
                applied_gamma: benthic_robot::protocol::mean_sd(&applied).0,
                settled: at.iter().all(|p| p.converged),
            }
        })
        .collect()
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
        let groups = trial_groups(&r.points);
        let v_top = r
            .points
            .iter()
            .map(|p| p.speed)
            .chain(groups.iter().filter_map(|g| g.bar()).map(|b| b.1))
            .fold(skate_band().1, f64::max)
            * 1.2;
        // The trials per bar: one number, or the range if some trials had no measured speed.
        let (n_lo, n_hi) = groups
            .iter()
            .filter(|g| g.bar().is_some())
            .fold((usize::MAX, 0), |(a, b), g| (a.min(g.n), b.max(g.n)));
        let bars = match n_hi {
            0 => None,
            n if n_lo == n => Some(format!("mean ± s.d. of {n} trials")),
            n => Some(format!("mean ± s.d. of {n_lo}–{n} trials")),
        };
        Ok(Fig6c {
            v_top,
            base,
            points: r.points.clone(),
            groups,
            bars,
            tracks,
            title: format!(
                "Simulated robot, α₀ = {}, {} trials per γ and start, back-EMF {}",
                plot::num(c.body.alpha_touchdown, 3),
                c.protocol.trials,
                if c.motor.back_emf { "on" } else { "off" }
            ),
            note,
            flying: format!(
                "flying start, v₀ = {} ± {}",
                plot::num(c.noise.flying_mean, 3),
                plot::num(c.noise.flying_sd, 3)
            ),
        })
    }
}

impl Fig6c {
    /// The groups of trials drawn as means with error bars ([`trial_groups`] of the result).
    pub fn groups(&self) -> &[TrialGroup] {
        &self.groups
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
        if let Some(bars) = &self.bars {
            legend.push(plot::Mark::Bar(STABLE), bars.clone());
        }
        legend.push(plot::Mark::SmallDot(plot::faint(STABLE)), "one trial");
        legend.push(plot::Mark::Ring(MUTED), "open: not every trial settled");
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
        let colour = |from_rest: bool| if from_rest { STABLE } else { ACCENT };
        // Behind: each trial, small and pale, at the torque it got.
        for p in &self.points {
            let style = if p.converged {
                plot::faint(colour(p.from_rest)).filled()
            } else {
                plot::faint(colour(p.from_rest)).stroke_width(plot::THIN)
            };
            chart
                .draw_series(std::iter::once(Circle::new(
                    (p.applied_gamma, p.speed),
                    plot::MARKER_SMALL,
                    style,
                )))
                .map_err(perr)?;
        }
        // Each group at its mean applied torque, with a line back to the torque asked for.
        for g in &self.groups {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![(g.gamma, g.mean), (g.applied_gamma, g.mean)],
                    MUTED.stroke_width(plot::THIN),
                )))
                .map_err(perr)?;
            chart
                .draw_series(std::iter::once(
                    EmptyElement::at((g.gamma, g.mean))
                        + PathElement::new(vec![(0, -4), (0, 4)], MUTED.stroke_width(plot::THIN)),
                ))
                .map_err(perr)?;
        }
        for g in &self.groups {
            if let Some((lo, hi)) = g.bar() {
                plot::error_bar(&mut chart, g.applied_gamma, lo, hi, colour(g.from_rest))?;
            }
        }
        for g in &self.groups {
            let at = (g.applied_gamma, g.mean);
            let col = colour(g.from_rest);
            let r = if g.from_rest {
                plot::MARKER
            } else {
                plot::MARKER + 1
            };
            // Open markers on white, so that the bar does not run through them.
            if g.from_rest {
                if !g.settled {
                    chart
                        .draw_series(std::iter::once(Circle::new(at, r, plot::PAPER.filled())))
                        .map_err(perr)?;
                }
                let style = if g.settled {
                    col.filled()
                } else {
                    col.stroke_width(plot::LINE)
                };
                chart
                    .draw_series(std::iter::once(Circle::new(at, r, style)))
                    .map_err(perr)?;
            } else if g.settled {
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(at, r, col.filled())))
                    .map_err(perr)?;
            } else {
                // An open triangle (plotters fills its triangle markers).
                let (h, w) = (r, (f64::from(r) * 0.87) as i32);
                let tri = vec![(0, -h), (w, h / 2), (-w, h / 2), (0, -h)];
                chart
                    .draw_series(std::iter::once(
                        EmptyElement::at(at)
                            + Polygon::new(tri.clone(), plot::PAPER.filled())
                            + PathElement::new(tri, col.stroke_width(plot::LINE)),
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

#[cfg(test)]
mod tests {
    use super::*;

    fn point(gamma: f64, applied_gamma: f64, speed: f64, from_rest: bool) -> TrialPoint {
        TrialPoint {
            gamma,
            applied_gamma,
            speed,
            from_rest,
            converged: true,
            fast: speed > 1.0,
        }
    }

    #[test]
    fn groups_are_per_gamma_and_start_with_the_mean_and_sample_sd_of_their_speeds() {
        let mut points = vec![
            point(0.1, 0.08, 0.1, true),
            point(0.1, 0.07, 0.2, true),
            point(0.1, 0.09, 1.4, false),
            point(0.1, 0.06, 0.3, true),
            point(0.2, 0.18, 1.5, true),
            point(0.1, 0.10, 0.6, true),
        ];
        points[3].converged = false;
        let g = trial_groups(&points);
        let keys: Vec<(f64, bool, usize)> = g.iter().map(|g| (g.gamma, g.from_rest, g.n)).collect();
        assert_eq!(keys, vec![(0.1, true, 4), (0.1, false, 1), (0.2, true, 1)]);
        // Speeds 0.1, 0.2, 0.3, 0.6: mean 0.3, squared deviations 0.04 + 0.01 + 0 + 0.09.
        let rest = &g[0];
        let sd = (0.14f64 / 3.0).sqrt();
        assert!((rest.mean - 0.3).abs() < 1e-12, "{}", rest.mean);
        assert!((rest.sd - sd).abs() < 1e-12, "{}", rest.sd);
        assert!((rest.applied_gamma - 0.0775).abs() < 1e-12);
        assert!(!rest.settled, "one of its trials had not settled");
        let (lo, hi) = rest.bar().expect("four trials draw a bar");
        assert!((0.5 * (lo + hi) - 0.3).abs() < 1e-12, "centre at the mean");
        assert!((0.5 * (hi - lo) - sd).abs() < 1e-12, "half-length one s.d.");
        // A group of one trial: its speed, no spread, and no bar.
        assert_eq!((g[1].mean, g[1].sd, g[1].bar()), (1.4, 0.0, None));
        assert!(g[1].settled);
        assert_eq!(g[2].bar(), None);
        assert!(trial_groups(&[]).is_empty());
    }
}
