//! How the optimisers of this crate compare evaluated points of a constrained problem
//! (`g_i(x) <= 0` feasible): one implementation, shared by [`crate::de`], [`crate::ga`],
//! [`crate::pso`] and [`crate::cuckoo_search`].
//!
//! A point is its objective value `f` and its constraint violations `max(0, g_i)` (a NaN
//! constraint value counts as `+inf`), summed to `φ` ([`optbench_core::form::violation`]).
//! Three rules ([`Feasibility`]):
//! - **Deb's feasibility rules** (K. Deb, "An efficient constraint handling method for
//!   genetic algorithms", Comput. Methods Appl. Mech. Engrg. 186 (2000) 311-338): a
//!   feasible point beats an infeasible one, two feasible points compare `f`, two
//!   infeasible ones compare `φ` (then `f` on equal `φ`). This is the lexicographic order
//!   of `(φ, f)`.
//! - **The ε-level comparison** (T. Takahama and S. Sakai, "Constrained optimization by
//!   the ε constrained differential evolution with gradient-based mutation and feasible
//!   elites", IEEE CEC 2006, 1-8): two points of `φ <= ε` (or of equal `φ`) compare `f`,
//!   others compare `φ`; that is the lexicographic order of `(φ_ε, f)` with
//!   `φ_ε = 0` when `φ <= ε`, else `φ`, so Deb's rules are its `ε = 0`. The level is
//!   controlled as there: `ε(0) = φ(x_θ)`, the violation of the `θ N`-th least violating
//!   of the `N` points told first (the initial population), then
//!   `ε(t) = ε(0) (1 - t / T_c)^cp` for `t < T_c` and 0 from `T_c` on, where `t` counts
//!   the evaluations told before the current tell ([`EpsilonLevel`]; an optimiser does
//!   not know the framework's budget, so `T_c` is set per variable).
//! - **Lampinen's rule** (J. Lampinen, "A constraint handling approach for the
//!   differential evolution algorithm", IEEE CEC 2002, 1468-1473), SciPy's
//!   `differential_evolution` with constraints (`_accept_trial`): a trial takes the place
//!   of an incumbent when both are feasible and its `f` is not larger, when it is feasible
//!   and the incumbent is not, or when it is infeasible and none of its violations
//!   exceeds the incumbent's. It is a pairwise rule; its ranking (the best of a set) is
//!   SciPy's `_promote_lowest_energy`: the feasible point of least `f`, or without one
//!   the point of least `φ`.
//!
//! Without constraints every rule is the plain comparison of `f` (`<=` to replace, `<`
//! to rank), so an unconstrained run is the optimiser's own.

use optbench_core::limits::try_with_capacity;
use optbench_core::{Error, Evaluations, Result};
use serde::{Deserialize, Serialize};
use std::cmp::Ordering;

/// Which rule compares two evaluated points of a constrained problem (see the
/// [module](self) docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Feasibility {
    /// Lampinen's pairwise rule on each constraint's violation (SciPy's DE).
    Lampinen,
    /// Deb's feasibility rules: the order of (total violation, value).
    #[default]
    Deb,
    /// Takahama and Sakai's ε-level comparison, with the level of [`EpsilonLevel`].
    Epsilon,
}

/// The parameters these rules add to an optimiser (`feasibility`, `epsilon`): late ones
/// ([`Builtin::LATE`](crate::builtin::Builtin::LATE)), added after the optimisers' first
/// records, so at their defaults they leave those records as they were.
pub const PARAMETERS: &[&str] = &["feasibility", "epsilon"];

