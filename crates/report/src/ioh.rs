//! Export to the IOHprofiler format, so IOHanalyzer and iohinspector can load the runs.
//!
//! The layout is the one of IOHexperimenter's JSON `Analyzer` logger, one folder per
//! optimiser (IOHanalyzer reads one algorithm per meta file):
//! ```text
//! ioh/<optimizer>/IOHprofiler_f<id>_<name>.json                    meta data, one per problem
//! ioh/<optimizer>/data_f<id>_<name>/IOHprofiler_f<id>_DIM<d>.dat   the runs
//! ```
//! `<name>` is the problem's label with every character other than ASCII letters and
//! digits replaced by `_`.
//!
//! **Function ids** are derived from the problem's label alone, so the same problem has the
//! same id in every experiment: `id = 1 + FNV-1a-64(label) mod 65535`, in 1..=65535
//! (iohinspector stores function ids as 16-bit unsigned integers). Should two labels of one
//! experiment collide, the later label in sort order takes the next free id (wrapping from
//! 65535 to 1); with n problems that happens with probability about n² / 131070.
//!
//! The meta file follows IOHexperimenter's format from version 0.3.3 on: `"version"` is
//! `"0.3.3"`, which IOHanalyzer compares with `compareVersion(version, "0.3.3") >= 0` to
//! choose this format (IOHanalyzer commit 9f0291a, `check_format` in `R/readFiles.R` and
//! `read_IOH_v1plus`), and `"attributes"` names the data columns, `["evaluations",
//! "raw_y"]` (iohinspector requires the key). The meta file lists the runs in file order,
//! each with `instance` 1 (repetitions of one problem instance), its evaluations and its
//! best point.
//!
//! Each run of a `.dat` file starts with the header line `evaluations raw_y`, followed by
//! one line per improvement of the best-so-far (`<evaluation> <value>`, one space between
//! columns). A run's first line is at evaluation 1, as both loaders need (iohinspector
//! numbers runs by counting the lines with `evaluations == 1`): when the first evaluation
//! gave no finite value, that line reads `1 inf`. When the run went on after its last
//! improvement, a last line at its final evaluation count repeats the best value, as
//! the format requires for a correct ERT. Runs that failed or found no finite value are
//! not exported (the format has no notation for them).

use super::analysis::{Analysis, ProblemAnalysis};
use super::text::{Slugs, num};
use optbench_store::Result;
use optbench_store::hash::{FNV_OFFSET, fnv1a};
use optbench_store::io::write_derived;
use optbench_store::record::RunRecord;
use rayon::prelude::*;
use serde_json::json;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// The meta files' format version: the first from which IOHanalyzer reads the
/// `evaluations raw_y` columns.
const VERSION: &str = "0.3.3";

/// The line that starts every run of a `.dat` file.
const HEADER: &str = "evaluations raw_y\n";

/// The number of function ids: ids are 1..=`IDS`.
const IDS: u64 = 65535;

/// The preferred IOH function id of a problem label: `1 + FNV-1a-64(label) mod 65535`.
pub(crate) fn function_id(label: &str) -> u16 {
    let id = 1 + fnv1a(FNV_OFFSET, label.as_bytes()) % IDS;
    u16::try_from(id).unwrap_or(u16::MAX)
}

/// The function id of each label: its [`function_id`], or on a collision the next free id,
/// labels taken in sort order.
pub(crate) fn function_ids<'a>(
    labels: impl IntoIterator<Item = &'a str>,
) -> BTreeMap<&'a str, u16> {
    let labels: BTreeSet<&str> = labels.into_iter().collect();
    let mut taken = BTreeSet::new();
    let mut ids = BTreeMap::new();
    for label in labels {
        let mut id = function_id(label);
        while !taken.insert(id) {
            id = if id == u16::MAX { 1 } else { id + 1 };
        }
        ids.insert(label, id);
    }
    ids
}

/// The `.dat` text of `runs`, in order; every run needs a non-empty trace.
pub(crate) fn dat_text(runs: &[&RunRecord]) -> String {
    let mut out = String::new();
    for r in runs {
        out.push_str(HEADER);
        if r.trace.first().is_some_and(|t| t.eval > 1) {
            out.push_str("1 inf\n");
        }
        for t in &r.trace {
            out.push_str(&format!("{} {}\n", t.eval, num(t.best)));
        }
        if let Some(last) = r.trace.last()
            && last.eval < r.evaluations
        {
            out.push_str(&format!("{} {}\n", r.evaluations, num(last.best)));
        }
    }
    out
}

