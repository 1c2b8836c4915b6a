//! Why `optbench track` has no verdict (`optbench::track`), here so that [`crate::Error`]
//! depends on no other module of the crate.

use optbench_core::BoxError;

/// Why `track::track` has no verdict; each names the problem or the check.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TrackError {
    /// The point has not as many values as the problem has variables.
    #[error("the point has {given} values; `{problem}` has {dim} variables")]
    PointLength {
        /// The problem's label.
        problem: String,
        /// How many values the point has.
        given: usize,
        /// How many the problem takes (its dimension).
        dim: usize,
    },
    /// The problem offers no downstream check.
    #[error("`{problem}` has no downstream check")]
    NoCheck {
        /// The problem's label.
        problem: String,
    },
    /// The check returned an error.
    #[error("{check}: {error}")]
    Failed {
        /// The check's id.
        check: String,
        /// Its error.
        error: BoxError,
    },
    /// The check panicked.
    #[error("{check} panicked: {panic}")]
    Panicked {
        /// The check's id.
        check: String,
        /// The panic's message (`runner::Panicked`'s).
        panic: String,
    },
}
