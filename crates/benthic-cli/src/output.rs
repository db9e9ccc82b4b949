//! What the CLI prints: JSON on stdout, the list of written files on stderr.

use anyhow::Result;
use benthic_io::Written;
use serde::Serialize;

/// Writes a line to stdout; a closed pipe (`benthic ... | head -1`) or a stdout closed from the
/// start (`>&-`) becomes an error that `main` reports in one line with exit code 2, instead of a
/// panic or a silent success, and any other failed write (a full disk, `>/dev/full`) an error that
/// names stdout.
#[macro_export]
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!($crate::output::stdout(), $($arg)*).map_err($crate::output::stdout_error)?
    }};
}

/// Writes to stdout without a newline (see [`outln!`]).
#[macro_export]
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!($crate::output::stdout(), $($arg)*).map_err($crate::output::stdout_error)?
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

/// The one line for an error that is a closed stdout: the reader went away (a broken pipe,
/// `benthic ... | head -1`) or stdout was closed from the start (`>&-`, see
/// [`note_stdout_closed_at_start`]); `None` for any other error.
pub fn closed_stdout(e: &anyhow::Error) -> Option<&'static str> {
    e.chain().find_map(|c| {
        c.downcast_ref::<std::io::Error>()
            .and_then(closed_stdout_line)
    })
}

/// [`closed_stdout`] for a bare write error (the help, which clap prints itself).
pub fn closed_stdout_line(e: &std::io::Error) -> Option<&'static str> {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        return Some("error: stdout was closed before all the output was written (broken pipe)");
    }
    #[cfg(unix)]
    if e.raw_os_error() == Some(rustix::io::Errno::BADF.raw_os_error()) {
        return Some(
            "error: stdout is closed (`>&-`), so nothing could be written: \
             redirect it to a file, or to /dev/null to discard the output",
        );
    }
    None
}

/// Set by [`note_stdout_closed_at_start`].
#[cfg(unix)]
static STDOUT_CLOSED_AT_START: std::sync::atomic::AtomicBool =
    std::sync::atomic::AtomicBool::new(false);

/// Notes, first thing in `main`, whether the shell started the process with stdout closed
/// (`benthic ... >&-`), so that every write to [`stdout`] then fails as on a closed file (EBADF)
/// and the command ends with exit code 2 and one line, as for a closed pipe. It has to be told
/// from the file itself: Rust's runtime, before `main`, reopens a closed standard descriptor on
/// /dev/null (read-write), where every write succeeds, so the run would pass for a finished one
/// with exit 0 and nothing printed. That replacement is the /dev/null device opened read-write; a
/// user's `>/dev/null` is opened write-only and stays a success. The one case it cannot tell
/// apart is a read-write redirection onto /dev/null (`1<>/dev/null`), which is taken as closed.
/// A command that writes nothing to stdout is not affected.
#[cfg(unix)]
pub fn note_stdout_closed_at_start() {
    use rustix::fs::{fcntl_getfl, fstat, stat, FileType, OFlags};
    use std::os::fd::AsFd as _;
    let stdout = std::io::stdout();
    let fd = stdout.as_fd();
    let (Ok(out), Ok(null)) = (fstat(fd), stat("/dev/null")) else {
        return;
    };
    let dev_null = FileType::from_raw_mode(out.st_mode) == FileType::CharacterDevice
        && (out.st_rdev, out.st_dev, out.st_ino) == (null.st_rdev, null.st_dev, null.st_ino);
    let read_write = fcntl_getfl(fd).is_ok_and(|f| f & OFlags::RWMODE == OFlags::RDWR);
    if dev_null && read_write {
        STDOUT_CLOSED_AT_START.store(true, std::sync::atomic::Ordering::Relaxed);
    }
}

/// Stdout as the commands write to it ([`outln!`], [`out!`]): std's, locked, except that every
/// write fails as on a closed file (EBADF) when stdout was closed at the start
/// ([`note_stdout_closed_at_start`]).
pub struct Stdout(std::io::StdoutLock<'static>);

/// The locked [`Stdout`].
pub fn stdout() -> Stdout {
    Stdout(std::io::stdout().lock())
}

/// `Ok` unless stdout was closed at the start, then the error of a write to a closed file (EBADF).
pub fn stdout_open() -> std::io::Result<()> {
    #[cfg(unix)]
    if STDOUT_CLOSED_AT_START.load(std::sync::atomic::Ordering::Relaxed) {
        return Err(rustix::io::Errno::BADF.into());
    }
    Ok(())
}

impl std::io::Write for Stdout {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        stdout_open()?;
        self.0.write(buf)
    }

    fn flush(&mut self) -> std::io::Result<()> {
        stdout_open()?;
        self.0.flush()
    }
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
