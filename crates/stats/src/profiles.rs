//! Performance profiles (Dolan and Moré 2002, "Benchmarking optimization software with
//! performance profiles", Math. Programming 91) and data profiles (Moré and Wild 2009,
//! "Benchmarking derivative-free optimization algorithms", SIAM J. Optim. 20), with
//! Moré and Wild's convergence test.

use super::runtime::hitting_time;
use serde::Serialize;

/// One step function per solver: the fraction of the problems whose measure (performance
/// ratio, or simplex gradients) is at most x.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Profile {
    /// The number of problems (the denominator of every fraction).
    pub problems: usize,
    /// Per solver, the breakpoints `(x, fraction)` in increasing x: the function is 0
    /// before the first x and jumps to `fraction` at each x (right-continuous). Infinite
    /// measures (failures) never count, so the last fraction is the share of the problems
    /// the solver solved.
    pub steps: Vec<Vec<(f64, f64)>>,
}

impl Profile {
    /// The profile of `solver` at `x`: the fraction of problems with measure `<= x`
    /// (failures never count). `None` if there is no such solver.
    ///
    /// ```
    /// // One problem solved by solver 0 in 4 evaluations, by solver 1 in 8: ratios 1, 2.
    /// let p = optbench_stats::performance_profile(&[vec![4.0, 8.0]]).unwrap();
    /// assert_eq!(p.value(1, 1.5), Some(0.0));
    /// assert_eq!(p.value(1, 2.0), Some(1.0));
    /// ```
    pub fn value(&self, solver: usize, x: f64) -> Option<f64> {
        let steps = self.steps.get(solver)?;
        let reached = steps.partition_point(|&(at, _)| at <= x);
        Some(if reached == 0 {
            0.0
        } else {
            steps[reached - 1].1
        })
    }

    /// The profile of a measure table `m[p][s]`; finite values are the problems solved.
    fn of(measure: &[Vec<f64>]) -> Self {
        let problems = measure.len();
        let solvers = measure.first().map_or(0, Vec::len);
        let steps = (0..solvers)
            .map(|s| {
                let mut finite: Vec<f64> = measure
                    .iter()
                    .map(|row| row[s])
                    .filter(|m| m.is_finite())
                    .collect();
                finite.sort_by(f64::total_cmp);
                let mut steps: Vec<(f64, f64)> = Vec::new();
                for (i, &x) in finite.iter().enumerate() {
                    let fraction = (i + 1) as f64 / problems as f64;
                    match steps.last_mut() {
                        Some(last) if last.0 == x => last.1 = fraction,
                        _ => steps.push((x, fraction)),
                    }
                }
                steps
            })
            .collect();
        Profile { problems, steps }
    }
}

/// Whether `t[p][s]` is a table with at least one row and one column, rows of equal length,
/// and costs positive (`+inf` allowed for a failure), never NaN.
fn valid_costs(t: &[Vec<f64>]) -> bool {
    let solvers = t.first().map_or(0, Vec::len);
    solvers > 0
        && t.iter()
            .all(|row| row.len() == solvers && row.iter().all(|&c| c > 0.0))
}

/// The performance profile of a cost table `t[p][s]` (problem p, solver s; e.g. the
/// evaluations until the convergence test passes, `+inf` for a failure), lower better:
/// `rho_s(tau) = |{p : r_ps <= tau}| / |P|` with the performance ratio
/// `r_ps = t_ps / min_s t_ps` (Dolan and Moré 2002). A problem that every solver failed is
/// kept, as Dolan and Moré do: all its ratios are infinite, so it lowers every solver's
/// profile alike. `None` unless the table has a row, a column, equal rows and every cost
/// is positive or `+inf`.
///
/// ```
/// // Two problems: solver 1 takes twice solver 0's cost on the first, fails the second.
/// let p = optbench_stats::performance_profile(&[vec![10.0, 20.0], vec![5.0, f64::INFINITY]])
///     .unwrap();
/// assert_eq!(p.steps[0], [(1.0, 1.0)]);
/// assert_eq!(p.steps[1], [(2.0, 0.5)]);
/// ```
pub fn performance_profile(t: &[Vec<f64>]) -> Option<Profile> {
    if !valid_costs(t) {
        return None;
    }
    let ratios: Vec<Vec<f64>> = t
        .iter()
        .map(|row| {
            let best = row.iter().copied().fold(f64::INFINITY, f64::min);
            row.iter()
                .map(|&c| {
                    if best.is_finite() {
                        c / best
                    } else {
                        f64::INFINITY
                    }
                })
                .collect()
        })
        .collect();
    Some(Profile::of(&ratios))
}

