//! The report's aggregation over a COCO suite, as cocopp aggregates: runtime ECDFs per
//! dimension over all functions and instances, and per function group.
//!
//! For one suite, one dimension and a set of functions, every finished run of an optimiser
//! on a problem of the suite with those parameters contributes one (run, target) pair per
//! target of cocopp's testbed for its kind (`Kind::precisions`): 51 targets fopt + Δf
//! with Δf = 10^2, 10^1.8, ..., 10^-8 for bbob and the suites of one objective (noisy
//! runs on their noise-free values), 41 down to 10^-6 on the best feasible value for
//! bbob-constrained, and 58 hypervolume indicator gaps for the two-objective suites
//! (10^0 ... 10^-5, 0, and six negative gaps beyond COCO's reference).
//! A pair is solved after the first evaluation whose best-so-far minus fopt is <= Δf; the
//! ECDF at a budget b is the fraction of pairs solved within b evaluations. cocopp draws
//! the same function of the data against evaluations / dimension and, where some runs
//! fail, adds bootstrapped simulated restarts; this module draws the plain empirical
//! distribution, without restarts.
//!
//! The ranking within a (dimension, functions) cell orders the optimisers by the fraction
//! of pairs solved at the cell's largest budget (the ECDF's right end, by which cocopp
//! orders its legend), then by the area under the ECDF over log(evaluations) from 1 to
//! that budget, normalised to [0, 1]: the mean over pairs of `ln(B / t) / ln B` for a
//! pair solved at `t <= B` (0 if unsolved), which rewards solving early.

use crate::analysis::{self, Analysis};
use crate::suite::{CocoProblem, SUITES, coco_problem, group};
use optbench_stats as stats;
use optbench_store::record::RunRecord;
use serde::Serialize;
use std::collections::BTreeSet;

/// The aggregated ECDF of one optimiser over one (dimension, functions) cell.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Aggregate {
    /// The optimiser.
    pub(crate) optimizer: String,
    /// Runs that contributed.
    pub(crate) runs: usize,
    /// For every (run, target) pair, its hitting time (`None`: not solved).
    pub(crate) hits: Vec<Option<u64>>,
}

impl Aggregate {
    /// The fraction of pairs solved within `budget` evaluations.
    pub(crate) fn solved(&self, budget: u64) -> f64 {
        let n = self
            .hits
            .iter()
            .filter(|h| h.is_some_and(|t| t <= budget))
            .count();
        n as f64 / self.hits.len().max(1) as f64
    }

    /// The normalised area under the ECDF over ln(evaluations) in [0, ln budget].
    pub(crate) fn area(&self, budget: u64) -> f64 {
        if budget <= 1 {
            return self.solved(budget);
        }
        let top = (budget as f64).ln();
        let sum: f64 = self
            .hits
            .iter()
            .filter_map(|h| h.filter(|&t| t <= budget))
            .map(|t| (top - (t.max(1) as f64).ln()) / top)
            .sum();
        sum / self.hits.len().max(1) as f64
    }
}

/// The (run, target) hitting times of `runs` on a problem with best value `fopt`.
fn hits(runs: &[&RunRecord], fopt: f64, deltas: &[f64]) -> Vec<Option<u64>> {
    runs.iter()
        .flat_map(|r| {
            deltas.iter().map(move |&d| {
                stats::hitting_time(r.trace.iter().map(|t| (t.eval, t.best - fopt)), d)
            })
        })
        .collect()
}

