//! `optbench merge DIR... --out DIR`: the shards of one experiment into one results
//! directory.
//!
//! Each input directory must hold the same experiment (same fingerprint) and records that
//! pass [`optbench_store::grid::read_checked`]; no run may be in two inputs. Runs of the grid
//! that no input holds are named (with the shards they belong to, when the inputs were
//! written by `--shard K/N`); they are an error unless partial merges are allowed. The
//! output gets the resolved `experiment.toml`, `inputs/`, the records in the experiment's
//! order and a `provenance.json` with every input's entries plus the merge's own. An
//! existing `out` must hold the results of the same experiment (its grid read and its
//! fingerprint compared; a grid that cannot be read is an error), none of which the
//! merge would drop.

use crate::error::{Error, MergeError, Result, ResultsError};
use crate::experiment::Experiment;
use crate::registry::Registry;
use crate::runner::sort_records;
use crate::shard::stable_order;
use optbench_store::claim;
use optbench_store::grid::Grid;
use optbench_store::grid::{read_checked, short};
use optbench_store::io::{to_jsonl, write_atomic};
use optbench_store::layout::{EXPERIMENT_FILE, RESULTS_FILE};
use optbench_store::lock::DirLock;
use optbench_store::provenance::{Producer, Provenance, Session};
use optbench_store::record::RunKey;
use optbench_store::record::RunRecord;
use std::collections::{BTreeSet, HashMap};
use std::path::{Path, PathBuf};

/// What a merge produced ([`crate::pipeline::merge`]).
#[derive(Debug)]
pub struct Merged {
    /// The experiment (as read from the first input, its output set to `out`).
    pub experiment: Experiment,
    /// Every record, in the experiment's order.
    pub records: Vec<RunRecord>,
    /// Runs of the grid no input holds, as `(problem, optimizer, rep)`.
    pub missing: Vec<RunKey>,
    /// One-line notices (torn last lines dropped).
    pub notices: Vec<String>,
    /// `out` held by the rule of what may be written to, until this is dropped.
    pub owned: optbench_store::manifest::Owned,
    /// The lock on `out`, held until this is dropped.
    pub lock: DirLock,
}

/// Merges the results directories `dirs` into `out` (see the module docs).
///
/// # Errors
/// No input; `out` among the inputs; an input of another experiment, with a record that
/// does not belong, or locked by a running process; a run in two inputs; missing runs
/// unless `allow_partial`; a file that cannot be read or written.
pub fn merge(
    dirs: &[PathBuf],
    out: &Path,
    registry: &Registry,
    allow_partial: bool,
    producer: &Producer,
) -> Result<Merged> {
    let Some(first) = dirs.first() else {
        return Err(MergeError::NoInput.into());
    };
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(x), Ok(y)) => x == y,
        _ => a == b,
    };
    if let Some(d) = dirs.iter().find(|d| same(d, out)) {
        return Err(MergeError::OutIsInput(d.clone()).into());
    }
    let lock = DirLock::acquire(out)?;
    // What `out` holds already, checked before anything is written: the records of the
    // same experiment, or none.
    let there = records_there(
        out,
        &Experiment::load(&first.join(EXPERIMENT_FILE), registry)?,
    )?;
    let mut input_locks = Vec::new();
    let mut locked: Vec<PathBuf> = Vec::new();
    let exp = Experiment::load(&first.join(EXPERIMENT_FILE), registry)?;
    let mut seen: HashMap<RunKey, (PathBuf, usize)> = HashMap::new();
    let mut records = Vec::new();
    let mut notices = Vec::new();
    let mut provenance = Provenance::default();
    let grid = exp.grid();
    for dir in dirs {
        // Fails at once if a shard is still being written (a directory given twice is
        // locked once; its records then overlap).
        let canonical = dir.canonicalize().map_err(|e| Error::io(dir, e))?;
        if !locked.contains(&canonical) {
            input_locks.push(DirLock::shared(dir)?);
            locked.push(canonical);
        }
        let this = Experiment::load(&dir.join(EXPERIMENT_FILE), registry)?;
        if this.fingerprint() != exp.fingerprint() {
            let error = ResultsError::OtherExperiment {
                this: short(this.fingerprint()),
                first_dir: first.clone(),
                first: short(exp.fingerprint()),
            };
            return Err(Error::results(dir.join(EXPERIMENT_FILE), error));
        }
        let checked = read_checked(&dir.join(RESULTS_FILE), grid)?;
        notices.extend(checked.torn_notice());
        for (line, r) in checked.records {
            if let Some((other, other_line)) = seen.get(&r.key()) {
                return Err(optbench_store::Error::Results {
                    path: dir.join(RESULTS_FILE),
                    line,
                    message: format!(
                        "the run ({}problem `{}`, optimizer `{}`, rep {}) is also in \
                         {}:{other_line}: the inputs overlap (a shard given twice, or run in two \
                         places); merge each share once",
                        optbench_store::grid::view_prefix(&r),
                        r.problem,
                        r.optimizer,
                        r.rep,
                        other.join(RESULTS_FILE).display()
                    ),
                }
                .into());
            }
            seen.insert(r.key(), (dir.clone(), line));
            records.push(r);
        }
        provenance.entries.extend(Provenance::read(dir)?.entries);
    }
    let missing = missing_cells(&exp, &seen);
    if !missing.is_empty() && !allow_partial {
        return Err(MergeError::Missing {
            missing: missing.len(),
            total: exp.run_count(),
            shards: missing_shards(&exp, &provenance, &missing),
            examples: missing
                .iter()
                .take(3)
                .map(|(v, p, o, rep)| format!("({}{p}, {o}, rep {rep})", view_part(v, ": ")))
                .collect::<Vec<_>>()
                .join(", "),
        }
        .into());
    }
    if let Some((line, r)) = there.iter().find(|(_, r)| !seen.contains_key(&r.key())) {
        return Err(optbench_store::Error::Results {
            path: out.join(RESULTS_FILE),
            line: *line,
            message: format!(
                "out holds the run ({}problem `{}`, optimizer `{}`, rep {}) that no input \
                 holds: merging would remove it; add the input that holds it, or merge into a \
                 new directory",
                optbench_store::grid::view_prefix(r),
                r.problem,
                r.optimizer,
                r.rep
            ),
        }
        .into());
    }
    drop(input_locks);
    let owned = claim::claim(out, "merge", false, &[])?;
    let exp = exp.with_out(out);
    let mut session = Session::begin("merge", None, 1, producer);
    exp.store(out)?;
    sort_records(&mut records, &exp);
    write_atomic(&out.join(RESULTS_FILE), &to_jsonl(&records)?)?;
    session.finish(0);
    session.missing_runs = missing
        .iter()
        .map(|(v, p, o, rep)| format!("{}{p} / {o} / {rep}", view_part(v, " / ")))
        .collect();
    provenance.entries.push(session);
    provenance.write(out)?;
    Ok(Merged {
        experiment: exp,
        records,
        missing,
        notices,
        owned,
        lock,
    })
}

