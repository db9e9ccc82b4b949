//! Replaying a trained policy (greedy, no noise) or a list of physical actions in the learning
//! environment (docs/model.md section 5), so that runs of other implementations can be compared
//! step by step.

use crate::train::{step_rows, StepRow};
use crate::{input, Result};
use benthic_model::engine::{Leg, StepCommand};
use benthic_rl::env::{EnvConfig, StepResult};
use benthic_rl::gait::{classify, GaitKind, GaitRules, StepSummary};
use benthic_rl::train::{replay, Policy};
use serde::{Deserialize, Serialize};

/// What to replay.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum RolloutSettings {
    /// A policy written by `benthic train` (its own environment is used).
    Policy(Policy),
    /// Physical actions in an environment.
    Actions {
        /// The environment.
        env: EnvConfig,
        /// One command per step.
        commands: Vec<StepCommand>,
    },
}

/// A replayed episode.
pub struct RolloutResult {
    /// The environment it ran in.
    pub env: EnvConfig,
    /// Every step.
    pub steps: Vec<StepResult>,
    /// Every step as a table row.
    pub rows: Vec<StepRow>,
    /// The sum of the rewards.
    pub total_reward: f64,
    /// The episode's gait.
    pub gait: GaitKind,
    /// Whether it ended by leaving the lateral bound.
    pub terminated: bool,
    /// Whether it ended at `max_steps`.
    pub truncated: bool,
}

/// A policy from the text of a `policy.json`, checked against its environment.
pub fn parse_policy(name: &str, text: &str) -> Result<Policy> {
    let policy: Policy = benthic_io::settings::from_json(text)
        .map_err(|e| input(format!("invalid policy {name}: {e}")))?;
    // Its environment, and an actor that fits it (sizes, parameter count, finite values).
    policy
        .check()
        .map_err(|e| input(format!("invalid policy {name}: {e}")))?;
    Ok(policy)
}

/// A parser's message on one line: the values it quotes may hold line breaks.
fn one_line(e: &impl std::fmt::Display) -> String {
    e.to_string().replace('\n', "\\n").replace('\r', "\\r")
}

#[derive(Deserialize)]
struct ActionRow {
    torque: f64,
    omega: f64,
    alpha0: f64,
    leg: f64,
}

/// Actions from CSV text with the columns torque, omega, alpha0, leg (physical units: T in
/// m L^2/time^2, omega in 1/time, alpha0 in rad, leg -1 left / +1 right).
pub fn parse_actions(name: &str, text: &str) -> Result<Vec<StepCommand>> {
    let mut r = csv::ReaderBuilder::new()
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes());
    // A column the rows do not use (a misspelt `omgea`, a fifth value) is refused, not dropped.
    const COLUMNS: [&str; 4] = ["torque", "omega", "alpha0", "leg"];
    let headers = r
        .headers()
        .map_err(|e| input(format!("invalid actions {name}: {}", one_line(&e))))?;
    if let Some(h) = headers.iter().find(|h| !COLUMNS.contains(h)) {
        return Err(input(format!(
            "invalid actions {name}: unknown column {:?}: expected the columns {}",
            one_line(&h),
            COLUMNS.join(", ")
        )));
    }
    let mut out = Vec::new();
    for (i, row) in r.deserialize::<ActionRow>().enumerate() {
        let row = row.map_err(|e| {
            input(format!(
                "invalid actions {name} row {}: {} (expected columns torque, omega, alpha0, leg)",
                i + 1,
                one_line(&e)
            ))
        })?;
        for (field, v) in [
            ("torque", row.torque),
            ("omega", row.omega),
            ("alpha0", row.alpha0),
            ("leg", row.leg),
        ] {
            if !v.is_finite() {
                return Err(input(format!(
                    "invalid {field} = {} in {name} row {}: expected a finite number",
                    crate::show(v),
                    i + 1
                )));
            }
        }
        if row.leg != -1.0 && row.leg != 1.0 {
            return Err(input(format!(
                "invalid leg = {} in {name} row {}: expected -1 (left) or 1 (right)",
                crate::show(row.leg),
                i + 1
            )));
        }
        out.push(StepCommand {
            torque: row.torque,
            frequency: row.omega,
            alpha0: row.alpha0,
            leg: Leg::from_signum(row.leg),
        });
    }
    if out.is_empty() {
        return Err(input(format!("invalid actions {name}: no rows")));
    }
    Ok(out)
}

/// Replays the episode.
pub fn run(s: &RolloutSettings) -> Result<RolloutResult> {
    let (env, steps) = match s {
        RolloutSettings::Policy(p) => {
            p.env.validate().map_err(|e| input(e.to_string()))?;
            (
                p.env.clone(),
                p.rollout().map_err(|e| input(e.to_string()))?,
            )
        }
        RolloutSettings::Actions { env, commands } => {
            env.validate().map_err(|e| input(e.to_string()))?;
            (
                env.clone(),
                replay(env, commands).map_err(|e| input(e.to_string()))?,
            )
        }
    };
    let rows = step_rows(&steps);
    let total_reward = rows.iter().map(|r| r.reward).sum();
    let summaries: Vec<StepSummary> = steps.iter().map(|s| StepSummary::of(&s.stance)).collect();
    let gait = classify(&summaries, &GaitRules::default());
    let last = steps
        .last()
        .ok_or_else(|| input("the episode has no step"))?;
    let (terminated, truncated) = (last.terminated, last.truncated);
    Ok(RolloutResult {
        env,
        steps,
        rows,
        total_reward,
        gait,
        terminated,
        truncated,
    })
}

/// The bifurcation diagram an episode's steps are drawn on (the explorer's policy view): Fig. 3's
/// diagram at the episode's median placement angle, its gamma axis wide enough for every torque
/// the episode applied (at least Fig. 3's, at most the tasks' `GAMMA_MAX`). Returns the angle and
/// the diagram.
pub fn episode_diagram(r: &RolloutResult) -> Result<(f64, benthic_analysis::diagram::Diagram)> {
    use crate::bifurcation::{BifurcationSettings, DEFAULT_GAMMA_MAX};
    let mut alphas: Vec<f64> = r.rows.iter().map(|s| s.alpha0).collect();
    if alphas.is_empty() {
        return Err(input("the episode has no step"));
    }
    alphas.sort_by(f64::total_cmp);
    let alpha0 = alphas[alphas.len() / 2];
    let gamma_max = r
        .rows
        .iter()
        .map(|s| s.gamma)
        .fold(DEFAULT_GAMMA_MAX, f64::max)
        .min(crate::map::GAMMA_MAX);
    let d = crate::bifurcation::run(&BifurcationSettings::fig3(alpha0, gamma_max))?;
    Ok((alpha0, d))
}
