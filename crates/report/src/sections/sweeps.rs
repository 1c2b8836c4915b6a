//! The report's validation sweeps (the paper's Figs. 11-12), read from the stored
//! validation: per (problem, optimiser) of the view, a one-line summary, a table of the
//! verdict of every variable and the charts of its curves, variables 1-3, 4-6, ... on
//! the full range and on the zoomed window around x*.

use super::Doc;
use crate::charts::{ChartSpec, Line};
use crate::doc::Table;
use crate::model::{SweepModel, ViewModel};
use crate::settings::ReportSettings;
use crate::text::{num, short};
use optbench_store::sweep::{Sweep, SweepVerdict, VariableSweep, gap};

/// Variables per chart.
const PER_CHART: usize = 3;

/// The section "Validation sweeps" of the view's sweeps (with the notes on what is
/// missing or stale); nothing when `settings` ask for no sweeps.
pub(crate) fn section(d: &mut Doc, v: &ViewModel, settings: &ReportSettings) {
    if !settings.sweeps {
        return;
    }
    let (sweeps, notes) = (&v.sweeps, &v.notes.sweeps);
    let s = &settings.sweep;
    let full = s.window.map_or_else(
        || "the full bounds".to_owned(),
        |w| format!("a window of {w} of the bound range centred on the point"),
    );
    d.h(2, "Validation sweeps");
    d.p(format!(
        "One variable at a time around the best point x* of each optimiser on each problem \
             (the paper's Figs. 11-12), the other variables held at x*: variable j on {} grid \
             points over {full} (the full curve), and on {} points over a zoomed window of {} of \
             its bound range centred on x*_j (x*_j ± {} % of the range, clipped to the bounds). \
             A variable is **validated** when x* is the lowest point of both curves (f(x*) - min \
             <= {} max(|f(x*)|, |min|)), else **improvable** by Δf = f(x*) - min, at the x_j of \
             that minimum. Validated is necessary, not sufficient, for a minimum. The zoomed \
             charts show f - f(x*) against x_j - x*_j in % of the variable's range.",
        s.points,
        s.points,
        s.zoom,
        short(50.0 * s.zoom),
        num(s.rel_tol)
    ));
    d.list(notes.clone());
    let title = |r: &SweepModel| {
        format!(
            "`{}` on `{}` (best run rep {}, f(x*) = {})",
            r.optimizer,
            r.problem,
            r.rep,
            short(r.sweep.f)
        )
    };
    d.list(
        sweeps
            .iter()
            .map(|r| format!("{}: {}", title(r), summary(&r.sweep)))
            .collect(),
    );
    // Captions without `*`: they are emphasised in Markdown.
    let zoom_text = format!(
        "zoomed to ± {} % of the range around the best point",
        short(50.0 * s.zoom)
    );
    for r in sweeps {
        let label = &r.problem;
        let stem = format!("sweep_{label}_{}", r.optimizer);
        d.p(format!("{}:", title(r)));
        let name = d.name(&stem);
        d.table(table(&name, &r.sweep));
        for chunk in r.sweep.variables.chunks(PER_CHART) {
            let (first, last) = (chunk[0].index + 1, chunk[chunk.len() - 1].index + 1);
            let which = if first == last {
                format!("variable {first}")
            } else {
                format!("variables {first}-{last}")
            };
            for zoomed in [false, true] {
                let (suffix, range) = if zoomed {
                    ("_zoom", zoom_text.as_str())
                } else {
                    ("", "full curve")
                };
                let title = format!("Sweeps of {} on {label}: {which}, {range}", r.optimizer);
                let spec = if zoomed {
                    zoom_chart(&title, r.sweep.f, chunk)
                } else {
                    full_chart(&title, r.sweep.f, chunk)
                };
                d.chart(&format!("{stem}_{first}-{last}{suffix}"), title, spec);
            }
        }
    }
}

/// The one-line verdict of a sweep: "all 6 variables validated", or each improvable
/// variable with by how much and where.
pub(crate) fn summary(sweep: &Sweep) -> String {
    let n = sweep.variables.len();
    let improvable: Vec<String> = sweep
        .variables
        .iter()
        .filter_map(|v| match v.verdict {
            SweepVerdict::Validated => None,
            SweepVerdict::Improvable { at, by, relative } => Some(format!(
                "variable {} improvable by {} (rel {}) at {} = {}",
                v.name,
                short(by),
                short(relative),
                v.name,
                short(at)
            )),
        })
        .collect();
    match (improvable.len(), n) {
        (0, 1) => "its variable validated".to_owned(),
        (0, _) => format!("all {n} variables validated"),
        (k, _) if k == n => improvable.join("; "),
        (k, _) => format!("{}; the other {} validated", improvable.join("; "), n - k),
    }
}

