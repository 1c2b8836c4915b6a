//! Why a results directory cannot serve as asked (run into, report, compare, merge), here
//! so that [`crate::Error`] depends on no other module of the crate.

use std::path::PathBuf;

/// What is wrong with a results directory (or one of its files) for the command; each
/// says how to go on.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ResultsError {
    /// The lock held is of another directory.
    #[error("the lock held is of {}", .held.display())]
    OtherLock {
        /// The directory the lock is of.
        held: PathBuf,
    },
    /// An observer of the runs still holds the records when the runs have ended.
    #[error("an observer of the runs is still in use")]
    ObserverInUse,
    /// An external plugin changed since the records were written.
    #[error(
        "{change}: the records were made by another plugin build, so resuming would mix two \
         algorithms; start over (`fresh`, `run --fresh`) or write to another directory \
         (`out`, `--out`)"
    )]
    PluginChanged {
        /// Which optimiser changed, and how.
        change: String,
    },
    /// Runs are there already, and neither resuming nor starting over was asked.
    #[error(
        "holds {runs} runs already; resume it (`resume`, `run --resume`) or start over \
         (`fresh`, `run --fresh`)"
    )]
    HoldsRuns {
        /// How many.
        runs: usize,
    },
    /// No complete run to report.
    #[error("holds no complete run to report")]
    NothingToReport,
    /// No run to compare.
    #[error("holds no run to compare")]
    NothingToCompare,
    /// An interrupted `merge` wrote it last.
    #[error(
        "an interrupted `merge` left it incomplete; merge the shards again into a new \
         directory before comparing"
    )]
    InterruptedMerge,
    /// A directory of another experiment among the shards to merge.
    #[error(
        "is another experiment (fingerprint {this}; {}'s is {first}): merge only the shards \
         of one experiment",
        .first_dir.display()
    )]
    OtherExperiment {
        /// Its (short) fingerprint.
        this: String,
        /// The first shard's directory.
        first_dir: PathBuf,
        /// The first shard's (short) fingerprint.
        first: String,
    },
    /// Partial results, compared without `--allow partial`.
    #[error(
        "cannot compare partial results: {why}. Finish the run (`optbench run FILE \
         --resume`), or pass `--allow partial` to compare what is there"
    )]
    Partial {
        /// What is partial, `; `-separated.
        why: String,
    },
    /// Two directories without a problem in common.
    #[error("no problem in common with {}: BASE has {base}; NEW has {new}", .base_dir.display())]
    NoCommonProblem {
        /// The base directory.
        base_dir: PathBuf,
        /// Its problems.
        base: String,
        /// The new directory's problems.
        new: String,
    },
    /// Two directories without an optimiser in common on their common problems.
    #[error(
        "no optimiser in common with {} on the common problems: BASE has {base}; NEW has {new}",
        .base_dir.display()
    )]
    NoCommonOptimizer {
        /// The base directory.
        base_dir: PathBuf,
        /// Its optimisers.
        base: String,
        /// The new directory's optimisers.
        new: String,
    },
    /// Runs of other seeds, budgets or inputs, compared without the `--allow` for it.
    #[error(
        "not comparable: {why}. Compare runs of the same seeds, budgets and inputs, or pass \
         `--allow {allow}` to compare them anyway (the summary then states the difference)"
    )]
    NotComparable {
        /// What differs, `; `-separated.
        why: String,
        /// The `--allow` values that accept it, comma-separated.
        allow: String,
    },
}
