//! Trains one run from a TOML config and prints its greedy evaluations in blocks, for trying
//! settings quickly: `cargo run --release -p benthic-rl --example study_config -- CONFIG.toml`.
use benthic_rl::gait::GaitKind;
use benthic_rl::train::{TrainConfig, Trainer};

fn main() {
    let path = std::env::args()
        .nth(1)
        .expect("usage: study_config CONFIG.toml");
    let text = std::fs::read_to_string(&path).expect("readable config");
    let config: TrainConfig = toml::from_str(&text).expect("valid config");
    let block = (config.episodes / 10).max(1);
    let mut t = Trainer::new(config).expect("valid config");
    let started = std::time::Instant::now();
    t.run(None, |_, _| {}).expect("run");
    for chunk in t.evaluations.chunks(block / t.config.eval_every.max(1)) {
        let mean = chunk.iter().map(|e| e.reward).sum::<f64>() / chunk.len() as f64;
        let best = chunk.iter().map(|e| e.reward).fold(f64::MIN, f64::max);
        let alt = chunk
            .iter()
            .filter(|e| e.gait == GaitKind::AlternatingPeriodic)
            .count();
        let torque = chunk.iter().map(|e| e.mean_torque).sum::<f64>() / chunk.len() as f64;
        println!(
            "episodes to {:5}: greedy reward mean {:7.2} best {:7.2}, alternating {:3}/{:3}, mean torque {:.3}",
            chunk.last().unwrap().episode,
            mean,
            best,
            alt,
            chunk.len(),
            torque
        );
    }
    println!(
        "first greedy: {:?}; best greedy {:?}; {} steps in {:.0} s",
        t.first_seen_greedy,
        t.best_greedy
            .as_ref()
            .map(|(e, _)| (e.episode, e.reward, e.gait)),
        t.env_steps,
        started.elapsed().as_secs_f64()
    );
}
