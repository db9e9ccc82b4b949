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

impl From<serde_json::Value> for Val {
    fn from(v: serde_json::Value) -> Self {
        use serde_json::Value as J;
        match v {
            J::Null => Val::None,
            J::Bool(b) => Val::Bool(b),
            J::Number(n) => match (n.as_i64(), n.as_u64()) {
                (Some(i), _) => Val::Int(i),
                (None, Some(u)) => Val::UInt(u),
                _ => Val::Float(n.as_f64().unwrap_or(f64::NAN)),
            },
            J::String(s) => Val::Str(s),
            J::Array(a) => Val::Seq(a.into_iter().map(Val::from).collect()),
            J::Object(o) => Val::Map(o.into_iter().map(|(k, v)| (k, Val::from(v))).collect()),
        }
    }
}

/// Deserializes `v` into `T`; a value of the wrong type is named by its path
/// (`agent.actor_lr: invalid type: string "x", expected f64`).
pub fn from_val<T: DeserializeOwned>(v: Val) -> Result<T, String> {
    serde_path_to_error::deserialize(v).map_err(|e| {
        // The path quotes keys, which may hold line breaks too.
        let path = one_line(&e.path().to_string());
        let e = one_line(&e.into_inner().to_string());
        if path == "." || path.is_empty() {
            e
        } else {
            format!("{path}: {e}")
        }
    })
}

/// A message on one line: the values serde quotes (a key, a string) may hold line breaks.
fn one_line(s: &str) -> String {
    s.replace('\n', "\\n").replace('\r', "\\r")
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

/// Parses a settings or results file from JSON text: serde_json's syntax errors with their line
/// and column, then the value read through [`Val`], which names the path of a bad value and
/// refuses a list where a section is expected (serde_json's derived structs take one) and a list
/// longer than its fixed-size array. One line (line breaks in quoted values escaped).
pub fn from_json<T: DeserializeOwned>(text: &str) -> Result<T, String> {
    let json_error = |e: serde_json::Error| one_line(&e.to_string());
    let value: serde_json::Value = serde_json::from_str(text).map_err(json_error)?;
    let read = from_val(Val::from(value))?;
    // serde_json's own reading refuses what the value tree no longer sees: a key given twice.
    serde_json::from_str::<T>(text).map_err(json_error)?;
    Ok(read)
}

/// A TOML error on one line, with the line it points at (its own rendering spans several).
fn toml_error(text: &str, e: &toml::de::Error) -> String {
    let at = e.span().map_or(String::new(), |s| {
        let line = text[..s.start.min(text.len())].matches('\n').count() + 1;
        format!(" (line {line})")
    });
    format!("{}{at}", one_line(e.message()))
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
            // `end` refuses what the visitor left: serde's fixed-size arrays take the first
            // elements of a longer list and ignore the rest.
            Val::Seq(s) => {
                let mut seq = SeqDeserializer::new(s.into_iter());
                let out = v.visit_seq(&mut seq)?;
                seq.end()?;
                Ok(out)
            }
            Val::Map(m) => {
                let mut map = MapDeserializer::new(m.into_iter());
                let out = v.visit_map(&mut map)?;
                map.end()?;
                Ok(out)
            }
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
        // A fixed-size array takes exactly its length (serde's own would drop the rest).
        let long = "range = [1.5, 2, 1e308]\n";
        assert_eq!(
            toml::from_str::<Settings>(long).unwrap().range,
            Some([1.5, 2.0])
        );
        let e = from_toml::<Settings>(long).unwrap_err();
        assert_eq!(
            e,
            "range: invalid length 3, expected 2 elements in sequence"
        );
    }

    #[test]
    fn json_reads_as_serde_json_reads_it_but_refuses_lists_for_sections() {
        let text =
            r#"{"episodes": 3, "range": [1.5, 2], "env": {"max_steps": 20, "target_speed": 0.25}}"#;
        let s: Settings = from_json(text).unwrap();
        assert_eq!(s, serde_json::from_str::<Settings>(text).unwrap());
        let listed = r#"{"env": [-3.0, 7]}"#;
        assert_eq!(
            serde_json::from_str::<Settings>(listed)
                .unwrap()
                .env
                .max_steps,
            7
        );
        let e = from_json::<Settings>(listed).unwrap_err();
        assert!(
            e.starts_with("env: invalid type: a list where a dict"),
            "{e}"
        );
        let e = from_json::<Settings>(r#"{"range": [1, 2, 3]}"#).unwrap_err();
        assert_eq!(
            e,
            "range: invalid length 3, expected 2 elements in sequence"
        );
        // A syntax error keeps its position; a bad value is named by its path. One line each.
        let e = from_json::<Settings>("{\n\"episodes\": 3,}").unwrap_err();
        assert!(e.contains("line 2") && !e.contains('\n'), "{e}");
        let e = from_json::<Settings>("{\"env\": {\"max_steps\": \"x\"}}").unwrap_err();
        assert!(e.starts_with("env.max_steps: invalid type: string"), "{e}");
        // A key holding a line break stays on one line, in the path as in serde's message.
        let e = from_json::<Settings>("{\"env\": {\"max_st\\neps\": 1}}").unwrap_err();
        assert_eq!(
            e,
            "env.max_st\\neps: unknown field `max_st\\neps`, expected `target_speed` or `max_steps`"
        );
        let e = from_toml::<Settings>("[env]\n\"max\\r\" = 1\n").unwrap_err();
        assert!(!e.contains(['\n', '\r']), "{e}");
        // A key given twice is refused, as serde_json refuses it.
        let e = from_json::<Settings>(r#"{"episodes": 3, "episodes": 4}"#).unwrap_err();
        assert!(e.starts_with("duplicate field `episodes`"), "{e}");
        // Floats come through exactly.
        let x = 0.1f64 + 0.2;
        let v: Vec<f64> =
            from_json(&serde_json::to_string(&vec![x, 1e-310, -0.0]).unwrap()).unwrap();
        assert_eq!(
            v.iter().map(|f| f.to_bits()).collect::<Vec<_>>(),
            [x.to_bits(), 1e-310f64.to_bits(), (-0.0f64).to_bits()]
        );
    }
}
