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

use crate::record::{
    Budget, FORM_SCHEMA, FORM_SCHEMA_V1, FormRecord, RunRecord, Score, Status, Stop, TraceEntry,
};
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
/// violation, a best feasible value without a feasible point, a two-objective archive
/// of points that are not pairs, or an impossible penalised trace
/// ([`impossible_penalized`]); `None` if it is possible.
fn impossible_form(r: &RunRecord, f: &FormRecord) -> Option<String> {
    if !(FORM_SCHEMA_V1..=FORM_SCHEMA).contains(&f.schema) {
        return Some(format!(
            "`form.schema` = {}: this optbench reads form schemas {FORM_SCHEMA_V1} to \
             {FORM_SCHEMA}",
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
    impossible_penalized(r, f)
}

/// Why `form.penalized_trace` of `r` is impossible, naming the entry and what is allowed;
/// `None` if it is possible. The runner writes it (schema 2) for every run of a
/// constrained problem with a known optimum fopt: each evaluation has a finite logged
/// value `max(f, fopt) + violation >= fopt`, so it starts at evaluation 1 when the run
/// evaluated anything; its entries are improvements (evaluations strictly increasing
/// within the run's, iterations not decreasing, values strictly decreasing); and a
/// feasible point is logged as `max(f, fopt)`, so its last value is at most
/// `max(best_f, fopt)`. A record of schema 1 or of another score has none.
pub fn impossible_penalized(r: &RunRecord, f: &FormRecord) -> Option<String> {
    let trace = &f.penalized_trace;
    if f.schema == FORM_SCHEMA_V1 && !trace.is_empty() {
        return Some(
            "`form.penalized_trace` in a record of form schema 1 (allowed from schema 2)"
                .to_owned(),
        );
    }
    if f.score != Score::BestFeasible && !trace.is_empty() {
        return Some(format!(
            "`form.penalized_trace` with `form.score` = {:?} (only a constrained problem, \
             scored by its best feasible value, has one)",
            f.score
        ));
    }
    let expected =
        f.schema >= 2 && f.score == Score::BestFeasible && r.optimum.is_some() && r.evaluations > 0;
    if expected && trace.first().is_none_or(|t| t.eval != 1) {
        return Some(format!(
            "`form.penalized_trace` starts at {}: every evaluation of a constrained problem \
             with a known optimum has a logged value, so it starts at evaluation 1",
            trace.first().map_or_else(
                || "no evaluation (it is empty)".to_owned(),
                |t| format!("evaluation {}", t.eval)
            )
        ));
    }
    let mut previous: Option<&TraceEntry> = None;
    for (i, t) in trace.iter().enumerate() {
        let at = format!("`form.penalized_trace[{i}]`");
        if !t.best.is_finite() {
            return Some(format!(
                "{at}.best = {}: logged values are finite (COCO logs NaN as 2e21 and an \
                 infinity as 3e21)",
                t.best
            ));
        }
        if let Some(fopt) = r.optimum
            && t.best < fopt
        {
            return Some(format!(
                "{at}.best = {} is below the optimum {fopt} (a logged value is max(f, fopt) \
                 plus a violation >= 0)",
                t.best
            ));
        }
        if !(1..=r.evaluations).contains(&t.eval) {
            return Some(format!(
                "{at}.eval = {} is not an evaluation of the run (1 to `evaluations` = {})",
                t.eval, r.evaluations
            ));
        }
        if !(1..=r.iterations).contains(&t.iter) {
            return Some(format!(
                "{at}.iter = {} is not an iteration of the run (1 to `iterations` = {})",
                t.iter, r.iterations
            ));
        }
        if let Some(p) = previous
            && (t.eval <= p.eval || t.iter < p.iter || t.best >= p.best)
        {
            return Some(format!(
                "{at} = (eval {}, iter {}, best {}) after (eval {}, iter {}, best {}): \
                 each entry is an improvement (evaluations strictly increase, iterations \
                 do not decrease, values strictly decrease)",
                t.eval, t.iter, t.best, p.eval, p.iter, p.best
            ));
        }
        previous = Some(t);
    }
    if let (Some(last), Some(best), Some(fopt)) = (trace.last(), r.best_f, r.optimum) {
        let feasible = if best >= fopt { best } else { fopt };
        if last.best > feasible {
            return Some(format!(
                "`form.penalized_trace` ends at {} above max(`best_f`, fopt) = {feasible} \
                 (the best feasible point is logged as max(f, fopt))",
                last.best
            ));
        }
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
            ("schema", serde_json::json!(3), "`form.schema` = 3"),
            ("schema", serde_json::json!(0), "`form.schema` = 0"),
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

    /// A record of schema 2 of a constrained problem with optimum 1 and 10 evaluations in
    /// 4 iterations, its best feasible value 3 at evaluation 6; `trace` its penalised
    /// trace as (eval, iter, best).
    fn penalized(schema: u32, trace: &[(u64, u64, f64)]) -> RunRecord {
        let mut r = record(
            serde_json::json!({"schema": schema, "score": "best_feasible",
            "constraint_evaluations": 10, "first_feasible": 6, "least_violation": 0.0}),
        );
        if let Some(f) = r.form.as_mut() {
            f.penalized_trace = trace
                .iter()
                .map(|&(eval, iter, best)| TraceEntry { eval, iter, best })
                .collect();
        }
        r.best_f = Some(3.0);
        r.optimum = Some(1.0);
        r.iterations = 4;
        r
    }

    #[test]
    fn the_penalized_trace_is_checked_naming_its_entry() {
        let good = [(1, 1, 9.0), (4, 2, 5.5), (6, 2, 3.0), (9, 4, 1.25)];
        assert_eq!(impossible_counts(&penalized(2, &good)), None);
        // Schema 1 records (before the field) still read, without it.
        assert_eq!(impossible_counts(&penalized(1, &[])), None);
        let mut none = penalized(2, &[]);
        none.optimum = None; // no logged value without a known optimum
        assert_eq!(impossible_counts(&none), None);
        let mut nothing = penalized(2, &[]);
        (nothing.evaluations, nothing.iterations, nothing.best_f) = (0, 0, None);
        nothing.form.as_mut().unwrap().first_feasible = None;
        nothing.form.as_mut().unwrap().constraint_evaluations = 0;
        nothing.form.as_mut().unwrap().least_violation = None;
        assert_eq!(impossible_counts(&nothing), None);
        for (trace, schema, named) in [
            (&good[..], 1, "record of form schema 1"),
            (&[], 2, "starts at no evaluation"),
            (&good[1..], 2, "starts at evaluation 4"),
            (&[(1, 1, 9.0), (1, 1, 5.0)], 2, "`form.penalized_trace[1]`"),
            (&[(1, 1, 9.0), (3, 1, 9.0)], 2, "values strictly decrease"),
            (&[(1, 2, 9.0), (3, 1, 5.0)], 2, "iterations do not decrease"),
            (&[(1, 1, 9.0), (11, 4, 5.0)], 2, ".eval = 11 is not"),
            (&[(1, 1, 9.0), (3, 5, 5.0)], 2, ".iter = 5 is not"),
            (&[(1, 1, f64::INFINITY)], 2, "logged values are finite"),
            (&[(1, 1, 9.0), (3, 1, 0.5)], 2, "below the optimum 1"),
            (
                &[(1, 1, 9.0), (3, 1, 4.0)],
                2,
                "above max(`best_f`, fopt) = 3",
            ),
        ] {
            let why = impossible_counts(&penalized(schema, trace)).unwrap_or_default();
            assert!(why.contains(named), "{trace:?}: {why}");
        }
        let mut other = penalized(2, &good);
        other.form.as_mut().unwrap().score = Score::NoiseFree;
        let why = impossible_counts(&other).unwrap_or_default();
        assert!(why.contains("only a constrained problem"), "{why}");
    }
}
