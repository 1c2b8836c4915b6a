//! Reports: from `results.jsonl` records to what a paper needs to say "A beats B".
//!
//! [`render`] writes, under one directory:
//! ```text
//! report.md        tables and charts (linked), readable on its own
//! report.html      the same, self-contained (SVGs inline, no external resources)
//! summary.json     every number, for scripts
//! tables/*.csv     every table
//! charts/*.svg     every chart
//! ioh/             the runs in the IOHprofiler format (see the `ioh` module docs)
//! coco/            runs of COCO's suites in the format cocopp reads ([`coco`], a section)
//! ```
//! `ioh/` and `coco/` are rewritten only when what they are made of changed (a stamp in
//! each holds the hash of their inputs; the rule is in the `output::stamp` module docs).
//! The report is a pure function of files: the records and the stored validation
//! ([`optbench_store::validation`]: sweeps, downstream checks, figures, problem information). It runs
//! no plugin code, so any binary renders results made by any other.
//!
//! Statistics exclude failed runs (they are counted); a run without a finite value counts
//! as `+inf`. Every file is written atomically, temporary file then rename
//! ([`optbench_store::io::write_derived`]: not synced, `report DIR` writes it again). A chart that cannot
//! be drawn is reported (in the report and in [`Rendered::warnings`]) and the other files
//! are still written.
//!
//! [`write_atomic`] is [`optbench_store::io::write_atomic`], re-exported.
//!
//! # The data path
//! ```text
//! records + validation --analysis--> Analysis --model::build--> model (summary.json)
//!   --sections--> blocks (text, tables, charts as data) --Document::draw--> Document
//!   --output::all--> report.md, report.html, tables/*.csv, charts/*.svg, summary.json, ioh/
//!   --Section::files--> a section's own files (coco/, by COCO's suites' section)
//! ```
//! - `analysis`: groups, summaries, tests (the statistics of [`optbench_stats`]).
//! - `model`: the typed model of every number shown; `summary.json` is it serialised.
//! - `sections`: one module per section, model to blocks; the module docs say how to add
//!   a statistic.
//! - `output`: one implementation of its `Output` trait per format; the module docs say
//!   how to add one.
//! - [`tools`]: what every section, built-in or an extension's, builds its blocks with
//!   (the `Doc` builder, the number formats, charts as data).
//! - [`coco`]: the section COCO's suites register (runtime ECDFs per dimension and function
//!   group, the ranking, the `coco/` export), built as any [`Section`] is.

#![forbid(unsafe_code)]
#![deny(missing_docs)]
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod analysis;
mod charts;
mod checks;
pub mod coco;
mod doc;
mod environment;
mod extension;
mod forms;
mod ioh;
mod model;
mod output;
mod partial;
mod sections;
mod settings;
mod suite;
mod text;
pub mod tools;
mod views;

pub use charts::ChartError;
pub use doc::{Block, Cell, Chart, Document, FigureRef, Mark, Table, Tone};
pub use extension::{Extensions, Section, SectionInput, SectionOutput, ViewInput};
pub use optbench_store::io::write_atomic;
pub use output::{Context, Output};
pub use settings::{HolmFamily, ReportSettings};

use optbench_store::record::RunRecord;
use optbench_store::validation::ValidationSet;
pub use optbench_store::{Error, Result};
use std::path::{Path, PathBuf};

/// Draws a downstream check's time series as figures of stacked panels, one panel per
/// [`Series::chart`] name and one line per label; charts whose series carry the same
/// labels share a figure (for the robot: x, y and rotation against the reference in one,
/// the three forces in another). Items are `(figure name, svg or the reason it could not
/// be drawn)`; the figure name joins its chart names with `-`.
///
/// [`Series::chart`]: optbench_core::Series::chart
pub fn series_svgs(
    series: &[optbench_core::Series],
    title_suffix: &str,
) -> Vec<(String, std::result::Result<String, ChartError>)> {
    charts::series_figures(series, title_suffix)
        .into_iter()
        .map(|(chart, _, svg)| (chart, svg))
        .collect()
}

