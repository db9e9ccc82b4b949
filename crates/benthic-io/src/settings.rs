//! Settings from TOML text and from plain value trees (Python keywords), read the one strict way.
//!
//! serde's derived `Deserialize` fills a struct from a list too, field by field in declaration
//! order, so `env = [20]` in a config (or `env=[20]` from Python) silently set whatever field
//! comes first. [`Val`], the value tree both front ends go through, refuses a list where a
//! section of settings is expected, and [`from_toml`] reads TOML through it after TOML's own
//! parse (which gives the line of an error).
//!
//! ```
//! #[derive(serde::Deserialize, Debug)]
//! struct Env { target_speed: f64 }
//! #[derive(serde::Deserialize, Debug)]
//! struct Settings { env: Env }
//! let ok: Settings = benthic_io::settings::from_toml("[env]\ntarget_speed = 2.0\n").unwrap();
//! assert_eq!(ok.env.target_speed, 2.0);
//! let e = benthic_io::settings::from_toml::<Settings>("env = [20]\n").unwrap_err();
//! assert!(e.starts_with("env: invalid type: a list where a dict of settings is expected"), "{e}");
//! ```

use serde::de::value::{Error as DeError, MapDeserializer, SeqDeserializer};
use serde::de::{self, DeserializeOwned, IntoDeserializer, Visitor};

/// A settings value as serde sees it: JSON's types, with any float (NaN and infinities
/// included, so that a non-finite value reaches the settings' `validate()` and gets its message).
#[derive(Debug, Clone, PartialEq)]
pub enum Val {
    /// `None`.
    None,
    /// `True` / `False`.
    Bool(bool),
    /// An integer that fits `i64`.
    Int(i64),
    /// A larger non-negative integer.
    UInt(u64),
    /// A float (any, NaN and infinities included).
    Float(f64),
    /// A string.
    Str(String),
    /// A list, tuple or array.
    Seq(Vec<Val>),
    /// A dict with string keys.
    Map(Vec<(String, Val)>),
}

impl From<toml::Value> for Val {
    fn from(v: toml::Value) -> Self {
        match v {
            toml::Value::String(s) => Val::Str(s),
            toml::Value::Integer(i) => Val::Int(i),
            toml::Value::Float(f) => Val::Float(f),
            toml::Value::Boolean(b) => Val::Bool(b),
            toml::Value::Datetime(d) => Val::Str(d.to_string()),
            toml::Value::Array(a) => Val::Seq(a.into_iter().map(Val::from).collect()),
            toml::Value::Table(t) => {
                Val::Map(t.into_iter().map(|(k, v)| (k, Val::from(v))).collect())
            }
        }
    }
}

/// Deserializes `v` into `T`; a value of the wrong type is named by its path
/// (`agent.actor_lr: invalid type: string "x", expected f64`).
pub fn from_val<T: DeserializeOwned>(v: Val) -> Result<T, String> {
    serde_path_to_error::deserialize(v).map_err(|e| {
        let path = e.path().to_string();
        let e = e.into_inner();
        if path == "." || path.is_empty() {
            e.to_string()
        } else {
            format!("{path}: {e}")
        }
    })
}

/// Parses settings from TOML text: TOML's errors with their line (`... (line 3)`), then the
/// settings read through [`Val`], which refuses a list where a section is expected. One line.
pub fn from_toml<T: DeserializeOwned>(text: &str) -> Result<T, String> {
    let table: toml::Table = toml::from_str(text).map_err(|e| toml_error(text, &e))?;
    // TOML's own deserialization gives the line of a bad value; the value tree then refuses a
    // list where a section is expected, which TOML's accepts.
    toml::from_str::<T>(text).map_err(|e| toml_error(text, &e))?;
    from_val(Val::Map(
        table.into_iter().map(|(k, v)| (k, Val::from(v))).collect(),
    ))
}

/// A TOML error on one line, with the line it points at (its own rendering spans several).
fn toml_error(text: &str, e: &toml::de::Error) -> String {
    let at = e.span().map_or(String::new(), |s| {
        let line = text[..s.start.min(text.len())].matches('\n').count() + 1;
        format!(" (line {line})")
    });
    format!("{}{at}", e.message().replace('\n', " "))
}

