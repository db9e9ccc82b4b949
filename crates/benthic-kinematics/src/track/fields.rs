//! Cells and lines shared by the readers: rows and separators, numbers, `# key = value` notes,
//! length units.

use super::{LengthUnit, Meta, Units};
use crate::KinematicsError;

/// Splits text into `(line number, cells)` with the detected separator, skipping blank lines and
/// `#` lines. Quoted cells (Kinovea quotes every cell, numbers too) are read by the `csv` crate,
/// so a separator or a `""` inside quotes is part of the cell.
pub(super) fn split_rows(text: &str) -> (char, Vec<(usize, Vec<String>)>) {
    let text = text.trim_start_matches('\u{feff}');
    let data_lines: Vec<&str> = text
        .lines()
        .filter(|l| !l.trim().is_empty() && !l.trim_start().starts_with('#'))
        .take(5)
        .collect();
    let count = |c: char| {
        data_lines
            .iter()
            .map(|l| l.matches(c).count())
            .sum::<usize>()
    };
    let sep = [';', '\t', ',']
        .into_iter()
        .max_by_key(|&c| count(c))
        .unwrap_or(',');
    let mut reader = csv::ReaderBuilder::new()
        .delimiter(sep as u8)
        .has_headers(false)
        .flexible(true)
        .from_reader(text.as_bytes());
    let mut rows = Vec::new();
    let mut record = csv::StringRecord::new();
    // (byte offset, newlines before it)
    let mut counted = (0usize, 0usize);
    // A malformed quote ends the table there; the readers then refuse what is missing.
    while let Ok(true) = reader.read_record(&mut record) {
        // The line from the byte offset (the csv crate's own line count lags after CRLF).
        let byte = record.position().map(|p| p.byte() as usize).unwrap_or(0);
        let start = (byte + usize::from(text.as_bytes().get(byte) == Some(&b'\n'))).min(text.len());
        // Counted from the previous record on: linear in the text.
        if start > counted.0 {
            counted.1 += text.as_bytes()[counted.0..start]
                .iter()
                .filter(|&&b| b == b'\n')
                .count();
            counted.0 = start;
        }
        let line = 1 + counted.1;
        // A quoted cell may hold a line break, which no tracker writes: escaped, so that a
        // message that quotes the cell stays one line and the cell matches no name.
        let cells: Vec<String> = record.iter().map(|c| escape_controls(c.trim())).collect();
        if cells.iter().all(String::is_empty) || cells[0].starts_with('#') {
            continue;
        }
        rows.push((line, cells));
    }
    (sep, rows)
}

/// `s` with its control characters (line breaks inside quotes) escaped as `\n`, `\u{..}`.
fn escape_controls(s: &str) -> String {
    if !s.chars().any(char::is_control) {
        return s.to_string();
    }
    s.chars()
        .flat_map(|c| {
            if c.is_control() {
                c.escape_default().collect::<Vec<_>>()
            } else {
                vec![c]
            }
        })
        .collect()
}

/// Refuses a data row with more or fewer cells than the header (one line: file, row, column).
pub(super) fn check_width(
    file: &str,
    row: usize,
    cells: &[String],
    header: &[String],
) -> Result<(), KinematicsError> {
    if cells.len() == header.len() {
        return Ok(());
    }
    let column = if cells.len() > header.len() {
        (header.len() + 1).to_string()
    } else {
        short(&header[cells.len()])
    };
    Err(KinematicsError::cell(
        file,
        row,
        &column,
        format!(
            "{} fields where the header has {}",
            cells.len(),
            header.len()
        ),
    ))
}

/// At most this many characters of a cell or a list of cells go into a message.
const SHOWN: usize = 200;

/// A cell for a message: at most [`SHOWN`] characters, control characters escaped.
pub(super) fn short(s: &str) -> String {
    let mut out: String = s
        .chars()
        .take(SHOWN)
        .flat_map(|c| {
            if c.is_control() {
                c.escape_default().collect::<Vec<_>>()
            } else {
                vec![c]
            }
        })
        .collect();
    if s.chars().count() > SHOWN {
        out.push_str("...");
    }
    out
}

/// Cells for a message (`a, b, c`), shortened like [`short`].
pub(super) fn list(cells: &[String]) -> String {
    short(&cells.join(", "))
}

/// A numeric cell: `Ok(None)` for missing, an error naming the row and column otherwise.
pub(super) fn number(
    file: &str,
    row: usize,
    column: &str,
    cell: &str,
    decimal_comma: bool,
) -> Result<Option<f64>, KinematicsError> {
    let c = cell.trim();
    if c.is_empty() || c.eq_ignore_ascii_case("nan") || c == "-" || c.eq_ignore_ascii_case("na") {
        return Ok(None);
    }
    let s = if decimal_comma {
        c.replace(',', ".")
    } else {
        c.to_string()
    };
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(Some(v)),
        Ok(v) => Err(KinematicsError::cell(
            file,
            row,
            column,
            format!("{v} is not a finite number"),
        )),
        Err(_) => Err(KinematicsError::cell(
            file,
            row,
            column,
            format!("{:?} is not a number", short(c)),
        )),
    }
}

