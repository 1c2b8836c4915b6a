//! Differential evolution (R. Storn and K. Price, "Differential Evolution - A Simple and
//! Efficient Heuristic for Global Optimization over Continuous Spaces", J. Global Optim.
//! 11 (1997) 341-359), with SciPy's `differential_evolution` as the default
//! (`scipy/optimize/_differentialevolution.py`, `DifferentialEvolutionSolver`).
//!
//! # The default: SciPy's
//! Strategy `best1bin`, `NP = 15 × dim` members, `F` dithered uniformly in `[0.5, 1)` once
//! per generation, `CR = 0.7`, a Latin hypercube initial population, every trial
//! coordinate outside the bounds replaced by a uniform draw inside them
//! (`_ensure_constraint`), updating "immediate", and the best member kept in slot 0
//! (`_promote_lowest_energy`). As in SciPy, the population lives in unit coordinates
//! `t in [0, 1]` and a point is `lower + t (upper - lower)`.
//!
//! # What one ask is
//! - Ask 1 is the initial population (`NP` points).
//! - Updating `immediate` (the default): each later ask is **one trial**, for target
//!   `0, 1, ..., NP - 1`, then again from 0. Immediate updating means trial `i + 1` is
//!   built from the population that already holds trial `i` if it won, and from the new
//!   best if it beat the best: it cannot be proposed before `f(trial i)` is known. One
//!   trial per ask is therefore the only way to keep SciPy's sequential semantics
//!   exactly; it costs no allocation and one evaluation per iteration. A generation is
//!   `NP` asks; the iteration views count trials.
//! - Updating `deferred`: each later ask is **one generation** of `NP` trials, all built
//!   from the generation's start population, selected together when told.
//!
//! # Choices SciPy's code or the paper leaves open, and deviations
//! - No polishing (L-BFGS-B at the end): a fixed budget has no room for it.
//! - No convergence test (SciPy's `tol = 0.01` on the spread of the population's values)
//!   and no generation limit (SciPy's `maxiter = 1000`): the budget ends the run.
//! - The distinct random members `r0..r4` (never the target) are drawn by rejection:
//!   uniform over ordered tuples, as SciPy's shuffle-and-take, with fewer draws.
//! - The forced crossover coordinate is drawn before the members and the crossover
//!   uniforms, as in SciPy; the random stream is ChaCha8, so values differ from SciPy's
//!   even for equal seeds, while the distributions are the same.
//! - `NP` is at least `samples + 1` for the strategy (6 for `rand2bin`), where SciPy
//!   would fail on a population of 5.
//! - Ties: a trial not worse than its target replaces it (SciPy's `<=`); the best member
//!   is the first minimum.
//! - A point is capped at `upper` against rounding in `lower + t (upper - lower)`.
//!
//! # Integer variables and constraints ([`Optimizer::capabilities`])
//! - An integer variable is SciPy's `integrality`: its unit coordinate spans
//!   `[lower - 1/2, upper + 1/2]` and the point holds the nearest integer, so every
//!   asked value is integral and each integer of the bounds is equally likely. A
//!   categorical variable is not served (DE's differences assume an order).
//! - Constraints by Lampinen's feasibility rules by default, as SciPy's `_accept_trial`
//!   with `NonlinearConstraint`: a feasible trial beats an infeasible target; two
//!   feasible points compare values; an infeasible trial replaces its target only when
//!   none of its constraint violations `max(0, g_i)` exceeds the target's. The best
//!   member (slot 0) is the best feasible one, or without one the least violating (total
//!   violation); an immediate trial that replaced its target is promoted when it passes
//!   the same rule against the best member (SciPy's order). `feasibility = "deb"` (Deb's
//!   feasibility rules) or `"epsilon"` (Takahama and Sakai's ε-level comparison) replace
//!   the rule and the ranking of the best member, from the shared
//!   [`crate::feasibility`]. Unlike
//!   SciPy, every point's objective is evaluated (the framework evaluates a point's
//!   objectives and constraints together), and an infeasible point keeps its objective
//!   value in place of SciPy's `inf`, which no rule reads.

mod params;
mod run;

pub use params::{DeParams, Init, MAX_DE_POPSIZE, Strategy, Updating};
pub use run::DeRun;

use optbench_core::limits::{RunLimits, StateSize, f64_bytes};
use optbench_core::{Bounds, Capabilities, Optimizer, Result, Rng, Search};

/// A checked DE configuration; built by [`DeParams::check`].
///
/// ```
/// use optbench_core::{Batch, Bounds, Optimizer, Rng};
/// use optbench_optimizers::de::DeParams;
/// use rand::SeedableRng;
///
/// let de = DeParams::default().check().unwrap();
/// let bounds = Bounds::uniform(3, 0.0, 1.0).unwrap();
/// let mut rng = Rng::seed_from_u64(1);
/// let mut search = de.start(&bounds, &mut rng);
/// let mut batch = Batch::new(3);
/// search.ask(&mut rng, &mut batch);
/// assert_eq!(batch.len(), 45); // 15 × 3, the initial population
/// ```
#[derive(Debug, Clone)]
pub struct De {
    params: DeParams,
}

impl De {
    /// The bytes one run on `dim` variables holds, 8 bytes a number: three generations of `NP × dim` numbers (the population, the trials, the asked batch).
    /// The bytes [`Optimizer::state_size`] states (checked against the run's memory limit).
    pub fn state_bytes(&self, dim: usize) -> u64 {
        let np = self.params.population(dim);
        // The population, the trials (capacity of a generation) and the asked generation
        // the framework's batch holds; the values of the members and of a generation.
        f64_bytes(&[np, dim])
            .saturating_mul(3)
            .saturating_add(f64_bytes(&[np]).saturating_mul(2))
    }

    /// The checked parameters.
    pub fn params(&self) -> &DeParams {
        &self.params
    }

    /// Begins a run; as [`Optimizer::start`] with the concrete run type. Draws nothing:
    /// the initial population is drawn by the first ask.
    ///
    /// # Panics
    /// When the machine cannot allocate the population (a failed run in the framework,
    /// which starts runs with [`Optimizer::try_start`] and gets the error instead).
    pub fn run(&self, bounds: &Bounds) -> DeRun {
        self.try_run(bounds).unwrap_or_else(|e| panic!("{e}"))
    }

    /// As [`De::run`], with an allocation failure as an error.
    ///
    /// # Errors
    /// [`optbench_core::Error::Allocation`] naming the buffer that did not fit.
    pub fn try_run(&self, bounds: &Bounds) -> Result<DeRun> {
        DeRun::try_new(self.params.clone(), bounds)
    }
}

impl Optimizer for De {
    fn id(&self) -> &str {
        "de"
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            integer: true,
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
                "de: a population of {} points of dimension {dim}",
                self.params.population(dim)
            ),
            bytes: self.state_bytes(dim),
        })
    }

    /// Checks the state against `limits`, then allocates it fallibly ([`De::try_run`]).
    fn try_start(
        &self,
        bounds: &Bounds,
        _rng: &mut Rng,
        limits: &RunLimits,
    ) -> Result<Box<dyn Search>> {
        limits.check(self.state_size(bounds.dim()))?;
        Ok(Box::new(self.try_run(bounds)?))
    }
}
