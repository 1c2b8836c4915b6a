//! What a report says of runs on problems of other forms (records with `form`): which
//! scalar each statistic uses ([`Score`]), the adaptations the experiment asked for, and
//! for constraints the feasible fraction and the first feasible evaluation per optimiser
//! and dimension.
//! Nothing for an experiment whose records have no `form` (their report is as before).

use crate::doc::{Block, Cell, Table};
use optbench_stats::summarize;
use optbench_store::record::{RunRecord, Score, Status};
use serde::Serialize;
use std::collections::BTreeMap;

/// The forms part of a report (`forms` in summary.json).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct Forms {
    /// Each score used, with the words the report gives it and its number of runs.
    pub(crate) scores: BTreeMap<String, ScoreUse>,
    /// Each (optimiser, adaptation) asked for, with its number of runs.
    pub(crate) adaptations: Vec<AdaptationUse>,
    /// Per optimiser and dimension on constrained problems: feasible runs and first
    /// feasible evaluations.
    pub(crate) feasibility: Vec<Feasibility>,
}

/// One score's use.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct ScoreUse {
    /// What it is.
    pub(crate) meaning: &'static str,
    /// Completed runs scored by it.
    pub(crate) runs: usize,
}

/// One adaptation's use.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct AdaptationUse {
    /// The optimiser's label.
    pub(crate) optimizer: String,
    /// The adaptation's name.
    pub(crate) adaptation: &'static str,
    /// Runs that used it.
    pub(crate) runs: usize,
}

/// One optimiser's feasibility on the constrained problems of one dimension.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub(crate) struct Feasibility {
    /// The optimiser's label.
    pub(crate) optimizer: String,
    /// The problems' dimension (`dim` of their parameters; `None` for problems without).
    pub(crate) dim: Option<u64>,
    /// Completed runs on constrained problems.
    pub(crate) runs: usize,
    /// Of those, the runs that found a feasible point.
    pub(crate) feasible: usize,
    /// The median evaluation of the first feasible point, over the runs that found one.
    pub(crate) median_first_feasible: Option<f64>,
}

