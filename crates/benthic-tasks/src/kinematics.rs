//! The animal kinematics pipeline (paper Methods, Fig. 1C-D, Table 1): tracked pelvis, mouth and
//! leg tips from Kinovea (CSV or text export), DeepLabCut (single- or multi-animal), SLEAP or a
//! plain CSV (or arrays, [`run_tracks`]), smoothed by MATLAB-rule LOESS, reduced to the
//! per-individual means and standard deviations of Table 1.

use crate::{input, Result};
use benthic_kinematics::reduce::Analysis;
use benthic_kinematics::track::RawTrack;
use benthic_kinematics::track::{
    BodyParts, Format, LengthUnit, PrepareOptions, ReadOptions, TimeUnit, Track, View,
};
use benthic_kinematics::{analyze, prepare, process_file, AnalysisOptions};
use serde::{Deserialize, Serialize};
use std::path::PathBuf;

/// The direction of the file's y axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum YAxis {
    /// y grows upward.
    Up,
    /// y grows downward (image rows).
    Down,
}

/// The files and how to read and reduce them.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct KinematicsSettings {
    /// Tracked files, one individual each.
    pub files: Vec<PathBuf>,
    /// File format (none: detect from the header).
    #[serde(deserialize_with = "benthic_io::auto::deserialize")]
    pub format: Option<Format>,
    /// Pixels per centimetre (files in pixels that do not carry it).
    pub px_per_cm: Option<f64>,
    /// Frames per second (files that number frames instead of giving times).
    pub fps: Option<f64>,
    /// Leg length L (cm) for nondimensional lengths (none: the file's, else 1.15).
    pub leg_length_cm: Option<f64>,
    /// Leg-switching frequency omega (Hz) for nondimensional time (none: the file's, else 1.1).
    pub frequency_hz: Option<f64>,
    /// Body-part names: pelvis, mouth, left leg tip, right leg tip.
    pub parts: Vec<String>,
    /// LOESS span for the pelvis: a fraction of the points (< 1) or a number of points.
    pub span: f64,
    /// Steady steps in the statistics.
    pub steps: usize,
    /// Longest run of missing frames that is interpolated.
    pub max_gap: usize,
    /// DeepLabCut likelihood below which a point is missing.
    pub pcutoff: f64,
    /// The animal of a multi-animal file: DeepLabCut's individual or SLEAP's track (none: the
    /// file's only one).
    pub individual: Option<String>,
    /// Unit of a time column whose header does not say (Kinovea; none: from the frame interval).
    pub time_unit: Option<TimeUnit>,
    /// Coordinate units of files whose header does not say (Kinovea's exports).
    pub units: Option<LengthUnit>,
    /// Direction of the y axis in the file (none: the format's convention).
    #[serde(deserialize_with = "benthic_io::auto::deserialize")]
    pub y_axis: Option<YAxis>,
    /// Camera view (a ventral view is mirrored).
    pub view: View,
    /// A leg tip is on the ground while its speed is below this fraction of the median pelvis speed.
    pub stance_threshold: f64,
    /// Per-step speeds within this fraction of the final speed count as steady.
    pub steady_tolerance: f64,
}

impl Default for KinematicsSettings {
    fn default() -> Self {
        KinematicsSettings {
            files: Vec::new(),
            format: None,
            px_per_cm: None,
            fps: None,
            leg_length_cm: None,
            frequency_hz: None,
            parts: ["pelvis", "mouth", "left_foot", "right_foot"]
                .map(String::from)
                .to_vec(),
            span: 0.1,
            steps: 10,
            max_gap: 5,
            pcutoff: 0.6,
            individual: None,
            time_unit: None,
            units: None,
            y_axis: None,
            view: View::Dorsal,
            stance_threshold: 0.3,
            steady_tolerance: 0.02,
        }
    }
}

/// The options of the kinematics crate that the settings stand for.
pub struct PipelineOptions {
    /// The forced format, if any.
    pub format: Option<Format>,
    /// Reading.
    pub read: ReadOptions,
    /// Preparing the track.
    pub prepare: PrepareOptions,
    /// The reduction.
    pub analysis: AnalysisOptions,
}

impl KinematicsSettings {
    /// The settings for these files, everything else at its default.
    pub fn for_files(files: Vec<PathBuf>) -> Self {
        KinematicsSettings {
            files,
            ..KinematicsSettings::default()
        }
    }

    /// Checks every field and returns the pipeline's options.
    pub fn validate(&self) -> Result<PipelineOptions> {
        if self.parts.len() != 4 || self.parts.iter().any(|p| p.trim().is_empty()) {
            return Err(input(format!(
                "invalid parts = {:?}: expected four comma-separated names (pelvis, mouth, left leg tip, right leg tip)",
                self.parts.join(",")
            )));
        }
        for (name, v) in [("px_per_cm", self.px_per_cm), ("fps", self.fps)] {
            if let Some(v) = v {
                benthic_kinematics::track::check_calibration(name, v)?;
            }
        }
        if !(0.0..=1.0).contains(&self.pcutoff) {
            return Err(input(format!(
                "invalid pcutoff = {}: expected a likelihood in [0, 1]",
                crate::show(self.pcutoff)
            )));
        }
        if let Some(i) = self.individual.as_ref().filter(|i| i.trim().is_empty()) {
            return Err(input(format!(
                "invalid individual = {i:?}: expected the name of an individual or track of the file"
            )));
        }
        let prepare = PrepareOptions {
            parts: BodyParts {
                pelvis: self.parts[0].trim().into(),
                mouth: self.parts[1].trim().into(),
                left_foot: self.parts[2].trim().into(),
                right_foot: self.parts[3].trim().into(),
            },
            px_per_cm: self.px_per_cm,
            fps: self.fps,
            y_down: self.y_axis.map(|y| y == YAxis::Down),
            view: self.view,
            max_gap: self.max_gap,
            ..PrepareOptions::default()
        };
        let analysis = AnalysisOptions {
            leg_length_cm: self.leg_length_cm,
            frequency_hz: self.frequency_hz,
            span: self.span,
            steps: self.steps,
            stance_threshold: self.stance_threshold,
            steady_tolerance: self.steady_tolerance,
            ..AnalysisOptions::default()
        };
        analysis.validate()?;
        Ok(PipelineOptions {
            format: self.format,
            read: ReadOptions {
                pcutoff: self.pcutoff,
                individual: self.individual.clone(),
                time_unit: self.time_unit,
                units: self.units,
            },
            prepare,
            analysis,
        })
    }
}

