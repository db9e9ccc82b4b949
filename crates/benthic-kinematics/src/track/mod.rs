//! Reading tracked points (paper, Methods, "Animal data"; docs/model.md section 7): one reader per
//! file format behind [`TrackReader`], then calibration, a regular time base and gap filling
//! ([`prepare`]) to the [`Track`] the reduction to Fig. 1C-D and Table 1 works on.
//!
//! # Formats
//! * [`Format::Plain`] ([`plain`]): this crate's own CSV, written by the synthetic generator.
//! * [`Format::Kinovea`] ([`kinovea`]): Kinovea's CSV trajectory export.
//! * [`Format::KinoveaTxt`] ([`kinovea_txt`]): Kinovea's gnuplot text trajectory export.
//! * [`Format::Dlc`] ([`dlc`]): DeepLabCut's CSV of `analyze_videos` (single- or multi-animal).
//! * [`Format::Sleap`] ([`sleap`]): SLEAP's analysis CSV.
//! * [`Format::Arrays`]: points given as arrays ([`RawTrack::from_arrays`], Python).
//!
//! [`read_str`] and [`read_file`] take a format or detect it from the first lines ([`detect`]).
//! A new format is a file here with a unit struct implementing [`TrackReader`] (and, to be
//! detected, [`TrackReader::recognizes`]) plus one line in the list of formats below
//! (`formats!`), which gives [`Format`] its variant, name, [`Format::ALL`] entry and reader.
//!
//! # Missing data
//! Frames where any body part is missing at the start or the end are trimmed. Inside, runs of at
//! most `max_gap` missing frames (a missing cell, or frames absent from the time column) are
//! filled by linear interpolation and reported; longer runs are an error naming the rows.

use crate::KinematicsError;
use benthic_model::show_significant;
use serde::{Deserialize, Serialize};

pub mod dlc;
mod fields;
pub mod kinovea;
pub mod kinovea_txt;
pub mod plain;
pub mod sleap;
mod table;

pub use dlc::DlcReader;
pub use kinovea::KinoveaReader;
pub use kinovea_txt::KinoveaTxtReader;
pub use plain::PlainReader;
pub use sleap::SleapReader;

/// A reader of one file format.
pub trait TrackReader: Sync {
    /// Reads `text`; `file` names it in errors.
    fn read(
        &self,
        file: &str,
        text: &str,
        options: &ReadOptions,
    ) -> Result<RawTrack, KinematicsError>;

    /// Whether a line at the top of a file shows this format ([`detect`]): `line` is trimmed
    /// (without a byte-order mark), `first_cell` its first cell, lower case, without quotes.
    /// Not detected by default.
    fn recognizes(&self, line: &str, first_cell: &str) -> bool {
        let _ = (line, first_cell);
        false
    }
}

/// Defines [`Format`] from one line per format: doc, variant, name, reader.
macro_rules! formats {
    ($($(#[doc = $doc:literal])* $variant:ident = $name:literal => $reader:path;)+) => {
        /// A file format.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
        pub enum Format {
            $($(#[doc = $doc])* #[serde(rename = $name)] $variant,)+
        }

        impl Format {
            /// Every format, in the order [`detect`] asks them.
            pub const ALL: [Format; [$($name),+].len()] = [$(Format::$variant),+];

            /// The format's name as the CLI writes it.
            pub fn name(self) -> &'static str {
                match self {
                    $(Format::$variant => $name,)+
                }
            }

            /// Its reader.
            pub fn reader(self) -> &'static dyn TrackReader {
                match self {
                    $(Format::$variant => &$reader,)+
                }
            }
        }
    };
}

formats! {
    /// Kinovea's gnuplot text trajectory export (`# name` blocks of `t x y`).
    KinoveaTxt = "kinovea-txt" => KinoveaTxtReader;
    /// Kinovea's CSV trajectory export.
    Kinovea = "kinovea" => KinoveaReader;
    /// DeepLabCut's CSV (single- or multi-animal).
    Dlc = "dlc" => DlcReader;
    /// SLEAP's analysis CSV.
    Sleap = "sleap" => SleapReader;
    /// The plain CSV of this crate.
    Plain = "plain" => PlainReader;
    /// Points given as arrays (Python's `benthic.kinematics`), not a file.
    Arrays = "arrays" => ArraysReader;
}

/// The reader of [`Format::Arrays`]: arrays are not read from text ([`RawTrack::from_arrays`]).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct ArraysReader;

impl TrackReader for ArraysReader {
    fn read(&self, file: &str, _: &str, _: &ReadOptions) -> Result<RawTrack, KinematicsError> {
        Err(KinematicsError::format(
            file,
            "the format \"arrays\" is for points given as arrays (Python), not a file: give another --format",
        ))
    }
}

impl std::fmt::Display for Format {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// A format name that is not one of [`Format::ALL`].
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct UnknownFormat(pub String);

impl std::fmt::Display for UnknownFormat {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let names: Vec<&str> = Format::ALL.iter().map(|x| x.name()).collect();
        write!(
            f,
            "unknown format {:?}: expected {}",
            self.0,
            names.join(", ")
        )
    }
}

impl std::error::Error for UnknownFormat {}

impl std::str::FromStr for Format {
    type Err = UnknownFormat;
    /// Parses a name of [`Format::name`] (any case).
    ///
    /// ```
    /// use benthic_kinematics::track::Format;
    /// for f in Format::ALL {
    ///     assert_eq!(f.to_string().parse::<Format>(), Ok(f));
    /// }
    /// assert_eq!("DLC".parse::<Format>(), Ok(Format::Dlc));
    /// assert_eq!("sleap".parse::<Format>(), Ok(Format::Sleap));
    /// assert!("lightningpose".parse::<Format>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, UnknownFormat> {
        Format::ALL
            .into_iter()
            .find(|f| f.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| UnknownFormat(s.to_string()))
    }
}

/// Coordinate units of a file.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Units {
    /// Pixels (needs a calibration).
    Px,
    /// A length unit, given as centimetres per unit (cm: 1, mm: 0.1, m: 100).
    Length(f64),
}

