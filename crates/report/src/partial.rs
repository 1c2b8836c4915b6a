//! The mark of a partial report: runs of the experiment's grid (`grid.json`) that are not
//! in the results (a killed run, a merge with `--allow-partial`), stated at the top of
//! `report.md` and `report.html` and as `partial` in `summary.json`.

use crate::doc::Block;
use optbench_store::grid::Grid;
use optbench_store::record::RunRecord;
use serde::Serialize;
use std::collections::HashMap;

/// At most this many incomplete cells are named in the report (all are counted).
const NAMED: usize = 10;

/// How much of the grid a report covers, when runs are missing.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub(crate) struct Partial {
    /// Runs of the grid.
    pub(crate) grid_runs: usize,
    /// Runs of the grid in the results.
    pub(crate) runs: usize,
    /// Runs of the grid not in the results.
    pub(crate) missing: usize,
    /// The first (view, problem, optimiser) cells with runs missing, in the grid's order:
    /// `"de on sphere?dim=2: 0 of 40"` (prefixed `"view fair: "` in a view).
    pub(crate) cells: Vec<String>,
    /// How many cells have runs missing.
    pub(crate) incomplete_cells: usize,
}

/// What of `grid` is missing from `records` (records of other cells are not counted);
/// `None` when every run is there.
pub(crate) fn partial(grid: &Grid, records: &[RunRecord]) -> Option<Partial> {
    let mut have: HashMap<(&str, &str, &str), usize> = HashMap::new();
    for r in records {
        *have
            .entry((r.view_name(), &r.problem, &r.optimizer))
            .or_default() += 1;
    }
    let reps = grid.repetitions as usize;
    let (mut runs, mut cells, mut incomplete_cells) = (0, Vec::new(), 0);
    for (view, optimizers) in grid.view_cells() {
        for p in &grid.problems {
            for &o in &optimizers {
                let n = have
                    .get(&(view, p.label.as_str(), o))
                    .copied()
                    .unwrap_or(0)
                    .min(reps);
                runs += n;
                if n < reps {
                    incomplete_cells += 1;
                    if cells.len() < NAMED {
                        let prefix = if view.is_empty() {
                            String::new()
                        } else {
                            format!("view {view}: ")
                        };
                        cells.push(format!("{prefix}{o} on {}: {n} of {reps}", p.label));
                    }
                }
            }
        }
    }
    let grid_runs = grid.run_count();
    (runs < grid_runs).then(|| Partial {
        grid_runs,
        runs,
        missing: grid_runs - runs,
        cells,
        incomplete_cells,
    })
}

/// The blocks that open a partial report: a heading that says so and what is missing.
pub(crate) fn blocks(p: &Partial) -> Vec<Block> {
    let mut cells: Vec<String> = p.cells.iter().map(|c| format!("`{c}`")).collect();
    if p.incomplete_cells > cells.len() {
        cells.push(format!("and {} more", p.incomplete_cells - cells.len()));
    }
    vec![
        Block::Heading(
            2,
            format!(
                "Partial results: {} of the grid's {} runs are missing",
                p.missing, p.grid_runs
            ),
        ),
        Block::Para(format!(
            "This report covers {} of the {} runs of the experiment's grid (`grid.json`); every \
             number below is of those alone. Runs per cell with runs missing: {}. \
             `optbench run DIR/experiment.toml --out DIR --resume` runs the missing ones.",
            p.runs,
            p.grid_runs,
            cells.join(", ")
        )),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use optbench_store::grid::Member;

    /// A grid of 2 problems x 2 optimisers x 3 reps = 12 runs, of which the records hold
    /// 3 of (p1, a) and 1 of (p2, b): 8 missing, 3 cells incomplete.
    #[test]
    fn counts_the_missing_runs_per_cell() {
        let grid = Grid {
            fingerprint: String::new(),
            seed: "1".into(),
            repetitions: 3,
            evaluations: 10,
            problems: vec![
                Member::new("p1", serde_json::json!({})),
                Member::new("p2", serde_json::json!({})),
            ],
            optimizers: vec![
                Member::new("a", serde_json::json!({})),
                Member::new("b", serde_json::json!({})),
            ],
            views: vec![],
            budget: None,
        };
        let record = |p: &str, o: &str, rep: u32| -> RunRecord {
            serde_json::from_value(serde_json::json!({
                "problem": p, "problem_params": {}, "optimizer": o, "params": {}, "rep": rep,
                "seed": 0, "status": "ok", "stop": "budget", "best_f": null, "best_x": [],
                "evaluations": 10, "iterations": 1, "nonfinite": 0, "optimum": null,
                "trace": [], "seconds": 0.0
            }))
            .unwrap()
        };
        let records = vec![
            record("p1", "a", 0),
            record("p1", "a", 1),
            record("p1", "a", 2),
            record("p2", "b", 0),
        ];
        let p = partial(&grid, &records).unwrap();
        assert_eq!((p.grid_runs, p.runs, p.missing), (12, 4, 8));
        assert_eq!(p.incomplete_cells, 3);
        assert_eq!(
            p.cells,
            ["b on p1: 0 of 3", "a on p2: 0 of 3", "b on p2: 1 of 3"]
        );
        assert!(partial(&grid, &[]).is_some_and(|p| p.missing == 12));
    }
}
