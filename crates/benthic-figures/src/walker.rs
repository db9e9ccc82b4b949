//! The walker drawn once: a scene of primitives (path so far, footfalls, stance and swing legs, the
//! body with its heading) that the snapshot figure (Fig. 2B), the GIF and Python's `render()` all
//! draw through [`WalkerScene::draw`].

use crate::style::{self as plot, leg_colour, perr, MUTED, STABLE};
use crate::Result;
use benthic_model::engine::{Leg, Walker};
use benthic_model::vec2::Vec2;
use benthic_tasks::simulate::Simulation;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

/// What one frame of the walker shows, in nondimensional lengths (units of L).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WalkerScene {
    /// The centre-of-mass path so far.
    pub trail: Vec<(f64, f64)>,
    /// Feet placed so far, with their legs.
    pub feet: Vec<(f64, f64, Leg)>,
    /// The centre of mass.
    pub body: (f64, f64),
    /// The heading (rad from +y, counter-clockwise).
    pub heading: f64,
    /// The stance leg and its foot, if a leg is on the ground.
    pub stance: Option<(Leg, (f64, f64))>,
    /// The swing leg and the tip it points to, if drawn.
    pub swing: Option<(Leg, (f64, f64))>,
    /// Lateral bounds `|x| <= b` drawn as dashed lines (the learning environment's).
    pub lateral_bound: Option<f64>,
}

impl WalkerScene {
    /// The scene of a simulation at sample `idx`, with the path so far if `trail`.
    pub fn of_simulation(sim: &Simulation, idx: usize, trail: bool) -> Self {
        let l = sim.length_unit;
        let s = &sim.samples[idx];
        let body = (s.x / l, s.y / l);
        let swing = s.stance_leg.other();
        let alpha = if swing == Leg::Left {
            s.alpha_left
        } else {
            s.alpha_right
        };
        let (sa, ca) = alpha.sin_cos();
        let dir = Vec2::new(swing.sign() * sa, -ca).rotated(s.heading);
        WalkerScene {
            trail: if trail {
                sim.samples[..=idx]
                    .iter()
                    .map(|q| (q.x / l, q.y / l))
                    .collect()
            } else {
                Vec::new()
            },
            feet: sim
                .walker
                .stances
                .iter()
                .filter(|st| st.start.time <= s.time + 1e-12)
                .map(|st| (st.foot.x / l, st.foot.y / l, st.command.leg))
                .collect(),
            body,
            heading: s.heading,
            stance: Some((s.stance_leg, (s.foot_x / l, s.foot_y / l))),
            swing: Some((swing, (body.0 + dir.x, body.1 + dir.y))),
            lateral_bound: None,
        }
    }

    /// The scene of an engine walker now (the learning environment's episode, Python's
    /// `Walker.render()`): the path sampled at 8 points a stance, every foot placed, the last
    /// stance leg and the swing leg, in lengths of the walker's leg; `lateral_bound` (in L) draws
    /// the environment's bounds.
    pub fn of_walker(walker: &Walker, lateral_bound: Option<f64>) -> Self {
        let l = walker.body.leg_length;
        let samples = walker.sample(8);
        let now = walker.state;
        let body = (now.position.x / l, now.position.y / l);
        let last = walker.stances.last();
        let stance = last.map(|st| (st.command.leg, (st.foot.x / l, st.foot.y / l)));
        let swing = match (last, samples.last()) {
            (Some(st), Some(s)) => {
                let leg = st.command.leg.other();
                let alpha = if leg == Leg::Left {
                    s.alpha_left
                } else {
                    s.alpha_right
                };
                let (sa, ca) = alpha.sin_cos();
                let dir = Vec2::new(leg.sign() * sa, -ca).rotated(now.heading);
                Some((leg, (body.0 + dir.x, body.1 + dir.y)))
            }
            _ => None,
        };
        WalkerScene {
            trail: samples.iter().map(|q| (q.x / l, q.y / l)).collect(),
            feet: walker
                .stances
                .iter()
                .map(|st| (st.foot.x / l, st.foot.y / l, st.command.leg))
                .collect(),
            body,
            heading: now.heading,
            stance,
            swing,
            lateral_bound,
        }
    }

