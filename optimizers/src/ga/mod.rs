//! A real-coded genetic algorithm for the paper's GA (PAPER.md Table 3), specified by
//! COA.md §10.
//!
//! The default ([`Scheme::Matlab`]) follows MATLAB `ga` as the paper most likely ran it
//! (COA.md §10.2-10.3): `E` elites keep their known costs; `round(F (P - E))` crossover
//! children (scattered crossover, not mutated) and `P - E - round(F (P - E))` mutation
//! children (uniform mutation at a per-gene rate, not crossed); the `2 n_cross + n_mutate`
//! parents come from rank scaling (`fitscalingrank`) with stochastic uniform selection
//! (`selectionstochunif`), then shuffled. [`Scheme::Textbook`] is COA.md §10.4.
//!
//! # What each ask contains
//! Ask 1 is the initial population: `P` points uniform in the bounds. Asks `2 ..= G + 1`
//! are the generations' `P - E` children, elites first removed (they are not
//! re-evaluated). A full run costs `P + G (P - E)` evaluations: 76,200 for
//! [`GaParams::paper`] (E = 10), 79,400 for [`GaParams::textbook`] (E = 2).
//!
//! # Assumptions
//! - MATLAB's stall-based stops (`MaxStallGenerations`, `FunctionTolerance`, unverified
//!   in COA.md §10.1) are not applied: the run makes all `max_iter` generations
//!   (or, without a limit, as many as the framework's budget allows).
//! - Sorting is stable (ties keep population order); NaN costs count as `+inf`.
//! - Children are in the bounds by construction (scattered genes, convex blends,
//!   in-range resets).
//!
//! # Integer and categorical variables, constraints ([`Optimizer::capabilities`])
//! - An integer gene holds an integer: the initial population draws each integer of the
//!   bounds with equal probability, scattered crossover copies parents' genes, blend
//!   crossover rounds each blend to the nearest integer (halves away from zero; it stays
//!   between the parents), and a mutation resets the gene to a uniform integer.
//! - A categorical gene holds a category's code, never blended or ordered: uniform
//!   crossover of categories (each child gene a parent's with probability 1/2, under
//!   either crossover), and a mutation moves it to one of the *other* categories, each
//!   equally likely.
//! - Constraints by Deb's feasibility rules (the default; `feasibility = "epsilon"`: the
//!   ε-level comparison, `"lampinen"`: ranked as SciPy ranks, see
//!   [`crate::feasibility`]): the elites, the rank scaling and the tournaments rank the
//!   members by the rule (feasible before infeasible, infeasible by total violation)
//!   in place of their values.

mod params;
mod run;

pub use params::{Crossover, GaParams, Scheme};
pub use run::GaRun;

use optbench_core::limits::{StateSize, f64_bytes};
use optbench_core::{Bounds, Capabilities, Optimizer, Rng, Search};

/// A checked GA configuration; built by [`GaParams::check`].
///
/// ```
/// use optbench_core::{Batch, Bounds, Optimizer, Rng};
/// use optbench_optimizers::ga::GaParams;
/// use rand::SeedableRng;
///
/// let ga = GaParams::paper().check().unwrap();
/// let bounds = Bounds::uniform(3, 0.0, 1.0).unwrap();
/// let mut rng = Rng::seed_from_u64(1);
/// let mut search = ga.start(&bounds, &mut rng);
/// let mut batch = Batch::new(3);
/// search.ask(&mut rng, &mut batch);
/// assert_eq!(batch.len(), 200);
/// ```
#[derive(Debug, Clone)]
pub struct Ga {
    params: GaParams,
}

impl Ga {
    /// The bytes one run on `dim` variables holds, 8 bytes a number: three generations of `pop_size × dim` numbers (the population, the next one, the asked batch).
    /// The bytes [`Optimizer::state_size`] states (checked against the run's memory limit).
    pub fn state_bytes(&self, dim: usize) -> u64 {
        let p = self.params.pop_size;
        // The population, the next generation and the asked batch; costs and indices.
        f64_bytes(&[p, dim])
            .saturating_mul(3)
            .saturating_add(f64_bytes(&[p]).saturating_mul(5))
    }

    /// The checked parameters.
    pub fn params(&self) -> &GaParams {
        &self.params
    }

    /// Begins a run; as [`Optimizer::start`] with the concrete run type. Draws nothing:
    /// the initial population is drawn by the first ask.
    pub fn run(&self, bounds: &Bounds) -> GaRun {
        GaRun::new(self.params.clone(), bounds)
    }
}

impl Optimizer for Ga {
    fn id(&self) -> &str {
        "ga"
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            integer: true,
            categorical: true,
            constraints: true,
            ..Capabilities::default()
        }
    }
    fn start(&self, bounds: &Bounds, _rng: &mut Rng) -> Box<dyn Search> {
        Box::new(self.run(bounds))
    }

    fn state_size(&self, dim: usize) -> Option<StateSize> {
        Some(StateSize {
            what: format!(
                "ga: a population of {} points of dimension {dim}",
                self.params.pop_size
            ),
            bytes: self.state_bytes(dim),
        })
    }
}