/// Removes the charts and tables of an earlier rendering that this one did not write
/// (another experiment's, or of settings since changed): the files of `charts/` and
/// `tables/` that the directory's manifest lists (optbench wrote them) and this rendering
/// did not write; a user's file there stays, a link is never followed (see
/// [`optbench_store::manifest`]).
///
/// # Errors
/// A listed file that cannot be removed.
fn remove_stale(dir: &Path, written: &[PathBuf]) -> Result<()> {
    use optbench_store::layout::{CHARTS_DIR, TABLES_DIR};
    for sub in [CHARTS_DIR, TABLES_DIR] {
        for path in optbench_store::manifest::listed_in(&dir.join(sub)) {
            if !written.contains(&path) {
                optbench_store::manifest::remove(&path)?;
            }
        }
    }
    Ok(())
}

/// The views as sections see them: each view's name, records and analysis.
fn view_inputs<'a>(
    parts: &'a [(String, Vec<RunRecord>)],
    analyses: &'a [analysis::Analysis<'a>],
) -> Vec<ViewInput<'a>> {
    parts
        .iter()
        .zip(analyses)
        .map(|((n, recs), a)| ViewInput {
            name: n,
            per_iteration: recs
                .iter()
                .any(|r| r.budget.is_some_and(|b| b.iterations.is_some())),
            analysis: a,
            records: recs,
        })
        .collect()
}

/// What [`render`] wrote.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Rendered {
    /// Every file of the report, in order: those written and those of an export kept
    /// because its inputs did not change (see the `ioh` and `coco` settings).
    pub files: Vec<PathBuf>,
    /// Charts that could not be drawn (each names its file and the reason).
    pub warnings: Vec<String>,
}

/// Renders the report of `records` into `dir`, with the stored `validation` (sweeps,
/// downstream checks, figures and what is known of each problem).
///
/// A pure function of its inputs: it runs no plugin code, so the stock binary renders
/// results made by any plugin binary. Problems come in the order of
/// `validation.problems`, then the others by label; the same records give the same
/// files, whatever their order. A check that `settings` ask for but `validation` lacks,
/// failed or is stale (computed with other settings, or on another point than the
/// current best run's) is a line in the report, never an error.
///
/// # Errors
/// Invalid `settings` (naming the key), or a file that cannot be written (naming it).
///
/// ```no_run
/// # fn main() -> optbench_report::Result<()> {
/// use optbench_report::{Extensions, ReportSettings, render};
/// use optbench_store::{layout::ResultsDir, validation};
/// let dir = ResultsDir::new("reports/demo");
/// let (records, _torn) = optbench_store::io::read_results(&dir.results())?;
/// let stored = validation::read(&dir.validation())?;
/// let settings = ReportSettings::default();
/// let out = render(dir.root(), &records, &stored, &settings, &Extensions::default())?;
/// println!("wrote {} files", out.files.len());
/// # Ok(()) }
/// ```
pub fn render(
    dir: &Path,
    records: &[RunRecord],
    validation: &ValidationSet,
    settings: &ReportSettings,
    extensions: &Extensions,
) -> Result<Rendered> {
    settings.check()?;
    let held = hold(dir)?;
    check_problems(records, settings)?;
    let (name, title) = name_and_title(dir, settings);
    // Who made these results (absent file: not stated, no "Environment" section).
    let provenance = optbench_store::provenance::Provenance::read(dir)?;
    let producer = provenance.producers();
    let parts = views::split(records, &settings.views);
    // The validation (sweeps, downstream checks, figures) is of each view's best runs.
    let mut analyses: Vec<analysis::Analysis<'_>> = parts
        .iter()
        .map(|(_, recs)| analysis::analyse(recs, validation, settings))
        .collect();
    let adjusted = adjust_family(&parts, &mut analyses, validation, settings, extensions);
    let view_data = view_inputs(&parts, &analyses);
    let input = SectionInput {
        views: &view_data,
        validation,
        settings,
        adjusted: &[],
    };
    let (extension_blocks, extension_models) = extension_sections(extensions, &input, &adjusted);
    let heads = Heads {
        name: &name,
        title: &title,
        producer: &producer,
    };
    let (blocks, models, after_extensions) = view_sections(
        &parts,
        &analyses,
        validation,
        settings,
        &heads,
        extension_blocks,
    );
    let (blocks, partial, forms) = front_notes(dir, records, blocks, after_extensions);
    let mut blocks = sections::place_figures(blocks, &models);
    sections::files(&mut blocks, settings);
    environment::section(&mut blocks, &provenance);

    let report = model::Report {
        name,
        title,
        producer,
        settings: settings.clone(),
        partial,
        forms,
        body: body(parts.len() == 1 && parts[0].0.is_empty(), models),
        sections: extension_models,
    };
    let document = doc::Document::draw(&report.title, blocks);
    let cx = output::Context {
        dir,
        model: &report,
        doc: &document,
        first: analyses.first(),
        export_inputs: std::sync::OnceLock::new(),
    };
    let out = write_outputs(&cx, settings, extensions)?;
    remove_stale(dir, &out.files)?;
    if let Some(held) = held {
        held.close()?;
    }
    Ok(out)
}

