//! DDPG on a task with a known optimum, a short end-to-end training run on the paper's
//! environment, determinism, and resume after a kill.

use benthic_rl::ddpg::{Agent, AgentConfig};
use benthic_rl::train::{TrainConfig, Trainer};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// A contextual bandit: state s uniform in [-1, 1]^4, one-step episodes, reward
/// -sum (a - s/2)^2. The optimal policy is a = s/2 with Q* = 0 there.
#[test]
fn ddpg_learns_a_task_with_a_known_optimum() {
    let cfg = AgentConfig {
        hidden: vec![64, 64],
        actor_lr: 1e-3,
        critic_lr: 1e-3,
        weight_decay: 0.0,
        tau: 0.01,
        buffer_size: 5000,
        // The bandit's optimum depends on every state component (the walker's default hides y).
        obs_scale: [1.0; 4],
        ..AgentConfig::default()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(7);
    let mut agent = Agent::new(cfg, 4, 4, &mut rng).unwrap();
    let target = |s: &[f64; 4]| s.map(|x| 0.5 * x);
    let mut a = [0.0; 4];
    for _ in 0..6000 {
        let s: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        // Uniform exploration: the bandit needs coverage, not temporally correlated noise.
        for x in &mut a {
            *x = rng.random_range(-1.0..1.0);
        }
        let t = target(&s);
        let r: f64 = -a.iter().zip(&t).map(|(a, t)| (a - t).powi(2)).sum::<f64>();
        agent.remember(&s, &a, r, &s, true);
        agent.update(&mut rng);
    }
    let mut err = 0.0;
    for _ in 0..200 {
        let s: [f64; 4] = std::array::from_fn(|_| rng.random_range(-1.0..1.0));
        agent.act(&s, &mut a);
        let t = target(&s);
        err += a.iter().zip(&t).map(|(a, t)| (a - t).powi(2)).sum::<f64>() / 4.0;
    }
    let rms = (err / 200.0).sqrt();
    // A random policy has rms error ~0.65; the learned one must be close to s/2.
    assert!(rms < 0.08, "rms error of the learned policy {rms}");
}

fn small(episodes: usize) -> TrainConfig {
    TrainConfig {
        seed: 3,
        episodes,
        checkpoint_every: 4,
        eval_every: 3,
        ..TrainConfig::default()
    }
}

#[test]
fn short_training_run_end_to_end() {
    let mut t = Trainer::new(small(25)).unwrap();
    let mut seen = 0;
    t.run(None, |rec, _| {
        seen += 1;
        assert!(rec.reward.is_finite());
        assert!(rec.steps >= 1 && rec.steps <= 30);
    })
    .unwrap();
    assert_eq!(seen, 25);
    assert_eq!(t.curve.len(), 25);
    assert!(t.agent.state.updates > 0);
    assert!(t.best.is_some());
    // Running average of the first episode is its reward; of the second the mean of two.
    assert_eq!(t.curve[0].average, t.curve[0].reward);
    assert!((t.curve[1].average - 0.5 * (t.curve[0].reward + t.curve[1].reward)).abs() < 1e-12);
    // The greedy policy replays in the environment.
    let steps = t.policy().rollout().unwrap();
    assert!(!steps.is_empty() && steps.len() <= 30);
    // Evaluations every 3 episodes; the best one's actor replays to its reward.
    assert_eq!(
        t.evaluations.iter().map(|e| e.episode).collect::<Vec<_>>(),
        vec![3, 6, 9, 12, 15, 18, 21, 24]
    );
    let (best, _) = t.best_greedy.clone().unwrap();
    assert!(t.evaluations.iter().all(|e| e.reward <= best.reward));
    let replayed: f64 = t
        .best_policy()
        .rollout()
        .unwrap()
        .iter()
        .map(|s| s.reward)
        .sum();
    assert_eq!(replayed, best.reward);
    // The kept episodes replay to the same rewards.
    for k in &t.kept {
        let r = benthic_rl::train::replay(&t.config.env, &k.commands).unwrap();
        let total: f64 = r.iter().map(|s| s.reward).sum();
        assert_eq!(total, k.reward);
    }
}

#[test]
fn same_seed_same_curve_and_resume_equals_uninterrupted() {
    let dir = tempfile::tempdir().unwrap();
    let ck = dir.path().join("run.ckpt");
    let mut a = Trainer::new(small(12)).unwrap();
    a.run(None, |_, _| {}).unwrap();
    let mut b = Trainer::new(small(12)).unwrap();
    b.run(None, |_, _| {}).unwrap();
    let curve = |t: &Trainer| {
        t.curve
            .iter()
            .map(|e| e.reward.to_bits())
            .collect::<Vec<_>>()
    };
    assert_eq!(curve(&a), curve(&b));
    // Killed after 10 episodes: the last checkpoint is at 8.
    let mut c = Trainer::new(small(12)).unwrap();
    for _ in 0..10 {
        c.run_episode().unwrap();
        if c.episode.is_multiple_of(3) {
            c.evaluate().unwrap();
        }
        if c.episode.is_multiple_of(4) {
            c.save(&ck).unwrap();
        }
    }
    drop(c);
    let mut d = Trainer::load(&ck).unwrap();
    assert_eq!(d.episode, 8);
    d.run(Some(&ck), |_, _| {}).unwrap();
    assert_eq!(curve(&a), curve(&d));
    assert_eq!(a.agent.state, d.agent.state);
    assert_eq!(a.best, d.best);
    assert_eq!(a.evaluations.len(), 4);
    assert_eq!(a.evaluations, d.evaluations);
    assert_eq!(a.best_greedy, d.best_greedy);
    assert!(Trainer::load(&dir.path().join("missing")).is_err());
    std::fs::write(dir.path().join("junk"), b"not a checkpoint").unwrap();
    assert!(Trainer::load(&dir.path().join("junk")).is_err());
}
