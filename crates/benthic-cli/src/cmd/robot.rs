//! `benthic robot`: the robot experiment of Fig. 6 on the simulated rig (`benthic-robot`).

use super::input_error;
use crate::output::{print_json, report, Bar};
use anyhow::Result;
use benthic_tasks::robot::{self as task, RobotSettings};
use std::path::PathBuf;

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
pub fn config_of(a: &Args) -> Result<RobotSettings> {
    let mut c = match &a.config {
        Some(p) => {
            let text = benthic_io::read_text(p)
                .map_err(|e| input_error(format!("cannot read config {}: {e}", p.display())))?;
            // Validated below, with the options applied: a file may be refused only as run.
            RobotSettings::parse_toml(&text)?
        }
        None => RobotSettings::default(),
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

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let c = config_of(a)?;
    let r = task::run_with(&c, &Bar::new("robot"))?;
    let e = &r.experiment;
    super::output_folder(&a.out)?;
    let w = benthic_report::robot::write_outputs(&r, &a.out)?;
    if a.json {
        let mut v = benthic_report::robot::summary_json(e);
        v["files"] = serde_json::json!(w);
        print_json(&v)?;
    } else {
        crate::outln!(
            "robot rig: alpha0 = {}, {} trials x {} transitions, back-EMF {}",
            c.body.alpha_touchdown,
            c.protocol.trials,
            c.protocol.steps,
            if c.motor.back_emf { "on" } else { "off" }
        );
        crate::outln!("  gamma   start    n  mean v   sd      model   applied-gamma  slip/step  V");
        for s in &e.summaries {
            crate::outln!(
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
        report(&w);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::Parser;

    /// The options apply before the file is validated: a file that is too much work with its own
    /// trials is accepted with fewer (`--trials`), and refused by name without them.
    #[test]
    fn options_override_the_file_before_it_is_validated() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("rig.toml");
        std::fs::write(&p, "[protocol]\nsteps = 10000\ntrials = 5\n").unwrap();
        let args = |extra: &[&str]| {
            let mut v = vec![
                "benthic",
                "robot",
                "--config",
                p.to_str().unwrap(),
                "--out",
                "x",
            ];
            v.extend_from_slice(extra);
            match crate::Cli::try_parse_from(v).unwrap().command {
                crate::Command::Robot(a) => a,
                _ => unreachable!(),
            }
        };
        let e = config_of(&args(&[])).unwrap_err().to_string();
        assert!(e.contains("leg transitions: at most 1e6"), "{e}");
        let c = config_of(&args(&["--trials", "1"])).unwrap();
        assert_eq!((c.protocol.trials, c.protocol.steps), (1, 10_000));
    }
}
