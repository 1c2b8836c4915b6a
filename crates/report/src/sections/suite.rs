//! "bbob suite: aggregated runtime ECDFs", as cocopp aggregates (see
//! `report::suite_ecdf` for the definitions).

use super::Doc;
use crate::charts::{self, ChartSpec};
use crate::doc::Table;
use crate::model::ViewModel;
use crate::text::short;

/// The section (nothing without bbob runs).
pub(crate) fn section(d: &mut Doc, v: &ViewModel) {
    if v.suite.is_empty() {
        return;
    }
    d.h(2, "bbob suite: aggregated runtime ECDFs");
    d.p(
        "As cocopp aggregates: for each dimension, the fraction of (run, target) pairs solved within a \
         number of evaluations, over all functions and instances and over cocopp's five function groups; \
         51 targets fopt + Δf, Δf = 10^2 ... 10^-8 in steps of 10^0.2. Ranked by the fraction solved at \
         the largest budget, then by the area under the ECDF on log(evaluations) (1 = every pair solved \
         at the first evaluation). Plain empirical ECDFs, without cocopp's simulated restarts; \
         `coco/` holds the runs for cocopp itself.",
    );
    d.list(
        v.suite
            .iter()
            .filter(|c| c.key == "all")
            .map(|c| {
                let list: Vec<String> = c
                    .ranking
                    .iter()
                    .map(|e| format!("`{}` ({})", e.optimizer, short(e.solved_at_budget)))
                    .collect();
                format!(
                    "{}-D, all functions, pairs solved at {} evaluations: {}",
                    c.dim,
                    c.budget,
                    list.join(" > ")
                )
            })
            .collect(),
    );
    let mut table = Table::new(
        "bbob_ecdf",
        &[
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
    for c in &v.suite {
        for (rank, e) in c.ranking.iter().enumerate() {
            table.push(vec![
                c.dim.into(),
                c.functions.clone().into(),
                (rank + 1).into(),
                e.optimizer.as_str().into(),
                e.runs.into(),
                e.pairs.into(),
                c.budget.into(),
                e.solved_at_budget.into(),
                e.ecdf_area.into(),
            ]);
        }
        let title = format!(
            "bbob {}-D, {}: runtime ECDF, 51 targets",
            c.dim, c.functions
        );
        d.chart(
            &format!("bbob_ecdf_d{:02}_{}", c.dim, c.key),
            title.clone(),
            ChartSpec::Ecdf {
                title,
                max_evals: c.budget as f64,
                curves: c
                    .ranking
                    .iter()
                    .map(|e| charts::Curve {
                        label: e.optimizer.clone(),
                        points: e.curve.clone(),
                    })
                    .collect(),
            },
        );
    }
    d.table(table);
}
