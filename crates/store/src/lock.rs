//! One writer per results directory: an OS lock on `DIR/.optbench.lock`.
//!
//! `run`, `report` and `merge` hold an exclusive advisory lock ([`std::fs::File::try_lock`]:
//! `flock` on Unix, `LockFileEx` on Windows) on the lock file for as long as they write
//! into the directory. A second process does not wait: it fails at once with an error
//! naming the directory. The operating system releases the lock when the holder exits,
//! however it exits (a `kill -9` included), so nothing is ever left to clean by hand; the
//! empty lock file itself may stay and means nothing.

use crate::error::{Error, Result};
use std::fs::{File, OpenOptions, TryLockError};
use std::path::{Path, PathBuf};

pub use crate::layout::LOCK_FILE;

/// A held lock; dropping it releases the directory.
#[derive(Debug)]
pub struct DirLock {
    dir: PathBuf,
    _file: File,
}

impl DirLock {
    /// Creates `dir` if needed and locks it.
    ///
    /// # Errors
    /// [`Error::Locked`] if another process holds the lock; [`Error::Io`] if the directory
    /// or the lock file cannot be created.
    pub fn acquire(dir: &Path) -> Result<Self> {
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        let path = dir.join(LOCK_FILE);
        let file = OpenOptions::new()
            .create(true)
            .truncate(false)
            .write(true)
            .open(&path)
            .map_err(|e| Error::io(&path, e))?;
        match file.try_lock() {
            Ok(()) => Ok(DirLock {
                dir: dir.to_path_buf(),
                _file: file,
            }),
            Err(TryLockError::WouldBlock) => Err(Error::Locked {
                dir: dir.to_path_buf(),
            }),
            Err(TryLockError::Error(e)) => Err(Error::io(&path, e)),
        }
    }

    /// The locked directory.
    pub fn dir(&self) -> &Path {
        &self.dir
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// flock locks belong to the open file description: a second open in the same process
    /// conflicts like another process would, and dropping the first frees the directory.
    #[test]
    fn second_holder_is_refused_until_the_first_drops() {
        let dir = tempfile::tempdir().unwrap();
        let first = DirLock::acquire(dir.path()).unwrap();
        let err = DirLock::acquire(dir.path()).unwrap_err();
        assert!(matches!(err, Error::Locked { .. }), "{err}");
        assert!(err.to_string().contains(&dir.path().display().to_string()));
        drop(first);
        DirLock::acquire(dir.path()).unwrap();
    }
}
