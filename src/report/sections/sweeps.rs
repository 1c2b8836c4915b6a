//! Validation sweeps (the paper's Figs. 11-12): one variable at a time around a best
//! point, the others held.

use super::Doc;
use crate::report::charts::{self, ChartSpec};
use crate::report::doc::Table;
use crate::report::model::ViewModel;
use crate::report::settings::ReportSettings;

/// The section.
pub(crate) fn section(d: &mut Doc, v: &ViewModel, settings: &ReportSettings) {
    d.h(2, "Validation sweeps");
    d.p(format!(
        "One variable at a time around the best point found on each problem (the paper's Figs. 11-12): \
         variable j on {} grid points over {}, the others held at the point. It passes when the point is \
         the lowest of the curve (f(x*) - min <= {} max(|f(x*)|, |min|)). A pass is necessary, not \
         sufficient, for a minimum.",
        settings.sweep.points,
        settings.sweep.window.map_or_else(
            || "the full bounds".to_owned(),
            |w| format!("a window of {w} of the bound range centred on the point")
        ),
        settings.sweep.rel_tol
    ));
    d.list(v.notes.sweeps.clone());
    let mut t = Table::new(
        "sweep",
        &[
            "problem",
            "point from",
            "variable",
            "x*",
            "f(x*)",
            "grid min at",
            "grid min",
            "verdict",
        ],
    );
    for s in &v.sweeps {
        for x in &s.sweep.variables {
            t.push(vec![
                s.problem.as_str().into(),
                format!("{} rep {}", s.optimizer, s.rep).into(),
                x.name.as_str().into(),
                x.at.into(),
                s.sweep.f.into(),
                x.min.0.into(),
                x.min.1.into(),
                if x.passed { "pass" } else { "FAIL" }.into(),
            ]);
        }
    }
    d.table(t);
    for s in &v.sweeps {
        for (g, chunk) in s.sweep.variables.chunks(3).enumerate() {
            let first = chunk.first().map_or(0, |x| x.index + 1);
            let last = chunk.last().map_or(0, |x| x.index + 1);
            let lines: Vec<charts::Line> = chunk
                .iter()
                .map(|x| charts::Line {
                    label: x.name.clone(),
                    points: x.curve.clone(),
                    marker: Some((x.at, s.sweep.f)),
                })
                .collect();
            let which = if first == last {
                format!("variable {first}")
            } else {
                format!("variables {first}-{last}")
            };
            let title = format!("Sweeps on {}: {which}", s.problem);
            d.chart(
                &format!("sweep_{}_{}", s.problem, g + 1),
                title.clone(),
                ChartSpec::Lines {
                    title,
                    x_label: "variable value".into(),
                    y_label: "cost".into(),
                    data: lines,
                },
            );
        }
    }
}
