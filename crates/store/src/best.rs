//! Which runs' best points are validated: one rule, shared by the validation that
//! computes the checks and the report that looks them up.

use crate::record::{RunRecord, Status};

/// The final value of a run: `best_f`, or `+inf` when it found no finite value.
pub fn final_value(r: &RunRecord) -> f64 {
    r.best_f.unwrap_or(f64::INFINITY)
}

/// The best of `runs`: the finished (`ok`) run with the lowest final value, the lowest
/// rep on ties.
pub fn best_run<'a>(runs: impl IntoIterator<Item = &'a RunRecord>) -> Option<&'a RunRecord> {
    runs.into_iter()
        .filter(|r| r.status == Status::Ok)
        .min_by(|a, b| {
            final_value(a)
                .total_cmp(&final_value(b))
                .then(a.rep.cmp(&b.rep))
        })
}
