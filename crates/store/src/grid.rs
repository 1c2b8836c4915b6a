//! Which records belong to an experiment: the one check `--resume`, `report` and `merge`
//! apply to every line of a `results.jsonl`.
//!
//! A record is accepted only when
//! 1. its fingerprint is the experiment's (see `optbench::fingerprint`),
//! 2. its problem and optimiser are in the experiment and its repetition is below
//!    `repetitions`,
//! 3. its seed is the one [`derive_seed`] gives for its cell,
//! 4. it spent no more evaluations than the budget,
//! 5. no earlier line holds the same (view, problem, optimiser, repetition),
//! 6. its `problem_params` and `params` are the grid's parameters of its problem and
//!    optimiser, and
//! 7. its values are possible for its problem and budget ([`impossible`] and
//!    [`crate::consistency`]): `best_x` has 0 or the problem's dimension values, each
//!    inside the problem's box, `optimum` is the problem's, `best_f` is not below it
//!    beyond rounding ([`optimum_tolerance`]) and is the last trace entry's best, the
//!    trace only improves (`eval` strictly increasing within the evaluations, `best`
//!    strictly decreasing, `iter` non-decreasing within the iterations), `nonfinite` is
//!    at most `evaluations`, `iterations` at most `evaluations` and the iteration limit,
//!    `stop` follows from the counts and the run's budget ([`Grid::run_budget`]: `budget`
//!    exactly when all evaluations are spent, ...), `seconds` is finite and >= 0. The
//!    problem's dimension, box and optimum and the budget rules come from the grid (known
//!    when the problem was built); a `grid.json` written before they were stored skips
//!    the checks that need them.
//!
//! With `[[views]]`, a record's `view` must be one of the grid's views, its optimiser one
//! of that view's, and its evaluations within that view's budget; without views a record
//! must carry no `view`.
//!
//! Anything else is an [`Error::Results`] naming the file, the line, the reason and how to
//! recover. A torn last line (no newline: an interrupted write) is not an error: it is
//! dropped and reported in [`Checked::torn`].
//!
//! The check needs only the experiment's [`Grid`]: its fingerprint, seed, repetitions,
//! budget, views and the labels with resolved parameters of its problems and optimisers. `run` and
//! `merge` store it as `OUT/grid.json`, so `report DIR` checks every record without
//! building a plugin (the stock binary checks results made by a plugin binary).

use crate::consistency::{BoxSide, impossible_counts, inconsistent_stop, outside_box};
use crate::error::{Error, Result};
use crate::hash::derive_seed;
use crate::io::read_numbered;
use crate::record::{Budget, RunRecord};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

use crate::layout::GRID_FILE;

/// One problem or optimiser of the grid: its label and resolved parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Member {
    /// The label records carry.
    pub label: String,
    /// The resolved parameters (what the seed derivation hashes).
    pub params: serde_json::Value,
    /// Problems: the number of variables (absent for optimisers and in grids written
    /// before it was stored; then `best_x`, `optimum` and `best_f` are not checked against
    /// the problem).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dim: Option<usize>,
    /// Problems: the known optimal value, if any (only meaningful with `dim`: a
    /// problem with `dim` and without `optimum` is a problem without a known optimum).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimum: Option<f64>,
    /// Problems: the lower bounds of the box (absent for optimisers and in grids written
    /// before the box was stored; then `best_x` is not checked against it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lower: Option<BoxSide>,
    /// Problems: the upper bounds of the box, as `lower`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub upper: Option<BoxSide>,
}

impl Member {
    /// The member for an optimiser, or for a problem whose dimension and optimum are unknown.
    pub fn new(label: impl Into<String>, params: serde_json::Value) -> Self {
        Member {
            label: label.into(),
            params,
            dim: None,
            optimum: None,
            lower: None,
            upper: None,
        }
    }
}

