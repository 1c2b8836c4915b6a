//! `validation.jsonl`: reading it leniently (a bad line is a note, never an abort).

use super::stored::{Entry, ValidationSet};
use crate::error::Result;
use crate::layout::VALIDATION_FILE as FILE;
use std::collections::HashMap;
use std::path::Path;

/// The largest validation file read (1 GiB: a suite's sweeps and series, with room).
pub const MAX_VALIDATION_FILE: u64 = 1 << 30;

/// Reads a validation file; later lines replace earlier ones with the same key.
///
/// A missing file gives an empty set with a note; a line that does not parse (a torn
/// last line of an interrupted write, a file of another version) is left out with a note
/// naming the file and line. Only a file that exists but cannot be read is an error.
///
/// # Errors
/// An I/O error other than "not found", naming the file.
pub fn read(path: &Path) -> Result<ValidationSet> {
    let mut set = ValidationSet::default();
    let Some(text) = crate::io::read_text(path, MAX_VALIDATION_FILE)? else {
        set.notes.push(format!(
            "`{FILE}` not found: nothing was validated (`optbench validate DIR` computes it)"
        ));
        return Ok(set);
    };
    let mut entries = Vec::new();
    for (i, line) in text.split_inclusive('\n').enumerate() {
        if line.trim().is_empty() {
            continue;
        }
        if !line.ends_with('\n') {
            set.notes.push(format!(
                "`{FILE}` line {}: incomplete (an interrupted write), ignored",
                i + 1
            ));
            continue;
        }
        match serde_json::from_str::<Entry>(line) {
            Ok(entry) => entries.push(entry),
            Err(e) => set.notes.push(format!(
                "`{FILE}` line {}: unreadable ({e}), ignored",
                i + 1
            )),
        }
    }
    set.extend(entries);
    Ok(set)
}

/// The line (1-based) of each sweep in a validation file, by (view, problem, optimiser):
/// the last line of each, the one [`read`] keeps. Lines that do not parse are skipped; a
/// missing file has none.
///
/// # Errors
/// As [`read`].
pub fn sweep_lines(path: &Path) -> Result<HashMap<(String, String, String), usize>> {
    let mut at = HashMap::new();
    let Some(text) = crate::io::read_text(path, MAX_VALIDATION_FILE)? else {
        return Ok(at);
    };
    for (i, line) in text.lines().enumerate() {
        if let Ok(Entry::Sweep(c)) = serde_json::from_str::<Entry>(line) {
            at.insert((c.source.view, c.problem, c.source.optimizer), i + 1);
        }
    }
    Ok(at)
}
