//! **SLEAP** analysis CSV (File > Export Analysis CSV; sleap-io's `save_csv(..., format="sleap")`,
//! whose `csv.py` documents the layout): one row per instance,
//!
//! ```text
//! track,frame_idx,instance.score,pelvis.x,pelvis.y,pelvis.score,mouth.x,mouth.y,mouth.score
//! track_0,0,0.97,512.3,80.1,0.99,,,
//! ```
//!
//! `track` names the animal (empty for an untracked instance), `frame_idx` the frame, then per
//! node `<node>.x`, `<node>.y` (image pixels, y down) and `<node>.score`, in any order (sleap-io
//! sorts them by name, SLEAP keeps the skeleton's). A missing point is an empty cell or `nan`.
//! [`ReadOptions::individual`] (`--track`) picks the track (needed when there are several; the
//! error lists them). Scores are not probabilities and are not cut off.

use super::fields::{check_width, list, number, short, split_rows};
use super::{Format, Meta, RawPart, RawTrack, ReadOptions, TrackReader, Units};
use crate::KinematicsError;
use std::collections::{HashMap, HashSet};

/// Reader of SLEAP's analysis CSV.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct SleapReader;

impl TrackReader for SleapReader {
    fn read(
        &self,
        file: &str,
        text: &str,
        options: &ReadOptions,
    ) -> Result<RawTrack, KinematicsError> {
        read_sleap(file, text, options)
    }

    fn recognizes(&self, line: &str, first_cell: &str) -> bool {
        first_cell == "track" && line.to_ascii_lowercase().contains("frame_idx")
    }
}

fn read_sleap(file: &str, text: &str, opts: &ReadOptions) -> Result<RawTrack, KinematicsError> {
    let (_, rows) = split_rows(text);
    let Some((header_row, header)) = rows.first().cloned() else {
        return Err(KinematicsError::format(file, "empty file"));
    };
    // The first column of each header (hash map: linear in the columns).
    let mut position: HashMap<&str, usize> = HashMap::new();
    for (j, h) in header.iter().enumerate() {
        position.entry(h.as_str()).or_insert(j);
    }
    let column = |name: &str| {
        position
            .get(name)
            .copied()
            .ok_or_else(|| KinematicsError::MissingColumn {
                file: file.into(),
                row: header_row,
                column: name.into(),
                found: list(&header),
            })
    };
    let track_col = column("track")?;
    let frame_col = column("frame_idx")?;
    // Nodes in the order of their x columns, paired with their y columns by name.
    let mut nodes: Vec<(String, usize, usize)> = Vec::new();
    let mut seen: HashSet<&str> = HashSet::new();
    for (j, h) in header.iter().enumerate() {
        if let Some(name) = h.strip_suffix(".x") {
            if !seen.insert(name) {
                return Err(KinematicsError::cell(
                    file,
                    header_row,
                    h,
                    format!("node {:?} is named twice in the header", short(name)),
                ));
            }
            let y = format!("{name}.y");
            let jy = position.get(y.as_str()).copied().ok_or_else(|| {
                KinematicsError::MissingColumn {
                    file: file.into(),
                    row: header_row,
                    column: short(&y),
                    found: list(&header),
                }
            })?;
            nodes.push((name.to_string(), j, jy));
        }
    }
    if nodes.is_empty() {
        return Err(KinematicsError::MissingColumn {
            file: file.into(),
            row: header_row,
            column: "<node>.x and <node>.y of at least one node".into(),
            found: list(&header),
        });
    }
    let body = &rows[1..];
    let mut tracks: Vec<&str> = Vec::new();
    let mut known: HashSet<&str> = HashSet::new();
    for (row, cells) in body {
        check_width(file, *row, cells, &header)?;
        if known.insert(cells[track_col].as_str()) {
            tracks.push(&cells[track_col]);
        }
    }
    let shown = || {
        list(
            &tracks
                .iter()
                .map(|t| {
                    if t.is_empty() {
                        "(untracked)".to_string()
                    } else {
                        t.to_string()
                    }
                })
                .collect::<Vec<_>>(),
        )
    };
    let pick: &str = match &opts.individual {
        Some(t) if tracks.contains(&t.as_str()) => t,
        None if tracks.len() <= 1 => tracks.first().copied().unwrap_or(""),
        asked => {
            return Err(KinematicsError::cell(
                file,
                header_row,
                "track",
                format!(
                    "{}: give individual (--track) with one of: {}",
                    match asked {
                        Some(t) => format!("no track {:?} in this file", short(t)),
                        None => format!("{} tracks", tracks.len()),
                    },
                    shown()
                ),
            ))
        }
    };
    let mut time = Vec::new();
    let mut line_rows = Vec::new();
    let mut points: Vec<Vec<Option<[f64; 2]>>> = vec![Vec::new(); nodes.len()];
    for (row, cells) in body.iter().filter(|(_, c)| c[track_col] == pick) {
        let f = number(file, *row, "frame_idx", &cells[frame_col], false)?
            .ok_or_else(|| KinematicsError::cell(file, *row, "frame_idx", "missing frame"))?;
        if let Some(&prev) = time.last() {
            if f == prev {
                return Err(KinematicsError::cell(
                    file,
                    *row,
                    "frame_idx",
                    format!(
                        "frame {} of track {:?} appears twice",
                        benthic_model::show(f),
                        short(pick)
                    ),
                ));
            }
        }
        time.push(f);
        line_rows.push(*row);
        for (k, (_, jx, jy)) in nodes.iter().enumerate() {
            let x = number(file, *row, &header[*jx], &cells[*jx], false)?;
            let y = number(file, *row, &header[*jy], &cells[*jy], false)?;
            points[k].push(x.zip(y).map(|(x, y)| [x, y]));
        }
    }
    Ok(RawTrack {
        file: file.into(),
        format: Format::Sleap,
        header_row,
        time_column: "frame_idx".into(),
        time,
        time_is_frames: true,
        rows: line_rows,
        parts: nodes
            .into_iter()
            .zip(points)
            .map(|((name, _, _), pts)| RawPart {
                x_column: format!("{name}.x"),
                y_column: format!("{name}.y"),
                name,
                points: pts,
            })
            .collect(),
        units: Units::Px,
        meta: Meta {
            y_down: Some(true),
            ..Meta::default()
        },
    })
}
