//! SMS-EMOA (N. Beume, B. Naujoks and M. Emmerich, "SMS-EMOA: Multiobjective selection
//! based on dominated hypervolume", Eur. J. Oper. Res. 181 (2007) 1653-1669): steady
//! state, `(mu + 1)`, with pymoo 0.6.2's `SMSEMOA` survival and operators
//! (`pymoo/algorithms/moo/sms.py`).
//!
//! # The default
//! 100 members and **one child an ask** (Beume et al.'s steady state), bred by binary
//! tournaments by constraint violation, then Pareto dominance, then at random
//! (pymoo's `cv_and_dom_tournament`), SBX (0.9, `eta` 15, 0.5 a variable; the first of
//! its two children) and PM (0.9, `eta` 20, `min(0.5, 1 / n)` a variable), duplicates
//! eliminated. Survival (pymoo's `LeastHypervolumeContributionSurvival`): the
//! population and the child merged, the fast non-dominated sort, whole fronts in order,
//! and from the last front the point of least exact hypervolume contribution removed
//! (the first of equal ones), the objectives normalised by the population's ideal point
//! and largest values (`+ 1e-32`) before the child joined, the reference point 11 in
//! each normalised objective (pymoo's `1 + eps`, `eps = 10`). The contribution is the
//! exact two-objective one ([`crate::moo::hypervolume::contributions`]).
//!
//! pymoo's own default breeds `pop_size` children a generation and removes the least
//! contributors one at a time until `pop_size` remain: `offspring = 100` (the preset
//! `pymoo`) is that.
//!
//! # Constraints and integer variables ([`optbench_core::Optimizer::capabilities`])
//! - Constraints by constraint domination, as pymoo: the total violation decides every
//!   tournament with an infeasible entrant, and the feasible points survive before the
//!   infeasible ones, which follow in increasing violation ([`crate::moo`]).
//! - Integer variables: sampled among the integers of their bounds and rounded after SBX
//!   and after PM (pymoo's `RoundingRepair`); categorical variables are not served.
//! - One or two objectives (the contribution is the two-objective one; on one
//!   objective a front is a set of equal values, all contributing 0).
//!
//! # Deviations
//! No termination but the budget (or a generation without a new child). The random
//! stream is the framework's, so values differ from pymoo's for equal seeds.

mod params;

pub use params::SmsEmoaParams;
