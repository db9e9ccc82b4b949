//! Twin delayed DDPG (TD3; Fujimoto, van Hoof and Meger 2018) on the fused kernels of [`crate::mlp`],
//! as Stable-Baselines3 implements it.
//!
//! Per update: a minibatch as DDPG's; the target action with clipped Gaussian smoothing,
//! `a' = clip(mu'(s') + clip(N(0, target_policy_noise), -c, c), -1, 1)` with `c =
//! target_noise_clip`; one target for both critics, `y = r + gamma (1 - terminated) min(Q1'(s',
//! a'), Q2'(s', a'))`; each critic's loss `mean (Q_i(s, a) - y)^2`; and every `policy_delay`-th
//! update (counting from 1) the actor step on `-mean Q1(s, mu(s))` and the soft updates of all three
//! targets. Between delayed updates the targets do not move.

use crate::ddpg::{twin_critic_steps, Agent, CriticStep};
use rand::Rng;
use rand_chacha::ChaCha8Rng;
use rand_distr::StandardNormal;

/// TD3's target action of one component: `clip(mu' + clip(sigma n, -c, c), -1, 1)` for a standard
/// normal draw `n` (target policy smoothing, Fujimoto et al. 2018, eq. 15).
pub fn smoothed_target_action(mu: f32, n: f32, sigma: f32, clip: f32) -> f32 {
    (mu + (sigma * n).clamp(-clip, clip)).clamp(-1.0, 1.0)
}

impl Agent {
    /// One TD3 update (module documentation); the buffer holds at least a minibatch. Returns the
    /// mean of the two critics' losses.
    pub(crate) fn update_td3(&mut self, rng: &mut ChaCha8Rng) -> f64 {
        self.sample_minibatch(rng);
        let b = self.config.batch_size;
        let st = &mut self.state;
        let sc = &mut self.scratch;
        let twin = st.twin.as_mut().expect("TD3 has two critics");
        let od = st.actor.shape.inputs();
        let ad = st.actor.shape.outputs();
        let cd = od + ad;
        let (sigma, clip) = (
            self.config.target_policy_noise as f32,
            self.config.target_noise_clip as f32,
        );
        // Smoothed target actions, one normal draw per component, sample by sample.
        let a2 = st.actor_target.forward(&sc.s2, b, &mut sc.actor_ws);
        for k in 0..b {
            sc.sa[k * cd..k * cd + od].copy_from_slice(&sc.s2[k * od..(k + 1) * od]);
            for i in 0..ad {
                let n = rng.sample::<f64, _>(StandardNormal) as f32;
                sc.sa[k * cd + od + i] = smoothed_target_action(a2[k * ad + i], n, sigma, clip);
            }
        }
        let q1t = st.critic_target.forward(&sc.sa, b, &mut sc.critic_ws);
        let q2t = twin.target.forward(&sc.sa, b, &mut sc.critic2_ws);
        let g = self.config.discount as f32;
        for k in 0..b {
            sc.y[k] = sc.r[k] + g * (1.0 - sc.done[k]) * q1t[k].min(q2t[k]);
        }
        // Both critics on (s, a); the critics' targets move with the critics on the delayed
        // updates (SB3 moves them after the actor's step; the actor's step does not change the
        // critics, so it is the same).
        st.updates += 1;
        let delayed = st.updates.is_multiple_of(self.config.policy_delay as u64);
        let tau = self.config.tau as f32;
        let first = CriticStep {
            net: &mut st.critic,
            opt: &mut st.critic_opt,
            target: delayed.then_some((&mut st.critic_target, tau)),
        };
        let second = CriticStep {
            net: &mut twin.critic,
            opt: &mut twin.opt,
            target: delayed.then_some((&mut twin.target, tau)),
        };
        let loss = twin_critic_steps(first, second, sc, b, ad, 2.0);
        if !delayed {
            return loss / (2 * b) as f64;
        }
        // Actor: maximise mean Q1(s, mu(s)) through the updated first critic.
        crate::ddpg::actor_step_through_critic(st, sc, b, tau);
        loss / (2 * b) as f64
    }
}
