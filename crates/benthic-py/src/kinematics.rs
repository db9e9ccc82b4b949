//! `benthic.kinematics.reduce`: tracks given as NumPy arrays (frames x parts x 2, with times), as
//! `movement`'s pose datasets hold them, reduced by the same pipeline as `benthic kinematics`
//! (`benthic_tasks::kinematics::run_tracks`; `benthic_kinematics::track::RawTrack::from_arrays`).

use crate::convert::{real_array, repr, value_err};
use crate::domains::kinematics_result;
use crate::result::{task_err, PyTaskResult};
use crate::settings::{kwargs_val, Val};
use benthic_kinematics::track::{LengthUnit, RawTrack};
use benthic_tasks as t;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyString};

/// One track as Python gives it: name, times (s) or `None` (frame numbers), part names, points
/// (frames x parts x 2), confidence (frames x parts) or `None`, units, whether y grows downward.
/// The arrays are anything NumPy reads as real numbers.
type PyTrack<'py> = (
    String,
    Option<Bound<'py, PyAny>>,
    Bound<'py, PyAny>,
    Bound<'py, PyAny>,
    Option<Bound<'py, PyAny>>,
    String,
    bool,
);

/// The part names: any iterable of values but a string, each read as `str(value)`; at most
/// `limit` (the points' parts) are read, so an endless iterator is refused, not followed.
fn part_names(parts: &Bound<'_, PyAny>, limit: usize) -> PyResult<Vec<String>> {
    let bad = |why: &str| value_err(format!("invalid parts = {}: {why}", repr(parts)));
    if parts.is_instance_of::<PyString>() || parts.is_instance_of::<PyBytes>() {
        return Err(bad("expected a list of part names"));
    }
    let mut names = Vec::new();
    for p in parts
        .try_iter()
        .map_err(|_| bad("expected a list of part names"))?
    {
        if names.len() == limit {
            return Err(bad(&format!(
                "more than the {limit} part(s) the points have"
            )));
        }
        names.push(p?.str()?.to_string());
    }
    Ok(names)
}

/// `a` as real numbers in row-major order, with its shape, refused (naming the track and the
/// array) unless it has `ndim` dimensions (`None`: any).
fn real_values(
    py: Python<'_>,
    a: &Bound<'_, PyAny>,
    track: &str,
    what: &str,
    ndim: Option<(usize, &str)>,
) -> PyResult<(Vec<f64>, Vec<usize>)> {
    let arr = real_array(py, a, &format!("{track}: invalid {what}"))?;
    let view = arr.as_array();
    let shape = view.shape().to_vec();
    if let Some((n, expected)) = ndim.filter(|(n, _)| shape.len() != *n) {
        return Err(value_err(format!(
            "{track}: {what} of shape {shape:?}: expected {expected} ({n} dimensions)"
        )));
    }
    Ok((view.iter().copied().collect(), shape))
}

/// Reduces tracks given as arrays; keywords are the settings of `benthic kinematics` (as for
/// `benthic.kinematics(files, ...)`; `pcutoff` applies to the confidence given). Returns what
/// `benthic.kinematics(files)` returns.
#[pyfunction]
#[pyo3(signature = (tracks, **settings))]
pub fn kinematics_arrays(
    py: Python<'_>,
    tracks: Vec<PyTrack<'_>>,
    settings: Option<&Bound<'_, PyDict>>,
) -> PyResult<PyTaskResult> {
    let Val::Map(m) = kwargs_val(settings)? else {
        unreachable!("keywords are a map")
    };
    let s: t::kinematics::KinematicsSettings =
        crate::settings::from_val("kinematics", Val::Map(m))?;
    let mut raws = Vec::with_capacity(tracks.len());
    for (name, time, parts, points, confidence, units, y_down) in tracks {
        let units: LengthUnit = serde_json::from_value(serde_json::json!(units)).map_err(|_| {
            value_err(format!(
                "invalid units = {units:?}: expected px, mm, cm or m"
            ))
        })?;
        let (flat, shape) = real_values(
            py,
            &points,
            &name,
            "points",
            Some((3, "(frames, parts, 2)")),
        )?;
        let parts = part_names(&parts, shape[1])?;
        if shape[1] != parts.len() || shape[2] != 2 {
            return Err(value_err(format!(
                "{name}: points of shape {shape:?} for {} part name(s): expected (frames, {}, 2)",
                parts.len(),
                parts.len()
            )));
        }
        let time = match time {
            Some(t) => Some(real_values(py, &t, &name, "time", None)?.0),
            None => None,
        };
        let conf = match confidence {
            Some(c) => {
                Some(real_values(py, &c, &name, "confidence", Some((2, "(frames, parts)")))?.0)
            }
            None => None,
        };
        let raw = RawTrack::from_arrays(
            &name,
            time.as_deref(),
            &parts,
            &flat,
            conf.as_deref().map(|c| (c, s.pcutoff)),
            units.units(),
            y_down,
        )
        .map_err(value_err)?;
        raws.push((name, raw));
    }
    let r = py
        .detach(|| t::kinematics::run_tracks(&s, &raws))
        .map_err(task_err)?;
    kinematics_result(py, &s, r)
}
