//! The parameters NSGA-II and SMS-EMOA share: pymoo 0.6.2's defaults.

use super::variation::{Pm, Sbx};
use optbench_core::limits::{MAX_POINTS_PER_ASK, count};
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// The parameters of a genetic algorithm of this module ([`super::Genetic`]), pymoo
/// 0.6.2's defaults (`NSGA2`, `SMSEMOA`, `SBX`, `PM`, `GeneticAlgorithm`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct GeneticParams {
    /// The population size (>= 2). Default 100.
    pub pop_size: usize,
    /// Offspring per generation (>= 1); absent (null): the algorithm's own (NSGA-II: `pop_size`;
    /// SMS-EMOA: 1, steady state).
    pub offspring: Option<usize>,
    /// The probability that a mating is crossed by SBX, else the children are copies of
    /// the parents, in `[0, 1]`. Default 0.9.
    pub crossover_prob: f64,
    /// SBX's distribution index `eta` (> 0). Default 15.
    pub crossover_eta: f64,
    /// The probability that SBX crosses a variable, in `[0, 1]`. Default 0.5.
    pub crossover_prob_var: f64,
    /// The probability that a child is mutated by PM, in `[0, 1]`. Default 0.9.
    pub mutation_prob: f64,
    /// PM's distribution index `eta` (> 0). Default 20.
    pub mutation_eta: f64,
    /// The probability that PM mutates a variable, in `[0, 1]`; absent: `min(0.5, 1 / n)`
    /// on `n` variables.
    pub mutation_prob_var: Option<f64>,
    /// Whether a child equal to a member, or to another child, is discarded and bred
    /// again (pymoo's `eliminate_duplicates`, up to 100 matings a generation). Default
    /// true.
    pub eliminate_duplicates: bool,
}

impl Default for GeneticParams {
    fn default() -> Self {
        GeneticParams {
            pop_size: 100,
            offspring: None,
            crossover_prob: 0.9,
            crossover_eta: 15.0,
            crossover_prob_var: 0.5,
            mutation_prob: 0.9,
            mutation_eta: 20.0,
            mutation_prob_var: None,
            eliminate_duplicates: true,
        }
    }
}

impl GeneticParams {
    /// Checks every parameter; the error names the first out of its range.
    pub fn check(&self) -> Result<()> {
        count("pop_size", self.pop_size, 2, MAX_POINTS_PER_ASK)?;
        if let Some(n) = self.offspring {
            count("offspring", n, 1, MAX_POINTS_PER_ASK)?;
        }
        let probabilities = [
            ("crossover_prob", Some(self.crossover_prob)),
            ("crossover_prob_var", Some(self.crossover_prob_var)),
            ("mutation_prob", Some(self.mutation_prob)),
            ("mutation_prob_var", self.mutation_prob_var),
        ];
        for (key, p) in probabilities {
            if let Some(p) = p.filter(|p| !(0.0..=1.0).contains(p)) {
                return Err(Error::param(key, p, "a probability in [0, 1]"));
            }
        }
        for (key, eta) in [
            ("crossover_eta", self.crossover_eta),
            ("mutation_eta", self.mutation_eta),
        ] {
            if !(eta > 0.0 && eta.is_finite()) {
                return Err(Error::param(key, eta, "a finite number > 0"));
            }
        }
        Ok(())
    }

    /// SBX's settings.
    pub(super) fn sbx(&self) -> Sbx {
        Sbx {
            eta: self.crossover_eta,
            prob_var: self.crossover_prob_var,
            prob_bin: 0.5,
        }
    }

    /// PM's settings on `dim` variables.
    pub(super) fn pm(&self, dim: usize) -> Pm {
        Pm {
            eta: self.mutation_eta,
            prob_var: self
                .mutation_prob_var
                .unwrap_or_else(|| (1.0 / dim.max(1) as f64).min(0.5)),
        }
    }
}
