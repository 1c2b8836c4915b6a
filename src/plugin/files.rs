//! The files a plugin runs, hashed into its identity: the resolved program, every
//! argument of its command that names a file (a script: `sh fault.sh`, `node es.mjs`),
//! and the files its `hello` declares (`files`: the Python package lists its modules).
//! Edited code then changes the identity as a new version does, and `run --resume`
//! refuses records made by the old code.

use super::{Launch, SetupError, resolve_program};
use sha2::{Digest, Sha256};
use std::path::{Path, PathBuf};

/// The most bytes of plugin files hashed (a plugin declaring more is refused).
const MAX_BYTES: u64 = 1 << 30;

/// The SHA-256 (hex) over the contents of the files `launch` runs and the `declared`
/// ones (relative to its working directory): each file's own SHA-256, sorted, so the
/// digest does not depend on where the files are (a moved checkout is the same code);
/// `None` when the program cannot be found (the spawn would have failed).
///
/// # Errors
/// A declared file that cannot be read, named.
pub fn digest(launch: &Launch, declared: &[String]) -> Result<Option<String>, SetupError> {
    let Some(program) = launch
        .command
        .first()
        .and_then(|p| resolve_program(p, &launch.cwd))
    else {
        return Ok(None);
    };
    let mut files: Vec<PathBuf> = vec![program];
    files.extend(
        launch.command[1..]
            .iter()
            .map(|a| launch.cwd.join(a))
            .filter(|p| p.is_file()),
    );
    let mut declared_files = Vec::new();
    for name in declared {
        let path = launch.cwd.join(name);
        if !path.is_file() {
            return Err(SetupError::MissingFile {
                name: name.clone(),
                cwd: launch.cwd.clone(),
            });
        }
        declared_files.push(path);
    }
    files.extend(declared_files);
    let mut files: Vec<PathBuf> = files
        .into_iter()
        .map(|p| std::fs::canonicalize(&p).unwrap_or(p))
        .collect();
    files.sort();
    files.dedup();
    let mut total = 0;
    let mut each = Vec::with_capacity(files.len());
    for path in &files {
        each.push(Sha256::digest(read(path, &mut total)?));
    }
    each.sort_unstable();
    let mut hash = Sha256::new();
    for d in &each {
        hash.update(d);
    }
    Ok(Some(format!("sha256:{:x}", hash.finalize())))
}

/// The bytes of `path`, counting them into `total`.
fn read(path: &Path, total: &mut u64) -> Result<Vec<u8>, SetupError> {
    let bytes = std::fs::read(path).map_err(|source| SetupError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    *total += bytes.len() as u64;
    if *total > MAX_BYTES {
        return Err(SetupError::TooLarge {
            mib: MAX_BYTES >> 20,
            path: path.to_path_buf(),
        });
    }
    Ok(bytes)
}
