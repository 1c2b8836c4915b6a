//! The results of the runs: final values, convergence, fixed budget, fixed target and
//! the pairwise tests.

use super::Doc;
use crate::charts::{self, Axis, ChartSpec, Scale};
use crate::doc::{Cell, Table};
use crate::model::{OptimizerModel, ProblemModel, ViewModel};
use crate::settings::ReportSettings;
use crate::text::short;
use optbench_stats::{Magnitude, RankSumMethod, Summary};

/// best, median, mean, sd, worst (empty cells without a summary).
fn summary_cells(s: Option<Summary>) -> Vec<Cell> {
    match s {
        Some(s) => vec![
            s.best.into(),
            s.median.into(),
            s.mean.into(),
            s.sd.into(),
            s.worst.into(),
        ],
        None => vec![Cell::Num(f64::NAN); 5],
    }
}

/// The optimisers of `p` with finished runs.
fn with_runs(p: &ProblemModel) -> impl Iterator<Item = &OptimizerModel> {
    p.optimizers.iter().filter(|o| o.runs > 0)
}

/// Final values: table and box plots.
pub(crate) fn final_values(d: &mut Doc, v: &ViewModel) {
    d.h(2, "Final values");
    d.p(
        "The best value each run found with its whole budget, summarised over the finished runs of each \
         optimiser (sd: sample standard deviation; empty when undefined). Lower is better.",
    );
    let mut t = Table::new(
        "final",
        &[
            "problem",
            "optimizer",
            "runs",
            "best",
            "median",
            "mean",
            "sd",
            "worst",
        ],
    );
    for p in &v.problems {
        for o in &p.optimizers {
            let mut row: Vec<Cell> = vec![
                p.problem.as_str().into(),
                o.optimizer.as_str().into(),
                o.runs.into(),
            ];
            row.extend(summary_cells(o.final_values));
            t.push(row);
        }
    }
    d.table(t);
    for p in &v.problems {
        let data: Vec<charts::BoxData> = with_runs(p)
            .map(|o| charts::BoxData {
                label: o.optimizer.clone(),
                values: o.finals.iter().copied().filter(|x| x.is_finite()).collect(),
            })
            .collect();
        let hidden: usize = p
            .optimizers
            .iter()
            .map(|o| o.finals.iter().filter(|x| !x.is_finite()).count())
            .sum();
        let chart_title = if hidden > 0 {
            format!(
                "Final values on {} ({hidden} runs without a finite value not shown)",
                p.problem
            )
        } else {
            format!("Final values on {}", p.problem)
        };
        d.chart(
            &format!("final_{}", p.problem),
            format!("Final values on {} (box plots)", p.problem),
            ChartSpec::Box {
                title: chart_title,
                y_label: "final value".into(),
                data,
            },
        );
    }
}

/// Convergence against evaluations and against iterations.
pub(crate) fn convergence(d: &mut Doc, v: &ViewModel) {
    d.h(2, "Convergence");
    d.p(
        "The median best-so-far value over the runs of each optimiser (line) and its interquartile range \
         (band), against objective evaluations (log scale: the fair clock) and against iterations \
         (generations, the paper's view: one iteration of different optimisers costs different numbers of \
         evaluations). When the optimum f* is known the charts show the gap f - f* (floored at 1e-16).",
    );
    for p in &v.problems {
        let known = p.reference.is_some_and(|r| r.known_optimum);
        let y_label = if known {
            "best-so-far f - f*"
        } else {
            "best-so-far f"
        };
        for by_iter in [false, true] {
            let bands: Vec<charts::Band> = with_runs(p)
                .map(|o| charts::Band {
                    label: o.optimizer.clone(),
                    points: if by_iter {
                        o.convergence_iterations.clone()
                    } else {
                        o.convergence_evaluations.clone()
                    },
                })
                .collect();
            let ys = bands
                .iter()
                .flat_map(|b| b.points.iter().flat_map(|q| [q.1, q.2]));
            let (stem, what) = if by_iter {
                (format!("convergence_iter_{}", p.problem), "iterations")
            } else {
                (format!("convergence_{}", p.problem), "evaluations")
            };
            let title = format!("Convergence on {} against {what}", p.problem);
            let spec = match Axis::fit(ys, None, y_label) {
                Some(y) => {
                    let x = if by_iter {
                        let max = (p.max_iterations as f64).max(1.0);
                        Axis::new(0.0, max, Scale::Linear, what)
                    } else {
                        let max = (p.max_evaluations as f64).max(10.0);
                        Axis::new(1.0, max, Scale::Log, what)
                    };
                    ChartSpec::Convergence {
                        title: title.clone(),
                        x,
                        y,
                        bands,
                    }
                }
                None => ChartSpec::Unavailable("no finite best-so-far value".into()),
            };
            d.chart(&stem, title, spec);
        }
    }
}

