//! `benthic.kinematics.reduce`: tracks given as NumPy arrays (frames x parts x 2, with times), as
//! `movement`'s pose datasets hold them, reduced by the same pipeline as `benthic kinematics`
//! (`benthic_tasks::kinematics::run_tracks`; `benthic_kinematics::track::RawTrack::from_arrays`).

use crate::convert::value_err;
use crate::domains::kinematics_result;
use crate::result::{task_err, PyTaskResult};
use crate::settings::{kwargs_val, Val};
use benthic_kinematics::track::{LengthUnit, RawTrack};
use benthic_tasks as t;
use numpy::{PyReadonlyArray1, PyReadonlyArray2, PyReadonlyArray3};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// One track as Python gives it: name, times (s) or `None` (frame numbers), part names, points
/// (frames x parts x 2), confidence (frames x parts) or `None`, units, whether y grows downward.
type PyTrack<'py> = (
    String,
    Option<PyReadonlyArray1<'py, f64>>,
    Vec<String>,
    PyReadonlyArray3<'py, f64>,
    Option<PyReadonlyArray2<'py, f64>>,
    String,
    bool,
);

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
        let shape = points.as_array().shape().to_vec();
        if shape[1] != parts.len() || shape[2] != 2 {
            return Err(value_err(format!(
                "{name}: points of shape {shape:?} for {} part name(s): expected (frames, {}, 2)",
                parts.len(),
                parts.len()
            )));
        }
        let flat: Vec<f64> = points.as_array().iter().copied().collect();
        let time: Option<Vec<f64>> = time.map(|t| t.as_array().iter().copied().collect());
        let conf: Option<Vec<f64>> = confidence.map(|c| c.as_array().iter().copied().collect());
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
