//! **Kinovea, text trajectory export** (the gnuplot layout of Kinovea 0.8 and later, as
//! Kinovea's `ExporterTXTTrajectory.cs` writes it), common in lab archives:
//!
//! ```text
//! #Kinovea Trajectory data export
//! #T X Y
//!
//! # pelvis
//! 0 10,2 4,5
//! 40 10,4 4,6
//!
//! # mouth
//! 40 12,1 4,4
//! ```
//!
//! One block per trajectory: a `# <name>` line, then rows of time and x, y (more pairs for an
//! object of several points: `<name>/1`, `<name>/2`, ...), space-separated, without quotes.
//! The decimal separator is the locale's (some versions write the time with a point and x, y
//! with a comma): a comma in a number is a decimal comma. Trailing spaces, blank lines and CRLF are
//! allowed; blocks may have different lengths and start times, and the frames are the union of
//! their times. Two blocks of the same name are refused. Time and coordinate units are not
//! written: as for the CSV export ([`super::kinovea`]), the time is in the unit of Kinovea's
//! time-code preference, [`ReadOptions::time_unit`] (any of [`super::TimeUnit`]) or else the
//! sampling interval ([`super::detect_time_unit`], which refuses what it cannot tell) decides,
//! and [`ReadOptions::units`] must give the coordinate unit. y points up.

use super::fields::{resolve_units, short};
use super::{detect_time_unit, Format, Meta, RawPart, RawTrack, ReadOptions, TrackReader};
use crate::KinematicsError;

/// Reader of Kinovea's text trajectory export.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct KinoveaTxtReader;

impl TrackReader for KinoveaTxtReader {
    fn read(
        &self,
        file: &str,
        text: &str,
        options: &ReadOptions,
    ) -> Result<RawTrack, KinematicsError> {
        read_txt(file, text, options)
    }

    fn recognizes(&self, line: &str, _first_cell: &str) -> bool {
        line.to_ascii_lowercase().starts_with("#kinovea")
    }
}

/// A row of a block: its line, time and points.
type BlockRow = (usize, f64, Vec<Option<[f64; 2]>>);

/// A block: its name, header line and rows.
struct Block {
    name: String,
    line: usize,
    rows: Vec<BlockRow>,
}

/// A number as Kinovea wrote it: a comma is a decimal comma; NaN is missing.
fn number(file: &str, row: usize, column: &str, c: &str) -> Result<Option<f64>, KinematicsError> {
    super::fields::number(file, row, column, c, true)
}

