//! Run observers: what the runner tells about every run as it goes (argmin's `Observe`,
//! IOHexperimenter's loggers).
//!
//! The runner calls each attached [`Observer`] at a run's start, at each improvement of
//! the best-so-far value (as the generation is evaluated), after each evaluated
//! generation (its points and values, in ask order), and at the run's end with its
//! record. The framework's own
//! bookkeeping uses the same hook: the results writer appends the record to
//! `results.jsonl` and the progress bar counts it in `on_run_end` (the trace, being part
//! of the record, is built by the loop that makes the record).
//!
//! Observers are shared by the runs that execute in parallel, so they take `&self` and
//! must be `Send + Sync`; the order in which *different* runs call them depends on the
//! thread count, the calls of *one* run are in its order. Observers see the run and cannot
//! change it: the records are the same with and without them.
//!
//! The cost is per generation, not per evaluation: a run without observers pays one
//! branch per generation.
//!
//! # Example
//! An observer that counts every evaluation:
//! ```
//! use optbench::observe::{Generation, Observer, RunInfo};
//! use std::sync::atomic::{AtomicU64, Ordering};
//!
//! #[derive(Default)]
//! struct Count(AtomicU64);
//! impl Observer for Count {
//!     fn on_generation(&self, _run: &RunInfo<'_>, g: &Generation<'_>) {
//!         self.0.fetch_add(g.values.len() as u64, Ordering::Relaxed);
//!     }
//! }
//! ```
//! `examples/observe_jsonl.rs` writes every evaluation of a run to JSON lines.

use optbench_core::Batch;
use optbench_store::record::{RunRecord, TraceEntry};

/// Which run an event belongs to.
#[derive(Debug, Clone, Copy)]
pub struct RunInfo<'a> {
    /// The view's name (empty without `[[views]]`).
    pub view: &'a str,
    /// The problem's label.
    pub problem: &'a str,
    /// The optimiser's label.
    pub optimizer: &'a str,
    /// The repetition.
    pub rep: u32,
    /// The run's seed.
    pub seed: u64,
}

/// One evaluated generation.
#[derive(Debug, Clone, Copy)]
pub struct Generation<'a> {
    /// 1-based iteration (ask) number.
    pub iteration: u64,
    /// Evaluations spent before this generation.
    pub evaluations_before: u64,
    /// The points asked; the first `values.len()` were evaluated (a generation larger
    /// than the budget's remainder is evaluated only as far as it allows).
    pub batch: &'a Batch,
    /// The values of the evaluated points (non-finite values already `+inf`).
    pub values: &'a [f64],
}

impl Generation<'_> {
    /// The `i`-th evaluated point.
    pub fn point(&self, i: usize) -> &[f64] {
        self.batch.row(i)
    }
}

/// Receives the events of runs; every method defaults to doing nothing.
pub trait Observer: Send + Sync {
    /// A run begins.
    fn on_run_start(&self, _run: &RunInfo<'_>) {}

    /// A generation was evaluated (before it is told to the optimiser).
    fn on_generation(&self, _run: &RunInfo<'_>, _generation: &Generation<'_>) {}

    /// The best-so-far value improved at `entry.eval`, at point `x`.
    fn on_improvement(&self, _run: &RunInfo<'_>, _entry: &TraceEntry, _x: &[f64]) {}

    /// A run ended (finished or failed) with `record`.
    fn on_run_end(&self, _run: &RunInfo<'_>, _record: &RunRecord) {}
}

impl<T: Observer + ?Sized> Observer for std::sync::Arc<T> {
    fn on_run_start(&self, run: &RunInfo<'_>) {
        (**self).on_run_start(run);
    }
    fn on_generation(&self, run: &RunInfo<'_>, generation: &Generation<'_>) {
        (**self).on_generation(run, generation);
    }
    fn on_improvement(&self, run: &RunInfo<'_>, entry: &TraceEntry, x: &[f64]) {
        (**self).on_improvement(run, entry, x);
    }
    fn on_run_end(&self, run: &RunInfo<'_>, record: &RunRecord) {
        (**self).on_run_end(run, record);
    }
}

/// Several observers as one, called in order.
#[derive(Clone, Copy)]
pub struct Fanout<'a>(pub &'a [std::sync::Arc<dyn Observer>]);

impl std::fmt::Debug for Fanout<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Fanout({} observers)", self.0.len())
    }
}