impl<'de> de::Deserializer<'de> for Val {
    type Error = DeError;

    fn deserialize_any<V: Visitor<'de>>(self, v: V) -> Result<V::Value, DeError> {
        match self {
            Val::None => v.visit_unit(),
            Val::Bool(b) => v.visit_bool(b),
            Val::Int(i) => v.visit_i64(i),
            Val::UInt(u) => v.visit_u64(u),
            Val::Float(f) => v.visit_f64(f),
            Val::Str(s) => v.visit_string(s),
            Val::Seq(s) => v.visit_seq(SeqDeserializer::new(s.into_iter())),
            Val::Map(m) => v.visit_map(MapDeserializer::new(m.into_iter())),
        }
    }

    fn deserialize_option<V: Visitor<'de>>(self, v: V) -> Result<V::Value, DeError> {
        match self {
            Val::None => v.visit_none(),
            x => v.visit_some(x),
        }
    }

    fn deserialize_enum<V: Visitor<'de>>(
        self,
        _name: &'static str,
        _variants: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, DeError> {
        match self {
            Val::Str(s) => v.visit_enum(IntoDeserializer::<DeError>::into_deserializer(s)),
            Val::Map(m) if m.len() == 1 => v.visit_enum(de::value::MapAccessDeserializer::new(
                MapDeserializer::new(m.into_iter()),
            )),
            other => other.deserialize_any(v),
        }
    }

    fn deserialize_newtype_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        v: V,
    ) -> Result<V::Value, DeError> {
        v.visit_newtype_struct(self)
    }

    /// A section of settings is a dict: serde would also fill a struct from a list, field by
    /// field in declaration order, so that `env=[20]` set whatever field comes first.
    fn deserialize_struct<V: Visitor<'de>>(
        self,
        _name: &'static str,
        fields: &'static [&'static str],
        v: V,
    ) -> Result<V::Value, DeError> {
        match self {
            Val::Seq(_) => Err(de::Error::custom(format!(
                "invalid type: a list where a dict of settings is expected (keys: {})",
                fields.join(", ")
            ))),
            other => other.deserialize_any(v),
        }
    }

    serde::forward_to_deserialize_any! {
        bool i8 i16 i32 i64 i128 u8 u16 u32 u64 u128 f32 f64 char str string bytes byte_buf unit
        unit_struct seq tuple tuple_struct map identifier ignored_any
    }
}

impl<'de> IntoDeserializer<'de, DeError> for Val {
    type Deserializer = Val;
    fn into_deserializer(self) -> Val {
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Deserialize, Debug, PartialEq, Default)]
    #[serde(deny_unknown_fields, default)]
    struct Env {
        target_speed: f64,
        max_steps: usize,
    }

    #[derive(Deserialize, Debug, PartialEq, Default)]
    #[serde(deny_unknown_fields, default)]
    struct Settings {
        episodes: usize,
        range: Option<[f64; 2]>,
        env: Env,
    }

    #[test]
    fn a_list_for_a_section_is_refused_and_everything_else_reads_as_toml_reads_it() {
        let text = "episodes = 3\nrange = [1.5, 2]\n[env]\nmax_steps = 20\n";
        let s: Settings = from_toml(text).unwrap();
        assert_eq!(s, toml::from_str::<Settings>(text).unwrap());
        assert_eq!(
            (s.episodes, s.range, s.env.max_steps),
            (3, Some([1.5, 2.0]), 20)
        );
        // TOML's deserializer takes the list field by field; this one refuses it.
        let listed = "env = [20.0, 7]\n";
        assert_eq!(toml::from_str::<Settings>(listed).unwrap().env.max_steps, 7);
        let e = from_toml::<Settings>(listed).unwrap_err();
        assert_eq!(
            e,
            "env: invalid type: a list where a dict of settings is expected (keys: target_speed, max_steps)"
        );
        // TOML's errors keep their line.
        let e = from_toml::<Settings>("episodes = 3\n[env]\nmax_steps = \"x\"\n").unwrap_err();
        assert!(e.contains("(line 3)") && !e.contains('\n'), "{e}");
        let e = from_toml::<Settings>("episodes = \n").unwrap_err();
        assert!(e.contains("(line 1)"), "{e}");
    }
}
