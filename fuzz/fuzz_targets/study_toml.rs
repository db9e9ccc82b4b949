//! The TOML settings of a study: `benthic_tasks::from_toml::<StudySettings>`, then its plan.
#![no_main]
use benthic_fuzz::{check, text};
use benthic_tasks::study::StudySettings;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let r = benthic_tasks::from_toml::<StudySettings>("study.toml", &text(data));
    check(&r, |_| true);
    if let Ok(s) = r {
        check(&s.plan(), |p| !p.runs.is_empty());
    }
});
