//! The validation stage: what the report shows that needs plugin code, computed once
//! after the runs and stored, so that the report is a pure function of files.
//!
//! ```text
//! runs -> results.jsonl -> [validate] -> validation.jsonl -> [report: reads files only]
//! ```
//!
//! On the finished records, [`run`] computes in parallel (rayon), each item under the
//! same panic isolation as a run ([`crate::runner::catch`]):
//! - per problem, a [`ProblemInfo`] (dimension, variable names, known optimum, the ids of
//!   its downstream checks): what the report needs to know without building the problem;
//! - per (view, problem, optimiser), of the best run of that optimiser on that problem in
//!   that view (its finished run with the lowest final value, the lowest rep on ties;
//!   every view of the experiment is validated; without `[[views]]` the view is `""`):
//!   - the one-at-a-time [sweep](crate::sweep) around its best point, full range and
//!     zoomed, with a verdict per variable (skipped above `sweep_max_dim` variables);
//!   - each downstream check of the problem ([`Problem::downstream_checks`]: path
//!     planning tracks with two controller laws) on that point (its verdict, metrics and
//!     time series), stored with the check's id;
//!   - the problem's figure of that point.
//!
//! A check that fails or panics is stored as [`Outcome::Failed`] with its message: the
//! report shows it as a line and goes on.
//!
//! # The file
//! `validation.jsonl` holds one [`Entry`] per line (tagged by `kind`). Each check names
//! the run whose point it examined ([`Source`]: view, optimiser, rep, seed, point) and the key
//! of the settings it depends on ([`ValidationSettings`]; the sweep grid and window key
//! the sweeps, nothing keys downstream checks and figures but their point). The settings
//! are not part of the experiment's identity: changing them changes no record.
//!
//! JSON lines rather than one JSON document, because [`update`] appends each check as
//! it finishes (a downstream check can take seconds): an interrupted validation keeps
//! what it computed, and the next [`update`] reuses every stored check whose source and
//! settings key still match and computes only the rest. When all are done it rewrites
//! the file atomically in a canonical order (problems in the experiment's order, then
//! views by name, optimisers by label), so the file's bytes depend only on the records and settings,
//! never on the thread count or the order checks finish. [`read`] is lenient: a line
//! that does not parse is a note, not an error.
//!
//! # Staleness
//! The report compares each stored check with the current records and settings: a check
//! computed with other settings, or on another point (the best run changed, e.g. after a
//! resume that added runs), is rendered and marked stale; so is one whose result does not
//! follow from what it stores (a sweep verdict or minimum that does not match its curves,
//! a downstream verdict whose `passed` contradicts its failures: edited by hand); a
//! missing one is a line. `optbench run FILE --resume` and `optbench validate DIR`
//! recompute exactly those.

pub use optbench_store::best::{best_run, final_value};
pub use optbench_store::layout::VALIDATION_FILE as FILE;
pub use optbench_store::validation::{
    Check, Entry, Kind, Outcome, ProblemInfo, Source, ValidationSet, ValidationSettings, read,
};

use crate::error::{CommandLineError, Error, Result};
use crate::registry::BuiltProblem;
use crate::runner::catch;
use crate::sweep::{agree, reevaluated, sweep};
use optbench_core::{Problem, ProblemExt};
use optbench_store::io::{ResultsWriter, to_jsonl, write_atomic};
use optbench_store::record::{RunKey, RunRecord};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Mutex;

/// What [`update`] did.
#[derive(Debug, Clone)]
pub struct Updated {
    /// The validation now stored.
    pub set: ValidationSet,
    /// Checks computed now.
    pub computed: usize,
    /// Checks reused from the file (their source and settings still match).
    pub reused: usize,
    /// What the user should read: each stored sweep the problem did not confirm (see
    /// [`crate::sweep::reevaluated`]), with the file and line it was read from; it was
    /// recomputed.
    pub notes: Vec<String>,
    /// The stored sweeps the problem did not confirm: (view, problem, optimiser) and why.
    unconfirmed: Vec<(SweepKey, String)>,
}

/// One check to make: its kind, problem and the run whose best point it examines (and
/// for a downstream check, the id of the problem's check; empty otherwise).
struct Task<'a> {
    kind: Kind,
    problem: &'a BuiltProblem,
    run: &'a RunRecord,
    check: &'a str,
}