fn read_txt(file: &str, text: &str, opts: &ReadOptions) -> Result<RawTrack, KinematicsError> {
    let mut blocks: Vec<Block> = Vec::new();
    // The line of each block's name (a hash map: linear in the blocks).
    let mut lines: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let mut header_row = 1;
    for (i, line) in text.trim_start_matches('\u{feff}').lines().enumerate() {
        let row = i + 1;
        let l = line.trim();
        if l.is_empty() {
            continue;
        }
        if let Some(rest) = l.strip_prefix('#') {
            let rest = rest.trim();
            let squashed: String = rest.split_whitespace().collect::<Vec<_>>().join(" ");
            // The file's own header lines.
            if rest.to_ascii_lowercase().starts_with("kinovea")
                || squashed.eq_ignore_ascii_case("t x y")
            {
                header_row = row;
                continue;
            }
            if let Some(line) = lines.get(rest) {
                return Err(KinematicsError::cell(
                    file,
                    row,
                    &short(rest),
                    format!(
                        "trajectory {:?} appears twice (also at row {line}): rename one in Kinovea and export again",
                        short(rest),
                    ),
                ));
            }
            lines.insert(rest.to_string(), row);
            blocks.push(Block {
                name: rest.to_string(),
                line: row,
                rows: Vec::new(),
            });
            continue;
        }
        let Some(block) = blocks.last_mut() else {
            return Err(KinematicsError::cell(
                file,
                row,
                "1",
                "a data row before any '# <trajectory name>' line",
            ));
        };
        let cells: Vec<&str> = l.split_whitespace().collect();
        if cells.len() < 3 || cells.len().is_multiple_of(2) {
            return Err(KinematicsError::cell(
                file,
                row,
                &(cells.len() + 1).min(3).to_string(),
                format!(
                    "{} fields: expected a time and x, y pairs (t x y)",
                    cells.len()
                ),
            ));
        }
        if let Some((_, _, first)) = block.rows.first() {
            if first.len() != cells.len() / 2 {
                return Err(KinematicsError::cell(
                    file,
                    row,
                    &(cells.len().min(2 * first.len() + 1) + 1).to_string(),
                    format!(
                        "{} fields where the block's first row has {}",
                        cells.len(),
                        2 * first.len() + 1
                    ),
                ));
            }
        }
        let t = number(file, row, "t", cells[0])?
            .ok_or_else(|| KinematicsError::cell(file, row, "t", "missing time"))?;
        if let Some((_, prev, _)) = block.rows.last() {
            if t <= *prev {
                return Err(KinematicsError::TimeBackwards {
                    file: file.into(),
                    row,
                    column: "t".into(),
                    time: t,
                    previous: *prev,
                });
            }
        }
        let mut pts = Vec::with_capacity(cells.len() / 2);
        for pair in cells[1..].chunks(2) {
            let x = number(file, row, &format!("{} x", short(&block.name)), pair[0])?;
            let y = number(file, row, &format!("{} y", short(&block.name)), pair[1])?;
            pts.push(x.zip(y).map(|(x, y)| [x, y]));
        }
        block.rows.push((row, t, pts));
    }
    blocks.retain(|b| !b.rows.is_empty());
    if blocks.is_empty() {
        return Err(KinematicsError::format(
            file,
            "no trajectory: expected '# <name>' blocks of 't x y' rows (Kinovea's text export)",
        ));
    }
    // The frames: the union of every block's times, each with the first line that has it.
    let mut times: Vec<(f64, usize)> = blocks
        .iter()
        .flat_map(|b| b.rows.iter().map(|(r, t, _)| (*t, *r)))
        .collect();
    times.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    times.dedup_by(|a, b| a.0 == b.0);
    let index = |t: f64| times.binary_search_by(|p| p.0.total_cmp(&t)).ok();
    let n = times.len();
    let count: usize = blocks.iter().map(|b| b.rows[0].2.len()).sum();
    if count.saturating_mul(n) > super::MAX_CELLS {
        return Err(KinematicsError::format(
            file,
            format!(
                "{count} points x {n} times is more than {} points",
                super::MAX_CELLS
            ),
        ));
    }
    let mut parts = Vec::new();
    for b in &blocks {
        let count = b.rows[0].2.len();
        for p in 0..count {
            let name = if count == 1 {
                b.name.clone()
            } else {
                format!("{}/{p}", b.name)
            };
            let mut points = vec![None; n];
            for (_, t, pts) in &b.rows {
                if let Some(k) = index(*t) {
                    points[k] = pts[p];
                }
            }
            parts.push(RawPart {
                x_column: format!("{name} x"),
                y_column: format!("{name} y"),
                name,
                points,
            });
        }
    }
    let mut time: Vec<f64> = times.iter().map(|p| p.0).collect();
    let unit = match opts.time_unit {
        Some(u) => u,
        None => {
            detect_time_unit(&time).map_err(|m| KinematicsError::cell(file, header_row, "t", m))?
        }
    };
    let time_is_frames = unit.seconds().is_none();
    if let Some(s) = unit.seconds() {
        time.iter_mut().for_each(|t| *t *= s);
    }
    let units = resolve_units(
        file,
        blocks[0].line,
        &short(&blocks[0].name),
        None,
        opts.units,
        None,
    )?;
    Ok(RawTrack {
        file: file.into(),
        format: Format::KinoveaTxt,
        header_row,
        time_column: "t".into(),
        time,
        time_is_frames,
        rows: times.iter().map(|p| p.1).collect(),
        parts,
        units,
        meta: Meta {
            y_down: Some(false),
            ..Meta::default()
        },
    })
}
