//! What is wrong with an experiment file (or the experiment a command line describes),
//! here so that [`crate::Error`] depends on no other module of the crate.

/// Why an experiment file cannot be used; [`crate::Error::Experiment`] names the file.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum ExperimentError {
    /// The text is not TOML: the parser's message, on one line, with the line it is on.
    #[error("{0}")]
    Toml(String),
    /// The file holds no setting at all.
    #[error(
        "the file holds no setting; an experiment needs at least `repetitions`, \
         `[budget] evaluations`, one `[[problems]]` and one `[[optimizers]]` \
         (see experiments/*.toml)"
    )]
    Empty,
    /// A key that is unknown, ill-typed or invalid: the message names the key (as
    /// `table.key`, `list[i].key`) and what is allowed.
    #[error("{0}")]
    Setting(String),
    /// A count of the `[budget]` table that is 0.
    #[error("budget.{key} = 0: must be >= 1{or}")]
    ZeroBudget {
        /// The key (`evaluations`, `evaluations_per_dim`, `iterations`).
        key: &'static str,
        /// What else is allowed (`, or left out`), or nothing.
        or: &'static str,
    },
    /// `[budget]` with both `evaluations` and `evaluations_per_dim`.
    #[error("budget: give `evaluations` or `evaluations_per_dim`, not both")]
    BudgetTwice,
    /// `[budget]` with neither `evaluations` nor `evaluations_per_dim`.
    #[error("budget: `evaluations` (per run) or `evaluations_per_dim` is required")]
    NoBudget,
    /// An empty list of `[[problems]]` or `[[optimizers]]`.
    #[error("{key}: at least one entry is needed")]
    NoEntry {
        /// The list (`problems`, `optimizers`).
        key: &'static str,
    },
    /// An entry of a list whose `id` is not a specification.
    #[error("{key}[{index}].id: {error}")]
    EntryId {
        /// The list.
        key: &'static str,
        /// The entry's index.
        index: usize,
        /// Why the id is not one.
        error: Box<crate::Error>,
    },
    /// An entry of a list that is there twice.
    #[error("{key}[{index}]: `{label}` is listed twice")]
    EntryTwice {
        /// The list.
        key: &'static str,
        /// The second entry's index.
        index: usize,
        /// The entry's label.
        label: String,
    },
    /// An entry of a list that cannot be built (an unknown id or preset, a parameter).
    #[error("{key}[{index}]: {error}")]
    Entry {
        /// The list.
        key: &'static str,
        /// The entry's index.
        index: usize,
        /// Why it cannot be built.
        error: Box<crate::Error>,
    },
    /// Something the file names cannot be built (an unknown id, a parameter, a plugin
    /// that fails to start).
    #[error(transparent)]
    Part(Box<crate::Error>),
    /// The resolved experiment cannot be written as TOML.
    #[error(transparent)]
    Write(#[from] toml::ser::Error),
}
