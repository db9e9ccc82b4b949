//! The training step against its floor, measured in the same run (BENCHMARKS.md, benthic-rl):
//! the core's single-thread sgemm rate on the 64 x 400 x 300 product (faer, `Par::Seq`, the
//! kernels the networks use), the floor of a DDPG step (the ten such products of an update at that
//! rate), and the time of a whole training step (act, environment step, one update) of DDPG, TD3
//! and SAC at the paper's size. It also times the product in the two other forms an update uses
//! (the delta to the layer below and the depth-64 weight gradient), and the ten products at their
//! own forms' rates, to say how much of the gap is the GEMMs' and how much the rest. TD3 and SAC
//! are given against the DDPG floor and against their own (their products an update at the same
//! rate).
//!
//! `cargo bench -p benthic-rl --bench floor` (`BENTHIC_BENCH_ROUNDS`, default 5). Times are the
//! thread's own CPU time (`/proc/thread-self/schedstat`, in ns), not wall time, so that on a
//! machine shared with other work the time another process holds the core is not counted (on
//! Linux; elsewhere wall time). The rounds interleave the GEMM and the training so that both see
//! the same conditions (caches, clock); the best round of each is reported, and the ratio of floor
//! to step. Last, the forward product on two threads (wall time), to say whether a second core
//! could carry part of the products.

use benthic_rl::ddpg::Algorithm;
use benthic_rl::train::{TrainConfig, Trainer};
use std::hint::black_box;
use std::time::{Duration, Instant};

const B: usize = 64;
const K: usize = 400;
const N: usize = 300;
/// The floating-point operations of one 64 x 400 x 300 product.
const GEMM_FLOP: f64 = 2.0 * (B * K * N) as f64;
/// The 64 x 400 x 300 products (the 400 -> 300 layer) of one DDPG update: the target actor and
/// target critic forward (2); the critic forward, weight gradient and delta to the layer below (3);
/// the actor forward (1); the critic forward and its delta for the actor's action gradient (2); the
/// actor's weight gradient and delta (2). The other layers have 4 or 8 inputs or 1 or 4 outputs.
const GEMMS_PER_DDPG_UPDATE: f64 = 10.0;
/// The same ten by [`Form`]: 5 forward (target actor, target critic, critic, actor, critic on the
/// actor's action), 3 deltas (critic, critic for the action gradient, actor) and 2 weight
/// gradients (critic, actor).
const GEMMS_BY_FORM: [f64; 3] = [5.0, 3.0, 2.0];

/// The 64 x 400 x 300 products of one update of `alg`, counted as for DDPG (`td3.rs`, `sac.rs`).
/// TD3: the target actor (1), both target critics (2), both critics' forward, weight gradient and
/// delta (6), and the actor's five products every `policy_delay`-th update. SAC: the actor on `s`
/// and on `s'` (2), both target critics (2), both critics' steps (6), both critics on the sampled
/// action and their deltas to it (4), the actor's weight gradient and delta (2).
fn gemms_per_update(alg: Algorithm, policy_delay: usize) -> f64 {
    match alg {
        Algorithm::Ddpg => GEMMS_PER_DDPG_UPDATE,
        Algorithm::Td3 => 9.0 + 5.0 / policy_delay as f64,
        Algorithm::Sac => 16.0,
    }
}

fn data(n: usize, seed: u32) -> Vec<f32> {
    (0..n)
        .map(|i| {
            (((i as u32).wrapping_mul(2654435761).wrapping_add(seed)) % 1000) as f32 / 1000.0 - 0.5
        })
        .collect()
}

/// This thread's CPU time (s), or wall time where the kernel does not say.
fn now() -> f64 {
    let cpu = std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| s.split_whitespace().next()?.parse::<u64>().ok());
    match cpu {
        Some(ns) => ns as f64 * 1e-9,
        None => {
            static START: std::sync::OnceLock<Instant> = std::sync::OnceLock::new();
            START.get_or_init(Instant::now).elapsed().as_secs_f64()
        }
    }
}

/// The three forms the 400 -> 300 layer's product takes in an update (`mlp.rs`; every matrix is
/// stored row-major): the forward pass `X W` (64 x 400 times 400 x 300), the delta to the layer
/// below `D W^T` (64 x 300 times 300 x 400) and the weight gradient `X^T D` (400 x 64 times 64 x 300,
/// depth 64). The same FLOPs; the floor is taken at the forward form's rate.
#[derive(Clone, Copy)]
enum Form {
    Forward,
    Delta,
    WeightGradient,
}

impl Form {
    const ALL: [Form; 3] = [Form::Forward, Form::Delta, Form::WeightGradient];
    fn name(self) -> &'static str {
        match self {
            Form::Forward => "forward X W",
            Form::Delta => "delta D W^T",
            Form::WeightGradient => "weight gradient X^T D",
        }
    }
}