/// Calibration and run settings a file may carry (plain format) or the user gives.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Meta {
    /// Pixels per centimetre.
    pub px_per_cm: Option<f64>,
    /// Frames per second.
    pub fps: Option<f64>,
    /// Leg length (cm).
    pub leg_length_cm: Option<f64>,
    /// Leg-switching frequency (Hz).
    pub frequency_hz: Option<f64>,
    /// Whether y grows downward (image rows).
    pub y_down: Option<bool>,
}

/// One body part's column of points as read.
#[derive(Debug, Clone, PartialEq)]
pub struct RawPart {
    /// Body-part name.
    pub name: String,
    /// Header of its x column.
    pub x_column: String,
    /// Header of its y column.
    pub y_column: String,
    /// Points per frame (`None`: missing).
    pub points: Vec<Option<[f64; 2]>>,
}

/// A file as read: times (or frame numbers), rows and every body part.
#[derive(Debug, Clone, PartialEq)]
pub struct RawTrack {
    /// The file (as given).
    pub file: String,
    /// Its format.
    pub format: Format,
    /// 1-based line of the (last) header row.
    pub header_row: usize,
    /// Header of the time column.
    pub time_column: String,
    /// Time in seconds, or frame numbers when `time_is_frames`.
    pub time: Vec<f64>,
    /// Whether `time` holds frame numbers.
    pub time_is_frames: bool,
    /// 1-based line of each frame.
    pub rows: Vec<usize>,
    /// Every body part of the file.
    pub parts: Vec<RawPart>,
    /// Coordinate units.
    pub units: Units,
    /// Calibration found in the file.
    pub meta: Meta,
}

/// The unit of a time column whose header does not say it: Kinovea writes its bare `"Time"` in
/// the unit of its time-code preference (`Metadata.GetNumericalTime`): seconds rounded to the
/// millisecond (the default), frame numbers, milliseconds, microseconds, hundredths of a minute or
/// ten-thousandths of an hour.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum TimeUnit {
    /// Seconds.
    #[serde(rename = "s")]
    S,
    /// Milliseconds.
    #[serde(rename = "ms")]
    Ms,
    /// Microseconds.
    #[serde(rename = "us")]
    Us,
    /// Hundredths of a minute (0.6 s).
    #[serde(rename = "hundredth-min")]
    HundredthMin,
    /// Ten-thousandths of an hour (0.36 s).
    #[serde(rename = "ten-thousandth-h")]
    TenThousandthH,
    /// Frame numbers (the frame rate is needed).
    #[serde(rename = "frames")]
    Frames,
}

impl TimeUnit {
    /// Every unit, in the order messages list them.
    pub const ALL: [TimeUnit; 6] = [
        TimeUnit::S,
        TimeUnit::Ms,
        TimeUnit::Us,
        TimeUnit::HundredthMin,
        TimeUnit::TenThousandthH,
        TimeUnit::Frames,
    ];

    /// Its name as `--time-unit` spells it: `s`, `ms`, `us`, `hundredth-min`,
    /// `ten-thousandth-h`, `frames`.
    pub fn name(self) -> &'static str {
        match self {
            TimeUnit::S => "s",
            TimeUnit::Ms => "ms",
            TimeUnit::Us => "us",
            TimeUnit::HundredthMin => "hundredth-min",
            TimeUnit::TenThousandthH => "ten-thousandth-h",
            TimeUnit::Frames => "frames",
        }
    }

    /// Seconds per unit (`None` for frame numbers).
    pub fn seconds(self) -> Option<f64> {
        match self {
            TimeUnit::S => Some(1.0),
            TimeUnit::Ms => Some(1e-3),
            TimeUnit::Us => Some(1e-6),
            TimeUnit::HundredthMin => Some(0.6),
            TimeUnit::TenThousandthH => Some(0.36),
            TimeUnit::Frames => None,
        }
    }

    /// The names for a message: `s, ms, us, hundredth-min, ten-thousandth-h or frames`.
    pub fn choices() -> String {
        let names: Vec<&str> = TimeUnit::ALL.iter().map(|u| u.name()).collect();
        format!(
            "{} or {}",
            names[..names.len() - 1].join(", "),
            names[names.len() - 1]
        )
    }
}

/// The frame rates (frames per second) a bare time column is taken to have when its unit is
/// detected ([`detect_time_unit`]): from a time-lapse at 1 fps to a high-speed camera at 10000.
pub const PLAUSIBLE_FPS: (f64, f64) = (1.0, 10_000.0);

/// A coordinate unit by name, for files whose header does not say it (Kinovea's exports).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum LengthUnit {
    /// Pixels (needs `px_per_cm`).
    Px,
    /// Millimetres.
    Mm,
    /// Centimetres.
    Cm,
    /// Metres.
    M,
}

impl LengthUnit {
    /// As [`Units`].
    pub fn units(self) -> Units {
        match self {
            LengthUnit::Px => Units::Px,
            LengthUnit::Mm => Units::Length(0.1),
            LengthUnit::Cm => Units::Length(1.0),
            LengthUnit::M => Units::Length(100.0),
        }
    }
}

