//! File output: atomic writes and the append-only results file.

use crate::error::{Error, Result};
use crate::record::RunRecord;
use std::fs::{self, File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// Writes `bytes` to `path` atomically: to a temporary file in the same directory, synced,
/// then renamed over `path`. A reader sees the old file or the new one, never a part.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    // Unique per process and call, so concurrent writers never share a temporary file.
    static COUNTER: AtomicU64 = AtomicU64::new(0);
    let n = COUNTER.fetch_add(1, Ordering::Relaxed);
    let tmp = dir.join(format!(".{name}.tmp-{}-{n}", std::process::id()));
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

/// The longest line [`read_results`] accepts, in bytes (64 MiB): far above a record with
/// a full trace (a few kilobytes), and small enough to hold in memory.
pub const MAX_RESULTS_LINE: u64 = 64 << 20;

/// Reads the complete records of a `results.jsonl`.
///
/// A last line without its newline is the trace of an interrupted write: it is dropped
/// (and reported in the second value). Any other line that does not parse is an error
/// naming the file and line, with how to recover. A path that is not a regular file (a
/// device, a directory, a FIFO) and a line longer than [`MAX_RESULTS_LINE`] are errors,
/// so a results file never costs unbounded memory or time.
pub fn read_results(path: &Path) -> Result<(Vec<RunRecord>, bool)> {
    let (numbered, torn) = read_numbered(path)?;
    Ok((numbered.into_iter().map(|(_, r)| r).collect(), torn))
}

/// As [`read_results`], each record with its 1-based line number.
pub fn read_numbered(path: &Path) -> Result<(Vec<(usize, RunRecord)>, bool)> {
    let file = match File::open(path) {
        Ok(f) => f,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok((Vec::new(), false)),
        Err(e) => return Err(Error::io(path, e)),
    };
    refuse_irregular(path, &file)?;
    let mut reader = BufReader::new(file);
    let mut records = Vec::new();
    let mut line = String::new();
    let mut number = 0;
    let bad = |number: usize, message: String| Error::Results {
        path: path.to_path_buf(),
        line: number,
        message,
    };
    loop {
        line.clear();
        let n = (&mut reader)
            .take(MAX_RESULTS_LINE + 1)
            .read_line(&mut line)
            .map_err(|e| match e.kind() {
                std::io::ErrorKind::InvalidData => bad(
                    number + 1,
                    "is not UTF-8 text; results.jsonl holds one JSON record per line".into(),
                ),
                _ => Error::io(path, e),
            })?;
        if n == 0 {
            return Ok((records, false));
        }
        number += 1;
        if n as u64 > MAX_RESULTS_LINE {
            return Err(bad(
                number,
                format!("longer than {MAX_RESULTS_LINE} bytes: not a record optbench wrote"),
            ));
        }
        if !line.ends_with('\n') {
            return Ok((records, true));
        }
        if line.trim().is_empty() {
            continue;
        }
        let record = serde_json::from_str(&line).map_err(|e| {
            bad(
                number,
                format!(
                    "not a complete run record ({e}); the line was damaged (an edit, or a \
                     copy cut short). Delete that line and rerun with --resume to redo its \
                     run, or start over with --fresh"
                ),
            )
        })?;
        records.push((number, record));
    }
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
    Err(Error::Invalid {
        path: path.to_path_buf(),
        message: "is not a regular file (a device, directory or pipe); it must be the \
                  file optbench wrote"
            .into(),
    })
}

/// Removes the temporary files an interrupted [`write_atomic`] left behind (named
/// `.<name>.tmp-<pid>-<n>`) in `dir` and its subdirectories (three levels deep, as the
/// report's `charts/`, `tables/` and `ioh/` are). Best effort: a file that cannot be
/// removed stays (it is never read). Returns how many were removed.
pub fn remove_stale_temporaries(dir: &Path) -> usize {
    remove_temporaries_below(dir, 3)
}

fn remove_temporaries_below(dir: &Path, depth: usize) -> usize {
    let Ok(entries) = fs::read_dir(dir) else {
        return 0;
    };
    let mut removed = 0;
    for entry in entries.flatten() {
        let Ok(kind) = entry.file_type() else {
            continue;
        };
        let name = entry.file_name();
        if kind.is_dir() && depth > 0 {
            removed += remove_temporaries_below(&entry.path(), depth - 1);
        } else if kind.is_file()
            && is_temporary(&name.to_string_lossy())
            && fs::remove_file(entry.path()).is_ok()
        {
            removed += 1;
        }
    }
    removed
}

/// Whether `name` is of the form `.<name>.tmp-<digits>-<digits>` ([`write_atomic`]'s).
fn is_temporary(name: &str) -> bool {
    let Some(rest) = name.strip_prefix('.') else {
        return false;
    };
    let Some((_, tail)) = rest.rsplit_once(".tmp-") else {
        return false;
    };
    let digits = |s: &str| !s.is_empty() && s.bytes().all(|b| b.is_ascii_digit());
    tail.split_once('-')
        .is_some_and(|(pid, n)| digits(pid) && digits(n))
}

/// Checks that `out` can be an output directory: a non-empty path that is a directory
/// (or does not exist yet), and, unless `fresh`, either empty or one optbench wrote
/// (holding its `experiment.toml` or `results.jsonl`), so a run never writes its report
/// over somebody else's files.
///
/// # Errors
/// [`Error::Invalid`] naming `out` and what is allowed.
pub fn check_out_dir(out: &Path, fresh: bool) -> Result<()> {
    let fail = |message: String| Error::Invalid {
        path: out.to_path_buf(),
        message,
    };
    if out.as_os_str().is_empty() {
        return Err(Error::Invalid {
            path: "out".into(),
            message: "the output directory is empty (\"\"); name a directory, or leave \
                      `out` out for reports/<name>"
                .into(),
        });
    }
    let meta = match fs::metadata(out) {
        Ok(m) => m,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
        Err(e) => return Err(Error::io(out, e)),
    };
    if !meta.is_dir() {
        return Err(fail(
            "exists and is not a directory; `out` (or --out) must name a directory".into(),
        ));
    }
    let entries = fs::read_dir(out).map_err(|e| Error::io(out, e))?;
    let mut foreign = None;
    for entry in entries {
        let name = entry.map_err(|e| Error::io(out, e))?.file_name();
        if name == "experiment.toml" || name == "results.jsonl" {
            return Ok(());
        }
        foreign.get_or_insert(name);
    }
    match foreign {
        Some(name) if !fresh => Err(fail(format!(
            "holds files optbench did not write (e.g. `{}`) and no experiment.toml; \
             choose an empty or new directory for `out` (or --out), or pass --fresh to \
             write there anyway",
            name.to_string_lossy()
        ))),
        _ => Ok(()),
    }
}

/// Appends records to `results.jsonl` (or items to another JSON-lines file such as
/// `validation.jsonl`), one complete line each, flushed per line.
#[derive(Debug)]
pub struct ResultsWriter {
    file: File,
    path: std::path::PathBuf,
}

impl ResultsWriter {
    /// Opens `path` for appending (creating it).
    pub fn append(path: &Path) -> Result<Self> {
        let file = OpenOptions::new()
            .create(true)
            .append(true)
            .open(path)
            .map_err(|e| Error::io(path, e))?;
        Ok(ResultsWriter {
            file,
            path: path.to_path_buf(),
        })
    }

    /// Writes one record as one line, in a single `write` call, then flushes it to disk.
    pub fn write<T: serde::Serialize>(&mut self, record: &T) -> Result<()> {
        let mut line = serde_json::to_vec(record)
            .map_err(|e| Error::io(&self.path, std::io::Error::other(e)))?;
        line.push(b'\n');
        self.file
            .write_all(&line)
            .and_then(|()| self.file.sync_data())
            .map_err(|e| Error::io(&self.path, e))
    }
}

/// Serialises records to JSON lines (for rewriting a results file after a resume, or the
/// validation file in its canonical order).
pub fn to_jsonl<T: serde::Serialize>(records: &[T]) -> Result<Vec<u8>> {
    let mut out = Vec::new();
    for r in records {
        serde_json::to_writer(&mut out, r)
            .map_err(|e| Error::io("results.jsonl", std::io::Error::other(e)))?;
        out.push(b'\n');
    }
    Ok(out)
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
