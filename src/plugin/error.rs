//! What goes wrong setting up an external plugin: its `[plugins.<id>]` table, its first
//! `hello`, the files it runs, a parameter check or the problem it defines
//! ([`SetupError`]). The messages name the key and what is allowed.

use super::{Failure, Fault};
use std::path::PathBuf;

/// An external plugin that cannot be set up, or whose parameters it refuses.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SetupError {
    /// `command` is empty.
    #[error(
        "command: give the program and its arguments, e.g. [\"python3\", \"-m\", \"optbench_plugin.adapters.random_search\"]"
    )]
    NoCommand,
    /// A byte count (`memory`, `max_log`) that does not parse.
    #[error("{key} = {value:?}: a byte count or an integer with KiB, MiB, GiB or TiB")]
    Bytes {
        /// The key.
        key: &'static str,
        /// What was given.
        value: String,
    },
    /// A protocol feature optbench does not know.
    #[error("features: unknown feature {feature:?} (allowed: {allowed})")]
    UnknownFeature {
        /// What was given.
        feature: String,
        /// The known ones.
        allowed: String,
    },
    /// A deadline that is not a positive finite number of seconds.
    #[error("deadlines.{key} = {value}: a number of seconds > 0 is required")]
    Deadline {
        /// The deadline (`startup`, `message`, `run`, `stop`).
        key: &'static str,
        /// What was given.
        value: f64,
    },
    /// A file `hello.files` names that is not there.
    #[error("hello.files names {name:?}, which is not a readable file (in {cwd})", cwd = .cwd.display())]
    MissingFile {
        /// The name as the plugin gave it.
        name: String,
        /// The plugin's working directory.
        cwd: PathBuf,
    },
    /// A file the plugin runs that cannot be read.
    #[error("{path}: {source}", path = .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// The files the plugin runs are too large to hash.
    #[error("the plugin's files exceed {mib} MiB (at {path})", path = .path.display())]
    TooLarge {
        /// The cap, in MiB.
        mib: u64,
        /// The file at which the cap was passed.
        path: PathBuf,
    },
    /// The plugin refused the parameters (its message names the parameter).
    #[error("{0}")]
    Refused(Fault),
    /// The plugin failed (did not start, did not answer, broke the protocol).
    #[error("{0}")]
    Failed(Box<Failure>),
    /// A problem plugin's `defined` reply whose bounds do not match its dimension.
    #[error("the plugin defined dim = {dim} with {lower} lower and {upper} upper bounds")]
    BoundsLength {
        /// The dimension it gave.
        dim: usize,
        /// The lower bounds it gave.
        lower: usize,
        /// The upper bounds it gave.
        upper: usize,
    },
    /// A problem plugin's bounds that are not a box.
    #[error("the plugin's bounds: {0}")]
    Bounds(String),
}

impl From<Failure> for SetupError {
    fn from(f: Failure) -> Self {
        SetupError::Failed(Box::new(f))
    }
}
