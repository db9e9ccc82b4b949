//! `benthic robot`: the robot experiment of Fig. 6 on the simulated rig (`benthic-robot`).

use super::input_error;
use super::reproduce::Entry;
use crate::files::{print_json, write_csv, write_json, write_text, ReportWritten, Written};
use crate::plot::{self, perr, Figure, ACCENT, MUTED, STABLE, UNSTABLE};
use anyhow::{Context, Result};
use benthic_analysis::diagram::{bifurcation_diagram, DiagramSettings};
use benthic_figures::bifurcation::DiagramFigure;
use benthic_model::map::StepMap;
use benthic_robot::config::RigConfig;
use benthic_robot::protocol::{run_experiment, Experiment, Summary};
use benthic_robot::rig::{Rig, Start, Trial};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;
use serde_json::json;
use std::path::{Path, PathBuf};

/// The little skate's steady speeds (paper Discussion: v* in [1.1, 1.26]).
const SKATE_BAND: (f64, f64) = (1.1, 1.26);

/// Runs the robot protocol of Fig. 6C on the simulated rig and draws Fig. 6B/6C.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic robot --out out/robot\n  benthic robot --gammas 0.05,0.1,0.15,0.2 --trials 5 --seed 3 --out out/robot --json\n  benthic robot --config rig.toml --back-emf --out out/robot-emf\n\nThe TOML config has sections [body] [motor] [stops] [servo] [pads] [bearing] [camera] [noise] [protocol];\nsee the benthic-robot crate docs. Command-line options override it."
)]
pub struct Args {
    /// Rig and protocol configuration (TOML); defaults are the paper's robot.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Target nondimensional torques, comma-separated, each in [0, 2].
    #[arg(long, value_delimiter = ',')]
    pub gammas: Option<Vec<f64>>,
    /// Trials per gamma and start kind (1 to 10000; paper: 5).
    #[arg(long)]
    pub trials: Option<usize>,
    /// Master seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Drive the motors by voltage with back-EMF (the motor line) instead of as torque sources.
    #[arg(long)]
    pub back_emf: bool,
    /// Output folder.
    #[arg(long)]
    pub out: PathBuf,
    /// Print the per-gamma summary as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The configuration the arguments ask for.
pub fn config_of(a: &Args) -> Result<RigConfig> {
    let mut c = match &a.config {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| input_error(format!("cannot read config {}: {e}", p.display())))?;
            RigConfig::from_toml(&text)?
        }
        None => RigConfig::default(),
    };
    if let Some(g) = &a.gammas {
        c.protocol.gammas = g.clone();
    }
    if let Some(t) = a.trials {
        c.protocol.trials = t;
    }
    if let Some(s) = a.seed {
        c.protocol.seed = s;
    }
    if a.back_emf {
        c.motor.back_emf = true;
    }
    c.validate()?;
    Ok(c)
}

