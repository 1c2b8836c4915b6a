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
use super::doc::{Block, Chart, FigureRef, Table};
use super::model::ViewModel;
use super::settings::ReportSettings;
use super::text::Slugs;
use optbench_store::layout::CHARTS_DIR;

/// A section's blocks being built: headings, paragraphs, lists, tables and charts, with
/// chart file names unique within the document. The built-in sections and the extension
/// sections ([`Section`](crate::Section)) build theirs with it.
///
/// ```
/// use optbench_report::tools::{ChartSpec, Doc, Line};
/// use optbench_report::{Block, Table};
/// let mut d = Doc::for_section("mine");
/// d.h(2, "My section");
/// d.p("One paragraph.");
/// let mut t = Table::new("mine", &["optimiser", "median"]);
/// t.push(vec!["random".into(), 0.5.into()]);
/// d.table(t);
/// d.table(Table::new("empty", &["a"])); // no rows: left out
/// let line = Line { label: "random".into(), points: vec![(1.0, 2.0), (2.0, 1.0)], marker: None };
/// let spec = ChartSpec::Lines {
///     title: "Cost".into(),
///     x_label: "evaluations".into(),
///     y_label: "cost".into(),
///     log_y: None,
///     data: vec![line],
/// };
/// d.chart("cost", "The cost".into(), spec.clone());
/// d.chart("cost", "The cost again".into(), spec);
/// let blocks = d.into_blocks();
/// assert_eq!(blocks.len(), 5);
/// assert!(matches!(&blocks[0], Block::Heading(2, h) if h == "My section"));
/// let files: Vec<&str> = blocks
///     .iter()
///     .filter_map(|b| match b {
///         Block::Chart(c) => Some(c.file()),
///         _ => None,
///     })
///     .collect();
/// assert_eq!(files, ["charts/mine-cost.svg", "charts/mine-cost-2.svg"]);
/// ```
#[derive(Debug)]
pub struct Doc {
    /// The blocks so far.
    pub(crate) blocks: Vec<Block>,
    slugs: Slugs,
    /// What every file stem starts with (an extension section's id and `-`).
    prefix: String,
}

impl Doc {
    /// A document of the report's own sections (file stems as they come).
    pub(crate) fn new() -> Doc {
        Doc {
            blocks: Vec::new(),
            slugs: Slugs::default(),
            prefix: String::new(),
        }
    }

    /// A document of the extension section `id`: its chart file names start with `id-`,
    /// so they never collide with the report's own.
    pub fn for_section(id: &str) -> Doc {
        Doc {
            prefix: format!("{id}-"),
            ..Doc::new()
        }
    }

    /// A heading of `level` (1 is the report's title, a section's heading is 2).
    pub fn h(&mut self, level: u8, text: impl Into<String>) {
        self.blocks.push(Block::Heading(level, text.into()));
    }

    /// A paragraph (Markdown inline syntax: `code`, *emphasis*).
    pub fn p(&mut self, text: impl Into<String>) {
        self.blocks.push(Block::Para(text.into()));
    }

    /// A bulleted list (nothing when empty).
    pub fn list(&mut self, items: Vec<String>) {
        if !items.is_empty() {
            self.blocks.push(Block::List(items));
        }
    }

    /// A table (nothing when it has no rows).
    pub fn table(&mut self, t: Table) {
        if !t.rows.is_empty() {
            self.blocks.push(Block::Table(t));
        }
    }

    /// Any other block, as it is (such as a [`Block::Figure`]).
    pub fn push(&mut self, block: Block) {
        self.blocks.push(block);
    }

    /// A file stem for `label`, safe and distinct from every other stem of the document.
    pub fn name(&mut self, label: &str) -> String {
        self.slugs.make(&format!("{}{label}", self.prefix))
    }

    /// A chart under `charts/<stem>.svg` (the stem made safe and unique, as [`Doc::name`]
    /// makes it), drawn when the report is written; one that cannot be drawn is a line in
    /// the report and a warning.
    pub fn chart(&mut self, stem: &str, title: String, spec: ChartSpec) {
        let stem = self.name(stem);
        self.blocks.push(Block::Chart(Chart {
            title,
            file: format!("{CHARTS_DIR}/{stem}.svg"),
            spec,
        }));
    }

    /// The blocks built, in order (a section's [`SectionOutput::blocks`](crate::SectionOutput)).
    pub fn into_blocks(self) -> Vec<Block> {
        self.blocks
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

/// The family and correction of the per-problem pairwise tests of a view, as a sentence:
/// "Family and correction: Holm over the 10 pairs of each of `a`, `b`." (grouped by the
/// number of pairs), or the report's one family.
pub(crate) fn problem_families(v: &ViewModel) -> String {
    use crate::settings::HolmFamily;
    let with_pairs = || v.problems.iter().filter(|p| !p.pairwise.is_empty());
    if let Some(p) = with_pairs().find(|p| p.family.scope == HolmFamily::Report) {
        return format!("Family and correction: {}.", family_text(&p.family, ""));
    }
    let mut by_size: std::collections::BTreeMap<usize, Vec<String>> = Default::default();
    for p in with_pairs() {
        by_size
            .entry(p.family.tests)
            .or_default()
            .push(p.problem.clone());
    }
    let parts: Vec<String> = by_size
        .iter()
        .map(|(n, problems)| match problems.as_slice() {
            [one] => format!("Holm over the {} of {}", pairs(*n), code(one)),
            _ => format!(
                "Holm over the {} of each of {}",
                pairs(*n),
                problem_list(problems)
            ),
        })
        .collect();
    format!("Family and correction: {}.", parts.join("; "))
}

/// A family of Holm's correction in words: `"Holm over the 10 pairs of <of>"`, or for the
/// report's one family `"Holm over all 74 pairwise tests of the report (...)"`.
pub(crate) fn family_text(f: &crate::model::FamilyModel, of: &str) -> String {
    match f.scope {
        crate::settings::HolmFamily::Problem => format!("Holm over the {} of {of}", pairs(f.tests)),
        crate::settings::HolmFamily::Report => format!(
            "Holm over all {} pairwise tests of the report (every view's rank-sum pairs of each \
             problem and signed-rank pairs across problems, and the tests of the report's extension \
             sections, such as the paper claims' early comparisons, one family: `[report] \
             holm_family = \"report\"`)",
            f.tests
        ),
    }
}

/// `"1 pair"`, `"10 pairs"`.
fn pairs(n: usize) -> String {
    if n == 1 {
        "1 pair".into()
    } else {
        format!("{n} pairs")
    }
}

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
    let mut d = Doc::new();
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

/// The blocks with every [`Block::Figure`] turned into the chart it names, drawn from the
/// model of its view (`views`), or dropped when the report has no such figure.
pub(crate) fn place_figures(blocks: Vec<Block>, views: &[ViewModel]) -> Vec<Block> {
    let mut slugs = Slugs::default();
    blocks
        .into_iter()
        .filter_map(|b| match b {
            Block::Figure(FigureRef::BestPoints { view }) => {
                let v = views.iter().find(|m| m.view == view)?;
                let stem = if view.is_empty() {
                    slugs.make("best_points")
                } else {
                    slugs.make(&format!("best_points-{view}"))
                };
                figures::best_points(
                    v,
                    format!("{}/{stem}.svg", optbench_store::layout::CHARTS_DIR),
                )
            }
            other => Some(other),
        })
        .collect()
}

/// The closing "Files" section.
pub(crate) fn files(blocks: &mut Vec<Block>, settings: &ReportSettings) {
    let mut d = Doc::new();
    overview::files(&mut d, settings);
    blocks.append(&mut d.blocks);
}
