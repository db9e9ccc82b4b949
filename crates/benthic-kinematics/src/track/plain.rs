//! **Plain** (this crate's own, written by the synthetic generator):
//!
//! ```text
//! # benthic plain track v1
//! # units = px            (px or cm)
//! # px_per_cm = 40        (needed when units = px)
//! # fps = 27.5            (needed when there is no time_s column)
//! # y_axis = up          (up: y grows upward; down: image rows)
//! frame,time_s,pelvis_x,pelvis_y,mouth_x,mouth_y,left_foot_x,left_foot_y,right_foot_x,right_foot_y
//! 0,0.000000,512.31,80.12,...
//! ```
//!
//! Comma-separated; a `time_s` (seconds) or a `frame` column, and `<part>_x`, `<part>_y` for every
//! body part; a `frame` column, beside `time_s` too, holds whole frame numbers from 0 that
//! increase. `# key = value` lines anywhere before the header give calibration (`px_per_cm`, `fps`,
//! `units`, `y_axis`, `leg_length_cm`, `frequency_hz`). Empty cells, `NaN` or `-` are missing points.

use super::table::{self, Coordinate, Layout};
use super::{Format, RawTrack, ReadOptions, TimeUnit, TrackReader, Units};
use crate::KinematicsError;

/// Reader of this crate's plain CSV.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct PlainReader;

const LAYOUT: Layout = Layout {
    format: Format::Plain,
    header_starts: time_column_or_frame,
    header_wanted: "a 'time_s' or 'frame' column",
    time_column,
    time_unit,
    coordinate,
    y_down: None,
    units_default: Some(Units::Px),
    without_coordinates: None,
};

impl TrackReader for PlainReader {
    fn read(
        &self,
        file: &str,
        text: &str,
        options: &ReadOptions,
    ) -> Result<RawTrack, KinematicsError> {
        // The first line names the format's version: a later one may mean other columns.
        if let Some(line) = text
            .lines()
            .map(|l| l.trim().trim_start_matches('\u{feff}'))
            .find(|l| l.to_ascii_lowercase().starts_with("# benthic plain track"))
        {
            let version = line["# benthic plain track".len()..].trim();
            if version != "v1" {
                return Err(KinematicsError::format(
                    file,
                    format!(
                        "a benthic plain track of version {:?}: this version reads v1",
                        version.chars().take(20).collect::<String>()
                    ),
                ));
            }
        }
        table::read(file, text, &LAYOUT, options)
    }

    fn recognizes(&self, line: &str, first_cell: &str) -> bool {
        line.to_ascii_lowercase().starts_with("# benthic plain") || time_column_or_frame(first_cell)
    }
}

fn time_column_or_frame(c: &str) -> bool {
    c == "time_s" || c == "frame"
}

fn time_column(h: &str) -> bool {
    h == "time_s"
}

/// `time_s` is in seconds.
fn time_unit(_h: &str) -> Result<Option<TimeUnit>, String> {
    Ok(Some(TimeUnit::S))
}

/// `<part>_x` (or `_X`) and `<part>_y`.
fn coordinate(h: &str) -> Coordinate {
    let l = h.to_ascii_lowercase();
    if let Some(n) = h
        .strip_suffix("_x")
        .or_else(|| l.strip_suffix("_x").map(|_| &h[..h.len() - 2]))
    {
        Some((n.to_string(), 'x', None))
    } else {
        h.strip_suffix("_y").map(|n| (n.to_string(), 'y', None))
    }
}
