//! The parameters of DE, their presets and their checks.

use super::De;
use crate::feasibility::{EpsilonLevel, Feasibility};
use optbench_core::limits::count;
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// The largest `popsize` (points per variable): 1,000 × 100 variables is the
/// [`optbench_core::limits::MAX_POINTS_PER_ASK`] of one generation.
pub const MAX_DE_POPSIZE: usize = 1_000;

/// The mutation strategy, with binomial crossover (SciPy's names).
///
/// `b` is the population's best member, `r0..r4` distinct random members other than the
/// target `i`, `F` the mutation factor; the mutant of each strategy (SciPy `_mutate`):
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Strategy {
    /// `b + F (r0 - r1)` (SciPy's default).
    #[default]
    Best1bin,
    /// `r0 + F (r1 - r2)`: the classic DE/rand/1/bin of Storn and Price.
    Rand1bin,
    /// `x_i + F (b - x_i + r0 - r1)`.
    Currenttobest1bin,
    /// `r0 + F (b - r0) + F (r1 - r2)`.
    Randtobest1bin,
    /// `b + F (r0 + r1 - r2 - r3)`.
    Best2bin,
    /// `r0 + F (r1 + r2 - r3 - r4)`.
    Rand2bin,
}

impl Strategy {
    /// How many distinct random members (other than the target) the mutant uses.
    pub fn samples(self) -> usize {
        match self {
            Strategy::Best1bin | Strategy::Currenttobest1bin => 2,
            Strategy::Rand1bin | Strategy::Randtobest1bin => 3,
            Strategy::Best2bin => 4,
            Strategy::Rand2bin => 5,
        }
    }
}

/// How the initial population is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Init {
    /// Latin hypercube (SciPy `init_population_lhs`): each variable's range cut into `NP`
    /// equal segments, one uniform point per segment, segments permuted per variable.
    #[default]
    LatinHypercube,
    /// Every coordinate uniform in its range (Storn and Price 1997).
    Random,
}

/// When a successful trial replaces its target (SciPy's `updating`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Updating {
    /// At once: the next trial is built from the population including it, and the best
    /// member is updated as soon as a trial beats it. One ask is one trial.
    #[default]
    Immediate,
    /// Once per generation, all trials built from the generation's start population
    /// (Storn and Price's original, synchronous DE). One ask is one generation.
    Deferred,
}

/// Parameters of differential evolution. The defaults are those of SciPy's
/// `differential_evolution` (`scipy/optimize/_differentialevolution.py`), without its
/// convergence test and its polishing (see the [module docs](super)).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct DeParams {
    /// Mutation strategy. Default `best1bin`.
    pub strategy: Strategy,
    /// Population size per variable: `NP = max(5, strategy samples + 1, popsize × dim)`.
    /// An integer >= 1. Default 15.
    pub popsize: usize,
    /// `[F_min, F_max]`: the mutation factor `F` is drawn uniformly in `[F_min, F_max)` once
    /// per generation (dither); equal values give a constant `F`. Both in `[0, 2)`,
    /// `F_min <= F_max`. Default `[0.5, 1.0]`.
    pub mutation: [f64; 2],
    /// Crossover probability `CR` of binomial crossover, in `[0, 1]`. Default 0.7.
    pub recombination: f64,
    /// Initial population. Default `latin_hypercube`.
    pub init: Init,
    /// When successful trials enter the population. Default `immediate`.
    pub updating: Updating,
    /// How a trial and its target, and the members for the best, compare on a problem
    /// with constraints ([`crate::feasibility`]): `lampinen` (SciPy's, the default),
    /// `deb` or `epsilon`.
    pub feasibility: Feasibility,
    /// The ε-level control of `feasibility = "epsilon"`.
    pub epsilon: EpsilonLevel,
}

impl Default for DeParams {
    fn default() -> Self {
        DeParams {
            strategy: Strategy::Best1bin,
            popsize: 15,
            mutation: [0.5, 1.0],
            recombination: 0.7,
            init: Init::LatinHypercube,
            updating: Updating::Immediate,
            feasibility: Feasibility::Lampinen,
            epsilon: EpsilonLevel::default(),
        }
    }
}

impl DeParams {
    /// Preset `storn_price`: the first-choice settings of Storn and Price (1997, J. Global
    /// Optim. 11:341-359, "Choice of DE's control variables"): DE/rand/1/bin,
    /// `NP = 10 D` (the top of their 5 D-10 D range), `F = 0.5`, `CR = 0.1`, a uniform
    /// initial population and generational (deferred) replacement.
    pub fn storn_price() -> Self {
        DeParams {
            strategy: Strategy::Rand1bin,
            popsize: 10,
            mutation: [0.5, 0.5],
            recombination: 0.1,
            init: Init::Random,
            updating: Updating::Deferred,
            ..DeParams::default()
        }
    }

    /// Preset `storn_price_fast`: as [`DeParams::storn_price`] with `CR = 0.9`, the value
    /// Storn and Price suggest trying first "to see if a quick solution is possible".
    pub fn storn_price_fast() -> Self {
        DeParams {
            recombination: 0.9,
            ..DeParams::storn_price()
        }
    }

    /// The population size on `dim` variables.
    pub fn population(&self, dim: usize) -> usize {
        self.popsize
            .saturating_mul(dim)
            .max(5)
            .max(self.strategy.samples() + 1)
    }

    /// Checks every invariant (`popsize` at most [`MAX_DE_POPSIZE`]); the error names the
    /// first offending parameter.
    pub fn check(self) -> Result<De> {
        // Per variable: popsize × dim points per generation, so a tighter bound.
        count("popsize", self.popsize, 1, MAX_DE_POPSIZE)?;
        let [lo, hi] = self.mutation;
        if !(0.0..2.0).contains(&lo) || !(0.0..2.0).contains(&hi) || lo > hi {
            return Err(Error::param(
                "mutation",
                format!("[{lo}, {hi}]"),
                "[F_min, F_max] with 0 <= F_min <= F_max < 2",
            ));
        }
        if !(0.0..=1.0).contains(&self.recombination) {
            return Err(Error::param(
                "recombination",
                self.recombination,
                "a number in [0, 1]",
            ));
        }
        self.epsilon.check()?;
        Ok(De { params: self })
    }
}

impl crate::builtin::Builtin for DeParams {
    type Optimizer = De;
    const ID: &'static str = "de";
    const SUMMARY: &'static str = "differential evolution, SciPy `differential_evolution` defaults (best1bin, immediate)";
    const LATE: &'static [&'static str] = crate::feasibility::PARAMETERS;

    fn presets() -> Vec<(&'static str, Self)> {
        vec![
            ("storn_price", Self::storn_price()),
            ("storn_price_fast", Self::storn_price_fast()),
        ]
    }

    fn build(self) -> Result<De> {
        self.check()
    }
}
