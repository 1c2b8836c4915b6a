//! What a command may write to: one rule for `run`, `--fresh`, `merge`, `validate`,
//! `report` and `compare --out`.
//!
//! A command writes only into a directory that is new, empty, or optbench's: one that
//! holds its manifest ([`MANIFEST_FILE`], see [`crate::manifest`]: every file and folder
//! optbench created there). Only what the manifest lists is ever overwritten or removed;
//! a file it does not list is a user's (or a plugin's), whatever its name, and stays; a
//! symbolic link is never followed. A directory without a manifest is refused when it
//! holds anything optbench did not write, naming one such file (`/`, `/etc`, a user's
//! notes); one written by an older optbench (its marker, or only the names optbench writes
//! ([`WRITTEN`]) with `experiment.toml`, `results.jsonl` or `grid.json`) is adopted, its
//! manifest built from those names, only when its records check against its own
//! `grid.json`. `--fresh` removes what the manifest lists (records, validation, report,
//! exports, plugin logs) but the inputs the new run reads, and nothing else. The
//! directory is then marked, as [`Marker::Writing`] until the command finishes.

use crate::error::{Error, Result};
use crate::layout::{
    EXPERIMENT_FILE, GRID_FILE, LOCK_FILE, MANIFEST_FILE, MARKER_FILE, Marker, RESULTS_FILE,
    WRITTEN,
};
use crate::manifest::{Entries, Listed, Owned};
use std::ffi::OsString;
use std::fs;
use std::path::Path;

/// What a directory holds, as the rule sees it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Holds {
    /// Nothing (or it does not exist).
    Nothing,
    /// A manifest: optbench's, the manifest says what of it.
    Optbench,
    /// No manifest, but what an older optbench wrote (adopted if its records check).
    Older,
    /// A name optbench does not write, and no manifest (the first one found).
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
    names.sort();
    if names.is_empty() {
        return Ok(Holds::Nothing);
    }
    if names.iter().any(|n| n == MANIFEST_FILE) {
        return Ok(Holds::Optbench);
    }
    // Marked by an older optbench: its names are adopted, a user's files beside stay.
    if names.iter().any(|n| n == MARKER_FILE) {
        return Ok(Holds::Older);
    }
    let ours = |n: &OsString| {
        WRITTEN.iter().any(|w| n == w) || crate::file::is_temporary(&n.to_string_lossy())
    };
    if let Some(foreign) = names.iter().find(|n| !ours(n)) {
        return Ok(Holds::Foreign(foreign.clone()));
    }
    // Unmarked, it is an older optbench's only if it holds what a run wrote; a lone
    // `report.md` may be a user's notes.
    let legacy = names
        .iter()
        .any(|n| n == EXPERIMENT_FILE || n == RESULTS_FILE || n == GRID_FILE);
    if legacy {
        Ok(Holds::Older)
    } else {
        Ok(Holds::Foreign(names.swap_remove(0)))
    }
}

/// Claims `out` for `command` (`"run"`, `"merge"`, ...) as [`open`] does; with `fresh`,
/// removes everything the manifest lists but `keep` (the input copies the new run
/// reads); then marks it [`Marker::Writing`]. Call it holding the directory's lock; hold
/// what it returns until the command ends ([`finish`]).
///
/// # Errors
/// [`Error::Invalid`] naming `out` and what is allowed, or an I/O error.
pub fn claim(out: &Path, command: &str, fresh: bool, keep: &[&Path]) -> Result<Owned> {
    if out.as_os_str().is_empty() {
        return Err(Error::invalid(
            "out",
            "the output directory is empty (\"\"); name a directory, or leave `out` out for \
             reports/<name>",
        ));
    }
    // The marker must be writable before anything is removed.
    let marker = out.join(MARKER_FILE);
    if fs::symlink_metadata(&marker).is_ok_and(|m| !m.is_file()) {
        return Err(Error::invalid(
            &marker,
            "is not a regular file (a folder or a link): optbench marks its directories with \
             this file; move it away or choose another `out`",
        ));
    }
    let owned = open(out)?;
    if fresh {
        owned.clear(keep)?;
    }
    Marker::Writing(command.to_owned()).write(out)?;
    Ok(owned)
}