    /// Draws the scene on a chart in lengths of L.
    pub fn draw<DB: DrawingBackend>(
        &self,
        chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    ) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        if let Some(b) = self.lateral_bound {
            let (y0, y1) = {
                let r = chart.y_range();
                (r.start, r.end)
            };
            for x in [-b, b] {
                chart
                    .draw_series(DashedLineSeries::new(
                        vec![(x, y0), (x, y1)],
                        plot::DASH.0,
                        plot::DASH.1,
                        MUTED.stroke_width(plot::THIN),
                    ))
                    .map_err(perr)?;
            }
        }
        // Only what lies in the window: plotters would pin the rest onto the axes.
        let (xr, yr) = (chart.x_range(), chart.y_range());
        let inside = |p: &(f64, f64)| xr.contains(&p.0) && yr.contains(&p.1);
        let mut run: Vec<(f64, f64)> = Vec::new();
        for p in self
            .trail
            .iter()
            .chain(std::iter::once(&(f64::NAN, f64::NAN)))
        {
            if inside(p) {
                run.push(*p);
            } else if !run.is_empty() {
                chart
                    .draw_series(LineSeries::new(
                        std::mem::take(&mut run),
                        MUTED.stroke_width(plot::LINE),
                    ))
                    .map_err(perr)?;
            }
        }
        chart
            .draw_series(
                self.feet
                    .iter()
                    .filter(|f| inside(&(f.0, f.1)))
                    .map(|&(x, y, leg)| {
                        Circle::new(
                            (x, y),
                            plot::MARKER - 1,
                            leg_colour(leg).stroke_width(plot::THIN),
                        )
                    }),
            )
            .map_err(perr)?;
        if let Some((leg, foot)) = self.stance {
            let c = leg_colour(leg);
            chart
                .draw_series(std::iter::once(PathElement::new(
                    vec![self.body, foot],
                    c.stroke_width(plot::HEAVY),
                )))
                .map_err(perr)?;
            chart
                .draw_series(std::iter::once(Circle::new(foot, plot::MARKER, c.filled())))
                .map_err(perr)?;
        }
        if let Some((leg, tip)) = self.swing {
            chart
                .draw_series(DashedLineSeries::new(
                    vec![self.body, tip],
                    plot::DASH.0,
                    plot::DASH.1,
                    leg_colour(leg).stroke_width(plot::LINE),
                ))
                .map_err(perr)?;
        }
        let head = Vec2::new(0.0, 0.35).rotated(self.heading);
        chart
            .draw_series(std::iter::once(Circle::new(
                self.body,
                plot::MARKER_LARGE,
                STABLE.filled(),
            )))
            .map_err(perr)?;
        chart
            .draw_series(std::iter::once(PathElement::new(
                vec![self.body, (self.body.0 + head.x, self.body.1 + head.y)],
                STABLE.stroke_width(plot::HEAVY),
            )))
            .map_err(perr)?;
        Ok(())
    }
}

/// One frame of the walker as a figure: the scene in a window of the given ranges.
pub struct WalkerFrame {
    /// The scene.
    pub scene: WalkerScene,
    /// Lateral range (L).
    pub x_range: (f64, f64),
    /// Forward range (L).
    pub y_range: (f64, f64),
    /// Caption.
    pub title: String,
    /// Size in pixels.
    pub size: (u32, u32),
}

impl WalkerFrame {
    /// A frame of `size` pixels following the scene: 8 leg lengths across (more if the lateral
    /// bounds need it), centred on `x = 0` when the scene has lateral bounds and on the body
    /// otherwise, with the body a quarter of the way down so that more of the path shows behind
    /// it than ahead.
    pub fn following(scene: WalkerScene, title: String, size: (u32, u32)) -> Self {
        let half = scene.lateral_bound.map_or(4.0, |b| (b + 1.0).max(4.0));
        let cx = if scene.lateral_bound.is_some() {
            0.0
        } else {
            scene.body.0
        };
        let height = 2.0 * half * f64::from(size.1.max(1)) / f64::from(size.0.max(1));
        let y_range = (scene.body.1 - 0.75 * height, scene.body.1 + 0.25 * height);
        WalkerFrame {
            scene,
            x_range: (cx - half, cx + half),
            y_range,
            title,
            size,
        }
    }
}

impl crate::Figure for WalkerFrame {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, plotters::coord::Shift>) -> Result<()>
    where
        DB::ErrorType: 'static,
    {
        let mut chart = ChartBuilder::on(root)
            .margin(plot::MARGIN)
            .caption(&self.title, plot::axis_font())
            .x_label_area_size(plot::X_AREA_SMALL)
            .y_label_area_size(plot::Y_AREA_SMALL)
            .build_cartesian_2d(
                plot::axis(self.x_range.0..self.x_range.1)?,
                plot::axis(self.y_range.0..self.y_range.1)?,
            )
            .map_err(perr)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_label_formatter(&plot::tick)
            .y_label_formatter(&plot::tick)
            .label_style(plot::small_font())
            .draw()
            .map_err(perr)?;
        self.scene.draw(&mut chart)
    }
    fn size(&self) -> (u32, u32) {
        self.size
    }
}