impl RawTrack {
    /// A track from arrays (Python's `benthic.kinematics`): `points` holds frames x parts x 2
    /// numbers in row-major order (NaN: missing), `names` the parts, `time` seconds per frame
    /// (`None`: frame numbers, `fps` needed), `confidence` frames x parts scores with the
    /// DeepLabCut cut-off ([`confident`]) if given. Frame `k` is "row" `k + 1` in messages.
    pub fn from_arrays(
        source: &str,
        time: Option<&[f64]>,
        names: &[String],
        points: &[f64],
        confidence: Option<(&[f64], f64)>,
        units: Units,
        y_down: bool,
    ) -> Result<RawTrack, KinematicsError> {
        let parts = names.len();
        if parts == 0 || !points.len().is_multiple_of(2 * parts) {
            return Err(KinematicsError::format(
                source,
                format!(
                    "{} numbers of points for {parts} part name(s): expected frames x {parts} x 2",
                    points.len()
                ),
            ));
        }
        let n = points.len() / (2 * parts);
        if let Some((c, _)) = confidence.filter(|(c, _)| c.len() != n * parts) {
            return Err(KinematicsError::format(
                source,
                format!(
                    "{} confidence scores for {n} frames x {parts} parts",
                    c.len()
                ),
            ));
        }
        let mut seen = std::collections::HashSet::new();
        for name in names {
            if name.trim().is_empty() || !seen.insert(name.as_str()) {
                return Err(KinematicsError::format(
                    source,
                    format!(
                        "part name {:?} is empty or given twice",
                        fields::short(name)
                    ),
                ));
            }
        }
        let time_is_frames = time.is_none();
        let time = match time {
            Some(t) if t.len() != n => {
                return Err(KinematicsError::format(
                    source,
                    format!("{} times for {n} frames of points", t.len()),
                ))
            }
            Some(t) => t.to_vec(),
            None => (0..n).map(|k| k as f64).collect(),
        };
        let column = if time_is_frames { "frame" } else { "time" };
        for (k, t) in time.iter().enumerate() {
            if !t.is_finite() {
                return Err(KinematicsError::cell(
                    source,
                    k + 1,
                    column,
                    format!("{} is not a finite time", benthic_model::show(*t)),
                ));
            }
        }
        let raw_parts = names
            .iter()
            .enumerate()
            .map(|(p, name)| RawPart {
                name: name.clone(),
                x_column: format!("{name} x"),
                y_column: format!("{name} y"),
                points: (0..n)
                    .map(|k| {
                        let i = 2 * (k * parts + p);
                        let (x, y) = (points[i], points[i + 1]);
                        let sure =
                            confidence.is_none_or(|(c, cut)| confident(c[k * parts + p], cut));
                        (sure && !x.is_nan() && !y.is_nan()).then_some([x, y])
                    })
                    .collect(),
            })
            .collect();
        Ok(RawTrack {
            file: source.into(),
            format: Format::Arrays,
            header_row: 0,
            time_column: column.into(),
            time,
            time_is_frames,
            rows: (1..=n).collect(),
            parts: raw_parts,
            units,
            meta: Meta {
                y_down: Some(y_down),
                ..Meta::default()
            },
        })
    }
}

/// Reader settings.
#[derive(Debug, Clone, PartialEq)]
pub struct ReadOptions {
    /// DeepLabCut likelihood below which a point is missing (a likelihood of 0 always is).
    pub pcutoff: f64,
    /// The animal of a multi-animal file: DeepLabCut's individual, SLEAP's track (`None`: the
    /// file's only one).
    pub individual: Option<String>,
    /// The unit of a time column whose header does not say (`None`: detected from the frame
    /// interval, [`detect_time_unit`]); must agree with the header when it says.
    pub time_unit: Option<TimeUnit>,
    /// Coordinate units of a file that does not say (Kinovea's exports); must agree with the
    /// file when it says.
    pub units: Option<LengthUnit>,
}

impl Default for ReadOptions {
    fn default() -> Self {
        ReadOptions {
            pcutoff: 0.6,
            individual: None,
            time_unit: None,
            units: None,
        }
    }
}

/// Whether a point of this likelihood counts ([`ReadOptions::pcutoff`]): at least the cut-off,
/// and never 0 (DeepLabCut's missing point; pandas re-saves it as `0.0,0.0,0.0`).
pub fn confident(likelihood: f64, pcutoff: f64) -> bool {
    likelihood > 0.0 && likelihood >= pcutoff
}

