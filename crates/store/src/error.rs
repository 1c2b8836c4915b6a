//! The store's error type: what can go wrong reading or writing a results directory.

use std::path::PathBuf;

/// `Result` with the store's [`Error`].
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// A results directory, one of its files or a stored value that cannot be used. Each
/// variant names the path and what to fix.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum Error {
    /// An input or output failure, with the path it concerns.
    #[error("{path}: {source}", path = .path.display())]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// A line of a results (or validation) file that does not parse or does not belong.
    #[error("{path}:{line}: {message}", path = .path.display())]
    Results {
        /// The file.
        path: PathBuf,
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A stored file or directory that is not what it must be (a grid that does not
    /// parse, a directory optbench may not write to, a device where a file must be).
    #[error("{path}: {message}", path = .path.display())]
    Invalid {
        /// The file or directory.
        path: PathBuf,
        /// What is wrong and what is allowed.
        message: String,
    },
    /// A setting of a stored computation (sweep grid, window) that is out of range.
    #[error("{target}: {message}")]
    Param {
        /// The settings table it belongs to (`[report.sweep]`).
        target: String,
        /// The key, its value and what is allowed.
        message: String,
    },
    /// Another process holds the directory's lock (see [`crate::lock`]).
    #[error(
        "{dir}: another optbench process is using this directory (it holds the directory's \
         lock); wait for it to finish, or write elsewhere",
        dir = .dir.display()
    )]
    Locked {
        /// The directory.
        dir: PathBuf,
    },
}

impl Error {
    /// Wraps an I/O error with its path.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        Error::Io {
            path: path.into(),
            source,
        }
    }

    /// A stored file or directory that is not what it must be.
    pub fn invalid(path: impl Into<PathBuf>, message: impl Into<String>) -> Self {
        Error::Invalid {
            path: path.into(),
            message: message.into(),
        }
    }
}
