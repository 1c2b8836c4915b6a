//! One run: the ask/evaluate/tell loop, the budget and the trace.

use super::form::FullEvaluator;
use crate::experiment::Budget;
use crate::observe::{Generation, Observer, RunInfo};
use optbench_core::limits::RunLimits;
use optbench_core::run::RunStart;
use optbench_core::{Batch, Optimizer, Problem, Rng};
use optbench_store::record::{Limit, Stop, TraceEntry};
use rand::SeedableRng;

/// Why a run could not finish.
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The optimiser could not start (its state does not fit the memory limit, ...).
    #[error(transparent)]
    Start(#[from] optbench_core::Error),
    /// The optimiser or the problem failed during the run (an external plugin crashed,
    /// missed a deadline, broke the protocol ...).
    #[error("{0}")]
    Step(optbench_core::Error),
    /// The problem's form cannot be scored: more than two objectives, or two without a
    /// region of interest (see [`optbench_core::Problem::region`]).
    #[error("problem `{problem}` {why}: it cannot be scored")]
    Unscorable {
        /// The problem's id.
        problem: String,
        /// What it has that cannot be scored.
        why: String,
    },
    /// The run took longer than its wall-clock limit.
    #[error(
        "the run took longer than its wall-clock limit of {limit} s: stopped after {seconds:.2} s \
         and {evaluations} evaluations (raise `max_run_seconds`, `--max-run-seconds`)"
    )]
    Deadline {
        /// The limit, in seconds.
        limit: f64,
        /// When it was stopped.
        seconds: f64,
        /// Evaluations done by then.
        evaluations: u64,
    },
}

impl RunError {
    /// The resource limit this error is, if it is one (the memory limit of the
    /// optimiser's state, the wall-clock limit): stored in the record so that `--resume`
    /// runs it again once the limit is raised.
    pub fn limit(&self) -> Option<Limit> {
        match self {
            RunError::Start(optbench_core::Error::Memory { needed, limit, .. }) => {
                Some(Limit::Memory {
                    limit: *limit,
                    needed: *needed,
                })
            }
            RunError::Deadline { limit, .. } => Some(Limit::Seconds { limit: *limit }),
            _ => None,
        }
    }

    /// The message stored in the record: the error, and for a [`limit`](Self::limit) how
    /// the run is repeated.
    pub fn message(&self) -> String {
        match self.limit() {
            Some(_) => format!("{self}; `--resume` with the limit raised runs it again"),
            None => self.to_string(),
        }
    }
}

/// What the loop produced.
#[derive(Debug, Clone, PartialEq)]
pub struct RunTally {
    /// Why it stopped.
    pub stop: Stop,
    /// Best finite value, if any.
    pub best_f: Option<f64>,
    /// Its point (empty if none).
    pub best_x: Vec<f64>,
    /// Evaluations spent.
    pub evaluations: u64,
    /// Iterations begun.
    pub iterations: u64,
    /// Non-finite values seen (failed evaluations included).
    pub nonfinite: u64,
    /// Evaluations that failed (see [`optbench_core::Problem::try_evaluate_batch`]).
    pub failed: u64,
    /// The search's effective configuration, as JSON text, when it reports one.
    pub configuration: Option<String>,
    /// Improvements.
    pub trace: Vec<TraceEntry>,
    /// What a run on a problem of another form keeps (the runner's full evaluations); `None` for one
    /// noise-free objective without constraints.
    pub form: Option<optbench_store::record::FormRecord>,
}

impl RunTally {
    /// A run that did nothing yet, stopped for `stop`.
    pub(crate) fn stopped(stop: Stop) -> Self {
        RunTally {
            stop,
            best_f: None,
            best_x: Vec::new(),
            evaluations: 0,
            iterations: 0,
            nonfinite: 0,
            failed: 0,
            configuration: None,
            trace: Vec::new(),
            form: None,
        }
    }
}

