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
//! the stamp, writes every file of the export again and then a new stamp (an interrupted
//! rewrite leaves no stamp, so the next rendering writes everything). An export that
//! writes no file (no bbob problem for COCO) leaves no stamp.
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
/// `export` writes, then stamped. `format` names the export's format version.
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
    if let Some(files) = kept(root, &stamp, format, inputs) {
        return Ok(files);
    }
    match std::fs::remove_file(&stamp) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => return Err(Error::io(&stamp, e)),
        _ => {}
    }
    let files = export()?;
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

/// The files of a stamp that matches `format` and `inputs` and whose files all exist with
/// their sizes; `None` otherwise (no stamp, another format, other inputs, a file missing
/// or of another size, a line that does not parse).
fn kept(root: &Path, stamp: &Path, format: &str, inputs: &str) -> Option<Vec<PathBuf>> {
    let text = read_text(stamp, MAX_METADATA_FILE).ok()??;
    let mut lines = text.lines();
    if lines.next()? != HEADER
        || lines.next()?.strip_prefix("format ")? != format
        || lines.next()?.strip_prefix("inputs ")? != inputs
    {
        return None;
    }
    let mut files = Vec::new();
    for line in lines {
        let (len, rel) = line.split_once(' ')?;
        let len: u64 = len.parse().ok()?;
        let rel = Path::new(rel);
        if !rel.components().all(|c| matches!(c, Component::Normal(_))) {
            return None;
        }
        let path = root.join(rel);
        let meta = std::fs::symlink_metadata(&path).ok()?;
        if !meta.is_file() || meta.len() != len {
            return None;
        }
        files.push(path);
    }
    (!files.is_empty()).then_some(files)
}