impl Observer for Fanout<'_> {
    fn on_run_start(&self, run: &RunInfo<'_>) {
        self.0.iter().for_each(|o| o.on_run_start(run));
    }
    fn on_generation(&self, run: &RunInfo<'_>, generation: &Generation<'_>) {
        self.0.iter().for_each(|o| o.on_generation(run, generation));
    }
    fn on_improvement(&self, run: &RunInfo<'_>, entry: &TraceEntry, x: &[f64]) {
        self.0.iter().for_each(|o| o.on_improvement(run, entry, x));
    }
    fn on_run_end(&self, run: &RunInfo<'_>, record: &RunRecord) {
        self.0.iter().for_each(|o| o.on_run_end(run, record));
    }
}

/// An observer that writes every evaluation of every run as one JSON line
/// (`{"view", "problem", "optimizer", "rep", "eval", "iter", "x", "f"}`; a non-finite `f`
/// is `null`) to a writer shared by the runs. Lines of one run are in its order; runs in
/// parallel interleave their lines (each line is whole). A write error is kept and
/// reported by [`EvaluationLog::finish`], never a panic.
///
/// ```no_run
/// use optbench::observe::EvaluationLog;
/// use optbench::pipeline::RunOptions;
/// let log = std::sync::Arc::new(EvaluationLog::create("evaluations.jsonl".as_ref())?);
/// let options = RunOptions::default().observe(log.clone());
/// // ... pipeline::run(&registry, &exp, &options)?; then:
/// log.finish()?;
/// # Ok::<(), optbench::Error>(())
/// ```
pub struct EvaluationLog {
    out: std::sync::Mutex<(Box<dyn std::io::Write + Send>, Option<std::io::Error>)>,
    path: std::path::PathBuf,
}

impl std::fmt::Debug for EvaluationLog {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EvaluationLog")
            .field("path", &self.path)
            .finish()
    }
}

impl EvaluationLog {
    /// A log written to a new file at `path`.
    ///
    /// # Errors
    /// The file cannot be created.
    pub fn create(path: &std::path::Path) -> crate::Result<Self> {
        let file = std::fs::File::create(path).map_err(|e| crate::Error::io(path, e))?;
        Ok(Self::to_writer(
            Box::new(std::io::BufWriter::new(file)),
            path,
        ))
    }

    /// A log written to `out` (`name` names it in errors).
    pub fn to_writer(out: Box<dyn std::io::Write + Send>, name: &std::path::Path) -> Self {
        EvaluationLog {
            out: std::sync::Mutex::new((out, None)),
            path: name.to_path_buf(),
        }
    }

    /// Flushes the log.
    ///
    /// # Errors
    /// The first write error of any run, or the flush's.
    pub fn finish(&self) -> crate::Result<()> {
        let mut guard = self.out.lock().unwrap_or_else(|e| e.into_inner());
        if let Some(e) = guard.1.take() {
            return Err(crate::Error::io(&self.path, e));
        }
        guard.0.flush().map_err(|e| crate::Error::io(&self.path, e))
    }
}

impl Observer for EvaluationLog {
    fn on_generation(&self, run: &RunInfo<'_>, g: &Generation<'_>) {
        let mut text = String::new();
        for (i, f) in g.values.iter().enumerate() {
            let line = serde_json::json!({
                "view": run.view,
                "problem": run.problem,
                "optimizer": run.optimizer,
                "rep": run.rep,
                "eval": g.evaluations_before + i as u64 + 1,
                "iter": g.iteration,
                "x": g.point(i),
                "f": f.is_finite().then_some(*f),
            });
            text.push_str(&line.to_string());
            text.push('\n');
        }
        let mut guard = self.out.lock().unwrap_or_else(|e| e.into_inner());
        if guard.1.is_none()
            && let Err(e) = guard.0.write_all(text.as_bytes())
        {
            guard.1 = Some(e);
        }
    }
}
