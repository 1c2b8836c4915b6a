//! "Quality of the best points": every quality measure the problem computes for the
//! best point of each run (clearance of the continuous curve, collisions between
//! samples, the gap to the exact optimum, a user's feasibility flag), per optimiser: the
//! median and interquartile range, or the rate of a 0/1 flag.

use super::{Doc, code};
use crate::doc::{Cell, Table};
use crate::model::ViewModel;

/// The section (nothing when no problem records quality measures).
pub(crate) fn section(d: &mut Doc, v: &ViewModel) {
    if v.problems.iter().all(|p| p.quality.is_empty()) {
        return;
    }
    d.h(2, "Quality of the best points");
    d.p(
        "The problem's own measures of the best point of every run (`quality` in `results.jsonl`), over \
         the finished runs of each optimiser. A measure whose values are all 0 or 1 is a flag: its rate is \
         the fraction of runs at 1 (for a path: `continuous_collides` is the rate of best paths that cross \
         an obstacle between the samples the cost sees). For the others: median and interquartile range \
         [q1, q3], and the least and largest value. Runs without a finite value of a measure are left out \
         (\"runs\" counts the others).",
    );
    let mut rates = Table::new(
        "quality_rates",
        &["problem", "measure", "optimizer", "runs", "rate"],
    );
    let mut values = Table::new(
        "quality",
        &[
            "problem",
            "measure",
            "optimizer",
            "runs",
            "median",
            "q1",
            "q3",
            "min",
            "max",
        ],
    );
    let mut headline = Vec::new();
    for p in &v.problems {
        for q in &p.quality {
            for s in &q.optimizers {
                let head: Vec<Cell> = vec![
                    p.problem.as_str().into(),
                    q.measure.as_str().into(),
                    s.optimizer.as_str().into(),
                    s.runs.into(),
                ];
                match s.rate {
                    Some(rate) => {
                        let mut row = head;
                        row.push(rate.into());
                        rates.push(row);
                    }
                    None => {
                        let mut row = head;
                        row.extend([s.median, s.q1, s.q3, s.min, s.max].map(Cell::from));
                        values.push(row);
                    }
                }
            }
            if q.flag {
                let worst = q
                    .optimizers
                    .iter()
                    .filter_map(|s| s.rate.map(|r| (r, &s.optimizer)))
                    .max_by(|a, b| a.0.total_cmp(&b.0));
                if let Some((r, o)) = worst
                    && r > 0.0
                {
                    headline.push(format!(
                        "on {}, {} = 1 in {} % of the runs of {} (the highest rate)",
                        code(&p.problem),
                        code(&q.measure),
                        crate::text::short(100.0 * r),
                        code(o)
                    ));
                }
            }
        }
    }
    d.list(headline);
    d.table(rates);
    d.table(values);
}
