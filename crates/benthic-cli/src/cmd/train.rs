//! `benthic train`: DDPG (or TD3, SAC) on the paper's stepping environment (Fig. 5, S3, S4, the
//! circles of Fig. 3).

use super::input_error;
use crate::output::{print_json, report};
use anyhow::Result;
use benthic_tasks::train::{self as task, Start, TrainSettings};
use indicatif::{ProgressBar, ProgressStyle};
use std::path::PathBuf;

/// Trains an agent (DDPG, the paper's; or TD3, SAC) to walk; writes the learning curve, paths,
/// controls, policy and checkpoints.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic train --out out/train\n  benthic train --config rl.toml --seed 3 --episodes 1000 --out out/train3\n  benthic train --algorithm sac --out out/sac\n  benthic train --episodes 200 --out out/t200 --json\n  benthic train --resume --out out/train3   (continues from out/train3/checkpoint.bin)"
)]
pub struct Args {
    /// TOML settings (top level: seed, episodes, eval_every, checkpoint_every, average_window;
    /// sections [env], [agent], [gait]); defaults are the paper's.
    #[arg(long)]
    pub config: Option<PathBuf>,
    /// Seed (overrides the config).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Episodes (overrides the config; paper: 5000).
    #[arg(long)]
    pub episodes: Option<usize>,
    /// Learning algorithm: ddpg (the paper's), td3 or sac (overrides [agent] algorithm).
    #[arg(long)]
    pub algorithm: Option<String>,
    /// Continue from DIR/checkpoint.bin (the settings are the checkpoint's; --episodes may extend).
    #[arg(long)]
    pub resume: bool,
    /// Output folder.
    #[arg(long, default_value = "out/train")]
    pub out: PathBuf,
    /// Print the summary (as in DIR/summary.json, plus the files written) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Reads the settings of the arguments.
pub fn config(a: &Args) -> Result<TrainSettings> {
    let mut c = match &a.config {
        Some(p) => {
            let text = benthic_io::read_text(p)
                .map_err(|e| input_error(format!("cannot read config {}: {e}", p.display())))?;
            benthic_tasks::from_toml::<TrainSettings>(
                &format!("invalid config {}", p.display()),
                &text,
            )?
        }
        None => TrainSettings::default(),
    };
    if let Some(s) = a.seed {
        c.seed = s;
    }
    if let Some(n) = a.episodes {
        benthic_tasks::check_count("episodes", n, 1, 10_000_000)?;
        c.episodes = n;
    }
    if let Some(alg) = &a.algorithm {
        c.agent.algorithm = alg
            .parse()
            .map_err(|e: benthic_rl::RlError| input_error(e.to_string()))?;
    }
    c.validate().map_err(|e| input_error(e.to_string()))?;
    Ok(c)
}

/// `benthic train`.
pub fn run(a: &Args) -> Result<()> {
    let (c, start) = if a.resume {
        if a.config.is_some() || a.seed.is_some() || a.algorithm.is_some() {
            return Err(input_error(
                "invalid --config/--seed/--algorithm with --resume: a resumed run keeps the checkpoint's settings (only --episodes may extend it)",
            ));
        }
        (TrainSettings::default(), Start::Resume(a.episodes))
    } else {
        let c = config(a)?;
        super::output_folder(&a.out)?;
        (c, Start::Fresh)
    };
    let pb = ProgressBar::new(0);
    pb.set_style(
        ProgressStyle::with_template(
            "{spinner} [{elapsed_precise}] {bar:30} episode {pos}/{len} {msg} (left {eta})",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let r = task::run(&c, &a.out, start, &mut |p| {
        pb.set_length(p.episodes as u64);
        pb.set_position(p.episode as u64);
        pb.set_message(format!(
            "reward {:8.2} avg {:8.2} {:6.0} steps/s {}",
            p.reward,
            p.average,
            p.steps_per_second,
            p.gait.name()
        ));
    })?;
    pb.finish_and_clear();
    crate::errln!(
        "{} episodes, {} env steps in {:.1} s ({:.0} steps/s with one update each)",
        r.trainer.episode,
        r.env_steps,
        r.seconds,
        r.env_steps as f64 / r.seconds.max(1e-9)
    );
    let (w, mut summary) = benthic_report::learning::write_outputs(&r, &a.out)?;
    if a.json {
        summary["files"] = serde_json::json!(w);
        return print_json(&summary);
    }
    report(&w);
    print_summary(&summary, &a.out)
}

/// The summary's headlines for a reader (the whole of it is `DIR/summary.json`, or `--json`).
fn print_summary(s: &serde_json::Value, out: &std::path::Path) -> Result<()> {
    let firsts = |key: &str| {
        s[key].as_object().map_or("-".to_string(), |m| {
            // In the order they were first seen.
            let mut v: Vec<_> = m.iter().collect();
            v.sort_by_key(|(_, e)| e.as_u64());
            let v: Vec<String> = v.iter().map(|(k, e)| format!("{k} {e}")).collect();
            v.join(", ")
        })
    };
    let num = |v: &serde_json::Value| v.as_f64().map_or("-".to_string(), |x| format!("{x:.2}"));
    crate::outln!(
        "first episode of each gait: {} (paper: {})",
        firsts("first_episode"),
        firsts("paper_first_episode")
    );
    crate::outln!(
        "first greedy evaluation of each gait: {}",
        firsts("first_evaluation")
    );
    let g = &s["greedy"];
    crate::outln!(
        "best greedy policy (evaluated at episode {}): {}, reward {}, median alpha0 {} (zero-cost speed there {})",
        g["evaluated_at_episode"],
        g["gait"].as_str().unwrap_or("-"),
        num(&g["reward"]),
        num(&g["median_alpha0_second_half"]),
        num(&g["zero_cost_v_at_median_alpha0"])
    );
    let f = &s["final_policy"];
    crate::outln!(
        "final policy: {}, reward {}; final running average {}",
        f["gait"].as_str().unwrap_or("-"),
        num(&f["reward"]),
        num(&s["final_average"])
    );
    crate::outln!("the whole summary: {}", out.join("summary.json").display());
    Ok(())
}
