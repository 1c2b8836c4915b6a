//! The pipeline as a library: run an experiment, validate its best points, render its
//! report, merge shards; what `optbench run | validate | report | merge` do, callable
//! from Rust without the command line.
//!
//! ```text
//! Experiment --run--> results.jsonl --finish: validate--> validation.jsonl --render--> report
//! ```
//! Every function returns what it did as data (the records, the validation counts, the
//! files written) and the notes a user should read (`notes`: a torn line dropped, runs
//! missing from the grid, charts that could not be drawn); the CLI prints them, a library
//! caller decides. Errors name the setting, the file or the key, never a CLI flag.
//!
//! ```no_run
//! use optbench::pipeline::{self, RunOptions};
//! # fn main() -> optbench::Result<()> {
//! let registry = optbench::Registry::default();
//! let exp = optbench::experiment::Experiment::load("experiments/paper.toml".as_ref(), &registry)?;
//! let done = pipeline::run(&registry, &exp, &RunOptions::default().resume(true))?;
//! println!("{} runs, report: {:?}", done.summary.records.len(), done.finished.map(|f| f.report.files.len()));
//! # Ok(()) }
//! ```

use crate::error::{Error, Result, ResultsError};
use crate::experiment::{Experiment, ExperimentFile};
pub use crate::merge::Merged;
use crate::registry::Registry;
pub use crate::runner::RunOptions;
use crate::runner::{RunSummary, Runner};
use crate::validate::Updated;
use optbench_report::{Rendered, ReportSettings};
use optbench_store::claim;
use optbench_store::grid::Grid;
use optbench_store::layout::{Marker, ResultsDir};
use optbench_store::lock::DirLock;
use optbench_store::provenance::Producer;
use optbench_store::record::RunRecord;
use optbench_store::validation::ValidationSet;
use std::path::{Path, PathBuf};

/// What the validation and the report of a finished set did.
#[derive(Debug, Clone)]
pub struct Finished {
    /// The stored validation, brought up to date.
    pub validation: Updated,
    /// The report's files.
    pub report: Rendered,
    /// What the user should read.
    pub notes: Vec<String>,
}

/// What [`run`] did.
#[derive(Debug, Clone)]
pub struct RunOutcome {
    /// The runs.
    pub summary: RunSummary,
    /// The validation and the report (`None` for a shard: merge renders).
    pub finished: Option<Finished>,
    /// What the user should read (before `finished`'s notes).
    pub notes: Vec<String>,
}

/// Runs `exp` into `exp.out()` (locked), then, unless a shard was asked for, validates
/// and renders ([`finish`]).
///
/// # Errors
/// An output directory optbench may not write to, a record that does not belong, an
/// invalid setting, a file that cannot be written.
pub fn run(registry: &Registry, exp: &Experiment, options: &RunOptions) -> Result<RunOutcome> {
    let lock = DirLock::acquire(exp.out())?;
    let (owned, summary) = runs(exp, options, &lock)?;
    let notes = summary.notice.iter().cloned().collect();
    let finished = match options.shard {
        Some(_) => None,
        None => Some(finish(registry, exp, &summary.records, options.threads)?),
    };
    claim::finish(&owned)?;
    Ok(RunOutcome {
        summary,
        finished,
        notes,
    })
}

/// The runs of `exp` alone, into `exp.out()` (locked, under the same write rule as
/// [`run`]), without the validation and the report: what a shard does, and what a caller
/// that only wants the records asks for ([`finish`] or `optbench validate DIR` completes
/// the directory later).
///
/// # Errors
/// As [`run`].
pub fn run_records(exp: &Experiment, options: &RunOptions) -> Result<RunSummary> {
    let lock = DirLock::acquire(exp.out())?;
    let (owned, summary) = runs(exp, options, &lock)?;
    claim::finish(&owned)?;
    Ok(summary)
}

/// The one way into the runner: under the directory's lock (taken first: it writes
/// nothing), the rule of what may be written to (see `optbench_store::claim`), then the
/// runs. `--fresh` keeps the input copies the new run reads (rerunning
/// `OUT/experiment.toml`).
fn runs(
    exp: &Experiment,
    options: &RunOptions,
    lock: &DirLock,
) -> Result<(optbench_store::manifest::Owned, RunSummary)> {
    let keep: Vec<&Path> = exp.inputs().iter().map(|f| f.path.as_path()).collect();
    let owned = claim::claim(exp.out(), "run", options.fresh, &keep)?;
    let summary = Runner::from(options.clone()).run_locked(exp, lock)?;
    Ok((owned, summary))
}

