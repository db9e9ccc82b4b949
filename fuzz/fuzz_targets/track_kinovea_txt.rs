//! `benthic_kinematics::track::read_str` as KinoveaTxt, then `prepare`.
#![no_main]
use benthic_kinematics::track::Format;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| benthic_fuzz::track(data, Some(Format::KinoveaTxt)));
