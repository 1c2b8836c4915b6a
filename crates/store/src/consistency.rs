//! What a record's point, counts and stop must satisfy against its run's box and budget:
//! the part of the record checks ([`crate::grid`]) that needs the grid's box and budget
//! rules, and the part that needs nothing but the record.
//!
//! The rules are what the runner writes (`optbench::runner::drive`): every asked point is
//! inside the box, so `best_x` is; every iteration evaluates at least one point, so
//! `iterations <= evaluations`; a run stops for its budget exactly when it spent it, for
//! the iteration limit exactly when it reached it (with evaluations left), and by the
//! optimiser only with both left; `stop = "failed"` only for a failed run; `seconds` is a
//! duration.

use crate::record::{Budget, FORM_SCHEMA, FormRecord, RunRecord, Score, Status, Stop};
use serde::{Deserialize, Serialize};

/// Why `r`'s counts, stop or time are impossible whatever its budget, naming the field,
/// its value and what is allowed; `None` if they are possible.
pub fn impossible_counts(r: &RunRecord) -> Option<String> {
    if !(r.seconds.is_finite() && r.seconds >= 0.0) {
        return Some(format!(
            "`seconds` = {}: a run's wall-clock time is a finite number >= 0",
            r.seconds
        ));
    }
    if r.iterations > r.evaluations {
        return Some(format!(
            "`iterations` = {} exceeds `evaluations` = {} (every iteration evaluates at \
             least one point)",
            r.iterations, r.evaluations
        ));
    }
    if r.stop == Stop::Failed && r.status != Status::Failed {
        return Some(
            "`stop` = \"failed\" with `status` = \"ok\" (only a failed run stops as failed)"
                .to_owned(),
        );
    }
    r.form.as_ref().and_then(|f| impossible_form(r, f))
}

/// Why the `form` part of `r` is impossible: an unknown schema, more constraint
/// evaluations than evaluations, a first feasible evaluation past the run, a negative
/// violation, a best feasible value without a feasible point, or a two-objective archive
/// of points that are not pairs; `None` if it is possible.
fn impossible_form(r: &RunRecord, f: &FormRecord) -> Option<String> {
    if f.schema != FORM_SCHEMA {
        return Some(format!(
            "`form.schema` = {}: this optbench reads form schema {FORM_SCHEMA}",
            f.schema
        ));
    }
    if f.constraint_evaluations > r.evaluations {
        return Some(format!(
            "`form.constraint_evaluations` = {} exceeds `evaluations` = {} (a point's \
             constraints are evaluated with its objectives)",
            f.constraint_evaluations, r.evaluations
        ));
    }
    if let Some(at) = f.first_feasible
        && !(1..=r.evaluations).contains(&at)
    {
        return Some(format!(
            "`form.first_feasible` = {at}: an evaluation of the run, 1 to {}",
            r.evaluations
        ));
    }
    if let Some(v) = f.least_violation
        && (v.is_nan() || v < 0.0)
    {
        return Some(format!(
            "`form.least_violation` = {v}: a violation is a sum of positive parts, >= 0"
        ));
    }
    if f.score == Score::BestFeasible
        && r.best_f.is_some()
        && (f.first_feasible.is_none() || f.least_violation != Some(0.0))
    {
        return Some(
            "`best_f` is a best feasible value but `form` records no feasible point \
             (`first_feasible`, `least_violation` = 0)"
                .to_owned(),
        );
    }
    if let Some(p) = f.front.iter().find(|p| p.len() != 2) {
        return Some(format!(
            "`form.front` holds a point of {} values: an archive of two objectives holds pairs",
            p.len()
        ));
    }
    None
}

/// Why `r`'s stop does not follow from its counts and its run's `budget`, naming the
/// fields and what is allowed; `None` if it does (and for `stop = "failed"`, whose counts
/// are those of the failure).
pub fn inconsistent_stop(r: &RunRecord, budget: Budget) -> Option<String> {
    if let Some(max) = budget.iterations
        && r.iterations > max
    {
        return Some(format!(
            "`iterations` = {} exceeds the iteration limit of {max}",
            r.iterations
        ));
    }
    let (evals, budget_evals) = (r.evaluations, budget.evaluations);
    match r.stop {
        Stop::Failed => None,
        Stop::Budget => (evals != budget_evals).then(|| {
            format!(
                "`stop` = \"budget\" with `evaluations` = {evals} of the budget of \
                 {budget_evals} (a run stops for its budget when it has spent all of it)"
            )
        }),
        Stop::Iterations => match budget.iterations {
            None => Some(
                "`stop` = \"iterations\" in a run without an iteration limit (allowed: \
                 \"budget\", \"optimizer\" or \"failed\")"
                    .to_owned(),
            ),
            Some(max) if r.iterations != max || evals >= budget_evals => Some(format!(
                "`stop` = \"iterations\" with `iterations` = {} of the limit {max} and \
                 `evaluations` = {evals} of {budget_evals} (a run stops at its iteration \
                 limit when it reaches it with evaluations left)",
                r.iterations
            )),
            Some(_) => None,
        },
        Stop::Optimizer => {
            let at_limit = budget.iterations.is_some_and(|max| r.iterations >= max);
            (evals >= budget_evals || at_limit).then(|| {
                format!(
                    "`stop` = \"optimizer\" with `evaluations` = {evals} of {budget_evals} and \
                     `iterations` = {}{} (the optimiser ends a run only before its budget and \
                     iteration limit)",
                    r.iterations,
                    budget
                        .iterations
                        .map(|m| format!(" of the limit {m}"))
                        .unwrap_or_default()
                )
            })
        }
    }
}

