//! **Kinovea** (File > Export to spreadsheet, the CSV trajectory table), as Kinovea's
//! `ExporterCSVTrajectory.cs` and `CSVHelper.cs` write it:
//!
//! ```text
//! "Time";"pelvis/0/X";"pelvis/0/Y";"mouth/0/X";"mouth/0/Y"
//! "0";"10,2";"4,5";;
//! "0,04";"10,4";"4,6";"12,1";"4,4"
//! ```
//!
//! * The header is `"Time"` (localised in some versions: `"Tiempo (ms)"`, `"Temps (ms)"`, ...),
//!   then `"<object>/<point key>/X"` and `.../Y`; a plain trajectory's key is `0`, and it is named
//!   by its object (`pelvis`); other keys keep theirs (`line/a`). Older layouts `<name>/X (cm)`,
//!   `<name> X`, `<name>_X`, `<name>.X` are read too. Parentheses in a name are kept
//!   (`"fin (L)/0/X"` is `fin (L)`): only a length unit after the axis is a unit.
//! * Every cell is quoted, numbers too; a missing value is an empty unquoted cell. Rows are the
//!   union of every object's times, so an object absent at a time has empty cells there.
//! * The decimal separator follows the locale; with a decimal comma the separator is `;` (a tab
//!   is accepted too). The `csv` crate reads the quotes.
//! * A bare `"Time"` is in the unit of Kinovea's time-code preference (`Metadata.GetNumericalTime`):
//!   seconds rounded to the millisecond (the default), frame numbers, milliseconds, microseconds,
//!   hundredths of a minute or ten-thousandths of an hour, and the header does not say which: a
//!   unit in parentheses decides, else [`ReadOptions::time_unit`], else the sampling interval
//!   decides between seconds and milliseconds when only one gives a plausible frame rate
//!   ([`super::detect_time_unit`]); any other file is refused, asking for `--time-unit`.
//! * Coordinates are in calibrated units, or pixels without a calibration, and the header does not
//!   say which: a unit in parentheses decides, else [`ReadOptions::units`] (`--units`); without
//!   either the file is refused. Kinovea's axes point up.
//! * The one-quantity-per-file exports of Kinovea 2023's kinematics dialogs (`"Tiempo (ms)";
//!   "Ángulo 4"`) are refused with a message naming the trajectory export to use instead.

use super::table::{self, Coordinate, Layout};
use super::{Format, RawTrack, ReadOptions, TimeUnit, TrackReader};
use crate::KinematicsError;

/// Reader of Kinovea's CSV trajectory export.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct KinoveaReader;

const LAYOUT: Layout = Layout {
    format: Format::Kinovea,
    header_starts,
    header_wanted: "a header row starting with 'Time' (or its translation)",
    time_column,
    time_unit,
    coordinate: split_header,
    y_down: Some(false),
    units_default: None,
    without_coordinates: Some(kinematics_dialog),
};

impl TrackReader for KinoveaReader {
    fn read(
        &self,
        file: &str,
        text: &str,
        options: &ReadOptions,
    ) -> Result<RawTrack, KinematicsError> {
        table::read(file, text, &LAYOUT, options)
    }

    fn recognizes(&self, _line: &str, first_cell: &str) -> bool {
        is_time_word(first_cell) && !first_cell.starts_with("time_s")
    }
}

/// "Time" in the languages Kinovea is translated to (lower case), as the first header cell.
const TIME_WORDS: [&str; 21] = [
    "time",
    "tiempo",
    "temps",
    "zeit",
    "tempo",
    "tijd",
    "czas",
    "tid",
    "aika",
    "čas",
    "idő",
    "timp",
    "время",
    "час",
    "zaman",
    "χρόνος",
    "时间",
    "時間",
    "시간",
    "waktu",
    "زمان",
];

fn is_time_word(c: &str) -> bool {
    let l = c.to_lowercase();
    TIME_WORDS.iter().any(|w| l.starts_with(w))
}

fn header_starts(c: &str) -> bool {
    is_time_word(c) || c == "frame"
}

fn time_column(h: &str) -> bool {
    h == "time_s" || is_time_word(h)
}

fn time_unit(h: &str) -> Result<Option<TimeUnit>, String> {
    match split_unit(h).as_deref() {
        Some("s") => Ok(Some(TimeUnit::S)),
        Some("ms") => Ok(Some(TimeUnit::Ms)),
        Some("us" | "µs" | "μs") => Ok(Some(TimeUnit::Us)),
        None => Ok(None),
        Some(u) => Err(format!(
            "unknown time unit {:?}: expected s, ms or us",
            super::fields::short(u)
        )),
    }
}

fn kinematics_dialog(header: &[String]) -> String {
    let quantities = super::fields::list(&header[1.min(header.len())..]);
    format!(
        "a Kinovea kinematics-dialog export (one quantity per file: {quantities}), not positions: export the trajectories instead (Export to spreadsheet, CSV trajectories: a \"Time\" column, then \"<name>/0/X\", \"<name>/0/Y\")"
    )
}

/// Splits `"name/X (px)"` into `("name", 'x', Some("px"))` and `"pelvis/0/X"` into
/// `("pelvis", 'x', None)` (a trajectory's only point, key `0`, is named by its object). Only a
/// known length unit in parentheses at the end, after the axis, is a unit; other parentheses are
/// part of the name as written (`"fin (L)/0/X"` is `fin (L)`).
fn split_header(h: &str) -> Coordinate {
    let h = h.trim();
    let with_unit = h.strip_suffix(')').and_then(|r| {
        let a = r.rfind('(')?;
        let unit = r[a + 1..].trim();
        super::fields::unit_of(unit)?;
        split_axis(&r[..a]).map(|(name, axis)| (name, axis, Some(unit.to_string())))
    });
    with_unit.or_else(|| split_axis(h).map(|(name, axis)| (name, axis, None)))
}

/// Splits `"name/X"` (or `_`, `.`, `-`, ` ` before the axis; `"name/0/X"`) into the name and
/// the axis.
fn split_axis(base: &str) -> Option<(String, char)> {
    let base = base.trim();
    let lower = base.to_ascii_lowercase();
    let mut chars = lower.chars().rev();
    let axis = chars.next()?;
    let sep = chars.next()?;
    if (axis != 'x' && axis != 'y') || !['/', '_', '.', '-', ' '].contains(&sep) {
        return None;
    }
    let name = base[..base.len() - 2].trim();
    let name = name.strip_suffix("/0").unwrap_or(name).trim();
    if name.is_empty() {
        return None;
    }
    Some((name.to_string(), axis))
}

/// The unit in parentheses of a header, lower case.
fn split_unit(h: &str) -> Option<String> {
    match (h.find('('), h.rfind(')')) {
        (Some(a), Some(b)) if b > a => Some(h[a + 1..b].trim().to_ascii_lowercase()),
        _ => None,
    }
}
