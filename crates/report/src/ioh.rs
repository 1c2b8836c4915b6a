//! Export to the IOHprofiler format, so IOHanalyzer and iohinspector can load the runs.
//!
//! The layout is the one of IOHexperimenter's JSON `Analyzer` logger: one meta file per
//! function, listing a scenario per dimension with its runs, and one `.dat` file per
//! function and dimension, in one folder per optimiser (IOHanalyzer reads one algorithm
//! per meta file):
//! ```text
//! ioh/<folder>/IOHprofiler_f<id>_<name>.json                    meta data, one per function
//! ioh/<folder>/data_f<id>_<name>/IOHprofiler_f<id>_DIM<d>.dat   the runs of one dimension
//! ```
//!
//! **Problems of COCO's suites** (those the COCO export writes, [`coco_problem`]) are
//! exported as IOHexperimenter writes its bbob problems: `<id>` is the COCO function
//! number, the meta file of a function lists every dimension run, and each run carries
//! its COCO `instance`, so IOHanalyzer and iohinspector pool the instances of a function
//! as they do with IOHexperimenter's own data. The export grows with functions and
//! dimensions, not instances. `<name>` is IOHexperimenter's name of the bbob function
//! (`Sphere`, ..., `LunacekBiRastrigin`, the names its `include/ioh/problem/bbob/*.hpp`
//! register, commit d5bb2fe) on the suite bbob, and `<suite>_f<n>` with `-` as `_`
//! (`bbob_constrained_f4`) on the others, which IOHexperimenter does not have; the meta
//! file's `"suite"` is the COCO suite's name. As the COCO export does, bbob is written to
//! `ioh/<optimizer>/` and every other suite to folders of its own,
//! `ioh/<optimizer>_<suite>/`, so bbob-noisy f101 or bbob-constrained f1 never meet
//! bbob f1. A scenario's runs are ordered by instance, then repetition.
//!
//! **Every other problem** is one function of one dimension, in `ioh/<optimizer>/`:
//! `<name>` is the problem's label with every character other than ASCII letters and
//! digits replaced by `_`, its runs each have `instance` 1 (repetitions of one problem
//! instance), and the meta file's `"suite"` is `optbench`. Its function id is derived from
//! the label alone, so the same problem has the same id in every experiment:
//! `id = 1 + FNV-1a-64(label) mod 65535`, in 1..=65535 (iohinspector stores function ids
//! as 16-bit unsigned integers). Should two labels of one experiment collide, or a label
//! take the number of a bbob function exported beside it, the later label in sort order
//! takes the next free id (wrapping from 65535 to 1); with n problems that happens with
//! probability about n² / 131070.
//!
//! The meta file follows IOHexperimenter's format from version 0.3.3 on: `"version"` is
//! `"0.3.3"`, which IOHanalyzer compares with `compareVersion(version, "0.3.3") >= 0` to
//! choose this format (IOHanalyzer commit 9f0291a, `check_format` in `R/readFiles.R` and
//! `read_IOH_v1plus`), and `"attributes"` names the data columns, `["evaluations",
//! "raw_y"]` (iohinspector requires the key). The meta file lists the runs in file order,
//! each with its instance, its evaluations and its best point.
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
use super::suite::{CocoProblem, SUITES, coco_problem};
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

/// The function id of each label: its [`function_id`], or when another label or
/// `reserved` has it the next free id, labels taken in sort order.
pub(crate) fn function_ids<'a>(
    labels: impl IntoIterator<Item = &'a str>,
    reserved: &BTreeSet<u16>,
) -> BTreeMap<&'a str, u16> {
    let labels: BTreeSet<&str> = labels.into_iter().collect();
    let mut taken = reserved.clone();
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

/// IOHexperimenter's names of the bbob functions f1-f24, in order.
const BBOB_NAMES: [&str; 24] = [
    "Sphere",
    "Ellipsoid",
    "Rastrigin",
    "BuecheRastrigin",
    "LinearSlope",
    "AttractiveSector",
    "StepEllipsoid",
    "Rosenbrock",
    "RosenbrockRotated",
    "EllipsoidRotated",
    "Discus",
    "BentCigar",
    "SharpRidge",
    "DifferentPowers",
    "RastriginRotated",
    "Weierstrass",
    "Schaffers10",
    "Schaffers1000",
    "GriewankRosenbrock",
    "Schwefel",
    "Gallagher101",
    "Gallagher21",
    "Katsuura",
    "LunacekBiRastrigin",
];

