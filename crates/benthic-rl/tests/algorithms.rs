//! TD3 and SAC beside DDPG: each piece against a closed form or an independent computation
//! (SAC's tanh-Gaussian density and its gradient, TD3's clipped target, both algorithms' critic
//! targets, SAC's entropy-coefficient step and actor gradient), TD3's delayed updates, and for every
//! algorithm: same seed same numbers, and resume equal to an uninterrupted run.

use benthic_rl::ddpg::{Agent, AgentConfig, Algorithm, AutoOr};
use benthic_rl::mlp::{Mlp, Workspace};
use benthic_rl::sac::{log_one_minus_tanh2, squashed_gradient, squashed_sample};
use benthic_rl::td3::smoothed_target_action;
use benthic_rl::train::{TrainConfig, Trainer};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// The tanh-Gaussian log density in f64 by the textbook formula (Haarnoja et al. 2018, eq. 21):
/// `log N(u; m, s) - sum log(1 - tanh(u)^2)`.
fn logp_f64(m: &[f64], l: &[f64], eps: &[f64]) -> (Vec<f64>, f64) {
    let mut a = vec![0.0; m.len()];
    let mut lp = 0.0;
    for i in 0..m.len() {
        let s = l[i].clamp(-20.0, 2.0).exp();
        let u = m[i] + s * eps[i];
        a[i] = u.tanh();
        let normal =
            -0.5 * ((u - m[i]) / s).powi(2) - s.ln() - 0.5 * (2.0 * std::f64::consts::PI).ln();
        // ln(1 - tanh(u)^2) = ln(sech(u)^2), written so that it stays finite far out.
        lp += normal + 2.0 * u.cosh().ln();
    }
    (a, lp)
}

#[test]
fn tanh_gaussian_density_matches_the_textbook_and_integrates_to_one() {
    let mut rng = ChaCha8Rng::seed_from_u64(1);
    for _ in 0..200 {
        let m: Vec<f32> = (0..4).map(|_| rng.random_range(-2.0..2.0)).collect();
        let l: Vec<f32> = (0..4).map(|_| rng.random_range(-3.0..1.5)).collect();
        let e: Vec<f32> = (0..4)
            .map(|_| rng.sample::<f64, _>(StandardNormal) as f32)
            .collect();
        let mut a = [0f32; 4];
        let lp = squashed_sample(&m, &l, &e, &mut a);
        let f = |v: &[f32]| v.iter().map(|&x| x as f64).collect::<Vec<_>>();
        let (a64, lp64) = logp_f64(&f(&m), &f(&l), &f(&e));
        for i in 0..4 {
            assert!((a[i] as f64 - a64[i]).abs() < 1e-6);
        }
        // f32 arithmetic; the textbook form loses digits near |a| = 1, where it is steep.
        assert!(
            (lp as f64 - lp64).abs() < 2e-3 * (1.0 + lp64.abs()),
            "{lp} {lp64}"
        );
    }
    // The exact squashing term: ln(1 - tanh^2) = ln(sech^2), also far out where 1 - tanh^2 = 0
    // in f32.
    for u in [-30.0f32, -5.0, -0.3, 0.0, 0.7, 4.0, 30.0] {
        let exact = -2.0 * (u as f64).cosh().ln();
        assert!((log_one_minus_tanh2(u) as f64 - exact).abs() < 1e-5 * (1.0 + exact.abs()));
    }
    // The density of a (one component) integrates to 1 over (-1, 1): a wrong sign of the
    // Jacobian term would not. Midpoint rule in u = atanh(a), da = (1 - a^2) du.
    for (m, l) in [(0.3f64, -0.5f64), (-1.2, 0.4), (2.0, -1.5)] {
        let s = l.exp();
        let n = 40_000;
        let (lo, hi) = (m - 12.0 * s, m + 12.0 * s);
        let du = (hi - lo) / n as f64;
        let mut total = 0.0;
        for k in 0..n {
            let u = lo + (k as f64 + 0.5) * du;
            let e = (u - m) / s;
            let (_, lp) = logp_f64(&[m], &[l], &[e]);
            let a = u.tanh();
            total += lp.exp() * (1.0 - a * a) * du;
        }
        assert!((total - 1.0).abs() < 1e-6, "{total}");
    }
}