/// IOHanalyzer's function name for a label (it names files: bounded by
/// [`super::text::bounded`]).
fn function_name(label: &str) -> String {
    let name = label
        .chars()
        .map(|c| if c.is_ascii_alphanumeric() { c } else { '_' })
        .collect();
    super::text::bounded(name, label)
}

/// The dimension of a problem's runs.
fn dimension(p: &ProblemAnalysis<'_>) -> Option<usize> {
    p.info.map(|i| i.dim).or_else(|| {
        p.groups
            .iter()
            .flat_map(|g| &g.runs)
            .map(|r| r.best_x.len())
            .find(|&d| d > 0)
    })
}

/// Writes the export under `dir/ioh`; returns the files written.
pub(crate) fn export(dir: &Path, analysis: &Analysis<'_>) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    let mut slugs = Slugs::default();
    let folders: Vec<(String, String)> = analysis
        .optimizers
        .iter()
        .map(|o| (o.clone(), slugs.make(o)))
        .collect();
    let ids = function_ids(analysis.problems.iter().map(|p| p.label.as_str()));
    // One (optimiser, problem) a task, written in parallel (a suite has thousands); the
    // files come back in the task order, whatever the thread count.
    let tasks: Vec<(&String, &String, &ProblemAnalysis<'_>)> = folders
        .iter()
        .flat_map(|(o, f)| analysis.problems.iter().map(move |p| (o, f, p)))
        .collect();
    let written: Vec<Option<[PathBuf; 2]>> = tasks
        .par_iter()
        .map(|&(optimizer, folder, p)| -> Result<Option<[PathBuf; 2]>> {
            let Some(g) = p.groups.iter().find(|g| &g.optimizer == optimizer) else {
                return Ok(None);
            };
            let runs: Vec<&RunRecord> = g
                .runs
                .iter()
                .copied()
                .filter(|r| !r.trace.is_empty())
                .collect();
            let Some(dim) = dimension(p).filter(|_| !runs.is_empty()) else {
                return Ok(None);
            };
            let fid = ids
                .get(p.label.as_str())
                .copied()
                .unwrap_or_else(|| function_id(&p.label));
            let name = function_name(&p.label);
            let data_dir = format!("data_f{fid}_{name}");
            let dat_name = format!("IOHprofiler_f{fid}_DIM{dim}.dat");
            let meta = json!({
                "version": VERSION,
                "suite": "optbench",
                "function_id": fid,
                "function_name": name,
                "maximization": false,
                "algorithm": {
                    "name": optimizer,
                    "info": g.runs.first().map_or_else(String::new, |r| r.params.to_string()),
                },
                "attributes": ["evaluations", "raw_y"],
                "scenarios": [{
                    "dimension": dim,
                    "path": format!("{data_dir}/{dat_name}"),
                    "runs": runs.iter().map(|r| {
                        let best = r.trace.last().map_or((0, f64::NAN), |t| (t.eval, t.best));
                        json!({
                            "instance": 1,
                            "evals": r.evaluations,
                            "best": { "evals": best.0, "y": best.1, "x": r.best_x },
                        })
                    }).collect::<Vec<_>>(),
                }],
            });
            let base = dir.join(optbench_store::layout::IOH_DIR).join(folder);
            let meta_path = base.join(format!("IOHprofiler_f{fid}_{name}.json"));
            let text = serde_json::to_string_pretty(&meta).unwrap_or_default();
            write_derived(&meta_path, |w| w.write_all(text.as_bytes()))?;
            let dat_path = base.join(&data_dir).join(&dat_name);
            write_derived(&dat_path, |w| w.write_all(dat_text(&runs).as_bytes()))?;
            Ok(Some([meta_path, dat_path]))
        })
        .collect::<Result<_>>()?;
    files.extend(written.into_iter().flatten().flatten());
    Ok(files)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_stable_and_distinct() {
        // FNV-1a-64("a") = 0xaf63dc4c8601ec8c (the published test vector), and
        // 0xaf63dc4c8601ec8c mod 65535 = 65086 (Python: `0xaf63dc4c8601ec8c % 65535`).
        assert_eq!(function_id("a"), 65087);
        let ids = function_ids(["b", "a", "a"]);
        assert_eq!(ids.len(), 2);
        assert_eq!(ids["a"], 65087);
        assert_eq!(function_ids(["b"])["b"], ids["b"]);
        // "p551" and "p961" share FNV-1a-64 mod 65535 (id 34529, found by a Python search):
        // the later label in sort order takes the next id.
        assert_eq!((function_id("p551"), function_id("p961")), (34529, 34529));
        let ids = function_ids(["p961", "p551"]);
        assert_eq!((ids["p551"], ids["p961"]), (34529, 34530));
    }
}
