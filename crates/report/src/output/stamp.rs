//! The stamp of an export: `ioh/` and `coco/` are rewritten only when their inputs changed.
//!
//! An export is a pure function of what it reads of the first view's analysis (each
//! problem's label, dimension and reference value, each optimiser's ok runs with their
//! parameters, repetition, evaluations, best point and trace) and of its format. After
//! writing its files, an export writes a stamp beside them, `ioh/.optbench-stamp` and
//! `coco/.optbench-stamp` (a dot file, so `cocopp coco/*` and the IOH loaders, which read
//! `*.json` and `*.info`, never see it), holding:
//! ```text
//! optbench export stamp
//! format <export> <format version> optbench <crate version>
//! inputs <SHA-256 of the inputs, hex>
//! <size in bytes> <path relative to the export's folder>    one line per file, in order
//! ```
//! The next rendering keeps the export, writing nothing, when the stamp's format and inputs
//! equal its own and every file the stamp lists exists with its size; otherwise it removes
//! the stamp, writes every file of the export again, removes the files the old stamp
//! listed that this export no longer writes and the directory's manifest lists (and the
//! folders that leaves empty; no other file: see [`optbench_store::manifest`]), and then
//! writes a new stamp (an interrupted rewrite leaves no stamp, so the
//! next rendering writes everything). An export that writes no file (no bbob problem for
//! COCO) leaves no stamp.
//!
//! The rule for maintainers: a change of what an export writes for the same inputs bumps
//! its format version (`IOH_FORMAT` or `COCO_FORMAT` in `output::exports`), and a change of
//! what it reads extends [`inputs`]. A file edited by hand to another size is rewritten;
//! one edited to the same size is not (contents are not read back).

use crate::analysis::Analysis;
use optbench_store::hash::Sha256Stream;
use optbench_store::io::{MAX_METADATA_FILE, read_text, write_derived};
use optbench_store::record::RunRecord;
use optbench_store::{Error, Result};
use rayon::prelude::*;
use std::path::{Component, Path, PathBuf};

/// The stamp's file name inside an export's folder.
pub(crate) const STAMP_FILE: &str = ".optbench-stamp";

/// The stamp's first line.
const HEADER: &str = "optbench export stamp";

/// The SHA-256 of what the exports read of `analysis` (see the module docs), hex.
pub(crate) fn inputs(analysis: &Analysis<'_>) -> String {
    let problems: Vec<String> = analysis
        .problems
        .par_iter()
        .map(|p| {
            let mut h = Sha256Stream::default();
            h.part(p.label.as_bytes());
            let dim = p.info.map_or(u64::MAX, |i| i.dim as u64);
            h.part(&dim.to_le_bytes());
            match p.reference {
                None => h.part(b"no reference"),
                Some(r) => {
                    h.part(&[u8::from(r.known)]);
                    h.part(&r.value.to_bits().to_le_bytes());
                }
            }
            h.part(&(p.groups.len() as u64).to_le_bytes());
            for g in &p.groups {
                h.part(g.optimizer.as_bytes());
                h.part(&(g.runs.len() as u64).to_le_bytes());
                for r in &g.runs {
                    run(&mut h, r);
                }
            }
            h.hex()
        })
        .collect();
    let mut h = Sha256Stream::default();
    h.part(&(analysis.optimizers.len() as u64).to_le_bytes());
    for o in &analysis.optimizers {
        h.part(o.as_bytes());
    }
    h.part(&(problems.len() as u64).to_le_bytes());
    for p in &problems {
        h.part(p.as_bytes());
    }
    h.hex()
}

/// Feeds what an export may read of one run.
fn run(h: &mut Sha256Stream, r: &RunRecord) {
    h.part(r.problem.as_bytes());
    h.part(r.problem_params.to_string().as_bytes());
    h.part(r.optimizer.as_bytes());
    h.part(r.params.to_string().as_bytes());
    h.part(&r.rep.to_le_bytes());
    h.part(
        serde_json::to_string(&r.status)
            .unwrap_or_default()
            .as_bytes(),
    );
    h.part(&r.evaluations.to_le_bytes());
    h.part(&r.best_f.map_or(u64::MAX, f64::to_bits).to_le_bytes());
    h.part(&(r.best_x.len() as u64).to_le_bytes());
    for x in &r.best_x {
        h.update(&x.to_bits().to_le_bytes());
    }
    h.part(&(r.trace.len() as u64).to_le_bytes());
    for t in &r.trace {
        h.update(&t.eval.to_le_bytes());
        h.update(&t.iter.to_le_bytes());
        h.update(&t.best.to_bits().to_le_bytes());
    }
}

