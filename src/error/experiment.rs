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
    /// A key that is unknown, ill-typed or invalid: `key = value: problem`, or `key:
    /// problem` when the check does not repeat the value.
    #[error("{}: {problem}", shown_key(.key, .value.as_deref()))]
    Setting {
        /// The key, as `table.key` or `list[i].key` (`views[0].budget.evaluations`,
        /// `plugins.js-es`); empty for the file as a whole (shown as `top level`).
        key: String,
        /// The value given, as written in the messages (a string quoted: `"a b"`), when
        /// the message repeats it.
        value: Option<String>,
        /// What is wrong and what is allowed.
        problem: String,
    },
    /// More runs than the experiment may hold (every record is held in memory for the
    /// report).
    #[error(
        "{problems} problems x {optimizers} optimizers (over the views) x {repetitions} \
         repetitions = {runs} runs: at most {max} are allowed (every record is held in \
         memory for the report)"
    )]
    TooManyRuns {
        /// The problems.
        problems: usize,
        /// The optimisers, summed over the views.
        optimizers: usize,
        /// The repetitions.
        repetitions: u32,
        /// Their product.
        runs: usize,
        /// The most runs allowed.
        max: usize,
    },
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
    /// that fails to start), or a setting refused by the part that reads it (a NaN or
    /// infinite number, [`crate::Error::NonFinite`]; a `[report]` setting), with its own
    /// message.
    #[error(transparent)]
    Part(Box<crate::Error>),
    /// A setting of a [`Quick`](crate::experiment::Quick) experiment that has no default
    /// and was not given.
    #[error("Quick::{field} is required (a quick experiment has no default for it)")]
    QuickRequired {
        /// The field.
        field: QuickField,
    },
    /// A plugin of a [`Quick`](crate::experiment::Quick) experiment that is not of the form
    /// `ID=KIND:COMMAND ARGS...`.
    #[error("plugins: {0}")]
    QuickPlugin(super::FormError),
    /// The resolved experiment cannot be written as TOML.
    #[error(transparent)]
    Write(#[from] toml::ser::Error),
}

/// A required field of [`Quick`](crate::experiment::Quick), named as the field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum QuickField {
    /// `Quick::problems` (at least one).
    Problems,
    /// `Quick::optimizers` (at least one).
    Optimizers,
    /// `Quick::repetitions`.
    Repetitions,
    /// `Quick::evaluations`.
    Evaluations,
}

impl std::fmt::Display for QuickField {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            QuickField::Problems => "problems",
            QuickField::Optimizers => "optimizers",
            QuickField::Repetitions => "repetitions",
            QuickField::Evaluations => "evaluations",
        })
    }
}

/// How [`ExperimentError::Setting`] names its key: `key = value`, `key`, or `top level`.
fn shown_key(key: &str, value: Option<&str>) -> String {
    match (key, value) {
        ("", _) => "top level".to_owned(),
        (key, Some(value)) => format!("{key} = {value}"),
        (key, None) => key.to_owned(),
    }
}

impl ExperimentError {
    /// An invalid `key` (its value not repeated): `problem` says what is wrong and what is
    /// allowed.
    pub fn setting(key: impl Into<String>, problem: impl Into<String>) -> Self {
        ExperimentError::Setting {
            key: key.into(),
            value: None,
            problem: problem.into(),
        }
    }

    /// An invalid `key` whose value `value` the message repeats (as written: a string
    /// quoted with `{:?}`).
    pub fn setting_value(
        key: impl Into<String>,
        value: impl std::fmt::Display,
        problem: impl Into<String>,
    ) -> Self {
        ExperimentError::Setting {
            key: key.into(),
            value: Some(value.to_string()),
            problem: problem.into(),
        }
    }

    /// The key of a [`ExperimentError::Setting`] (`None` for another error).
    pub fn key(&self) -> Option<&str> {
        match self {
            ExperimentError::Setting { key, .. } => Some(key),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_setting_reads_key_value_problem() {
        let e = ExperimentError::setting_value("repetitions", 0, "must be from 1 to 100000");
        assert_eq!(e.to_string(), "repetitions = 0: must be from 1 to 100000");
        assert_eq!(e.key(), Some("repetitions"));
        let e = ExperimentError::setting_value("name", format!("{:?}", "a b"), "use letters");
        assert_eq!(e.to_string(), "name = \"a b\": use letters");
        let e = ExperimentError::setting("views[1].optimizers", "at least one label is needed");
        assert_eq!(
            e.to_string(),
            "views[1].optimizers: at least one label is needed"
        );
        let e = ExperimentError::setting("", "missing field `repetitions`");
        assert_eq!(e.to_string(), "top level: missing field `repetitions`");
        assert_eq!(e.key(), Some(""));
        assert_eq!(ExperimentError::Empty.key(), None);
    }

    #[test]
    fn too_many_runs_shows_the_product() {
        let e = ExperimentError::TooManyRuns {
            problems: 10,
            optimizers: 3,
            repetitions: 5000,
            runs: 150_000,
            max: 100_000,
        };
        assert_eq!(
            e.to_string(),
            "10 problems x 3 optimizers (over the views) x 5000 repetitions = 150000 runs: at \
             most 100000 are allowed (every record is held in memory for the report)"
        );
    }
}
