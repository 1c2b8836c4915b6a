//! Files an experiment reads (scenario files): where they are found, their content hash,
//! and their copies in the output directory's `inputs/`.
//!
//! A problem declares which of its parameters may name a file
//! (`optbench::Registry::file_param`). A value of such a
//! parameter that names an existing file is found relative to the experiment file that
//! holds it (not the current directory); an absolute path is taken as it is. The value
//! stays as written in the parameters, the labels and the records (it is part of each
//! run's seed); the file's SHA-256 enters the experiment's fingerprint.
//!
//! The runner copies every such file to `OUT/inputs/<first 12 hex digits of its
//! SHA-256>-<file name of the value>` and writes the mapping into `OUT/experiment.toml` as an
//! `[inputs]` table (`"value as written" = "inputs/..."`, relative to that file), so
//! `report` and `--resume` read the copies, wherever the directory has moved.

use crate::error::{Error, Result};
use crate::hash::sha256_hex;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// One file read by one problem.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct InputFile {
    /// The problem's label.
    pub problem: String,
    /// The parameter that names the file.
    pub param: String,
    /// The parameter's value as written.
    pub value: String,
    /// Where it was read from.
    pub path: PathBuf,
    /// SHA-256 of its content, 64 hex digits.
    pub sha256: String,
}

impl InputFile {
    /// The copy's path relative to the output directory: `inputs/<hash12>-<file name of
    /// the value>`.
    pub fn copy_name(&self) -> String {
        let name = Path::new(&self.value)
            .file_name()
            .map_or_else(|| "input".to_owned(), |n| n.to_string_lossy().into_owned());
        format!(
            "{}/{}-{name}",
            crate::layout::INPUTS_DIR,
            &self.sha256[..12]
        )
    }
}

/// Finds the files parameters name: first in an `[inputs]` mapping, then relative to a
/// base directory.
#[derive(Debug, Clone, Default)]
pub struct Locator {
    base: PathBuf,
    copies: BTreeMap<String, PathBuf>,
}

impl Locator {
    /// Relative to the current directory, no mapping (`eval`, `track`, quick runs).
    pub fn cwd() -> Self {
        Locator::default()
    }

    /// The directory relative paths start from (empty: the current directory).
    pub fn base(&self) -> &Path {
        &self.base
    }

    /// Relative to the directory of `file`, with `copies` (`[inputs]`: value as written
    /// to a path relative to `file`'s directory).
    pub fn beside(file: &Path, copies: &BTreeMap<String, PathBuf>) -> Self {
        let base = file.parent().map(Path::to_path_buf).unwrap_or_default();
        Locator {
            copies: copies
                .iter()
                .map(|(k, v)| (k.clone(), base.join(v)))
                .collect(),
            base,
        }
    }

    /// Every mapped copy that is missing, as `(value, path)`.
    pub fn missing(&self) -> Vec<(&str, &Path)> {
        self.copies
            .iter()
            .filter(|(_, p)| !p.is_file())
            .map(|(k, p)| (k.as_str(), p.as_path()))
            .collect()
    }

    /// The file a parameter value names, if it names one that exists.
    pub fn locate(&self, value: &str) -> Option<PathBuf> {
        if let Some(p) = self.copies.get(value) {
            return Some(p.clone());
        }
        let p = self.base.join(value);
        p.is_file().then_some(p)
    }

    /// Reads the file `value` names for parameter `param` of `problem`, if it names one.
    ///
    /// # Errors
    /// The file exists but cannot be read.
    pub fn read(&self, problem: &str, param: &str, value: &str) -> Result<Option<InputFile>> {
        let Some(path) = self.locate(value) else {
            return Ok(None);
        };
        let bytes = std::fs::read(&path).map_err(|e| Error::io(&path, e))?;
        Ok(Some(InputFile {
            problem: problem.to_owned(),
            param: param.to_owned(),
            value: value.to_owned(),
            sha256: sha256_hex(&bytes),
            path,
        }))
    }
}

/// Copies every input into `out/inputs/` (atomically, once per content) and returns the
/// `[inputs]` mapping: value as written to the copy, relative to `out`.
///
/// # Errors
/// A file that cannot be read or written, naming it.
pub fn copy_inputs(out: &Path, inputs: &[InputFile]) -> Result<BTreeMap<String, PathBuf>> {
    let mut mapping = BTreeMap::new();
    for f in inputs {
        let rel = f.copy_name();
        let dest = out.join(&rel);
        if dest != f.path {
            let bytes = std::fs::read(&f.path).map_err(|e| Error::io(&f.path, e))?;
            if sha256_hex(&bytes) != f.sha256 {
                return Err(Error::Invalid {
                    path: f.path.clone(),
                    message: "changed while the experiment was being read; run again".into(),
                });
            }
            crate::io::write_atomic(&dest, &bytes)?;
        }
        mapping.insert(f.value.clone(), PathBuf::from(rel));
    }
    Ok(mapping)
}