/// Runs `optimizer` on `problem` from `seed` until the budget is spent, the iteration
/// limit is reached, or the optimiser stops.
///
/// The framework, not the algorithm, counts: a generation larger than the evaluations
/// left is evaluated only as far as the budget allows, and the run ends without `tell`.
/// NaN and infinite values count as `+inf` (and are counted). An asked point outside the
/// bounds, or a batch of the wrong dimension, breaks the optimiser's contract and panics
/// (the run is recorded as failed). `observer` sees each evaluated generation and each
/// improvement (see [`crate::observe`]); `None` costs nothing. With `max_seconds`, the
/// wall-clock time is checked after each generation: a run past it fails. The check is
/// between generations, so one generation (one batch of evaluations) may overrun it; a
/// run never ends as a success because of the clock, so the records stay reproducible.
/// The run is one the optimiser and problem are told nothing of ([`RunStart::default`]:
/// no name, budget, deadline or log file); [`drive_keeping`] tells them.
///
/// # Errors
/// The optimiser's state does not fit in the run's memory limit ([`RunLimits::from_env`],
/// 2 GiB unless `OPTBENCH_MAX_RUN_MEMORY` raises it): [`optbench_core::Error::Memory`],
/// before anything is allocated or evaluated; [`RunError::Deadline`] past `max_seconds`.
pub fn drive(
    problem: &dyn Problem,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
    observer: Option<(&dyn Observer, &RunInfo<'_>)>,
    max_seconds: Option<f64>,
) -> Result<RunTally, RunError> {
    let run = RunStart::default();
    let (tally, outcome) = drive_keeping(
        problem,
        optimizer,
        budget,
        seed,
        observer,
        max_seconds,
        &run,
    );
    outcome.map(|()| tally)
}

/// [`drive`] of the run `run` describes, keeping what the run did before a failure: the
/// tally (evaluations, iterations, trace, the best point so far, configuration) beside the
/// outcome. The optimiser starts with `run` ([`Optimizer::start_run`]) and the run
/// evaluates through the problem's view of it ([`Problem::for_run`]); what the optimiser
/// says of itself is in `run.report` afterwards, whatever the outcome.
pub fn drive_keeping(
    problem: &dyn Problem,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
    observer: Option<(&dyn Observer, &RunInfo<'_>)>,
    max_seconds: Option<f64>,
    run: &RunStart,
) -> (RunTally, Result<(), RunError>) {
    let mut out = RunTally::stopped(Stop::Budget);
    let view = problem.for_run(run);
    let problem = view.as_deref().unwrap_or(problem);
    let outcome = drive_into(
        problem,
        optimizer,
        budget,
        seed,
        (observer, max_seconds),
        run,
        &mut out,
    );
    (out, outcome)
}

fn drive_into(
    problem: &dyn Problem,
    optimizer: &dyn Optimizer,
    budget: Budget,
    seed: u64,
    (observer, max_seconds): (Option<(&dyn Observer, &RunInfo<'_>)>, Option<f64>),
    run: &RunStart,
    out: &mut RunTally,
) -> Result<(), RunError> {
    let started = std::time::Instant::now();
    let mut rng = Rng::seed_from_u64(seed);
    let bounds = problem.bounds();
    let dim = bounds.dim();
    let mut full = FullEvaluator::new(problem, seed)?;
    // An optimiser that claims integer or categorical variables asks admissible values.
    let check_domains = !bounds.is_continuous() && {
        let c = optimizer.capabilities();
        c.integer || c.categorical
    };
    let tells_all = full.is_some() && {
        let c = optimizer.capabilities();
        c.constraints || c.objectives > 1
    };
    let mut search = optimizer.start_run(bounds, &mut rng, &RunLimits::from_env()?, run)?;
    let mut batch = Batch::new(dim);
    let mut values: Vec<f64> = Vec::new();
    out.configuration = search.effective_configuration();
    let mut best = f64::INFINITY;
    loop {
        if out.evaluations >= budget.evaluations {
            out.stop = Stop::Budget;
            break;
        }
        if budget.iterations.is_some_and(|max| out.iterations >= max) {
            out.stop = Stop::Iterations;
            break;
        }
        batch.clear();
        search
            .try_ask(&mut rng, &mut batch)
            .map_err(RunError::Step)?;
        if batch.is_empty() {
            out.stop = Stop::Optimizer;
            break;
        }
        assert_eq!(
            batch.dim(),
            dim,
            "optimizer `{}` asked points of dimension {} for a problem of dimension {dim}",
            optimizer.id(),
            batch.dim()
        );
        out.iterations += 1;
        let left = budget.evaluations - out.evaluations;
        let n = batch.len().min(usize::try_from(left).unwrap_or(usize::MAX));
        for (i, x) in batch.rows().take(n).enumerate() {
            assert!(
                bounds.contains(x),
                "optimizer `{}` asked point {i} of iteration {} outside the bounds: {x:?}",
                optimizer.id(),
                out.iterations
            );
            if check_domains && let Some(j) = bounds.inadmissible(x) {
                panic!(
                    "optimizer `{}` claims {} variables but asked {} for variable {j} ({}) of \
                     point {i} of iteration {}",
                    optimizer.id(),
                    bounds.domain(j).word(),
                    x[j],
                    bounds.domain(j).word(),
                    out.iterations
                );
            }
        }
        values.clear();
        values = fallible_values(values, n)?;
        values.resize(n, 0.0);
        out.failed += match full.as_mut() {
            None => problem.try_evaluate_batch(&batch, &mut values),
            Some(f) => f.evaluate(problem, &batch, n, &mut values),
        }
        .map_err(RunError::Step)?;
        let before = out.evaluations;
        for (i, v) in values.iter_mut().enumerate() {
            out.evaluations += 1;
            if !v.is_finite() {
                out.nonfinite += 1;
                *v = f64::INFINITY;
            }
            let score = match full.as_mut() {
                None => *v,
                Some(f) => {
                    f.note(i, out.evaluations, out.iterations);
                    f.score(i)
                }
            };
            if score < best {
                if let Some(f) = full.as_mut() {
                    f.seen(i);
                }
                best = score;
                out.best_f = Some(best);
                out.best_x.clear();
                out.best_x.extend_from_slice(batch.row(i));
                let entry = TraceEntry {
                    eval: out.evaluations,
                    iter: out.iterations,
                    best,
                };
                out.trace.push(entry);
                if let Some((o, run)) = observer {
                    o.on_improvement(run, &entry, batch.row(i));
                }
            }
        }
        if let Some((o, run)) = observer {
            o.on_generation(
                run,
                &Generation {
                    iteration: out.iterations,
                    evaluations_before: before,
                    batch: &batch,
                    values: &values,
                },
            );
        }
        if let Some(limit) = max_seconds {
            let seconds = started.elapsed().as_secs_f64();
            if seconds > limit {
                return Err(RunError::Deadline {
                    limit,
                    seconds,
                    evaluations: out.evaluations,
                });
            }
        }
        if n < batch.len() {
            out.stop = Stop::Budget;
            break;
        }
        match full.as_ref() {
            Some(f) if tells_all => search.tell_evaluations(&batch, f.evaluations(), &mut rng),
            _ => search.try_tell(&batch, &values, &mut rng),
        }
        .map_err(RunError::Step)?;
    }
    let reason = match out.stop {
        Stop::Iterations => "iterations",
        Stop::Optimizer => "optimizer",
        _ => "budget",
    };
    search.finish(reason).map_err(RunError::Step)?;
    out.best_f = best.is_finite().then_some(best);
    out.form = full.map(FullEvaluator::into_record);
    Ok(())
}

/// `values` with room for `n` values, grown fallibly: a generation whose values do not
/// fit in memory fails its run ([`optbench_core::Error::Allocation`]), never the process.
fn fallible_values(mut values: Vec<f64>, n: usize) -> Result<Vec<f64>, RunError> {
    values
        .try_reserve(n)
        .map_err(|_| {
            RunError::Step(optbench_core::Error::Allocation {
                what: format!("the values of a generation of {n} points"),
                bytes: optbench_core::limits::f64_bytes(&[n]),
            })
        })
        .map(|()| values)
}