/// The last step of run, merge and validate: the validation stage on the finished set
/// (what is stale or missing in `validation.jsonl`), then the report.
///
/// # Errors
/// As [`crate::validate::update`] and [`render`].
pub fn finish(
    registry: &Registry,
    exp: &Experiment,
    records: &[RunRecord],
    threads: Option<usize>,
) -> Result<Finished> {
    let mut notes: Vec<String> = missing_note(exp.run_count(), records.len())
        .into_iter()
        .collect();
    let settings = exp.report().validation();
    refuse_refuted(exp, records, threads)?;
    let validation =
        crate::validate::update(exp.out(), exp.problems(), records, &settings, threads)?;
    notes.extend(validation.notes.iter().cloned());
    let report = render(registry, exp.out(), records, &validation.set, exp.report())?;
    notes.extend(report.warnings.iter().map(|w| format!("warning: {w}")));
    Ok(Finished {
        validation,
        report,
        notes,
    })
}

/// An error naming `results.jsonl` and the line of the first record whose `best_f` the
/// problem does not give at its `best_x` ([`crate::validate::refuted`]), if any.
fn refuse_refuted(exp: &Experiment, records: &[RunRecord], threads: Option<usize>) -> Result<()> {
    let Some(wrong) = crate::validate::refuted(exp.problems(), records, threads)?
        .into_iter()
        .next()
    else {
        return Ok(());
    };
    let path = ResultsDir::new(exp.out()).results();
    let (numbered, _) = optbench_store::io::read_numbered(&path)?;
    let line = numbered
        .iter()
        .rev()
        .find(|(_, r)| r.key() == wrong.key)
        .map_or(0, |(l, _)| *l);
    let (_, problem, optimizer, rep) = &wrong.key;
    Err(optbench_store::Error::Results {
        path,
        line,
        message: format!(
            "{} (problem `{problem}`, optimizer `{optimizer}`, rep {rep}): the line was edited \
             or damaged; delete the line (`--resume` then repeats the run)",
            wrong.message
        ),
    }
    .into())
}

/// Renders the report of `records` into `dir` with the sections and outputs `registry`
/// brings for their problems (and those `settings.sections` asks for).
///
/// # Errors
/// A section `settings` asks for that is not registered; as [`optbench_report::render`].
pub fn render(
    registry: &Registry,
    dir: &Path,
    records: &[RunRecord],
    validation: &ValidationSet,
    settings: &ReportSettings,
) -> Result<Rendered> {
    let problems = records.iter().map(|r| r.problem.as_str());
    let extensions = registry.report_extensions(problems, &settings.sections)?;
    Ok(optbench_report::render(
        dir,
        records,
        validation,
        settings,
        &extensions,
    )?)
}

/// `optbench validate DIR`: rebuilds the experiment from `dir/experiment.toml` (its
/// plugins must be in `registry`; the inputs are the copies in `dir/inputs/`), brings the
/// stored validation up to date and renders the report.
///
/// # Errors
/// The directory is locked by another process, its experiment or records do not load.
pub fn validate(registry: &Registry, dir: &Path, threads: Option<usize>) -> Result<Finished> {
    let _lock = DirLock::acquire(dir)?;
    let layout = ResultsDir::new(dir);
    let exp = Experiment::load(&layout.experiment(), registry)?.with_out(dir);
    let owned = claim::claim(dir, "validate", false, &[])?;
    let grid = exp.grid();
    let (records, mut notes) = checked_records(dir, grid)?;
    let session = optbench_store::provenance::Session::begin(
        "validate",
        None,
        threads.unwrap_or(1),
        &registry.producer("optbench"),
    );
    if let Some(reason) = optbench_store::provenance::Provenance::rebuild(dir, session)? {
        notes.push(format!(
            "warning: {}: was damaged ({reason}); rebuilt, marked `rebuilt`: the sessions \
             that wrote the records are unknown",
            ResultsDir::new(dir).provenance().display()
        ));
    }
    grid.write(dir)?;
    let mut done = finish(registry, &exp, &records, threads)?;
    claim::finish(&owned)?;
    notes.append(&mut done.notes);
    done.notes = notes;
    Ok(done)
}

