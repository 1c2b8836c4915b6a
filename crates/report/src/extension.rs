//! A report's extensions, what it has beyond its own sections and formats: extension
//! sections ([`Section`]) and output formats ([`Output`](crate::Output)), passed to
//! [`render`](crate::render) in [`Extensions`]. An extension section builds its blocks
//! with the tools of the report's own ([`crate::tools`]).
//!
//! A section reads what the report's own sections read, the analysis of every view
//! ([`crate::analysis`]), the stored validation and the settings, and returns text and
//! tables for the top of the report (after the introduction) and, optionally, its own
//! model for `summary.json` (under the section's id), and may write files of its own
//! beside the report ([`Section::files`]: the COCO suites' `coco/`). A section, like the
//! report, is a pure function of files: it runs no plugin code and reads no file.
//!
//! Which sections a report has is the caller's choice: the application adds those that
//! its registry names for the problems of the experiment (the path problem's claims, the
//! COCO suites' ECDFs and export, [`crate::coco::CocoSuites`]) and those the experiment
//! file asks for.

use crate::analysis::Analysis;
use crate::doc::Block;
use crate::output::{Context, Output};
use crate::settings::ReportSettings;
use optbench_store::Result;
use optbench_store::record::RunRecord;
use optbench_store::validation::ValidationSet;
use std::path::PathBuf;
use std::sync::Arc;

/// One view of the report, as a section sees it.
#[derive(Debug, Clone, Copy)]
pub struct ViewInput<'a> {
    /// The view's name (empty without `[[views]]`).
    pub name: &'a str,
    /// Whether the view's budget limits iterations (the paper's per-iteration view).
    pub per_iteration: bool,
    /// The view's records.
    pub records: &'a [RunRecord],
    /// Its analysis.
    pub analysis: &'a Analysis<'a>,
}

/// What a section reads.
#[derive(Debug, Clone, Copy)]
pub struct SectionInput<'a> {
    /// Every view, in the report's order.
    pub views: &'a [ViewInput<'a>],
    /// The stored validation (sweeps, downstream checks, figures, problem information).
    pub validation: &'a ValidationSet,
    /// The report's settings.
    pub settings: &'a ReportSettings,
    /// With `[report] holm_family = "report"`: the Holm-adjusted p of each test
    /// [`Section::tests`] gave, in its order, adjusted in the report's one family with every
    /// pairwise test of the report. Empty otherwise (and when [`Section::tests`] is asked).
    pub adjusted: &'a [f64],
}

/// What a section gives the report.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SectionOutput {
    /// Its blocks (headings, paragraphs, lists, tables), placed after the introduction.
    pub blocks: Vec<Block>,
    /// Its model, stored in `summary.json` under `sections.<id>` (`None`: nothing).
    pub model: Option<serde_json::Value>,
}

/// An extension section: a report section beyond the report's own (the paper's claims
/// are the path problem's, the runtime ECDFs and the COCO export those of COCO's suites).
///
/// # Implementing
/// Deterministic in its input (the same files give the same bytes); no panics (a
/// missing number is "n/a", a claim without data "not tested"); no I/O in `render`.
pub trait Section: Send + Sync {
    /// The section's id: its key in `summary.json` and its name in `[report] sections`.
    fn id(&self) -> &str;

    /// The section of this report.
    fn render(&self, input: &SectionInput<'_>) -> SectionOutput;

    /// The raw p-values of the tests the section makes beyond the report's own, in an
    /// order of its choosing: with `[report] holm_family = "report"` they join the
    /// report's one family, and [`render`](Section::render) then reads their adjusted
    /// values in [`SectionInput::adjusted`]. Default: none.
    fn tests(&self, input: &SectionInput<'_>) -> Vec<f64> {
        let _ = input;
        Vec::new()
    }

    /// Writes the section's own files beside the report (an export), after the report's
    /// outputs, with [`Context::write`]; returns them in the order written. Default: none.
    ///
    /// # Errors
    /// A file that cannot be written (naming it).
    fn files(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        let _ = cx;
        Ok(Vec::new())
    }
}

/// The sections and outputs a report has beyond its own.
#[derive(Default)]
pub struct Extensions {
    /// Sections, in order.
    pub sections: Vec<Arc<dyn Section>>,
    /// Output formats, written after the built-in ones.
    pub outputs: Vec<Arc<dyn Output>>,
}

impl std::fmt::Debug for Extensions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let ids: Vec<&str> = self.sections.iter().map(|s| s.id()).collect();
        f.debug_struct("Extensions")
            .field("sections", &ids)
            .field("outputs", &self.outputs.len())
            .finish()
    }
}
