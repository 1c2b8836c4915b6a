//! Fixed-target measures: hitting times and the expected running time.

use serde::Serialize;

/// The first evaluation at which a best-so-far trace reaches `target` (`best <= target`).
///
/// `trace` holds `(evaluation, best-so-far)` pairs in increasing order of evaluation, one
/// per improvement (as `optbench::record::TraceEntry`).
///
/// ```
/// let t = [(1, 5.0), (7, 2.0), (30, 0.5)];
/// assert_eq!(optbench_stats::hitting_time(t.iter().copied(), 2.0), Some(7));
/// assert_eq!(optbench_stats::hitting_time(t.iter().copied(), 0.1), None);
/// ```
pub fn hitting_time(trace: impl IntoIterator<Item = (u64, f64)>, target: f64) -> Option<u64> {
    trace
        .into_iter()
        .find(|&(_, best)| best <= target)
        .map(|(eval, _)| eval)
}

/// The expected running time to a target over a set of runs.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Ert {
    /// Runs that reached the target.
    pub successes: usize,
    /// All runs.
    pub runs: usize,
    /// Evaluations summed over runs: the hitting time of a successful run, all evaluations
    /// of an unsuccessful one.
    pub evaluations: u64,
    /// `evaluations / successes`; `+inf` when no run succeeded.
    pub ert: f64,
}

impl Ert {
    /// `successes / runs` (0 for no runs).
    pub fn success_rate(&self) -> f64 {
        if self.runs == 0 {
            0.0
        } else {
            self.successes as f64 / self.runs as f64
        }
    }
}

/// COCO's expected running time (Hansen et al., "COCO: performance assessment", 2016; the
/// "ERT" of the BBOB workshops): the evaluations spent by all runs until each either hit
/// the target or ended, divided by the number of runs that hit it. Each run is
/// `(hitting time, evaluations spent)`.
///
/// ```
/// // Two successes (after 10 and 30 evaluations) and one failure after 100:
/// // (10 + 30 + 100) / 2 = 70.
/// let e = optbench_stats::ert(&[(Some(10), 50), (Some(30), 50), (None, 100)]);
/// assert_eq!(e.ert, 70.0);
/// ```
pub fn ert(runs: &[(Option<u64>, u64)]) -> Ert {
    let successes = runs.iter().filter(|r| r.0.is_some()).count();
    let evaluations: u64 = runs.iter().map(|&(hit, spent)| hit.unwrap_or(spent)).sum();
    Ert {
        successes,
        runs: runs.len(),
        evaluations,
        ert: if successes == 0 {
            f64::INFINITY
        } else {
            evaluations as f64 / successes as f64
        },
    }
}
