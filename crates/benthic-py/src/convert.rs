//! Conversions between Python values and the Rust crates' types, with the error messages the
//! Python API promises (`ValueError` naming the value and what is allowed).

use benthic_model::engine::Leg;
use benthic_model::map::ImpactRule;
use benthic_model::stance::SweepModel;
use numpy::{IntoPyArray, PyReadonlyArrayDyn};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::sync::PyOnceLock;
use pyo3::types::{PyBool, PyFloat, PyInt, PyType};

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
            "invalid leg = {}: expected -1 (left) or 1 (right)",
            benthic_model::show(x)
        ))
    }
}

/// A leg from a Python value: `-1`, `1`, `"left"` or `"right"` (a bool is refused: `True` was
/// taken as 1, the right leg).
pub fn extract_leg(v: &Bound<'_, PyAny>) -> PyResult<Leg> {
    if is_bool(v) {
        return Err(value_err(format!(
            "invalid leg = {}: expected -1, 1, \"left\" or \"right\"",
            repr(v)
        )));
    }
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

/// Whether `v` is a Python bool, a NumPy bool scalar (`numpy.bool_`) or a 0-d bool array. Where a number is
/// expected these are refused: `True` would be taken as 1 (`bool` is a subclass of `int`, and
/// `numpy.bool_` has `__float__`), and a flag passed in the wrong place would go unnoticed.
pub fn is_bool(v: &Bound<'_, PyAny>) -> bool {
    static NUMPY_BOOL: PyOnceLock<Py<PyType>> = PyOnceLock::new();
    if v.is_instance_of::<PyBool>() {
        return true;
    }
    // Python floats and ints (NumPy's float64 among them) are not bools: no look-up for them.
    if v.is_instance_of::<PyFloat>() || v.is_instance_of::<PyInt>() {
        return false;
    }
    if NUMPY_BOOL
        .import(v.py(), "numpy", "bool_")
        .is_ok_and(|t| v.is_instance(t).unwrap_or(false))
    {
        return true;
    }
    // A 0-d bool array (`numpy.array(True)`) converts with `__float__` as a scalar does.
    v.cast::<numpy::PyUntypedArray>().is_ok_and(|a| {
        use numpy::{PyArrayDescrMethods, PyUntypedArrayMethods};
        a.ndim() == 0 && a.dtype().kind() == b'b'
    })
}

/// The `TypeError` of a bool given where `expected` (`"a number"`, `"an integer"`) is.
fn bool_err(v: &Bound<'_, PyAny>, expected: &str) -> PyErr {
    PyTypeError::new_err(format!("expected {expected}, not the bool {}", repr(v)))
}

/// A real-number argument: what PyO3's `f64` extraction takes (a Python float or int, NumPy
/// floats and integers, anything with `__float__` or `__index__`), except a Python or NumPy bool,
/// which raises `TypeError` ("expected a number, not the bool True"; PyO3 adds the note
/// "while processing 'gamma'" naming the argument).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Real(pub f64);

impl<'a, 'py> FromPyObject<'a, 'py> for Real {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        if is_bool(&obj) {
            return Err(bool_err(&obj, "a number"));
        }
        obj.extract::<f64>().map(Real)
    }
}

/// The integer types of arguments (counts, seeds, pixel sizes, ports).
pub trait Integer: for<'a, 'py> FromPyObject<'a, 'py, Error = PyErr> {}

/// An integer argument: what PyO3's extraction of `T` takes (a Python int or an object with
/// `__index__`, such as a NumPy integer; a float raises `TypeError`, a negative int for an
/// unsigned `T` `OverflowError`), except a Python or NumPy bool, which raises `TypeError`
/// ("expected an integer, not the bool True").
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Int<T>(pub T);

impl<'a, 'py, T: Integer> FromPyObject<'a, 'py> for Int<T> {
    type Error = PyErr;

    fn extract(obj: Borrowed<'a, 'py, PyAny>) -> PyResult<Self> {
        if is_bool(&obj) {
            return Err(bool_err(&obj, "an integer"));
        }
        obj.extract::<T>().map(Int)
    }
}

