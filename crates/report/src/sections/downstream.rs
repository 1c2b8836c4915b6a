//! "Downstream checks": the problem's own check of each optimiser's best point (path
//! planning: can a controller track the path on the true plant?) as a table with one
//! column per headline metric, the failed criteria listed apart, the check's time series
//! as figures (at most two per problem and optimiser: every check of a cell is drawn in
//! the same figures, so two control laws are compared line by line), and the pass rates
//! of the checks recorded with every run.

use super::{Doc, code};
use crate::charts::{self, ChartSpec};
use crate::doc::{Cell, Table};
use crate::model::{DownstreamModel, ViewModel};
use optbench_core::Series;

/// The section (nothing when the view has no check).
pub(crate) fn section(d: &mut Doc, v: &ViewModel) {
    if v.downstream.is_empty() && v.downstream_runs.is_empty() && v.notes.downstream.is_empty() {
        return;
    }
    d.h(2, "Downstream checks");
    d.list(v.notes.downstream.clone());
    if !v.downstream.is_empty() {
        d.p(
            "The problem's own check of the best point of each optimiser (path planning: can a controller \
             track the path on the true plant?): its verdict and headline quantities, one column each with \
             its unit; every quantity is in `summary.json`. The criteria that failed are listed below the \
             table.",
        );
        let mut checks: Vec<&str> = Vec::new();
        for r in &v.downstream {
            if !checks.contains(&r.check.as_str()) {
                checks.push(&r.check);
            }
        }
        for check in checks {
            let of: Vec<&DownstreamModel> =
                v.downstream.iter().filter(|r| r.check == check).collect();
            verdict_table(d, check, &of);
        }
        figures(d, v);
    }
    every_run(d, v);
}

/// The metric columns of a check's table: the headline metrics its verdicts name (all
/// metrics when none names any), in order of first appearance, with their units.
fn columns(of: &[&DownstreamModel]) -> Vec<(String, String)> {
    let mut cols: Vec<(String, String)> = Vec::new();
    let any_headline = of.iter().any(|r| !r.headline.is_empty());
    for r in of {
        for m in &r.metrics {
            let shown = !any_headline || r.headline.contains(&m.name);
            if shown && !cols.iter().any(|(n, _)| *n == m.name) {
                cols.push((m.name.clone(), m.unit.clone()));
            }
        }
    }
    if any_headline {
        // The order the check gives its headline.
        let order: Vec<&String> = of.iter().flat_map(|r| &r.headline).collect();
        cols.sort_by_key(|(n, _)| order.iter().position(|h| *h == n));
    }
    cols
}

fn verdict_table(d: &mut Doc, check: &str, of: &[&DownstreamModel]) {
    let cols = columns(of);
    let mut headers: Vec<String> = vec!["problem".into(), "optimizer".into(), "verdict".into()];
    headers.extend(cols.iter().map(|(n, u)| {
        if u.is_empty() || u == "1" {
            n.clone()
        } else {
            format!("{n} [{u}]")
        }
    }));
    headers.push("failed criteria".into());
    let mut t = Table {
        name: crate::text::bounded(format!("downstream_{check}"), check),
        headers,
        rows: Vec::new(),
    };
    let mut failures = Vec::new();
    for r in of {
        let verdict = match r.passed {
            Some(true) => "pass",
            Some(false) => "FAIL",
            None => "error",
        };
        let mut row: Vec<Cell> = vec![
            r.problem.as_str().into(),
            r.optimizer.as_str().into(),
            verdict.into(),
        ];
        row.extend(cols.iter().map(|(n, _)| {
            Cell::Num(
                r.metrics
                    .iter()
                    .find(|m| &m.name == n)
                    .map_or(f64::NAN, |m| m.value),
            )
        }));
        let n_failed = if r.error.is_some() {
            1
        } else {
            r.failures.len()
        };
        row.push(n_failed.into());
        t.push(row);
        let cell = format!("{} on {}", code(&r.optimizer), code(&r.problem));
        if let Some(e) = &r.error {
            failures.push(format!("{cell}: the check could not run: {e}"));
        }
        failures.extend(r.failures.iter().map(|f| format!("{cell}: {f}")));
    }
    d.p(format!("Check {}:", code(check)));
    d.table(t);
    if !failures.is_empty() {
        d.p(format!("Failed criteria of {}:", code(check)));
        d.list(failures);
    }
}

