//! The blocks of the COCO suites' section: pictures first, as cocopp opens its report (one
//! figure per suite and dimension: the runtime ECDF over all functions and over each of
//! cocopp's five function groups, every optimiser in each), then the ranking, then the
//! definitions and the table (see `coco::ecdf` for the definitions).

use super::ecdf::SuiteCell;
use crate::charts::{ChartSpec, Curve, EcdfPanel};
use crate::doc::Table;
use crate::sections::Doc;
use crate::text::short;

/// A panel's short caption: the functions and the group's key (`f1-f5 separable`).
fn panel_title(c: &SuiteCell) -> String {
    let range = c.functions.split(" (").next().unwrap_or_default();
    let group = if c.key == "all" {
        "all functions"
    } else {
        &c.key
    };
    format!("{range} {group}")
}

/// The blocks of one view's `cells` (in the order of `ecdf::cells`); `several`: the report
/// has several views, so the heading names this one.
pub(crate) fn blocks(d: &mut Doc, view: &str, several: bool, cells: &[SuiteCell]) {
    let mut suites: Vec<&str> = cells.iter().map(|c| c.suite.as_str()).collect();
    suites.dedup();
    let of_view = if several {
        format!(", view `{view}`")
    } else {
        String::new()
    };
    d.h(
        2,
        format!(
            "{}: runtime ECDFs per dimension and function group{of_view}",
            suites.join(", ")
        ),
    );
    // Pictures first (the definitions follow them). One figure per (suite, dimension): its cells are consecutive.
    for group in cells.chunk_by(|a, b| a.suite == b.suite && a.dim == b.dim) {
        let (suite, dim) = (&group[0].suite, group[0].dim);
        let targets = group[0].targets;
        let count = &targets[..targets.find(" targets").unwrap_or(targets.len())];
        let title = format!("{suite} {dim}-D: runtime ECDFs, {count} targets");
        d.chart(
            &format!("coco_ecdf_{suite}_d{dim:02}"),
            title.clone(),
            ChartSpec::EcdfGrid {
                title,
                panels: group
                    .iter()
                    .map(|c| EcdfPanel {
                        title: panel_title(c),
                        max_evals: c.budget as f64,
                        curves: c
                            .ranking
                            .iter()
                            .map(|e| Curve {
                                label: e.optimizer.clone(),
                                points: e.curve.clone(),
                            })
                            .collect(),
                    })
                    .collect(),
            },
        );
    }
    d.h(3, "Ranking");
    d.list(
        cells
            .iter()
            .filter(|c| c.key == "all")
            .map(|c| {
                let list: Vec<String> = c
                    .ranking
                    .iter()
                    .map(|e| format!("`{}` ({})", e.optimizer, short(e.solved_at_budget)))
                    .collect();
                format!(
                    "{} {}-D, all functions, pairs solved at {} evaluations: {}",
                    c.suite,
                    c.dim,
                    c.budget,
                    list.join(" > ")
                )
            })
            .collect(),
    );
    let mut targets: Vec<String> = Vec::new();
    for c in cells {
        let line = format!("{}: {}", c.suite, c.targets);
        if !targets.contains(&line) {
            targets.push(line);
        }
    }
    d.p(format!(
        "As cocopp aggregates: for each dimension, the fraction of (run, target) pairs solved within a \
         number of evaluations, over all functions and instances and over cocopp's function groups \
         (on bbob: separable f1-f5, low or moderate conditioning f6-f9, high conditioning f10-f14, \
         multimodal with adequate global structure f15-f19, with weak global structure f20-f24; on the \
         two-objective suites, the pairs of those groups, as COCO's folders). Targets: {}. Ranked by the \
         fraction solved at the largest budget, then by the area under the ECDF on log(evaluations) (1 = \
         every pair solved at the first evaluation). Plain empirical ECDFs, without cocopp's simulated \
         restarts; `coco/` holds the runs for cocopp itself.",
        targets.join("; ")
    ));
    let mut table = Table::new(
        &d.name("coco_ecdf"),
        &[
            "suite",
            "dimension",
            "functions",
            "rank",
            "optimizer",
            "runs",
            "pairs",
            "budget",
            "solved at budget",
            "ECDF area",
        ],
    );
    for c in cells {
        for (rank, e) in c.ranking.iter().enumerate() {
            table.push(vec![
                c.suite.as_str().into(),
                c.dim.into(),
                c.functions.as_str().into(),
                (rank + 1).into(),
                e.optimizer.as_str().into(),
                e.runs.into(),
                e.pairs.into(),
                c.budget.into(),
                e.solved_at_budget.into(),
                e.ecdf_area.into(),
            ]);
        }
    }
    d.table(table);
}
