//! Plain file primitives that know nothing of who owns a path: bounded reads of text
//! files, the atomic replacement of a file, and the names of the temporaries it uses.
//! [`crate::io`] puts the manifest's rule ([`crate::manifest`]) in front of the writes;
//! the manifest and the marker use these directly for their own bookkeeping files.

use crate::error::{Error, Result};
use std::fs::{self, File};
use std::io::{Read, Write};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// Writes `bytes` to `path` atomically: to a temporary file in the same directory, synced,
/// then renamed over `path`. A reader sees the old file or the new one, never a part.
/// Checks no ownership: [`crate::io::write_atomic`] is the one to call for a results
/// directory's files.
///
/// # Errors
/// The file cannot be written (naming it).
pub fn replace(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let tmp = temporary(dir, path);
    let write = || -> std::io::Result<()> {
        let mut f = File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
        fs::rename(&tmp, path)
    };
    write().map_err(|e| {
        let _ = fs::remove_file(&tmp);
        Error::io(path, e)
    })
}

/// A temporary file's name beside `path` in `dir`, unique per process and call, so
/// concurrent writers never share one (`.<name>.tmp-<pid>-<n>`).
pub(crate) fn temporary(dir: &Path, path: &Path) -> std::path::PathBuf {
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    dir.join(format!(".{name}.tmp-{}-{n}", std::process::id()))
}

/// The longest line [`read_results`](crate::io::read_results) accepts, in bytes (64 MiB):
/// far above a record with
/// a full trace (a few kilobytes), and small enough to hold in memory.
pub const MAX_RESULTS_LINE: u64 = 64 << 20;

/// The largest metadata file optbench reads whole (`grid.json`, `provenance.json`,
/// `experiment.toml`, the marker): 64 MiB, far above what it writes.
pub const MAX_METADATA_FILE: u64 = 64 << 20;

/// Reads a text file optbench wrote, bounded: `None` if it does not exist; an error if
/// it is not a regular file (checked before opening it, so a FIFO never blocks and a
/// device such as `/dev/zero` is never read), is longer than `max` bytes, or is not
/// UTF-8.
///
/// # Errors
/// [`Error::Invalid`] naming `path` and what is wrong, or the I/O error.
pub fn read_text(path: &Path, max: u64) -> Result<Option<String>> {
    let meta = match fs::metadata(path) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(Error::io(path, e)),
    };
    if !meta.is_file() {
        return Err(irregular(path));
    }
    if meta.len() > max {
        return Err(Error::invalid(
            path,
            format!(
                "is {} bytes, more than the {max} optbench reads from such a file",
                meta.len()
            ),
        ));
    }
    let file = File::open(path).map_err(|e| Error::io(path, e))?;
    refuse_irregular(path, &file)?;
    let mut text = String::new();
    file.take(max + 1)
        .read_to_string(&mut text)
        .map_err(|e| match e.kind() {
            std::io::ErrorKind::InvalidData => Error::invalid(path, "is not UTF-8 text"),
            _ => Error::io(path, e),
        })?;
    if text.len() as u64 > max {
        return Err(Error::invalid(path, format!("is longer than {max} bytes")));
    }
    Ok(Some(text))
}

/// An error unless `file` (opened from `path`) is a regular file: a device such as
/// `/dev/zero`, a directory or a FIFO would be read without end.
///
/// # Errors
/// [`Error::Invalid`] naming `path`, or the metadata's I/O error.
pub fn refuse_irregular(path: &Path, file: &File) -> Result<()> {
    let meta = file.metadata().map_err(|e| Error::io(path, e))?;
    if meta.is_file() {
        return Ok(());
    }
    Err(irregular(path))
}

/// The error of a path that is not a regular file.
pub(crate) fn irregular(path: &Path) -> Error {
    Error::invalid(
        path,
        "is not a regular file (a device, directory or pipe); it must be the file optbench \
         wrote",
    )
}

/// Whether `name` is of the form `.<name>.tmp-<digits>-<digits>` ([`write_atomic`]'s).
pub(crate) fn is_temporary(name: &str) -> bool {
    temporary_of(name).is_some()
}

/// The file a temporary named `.<name>.tmp-<digits>-<digits>` was for: `<name>`.
pub(crate) fn temporary_of(name: &str) -> Option<&str> {
    let rest = name.strip_prefix('.')?;
    let (target, tail) = rest.rsplit_once(".tmp-")?;
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    tail.split_once('-')
        .is_some_and(|(pid, n)| digits(pid) && digits(n))
        .then_some(target)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn temporaries_are_recognised_by_their_whole_name() {
        assert!(is_temporary(".cd.svg.tmp-123-4"));
        assert!(is_temporary(".results.jsonl.tmp-1-0"));
        for name in [
            "cd.svg.tmp-1-2",
            ".cd.svg.tmp-1",
            ".cd.svg.tmp-x-2",
            ".cd.svg",
            "report.md",
        ] {
            assert!(!is_temporary(name), "{name}");
        }
    }
}