/// The unit of bare times from their median sampling interval `d`: seconds when `d` seconds is a
/// frame rate in [`PLAUSIBLE_FPS`] and `d` milliseconds is not, milliseconds the other way round.
/// Anything else is refused with a message (to be given `--time-unit`): an interval that fits
/// both (0.1 to 1: 1-10 fps in seconds or 1000-10000 fps in milliseconds, and frame numbers) or
/// neither (microseconds), and times that read as seconds but are not whole milliseconds (Kinovea
/// rounds its seconds to the millisecond) while they are whole hundredths of a minute or
/// ten-thousandths of an hour (Kinovea's other time codes, whose intervals look like seconds).
/// Fewer than two distinct times: seconds (too few frames are refused later).
///
/// ```
/// use benthic_kinematics::track::{detect_time_unit, TimeUnit};
/// assert_eq!(detect_time_unit(&[0.0, 0.04, 0.08, 0.12]), Ok(TimeUnit::S));
/// assert_eq!(detect_time_unit(&[0.0, 40.0, 80.0, 120.0]), Ok(TimeUnit::Ms));
/// assert_eq!(detect_time_unit(&[3.0]), Ok(TimeUnit::S));
/// // Frame numbers, microseconds, hundredths of a minute (Kinovea's round(ms) / 600).
/// assert!(detect_time_unit(&[0.0, 1.0, 2.0, 3.0]).is_err());
/// assert!(detect_time_unit(&[0.0, 36363.64, 72727.27, 109090.9]).is_err());
/// assert!(detect_time_unit(&[0.0, 0.06, 0.1216667, 0.1816667]).is_err());
/// ```
pub fn detect_time_unit(times: &[f64]) -> Result<TimeUnit, String> {
    let show = |x: f64| show_significant(x, 4);
    let mut d: Vec<f64> = times
        .windows(2)
        .map(|w| w[1] - w[0])
        .filter(|d| d.is_finite() && *d > 0.0)
        .collect();
    if d.is_empty() {
        return Ok(TimeUnit::S);
    }
    d.sort_by(f64::total_cmp);
    let d = d[d.len() / 2];
    let (lo, hi) = PLAUSIBLE_FPS;
    let fps = |unit: TimeUnit| 1.0 / (d * unit.seconds().unwrap_or(1.0));
    let plausible = |unit: TimeUnit| (lo..=hi).contains(&fps(unit));
    let give = format!(
        "give time_unit (--time-unit), one of {} (Kinovea's time format preference; frames also needs fps)",
        TimeUnit::choices()
    );
    let rates = format!(
        "{} fps if seconds, {} fps if milliseconds",
        show(fps(TimeUnit::S)),
        show(fps(TimeUnit::Ms))
    );
    let range = format!(
        "{}-{} fps",
        benthic_model::show(lo),
        benthic_model::show(hi)
    );
    match (plausible(TimeUnit::S), plausible(TimeUnit::Ms)) {
        (true, false) => {
            // Whole multiples of 1/per (within the 7 significant digits Kinovea writes).
            let whole = |per: f64| {
                times.iter().all(|t| {
                    let v = t * per;
                    (v - v.round()).abs() <= 2e-6 * v.abs().max(1.0)
                })
            };
            // Kinovea writes round(ms) / 600 for hundredths of a minute, round(ms) / 360 for
            // ten-thousandths of an hour: whole milliseconds once multiplied back.
            let other = [
                (TimeUnit::HundredthMin, 600.0, "hundredths of a minute"),
                (TimeUnit::TenThousandthH, 360.0, "ten-thousandths of an hour"),
            ]
            .into_iter()
            .find(|(_, per, _)| times.len() > 2 && !whole(1000.0) && whole(*per));
            match other {
                Some((unit, _, what)) => Err(format!(
                    "the time unit is not written, and the times (median interval {}) are whole milliseconds as {what} rather than as seconds, as Kinovea's {} time format writes them: {give}",
                    show(d),
                    unit.name()
                )),
                None => Ok(TimeUnit::S),
            }
        }
        (false, true) => Ok(TimeUnit::Ms),
        (true, true) => Err(format!(
            "the time unit is not written, and the median interval {} fits both seconds and milliseconds at {range} ({rates}; frame numbers look like this too): {give}",
            show(d)
        )),
        (false, false) => Err(format!(
            "the time unit is not written, and the median interval {} is a frame rate within {range} neither in seconds nor in milliseconds ({rates}): {give}",
            show(d)
        )),
    }
}

/// Why a frame number (of a frame column, or a time column of frames) is refused, if it is: a
/// frame counts whole frames from 0, and each row's is after the one before (`previous`).
pub(crate) fn frame_problem(frame: f64, previous: Option<f64>) -> Option<String> {
    let show = benthic_model::show;
    if !(frame >= 0.0 && frame.fract() == 0.0) {
        Some(format!(
            "frame {} is not a whole frame number from 0",
            show(frame)
        ))
    } else {
        previous.filter(|&p| frame <= p).map(|p| {
            format!(
                "frame {} does not increase (previous {})",
                show(frame),
                show(p)
            )
        })
    }
}

/// The refusal of an empty (or `NaN`) frame cell.
pub(crate) const MISSING_FRAME: &str = "missing frame number: expected a whole frame number from 0";

/// Reads a file of the given format (`None`: detect it).
pub fn read_file(
    path: &std::path::Path,
    format: Option<Format>,
    opts: &ReadOptions,
) -> Result<RawTrack, KinematicsError> {
    let file = path.display().to_string();
    let text = benthic_io::read_text(path).map_err(|e| {
        if is_hdf5(path) {
            KinematicsError::format(&file, HDF5_REFUSAL)
        } else {
            KinematicsError::format(&file, format!("cannot read: {e}"))
        }
    })?;
    read_str(&file, &text, format, opts)
}

/// The signature at the start of an HDF5 file.
const HDF5_SIGNATURE: [u8; 8] = [0x89, b'H', b'D', b'F', b'\r', b'\n', 0x1a, b'\n'];

/// The refusal of an HDF5 file, with the two ways docs/kinematics.md gives.
const HDF5_REFUSAL: &str = "an HDF5 file (DeepLabCut .h5, SLEAP .analysis.h5 or .slp) is not read here: load it in Python with movement, benthic.kinematics.from_movement(movement.io.load_poses.from_dlc_file(\"video.h5\", fps=30), px_per_cm=40) (or from_sleap_file; docs/python.md), or convert a DeepLabCut .h5 once with pandas: python -c \"import pandas, sys; pandas.read_hdf(sys.argv[1]).to_csv(sys.argv[2])\" video.h5 video.csv (SLEAP: File > Export Analysis CSV)";

