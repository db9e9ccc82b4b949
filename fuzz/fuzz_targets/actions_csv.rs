//! The actions CSV of `benthic rollout`: `benthic_tasks::rollout::parse_actions`, then
//! `rollout::run` in the default environment.
#![no_main]
use benthic_fuzz::{check, text};
use benthic_rl::env::EnvConfig;
use benthic_tasks::rollout::{parse_actions, run, RolloutSettings};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let a = parse_actions("actions.csv", &text(data));
    check(&a, |c| !c.is_empty());
    if let Ok(commands) = a {
        let s = RolloutSettings::Actions {
            env: EnvConfig::default(),
            commands,
        };
        check(&run(&s), |r| {
            r.total_reward.is_finite() && r.rows.iter().all(|s| s.x.is_finite() && s.y.is_finite())
        });
    }
});
