//! Output files for every benthic crate, the bounded reads of its input files, and its settings
//! read one strict way ([`settings`]: TOML configs and Python's keywords).
//!
//! Every file is written to a uniquely named temporary file in the destination's folder and then
//! renamed over the destination, so an interrupted run never leaves a partial file under the final
//! name, and two writers never share a temporary file. Stale temporaries of a killed process carry
//! the [`TEMP_PREFIX`] and can be removed with [`remove_stale_temporaries`].
//!
//! ```
//! let dir = tempfile::tempdir().unwrap();
//! let path = dir.path().join("a/b.json");
//! benthic_io::write_json(&path, &serde_json::json!({"v": 1.5})).unwrap();
//! assert_eq!(std::fs::read_to_string(&path).unwrap(), "{\n  \"v\": 1.5\n}\n");
//! ```

#![forbid(unsafe_code)]

pub mod auto;
pub mod seed;
pub mod settings;
pub mod undefined;

use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};

/// The prefix of every temporary file this crate makes.
pub const TEMP_PREFIX: &str = ".benthic-tmp-";

/// A failed write, naming the path.
#[derive(Debug, thiserror::Error)]
pub enum IoError {
    /// The file or folder could not be written.
    #[error("cannot write {path}: {reason}")]
    Write {
        /// The destination.
        path: PathBuf,
        /// The operating system's reason. Not the error's `source()`: the message already says
        /// it, and a chain printed with `{:#}` would say it twice.
        reason: std::io::Error,
    },
    /// The value could not be serialised.
    #[error("cannot serialise {path}: {message}")]
    Serialise {
        /// The destination.
        path: PathBuf,
        /// What failed.
        message: String,
    },
}

fn write_err(path: &Path) -> impl FnOnce(std::io::Error) -> IoError + '_ {
    move |reason| IoError::Write {
        path: path.to_path_buf(),
        reason,
    }
}

/// Writes `bytes` to `path` atomically (temporary file in the same folder, fsync, rename),
/// creating parent folders. The finished file is readable by everyone (0644 on Unix).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<(), IoError> {
    let parent = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent)
        .map_err(|e| {
            // "File exists" said of a folder that could not be made: something else has its name.
            if e.kind() == std::io::ErrorKind::AlreadyExists {
                std::io::Error::new(e.kind(), "it exists and is not a folder")
            } else {
                e
            }
        })
        .map_err(write_err(parent))?;
    let mut tmp = tempfile::Builder::new()
        .prefix(TEMP_PREFIX)
        .tempfile_in(parent)
        .map_err(write_err(path))?;
    tmp.write_all(bytes).map_err(write_err(path))?;
    tmp.as_file().sync_all().map_err(write_err(path))?;
    tmp.persist(path).map_err(|e| IoError::Write {
        path: path.to_path_buf(),
        reason: e.error,
    })?;
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        std::fs::set_permissions(path, std::fs::Permissions::from_mode(0o644))
            .map_err(write_err(path))?;
    }
    Ok(())
}

/// Whether files can be written in the folder `dir`: a temporary file is made there and removed.
/// Checked before a run that writes several files, so that a folder without write permission
/// is refused before any work, not after the first files are written.
pub fn check_writable(dir: &Path) -> Result<(), IoError> {
    tempfile::Builder::new()
        .prefix(TEMP_PREFIX)
        .tempfile_in(dir)
        .map(drop)
        .map_err(write_err(dir))
}

/// Removes the temporaries a killed writer left in `dir` (not recursive); returns how many.
pub fn remove_stale_temporaries(dir: &Path) -> usize {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    entries
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with(TEMP_PREFIX))
        .filter(|e| std::fs::remove_file(e.path()).is_ok())
        .count()
}

/// Rows as CSV bytes, with a header from the row type's field names.
pub fn csv_bytes<T: Serialize>(rows: impl IntoIterator<Item = T>) -> Result<Vec<u8>, String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    for r in rows {
        w.serialize(r).map_err(|e| e.to_string())?;
    }
    w.into_inner().map_err(|e| e.to_string())
}