/// Computes the validation of `records` of the experiment's `problems` (records of other
/// problems are ignored), on `threads` worker threads (default: one per core).
///
/// # Errors
/// Only if the thread pool cannot be built; a failing check is an [`Outcome::Failed`].
///
/// ```
/// use optbench::validate::{self, Outcome, ValidationSettings};
/// # let problem = optbench::Registry::default().problem(&"sphere?dim=2".parse()?)?;
/// # let mut record: optbench::record::RunRecord = serde_json::from_str(r#"{"problem":"sphere?dim=2",
/// #   "problem_params":{},"optimizer":"random","params":{},"rep":0,"seed":1,"status":"ok",
/// #   "stop":"budget","best_f":0.0,"best_x":[0.0,0.0],"evaluations":1,"iterations":1,
/// #   "nonfinite":0,"optimum":0.0,"trace":[],"seconds":0.0}"#).unwrap();
/// let set = validate::run(&[problem], &[record], &ValidationSettings::default(), Some(1))?;
/// assert_eq!(set.problems[0].dim, 2);
/// assert!(matches!(&set.sweeps[0].outcome, Outcome::Done(s) if s.validated()));
/// # Ok::<(), optbench::Error>(())
/// ```
pub fn run(
    problems: &[BuiltProblem],
    records: &[RunRecord],
    settings: &ValidationSettings,
    threads: Option<usize>,
) -> Result<ValidationSet> {
    let done = compute(
        problems,
        records,
        settings,
        threads,
        &ValidationSet::default(),
        |_| Ok(()),
    )?;
    Ok(done.set)
}

/// Brings `dir/validation.jsonl` up to date with `records` and `settings`: reuses every
/// stored check that still matches, computes the others (appending each to the file as
/// it finishes), then rewrites the file atomically in its canonical order.
///
/// # Errors
/// The file cannot be read or written (naming it), or the thread pool cannot be built.
pub fn update(
    dir: &Path,
    problems: &[BuiltProblem],
    records: &[RunRecord],
    settings: &ValidationSettings,
    threads: Option<usize>,
) -> Result<Updated> {
    let path = dir.join(FILE);
    let previous = read(&path)?;
    // The line each stored sweep was read from (the last of its key), for the notes.
    let at = optbench_store::validation::sweep_lines(&path)?;
    let log = Mutex::new(ResultsWriter::append(&path)?);
    let mut done = compute(problems, records, settings, threads, &previous, |entry| {
        Ok(log.lock().unwrap_or_else(|e| e.into_inner()).write(entry)?)
    })?;
    done.notes = std::mem::take(&mut done.unconfirmed)
        .into_iter()
        .map(|(key, why)| {
            let line = at.get(&key).map_or_else(String::new, |l| format!(":{l}"));
            let (view, problem, optimizer) = key;
            let view = if view.is_empty() {
                String::new()
            } else {
                format!(" in view `{view}`")
            };
            format!(
                "warning: {}{line}: the stored sweep of `{optimizer}` on `{problem}`{view} is \
                 not what the problem gives ({why}): edited or damaged; recomputed",
                path.display()
            )
        })
        .collect();
    write_atomic(&path, &to_jsonl(&done.set.entries())?)?;
    Ok(done)
}

/// The checks `records` call for, in canonical order: per problem (in `problems`' order)
/// and view (by name), the sweeps of the best run of each optimiser (by label), then
/// their downstream checks (in the problem's order), then their figures.
fn plan<'a>(
    problems: &'a [BuiltProblem],
    infos: &'a [Option<ProblemInfo>],
    records: &'a [RunRecord],
    settings: &ValidationSettings,
) -> Vec<Task<'a>> {
    let mut tasks = Vec::new();
    for (problem, info) in problems.iter().zip(infos) {
        let by_view = best_runs(problem, records);
        let checks = info.as_ref().map_or(&[][..], |i| &i.downstream[..]);
        let task = |kind, run| Task {
            kind,
            problem,
            run,
            check: "",
        };
        for bests in by_view.values() {
            if settings.sweeps {
                tasks.extend(bests.iter().map(|&run| task(Kind::Sweep, run)));
            }
            if settings.downstream {
                for &run in bests {
                    tasks.extend(checks.iter().map(|check| Task {
                        check,
                        ..task(Kind::Downstream, run)
                    }));
                }
            }
            tasks.extend(bests.iter().map(|&run| task(Kind::Figure, run)));
        }
    }
    tasks
}

/// The best run with a point of each optimiser on `problem`, per view (by name), the
/// optimisers by label: the runs whose points the validation examines.
fn best_runs<'a>(
    problem: &BuiltProblem,
    records: &'a [RunRecord],
) -> BTreeMap<&'a str, Vec<&'a RunRecord>> {
    let mut cells: BTreeMap<(&str, &str), Vec<&RunRecord>> = BTreeMap::new();
    for r in records.iter().filter(|r| r.problem == problem.label) {
        cells
            .entry((r.view_name(), &r.optimizer))
            .or_default()
            .push(r);
    }
    let mut by_view: BTreeMap<&str, Vec<&RunRecord>> = BTreeMap::new();
    for ((view, _), runs) in cells {
        if let Some(best) = best_run(runs).filter(|r| !r.best_x.is_empty()) {
            by_view.entry(view).or_default().push(best);
        }
    }
    by_view
}

