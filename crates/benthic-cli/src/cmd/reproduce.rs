//! `benthic reproduce`: every figure and table of the paper registry, into one folder with an
//! index.

use crate::output::{print_json, Bar};
use anyhow::Result;
use benthic_report::paper::{items_json, number};
use benthic_report::reproduce::{self as task, ReproduceSettings};
use std::path::PathBuf;

/// Regenerates every figure and table of the paper that the project can make.
#[derive(clap::Args, Debug)]
#[command(
    allow_negative_numbers = true,
    after_help = "Examples:\n  benthic reproduce --out out   (then open out/index.md or out/index.html)\n  benthic reproduce --list\n  benthic reproduce --only fig3,table1 --out out"
)]
pub struct Args {
    /// Output folder.
    #[arg(long, default_value_os_t = ReproduceSettings::default().out)]
    pub out: PathBuf,
    /// Shorter runs where a job is long (learning, studies).
    #[arg(long)]
    pub quick: bool,
    /// Only these items (comma-separated ids; see --list).
    #[arg(long, value_delimiter = ',')]
    pub only: Option<Vec<String>>,
    /// List the items (id, what, the paper's numbers) and exit (it makes nothing, so it takes
    /// neither --out, --quick nor --only).
    #[arg(long, conflicts_with_all = ["out", "quick", "only"])]
    pub list: bool,
    /// Print JSON on stdout: with --list the items, otherwise the entries made (title, the
    /// paper's caption, images, body, data) and the index files.
    #[arg(long)]
    pub json: bool,
}

impl From<&Args> for ReproduceSettings {
    fn from(a: &Args) -> Self {
        ReproduceSettings {
            out: a.out.clone(),
            quick: a.quick,
            only: a.only.clone(),
        }
    }
}

/// Runs the subcommand.
pub fn run(a: &Args) -> Result<()> {
    let s = ReproduceSettings::from(a);
    if a.list {
        let items = s.listed()?;
        if a.json {
            return print_json(&items_json(&items));
        }
        for i in items {
            let nums: Vec<String> = i
                .numbers
                .iter()
                .filter_map(|id| number(id).map(|v| format!("{id} = {v}")))
                .collect();
            crate::outln!("{:<14} {}", i.id, i.title);
            if !nums.is_empty() {
                crate::outln!("{:<14} paper: {}", "", nums.join(", "));
            }
            let entries: Vec<&str> = i.captions.iter().map(|c| c.0).collect();
            crate::outln!("{:<14} entries: {}", "", entries.join(", "));
        }
        return Ok(());
    }
    s.items()?;
    super::output_folder(&a.out)?;
    let r = task::run(&s, &Bar::new("reproduce"))?;
    for i in &r.index {
        crate::errln!("wrote {}", i.display());
    }
    if a.json {
        print_json(&serde_json::json!({"entries": r.entries, "index": r.index}))?;
    }
    Ok(())
}