/// The `# key = value` notes of a file: calibration and, if given, the coordinate units.
pub(super) fn parse_meta(file: &str, text: &str) -> Result<(Meta, Option<Units>), KinematicsError> {
    // The notes read; a note given twice, or one a letter or two from a known name (a misspelt
    // `leg_lenght_cm` fell back to the default leg length), is refused. Other `# a = b` lines
    // are the user's comments.
    const KEYS: [&str; 6] = [
        "px_per_cm",
        "fps",
        "leg_length_cm",
        "frequency_hz",
        "y_axis",
        "units",
    ];
    let mut seen: Vec<String> = Vec::new();
    let mut meta = Meta::default();
    let mut units = None;
    for (i, line) in text.lines().enumerate() {
        let l = line.trim();
        let Some(rest) = l.strip_prefix('#') else {
            continue;
        };
        let Some((k, v)) = rest.split_once('=') else {
            continue;
        };
        let key = k.trim().to_ascii_lowercase();
        let val = v.split_whitespace().next().unwrap_or("").to_string();
        if KEYS.contains(&key.as_str()) {
            if seen.contains(&key) {
                return Err(KinematicsError::cell(
                    file,
                    i + 1,
                    &key,
                    "given twice: expected each note once".to_string(),
                ));
            }
            seen.push(key.clone());
        } else if let Some(near) = KEYS
            .iter()
            .find(|k| strsim::damerau_levenshtein(k, &key) <= 2)
        {
            return Err(KinematicsError::cell(
                file,
                i + 1,
                &short(&key),
                format!("unknown note: expected {near} (notes: {})", KEYS.join(", ")),
            ));
        }
        let num = |name: &str| -> Result<Option<f64>, KinematicsError> {
            match val.parse::<f64>() {
                Ok(x) if x.is_finite() && x > 0.0 => match super::calibration_problem(name, x) {
                    None => Ok(Some(x)),
                    Some(allowed) => Err(KinematicsError::cell(
                        file,
                        i + 1,
                        name,
                        format!("{:?}: expected {allowed}", short(&val)),
                    )),
                },
                _ => Err(KinematicsError::cell(
                    file,
                    i + 1,
                    name,
                    format!("{:?} is not a positive number", short(&val)),
                )),
            }
        };
        match key.as_str() {
            "px_per_cm" => meta.px_per_cm = num("px_per_cm")?,
            "fps" => meta.fps = num("fps")?,
            "leg_length_cm" => meta.leg_length_cm = num("leg_length_cm")?,
            "frequency_hz" => meta.frequency_hz = num("frequency_hz")?,
            "y_axis" => {
                meta.y_down = match val.as_str() {
                    "up" => Some(false),
                    "down" => Some(true),
                    _ => {
                        return Err(KinematicsError::cell(
                            file,
                            i + 1,
                            "y_axis",
                            format!("{:?}: expected up or down", short(&val)),
                        ))
                    }
                }
            }
            "units" => {
                units = Some(unit_of(&val).ok_or_else(|| {
                    KinematicsError::cell(
                        file,
                        i + 1,
                        "units",
                        format!("{:?}: expected px, mm, cm or m", short(&val)),
                    )
                })?)
            }
            _ => {}
        }
    }
    Ok((meta, units))
}

/// A length unit by name: `px`, `mm`, `cm` or `m`.
pub(super) fn unit_of(s: &str) -> Option<Units> {
    match s.trim().to_ascii_lowercase().as_str() {
        "px" | "pixel" | "pixels" => Some(Units::Px),
        "mm" => Some(Units::Length(0.1)),
        "cm" => Some(Units::Length(1.0)),
        "m" => Some(Units::Length(100.0)),
        _ => None,
    }
}

/// The coordinate units: the file's, else the options', else the format's default; an error
/// when the file and the options disagree or nothing says.
pub(super) fn resolve_units(
    file: &str,
    row: usize,
    column: &str,
    in_file: Option<Units>,
    given: Option<LengthUnit>,
    default: Option<Units>,
) -> Result<Units, KinematicsError> {
    match (in_file, given) {
        (Some(f), Some(g)) if f != g.units() => Err(KinematicsError::cell(
            file,
            row,
            column,
            format!(
                "the file's unit is {}, --units says {}: give the file's or none",
                unit_name(f),
                unit_name(g.units())
            ),
        )),
        (Some(f), _) => Ok(f),
        (None, Some(g)) => Ok(g.units()),
        (None, None) => default.ok_or_else(|| {
            KinematicsError::cell(
                file,
                row,
                column,
                "the file does not say its coordinate unit (Kinovea writes calibrated units, or pixels without a calibration): give units (--units) px, mm, cm or m",
            )
        }),
    }
}

/// A unit's name for messages.
pub(super) fn unit_name(u: Units) -> String {
    match u {
        Units::Px => "px".into(),
        Units::Length(0.1) => "mm".into(),
        Units::Length(1.0) => "cm".into(),
        Units::Length(100.0) => "m".into(),
        Units::Length(c) => format!("{} cm", benthic_model::show(c)),
    }
}
