//! From the analysis of one view (and its stored validation) to its [`ViewModel`].

use super::quality::quality;
use super::{
    AtBudget, BestRun, DownstreamModel, FailedRun, FigureModel, MetricModel, Notes, OptimizerModel,
    PairModel, PassRate, ProblemModel, ProblemOutcome, ProblemVerdict, RankingModel,
    ReferenceModel, SweepModel, SweepVariable, TargetModel, Versus, ViewModel,
};
use crate::analysis::{self, Analysis, Group, Pair, ProblemAnalysis};
use crate::checks::Checks;
use optbench_stats::Verdict;
use optbench_store::record::{RunRecord, Status, Stop};
use std::collections::BTreeSet;

/// Grid points of the convergence charts against evaluations (log spaced) and against
/// iterations (linear), and of the runtime ECDF.
const EVALUATION_GRID: usize = 80;
const ITERATION_GRID: usize = 100;
const ECDF_GRID: usize = 120;

/// At most this many failed runs are listed.
const FAILED_LISTED: usize = 10;

/// The model of one view: `records` (the view's), their analysis and the validation
/// found for them.
pub(crate) fn build(
    view: &str,
    records: &[RunRecord],
    a: &Analysis<'_>,
    checks: &Checks,
    settings: &crate::settings::ReportSettings,
) -> ViewModel {
    let alpha = settings.alpha;
    let problems: Vec<ProblemModel> = a
        .problems
        .iter()
        .map(|p| problem(p, alpha, settings.rope))
        .collect();
    let mut failed: Vec<&RunRecord> = records
        .iter()
        .filter(|r| r.status == Status::Failed)
        .collect();
    failed
        .sort_by(|x, y| (&x.problem, &x.optimizer, x.rep).cmp(&(&y.problem, &y.optimizer, y.rep)));
    ViewModel {
        view: view.to_owned(),
        runs: records.len(),
        failed: failed.len(),
        optimizers: a.optimizers.clone(),
        ranking: a.ranking.as_ref().map(|r| RankingModel {
            problems: r.problems.clone(),
            optimizers: r.optimizers.clone(),
            friedman: r.test.clone(),
            nemenyi_cd: r.cd,
            nemenyi_groups: r.cd.map_or_else(Vec::new, |cd| {
                crate::charts::nemenyi_groups(&r.test.mean_ranks, cd)
            }),
            signed_rank: super::across::signed_rank(r, alpha),
            bayes: super::across::bayes(r),
            score: super::across::score_name(r),
            rope: r.rope,
            design: super::across::design(r, alpha),
        }),
        profiles: a.profiles.as_ref().map(super::across::profiles),
        failed_runs: failed
            .iter()
            .take(FAILED_LISTED)
            .map(|r| FailedRun {
                problem: r.problem.clone(),
                optimizer: r.optimizer.clone(),
                rep: r.rep,
                message: r.message.clone().unwrap_or_else(|| "(no message)".into()),
            })
            .collect(),
        sweeps: checks
            .sweeps
            .iter()
            .map(|s| SweepModel {
                problem: a.problems[s.problem].label.clone(),
                optimizer: s.optimizer.clone(),
                rep: s.rep,
                x: s.sweep.x.clone(),
                f: s.sweep.f,
                validated: s.sweep.validated(),
                variables: s
                    .sweep
                    .variables
                    .iter()
                    .map(|v| SweepVariable {
                        name: v.name.clone(),
                        at: v.at,
                        full: (v.full.window, v.full.min),
                        zoom: (v.zoom.window, v.zoom.min),
                        verdict: v.verdict,
                    })
                    .collect(),
                sweep: s.sweep.clone(),
            })
            .collect(),
        downstream: downstream(a, checks),
        downstream_runs: pass_rates(records),
        figures: checks
            .figures
            .iter()
            .map(|f| {
                let p = &a.problems[f.problem];
                FigureModel {
                    problem: p.label.clone(),
                    optimizer: f.optimizer.clone(),
                    figure: f.figure.clone(),
                    point: p
                        .groups
                        .iter()
                        .find(|g| g.optimizer == f.optimizer)
                        .and_then(|g| g.best_run)
                        .map_or_else(Vec::new, |r| r.best_x.clone()),
                }
            })
            .collect(),
        notes: Notes {
            validation: checks.notes.clone(),
            sweeps: checks.sweep_notes.clone(),
            downstream: checks.downstream_notes.clone(),
            figures: checks.figure_notes.clone(),
        },
        plugins: super::plugins::plugins(records),
        aggregate: super::aggregate::aggregated(a, settings.per_problem)
            .then(|| super::aggregate::build(a, &settings.target_precisions)),
        problems,
    }
}

