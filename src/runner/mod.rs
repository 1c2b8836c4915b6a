//! The seeded parallel runner: one run per (problem, optimiser, repetition).
//!
//! Runs execute in parallel on a rayon pool; each run's result depends only on its seed
//! (derived by [`derive_seed`]), never on the thread count or the order runs finish.
//! Each finished run is appended to `results.jsonl` as one complete line; `--resume`
//! skips the runs a previous, interrupted invocation already wrote (after checking that
//! each belongs, see [`optbench_store::grid`]). One process at a time writes into an output
//! directory ([`optbench_store::lock`]); [`RunOptions::shard`] runs a share of the grid
//! ([`crate::shard`]).

mod drive;
mod form;
mod options;
mod panic;

pub use drive::{RunError, RunTally, drive, drive_keeping};
pub use optbench_store::hash::derive_seed;
pub use options::{RunOptions, ThreadClamp, Threads};
pub use panic::{Panicked, catch};

use crate::error::{CommandLineError, Error, Result, ResultsError};
use crate::experiment::{Experiment, View};
use crate::observe::{Fanout, Observer, RunInfo};
use crate::registry::{BuiltOptimizer, BuiltProblem};
use optbench_core::run::{Deadline, RunStart};
use optbench_core::{Measure, Problem};
use optbench_store::grid::{Checked, read_checked};
use optbench_store::io::{ResultsWriter, read_numbered, to_jsonl, write_atomic};
use optbench_store::lock::DirLock;
use optbench_store::provenance::{Provenance, Session};
use optbench_store::record::{DownstreamRecord, FormRecord, RunKey, RunRecord, Status, Stop};
use rayon::prelude::*;
use std::collections::{BTreeMap, HashSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::Mutex;
use std::time::Instant;

/// The most worker threads a run uses, whatever [`RunOptions::threads`] asks: runs are
/// CPU-bound, so more threads than cores only cost memory (a stack each).
pub const MAX_THREADS: usize = 256;

/// Runs an experiment with its [`RunOptions`]; reached only through the pipeline
/// ([`crate::pipeline::run`], [`crate::pipeline::run_records`]), which applies the rule of
/// what may be written to first.
#[derive(Debug, Clone, Default)]
#[must_use]
pub(crate) struct Runner {
    options: RunOptions,
}

impl From<RunOptions> for Runner {
    fn from(options: RunOptions) -> Self {
        Runner { options }
    }
}

/// What the runs of an experiment did ([`crate::pipeline::run_records`]).
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// The output directory.
    pub out: PathBuf,
    /// Runs already present (resumed) and skipped.
    pub skipped: usize,
    /// Runs executed now.
    pub executed: usize,
    /// Of those, runs that failed.
    pub failed: usize,
    /// Of those, runs whose earlier record (failed by a resource limit that is now
    /// raised) was dropped to run them again.
    pub retried: usize,
    /// Every record of the experiment (old and new), in a canonical order.
    pub records: Vec<RunRecord>,
    /// The one-line notice of a torn last line that was dropped, if any.
    pub notice: Option<String>,
}

impl RunSummary {
    /// Whether a run of the experiment failed (of every record, old and new).
    pub fn any_failed(&self) -> bool {
        self.records.iter().any(|r| r.status == Status::Failed)
    }

    /// Of every record, the runs that failed by a resource limit (the memory limit
    /// `OPTBENCH_MAX_RUN_MEMORY` or the time limit [`RunOptions::max_run_seconds`]): a
    /// resume with the limit raised runs them again.
    pub fn failed_by_limit(&self) -> usize {
        self.records
            .iter()
            .filter(|r| r.status == Status::Failed && r.limit.is_some())
            .count()
    }
}

/// One run to execute.
struct Job<'a> {
    view: &'a View,
    problem: &'a BuiltProblem,
    optimizer: &'a BuiltOptimizer,
    rep: u32,
}

impl Job<'_> {
    /// The run's key, as its record's.
    fn key(&self) -> RunKey {
        (
            self.view.name.clone(),
            self.problem.label.clone(),
            self.optimizer.label.clone(),
            self.rep,
        )
    }
}