/// The function name of function `f` of COCO's `suite`: IOHexperimenter's on bbob,
/// `<suite>_f<f>` (`-` as `_`) otherwise.
fn coco_function_name(suite: &str, f: u64) -> String {
    let ioh = usize::try_from(f)
        .ok()
        .and_then(|f| f.checked_sub(1))
        .and_then(|i| BBOB_NAMES.get(i));
    match ioh {
        Some(name) if suite == SUITES[0] => (*name).to_owned(),
        _ => format!("{}_f{f}", suite.replace('-', "_")),
    }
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

/// One meta file and its `.dat` files: a function of one optimiser, its runs by dimension.
struct Meta<'a> {
    /// Its folder under `ioh/`.
    folder: String,
    /// Its function id.
    id: u64,
    /// Its function name.
    name: String,
    /// The meta file's suite.
    suite: &'a str,
    /// The optimiser's label.
    optimizer: &'a str,
    /// The algorithm's info: its parameters.
    info: String,
    /// The runs of each dimension, in order, each with its instance; none empty.
    scenarios: Vec<(u64, Vec<(u64, &'a RunRecord)>)>,
}

impl Meta<'_> {
    /// Writes the meta file and its `.dat` files under `ioh`; returns them, the meta file
    /// first.
    fn write(&self, ioh: &Path) -> Result<Vec<PathBuf>> {
        let (fid, name) = (self.id, &self.name);
        let data_dir = format!("data_f{fid}_{name}");
        let dat_name = |dim: u64| format!("IOHprofiler_f{fid}_DIM{dim}.dat");
        let meta = json!({
            "version": VERSION,
            "suite": self.suite,
            "function_id": fid,
            "function_name": name,
            "maximization": false,
            "algorithm": { "name": self.optimizer, "info": self.info },
            "attributes": ["evaluations", "raw_y"],
            "scenarios": self.scenarios.iter().map(|(dim, runs)| json!({
                "dimension": dim,
                "path": format!("{data_dir}/{}", dat_name(*dim)),
                "runs": runs.iter().map(|(instance, r)| {
                    let best = r.trace.last().map_or((0, f64::NAN), |t| (t.eval, t.best));
                    json!({
                        "instance": instance,
                        "evals": r.evaluations,
                        "best": { "evals": best.0, "y": best.1, "x": r.best_x },
                    })
                }).collect::<Vec<_>>(),
            })).collect::<Vec<_>>(),
        });
        let base = ioh.join(&self.folder);
        let meta_path = base.join(format!("IOHprofiler_f{fid}_{name}.json"));
        let text = serde_json::to_string_pretty(&meta).unwrap_or_default();
        write_derived(&meta_path, |w| w.write_all(text.as_bytes()))?;
        let mut files = vec![meta_path];
        for (dim, runs) in &self.scenarios {
            let runs: Vec<&RunRecord> = runs.iter().map(|(_, r)| *r).collect();
            let dat_path = base.join(&data_dir).join(dat_name(*dim));
            write_derived(&dat_path, |w| w.write_all(dat_text(&runs).as_bytes()))?;
            files.push(dat_path);
        }
        Ok(files)
    }
}

/// The runs of one function by dimension, each with its instance and repetition.
type Dimensions<'a> = BTreeMap<u64, Vec<(u64, u32, &'a RunRecord)>>;

/// The runs of a group that have a trace to export.
fn exported<'a>(runs: &[&'a RunRecord]) -> impl Iterator<Item = &'a RunRecord> {
    runs.iter().copied().filter(|r| !r.trace.is_empty())
}

/// The algorithm info of a group's runs: the first run's parameters.
fn info(runs: &[&RunRecord]) -> String {
    runs.first()
        .map_or_else(String::new, |r| r.params.to_string())
}

