//! **DeepLabCut** (`*_filtered.csv` or `*.csv` of `analyze_videos`, as DeepLabCut writes its
//! pandas frame with `to_csv`): three header rows `scorer`, `bodyparts`, `coords` and then per body
//! part `x, y, likelihood` in pixels of the image (y down), the first column being the frame
//! index. Points with likelihood below the cut-off ([`ReadOptions::pcutoff`]) are missing, and so
//! is a likelihood of 0 at any cut-off (`0.0,0.0,0.0`, as files re-saved by pandas have them). A
//! likelihood may exceed 1 (SLEAP's scores, written in this layout by movement's `to_dlc_file`);
//! a negative one is refused.
//! The scorer row is not read beyond its first cell, so pandas' `.1`, `.2` suffixes there do not
//! matter.
//!
//! Labelled-data files (DeepLabCut's `CollectedData_<scorer>.csv` of the labelling GUI, and the
//! DeepLabCut CSV sleap-io writes) have the image path as the index
//! (`labeled-data/<video>/img0042.png`): the frame is the number at the end of the file name. Their
//! likelihood cells, when present, are empty: a point with x and y and no likelihood is a labelled
//! point. The three-column index of DeepLabCut 2.3's labelled data is not read: it is refused with
//! the pandas line that re-saves it with one column.
//!
//! Multi-animal files (maDLC) have four header rows: `scorer`, `individuals`, `bodyparts`,
//! `coords`. [`ReadOptions::individual`] picks the animal (needed when there are several; the
//! error lists them); the unique body parts of the `single` individual are added to its parts
//! unless it has a part of the same name.

use super::fields::{check_width, list, number, short, split_rows};
use super::{Format, Meta, RawPart, RawTrack, ReadOptions, TrackReader, Units};
use crate::KinematicsError;
use std::collections::HashMap;

/// Reader of DeepLabCut's CSV (single- or multi-animal).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct DlcReader;

impl TrackReader for DlcReader {
    fn read(
        &self,
        file: &str,
        text: &str,
        options: &ReadOptions,
    ) -> Result<RawTrack, KinematicsError> {
        read_dlc(file, text, options)
    }

    fn recognizes(&self, _line: &str, first_cell: &str) -> bool {
        first_cell == "scorer"
    }
}

