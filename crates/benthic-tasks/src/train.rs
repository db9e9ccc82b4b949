//! Learning the gait (paper Fig. 5, S3, S4 and the circles of Fig. 3): DDPG on the stepping
//! environment of docs/model.md section 5, resumable from its checkpoint, and what the figures and
//! files show of a finished run (the learned policy's noise-free episode, the kept episodes, the
//! learned steps on the bifurcation diagram at the policy's own placement angle).

use crate::{input, Result};
use benthic_analysis::diagram::{bifurcation_diagram, Diagram, DiagramSettings};
use benthic_model::engine::Leg;
use benthic_model::map::StepMap;
use benthic_rl::env::StepResult;
use benthic_rl::gait::{classify, GaitKind, StepSummary};
pub use benthic_rl::train::TrainConfig as TrainSettings;
use benthic_rl::train::{replay, KeptEpisode, Trainer};
use serde::Serialize;
use std::path::Path;
use std::time::Instant;

/// How a run starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Start {
    /// From the settings, afresh.
    Fresh,
    /// From `checkpoint.bin` in the output folder, optionally extended to this many episodes.
    Resume(Option<usize>),
}

/// What a progress report of one episode says.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct EpisodeProgress {
    /// Episodes done.
    pub episode: usize,
    /// Episodes in the run.
    pub episodes: usize,
    /// The episode's reward.
    pub reward: f64,
    /// The running average of the rewards.
    pub average: f64,
    /// The episode's gait.
    pub gait: GaitKind,
    /// Environment steps per second in this invocation.
    pub steps_per_second: f64,
}

/// A finished (or resumed and finished) run.
pub struct TrainResult {
    /// The trainer: curve, evaluations, kept episodes, policies.
    pub trainer: Trainer,
    /// Wall time of this invocation (s); a resumed run counts only its own part.
    pub seconds: f64,
    /// Environment steps of this invocation.
    pub env_steps: u64,
    /// What the figures and files show of it.
    pub analysis: TrainAnalysis,
}

/// The path of one episode for the insets of Fig. 5: `(label, centre of mass, footfalls)`.
pub type PathPanel = (String, Vec<(f64, f64)>, Vec<(f64, f64, Leg)>);

/// What a run's figures and files show, computed once from the trainer.
pub struct TrainAnalysis {
    /// The learned policy's noise-free episode (the best-evaluated actor): the paper's
    /// "optimized policy" of Fig. 3 and Fig. S4.
    pub greedy: Vec<StepRow>,
    /// Its gait.
    pub greedy_gait: GaitKind,
    /// Its reward.
    pub greedy_reward: f64,
    /// The episode whose evaluation kept that actor.
    pub evaluated_at: usize,
    /// The best training episode replayed, if any.
    pub best: Option<Vec<StepRow>>,
    /// The kept episodes (first of each gait, the best one, the learned policy) as replayed steps.
    pub episodes: Vec<(String, KeptEpisode, Vec<StepResult>)>,
    /// Their paths for the insets.
    pub panels: Vec<PathPanel>,
    /// The median placement angle of the second half of the learned episode.
    pub median_alpha0: f64,
    /// The diagram at that angle, with the torque and speed ranges of the learned steps.
    pub diagram: std::result::Result<(Diagram, f64, f64), String>,
    /// The final actor's noise-free episode: reward, gait, steps.
    pub final_policy: (f64, GaitKind, usize),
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

/// Trains (or resumes) into `out`, reporting every episode.
pub fn run(
    settings: &TrainSettings,
    out: &Path,
    start: Start,
    on_episode: &mut dyn FnMut(&EpisodeProgress),
) -> Result<TrainResult> {
    let ck = out.join("checkpoint.bin");
    let mut t = match start {
        Start::Resume(episodes) => {
            let mut t = Trainer::load(&ck).map_err(|e| input(format!("cannot resume: {e}")))?;
            if let Some(n) = episodes {
                if n < t.episode {
                    return Err(input(format!(
                        "invalid episodes = {n} with resume: {} already holds {} episodes; give at least that many",
                        ck.display(),
                        t.episode
                    )));
                }
                t.config.episodes = n;
            }
            t
        }
        Start::Fresh => {
            settings.validate().map_err(|e| input(e.to_string()))?;
            Trainer::new(settings.clone()).map_err(|e| input(e.to_string()))?
        }
    };
    std::fs::create_dir_all(out)
        .map_err(|e| input(format!("cannot create {}: {e}", out.display())))?;
    let started = Instant::now();
    let steps0 = t.env_steps;
    let episodes = t.config.episodes;
    t.run(Some(&ck), |rec, tr| {
        let rate = (tr.env_steps - steps0) as f64 / started.elapsed().as_secs_f64().max(1e-9);
        on_episode(&EpisodeProgress {
            episode: rec.episode,
            episodes,
            reward: rec.reward,
            average: rec.average,
            gait: rec.gait,
            steps_per_second: rate,
        });
    })?;
    let seconds = started.elapsed().as_secs_f64();
    let env_steps = (t.env_steps - steps0) as u64;
    let analysis = analyse(&t)?;
    Ok(TrainResult {
        trainer: t,
        seconds,
        env_steps,
        analysis,
    })
}

fn panel(k: &KeptEpisode, steps: &[StepResult], label: &str) -> Result<PathPanel> {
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
        format!("{label}: episode {}, reward {:.1}", k.episode, k.reward),
        path,
        feet,
    ))
}

