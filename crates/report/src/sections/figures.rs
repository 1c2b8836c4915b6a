//! "Problem figures": the best point of each optimiser drawn by the problem (for paths:
//! the obstacles, start, goal, the exact shortest path and each optimiser's best path).

use super::Doc;
use crate::charts::{self, ChartSpec, Overlay};
use crate::doc::{Block, Chart};
use crate::model::ViewModel;
use std::collections::BTreeSet;

/// The overlay of every problem of the view that has figures, in the view's order:
/// `(problem, overlay)`.
fn overlays(v: &ViewModel) -> Vec<(String, Overlay)> {
    let mut out = Vec::new();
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
        if let Some(o) = charts::overlay(&figs, points.len() == figs.len()) {
            out.push((p.problem.clone(), o));
        }
    }
    out
}

/// The section (nothing when no problem draws a figure).
pub(crate) fn section(d: &mut Doc, v: &ViewModel) {
    let scenes = overlays(v);
    let any = !scenes.is_empty();
    if any {
        d.h(2, "Problem figures");
        d.p(
            "The best point of each optimiser, drawn by the problem (for paths: obstacles, start, goal \
             and the shortest collision-free path in grey, each optimiser's best path in colour).",
        );
    }
    for (problem, o) in scenes {
        let title = format!("{} ({problem})", o.title);
        d.chart(&format!("figure_{problem}"), title, ChartSpec::Figure(o));
    }
    if !v.notes.figures.is_empty() {
        if !any {
            d.h(2, "Problem figures");
        }
        d.list(v.notes.figures.clone());
    }
}

/// The best points of every problem of the view side by side, as one chart in `file`
/// (for [`crate::doc::FigureRef::BestPoints`]); `None` when no problem has a figure.
pub(crate) fn best_points(v: &ViewModel, file: String) -> Option<Block> {
    let scenes = overlays(v);
    if scenes.is_empty() {
        return None;
    }
    let view = if v.view.is_empty() {
        String::new()
    } else {
        format!(", view {}", v.view)
    };
    let title = format!("The best run of each optimiser on each problem{view}");
    Some(Block::Chart(Chart {
        title: format!(
            "{title}, drawn by the problem (the problem figures below show each one larger)"
        ),
        file,
        spec: ChartSpec::FigureRow {
            title,
            scenes: scenes
                .into_iter()
                .map(|(p, o)| (format!("{} ({p})", o.title), o))
                .collect(),
        },
    }))
}