/// One side of a problem's box as the grid stores it: one number for every variable
/// (`-5`: most problems), or one per variable.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum BoxSide {
    /// The same bound for every variable.
    All(f64),
    /// One bound per variable.
    Each(Vec<f64>),
}

impl BoxSide {
    /// The side of `bounds` (one per variable), [`BoxSide::All`] when they are equal.
    ///
    /// ```
    /// use optbench_store::consistency::BoxSide;
    /// assert_eq!(BoxSide::of(&[-5.0, -5.0]), BoxSide::All(-5.0));
    /// assert_eq!(BoxSide::of(&[0.0, 1.0]).at(1), Some(1.0));
    /// ```
    pub fn of(bounds: &[f64]) -> Self {
        match bounds.split_first() {
            Some((&first, rest)) if rest.iter().all(|b| b.to_bits() == first.to_bits()) => {
                BoxSide::All(first)
            }
            _ => BoxSide::Each(bounds.to_vec()),
        }
    }

    /// The bound of variable `j` (`None` beyond a list's end).
    pub fn at(&self, j: usize) -> Option<f64> {
        match self {
            BoxSide::All(b) => Some(*b),
            BoxSide::Each(b) => b.get(j).copied(),
        }
    }
}

/// Why `r.best_x` is not a point of the box `lower..=upper` (closed, per coordinate),
/// naming the first coordinate outside it; `None` if it is one, or holds no point. The
/// length is checked against the problem's dimension elsewhere.
pub fn outside_box(r: &RunRecord, lower: &BoxSide, upper: &BoxSide) -> Option<String> {
    r.best_x.iter().enumerate().find_map(|(j, x)| {
        let (lo, hi) = (lower.at(j)?, upper.at(j)?);
        (!(lo..=hi).contains(x)).then(|| {
            format!(
                "`best_x[{j}]` = {x} is outside the problem's box (allowed: {lo} to {hi}; \
                 every asked point is inside it)"
            )
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn record(form: serde_json::Value) -> RunRecord {
        serde_json::from_value(serde_json::json!({
            "problem": "p", "problem_params": {}, "optimizer": "o", "params": {}, "rep": 0,
            "seed": 0, "status": "ok", "stop": "budget", "best_f": 1.0, "best_x": [0.5],
            "evaluations": 10, "iterations": 1, "nonfinite": 0, "optimum": null,
            "trace": [], "seconds": 0.0, "form": form
        }))
        .unwrap()
    }

    #[test]
    fn the_form_part_is_checked_naming_its_field() {
        let ok = serde_json::json!({"schema": 1, "score": "best_feasible",
            "constraint_evaluations": 10, "first_feasible": 3, "least_violation": 0.0});
        assert_eq!(impossible_counts(&record(ok.clone())), None);
        for (key, value, named) in [
            ("schema", serde_json::json!(2), "`form.schema` = 2"),
            (
                "constraint_evaluations",
                serde_json::json!(11),
                "`form.constraint_evaluations` = 11",
            ),
            (
                "first_feasible",
                serde_json::json!(0),
                "`form.first_feasible` = 0",
            ),
            (
                "first_feasible",
                serde_json::json!(11),
                "`form.first_feasible` = 11",
            ),
            (
                "least_violation",
                serde_json::json!(-1.0),
                "`form.least_violation` = -1",
            ),
            (
                "least_violation",
                serde_json::json!(0.5),
                "records no feasible point",
            ),
            (
                "front",
                serde_json::json!([[1.0, 2.0, 3.0]]),
                "a point of 3 values",
            ),
        ] {
            let mut f = ok.clone();
            f[key] = value;
            let why = impossible_counts(&record(f)).unwrap_or_default();
            assert!(why.contains(named), "{key}: {why}");
        }
    }
}