fn read_dlc(file: &str, text: &str, opts: &ReadOptions) -> Result<RawTrack, KinematicsError> {
    let (_, rows) = split_rows(text);
    let rows: Vec<(usize, Vec<String>)> = rows
        .into_iter()
        .filter(|(_, c)| !c.first().is_some_and(|s| s.starts_with('#')))
        .collect();
    let find = |name: &str, idx: usize| -> Result<(usize, Vec<String>), KinematicsError> {
        match rows.get(idx) {
            Some((r, c)) if c.first().is_some_and(|s| s.eq_ignore_ascii_case(name)) => {
                Ok((*r, c.clone()))
            }
            Some((r, c)) => Err(KinematicsError::MissingColumn {
                file: file.into(),
                row: *r,
                column: format!("DeepLabCut header row {name:?}"),
                found: c.first().map(|s| short(s)).unwrap_or_default(),
            }),
            None => Err(KinematicsError::format(
                file,
                format!("missing the DeepLabCut header row {name:?}"),
            )),
        }
    };
    find("scorer", 0)?;
    // Multi-animal files (maDLC) have a fourth header row naming the individual of each column.
    let multi = rows.get(1).is_some_and(|(_, c)| {
        c.first()
            .is_some_and(|s| s.eq_ignore_ascii_case("individuals"))
    });
    let first = usize::from(multi);
    let (parts_line, parts_row) = find("bodyparts", 1 + first)?;
    let (coords_line, coords) = find("coords", 2 + first)?;
    check_width(file, parts_line, &parts_row, &coords)?;
    // The columns of the individual asked for, and the unique body parts (`single`) besides.
    let chosen: Option<(usize, Vec<String>, String)> = if multi {
        let (ind_line, ind_row) = rows[1].clone();
        check_width(file, ind_line, &ind_row, &coords)?;
        let mut names: Vec<String> = Vec::new();
        let mut seen = std::collections::HashSet::new();
        for n in &ind_row[1..] {
            if seen.insert(n.as_str()) {
                names.push(n.clone());
            }
        }
        let animals: Vec<String> = names.iter().filter(|n| *n != "single").cloned().collect();
        let pick = match &opts.individual {
            Some(i) if names.contains(i) => i.clone(),
            None if animals.len() == 1 => animals[0].clone(),
            asked => {
                return Err(KinematicsError::cell(
                    file,
                    ind_line,
                    "individuals",
                    format!(
                        "{}: give individual (--individual) with one of: {}",
                        match asked {
                            Some(i) =>
                                format!("no individual {:?} in this multi-animal file", short(i)),
                            None => "a multi-animal file".to_string(),
                        },
                        list(&names)
                    ),
                ))
            }
        };
        Some((ind_line, ind_row, pick))
    } else {
        if let Some(i) = &opts.individual {
            return Err(KinematicsError::format(
                file,
                format!(
                    "--individual {:?} given, but this DeepLabCut file has one animal (no 'individuals' row)",
                    short(i)
                ),
            ));
        }
        None
    };
    struct Col {
        name: String,
        x: usize,
        y: usize,
        p: Option<usize>,
    }
    // DeepLabCut 2.3's labelled data: a three-column index (`labeled-data`, video, image) leaves
    // the first cells of the header rows empty.
    if coords.get(1).is_some_and(|c| c.is_empty()) {
        return Err(KinematicsError::cell(
            file,
            coords_line,
            "2",
            "an empty coords cell after the first: a multi-column index (DeepLabCut 2.3's labelled data: labeled-data, video, image) is not read; re-save the file with a one-column index (pandas: df.index = [\"/\".join(i) for i in df.index]; df.to_csv(...))",
        ));
    }
    let mut cols: Vec<Col> = Vec::new();
    let mut unique: Vec<Col> = Vec::new();
    // The entry of each name in `cols` and `unique`: pairing stays linear in the columns.
    let mut index: [HashMap<String, usize>; 2] = [HashMap::new(), HashMap::new()];
    for (j, c) in coords.iter().enumerate().skip(1) {
        let name = parts_row.get(j).cloned().unwrap_or_default();
        let (list_of, index_of) = match &chosen {
            Some((_, ind, pick)) if ind[j] == *pick => (&mut cols, &mut index[0]),
            Some((_, ind, _)) if ind[j] == "single" => (&mut unique, &mut index[1]),
            Some(_) => continue,
            None => (&mut cols, &mut index[0]),
        };
        let entry = *index_of.entry(name.clone()).or_insert_with(|| {
            list_of.push(Col {
                name: name.clone(),
                x: usize::MAX,
                y: usize::MAX,
                p: None,
            });
            list_of.len() - 1
        });
        let col = &mut list_of[entry];
        let twice = || {
            KinematicsError::cell(
                file,
                parts_line,
                &format!("{} {}", short(&name), short(c)),
                format!("body part {:?} is named twice", short(&name)),
            )
        };
        match c.to_ascii_lowercase().as_str() {
            "x" if col.x != usize::MAX => return Err(twice()),
            "y" if col.y != usize::MAX => return Err(twice()),
            "likelihood" if col.p.is_some() => return Err(twice()),
            "x" => col.x = j,
            "y" => col.y = j,
            "likelihood" => col.p = Some(j),
            other => {
                return Err(KinematicsError::cell(
                    file,
                    coords_line,
                    &format!("{} {}", short(&name), short(other)),
                    "expected x, y or likelihood",
                ))
            }
        }
    }
    // A unique body part keeps its name unless the individual has a part of that name.
    for u in unique {
        if !index[0].contains_key(&u.name) {
            cols.push(u);
        }
    }
    for c in &cols {
        for (idx, axis) in [(c.x, "x"), (c.y, "y")] {
            if idx == usize::MAX {
                return Err(KinematicsError::MissingColumn {
                    file: file.into(),
                    row: coords_line,
                    column: format!("{} {axis}", c.name),
                    found: list(&coords),
                });
            }
        }
    }
    let mut time = Vec::new();
    let mut line_rows = Vec::new();
    let mut points: Vec<Vec<Option<[f64; 2]>>> = vec![Vec::new(); cols.len()];
    for (row, cells) in &rows[3 + first..] {
        check_width(file, *row, cells, &coords)?;
        let cell = |j: usize| cells.get(j).map(String::as_str).unwrap_or("");
        let f = match number(file, *row, "frame", cell(0), false) {
            Ok(f) => f,
            Err(e) => Some(frame_of_image(cell(0)).ok_or(e)?),
        }
        .ok_or_else(|| KinematicsError::cell(file, *row, "frame", "missing frame index"))?;
        time.push(f);
        line_rows.push(*row);
        for (k, c) in cols.iter().enumerate() {
            let x = number(file, *row, &format!("{} x", c.name), cell(c.x), false)?;
            let y = number(file, *row, &format!("{} y", c.name), cell(c.y), false)?;
            let p = match c.p {
                Some(j) => {
                    let column = format!("{} likelihood", c.name);
                    // Empty in labelled data: a labelled point (missing if x or y is).
                    let p = number(file, *row, &column, cell(j), false)?.or(Some(1.0));
                    // Not capped at 1: SLEAP's scores written in this layout (movement's
                    // `to_dlc_file`) exceed it.
                    if let Some(p) = p.filter(|p| *p < 0.0) {
                        return Err(KinematicsError::cell(
                            file,
                            *row,
                            &column,
                            format!("likelihood {} is negative", benthic_model::show(p)),
                        ));
                    }
                    p
                }
                None => Some(1.0),
            };
            points[k].push(match (x, y, p) {
                (Some(x), Some(y), Some(p)) if super::confident(p, opts.pcutoff) => Some([x, y]),
                _ => None,
            });
        }
    }
    Ok(RawTrack {
        file: file.into(),
        format: Format::Dlc,
        header_row: coords_line,
        time_column: "frame".into(),
        time,
        time_is_frames: true,
        rows: line_rows,
        parts: cols
            .into_iter()
            .zip(points)
            .map(|(c, pts)| RawPart {
                x_column: format!("{} x", c.name),
                y_column: format!("{} y", c.name),
                name: c.name,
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

/// The frame of a labelled image, `labeled-data/<video>/img0042.png` -> 42: the digits that end
/// its file stem (`None` if there are none, or they overflow an exact `f64`).
fn frame_of_image(path: &str) -> Option<f64> {
    let name = path.rsplit(['/', '\\']).next()?;
    let stem = name.rsplit_once('.').map_or(name, |(s, _)| s);
    let digits = &stem[stem.trim_end_matches(|c: char| c.is_ascii_digit()).len()..];
    if digits.is_empty() || digits.len() > 15 {
        return None;
    }
    digits.parse::<u64>().ok().map(|n| n as f64)
}

#[cfg(test)]
mod tests {
    use super::frame_of_image;

    #[test]
    fn frames_of_labelled_images() {
        assert_eq!(frame_of_image("labeled-data/video/img0042.png"), Some(42.0));
        assert_eq!(frame_of_image("labeled-data\\v1\\img7.jpg"), Some(7.0));
        assert_eq!(frame_of_image("img0000.png"), Some(0.0));
        assert_eq!(frame_of_image("labeled-data/video/img.png"), None);
        assert_eq!(frame_of_image("labeled-data/video3/"), None);
        assert_eq!(frame_of_image("x/img1234567890123456.png"), None);
    }
}