/// `optbench report DIR`: renders `dir` from its files alone (experiment.toml for the
/// settings, grid.json to check every record, results.jsonl, validation.jsonl); builds no
/// plugin and runs no plugin code. `problems` (labels as in `results.jsonl`) are shown
/// in per-problem detail besides those of `[report] problems` (see
/// [`ReportSettings::problems`]).
///
/// # Errors
/// The directory is locked, a file is missing or malformed, no record belongs, one of
/// `problems` is not a problem of the results.
pub fn report(
    registry: &Registry,
    dir: &Path,
    problems: &[String],
) -> Result<(Rendered, Vec<String>)> {
    let _lock = DirLock::acquire(dir)?;
    let mut notes = Vec::new();
    // Refuses a directory that is not optbench's (naming a file it did not write).
    let owned = claim::open(dir)?;
    match Marker::read(dir) {
        Some(Marker::Writing(command)) if command == "merge" => {
            return Err(optbench_store::Error::invalid(
                dir,
                "an interrupted `merge` left it incomplete (its validation and report may be \
                 partial); merge the shards again into a new directory",
            )
            .into());
        }
        Some(Marker::Writing(command)) => notes.push(format!(
            "warning: an interrupted `{command}` wrote this directory last; the report covers \
             what it finished (`optbench run FILE --resume` or `optbench validate DIR` completes it)"
        )),
        _ => {}
    }
    let layout = ResultsDir::new(dir);
    let path = layout.experiment();
    let file = ExperimentFile::read(&path)?;
    let name = file.name.clone().unwrap_or_else(|| "experiment".to_owned());
    let mut settings = file.report_settings(&name).map_err(|e| e.in_file(&path))?;
    for p in problems {
        if !settings.problems.contains(p) {
            settings.problems.push(p.clone());
        }
    }
    let grid = Grid::read(dir)?;
    let (records, mut checked) = checked_records(dir, &grid)?;
    notes.append(&mut checked);
    notes.extend(missing_note(grid.run_count(), records.len()));
    let validation = optbench_store::validation::read(&layout.validation())?;
    notes.extend(validation.notes.iter().map(|n| format!("warning: {n}")));
    let rendered = render(registry, dir, &records, &validation, &settings)?;
    owned.close()?;
    notes.extend(rendered.warnings.iter().map(|w| format!("warning: {w}")));
    Ok((rendered, notes))
}

/// `optbench merge DIR... --out DIR`: the shards merged into `out`, validated and
/// rendered.
///
/// # Errors
/// No input; `out` among the inputs; an input of another experiment, with a record that
/// does not belong, or locked by a running process; a run in two inputs; missing runs
/// unless `allow_partial`; a file that cannot be read or written; and as [`finish`].
pub fn merge(
    registry: &Registry,
    dirs: &[PathBuf],
    out: &Path,
    allow_partial: bool,
    producer: &Producer,
) -> Result<(Merged, Finished)> {
    let merged = crate::merge::merge(dirs, out, registry, allow_partial, producer)?;
    let finished = finish(registry, &merged.experiment, &merged.records, None)?;
    claim::finish(&merged.owned)?;
    Ok((merged, finished))
}

/// The records of `dir/results.jsonl` that belong to `grid` (every line checked, see
/// [`optbench_store::grid`]), in the grid's order, with the notice of a torn last line;
/// an error when it holds none.
fn checked_records(dir: &Path, grid: &Grid) -> Result<(Vec<RunRecord>, Vec<String>)> {
    let results = ResultsDir::new(dir).results();
    optbench_store::manifest::remove_stale_temporaries(dir);
    let checked = optbench_store::grid::read_checked(&results, grid)?;
    let notes = checked.torn_notice().into_iter().collect();
    let mut records = checked.into_records();
    if records.is_empty() {
        return Err(Error::results(results, ResultsError::NothingToReport));
    }
    grid.sort(&mut records);
    Ok((records, notes))
}

/// The note that `have` of a grid's `all` runs are there, when some are missing.
fn missing_note(all: usize, have: usize) -> Option<String> {
    let missing = all.saturating_sub(have);
    (missing > 0).then(|| {
        format!(
            "note: {missing} of the grid's {all} runs are not in the results; the report covers the others"
        )
    })
}
