//! The layout of a results directory: every file name optbench writes there, in one place.
//!
//! ```text
//! OUT/.optbench            the marker: optbench wrote this directory, and whether the
//!                          last command that wrote it finished (see [`Marker`])
//! OUT/.optbench-manifest   every file and folder optbench created here (crate::manifest)
//! OUT/experiment.toml      the experiment as run (resolved)
//! OUT/inputs/              copies of the experiment's input files
//! OUT/grid.json            what a record must match (crate::grid)
//! OUT/provenance.json      who ran what, where, when (crate::provenance)
//! OUT/results.jsonl        one line per finished run (crate::record)
//! OUT/validation.jsonl     sweeps, downstream checks, figures (crate::validation)
//! OUT/report.md, report.html, summary.json, tables/, charts/   the report
//! OUT/ioh/, OUT/coco/      the exports for IOHanalyzer and cocopp
//! OUT/plugins/             per-run logs of external plugins
//! ```

use std::path::{Path, PathBuf};

/// The marker of a directory optbench wrote ([`Marker`]).
pub const MARKER_FILE: &str = ".optbench";
/// The manifest: every file and folder optbench created ([`crate::manifest`]).
pub const MANIFEST_FILE: &str = ".optbench-manifest";
/// The lock file of older versions (the lock is now the directory's: [`crate::lock`]).
pub const LOCK_FILE: &str = ".optbench.lock";
/// The experiment as run.
pub const EXPERIMENT_FILE: &str = "experiment.toml";
/// The folder of copied input files.
pub const INPUTS_DIR: &str = "inputs";
/// The grid every record must match.
pub const GRID_FILE: &str = "grid.json";
/// The provenance of every session that wrote the directory.
pub const PROVENANCE_FILE: &str = "provenance.json";
/// The run records.
pub const RESULTS_FILE: &str = "results.jsonl";
/// The stored validation.
pub const VALIDATION_FILE: &str = "validation.jsonl";
/// The report in Markdown.
pub const REPORT_MD: &str = "report.md";
/// The report in HTML.
pub const REPORT_HTML: &str = "report.html";
/// The report's typed model.
pub const SUMMARY_FILE: &str = "summary.json";
/// The report's CSV tables.
pub const TABLES_DIR: &str = "tables";
/// The report's SVG charts.
pub const CHARTS_DIR: &str = "charts";
/// The IOHanalyzer export.
pub const IOH_DIR: &str = "ioh";
/// The cocopp export.
pub const COCO_DIR: &str = "coco";
/// Per-run logs (the stderr of external plugins).
pub const LOGS_DIR: &str = "plugins";

/// Every name optbench writes at the top of a results directory (besides temporaries):
/// what a directory written by an older optbench (before the manifest) may hold, and what
/// is adopted of it (see [`crate::claim`]).
pub const WRITTEN: &[&str] = &[
    MARKER_FILE,
    MANIFEST_FILE,
    LOCK_FILE,
    EXPERIMENT_FILE,
    INPUTS_DIR,
    GRID_FILE,
    PROVENANCE_FILE,
    RESULTS_FILE,
    VALIDATION_FILE,
    REPORT_MD,
    REPORT_HTML,
    SUMMARY_FILE,
    TABLES_DIR,
    CHARTS_DIR,
    IOH_DIR,
    COCO_DIR,
    LOGS_DIR,
];

/// The state a directory's marker records: whether the last command that wrote into it
/// finished. A command that writes marks the directory [`Marker::Writing`] first and
/// [`Marker::Complete`] when it is done, so an interrupted one (a `kill -9` in a merge)
/// leaves a directory the report can refuse or flag.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Marker {
    /// Every command that wrote here finished.
    Complete,
    /// This command was writing and did not finish.
    Writing(String),
}

impl Marker {
    /// The marker's text.
    fn text(&self) -> String {
        match self {
            Marker::Complete => "optbench results directory\ncomplete\n".to_owned(),
            Marker::Writing(command) => {
                format!("optbench results directory\nwriting {command}\n")
            }
        }
    }

    /// Reads `dir`'s marker: `None` when there is none (or it is not optbench's).
    pub fn read(dir: &Path) -> Option<Self> {
        let path = dir.join(MARKER_FILE);
        let text = crate::file::read_text(&path, 4096).ok().flatten()?;
        let mut lines = text.lines();
        if lines.next() != Some("optbench results directory") {
            return None;
        }
        match lines.next() {
            Some("complete") => Some(Marker::Complete),
            Some(w) => Some(Marker::Writing(
                w.strip_prefix("writing ").unwrap_or(w).to_owned(),
            )),
            None => Some(Marker::Complete),
        }
    }

    /// Writes it into `dir`, atomically.
    ///
    /// # Errors
    /// The marker cannot be written.
    pub fn write(&self, dir: &Path) -> crate::Result<()> {
        crate::file::replace(&dir.join(MARKER_FILE), self.text().as_bytes())
    }
}

/// A results directory: its path and the paths of its files.
///
/// ```
/// use optbench_store::layout::ResultsDir;
/// let d = ResultsDir::new("reports/paper");
/// assert!(d.results().ends_with("results.jsonl"));
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ResultsDir {
    root: PathBuf,
}

impl ResultsDir {
    /// The directory at `root`.
    pub fn new(root: impl Into<PathBuf>) -> Self {
        Self { root: root.into() }
    }

    /// The directory itself.
    pub fn root(&self) -> &Path {
        &self.root
    }

    /// `results.jsonl`.
    pub fn results(&self) -> PathBuf {
        self.root.join(RESULTS_FILE)
    }

    /// `experiment.toml`.
    pub fn experiment(&self) -> PathBuf {
        self.root.join(EXPERIMENT_FILE)
    }

    /// `grid.json`.
    pub fn grid(&self) -> PathBuf {
        self.root.join(GRID_FILE)
    }

    /// `provenance.json`.
    pub fn provenance(&self) -> PathBuf {
        self.root.join(PROVENANCE_FILE)
    }

    /// `validation.jsonl`.
    pub fn validation(&self) -> PathBuf {
        self.root.join(VALIDATION_FILE)
    }

    /// `inputs/`.
    pub fn inputs(&self) -> PathBuf {
        self.root.join(INPUTS_DIR)
    }

    /// `report.md`.
    pub fn report_md(&self) -> PathBuf {
        self.root.join(REPORT_MD)
    }

    /// `plugins/`: the logs of external plugins.
    pub fn logs(&self) -> PathBuf {
        self.root.join(LOGS_DIR)
    }
}
