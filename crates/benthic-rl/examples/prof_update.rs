//! 2000 DDPG updates at the paper's size (400/300, batch 64, full buffer), for profilers:
//! `cargo build --release -p benthic-rl --example prof_update` then
//! `perf record -g target/release/examples/prof_update` (BENCHMARKS.md, benthic-rl).
use benthic_rl::ddpg::{Agent, AgentConfig};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn main() {
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    let mut agent = Agent::new(AgentConfig::default(), 4, 4, &mut rng).unwrap();
    for _ in 0..10_000 {
        let s: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let a: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        agent.remember(&s, &a, rng.random_range(-1.0..1.0), &s, false);
    }
    let t = std::time::Instant::now();
    for _ in 0..2000 {
        agent.update(&mut rng);
    }
    eprintln!("{:?} per update", t.elapsed() / 2000);
}
