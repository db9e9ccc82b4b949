//! `benthic_kinematics::track::read_str` with the format detected, then `prepare`.
#![no_main]
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| benthic_fuzz::track(data, None));
