//! Conversions between Python values and the Rust crates' types, with the error messages the
//! Python API promises (`ValueError` naming the value and what is allowed).

use benthic_model::engine::Leg;
use benthic_model::map::ImpactRule;
use benthic_model::stance::SweepModel;
use numpy::{IntoPyArray, PyReadonlyArrayDyn};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::PyBool;

/// A `ValueError` carrying an error's message.
pub fn value_err(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(benthic_io::message_line(&e.to_string()))
}

/// `--sweep` of the CLI: `"consistent"` or `"velocity-only"` (`_` accepted for `-`).
pub fn parse_sweep(s: &str) -> Result<SweepModel, String> {
    match s.replace('_', "-").as_str() {
        "consistent" => Ok(SweepModel::Consistent),
        "velocity-only" => Ok(SweepModel::VelocityOnly),
        _ => Err(format!(
            "invalid sweep = {s:?}: expected \"consistent\" or \"velocity-only\""
        )),
    }
}

/// `--impact` of the CLI: `"magnitude"` (paper eq. 2) or `"signed"` (the engine's rule).
pub fn parse_impact(s: &str) -> Result<ImpactRule, String> {
    match s {
        "magnitude" => Ok(ImpactRule::Magnitude),
        "signed" => Ok(ImpactRule::Signed),
        _ => Err(format!(
            "invalid impact = {s:?}: expected \"magnitude\" or \"signed\""
        )),
    }
}

/// The name of a sweep model, as accepted by [`parse_sweep`].
pub fn sweep_name(s: SweepModel) -> &'static str {
    match s {
        SweepModel::Consistent => "consistent",
        SweepModel::VelocityOnly => "velocity-only",
    }
}

/// The name of an impact rule, as accepted by [`parse_impact`].
pub fn impact_name(r: ImpactRule) -> &'static str {
    match r {
        ImpactRule::Magnitude => "magnitude",
        ImpactRule::Signed => "signed",
    }
}

/// A leg given as `-1` / `+1` or `"left"` / `"right"`.
pub fn leg_of_number(x: f64) -> Result<Leg, String> {
    if x == -1.0 {
        Ok(Leg::Left)
    } else if x == 1.0 {
        Ok(Leg::Right)
    } else {
        Err(format!(
            "invalid leg = {x}: expected -1 (left) or 1 (right)"
        ))
    }
}

/// A leg from a Python value: `-1`, `1`, `"left"` or `"right"`.
pub fn extract_leg(v: &Bound<'_, PyAny>) -> PyResult<Leg> {
    if let Ok(s) = v.extract::<String>() {
        return match s.as_str() {
            "left" => Ok(Leg::Left),
            "right" => Ok(Leg::Right),
            _ => Err(value_err(format!(
                "invalid leg = {s:?}: expected -1, 1, \"left\" or \"right\""
            ))),
        };
    }
    let x = v.extract::<f64>().map_err(|_| {
        value_err(format!(
            "invalid leg = {}: expected -1, 1, \"left\" or \"right\"",
            repr(v)
        ))
    })?;
    leg_of_number(x).map_err(value_err)
}

/// `repr(v)` for messages, on one line (a NumPy array's repr spans several).
pub fn repr(v: &Bound<'_, PyAny>) -> String {
    /// A value is quoted to this many characters (a million-element list is not a message).
    const SHOWN: usize = 200;
    let r = v
        .repr()
        .map(|r| {
            r.to_string()
                .split_whitespace()
                .collect::<Vec<_>>()
                .join(" ")
        })
        .unwrap_or_else(|_| "<unprintable>".into());
    match r.char_indices().nth(SHOWN) {
        Some((at, _)) => format!("{}...", &r[..at]),
        None => r,
    }
}

/// A float argument (bools refused: `True` is not a number here).
pub fn extract_f64(name: &str, v: &Bound<'_, PyAny>, allowed: &str) -> PyResult<f64> {
    if v.is_instance_of::<PyBool>() {
        return Err(value_err(format!(
            "invalid {name} = {}: expected {allowed}",
            repr(v)
        )));
    }
    v.extract::<f64>()
        .map_err(|_| value_err(format!("invalid {name} = {}: expected {allowed}", repr(v))))
}

/// Checks a finite float, naming it otherwise.
pub fn finite(name: &str, x: f64) -> PyResult<f64> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(value_err(format!(
            "invalid {name} = {x}: expected a finite number"
        )))
    }
}

