//! The parameters of the GA, their presets and their checks.

use super::Ga;
use crate::feasibility::{EpsilonLevel, Feasibility};
use optbench_core::limits::{MAX_POINTS_PER_ASK, count};
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// Which reading of the paper's "crossover 0.8, mutation 0.04" runs (COA.md §10.3-10.4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Scheme {
    /// MATLAB `ga` (COA.md §10.3): elites, then `round(crossover_fraction (P - E))`
    /// crossover children (not mutated) and the rest mutation children (not crossed);
    /// parents by rank scaling and stochastic uniform selection.
    #[default]
    Matlab,
    /// The textbook reading (COA.md §10.4): elites, binary tournament selection, each
    /// pair crossed with probability `crossover_fraction` (else copied), then every child
    /// gene reset with probability `mutation_rate`.
    Textbook,
}

/// The crossover operator of either scheme.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Crossover {
    /// MATLAB `crossoverscattered`: each gene from parent 1 or parent 2 with probability
    /// 1/2 (the second textbook child takes the complementary genes).
    #[default]
    Scattered,
    /// Per-gene arithmetic blend: `c1 = a p1 + (1 - a) p2`, `c2 = (1 - a) p1 + a p2` with
    /// `a ~ U[0, 1)` per gene (COA.md §10.4).
    Blend,
}

/// Parameters of the real-coded GA. The defaults are MATLAB `ga`'s where it has one
/// that fits a bounded real-coded GA (COA.md §10.1); see [`GaParams::paper`] and
/// [`GaParams::textbook`] for the presets.
///
/// MATLAB's own population default (50 up to 5 variables, else 200) and generation
/// default (`100 × nvars`) depend on the dimension; ours are fixed at 50 and 100. MATLAB's
/// default mutation with bounds (`mutationadaptfeasible`) is replaced by
/// `mutationuniform` with its default rate 0.01, since the paper's "mutation 0.04" is a
/// per-gene rate (COA.md §10.2).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GaParams {
    /// Population size P, from 2 to [`MAX_POINTS_PER_ASK`] (100,000). Default 50.
    pub pop_size: usize,
    /// Generations after the initial population, >= 1. The initial population is the
    /// first ask, so a run makes `max_iter + 1` asks. Default none: the run goes on until
    /// the framework's budget ends it (MATLAB's default is `100 × nvars`; the presets set
    /// the paper's 400).
    pub max_iter: Option<u64>,
    /// Elite count E, < `pop_size`; absent means `ceil(0.05 P)` (current MATLAB) for the
    /// `matlab` scheme and 2 for `textbook`. Default absent.
    pub elite_count: Option<usize>,
    /// `matlab`: MATLAB's `CrossoverFraction`; `textbook`: the per-pair crossover
    /// probability. In `[0, 1]`. Default 0.8.
    pub crossover_fraction: f64,
    /// Per-gene probability of a uniform reset within the bounds, in `[0, 1]`.
    /// Default 0.01 (MATLAB `mutationuniform`).
    pub mutation_rate: f64,
    /// Reading of the operators. Default `matlab`.
    pub scheme: Scheme,
    /// Crossover operator. Default `scattered`.
    pub crossover: Crossover,
    /// How two points compare on a problem with constraints ([`crate::feasibility`]):
    /// `deb` (Deb's feasibility rules, the default), `epsilon` (the ε-level comparison)
    /// or `lampinen`.
    pub feasibility: Feasibility,
    /// The ε-level control of `feasibility = "epsilon"`.
    pub epsilon: EpsilonLevel,
}

impl Default for GaParams {
    fn default() -> Self {
        GaParams {
            pop_size: 50,
            max_iter: None,
            elite_count: None,
            crossover_fraction: 0.8,
            mutation_rate: 0.01,
            scheme: Scheme::Matlab,
            crossover: Crossover::Scattered,
            feasibility: Feasibility::Deb,
            epsilon: EpsilonLevel::default(),
        }
    }
}

impl GaParams {
    /// Preset `paper` (PAPER.md Table 3, COA.md §10.2): population 200, crossover 0.8,
    /// mutation 0.04, 400 generations, MATLAB semantics with 10 elites:
    /// `200 + 400 × 190 = 76,200` evaluations.
    pub fn paper() -> Self {
        GaParams {
            pop_size: 200,
            max_iter: Some(400),
            mutation_rate: 0.04,
            ..GaParams::default()
        }
    }

    /// Preset `textbook`: the paper's numbers on the textbook reading (COA.md §10.4),
    /// 2 elites: `200 + 400 × 198 = 79,400` evaluations.
    pub fn textbook() -> Self {
        GaParams {
            scheme: Scheme::Textbook,
            ..GaParams::paper()
        }
    }

    /// The elite count after the scheme's default is applied.
    pub fn elites(&self) -> usize {
        self.elite_count.unwrap_or(match self.scheme {
            Scheme::Matlab => self.pop_size.div_ceil(20),
            Scheme::Textbook => 2,
        })
    }

    /// Checks every invariant; the error names the first offending parameter.
    pub fn check(self) -> Result<Ga> {
        count("pop_size", self.pop_size, 2, MAX_POINTS_PER_ASK)?;
        if self.max_iter == Some(0) {
            return Err(Error::param("max_iter", 0, "an integer >= 1, or absent"));
        }
        if self.elites() >= self.pop_size {
            return Err(Error::param(
                "elite_count",
                self.elites(),
                &format!("an integer < pop_size ({})", self.pop_size),
            ));
        }
        for (key, v) in [
            ("crossover_fraction", self.crossover_fraction),
            ("mutation_rate", self.mutation_rate),
        ] {
            if !(0.0..=1.0).contains(&v) {
                return Err(Error::param(key, v, "a number in [0, 1]"));
            }
        }
        self.epsilon.check()?;
        Ok(Ga { params: self })
    }
}

impl crate::builtin::Builtin for GaParams {
    type Optimizer = Ga;
    const ID: &'static str = "ga";
    const SUMMARY: &'static str = "real-coded genetic algorithm, MATLAB `ga` semantics (COA.md §10)";
    const LATE: &'static [&'static str] = crate::feasibility::PARAMETERS;

    fn presets() -> Vec<(&'static str, Self)> {
        vec![
            ("paper", Self::paper()),
            ("textbook", Self::textbook()),
        ]
    }

    fn build(self) -> Result<Ga> {
        self.check()
    }
}
