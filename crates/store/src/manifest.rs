//! The manifest of a results directory: every file and folder optbench created there,
//! and the only ones it ever overwrites or removes.
//!
//! `OUT/.optbench-manifest` ([`MANIFEST_FILE`], beside the marker) is a log of lines:
//! ```text
//! optbench manifest 1
//! d "charts"                                   a folder optbench created
//! f <size> <SHA-256 hex> "report.md"           a file optbench wrote, as last hashed
//! + "charts/cd.svg"                            intent: optbench is about to write it
//! - "charts/old.svg"                           optbench removed it
//! ```
//! (paths relative to `OUT`, `/`-separated, as JSON strings). While a command holds the
//! directory ([`Owned`], from [`crate::claim`]), every write of the store's writers
//! ([`crate::io::write_atomic`], [`crate::io::write_derived`], [`crate::io::append_file`])
//! under it first appends its intent (`+`, or `d` for each folder it will create) and
//! only then creates the file; [`remove`] removes only a listed file and appends `-`. A
//! write is refused when its path holds a file the manifest does not list (a user's,
//! whatever its name) or when a folder on its way is a symbolic link (never followed: it
//! could lead out of the directory). When the command ends ([`Owned::close`]) and when
//! the next one opens the directory, the log is reconciled and rewritten compactly
//! (atomically): an intent whose file exists becomes `f` with the file's size and hash,
//! one whose file does not exist is dropped, as is an entry whose path no longer holds
//! what it listed (a file turned into a link or a folder is not optbench's); an entry
//! behind a folder since replaced by a link is kept as it is (never reached through the
//! link; found again when the folder is back).
//!
//! Crash safety follows from the order: the intent is in the log (one `write` with
//! `O_APPEND`, which a `kill -9` does not tear) before the file exists, so a file optbench
//! created is never unlisted, and an intent is only ever recorded for a path that holds
//! nothing or optbench's own file, so a user's file is never listed. A torn last line
//! (a full disk) is ignored: its file was never created, since the write stopped there.

use crate::error::{Error, Result};
use crate::layout::{MANIFEST_FILE, MARKER_FILE};
use sha2::{Digest, Sha256};
use std::collections::BTreeMap;
use std::fs::{self, File, OpenOptions};
use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};
use std::sync::{Arc, Mutex, MutexGuard};

/// The manifest's first line.
const HEADER: &str = "optbench manifest 1";

/// What the manifest lists at a path.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Listed {
    /// A folder optbench created.
    Dir,
    /// A file optbench wrote: its size and SHA-256 (hex) when last hashed.
    File {
        /// Size in bytes.
        size: u64,
        /// SHA-256, 64 hex digits.
        sha256: String,
    },
    /// A file optbench is writing (its intent), hashed when the manifest is next
    /// reconciled.
    Pending,
}

/// The entries of a manifest, by path relative to its directory (`/`-separated).
pub type Entries = BTreeMap<String, Listed>;

/// Reads `dir`'s manifest: `None` when there is none.
///
/// # Errors
/// It is not a regular file, too large, or a line (other than a torn last one) does not
/// parse (naming the file and line).
pub fn read(dir: &Path) -> Result<Option<Entries>> {
    let path = dir.join(MANIFEST_FILE);
    let Some(text) = crate::file::read_text(&path, crate::file::MAX_METADATA_FILE)? else {
        return Ok(None);
    };
    let mut entries = Entries::new();
    let complete = text.rfind('\n').map_or("", |end| &text[..end]);
    for (i, line) in complete.lines().enumerate() {
        if i == 0 {
            if line != HEADER {
                return Err(damaged(&path, 1, "is not an optbench manifest"));
            }
            continue;
        }
        apply(&mut entries, line).ok_or_else(|| damaged(&path, i + 1, "does not parse"))?;
    }
    if complete.is_empty() && !text.is_empty() && !HEADER.starts_with(text.as_str()) {
        return Err(damaged(&path, 1, "is not an optbench manifest"));
    }
    Ok(Some(entries))
}

fn damaged(path: &Path, line: usize, what: &str) -> Error {
    Error::Results {
        path: path.to_path_buf(),
        line,
        message: format!(
            "{what}: the manifest lists what optbench wrote here and was edited or damaged; \
             move the directory's files you want to keep elsewhere"
        ),
    }
}