/// The table of a sweep: per variable its curves' minima, verdict and Δf.
fn table(name: &str, sweep: &Sweep) -> Table {
    let mut t = Table::new(
        name,
        &[
            "variable",
            "x*",
            "f(x*)",
            "full: min at",
            "full: min",
            "zoom: from",
            "zoom: to",
            "zoom: min at",
            "zoom: min",
            "verdict",
            "Δf",
            "Δf relative",
        ],
    );
    for v in &sweep.variables {
        let (by, relative) = gap(sweep.f, v.min().1);
        t.push(vec![
            v.name.as_str().into(),
            v.at.into(),
            sweep.f.into(),
            v.full.min.0.into(),
            v.full.min.1.into(),
            v.zoom.window.0.into(),
            v.zoom.window.1.into(),
            v.zoom.min.0.into(),
            v.zoom.min.1.into(),
            if v.verdict.validated() {
                "validated"
            } else {
                "improvable"
            }
            .into(),
            by.into(),
            relative.into(),
        ]);
    }
    t
}

/// The full curves of `vars`: cost against the variable's value, x* marked.
fn full_chart(title: &str, f: f64, vars: &[VariableSweep]) -> ChartSpec {
    let lines: Vec<Line> = vars
        .iter()
        .map(|v| Line {
            label: v.name.clone(),
            points: v.full.points.clone(),
            marker: Some((v.at, f)),
        })
        .collect();
    ChartSpec::Lines {
        title: title.to_owned(),
        x_label: "variable value".into(),
        y_label: "cost".into(),
        log_y: None,
        data: lines,
    }
}

/// The zoomed curves of `vars` on one scale: `f - f(x*)` against `x_j - x*_j` in % of
/// the variable's bound range, x* marked at the origin.
fn zoom_chart(title: &str, f: f64, vars: &[VariableSweep]) -> ChartSpec {
    let lines: Vec<Line> = vars
        .iter()
        .map(|v| {
            let range = v.bounds.1 - v.bounds.0;
            Line {
                label: v.name.clone(),
                points: v
                    .zoom
                    .points
                    .iter()
                    .map(|&(x, fx)| (100.0 * (x - v.at) / range, fx - f))
                    .collect(),
                marker: Some((0.0, 0.0)),
            }
        })
        .collect();
    ChartSpec::Lines {
        title: title.to_owned(),
        x_label: "x_j - x*_j (% of the variable's range)".into(),
        y_label: "cost - f(x*)".into(),
        log_y: Some(false),
        data: lines,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use optbench_store::sweep::Curve;

    /// A sweep of variables named x1, x2, ... with the given verdicts (curves empty: the
    /// summary reads the verdicts only).
    fn sweep_of(verdicts: &[SweepVerdict]) -> Sweep {
        let curve = || Curve {
            window: (-1.0, 1.0),
            points: Vec::new(),
            min: (0.0, 0.0),
        };
        let variables = verdicts
            .iter()
            .enumerate()
            .map(|(index, &verdict)| VariableSweep {
                index,
                name: format!("x{}", index + 1),
                at: 0.0,
                bounds: (-1.0, 1.0),
                full: curve(),
                zoom: curve(),
                verdict,
            })
            .collect();
        Sweep {
            x: vec![0.0; verdicts.len()],
            f: 0.0,
            variables,
        }
    }

    #[test]
    fn the_summary_names_each_improvable_variable() {
        use SweepVerdict::{Improvable, Validated};
        assert_eq!(
            summary(&sweep_of(&[Validated; 3])),
            "all 3 variables validated"
        );
        let x1 = Improvable {
            at: 0.0,
            by: 1.0,
            relative: 1.0,
        };
        assert_eq!(
            summary(&sweep_of(&[x1, Validated, Validated])),
            "variable x1 improvable by 1 (rel 1) at x1 = 0; the other 2 validated"
        );
        assert_eq!(summary(&sweep_of(&[Validated])), "its variable validated");
    }
}
