//! The files of every benthic result, and the paper registry.
//!
//! Each module writes one task's result into a folder: CSV with documented columns, JSON, and the
//! figures of `benthic-figures` as SVG and PNG, every file written atomically by `benthic-io`. The
//! [`paper`] module is the one table of the paper's items (id, caption, the paper's numbers, how
//! to make the item) that `benthic reproduce`, `reproduce --list`, `--only` and Python's
//! `benthic.reproduce(...)` iterate.

#![forbid(unsafe_code)]

pub mod basins;
pub mod bifurcation;
pub mod drag;
pub mod dynamics;
pub mod kinematics;
pub mod learning;
pub mod maps;
pub mod orbit_diagram;
pub mod paper;
pub mod reproduce;
pub mod robot;
pub mod simulate;
pub mod study;
pub mod two_param;

pub use benthic_io::Written;
use benthic_tasks::TaskError;

/// What writing a report can fail with.
#[derive(Debug, thiserror::Error)]
pub enum ReportError {
    /// The task failed (or its settings were refused).
    #[error(transparent)]
    Task(#[from] TaskError),
    /// A file could not be written.
    #[error(transparent)]
    Io(#[from] benthic_io::IoError),
    /// A figure could not be drawn.
    #[error(transparent)]
    Figure(#[from] benthic_figures::FigureError),
    /// A file the report reads back (a committed dataset, a result) could not be read.
    #[error("{0}")]
    Read(String),
    /// A stop was requested (`benthic_rl::interrupt`: a signal, or Python's Ctrl-C) and the
    /// items already made are kept; the rest, and the index, are not made.
    #[error("stopped on request after {done} of {total} items (their files are in {out}); run again to make them all")]
    Interrupted {
        /// Items finished.
        done: usize,
        /// Items asked for.
        total: usize,
        /// The output folder.
        out: String,
    },
}

impl From<std::io::Error> for ReportError {
    fn from(e: std::io::Error) -> Self {
        ReportError::Read(e.to_string())
    }
}

impl From<serde_json::Error> for ReportError {
    fn from(e: serde_json::Error) -> Self {
        ReportError::Read(e.to_string())
    }
}

impl ReportError {
    /// Whether a run stopped on request (a training run after writing its checkpoint).
    pub fn is_interrupted(&self) -> bool {
        match self {
            ReportError::Task(e) => e.is_interrupted(),
            ReportError::Interrupted { .. } => true,
            _ => false,
        }
    }

    /// Whether the error is the user's input.
    pub fn is_input(&self) -> bool {
        match self {
            ReportError::Task(e) => e.is_input(),
            // An output path the user chose cannot be written: their input too.
            ReportError::Io(_) => true,
            ReportError::Figure(_) | ReportError::Read(_) => false,
            ReportError::Interrupted { .. } => true,
        }
    }
}

impl From<benthic_model::ModelError> for ReportError {
    fn from(e: benthic_model::ModelError) -> Self {
        ReportError::Task(e.into())
    }
}

impl From<benthic_analysis::AnalysisError> for ReportError {
    fn from(e: benthic_analysis::AnalysisError) -> Self {
        ReportError::Task(e.into())
    }
}

/// The result type of the crate.
pub type Result<T, E = ReportError> = std::result::Result<T, E>;

/// Saves a figure at a given size under `stem` (SVG and PNG) and records both paths.
pub(crate) fn save_figure<F: benthic_figures::Figure>(
    written: &mut Written,
    fig: &F,
    stem: &std::path::Path,
    size: (u32, u32),
) -> Result<()> {
    written.extend(benthic_figures::save(
        &benthic_figures::Sized(fig, size),
        stem,
    )?);
    Ok(())
}

/// The serde name of a unit enum value (`SpecialKind::ZeroCostFold` -> `zero_cost_fold`).
pub fn serde_name<T: serde::Serialize>(value: T) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(str::to_string))
        .unwrap_or_default()
}

/// `data/<name>` of the repository this crate was built from (the stored studies, the synthetic
/// tracker files), written without `..` so that the paths put in output files read plainly.
pub fn repository_data(name: &str) -> std::path::PathBuf {
    let crate_dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    // crates/benthic-report -> the repository.
    let root = crate_dir
        .parent()
        .and_then(|p| p.parent())
        .unwrap_or(crate_dir);
    root.join("data").join(name)
}