#[test]
fn tanh_gaussian_gradient_matches_finite_differences() {
    let mut rng = ChaCha8Rng::seed_from_u64(2);
    for _ in 0..100 {
        let m: Vec<f64> = (0..4).map(|_| rng.random_range(-1.5..1.5)).collect();
        // The last component clipped from above: no gradient in its log standard deviation.
        let mut l: Vec<f64> = (0..4).map(|_| rng.random_range(-2.0..1.0)).collect();
        l[3] = 2.5;
        let e: Vec<f64> = (0..4).map(|_| rng.sample(StandardNormal)).collect();
        let g: Vec<f64> = (0..4).map(|_| rng.random_range(-1.0..1.0)).collect();
        let c = rng.random_range(0.05..2.0);
        // f(m, l) = c log pi + g . a, in f64.
        let f = |m: &[f64], l: &[f64]| {
            let (a, lp) = logp_f64(m, l, &e);
            c * lp + a.iter().zip(&g).map(|(a, g)| a * g).sum::<f64>()
        };
        let (mut dm, mut dl) = ([0f32; 4], [0f32; 4]);
        let mut a = [0f32; 4];
        let f32s = |v: &[f64]| v.iter().map(|&x| x as f32).collect::<Vec<_>>();
        squashed_sample(&f32s(&m), &f32s(&l), &f32s(&e), &mut a);
        squashed_gradient(
            &f32s(&l),
            &f32s(&e),
            &a,
            c as f32,
            &f32s(&g),
            &mut dm,
            &mut dl,
        );
        let h = 1e-6;
        for i in 0..4 {
            let mut mp = m.clone();
            let mut mn = m.clone();
            mp[i] += h;
            mn[i] -= h;
            let fd = (f(&mp, &l) - f(&mn, &l)) / (2.0 * h);
            assert!(
                (dm[i] as f64 - fd).abs() < 1e-3 * (1.0 + fd.abs()),
                "d mean {i}: {} {fd}",
                dm[i]
            );
            let mut lp = l.clone();
            let mut ln = l.clone();
            lp[i] += h;
            ln[i] -= h;
            let fd = (f(&m, &lp) - f(&m, &ln)) / (2.0 * h);
            assert!(
                (dl[i] as f64 - fd).abs() < 1e-3 * (1.0 + fd.abs()),
                "d log std {i}: {} {fd}",
                dl[i]
            );
        }
        assert_eq!(dl[3], 0.0);
    }
}

#[test]
fn td3_target_action_is_clipped_twice() {
    // Noise clipped to +-c, the sum to [-1, 1].
    assert_eq!(smoothed_target_action(0.1, 0.5, 0.2, 0.5), 0.1 + 0.2 * 0.5);
    assert_eq!(smoothed_target_action(0.1, 10.0, 0.2, 0.5), 0.1 + 0.5);
    assert_eq!(smoothed_target_action(0.1, -10.0, 0.2, 0.5), 0.1 - 0.5);
    assert_eq!(smoothed_target_action(0.9, 1.0, 0.2, 0.5), 1.0);
    assert_eq!(smoothed_target_action(-0.9, -3.0, 0.2, 0.5), -1.0);
}

fn tiny(algorithm: Algorithm) -> AgentConfig {
    AgentConfig {
        algorithm,
        hidden: vec![6, 5],
        batch_size: 1,
        buffer_size: 1,
        weight_decay: 0.0,
        target_policy_noise: 1.0,
        target_noise_clip: 0.3,
        discount: 0.9,
        obs_scale: [1.0; 4],
        ..AgentConfig::default()
    }
}

