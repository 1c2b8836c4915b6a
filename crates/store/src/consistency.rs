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

use crate::record::{Budget, RunRecord, Status, Stop};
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
