//! Settings from Python keywords and results back to Python values.
//!
//! The keywords of `benthic.bifurcation(alpha0=2.15, gamma_max=1.0)` are the serde form of the
//! task's settings type (`benthic_tasks::bifurcation::BifurcationSettings`), which is also its
//! TOML and JSON form. They are converted to a plain value tree ([`Val`]: what JSON can hold, plus
//! non-finite floats, so that `alpha0=float("nan")` reaches the settings' `validate()` and gets
//! its message rather than a JSON syntax error) and deserialized by serde: unknown keys, wrong
//! types and bad values raise `ValueError` with serde's or `validate()`'s one-line message.

use crate::convert::{repr, value_err};
pub use benthic_io::settings::Val;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use serde::de::DeserializeOwned;

/// How deep settings nest at most: a few levels are used; a list holding itself (or a
/// `tolist()` that returns a new object each time) recursed until the stack overflowed.
pub const MAX_DEPTH: usize = 32;

/// Converts a Python value (`key` names it in errors).
pub fn to_val(key: &str, v: &Bound<'_, PyAny>) -> PyResult<Val> {
    to_val_at(key, v, 0)
}

fn to_val_at(key: &str, v: &Bound<'_, PyAny>, depth: usize) -> PyResult<Val> {
    if depth > MAX_DEPTH {
        return Err(value_err(format!(
            "invalid {key}: nested deeper than {MAX_DEPTH} levels (a list or dict that holds itself?)"
        )));
    }
    let to_val = |key: &str, x: &Bound<'_, PyAny>| to_val_at(key, x, depth + 1);
    if v.is_none() {
        return Ok(Val::None);
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(Val::Bool(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        if let Ok(i) = v.extract::<i64>() {
            return Ok(Val::Int(i));
        }
        if let Ok(u) = v.extract::<u64>() {
            return Ok(Val::UInt(u));
        }
        return Err(value_err(format!(
            "invalid {key} = {}: expected an integer that fits 64 bits",
            repr(v)
        )));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(Val::Float(v.extract()?));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Val::Str(v.extract()?));
    }
    if let Ok(d) = v.cast::<PyDict>() {
        let mut m = Vec::with_capacity(d.len());
        for (k, x) in d.iter() {
            let k: String = k.extract().map_err(|_| {
                value_err(format!("invalid {key} key {}: expected a string", repr(&k)))
            })?;
            let name = format!("{key}.{k}");
            m.push((k, to_val(&name, &x)?));
        }
        return Ok(Val::Map(m));
    }
    if v.is_instance_of::<PyList>() || v.is_instance_of::<PyTuple>() {
        let items = v
            .try_iter()?
            .enumerate()
            .map(|(i, x)| to_val(&format!("{key}[{i}]"), &x?))
            .collect::<PyResult<Vec<_>>>()?;
        return Ok(Val::Seq(items));
    }
    // NumPy arrays and scalars (np.int64, np.float32, ...), pathlib paths.
    if v.hasattr("tolist")? {
        let plain = v.call_method0("tolist")?;
        if !plain.is(v) {
            return to_val(key, &plain);
        }
    }
    if v.hasattr("__fspath__")? {
        return to_val(key, &v.call_method0("__fspath__")?);
    }
    Err(value_err(format!(
        "invalid {key} = {}: expected a number, a string, a bool, None, a list or a dict",
        repr(v)
    )))
}

/// The keywords as a map value.
pub fn kwargs_val(kwargs: Option<&Bound<'_, PyDict>>) -> PyResult<Val> {
    match kwargs {
        None => Ok(Val::Map(Vec::new())),
        Some(d) => {
            let mut m = Vec::with_capacity(d.len());
            for (k, x) in d.iter() {
                let k: String = k.extract()?;
                let v = to_val(&k, &x)?;
                m.push((k, v));
            }
            Ok(Val::Map(m))
        }
    }
}

/// Deserializes a value into `T`; `what` names the settings in the message, and the setting
/// whose value has the wrong type is named by its path (`train: agent.actor_lr: invalid type:
/// string "x", expected f64`).
pub fn from_val<T: DeserializeOwned>(what: &str, v: Val) -> PyResult<T> {
    deserialize_named(what, v).map_err(value_err)
}

/// [`from_val`] for a capability's settings, whose unknown keys are answered with the names
/// allowed ([`with_field_names`]).
pub fn settings_from_val<T: DeserializeOwned + serde::Serialize + Default>(
    what: &str,
    v: Val,
) -> PyResult<T> {
    deserialize_named::<T>(what, v).map_err(|e| value_err(with_field_names::<T>(e)))
}

/// An unknown field's message with the names allowed: serde's `flatten` (the map settings inside
/// `iterate`'s and `fixed_points`') says only "unknown field `x`". The names are those of the
/// default settings' serde form.
fn with_field_names<T: serde::Serialize + Default>(e: String) -> String {
    if !e.contains("unknown field `") || e.contains(", expected") {
        return e;
    }
    match serde_json::to_value(T::default()) {
        Ok(serde_json::Value::Object(m)) if !m.is_empty() => {
            let names: Vec<String> = m.keys().map(|k| format!("`{k}`")).collect();
            format!("{e}, expected one of {}", names.join(", "))
        }
        _ => e,
    }
}

/// [`from_val`]'s deserialization and message, apart from Python.
fn deserialize_named<T: DeserializeOwned>(what: &str, v: Val) -> Result<T, String> {
    benthic_io::settings::from_val(v).map_err(|e| format!("{what}: {e}"))
}

/// The settings `T` from Python keywords (see the module documentation).
pub fn settings<T: DeserializeOwned + serde::Serialize + Default>(
    what: &str,
    kwargs: Option<&Bound<'_, PyDict>>,
) -> PyResult<T> {
    settings_from_val(what, kwargs_val(kwargs)?)
}

/// A JSON value as a Python value (objects -> dicts, arrays -> lists, null -> None).
pub fn json_to_py<'py>(py: Python<'py>, v: &serde_json::Value) -> PyResult<Bound<'py, PyAny>> {
    use serde_json::Value as J;
    Ok(match v {
        J::Null => py.None().into_bound(py),
        J::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        J::Number(n) => {
            if let Some(i) = n.as_i64() {
                i.into_pyobject(py)?.into_any()
            } else if let Some(u) = n.as_u64() {
                u.into_pyobject(py)?.into_any()
            } else {
                n.as_f64().unwrap_or(f64::NAN).into_pyobject(py)?.into_any()
            }
        }
        J::String(s) => PyString::new(py, s).into_any(),
        J::Array(a) => {
            let items = a
                .iter()
                .map(|x| json_to_py(py, x))
                .collect::<PyResult<Vec<_>>>()?;
            PyList::new(py, items)?.into_any()
        }
        J::Object(m) => {
            let d = PyDict::new(py);
            for (k, x) in m {
                d.set_item(k, json_to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A serializable value as a Python value, through its JSON form.
pub fn to_py<'py, T: serde::Serialize + ?Sized>(
    py: Python<'py>,
    v: &T,
) -> PyResult<Bound<'py, PyAny>> {
    let j = serde_json::to_value(v).map_err(value_err)?;
    json_to_py(py, &j)
}

/// The settings as a Python dict (their serde form, accepted back as keywords).
pub fn settings_dict<'py, T: serde::Serialize>(
    py: Python<'py>,
    s: &T,
) -> PyResult<Bound<'py, PyAny>> {
    to_py(py, s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use benthic_tasks::bifurcation::BifurcationSettings;
    use serde::Deserialize;

    fn map(items: Vec<(&str, Val)>) -> Val {
        Val::Map(items.into_iter().map(|(k, v)| (k.to_string(), v)).collect())
    }

    #[test]
    fn flattened_settings_from_keywords() {
        let s: BifurcationSettings = BifurcationSettings::deserialize(map(vec![
            ("alpha0", Val::Float(2.15)),
            ("gamma_max", Val::Int(1)),
            ("impact", Val::Str("signed".into())),
        ]))
        .unwrap();
        assert_eq!(s.map.alpha0, 2.15);
        assert_eq!(s.gamma_max, Some(1.0));
        assert_eq!(s.v_max, BifurcationSettings::default().v_max);
        // A value of the wrong type is named by its path.
        let e = deserialize_named::<BifurcationSettings>(
            "bifurcation",
            map(vec![("v_max", Val::Str("x".into()))]),
        )
        .unwrap_err();
        assert!(
            e.contains("bifurcation: v_max: invalid type: string \"x\""),
            "{e}"
        );
        let e = BifurcationSettings::deserialize(map(vec![("gama", Val::Float(1.0))]))
            .unwrap_err()
            .to_string();
        assert!(e.contains("gama"), "{e}");
        let s =
            BifurcationSettings::deserialize(map(vec![("alpha0", Val::Float(f64::NAN))])).unwrap();
        let e = s.validate().unwrap_err().to_string();
        assert!(e.contains("alpha0 = NaN"), "{e}");
        let s = BifurcationSettings::deserialize(map(vec![(
            "range",
            Val::Seq(vec![Val::Float(1.7), Val::Int(3)]),
        )]))
        .unwrap();
        assert_eq!(s.range, Some([1.7, 3.0]));
    }
}