/// The data profile of an evaluation table `t[p][s]` (the evaluations solver s needed to
/// pass the convergence test on problem p, `+inf` if it never did within the budget) for
/// problems of dimensions `dims[p]`: `d_s(kappa) = |{p : t_ps / (n_p + 1) <= kappa}| / |P|`,
/// kappa in units of simplex gradients (`n_p + 1` evaluations; Moré and Wild 2009,
/// eq. 2.9). `None` if the table is not valid as for [`performance_profile`] or `dims`
/// does not have one entry per problem.
///
/// ```
/// // A 4-dimensional problem solved in 15 evaluations: 3 simplex gradients.
/// let d = optbench_stats::data_profile(&[vec![15.0]], &[4]).unwrap();
/// assert_eq!(d.steps[0], [(3.0, 1.0)]);
/// ```
pub fn data_profile(t: &[Vec<f64>], dims: &[usize]) -> Option<Profile> {
    if !valid_costs(t) || dims.len() != t.len() {
        return None;
    }
    let gradients: Vec<Vec<f64>> = t
        .iter()
        .zip(dims)
        .map(|(row, &n)| row.iter().map(|c| c / (n as f64 + 1.0)).collect())
        .collect();
    Some(Profile::of(&gradients))
}

/// Moré and Wild's (2009, eq. 2.2) convergence test threshold
/// `f_L + tau (f(x_0) - f_L)`: a run has converged once its best value is at most this.
/// `f_L` is the best value any solver found on the problem within the budget, `f(x_0)` the
/// value at the starting point. NaN when `f_L` is infinite (no solver found a finite value:
/// nothing converges).
///
/// ```
/// assert_eq!(optbench_stats::convergence_target(10.0, 1.0, 0.1), 1.9);
/// ```
pub fn convergence_target(f0: f64, f_best: f64, tau: f64) -> f64 {
    if f_best.is_finite() {
        f_best + tau * (f0 - f_best)
    } else {
        f64::NAN
    }
}

/// The first evaluation at which a best-so-far trace passes Moré and Wild's convergence
/// test (see [`convergence_target`]), as [`hitting_time`] for that target. `trace` holds
/// `(evaluation, best-so-far)` pairs in increasing order of evaluation, one per
/// improvement. `f0` is the value at the starting point; `None` takes the trace's first
/// value (the run's first evaluation, which for a black-box optimiser is its starting
/// point; pass the problem's common `f(x_0)` instead when solvers start from different
/// points, as Moré and Wild's test assumes one `x_0`). An infinite `f0` makes every finite
/// value pass. `None` if the test is never passed or the trace is empty.
///
/// ```
/// let t = [(1, 10.0), (5, 4.0), (9, 1.5), (20, 1.05)];
/// // f0 = 10 (the first evaluation), f_L = 1, tau = 0.1: target 1.9, passed at 9.
/// assert_eq!(optbench_stats::converged_at(t, None, 1.0, 0.1), Some(9));
/// ```
pub fn converged_at(
    trace: impl IntoIterator<Item = (u64, f64)>,
    f0: Option<f64>,
    f_best: f64,
    tau: f64,
) -> Option<u64> {
    let mut trace = trace.into_iter().peekable();
    let f0 = match f0 {
        Some(f0) => f0,
        None => trace.peek()?.1,
    };
    let target = convergence_target(f0, f_best, tau);
    if target.is_nan() {
        return None;
    }
    // An infinite target is passed by every finite value, not by an infinite one.
    hitting_time(trace, target.min(f64::MAX))
}

#[cfg(test)]
mod tests {
    use super::*;

    const INF: f64 = f64::INFINITY;

    /// Evaluations to convergence, 3 problems x 3 solvers; every solver fails problem 2.
    fn table() -> Vec<Vec<f64>> {
        vec![
            vec![10.0, 20.0, INF],
            vec![40.0, 20.0, 30.0],
            vec![INF, INF, INF],
        ]
    }