/// The best-so-far at fixed budgets.
pub(crate) fn fixed_budget(d: &mut Doc, v: &ViewModel) {
    d.h(2, "Fixed budget");
    d.p(
        "The best-so-far value after fixed numbers of evaluations (fractions of the largest number of \
         evaluations a run of the problem spent): who is ahead early and who late. A run with no finite \
         value yet counts as +inf.",
    );
    let mut t = Table::new(
        "fixed_budget",
        &[
            "problem",
            "optimizer",
            "budget",
            "best",
            "median",
            "mean",
            "sd",
            "worst",
        ],
    );
    for p in &v.problems {
        for o in with_runs(p) {
            for b in &o.fixed_budget {
                let mut row: Vec<Cell> = vec![
                    p.problem.as_str().into(),
                    o.optimizer.as_str().into(),
                    b.budget.into(),
                ];
                row.extend(summary_cells(b.summary));
                t.push(row);
            }
        }
    }
    d.table(t);
}

/// Runs that reached each target, ERT, and the runtime ECDFs.
pub(crate) fn fixed_target(d: &mut Doc, v: &ViewModel, settings: &ReportSettings) {
    d.h(2, "Fixed target");
    d.p(format!(
        "For each target f_ref + Δf (Δf in {}): how many runs reached it, and the expected running time \
         ERT (COCO's definition: the evaluations of all runs until they reached the target or ended, \
         divided by the number of runs that reached it; inf when none did). f_ref is the known optimum, \
         or, for problems without one (marked \"best found\"), the best value any run found.",
        settings
            .target_precisions
            .iter()
            .map(|x| short(*x))
            .collect::<Vec<_>>()
            .join(", ")
    ));
    let mut t = Table::new(
        "fixed_target",
        &[
            "problem",
            "optimizer",
            "f_ref",
            "Δf",
            "target",
            "successes",
            "runs",
            "success rate",
            "ERT",
        ],
    );
    for p in &v.problems {
        let Some(r) = p.reference else { continue };
        let kind = if r.known_optimum {
            short(r.value)
        } else {
            format!("{} (best found)", short(r.value))
        };
        for o in with_runs(p) {
            for tr in &o.fixed_target {
                t.push(vec![
                    p.problem.as_str().into(),
                    o.optimizer.as_str().into(),
                    kind.clone().into(),
                    tr.precision.into(),
                    tr.target.into(),
                    tr.successes.into(),
                    tr.runs.into(),
                    tr.success_rate.into(),
                    tr.ert.into(),
                ]);
            }
        }
    }
    d.table(t);
    d.p(
        "Runtime ECDF: the fraction of (run, target) pairs solved within a number of evaluations, over all \
         targets above (COCO's empirical runtime distribution; higher and further left is better).",
    );
    for p in v.problems.iter().filter(|p| p.reference.is_some()) {
        let curves: Vec<charts::Curve> = with_runs(p)
            .map(|o| charts::Curve {
                label: o.optimizer.clone(),
                points: o.ecdf.clone(),
            })
            .collect();
        let title = format!("Runtime ECDF on {}", p.problem);
        d.chart(
            &format!("ecdf_{}", p.problem),
            title.clone(),
            ChartSpec::Ecdf {
                title,
                max_evals: p.max_evaluations as f64,
                curves,
            },
        );
    }
}

/// Every pair of optimisers on each problem.
pub(crate) fn pairwise(d: &mut Doc, v: &ViewModel) {
    d.h(2, "Pairwise comparisons");
    d.p(
        "Every pair of optimisers on each problem: U is the Mann-Whitney statistic of the first against \
         the second (pairs where the first ends higher, ties half; small U favours the first); p is \
         two-sided, exact for samples under 50 without ties, else from the normal approximation with tie \
         and continuity correction; p (Holm) is corrected over the family below. A12 is the probability that a run of the first ends lower than a run of \
         the second, its size the Vargha-Delaney magnitude. score = (first - second) / max(|first|, \
         |second|) of the medians' precisions f - f_opt (floored at 1e-8) where the optimum is known, \
         else of the median final values; the verdict (of the first) is equivalent when |score| <= rope, \
         better or worse when beyond it and p (Holm) < alpha that way, else undecided.",
    );
    d.p(super::problem_families(v));
    let mut t = Table::new(
        "pairwise",
        &[
            "problem", "first", "second", "U", "p", "method", "p (Holm)", "A12", "effect", "score",
            "verdict",
        ],
    );
    for p in &v.problems {
        for pair in &p.pairwise {
            t.push(vec![
                p.problem.as_str().into(),
                pair.first.as_str().into(),
                pair.second.as_str().into(),
                pair.u.into(),
                pair.p.into(),
                match pair.method {
                    RankSumMethod::Exact => "exact",
                    RankSumMethod::Normal => "normal",
                }
                .into(),
                pair.p_holm.into(),
                pair.a12_first_better.into(),
                Magnitude::of(pair.a12_first_better).as_str().into(),
                pair.effect.into(),
                pair.verdict.into(),
            ]);
        }
    }
    d.table(t);
}
