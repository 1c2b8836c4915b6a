//! File output: atomic writes and the append-only results file.

use crate::error::{Error, Result};
use crate::file::irregular;
pub use crate::file::{MAX_METADATA_FILE, MAX_RESULTS_LINE, read_text, refuse_irregular};
use crate::record::RunRecord;
use std::fs::{self, File, OpenOptions};
use std::io::{BufRead, BufReader, Read, Write};
use std::path::Path;

/// Writes `bytes` to `path` atomically: to a temporary file in the same directory, synced,
/// then renamed over `path`. A reader sees the old file or the new one, never a part.
/// Under a directory a command holds, only a new path or a file optbench wrote is
/// written, and never through a link (see [`crate::manifest`]).
///
/// # Errors
/// The path is not optbench's to write, or the file cannot be written (naming it).
pub fn write_atomic(path: &Path, bytes: &[u8]) -> Result<()> {
    crate::manifest::before_write(path)?;
    crate::file::replace(path, bytes)
}

/// Writes a derived output (a report file, an export) at `path`: to a temporary file,
/// then renamed over `path`, so a reader sees the old file or the new one, never a part;
/// unlike [`write_atomic`] not synced to disk, since `optbench report DIR` writes it
/// again from the records (syncing each of a suite's thousands of export files is most
/// of a report's time). `fill` writes the bytes. Follows the manifest as [`write_atomic`].
///
/// # Errors
/// The path is not optbench's to write, or the file cannot be written (naming it).
pub fn write_derived(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<()> {
    crate::manifest::before_write(path)?;
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d,
        _ => Path::new("."),
    };
    fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let tmp = crate::file::temporary(dir, path);
    let write = || -> std::io::Result<()> {
        let mut f = std::io::BufWriter::new(File::create(&tmp)?);
        fill(&mut f)?;
        f.flush()?;
        drop(f);
        fs::rename(&tmp, path)
    };
    write().map_err(|e| {
        let _ = fs::remove_file(&tmp);
        Error::io(path, e)
    })
}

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
    // Before opening: opening a FIFO for reading blocks until a writer comes.
    match fs::metadata(path) {
        Ok(m) if !m.is_file() => return Err(irregular(path)),
        Ok(_) => {}
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok((Vec::new(), false)),
        Err(e) => return Err(Error::io(path, e)),
    }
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
                     run, or start over with --fresh (which removes it)"
                ),
            )
        })?;
        records.push((number, record));
    }
}

/// Opens `path` for appending (creating it and its folders), following the manifest as
/// [`write_atomic`] does: the logs of plugins, the records.
///
/// # Errors
/// The path is not optbench's to write, or it cannot be opened (naming it).
pub fn append_file(path: &Path) -> Result<File> {
    crate::manifest::before_write(path)?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    }
    OpenOptions::new()
        .create(true)
        .append(true)
        .open(path)
        .map_err(|e| Error::io(path, e))
}

/// Appends records to `results.jsonl` (or items to another JSON-lines file such as
/// `validation.jsonl`), one complete line each, flushed per line.
#[derive(Debug)]
pub struct ResultsWriter {
    file: File,
    path: std::path::PathBuf,
}

impl ResultsWriter {
    /// Opens `path` for appending (creating it; see [`append_file`]).
    ///
    /// # Errors
    /// As [`append_file`].
    pub fn append(path: &Path) -> Result<Self> {
        let file = append_file(path)?;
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
            .map_err(|e| Error::io(crate::layout::RESULTS_FILE, std::io::Error::other(e)))?;
        out.push(b'\n');
    }
    Ok(out)
}