/// Applies one log line to `entries`; `None` if it does not parse.
fn apply(entries: &mut Entries, line: &str) -> Option<()> {
    let (tag, rest) = line.split_once(' ')?;
    match tag {
        "d" => {
            entries.insert(path_of(rest)?, Listed::Dir);
        }
        "+" => {
            entries.insert(path_of(rest)?, Listed::Pending);
        }
        "-" => {
            entries.remove(&path_of(rest)?);
        }
        "f" => {
            let (size, rest) = rest.split_once(' ')?;
            let (sha256, rest) = rest.split_once(' ')?;
            let ok = sha256.len() == 64 && sha256.bytes().all(|b| b.is_ascii_hexdigit());
            ok.then_some(())?;
            let entry = Listed::File {
                size: size.parse().ok()?,
                sha256: sha256.to_owned(),
            };
            entries.insert(path_of(rest)?, entry);
        }
        _ => return None,
    }
    Some(())
}

/// A relative path of plain names, from its JSON string.
fn path_of(text: &str) -> Option<String> {
    let rel: String = serde_json::from_str(text).ok()?;
    let plain = !rel.is_empty()
        && Path::new(&rel)
            .components()
            .all(|c| matches!(c, Component::Normal(_)));
    plain.then_some(rel)
}

/// One log line.
fn line(tag: &str, rel: &str) -> String {
    format!("{tag} {}\n", serde_json::Value::from(rel))
}

/// The compact text of `entries`.
fn text(entries: &Entries) -> String {
    let mut s = format!("{HEADER}\n");
    for (rel, e) in entries {
        match e {
            Listed::Dir => s.push_str(&line("d", rel)),
            Listed::Pending => s.push_str(&line("+", rel)),
            Listed::File { size, sha256 } => s.push_str(&line(&format!("f {size} {sha256}"), rel)),
        }
    }
    s
}

/// SHA-256 of the file at `path`, hex.
fn sha256_file(path: &Path) -> std::io::Result<String> {
    let mut file = File::open(path)?;
    let mut h = Sha256::new();
    let mut buf = vec![0u8; 1 << 16];
    loop {
        let n = file.read(&mut buf)?;
        if n == 0 {
            break;
        }
        h.update(&buf[..n]);
    }
    Ok(h.finalize()
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect::<String>())
}

/// Whether a folder between `root` and `root/rel` is a symbolic link or not a folder.
fn through_link(root: &Path, rel: &str) -> bool {
    let mut at = root.to_path_buf();
    let parts: Vec<&str> = rel.split('/').collect();
    for part in &parts[..parts.len().saturating_sub(1)] {
        at.push(part);
        match fs::symlink_metadata(&at) {
            Ok(m) if m.is_dir() => {}
            Ok(_) => return true,
            Err(_) => return false,
        }
    }
    false
}

/// Brings `entries` in line with what `root` holds (see the module docs).
fn reconcile(root: &Path, entries: &mut Entries) {
    let old = std::mem::take(entries);
    for (rel, e) in old {
        if through_link(root, &rel) {
            // Out of sight (a folder on its way replaced by a link): kept as listed, never
            // reached through the link, and found again when the folder is back.
            entries.insert(rel, e);
            continue;
        }
        let path = root.join(&rel);
        let Ok(meta) = fs::symlink_metadata(&path) else {
            continue;
        };
        let now = match e {
            Listed::Dir | Listed::Pending if meta.is_dir() => Listed::Dir,
            Listed::File { size, sha256 } if meta.is_file() && meta.len() == size => {
                Listed::File { size, sha256 }
            }
            Listed::File { .. } | Listed::Pending if meta.is_file() => {
                let Ok(sha256) = sha256_file(&path) else {
                    continue;
                };
                Listed::File {
                    size: meta.len(),
                    sha256,
                }
            }
            _ => continue,
        };
        entries.insert(rel, now);
    }
}

/// An open manifest: what it lists and its log, appended to.
#[derive(Debug)]
struct State {
    entries: Entries,
    log: File,
}

/// A directory whose manifest this process holds open.
#[derive(Debug)]
struct Open {
    /// The directory, absolute.
    root: PathBuf,
    state: Mutex<State>,
}

