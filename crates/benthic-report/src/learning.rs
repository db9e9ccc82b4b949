//! The files of a training run: `learning_curve.csv`, `evaluations.csv`, `paths.csv`,
//! `best_episode.csv`, `greedy_episode.csv` (columns in `StepRow`), `policy.json`,
//! `policy_final.json`, `config.toml`, `summary.json` and the learning figures.

use crate::paper::{count, data_files, Entry};
use crate::{save_figure, Result, Written};
use benthic_figures::learning::{
    learned_on_diagram, learned_on_paper_diagram, ControlsFigure, CurveFigure, PathsFigure,
};
use benthic_io::{write_csv, write_json, write_text};
use benthic_rl::gait::GaitKind;
use benthic_rl::train::TrainConfig;
use benthic_tasks::train::{Start, TrainResult};
use serde::Serialize;
use serde_json::json;
use std::path::Path;

/// Writes every output of a finished run into `out`; returns the files and a summary.
pub fn write_outputs(r: &TrainResult, out: &Path) -> Result<(Written, serde_json::Value)> {
    let (t, a) = (&r.trainer, &r.analysis);
    let seconds = Some(r.seconds);
    let mut w = Written::default();
    let curve_csv = out.join("learning_curve.csv");
    write_csv(&curve_csv, &t.curve)?;
    w.push(curve_csv);
    let eval_csv = out.join("evaluations.csv");
    let sample = benthic_rl::train::EvalRecord {
        episode: 0,
        reward: 0.0,
        steps: 0,
        distance: 0.0,
        mean_torque: 0.0,
        gait: GaitKind::NoLocomotion,
    };
    benthic_io::write_csv_or_header(&eval_csv, &t.evaluations, &sample)?;
    w.push(eval_csv);
    save_figure(
        &mut w,
        &CurveFigure::of(t),
        &out.join("learning_curve"),
        benthic_figures::style::SIZE,
    )?;
    // Paths of the first episode of each kind and of the best one.
    let mut path_rows = Vec::new();
    for (label, k, steps) in &a.episodes {
        for (i, s) in steps.iter().enumerate() {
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
    }
    let paths_csv = out.join("paths.csv");
    write_csv(&paths_csv, &path_rows)?;
    w.push(paths_csv);
    let (fig, size) = PathsFigure::of(a);
    save_figure(&mut w, &fig, &out.join("paths"), size)?;
    let mut summary = json!({
        "episodes": t.episode,
        "env_steps": t.env_steps,
        "seed": t.config.seed,
        "first_episode": t.first_seen.iter().map(|(k, e)| (k.name().to_string(), json!(e))).collect::<serde_json::Map<_, _>>(),
        "first_evaluation": t.first_seen_greedy.iter().map(|(k, e)| (k.name().to_string(), json!(e))).collect::<serde_json::Map<_, _>>(),
        "paper_first_episode": {
            "one-legged": count("episode_one_legged"),
            "two-legged": count("episode_two_legged"),
            "alternating-periodic": count("episode_alternating"),
        },
        "best_evaluation": t.best_greedy.as_ref().map(|(e, _)| json!(e)),
        "final_average": t.curve.last().map(|e| e.average),
    });
    if let Some(s) = seconds {
        // Wall time of this invocation (a resumed run counts only its own part).
        summary["seconds_this_invocation"] = json!(s);
    }
    if let (Some(best), Some(rows)) = (&t.best, &a.best) {
        let best_csv = out.join("best_episode.csv");
        write_csv(&best_csv, rows.iter())?;
        w.push(best_csv);
        let last = rows.last().expect("an episode has a step");
        summary["best_training_episode"] = json!({
            "episode": best.episode, "reward": best.reward, "gait": best.gait.name(), "steps": rows.len(),
            "leg_switches": rows.windows(2).filter(|w| w[0].leg != w[1].leg).count(),
            "final_gamma": last.gamma, "final_v": last.v, "final_alpha0": last.alpha0,
            "final_omega": last.omega, "final_torque": last.torque,
        });
    }
    let grows = &a.greedy;
    let greedy_csv = out.join("greedy_episode.csv");
    write_csv(&greedy_csv, grows)?;
    w.push(greedy_csv);
    save_figure(
        &mut w,
        &ControlsFigure::of(a),
        &out.join("best_controls"),
        (900, 900),
    )?;
    match learned_on_diagram(a) {
        Some(fig) => save_figure(
            &mut w,
            &fig,
            &out.join("best_on_bifurcation"),
            benthic_figures::style::SIZE,
        )?,
        None => eprintln!(
            "warning: no bifurcation diagram at alpha0 = {}: {}",
            a.median_alpha0,
            a.diagram.as_ref().err().map_or("", |e| e.as_str())
        ),
    }
    // The paper's view: the same steps over the alpha0 = 2.25 diagram of Fig. 3.
    let (gmax, vmax) = a
        .diagram
        .as_ref()
        .map_or((1.2, 3.0), |(_, g, v)| (g.max(0.3), v.max(3.0)));
    let d225 = benthic_tasks::bifurcation::run(
        &benthic_tasks::bifurcation::BifurcationSettings::fig3(2.25, gmax),
    )?;
    save_figure(
        &mut w,
        &learned_on_paper_diagram(a, &d225, gmax, vmax),
        &out.join("best_on_fig3"),
        benthic_figures::style::SIZE,
    )?;
    let (evaluated_at, greedy_reward, greedy_gait, alpha) = (
        a.evaluated_at,
        a.greedy_reward,
        a.greedy_gait,
        a.median_alpha0,
    );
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
    summary["final_policy"] = json!({
        "reward": a.final_policy.0,
        "gait": a.final_policy.1.name(),
        "steps": a.final_policy.2,
    });
    let policy = out.join("policy.json");
    write_json(&policy, &t.best_policy())?;
    w.push(policy);
    let policy_final = out.join("policy_final.json");
    write_json(&policy_final, &t.policy())?;
    w.push(policy_final);
    let cfg = out.join("config.toml");
    write_text(
        &cfg,
        &toml::to_string(&t.config).map_err(|e| crate::ReportError::Read(e.to_string()))?,
    )?;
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

/// `benthic reproduce`: one training run (5000 episodes, or 200 with `quick`) and its figures.
pub fn entries(out: &Path, quick: bool) -> Result<Vec<Entry>> {
    let dir = out.join("rl");
    let c = TrainConfig {
        episodes: if quick { 200 } else { 5000 },
        ..TrainConfig::default()
    };
    let r = benthic_tasks::train::run(&c, &dir, Start::Fresh, &mut |_| {})?;
    let t = &r.trainer;
    let (w, summary) = write_outputs(&r, &dir)?;
    let rel = |p: &Path| p.strip_prefix(out).unwrap_or(p).to_path_buf();
    let img = |n: &str| rel(&dir.join(n));
    let data = data_files(out, &w);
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
        "{} episodes (seed {}), {} environment steps, one DDPG update per step; the greedy (noise-free) policy evaluated every {} episodes.\n\n| gait | first training episode (with exploration noise) | first greedy evaluation |\n|---|---|---|\n{firsts}\n\nPaper: one-legged by episode ~{}, two-legged by ~{}, alternating periodic by ~{}.\n\nSummary:\n\n```json\n{}\n```\n",
        t.episode,
        t.config.seed,
        t.env_steps,
        t.config.eval_every,
        count("episode_one_legged"),
        count("episode_two_legged"),
        count("episode_alternating"),
        serde_json::to_string_pretty(&summary)?
    );
    Ok(vec![
        Entry {
            title: "Fig. 5 / Fig. S3: learning progress of the DDPG agent".into(),
            paper: crate::paper::caption("fig5").into(),
            images: vec![img("learning_curve.png"), img("paths.png")],
            body,
            data: data.clone(),
        },
        Entry {
            title: "Fig. S4: control parameters of the learned policy".into(),
            paper: crate::paper::caption("figS4").into(),
            images: vec![img("best_controls.png")],
            body: "Torque T, frequency omega, placement angle alpha0 and leg l per step of one noise-free episode of the learned policy (the actor of the best greedy evaluation; greedy_episode.csv).".into(),
            data: data.clone(),
        },
        Entry {
            title: "Fig. 3 circles: the learned policy on the bifurcation diagram".into(),
            paper: crate::paper::caption("fig3-circles").into(),
            images: vec![img("best_on_fig3.png"), img("best_on_bifurcation.png")],
            body: "Each step of the learned policy's noise-free episode at (gamma = T/(omega^2 L^2 m), v = post-impact speed/(omega L)), as green circles (the paper's are black; here black is the stable branches). First over Fig. 3's alpha0 = 2.25 diagram, as the paper draws them; then over the diagram at the policy's own placement angle (the episode's median alpha0 over its second half, in the title). The learned alpha0 is larger than 2.25, so over Fig. 3's diagram the steps stand above its branches; over their own they gather just below the zero-cost fold SN0 (docs/learning.md).".into(),
            data,
        },
    ])
}

/// `benthic rollout --json`: every step, the total reward, how it ended, the gait.
pub fn rollout_json(r: &benthic_tasks::rollout::RolloutResult) -> serde_json::Value {
    json!({
        "steps": r.rows,
        "total_reward": r.total_reward,
        "terminated": r.terminated,
        "truncated": r.truncated,
        "gait": r.gait.name(),
        "target_speed": r.env.target_speed,
    })
}
