//! **Kinovea** (trajectory export, one table): a header row whose first cell starts with `Time`
//! (unit in parentheses: `(ms)`, the default, or `(s)`), then per trajectory an X and a Y column named
//! `<name>/X` and `<name>/Y` (also `<name> X`, `<name>.X`, `<name>_X`), optionally with a unit
//! `(px)`, `(mm)`, `(cm)` or `(m)`. Lines before the header (titles, `#` notes) are skipped. The
//! separator is `;`, `,` or a tab (detected), and with `;` or tab a decimal comma is accepted, as
//! Kinovea writes in locales that use one. Kinovea's calibrated axes point up.

use super::table::{self, Coordinate, Layout};
use super::{Format, RawTrack, ReadOptions, TrackReader};
use crate::KinematicsError;

/// Reader of Kinovea's CSV trajectory export.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct KinoveaReader;

const LAYOUT: Layout = Layout {
    format: Format::Kinovea,
    header_starts,
    header_wanted: "a header row starting with 'Time'",
    time_column,
    seconds_per_unit,
    coordinate: split_header,
    y_down: Some(false),
};

impl TrackReader for KinoveaReader {
    fn read(
        &self,
        file: &str,
        text: &str,
        _options: &ReadOptions,
    ) -> Result<RawTrack, KinematicsError> {
        table::read(file, text, &LAYOUT)
    }

    fn recognizes(&self, _line: &str, first_cell: &str) -> bool {
        first_cell.starts_with("time") && !first_cell.starts_with("time_s")
    }
}

fn header_starts(c: &str) -> bool {
    c.starts_with("time") || c == "frame"
}

fn time_column(h: &str) -> bool {
    h == "time_s" || h.starts_with("time")
}

fn seconds_per_unit(h: &str) -> Result<f64, String> {
    match split_unit(h).as_deref() {
        Some("s") => Ok(1.0),
        Some("ms") | None => Ok(1e-3),
        Some(u) => Err(format!("unknown time unit {u:?}: expected ms or s")),
    }
}

/// Splits `"name/X (px)"` into `("name", 'x', Some("px"))`.
fn split_header(h: &str) -> Coordinate {
    let (base, unit) = match (h.find('('), h.rfind(')')) {
        (Some(a), Some(b)) if b > a => (
            format!("{}{}", &h[..a], &h[b + 1..]).trim().to_string(),
            Some(h[a + 1..b].trim().to_string()),
        ),
        _ => (h.trim().to_string(), None),
    };
    let lower = base.to_ascii_lowercase();
    let mut chars = lower.chars().rev();
    let axis = chars.next()?;
    let sep = chars.next()?;
    if (axis != 'x' && axis != 'y') || !['/', '_', '.', '-', ' '].contains(&sep) {
        return None;
    }
    let name = base[..base.len() - 2].trim();
    if name.is_empty() {
        return None;
    }
    Some((name.to_string(), axis, unit))
}

/// The unit in parentheses of a header, lower case.
fn split_unit(h: &str) -> Option<String> {
    match (h.find('('), h.rfind(')')) {
        (Some(a), Some(b)) if b > a => Some(h[a + 1..b].trim().to_ascii_lowercase()),
        _ => None,
    }
}