/// What a record must match to belong to an experiment: derived from an experiment,
/// stored as `OUT/grid.json` (problems and optimisers in the experiment's order).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Grid {
    /// The experiment's fingerprint.
    pub fingerprint: String,
    /// Master seed, as a decimal string (JSON readers lose integers above 2^53).
    pub seed: String,
    /// Repetitions per (problem, optimiser).
    pub repetitions: u32,
    /// The largest per-run budget in evaluations.
    pub evaluations: u64,
    /// The problems, in the experiment's order.
    pub problems: Vec<Member>,
    /// The optimisers, in the experiment's order.
    pub optimizers: Vec<Member>,
    /// The experiment's `[[views]]` in file order (absent without views).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub views: Vec<GridView>,
    /// How each run's budget follows from the largest one (absent in grids written before
    /// it was stored: then a record's stop is not checked against its budget).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub budget: Option<BudgetRules>,
}

/// How the budget of one run of the grid (outside `[[views]]`) follows from the grid:
/// `evaluations_per_dim` times the problem's dimension when set, else the grid's
/// `evaluations`, and the iteration limit. Written as `{}` when neither is set.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct BudgetRules {
    /// `[budget] evaluations_per_dim`, when the budget scales with the dimension.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub evaluations_per_dim: Option<u64>,
    /// The iteration limit of a run, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
}

/// One view of the grid: what a record of it must match.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct GridView {
    /// The name records carry in `view`.
    pub name: String,
    /// The largest per-run budget of the view in evaluations.
    pub evaluations: u64,
    /// The view's iteration limit, if any.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub iterations: Option<u64>,
    /// `[budget] evaluations_per_dim` when the view runs at `[budget]` and it scales with
    /// the dimension (read only with the grid's [`Grid::budget`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub evaluations_per_dim: Option<u64>,
    /// The labels of the view's optimisers, in the view's order.
    pub optimizers: Vec<String>,
}

impl Grid {
    /// The (view name, optimiser labels) of every view: one unnamed view of every
    /// optimiser without `[[views]]`.
    pub fn view_cells(&self) -> Vec<(&str, Vec<&str>)> {
        if self.views.is_empty() {
            let all = self.optimizers.iter().map(|o| o.label.as_str()).collect();
            return vec![("", all)];
        }
        self.views
            .iter()
            .map(|v| {
                let labels = v.optimizers.iter().map(String::as_str).collect();
                (v.name.as_str(), labels)
            })
            .collect()
    }

    /// Writes `dir/grid.json` atomically.
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn write(&self, dir: &Path) -> Result<()> {
        let text = serde_json::to_string_pretty(self).map_err(|e| Error::Invalid {
            path: dir.join(GRID_FILE),
            message: e.to_string(),
        })?;
        crate::io::write_atomic(&dir.join(GRID_FILE), text.as_bytes())
    }

    /// Reads `dir/grid.json`.
    ///
    /// # Errors
    /// The file is missing (with how to recover) or does not parse.
    pub fn read(dir: &Path) -> Result<Self> {
        let path = dir.join(GRID_FILE);
        let fail = |message: String| Error::Invalid {
            path: path.clone(),
            message,
        };
        let text = crate::io::read_text(&path, crate::io::MAX_METADATA_FILE)?.ok_or_else(|| {
            fail(
                "not found: the results directory has no grid (written by an older optbench?); \
                 `optbench validate DIR` with the binary that made the results writes it"
                    .into(),
            )
        })?;
        serde_json::from_str(&text).map_err(|e| fail(format!("does not parse: {e}")))
    }

    /// The master seed.
    fn master_seed(&self) -> Option<u64> {
        self.seed.parse().ok()
    }

    /// Sorts records by the grid's view order, problem order, optimiser order, then
    /// repetition.
    pub fn sort(&self, records: &mut [RunRecord]) {
        let pos = |cells: &[Member], l: &str| cells.iter().position(|c| c.label == l);
        records.sort_by_key(|r| {
            (
                self.views.iter().position(|v| v.name == r.view_name()),
                pos(&self.problems, &r.problem),
                pos(&self.optimizers, &r.optimizer),
                r.rep,
            )
        });
    }

    /// The budget of a run of `view` (`None` without `[[views]]`) on `problem`, when the
    /// grid states how budgets follow ([`Grid::budget`]) and, for a budget per dimension,
    /// the problem's dimension.
    pub fn run_budget(&self, view: Option<&GridView>, problem: &Member) -> Option<Budget> {
        let rules = self.budget?;
        let (evaluations, per_dim, iterations) = match view {
            Some(v) => (v.evaluations, v.evaluations_per_dim, v.iterations),
            None => (
                self.evaluations,
                rules.evaluations_per_dim,
                rules.iterations,
            ),
        };
        let evaluations = match per_dim {
            Some(e) => e.saturating_mul(problem.dim? as u64),
            None => evaluations,
        };
        Some(Budget {
            evaluations,
            iterations,
        })
    }