/// Writes rows as CSV with a header from the row type's field names.
pub fn write_csv<T: Serialize>(
    path: &Path,
    rows: impl IntoIterator<Item = T>,
) -> Result<(), IoError> {
    let bytes = csv_bytes(rows).map_err(|message| IoError::Serialise {
        path: path.to_path_buf(),
        message,
    })?;
    write_atomic(path, &bytes)
}

/// Writes rows as CSV; with no rows, the header alone (taken from `sample`'s field names), so that
/// an empty table is still a table and never a 0-byte file.
pub fn write_csv_or_header<T: Serialize>(
    path: &Path,
    rows: &[T],
    sample: &T,
) -> Result<(), IoError> {
    if !rows.is_empty() {
        return write_csv(path, rows);
    }
    let bytes = csv_bytes(std::iter::once(sample)).map_err(|message| IoError::Serialise {
        path: path.to_path_buf(),
        message,
    })?;
    let text = String::from_utf8_lossy(&bytes);
    let header = text.lines().next().unwrap_or("");
    write_text(path, &format!("{header}\n"))
}

/// Writes a value as pretty JSON with a final newline.
pub fn write_json<T: Serialize + ?Sized>(path: &Path, value: &T) -> Result<(), IoError> {
    let mut s = serde_json::to_string_pretty(value).map_err(|e| IoError::Serialise {
        path: path.to_path_buf(),
        message: e.to_string(),
    })?;
    s.push('\n');
    write_atomic(path, s.as_bytes())
}

/// Writes text.
pub fn write_text(path: &Path, text: &str) -> Result<(), IoError> {
    write_atomic(path, text.as_bytes())
}

/// The files a job wrote, in order.
#[derive(Debug, Default, Clone, Serialize, PartialEq)]
pub struct Written(pub Vec<PathBuf>);

impl Written {
    /// Records a path.
    pub fn push(&mut self, p: impl Into<PathBuf>) {
        self.0.push(p.into());
    }
    /// Records several.
    pub fn extend(&mut self, ps: impl IntoIterator<Item = PathBuf>) {
        self.0.extend(ps);
    }
    /// The paths with one of the given extensions, relative to `root` where they lie under it.
    pub fn with_extensions(&self, root: &Path, exts: &[&str]) -> Vec<PathBuf> {
        self.0
            .iter()
            .filter(|f| {
                f.extension()
                    .and_then(|e| e.to_str())
                    .is_some_and(|e| exts.contains(&e))
            })
            .map(|f| f.strip_prefix(root).unwrap_or(f).to_path_buf())
            .collect()
    }
}

/// The most bytes a text input (a settings TOML, a policy, a tracker file, a study's records)
/// may hold: far above any real one, and a bound on what a read allocates.
pub const MAX_TEXT_INPUT: u64 = 1 << 30;

/// Reads the whole of `path`, refusing more than `limit` bytes: a device such as `/dev/zero`,
/// or a file of another kind, gives an error instead of a read that grows until memory runs out.
/// Errors are the operating system's, or `InvalidData` saying the limit.
///
/// ```
/// let dir = tempfile::tempdir().unwrap();
/// let p = dir.path().join("a.txt");
/// std::fs::write(&p, "12345").unwrap();
/// assert_eq!(benthic_io::read_limited(&p, 5).unwrap(), b"12345");
/// let e = benthic_io::read_limited(&p, 4).unwrap_err();
/// assert_eq!(e.to_string(), "more than 4 bytes: not a file of this kind");
/// ```
pub fn read_limited(path: &Path, limit: u64) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    let too_big = || {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            format!("more than {}: not a file of this kind", show_bytes(limit)),
        )
    };
    // A named pipe is opened without blocking: a blocking open waits for a writer, forever if
    // none comes, and no signal ends the wait from Python (the open is retried on EINTR). With
    // no writer it then reads as empty; a pipe being written (`<(...)`) is read as it comes.
    #[cfg(unix)]
    let fifo = {
        use std::os::unix::fs::FileTypeExt;
        std::fs::metadata(path).is_ok_and(|m| m.file_type().is_fifo())
    };
    #[cfg(not(unix))]
    let fifo = false;
    let file = if fifo {
        open_nonblocking(path)?
    } else {
        std::fs::File::open(path)?
    };
    // A regular file says its size: refuse it before reading.
    if file
        .metadata()
        .is_ok_and(|m| m.is_file() && m.len() > limit)
    {
        return Err(too_big());
    }
    // A device (`/dev/zero`, `/dev/urandom`, a disk) is refused before reading too: it is never
    // an input file, and reading it to the limit would take up to the limit's memory. Pipes
    // (`<(...)`) are read, to the limit.
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if file.metadata().is_ok_and(|m| {
            let t = m.file_type();
            t.is_char_device() || t.is_block_device()
        }) {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                "a device, not a file",
            ));
        }
    }
    // In chunks, checked before each append, so the buffer never grows past the limit (a
    // `read_to_end` would double it to twice the limit on the last byte).
    let mut file = file;
    let mut bytes = Vec::new();
    let mut chunk = vec![0u8; 1 << 16];
    loop {
        let n = match file.read(&mut chunk) {
            Ok(0) => return Ok(bytes),
            Ok(n) => n,
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            // A pipe opened without blocking whose writer has not written yet.
            Err(e) if fifo && e.kind() == std::io::ErrorKind::WouldBlock => {
                std::thread::sleep(std::time::Duration::from_millis(1));
                continue;
            }
            Err(e) => return Err(e),
        };
        if (bytes.len() + n) as u64 > limit {
            return Err(too_big());
        }
        bytes.extend_from_slice(&chunk[..n]);
    }
}

