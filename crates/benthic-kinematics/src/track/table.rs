//! The column table shared by the Kinovea and plain readers: notes and lines before one header
//! row, a time (or frame) column, and an x and a y column per body part.

use super::fields::{
    check_width, list, number, parse_meta, resolve_units, short, split_rows, unit_of,
};
use super::{
    detect_time_unit, frame_problem, Format, RawPart, RawTrack, ReadOptions, TimeUnit, Units,
    MISSING_FRAME,
};
use crate::KinematicsError;
use std::collections::{HashMap, HashSet};

/// A body part's coordinate column from its header: `(part, 'x' or 'y', unit if given)`.
pub(super) type Coordinate = Option<(String, char, Option<String>)>;

/// What a table format decides; the rest of the reading is common.
pub(super) struct Layout {
    /// The format read.
    pub format: Format,
    /// Whether a first cell (lower case) starts the header row.
    pub header_starts: fn(&str) -> bool,
    /// The header wanted, for the error when there is none.
    pub header_wanted: &'static str,
    /// Whether a header (lower case) is the time column (else `frame`, else the first).
    pub time_column: fn(&str) -> bool,
    /// The unit of the time column from its header (not asked of a frame counter; `None`: the
    /// header does not say); an error message for an unknown unit.
    pub time_unit: fn(&str) -> Result<Option<TimeUnit>, String>,
    /// Coordinate units when neither the file nor the options say (`None`: an error).
    pub units_default: Option<Units>,
    /// The refusal of a header with a time column and no coordinate pair (`None`: a missing
    /// column).
    pub without_coordinates: Option<fn(&[String]) -> String>,
    /// A body part's coordinate column from its header (`None`: another column).
    pub coordinate: fn(&str) -> Coordinate,
    /// Whether y grows downward when the file does not say.
    pub y_down: Option<bool>,
}

