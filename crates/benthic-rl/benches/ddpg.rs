//! Speed of the pieces of one DDPG environment step at the paper's size (400/300, batch 64):
//! a whole training step (act + env step + one update), the update alone, and its parts.
use benthic_rl::ddpg::{Agent, AgentConfig};
use benthic_rl::env::{Env, EnvConfig};
use benthic_rl::mlp::{Adam, Mlp, Output, Shape, Workspace};
use benthic_rl::train::{TrainConfig, Trainer};
use criterion::{criterion_group, criterion_main, Criterion};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("ddpg_400_300_batch64");
    g.warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(4))
        .sample_size(20);
    let mut rng = ChaCha8Rng::seed_from_u64(0);
    // A full agent with a full buffer.
    let mut agent = Agent::new(AgentConfig::default(), 4, 4, &mut rng).unwrap();
    for _ in 0..10_000 {
        let s: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        let a: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        agent.remember(&s, &a, rng.random_range(-1.0..1.0), &s, false);
    }
    g.bench_function("update", |b| b.iter(|| black_box(agent.update(&mut rng))));
    let mut env = Env::new(EnvConfig::default()).unwrap();
    env.reset(None);
    let mut act = [0.0; 4];
    g.bench_function("act_plus_env_step", |b| {
        b.iter(|| {
            let obs = env.observation();
            agent.explore(&obs, &mut rng, &mut act);
            if env
                .step(&act)
                .map(|r| r.terminated || r.truncated)
                .unwrap_or(true)
            {
                env.reset(None);
            }
        })
    });
    // Training episodes end to end (per episode; divide by the steps per episode).
    let mut t = Trainer::new(TrainConfig::default()).unwrap();
    for _ in 0..20 {
        t.run_episode().unwrap();
    }
    g.bench_function("train_episode", |b| {
        b.iter(|| black_box(t.run_episode().unwrap()))
    });
    let steps: usize = t.curve.iter().rev().take(50).map(|e| e.steps).sum();
    eprintln!(
        "mean steps per episode over the last {} episodes: {:.2}",
        t.curve.len().min(50),
        steps as f64 / t.curve.len().min(50) as f64
    );
    // Parts: critic forward, backward, Adam, soft update.
    let shape = Shape {
        sizes: vec![8, 400, 300, 1],
        output: Output::Identity,
    };
    let critic = Mlp::<f32>::new(shape.clone(), &mut rng);
    let mut target = critic.clone();
    let x: Vec<f32> = (0..64 * 8).map(|_| rng.random_range(-1.0..1.0)).collect();
    let d: Vec<f32> = (0..64).map(|_| rng.random_range(-1.0..1.0)).collect();
    let mut ws = Workspace::new(&shape, 64);
    let mut grad = vec![0f32; critic.params.len()];
    g.bench_function("critic_forward", |b| {
        b.iter(|| black_box(critic.forward(&x, 64, &mut ws)[0]))
    });
    g.bench_function("critic_backward", |b| {
        b.iter(|| {
            critic.backward(&x, 64, &mut ws, &d, Some(&mut grad), false);
        })
    });
    let mut adam = Adam::<f32>::new(critic.params.len(), 1e-3, 0.9, 0.999, 1e-8, 1e-4);
    let mut p = critic.params.clone();
    g.bench_function("critic_adam", |b| b.iter(|| adam.step(&mut p, &grad)));
    g.bench_function("critic_soft_update", |b| {
        b.iter(|| target.soft_update(&critic, 1e-3))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
