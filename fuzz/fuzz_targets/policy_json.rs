//! A `policy.json`: `benthic_tasks::rollout::parse_policy`, then `rollout::run` on it.
#![no_main]
use benthic_fuzz::{check, text};
use benthic_tasks::rollout::{parse_policy, run, RolloutSettings};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let p = parse_policy("policy.json", &text(data));
    check(&p, |_| true);
    if let Ok(p) = p {
        check(&run(&RolloutSettings::Policy(p)), |r| {
            r.total_reward.is_finite() && r.rows.iter().all(|s| s.x.is_finite() && s.y.is_finite())
        });
    }
});