/// One individual's result.
pub struct Individual {
    /// Name (the file stem).
    pub name: String,
    /// The prepared track.
    pub track: Track,
    /// The reduction.
    pub analysis: Analysis,
}

/// Every individual, and what the pipeline had to repair or could not find.
pub struct KinematicsResult {
    /// One per file, in order.
    pub individuals: Vec<Individual>,
    /// Notes on interpolated gaps, trimmed frames and short steady parts, one line each.
    pub warnings: Vec<String>,
}

/// Reads and reduces every file.
pub fn run(a: &KinematicsSettings) -> Result<KinematicsResult> {
    let o = a.validate()?;
    if a.files.is_empty() {
        return Err(input(
            "no input files: give one or more tracked CSV files (or --synth DIR)",
        ));
    }
    let mut done = Vec::new();
    for f in &a.files {
        let name = f
            .file_stem()
            .map(|s| s.to_string_lossy().to_string())
            .unwrap_or_else(|| "track".into());
        done.push((
            name,
            process_file(f, o.format, &o.read, &o.prepare, &o.analysis)?,
        ));
    }
    collect(a, done)
}

/// Reduces tracks given as read ([`RawTrack::from_arrays`]: Python's NumPy arrays and
/// `movement` datasets), named; `a.files`, `a.format` and the reader settings are not used.
pub fn run_tracks(
    a: &KinematicsSettings,
    tracks: &[(String, RawTrack)],
) -> Result<KinematicsResult> {
    let o = a.validate()?;
    if tracks.is_empty() {
        return Err(input("no tracks: give one or more"));
    }
    let mut done = Vec::new();
    for (name, raw) in tracks {
        let track = prepare(raw, &o.prepare)?;
        let analysis = analyze(&track, &o.analysis)?;
        done.push((name.clone(), (track, analysis)));
    }
    collect(a, done)
}

/// Names the individuals uniquely and notes what was repaired.
fn collect(
    a: &KinematicsSettings,
    done: Vec<(String, (Track, Analysis))>,
) -> Result<KinematicsResult> {
    let mut individuals = Vec::new();
    let mut warnings = Vec::new();
    let mut names = std::collections::HashSet::new();
    for (name, (track, analysis)) in done {
        let mut name = name;
        while !names.insert(name.clone()) {
            name.push('_');
        }
        for g in &track.gaps {
            warnings.push(format!(
                "{}: interpolated {} missing frame(s) of {} between rows {} and {}",
                track.file, g.frames, g.part, g.after_row, g.before_row
            ));
        }
        // A calibration given beside the file's own (its `# px_per_cm` line) is used, and said:
        // the file may be right and the option a slip.
        let differs = |given: f64, file: f64| (given - file).abs() > 1e-9 * file.abs();
        if let (Some(used), Some(file)) = (track.px_per_cm, track.meta.px_per_cm) {
            if differs(used, file) {
                warnings.push(format!(
                    "{}: --px-per-cm {} overrides the file's px_per_cm = {}",
                    track.file,
                    benthic_model::show(used),
                    benthic_model::show(file)
                ));
            }
        }
        // A frame rate given for a file whose time column gives times is not used; one given
        // beside the file's own `# fps` overrides it. Either may be a slip, so both are said.
        if let Some(given) = a.fps {
            if !track.time_in_frames {
                warnings.push(format!(
                    "{}: --fps {} is not used: the file's time column gives times (its frame rate is {})",
                    track.file,
                    benthic_model::show(given),
                    // The times are printed rounded: six significant digits say the rate.
                    benthic_model::show_significant(track.fps, 6)
                ));
            } else if let Some(file) = track.meta.fps.filter(|&f| differs(given, f)) {
                warnings.push(format!(
                    "{}: --fps {} overrides the file's fps = {}",
                    track.file,
                    benthic_model::show(given),
                    benthic_model::show(file)
                ));
            }
        }
        if track.trimmed != (0, 0) {
            warnings.push(format!(
                "{}: trimmed {} frame(s) at the start and {} at the end (a point missing)",
                track.file, track.trimmed.0, track.trimmed.1
            ));
        }
        if analysis.used_steps < a.steps {
            warnings.push(format!(
                "{}: only {} steady step(s) found, statistics over those (asked for {})",
                track.file, analysis.used_steps, a.steps
            ));
        }
        individuals.push(Individual {
            name,
            track,
            analysis,
        });
    }
    Ok(KinematicsResult {
        individuals,
        warnings,
    })
}