/// Holds `dir` for writing without marking it (`report`, `compare --out`): refuses a
/// directory without a manifest that holds anything optbench did not write; adopts one
/// an older optbench wrote when its records check against its grid; creates the
/// manifest of a new or empty one. Call it holding the directory's lock.
///
/// # Errors
/// [`Error::Invalid`] naming `dir` and one file optbench did not write, or an I/O error.
pub fn open(dir: &Path) -> Result<Owned> {
    let owned = match holds(dir)? {
        Holds::Foreign(name) => return Err(foreign(dir, &name.to_string_lossy(), "")),
        Holds::Nothing => {
            fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
            crate::manifest::hold(dir, Entries::new())
        }
        Holds::Optbench => {
            let entries = crate::manifest::read(dir)?.unwrap_or_default();
            crate::manifest::hold(dir, entries)
        }
        Holds::Older => {
            adoptable(dir)?;
            crate::manifest::hold(dir, older(dir))
        }
    }?;
    Ok(owned)
}

/// The refusal of `dir`, naming `name`.
fn foreign(dir: &Path, name: &str, why: &str) -> Error {
    Error::invalid(
        dir,
        format!(
            "holds `{name}`, which optbench did not write{why}: optbench writes only into a new \
             or empty directory or one it wrote (listed in its manifest `{MANIFEST_FILE}`); \
             choose another `out` (--out)"
        ),
    )
}

/// An older optbench's directory is adopted only when its records check against its
/// own grid; otherwise it is refused, naming the file that does not check.
fn adoptable(dir: &Path) -> Result<()> {
    let not = |name: &str, why: String| foreign(dir, name, &why);
    let grid = match crate::grid::Grid::read(dir) {
        Ok(g) => g,
        Err(e) => {
            let name = if dir.join(RESULTS_FILE).exists() {
                RESULTS_FILE
            } else {
                GRID_FILE
            };
            return Err(not(
                name,
                format!(
                    " (no manifest, and no readable grid to check it: {})",
                    brief(&e)
                ),
            ));
        }
    };
    match crate::grid::read_checked(&dir.join(RESULTS_FILE), &grid) {
        Ok(_) => Ok(()),
        Err(e) => Err(not(
            RESULTS_FILE,
            format!(
                " (no manifest, and it does not check against its grid: {})",
                brief(&e)
            ),
        )),
    }
}

/// Where an error is, without its advice (which may name `--fresh`).
fn brief(e: &Error) -> String {
    match e {
        Error::Results { path, line, .. } => format!("{}:{line}", path.display()),
        Error::Invalid { path, message } => format!(
            "{} {}",
            path.display(),
            message.split([':', ';']).next().unwrap_or_default()
        ),
        Error::Io { path, source } => format!("{}: {source}", path.display()),
        other => other.to_string(),
    }
}

/// The manifest of an older optbench's directory: what is under the names optbench
/// writes, folders and regular files (a link is not followed, so not listed).
fn older(dir: &Path) -> Entries {
    let mut entries = Entries::new();
    for name in WRITTEN {
        if [MARKER_FILE, MANIFEST_FILE, LOCK_FILE].contains(name) {
            continue;
        }
        walk(dir, name, &mut entries);
    }
    for entry in fs::read_dir(dir).into_iter().flatten().flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if crate::file::is_temporary(&name) && entry.file_type().is_ok_and(|t| t.is_file()) {
            entries.insert(name, Listed::Pending);
        }
    }
    entries
}

fn walk(dir: &Path, rel: &str, entries: &mut Entries) {
    let path = dir.join(rel);
    let Ok(meta) = fs::symlink_metadata(&path) else {
        return;
    };
    if meta.is_file() {
        entries.insert(rel.to_owned(), Listed::Pending);
    } else if meta.is_dir() {
        entries.insert(rel.to_owned(), Listed::Dir);
        for e in fs::read_dir(&path).into_iter().flatten().flatten() {
            if let Some(name) = e.file_name().to_str() {
                walk(dir, &format!("{rel}/{name}"), entries);
            }
        }
    }
}

