//! The sections of the report: each turns part of the model ([`super::model`]) into
//! document blocks (text, typed tables, charts as data). A section reads the model only;
//! it computes no statistic, reads no file and runs no plugin code.
//!
//! # Adding a statistic
//! 1. Compute it where the data are: a function in [`optbench_stats`] (tested against an
//!    independent reference), called from the analysis ([`super::analysis`]) or the
//!    model builder ([`super::model`]) with the records of one problem or optimiser.
//! 2. Give it a field of the model (a typed struct; it is then in `summary.json`).
//! 3. Show it: a table column or a sentence in the section that owns the topic (or a new
//!    section module here, listed in [`view`]). The CSV, Markdown and HTML outputs follow
//!    by themselves.

mod across;
mod aggregate;
mod downstream;
mod figures;
mod overview;
mod plugins;
mod power;
mod profiles;
mod quality;
mod results;
mod sweeps;

use super::charts::ChartSpec;
use super::doc::{Block, Chart, Table};
use super::model::ViewModel;
use super::settings::ReportSettings;
use super::text::Slugs;
use optbench_store::layout::CHARTS_DIR;

/// A document being built: blocks, with unique chart file names.
#[derive(Debug, Default)]
pub(crate) struct Doc {
    /// The blocks so far.
    pub(crate) blocks: Vec<Block>,
    slugs: Slugs,
}

impl Doc {
    /// A heading.
    pub(crate) fn h(&mut self, level: u8, text: impl Into<String>) {
        self.blocks.push(Block::Heading(level, text.into()));
    }

    /// A paragraph.
    pub(crate) fn p(&mut self, text: impl Into<String>) {
        self.blocks.push(Block::Para(text.into()));
    }

    /// A bulleted list (nothing when empty).
    pub(crate) fn list(&mut self, items: Vec<String>) {
        if !items.is_empty() {
            self.blocks.push(Block::List(items));
        }
    }

    /// A table (nothing when it has no rows).
    pub(crate) fn table(&mut self, t: Table) {
        if !t.rows.is_empty() {
            self.blocks.push(Block::Table(t));
        }
    }

    /// A file stem for `label`, safe and distinct from every other stem of the document.
    pub(crate) fn name(&mut self, label: &str) -> String {
        self.slugs.make(label)
    }

    /// A chart under `charts/<stem>.svg` (the stem made safe and unique).
    pub(crate) fn chart(&mut self, stem: &str, title: String, spec: ChartSpec) {
        let stem = self.slugs.make(stem);
        self.blocks.push(Block::Chart(Chart {
            title,
            file: format!("{CHARTS_DIR}/{stem}.svg"),
            spec,
        }));
    }
}

/// A list of problem labels as inline code, the first [`LISTED`] and a count of the rest
/// (a suite has thousands).
pub(crate) fn problem_list(problems: &[String]) -> String {
    let mut text: Vec<String> = problems.iter().take(LISTED).map(|p| code(p)).collect();
    if problems.len() > LISTED {
        text.push(format!("and {} more", problems.len() - LISTED));
    }
    text.join(", ")
}

/// At most this many problems are named in a sentence.
const LISTED: usize = 12;

/// Text as inline code.
pub(crate) fn code(s: &str) -> String {
    format!("`{}`", s.replace('`', "'"))
}

/// The blocks of one view, under a level-1 `title`.
pub(crate) fn view(
    v: &ViewModel,
    name: &str,
    title: &str,
    producer: &str,
    settings: &ReportSettings,
) -> Vec<Block> {
    let mut d = Doc::default();
    overview::intro(&mut d, v, name, title, producer);
    overview::experiment(&mut d, v, settings);
    // The per-problem detail: of every problem unless the view is aggregated, or of the
    // problems `settings.problems` names.
    let only;
    let detail = if !settings.problems.is_empty() {
        only = v.only(&settings.problems);
        Some(&only)
    } else {
        v.aggregate.is_none().then_some(v)
    };
    if let Some(agg) = &v.aggregate {
        aggregate::section(&mut d, v, agg);
    }
    if let Some(dv) = detail {
        if !settings.problems.is_empty() {
            d.p(format!(
                "The per-problem sections below are of {} only (`[report] problems`, \
                 `optbench report DIR --problem ID`).",
                problem_list(&settings.problems)
            ));
        }
        overview::verdicts(&mut d, dv, settings.alpha);
        results::final_values(&mut d, dv);
        results::convergence(&mut d, dv);
        results::fixed_budget(&mut d, dv);
        results::fixed_target(&mut d, dv, settings);
        results::pairwise(&mut d, dv);
        power::section(&mut d, dv, settings.alpha, settings.minimal_a12);
    }
    across::section(&mut d, v, settings.alpha);
    profiles::section(&mut d, v);
    if let Some(dv) = detail {
        quality::section(&mut d, dv);
    }
    if !v.notes.validation.is_empty() {
        d.h(2, "Validation");
        d.p(
            "What is wrong with the stored validation (`validation.jsonl`); the sections below show \
             what it holds:",
        );
        d.list(v.notes.validation.clone());
    }
    if let Some(dv) = detail {
        sweeps::section(&mut d, dv, settings);
        downstream::section(&mut d, dv);
        figures::section(&mut d, dv);
    }
    plugins::section(&mut d, v);
    d.blocks
}

/// The closing "Files" section.
pub(crate) fn files(blocks: &mut Vec<Block>, settings: &ReportSettings) {
    let mut d = Doc::default();
    overview::files(&mut d, settings);
    blocks.append(&mut d.blocks);
}