fn f64_net(m: &Mlp<f32>) -> Mlp<f64> {
    Mlp {
        shape: m.shape.clone(),
        params: m.params.iter().map(|&p| p as f64).collect(),
    }
}

fn q(net: &Mlp<f64>, s: &[f64], a: &[f64]) -> f64 {
    let x: Vec<f64> = s.iter().chain(a).copied().collect();
    net.forward(&x, 1, &mut Workspace::new(&net.shape, 1))[0]
}

/// A one-transition buffer, so the minibatch is known: (s, a, r, s2, terminated).
fn with_one_transition(
    agent: &mut Agent,
    rng: &mut ChaCha8Rng,
) -> ([f64; 4], [f64; 4], f64, [f64; 4]) {
    // Random networks of normal size, so the twin critics differ noticeably.
    for m in [&mut agent.state.critic, &mut agent.state.critic_target] {
        m.params
            .iter_mut()
            .for_each(|p| *p = rng.random_range(-0.5..0.5));
    }
    if let Some(t) = agent.state.twin.as_mut() {
        for m in [&mut t.critic, &mut t.target] {
            m.params
                .iter_mut()
                .for_each(|p| *p = rng.random_range(-0.5..0.5));
        }
    }
    for m in [&mut agent.state.actor, &mut agent.state.actor_target] {
        m.params
            .iter_mut()
            .for_each(|p| *p = rng.random_range(-0.5..0.5));
    }
    let s = [0.3, -0.2, 0.5, 0.1];
    let a = [0.2, -0.7, 0.4, 0.9];
    let s2 = [-0.4, 0.6, 0.2, -0.3];
    let r = 0.75;
    agent.remember(&s, &a, r, &s2, false);
    (s, a, r, s2)
}

#[test]
fn td3_critic_target_is_the_clipped_twin_minimum() {
    let mut rng = ChaCha8Rng::seed_from_u64(3);
    for trial in 0..20 {
        let mut agent = Agent::new(tiny(Algorithm::Td3), 4, 4, &mut rng).unwrap();
        let (s, a, r, s2) = with_one_transition(&mut agent, &mut rng);
        let st = agent.state.clone();
        let t = st.twin.as_ref().unwrap();
        // The agent's draws: the minibatch index, then one normal per action component.
        let mut copy = rng.clone();
        let _: usize = copy.random_range(0..1);
        let mu2 = f64_net(&st.actor_target).forward(
            &s2,
            1,
            &mut Workspace::new(&st.actor_target.shape, 1),
        )[..4]
            .to_vec();
        let a2: Vec<f64> = mu2
            .iter()
            .map(|&m| {
                let n: f64 = copy.sample(StandardNormal);
                (m + (1.0 * n).clamp(-0.3, 0.3)).clamp(-1.0, 1.0)
            })
            .collect();
        let q1t = q(&f64_net(&st.critic_target), &s2, &a2);
        let q2t = q(&f64_net(&t.target), &s2, &a2);
        let y = r + 0.9 * q1t.min(q2t);
        let e1 = q(&f64_net(&st.critic), &s, &a) - y;
        let e2 = q(&f64_net(&t.critic), &s, &a) - y;
        let loss = agent.update(&mut rng).unwrap();
        let want = 0.5 * (e1 * e1 + e2 * e2);
        assert!(
            (loss - want).abs() < 1e-5 * (1.0 + want),
            "trial {trial}: {loss} {want}"
        );
        if trial == 0 {
            // Update 1 of policy_delay = 2: critics moved, actor and targets did not.
            let now = &agent.state;
            assert_ne!(now.critic.params, st.critic.params);
            assert_eq!(now.actor.params, st.actor.params);
            assert_eq!(now.actor_target.params, st.actor_target.params);
            assert_eq!(now.critic_target.params, st.critic_target.params);
            assert_eq!(now.twin.as_ref().unwrap().target.params, t.target.params);
            let before = agent.state.clone();
            agent.update(&mut rng).unwrap();
            let now = &agent.state;
            assert_ne!(now.actor.params, before.actor.params);
            assert_ne!(now.actor_target.params, before.actor_target.params);
            assert_ne!(now.critic_target.params, before.critic_target.params);
            assert_ne!(
                now.twin.as_ref().unwrap().target.params,
                before.twin.as_ref().unwrap().target.params
            );
        }
    }
}