/// The records `out` holds already (with their line numbers), refusing an `out` that is
/// not optbench's or holds another experiment's results; a grid that cannot be read
/// where there are records or a grid is an error, never a skipped check.
fn records_there(out: &Path, merged: &Experiment) -> Result<Vec<(usize, RunRecord)>> {
    if let claim::Holds::Foreign(name) = claim::holds(out)? {
        return Err(MergeError::OutForeign {
            out: out.to_path_buf(),
            name: name.to_string_lossy().into_owned(),
        }
        .into());
    }
    let layout = optbench_store::layout::ResultsDir::new(out);
    let results = layout.results();
    let has = |p: &Path| std::fs::symlink_metadata(p).is_ok();
    if !has(&results) && !has(&layout.grid()) {
        return Ok(Vec::new());
    }
    let there = Grid::read(out).map_err(|error| MergeError::OutGrid {
        out: out.to_path_buf(),
        error,
    })?;
    if there.fingerprint != merged.fingerprint() {
        return Err(MergeError::OutOtherExperiment {
            out: out.to_path_buf(),
            there: short(&there.fingerprint),
            shards: short(merged.fingerprint()),
        }
        .into());
    }
    Ok(read_checked(&results, &there)?.records)
}

/// `view` followed by `sep`, or nothing for the unnamed view (messages).
fn view_part(view: &str, sep: &str) -> String {
    if view.is_empty() {
        String::new()
    } else {
        format!("{view}{sep}")
    }
}

/// The grid's cells not in `present`, in the experiment's order.
fn missing_cells<T>(exp: &Experiment, present: &HashMap<RunKey, T>) -> Vec<RunKey> {
    let mut out = Vec::new();
    for v in exp.views() {
        for p in exp.problems() {
            for o in v.optimizers.iter().filter_map(|&i| exp.optimizers().get(i)) {
                for rep in 0..exp.repetitions() {
                    let key = (v.name.clone(), p.label.clone(), o.label.clone(), rep);
                    if !present.contains_key(&key) {
                        out.push(key);
                    }
                }
            }
        }
    }
    out
}

/// `" (of shard 2/3)"`: the shards the missing cells belong to, when the inputs were
/// written as shards of one `N`; otherwise empty.
fn missing_shards(exp: &Experiment, provenance: &Provenance, missing: &[RunKey]) -> String {
    let ns: BTreeSet<u32> = provenance
        .entries
        .iter()
        .filter_map(|e| e.shard.as_deref()?.split_once('/')?.1.parse().ok())
        .collect();
    let [n] = ns.into_iter().collect::<Vec<_>>()[..] else {
        return String::new();
    };
    let grid = exp.grid();
    let order = stable_order(
        &grid.view_cells(),
        exp.problems().iter().map(|p| p.label.as_str()),
        exp.repetitions(),
    );
    let index: HashMap<&RunKey, usize> = order.iter().enumerate().map(|(i, c)| (c, i)).collect();
    let shards: BTreeSet<usize> = missing
        .iter()
        .filter_map(|c| index.get(c))
        .map(|i| i % n as usize + 1)
        .collect();
    let names: Vec<String> = shards.iter().map(|k| format!("{k}/{n}")).collect();
    format!(" (of shard {})", names.join(", "))
}
