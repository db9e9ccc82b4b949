//! A `checkpoint.bin`: `benthic_rl::train::Trainer::from_bytes` on the bytes as they are, and, when
//! the first byte is odd, on the rest sealed with a valid header and checksum, so that the decoder
//! behind the checksum (the state and its checks) is fuzzed too.
#![no_main]
use benthic_fuzz::check;
use benthic_rl::train::{seal_checkpoint, Trainer};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    check(&Trainer::from_bytes(data), |_| true);
    if let Some((&mode, rest)) = data.split_first() {
        if mode & 1 == 1 {
            check(&Trainer::from_bytes(&seal_checkpoint(rest)), |_| true);
        }
    }
});