/// Applies `f` to a float (returning a float) or elementwise to an array-like (returning a
/// float64 array of the same shape). Every value must be finite (`name` names it otherwise: NaN
/// in, NaN out would hide the mistake) and pass `check`.
pub fn elementwise<'py>(
    py: Python<'py>,
    name: &str,
    v: &Bound<'py, PyAny>,
    check: impl Fn(f64) -> Result<(), String>,
    f: impl Fn(f64) -> f64,
) -> PyResult<Bound<'py, PyAny>> {
    let ok = |x: f64| finite(name, x).and_then(|x| check(x).map_err(value_err));
    // A real number (not a complex one, whose `__float__` would drop its imaginary part).
    if is_real_scalar(py, v)? {
        let x = v
            .extract::<f64>()
            .map_err(|e| value_err(format!("invalid {name} = {}: {e}", repr(v))))?;
        ok(x)?;
        return Ok(f(x).into_pyobject(py)?.into_any());
    }
    if v.is_none() {
        return Err(value_err(format!(
            "invalid {name} = None: expected a number or an array of numbers"
        )));
    }
    let arr = as_f64_array(py, v)?;
    let arr = arr.as_array();
    arr.iter().try_for_each(|&x| ok(x).map(|_| ()))?;
    Ok(arr.mapv(f).into_pyarray(py).into_any())
}

/// A Python int or float, or a NumPy bool, integer or float scalar.
fn is_real_scalar(py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<bool> {
    use pyo3::types::{PyFloat, PyInt};
    if v.is_instance_of::<PyFloat>() || v.is_instance_of::<PyInt>() {
        return Ok(true);
    }
    let np = py.import("numpy")?;
    if !v.is_instance(&np.getattr("generic")?)? {
        return Ok(false);
    }
    let kind: String = v.getattr("dtype")?.getattr("kind")?.extract()?;
    Ok(is_real_kind(&kind))
}

/// A NumPy dtype kind of real numbers: bools, integers, unsigned integers and floats.
fn is_real_kind(kind: &str) -> bool {
    matches!(kind, "b" | "i" | "u" | "f")
}

/// `numpy.asarray(v, dtype=float64)` of an array of numbers: a masked array (whose mask the
/// conversion would drop), complex numbers (whose imaginary part it would drop), strings and
/// other objects are refused, naming the array.
pub fn as_f64_array<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    real_array(py, v, &format!("invalid array {}", repr(v)))
}

/// [`as_f64_array`] with its errors headed by `what` (`"track: invalid points"`) instead of the
/// value's repr.
pub fn real_array<'py>(
    py: Python<'py>,
    v: &Bound<'py, PyAny>,
    what: &str,
) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    let np = py.import("numpy")?;
    let bad = |e: &dyn std::fmt::Display| value_err(format!("{what}: {e}"));
    if v.is_instance(&np.getattr("ma")?.getattr("MaskedArray")?)? {
        return Err(bad(
            &"a masked array, whose mask would be dropped: fill it first (a.filled(numpy.nan))",
        ));
    }
    let raw = np.call_method1("asarray", (v,)).map_err(|e| bad(&e))?;
    let dtype = raw.getattr("dtype")?;
    let kind: String = dtype.getattr("kind")?.extract()?;
    if !is_real_kind(&kind) {
        return Err(bad(&format!("expected real numbers, not dtype {dtype}")));
    }
    let arr = np
        .call_method1("asarray", (raw, "float64"))
        .map_err(|e| bad(&e))?;
    arr.extract().map_err(value_err)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for s in [SweepModel::Consistent, SweepModel::VelocityOnly] {
            assert_eq!(parse_sweep(sweep_name(s)).unwrap(), s);
        }
        assert_eq!(
            parse_sweep("velocity_only").unwrap(),
            SweepModel::VelocityOnly
        );
        for r in [ImpactRule::Magnitude, ImpactRule::Signed] {
            assert_eq!(parse_impact(impact_name(r)).unwrap(), r);
        }
        let e = parse_impact("abs").unwrap_err();
        assert!(e.contains("\"abs\"") && e.contains("magnitude"), "{e}");
        assert!(parse_sweep("").is_err());
    }

    #[test]
    fn legs() {
        assert_eq!(leg_of_number(-1.0).unwrap(), Leg::Left);
        assert_eq!(leg_of_number(1.0).unwrap(), Leg::Right);
        let e = leg_of_number(0.5).unwrap_err();
        assert!(e.contains("0.5") && e.contains("-1 (left)"), "{e}");
    }
}