impl Runner {
    /// Runs every (problem, optimiser, repetition) of `exp` (of the shard, if one is set)
    /// not already done, writing `experiment.toml` (the resolved experiment),
    /// `inputs/`, `results.jsonl` and `provenance.json` into `exp.out()`, which `lock` must
    /// hold. Records already there are checked with [`optbench_store::grid::read_checked`].
    pub(crate) fn run_locked(&self, exp: &Experiment, lock: &DirLock) -> Result<RunSummary> {
        let out = exp.out().to_path_buf();
        if lock.dir() != out {
            let held = lock.dir().to_path_buf();
            return Err(Error::results(out, ResultsError::OtherLock { held }));
        }
        let results = out.join(optbench_store::layout::RESULTS_FILE);
        let previous = self.previous_records(&results, exp)?;
        let notice = previous.torn_notice();
        let (previous, retried) = self.retry_raised(exp, previous.into_records());
        if notice.is_some() || retried > 0 {
            // Drop the torn last line of an interrupted write, and the records of the
            // runs to retry, before appending.
            write_atomic(&results, &to_jsonl(&previous)?)?;
        }
        exp.store(&out)?;
        // What the experiment says of its plugins, asked with its files written: the
        // experiment layer is entered once.
        let plugins = exp.plugin_provenance();
        let external: Vec<&str> = exp.file().plugins.keys().map(String::as_str).collect();
        let mut provenance = if self.options.fresh {
            Provenance::default()
        } else {
            Provenance::read(&out)?
        };

        let done: HashSet<_> = previous.iter().map(RunRecord::key).collect();
        // The jobs are a lazy walk over the grid, never all built up front.
        let pending = || self.pending(exp, &done);
        let total = pending().count();
        let pool = {
            let mut b = rayon::ThreadPoolBuilder::new();
            if let Some(n) = self.options.threads {
                b = b.num_threads(n.min(total).clamp(1, MAX_THREADS));
            }
            b.build().map_err(CommandLineError::ThreadPool)?
        };
        let mut session = Session::begin(
            "run",
            self.options.shard.map(|s| s.to_string()),
            pool.current_num_threads(),
            &self.options.producer,
        );
        session.plugins = plugins;
        session.producer = crate::plugin::producer_line(&session.producer, &external);
        let bar = crate::progress::bar(total as u64, self.options.progress);
        let sink = Arc::new(ResultsSink {
            writer: Mutex::new(ResultsWriter::append(&results)?),
            error: Mutex::new(None),
            records: Mutex::new(Vec::new()),
        });
        // The framework's observers first (the record is on disk before anyone else
        // hears of it), then the user's.
        let mut observers: Vec<Arc<dyn Observer>> = vec![
            sink.clone(),
            Arc::new(crate::progress::RunsBar(bar.clone())),
        ];
        observers.extend(self.options.observers.iter().cloned());
        pool.install(|| {
            pending().par_bridge().for_each(|job| {
                execute(
                    exp,
                    &job,
                    Fanout(&observers),
                    !self.options.observers.is_empty(),
                    self.options.max_run_seconds,
                );
            });
        });
        bar.finish_and_clear();
        drop(observers);
        let sink = Arc::into_inner(sink)
            .ok_or_else(|| Error::results(&out, ResultsError::ObserverInUse))?;
        if let Some(e) = sink.error.into_inner().unwrap_or_else(|e| e.into_inner()) {
            return Err(e.into());
        }
        let fresh = sink.records.into_inner().unwrap_or_else(|e| e.into_inner());
        let failed = fresh.iter().filter(|r| r.status == Status::Failed).count();
        let executed = fresh.len();
        session.finish(executed);
        provenance.entries.push(session);
        provenance.write(&out)?;
        let mut records = previous;
        let skipped = records.len();
        records.extend(fresh);
        sort_records(&mut records, exp);
        Ok(RunSummary {
            out,
            skipped,
            executed,
            failed,
            retried,
            records,
            notice,
        })
    }

