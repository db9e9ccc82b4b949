//! `benthic rollout`: replays a trained policy, or a CSV of physical actions, in the learning
//! environment, so runs of other implementations can be compared step by step.

use super::input_error;
use crate::output::print_json;
use anyhow::Result;
use benthic_rl::env::EnvConfig;
use benthic_tasks::rollout::{self as task, parse_actions, parse_policy, RolloutSettings};
use std::path::{Path, PathBuf};

/// Replays a policy (greedy, no noise) or a CSV of actions; prints every step.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic rollout --policy out/train/policy.json\n  benthic rollout --actions steps.csv --json\n\nThe actions CSV has a header and columns torque, omega, alpha0, leg (physical units: T in m L^2/time^2, omega in 1/time, alpha0 in rad, leg -1 left / +1 right)."
)]
pub struct Args {
    /// A policy written by `benthic train` (policy.json).
    #[arg(long, conflicts_with = "actions", required_unless_present = "actions")]
    pub policy: Option<PathBuf>,
    /// A CSV of actions (torque, omega, alpha0, leg).
    #[arg(long)]
    pub actions: Option<PathBuf>,
    /// Environment settings for --actions (a train config TOML; its [env] section is used).
    // A policy carries its own environment: a config beside it would be ignored.
    #[arg(long, requires = "actions", conflicts_with = "policy")]
    pub config: Option<PathBuf>,
    /// Print JSON (each step's x, y, vx, vy, reward and more) on stdout.
    #[arg(long)]
    pub json: bool,
}

fn read(what: &str, p: &Path) -> Result<String> {
    benthic_io::read_text(p)
        .map_err(|e| input_error(format!("cannot read {what} {}: {e}", p.display())))
}

impl TryFrom<&Args> for RolloutSettings {
    type Error = anyhow::Error;
    fn try_from(a: &Args) -> Result<Self> {
        if let Some(p) = &a.policy {
            let name = p.display().to_string();
            return Ok(RolloutSettings::Policy(parse_policy(
                &name,
                &read("policy", p)?,
            )?));
        }
        let path = a
            .actions
            .as_ref()
            .ok_or_else(|| input_error("give --policy or --actions"))?;
        let env = match &a.config {
            Some(c) => {
                super::train::config(&super::train::Args {
                    config: Some(c.clone()),
                    seed: None,
                    episodes: None,
                    algorithm: None,
                    resume: false,
                    out: PathBuf::new(),
                    json: false,
                })?
                .env
            }
            None => EnvConfig::default(),
        };
        let commands = parse_actions(&path.display().to_string(), &read("actions", path)?)?;
        if commands.len() > env.max_steps {
            crate::errln!(
                "note: {} actions, the episode ends after max_steps = {}",
                commands.len(),
                env.max_steps
            );
        }
        Ok(RolloutSettings::Actions { env, commands })
    }
}

/// `benthic rollout`.
pub fn run(a: &Args) -> Result<()> {
    let r = task::run(&RolloutSettings::try_from(a)?)?;
    let rows = &r.rows;
    if a.json {
        return print_json(&benthic_report::learning::rollout_json(&r));
    }
    crate::outln!(
        "{:>4} {:>3} {:>8} {:>9} {:>7} {:>9} {:>8} {:>9} {:>9} {:>9} {:>9} {:>9}",
        "step",
        "leg",
        "T",
        "omega",
        "alpha0",
        "gamma",
        "v",
        "x",
        "y",
        "vx",
        "vy",
        "reward"
    );
    for r in rows {
        crate::outln!(
            "{:>4} {:>3} {:>8.4} {:>9.3} {:>7.4} {:>9.5} {:>8.4} {:>9.4} {:>9.4} {:>9.4} {:>9.4} {:>9.4}",
            r.step, r.leg, r.torque, r.omega, r.alpha0, r.gamma, r.v, r.x, r.y, r.vx, r.vy, r.reward
        );
    }
    crate::outln!(
        "total reward {:.4}, {} steps, {}, gait {}",
        r.total_reward,
        rows.len(),
        if r.terminated {
            "left the lateral bound"
        } else if r.truncated {
            "reached max_steps"
        } else {
            "the actions ran out"
        },
        r.gait.name()
    );
    Ok(())
}