/// The time series of every check of a (problem, optimiser), drawn together: each
/// series labelled by its check when the cell has several, series every check shares
/// (a reference) drawn once.
fn figures(d: &mut Doc, v: &ViewModel) {
    let mut cells: Vec<(&str, &str)> = Vec::new();
    for r in &v.downstream {
        let cell = (r.problem.as_str(), r.optimizer.as_str());
        if !r.series.is_empty() && !cells.contains(&cell) {
            cells.push(cell);
        }
    }
    for (problem, optimizer) in cells {
        let checks: Vec<&DownstreamModel> = v
            .downstream
            .iter()
            .filter(|r| r.problem == problem && r.optimizer == optimizer && !r.series.is_empty())
            .collect();
        let series = merged(&checks);
        let suffix = format!("{optimizer} on {problem}");
        for (chart, title, panels) in charts::series_panels(&series, &suffix) {
            d.chart(
                &format!("downstream_{problem}_{optimizer}_{chart}"),
                title.clone(),
                ChartSpec::Panels {
                    title,
                    x_label: charts::TIME_AXIS.into(),
                    panels,
                },
            );
        }
    }
}

/// The series of several checks of one cell as one list: with more than one check, a
/// series equal in every check (a reference) comes first, once, under its own label; the
/// others follow labelled `label (check)`, the checks in reverse order, so that the main
/// (first) check is drawn last, on top: a chattering law's band would hide it otherwise.
fn merged(checks: &[&DownstreamModel]) -> Vec<Series> {
    if checks.len() < 2 {
        return checks.iter().flat_map(|r| r.series.clone()).collect();
    }
    let shared = |s: &Series| checks.iter().all(|r| r.series.contains(s));
    let mut out: Vec<Series> = checks[0]
        .series
        .iter()
        .filter(|s| shared(s))
        .cloned()
        .collect();
    for r in checks.iter().rev() {
        for s in r.series.iter().filter(|s| !shared(s)) {
            let mut s = s.clone();
            s.label = format!("{} ({})", s.label, r.check);
            out.push(s);
        }
    }
    out
}

/// Pass rates of the checks recorded with every run (`downstream.every_run`).
pub(crate) fn every_run(d: &mut Doc, v: &ViewModel) {
    if v.downstream_runs.is_empty() {
        return;
    }
    d.p(
        "Downstream checks recorded with every run (`downstream` in `results.jsonl`): the pass rate over \
         the finished runs of each optimiser.",
    );
    let mut t = Table::new(
        "downstream_runs",
        &[
            "problem",
            "optimizer",
            "check",
            "checked runs",
            "passed",
            "errors",
            "pass rate",
        ],
    );
    for r in &v.downstream_runs {
        t.push(vec![
            r.problem.as_str().into(),
            r.optimizer.as_str().into(),
            r.check.as_str().into(),
            r.checked.into(),
            r.passed.into(),
            r.errors.into(),
            r.rate.into(),
        ]);
    }
    d.table(t);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn series(chart: &str, label: &str, y: f64) -> Series {
        Series {
            chart: chart.into(),
            label: label.into(),
            unit: "m".into(),
            points: vec![(0.0, y), (1.0, y)],
        }
    }

    fn check(id: &str, series: Vec<Series>) -> DownstreamModel {
        DownstreamModel {
            problem: "p".into(),
            optimizer: "o".into(),
            check: id.into(),
            passed: Some(true),
            metrics: Vec::new(),
            headline: Vec::new(),
            failures: Vec::new(),
            error: None,
            series,
        }
    }

    #[test]
    fn two_checks_share_their_reference_and_label_the_rest() {
        let a = check(
            "a",
            vec![series("x", "reference", 1.0), series("x", "actual", 2.0)],
        );
        let b = check(
            "b",
            vec![series("x", "reference", 1.0), series("x", "actual", 3.0)],
        );
        let m = merged(&[&a, &b]);
        let labels: Vec<&str> = m.iter().map(|s| s.label.as_str()).collect();
        // The main check (a) last, drawn on top.
        assert_eq!(labels, ["reference", "actual (b)", "actual (a)"]);
        // One chart, one figure.
        assert_eq!(charts::series_panels(&m, "o on p").len(), 1);
    }
}