/// A record whose `best_f` the problem does not give at its `best_x`.
#[derive(Debug, Clone)]
pub struct Refuted {
    /// The run.
    pub key: RunKey,
    /// What differs, in words.
    pub message: String,
}

/// Evaluates the problem at the point of every run the validation examines (the best run
/// of each optimiser on each problem in each view) and returns the runs whose `best_f`
/// does not [`agree`] with it: a best value lowered by hand (with its trace) is found
/// here, before anything is validated around it. One evaluation per best run, in
/// parallel, each under the runs' panic isolation (a panic is a refutation).
///
/// # Errors
/// Only if the thread pool cannot be built.
pub fn refuted(
    problems: &[BuiltProblem],
    records: &[RunRecord],
    threads: Option<usize>,
) -> Result<Vec<Refuted>> {
    // A two-objective run's `best_f` is its archive's indicator, which no single point
    // gives: it is not re-evaluated (its trace and front are the record's own).
    let runs: Vec<(&BuiltProblem, &RunRecord)> = problems
        .iter()
        .flat_map(|p| {
            best_runs(p, records)
                .into_values()
                .flatten()
                .map(move |r| (p, r))
        })
        .filter(|(_, r)| {
            r.form
                .as_ref()
                .is_none_or(|f| f.score != optbench_store::record::Score::HypervolumeGap)
        })
        .collect();
    let wrong = pool(threads)?.install(|| {
        runs.par_iter()
            .filter_map(|&(p, r)| {
                let f = catch(|| p.problem.evaluate_finite(&r.best_x));
                let message = match (f, r.best_f) {
                    (Ok(f), Some(best)) if agree(f, best) => return None,
                    (Ok(f), best) => format!(
                        "`best_f` = {} but the problem gives f(best_x) = {f} (allowed: \
                         within 1e-9 * max(1, |f|))",
                        best.map_or_else(|| "null".to_owned(), |b| b.to_string())
                    ),
                    (Err(m), _) => format!("evaluating f(best_x) panicked: {m}"),
                };
                Some(Refuted {
                    key: r.key(),
                    message,
                })
            })
            .collect()
    });
    Ok(wrong)
}

/// The information on a problem (plugin code, so caught).
fn info(problem: &BuiltProblem) -> Option<ProblemInfo> {
    let p = problem.problem.as_ref();
    catch(|| ProblemInfo {
        problem: problem.label.clone(),
        dim: p.bounds().dim(),
        variables: p.variable_names(),
        optimum: p.optimum(),
        downstream: p
            .downstream_checks()
            .iter()
            .map(|c| c.id().to_owned())
            .collect(),
    })
    .ok()
}

/// Plans, reuses what `previous` holds, computes the rest in parallel (passing each new
/// entry to `log` as it finishes) and assembles the set in canonical order.
fn compute(
    problems: &[BuiltProblem],
    records: &[RunRecord],
    settings: &ValidationSettings,
    threads: Option<usize>,
    previous: &ValidationSet,
    log: impl Fn(&Entry) -> Result<()> + Sync,
) -> Result<Updated> {
    let infos: Vec<Option<ProblemInfo>> = problems.iter().map(info).collect();
    let tasks = plan(problems, &infos, records, settings);
    let unconfirmed_sweeps: Mutex<Vec<(SweepKey, String)>> = Mutex::new(Vec::new());
    let stored = |t: &Task<'_>| -> Option<Entry> {
        let (view, label, optimizer) = (
            t.run.view_name(),
            t.problem.label.as_str(),
            t.run.optimizer.as_str(),
        );
        let key = settings.key(t.kind);
        // Reused: computed with these settings on this run's point, and its result
        // follows from what it stores (an edited verdict is recomputed).
        match t.kind {
            Kind::Sweep => previous
                .sweep(view, label, optimizer)
                .filter(|c| c.stale(&key, t.run).is_none() && c.edited(settings).is_none())
                .filter(|c| match unconfirmed(t.problem, c, settings) {
                    None => true,
                    Some(why) => {
                        let at = (view.to_owned(), label.to_owned(), optimizer.to_owned());
                        lock(&unconfirmed_sweeps).push((at, why));
                        false
                    }
                })
                .map(|c| Entry::Sweep(c.clone())),
            Kind::Downstream => previous
                .downstream_of(view, label, optimizer, t.check)
                .filter(|c| c.stale(&key, t.run).is_none() && c.edited(settings).is_none())
                .map(|c| Entry::Downstream(c.clone())),
            Kind::Figure => previous
                .figure_of(view, label, optimizer)
                .filter(|c| c.stale(&key, t.run).is_none() && c.edited(settings).is_none())
                .map(|c| Entry::Figure(c.clone())),
        }
    };
    let pool = pool(threads)?;
    let first_error: Mutex<Option<Error>> = Mutex::new(None);
    let entries: Vec<(Entry, bool)> = pool.install(|| {
        tasks
            .par_iter()
            .map(|t| match stored(t) {
                Some(e) => (e, false),
                None => {
                    let e = check(t, settings);
                    if let Err(err) = log(&e) {
                        first_error
                            .lock()
                            .unwrap_or_else(|e| e.into_inner())
                            .get_or_insert(err);
                    }
                    (e, true)
                }
            })
            .collect()
    });
    if let Some(e) = first_error.into_inner().unwrap_or_else(|e| e.into_inner()) {
        return Err(e);
    }
    let computed = entries.iter().filter(|e| e.1).count();
    let reused = tasks.len() - computed;
    let mut set = ValidationSet::default();
    for info in infos.into_iter().flatten() {
        set.insert(Entry::Problem(info));
    }
    for (e, _) in entries {
        set.insert(e);
    }
    let mut unconfirmed = unconfirmed_sweeps
        .into_inner()
        .unwrap_or_else(|e| e.into_inner());
    unconfirmed.sort();
    Ok(Updated {
        reused,
        computed,
        set,
        notes: Vec::new(),
        unconfirmed,
    })
}