/// The model's body: the one view's model (`single`: no `[[views]]`), else every view's
/// by name.
fn body(single: bool, mut models: Vec<model::ViewModel>) -> model::Body {
    if single {
        model::Body::Single(Box::new(models.pop().unwrap_or_default()))
    } else {
        model::Body::Views {
            views: models
                .into_iter()
                .map(|m| model::NamedView {
                    view: m.view.clone(),
                    summary: m,
                })
                .collect(),
        }
    }
}

/// Writes the built-in outputs, the extension sections' files and the extension outputs,
/// in that order; what was written and the charts that could not be drawn.
///
/// # Errors
/// A file that cannot be written (naming it).
fn write_outputs(
    cx: &output::Context<'_>,
    settings: &ReportSettings,
    extensions: &Extensions,
) -> Result<Rendered> {
    let mut out = Rendered {
        warnings: cx.doc.warnings.clone(),
        ..Rendered::default()
    };
    for o in output::all(settings) {
        out.files.extend(o.write(cx)?);
    }
    for s in &extensions.sections {
        out.files.extend(s.files(cx)?);
    }
    for o in &extensions.outputs {
        out.files.extend(o.write(cx)?);
    }
    Ok(out)
}

/// The hold [`render`] takes of `dir` when its caller does not hold it (a library render),
/// so it writes and removes only what the manifest allows; `None` when the caller holds it.
///
/// # Errors
/// The directory cannot be held.
fn hold(dir: &Path) -> Result<Option<optbench_store::manifest::Owned>> {
    if optbench_store::manifest::held(dir) {
        Ok(None)
    } else {
        optbench_store::claim::open(dir).map(Some)
    }
}

/// `[report] problems` names only problems of `records`.
///
/// # Errors
/// The first name that is not, with an example of the labels.
fn check_problems(records: &[RunRecord], settings: &ReportSettings) -> Result<()> {
    if settings.problems.is_empty() {
        return Ok(());
    }
    let have: std::collections::HashSet<&str> =
        records.iter().map(|r| r.problem.as_str()).collect();
    let Some(unknown) = settings
        .problems
        .iter()
        .find(|p| !have.contains(p.as_str()))
    else {
        return Ok(());
    };
    let example = records.first().map_or_else(String::new, |r| {
        format!(" (labels as in `results.jsonl`, such as `{}`)", r.problem)
    });
    Err(Error::Param {
        target: "[report]".into(),
        message: format!("`problems`: `{unknown}` is not a problem of these results{example}"),
    })
}

/// The experiment's name (the settings', else the directory's) and the report's title.
fn name_and_title(dir: &Path, settings: &ReportSettings) -> (String, String) {
    let name = if settings.name.is_empty() {
        dir.file_name().map_or_else(
            || "experiment".to_owned(),
            |n| n.to_string_lossy().into_owned(),
        )
    } else {
        settings.name.clone()
    };
    let title = if settings.title.is_empty() {
        format!("Benchmark report: {name}")
    } else {
        settings.title.clone()
    };
    (name, title)
}

