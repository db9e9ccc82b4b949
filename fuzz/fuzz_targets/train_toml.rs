//! The TOML settings of `benthic train`: `benthic_tasks::from_toml::<TrainSettings>`, then
//! `validate`, then a trainer from them when its networks are small.
#![no_main]
use benthic_fuzz::{check, one_line, text};
use benthic_tasks::train::TrainSettings;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let r = benthic_tasks::from_toml::<TrainSettings>("train.toml", &text(data));
    check(&r, |_| true);
    let Ok(s) = r else { return };
    if let Err(e) = s.validate() {
        one_line(&e);
        return;
    }
    // Small networks and buffers only: the run's own size is the user's choice.
    let widths: usize = s.agent.hidden.iter().sum();
    if widths <= 64 && s.agent.hidden.len() <= 4 && s.agent.buffer_size <= 4096 {
        check(&benthic_rl::train::Trainer::new(s), |_| true);
    }
});