/// A sweep's (view, problem, optimiser).
type SweepKey = (String, String, String);

/// The mutex's value, even if a thread panicked while holding it.
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|e| e.into_inner())
}

/// Why the problem does not confirm a stored sweep ([`reevaluated`]: its grid and a
/// sample of every curve evaluated again), if it does not; a panic of the problem is a
/// reason too. Skipped and failed sweeps are not re-evaluated.
fn unconfirmed(
    problem: &BuiltProblem,
    c: &Check<crate::sweep::Sweep>,
    settings: &ValidationSettings,
) -> Option<String> {
    let Outcome::Done(s) = &c.outcome else {
        return None;
    };
    match catch(|| reevaluated(problem.problem.as_ref(), s, &settings.sweep)) {
        Ok(why) => why,
        Err(m) => Some(format!("re-evaluating it panicked: {m}")),
    }
}

/// Makes one check, catching the plugin's panics into the outcome.
fn check(t: &Task<'_>, settings: &ValidationSettings) -> Entry {
    let p: &dyn Problem = t.problem.problem.as_ref();
    let x = &t.run.best_x;
    let key = settings.key(t.kind);
    match t.kind {
        Kind::Sweep => {
            let outcome = if x.len() > settings.sweep_max_dim {
                Outcome::Skipped(format!(
                    "{} variables > sweep_max_dim = {}",
                    x.len(),
                    settings.sweep_max_dim
                ))
            } else {
                match catch(|| sweep(p, x, &settings.sweep)) {
                    Ok(Ok(s)) => Outcome::Done(s),
                    Ok(Err(e)) => Outcome::Failed(e.to_string()),
                    Err(m) => panicked(m),
                }
            };
            Entry::Sweep(t.made(key, outcome))
        }
        Kind::Downstream => {
            let checked = catch(|| {
                let checks = p.downstream_checks();
                checks
                    .iter()
                    .find(|c| c.id() == t.check)
                    .map(|c| c.check(x))
            });
            let outcome = match checked {
                Ok(Some(Ok(v))) => Outcome::Done(v),
                Ok(Some(Err(e))) => Outcome::Failed(e.to_string()),
                Ok(None) => {
                    Outcome::Skipped(format!("the problem has no downstream check `{}`", t.check))
                }
                Err(m) => panicked(m),
            };
            Entry::Downstream(t.made(key, outcome))
        }
        Kind::Figure => {
            let outcome = catch(|| p.figure(x)).map_or_else(panicked, Outcome::Done);
            Entry::Figure(t.made(key, outcome))
        }
    }
}

/// The outcome of a check that panicked.
fn panicked<T>(m: crate::runner::Panicked) -> Outcome<T> {
    Outcome::Failed(format!("panicked: {m}"))
}

impl Task<'_> {
    /// The stored form of this task's outcome.
    fn made<T>(&self, settings: String, outcome: Outcome<T>) -> Check<T> {
        Check {
            problem: self.problem.label.clone(),
            check: self.check.to_owned(),
            source: Source::of(self.run),
            settings,
            outcome,
        }
    }
}

/// A rayon pool of `threads` workers (default: one per core).
fn pool(threads: Option<usize>) -> Result<rayon::ThreadPool> {
    let mut b = rayon::ThreadPoolBuilder::new();
    if let Some(n) = threads {
        b = b.num_threads(n);
    }
    b.build()
        .map_err(|e| CommandLineError::ThreadPool(e).into())
}