    /// `records` without the failed runs this invocation runs again, and their number:
    /// those failed by a resource limit ([`Limit`](optbench_store::record::Limit)) that is now raised (a memory limit
    /// below `OPTBENCH_MAX_RUN_MEMORY`, a time limit below `max_run_seconds` or none), of
    /// this invocation's share of the grid.
    fn retry_raised(&self, exp: &Experiment, records: Vec<RunRecord>) -> (Vec<RunRecord>, usize) {
        let memory = optbench_core::limits::RunLimits::from_env()
            .unwrap_or_default()
            .max_memory();
        let seconds = self.options.max_run_seconds;
        let raised = |r: &RunRecord| {
            r.status == Status::Failed && r.limit.is_some_and(|l| l.raised(memory, seconds))
        };
        if !records.iter().any(raised) {
            return (records, 0);
        }
        let (candidates, kept): (Vec<RunRecord>, Vec<RunRecord>) =
            records.into_iter().partition(|r| raised(r));
        // Only the runs of this shard are run again; the others stay as they are.
        let done: HashSet<RunKey> = kept.iter().map(RunRecord::key).collect();
        let wanted: HashSet<RunKey> = candidates.iter().map(RunRecord::key).collect();
        let owned: HashSet<RunKey> = self
            .pending(exp, &done)
            .map(|j| j.key())
            .filter(|k| wanted.contains(k))
            .collect();
        let mut records = kept;
        let mut retried = 0;
        for r in candidates {
            if owned.contains(&r.key()) {
                retried += 1;
            } else {
                records.push(r);
            }
        }
        (records, retried)
    }

    /// The runs to execute, walked lazily: the shard's cells (all without a shard) not in
    /// `done`. A cell's shard index is its position in [`crate::shard::stable_order`]
    /// (labels sorted, then rep), computed from the labels' ranks without listing the grid.
    fn pending<'a>(
        &self,
        exp: &'a Experiment,
        done: &'a HashSet<RunKey>,
    ) -> impl Iterator<Item = Job<'a>> + Send + 'a {
        let rank_p = sorted_ranks(exp.problems().iter().map(|p| p.label.as_str()));
        // Each view's first index: the views sorted by name, each of P x O_v x R cells.
        let cells =
            |v: &View| exp.problems().len() * v.optimizers.len() * exp.repetitions() as usize;
        let ranks_v = sorted_ranks(exp.views().iter().map(|v| v.name.as_str()));
        let offsets: Vec<usize> = ranks_v
            .iter()
            .map(|&r| {
                let before = exp.views().iter().zip(&ranks_v).filter(|&(_, &q)| q < r);
                before.map(|(v, _)| cells(v)).sum()
            })
            .collect();
        let reps = exp.repetitions() as usize;
        let shard = self.options.shard;
        exp.views()
            .iter()
            .zip(offsets)
            .flat_map(move |(view, offset)| {
                let rank_o = sorted_ranks(
                    view.optimizers
                        .iter()
                        .filter_map(|&i| exp.optimizers().get(i))
                        .map(|o| o.label.as_str()),
                );
                let n_o = rank_o.len();
                exp.problems()
                    .iter()
                    .zip(rank_p.clone())
                    .flat_map(move |(p, rp)| {
                        view.optimizers
                            .iter()
                            .filter_map(|&i| exp.optimizers().get(i))
                            .zip(rank_o.clone())
                            .flat_map(move |(o, ro)| {
                                (0..exp.repetitions()).map(move |rep| {
                                    let index = offset + (rp * n_o + ro) * reps + rep as usize;
                                    let job = Job {
                                        view,
                                        problem: p,
                                        optimizer: o,
                                        rep,
                                    };
                                    (index, job)
                                })
                            })
                    })
            })
            .filter(move |(index, j)| {
                shard.is_none_or(|s| s.owns(*index)) && !done.contains(&j.key())
            })
            .map(|(_, job)| job)
    }

    /// The records already in `results`, checked against this experiment.
    fn previous_records(&self, results: &Path, exp: &Experiment) -> Result<Checked> {
        let (records, torn) = read_numbered(results)?;
        let empty = Checked {
            path: results.to_path_buf(),
            ..Checked::default()
        };
        if records.is_empty() && !torn {
            return Ok(empty);
        }
        if self.options.fresh {
            optbench_store::manifest::remove(results)?;
            return Ok(empty);
        }
        if let Some(change) = plugin_change(&records, exp) {
            return Err(Error::results(
                results,
                ResultsError::PluginChanged { change },
            ));
        }
        if !self.options.resume {
            let runs = records.len();
            return Err(Error::results(results, ResultsError::HoldsRuns { runs }));
        }
        Ok(read_checked(results, exp.grid())?)
    }
}