/// Whether the file starts with the HDF5 signature (at offset 0, as DeepLabCut and SLEAP write).
fn is_hdf5(path: &std::path::Path) -> bool {
    use std::io::Read;
    let mut head = [0u8; 8];
    std::fs::File::open(path)
        .and_then(|mut f| f.read_exact(&mut head))
        .is_ok_and(|()| head == HDF5_SIGNATURE)
}

/// Reads text of the given format (`None`: detect it); `file` names it in errors.
pub fn read_str(
    file: &str,
    text: &str,
    format: Option<Format>,
    opts: &ReadOptions,
) -> Result<RawTrack, KinematicsError> {
    let format = match format {
        Some(f) => f,
        None => detect(file, text)?,
    };
    // Only DeepLabCut's and SLEAP's files hold several animals: an --individual beside any other
    // was ignored (DeepLabCut's own reader refuses it for a one-animal file).
    if let (Some(i), Format::Plain | Format::Kinovea | Format::KinoveaTxt) =
        (&opts.individual, format)
    {
        return Err(KinematicsError::format(
            file,
            format!(
                "--individual {:?} given, but a {format} file holds one animal (--individual picks one in a multi-animal DeepLabCut or SLEAP file)",
                i.chars().take(40).collect::<String>()
            ),
        ));
    }
    format.reader().read(file, text, opts)
}

/// Detects the format from the first lines: the first line some reader recognizes
/// ([`TrackReader::recognizes`]) decides.
pub fn detect(file: &str, text: &str) -> Result<Format, KinematicsError> {
    for line in text.lines() {
        let l = line.trim().trim_start_matches('\u{feff}');
        if l.is_empty() {
            continue;
        }
        let first = l
            .split([',', ';', '\t'])
            .next()
            .unwrap_or("")
            .trim()
            .trim_matches('"')
            .to_ascii_lowercase();
        if let Some(f) = Format::ALL
            .into_iter()
            .find(|f| f.reader().recognizes(l, &first))
        {
            return Ok(f);
        }
    }
    Err(KinematicsError::format(
        file,
        "cannot tell the format (expected a DeepLabCut 'scorer' row, a Kinovea 'Time' header or '#Kinovea' line, a SLEAP 'track,frame_idx' header or a plain 'frame'/'time_s' header); give format (--format)",
    ))
}

/// The four tracked points the reduction needs, by their names in the files.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct BodyParts {
    /// Pelvic girdle (the centre of mass and hip of the model).
    pub pelvis: String,
    /// Mouth (the centreline runs pelvis -> mouth).
    pub mouth: String,
    /// Left leg tip.
    pub left_foot: String,
    /// Right leg tip.
    pub right_foot: String,
}

impl Default for BodyParts {
    fn default() -> Self {
        BodyParts {
            pelvis: "pelvis".into(),
            mouth: "mouth".into(),
            left_foot: "left_foot".into(),
            right_foot: "right_foot".into(),
        }
    }
}

impl BodyParts {
    /// The names in the order pelvis, mouth, left, right.
    pub fn names(&self) -> [&str; 4] {
        [&self.pelvis, &self.mouth, &self.left_foot, &self.right_foot]
    }
}

/// How the camera saw the animal (a ventral view is a mirror image).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum View {
    /// From above.
    #[default]
    Dorsal,
    /// From below (mirrored: left and right swap).
    Ventral,
}

/// Settings for turning a [`RawTrack`] into a [`Track`].
#[derive(Debug, Clone, PartialEq)]
pub struct PrepareOptions {
    /// The body parts.
    pub parts: BodyParts,
    /// Pixels per centimetre (overrides the file).
    pub px_per_cm: Option<f64>,
    /// Frames per second (overrides the file).
    pub fps: Option<f64>,
    /// Whether y grows downward (overrides the file's convention).
    pub y_down: Option<bool>,
    /// Camera view.
    pub view: View,
    /// Longest run of missing frames that is interpolated.
    pub max_gap: usize,
    /// Fewest frames accepted.
    pub min_frames: usize,
}

impl Default for PrepareOptions {
    fn default() -> Self {
        PrepareOptions {
            parts: BodyParts::default(),
            px_per_cm: None,
            fps: None,
            y_down: None,
            view: View::Dorsal,
            max_gap: 5,
            min_frames: 20,
        }
    }
}

/// A run of missing frames that was filled by interpolation.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct GapReport {
    /// Body part.
    pub part: String,
    /// Line of the last good frame before the gap.
    pub after_row: usize,
    /// Line of the first good frame after it.
    pub before_row: usize,
    /// Frames filled.
    pub frames: usize,
}

/// A calibrated, regular, gap-free track of the four points (cm, seconds, y up, dorsal view).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Track {
    /// The file.
    pub file: String,
    /// The format it was read as.
    pub format: Format,
    /// Time (s), uniformly spaced.
    pub time: Vec<f64>,
    /// Pelvis, mouth, left foot, right foot (cm) per frame.
    pub points: [Vec<[f64; 2]>; 4],
    /// Line in the file of each frame (0 for frames that were absent and interpolated).
    pub rows: Vec<usize>,
    /// Gaps filled.
    pub gaps: Vec<GapReport>,
    /// Frames trimmed at the start and the end (some point missing).
    pub trimmed: (usize, usize),
    /// Calibration used.
    pub px_per_cm: Option<f64>,
    /// Frame rate (1 / time step).
    pub fps: f64,
    /// Whether the file's time column counts frames (turned into seconds with the frame rate
    /// given, or the file's own `# fps`); false when it gives times, and a frame rate given
    /// beside them is not used.
    #[serde(default)]
    pub time_in_frames: bool,
    /// Leg length and frequency the file gave, if any.
    pub meta: Meta,
}