fn problem(p: &ProblemAnalysis<'_>, alpha: f64, rope: f64) -> ProblemModel {
    let optimizers: Vec<OptimizerModel> = p.groups.iter().map(|g| optimizer(p, g)).collect();
    ProblemModel {
        problem: p.label.clone(),
        reference: p.reference.map(|r| ReferenceModel {
            value: r.value,
            known_optimum: r.known,
        }),
        max_evaluations: p.max_evals,
        max_iterations: p.max_iters,
        budgets: p.budgets.clone(),
        verdict: verdict(p, &optimizers, alpha, rope),
        optimizers,
        pairwise: p
            .pairs
            .iter()
            .map(|x| PairModel {
                first: p.groups[x.a].optimizer.clone(),
                second: p.groups[x.b].optimizer.clone(),
                u: x.test.u,
                z: x.test.z,
                p: x.test.p,
                method: x.test.method,
                p_holm: x.p_holm,
                a12_first_better: x.a_better,
                effect: x.effect,
                verdict: Verdict::of(x.effect, rope, x.p_holm < alpha, x.a_better > 0.5),
                alpha_used: x.alpha_used,
                power: x.power,
                runs_for_power: x.runs_needed,
                power_minimal: x.power_minimal,
                runs_minimal: x.runs_minimal,
            })
            .collect(),
        family: p.family.into(),
        quality: quality(p),
    }
}

/// The y value of convergence charts: `f - f*` floored at 1e-16 when the optimum is
/// known, else `f`.
fn gap(p: &ProblemAnalysis<'_>) -> impl Fn(f64) -> f64 {
    let known = p.reference.filter(|r| r.known).map(|r| r.value);
    move |v: f64| known.map_or(v, |opt| (v - opt).max(1e-16))
}

fn optimizer(p: &ProblemAnalysis<'_>, g: &Group<'_>) -> OptimizerModel {
    let floor = gap(p);
    let curve = |by_iteration: bool| -> Vec<(f64, f64, f64, f64)> {
        if g.runs.is_empty() {
            return Vec::new();
        }
        let grid = if by_iteration {
            analysis::linear_grid(p.max_iters, ITERATION_GRID)
        } else {
            analysis::log_grid(p.max_evals, EVALUATION_GRID)
        };
        analysis::convergence(&g.runs, &grid, by_iteration)
            .into_iter()
            .map(|(x, q1, m, q3)| (x as f64, floor(q1), floor(m), floor(q3)))
            .collect()
    };
    let ecdf = if p.reference.is_some() && !g.runs.is_empty() {
        let grid = analysis::log_grid(p.max_evals, ECDF_GRID);
        analysis::runtime_ecdf(g, &grid)
            .into_iter()
            .map(|(e, f)| (e as f64, f))
            .collect()
    } else {
        Vec::new()
    };
    let mut evals: Vec<f64> = g.runs.iter().map(|r| r.evaluations as f64).collect();
    evals.sort_by(f64::total_cmp);
    OptimizerModel {
        optimizer: g.optimizer.clone(),
        runs: g.runs.len(),
        failed: g.failed,
        no_finite_value: g.no_value(),
        max_evaluations: g.runs.iter().map(|r| r.evaluations).max().unwrap_or(0),
        median_evaluations: (!evals.is_empty()).then(|| optbench_stats::quantile(&evals, 0.5)),
        ended_by_optimizer: g.runs.iter().filter(|r| r.stop == Stop::Optimizer).count(),
        max_iterations: g.runs.iter().map(|r| r.iterations).max().unwrap_or(0),
        final_values: g.summary,
        finals: g.finals.clone(),
        best_run: g.best_run.map(|r| BestRun {
            rep: r.rep,
            seed: r.seed,
            best_f: r.best_f,
            best_x: r.best_x.clone(),
        }),
        fixed_budget: p
            .budgets
            .iter()
            .zip(&g.at_budget)
            .map(|(b, s)| AtBudget {
                budget: *b,
                summary: *s,
            })
            .collect(),
        fixed_target: g
            .targets
            .iter()
            .map(|t| TargetModel {
                precision: t.precision,
                target: t.target,
                successes: t.ert.successes,
                runs: t.ert.runs,
                success_rate: t.ert.success_rate(),
                ert: t.ert.ert,
            })
            .collect(),
        convergence_evaluations: curve(false),
        convergence_iterations: curve(true),
        ecdf,
    }
}