/// The aggregates of every optimiser over `problems` (of one suite and dimension) on the
/// targets of their kind, and the largest evaluations any of their runs spent; optimisers
/// without runs there are left out.
fn aggregate(
    a: &Analysis<'_>,
    problems: &[(CocoProblem, &analysis::ProblemAnalysis<'_>)],
) -> (Vec<Aggregate>, u64) {
    let Some(kind) = problems.first().map(|(b, _)| b.kind) else {
        return (Vec::new(), 0);
    };
    let deltas = kind.precisions();
    let mut max_evals = 0;
    let mut out = Vec::new();
    for o in &a.optimizers {
        let mut agg = Aggregate {
            optimizer: o.clone(),
            runs: 0,
            hits: Vec::new(),
        };
        for (b, p) in problems {
            for g in p.groups.iter().filter(|g| &g.optimizer == o) {
                agg.runs += g.runs.len();
                agg.hits.extend(hits(&g.runs, b.fopt, &deltas));
                max_evals = g
                    .runs
                    .iter()
                    .map(|r| r.evaluations)
                    .fold(max_evals, u64::max);
            }
        }
        if agg.runs > 0 {
            out.push(agg);
        }
    }
    (out, max_evals)
}

/// Best first: by pairs solved at `budget`, then by ECDF area, then by label.
fn ranked(aggs: &[Aggregate], budget: u64) -> Vec<usize> {
    let mut idx: Vec<usize> = (0..aggs.len()).collect();
    idx.sort_by(|&i, &j| {
        let key = |k: usize| (aggs[k].solved(budget), aggs[k].area(budget));
        key(j)
            .partial_cmp(&key(i))
            .unwrap_or(std::cmp::Ordering::Equal)
            .then_with(|| aggs[i].optimizer.cmp(&aggs[j].optimizer))
    });
    idx
}

/// The aggregated ECDFs of every (suite, dimension, function group) cell of the runs of
/// `a` on COCO's suites (nothing without such runs): suites in the order of [`SUITES`],
/// dimensions ascending, per dimension all functions first, then cocopp's groups with
/// runs (`suite::group`); optimisers ranked best first.
pub(crate) fn cells(a: &Analysis<'_>) -> Vec<SuiteCell> {
    let coco: Vec<(CocoProblem, &analysis::ProblemAnalysis<'_>)> = a
        .problems
        .iter()
        .filter_map(|p| coco_problem(p).map(|b| (b, p)))
        .collect();
    let present: BTreeSet<(usize, u64)> = coco
        .iter()
        .filter_map(|(b, _)| Some((SUITES.iter().position(|s| *s == b.suite)?, b.dim)))
        .collect();
    let mut out = Vec::new();
    for &(suite, dim) in &present {
        let suite = SUITES[suite];
        let here: Vec<(CocoProblem, &analysis::ProblemAnalysis<'_>)> = coco
            .iter()
            .filter(|(b, _)| b.suite == suite && b.dim == dim)
            .copied()
            .collect();
        let kind = here[0].0.kind;
        // All functions, then each group in the order of its first function.
        let mut groups: Vec<(String, String, Vec<u64>)> =
            vec![("all".into(), "all functions".into(), Vec::new())];
        let mut functions: Vec<u64> = here.iter().map(|(b, _)| b.function).collect();
        functions.sort_unstable();
        functions.dedup();
        for &f in &functions {
            groups[0].2.push(f);
            if let Some(g) = group(suite, kind, f) {
                match groups[1..].iter_mut().find(|(k, _, _)| *k == g.key) {
                    Some(entry) => entry.2.push(f),
                    None => groups.push((g.key, g.name, vec![f])),
                }
            }
        }
        for (key, name, functions) in groups {
            let members: Vec<_> = here
                .iter()
                .filter(|(b, _)| functions.contains(&b.function))
                .copied()
                .collect();
            let (aggs, budget) = aggregate(a, &members);
            if aggs.is_empty() {
                continue;
            }
            let grid = analysis::log_grid(budget, 120);
            let ranking = ranked(&aggs, budget)
                .into_iter()
                .map(|i| {
                    let g = &aggs[i];
                    SuiteEntry {
                        optimizer: g.optimizer.clone(),
                        runs: g.runs,
                        pairs: g.hits.len(),
                        solved_at_budget: g.solved(budget),
                        ecdf_area: g.area(budget),
                        curve: grid.iter().map(|&e| (e as f64, g.solved(e))).collect(),
                    }
                })
                .collect();
            out.push(SuiteCell {
                suite: suite.to_owned(),
                dim,
                key,
                functions: format!("{} ({name})", function_list(&functions)),
                targets: kind.describe_targets(),
                budget,
                ranking,
            });
        }
    }
    out
}

/// Functions as cocopp lists them: `f1-f5` for a run of consecutive numbers, else
/// `f1, f2, f11`.
fn function_list(functions: &[u64]) -> String {
    match (functions.first(), functions.last()) {
        (Some(a), Some(b)) if functions.len() > 2 && b - a + 1 == functions.len() as u64 => {
            format!("f{a}-f{b}")
        }
        _ => functions
            .iter()
            .map(|f| format!("f{f}"))
            .collect::<Vec<_>>()
            .join(", "),
    }
}

/// One (suite, dimension, functions) cell of the aggregation.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct SuiteCell {
    /// The suite (`bbob`, one of [`SUITES`]).
    pub(crate) suite: String,
    /// The dimension.
    pub(crate) dim: u64,
    /// `all` or the group's key (`separable`, ...).
    pub(crate) key: String,
    /// The functions, as `f1-f5 (separable)`.
    pub(crate) functions: String,
    /// The targets, in words.
    pub(crate) targets: &'static str,
    /// The largest evaluations of a run in the cell.
    pub(crate) budget: u64,
    /// The optimisers, best first.
    pub(crate) ranking: Vec<SuiteEntry>,
}

/// One optimiser in a [`SuiteCell`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct SuiteEntry {
    /// The optimiser.
    pub(crate) optimizer: String,
    /// Its runs in the cell.
    pub(crate) runs: usize,
    /// Its (run, target) pairs.
    pub(crate) pairs: usize,
    /// The fraction of pairs solved at the cell's budget.
    pub(crate) solved_at_budget: f64,
    /// The normalised area under its ECDF.
    pub(crate) ecdf_area: f64,
    /// The ECDF `(evaluations, fraction solved)` on a log grid (chart data).
    #[serde(skip)]
    pub(crate) curve: Vec<(f64, f64)>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solved_fraction_and_area_have_closed_forms() {
        let g = Aggregate {
            optimizer: "a".into(),
            runs: 1,
            hits: vec![Some(1), Some(10), None, Some(1000)],
        };
        assert_eq!(g.solved(100), 0.5);
        assert_eq!(g.solved(1000), 0.75);
        // Budget 100: ln(100/1)/ln 100 = 1, ln(100/10)/ln 100 = 0.5, the rest 0.
        assert!((g.area(100) - 1.5 / 4.0).abs() < 1e-15);
        assert_eq!(function_list(&[1, 2, 3, 4, 5]), "f1-f5");
        assert_eq!(function_list(&[1, 2, 11]), "f1, f2, f11");
    }
}
