//! The opening sections: introduction, the experiment (runs per cell), the verdicts, and
//! the closing list of files.

use super::{Doc, code};
use crate::doc::{Block, Cell, Table};
use crate::model::{ProblemModel, ProblemOutcome, Versus, ViewModel};
use crate::settings::ReportSettings;
use crate::text::short;

/// The title and the first paragraph.
pub(crate) fn intro(d: &mut Doc, v: &ViewModel, name: &str, title: &str, producer: &str) {
    d.h(1, title);
    d.p(format!(
        "Experiment {}: {} problems, {} optimisers, {} runs in `results.jsonl` ({} finished, {} failed). \
         This report is computed from the files alone (`results.jsonl`, and `validation.jsonl` for the \
         sweeps, downstream checks and figures); `optbench report DIR` re-renders it without running \
         anything.",
        code(name),
        v.problems.len(),
        v.optimizers.len(),
        v.runs,
        v.runs - v.failed,
        v.failed
    ));
    if !producer.is_empty() {
        d.p(format!("Runs by {producer}."));
    }
}

/// Runs per problem and optimiser, the budgets and targets, the failed runs.
pub(crate) fn experiment(d: &mut Doc, v: &ViewModel, settings: &ReportSettings) {
    d.h(2, "Experiment");
    d.p(
        "Runs per problem and optimiser. Every run has its own seed, derived from the experiment's master \
         seed, problem, optimiser and repetition (all in `results.jsonl`); the seed of the best run is \
         given so it can be replayed. Failed runs (the problem or optimiser panicked) are counted here and \
         excluded from every statistic below. A run that found no finite value counts as +inf (the worst \
         value) in the tests and as unsuccessful for every target. \"Ended by optimizer\" counts the runs \
         that stopped before the budget because the optimiser ended them (its own iteration limit or a \
         convergence test): they had fewer evaluations than the others.",
    );
    if let Some(agg) = &v.aggregate {
        // A suite: the runs counted per cell are in the ERT tables; the failed ones below.
        d.p(format!(
            "{} runs of {} optimisers on {} problems ({} cells of a function in a dimension, \
             their instances pooled: see \"Per function and dimension\"), {} failed. Target \
             precisions Δf: {}.",
            v.runs,
            v.optimizers.len(),
            v.problems.len(),
            agg.cells.len(),
            v.failed,
            settings
                .target_precisions
                .iter()
                .map(|x| short(*x))
                .collect::<Vec<_>>()
                .join(", ")
        ));
        failed_runs(d, v);
        return;
    }
    let mut t = Table::new(
        "runs",
        &[
            "problem",
            "optimizer",
            "finished runs",
            "failed",
            "no finite value",
            "evaluations (max)",
            "ended by optimizer",
            "iterations (max)",
            "best run: rep",
            "best run: seed",
        ],
    );
    for p in &v.problems {
        for o in &p.optimizers {
            let best = o.best_run.as_ref();
            t.push(vec![
                p.problem.as_str().into(),
                o.optimizer.as_str().into(),
                o.runs.into(),
                o.failed.into(),
                o.no_finite_value.into(),
                o.max_evaluations.into(),
                o.ended_by_optimizer.into(),
                o.max_iterations.into(),
                best.map_or(Cell::Text(String::new()), |r| Cell::Int(u64::from(r.rep))),
                best.map_or(Cell::Text(String::new()), |r| Cell::Int(r.seed)),
            ]);
        }
    }
    d.table(t);
    let budgets: Vec<String> = v
        .problems
        .iter()
        .map(|p| {
            let b: Vec<String> = p.budgets.iter().map(u64::to_string).collect();
            format!("{}: {}", code(&p.problem), b.join(", "))
        })
        .collect();
    d.p(format!(
        "Fixed budgets (evaluations) of the fixed-budget table: {}. Target precisions Δf of the \
         fixed-target table: {}.",
        budgets.join("; "),
        settings
            .target_precisions
            .iter()
            .map(|x| short(*x))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    failed_runs(d, v);
}

/// The first failed runs, listed.
fn failed_runs(d: &mut Doc, v: &ViewModel) {
    if !v.failed_runs.is_empty() {
        d.p("Failed runs (first 10):");
        d.list(
            v.failed_runs
                .iter()
                .map(|r| {
                    format!(
                        "{} on {}, rep {}: {}",
                        code(&r.optimizer),
                        code(&r.problem),
                        r.rep,
                        r.message
                    )
                })
                .collect(),
        );
    }
}

/// One line per problem saying who wins.
pub(crate) fn verdicts(d: &mut Doc, v: &ViewModel, alpha: f64) {
    d.h(2, "Verdicts");
    d.p(format!(
        "One line per problem: the optimiser with the lowest median final value, against each other \
         optimiser. \"Beats\" means a two-sided Wilcoxon rank-sum (Mann-Whitney U) test on the final \
         values rejects equality at alpha = {alpha} after Holm's correction (the family below), and A12 > \
         0.5. p is the Holm-adjusted p-value; A12 is the probability that a run of the first \
         ends lower than a run of the second (0.5: no effect; Vargha and Delaney's 0.56 / 0.64 / 0.71 \
         mark small / medium / large effects)."
    ));
    d.p(super::problem_families(v));
    d.blocks
        .push(Block::List(v.problems.iter().map(verdict_line).collect()));
}

/// The verdict of a problem as one sentence.
pub(crate) fn verdict_line(p: &ProblemModel) -> String {
    let label = code(&p.problem);
    let list = |v: &[Versus]| {
        v.iter()
            .map(|x| {
                format!(
                    "{} (p = {}, A12 = {})",
                    code(&x.optimizer),
                    short(x.p_holm),
                    short(x.a12)
                )
            })
            .collect::<Vec<_>>()
            .join(" and ")
    };
    let mut parts: Vec<String> = Vec::new();
    match &p.verdict.outcome {
        ProblemOutcome::NoRuns => parts.push(format!("on {label}, no run finished")),
        ProblemOutcome::NoFiniteValue { optimizer } => parts.push(format!(
            "on {label}, {} has runs but none found a finite value",
            code(optimizer)
        )),
        ProblemOutcome::Only { optimizer, median } => parts.push(format!(
            "on {label}, only {} has runs (median final value {})",
            code(optimizer),
            short(*median)
        )),
        ProblemOutcome::Ranked {
            winner,
            beats,
            beaten_by,
            equivalent,
            ties,
        } => {
            let head = format!("on {label}, {}", code(winner));
            if beats.is_empty() {
                parts.push(format!("{head} has the lowest median"));
            } else {
                parts.push(format!("{head} beats {}", list(beats)));
            }
            if !beaten_by.is_empty() {
                parts.push(format!(
                    "but a run of {} is more often lower",
                    list(beaten_by)
                ));
            }
            if !equivalent.is_empty() {
                parts.push(format!(
                    "equivalent to {} (medians within the rope)",
                    list(equivalent)
                ));
            }
            if !ties.is_empty() {
                parts.push(format!("undecided against {}", list(ties)));
            }
        }
    }
    for (o, n) in &p.verdict.all_failed {
        parts.push(format!("{}: all {n} runs failed", code(o)));
    }
    if let Some(medians) = &p.verdict.unequal_budgets {
        let list = medians
            .iter()
            .map(|(o, m)| format!("{} {}", code(o), short(*m)))
            .collect::<Vec<_>>()
            .join(", ");
        parts.push(format!(
            "**unequal budgets** (median evaluations: {list}): the final values compare \
             unequal costs; the fixed-budget table compares at equal ones"
        ));
    }
    parts.join("; ")
}

/// The files of the report.
pub(crate) fn files(d: &mut Doc, settings: &ReportSettings) {
    d.h(2, "Files");
    let mut items = vec![
        "`report.md` (this file) and `report.html` (the same, self-contained, for a browser; click a \
         table header to sort)"
            .to_owned(),
        "`summary.json`: every number above, for scripts (non-finite values are `null`)".to_owned(),
        "`tables/*.csv`: every table, numbers at full precision".to_owned(),
        "`charts/*.svg`: every chart".to_owned(),
    ];
    if settings.ioh {
        items.push(
            "`ioh/<optimizer>/`: the runs in the IOHprofiler format; zip the `ioh` folder and upload it \
             to IOHanalyzer to explore them there"
                .to_owned(),
        );
    }
    if settings.coco {
        items.push(
            "`coco/`: the bbob runs in the COCO format; `python -m cocopp coco/<optimizer>` post-processes \
             them"
                .to_owned(),
        );
    }
    d.list(items);
}