/// A Rust type of a numeric argument and the argument type it is read as ([`Real`], [`Int`],
/// and options and pairs of them).
pub trait Numeric: Sized {
    type Arg: for<'a, 'py> FromPyObject<'a, 'py, Error = PyErr>;
    fn from_arg(a: Self::Arg) -> Self;
}

impl Numeric for f64 {
    type Arg = Real;
    fn from_arg(a: Real) -> f64 {
        a.0
    }
}

macro_rules! integers {
    ($($t:ty),*) => {$(
        impl Integer for $t {}
        impl Numeric for $t {
            type Arg = Int<$t>;
            fn from_arg(a: Int<$t>) -> $t {
                a.0
            }
        }
    )*};
}
integers!(usize, u64, u32, i64);

impl<T: Numeric> Numeric for Option<T> {
    type Arg = Option<T::Arg>;
    fn from_arg(a: Option<T::Arg>) -> Self {
        a.map(T::from_arg)
    }
}

impl<A: Numeric, B: Numeric> Numeric for (A, B) {
    type Arg = (A::Arg, B::Arg);
    fn from_arg((a, b): (A::Arg, B::Arg)) -> Self {
        (A::from_arg(a), B::from_arg(b))
    }
}

/// Every numeric parameter of a `#[pyfunction]` / `#[pymethods]` function is declared
/// `#[pyo3(from_py_with = number)] name: f64` (or `usize`, `Option<f64>`, `(f64, f64)`, ...):
/// read as [`Real`] / [`Int`], so that a bool raises `TypeError` instead of passing as 1 or 0.
/// (Declaring the parameters as `Real` would do the same, but PyO3 writes a default into the
/// Python signature only when it is a literal of the parameter's type: `kappa = 0.0` stays
/// `kappa=0.0` for an `f64`, while `kappa = Real(0.0)` would show as `kappa=...`.)
pub fn number<T: Numeric>(v: &Bound<'_, PyAny>) -> PyResult<T> {
    v.extract::<T::Arg>().map(T::from_arg)
}

/// A float argument (bools refused: `True` is not a number here).
pub fn extract_f64(name: &str, v: &Bound<'_, PyAny>, allowed: &str) -> PyResult<f64> {
    if is_bool(v) {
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
/// in, NaN out would hide the mistake) and pass `check`. A bool is refused ([`scalar_bool`]).
pub fn elementwise<'py>(
    py: Python<'py>,
    name: &str,
    v: &Bound<'py, PyAny>,
    check: impl Fn(f64) -> Result<(), String>,
    f: impl Fn(f64) -> f64,
) -> PyResult<Bound<'py, PyAny>> {
    let ok = |x: f64| finite(name, x).and_then(|x| check(x).map_err(value_err));
    scalar_bool(name, v)?;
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

/// Refuses a bool given for a float-or-array argument `name` (`StepMap.next(True)` was
/// `next(1.0)`); arrays of bools are refused by [`real_array`].
pub fn scalar_bool(name: &str, v: &Bound<'_, PyAny>) -> PyResult<()> {
    if is_bool(v) {
        return Err(value_err(format!(
            "invalid {name} = {}: expected a number or an array of numbers, not a bool",
            repr(v)
        )));
    }
    Ok(())
}

/// A Python int or float, or a NumPy integer or float scalar (bools are refused before).
fn is_real_scalar(py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<bool> {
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

/// A NumPy dtype kind of real numbers: integers, unsigned integers and floats. Bools (kind `b`)
/// are not: NumPy would read them as 0 and 1, and a mask passed where numbers belong would go
/// unnoticed, as a single bool would.
fn is_real_kind(kind: &str) -> bool {
    matches!(kind, "i" | "u" | "f")
}

/// `numpy.asarray(v, dtype=float64)` of an array of numbers: a masked array (whose mask the
/// conversion would drop), complex numbers (whose imaginary part it would drop), bools, strings
/// and other objects are refused, naming the array.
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
    // NumPy 2 allows 64 dimensions, rust-numpy 32 (past them it panicked).
    let ndim: usize = raw.getattr("ndim")?.extract()?;
    if ndim > 32 {
        return Err(bad(&format!("{ndim} dimensions: expected at most 32")));
    }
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