/// The control of the ε level ([`Feasibility::Epsilon`]); read by no other rule.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EpsilonLevel {
    /// `θ`: `ε(0)` is the violation of the `max(1, round(θ N))`-th least violating of the
    /// `N` points told first. In `(0, 1]`. Default 0.2 (Takahama and Sakai 2006).
    pub theta: f64,
    /// `cp`, the exponent of the decrease `(1 - t / T_c)^cp`, finite and >= 0. Default 5
    /// (Takahama and Sakai 2006).
    pub cp: f64,
    /// `T_c / dim`: the level reaches 0 after `control_per_dim × dim` evaluations, >= 1.
    /// Default 200: a fifth of a budget of `1000 × dim` evaluations (COCO's usual), as
    /// Takahama and Sakai (IEEE CEC 2010) end the control at `0.2 T_max`.
    pub control_per_dim: u64,
}

impl Default for EpsilonLevel {
    fn default() -> Self {
        EpsilonLevel {
            theta: 0.2,
            cp: 5.0,
            control_per_dim: 200,
        }
    }
}

impl EpsilonLevel {
    /// Checks every field; the error names the parameter `epsilon.<field>`.
    pub fn check(&self) -> Result<()> {
        if !(self.theta > 0.0 && self.theta <= 1.0) {
            return Err(Error::param(
                "epsilon.theta",
                self.theta,
                "a number in (0, 1]",
            ));
        }
        if !(self.cp >= 0.0 && self.cp.is_finite()) {
            return Err(Error::param("epsilon.cp", self.cp, "a finite number >= 0"));
        }
        if self.control_per_dim == 0 {
            return Err(Error::param(
                "epsilon.control_per_dim",
                0,
                "an integer >= 1",
            ));
        }
        Ok(())
    }
}

/// One evaluated point as the rules read it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Point<'a> {
    /// The objective value (finite or `+inf`).
    pub value: f64,
    /// The total violation `φ` (0: feasible).
    pub violation: f64,
    /// Each constraint's violation `max(0, g_i)` (Lampinen's rule reads them).
    pub violations: &'a [f64],
}

/// A rule with its state (the ε level), for one run.
#[derive(Debug, Clone)]
pub struct Rules {
    rule: Feasibility,
    epsilon: EpsilonLevel,
    /// `T_c` in evaluations.
    control: f64,
    /// `ε(0)`, once the first points are told.
    start: Option<f64>,
    /// Evaluations told before the current tell.
    told: u64,
    /// The current ε (0 for Deb's and Lampinen's rules).
    level: f64,
    /// Scratch: the sorted violations of the first points.
    sorted: Vec<f64>,
}

impl Rules {
    /// The rule `rule` for a run on `dim` variables.
    pub fn new(rule: Feasibility, epsilon: EpsilonLevel, dim: usize) -> Self {
        Rules {
            rule,
            epsilon,
            control: epsilon.control_per_dim as f64 * dim as f64,
            start: None,
            told: 0,
            level: 0.0,
            sorted: Vec::new(),
        }
    }

    /// The rule.
    pub fn rule(&self) -> Feasibility {
        self.rule
    }

    /// The current ε level (0 but for [`Feasibility::Epsilon`]).
    pub fn level(&self) -> f64 {
        self.level
    }

    /// Takes note of a tell of `told` before its points are compared: the ε level of the
    /// tell is `ε(t)` for the `t` evaluations told before it (`ε(0)` is taken from the
    /// first told points).
    pub fn observe(&mut self, told: &Scores) {
        if self.rule != Feasibility::Epsilon {
            return;
        }
        let start = match self.start {
            Some(s) => s,
            None => {
                self.sorted.clear();
                self.sorted.extend_from_slice(&told.totals);
                self.sorted.sort_by(f64::total_cmp);
                let n = self.sorted.len();
                let rank = ((self.epsilon.theta * n as f64).round() as usize).clamp(1, n.max(1));
                let s = self.sorted.get(rank - 1).copied().unwrap_or(0.0);
                self.start = Some(s);
                s
            }
        };
        let t = self.told as f64;
        self.level = if t < self.control {
            start * (1.0 - t / self.control).powf(self.epsilon.cp)
        } else {
            0.0
        };
        self.told += told.len() as u64;
    }

