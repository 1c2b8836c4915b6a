//! The report's outputs: each writes one format of the drawn [`Document`] (or of the
//! model) into the report directory, behind one trait, [`Output`]. The COCO export is
//! written by the COCO suites' section (the `coco` module), not listed in [`all`].
//!
//! [`all`] lists the outputs a report writes, in order; [`super::render`] fans the
//! document out to each. An output reads the [`Context`] only: the model, the drawn
//! document and, for the exports that need every run's trace (IOH, COCO), the analysis
//! of the first view. None runs plugin code. The exports are rewritten only when their
//! inputs changed (a stamp in `ioh/` and `coco/`; the rule is in the `stamp` module).
//!
//! # Adding an output format
//! 1. Write a unit struct implementing [`Output`] in a module of its own here (see
//!    [`markdown`] for a document format, [`summary`] for one written from the model).
//!    Write files with [`Context::write`], which writes atomically and records the path.
//! 2. Add it to [`all`] (behind a [`ReportSettings`] switch if it is optional).
//! 3. Test it on a small report (`tests/report.rs` has the helpers): that the files
//!    exist and that a reader of the format loads them.

mod charts;
pub(crate) mod exports;
mod html;
mod markdown;
pub(crate) mod stamp;
mod summary;
mod tables;

use super::analysis::Analysis;
use super::doc::Document;
use super::model::Report;
use super::settings::ReportSettings;
use optbench_store::Result;
use optbench_store::io::write_derived;
use std::path::{Path, PathBuf};

/// What an output reads: the report directory, the drawn document and the model.
#[derive(Debug)]
pub struct Context<'a> {
    /// The report directory.
    pub(crate) dir: &'a Path,
    /// The model (`summary.json`).
    pub(crate) model: &'a Report,
    /// The document, charts drawn.
    pub(crate) doc: &'a Document,
    /// The analysis of the first view (the exports need every run's trace).
    pub(crate) first: Option<&'a Analysis<'a>>,
    /// The hash of the exports' inputs, computed once for both (see `stamp`).
    pub(crate) export_inputs: std::sync::OnceLock<String>,
}

impl Context<'_> {
    /// The report directory.
    pub fn dir(&self) -> &Path {
        self.dir
    }

    /// The document, charts drawn.
    pub fn doc(&self) -> &Document {
        self.doc
    }

    /// The model as JSON (what `summary.json` holds).
    pub fn model_json(&self) -> serde_json::Value {
        serde_json::to_value(self.model).unwrap_or_default()
    }

    /// Writes `bytes` to `relative` under the report directory, atomically, and returns
    /// the path written.
    pub fn write(&self, relative: &str, bytes: &[u8]) -> Result<PathBuf> {
        let path = self.dir.join(relative);
        write_derived(&path, |w| w.write_all(bytes))?;
        Ok(path)
    }

    /// The hash of what the exports read of the first view (`stamp::inputs`).
    pub(crate) fn export_inputs(&self) -> String {
        self.export_inputs
            .get_or_init(|| self.first.map(stamp::inputs).unwrap_or_default())
            .clone()
    }
}

/// One output format: the built-in ones (listed in `output::all`) and the extension outputs
/// ([`crate::Extensions::outputs`]).
pub trait Output: Send + Sync {
    /// Writes its files; returns them in the order written.
    ///
    /// # Errors
    /// A file that cannot be written (naming it).
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>>;
}

/// The outputs a report with `settings` writes, in order: charts (SVG), tables (CSV),
/// Markdown, HTML, `summary.json`, then the IOH export when switched on.
pub(crate) fn all(settings: &ReportSettings) -> Vec<Box<dyn Output>> {
    let mut out: Vec<Box<dyn Output>> = vec![
        Box::new(charts::Svg),
        Box::new(tables::Csv),
        Box::new(markdown::Markdown),
        Box::new(html::Html),
        Box::new(summary::Json),
    ];
    if settings.ioh {
        out.push(Box::new(exports::Ioh));
    }
    out
}