#[cfg(unix)]
fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    use std::os::unix::fs::OpenOptionsExt;
    std::fs::OpenOptions::new()
        .read(true)
        .custom_flags(libc::O_NONBLOCK)
        .open(path)
}

#[cfg(not(unix))]
fn open_nonblocking(path: &Path) -> std::io::Result<std::fs::File> {
    std::fs::File::open(path)
}

/// [`read_limited`] to [`MAX_TEXT_INPUT`], as UTF-8 text (`std::fs::read_to_string` with a bound).
pub fn read_text(path: &Path) -> std::io::Result<String> {
    String::from_utf8(read_limited(path, MAX_TEXT_INPUT)?).map_err(|_| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        )
    })
}

/// The longest message a front end shows, in characters: a quoted 50 MB header line is not a
/// clear message.
pub const MAX_MESSAGE_CHARS: usize = 2000;

/// A message as the front ends show it: one line (line and paragraph breaks, which paths and
/// quoted values may hold, escaped) and at most [`MAX_MESSAGE_CHARS`] characters.
///
/// ```
/// assert_eq!(benthic_io::message_line("a\nb.csv: cannot read"), "a\\nb.csv: cannot read");
/// let long = benthic_io::message_line(&"x".repeat(5000));
/// assert!(long.ends_with("... (3000 more characters)") && long.len() < 2100);
/// ```
pub fn message_line(s: &str) -> String {
    let mut out = String::with_capacity(s.len().min(MAX_MESSAGE_CHARS + 40));
    let mut shown = 0usize;
    let mut chars = s.chars();
    for c in chars.by_ref() {
        match c {
            '\n' => out.push_str("\\n"),
            '\r' => out.push_str("\\r"),
            '\u{2028}' => out.push_str("\\u{2028}"),
            '\u{2029}' => out.push_str("\\u{2029}"),
            c => out.push(c),
        }
        shown += 1;
        if shown == MAX_MESSAGE_CHARS {
            break;
        }
    }
    let rest = chars.count();
    if rest > 0 {
        out.push_str(&format!("... ({rest} more characters)"));
    }
    out
}

