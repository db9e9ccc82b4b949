//! `benthic train`: DDPG on the paper's stepping environment (Fig. 5, S3, S4, the circles of Fig. 3).

use super::reproduce::Entry;
use super::{check_range, input_error};
use crate::files::{write_csv, write_json, write_text, ReportWritten, Written};
use crate::plot::{self, perr, Figure, ACCENT, MUTED, PALETTE, STABLE};
use anyhow::{Context, Result};
use benthic_analysis::diagram::{bifurcation_diagram, DiagramSettings};
use benthic_figures::bifurcation::DiagramFigure;
use benthic_model::engine::Leg;
use benthic_model::map::StepMap;
use benthic_rl::env::StepResult;
use benthic_rl::gait::GaitKind;
use benthic_rl::train::{replay, KeptEpisode, TrainConfig, Trainer};
use indicatif::{ProgressBar, ProgressStyle};
use plotters::coord::Shift;
use plotters::prelude::*;
use serde::Serialize;
use serde_json::json;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Trains a DDPG agent to walk; writes the learning curve, paths, controls, policy and checkpoints.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic train --out out/train\n  benthic train --config rl.toml --seed 3 --episodes 1000 --out out/train3\n  benthic train --resume --out out/train3   (continues from out/train3/checkpoint.bin)"
)]
pub struct Args {
    /// TOML settings (top level: seed, episodes, checkpoint_every, average_window; sections
    /// [env], [agent], [gait]); defaults are the paper's.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Seed (overrides the config).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Episodes (overrides the config; paper: 5000).
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Continue from DIR/checkpoint.bin (the settings are the checkpoint's; --episodes may extend).
    #[arg(long)]
    pub resume: bool,
    /// Output folder.
    #[arg(long, default_value = "out/train")]
    pub out: PathBuf,
}

/// Reads the settings of the arguments.
pub fn config(a: &Args) -> Result<TrainConfig> {
    let mut c = match &a.config {
        Some(p) => {
            let text = std::fs::read_to_string(p)
                .map_err(|e| input_error(format!("cannot read config {}: {e}", p.display())))?;
            toml::from_str::<TrainConfig>(&text).map_err(|e| {
                input_error(format!("invalid config {}: {}", p.display(), e.message()))
            })?
        }
        None => TrainConfig::default(),
    };
    if let Some(s) = a.seed {
        c.seed = s;
    }
    if let Some(n) = a.episodes {
        check_range("episodes", n as f64, 1.0, 1e7)?;
        c.episodes = n;
    }
    c.validate().map_err(|e| input_error(e.to_string()))?;
    Ok(c)
}

/// Runs (or resumes) the training with a progress bar.
pub fn train(c: TrainConfig, out: &Path, resume: bool, episodes: Option<usize>) -> Result<Trainer> {
    let ck = out.join("checkpoint.bin");
    let mut t = if resume {
        let mut t = Trainer::load(&ck).map_err(|e| input_error(format!("cannot resume: {e}")))?;
        if let Some(n) = episodes {
            t.config.episodes = n.max(t.episode);
        }
        eprintln!("resuming at episode {} of {}", t.episode, t.config.episodes);
        t
    } else {
        Trainer::new(c).map_err(|e| input_error(e.to_string()))?
    };
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    let total = t.config.episodes as u64;
    let pb = ProgressBar::new(total);
    pb.set_style(
        ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:30} episode {pos}/{len} {msg} (left {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    pb.set_position(t.episode as u64);
    let started = Instant::now();
    let steps0 = t.env_steps;
    t.run(Some(&ck), |rec, tr| {
        let rate = (tr.env_steps - steps0) as f64 / started.elapsed().as_secs_f64().max(1e-9);
        pb.set_position(rec.episode as u64);
        pb.set_message(format!(
            "reward {:8.2} avg {:8.2} {:6.0} steps/s {}",
            rec.reward,
            rec.average,
            rate,
            rec.gait.name()
        ));
    })?;
    pb.finish_and_clear();
    let secs = started.elapsed().as_secs_f64();
    eprintln!(
        "{} episodes, {} env steps in {:.1} s ({:.0} steps/s with one update each)",
        t.episode,
        t.env_steps - steps0,
        secs,
        (t.env_steps - steps0) as f64 / secs.max(1e-9)
    );
    Ok(t)
}

/// A row of `best_episode.csv` / a rollout.
#[derive(Serialize, Clone)]
pub struct StepRow {
    /// Step (from 1).
    pub step: usize,
    /// Leg, -1 left, +1 right.
    pub leg: i32,
    /// Torque T (m L^2 / time^2).
    pub torque: f64,
    /// Frequency omega (1 / time).
    pub omega: f64,
    /// Placement angle (rad).
    pub alpha0: f64,
    /// Nondimensional torque T / (omega^2 L^2 m).
    pub gamma: f64,
    /// Post-impact speed / (omega L).
    pub v: f64,
    /// Centre of mass at the end of the step (L).
    pub x: f64,
    /// Forward position (L).
    pub y: f64,
    /// Velocity (L / time).
    pub vx: f64,
    /// Forward velocity (L / time).
    pub vy: f64,
    /// Foot (L).
    pub foot_x: f64,
    /// Foot (L).
    pub foot_y: f64,
    /// Reward of the step.
    pub reward: f64,
}

/// The rows of a replayed episode.
pub fn step_rows(steps: &[StepResult]) -> Vec<StepRow> {
    steps
        .iter()
        .enumerate()
        .map(|(i, r)| {
            let c = r.stance.command;
            StepRow {
                step: i + 1,
                leg: c.leg.sign() as i32,
                torque: c.torque,
                omega: c.frequency,
                alpha0: c.alpha0,
                gamma: c.torque / (c.frequency * c.frequency),
                v: r.stance.w_start / c.frequency,
                x: r.obs[0],
                y: r.obs[1],
                vx: r.obs[2],
                vy: r.obs[3],
                foot_x: r.stance.foot.x,
                foot_y: r.stance.foot.y,
                reward: r.reward,
            }
        })
        .collect()
}

/// Learning curve (Fig. 5, S3): episode reward (grey) and running average (black).
struct CurveFigure {
    points: Vec<(f64, f64, f64)>,
    /// Greedy evaluations: (episode, reward).
    greedy: Vec<(f64, f64)>,
    firsts: Vec<(String, f64)>,
    window: usize,
}

impl Figure for CurveFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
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

/// One inset: its label, the centre-of-mass path and the footfalls.
type PathPanel = (String, Vec<(f64, f64)>, Vec<(f64, f64, Leg)>);

/// A control parameter of a step, for Fig. S4.
type StepField = fn(&StepRow) -> f64;

/// Centre-of-mass paths with footfalls (the insets of Fig. 5), one panel per episode.
struct PathsFigure {
    panels: Vec<PathPanel>,
}

impl Figure for PathsFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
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
struct ControlsFigure {
    rows: Vec<StepRow>,
    title: String,
}

impl Figure for ControlsFigure {
    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> benthic_figures::Result<()>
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

fn panel(env: &benthic_rl::env::EnvConfig, k: &KeptEpisode, label: &str) -> Result<PathPanel> {
    let steps = replay(env, &k.commands)?;
    let mut w = benthic_model::engine::Walker::new(
        benthic_model::engine::Body::unit(1.0)?,
        benthic_model::engine::BodyState::at_rest(),
    );
    w.stances = steps.iter().map(|s| s.stance).collect();
    let path: Vec<(f64, f64)> = w.sample(16).iter().map(|s| (s.x, s.y)).collect();
    let feet = steps
        .iter()
        .map(|s| (s.stance.foot.x, s.stance.foot.y, s.stance.command.leg))
        .collect();
    Ok((
        format!("{label}: ep. {} ({:.1})", k.episode, k.reward),
        path,
        feet,
    ))
}

/// Writes every output of a finished run into `out`; returns the files and a summary.
pub fn write_outputs(
    t: &Trainer,
    out: &Path,
    seconds: Option<f64>,
) -> Result<(Written, serde_json::Value)> {
    let mut w = Written::default();
    // The learned policy without exploration noise: the best evaluated actor (the final one is
    // saved beside it). Its episode is the paper's "optimized policy" of Fig. 3 and Fig. S4.
    let greedy = t.best_policy().rollout()?;
    let curve_csv = out.join("learning_curve.csv");
    write_csv(&curve_csv, &t.curve)?;
    w.push(curve_csv);
    let eval_csv = out.join("evaluations.csv");
    write_csv(&eval_csv, &t.evaluations)?;
    w.push(eval_csv);
    let firsts: Vec<(String, f64)> = GaitKind::ALL
        .iter()
        .filter_map(|k| {
            t.first_seen
                .get(k)
                .map(|&e| (k.name().to_string(), e as f64))
        })
        .collect();
    w.extend(plot::save(
        &CurveFigure {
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
            firsts,
            window: t.config.average_window,
        },
        &out.join("learning_curve"),
        plot::SIZE,
    )?);
    // Paths of the first episode of each kind and of the best one.
    let mut panels = Vec::new();
    let mut path_rows = Vec::new();
    let mut chosen: Vec<(String, &KeptEpisode)> = t
        .kept
        .iter()
        .map(|k| (k.gait.name().to_string(), k))
        .collect();
    if let Some(b) = &t.best {
        chosen.push(("best".into(), b));
    }
    let learned = KeptEpisode {
        episode: t.best_greedy.as_ref().map_or(t.episode, |(e, _)| e.episode),
        reward: t.best_greedy.as_ref().map_or(f64::NAN, |(e, _)| e.reward),
        gait: t
            .best_greedy
            .as_ref()
            .map_or(GaitKind::NoLocomotion, |(e, _)| e.gait),
        commands: greedy.iter().map(|s| s.stance.command).collect(),
    };
    chosen.push(("learned policy".into(), &learned));
    for (label, k) in &chosen {
        let p = panel(&t.config.env, k, label)?;
        for (i, s) in replay(&t.config.env, &k.commands)?.iter().enumerate() {
            path_rows.push(PathRow {
                label: label.clone(),
                episode: k.episode,
                step: i + 1,
                leg: s.stance.command.leg.sign() as i32,
                foot_x: s.stance.foot.x,
                foot_y: s.stance.foot.y,
                x: s.obs[0],
                y: s.obs[1],
            });
        }
        panels.push(p);
    }
    let paths_csv = out.join("paths.csv");
    write_csv(&paths_csv, &path_rows)?;
    w.push(paths_csv);
    w.extend(plot::save(
        &PathsFigure { panels },
        &out.join("paths"),
        (300 * chosen.len().max(1) as u32, 640),
    )?);
    let mut summary = json!({
        "episodes": t.episode,
        "env_steps": t.env_steps,
        "seed": t.config.seed,
        "first_episode": t.first_seen.iter().map(|(k, e)| (k.name().to_string(), json!(e))).collect::<serde_json::Map<_, _>>(),
        "first_evaluation": t.first_seen_greedy.iter().map(|(k, e)| (k.name().to_string(), json!(e))).collect::<serde_json::Map<_, _>>(),
        "paper_first_episode": {"one-legged": 4, "two-legged": 200, "alternating-periodic": 600},
        "best_evaluation": t.best_greedy.as_ref().map(|(e, _)| json!(e)),
        "final_average": t.curve.last().map(|e| e.average),
    });
    if let Some(s) = seconds {
        // Wall time of this invocation (a resumed run counts only its own part).
        summary["seconds_this_invocation"] = json!(s);
    }
    if let Some(best) = &t.best {
        let rows = step_rows(&replay(&t.config.env, &best.commands)?);
        let best_csv = out.join("best_episode.csv");
        write_csv(&best_csv, &rows)?;
        w.push(best_csv);
        let last = rows.last().expect("an episode has a step");
        summary["best_training_episode"] = json!({
            "episode": best.episode, "reward": best.reward, "gait": best.gait.name(), "steps": rows.len(),
            "leg_switches": rows.windows(2).filter(|w| w[0].leg != w[1].leg).count(),
            "final_gamma": last.gamma, "final_v": last.v, "final_alpha0": last.alpha0,
            "final_omega": last.omega, "final_torque": last.torque,
        });
    }
    let grows = step_rows(&greedy);
    let greedy_csv = out.join("greedy_episode.csv");
    write_csv(&greedy_csv, &grows)?;
    w.push(greedy_csv);
    let gsum: Vec<benthic_rl::gait::StepSummary> = greedy
        .iter()
        .map(|s| benthic_rl::gait::StepSummary::of(&s.stance))
        .collect();
    let greedy_gait = benthic_rl::gait::classify(&gsum, &t.config.gait);
    let greedy_reward: f64 = grows.iter().map(|r| r.reward).sum();
    let evaluated_at = t.best_greedy.as_ref().map_or(t.episode, |(e, _)| e.episode);
    w.extend(plot::save(
        &ControlsFigure {
            rows: grows.clone(),
            title: format!(
                "learned policy (best evaluation, episode {evaluated_at}): reward {greedy_reward:.2}, {}",
                greedy_gait.name()
            ),
        },
        &out.join("best_controls"),
        (900, 900),
    )?);
    // Its path in (gamma, v) on the bifurcation diagram at its median placement angle.
    let tail = &grows[grows.len() / 2..];
    let mut alphas: Vec<f64> = tail.iter().map(|r| r.alpha0).collect();
    alphas.sort_by(f64::total_cmp);
    let alpha = alphas[alphas.len() / 2].clamp(1.6, 3.1);
    let gmax = grows
        .iter()
        .map(|r| r.gamma)
        .fold(1.2f64, f64::max)
        .min(5.0);
    let vmax = grows.iter().map(|r| r.v).fold(3.0f64, f64::max).min(10.0);
    match StepMap::ideal(alpha, 0.0)
        .map_err(anyhow::Error::from)
        .and_then(|m| {
            Ok(bifurcation_diagram(
                &m,
                &DiagramSettings::gamma(gmax, vmax),
            )?)
        }) {
        Ok(d) => {
            let mut fig = DiagramFigure::new(&d, vmax);
            fig.x_range = (0.0, gmax);
            fig.title = format!("α0 = {alpha:.3} (median of the learned episode's second half)");
            fig.overlay = Some((
                format!("learned policy, episode {evaluated_at} (steps)"),
                grows.iter().map(|r| (r.gamma, r.v)).collect(),
            ));
            w.extend(plot::save(
                &fig,
                &out.join("best_on_bifurcation"),
                plot::SIZE,
            )?);
        }
        Err(e) => eprintln!("warning: no bifurcation diagram at alpha0 = {alpha}: {e:#}"),
    }
    let glast = grows.last().expect("an episode has a step");
    summary["greedy"] = json!({
        "evaluated_at_episode": evaluated_at,
        "reward": greedy_reward,
        "gait": greedy_gait.name(),
        "steps": grows.len(),
        "leg_switches": grows.windows(2).filter(|w| w[0].leg != w[1].leg).count(),
        "mean_torque": grows.iter().map(|r| r.torque).sum::<f64>() / grows.len() as f64,
        "final_gamma": glast.gamma, "final_v": glast.v, "final_alpha0": glast.alpha0,
        "final_omega": glast.omega, "final_torque": glast.torque,
        "median_alpha0_second_half": alpha,
        "zero_cost_v_at_median_alpha0": 2.0 * alpha - std::f64::consts::PI,
    });
    let final_greedy = t.policy().rollout()?;
    let fsum: Vec<benthic_rl::gait::StepSummary> = final_greedy
        .iter()
        .map(|s| benthic_rl::gait::StepSummary::of(&s.stance))
        .collect();
    summary["final_policy"] = json!({
        "reward": final_greedy.iter().map(|r| r.reward).sum::<f64>(),
        "gait": benthic_rl::gait::classify(&fsum, &t.config.gait).name(),
        "steps": final_greedy.len(),
    });
    let policy = out.join("policy.json");
    write_json(&policy, &t.best_policy())?;
    w.push(policy);
    let policy_final = out.join("policy_final.json");
    write_json(&policy_final, &t.policy())?;
    w.push(policy_final);
    let cfg = out.join("config.toml");
    write_text(&cfg, &toml::to_string(&t.config)?)?;
    w.push(cfg);
    let sj = out.join("summary.json");
    write_json(&sj, &summary)?;
    w.push(sj);
    Ok((w, summary))
}

#[derive(Serialize)]
struct PathRow {
    label: String,
    episode: usize,
    step: usize,
    leg: i32,
    foot_x: f64,
    foot_y: f64,
    x: f64,
    y: f64,
}

/// `benthic train`.
pub fn run(a: &Args) -> Result<()> {
    let c = config(a)?;
    let started = Instant::now();
    let t = train(c, &a.out, a.resume, a.episodes)?;
    let (w, summary) = write_outputs(&t, &a.out, Some(started.elapsed().as_secs_f64()))?;
    w.report();
    eprintln!("{}", serde_json::to_string_pretty(&summary)?);
    Ok(())
}

/// `benthic reproduce`: one training run (5000 episodes, or 200 with `quick`) and its figures.
pub fn reproduce_entries(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let dir = out.join("rl");
    let c = TrainConfig {
        episodes: if quick { 200 } else { 5000 },
        ..TrainConfig::default()
    };
    let started = Instant::now();
    let t = train(c, &dir, false, None)?;
    let (w, summary) = write_outputs(&t, &dir, Some(started.elapsed().as_secs_f64()))?;
    let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
    let img = |n: &str| rel(&dir.join(n));
    let data = super::reproduce::data_files(out, &w);
    let firsts = GaitKind::ALL
        .iter()
        .map(|k| {
            let first = |m: &std::collections::BTreeMap<GaitKind, usize>| {
                m.get(k).map_or("never".to_string(), |e| e.to_string())
            };
            format!(
                "| {} | {} | {} |",
                k.name(),
                first(&t.first_seen),
                first(&t.first_seen_greedy)
            )
        })
        .collect::<Vec<_>>()
        .join("\n");
    let body = format!(
        "{} episodes (seed {}), {} environment steps, one DDPG update per step; the greedy (noise-free) policy evaluated every {} episodes.\n\n| gait | first training episode (with exploration noise) | first greedy evaluation |\n|---|---|---|\n{firsts}\n\nPaper: one-legged by episode ~4, two-legged by ~200, alternating periodic by ~600.\n\nSummary:\n\n```json\n{}\n```\n",
        t.episode,
        t.config.seed,
        t.env_steps,
        t.config.eval_every,
        serde_json::to_string_pretty(&summary)?
    );
    Ok(vec![
        Entry {
            title: "Fig. 5 / Fig. S3: learning progress of the DDPG agent".into(),
            paper: "Training progress of one instance of the reinforcement learning agent for the little skate model with center of mass trajectories and footsteps at different episodes during learning.".into(),
            images: vec![img("learning_curve.png"), img("paths.png")],
            body,
            data: data.clone(),
        },
        Entry {
            title: "Fig. S4: control parameters of the learned policy".into(),
            paper: "Control parameters of best episode learned from the DDPG agent as a function of step number. This solution corresponds to RL path shown in Fig.3.".into(),
            images: vec![img("best_controls.png")],
            body: "Torque T, frequency omega, placement angle alpha0 and leg l per step of one noise-free episode of the learned policy (the actor of the best greedy evaluation; greedy_episode.csv).".into(),
            data: data.clone(),
        },
        Entry {
            title: "Fig. 3 circles: the learned policy on the bifurcation diagram".into(),
            paper: "Black circles show consecutive steps of the optimized reinforcement learning policy.".into(),
            images: vec![img("best_on_bifurcation.png")],
            body: "Each step of the learned policy's noise-free episode at (gamma = T/(omega^2 L^2 m), v = post-impact speed/(omega L)), on the diagram at the episode's median placement angle (second half).".into(),
            data,
        },
    ])
}
