//! "Per function and dimension": a suite's results pooled over instances (see
//! [`crate::model::aggregate`]), one ERT table per dimension as cocopp prints them, and
//! the sweep verdicts counted per cell instead of drawn per problem.

use super::{Doc, code};
use crate::doc::{Cell, Table};
use crate::model::ViewModel;
use crate::model::aggregate::{Aggregate, cell_of};
use crate::text::num;
use std::collections::BTreeMap;

/// The section (nothing for a report with per-problem detail).
pub(crate) fn section(d: &mut Doc, v: &ViewModel, agg: &Aggregate) {
    d.h(2, "Per function and dimension");
    d.p(format!(
        "{} problems in {} cells: each cell is a function in a dimension (named as cocopp names \
         them on COCO's suites, `f1 2-D`), its instances pooled as cocopp pools them. ERT Δf is the evaluations of every run until it reached f_ref + Δf (or \
         ended) divided by the runs that reached it (∞: none did); succ is the runs that reached the \
         smallest Δf, of all runs. Per-problem detail is left out (`[report] per_problem = true` \
         brings it back); `summary.json`, `ioh/` and `coco/` hold every run.",
        v.problems.len(),
        agg.cells.len()
    ));
    let mut dims: Vec<usize> = agg.cells.iter().map(|c| c.dim).collect();
    dims.dedup();
    dims.sort_unstable();
    dims.dedup();
    let smallest = agg.precisions.last().copied();
    for dim in dims {
        let mut headers = vec![
            "cell".to_owned(),
            "optimizer".into(),
            "instances".into(),
            "runs".into(),
        ];
        headers.extend(agg.precisions.iter().map(|p| format!("ERT {}", num(*p))));
        headers.push(smallest.map_or("succ".into(), |p| format!("succ {}", num(p))));
        headers.push("median Δf".into());
        let names: Vec<&str> = headers.iter().map(String::as_str).collect();
        let mut t = Table::new(&format!("ert_d{dim:02}"), &names);
        for c in agg.cells.iter().filter(|c| c.dim == dim) {
            for o in &c.optimizers {
                let mut row: Vec<Cell> = vec![
                    c.name.as_str().into(),
                    o.optimizer.as_str().into(),
                    c.instances.into(),
                    o.runs.into(),
                ];
                row.extend(o.ert.iter().map(|e| Cell::from(e.ert)));
                row.push(
                    o.ert
                        .last()
                        .map_or("n/a".to_owned(), |e| format!("{}/{}", e.successes, e.runs))
                        .into(),
                );
                row.push(o.median_precision.into());
                t.push(row);
            }
        }
        if dim > 0 {
            d.h(3, format!("{dim}-D"));
        }
        d.table(t);
    }
    sweep_counts(d, v);
}

/// The sweep verdicts per cell and optimiser: how many best points were validated.
fn sweep_counts(d: &mut Doc, v: &ViewModel) {
    if v.sweeps.is_empty() {
        return;
    }
    let mut counts: BTreeMap<(String, String), (usize, usize)> = BTreeMap::new();
    for s in &v.sweeps {
        let e = counts
            .entry((cell_of(&s.problem), s.optimizer.clone()))
            .or_default();
        e.1 += 1;
        if s.sweep.validated() {
            e.0 += 1;
        }
    }
    d.h(3, "Validation sweeps, counted");
    d.p(format!(
        "Of the best points of each optimiser on each problem of a cell, how many every \
         one-variable sweep validated ({} sweeps; the curves are in `validation.jsonl`).",
        v.sweeps.len()
    ));
    let mut t = Table::new(
        "sweeps_by_cell",
        &["cell", "optimizer", "validated", "swept"],
    );
    for ((cell, optimizer), (ok, all)) in counts {
        t.push(vec![
            code(&cell).into(),
            optimizer.into(),
            ok.into(),
            all.into(),
        ]);
    }
    d.table(t);
}
