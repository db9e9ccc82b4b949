//! What the CLI prints: JSON on stdout, the list of written files on stderr.

use anyhow::Result;
use benthic_io::Written;
use serde::Serialize;

/// Writes a line to stdout; a closed pipe (`benthic ... | head -1`) becomes an error that `main`
/// reports in one line with exit code 2, instead of a panic, and any other failed write (a full
/// disk, `>/dev/full`) an error that names stdout.
#[macro_export]
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*).map_err($crate::output::stdout_error)?
    }};
}

/// Writes to stdout without a newline (see [`outln!`]).
#[macro_export]
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*).map_err($crate::output::stdout_error)?
    }};
}

/// Writes a line to stderr; a failed write (a closed or full stderr, `2>/dev/full`) is ignored,
/// where `eprintln!` would panic: stderr only carries messages, never the results.
#[macro_export]
macro_rules! errln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stderr().lock(), $($arg)*);
    }};
}

/// A failed write to stdout, named: the bare system error ("No space left on device") would not
/// say which file.
pub fn stdout_error(e: std::io::Error) -> anyhow::Error {
    anyhow::Error::new(e).context("writing to stdout")
}

/// Prints a value as pretty JSON on stdout.
pub fn print_json<T: Serialize + ?Sized>(value: &T) -> Result<()> {
    crate::outln!("{}", serde_json::to_string_pretty(value)?);
    Ok(())
}

/// A number of a text table to `decimals` places, or `-` where it is undefined (the cost of
/// transport at zero speed, 0/0): the same as the `null` of the JSON output, never `inf`/`NaN`.
pub fn cell(x: f64, decimals: usize) -> String {
    if x.is_finite() {
        format!("{x:.decimals$}")
    } else {
        "-".to_string()
    }
}

/// Whether an error is a closed stdout (the reader went away).
pub fn is_broken_pipe(e: &anyhow::Error) -> bool {
    e.chain().any(|c| {
        c.downcast_ref::<std::io::Error>()
            .is_some_and(|io| io.kind() == std::io::ErrorKind::BrokenPipe)
    })
}

/// Lists written files on stderr (stdout is kept for `--json`).
pub fn report(written: &Written) {
    for p in &written.0 {
        crate::errln!("wrote {}", p.display());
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