    /// The ranking key `(violation, value)` of `p`: `φ_ε` for the ε level, `φ` for Deb's
    /// rules; for Lampinen's ranking (SciPy's) the value counts among feasible points only.
    fn key(&self, p: Point) -> (f64, f64) {
        match self.rule {
            Feasibility::Deb => (p.violation, p.value),
            Feasibility::Epsilon if p.violation <= self.level => (0.0, p.value),
            Feasibility::Epsilon => (p.violation, p.value),
            Feasibility::Lampinen if p.violation == 0.0 => (0.0, p.value),
            Feasibility::Lampinen => (p.violation, 0.0),
        }
    }

    /// Whether `a` ranks strictly before `b` (without constraints: `a.value < b.value`).
    pub fn less(&self, a: Point, b: Point) -> bool {
        let (ka, kb) = (self.key(a), self.key(b));
        ka.0 < kb.0 || (ka.0 == kb.0 && ka.1 < kb.1)
    }

    /// The ranking as a total order, for sorting (without constraints:
    /// `a.value.total_cmp(&b.value)`).
    pub fn cmp(&self, a: Point, b: Point) -> Ordering {
        let (ka, kb) = (self.key(a), self.key(b));
        ka.0.total_cmp(&kb.0).then(ka.1.total_cmp(&kb.1))
    }

    /// Whether `trial` takes the place of `incumbent` (ties go to the trial; without
    /// constraints: `trial.value <= incumbent.value`). Lampinen's rule compares each
    /// constraint's violation, the others the ranking keys.
    pub fn replaces(&self, trial: Point, incumbent: Point) -> bool {
        if self.rule == Feasibility::Lampinen {
            return match (trial.violation == 0.0, incumbent.violation == 0.0) {
                (true, true) => trial.value <= incumbent.value,
                (true, false) => true,
                (false, _) => trial
                    .violations
                    .iter()
                    .zip(incumbent.violations)
                    .all(|(t, i)| t <= i),
            };
        }
        let (kt, ki) = (self.key(trial), self.key(incumbent));
        kt.0 < ki.0 || (kt.0 == ki.0 && kt.1 <= ki.1)
    }
}

/// The values and violations of a set of points, row by row (the members of a
/// population, or the points of one tell); its buffers are kept from tell to tell.
#[derive(Debug, Clone, Default)]
pub struct Scores {
    constraints: usize,
    values: Vec<f64>,
    totals: Vec<f64>,
    each: Vec<f64>,
}

impl Scores {
    /// No point, room for `n` (allocated fallibly: `what` names the set in the error).
    ///
    /// # Errors
    /// [`Error::Allocation`] when the machine cannot hold `n` values.
    pub fn try_with_capacity(n: usize, what: impl Fn() -> String) -> Result<Self> {
        Ok(Scores {
            constraints: 0,
            values: try_with_capacity(n, &what)?,
            totals: try_with_capacity(n, &what)?,
            each: Vec::new(),
        })
    }

    /// The number of points.
    pub fn len(&self) -> usize {
        self.values.len()
    }

    /// Whether there is no point.
    pub fn is_empty(&self) -> bool {
        self.values.is_empty()
    }

    /// Removes every point, keeping the memory.
    pub fn clear(&mut self) {
        self.values.clear();
        self.totals.clear();
        self.each.clear();
    }