    /// The number of runs the grid holds.
    pub fn run_count(&self) -> usize {
        let per_problem: usize = self.view_cells().iter().map(|(_, o)| o.len()).sum();
        self.problems.len() * per_problem * self.repetitions as usize
    }
}

/// The accepted records of one results file.
#[derive(Debug, Clone, Default)]
pub struct Checked {
    /// The file.
    pub path: PathBuf,
    /// Each accepted record with its 1-based line number, in file order.
    pub records: Vec<(usize, RunRecord)>,
    /// Whether a torn last line was dropped.
    pub torn: bool,
}

impl Checked {
    /// The one-line notice for a dropped torn line, if any.
    pub fn torn_notice(&self) -> Option<String> {
        self.torn.then(|| {
            format!(
                "notice: {}: the last line is incomplete (an interrupted run) and is ignored",
                self.path.display()
            )
        })
    }

    /// The records without their line numbers.
    pub fn into_records(self) -> Vec<RunRecord> {
        self.records.into_iter().map(|(_, r)| r).collect()
    }
}

/// Reads `path` (a missing file holds no record) and checks every record against `grid`.
///
/// # Errors
/// A line that does not parse or does not belong (see the module docs), naming
/// `path:line`; a file that cannot be read.
pub fn read_checked(path: &Path, grid: &Grid) -> Result<Checked> {
    let (numbered, torn) = read_numbered(path)?;
    let mut seen: HashMap<(String, String, String, u32), usize> = HashMap::new();
    for (line, r) in &numbered {
        let fail = |message: String| Error::Results {
            path: path.to_path_buf(),
            line: *line,
            message,
        };
        if let Some(reason) = foreign(r, grid) {
            return Err(fail(reason));
        }
        if let Some(first) = seen.insert(r.key(), *line) {
            return Err(fail(format!(
                "repeats the run of line {first} ({}problem `{}`, optimizer `{}`, rep {}): two \
                 writers or a copied line; delete one of the two lines",
                view_prefix(r),
                r.problem,
                r.optimizer,
                r.rep
            )));
        }
    }
    Ok(Checked {
        path: path.to_path_buf(),
        records: numbered,
        torn,
    })
}