/// Marks `owned`'s directory complete and closes its manifest: the command that claimed
/// it finished.
///
/// # Errors
/// The marker or the manifest cannot be written.
pub fn finish(owned: &Owned) -> Result<()> {
    owned.close()?;
    Marker::Complete.write(owned.root())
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
            let e = claim(d.path(), "run", fresh, &[]).unwrap_err().to_string();
            assert!(e.contains("report.md") && !e.contains("--fresh"), "{e}");
        }
        fs::write(d.path().join("notes.txt"), "mine").unwrap();
        fs::write(d.path().join("results.jsonl"), "").unwrap();
        for fresh in [false, true] {
            let e = claim(d.path(), "run", fresh, &[]).unwrap_err().to_string();
            assert!(e.contains("notes.txt") && !e.contains("--fresh"), "{e}");
        }
        assert_eq!(
            fs::read_to_string(d.path().join("report.md")).unwrap(),
            "my notes"
        );
        assert!(!d.path().join(MARKER_FILE).exists());
    }

    #[test]
    fn fresh_removes_what_the_manifest_lists_and_nothing_else() {
        let d = tempfile::tempdir().unwrap();
        let owned = claim(d.path(), "run", false, &[]).unwrap();
        assert_eq!(Marker::read(d.path()), Some(Marker::Writing("run".into())));
        crate::io::write_atomic(&d.path().join("charts/old.svg"), b"<svg/>").unwrap();
        crate::io::write_atomic(&d.path().join("ioh/x/a.dat"), b"1").unwrap();
        crate::io::write_atomic(&d.path().join("results.jsonl"), b"{}\n").unwrap();
        // A user's files, in optbench's folders and of optbench's names.
        fs::write(d.path().join("charts/mine.svg"), "mine").unwrap();
        fs::create_dir(d.path().join("logs")).unwrap();
        fs::write(d.path().join("logs/a.log"), "mine").unwrap();
        finish(&owned).unwrap();
        drop(owned);
        assert_eq!(Marker::read(d.path()), Some(Marker::Complete));
        let owned = claim(d.path(), "run", true, &[]).unwrap();
        let mut left: Vec<_> = fs::read_dir(d.path())
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        left.sort();
        assert_eq!(left, [MARKER_FILE, MANIFEST_FILE, "charts", "logs"]);
        assert_eq!(
            fs::read_to_string(d.path().join("charts/mine.svg")).unwrap(),
            "mine"
        );
        assert_eq!(
            fs::read_to_string(d.path().join("logs/a.log")).unwrap(),
            "mine"
        );
        // And a user's file is never written over, nor through a link.
        let e = crate::io::write_atomic(&d.path().join("charts/mine.svg"), b"x").unwrap_err();
        assert!(e.to_string().contains("did not write"), "{e}");
        drop(owned);
    }

    /// A kill between a temporary's creation and its rename leaves the temporary and a
    /// pending entry in the manifest's log, and no file: the next command removes the
    /// temporary (the file it was for was optbench's to write), and keeps a user's file
    /// of a temporary's form.
    #[test]
    fn the_temporary_of_a_killed_first_write_is_removed() {
        let d = tempfile::tempdir().unwrap();
        fs::write(
            d.path().join(MANIFEST_FILE),
            "optbench manifest 1\n+ \"grid.json\"\n",
        )
        .unwrap();
        fs::write(d.path().join(".grid.json.tmp-7-3"), "{").unwrap();
        fs::write(d.path().join(".notes.txt.tmp-7-4"), "mine").unwrap();
        let owned = open(d.path()).unwrap();
        assert!(!d.path().join(".grid.json.tmp-7-3").exists());
        assert!(d.path().join(".notes.txt.tmp-7-4").exists());
        drop(owned);
    }

    #[test]
    fn an_older_directory_is_adopted_only_when_its_records_check() {
        let d = tempfile::tempdir().unwrap();
        fs::write(d.path().join("experiment.toml"), "").unwrap();
        fs::write(d.path().join(".optbench.lock"), "").unwrap();
        assert_eq!(holds(d.path()).unwrap(), Holds::Older);
        let e = claim(d.path(), "report", false, &[])
            .unwrap_err()
            .to_string();
        assert!(e.contains("grid"), "{e}");
        assert!(!d.path().join(MARKER_FILE).exists());
        assert!(!d.path().join(MANIFEST_FILE).exists());
    }
}