/// Reads a column table in the layout `t` (Kinovea, plain).
pub(super) fn read(
    file: &str,
    text: &str,
    t: &Layout,
    opts: &ReadOptions,
) -> Result<RawTrack, KinematicsError> {
    let format = t.format;
    let (meta, units_meta) = parse_meta(file, text)?;
    let (sep, rows) = split_rows(text);
    let decimal_comma = sep != ',';
    let rows: Vec<(usize, Vec<String>)> = rows
        .into_iter()
        .filter(|(_, c)| !c.first().is_some_and(|s| s.starts_with('#')))
        .collect();
    let is_time = |c: &str| (t.header_starts)(&c.to_ascii_lowercase());
    let header_idx = rows
        .iter()
        .position(|(_, c)| c.first().is_some_and(|s| is_time(s)))
        .ok_or_else(|| KinematicsError::MissingColumn {
            file: file.into(),
            row: rows.first().map(|r| r.0).unwrap_or(1),
            column: t.header_wanted.into(),
            found: rows.first().map(|r| list(&r.1)).unwrap_or_default(),
        })?;
    let (header_row, header) = rows[header_idx].clone();
    // Time column: the layout's (time_s, Kinovea's Time) preferred over a frame counter.
    let time_col = header
        .iter()
        .position(|h| (t.time_column)(&h.to_ascii_lowercase()))
        .or_else(|| header.iter().position(|h| h.eq_ignore_ascii_case("frame")))
        .unwrap_or(0);
    let time_header = header[time_col].clone();
    let time_is_frames = time_header.eq_ignore_ascii_case("frame");
    let header_unit = if time_is_frames {
        None
    } else {
        (t.time_unit)(&time_header)
            .map_err(|m| KinematicsError::cell(file, header_row, &time_header, m))?
    };
    if let (Some(h), Some(o)) = (header_unit, opts.time_unit) {
        if h != o {
            return Err(KinematicsError::cell(
                file,
                header_row,
                &time_header,
                format!(
                    "the header says {}, --time-unit says {}: give the header's or none",
                    h.name(),
                    o.name()
                ),
            ));
        }
    }
    // Pair x and y columns by part name (hash maps: linear in the columns).
    let mut parts: Vec<(String, usize, usize, Option<String>)> = Vec::new();
    let mut paired: HashSet<String> = HashSet::new();
    let mut xs: HashMap<String, (usize, Option<String>)> = HashMap::new();
    for (j, h) in header.iter().enumerate() {
        if j == time_col || h.eq_ignore_ascii_case("frame") || h.eq_ignore_ascii_case("time_s") {
            continue;
        }
        let Some((name, axis, unit)) = (t.coordinate)(h) else {
            continue;
        };
        if paired.contains(&name) || (axis == 'x' && xs.contains_key(&name)) {
            return Err(KinematicsError::cell(
                file,
                header_row,
                h,
                format!("body part {:?} is named twice in the header", short(&name)),
            ));
        }
        if axis == 'x' {
            xs.insert(name, (j, unit));
        } else if let Some((jx, unit)) = xs.remove(&name) {
            paired.insert(name.clone());
            parts.push((name, jx, j, unit));
        } else {
            return Err(KinematicsError::MissingColumn {
                file: file.into(),
                row: header_row,
                column: format!("{} x (before {:?})", short(&name), short(h)),
                found: list(&header),
            });
        }
    }
    if let Some((name, _)) = xs.iter().min_by_key(|(_, (j, _))| *j) {
        return Err(KinematicsError::MissingColumn {
            file: file.into(),
            row: header_row,
            column: format!("{} y", short(name)),
            found: list(&header),
        });
    }
    if parts.is_empty() {
        if let Some(refuse) = t.without_coordinates {
            return Err(KinematicsError::cell(
                file,
                header_row,
                header.get(1).unwrap_or(&time_header),
                refuse(&header),
            ));
        }
        return Err(KinematicsError::MissingColumn {
            file: file.into(),
            row: header_row,
            column: "x/y columns of at least one body part".into(),
            found: list(&header),
        });
    }
    let file_units = match units_meta {
        Some(u) => Some(u),
        None => match parts[0].3.as_deref().map(unit_of) {
            Some(Some(u)) => Some(u),
            Some(None) => {
                return Err(KinematicsError::cell(
                    file,
                    header_row,
                    &header[parts[0].1],
                    "unknown unit: expected px, mm, cm or m",
                ))
            }
            None => None,
        },
    };
    let units = resolve_units(
        file,
        header_row,
        &header[parts[0].1],
        file_units,
        opts.units,
        t.units_default,
    )?;
    // A frame column is read beside a time column too: whole frames from 0, increasing (it was
    // skipped, and a frame of "abc", 1.5 or -5 passed).
    let frame_col = header.iter().position(|h| h.eq_ignore_ascii_case("frame"));
    let mut previous_frame = None;
    let mut time = Vec::new();
    let mut line_rows = Vec::new();
    let mut points: Vec<Vec<Option<[f64; 2]>>> = vec![Vec::new(); parts.len()];
    for (row, cells) in &rows[header_idx + 1..] {
        check_width(file, *row, cells, &header)?;
        let cell = |j: usize| cells.get(j).map(String::as_str).unwrap_or("");
        if let Some(j) = frame_col {
            let column = &header[j];
            let f = number(file, *row, column, cell(j), decimal_comma)?
                .ok_or_else(|| KinematicsError::cell(file, *row, column, MISSING_FRAME))?;
            if let Some(m) = frame_problem(f, previous_frame) {
                return Err(KinematicsError::cell(file, *row, column, m));
            }
            previous_frame = Some(f);
        }
        let t = number(file, *row, &time_header, cell(time_col), decimal_comma)?
            .ok_or_else(|| KinematicsError::cell(file, *row, &time_header, "missing time"))?;
        time.push(t);
        line_rows.push(*row);
        for (p, (_, jx, jy, _)) in parts.iter().enumerate() {
            let x = number(file, *row, &header[*jx], cell(*jx), decimal_comma)?;
            let y = number(file, *row, &header[*jy], cell(*jy), decimal_comma)?;
            points[p].push(match (x, y) {
                (Some(x), Some(y)) => Some([x, y]),
                _ => None,
            });
        }
    }
    let mut time_is_frames = time_is_frames;
    if !time_is_frames {
        let unit = match header_unit.or(opts.time_unit) {
            Some(u) => u,
            None => detect_time_unit(&time)
                .map_err(|m| KinematicsError::cell(file, header_row, &time_header, m))?,
        };
        match unit.seconds() {
            Some(s) => time.iter_mut().for_each(|x| *x *= s),
            None => time_is_frames = true,
        }
    }
    let mut meta = meta;
    if meta.y_down.is_none() {
        meta.y_down = t.y_down;
    }
    Ok(RawTrack {
        file: file.into(),
        format,
        header_row,
        time_column: time_header,
        time,
        time_is_frames,
        rows: line_rows,
        parts: parts
            .into_iter()
            .zip(points)
            .map(|((name, jx, jy, _), pts)| RawPart {
                name,
                x_column: header[jx].clone(),
                y_column: header[jy].clone(),
                points: pts,
            })
            .collect(),
        units,
        meta,
    })
}
