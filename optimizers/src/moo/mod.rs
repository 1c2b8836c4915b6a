//! The pieces NSGA-II ([`crate::nsga2`]) and SMS-EMOA ([`crate::sms_emoa`]) share, as
//! pymoo 0.6.2 builds both on one `GeneticAlgorithm` loop: random sampling, binary
//! tournaments, SBX and polynomial mutation ([`variation`]), duplicate elimination,
//! non-dominated sorting and constraint domination ([`sort`]), and the survival of the
//! merged population and children, which is where the two differ ([`Survival`]; the
//! exact two-objective [`hypervolume`] contributions of SMS-EMOA).
//!
//! # One generation, as pymoo runs it
//! - Ask 1 is `pop_size` uniform random points (integers for integer variables,
//!   pymoo's `IntegerRandomSampling`), duplicates dropped when they are eliminated; once
//!   told, the whole initial population survives (ranked, for the tournaments).
//! - Each later ask is one generation of `offspring` children, bred until there are
//!   enough or 100 rounds have passed: `ceil(left / 2)` matings, each of two parents
//!   chosen by two binary tournaments among entrants drawn from random permutations of
//!   the population; crossed by SBX with probability `crossover_prob` (two children,
//!   the first children of all matings before the second ones), each child mutated by
//!   PM with probability `mutation_prob`; a child equal (Euclidean distance `<= 1e-16`)
//!   to an earlier child, a member or a kept child is dropped; the surplus is cut.
//!   A generation that breeds no child leaves the batch empty: the run ends, as pymoo
//!   terminates.
//! - Told, the population and the children are merged (population first) and
//!   `pop_size` of them survive by the algorithm's [`Survival`].
//!
//! # Constraints: constraint domination (pymoo's semantics)
//! A point's violation is the sum of its positive constraint values
//! ([`optbench_core::form::violation`], pymoo's default `CV`); it is feasible when that
//! is 0. Tournaments: when either entrant is infeasible, the smaller violation wins
//! (ties at random); two feasible entrants compare by Pareto dominance, then by the
//! algorithm's tie rule. Survival (pymoo's `Survival.do` with `filter_infeasible`): the
//! feasible points are sorted and cut by the algorithm's rule, and the places left go
//! to the infeasible points in increasing violation. This is Deb's constraint
//! domination ([`sort::constrained_dominance`]): feasible beats infeasible, of two
//! infeasible points the less violating one.
//!
//! # Integer variables
//! As pymoo solves integer problems (`IntegerRandomSampling`, `SBX` and `PM` with
//! `RoundingRepair`): integer variables are sampled uniformly among the integers of
//! their bounds, and rounded to the nearest integer (ties to even, NumPy's `around`)
//! after SBX and again after PM; continuous variables of the same problem are left as
//! they are. Every asked value of an integer variable is integral and in its bounds.
//! Categorical variables are not served (SBX and PM assume an order).
//!
//! # Randomness
//! The random stream is the framework's (ChaCha8), so the points differ from pymoo's
//! for equal seeds while every operator draws from the same distribution; the order of
//! the draws follows the operators, not NumPy's vectorised order.

pub mod hypervolume;
mod params;
mod run;
pub mod sort;
pub mod variation;

pub use params::GeneticParams;
pub use run::GeneticRun;

use optbench_core::limits::{StateSize, f64_bytes};
use optbench_core::{Bounds, Capabilities, Optimizer, Result, Rng, Search};

/// How the survivors of a generation are chosen (the one difference between the two
/// algorithms of this module).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Survival {
    /// NSGA-II: whole fronts in order, the last one cut to its largest crowding
    /// distances (ties at random); tournaments break Pareto ties by crowding distance.
    RankAndCrowding,
    /// SMS-EMOA: whole fronts in order, the last one cut by removing its least exact
    /// hypervolume contributor one at a time; tournaments break Pareto ties at random.
    LeastContribution,
}

impl Survival {
    /// The children a generation breeds by default: NSGA-II `pop_size`, SMS-EMOA 1.
    pub fn offspring(self, pop_size: usize) -> usize {
        match self {
            Survival::RankAndCrowding => pop_size,
            Survival::LeastContribution => 1,
        }
    }
}

/// A checked genetic algorithm of this module: its parameters and its survival.
#[derive(Debug, Clone)]
pub struct Genetic {
    params: GeneticParams,
    survival: Survival,
}

impl Genetic {
    /// Checks `params` and builds the algorithm.
    ///
    /// # Errors
    /// A parameter out of its range ([`GeneticParams::check`]).
    pub fn new(params: GeneticParams, survival: Survival) -> Result<Self> {
        params.check()?;
        Ok(Genetic { params, survival })
    }

    /// The checked parameters.
    pub fn params(&self) -> &GeneticParams {
        &self.params
    }

    /// Begins a run; as [`Optimizer::start`] with the concrete run type.
    pub fn run(&self, bounds: &Bounds) -> GeneticRun {
        GeneticRun::new(&self.params, self.survival, bounds)
    }

    /// The children a generation breeds.
    fn offspring(&self) -> usize {
        self.params
            .offspring
            .unwrap_or(self.survival.offspring(self.params.pop_size))
    }
}

impl Optimizer for Genetic {
    fn id(&self) -> &str {
        match self.survival {
            Survival::RankAndCrowding => "nsga2",
            Survival::LeastContribution => "sms_emoa",
        }
    }

    fn capabilities(&self) -> Capabilities {
        Capabilities {
            integer: true,
            constraints: true,
            objectives: match self.survival {
                Survival::RankAndCrowding => usize::MAX,
                // The exact contributions are those of two objectives.
                Survival::LeastContribution => 2,
            },
            ..Capabilities::default()
        }
    }

    fn start(&self, bounds: &Bounds, _rng: &mut Rng) -> Box<dyn Search> {
        Box::new(self.run(bounds))
    }

    fn state_size(&self, dim: usize) -> Option<StateSize> {
        let (n, off) = (self.params.pop_size, self.offspring());
        // The population, the children bred (twice those kept at most), the merged
        // population and the batch; the pairwise dominance of the merged population.
        let rows = n.saturating_mul(2).saturating_add(off.saturating_mul(4));
        let merged = n.saturating_add(off);
        Some(StateSize {
            what: format!(
                "{}: a population of {n} and {off} children of dimension {dim}",
                self.id()
            ),
            bytes: f64_bytes(&[rows, dim.max(1)]).saturating_add(f64_bytes(&[merged, merged]) / 8),
        })
    }
}