/// Writes the export under `dir/ioh`; returns the files written.
pub(crate) fn export(dir: &Path, analysis: &Analysis<'_>) -> Result<Vec<PathBuf>> {
    let mut slugs = Slugs::default();
    let folders: Vec<(String, String)> = analysis
        .optimizers
        .iter()
        .map(|o| (o.clone(), slugs.make(o)))
        .collect();
    let (coco, other): (Vec<_>, Vec<_>) = analysis
        .problems
        .iter()
        .map(|p| (coco_problem(p), p))
        .partition(|(b, _)| b.is_some());
    let coco: Vec<(CocoProblem, &ProblemAnalysis<'_>)> = coco
        .into_iter()
        .filter_map(|(b, p)| Some((b?, p)))
        .collect();
    // The bbob functions share the optimisers' folders with the other problems.
    let bbob: BTreeSet<u16> = coco
        .iter()
        .filter(|(b, _)| b.suite == SUITES[0])
        .filter_map(|(b, _)| u16::try_from(b.function).ok())
        .collect();
    let ids = function_ids(other.iter().map(|(_, p)| p.label.as_str()), &bbob);
    let mut metas = Vec::new();
    for (optimizer, folder) in &folders {
        for (_, p) in &other {
            let Some(g) = p.groups.iter().find(|g| &g.optimizer == optimizer) else {
                continue;
            };
            let runs: Vec<(u64, &RunRecord)> = exported(&g.runs).map(|r| (1, r)).collect();
            let Some(dim) = dimension(p).filter(|_| !runs.is_empty()) else {
                continue;
            };
            metas.push(Meta {
                folder: folder.clone(),
                id: u64::from(
                    ids.get(p.label.as_str())
                        .copied()
                        .unwrap_or_else(|| function_id(&p.label)),
                ),
                name: function_name(&p.label),
                suite: "optbench",
                optimizer,
                info: info(&g.runs),
                scenarios: vec![(dim as u64, runs)],
            });
        }
    }
    for (optimizer, folder) in &folders {
        for suite in SUITES {
            // The info of each function's first group.
            let mut cells: BTreeMap<u64, Dimensions<'_>> = BTreeMap::new();
            let mut infos: BTreeMap<u64, String> = BTreeMap::new();
            for (b, p) in coco.iter().filter(|(b, _)| b.suite == suite) {
                for g in p.groups.iter().filter(|g| &g.optimizer == optimizer) {
                    infos.entry(b.function).or_insert_with(|| info(&g.runs));
                    let cell = cells.entry(b.function).or_default().entry(b.dim);
                    let cell = cell.or_default();
                    cell.extend(exported(&g.runs).map(|r| (b.instance, r.rep, r)));
                }
            }
            cells.retain(|_, dims| {
                dims.retain(|_, runs| !runs.is_empty());
                !dims.is_empty()
            });
            if cells.is_empty() {
                continue;
            }
            let folder = if suite == SUITES[0] {
                folder.clone()
            } else {
                slugs.make(&format!("{optimizer}_{suite}"))
            };
            for (function, dims) in cells {
                let scenarios = dims
                    .into_iter()
                    .map(|(dim, mut runs)| {
                        runs.sort_by_key(|&(instance, rep, _)| (instance, rep));
                        (dim, runs.into_iter().map(|(i, _, r)| (i, r)).collect())
                    })
                    .collect();
                metas.push(Meta {
                    folder: folder.clone(),
                    id: function,
                    name: coco_function_name(suite, function),
                    suite,
                    optimizer,
                    info: infos.remove(&function).unwrap_or_default(),
                    scenarios,
                });
            }
        }
    }
    // Written in parallel (a suite has thousands of runs); the files come back in order,
    // whatever the thread count.
    let ioh = dir.join(optbench_store::layout::IOH_DIR);
    let written: Vec<Vec<PathBuf>> = metas
        .par_iter()
        .map(|m| m.write(&ioh))
        .collect::<Result<_>>()?;
    Ok(written.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ids_are_stable_and_distinct() {
        // FNV-1a-64("a") = 0xaf63dc4c8601ec8c (the published test vector), and
        // 0xaf63dc4c8601ec8c mod 65535 = 65086 (Python: `0xaf63dc4c8601ec8c % 65535`).
        assert_eq!(function_id("a"), 65087);
        let none = BTreeSet::new();
        let ids = function_ids(["b", "a", "a"], &none);
        assert_eq!(ids.len(), 2);
        assert_eq!(ids["a"], 65087);
        assert_eq!(function_ids(["b"], &none)["b"], ids["b"]);
        // "p551" and "p961" share FNV-1a-64 mod 65535 (id 34529, found by a Python search):
        // the later label in sort order takes the next id.
        assert_eq!((function_id("p551"), function_id("p961")), (34529, 34529));
        let ids = function_ids(["p961", "p551"], &none);
        assert_eq!((ids["p551"], ids["p961"]), (34529, 34530));
        // A reserved id (a bbob function's number beside them) is skipped too.
        let ids = function_ids(["p961", "p551"], &BTreeSet::from([34529]));
        assert_eq!((ids["p551"], ids["p961"]), (34530, 34531));
    }

    #[test]
    fn coco_functions_are_named_as_iohexperimenter_names_them() {
        // IOHexperimenter d5bb2fe, include/ioh/problem/bbob/: sphere.hpp registers
        // (1, ..., "Sphere"), step_ellipsoid.hpp (7, ..., "StepEllipsoid"),
        // lunacek_bi_rastrigin.hpp (24, ..., "LunacekBiRastrigin").
        assert_eq!(coco_function_name("bbob", 1), "Sphere");
        assert_eq!(coco_function_name("bbob", 7), "StepEllipsoid");
        assert_eq!(coco_function_name("bbob", 24), "LunacekBiRastrigin");
        assert_eq!(coco_function_name("bbob", 25), "bbob_f25");
        assert_eq!(
            coco_function_name("bbob-constrained", 4),
            "bbob_constrained_f4"
        );
        assert_eq!(coco_function_name("bbob-noisy", 101), "bbob_noisy_f101");
    }
}