/// The forms part of `records`; `None` when no record has a `form`.
pub(crate) fn forms(records: &[RunRecord]) -> Option<Forms> {
    let with: Vec<&RunRecord> = records
        .iter()
        .filter(|r| r.status == Status::Ok && r.form.is_some())
        .collect();
    if with.is_empty() {
        return None;
    }
    let mut scores: BTreeMap<String, ScoreUse> = BTreeMap::new();
    let mut adaptations: BTreeMap<(String, &'static str), usize> = BTreeMap::new();
    let mut feasibility: BTreeMap<(String, Option<u64>), (usize, Vec<f64>)> = BTreeMap::new();
    for r in &with {
        let Some(f) = r.form.as_ref() else { continue };
        let key = serde_json::to_value(f.score)
            .ok()
            .and_then(|v| v.as_str().map(str::to_owned))
            .unwrap_or_default();
        scores
            .entry(key)
            .or_insert(ScoreUse {
                meaning: f.score.describe(),
                runs: 0,
            })
            .runs += 1;
        for a in &f.adaptations {
            *adaptations
                .entry((r.optimizer.clone(), a.name()))
                .or_default() += 1;
        }
        if f.score == Score::BestFeasible {
            let dim = r
                .problem_params
                .get("dim")
                .and_then(serde_json::Value::as_u64);
            let e = feasibility.entry((r.optimizer.clone(), dim)).or_default();
            e.0 += 1;
            if let Some(at) = f.first_feasible {
                e.1.push(at as f64);
            }
        }
    }
    Some(Forms {
        scores,
        adaptations: adaptations
            .into_iter()
            .map(|((optimizer, adaptation), runs)| AdaptationUse {
                optimizer,
                adaptation,
                runs,
            })
            .collect(),
        feasibility: feasibility
            .into_iter()
            .map(|((optimizer, dim), (runs, firsts))| Feasibility {
                optimizer,
                dim,
                runs,
                feasible: firsts.len(),
                median_first_feasible: summarize(&firsts).map(|s| s.median),
            })
            .collect(),
    })
}

/// The blocks that say it, under a heading of their own.
pub(crate) fn blocks(f: &Forms) -> Vec<Block> {
    let mut out = vec![Block::Heading(2, "Scores and adaptations".into())];
    out.push(Block::List(
        f.scores
            .values()
            .map(|s| format!("{} runs are scored by {}.", s.runs, s.meaning))
            .collect(),
    ));
    if !f.adaptations.is_empty() {
        out.push(Block::Para(format!(
            "Adaptations asked for by the experiment (the optimiser does not serve what the \
             problem has; `relax`: integer and categorical variables searched as continuous, \
             the problem rounding them; `ignore_noise`: noisy values taken as exact): {}.",
            f.adaptations
                .iter()
                .map(|a| format!("`{}` {} ({} runs)", a.optimizer, a.adaptation, a.runs))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    if !f.feasibility.is_empty() {
        let mut t = Table::new(
            "feasibility",
            &[
                "optimizer",
                "dimension",
                "runs",
                "feasible runs",
                "feasible fraction",
                "median first feasible evaluation",
            ],
        );
        for r in &f.feasibility {
            t.push(vec![
                Cell::Text(r.optimizer.clone()),
                r.dim.map_or(Cell::Text(String::new()), Cell::Int),
                Cell::Int(r.runs as u64),
                Cell::Int(r.feasible as u64),
                Cell::Num(r.feasible as f64 / r.runs as f64),
                Cell::Num(r.median_first_feasible.unwrap_or(f64::NAN)),
            ]);
        }
        out.push(Block::Para(
            "Constrained problems, per optimiser and dimension: the runs that found a feasible \
             point, and when (the median over those runs of the evaluation of their first \
             feasible point; a run without one has no best value and ranks after every run \
             that has)."
                .into(),
        ));
        out.push(Block::Table(t));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(optimizer: &str, form: serde_json::Value) -> RunRecord {
        record_in(optimizer, 2, form)
    }

    fn record_in(optimizer: &str, dim: u64, form: serde_json::Value) -> RunRecord {
        serde_json::from_value(serde_json::json!({
            "problem": "p", "problem_params": {"dim": dim}, "optimizer": optimizer, "params": {}, "rep": 0,
            "seed": 0, "status": "ok", "stop": "budget", "best_f": null, "best_x": [],
            "evaluations": 10, "iterations": 1, "nonfinite": 0, "optimum": null,
            "trace": [], "seconds": 0.0, "form": form
        }))
        .unwrap()
    }

    #[test]
    fn counts_scores_adaptations_and_feasible_runs() {
        let c = |first: Option<u64>| serde_json::json!({"schema": 1, "score": "best_feasible", "first_feasible": first});
        let records = vec![
            record("de", c(Some(10))),
            record("de", c(None)),
            record("de", c(Some(30))),
            record_in("de", 5, c(None)),
            record(
                "ga",
                serde_json::json!({"schema": 1, "score": "noise_free", "adaptations": ["ignore_noise"]}),
            ),
        ];
        let f = forms(&records).unwrap();
        assert_eq!(f.scores["best_feasible"].runs, 4);
        assert_eq!(f.scores["noise_free"].runs, 1);
        assert_eq!(
            f.adaptations,
            [AdaptationUse {
                optimizer: "ga".into(),
                adaptation: "ignore_noise",
                runs: 1
            }]
        );
        assert_eq!(
            f.feasibility,
            [
                Feasibility {
                    optimizer: "de".into(),
                    dim: Some(2),
                    runs: 3,
                    feasible: 2,
                    median_first_feasible: Some(20.0)
                },
                Feasibility {
                    optimizer: "de".into(),
                    dim: Some(5),
                    runs: 1,
                    feasible: 0,
                    median_first_feasible: None
                }
            ]
        );
        assert!(forms(&[record("de", serde_json::Value::Null)]).is_none());
    }
}
