//! Soft actor-critic (SAC; Haarnoja et al. 2018, "Soft actor-critic algorithms and applications")
//! on the fused kernels of [`crate::mlp`], as Stable-Baselines3 implements it.
//!
//! The actor outputs, per action component, the mean `m` and log standard deviation `l` (clipped to
//! `[-20, 2]`) of a Gaussian; an action is `a = tanh(u)`, `u = m + exp(l) eps`, `eps ~ N(0, 1)`,
//! with log density `log pi(a|s) = sum_i [-eps_i^2 / 2 - l_i - ln(2 pi) / 2 - ln(1 - tanh(u_i)^2)]`
//! (Haarnoja et al. 2018, appendix C). SB3 writes the last term `ln(1 - a^2 + 1e-6)`; here it is
//! the exact `2 (ln 2 - u - softplus(-2 u))`, which has no floor and no cancellation.
//!
//! Per update, with `alpha = exp(log_alpha)` read at its start:
//! * with a learned coefficient, one Adam step on `log_alpha` for the loss
//!   `-log_alpha mean(log pi(a~|s) + target_entropy)`, `a~` sampled at the minibatch's states;
//! * target `y = r + gamma (1 - terminated) (min(Q1'(s', a'), Q2'(s', a')) - alpha log pi(a'|s'))`,
//!   `a'` sampled from the current policy at `s'`;
//! * critic loss `0.5 sum_i mean (Q_i(s, a) - y)^2` (SB3's factor 0.5);
//! * actor loss `mean(alpha log pi(a~|s) - min(Q1, Q2)(s, a~))` through the updated critics;
//! * soft updates of both critics' targets (there is no target actor).

use crate::ddpg::{twin_critic_steps, Agent, CriticStep};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// Smallest log standard deviation of the policy (SB3's `LOG_STD_MIN`).
pub const LOG_STD_MIN: f32 = -20.0;
/// Largest log standard deviation of the policy (SB3's `LOG_STD_MAX`).
pub const LOG_STD_MAX: f32 = 2.0;

/// `ln(1 + e^z)` without overflow.
#[inline]
pub fn softplus(z: f32) -> f32 {
    z.max(0.0) + (-z.abs()).exp().ln_1p()
}

/// `ln(1 - tanh(u)^2) = 2 (ln 2 - u - softplus(-2 u))`: the log Jacobian of the tanh squashing.
#[inline]
pub fn log_one_minus_tanh2(u: f32) -> f32 {
    2.0 * (std::f32::consts::LN_2 - u - softplus(-2.0 * u))
}

/// One sample of the tanh-Gaussian policy: from means `mean`, log standard deviations `log_std`
/// (clipped to `[LOG_STD_MIN, LOG_STD_MAX]`) and standard normal draws `eps`, writes the action
/// `tanh(mean + exp(log_std) eps)` into `action` and returns its log density `log pi(a|s)`
/// (module documentation).
pub fn squashed_sample(mean: &[f32], log_std: &[f32], eps: &[f32], action: &mut [f32]) -> f32 {
    let half_ln_2pi = 0.5 * (2.0 * std::f32::consts::PI).ln();
    let mut logp = 0.0f32;
    for i in 0..mean.len() {
        let l = log_std[i].clamp(LOG_STD_MIN, LOG_STD_MAX);
        let u = mean[i] + l.exp() * eps[i];
        action[i] = u.tanh();
        logp += -0.5 * eps[i] * eps[i] - l - half_ln_2pi - log_one_minus_tanh2(u);
    }
    logp
}

/// The gradient of `c log pi(a|s) + sum_i g_i a_i` with respect to the actor's outputs, for one
/// sample of [`squashed_sample`] at fixed `eps` (the reparameterisation): `d_mean` and `d_log_std`
/// (zero where the log standard deviation is clipped, as PyTorch's `clamp`). `g` is the gradient
/// with respect to the action, `action` the sampled action.
///
/// With `u = m + s eps`, `s = exp(l)`, `a = tanh(u)`: `d log pi / du = 2 a` (the Gaussian term
/// does not depend on `m` at fixed `eps`, and is `-l` in `l`), `da/du = 1 - a^2`, `du/dl = s eps`.
#[allow(clippy::too_many_arguments)]
pub fn squashed_gradient(
    log_std: &[f32],
    eps: &[f32],
    action: &[f32],
    c: f32,
    g: &[f32],
    d_mean: &mut [f32],
    d_log_std: &mut [f32],
) {
    for i in 0..action.len() {
        let a = action[i];
        let du = c * 2.0 * a + g[i] * (1.0 - a * a);
        d_mean[i] = du;
        let raw = log_std[i];
        d_log_std[i] = if (LOG_STD_MIN..=LOG_STD_MAX).contains(&raw) {
            -c + du * raw.exp() * eps[i]
        } else {
            0.0
        };
    }
}