/// SAC's draws for a one-transition buffer: eps at s, then at s'.
fn sac_draws(rng: &ChaCha8Rng) -> ([f64; 4], [f64; 4]) {
    let mut copy = rng.clone();
    let _: usize = copy.random_range(0..1);
    let e: [f64; 4] = std::array::from_fn(|_| copy.sample::<f64, _>(StandardNormal) as f32 as f64);
    let e2: [f64; 4] = std::array::from_fn(|_| copy.sample::<f64, _>(StandardNormal) as f32 as f64);
    (e, e2)
}

fn actor_out(actor: &Mlp<f64>, s: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let y = actor
        .forward(s, 1, &mut Workspace::new(&actor.shape, 1))
        .to_vec();
    (y[..4].to_vec(), y[4..].to_vec())
}

#[test]
fn sac_target_coefficient_step_and_actor_gradient_are_sacs() {
    let mut rng = ChaCha8Rng::seed_from_u64(4);
    for trial in 0..10 {
        let mut cfg = tiny(Algorithm::Sac);
        cfg.actor_lr = 1e-3;
        if trial % 2 == 1 {
            cfg.ent_coef = AutoOr::Value(0.3);
        }
        let mut agent = Agent::new(cfg, 4, 4, &mut rng).unwrap();
        let (s, a, r, s2) = with_one_transition(&mut agent, &mut rng);
        let st = agent.state.clone();
        let t = st.twin.as_ref().unwrap();
        let ent = st.entropy.as_ref().unwrap();
        let alpha = ent.log_alpha.exp();
        assert_eq!(
            alpha,
            if trial % 2 == 1 {
                0.3f64.ln().exp()
            } else {
                1.0
            }
        );
        assert_eq!(ent.target_entropy, -4.0);
        let (e, e2) = sac_draws(&rng);
        let actor = f64_net(&st.actor);
        // Target: min of the target critics at a policy sample at s', minus alpha log pi.
        let (m2, l2) = actor_out(&actor, &s2);
        let (a2, lp2) = logp_f64(&m2, &l2, &e2);
        let soft = q(&f64_net(&st.critic_target), &s2, &a2).min(q(&f64_net(&t.target), &s2, &a2));
        let y = r + 0.9 * (soft - alpha * lp2);
        let e1 = q(&f64_net(&st.critic), &s, &a) - y;
        let e2_ = q(&f64_net(&t.critic), &s, &a) - y;
        let loss = agent.update(&mut rng).unwrap();
        let want = 0.5 * (e1 * e1 + e2_ * e2_);
        assert!(
            (loss - want).abs() < 1e-4 * (1.0 + want),
            "trial {trial}: {loss} {want}"
        );
        // The coefficient: Adam's first step is -lr sign(gradient), gradient -(log pi + target).
        let (m, l) = actor_out(&actor, &s);
        let (_, lp) = logp_f64(&m, &l, &e);
        let new = agent.state.entropy.as_ref().unwrap();
        if trial % 2 == 0 {
            let step = new.log_alpha - ent.log_alpha;
            let sign = -(lp - 4.0).signum();
            assert!((step - (-1e-3 * sign)).abs() < 1e-9, "{step} {lp}");
        } else {
            assert_eq!(new.log_alpha, ent.log_alpha);
        }
        // The actor: its loss alpha log pi(a~|s) - min(Q1, Q2)(s, a~) through the updated critics,
        // by finite differences in f64; Adam's first step is -lr sign of its gradient.
        let now = &agent.state;
        let (c1, c2) = (
            f64_net(&now.critic),
            f64_net(&now.twin.as_ref().unwrap().critic),
        );
        let loss_at = |p: &[f64]| {
            let net = Mlp {
                shape: actor.shape.clone(),
                params: p.to_vec(),
            };
            let (m, l) = actor_out(&net, &s);
            let (a, lp) = logp_f64(&m, &l, &e);
            alpha * lp - q(&c1, &s, &a).min(q(&c2, &s, &a))
        };
        let mut checked = 0;
        for i in 0..actor.params.len() {
            let h = 1e-6;
            let mut p = actor.params.clone();
            p[i] += h;
            let up = loss_at(&p);
            p[i] -= 2.0 * h;
            let fd = (up - loss_at(&p)) / (2.0 * h);
            if fd.abs() < 1e-4 {
                continue; // near zero: f32 rounding may flip the sign
            }
            let step = now.actor.params[i] as f64 - st.actor.params[i] as f64;
            assert!(
                (step + 1e-3 * fd.signum()).abs() < 1e-5,
                "trial {trial} parameter {i}: step {step}, gradient {fd}"
            );
            checked += 1;
        }
        assert!(checked > 30, "{checked} of {}", actor.params.len());
    }
}

