//! "Problem figures": the best point of each optimiser drawn by the problem (for paths:
//! the obstacles, start, goal, the exact shortest path and each optimiser's best path).

use super::Doc;
use crate::charts::{self, ChartSpec};
use crate::model::ViewModel;
use std::collections::BTreeSet;

/// The section (nothing when no problem draws a figure).
pub(crate) fn section(d: &mut Doc, v: &ViewModel) {
    let mut any = false;
    for p in &v.problems {
        let figs: Vec<(String, optbench_core::Figure)> = v
            .figures
            .iter()
            .filter(|f| f.problem == p.problem)
            .map(|f| (f.optimizer.clone(), f.figure.clone()))
            .collect();
        // Figures of different best points: a line they share does not depend on the point.
        let points: BTreeSet<Vec<u64>> = v
            .figures
            .iter()
            .filter(|f| f.problem == p.problem)
            .map(|f| f.point.iter().map(|x| x.to_bits()).collect())
            .collect();
        let Some(o) = charts::overlay(&figs, points.len() == figs.len()) else {
            continue;
        };
        if !any {
            d.h(2, "Problem figures");
            d.p(
                "The best point of each optimiser, drawn by the problem (for paths: obstacles, start, goal \
                 and the shortest collision-free path in grey, each optimiser's best path in colour).",
            );
            any = true;
        }
        let title = format!("{} ({})", o.title, p.problem);
        d.chart(
            &format!("figure_{}", p.problem),
            title,
            ChartSpec::Figure(o),
        );
    }
    if !v.notes.figures.is_empty() {
        if !any {
            d.h(2, "Problem figures");
        }
        d.list(v.notes.figures.clone());
    }
}
