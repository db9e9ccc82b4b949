//! Animal kinematics: tracked pelvis, mouth and leg tips reduced to Fig. 1C-D and Table 1 of
//! "Models of benthic bipedalism" (Methods, "Animal data"; docs/model.md section 7).
//!
//! * [`track`]: one reader per format ([`TrackReader`]: Kinovea's CSV and text trajectory
//!   exports, DeepLabCut's CSV of one or several animals, SLEAP's analysis CSV, a plain CSV) and
//!   tracks from arrays; calibration (px per cm, fps), regular time, gap filling, clear errors
//!   naming file, row, column.
//! * [`loess`]: MATLAB's `smooth(..., 'loess')` (local quadratic, tricube weights, span 10 %).
//! * [`reduce`]: centreline, leg angles, velocity, nondimensionalisation (1.15 cm, 1.1 Hz),
//!   stance/swing, footfalls, slip, steady part, and the Table 1 statistics through
//!   [`benthic_model::metrics`] (the definitions the simulator uses).
//! * [`synth`]: the synthetic dataset made by the simulator, with the true values.
//!
//! ```
//! use benthic_kinematics::{synth, track, reduce};
//! let rig = synth::Rig::default();
//! let ind = &synth::default_individuals()[0];
//! let sim = synth::simulate(ind, &rig, false);
//! let text = synth::write_plain(&sim, &rig);
//! let raw = track::read_str("skate1.csv", &text, None, &Default::default()).unwrap();
//! let tr = track::prepare(&raw, &Default::default()).unwrap();
//! let a = reduce::analyze(&tr, &Default::default()).unwrap();
//! assert!((a.table.phi.mean - 180.0).abs() < 1.0);
//! assert!((a.table.alpha_p.mean - ind.alpha0).abs() < 1e-3);
//! ```
#![forbid(unsafe_code)]
#![warn(missing_docs)]

pub mod error;
pub mod loess;
pub mod reduce;
pub mod synth;
pub mod track;

pub use error::KinematicsError;
pub use reduce::{analyze, Analysis, AnalysisOptions, Step, TableRow};
pub use track::{
    prepare, read_file, read_str, BodyParts, Format, PrepareOptions, ReadOptions, Track,
    TrackReader, View,
};

/// Reads and reduces one file.
pub fn process_file(
    path: &std::path::Path,
    format: Option<Format>,
    read: &ReadOptions,
    prep: &PrepareOptions,
    analysis: &AnalysisOptions,
) -> Result<(Track, Analysis), KinematicsError> {
    let raw = read_file(path, format, read)?;
    let track = prepare(&raw, prep)?;
    let a = analyze(&track, analysis)?;
    Ok((track, a))
}