    #[test]
    fn performance_profile_by_hand() {
        // Ratios: p0 (best 10): 1, 2, inf; p1 (best 20): 2, 1, 1.5; p2: inf, inf, inf.
        // Solver 0: ratios {1, 2} finite of 3 problems -> (1, 1/3), (2, 2/3).
        // Solver 1: {2, 1}                             -> (1, 1/3), (2, 2/3).
        // Solver 2: {1.5}                              -> (1.5, 1/3).
        let p = performance_profile(&table()).unwrap();
        assert_eq!(p.problems, 3);
        let (third, two_thirds) = (1.0 / 3.0, 2.0 / 3.0);
        assert_eq!(p.steps[0], [(1.0, third), (2.0, two_thirds)]);
        assert_eq!(p.steps[1], [(1.0, third), (2.0, two_thirds)]);
        assert_eq!(p.steps[2], [(1.5, third)]);
        assert_eq!(p.value(0, 0.5), Some(0.0));
        assert_eq!(p.value(0, 1.0), Some(third));
        assert_eq!(p.value(0, 1.99), Some(third));
        assert_eq!(p.value(1, 100.0), Some(two_thirds));
        assert_eq!(p.value(2, 1.4), Some(0.0));
        assert_eq!(p.value(2, INF), Some(third));
        assert_eq!(p.value(3, 1.0), None);
        // Equal costs share the best ratio 1 (a repeated x merges into one step).
        let p = performance_profile(&[vec![5.0, 5.0], vec![5.0, 5.0]]).unwrap();
        assert_eq!(p.steps[0], [(1.0, 1.0)]);
        assert!(performance_profile(&[]).is_none());
        assert!(performance_profile(&[vec![0.0, 1.0]]).is_none());
        assert!(performance_profile(&[vec![f64::NAN, 1.0]]).is_none());
        assert!(performance_profile(&[vec![1.0, 1.0], vec![1.0]]).is_none());
    }

    #[test]
    fn data_profile_by_hand() {
        // Dimensions 2, 4, 1: simplex gradients cost 3, 5, 2 evaluations.
        // p0: 10/3, 20/3, inf; p1: 40/5 = 8, 20/5 = 4, 30/5 = 6; p2: inf.
        // Solver 0: {10/3, 8} -> (10/3, 1/3), (8, 2/3).
        // Solver 1: {20/3, 4} -> (4, 1/3), (20/3, 2/3).
        // Solver 2: {6}       -> (6, 1/3).
        let d = data_profile(&table(), &[2, 4, 1]).unwrap();
        let (third, two_thirds) = (1.0 / 3.0, 2.0 / 3.0);
        assert_eq!(d.steps[0], [(10.0 / 3.0, third), (8.0, two_thirds)]);
        assert_eq!(d.steps[1], [(4.0, third), (20.0 / 3.0, two_thirds)]);
        assert_eq!(d.steps[2], [(6.0, third)]);
        assert_eq!(d.value(1, 5.0), Some(third));
        assert!(data_profile(&table(), &[2, 4]).is_none());
    }

    #[test]
    fn convergence_test_on_a_trace() {
        let t = [(1, 10.0), (5, 4.0), (9, 1.5), (20, 1.05)];
        // f0 = 10, f_L = 1: tau 0.1 -> 1.9 (eval 9); tau 0.01 -> 1.09 (eval 20);
        // tau 0.001 -> 1.009 (never).
        assert_eq!(converged_at(t, None, 1.0, 0.1), Some(9));
        assert_eq!(converged_at(t, None, 1.0, 0.01), Some(20));
        assert_eq!(converged_at(t, None, 1.0, 0.001), None);
        // A given f0 = 2: tau 0.1 -> 1.1 (eval 20).
        assert_eq!(converged_at(t, Some(2.0), 1.0, 0.1), Some(20));
        assert_eq!(converged_at(t, None, INF, 0.1), None);
        assert_eq!(converged_at([], None, 1.0, 0.1), None);
        // An infinite start: any finite value passes.
        assert_eq!(converged_at([(1, INF), (3, 7.0)], None, 1.0, 0.1), Some(3));
    }
}