/// With `[report] holm_family = "report"`, one family of every pairwise test (the report's
/// own in `analyses`, adjusted in place, and those the sections make); returns each
/// section's adjusted p-values, empty ones otherwise.
fn adjust_family(
    parts: &[(String, Vec<RunRecord>)],
    analyses: &mut [analysis::Analysis<'_>],
    validation: &ValidationSet,
    settings: &ReportSettings,
    extensions: &Extensions,
) -> Vec<Vec<f64>> {
    if settings.holm_family != HolmFamily::Report {
        return vec![Vec::new(); extensions.sections.len()];
    }
    let own: Vec<Vec<f64>> = {
        let views = view_inputs(parts, analyses);
        let input = SectionInput {
            views: &views,
            validation,
            settings,
            adjusted: &[],
        };
        extensions
            .sections
            .iter()
            .map(|s| s.tests(&input))
            .collect()
    };
    analysis::one_family(analyses, settings, &own)
}

/// The extension sections' blocks, in order, and their models by section id.
fn extension_sections(
    extensions: &Extensions,
    input: &SectionInput<'_>,
    adjusted: &[Vec<f64>],
) -> (
    Vec<doc::Block>,
    std::collections::BTreeMap<String, serde_json::Value>,
) {
    let mut blocks = Vec::new();
    let mut models = std::collections::BTreeMap::new();
    for (s, adjusted) in extensions.sections.iter().zip(adjusted) {
        let out = s.render(&SectionInput { adjusted, ..*input });
        blocks.extend(out.blocks);
        if let Some(m) = out.model {
            models.insert(s.id().to_owned(), m);
        }
    }
    (blocks, models)
}

/// What the report's own sections say of the experiment: its name, title and producers.
struct Heads<'a> {
    name: &'a str,
    title: &'a str,
    producer: &'a str,
}

/// The report's blocks and each view's model: one view's
/// sections (the extensions' blocks after its title and introduction) or, for several
/// views, a title, a line naming them, the extensions' blocks, then each view nested under
/// its heading.
fn view_sections(
    parts: &[(String, Vec<RunRecord>)],
    analyses: &[analysis::Analysis<'_>],
    validation: &ValidationSet,
    settings: &ReportSettings,
    heads: &Heads<'_>,
    extension_blocks: Vec<doc::Block>,
) -> (Vec<doc::Block>, Vec<model::ViewModel>, usize) {
    let single = parts.len() == 1 && parts[0].0.is_empty();
    let mut blocks = Vec::new();
    let mut models = Vec::new();
    let extensions = extension_blocks.len();
    let mut after_extensions = 0;
    for ((view, recs), a) in parts.iter().zip(analyses) {
        let checks = checks::Checks::from_stored(a, validation, settings, view);
        let m = model::build(view, recs, a, &checks, settings);
        let view_blocks = sections::view(&m, heads.name, heads.title, heads.producer, settings);
        if single {
            blocks = view_blocks;
            // Extension sections come right after the title and the introduction.
            let at = blocks.len().min(2);
            blocks.splice(at..at, extension_blocks.iter().cloned());
            after_extensions = at + extensions;
        } else {
            let heading = format!("View `{view}`: {} runs", recs.len());
            blocks.extend(views::nest(view_blocks, view, heading));
        }
        models.push(m);
    }
    if !single {
        let mut head = vec![
            doc::Block::Heading(1, heads.title.to_owned()),
            doc::Block::Para(format!(
                "Experiment `{}`: {} comparisons (views), each at its own budget and read on \
                 its own, never mixed: {}.",
                heads.name,
                parts.len(),
                parts
                    .iter()
                    .map(|(n, r)| format!("`{n}` ({} runs)", r.len()))
                    .collect::<Vec<_>>()
                    .join(", ")
            )),
        ];
        head.extend(extension_blocks);
        after_extensions = head.len();
        head.append(&mut blocks);
        blocks = head;
    }
    (blocks, models, after_extensions)
}

/// `blocks` with the report's notes: at the top, before any number, the runs of the grid
/// missing from the results; after the extension sections (a suite's runtime ECDFs and
/// ranking, which open the report) at block `after_extensions`, which scalar each
/// statistic uses for problems of other forms, with their feasibility table; and those
/// notes.
fn front_notes(
    dir: &Path,
    records: &[RunRecord],
    mut blocks: Vec<doc::Block>,
    after_extensions: usize,
) -> (
    Vec<doc::Block>,
    Option<partial::Partial>,
    Option<forms::Forms>,
) {
    // The forms' notes first: the missing runs' note goes before them, at the top.
    let forms = forms::forms(records);
    if let Some(f) = &forms {
        let at = after_extensions.min(blocks.len());
        blocks.splice(at..at, forms::blocks(f));
    }
    let partial = optbench_store::grid::Grid::read(dir)
        .ok()
        .and_then(|grid| partial::partial(&grid, records));
    if let Some(p) = &partial {
        let at = blocks.len().min(1);
        blocks.splice(at..at, partial::blocks(p));
    }
    (blocks, partial, forms)
}
