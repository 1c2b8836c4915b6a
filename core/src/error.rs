//! The error type of the plugin API.

/// A boxed error from a plugin, for failures the API cannot type.
pub type BoxError = Box<dyn std::error::Error + Send + Sync + 'static>;

/// `Result` with this crate's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// What can go wrong when a problem or optimiser is built.
///
/// Variants carry the context a user needs to fix the input: the key, the value and what
/// is allowed.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// Bounds are malformed (length mismatch, non-finite, `lower >= upper`, or a width
    /// `upper - lower` that overflows).
    #[error("invalid bounds: {0}")]
    Bounds(String),
    /// A parameter has a value outside what is allowed.
    #[error("parameter `{key}` = {value}: {allowed}")]
    Param {
        /// The parameter's name.
        key: String,
        /// The offending value, as written.
        value: String,
        /// What is allowed, in words (`"an integer >= 1"`).
        allowed: String,
    },
    /// One run's optimiser state would need more memory than the run's limit
    /// ([`crate::limits::RunLimits`]); raised before anything is allocated.
    #[error(
        "{what} needs {needed} for one run, more than the memory limit of {limit} \
         (set the environment variable {env} to raise it, e.g. {env}=16GiB)",
        needed = crate::limits::Bytes(*.needed),
        limit = crate::limits::Bytes(*.limit),
        env = crate::limits::MAX_RUN_MEMORY_ENV
    )]
    Memory {
        /// What needs it, in words (`"de: a population of 300000 points of dimension 20000"`).
        what: String,
        /// The bytes it needs (saturated at `u64::MAX`).
        needed: u64,
        /// The limit, in bytes.
        limit: u64,
    },
    /// The machine could not give one run the memory it needs now (a fallible
    /// allocation failed): the run fails, the process and the other runs go on.
    #[error(
        "{what} needs {bytes} for one run, and the machine could not allocate it now (the \
         memory limit {env} allows it; lower the population or the dimension, or run on a \
         machine with more memory)",
        bytes = crate::limits::Bytes(*.bytes),
        env = crate::limits::MAX_RUN_MEMORY_ENV
    )]
    Allocation {
        /// What needs it, in words.
        what: String,
        /// The bytes it needs (saturated at `u64::MAX`).
        bytes: u64,
    },
    /// A plugin-specific failure (a scenario file that does not parse, ...).
    #[error(transparent)]
    Plugin(#[from] BoxError),
}

impl Error {
    /// Shorthand for [`Error::Param`].
    ///
    /// ```
    /// let e = optbench_core::Error::param("pop_size", 0, "an integer >= 2");
    /// assert_eq!(e.to_string(), "parameter `pop_size` = 0: an integer >= 2");
    /// ```
    pub fn param(key: &str, value: impl std::fmt::Display, allowed: &str) -> Self {
        Error::Param {
            key: key.to_owned(),
            value: value.to_string(),
            allowed: allowed.to_owned(),
        }
    }
}