/// `1073741824` as `1 GiB`, other sizes in bytes.
fn show_bytes(n: u64) -> String {
    const GIB: u64 = 1 << 30;
    if n >= GIB && n.is_multiple_of(GIB) {
        format!("{} GiB", n / GIB)
    } else {
        format!("{n} bytes")
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_file_where_a_folder_should_be_is_named() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("plain");
        std::fs::write(&file, "x").unwrap();
        let e = super::write_atomic(&file.join("fig.svg"), b"<svg/>").unwrap_err();
        assert_eq!(
            e.to_string(),
            format!(
                "cannot write {}: it exists and is not a folder",
                file.display()
            )
        );
    }

    #[test]
    fn reads_are_bounded_on_devices_and_large_files() {
        // A device is refused before any read (/dev/zero never ends).
        if std::path::Path::new("/dev/zero").exists() {
            let e = super::read_limited(std::path::Path::new("/dev/zero"), 1 << 20).unwrap_err();
            assert_eq!(e.kind(), std::io::ErrorKind::InvalidData);
            assert_eq!(e.to_string(), "a device, not a file");
        }
        let dir = tempfile::tempdir().unwrap();
        // A pipe that never ends is read to the limit and refused one chunk past it.
        let fifo = dir.path().join("fifo");
        if std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .is_ok_and(|s| s.success())
        {
            // A second reader held open lets the writer open at once (no race with the reader
            // under test), and its closing ends the writer.
            let keeper = super::open_nonblocking(&fifo).unwrap();
            let mut f = std::fs::OpenOptions::new().write(true).open(&fifo).unwrap();
            let writer = std::thread::spawn(move || {
                use std::io::Write;
                while f.write_all(&[b'a'; 4096]).is_ok() {}
            });
            let e = super::read_limited(&fifo, 1 << 20).unwrap_err();
            assert_eq!(
                e.to_string(),
                "more than 1048576 bytes: not a file of this kind"
            );
            drop(keeper);
            writer.join().unwrap();
            // What a writer wrote before it closed is read to the end.
            let keeper = super::open_nonblocking(&fifo).unwrap();
            std::fs::write(&fifo, "written, then closed").unwrap();
            assert_eq!(
                super::read_limited(&fifo, 1 << 20).unwrap(),
                b"written, then closed"
            );
            drop(keeper);
            // A named pipe no one writes reads as empty, at once: a blocking open waited for a
            // writer forever, and from Python no Ctrl-C ended it.
            assert_eq!(super::read_limited(&fifo, 1 << 20).unwrap(), b"");
        }
        let p = dir.path().join("big");
        std::fs::write(&p, vec![b'a'; 3000]).unwrap();
        assert_eq!(super::read_limited(&p, 3000).unwrap().len(), 3000);
        assert!(super::read_limited(&p, 2999).is_err());
        assert_eq!(super::show_bytes(1 << 30), "1 GiB");
        std::fs::write(&p, [0xff, 0xfe]).unwrap();
        assert_eq!(
            super::read_text(&p).unwrap_err().to_string(),
            "stream did not contain valid UTF-8"
        );
        assert!(
            super::read_text(dir.path()).is_err(),
            "a directory is not text"
        );
    }

    use super::*;

    #[test]
    fn writes_atomically_and_leaves_no_temporary() {
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("x/y.csv");
        #[derive(Serialize)]
        struct Row {
            a: u32,
            b: f64,
        }
        write_csv(&p, [Row { a: 1, b: 0.5 }, Row { a: 2, b: -1.0 }]).unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "a,b\n1,0.5\n2,-1.0\n");
        let names: Vec<_> = std::fs::read_dir(dir.path().join("x"))
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(names.len(), 1);
    }

    #[test]
    fn an_empty_table_keeps_its_header() {
        #[derive(Serialize)]
        struct Row {
            episode: u32,
            reward: f64,
        }
        let dir = tempfile::tempdir().unwrap();
        let p = dir.path().join("e.csv");
        let sample = Row {
            episode: 0,
            reward: 0.0,
        };
        write_csv_or_header(&p, &[], &sample).unwrap();
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "episode,reward\n");
        write_csv_or_header(
            &p,
            &[Row {
                episode: 3,
                reward: 1.5,
            }],
            &sample,
        )
        .unwrap();
        assert_eq!(
            std::fs::read_to_string(&p).unwrap(),
            "episode,reward\n3,1.5\n"
        );
    }

    #[test]
    fn stale_temporaries_are_removed() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join(format!("{TEMP_PREFIX}abc")), b"partial").unwrap();
        std::fs::write(dir.path().join("keep.txt"), b"x").unwrap();
        assert_eq!(remove_stale_temporaries(dir.path()), 1);
        assert!(dir.path().join("keep.txt").exists());
    }

    #[test]
    fn an_unwritable_path_is_named() {
        let e = write_text(Path::new("/proc/benthic/x.txt"), "x").unwrap_err();
        assert!(e.to_string().contains("/proc/benthic"), "{e}");
    }
}
