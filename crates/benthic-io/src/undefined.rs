//! A `f64` whose NaN means "not defined" (a mean over no values), for
//! `#[serde(with = "benthic_io::undefined")]`: in text formats NaN is written as nothing (an
//! empty CSV cell, JSON `null`), which is what a reader's CSV or JSON parser takes as missing,
//! instead of the string `NaN`; binary formats (the checkpoints) keep the `f64` as it is.
//!
//! ```
//! #[derive(serde::Serialize, serde::Deserialize)]
//! struct Row { episode: u32, #[serde(with = "benthic_io::undefined")] loss: f64 }
//! let csv = benthic_io::csv_bytes([Row { episode: 1, loss: f64::NAN }, Row { episode: 2, loss: 0.5 }]).unwrap();
//! assert_eq!(String::from_utf8(csv).unwrap(), "episode,loss\n1,\n2,0.5\n");
//! let back: Row = serde_json::from_str(r#"{"episode": 1, "loss": null}"#).unwrap();
//! assert!(back.loss.is_nan());
//! ```

use serde::{Deserialize, Deserializer, Serializer};

/// Writes `x`, or nothing for NaN in a text format.
pub fn serialize<S: Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
    if x.is_nan() && s.is_human_readable() {
        s.serialize_none()
    } else {
        s.serialize_f64(*x)
    }
}

/// Reads a number, or nothing (`null`) as NaN in a text format.
pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    if d.is_human_readable() {
        Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
    } else {
        f64::deserialize(d)
    }
}