/// The runs that ended before their budget because the optimiser stopped by itself (its
/// own iteration limit or a convergence test), one line per (view, problem, optimiser):
/// `"coa on sphere: 3 of 10 runs (fewest evaluations 5852 of 20000)"`, prefixed with
/// `"view fair: "` for a view. Each run is held against its own budget (its view's, scaled
/// by dimension with `evaluations_per_dim`).
pub fn ended_early(records: &[RunRecord], exp: &Experiment) -> Vec<String> {
    // (view, optimiser, problem) -> (ended early, runs, fewest evaluations, budget).
    type Counts = (usize, usize, u64, u64);
    let mut groups: BTreeMap<(&str, &str, &str), Counts> = BTreeMap::new();
    for r in records.iter().filter(|r| r.status == Status::Ok) {
        let view = exp.views().iter().find(|v| v.name == r.view_name());
        let problem = exp.problems().iter().find(|p| p.label == r.problem);
        let (Some(view), Some(problem)) = (view, problem) else {
            continue;
        };
        let budget = view.budget_for(problem).evaluations;
        let g = groups
            .entry((r.view_name(), r.optimizer.as_str(), r.problem.as_str()))
            .or_insert((0, 0, u64::MAX, budget));
        g.1 += 1;
        if r.stop == Stop::Optimizer && r.evaluations < budget {
            g.0 += 1;
            g.2 = g.2.min(r.evaluations);
        }
    }
    groups
        .into_iter()
        .filter(|(_, (early, ..))| *early > 0)
        .map(|((v, o, p), (early, all, fewest, budget))| {
            let view = if v.is_empty() {
                String::new()
            } else {
                format!("view {v}: ")
            };
            format!(
                "{view}{o} on {p}: {early} of {all} runs (fewest evaluations {fewest} of {budget})"
            )
        })
        .collect()
}

/// At most this many (problem, optimiser) cells are listed in [`ended_early_note`] (a
/// suite has thousands of cells).
pub const EARLY_LISTED: usize = 10;

/// The note on the runs of `exp` that ended before their budget by the optimiser's own
/// limit or stop test ([`ended_early`]): a heading, the first [`EARLY_LISTED`] cells and
/// how many more there are; `None` when no run did.
pub fn ended_early_note(records: &[RunRecord], exp: &Experiment) -> Option<String> {
    // One budget for every run: the note can state it.
    let budget = (exp.views().len() == 1 && exp.evaluations_per_dim().is_none())
        .then(|| exp.budget().evaluations);
    early_note(&ended_early(records, exp), budget)
}

/// [`ended_early_note`] of the lines `cells`; `budget` is the budget of every run when
/// they all have the same one.
fn early_note(cells: &[String], budget: Option<u64>) -> Option<String> {
    if cells.is_empty() {
        return None;
    }
    let budget = match budget {
        Some(evaluations) => format!("the budget of {evaluations} evaluations"),
        None => "their budget".to_owned(),
    };
    let mut text = format!(
        "note: runs ended before {budget} by the optimizer's own limit or stop test \
         (their budgets are not equal to the others'):"
    );
    for line in cells.iter().take(EARLY_LISTED) {
        text.push_str(&format!("\n  {line}"));
    }
    if cells.len() > EARLY_LISTED {
        text.push_str(&format!(
            "\n  ... and {} more (problem, optimiser) cells; the report's runs table counts \
             them all (\"ended by optimizer\")",
            cells.len() - EARLY_LISTED
        ));
    }
    Some(text)
}

/// The first external plugin whose identity (command, version, libraries, files) differs
/// between `records` and the experiment now, in words.
fn plugin_change(records: &[(usize, RunRecord)], exp: &Experiment) -> Option<String> {
    let now = exp
        .optimizers()
        .iter()
        .filter_map(|o| Some((o.label.as_str(), o.plugin.as_ref()?)));
    for (label, identity) in now {
        let before = records
            .iter()
            .filter(|(_, r)| r.optimizer == label)
            .find_map(|(_, r)| r.plugin.as_ref()?.get("identity"));
        if let Some(before) = before
            && before != identity
        {
            let fields = [
                "command",
                "protocol",
                "name",
                "version",
                "libraries",
                "files",
            ];
            let changed: Vec<String> = fields
                .iter()
                .filter(|k| before.get(**k) != identity.get(**k))
                .map(|k| {
                    let show = |v: Option<&serde_json::Value>| {
                        v.map_or_else(|| "(none)".into(), ToString::to_string)
                    };
                    format!("{k} {} -> {}", show(before.get(*k)), show(identity.get(*k)))
                })
                .collect();
            return Some(format!(
                "optimizer `{label}` changed since its records were written ({})",
                changed.join("; ")
            ));
        }
    }
    None
}

