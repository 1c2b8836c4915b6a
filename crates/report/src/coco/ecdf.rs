//! The report's aggregation over a COCO suite, as cocopp aggregates: runtime ECDFs per
//! dimension over all functions and instances, and per function group.
//!
//! For one suite, one dimension and a set of functions, every finished run of an optimiser
//! on a problem of the suite with those parameters contributes 51 (run, target) pairs, the targets being
//! fopt + Δf with Δf = 10^2, 10^1.8, ..., 10^-8 (cocopp's `10**np.arange(2, -8.2, -0.2)`).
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

use super::export::{BbobProblem, SUITES, coco_problem};
use crate::analysis::{self, Analysis};
use optbench_stats as stats;
use optbench_store::record::RunRecord;
use serde::Serialize;
use std::collections::BTreeSet;
use std::ops::RangeInclusive;

/// The number of functions of each of the COCO suites ([`SUITES`]).
const BBOB_FUNCTIONS: u64 = 24;

/// cocopp's five function groups of the bbob suite (and the suites built on its functions).
pub(crate) const GROUPS: [(&str, &str, RangeInclusive<u64>); 5] = [
    ("separable", "separable", 1..=5),
    ("moderate", "low or moderate conditioning", 6..=9),
    ("ill-conditioned", "high conditioning, unimodal", 10..=14),
    (
        "multimodal",
        "multimodal with adequate global structure",
        15..=19,
    ),
    (
        "weakly-structured",
        "multimodal with weak global structure",
        20..=24,
    ),
];

/// The 51 target precisions Δf of cocopp's runtime ECDFs, 10^2 down to 10^-8.
pub(crate) fn precisions() -> Vec<f64> {
    (0..=50)
        .map(|k| 10f64.powf(f64::from(10 - k) / 5.0))
        .collect()
}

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

/// The aggregates of every optimiser over the problems of `suite` in `dim` whose function
/// is in `functions`, and the largest evaluations any of their runs spent; optimisers
/// without runs there are left out.
pub(crate) fn aggregate(
    a: &Analysis<'_>,
    suite: &str,
    dim: u64,
    functions: &RangeInclusive<u64>,
) -> (Vec<Aggregate>, u64) {
    let deltas = precisions();
    let problems: Vec<(BbobProblem, &analysis::ProblemAnalysis<'_>)> = a
        .problems
        .iter()
        .filter_map(|p| coco_problem(p).map(|b| (b, p)))
        .filter(|(b, _)| b.suite == suite && b.dim == dim && functions.contains(&b.function))
        .collect();
    let mut max_evals = 0;
    let mut out = Vec::new();
    for o in &a.optimizers {
        let mut agg = Aggregate {
            optimizer: o.clone(),
            runs: 0,
            hits: Vec::new(),
        };
        for (b, p) in &problems {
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
/// dimensions ascending, per dimension all functions first, then cocopp's five groups;
/// optimisers ranked best first.
pub(crate) fn cells(a: &Analysis<'_>) -> Vec<SuiteCell> {
    let present: BTreeSet<(usize, u64)> = a
        .problems
        .iter()
        .filter_map(coco_problem)
        .filter_map(|b| Some((SUITES.iter().position(|s| *s == b.suite)?, b.dim)))
        .collect();
    let all = ("all", "all functions", 1..=BBOB_FUNCTIONS);
    let mut out = Vec::new();
    for &(suite, dim) in &present {
        let suite = SUITES[suite];
        for (key, name, functions) in std::iter::once(&all).chain(GROUPS.iter()) {
            let (aggs, budget) = aggregate(a, suite, dim, functions);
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
                key: (*key).to_owned(),
                functions: format!("f{}-f{} ({name})", functions.start(), functions.end()),
                budget,
                ranking,
            });
        }
    }
    out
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
    fn targets_are_cocopps() {
        let t = precisions();
        assert_eq!(t.len(), 51);
        assert_eq!(t[0], 100.0);
        assert_eq!(t[10], 1.0);
        assert_eq!(t[50], 1e-8);
        assert!((t[1] - 63.095_734_448_019_32).abs() < 1e-12);
        assert!(t.windows(2).all(|w| w[1] < w[0]));
    }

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
        // The groups cover 1-24 once.
        let covered: Vec<u64> = GROUPS.iter().flat_map(|g| g.2.clone()).collect();
        assert_eq!(covered, (1..=24).collect::<Vec<_>>());
    }
}