fn small(algorithm: Algorithm, episodes: usize) -> TrainConfig {
    let mut c = TrainConfig {
        episodes,
        seed: 11,
        eval_every: 3,
        ..TrainConfig::default()
    };
    c.agent.algorithm = algorithm;
    c.agent.hidden = vec![16, 16];
    c.agent.batch_size = 8;
    c.agent.buffer_size = 200;
    c.agent.policy_delay = 3;
    c
}

#[test]
fn every_algorithm_is_deterministic_and_resumes_exactly() {
    let dir = tempfile::tempdir().unwrap();
    let mut finals = Vec::new();
    for alg in Algorithm::ALL {
        let ck = dir.path().join(format!("{alg}.ckpt"));
        let mut a = Trainer::new(small(alg, 9)).unwrap();
        a.run(None, |_, _| {}).unwrap();
        let mut b = Trainer::new(small(alg, 9)).unwrap();
        b.run(None, |_, _| {}).unwrap();
        let bits = |t: &Trainer| {
            t.curve
                .iter()
                .map(|e| e.reward.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(bits(&a), bits(&b), "{alg}");
        // Stopped after 7 episodes, the last checkpoint at 5.
        let mut c = Trainer::new(small(alg, 9)).unwrap();
        for _ in 0..7 {
            c.run_episode().unwrap();
            if c.episode.is_multiple_of(3) {
                c.evaluate().unwrap();
            }
            if c.episode == 5 {
                c.save(&ck).unwrap();
            }
        }
        drop(c);
        let mut d = Trainer::load(&ck).unwrap();
        assert_eq!((d.episode, d.config.agent.algorithm), (5, alg));
        d.run(Some(&ck), |_, _| {}).unwrap();
        assert_eq!(bits(&a), bits(&d), "{alg}");
        assert_eq!(a.agent.state, d.agent.state, "{alg}");
        assert_eq!(a.evaluations, d.evaluations, "{alg}");
        assert_eq!(a.agent.state.twin.is_some(), alg != Algorithm::Ddpg);
        assert_eq!(a.agent.state.entropy.is_some(), alg == Algorithm::Sac);
        // The policy file (JSON) of every algorithm reads back, passes its checks and walks
        // the same greedy episode; SAC's greedy action is tanh of the Gaussian's mean.
        let p = a.policy();
        let back: benthic_rl::train::Policy =
            serde_json::from_str(&serde_json::to_string(&p).unwrap()).unwrap();
        let rewards = |p: &benthic_rl::train::Policy| {
            p.rollout()
                .unwrap()
                .iter()
                .map(|s| s.reward.to_bits())
                .collect::<Vec<_>>()
        };
        assert_eq!(rewards(&back), rewards(&p), "{alg}");
        let obs = [0.1, 2.0, 0.3, -0.2];
        let mut ws = Workspace::new(&p.actor.shape, 1);
        let got = p.action(&obs, &mut ws);
        let x = [0.1f32, 0.0, 0.3, -0.2];
        let y = p.actor.forward(&x, 1, &mut ws).to_vec();
        for i in 0..4 {
            let want = if alg == Algorithm::Sac {
                y[i].tanh()
            } else {
                y[i]
            };
            assert_eq!(got[i], want as f64, "{alg}");
        }
        finals.push(bits(&a));
    }
    // The three algorithms learn differently from the same seed.
    assert_ne!(finals[0], finals[1]);
    assert_ne!(finals[1], finals[2]);
}

#[test]
fn a_checkpoint_of_one_algorithm_does_not_pass_as_another() {
    // The decoded state is checked against its own settings: a TD3 state relabelled DDPG fails.
    let mut t = Trainer::new(small(Algorithm::Td3, 2)).unwrap();
    t.run(None, |_, _| {}).unwrap();
    t.config.agent.algorithm = Algorithm::Ddpg;
    let e = Trainer::from_bytes(&t.to_bytes().unwrap())
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("a second critic does not fit algorithm = ddpg"),
        "{e}"
    );
    let mut t = Trainer::new(small(Algorithm::Sac, 2)).unwrap();
    t.run(None, |_, _| {}).unwrap();
    t.config.agent.algorithm = Algorithm::Td3;
    let e = Trainer::from_bytes(&t.to_bytes().unwrap())
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("actor"), "{e}");
}