impl Agent {
    /// One SAC update (module documentation); the buffer holds at least a minibatch. Returns the
    /// mean of the two critics' losses.
    pub(crate) fn update_sac(&mut self, rng: &mut ChaCha8Rng) -> f64 {
        self.sample_minibatch(rng);
        let b = self.config.batch_size;
        let st = &mut self.state;
        let sc = &mut self.scratch;
        let twin = st.twin.as_mut().expect("SAC has two critics");
        let ent = st.entropy.as_mut().expect("SAC has an entropy coefficient");
        let od = st.actor.shape.inputs();
        let ad = st.critic.shape.inputs() - od;
        let (cd, yd) = (od + ad, 2 * ad);
        // Draws: the actions at s, then at s'.
        for e in sc.eps.iter_mut().chain(sc.eps2.iter_mut()) {
            *e = rng.sample::<f64, _>(StandardNormal) as f32;
        }
        // Actions and log densities at s (kept: the actor's loss and the coefficient's).
        let y = st.actor.forward(&sc.s, b, &mut sc.actor_ws);
        for k in 0..b {
            let (m, l) = y[k * yd..(k + 1) * yd].split_at(ad);
            sc.logp[k] = squashed_sample(
                m,
                l,
                &sc.eps[k * ad..(k + 1) * ad],
                &mut sc.a_pi[k * ad..(k + 1) * ad],
            );
        }
        let alpha = ent.log_alpha.exp() as f32;
        if let Some(opt) = ent.opt.as_mut() {
            let mean: f64 = sc.logp.iter().map(|&p| p as f64).sum::<f64>() / b as f64;
            let grad = -(mean + ent.target_entropy);
            opt.step(std::slice::from_mut(&mut ent.log_alpha), &[grad]);
        }
        // Target, with actions sampled at s' (the second actor workspace keeps the first pass).
        let y2 = st.actor.forward(&sc.s2, b, &mut sc.actor2_ws);
        let mut a2 = [0f32; 8];
        for k in 0..b {
            let (m, l) = y2[k * yd..(k + 1) * yd].split_at(ad);
            let logp2 = squashed_sample(m, l, &sc.eps2[k * ad..(k + 1) * ad], &mut a2[..ad]);
            sc.y[k] = logp2;
            sc.sa[k * cd..k * cd + od].copy_from_slice(&sc.s2[k * od..(k + 1) * od]);
            sc.sa[k * cd + od..(k + 1) * cd].copy_from_slice(&a2[..ad]);
        }
        let q1t = st.critic_target.forward(&sc.sa, b, &mut sc.critic_ws);
        let q2t = twin.target.forward(&sc.sa, b, &mut sc.critic2_ws);
        let g = self.config.discount as f32;
        for k in 0..b {
            let soft = q1t[k].min(q2t[k]) - alpha * sc.y[k];
            sc.y[k] = sc.r[k] + g * (1.0 - sc.done[k]) * soft;
        }
        // Critics on (s, a): loss 0.5 (mse1 + mse2).
        let tau = self.config.tau as f32;
        let first = CriticStep {
            net: &mut st.critic,
            opt: &mut st.critic_opt,
            target: Some((&mut st.critic_target, tau)),
        };
        let second = CriticStep {
            net: &mut twin.critic,
            opt: &mut twin.opt,
            target: Some((&mut twin.target, tau)),
        };
        let loss = twin_critic_steps(first, second, sc, b, ad, 1.0);
        // Actor: the action gradient of -min(Q1, Q2)(s, a~) / b through the updated critics,
        // each sample through the critic that gives the smaller value.
        for k in 0..b {
            sc.sa[k * cd + od..(k + 1) * cd].copy_from_slice(&sc.a_pi[k * ad..(k + 1) * ad]);
        }
        let q1 = st.critic.forward(&sc.sa, b, &mut sc.critic_ws);
        sc.q1.copy_from_slice(&q1[..b]);
        let q2 = twin.critic.forward(&sc.sa, b, &mut sc.critic2_ws);
        let w = -1.0 / b as f32;
        for k in 0..b {
            // torch.min's gradient goes to the first of equal values.
            let first = sc.q1[k] <= q2[k];
            sc.dq[k] = if first { w } else { 0.0 };
            sc.dq2[k] = if first { 0.0 } else { w };
        }
        st.critic
            .backward(&sc.sa, b, &mut sc.critic_ws, &sc.dq, None, true);
        twin.critic
            .backward(&sc.sa, b, &mut sc.critic2_ws, &sc.dq2, None, true);
        let c = alpha / b as f32;
        let y = sc.actor_ws.output(b, yd);
        for k in 0..b {
            let mut gk = [0f32; 8];
            for i in 0..ad {
                let j = k * cd + od + i;
                gk[i] = sc.critic_ws.d_input[j] + sc.critic2_ws.d_input[j];
            }
            let (dm, dl) = sc.d_actor[k * yd..(k + 1) * yd].split_at_mut(ad);
            squashed_gradient(
                &y[k * yd + ad..(k + 1) * yd],
                &sc.eps[k * ad..(k + 1) * ad],
                &sc.a_pi[k * ad..(k + 1) * ad],
                c,
                &gk[..ad],
                dm,
                dl,
            );
        }
        st.actor.backward_step(
            &sc.s,
            b,
            &mut sc.actor_ws,
            &sc.d_actor,
            &mut sc.actor_grad,
            &mut st.actor_opt,
            None,
        );
        st.updates += 1;
        loss / (2 * b) as f64
    }
}