/// Who wins on a problem, as data: the optimiser with the lowest median final value
/// against every other, by the Holm-corrected rank-sum test at `alpha`, A12 and the
/// margin `rope` on the effect ([`Verdict::of`]).
fn verdict(
    p: &ProblemAnalysis<'_>,
    optimizers: &[OptimizerModel],
    alpha: f64,
    rope: f64,
) -> ProblemVerdict {
    let ranking = p.ranking();
    let outcome = match ranking.as_slice() {
        [] => ProblemOutcome::NoRuns,
        [only] => {
            let g = &p.groups[*only];
            match g.summary {
                Some(s) if s.best.is_finite() => ProblemOutcome::Only {
                    optimizer: g.optimizer.clone(),
                    median: s.median,
                },
                _ => ProblemOutcome::NoFiniteValue {
                    optimizer: g.optimizer.clone(),
                },
            }
        }
        [w, rest @ ..] => {
            let pairs: Vec<(usize, Pair)> = rest
                .iter()
                .filter_map(|&j| p.pair(*w, j).map(|pair| (j, pair)))
                .collect();
            let of = |x: &Pair| Verdict::of(x.effect, rope, x.p_holm < alpha, x.a_better > 0.5);
            let pick = |keep: &dyn Fn(&Pair) -> bool| -> Vec<Versus> {
                pairs
                    .iter()
                    .filter(|(_, x)| keep(x))
                    .map(|(j, x)| Versus {
                        optimizer: p.groups[*j].optimizer.clone(),
                        p_holm: x.p_holm,
                        a12: x.a_better,
                    })
                    .collect()
            };
            ProblemOutcome::Ranked {
                winner: p.groups[*w].optimizer.clone(),
                beats: pick(&|x| of(x) == Verdict::Better),
                beaten_by: pick(&|x| {
                    x.p_holm < alpha && x.a_better < 0.5 && of(x) != Verdict::Equivalent
                }),
                equivalent: pick(&|x| of(x) == Verdict::Equivalent),
                ties: pick(&|x| {
                    of(x) == Verdict::Undecided && !(x.p_holm < alpha && x.a_better < 0.5)
                }),
            }
        }
    };
    ProblemVerdict {
        outcome,
        all_failed: p
            .groups
            .iter()
            .filter(|g| g.runs.is_empty() && g.failed > 0)
            .map(|g| (g.optimizer.clone(), g.failed))
            .collect(),
        unequal_budgets: unequal_budgets(optimizers),
    }
}

/// Each optimiser with runs and its median evaluations, when those medians differ by
/// more than 1 %.
fn unequal_budgets(optimizers: &[OptimizerModel]) -> Option<Vec<(String, f64)>> {
    let medians: Vec<(String, f64)> = optimizers
        .iter()
        .filter_map(|o| Some((o.optimizer.clone(), o.median_evaluations?)))
        .collect();
    let lo = medians.iter().map(|m| m.1).fold(f64::INFINITY, f64::min);
    let hi = medians.iter().map(|m| m.1).fold(0.0, f64::max);
    (medians.len() > 1 && hi > 1.01 * lo).then_some(medians)
}

fn downstream(a: &Analysis<'_>, checks: &Checks) -> Vec<DownstreamModel> {
    checks
        .downstream
        .iter()
        .map(|d| {
            let p = &a.problems[d.problem];
            let mut m = DownstreamModel {
                problem: p.label.clone(),
                optimizer: p.groups[d.group].optimizer.clone(),
                check: d.check.clone(),
                passed: None,
                metrics: Vec::new(),
                headline: Vec::new(),
                failures: Vec::new(),
                error: None,
                series: Vec::new(),
            };
            match &d.outcome {
                Ok(v) => {
                    m.passed = Some(v.passed);
                    m.metrics = v
                        .metrics
                        .iter()
                        .map(|x| MetricModel {
                            name: x.name.clone(),
                            value: x.value,
                            unit: x.unit.clone(),
                        })
                        .collect();
                    m.headline.clone_from(&v.headline);
                    m.failures.clone_from(&v.failures);
                    m.series.clone_from(&v.series);
                }
                Err(e) => m.error = Some(e.to_string()),
            }
            m
        })
        .collect()
}

/// Pass rates of the checks recorded with every run, per (problem, optimiser, check).
fn pass_rates(records: &[RunRecord]) -> Vec<PassRate> {
    let keys: BTreeSet<(&str, &str, &str)> = records
        .iter()
        .filter_map(|r| {
            let d = r.downstream.as_ref()?;
            Some((r.problem.as_str(), r.optimizer.as_str(), d.check.as_str()))
        })
        .collect();
    keys.into_iter()
        .map(|(problem, optimizer, check)| {
            let of: Vec<_> = records
                .iter()
                .filter(|r| r.problem == problem && r.optimizer == optimizer)
                .filter_map(|r| r.downstream.as_ref())
                .filter(|d| d.check == check)
                .collect();
            let passed = of.iter().filter(|d| d.passed).count();
            PassRate {
                problem: problem.to_owned(),
                optimizer: optimizer.to_owned(),
                check: check.to_owned(),
                checked: of.len(),
                passed,
                errors: of.iter().filter(|d| d.error.is_some()).count(),
                rate: passed as f64 / of.len() as f64,
            }
        })
        .collect()
}