/// Sorts records into the experiment's order: problems, optimisers, repetitions.
pub fn sort_records(records: &mut [RunRecord], exp: &Experiment) {
    exp.grid().sort(records);
}

/// Each label's rank in the sorted order of `labels` (labels are distinct).
fn sorted_ranks<'a>(labels: impl Iterator<Item = &'a str>) -> Vec<usize> {
    let labels: Vec<&str> = labels.collect();
    let mut sorted = labels.clone();
    sorted.sort_unstable();
    labels
        .iter()
        .map(|l| sorted.partition_point(|m| m < l))
        .collect()
}

/// The results writer as a run observer: appends each record to `results.jsonl` as its
/// run ends (the first write error is kept and ends the session) and keeps the records.
struct ResultsSink {
    writer: Mutex<ResultsWriter>,
    error: Mutex<Option<optbench_store::Error>>,
    records: Mutex<Vec<RunRecord>>,
}

impl Observer for ResultsSink {
    fn on_run_end(&self, _run: &RunInfo<'_>, record: &RunRecord) {
        let mut w = self.writer.lock().unwrap_or_else(|e| e.into_inner());
        if let Err(e) = w.write(record) {
            self.error
                .lock()
                .unwrap_or_else(|e| e.into_inner())
                .get_or_insert(e);
        }
        drop(w);
        self.records
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push(record.clone());
    }
}

/// Executes one run, telling `observers` (each generation too when `generations`).
fn execute(
    exp: &Experiment,
    job: &Job,
    observers: Fanout<'_>,
    generations: bool,
    max_seconds: Option<f64>,
) {
    let seed = job.seed(exp.seed());
    let info = RunInfo {
        view: &job.view.name,
        problem: &job.problem.label,
        optimizer: &job.optimizer.label,
        rep: job.rep,
        seed,
    };
    observers.on_run_start(&info);
    let started = Instant::now();
    let budget = job.view.budget_for(job.problem);
    let run = run_start(exp, job, budget, started, max_seconds);
    let watch = generations.then_some((&observers as &dyn Observer, &info));
    // What the run did, kept even when it failed, and what its plugin said of itself.
    let ran = drive_caught(job, budget, seed, watch, max_seconds, &run);
    let plugin = crate::plugin::reported(&run.report);
    let record = record(exp, job, seed, ran, plugin, started);
    // A run cut short by SIGINT or SIGTERM is not recorded (`--resume` runs it again).
    crate::plugin::signals::park_if_stopping();
    observers.on_run_end(&info, &record);
}

impl Job<'_> {
    /// The run's seed, derived from the experiment's `master` seed.
    fn seed(&self, master: u64) -> u64 {
        derive_seed(
            master,
            &self.problem.label,
            &self.problem.params.to_string(),
            &self.optimizer.label,
            &self.optimizer.params.to_string(),
            self.rep,
        )
    }

    /// The run's name in logs: `problem/optimizer/rep`, with a `view:` prefix for a view.
    fn name(&self) -> String {
        let (p, o, rep) = (&self.problem.label, &self.optimizer.label, self.rep);
        match self.view.name.as_str() {
            "" => format!("{p}/{o}/{rep}"),
            v => format!("{v}:{p}/{o}/{rep}"),
        }
    }
}

/// What the run's optimiser and problem are told of it: its name, log file, budget,
/// deadline and problem's form, and an empty report for what the optimiser says of itself.
fn run_start(
    exp: &Experiment,
    job: &Job,
    budget: optbench_store::record::Budget,
    started: Instant,
    max_seconds: Option<f64>,
) -> RunStart {
    let name = job.name();
    RunStart {
        log: Some(crate::plugin::log_path(exp.out(), &name)),
        name,
        evaluations: Some(budget.evaluations),
        iterations: budget.iterations,
        deadline: max_seconds.and_then(|s| Deadline::after(started, s)),
        form: job.problem.problem.form(),
        report: Default::default(),
    }
}

/// How a run went: what it did (`None` when a plugin panicked before anything was kept)
/// and whether it failed (its message and the resource limit that ended it, if any).
struct Ran {
    tally: Option<RunTally>,
    outcome: std::result::Result<(), (String, Option<optbench_store::record::Limit>)>,
}