/// Why a record does not belong to `grid`, with how to recover; `None` if it belongs.
fn foreign(r: &RunRecord, exp: &Grid) -> Option<String> {
    let remove = "delete the line (`--resume` then repeats the run)";
    if r.fingerprint != exp.fingerprint {
        let theirs = if r.fingerprint.is_empty() {
            "none: written by an older optbench".to_owned()
        } else {
            short(&r.fingerprint)
        };
        return Some(format!(
            "the record belongs to another experiment (fingerprint {theirs}; this experiment's \
             is {}): its seed, repetitions, budget, parameters or input files differ. Move it \
             to the directory of its own experiment, or {remove}; to start this experiment \
             over use another --out or --fresh",
            short(&exp.fingerprint)
        ));
    }
    let Some(p) = exp.problems.iter().find(|p| p.label == r.problem) else {
        return Some(format!(
            "problem `{}` is not in the experiment; {remove}",
            r.problem
        ));
    };
    let Some(o) = exp.optimizers.iter().find(|o| o.label == r.optimizer) else {
        return Some(format!(
            "optimizer `{}` is not in the experiment; {remove}",
            r.optimizer
        ));
    };
    if r.rep >= exp.repetitions {
        return Some(format!(
            "rep {} is not in the grid (repetitions = {}, reps 0 to {}); {remove}",
            r.rep,
            exp.repetitions,
            exp.repetitions - 1
        ));
    }
    let Some(master) = exp.master_seed() else {
        return Some(format!(
            "{GRID_FILE}: seed {:?} is not an integer",
            exp.seed
        ));
    };
    let seed = derive_seed(
        master,
        &p.label,
        &p.params.to_string(),
        &o.label,
        &o.params.to_string(),
        r.rep,
    );
    if r.seed != seed {
        return Some(format!(
            "seed {} is not the derived seed {seed} of (problem `{}`, optimizer `{}`, rep {}); \
             {remove}",
            r.seed, r.problem, r.optimizer, r.rep
        ));
    }
    if r.problem_params != p.params {
        return Some(format!(
            "`problem_params` = {} is not problem `{}`'s parameters in the grid ({}); {remove}",
            r.problem_params, p.label, p.params
        ));
    }
    if r.params != o.params {
        return Some(format!(
            "`params` = {} is not optimizer `{}`'s parameters in the grid ({}); {remove}",
            r.params, o.label, o.params
        ));
    }
    let view = match (r.view.as_deref(), exp.views.is_empty()) {
        (None, true) => None,
        (Some(v), true) => {
            return Some(format!(
                "view `{v}`: the experiment has no [[views]]; {remove}"
            ));
        }
        (None, false) => {
            return Some(format!(
                "the record names no view, and the experiment's runs are of its [[views]] \
                 ({}); {remove}",
                view_names(exp)
            ));
        }
        (Some(v), false) => {
            let Some(view) = exp.views.iter().find(|w| w.name == v) else {
                return Some(format!(
                    "view `{v}` is not in the experiment (views: {}); {remove}",
                    view_names(exp)
                ));
            };
            if !view.optimizers.contains(&r.optimizer) {
                return Some(format!(
                    "optimizer `{}` is not in view `{v}` (its optimizers: {}); {remove}",
                    r.optimizer,
                    view.optimizers.join(", ")
                ));
            }
            Some(view)
        }
    };
    let run_budget = exp.run_budget(view, p);
    let budget = run_budget.map_or_else(
        || view.map_or(exp.evaluations, |v| v.evaluations),
        |b| b.evaluations,
    );
    let of_view = r
        .view
        .as_deref()
        .map(|v| format!(" of view `{v}`"))
        .unwrap_or_default();
    if r.evaluations > budget {
        return Some(format!(
            "{} evaluations exceed the budget of {budget}{of_view}; {remove}",
            r.evaluations,
        ));
    }
    let edited = |why: String| format!("{why}: the line was edited or damaged; {remove}");
    if let Some(b) = run_budget {
        if view.is_some() && r.budget != Some(b) {
            return Some(edited(format!(
                "`budget` = {} is not the budget of this run{of_view} ({})",
                show_budget(r.budget),
                show_budget(Some(b))
            )));
        }
        if let Some(why) = inconsistent_stop(r, b) {
            return Some(edited(why));
        }
    }
    if let Some(why) = impossible_counts(r) {
        return Some(edited(why));
    }
    impossible(r, p).map(edited)
}

/// How far below the known optimum `f*` a best value may lie and still be rounding:
/// `1e-9 * max(1, |f*|)`.
///
/// ```
/// use optbench_store::grid::optimum_tolerance;
/// assert_eq!(optimum_tolerance(0.0), 1e-9);
/// assert!((optimum_tolerance(-400.0) - 4e-7).abs() < 1e-20);
/// ```
pub fn optimum_tolerance(optimum: f64) -> f64 {
    1e-9 * optimum.abs().max(1.0)
}

