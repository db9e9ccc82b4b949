//! The figure library seen from the subcommands not yet moved into `benthic-figures`: the same
//! trait, style and saving, so that every figure shares one style.

pub use benthic_figures::style::*;
pub use benthic_figures::Figure;
use std::path::{Path, PathBuf};

/// Saves `fig` at `size` as `<stem>.svg` and `<stem>.png`; returns both paths.
pub fn save<F: Figure>(fig: &F, stem: &Path, size: (u32, u32)) -> anyhow::Result<Vec<PathBuf>> {
    Ok(benthic_figures::save(
        &benthic_figures::Sized(fig, size),
        stem,
    )?)
}
