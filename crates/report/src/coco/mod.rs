//! The COCO suites' part of a report, a [`Section`] their problems register
//! ([`CocoSuites`]): the runtime ECDFs per dimension and function group, as cocopp opens
//! its report, the ranking they give, and the `coco/` export cocopp reads.
//!
//! - `ecdf`: the aggregation (51 targets, cocopp's five function groups, the ranking).
//! - `section`: its blocks (one figure of six panels per suite and dimension, the ranking,
//!   the table).
//! - `export`: the runs in the COCO format (`coco/<optimizer>/`).
//!
//! The application registers the section for the problem ids of [`SUITES`]
//! (`Registry::add_section`), as the path problem registers the paper's claims; an
//! experiment of other problems asks for it with `[report] sections = ["coco"]`.

mod ecdf;
mod export;
mod section;

pub use export::SUITES;
pub(crate) use export::export;

use crate::output::{Context, Output};
use crate::plugin::{Section, SectionInput, SectionOutput};
use optbench_store::Result;
use serde::Serialize;
use std::path::PathBuf;

/// The section "runtime ECDFs per dimension and function group" of COCO's suites
/// (`bbob`, `bbob-boxed`, `bbob-largescale`, `bbob-mixint`), placed right after the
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

/// The name cocopp gives the cell (a function in a dimension, instances pooled) of a
/// problem of COCO's suites: `f1 2-D` on bbob, `bbob-mixint f1 5-D` on the others (a
/// report may hold several suites); `None` for any other problem.
pub(crate) fn cell_name(p: &crate::analysis::ProblemAnalysis<'_>) -> Option<String> {
    let b = export::coco_problem(p)?;
    let name = format!("f{} {}-D", b.function, b.dim);
    Some(if b.suite == "bbob" {
        name
    } else {
        format!("{} {name}", b.suite)
    })
}

impl Section for CocoSuites {
    fn id(&self) -> &str {
        "coco"
    }

    fn render(&self, input: &SectionInput<'_>) -> SectionOutput {
        let views: Vec<ViewCells> = input
            .views
            .iter()
            .map(|v| ViewCells {
                view: v.name.to_owned(),
                cells: ecdf::cells(v.analysis),
            })
            .filter(|v| !v.cells.is_empty())
            .collect();
        if views.is_empty() {
            return SectionOutput::default();
        }
        let several = input.views.len() > 1;
        let mut d = crate::sections::Doc::default();
        for v in &views {
            section::blocks(&mut d, &v.view, several, &v.cells);
        }
        let model = Model { views };
        SectionOutput {
            blocks: d.blocks,
            model: serde_json::to_value(&model).ok(),
        }
    }

    fn files(&self, cx: &Context<'_>) -> Result<Vec<PathBuf>> {
        if cx.model.settings.coco {
            crate::output::Coco.write(cx)
        } else {
            Ok(Vec::new())
        }
    }
}
