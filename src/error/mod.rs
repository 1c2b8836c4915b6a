//! The framework's error type.

mod suite;
mod track;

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
    /// An experiment file or option that is malformed or invalid.
    #[error("{file}: {message}", file = .file.display())]
    Experiment {
        /// The file (or `<command line>`).
        file: PathBuf,
        /// The key and what is allowed.
        message: String,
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

impl Error {
    /// Wraps an I/O error with its path.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }
}