/// The most points (parts x frames) a reader builds from a file whose frames are the union of
/// several lists (Kinovea's text blocks, SLEAP's tracks): bounds the memory a hostile file asks.
pub const MAX_CELLS: usize = 20_000_000;

/// The most frames a regular time grid may hold (frames in the file and filled ones).
pub const MAX_GRID: usize = 10_000_000;

/// The largest magnitude of a coordinate after calibration (cm): 10,000 km, wider than any
/// camera's field at any allowed calibration (1e5 pixels at 1e-3 pixels per cm is 1e8 cm), and
/// small enough that the nondimensional positions (over a leg of at least 1e-3 cm) and their
/// LOESS and derivatives stay finite. A coordinate near `f64::MAX` overflowed the LOESS.
pub const MAX_COORDINATE_CM: f64 = 1e9;

/// The range of each calibration (an option or a file's `# key = value` note), with its unit:
/// wide enough for any camera and animal or robot, narrow enough that the nondimensional
/// positions, times and speeds stay finite and drawable.
pub const CALIBRATION_RANGES: [(&str, f64, f64, &str); 4] = [
    ("px_per_cm", 1e-3, 1e5, "pixels per cm"),
    ("fps", 1e-3, 1e6, "frames per second"),
    ("leg_length_cm", 1e-3, 1e5, "cm"),
    ("frequency_hz", 1e-3, 1e4, "Hz"),
];

/// The allowed range of a calibration named as in [`CALIBRATION_RANGES`] (`_` or `-`).
fn calibration_range(name: &str) -> (f64, f64, &'static str) {
    let key = name.replace('-', "_");
    CALIBRATION_RANGES
        .iter()
        .find(|r| r.0 == key)
        .map_or((f64::MIN_POSITIVE, f64::MAX, ""), |r| (r.1, r.2, r.3))
}

/// The message for a calibration out of its range, if it is: what is allowed.
pub(crate) fn calibration_problem(name: &str, v: f64) -> Option<String> {
    let (lo, hi, unit) = calibration_range(name);
    if v.is_finite() && (lo..=hi).contains(&v) {
        None
    } else {
        Some(format!(
            "a finite number in [{}, {}] ({unit})",
            benthic_model::show(lo),
            benthic_model::show(hi)
        ))
    }
}

/// Checks a calibration setting (`px_per_cm`, `fps`, `leg_length_cm`, `frequency_hz`).
pub fn check_calibration(name: &str, v: f64) -> Result<f64, KinematicsError> {
    match calibration_problem(name, v) {
        None => Ok(v),
        Some(allowed) => Err(KinematicsError::Invalid {
            name: name.into(),
            value: v,
            allowed,
        }),
    }
}

