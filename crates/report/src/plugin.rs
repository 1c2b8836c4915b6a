//! What a plugin brings to a report: sections ([`Section`]) and output formats
//! ([`Output`](crate::Output)), passed to [`render`](crate::render) in [`Extensions`].
//!
//! A section reads what the report's own sections read, the analysis of every view
//! ([`crate::analysis`]), the stored validation and the settings, and returns text and
//! tables for the top of the report (after the introduction) and, optionally, its own
//! model for `summary.json` (under the section's id). A section, like the report, is a
//! pure function of files: it runs no plugin code and reads no file.
//!
//! Which sections a report has is the caller's choice: the application adds those that
//! its registry names for the problems of the experiment (the path problem's claims) and
//! those the experiment file asks for.

use crate::analysis::Analysis;
use crate::doc::Block;
use crate::output::Output;
use crate::settings::ReportSettings;
use optbench_store::record::RunRecord;
use optbench_store::validation::ValidationSet;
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

/// A report section a plugin brings (the paper's claims are the path problem's).
///
/// # Implementing
/// Deterministic in its input (the same files give the same bytes); no panics (a
/// missing number is "n/a", a claim without data "not tested"); no I/O.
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
