//! What the CLI prints: JSON on stdout, the list of written files on stderr.

use anyhow::Result;
use benthic_io::Written;
use serde::Serialize;

/// Prints a value as pretty JSON on stdout.
pub fn print_json<T: Serialize + ?Sized>(value: &T) -> Result<()> {
    println!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}

/// Lists written files on stderr (stdout is kept for `--json`).
pub fn report(written: &Written) {
    for p in &written.0 {
        eprintln!("wrote {}", p.display());
    }
}

/// A progress bar on stderr for the tasks' [`benthic_tasks::Progress`] reports.
pub struct Bar(indicatif::ProgressBar);

impl Bar {
    /// A bar whose messages start with `what`.
    pub fn new(what: &str) -> Self {
        let pb = indicatif::ProgressBar::new(0);
        pb.set_style(
            indicatif::ProgressStyle::with_template(
                "{spinner} [{elapsed_precise}] {bar:30} {pos}/{len} {prefix}: {msg}",
            )
            .unwrap_or_else(|_| indicatif::ProgressStyle::default_bar()),
        );
        pb.set_prefix(what.to_string());
        Bar(pb)
    }
}

impl benthic_tasks::Progress for Bar {
    fn update(&self, done: u64, total: u64, message: &str) {
        self.0.set_length(total);
        self.0.set_position(done);
        self.0.set_message(message.to_string());
        if done >= total {
            self.0.finish_and_clear();
        }
    }
}