impl Open {
    fn state(&self) -> MutexGuard<'_, State> {
        self.state.lock().unwrap_or_else(|e| e.into_inner())
    }
}

/// The directories held open by this process (each also locked by it, so by no other).
static OPEN: Mutex<Vec<Arc<Open>>> = Mutex::new(Vec::new());

fn registry() -> MutexGuard<'static, Vec<Arc<Open>>> {
    OPEN.lock().unwrap_or_else(|e| e.into_inner())
}

/// A results directory held by this command: while it lives, the store's writers under
/// it follow the manifest (see the module docs). Dropping it without [`Owned::close`]
/// (an error) leaves the log as it is; the next command reconciles it.
#[derive(Debug)]
pub struct Owned {
    open: Arc<Open>,
}

impl Drop for Owned {
    fn drop(&mut self) {
        registry().retain(|o| !Arc::ptr_eq(o, &self.open));
    }
}

/// Writes `entries` compactly into `dir`'s manifest (atomically) and opens its log.
fn compact(dir: &Path, entries: &Entries) -> Result<File> {
    let path = dir.join(MANIFEST_FILE);
    crate::file::replace(&path, text(entries).as_bytes())?;
    OpenOptions::new()
        .append(true)
        .open(&path)
        .map_err(|e| Error::io(&path, e))
}

/// Holds `dir` with `entries`: the temporaries an interrupted write left of the files
/// they list are removed, then they are reconciled and the manifest rewritten.
pub(crate) fn hold(dir: &Path, entries: Entries) -> Result<Owned> {
    let root = std::path::absolute(dir).map_err(|e| Error::io(dir, e))?;
    let path = dir.join(MANIFEST_FILE);
    let log = match OpenOptions::new().append(true).create(true).open(&path) {
        Ok(f) => f,
        Err(e) => return Err(Error::io(&path, e)),
    };
    let open = Arc::new(Open {
        root,
        state: Mutex::new(State { entries, log }),
    });
    registry().push(open.clone());
    let owned = Owned { open };
    // Before the reconcile, which drops a pending file that is not there yet (a kill
    // between a temporary's creation and its rename leaves only the temporary).
    remove_stale_temporaries(dir);
    owned.close()?;
    Ok(owned)
}

impl Owned {
    /// The directory held.
    pub fn root(&self) -> &Path {
        &self.open.root
    }

    /// What the manifest lists now.
    pub fn entries(&self) -> Entries {
        self.open.state().entries.clone()
    }

    /// Reconciles the manifest (hashing what this command wrote) and rewrites it
    /// compactly: the end of a command.
    ///
    /// # Errors
    /// The manifest cannot be written.
    pub fn close(&self) -> Result<()> {
        let mut st = self.open.state();
        reconcile(&self.open.root, &mut st.entries);
        st.log = compact(&self.open.root, &st.entries)?;
        Ok(())
    }

    /// Removes every file the manifest lists but those in `keep`, then the folders it
    /// lists that this leaves empty (links are never followed; a user's file in a folder
    /// optbench created stays, and so does the folder).
    ///
    /// # Errors
    /// A listed file that cannot be removed, or the manifest cannot be written.
    pub fn clear(&self, keep: &[&Path]) -> Result<()> {
        let root = self.open.root.clone();
        let keep: Vec<PathBuf> = keep
            .iter()
            .filter_map(|p| std::path::absolute(p).ok())
            .collect();
        let mut st = self.open.state();
        let listed: Vec<(String, Listed)> = st
            .entries
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect();
        for (rel, _) in listed.iter().filter(|(_, e)| *e != Listed::Dir) {
            let path = root.join(rel);
            if keep.contains(&path) {
                continue;
            }
            if through_link(&root, rel) {
                continue;
            }
            if fs::symlink_metadata(&path).is_ok_and(|m| m.is_file()) {
                fs::remove_file(&path).map_err(|e| Error::io(&path, e))?;
            }
            st.entries.remove(rel);
        }
        let mut dirs: Vec<&String> = listed
            .iter()
            .filter(|(_, e)| *e == Listed::Dir)
            .map(|(rel, _)| rel)
            .collect();
        dirs.sort_by_key(|rel| std::cmp::Reverse(rel.len()));
        for rel in dirs {
            if !through_link(&root, rel) && fs::remove_dir(root.join(rel)).is_ok() {
                st.entries.remove(rel);
            }
        }
        reconcile(&root, &mut st.entries);
        st.log = compact(&root, &st.entries)?;
        Ok(())
    }
}