/// Drives the run `run` describes, its plugins' panics caught.
fn drive_caught(
    job: &Job,
    budget: optbench_store::record::Budget,
    seed: u64,
    observer: Option<(&dyn Observer, &RunInfo<'_>)>,
    max_seconds: Option<f64>,
    run: &RunStart,
) -> Ran {
    let problem = job.problem.problem.as_ref();
    let optimizer = job.optimizer.optimizer.as_ref();
    match catch(|| drive_keeping(problem, optimizer, budget, seed, observer, max_seconds, run)) {
        Ok((tally, outcome)) => Ran {
            tally: Some(tally),
            outcome: outcome.map_err(|e| (e.message(), e.limit())),
        },
        Err(panic) => Ran {
            tally: None,
            outcome: Err((panic.message, None)),
        },
    }
}

/// The run's record: what it did (kept also when it failed; a failed run is in no
/// statistic), the quality of its best point, its status, and what its external
/// optimiser said of itself (`plugin`, which wins over the configuration text: its
/// identity even when it failed to start, and notes).
fn record(
    exp: &Experiment,
    job: &Job,
    seed: u64,
    ran: Ran,
    plugin: Option<serde_json::Value>,
    started: Instant,
) -> RunRecord {
    let problem = job.problem.problem.as_ref();
    let tally = ran.tally.unwrap_or_else(|| RunTally::stopped(Stop::Failed));
    let nothing = || (BTreeMap::new(), None);
    let (stop, limit, message, (quality, downstream)) = match ran.outcome {
        Ok(()) => match postprocess(problem, exp, &tally.best_x) {
            Ok(measured) => (tally.stop, None, None, measured),
            Err(panic) => (tally.stop, None, Some(panic.message), nothing()),
        },
        Err((message, limit)) => (Stop::Failed, limit, Some(message), nothing()),
    };
    let viewed = !job.view.name.is_empty();
    RunRecord {
        fingerprint: exp.fingerprint().to_owned(),
        problem: job.problem.label.clone(),
        problem_params: job.problem.params.clone(),
        optimizer: job.optimizer.label.clone(),
        params: job.optimizer.params.clone(),
        rep: job.rep,
        view: viewed.then(|| job.view.name.clone()),
        budget: viewed.then(|| job.view.budget_for(job.problem)),
        seed,
        status: if message.is_some() {
            Status::Failed
        } else {
            Status::Ok
        },
        stop,
        message,
        limit,
        best_f: tally.best_f,
        best_x: tally.best_x,
        evaluations: tally.evaluations,
        iterations: tally.iterations,
        nonfinite: tally.nonfinite,
        failed_evaluations: tally.failed,
        plugin: plugin.or_else(|| {
            let c = tally.configuration.as_deref()?;
            serde_json::from_str(c).ok()
        }),
        optimum: problem.optimum(),
        trace: tally.trace,
        quality,
        downstream,
        form: with_adaptations(tally.form, job),
        seconds: started.elapsed().as_secs_f64(),
    }
}

/// `form` with the adaptations the runner made for the pairing (a form part created for
/// them when the run kept none).
fn with_adaptations(form: Option<FormRecord>, job: &Job) -> Option<FormRecord> {
    let adaptations = crate::experiment::capability::used(job.optimizer, job.problem);
    if adaptations.is_empty() {
        return form;
    }
    let mut form = form.unwrap_or_else(|| FormRecord {
        schema: FormRecord::schema_for(job.problem.problem.form().constraints),
        ..FormRecord::default()
    });
    form.adaptations = adaptations;
    Some(form)
}

/// What is measured of a run's best point: its quality measures and downstream check.
type Measured = (BTreeMap<String, Option<f64>>, Option<DownstreamRecord>);

/// The quality measures (and, if asked, the downstream check) of the run's best point
/// `x` (none without one); a panic of the problem's, as its message.
fn postprocess(
    problem: &dyn Problem,
    exp: &Experiment,
    x: &[f64],
) -> std::result::Result<Measured, Panicked> {
    if x.is_empty() {
        return Ok((BTreeMap::new(), None));
    }
    let quality = catch(|| problem.quality(x)).map(measures_to_map)?;
    let downstream = if exp.downstream().every_run {
        problem
            .downstream()
            .map(|check| downstream_record(check, x))
    } else {
        None
    };
    Ok((quality, downstream))
}

/// Runs a downstream check, catching its panics and errors into the record.
pub fn downstream_record(check: &dyn optbench_core::Downstream, x: &[f64]) -> DownstreamRecord {
    let mut rec = DownstreamRecord {
        check: check.id().to_owned(),
        ..DownstreamRecord::default()
    };
    match catch(|| check.check(x)) {
        Ok(Ok(v)) => {
            rec.passed = v.passed;
            rec.metrics = measures_to_map(v.metrics);
            rec.failures = v.failures;
        }
        Ok(Err(e)) => rec.error = Some(e.to_string()),
        Err(panic) => rec.error = Some(format!("panicked: {panic}")),
    }
    rec
}

/// Measures as a map, non-finite values as `None` (JSON `null`).
pub fn measures_to_map(ms: Vec<Measure>) -> BTreeMap<String, Option<f64>> {
    ms.into_iter()
        .map(|m| (m.name, m.value.is_finite().then_some(m.value)))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A record of `status` on problem `p`, failed by a memory limit when `limited`.
    fn record(rep: u32, status: &str, limited: bool) -> RunRecord {
        let mut r = serde_json::json!({
            "problem": "p", "problem_params": {}, "optimizer": "o", "params": {}, "rep": rep,
            "seed": 0, "status": status, "stop": "budget", "best_f": null, "best_x": [],
            "evaluations": 10, "iterations": 1, "nonfinite": 0, "optimum": null,
            "trace": [], "seconds": 0.0
        });
        if limited {
            r["limit"] = serde_json::json!({"memory": {"limit": 100, "needed": 200}});
        }
        serde_json::from_value(r).unwrap()
    }

    fn summary(records: Vec<RunRecord>) -> RunSummary {
        RunSummary {
            out: PathBuf::from("o"),
            skipped: 0,
            executed: records.len(),
            failed: 0,
            retried: 0,
            records,
            notice: None,
        }
    }

    #[test]
    fn failures_and_failures_by_a_limit_are_counted_over_every_record() {
        let none = summary(vec![record(0, "ok", false), record(1, "ok", false)]);
        assert!(!none.any_failed());
        assert_eq!(none.failed_by_limit(), 0);
        // Failed: rep 1 (a panic) and reps 2 and 3 (the memory limit); rep 0 passed.
        let some = summary(vec![
            record(0, "ok", false),
            record(1, "failed", false),
            record(2, "failed", true),
            record(3, "failed", true),
        ]);
        assert!(some.any_failed());
        assert_eq!(some.failed_by_limit(), 2);
    }

    #[test]
    fn no_run_ended_early_no_note() {
        assert_eq!(early_note(&[], Some(500)), None);
        assert_eq!(early_note(&[], None), None);
    }

    #[test]
    fn the_note_states_the_one_budget_and_lists_the_cells() {
        let cells = ["ga on sphere: 2 of 2 runs (fewest evaluations 37 of 500)".to_owned()];
        assert_eq!(
            early_note(&cells, Some(500)).unwrap(),
            "note: runs ended before the budget of 500 evaluations by the optimizer's own \
             limit or stop test (their budgets are not equal to the others'):\n  \
             ga on sphere: 2 of 2 runs (fewest evaluations 37 of 500)"
        );
        let cells = ["view a: x on y: 1 of 3 runs (fewest evaluations 4 of 9)".to_owned()];
        assert_eq!(
            early_note(&cells, None).unwrap(),
            "note: runs ended before their budget by the optimizer's own limit or stop test \
             (their budgets are not equal to the others'):\n  \
             view a: x on y: 1 of 3 runs (fewest evaluations 4 of 9)"
        );
    }

    #[test]
    fn the_note_lists_ten_cells_then_counts_the_rest() {
        let cells: Vec<String> = (1..=12).map(|i| format!("cell {i}")).collect();
        let note = early_note(&cells, None).unwrap();
        let lines: Vec<&str> = note.lines().collect();
        // The heading, cells 1 to 10, and one line for the 12 - 10 = 2 others.
        assert_eq!(lines.len(), 12, "{note}");
        assert_eq!(lines[1], "  cell 1");
        assert_eq!(lines[10], "  cell 10");
        assert_eq!(
            lines[11],
            "  ... and 2 more (problem, optimiser) cells; the report's runs table counts them \
             all (\"ended by optimizer\")"
        );
        // Exactly ten: nothing more to count.
        let note = early_note(&cells[..10], None).unwrap();
        assert_eq!(note.lines().count(), 11);
        assert!(!note.contains("more"), "{note}");
    }
}