/// Calibrates, checks and gap-fills a [`RawTrack`].
pub fn prepare(raw: &RawTrack, o: &PrepareOptions) -> Result<Track, KinematicsError> {
    let file = raw.file.as_str();
    // At most a few hundred characters: a file may have many thousand parts.
    let available = || fields::list(&raw.parts.iter().map(|p| p.name.clone()).collect::<Vec<_>>());
    for (name, v) in [("px_per_cm", o.px_per_cm), ("fps", o.fps)] {
        if let Some(v) = v {
            check_calibration(name, v)?;
        }
    }
    let names = o.parts.names();
    for (i, name) in names.iter().enumerate() {
        if names[..i].contains(name) {
            return Err(KinematicsError::format(
                file,
                format!(
                    "body part {:?} is named twice in the parts list (pelvis, mouth, left leg tip, right leg tip: four different names)",
                    fields::short(name)
                ),
            ));
        }
    }
    let n = raw.time.len();
    if raw.rows.len() != n || raw.parts.iter().any(|p| p.points.len() != n) {
        return Err(KinematicsError::format(
            file,
            "inconsistent track: the time, the rows and every body part need one entry per frame",
        ));
    }
    let mut sel = Vec::with_capacity(4);
    for name in names {
        let p = raw.parts.iter().find(|p| p.name == name).ok_or_else(|| {
            KinematicsError::UnknownPart {
                file: file.into(),
                row: raw.header_row,
                part: name.into(),
                available: available(),
            }
        })?;
        sel.push(p);
    }
    // Two frames at least: a frame interval is needed.
    let min_frames = o.min_frames.max(2);
    if n < min_frames {
        return Err(KinematicsError::TooFew {
            file: file.into(),
            what: "frames".into(),
            found: n,
            needed: min_frames,
        });
    }
    // Frame numbers count frames: a fraction (2.5) or a negative frame is no tracker's, and the
    // gaps below are whole frames. Asked row by row with the order, so that a fraction after a
    // larger frame is refused as a fraction (the plain and Kinovea readers ask the same).
    if raw.time_is_frames {
        for k in 0..n {
            let previous = k.checked_sub(1).map(|j| raw.time[j]);
            if let Some(m) = frame_problem(raw.time[k], previous) {
                return Err(KinematicsError::cell(
                    file,
                    raw.rows[k],
                    &raw.time_column,
                    m,
                ));
            }
        }
    }
    for k in 1..n {
        if raw.time[k] <= raw.time[k - 1] {
            return Err(KinematicsError::TimeBackwards {
                file: file.into(),
                row: raw.rows[k],
                column: raw.time_column.clone(),
                time: raw.time[k],
                previous: raw.time[k - 1],
            });
        }
    }
    let fps_file = raw.meta.fps;
    let time_s: Vec<f64> = if raw.time_is_frames {
        let fps = o.fps.or(fps_file).ok_or_else(|| {
            KinematicsError::format(
                file,
                "time is given as frame numbers: give fps (--fps), the frames per second",
            )
        })?;
        raw.time.iter().map(|f| f / fps).collect()
    } else {
        raw.time.clone()
    };
    for k in 0..n {
        let previous = if k > 0 {
            time_s[k - 1]
        } else {
            f64::NEG_INFINITY
        };
        if !time_s[k].is_finite() || time_s[k] <= previous {
            return Err(KinematicsError::cell(
                file,
                raw.rows[k],
                &raw.time_column,
                format!(
                    "time {} s is not a finite time after the previous frame's",
                    benthic_model::show(time_s[k])
                ),
            ));
        }
    }
    // The regular grid: each interval must be a whole number of the median interval.
    let mut diffs: Vec<f64> = time_s.windows(2).map(|w| w[1] - w[0]).collect();
    diffs.sort_by(f64::total_cmp);
    let dt = diffs[diffs.len() / 2];
    // The frame rate the time column gives is held to the range a `--fps` is: a file of one frame
    // every 1e10 s passed every other check and failed only when its figure was drawn.
    let (_, fps_lo, fps_hi, _) = CALIBRATION_RANGES[1];
    if !(fps_lo..=fps_hi).contains(&(1.0 / dt)) {
        return Err(KinematicsError::format(
            file,
            format!(
                "the time column {} gives {:.3e} frames per second (frames {:.3e} s apart{}): expected {} to {}",
                raw.time_column,
                1.0 / dt,
                dt,
                if raw.time_is_frames {
                    ", frame numbers over the frame rate"
                } else {
                    ", times in seconds"
                },
                benthic_model::show(fps_lo),
                benthic_model::show(fps_hi)
            ),
        ));
    }
    let mut slots = Vec::with_capacity(n);
    let mut slot = 0usize;
    for k in 0..n {
        if k > 0 {
            let r = (time_s[k] - time_s[k - 1]) / dt;
            let m = r.round();
            if !(dt > 0.0 && r.is_finite() && m >= 1.0 && (r - m).abs() <= 0.25) {
                return Err(KinematicsError::cell(
                    file,
                    raw.rows[k],
                    &raw.time_column,
                    format!(
                        "irregular frame interval {} s (the usual one is {} s)",
                        show_significant(time_s[k] - time_s[k - 1], 6),
                        show_significant(dt, 6)
                    ),
                ));
            }
            // Frames absent from the time column: more than `max_gap` cannot be filled, and
            // the grid is bounded before it is allocated.
            if m - 1.0 > o.max_gap as f64 {
                return Err(KinematicsError::LongGap {
                    file: file.into(),
                    first_row: raw.rows[k - 1],
                    last_row: raw.rows[k],
                    column: raw.time_column.clone(),
                    frames: if m < 1e15 { m as usize - 1 } else { usize::MAX },
                    max: o.max_gap,
                });
            }
            if slot as f64 + m >= MAX_GRID as f64 {
                return Err(KinematicsError::format(
                    file,
                    format!("more than {MAX_GRID} frames on the regular time grid"),
                ));
            }
            slot += m as usize;
        }
        slots.push(slot);
    }
    let total = slot + 1;
    // The mean interval over the whole record: exact even when times are rounded (Kinovea's ms).
    let dt = (time_s[n - 1] - time_s[0]) / slot as f64;
    if !(dt.is_finite() && dt > 0.0 && (1.0 / dt).is_finite()) {
        return Err(KinematicsError::format(
            file,
            format!(
                "frame interval {} s: expected a finite time > 0",
                benthic_model::show(dt)
            ),
        ));
    }
    let scale = match raw.units {
        Units::Length(cm) => cm,
        Units::Px => {
            let ppc = o.px_per_cm.or(raw.meta.px_per_cm).ok_or_else(|| {
                KinematicsError::format(
                    file,
                    "coordinates are in pixels: give px_per_cm (--px-per-cm), the pixels per centimetre",
                )
            })?;
            1.0 / ppc
        }
    };
    let mut rows = vec![0usize; total];
    for k in 0..n {
        rows[slots[k]] = raw.rows[k];
    }
    let mut grid: Vec<Vec<Option<[f64; 2]>>> = vec![vec![None; total]; 4];
    for (p, part) in sel.iter().enumerate() {
        for k in 0..n {
            let point = part.points[k].map(|[x, y]| [x * scale, y * scale]);
            let absurd = |c: f64| !(c.is_finite() && c.abs() <= MAX_COORDINATE_CM);
            if let (Some([x, y]), Some(q)) = (part.points[k], point) {
                if absurd(q[0]) || absurd(q[1]) {
                    let show = benthic_model::show;
                    return Err(KinematicsError::cell(
                        file,
                        raw.rows[k],
                        &format!("{} / {}", part.x_column, part.y_column),
                        format!(
                            "the point ({}, {}) is ({}, {}) cm: expected coordinates of at most {} cm (10,000 km) in magnitude",
                            show(x),
                            show(y),
                            show(q[0]),
                            show(q[1]),
                            show(MAX_COORDINATE_CM)
                        ),
                    ));
                }
            }
            grid[p][slots[k]] = point;
        }
    }
    // Trim frames at the ends where any point is missing.
    let complete = |k: usize| grid.iter().all(|g| g[k].is_some());
    let first = (0..total).find(|&k| complete(k));
    let Some(first) = first else {
        return Err(KinematicsError::TooFew {
            file: file.into(),
            what: "frames with all four points".into(),
            found: 0,
            needed: o.min_frames,
        });
    };
    let last = (0..total).rev().find(|&k| complete(k)).unwrap_or(first);
    let mut gaps = Vec::new();
    for (p, part) in sel.iter().enumerate() {
        let g = &mut grid[p];
        let mut k = first;
        while k <= last {
            if g[k].is_some() {
                k += 1;
                continue;
            }
            let a = k - 1;
            let mut b = k;
            while g[b].is_none() {
                b += 1;
            }
            let len = b - a - 1;
            // Line numbers of the missing frames that exist in the file, else of the neighbours.
            let present: Vec<usize> = (a + 1..b).map(|j| rows[j]).filter(|&r| r > 0).collect();
            if len > o.max_gap {
                return Err(KinematicsError::LongGap {
                    file: file.into(),
                    first_row: present.first().copied().unwrap_or(rows[a]),
                    last_row: present.last().copied().unwrap_or(rows[b]),
                    column: format!("{} / {}", part.x_column, part.y_column),
                    frames: len,
                    max: o.max_gap,
                });
            }
            let (pa, pb) = (g[a].unwrap_or_default(), g[b].unwrap_or_default());
            for (j, slot) in g.iter_mut().enumerate().take(b).skip(a + 1) {
                let f = (j - a) as f64 / (b - a) as f64;
                *slot = Some([pa[0] + f * (pb[0] - pa[0]), pa[1] + f * (pb[1] - pa[1])]);
            }
            gaps.push(GapReport {
                part: part.name.clone(),
                after_row: rows[a],
                before_row: rows[b],
                frames: len,
            });
            k = b;
        }
    }
    let used = last + 1 - first;
    if used < o.min_frames {
        return Err(KinematicsError::TooFew {
            file: file.into(),
            what: "frames with all four points".into(),
            found: used,
            needed: o.min_frames,
        });
    }
    // To a right-handed, dorsal frame: flip y for image rows, and again for a ventral view.
    let y_down = o.y_down.or(raw.meta.y_down).unwrap_or(false);
    let flip = y_down ^ (o.view == View::Ventral);
    let t0 = time_s[0];
    let points: Vec<Vec<[f64; 2]>> = grid
        .iter()
        .map(|g| {
            g[first..=last]
                .iter()
                .map(|p| {
                    let [x, y] = p.unwrap_or_default();
                    [x, if flip { -y } else { y }]
                })
                .collect()
        })
        .collect();
    let [a, b, c, d]: [Vec<[f64; 2]>; 4] = points
        .try_into()
        .map_err(|_| KinematicsError::format(file, "internal: four parts"))?;
    Ok(Track {
        file: file.into(),
        format: raw.format,
        time: (first..=last).map(|k| t0 + k as f64 * dt).collect(),
        points: [a, b, c, d],
        rows: rows[first..=last].to_vec(),
        gaps,
        trimmed: (first, total - 1 - last),
        px_per_cm: match raw.units {
            Units::Px => Some(1.0 / scale),
            Units::Length(_) => None,
        },
        fps: 1.0 / dt,
        time_in_frames: raw.time_is_frames,
        meta: raw.meta,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Measured numbers in messages: a few significant digits, short at any magnitude.
    #[test]
    fn measured_numbers_are_written_short() {
        for (x, digits, shown) in [
            (0.036363636363636, 6, "0.0363636"),
            (0.054545, 6, "0.054545"),
            (1.5, 6, "1.5"),
            (1e308, 6, "1e308"),
            (f64::MAX, 4, "1.7976931348623157e308"),
            (-1.23456789e-300, 4, "-1.235e-300"),
            (3e-6, 6, "3e-6"),
            (f64::MIN_POSITIVE / 8.0, 4, "2.781e-309"),
            (0.0, 4, "0"),
            (f64::INFINITY, 6, "inf"),
            (f64::NAN, 6, "NaN"),
        ] {
            assert_eq!(show_significant(x, digits), shown, "{x:e}");
        }
        assert_eq!(frame_problem(3.0, Some(2.0)), None);
        assert_eq!(frame_problem(0.0, None), None);
        assert_eq!(
            frame_problem(1e300, Some(2.0)),
            None,
            "huge frames are whole (the time checks bound them)"
        );
        assert_eq!(
            frame_problem(-1e308, None).as_deref(),
            Some("frame -1e308 is not a whole frame number from 0")
        );
        assert_eq!(
            frame_problem(f64::NAN, None).as_deref(),
            Some("frame NaN is not a whole frame number from 0")
        );
        assert_eq!(
            frame_problem(2.0, Some(1e308)).as_deref(),
            Some("frame 2 does not increase (previous 1e308)")
        );
    }

    /// Each calibration is found by its settings name and by its CLI spelling: a name not found
    /// would have no range at all.
    #[test]
    fn every_calibration_has_its_range() {
        for (name, lo, hi, _) in CALIBRATION_RANGES {
            for spelled in [name.to_string(), name.replace('_', "-")] {
                assert!(calibration_problem(&spelled, lo).is_none(), "{spelled}");
                assert!(calibration_problem(&spelled, hi).is_none(), "{spelled}");
                assert!(
                    calibration_problem(&spelled, hi * 1.01).is_some(),
                    "{spelled}"
                );
                assert!(
                    calibration_problem(&spelled, lo * 0.99).is_some(),
                    "{spelled}"
                );
            }
        }
    }
}