/// The directory held open that contains `path`, and `path` relative to it; `None`
/// when no held directory contains it (a library caller writing elsewhere).
fn find(path: &Path) -> Option<(Arc<Open>, String)> {
    let abs = std::path::absolute(path).ok()?;
    let reg = registry();
    let open = reg
        .iter()
        .filter(|o| abs.starts_with(&o.root))
        .max_by_key(|o| o.root.as_os_str().len())?
        .clone();
    drop(reg);
    let rel = abs.strip_prefix(&open.root).ok()?;
    let rel = rel
        .components()
        .map(|c| match c {
            Component::Normal(n) => n.to_str().map(str::to_owned),
            _ => None,
        })
        .collect::<Option<Vec<String>>>()
        .unwrap_or_default()
        .join("/");
    Some((open, rel))
}

/// The names at the top of a results directory that are optbench's own bookkeeping:
/// written by the store itself, never listed.
fn bookkeeping(rel: &str) -> bool {
    [MARKER_FILE, MANIFEST_FILE].contains(&rel)
}

/// Before writing `path`: under a held directory, refuses a path that holds what
/// optbench did not write or leads through a link, then records the intent (and that of
/// every folder it will create). Elsewhere, nothing.
///
/// # Errors
/// [`Error::Invalid`] naming the path and what to do; the log cannot be appended to.
pub(crate) fn before_write(path: &Path) -> Result<()> {
    let Some((open, rel)) = find(path) else {
        return Ok(());
    };
    if rel.is_empty() {
        return Err(Error::invalid(
            path,
            "is not a file inside the results directory (its path must be plain names below it)",
        ));
    }
    if bookkeeping(&rel) {
        return Ok(());
    }
    let mut st = open.state();
    let mut lines = String::new();
    let mut at = open.root.clone();
    let parts: Vec<&str> = rel.split('/').collect();
    let mut so_far = String::new();
    for part in &parts[..parts.len() - 1] {
        at.push(part);
        if !so_far.is_empty() {
            so_far.push('/');
        }
        so_far.push_str(part);
        match fs::symlink_metadata(&at) {
            Ok(m) if m.is_dir() => {}
            Ok(m) if m.file_type().is_symlink() => return Err(linked(&at)),
            Ok(_) => return Err(not_ours(&at, "is a file where optbench writes a folder")),
            Err(_) => {
                lines.push_str(&line("d", &so_far));
                st.entries.insert(so_far.clone(), Listed::Dir);
            }
        }
    }
    match fs::symlink_metadata(path) {
        Err(_) => {}
        Ok(m) if m.file_type().is_symlink() => return Err(linked(path)),
        Ok(m)
            if m.is_file()
                && matches!(
                    st.entries.get(&rel),
                    Some(Listed::File { .. } | Listed::Pending)
                ) => {}
        Ok(_) => return Err(not_ours(path, "was not written by optbench")),
    }
    lines.push_str(&line("+", &rel));
    st.entries.insert(rel, Listed::Pending);
    st.log
        .write_all(lines.as_bytes())
        .map_err(|e| Error::io(open.root.join(MANIFEST_FILE), e))
}

fn linked(path: &Path) -> Error {
    Error::invalid(
        path,
        "is a symbolic link: optbench never writes or removes through a link (it may lead out \
         of the results directory); replace it with a folder or choose another `out`",
    )
}

fn not_ours(path: &Path, what: &str) -> Error {
    Error::invalid(
        path,
        format!(
            "{what}: optbench never overwrites or removes a file it did not write (its \
             manifest, `{MANIFEST_FILE}`, lists those); move it away or choose another `out`"
        ),
    )
}

