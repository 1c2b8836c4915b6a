//! The COCO suites' part of a report, a [`Section`] their problems register
//! ([`CocoSuites`]): the runtime ECDFs per dimension and function group, as cocopp opens
//! its report, the ranking they give, and the `coco/` export cocopp reads.
//!
//! - `ecdf`: the aggregation (cocopp's targets and function groups per suite, the
//!   ranking).
//! - `section`: its blocks (one figure of six panels per suite and dimension, the ranking,
//!   the table).
//! - `fronts`: the final fronts of two-objective runs on the problems asked for.
//! - `export`: the runs in the COCO format (`coco/<optimizer>/`), with `biobj` for the
//!   two-objective suites and `format` for what both share; the `Coco` output writes it
//!   behind a stamp.
//!
//! Which problems are COCO's, and their kinds, targets and groups, is `crate::suite`'s.
//!
//! The application registers the section for the problem ids of [`SUITES`]
//! (`Registry::add_section`), as the path problem registers the paper's claims; an
//! experiment of other problems asks for it with `[report] sections = ["coco"]`.

mod biobj;
mod ecdf;
mod export;
mod format;
mod fronts;
mod section;

pub use crate::suite::SUITES;

use crate::extension::{Section, SectionInput, SectionOutput};
use crate::output::{Context, Output, exports};
use optbench_store::Result;
use optbench_store::layout::COCO_DIR;
use serde::Serialize;
use std::path::PathBuf;

/// The section "runtime ECDFs per dimension and function group" of COCO's suites
/// ([`SUITES`]: one objective, noisy, constrained, two objectives), placed right after the
/// report's introduction; its model is `sections.coco` of `summary.json`, and it writes
/// `coco/` (unless `[report] coco = false`). Nothing for a report without runs on those
/// suites.
#[derive(Debug, Clone, Copy, Default)]
pub struct CocoSuites;

/// The model of the section: the aggregated cells of every view with runs on COCO's
/// suites.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct Model {
    /// In the report's order.
    views: Vec<ViewCells>,
}

/// The cells of one view.
#[derive(Debug, Clone, PartialEq, Serialize)]
struct ViewCells {
    /// The view's name (empty without `[[views]]`).
    view: String,
    /// Its (suite, dimension, functions) cells.
    cells: Vec<ecdf::SuiteCell>,
}

/// The COCO export's format version, in its stamp: bump it when `export::export` writes
/// other bytes for the same inputs (2: constraint evaluations in the second column, the
/// noisy, constrained and two-objective suites; 3: bbob-constrained from COCO's logged
/// value, `form.penalized_trace`, with `.tdat` rows triggered by objective plus constraint
/// evaluations).
const COCO_FORMAT: u32 = 3;

/// `coco/`: the runs of COCO's suites in the COCO format, rewritten only when its inputs
/// changed (the stamp's rule).
struct Coco;

impl Output for Coco {
    fn write(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        exports::write_first_view(cx, COCO_DIR, "coco", COCO_FORMAT, export::export)
    }
}

impl Section for CocoSuites {
    fn id(&self) -> &str {
        "coco"
    }

    fn render(&self, input: &SectionInput<'_>) -> SectionOutput {
        let views: Vec<(ViewCells, &crate::analysis::Analysis<'_>)> = input
            .views
            .iter()
            .map(|v| {
                let cells = ViewCells {
                    view: v.name.to_owned(),
                    cells: ecdf::cells(v.analysis),
                };
                (cells, v.analysis)
            })
            .filter(|(v, _)| !v.cells.is_empty())
            .collect();
        if views.is_empty() {
            return SectionOutput::default();
        }
        let several = input.views.len() > 1;
        let mut d = crate::sections::Doc::new();
        for (v, analysis) in &views {
            section::blocks(&mut d, &v.view, several, &v.cells);
            fronts::blocks(&mut d, analysis, &input.settings.problems);
        }
        let views = views.into_iter().map(|(v, _)| v).collect();
        let model = Model { views };
        SectionOutput {
            blocks: d.blocks,
            model: serde_json::to_value(&model).ok(),
        }
    }

    fn files(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        if cx.model.settings.coco {
            Coco.write(cx)
        } else {
            Ok(Vec::new())
        }
    }
}
