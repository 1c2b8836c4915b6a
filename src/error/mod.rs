//! The framework's error type.

mod command_line;
mod experiment;
mod form;
mod results;
mod suite;
mod track;

pub use command_line::{CommandLineError, MergeError, ShardError};
pub use experiment::{ExperimentError, QuickField};
pub use form::FormError;
pub use results::ResultsError;
use std::path::PathBuf;
pub use suite::SuiteError;
pub use track::TrackError;

/// `Result` with the framework's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Everything the framework reports to a user. Each variant names what to fix.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An id that is not registered.
    #[error("unknown {kind} `{id}`; allowed: {allowed}")]
    UnknownId {
        /// `"problem"` or `"optimizer"`.
        kind: &'static str,
        /// What was asked for.
        id: String,
        /// The registered ids.
        allowed: String,
    },
    /// A preset the plugin does not have.
    #[error("unknown preset `{preset}` of {kind} `{id}`; allowed: {allowed}")]
    UnknownPreset {
        /// `"problem"` or `"optimizer"`.
        kind: &'static str,
        /// The plugin id.
        id: String,
        /// What was asked for.
        preset: String,
        /// The plugin's presets.
        allowed: String,
    },
    /// A parameter that is unknown, ill-typed or invalid.
    #[error("{target}: {message}")]
    Param {
        /// The specification it belongs to.
        target: String,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// A malformed specification string.
    #[error("{0}")]
    Spec(String),
    /// An experiment file that is malformed or invalid.
    #[error("{file}: {error}", file = .file.display())]
    Experiment {
        /// The file (`<experiment>` until the caller that read it names it, `<quick>` for
        /// a [`Quick`](crate::experiment::Quick) experiment, which the command line's
        /// `run --problem ... --optimizer ...` names `<command line>`).
        file: PathBuf,
        /// What is wrong: the key and what is allowed.
        error: ExperimentError,
    },
    /// An option or argument of the command line that cannot be used.
    #[error("<command line>: {0}")]
    CommandLine(#[from] CommandLineError),
    /// A results directory, or one of its files, that cannot serve as asked.
    #[error("{path}: {error}", path = .path.display())]
    Results {
        /// The directory or file.
        path: PathBuf,
        /// What is wrong with it, and how to go on.
        error: ResultsError,
    },
    /// A `[[suites]]` table of an experiment file that is invalid ([`crate::suite`]).
    #[error("{file}: {error}", file = .file.display())]
    Suite {
        /// The experiment file.
        file: PathBuf,
        /// The suite, the key and what is allowed.
        error: SuiteError,
    },
    /// A number that must be finite but is NaN or infinite.
    #[error("{key} = {value}: a finite number is required (NaN and infinities are not allowed)")]
    NonFinite {
        /// The key or option it was given for.
        key: String,
        /// The value.
        value: f64,
    },
    /// An input or output failure, with the path it concerns.
    #[error("{path}: {source}", path = .path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// Output to stdout or stderr that cannot be written (a closed pipe, a full device).
    #[error("cannot write to {stream}: {source}")]
    Output {
        /// `"stdout"` or `"stderr"`.
        stream: &'static str,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A downstream check that gave no verdict (the paper's tracking, see [`TrackError`]).
    #[error(transparent)]
    Track(#[from] TrackError),
    /// A results directory or one of its files (see [`optbench_store`]).
    #[error(transparent)]
    Store(#[from] optbench_store::Error),
    /// A plugin's own error.
    #[error(transparent)]
    Core(#[from] optbench_core::Error),
}

impl From<ShardError> for Error {
    fn from(e: ShardError) -> Self {
        Error::CommandLine(e.into())
    }
}

impl From<MergeError> for Error {
    fn from(e: MergeError) -> Self {
        Error::CommandLine(e.into())
    }
}

impl Error {
    /// An error of the experiment file `file`.
    pub fn experiment(file: impl Into<PathBuf>, error: ExperimentError) -> Self {
        Error::Experiment {
            file: file.into(),
            error,
        }
    }

    /// An invalid `key` of an experiment not yet named by its file (`<experiment>`):
    /// [`ExperimentError::setting`].
    pub fn setting(key: impl Into<String>, problem: impl Into<String>) -> Self {
        Error::experiment("<experiment>", ExperimentError::setting(key, problem))
    }

    /// An invalid `key` whose value the message repeats, of an experiment not yet named
    /// by its file: [`ExperimentError::setting_value`].
    pub fn setting_value(
        key: impl Into<String>,
        value: impl std::fmt::Display,
        problem: impl Into<String>,
    ) -> Self {
        Error::experiment(
            "<experiment>",
            ExperimentError::setting_value(key, value, problem),
        )
    }

    /// An error of the results directory or file `path`.
    pub fn results(path: impl Into<PathBuf>, error: ResultsError) -> Self {
        Error::Results {
            path: path.into(),
            error,
        }
    }

    /// This error with its experiment file named `file` (others unchanged).
    pub fn in_file(self, file: impl Into<PathBuf>) -> Self {
        match self {
            Error::Experiment { error, .. } => Error::experiment(file, error),
            other => other,
        }
    }

    /// Wraps an I/O error with its path.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn in_file_names_the_file_of_an_experiment_error_only() {
        let e = Error::setting("budget.evaluations", "expected an integer").in_file("a.toml");
        assert_eq!(
            e.to_string(),
            "a.toml: budget.evaluations: expected an integer"
        );
        let e = Error::Spec("`sphere?` has no parameter".into()).in_file("a.toml");
        assert_eq!(e.to_string(), "`sphere?` has no parameter");
    }

    #[test]
    fn a_shard_error_reads_as_the_command_line_it_comes_from() {
        // The text the message had when it was built by hand (before the typed errors).
        let before = "<command line>: --shard slurm: SLURM_ARRAY_TASK_STEP=0 is not a step; \
                      shards need an array of evenly spaced ids (--array=MIN-MAX or \
                      --array=MIN-MAX:STEP), or pass --shard K/N";
        assert_eq!(Error::from(ShardError::SlurmStep).to_string(), before);
    }
}
