//! The report of a suite: problems that differ only in their instance are one cell
//! (a function in a dimension), and the cell's runs are pooled over its instances, as
//! cocopp pools them: the ERT to each target is the evaluations of every run of every
//! instance until it hit the target (or ended) over the runs that hit it.
//!
//! A report is aggregated when its experiment varies instances (some cell holds two or
//! more problems) unless `[report] per_problem = true`; `per_problem = false` aggregates
//! any experiment. Per-problem detail (final values, convergence, tests, sweeps charts of
//! every problem) is then left out of the document, so a suite's report grows with its
//! functions and dimensions, not with its instances; `summary.json`, `ioh/` and `coco/`
//! keep every run.

use crate::analysis::Analysis;
use optbench_stats::{Ert, quantile};
use serde::Serialize;

/// One optimiser in one cell.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct PooledOptimizer {
    /// Its label.
    pub(crate) optimizer: String,
    /// Finished runs over the instances.
    pub(crate) runs: usize,
    /// Failed runs (excluded).
    pub(crate) failed: usize,
    /// Median over the runs of the final precision `f - f_ref` (`+inf`: no finite value).
    pub(crate) median_precision: f64,
    /// ERT to each precision of [`Aggregate::precisions`], pooled over the instances.
    pub(crate) ert: Vec<Ert>,
}

/// A function in a dimension: the problems that differ only in `instance`.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct PooledCell {
    /// The problems' label without `instance` (`bbob?function=3&dim=5`).
    pub(crate) cell: String,
    /// The cell as the report names it: as cocopp does on COCO's suites (`f3 5-D`), else
    /// [`PooledCell::cell`].
    #[serde(skip)]
    pub(crate) name: String,
    /// The dimension (0 when the validation does not know it).
    pub(crate) dim: usize,
    /// The instances (problems) pooled.
    pub(crate) instances: usize,
    /// Per optimiser, by label.
    pub(crate) optimizers: Vec<PooledOptimizer>,
}

/// The aggregated view of a suite.
#[derive(Debug, Clone, Serialize)]
pub(crate) struct Aggregate {
    /// The target precisions Δf of the ERT columns (targets `f_ref + Δf`).
    pub(crate) precisions: Vec<f64>,
    /// The cells, in the order of their first problem.
    pub(crate) cells: Vec<PooledCell>,
}

/// A problem label without its `instance` parameter.
pub(crate) fn cell_of(label: &str) -> String {
    let Some((head, query)) = label.split_once('?') else {
        return label.to_owned();
    };
    let kept: Vec<&str> = query
        .split('&')
        .filter(|kv| kv.split('=').next() != Some("instance"))
        .collect();
    if kept.is_empty() {
        head.to_owned()
    } else {
        format!("{head}?{}", kept.join("&"))
    }
}

/// Whether a report of `a` is aggregated: `per_problem` as set, else when some cell holds
/// two or more problems.
pub(crate) fn aggregated(a: &Analysis<'_>, per_problem: Option<bool>) -> bool {
    match per_problem {
        Some(detail) => !detail,
        None => {
            let mut seen = std::collections::BTreeSet::new();
            a.problems.iter().any(|p| !seen.insert(cell_of(&p.label)))
        }
    }
}

/// The aggregate of `a` over instances.
pub(crate) fn build(a: &Analysis<'_>, precisions: &[f64]) -> Aggregate {
    let mut cells: Vec<PooledCell> = Vec::new();
    for p in &a.problems {
        let key = cell_of(&p.label);
        let at = match cells.iter().position(|c| c.cell == key) {
            Some(i) => i,
            None => {
                cells.push(PooledCell {
                    name: crate::suite::cell_name(p).unwrap_or_else(|| key.clone()),
                    cell: key,
                    dim: p.info.map_or(0, |i| i.dim),
                    instances: 0,
                    optimizers: Vec::new(),
                });
                cells.len() - 1
            }
        };
        let cell = &mut cells[at];
        cell.instances += 1;
        for g in &p.groups {
            let i = match cell
                .optimizers
                .iter()
                .position(|o| o.optimizer == g.optimizer)
            {
                Some(i) => i,
                None => {
                    cell.optimizers.push(PooledOptimizer {
                        optimizer: g.optimizer.clone(),
                        runs: 0,
                        failed: 0,
                        median_precision: f64::INFINITY,
                        ert: precisions
                            .iter()
                            .map(|_| Ert {
                                successes: 0,
                                runs: 0,
                                evaluations: 0,
                                ert: f64::INFINITY,
                            })
                            .collect(),
                    });
                    cell.optimizers.len() - 1
                }
            };
            let o = &mut cell.optimizers[i];
            o.runs += g.runs.len();
            o.failed += g.failed;
            for (e, t) in o.ert.iter_mut().zip(&g.targets) {
                e.successes += t.ert.successes;
                e.runs += t.ert.runs;
                e.evaluations += t.ert.evaluations;
            }
        }
    }
    // Medians of the pooled final precisions, and the pooled ERTs.
    for cell in &mut cells {
        for o in &mut cell.optimizers {
            let mut finals: Vec<f64> = a
                .problems
                .iter()
                .filter(|p| cell_of(&p.label) == cell.cell)
                .flat_map(|p| {
                    let reference = p.reference.map_or(0.0, |r| r.value);
                    p.groups
                        .iter()
                        .filter(|g| g.optimizer == o.optimizer)
                        .flat_map(move |g| g.finals.iter().map(move |f| f - reference))
                })
                .collect();
            finals.sort_by(f64::total_cmp);
            if !finals.is_empty() {
                o.median_precision = quantile(&finals, 0.5);
            }
            for e in &mut o.ert {
                e.ert = if e.successes == 0 {
                    f64::INFINITY
                } else {
                    e.evaluations as f64 / e.successes as f64
                };
            }
        }
        cell.optimizers
            .sort_by(|x, y| x.optimizer.cmp(&y.optimizer));
    }
    Aggregate {
        precisions: precisions.to_vec(),
        cells,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cell_drops_the_instance_only() {
        assert_eq!(
            cell_of("bbob?function=3&dim=5&instance=101"),
            "bbob?function=3&dim=5"
        );
        assert_eq!(cell_of("sphere?instance=2"), "sphere");
        assert_eq!(cell_of("path@s1"), "path@s1");
        assert_eq!(
            cell_of("rastrigin?dim=10&rotate=true"),
            "rastrigin?dim=10&rotate=true"
        );
    }
}