/// Runs the experiment with a progress bar.
pub fn experiment(c: &RigConfig) -> Result<Experiment> {
    let p = &c.protocol;
    let kinds = usize::from(p.rest) + usize::from(p.flying);
    let pb = ProgressBar::new((p.gammas.len() * kinds * p.trials) as u64);
    pb.set_style(
        ProgressStyle::with_template("{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} trials")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let e = run_experiment(c, &|| pb.inc(1))?;
    pb.finish_and_clear();
    Ok(e)
}

/// A row of `stances.csv`.
#[derive(Serialize)]
struct StanceRow {
    gamma: f64,
    start: &'static str,
    trial: usize,
    stance: usize,
    leg: &'static str,
    touchdown_time_s: f64,
    alpha_touchdown: f64,
    post_impact_speed: f64,
    gamma_applied: f64,
    motor_torque_nm: f64,
    swept_angle: f64,
    stop_hit: bool,
    pad_slipped: bool,
    slip_per_leg_length: f64,
}

/// A row of `summary.csv`.
#[derive(Serialize)]
struct SummaryRow {
    gamma: f64,
    start: &'static str,
    n: usize,
    mean: f64,
    sd: f64,
    model_mean: f64,
    applied_gamma: f64,
    slip_per_step: f64,
    mean_transition: f64,
    voltage: f64,
}

/// Writes CSV, JSON, config and both figures into `out`.
pub fn write_outputs(e: &Experiment, out: &Path) -> Result<Written> {
    let mut w = Written::default();
    let c = &e.rig.config;
    let f = out.join("trials.csv");
    write_csv(&f, &e.rows)?;
    w.push(f);
    let mut rows = Vec::new();
    let mut counter = std::collections::HashMap::new();
    for (g, t) in &e.trials {
        let key = (g.to_bits(), t.start.kind());
        let n = counter.entry(key).or_insert(0usize);
        for s in &t.stances {
            rows.push(StanceRow {
                gamma: *g,
                start: t.start.kind(),
                trial: *n,
                stance: s.index,
                leg: match s.leg {
                    benthic_model::engine::Leg::Left => "left",
                    benthic_model::engine::Leg::Right => "right",
                },
                touchdown_time_s: s.touchdown_time,
                alpha_touchdown: s.alpha_touchdown,
                post_impact_speed: s.post_impact_speed,
                gamma_applied: s.gamma,
                motor_torque_nm: s.motor_torque,
                swept_angle: s.swept_angle,
                stop_hit: s.stop_hit,
                pad_slipped: s.pad_slipped,
                slip_per_leg_length: s.slip / c.body.leg_length,
            });
        }
        *n += 1;
    }
    let f = out.join("stances.csv");
    write_csv(&f, rows)?;
    w.push(f);
    let f = out.join("summary.csv");
    write_csv(
        &f,
        e.summaries.iter().map(|s| SummaryRow {
            gamma: s.gamma,
            start: s.start,
            n: s.n,
            mean: s.mean,
            sd: s.sd,
            model_mean: s.model_mean,
            applied_gamma: s.applied_gamma,
            slip_per_step: s.slip_per_step,
            mean_transition: s.mean_transition,
            voltage: e.rig.voltage_for_gamma(s.gamma),
        }),
    )?;
    w.push(f);
    let f = out.join("summary.json");
    write_json(&f, &summary_json(e))?;
    w.push(f);
    let f = out.join("config.toml");
    write_text(&f, &c.to_toml())?;
    w.push(f);
    let fig = Fig6c::new(e)?;
    w.extend(plot::save(&fig, &out.join("fig6c"), (1100, 760))?);
    let fig = Fig6b::new(&e.rig)?;
    w.extend(plot::save(&fig, &out.join("fig6b"), (1100, 700))?);
    Ok(w)
}

fn summary_json(e: &Experiment) -> serde_json::Value {
    let c = &e.rig.config;
    json!({
        "alpha0": c.body.alpha_touchdown,
        "back_emf": c.motor.back_emf,
        "steps": c.protocol.steps,
        "trials": c.protocol.trials,
        "seed": c.protocol.seed,
        "units": {"speed": "v / (f L), f = switching frequency (Hz), L = leg length", "gamma": "T / (m f^2 L^2)", "voltage": "V"},
        "results": e.summaries.iter().map(|s| json!({
            "gamma": s.gamma,
            "start": s.start,
            "n": s.n,
            "mean": s.mean,
            "sd": s.sd,
            "model_mean": s.model_mean,
            "applied_gamma": s.applied_gamma,
            "slip_per_step": s.slip_per_step,
            "mean_transition": s.mean_transition,
            "voltage": e.rig.voltage_for_gamma(s.gamma),
        })).collect::<Vec<_>>(),
    })
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let c = config_of(a)?;
    let e = experiment(&c)?;
    let w = write_outputs(&e, &a.out).context("writing the robot outputs")?;
    if a.json {
        let mut v = summary_json(&e);
        v["files"] = json!(w);
        print_json(&v)?;
    } else {
        println!(
            "robot rig: alpha0 = {}, {} trials x {} transitions, back-EMF {}",
            c.body.alpha_touchdown,
            c.protocol.trials,
            c.protocol.steps,
            if c.motor.back_emf { "on" } else { "off" }
        );
        println!("  gamma   start    n  mean v   sd      model   applied-gamma  slip/step  V");
        for s in &e.summaries {
            println!(
                "  {:<7.3} {:<7} {:>2}  {:<7.3} {:<7.3} {:<7.3} {:<14.3} {:<10.4} {:.3}",
                s.gamma,
                s.start,
                s.n,
                s.mean,
                s.sd,
                s.model_mean,
                s.applied_gamma,
                s.slip_per_step,
                e.rig.voltage_for_gamma(s.gamma)
            );
        }
        w.report();
    }
    Ok(())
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
    /// Builds the figure (computes the diagram).
    pub fn new(e: &Experiment) -> Result<Self> {
        let c = &e.rig.config;
        let a0 = c.body.alpha_touchdown.min(std::f64::consts::PI - 1e-9);
        let gmax = c
            .protocol
            .gammas
            .iter()
            .copied()
            .fold(0.0, f64::max)
            .max(0.2)
            * 1.15;
        let d = bifurcation_diagram(
            &StepMap::ideal(a0, 0.0)?,
            &DiagramSettings::gamma(gmax, 3.0),
        )?;
        let mut base = DiagramFigure::new(&d, 3.0);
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
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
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
                [(x0, SKATE_BAND.0), (x1, SKATE_BAND.1)],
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
    /// Runs the two trials of the paper's Fig. 6B (gamma = 0.123 and 0.148 from rest).
    pub fn new(rig: &Rig) -> Result<Self> {
        let mut panels = Vec::new();
        for g in [0.123, 0.148] {
            let t = rig.run_trial(
                rig.voltage_for_gamma(g),
                Start::Rest,
                rig.config.protocol.steps,
                rig.config.protocol.seed,
            )?;
            panels.push((format!("γ = {g}, from rest"), t));
        }
        Ok(Fig6b {
            panels,
            leg_length: rig.config.body.leg_length,
        })
    }
}

impl Figure for Fig6b {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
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

fn table(e: &Experiment) -> String {
    let mut t = String::from("| gamma | V | from rest: mean ± sd | model (same starts) | flying: mean ± sd | model (same starts) | slip/step (L) |\n|---|---|---|---|---|---|---|\n");
    for &g in &e.rig.config.protocol.gammas {
        let get = |k: &str| e.summaries.iter().find(|s| s.gamma == g && s.start == k);
        let cell = |s: Option<&Summary>| match s {
            Some(s) => (
                format!("{:.3} ± {:.3}", s.mean, s.sd),
                format!("{:.3}", s.model_mean),
            ),
            None => ("".into(), "".into()),
        };
        let (r, rm) = cell(get("rest"));
        let (f, fm) = cell(get("flying"));
        let slip = get("flying")
            .or(get("rest"))
            .map(|s| s.slip_per_step)
            .unwrap_or(f64::NAN);
        t += &format!(
            "| {g} | {:.3} | {r} | {rm} | {f} | {fm} | {slip:.4} |\n",
            e.rig.voltage_for_gamma(g)
        );
    }
    t
}

/// Entries for `benthic reproduce`: Fig. 6C and 6B on the default rig, and Fig. 6C with the
/// motors driven by voltage through their back-EMF line.
pub fn reproduce_entries(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let folder = out.join("fig6-robot");
    let mut entries = Vec::new();
    for emf in [false, true] {
        let mut c = RigConfig::default();
        c.motor.back_emf = emf;
        if quick {
            c.protocol.trials = 3;
            c.protocol.gammas = vec![0.05, 0.1, 0.123, 0.148, 0.2];
        }
        let e = experiment(&c)?;
        let dir = if emf {
            folder.join("back-emf")
        } else {
            folder.clone()
        };
        let w = write_outputs(&e, &dir)?;
        let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
        let img = |name: &str| rel(&dir.join(name));
        let data = super::reproduce::data_files(out, &w);
        if !emf {
            entries.push(Entry {
                title: "Fig. 6C: robot speeds against gamma (simulated rig)".into(),
                paper: "Experimental fixed-point velocities as a function of nondimensional torque gamma. The shaded region is the range of observed little skate speeds. Insets show a selection of experimental trajectories of the center of mass (black line) as a function of dimensionless position with footsteps (circles). ... The observed locomotion speeds are low when started from rest for gamma < 0.13, but converge to the upper branch of the bifurcation diagram for gamma > 0.13.".into(),
                images: vec![img("fig6c.png")],
                body: format!("Rig defaults (torque-source motors, bearing, tilt, stops, pads, servo delay, camera noise); speeds after the 20th transition or the last in view.\n\n{}", table(&e)),
                data: data.clone(),
            });
            entries.push(Entry {
                title: "Fig. 6B: bottom view of two trials from rest (simulated rig)".into(),
                paper: "Bottom-up view of sequence of robot walking gait for two cases initialized from rest. The black line indicates the center of mass trajectory of the robot. Circles indicate closed leg contact points for corresponding picture. Scale bar 5cm. (gamma = 0.123 and gamma = 0.148)".into(),
                images: vec![img("fig6b.png")],
                body: String::new(),
                data: vec![],
            });
        } else {
            entries.push(Entry {
                title: "Fig. 6C with voltage-driven motors (back-EMF on)".into(),
                paper: "The parameter gamma was tuned by changing the leg torque exerted by the DC motors, which was controlled by adjusting the supplied voltage set by the motor controller.".into(),
                images: vec![img("fig6c.png")],
                body: format!("The same rig with the assumed 50:1 MP gearmotor driven by voltage (torque falls along its line with the leg speed): the leg becomes a speed source and the bistability is gone.\n\n{}", table(&e)),
                data,
            });
        }
    }
    Ok(entries)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduce_entries_write_what_they_list() {
        let dir = tempfile::tempdir().unwrap();
        let entries = reproduce_entries(dir.path(), true).unwrap();
        assert_eq!(entries.len(), 3);
        for e in &entries {
            for f in e.images.iter().chain(&e.data) {
                assert!(dir.path().join(f).exists(), "{}", f.display());
                assert!(f.is_relative());
            }
        }
        assert!(entries[0].body.contains("| 0.148 |"));
    }
}