    /// Point `i`.
    pub fn point(&self, i: usize) -> Point<'_> {
        let k = self.constraints;
        Point {
            value: self.values[i],
            violation: self.totals[i],
            violations: &self.each[i * k..(i + 1) * k],
        }
    }

    /// The objective value of point `i`.
    pub fn value(&self, i: usize) -> f64 {
        self.values[i]
    }

    /// The total violation of point `i`.
    pub fn violation(&self, i: usize) -> f64 {
        self.totals[i]
    }

    /// Appends a point of value `value` (a NaN or `-inf` counts as `+inf`) and constraint
    /// values `g` (as many for every point of the set).
    pub fn push(&mut self, value: f64, g: &[f64]) {
        if self.is_empty() {
            self.constraints = g.len();
        }
        debug_assert_eq!(g.len(), self.constraints, "constraints per point");
        self.values.push(if value.is_finite() {
            value
        } else {
            f64::INFINITY
        });
        let start = self.each.len();
        self.each.extend(g.iter().map(|&v| {
            if v.is_nan() {
                f64::INFINITY
            } else {
                v.max(0.0)
            }
        }));
        self.totals.push(self.each[start..].iter().sum());
    }

    /// Replaces the points by the values of an unconstrained tell.
    pub fn read_values(&mut self, values: &[f64]) {
        self.clear();
        for &v in values {
            self.push(v, &[]);
        }
    }

    /// Replaces the points by the first objective and the constraint values of each
    /// evaluation.
    pub fn read_evaluations(&mut self, evaluations: &Evaluations) {
        self.clear();
        for i in 0..evaluations.len() {
            self.push(evaluations.objectives(i)[0], evaluations.constraints(i));
        }
    }

    /// Sets point `i` to point `j` of `from` (of as many constraints).
    pub fn set(&mut self, i: usize, from: &Scores, j: usize) {
        let k = from.constraints;
        self.values[i] = from.values[j];
        self.totals[i] = from.totals[j];
        self.each[i * k..(i + 1) * k].copy_from_slice(&from.each[j * k..(j + 1) * k]);
    }

    /// Appends point `j` of `from`.
    pub fn push_from(&mut self, from: &Scores, j: usize) {
        if self.is_empty() {
            self.constraints = from.constraints;
        }
        let k = from.constraints;
        self.values.push(from.values[j]);
        self.totals.push(from.totals[j]);
        self.each.extend_from_slice(&from.each[j * k..(j + 1) * k]);
    }

    /// Swaps points `i` and `j`.
    pub fn swap(&mut self, i: usize, j: usize) {
        if i == j {
            return;
        }
        self.values.swap(i, j);
        self.totals.swap(i, j);
        let k = self.constraints;
        for c in 0..k {
            self.each.swap(i * k + c, j * k + c);
        }
    }

    /// The first point of the set ranked first by `rules` (`None` when empty).
    pub fn best(&self, rules: &Rules) -> Option<usize> {
        (0..self.len()).reduce(|l, i| {
            if rules.less(self.point(i), self.point(l)) {
                i
            } else {
                l
            }
        })
    }
}

