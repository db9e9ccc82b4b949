//! `benthic explore`: serves the browser explorer (docs/explore.md) with
//! `benthic_tasks::explore`, which builds it first if it is missing, and prints the URL.

use anyhow::Result;
use benthic_tasks::explore::{self, Build, ExploreSettings};
use std::io::Write;
use std::path::PathBuf;

/// Serves the interactive explorer (Fig. 3, cobweb, walker, basins, regime map, policies).
#[derive(clap::Args, Debug)]
#[command(
    after_help = "Examples:\n  benthic explore\n  benthic explore --port 8080\n\nOpen the printed URL; add ?alpha0=2.25&gamma=0.1&kappa=0 to start from a view. The page is static files (web/ and the built web/pkg/): any web server can host them."
)]
pub struct Args {
    /// Port on 127.0.0.1 (0: any free port).
    #[arg(long, default_value_t = ExploreSettings::default().port)]
    pub port: u16,
    /// The page's directory (default: web/ of this source tree).
    #[arg(long)]
    pub dir: Option<PathBuf>,
    /// Rebuild the WebAssembly module even if it is there.
    #[arg(long)]
    pub rebuild: bool,
    /// Never build: fail if the module is missing.
    #[arg(long, conflicts_with = "rebuild")]
    pub no_build: bool,
}

/// `benthic explore`.
pub fn run(a: &Args) -> Result<()> {
    let settings = ExploreSettings {
        dir: a.dir.clone(),
        port: a.port,
        build: match (a.rebuild, a.no_build) {
            (true, _) => Build::Always,
            (_, true) => Build::Never,
            _ => Build::IfMissing,
        },
    };
    let on_build =
        |script: &std::path::Path| crate::errln!("building the explorer: {}", script.display());
    // A TaskError is classified by `is_input_error`: a bad page or port exits 2.
    let explorer = explore::start(&settings, &on_build)?;
    let mut out = crate::output::stdout();
    writeln!(out, "benthic explorer: {} (Ctrl-C stops)", explorer.url())?;
    out.flush()?;
    drop(out); // stdout's lock, not held while serving
    explorer.serve();
    Ok(())
}
