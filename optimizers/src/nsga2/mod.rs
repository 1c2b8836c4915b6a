//! NSGA-II (K. Deb, A. Pratap, S. Agarwal and T. Meyarivan, "A Fast and Elitist
//! Multiobjective Genetic Algorithm: NSGA-II", IEEE Trans. Evol. Comput. 6 (2002)
//! 182-197), with pymoo 0.6.2's `NSGA2` as the default
//! (`pymoo/algorithms/moo/nsga2.py`).
//!
//! # The default: pymoo's
//! 100 members, 100 children a generation (one ask), binary tournaments by constraint
//! violation, Pareto dominance, then crowding distance (`comp_by_dom_and_crowding`),
//! SBX with probability 0.9 (`eta` 15, each variable crossed with probability 0.5), PM
//! with probability 0.9 a child (`eta` 20, each variable with probability
//! `min(0.5, 1 / n)`), duplicates eliminated, and rank-and-crowding survival: the
//! population and the children merged, the fast non-dominated sort, whole fronts in
//! order and the last one cut to its largest crowding distances (ties at random). The
//! loop and the operators are [`crate::moo`]'s, shared with SMS-EMOA.
//!
//! # Constraints and integer variables ([`optbench_core::Optimizer::capabilities`])
//! - Constraints by constraint domination, as pymoo: the total violation (sum of the
//!   positive constraint values) decides every tournament with an infeasible entrant,
//!   and the feasible points survive before the infeasible ones, which follow in
//!   increasing violation ([`crate::moo`], "Constraints").
//! - Integer variables as pymoo's integer setup (`IntegerRandomSampling`, SBX and PM
//!   with `RoundingRepair`): sampled among the integers of their bounds, rounded after
//!   each operator; categorical variables are not served.
//! - Any number of objectives (the sort and the crowding distance are those of `m`
//!   objectives); one objective reduces it to a generational GA with truncation.
//!
//! # Deviations
//! pymoo's termination (`DefaultMultiObjectiveTermination`) is not applied: the budget
//! ends the run (or a generation that breeds no child that is not a duplicate). The
//! random stream is the framework's, so values differ from pymoo's for equal seeds.

mod params;

pub use params::Nsga2Params;
