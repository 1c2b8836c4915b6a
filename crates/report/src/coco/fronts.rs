//! The final fronts of two-objective runs on the problems the report is asked for
//! (`[report] problems`, `optbench report DIR --problem ID`): one scatter chart per
//! problem, each optimiser's front a colour, as the records keep them (`form.front`: the
//! non-dominated points of every evaluation, objectives only).
//!
//! An optimiser with several runs on the problem is shown by its run of median final
//! hypervolume gap (the lower median), named with its repetition and gap in the legend.

use crate::analysis::Analysis;
use crate::charts::{ChartSpec, Line};
use crate::sections::Doc;
use crate::text::short;
use optbench_store::record::RunRecord;

/// The run of median final score among `runs` with a front (the lower median).
fn median_run<'a>(runs: &[&'a RunRecord]) -> Option<&'a RunRecord> {
    let mut with: Vec<&RunRecord> = runs
        .iter()
        .copied()
        .filter(|r| r.form.as_ref().is_some_and(|f| !f.front.is_empty()))
        .collect();
    with.sort_by(|a, b| {
        let key = |r: &RunRecord| r.best_f.unwrap_or(f64::INFINITY);
        key(a).total_cmp(&key(b)).then(a.rep.cmp(&b.rep))
    });
    with.get(with.len().checked_sub(1)? / 2).copied()
}

/// The fronts of `problems` (labels) that are problems of `a` with fronts: a heading,
/// then one chart per problem. Nothing when none has one.
pub(crate) fn blocks(d: &mut Doc, a: &Analysis<'_>, problems: &[String]) {
    let mut charts = Vec::new();
    for label in problems {
        let Some(p) = a.problems.iter().find(|p| &p.label == label) else {
            continue;
        };
        let data: Vec<Line> = p
            .groups
            .iter()
            .filter_map(|g| {
                let run = median_run(&g.runs)?;
                let front = &run.form.as_ref()?.front;
                let mut points: Vec<(f64, f64)> = front
                    .iter()
                    .filter_map(|o| Some((*o.first()?, *o.get(1)?)))
                    .collect();
                points.sort_by(|x, y| x.0.total_cmp(&y.0));
                let gap = run.best_f.map_or_else(|| "n/a".to_owned(), short);
                Some(Line {
                    label: format!("{} (rep {}, gap {gap})", g.optimizer, run.rep),
                    points,
                    marker: None,
                })
            })
            .collect();
        if !data.is_empty() {
            charts.push((label, data));
        }
    }
    if charts.is_empty() {
        return;
    }
    d.h(3, "Final fronts");
    d.p(
        "The final non-dominated points (objective values f1, f2) of each optimiser on the \
         problems asked for, from its run of median final hypervolume gap.",
    );
    for (label, data) in charts {
        let title = format!("Final fronts: {label}");
        d.chart(
            &format!("coco_front_{label}"),
            title.clone(),
            ChartSpec::Scatter {
                title,
                x_label: "f1".into(),
                y_label: "f2".into(),
                data,
            },
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(rep: u32, gap: f64, front: bool) -> RunRecord {
        serde_json::from_value(serde_json::json!({
            "problem": "p", "problem_params": {}, "optimizer": "o", "params": {}, "rep": rep,
            "seed": 0, "status": "ok", "stop": "budget", "best_f": gap, "best_x": [],
            "evaluations": 10, "iterations": 1, "nonfinite": 0, "optimum": null,
            "trace": [], "seconds": 0.0,
            "form": {"schema": 1, "score": "hypervolume_gap", "front": if front { serde_json::json!([[1.0, 2.0]]) } else { serde_json::json!([]) }}
        }))
        .unwrap()
    }

    #[test]
    fn the_median_run_is_the_lower_median_of_runs_with_fronts() {
        let runs = [
            run(0, 0.3, true),
            run(1, 0.1, true),
            run(2, 0.2, true),
            run(3, 0.0, false),
        ];
        let refs: Vec<&RunRecord> = runs.iter().collect();
        assert_eq!(median_run(&refs).unwrap().rep, 2);
        assert_eq!(median_run(&refs[..2]).unwrap().rep, 1);
        assert!(median_run(&refs[3..]).is_none());
    }
}