/// Why the values of `r` are impossible for its problem `member` (its dimension and known
/// optimum, when the grid stores them) whatever the optimiser did, naming the field, its
/// value and what is allowed; `None` if they are possible.
///
/// This is what the runner writes: a run that failed before it evaluated anything has no
/// best, an empty trace and zero counts, and passes; a run whose post-processing failed
/// keeps its consistent values.
pub fn impossible(r: &RunRecord, member: &Member) -> Option<String> {
    if r.nonfinite > r.evaluations {
        return Some(format!(
            "`nonfinite` = {} exceeds `evaluations` = {} (at most every evaluation is \
             non-finite)",
            r.nonfinite, r.evaluations
        ));
    }
    if r.evaluations == 0 && r.best_f.is_some() {
        return Some(format!(
            "`best_f` = {} with `evaluations` = 0 (a run that evaluated nothing has \
             `best_f` null)",
            show(r.best_f)
        ));
    }
    let mut previous: Option<&crate::record::TraceEntry> = None;
    for (i, t) in r.trace.iter().enumerate() {
        let at = format!("`trace[{i}]`");
        if !t.best.is_finite() {
            return Some(format!("{at}.best = {}: trace values are finite", t.best));
        }
        if t.eval == 0 || t.eval > r.evaluations {
            return Some(format!(
                "{at}.eval = {} is not an evaluation of the run (1 to `evaluations` = {})",
                t.eval, r.evaluations
            ));
        }
        if t.iter == 0 || t.iter > r.iterations {
            return Some(format!(
                "{at}.iter = {} is not an iteration of the run (1 to `iterations` = {})",
                t.iter, r.iterations
            ));
        }
        if let Some(p) = previous {
            if t.eval <= p.eval {
                return Some(format!(
                    "{at}.eval = {} after {}: evaluations of the trace strictly increase",
                    t.eval, p.eval
                ));
            }
            if t.iter < p.iter {
                return Some(format!(
                    "{at}.iter = {} after {}: iterations of the trace do not decrease",
                    t.iter, p.iter
                ));
            }
            if t.best >= p.best {
                return Some(format!(
                    "{at}.best = {} after {}: each trace entry is an improvement (strictly \
                     lower)",
                    t.best, p.best
                ));
            }
        }
        previous = Some(t);
    }
    let last = r.trace.last().map(|t| t.best);
    if r.best_f.map(f64::to_bits) != last.map(f64::to_bits) {
        return Some(match last {
            Some(l) => format!(
                "`best_f` = {} is not the last trace entry's best {l} (the best value is \
                 the last improvement)",
                show(r.best_f)
            ),
            None => format!(
                "`best_f` = {} with an empty trace (a best value is an improvement of the \
                 trace; without one `best_f` is null)",
                show(r.best_f)
            ),
        });
    }
    if r.best_f.is_some() == r.best_x.is_empty() {
        return Some(format!(
            "`best_x` has {} values and `best_f` = {} (a best value has its point, and \
             no best value none)",
            r.best_x.len(),
            show(r.best_f)
        ));
    }
    let dim = member.dim?;
    if !r.best_x.is_empty() && r.best_x.len() != dim {
        return Some(format!(
            "`best_x` has {} values; problem `{}` has {dim} variables (allowed: {dim}, or 0 \
             without a best point)",
            r.best_x.len(),
            member.label
        ));
    }
    if let (Some(lower), Some(upper)) = (&member.lower, &member.upper)
        && let Some(why) = outside_box(r, lower, upper)
    {
        return Some(why);
    }
    if r.optimum.map(f64::to_bits) != member.optimum.map(f64::to_bits) {
        return Some(format!(
            "`optimum` = {} is not problem `{}`'s known optimum {}",
            show(r.optimum),
            member.label,
            show(member.optimum)
        ));
    }
    if let (Some(f), Some(opt)) = (r.best_f, member.optimum) {
        let tol = optimum_tolerance(opt);
        if f < opt - tol {
            return Some(format!(
                "`best_f` = {f} is below problem `{}`'s known optimum {opt} (allowed: at \
                 least {opt} - {tol:e}, the rounding tolerance 1e-9 * max(1, |optimum|))",
                member.label
            ));
        }
    }
    None
}

/// An optional value for messages: the number or `null`.
fn show(v: Option<f64>) -> String {
    v.map_or_else(|| "null".to_owned(), |v| v.to_string())
}

/// A record's budget for messages: `{"evaluations": 500, "iterations": 10}` or `null`.
fn show_budget(b: Option<Budget>) -> String {
    serde_json::to_string(&b).unwrap_or_default()
}

/// The grid's view names, comma-separated.
fn view_names(grid: &Grid) -> String {
    let names: Vec<&str> = grid.views.iter().map(|v| v.name.as_str()).collect();
    names.join(", ")
}

/// `"view `fair`, "` for a record of a view; empty otherwise (for messages).
pub fn view_prefix(r: &RunRecord) -> String {
    r.view
        .as_deref()
        .map(|v| format!("view `{v}`, "))
        .unwrap_or_default()
}

/// The first 12 hex digits of a fingerprint, as shown in messages.
pub fn short(fingerprint: &str) -> String {
    fingerprint.chars().take(12).collect()
}