/// Removes `path` if it is a file optbench wrote (listed in the manifest of the held
/// directory that contains it, reached through no link); whether it did. Under no held
/// directory it removes nothing: only what a manifest lists is ever removed.
///
/// # Errors
/// A listed file that cannot be removed; the log cannot be appended to.
pub fn remove(path: &Path) -> Result<bool> {
    let Some((open, rel)) = find(path) else {
        return Ok(false);
    };
    let mut st = open.state();
    let listed = matches!(
        st.entries.get(&rel),
        Some(Listed::File { .. } | Listed::Pending)
    );
    let file = fs::symlink_metadata(path).is_ok_and(|m| m.is_file());
    if !listed || !file || through_link(&open.root, &rel) {
        return Ok(false);
    }
    fs::remove_file(path).map_err(|e| Error::io(path, e))?;
    st.entries.remove(&rel);
    st.log
        .write_all(line("-", &rel).as_bytes())
        .map_err(|e| Error::io(open.root.join(MANIFEST_FILE), e))?;
    Ok(true)
}

/// The files the manifest of the held directory containing `dir` lists directly in
/// `dir` (the report's earlier charts), as paths `dir.join(name)`; none under no held
/// directory.
pub fn listed_in(dir: &Path) -> Vec<PathBuf> {
    let Some((open, rel)) = find(dir) else {
        return Vec::new();
    };
    let st = open.state();
    // Spelled from `dir` as given (relative or not), as the caller's own paths are.
    st.entries
        .iter()
        .filter(|(k, e)| {
            **e != Listed::Dir && Path::new(k.as_str()).parent() == Some(Path::new(&rel))
        })
        .filter_map(|(k, _)| Some(dir.join(Path::new(k.as_str()).file_name()?)))
        .collect()
}

/// Whether `dir` is in (or is) a directory this process holds.
pub fn held(dir: &Path) -> bool {
    find(dir).is_some()
}

/// Whether the manifest of a held directory lists `path` (a file or folder), or it is
/// the directory's bookkeeping (the marker, the manifest).
pub(crate) fn is_listed(path: &Path) -> bool {
    find(path)
        .is_some_and(|(open, rel)| bookkeeping(&rel) || open.state().entries.contains_key(&rel))
}

/// Removes the temporary files an interrupted [`crate::io::write_atomic`] left behind (named
/// `.<name>.tmp-<pid>-<n>`) in `dir` and its subdirectories (three levels deep, as the
/// report's `charts/`, `tables/` and `ioh/` are), when `dir` is held and its manifest
/// lists the file the temporary was for (so a user's file of that form stays). Best
/// effort: a file that cannot be removed stays (it is never read). Returns how many were
/// removed.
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
            && crate::file::temporary_of(&name.to_string_lossy())
                .is_some_and(|target| is_listed(&dir.join(target)))
            && fs::remove_file(entry.path()).is_ok()
        {
            removed += 1;
        }
    }
    removed
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_log_reads_back_as_its_last_state_and_a_torn_line_is_ignored() {
        let d = tempfile::tempdir().unwrap();
        let h = "ab".repeat(32);
        let log = format!(
            "{HEADER}\nd \"charts\"\n+ \"charts/a.svg\"\nf 3 {h} \"report.md\"\n- \"charts/a.svg\"\n+ \"x\""
        );
        fs::write(d.path().join(MANIFEST_FILE), log).unwrap();
        let e = read(d.path()).unwrap().unwrap();
        let want: Entries = [
            ("charts".to_owned(), Listed::Dir),
            ("report.md".to_owned(), Listed::File { size: 3, sha256: h }),
        ]
        .into_iter()
        .collect();
        assert_eq!(e, want);
        fs::write(
            d.path().join(MANIFEST_FILE),
            format!("{HEADER}\n+ \"../x\"\n"),
        )
        .unwrap();
        let err = read(d.path()).unwrap_err().to_string();
        assert!(
            err.contains(":2:") && err.contains("does not parse"),
            "{err}"
        );
    }

    #[test]
    fn an_intent_becomes_the_file_s_size_and_hash() {
        let d = tempfile::tempdir().unwrap();
        let owned = hold(d.path(), Entries::new()).unwrap();
        crate::io::write_atomic(&d.path().join("sub/a.txt"), b"abc").unwrap();
        owned.close().unwrap();
        // SHA-256("abc"), FIPS 180-2 appendix B.1.
        let abc = "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad";
        let e = read(d.path()).unwrap().unwrap();
        assert_eq!(e.get("sub"), Some(&Listed::Dir));
        assert_eq!(
            e.get("sub/a.txt"),
            Some(&Listed::File {
                size: 3,
                sha256: abc.into()
            })
        );
    }
}
