//! Errors of the kinematics pipeline: every one names the file and, where it applies, the row
//! (1-based line number in the file) and the column.

/// What can go wrong reading or reducing a track.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KinematicsError {
    /// A cell that is not a number (or not what the format allows).
    #[error("{file}: row {row}, column {column}: {message}")]
    Cell {
        /// The file.
        file: String,
        /// 1-based line number.
        row: usize,
        /// Column header.
        column: String,
        /// What is wrong.
        message: String,
    },
    /// A column the format or the body parts need is absent.
    #[error("{file}: row {row}: missing column {column} (found: {found})")]
    MissingColumn {
        /// The file.
        file: String,
        /// Header row.
        row: usize,
        /// The column wanted.
        column: String,
        /// The columns present.
        found: String,
    },
    /// A body part asked for is not in the file.
    #[error("{file}: row {row}: unknown body part {part:?} (the file has: {available})")]
    UnknownPart {
        /// The file.
        file: String,
        /// Header row.
        row: usize,
        /// The part asked for.
        part: String,
        /// The parts the file has.
        available: String,
    },
    /// Time (or frame number) does not increase.
    #[error(
        "{file}: row {row}, column {column}: time {} does not increase (previous {})",
        benthic_model::show(*.time),
        benthic_model::show(*.previous)
    )]
    TimeBackwards {
        /// The file.
        file: String,
        /// 1-based line number.
        row: usize,
        /// The time column.
        column: String,
        /// The value on this row.
        time: f64,
        /// The value on the row before.
        previous: f64,
    },
    /// Too few usable frames or steps.
    #[error("{file}: {what}: {found} found, at least {needed} needed")]
    TooFew {
        /// The file.
        file: String,
        /// What is counted.
        what: String,
        /// How many there are.
        found: usize,
        /// How many are needed.
        needed: usize,
    },
    /// A run of missing frames longer than may be interpolated.
    #[error("{file}: rows {first_row}-{last_row}, column {column}: {frames} consecutive missing frames (at most {max} are interpolated; see --max-gap)")]
    LongGap {
        /// The file.
        file: String,
        /// Line of the first missing frame (or the last good line before inserted frames).
        first_row: usize,
        /// Line of the last missing frame.
        last_row: usize,
        /// Column of the body part.
        column: String,
        /// Length of the gap in frames.
        frames: usize,
        /// The longest gap allowed.
        max: usize,
    },
    /// A file-level problem (layout, calibration not given, unknown format).
    #[error("{file}: {message}")]
    Format {
        /// The file.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// An option out of range.
    #[error("invalid {name} = {}: expected {allowed}", benthic_model::show(*.value))]
    Invalid {
        /// The option.
        name: String,
        /// The value given.
        value: f64,
        /// What is allowed.
        allowed: String,
    },
}

impl KinematicsError {
    pub(crate) fn format(file: &str, message: impl Into<String>) -> Self {
        KinematicsError::Format {
            file: file.to_string(),
            message: message.into(),
        }
    }
    pub(crate) fn cell(file: &str, row: usize, column: &str, message: impl Into<String>) -> Self {
        KinematicsError::Cell {
            file: file.to_string(),
            row,
            column: column.to_string(),
            message: message.into(),
        }
    }
}
