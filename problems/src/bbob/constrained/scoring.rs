//! How COCO counts and scores the evaluations of a bbob-constrained problem, for a runner
//! that is to score as COCO does. File and line references are to numbbo/coco-experiment
//! at e6356d2e (the source of cocoex 2.8.2), `code-experiments/src/` in numbbo/coco.
//!
//! **Counting** (`coco_problem.c:29-113`). `problem(x)` (`coco_evaluate_function`) adds 1
//! to `evaluations`; `problem.constraint(x)` (`coco_evaluate_constraint`) adds 1 to
//! `evaluations_constraints`, one per call whatever the number of constraints. Neither
//! counts a point with an infinite or NaN coordinate: they return `+inf` or NaN before
//! the counter (lines 38-55 and 90-108). Internal feasibility checks do not count
//! (`coco_is_feasible`, `coco_utilities.c:1056-1096`, calls with `update_counter = 0`).
//! [`Counts`] is this bookkeeping.
//!
//! **Runtime.** The logger writes both counters in its first two columns
//! (`logger_bbob.c:182-183`, data format `bbob-new2`) and triggers its `.tdat` lines on
//! their sum (lines 463-464); cocopp's runtime is `evaluations + evaluations_constraints`
//! (cocopp's `dataformatsettings.py:83-128`, with the weights
//! `genericsettings.weight_evaluations_constraints = [1, 1]`, line 57). A run that
//! evaluates the constraints at every point it evaluates has twice as many evaluations in
//! cocopp's count as points. [`Counts::runtime`].
//!
//! **The scored value** (`logger_bbob.c:372-460`). At each `problem(x)` the observer
//! evaluates every constraint without counting (line 418) and logs
//! `max(f(x), fopt) + sum_j max(g_j(x), 0)` (lines 423-449,
//! `LOGGER_BBOB_WEIGHT_CONSTRAINTS = 1`, line 43), [`logged_value`]. The best of these so
//! far, minus `fopt`, is what meets the targets (`1e-8` to `1e2`, as bbob's; line 456),
//! so an infeasible point scores its violation: a point with `f < fopt` is worth exactly
//! its constraint violation. A NaN is logged as `2e21` and an infinity as `3e21`
//! (`coco.h:87-89`), for `f` and for the sum alike (lines 404-407, 429-432). Only the
//! objective calls are observed: `problem.constraint(x)` logs nothing, it only adds to
//! the runtime. (Problems with an unknown optimum would log `1e10` for an infeasible
//! point, line 438; every bbob-constrained optimum is known.)
//!
//! **Feasibility** (`coco_is_feasible`, `coco_utilities.c:1071-1096`): a point with an
//! infinite or NaN coordinate is infeasible; otherwise it is feasible unless some
//! `g_j(x) > 0` (a NaN constraint value does not make it infeasible). [`is_feasible`].
//! cocoex's own `best_observed_fvalue1` and `final_target_hit` (`coco_problem.c:57-68`,
//! 457-463) take feasible points only: the best objective value among them, against
//! `fopt + 1e-8`. The logger's value above is what cocopp reads.

/// A NaN as COCO's logger writes it (`NAN_FOR_LOGGING`).
pub const NAN_FOR_LOGGING: f64 = 2e21;

/// An infinity as COCO's logger writes it (`INFINITY_FOR_LOGGING`).
pub const INFINITY_FOR_LOGGING: f64 = 3e21;

/// cocoex's two counters of a constrained problem.
///
/// ```
/// use optbench_problems::bbob::constrained::scoring::Counts;
/// let mut c = Counts::default();
/// c.objective(&[0.0, 1.0]);
/// c.objective(&[f64::NAN, 1.0]); // not counted
/// c.constraints(&[0.0, 1.0]);
/// assert_eq!((c.evaluations, c.evaluations_constraints, c.runtime()), (1, 1, 2));
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Counts {
    /// `evaluations`: the objective calls at finite points.
    pub evaluations: u64,
    /// `evaluations_constraints`: the constraint calls (each evaluating all `k`) at
    /// finite points.
    pub evaluations_constraints: u64,
}

impl Counts {
    /// One `problem(x)`.
    pub fn objective(&mut self, x: &[f64]) {
        self.evaluations += u64::from(x.iter().all(|v| v.is_finite()));
    }

    /// One `problem.constraint(x)`.
    pub fn constraints(&mut self, x: &[f64]) {
        self.evaluations_constraints += u64::from(x.iter().all(|v| v.is_finite()));
    }

    /// cocopp's runtime: objective and constraint evaluations, each weighing 1.
    pub fn runtime(&self) -> u64 {
        self.evaluations + self.evaluations_constraints
    }
}

/// `v` as COCO's logger writes it: NaN as [`NAN_FOR_LOGGING`], an infinity as
/// [`INFINITY_FOR_LOGGING`].
fn for_logging(v: f64) -> f64 {
    if v.is_nan() {
        NAN_FOR_LOGGING
    } else if v.is_infinite() {
        INFINITY_FOR_LOGGING
    } else {
        v
    }
}

/// The value COCO's logger scores for one evaluation of a constrained problem with known
/// optimum `fopt` (`logger_bbob_evaluate`): `max(f, fopt) + sum_j max(g_j, 0)`, a NaN
/// `f` or sum taken as [`NAN_FOR_LOGGING`] and an infinite one as
/// [`INFINITY_FOR_LOGGING`]. Targets are met by the running minimum of this value minus
/// `fopt`.
///
/// ```
/// use optbench_problems::bbob::constrained::scoring::logged_value;
/// assert_eq!(logged_value(12.0, 10.0, &[-1.0, -2.0]), 12.0); // feasible: f
/// assert_eq!(logged_value(5.0, 10.0, &[0.5, -2.0, 0.25]), 10.75); // fopt + violation
/// ```
pub fn logged_value(objective: f64, fopt: f64, constraints: &[f64]) -> f64 {
    let f = for_logging(objective);
    let mut violation = 0.0;
    for &g in constraints {
        if g > 0.0 {
            violation += g;
        }
    }
    let violation = for_logging(violation);
    let max = if f >= fopt { f } else { fopt };
    max + violation
}

/// COCO's feasibility of `x` with constraint values `constraints` (`coco_is_feasible`):
/// `x` finite and no `g_j > 0`.
///
/// ```
/// use optbench_problems::bbob::constrained::scoring::is_feasible;
/// assert!(is_feasible(&[0.0], &[-1.0, 0.0]));
/// assert!(!is_feasible(&[0.0], &[-1.0, 1e-300]));
/// assert!(!is_feasible(&[f64::INFINITY], &[-1.0]));
/// ```
pub fn is_feasible(x: &[f64], constraints: &[f64]) -> bool {
    x.iter().all(|v| v.is_finite()) && !constraints.iter().any(|&g| g > 0.0)
}
