//! Seeds in settings files, for `#[serde(with = "benthic_io::seed")]` on a `u64` seed.
//!
//! TOML integers are signed 64-bit: a seed above `i64::MAX` (`--seed 18446744073709551615`, or
//! a study run's seed given to `benthic train`) was written into `config.toml` as a number no
//! TOML reader takes back. In text formats such a seed is written as a string of digits, and a
//! string of digits is read as a seed; smaller seeds are plain integers as before, and binary
//! formats (the checkpoints) keep the `u64`.
//!
//! ```
//! #[derive(serde::Serialize, serde::Deserialize, PartialEq, Debug)]
//! struct Run { #[serde(with = "benthic_io::seed")] seed: u64 }
//! let big = Run { seed: u64::MAX };
//! let text = toml::to_string(&big).unwrap();
//! assert_eq!(text, "seed = \"18446744073709551615\"\n");
//! assert_eq!(benthic_io::settings::from_toml::<Run>(&text).unwrap(), big);
//! assert_eq!(toml::to_string(&Run { seed: 7 }).unwrap(), "seed = 7\n");
//! ```

use serde::de::{self, Visitor};
use serde::{Deserializer, Serializer};

/// Writes `seed`: an integer, or in a text format a string of digits above `i64::MAX`.
pub fn serialize<S: Serializer>(seed: &u64, s: S) -> Result<S::Ok, S::Error> {
    if s.is_human_readable() && i64::try_from(*seed).is_err() {
        s.serialize_str(&seed.to_string())
    } else {
        s.serialize_u64(*seed)
    }
}

/// Reads a seed: a whole number 0 to `u64::MAX`, or in a text format also its digits as a string.
pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<u64, D::Error> {
    if d.is_human_readable() {
        d.deserialize_any(SeedVisitor)
    } else {
        d.deserialize_u64(SeedVisitor)
    }
}

struct SeedVisitor;

impl Visitor<'_> for SeedVisitor {
    type Value = u64;

    fn expecting(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "a seed: a whole number 0 to {}", u64::MAX)
    }

    fn visit_u64<E: de::Error>(self, v: u64) -> Result<u64, E> {
        Ok(v)
    }

    fn visit_i64<E: de::Error>(self, v: i64) -> Result<u64, E> {
        u64::try_from(v).map_err(|_| E::invalid_value(de::Unexpected::Signed(v), &self))
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<u64, E> {
        // Digits only: `u64::from_str` would also take a leading `+`.
        if v.is_empty() || !v.bytes().all(|b| b.is_ascii_digit()) {
            return Err(E::invalid_value(de::Unexpected::Str(v), &self));
        }
        v.parse()
            .map_err(|_| E::invalid_value(de::Unexpected::Str(v), &self))
    }
}
