//! What a command may write to: one rule for `run`, `--fresh`, `merge`, `validate` and
//! `report`.
//!
//! A command writes only into a directory that is new, empty, or optbench's: one that
//! holds the marker ([`MARKER_FILE`]) or, written before the marker existed, nothing but
//! the names optbench writes ([`WRITTEN`]) with its `experiment.toml`, `results.jsonl` or
//! `grid.json`. An unmarked directory that holds anything else (a user's notes, `/`,
//! `/etc`) is never written to, `--fresh` or not. `--fresh` removes what optbench wrote
//! there, all of it (records, validation, the report's charts and tables, the exports)
//! and nothing else (a plugin output's files and a user's stay). The directory is then marked, as [`Marker::Writing`] until the command finishes.

use crate::error::{Error, Result};
use crate::layout::{MARKER_FILE, Marker, WRITTEN};
use std::ffi::OsString;
use std::fs;
use std::path::Path;

/// What a directory holds, as the rule sees it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Holds {
    /// Nothing (or it does not exist).
    Nothing,
    /// Only what optbench writes (marked, or written before the marker).
    Optbench,
    /// A name optbench does not write (the first one found).
    Foreign(OsString),
}

/// What `dir` holds (temporaries of an interrupted write count as optbench's).
///
/// # Errors
/// `dir` exists and is not a directory, or cannot be listed.
pub fn holds(dir: &Path) -> Result<Holds> {
    let entries = match fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Holds::Nothing),
        Err(_) if dir.exists() && !dir.is_dir() => {
            return Err(Error::invalid(
                dir,
                "exists and is not a directory; `out` must name a directory",
            ));
        }
        Err(e) => return Err(Error::io(dir, e)),
    };
    let mut names: Vec<OsString> = Vec::new();
    for entry in entries {
        names.push(entry.map_err(|e| Error::io(dir, e))?.file_name());
    }
    if names.is_empty() {
        return Ok(Holds::Nothing);
    }
    // Marked: optbench's, whatever else a plugin's output or its user put beside (what
    // `--fresh` removes is only optbench's own names).
    if names.iter().any(|n| n == MARKER_FILE) {
        return Ok(Holds::Optbench);
    }
    let ours = |n: &OsString| {
        WRITTEN.iter().any(|w| n == w) || crate::io::is_temporary(&n.to_string_lossy())
    };
    if let Some(foreign) = names.iter().find(|n| !ours(n)) {
        return Ok(Holds::Foreign(foreign.clone()));
    }
    // Unmarked, it is optbench's only if it holds what a run wrote before the marker
    // existed; a lone `report.md` may be a user's notes.
    let legacy = names
        .iter()
        .any(|n| n == "experiment.toml" || n == "results.jsonl" || n == "grid.json");
    if legacy {
        Ok(Holds::Optbench)
    } else {
        Ok(Holds::Foreign(names.swap_remove(0)))
    }
}

/// Claims `out` for `command` (`"run"`, `"merge"`, ...): refuses a directory that holds
/// anything optbench did not write; with `fresh`, removes everything optbench wrote
/// there; then marks it [`Marker::Writing`]. Call it holding the directory's lock.
///
/// # Errors
/// [`Error::Invalid`] naming `out` and what is allowed, or an I/O error.
pub fn claim(out: &Path, command: &str, fresh: bool) -> Result<()> {
    if out.as_os_str().is_empty() {
        return Err(Error::invalid(
            "out",
            "the output directory is empty (\"\"); name a directory, or leave `out` out for \
             reports/<name>",
        ));
    }
    match holds(out)? {
        Holds::Foreign(name) => {
            return Err(Error::invalid(
                out,
                format!(
                    "holds `{}`, which optbench did not write: optbench writes only into a new \
                     or empty directory or one it wrote (marked by `{MARKER_FILE}`); choose \
                     another `out` (--out)",
                    name.to_string_lossy()
                ),
            ));
        }
        Holds::Optbench if fresh => clear(out)?,
        Holds::Optbench | Holds::Nothing => {}
    }
    fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    Marker::Writing(command.to_owned()).write(out)
}

/// Marks `out` complete: the command that claimed it finished.
///
/// # Errors
/// The marker cannot be written.
pub fn finish(out: &Path) -> Result<()> {
    Marker::Complete.write(out)
}

/// Removes every name optbench writes from `dir` (links themselves, never their targets).
fn clear(dir: &Path) -> Result<()> {
    for name in WRITTEN.iter().filter(|n| **n != MARKER_FILE) {
        let path = dir.join(name);
        let Ok(meta) = fs::symlink_metadata(&path) else {
            continue;
        };
        let removed = if meta.is_dir() {
            fs::remove_dir_all(&path)
        } else {
            fs::remove_file(&path)
        };
        removed.map_err(|e| Error::io(&path, e))?;
    }
    crate::io::remove_stale_temporaries(dir);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn foreign_files_are_never_written_over_fresh_or_not() {
        let d = tempfile::tempdir().unwrap();
        fs::write(d.path().join("report.md"), "my notes").unwrap();
        // A lone file of one of optbench's names, unmarked, is the user's.
        for fresh in [false, true] {
            let e = claim(d.path(), "run", fresh).unwrap_err().to_string();
            assert!(e.contains("report.md") && !e.contains("--fresh"), "{e}");
        }
        fs::write(d.path().join("notes.txt"), "mine").unwrap();
        fs::write(d.path().join("results.jsonl"), "").unwrap();
        for fresh in [false, true] {
            let e = claim(d.path(), "run", fresh).unwrap_err().to_string();
            assert!(e.contains("notes.txt") && !e.contains("--fresh"), "{e}");
        }
        assert_eq!(
            fs::read_to_string(d.path().join("report.md")).unwrap(),
            "my notes"
        );
        assert!(!d.path().join(MARKER_FILE).exists());
    }

    #[test]
    fn fresh_removes_all_optbench_wrote_and_marks_the_directory() {
        let d = tempfile::tempdir().unwrap();
        claim(d.path(), "run", false).unwrap();
        assert_eq!(Marker::read(d.path()), Some(Marker::Writing("run".into())));
        fs::create_dir_all(d.path().join("charts")).unwrap();
        fs::write(d.path().join("charts/old.svg"), "<svg/>").unwrap();
        fs::create_dir_all(d.path().join("ioh/x")).unwrap();
        fs::write(d.path().join("results.jsonl"), "{}\n").unwrap();
        finish(d.path()).unwrap();
        assert_eq!(Marker::read(d.path()), Some(Marker::Complete));
        claim(d.path(), "run", true).unwrap();
        let left: Vec<_> = fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(left, [MARKER_FILE]);
    }

    #[test]
    fn a_directory_written_before_the_marker_is_optbench_s() {
        let d = tempfile::tempdir().unwrap();
        fs::write(d.path().join("experiment.toml"), "").unwrap();
        fs::write(d.path().join(".optbench.lock"), "").unwrap();
        assert_eq!(holds(d.path()).unwrap(), Holds::Optbench);
        claim(d.path(), "report", false).unwrap();
        assert!(d.path().join(MARKER_FILE).is_file());
    }
}
