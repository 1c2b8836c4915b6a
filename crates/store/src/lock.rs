//! One writer per results directory: an OS lock on the directory itself.
//!
//! `run`, `validate`, `report` and `merge` (its output) hold an exclusive advisory lock
//! ([`std::fs::File::try_lock`], `flock` on Unix) on the directory, opened read-only, for
//! as long as they write into it; `merge` holds a shared lock on each input, so readers
//! of a directory exclude its writers but not each other, and a read-only directory (an
//! archived shard) can be read. Locking the directory rather than a file in it means no
//! file can be deleted to let a second writer in, and a reader writes nothing. A second
//! process does not wait: it fails at once with an error naming the directory. The
//! operating system releases the lock when the holder exits, however it exits (a
//! `kill -9` included), so nothing is ever left to clean by hand.

use crate::error::{Error, Result};
use std::fs::{File, TryLockError};
use std::path::{Path, PathBuf};

/// A held lock; dropping it releases the directory.
#[derive(Debug)]
pub struct DirLock {
    dir: PathBuf,
    _file: File,
}

impl DirLock {
    /// Creates `dir` if needed and locks it for writing.
    ///
    /// # Errors
    /// [`Error::Locked`] if another process holds a lock on it; [`Error::Invalid`] if it
    /// exists and is not a directory; [`Error::Io`] if it cannot be created or opened.
    pub fn acquire(dir: &Path) -> Result<Self> {
        if dir.exists() && !dir.is_dir() {
            return Err(Error::invalid(
                dir,
                "exists and is not a directory; `out` must name a directory",
            ));
        }
        std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
        Self::lock(dir, true)
    }

    /// Locks an existing `dir` for reading: other readers may hold it too, no writer can.
    /// Writes nothing, so a read-only directory can be read.
    ///
    /// # Errors
    /// [`Error::Locked`] if a writer holds it; [`Error::Io`] if it cannot be opened.
    pub fn shared(dir: &Path) -> Result<Self> {
        Self::lock(dir, false)
    }

    fn lock(dir: &Path, exclusive: bool) -> Result<Self> {
        let file = File::open(dir).map_err(|e| Error::io(dir, e))?;
        let locked = if exclusive {
            file.try_lock()
        } else {
            file.try_lock_shared()
        };
        match locked {
            Ok(()) => Ok(DirLock {
                dir: dir.to_path_buf(),
                _file: file,
            }),
            Err(TryLockError::WouldBlock) => Err(Error::Locked {
                dir: dir.to_path_buf(),
            }),
            Err(TryLockError::Error(e)) => Err(Error::io(dir, e)),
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

    /// The lock is the directory's: deleting every file in it lets no second writer in.
    #[test]
    fn deleting_files_does_not_release_the_lock() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join(".optbench.lock"), b"").unwrap();
        let _held = DirLock::acquire(dir.path()).unwrap();
        for e in std::fs::read_dir(dir.path()).unwrap() {
            std::fs::remove_file(e.unwrap().path()).unwrap();
        }
        assert!(matches!(
            DirLock::acquire(dir.path()),
            Err(Error::Locked { .. })
        ));
        assert!(matches!(
            DirLock::shared(dir.path()),
            Err(Error::Locked { .. })
        ));
    }

    /// Readers share; a reader keeps writers out; a shared lock writes nothing.
    #[test]
    fn readers_share_and_exclude_writers() {
        let dir = tempfile::tempdir().unwrap();
        let a = DirLock::shared(dir.path()).unwrap();
        let b = DirLock::shared(dir.path()).unwrap();
        assert!(matches!(
            DirLock::acquire(dir.path()),
            Err(Error::Locked { .. })
        ));
        drop((a, b));
        assert_eq!(std::fs::read_dir(dir.path()).unwrap().count(), 0);
        DirLock::acquire(dir.path()).unwrap();
    }
}