/// What the figures and files of a run show.
pub fn analyse(t: &Trainer) -> Result<TrainAnalysis> {
    let env = &t.config.env;
    let greedy_steps = t.best_policy().rollout()?;
    let mut chosen: Vec<(String, KeptEpisode)> = t
        .kept
        .iter()
        .map(|k| (k.gait.name().to_string(), k.clone()))
        .collect();
    if let Some(b) = &t.best {
        chosen.push(("best".into(), b.clone()));
    }
    let learned = KeptEpisode {
        episode: t.best_greedy.as_ref().map_or(t.episode, |(e, _)| e.episode),
        reward: t.best_greedy.as_ref().map_or(f64::NAN, |(e, _)| e.reward),
        gait: t
            .best_greedy
            .as_ref()
            .map_or(GaitKind::NoLocomotion, |(e, _)| e.gait),
        commands: greedy_steps.iter().map(|s| s.stance.command).collect(),
    };
    chosen.push(("learned policy".into(), learned));
    let mut episodes = Vec::new();
    let mut panels = Vec::new();
    for (label, k) in chosen {
        let steps = replay(env, &k.commands)?;
        panels.push(panel(&k, &steps, &label)?);
        episodes.push((label, k, steps));
    }
    let best = match &t.best {
        Some(b) => Some(step_rows(&replay(env, &b.commands)?)),
        None => None,
    };
    let greedy = step_rows(&greedy_steps);
    let gsum: Vec<StepSummary> = greedy_steps
        .iter()
        .map(|s| StepSummary::of(&s.stance))
        .collect();
    let greedy_gait = classify(&gsum, &t.config.gait);
    let greedy_reward: f64 = greedy.iter().map(|r| r.reward).sum();
    let evaluated_at = t.best_greedy.as_ref().map_or(t.episode, |(e, _)| e.episode);
    // The learned steps in (gamma, v) at the policy's median placement angle.
    let tail = &greedy[greedy.len() / 2..];
    let mut alphas: Vec<f64> = tail.iter().map(|r| r.alpha0).collect();
    alphas.sort_by(f64::total_cmp);
    let median_alpha0 = alphas[alphas.len() / 2].clamp(1.6, 3.1);
    let gmax = greedy
        .iter()
        .map(|r| r.gamma)
        .fold(1.2f64, f64::max)
        .min(5.0);
    let vmax = greedy.iter().map(|r| r.v).fold(3.0f64, f64::max).min(10.0);
    let diagram = StepMap::ideal(median_alpha0, 0.0)
        .map_err(|e| e.to_string())
        .and_then(|m| {
            bifurcation_diagram(&m, &DiagramSettings::gamma(gmax, vmax)).map_err(|e| e.to_string())
        })
        .map(|d| (d, gmax, vmax));
    let final_steps = t.policy().rollout()?;
    let fsum: Vec<StepSummary> = final_steps
        .iter()
        .map(|s| StepSummary::of(&s.stance))
        .collect();
    let final_policy = (
        final_steps.iter().map(|r| r.reward).sum::<f64>(),
        classify(&fsum, &t.config.gait),
        final_steps.len(),
    );
    Ok(TrainAnalysis {
        greedy,
        greedy_gait,
        greedy_reward,
        evaluated_at,
        best,
        episodes,
        panels,
        median_alpha0,
        diagram,
        final_policy,
    })
}