#[test]
fn algorithm_settings_are_checked_on_one_line() {
    let bad = |toml: &str| -> String {
        match toml::from_str::<TrainConfig>(toml) {
            Ok(c) => c
                .validate()
                .err()
                .map(|e| e.to_string())
                .unwrap_or_default(),
            Err(e) => e.to_string(),
        }
    };
    let ok: TrainConfig = toml::from_str(
        "[agent]\nalgorithm = \"sac\"\nent_coef = \"auto_0.1\"\ntarget_entropy = -2.5\n",
    )
    .unwrap();
    assert!(ok.validate().is_ok());
    assert_eq!(
        ok.agent.ent_coef,
        AutoOr::Auto(benthic_rl::ddpg::AutoName { start: Some(0.1) })
    );
    assert_eq!(ok.agent.target_entropy, AutoOr::Value(-2.5));
    assert!(bad("[agent]\nalgorithm = \"ppo\"\n").contains("unknown variant `ppo`"));
    assert!(
        bad("[agent]\npolicy_delay = 0\n").contains("invalid policy_delay = 0: expected 1 to 1000")
    );
    assert!(bad("[agent]\ntarget_noise_clip = -1.0\n").contains("invalid target_noise_clip = -1"));
    assert!(bad("[agent]\nent_coef = 0.0\n").contains("invalid ent_coef = 0"));
    assert!(bad("[agent]\nent_coef = \"auto_-1\"\n").contains("invalid ent_coef = -1"));
    assert!(bad("[agent]\ntarget_entropy = \"auto_1\"\n").contains("invalid target_entropy"));
    assert_eq!("sac".parse::<Algorithm>().unwrap(), Algorithm::Sac);
    assert!("Sac"
        .parse::<Algorithm>()
        .unwrap_err()
        .to_string()
        .contains("expected \"ddpg\", \"td3\" or \"sac\""));
    // The settings round-trip through TOML (as config.toml is written).
    let text = toml::to_string(&ok).unwrap();
    assert_eq!(toml::from_str::<TrainConfig>(&text).unwrap(), ok);
    let default = toml::to_string(&TrainConfig::default()).unwrap();
    assert!(default.contains("ent_coef = \"auto\""), "{default}");
}
