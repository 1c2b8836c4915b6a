//! How to run an experiment (not what: that is the [`Experiment`](crate::experiment::Experiment)).

use crate::observe::Observer;
use crate::shard::Shard;
use optbench_store::provenance::Producer;
use std::sync::Arc;

/// How to run an experiment: threads, resume or fresh, a shard, the producer named in
/// provenance, observers of every run.
#[derive(Clone)]
#[must_use]
pub struct RunOptions {
    /// Worker threads (`None`: one per core), clamped to the runs left to do and to
    /// [`MAX_THREADS`](super::MAX_THREADS).
    pub threads: Option<usize>,
    /// Skip runs already in the results.
    pub resume: bool,
    /// Start over: discard what optbench wrote in the output directory.
    pub fresh: bool,
    /// A progress bar on stderr (only if it is a terminal).
    pub progress: bool,
    /// Run only this share of the grid (see [`crate::shard`]; the pipeline then neither
    /// validates nor renders: merge does).
    pub shard: Option<Shard>,
    /// Who writes (provenance).
    pub producer: Producer,
    /// Observers of every run, beside the framework's own.
    pub observers: Vec<Arc<dyn Observer>>,
    /// A wall-clock limit per run, in seconds (`None`: none): a run past it fails.
    pub max_run_seconds: Option<f64>,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            threads: None,
            resume: false,
            fresh: false,
            progress: false,
            shard: None,
            producer: crate::build::producer(String::new()),
            observers: Vec::new(),
            max_run_seconds: None,
        }
    }
}

impl std::fmt::Debug for RunOptions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RunOptions")
            .field("threads", &self.threads)
            .field("resume", &self.resume)
            .field("fresh", &self.fresh)
            .field("shard", &self.shard)
            .field("observers", &self.observers.len())
            .finish()
    }
}

impl RunOptions {
    /// Skip runs already in the results.
    pub fn resume(mut self, yes: bool) -> Self {
        self.resume = yes;
        self
    }

    /// Worker threads.
    pub fn threads(mut self, n: usize) -> Self {
        self.threads = Some(n);
        self
    }

    /// Attach an observer to every run.
    pub fn observe(mut self, observer: impl Observer + 'static) -> Self {
        self.observers.push(Arc::new(observer));
        self
    }
}
