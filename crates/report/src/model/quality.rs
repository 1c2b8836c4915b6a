//! The quality of the best points: every quality measure a problem computed for the best
//! point of each run (`quality` in `results.jsonl`), summarised per optimiser.
//!
//! A measure is a *flag* when every finite value of it, over all runs of the problem, is
//! 0 or 1 (the convention of [`Problem::quality`](optbench_core::Problem::quality));
//! a flag is shown as the rate of runs at 1, any other measure as its median and
//! interquartile range. Non-finite values (stored as `null`) are left out and the count
//! of runs says how many remain.

use super::{QualityModel, QualityStats};
use crate::analysis::ProblemAnalysis;
use std::collections::BTreeSet;

/// The quality measures of `p`, by name, with their statistics per optimiser.
pub(crate) fn quality(p: &ProblemAnalysis<'_>) -> Vec<QualityModel> {
    let names: BTreeSet<&str> = p
        .groups
        .iter()
        .flat_map(|g| g.runs.iter().flat_map(|r| r.quality.keys()))
        .map(String::as_str)
        .collect();
    names
        .into_iter()
        .map(|name| {
            let values = |g: &crate::analysis::Group<'_>| -> Vec<f64> {
                g.runs
                    .iter()
                    .filter_map(|r| r.quality.get(name).copied().flatten())
                    .filter(|v| v.is_finite())
                    .collect()
            };
            let flag = p
                .groups
                .iter()
                .flat_map(&values)
                .all(|v| v == 0.0 || v == 1.0);
            let optimizers = p
                .groups
                .iter()
                .filter(|g| !g.runs.is_empty())
                .filter_map(|g| {
                    let v = values(g);
                    let s = optbench_stats::summarize(&v)?;
                    Some(QualityStats {
                        optimizer: g.optimizer.clone(),
                        runs: v.len(),
                        median: s.median,
                        q1: s.q1,
                        q3: s.q3,
                        min: s.best,
                        max: s.worst,
                        rate: flag.then(|| v.iter().sum::<f64>() / v.len() as f64),
                    })
                })
                .collect();
            QualityModel {
                measure: name.to_owned(),
                flag,
                optimizers,
            }
        })
        .collect()
}