/// Seconds per product of `form` run by `par`, over about `budget` of this thread's CPU time
/// (one thread) or of wall time (more: the other threads' time is not this thread's).
fn gemm_seconds(form: Form, budget: Duration, par: faer::Par) -> f64 {
    use faer::{MatMut, MatRef};
    let x = data(B * K, 1);
    let w = data(K * N, 2);
    let d = data(B * N, 3);
    let mut out = vec![0f32; K * N];
    let wall = Instant::now();
    let clock = || match par {
        faer::Par::Seq => now(),
        _ => wall.elapsed().as_secs_f64(),
    };
    let mut n = 0u32;
    let t = clock();
    while clock() - t < budget.as_secs_f64() {
        for _ in 0..20 {
            let (dst, a, b) = match form {
                Form::Forward => (
                    MatMut::from_row_major_slice_mut(&mut out[..B * N], B, N),
                    MatRef::from_row_major_slice(&x, B, K),
                    MatRef::from_row_major_slice(&w, K, N),
                ),
                Form::Delta => (
                    MatMut::from_row_major_slice_mut(&mut out[..B * K], B, K),
                    MatRef::from_row_major_slice(&d, B, N),
                    MatRef::from_row_major_slice(&w, K, N).transpose(),
                ),
                Form::WeightGradient => (
                    MatMut::from_row_major_slice_mut(&mut out, K, N),
                    MatRef::from_row_major_slice(&x, B, K).transpose(),
                    MatRef::from_row_major_slice(&d, B, N),
                ),
            };
            faer::linalg::matmul::matmul(dst, faer::Accum::Replace, a, b, 1.0f32, par);
            black_box(&out);
        }
        n += 20;
    }
    (clock() - t) / n as f64
}

/// Seconds per environment step of training (one update each), over about `budget`.
fn step_seconds(t: &mut Trainer, budget: Duration) -> f64 {
    let steps0 = t.env_steps;
    let start = now();
    while now() - start < budget.as_secs_f64() {
        t.run_episode().unwrap();
    }
    (now() - start) / (t.env_steps - steps0) as f64
}

fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|m| m.trim().to_string())
        })
        .unwrap_or_else(|| "unknown".into())
}

fn main() {
    // `cargo bench` passes `--bench`; a filter argument is not used.
    let rounds: usize = std::env::var("BENTHIC_BENCH_ROUNDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(5);
    let features: Vec<&str> = [
        ("avx2", std::arch::is_x86_feature_detected!("avx2")),
        ("fma", std::arch::is_x86_feature_detected!("fma")),
        ("avx512f", std::arch::is_x86_feature_detected!("avx512f")),
    ]
    .into_iter()
    .filter_map(|(n, on)| on.then_some(n))
    .collect();
    println!("cpu: {} ({})", cpu_model(), features.join(", "));
    let mut trainers: Vec<(Algorithm, Trainer)> = Algorithm::ALL
        .into_iter()
        .map(|alg| {
            let mut c = TrainConfig {
                eval_every: 0,
                ..TrainConfig::default()
            };
            c.agent.algorithm = alg;
            let mut t = Trainer::new(c).unwrap();
            // Past the first minibatch, so every step updates.
            for _ in 0..10 {
                t.run_episode().unwrap();
            }
            (alg, t)
        })
        .collect();
    let mut forms = [f64::INFINITY; 3];
    let mut two_threads = f64::INFINITY;
    let mut best = vec![f64::INFINITY; trainers.len()];
    for r in 0..rounds {
        let mut line = format!("round {r}: sgemm");
        for (i, form) in Form::ALL.into_iter().enumerate() {
            let g = gemm_seconds(form, Duration::from_millis(300), faer::Par::Seq);
            forms[i] = forms[i].min(g);
            line += &format!(" {:.1}", GEMM_FLOP / g / 1e9);
        }
        two_threads = two_threads.min(gemm_seconds(
            Form::Forward,
            Duration::from_millis(300),
            faer::Par::rayon(2),
        ));
        line += " GFLOP/s";
        for (i, (alg, t)) in trainers.iter_mut().enumerate() {
            let s = step_seconds(t, Duration::from_millis(1500));
            best[i] = best[i].min(s);
            line += &format!(", {alg} {:.0} steps/s", 1.0 / s);
        }
        println!("{line}");
    }
    let gemm = forms[0];
    let floor = GEMMS_PER_DDPG_UPDATE * gemm;
    for (form, g) in Form::ALL.into_iter().zip(forms) {
        println!(
            "sgemm 64x400x300 as {} (faer, one thread), best round: {:.1} GFLOP/s, {:.1} us a product",
            form.name(),
            GEMM_FLOP / g / 1e9,
            g * 1e6
        );
    }
    // Whether the second core could shorten the products: faer splits one this small across two
    // threads (by wall time, as the step's other threads' time is not this thread's).
    println!(
        "sgemm 64x400x300 as forward X W (faer, two threads, wall time), best round: {:.1} GFLOP/s, {:.1} us a product",
        GEMM_FLOP / two_threads / 1e9,
        two_threads * 1e6
    );
    let at_own_rates: f64 = GEMMS_BY_FORM.iter().zip(forms).map(|(n, g)| n * g).sum();
    println!(
        "the ten products at their own forms' rates: {:.3} ms a step, {:.0} steps/s",
        at_own_rates * 1e3,
        1.0 / at_own_rates
    );
    println!(
        "DDPG floor (10 products an update): {:.3} ms a step, {:.0} steps/s",
        floor * 1e3,
        1.0 / floor
    );
    for ((alg, t), s) in trainers.iter().zip(&best) {
        let n = gemms_per_update(*alg, t.config.agent.policy_delay);
        println!(
            "{alg}: {:.3} ms a training step, {:.0} steps/s, {:.0} % of the DDPG floor's rate, {:.0} % of its own ({n} products an update)",
            s * 1e3,
            1.0 / s,
            100.0 * floor / s,
            100.0 * n * gemm / s
        );
    }
}