/// The export under `root` (its folder): the files a valid stamp lists, kept, or those
/// `export` writes, then stamped; on a rewrite, the files the old stamp listed that
/// `export` no longer writes are removed (an optimiser or problem since left out), and
/// the folders that leaves empty. `format` names the export's format version.
///
/// # Errors
/// As `export`; a stamp that cannot be removed or written.
pub(crate) fn write_or_keep(
    root: &Path,
    format: &str,
    inputs: &str,
    export: impl FnOnce() -> Result<Vec<PathBuf>>,
) -> Result<Vec<PathBuf>> {
    let stamp = root.join(STAMP_FILE);
    let old = read_text(&stamp, MAX_METADATA_FILE)
        .ok()
        .flatten()
        .and_then(|text| Stamp::parse(&text));
    if let Some(files) = old.as_ref().and_then(|s| s.kept(root, format, inputs)) {
        return Ok(files);
    }
    optbench_store::manifest::remove(&stamp)?;
    let files = export()?;
    if let Some(old) = old {
        let now: std::collections::HashSet<&PathBuf> = files.iter().collect();
        for (_, rel) in &old.files {
            let path = root.join(rel);
            if !now.contains(&path) && optbench_store::manifest::remove(&path)? {
                remove_empty_parents(root, &path);
            }
        }
    }
    let mut text = format!("{HEADER}\nformat {format}\ninputs {inputs}\n");
    for f in &files {
        let Some(rel) = f.strip_prefix(root).ok().and_then(Path::to_str) else {
            return Ok(files);
        };
        if rel.contains('\n') {
            return Ok(files);
        }
        let len = std::fs::metadata(f).map_err(|e| Error::io(f, e))?.len();
        text.push_str(&format!("{len} {rel}\n"));
    }
    if !files.is_empty() {
        write_derived(&stamp, |w| w.write_all(text.as_bytes()))?;
    }
    Ok(files)
}

/// Removes the folders between `path` and `root` that are empty (best effort).
fn remove_empty_parents(root: &Path, path: &Path) {
    let mut at = path.parent();
    while let Some(dir) = at {
        if dir == root || !dir.starts_with(root) || std::fs::remove_dir(dir).is_err() {
            break;
        }
        at = dir.parent();
    }
}

/// A stamp as read: its format and inputs lines and the files it lists (size, path
/// relative to the export's folder, made of plain names only).
#[derive(Debug)]
struct Stamp {
    format: String,
    inputs: String,
    files: Vec<(u64, PathBuf)>,
}

impl Stamp {
    /// `None` for a text that is not a stamp or has a line that does not parse.
    fn parse(text: &str) -> Option<Stamp> {
        let mut lines = text.lines();
        if lines.next()? != HEADER {
            return None;
        }
        let format = lines.next()?.strip_prefix("format ")?.to_owned();
        let inputs = lines.next()?.strip_prefix("inputs ")?.to_owned();
        let mut files = Vec::new();
        for line in lines {
            let (len, rel) = line.split_once(' ')?;
            let rel = PathBuf::from(rel);
            if !rel.components().all(|c| matches!(c, Component::Normal(_))) {
                return None;
            }
            files.push((len.parse().ok()?, rel));
        }
        Some(Stamp {
            format,
            inputs,
            files,
        })
    }

    /// The files listed, when the stamp is of `format` and `inputs` and every file it
    /// lists exists with its size; `None` otherwise.
    fn kept(&self, root: &Path, format: &str, inputs: &str) -> Option<Vec<PathBuf>> {
        if self.format != format || self.inputs != inputs || self.files.is_empty() {
            return None;
        }
        self.files
            .iter()
            .map(|(len, rel)| {
                let path = root.join(rel);
                let meta = std::fs::symlink_metadata(&path).ok()?;
                (meta.is_file() && meta.len() == *len).then_some(path)
            })
            .collect()
    }
}
