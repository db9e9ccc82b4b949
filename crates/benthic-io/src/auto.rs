//! An optional setting whose absence means "decide from the data" (a file format detected from
//! the header, the format's own y axis), for `#[serde(default, deserialize_with =
//! "benthic_io::auto::deserialize")]`: it reads the word `auto` as none, as the CLI's `--format
//! auto` and `--y-axis auto` do, so a settings file or a Python call can say it the same way.
//!
//! ```
//! #[derive(serde::Deserialize, Debug, PartialEq)]
//! #[serde(rename_all = "lowercase")]
//! enum Axis { Up, Down }
//! #[derive(serde::Deserialize)]
//! struct S { #[serde(default, deserialize_with = "benthic_io::auto::deserialize")] y_axis: Option<Axis> }
//! let read = |t: &str| toml::from_str::<S>(t).map(|s| s.y_axis);
//! assert_eq!(read("y_axis = 'auto'").unwrap(), None);
//! assert_eq!(read("").unwrap(), None);
//! assert_eq!(read("y_axis = 'down'").unwrap(), Some(Axis::Down));
//! let e = read("y_axis = 'sideways'").unwrap_err().to_string();
//! assert!(e.contains("expected `up` or `down` (or `auto`)"), "{e}");
//! ```

use serde::de::{Deserialize, Deserializer, Error, IntoDeserializer, Visitor};
use std::fmt;
use std::marker::PhantomData;

/// The word that stands for none.
pub const AUTO: &str = "auto";

/// Reads `auto` (or nothing) as `None`, any other value as `T`'s.
pub fn deserialize<'de, D, T>(d: D) -> Result<Option<T>, D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    d.deserialize_option(AutoVisitor(PhantomData))
}

struct AutoVisitor<T>(PhantomData<T>);

impl<'de, T: Deserialize<'de>> Visitor<'de> for AutoVisitor<T> {
    type Value = Option<T>;

    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "a value or `{AUTO}`")
    }

    fn visit_none<E: Error>(self) -> Result<Self::Value, E> {
        Ok(None)
    }

    fn visit_unit<E: Error>(self) -> Result<Self::Value, E> {
        Ok(None)
    }

    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        if d.is_human_readable() {
            d.deserialize_any(self)
        } else {
            // Binary formats cannot say what comes next, and never hold the word.
            T::deserialize(d).map(Some)
        }
    }

    fn visit_str<E: Error>(self, v: &str) -> Result<Self::Value, E> {
        if v == AUTO {
            return Ok(None);
        }
        let value: Result<T, serde::de::value::Error> = T::deserialize(v.into_deserializer());
        // The value's own message (`unknown variant ..., expected ...`) gains the word.
        value
            .map(Some)
            .map_err(|e| E::custom(format!("{e} (or `{AUTO}`)")))
    }
}