/// The `tell` and `tell_evaluations` of a [`Search`](optbench_core::Search) that reads
/// every tell into its buffer `self.told` (a [`Scores`]) and then takes the told points
/// in by its own `fn select(&mut self, batch: &Batch)`: `tell` reads the values
/// ([`Scores::read_values`]), `tell_evaluations` the first objective and the constraint
/// values ([`Scores::read_evaluations`]). Written inside the `impl Search`, each method
/// named with its doc comment:
///
/// ```text
/// crate::feasibility::tell_then_select! {
///     /// What a tell does to the search.
///     fn tell;
///     /// What it reads of the evaluations.
///     fn tell_evaluations;
/// }
/// ```
macro_rules! tell_then_select {
    ($(#[$tell:meta])* fn tell; $(#[$evaluations:meta])* fn tell_evaluations;) => {
        $(#[$tell])*
        fn tell(
            &mut self,
            batch: &optbench_core::Batch,
            values: &[f64],
            _rng: &mut optbench_core::Rng,
        ) {
            self.told.read_values(values);
            self.select(batch);
        }

        $(#[$evaluations])*
        fn tell_evaluations(
            &mut self,
            batch: &optbench_core::Batch,
            evaluations: &optbench_core::Evaluations,
            _rng: &mut optbench_core::Rng,
        ) -> optbench_core::Result<()> {
            self.told.read_evaluations(evaluations);
            self.select(batch);
            Ok(())
        }
    };
}
pub(crate) use tell_then_select;

#[cfg(test)]
mod tests {
    use super::*;

    fn p(value: f64, violations: &[f64]) -> Point<'_> {
        Point {
            value,
            violation: violations.iter().sum(),
            violations,
        }
    }

    fn rules(rule: Feasibility) -> Rules {
        Rules::new(rule, EpsilonLevel::default(), 2)
    }

    #[test]
    fn a_feasible_point_beats_an_infeasible_one_whatever_their_values() {
        for rule in [
            Feasibility::Deb,
            Feasibility::Lampinen,
            Feasibility::Epsilon,
        ] {
            let r = rules(rule);
            let (feasible, infeasible) = (p(100.0, &[0.0, 0.0]), p(-5.0, &[0.0, 0.1]));
            assert!(r.less(feasible, infeasible), "{rule:?}");
            assert!(!r.less(infeasible, feasible), "{rule:?}");
            assert!(r.replaces(feasible, infeasible), "{rule:?}");
            assert!(!r.replaces(infeasible, feasible), "{rule:?}");
            assert_eq!(r.cmp(feasible, infeasible), Ordering::Less, "{rule:?}");
        }
    }

    #[test]
    fn two_feasible_points_compare_values_with_ties_to_the_trial() {
        for rule in [
            Feasibility::Deb,
            Feasibility::Lampinen,
            Feasibility::Epsilon,
        ] {
            let r = rules(rule);
            let (a, b) = (p(1.0, &[0.0]), p(2.0, &[0.0]));
            assert!(r.less(a, b) && !r.less(b, a) && !r.less(a, a), "{rule:?}");
            assert!(
                r.replaces(a, b) && !r.replaces(b, a) && r.replaces(a, a),
                "{rule:?}"
            );
        }
    }

    #[test]
    fn two_infeasible_points_compare_total_violation_by_deb_each_violation_by_lampinen() {
        // a: violations (0.5, 0.5), total 1; b: (0.1, 1.5), total 1.6; c: (0.6, 0.6).
        let (a, b, c) = (
            p(9.0, &[0.5, 0.5]),
            p(0.0, &[0.1, 1.5]),
            p(0.0, &[0.6, 0.6]),
        );
        let deb = rules(Feasibility::Deb);
        assert!(deb.less(a, b) && !deb.less(b, a));
        assert!(deb.replaces(a, b) && !deb.replaces(b, a));
        // Equal total violation: the value decides.
        let (d, e) = (p(1.0, &[1.0, 0.6]), p(2.0, &[0.6, 1.0]));
        assert!(deb.less(d, e) && !deb.less(e, d));
        // Lampinen: a does not replace b (0.5 > 0.1), nor b a (1.5 > 0.5); a replaces c.
        let lamp = rules(Feasibility::Lampinen);
        assert!(!lamp.replaces(a, b) && !lamp.replaces(b, a));
        assert!(lamp.replaces(a, c) && !lamp.replaces(c, a));
        // Its ranking (SciPy's) is by total violation alone among infeasible points.
        assert!(lamp.less(a, b));
        assert!(!lamp.less(d, e) && !lamp.less(e, d));
    }

    #[test]
    fn the_epsilon_level_treats_small_violations_as_feasible_and_decreases_to_zero() {
        // Ten initial points of violations 0, 0.1, ..., 0.9: theta = 0.2 picks the 2nd
        // least violating, eps(0) = 0.1.
        let mut told = Scores::default();
        for i in 0..10 {
            told.push(0.0, &[f64::from(i) / 10.0]);
        }
        let eps = EpsilonLevel {
            theta: 0.2,
            cp: 2.0,
            control_per_dim: 10, // T_c = 20 evaluations on 2 variables
        };
        let mut r = Rules::new(Feasibility::Epsilon, eps, 2);
        r.observe(&told);
        assert_eq!(r.level(), 0.1);
        // Within the level: values decide, so an infeasible point of lower value wins.
        let (slightly, feasible) = (p(1.0, &[0.05]), p(2.0, &[0.0]));
        assert!(r.less(slightly, feasible) && r.replaces(slightly, feasible));
        // Beyond it: violation decides.
        let far = p(-10.0, &[0.2]);
        assert!(r.less(feasible, far) && !r.replaces(far, feasible));
        // Equal violations beyond the level: values decide.
        assert!(r.less(p(1.0, &[0.3]), p(2.0, &[0.3])));
        // After 10 told evaluations: eps(10) = 0.1 (1 - 10/20)^2 = 0.025.
        r.observe(&told);
        assert!((r.level() - 0.025).abs() < 1e-15, "{}", r.level());
        assert!(!r.less(slightly, feasible));
        // From T_c = 20 on, eps = 0: Deb's rules.
        r.observe(&told);
        assert_eq!(r.level(), 0.0);
        let deb = rules(Feasibility::Deb);
        for (a, b) in [(slightly, feasible), (feasible, far), (far, slightly)] {
            assert_eq!(r.less(a, b), deb.less(a, b));
            assert_eq!(r.replaces(a, b), deb.replaces(a, b));
        }
    }

    #[test]
    fn without_constraints_every_rule_is_the_plain_comparison() {
        let mut s = Scores::default();
        s.read_values(&[3.0, f64::NAN, -1.0, -1.0, f64::NEG_INFINITY]);
        assert_eq!(s.value(1), f64::INFINITY);
        assert_eq!(s.value(4), f64::INFINITY);
        for rule in [
            Feasibility::Deb,
            Feasibility::Lampinen,
            Feasibility::Epsilon,
        ] {
            let mut r = rules(rule);
            r.observe(&s);
            assert_eq!(r.level(), 0.0);
            assert_eq!(s.best(&r), Some(2), "the first minimum");
            for i in 0..5 {
                for j in 0..5 {
                    let (a, b) = (s.point(i), s.point(j));
                    assert_eq!(r.less(a, b), a.value < b.value);
                    assert_eq!(r.replaces(a, b), a.value <= b.value);
                    assert_eq!(r.cmp(a, b), a.value.total_cmp(&b.value));
                }
            }
        }
    }

    #[test]
    fn scores_hold_violations_and_move_rows() {
        let mut s = Scores::default();
        s.push(1.0, &[-1.0, 0.5]);
        s.push(2.0, &[f64::NAN, 0.0]);
        assert_eq!(s.point(0).violations, [0.0, 0.5]);
        assert_eq!(s.violation(0), 0.5);
        assert_eq!(s.violation(1), f64::INFINITY);
        s.swap(0, 1);
        assert_eq!(
            (s.value(0), s.point(0).violations),
            (2.0, &[f64::INFINITY, 0.0][..])
        );
        let mut t = Scores::default();
        t.push_from(&s, 1);
        assert_eq!(t.point(0), s.point(1));
        t.set(0, &s, 0);
        assert_eq!(t.point(0), s.point(0));
    }

    #[test]
    fn epsilon_parameters_are_checked() {
        let bad = |e: EpsilonLevel| e.check().unwrap_err().to_string();
        let d = EpsilonLevel::default();
        assert!(d.check().is_ok());
        assert!(bad(EpsilonLevel { theta: 0.0, ..d }).contains("epsilon.theta"));
        assert!(bad(EpsilonLevel { cp: -1.0, ..d }).contains("epsilon.cp"));
        assert!(
            bad(EpsilonLevel {
                control_per_dim: 0,
                ..d
            })
            .contains("epsilon.control_per_dim")
        );
    }
}
