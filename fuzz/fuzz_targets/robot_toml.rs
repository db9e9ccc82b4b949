//! The TOML configuration of the robot rig: `benthic_robot::config::RigConfig::from_toml`.
#![no_main]
use benthic_fuzz::{check, text};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    check(
        &benthic_robot::config::RigConfig::from_toml(&text(data)),
        |_| true,
    );
});
