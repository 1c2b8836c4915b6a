//! How to run an experiment (not what: that is the [`Experiment`](crate::experiment::Experiment)).

use super::MAX_THREADS;
use crate::observe::Observer;
use crate::shard::Shard;
use optbench_store::provenance::Producer;
use std::num::NonZeroUsize;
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

/// A number of worker threads as asked for ([`RunOptions::threads`], `--threads`), checked
/// and lowered to what a run can use; [`Threads::clamp`] says why it was lowered, for the
/// caller to tell its user in one note.
///
/// ```
/// use optbench::runner::{ThreadClamp, Threads};
///
/// let t = Threads::new(1000.try_into().unwrap()).at_most_runs(10);
/// assert_eq!(t.count, 10);
/// assert_eq!(t.clamp, Some(ThreadClamp::ToRuns { asked: 1000, runs: 10 }));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Threads {
    /// The number of threads to use: from 1 to [`MAX_THREADS`].
    pub count: usize,
    /// Why the count is below what was asked for; `None` when it is what was asked.
    pub clamp: Option<ThreadClamp>,
}

/// Why a number of worker threads was lowered ([`Threads`]); each names what was asked.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThreadClamp {
    /// More than [`MAX_THREADS`] were asked for: the count is [`MAX_THREADS`].
    ToMax {
        /// What was asked for.
        asked: usize,
    },
    /// More threads than the experiment has runs (and than [`MAX_THREADS`] if that was
    /// asked too): one thread per run.
    ToRuns {
        /// What was asked for.
        asked: usize,
        /// The experiment's runs, the count now.
        runs: usize,
    },
}

impl Threads {
    /// `asked` threads, at most [`MAX_THREADS`] (0 is not a number of threads: the
    /// caller refuses it in its own terms).
    pub fn new(asked: NonZeroUsize) -> Threads {
        match asked.get() {
            n if n > MAX_THREADS => Threads {
                count: MAX_THREADS,
                clamp: Some(ThreadClamp::ToMax { asked: n }),
            },
            n => Threads {
                count: n,
                clamp: None,
            },
        }
    }

    /// These threads, at most one per run of an experiment of `runs` runs (counted as 1
    /// when 0, so the count stays at least 1).
    #[must_use]
    pub fn at_most_runs(mut self, runs: usize) -> Threads {
        let runs = runs.max(1);
        if self.count > runs {
            let asked = match self.clamp {
                Some(ThreadClamp::ToMax { asked } | ThreadClamp::ToRuns { asked, .. }) => asked,
                None => self.count,
            };
            self.clamp = Some(ThreadClamp::ToRuns { asked, runs });
            self.count = runs;
        }
        self
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn threads(n: usize) -> Threads {
        Threads::new(NonZeroUsize::new(n).unwrap())
    }

    #[test]
    fn threads_within_the_range_are_kept() {
        for n in [1, 7, 256] {
            let t = threads(n);
            assert_eq!((t.count, t.clamp), (n, None), "{n}");
        }
    }

    #[test]
    fn more_than_the_most_is_lowered_to_256() {
        let t = threads(257);
        assert_eq!(t.count, 256);
        assert_eq!(t.clamp, Some(ThreadClamp::ToMax { asked: 257 }));
    }

    #[test]
    fn more_threads_than_runs_are_lowered_to_the_runs() {
        // 8 threads for 3 runs: 3; for 8 or more runs: unchanged.
        let t = threads(8).at_most_runs(3);
        assert_eq!(t.count, 3);
        assert_eq!(t.clamp, Some(ThreadClamp::ToRuns { asked: 8, runs: 3 }));
        for runs in [8, 9, 1000] {
            assert_eq!(threads(8).at_most_runs(runs).count, 8);
        }
        // An experiment of no runs still gets one thread.
        let t = threads(2).at_most_runs(0);
        assert_eq!(t.count, 1);
        assert_eq!(t.clamp, Some(ThreadClamp::ToRuns { asked: 2, runs: 1 }));
    }

    #[test]
    fn both_lowerings_are_one_clamp_naming_what_was_asked() {
        // 100000 asked, 2 runs: to 2, for the runs (not "256, then 2").
        let t = threads(100_000).at_most_runs(2);
        assert_eq!(t.count, 2);
        assert_eq!(
            t.clamp,
            Some(ThreadClamp::ToRuns {
                asked: 100_000,
                runs: 2
            })
        );
    }
}
