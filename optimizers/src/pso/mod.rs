//! Standard Particle Swarm Optimisation 2011 (SPSO 2011: M. Clerc, "Standard Particle
//! Swarm Optimisation", technical report, 2012; M. Zambrano-Bigiarini, M. Clerc and R.
//! Rojas, "Standard Particle Swarm Optimisation 2011 at CEC-2013: A baseline for future
//! PSO improvements", IEEE CEC 2013, 2337-2344).
//!
//! # The algorithm
//! - Swarm of `S = 40`; `w = 1/(2 ln 2)`, `c1 = c2 = c = 0.5 + ln 2`.
//! - Initialisation: `x ~ U(lower, upper)`, `v ~ U(lower - x, upper - x)` per coordinate;
//!   each particle's previous best is its first position.
//! - Adaptive random topology: at the start and after every iteration in which the
//!   swarm's best value did not improve, each particle informs itself and `K = 3`
//!   particles drawn uniformly with replacement.
//! - Move (rotation invariant): `p' = x + c U ⊗ (p - x)`, `l' = x + c U ⊗ (l - x)` with
//!   `U` uniform in `[0, 1)` per coordinate, `p` the particle's and `l` its best
//!   informant's previous best; `G = (x + p' + l') / 3`, or `(x + p') / 2` when the
//!   particle is its own best informant; `x'` uniform (in volume) in the hypersphere of
//!   centre `G` and radius `|G - x|`; `v ← w v + x' - x`; `x ← x + v`.
//! - Confinement (SPSO 2011's): a coordinate that leaves the box is set to the bound it
//!   crossed and its velocity multiplied by `-0.5`.
//! - A previous best is replaced only by a strictly better value.
//!
//! # What one ask is
//! Ask 1 is the initial swarm (`S` points). With synchronous updating (the default)
//! every later ask is one iteration: all `S` particles moved from the iteration's start
//! state, then told (`S` evaluations per iteration). With asynchronous updating
//! ([`PsoUpdating::Asynchronous`], preset `pso@async`) every later ask is one particle,
//! in a fresh random order each iteration, and its previous best is visible to the
//! particles that move after it (the loop of Clerc's C code); an iteration is then `S`
//! asks.
//!
//! # Choices the sources leave open
//! - Synchronous updating by default: a batch per ask, the natural unit of the ask/tell
//!   protocol ("one ask is one generation"); the particle-by-particle loop is the
//!   option above.
//! - The topology test ("did the swarm's best improve?") runs once per iteration in
//!   both modes.
//! - Ties among informants keep the particle itself, then the lowest index.
//! - The hypersphere direction comes from standard normals by Box-Muller, the radius
//!   from `r U^(1/n)`.
//! - No iteration limit and no restart: the budget ends the run.
//!
//! # Integer variables and constraints ([`Optimizer::capabilities`])
//! - An integer variable's position is rounded to the nearest integer after each move
//!   and its confinement (halves away from zero), as Laskari, Parsopoulos and Vrahatis
//!   round particles ("Particle swarm optimization for integer programming", IEEE CEC
//!   2002); velocities stay real, and the initial position draws each integer of the
//!   bounds with equal probability. Every point asked, every previous best, is integral
//!   there. A categorical variable is not served (the moves assume an order).
//! - Constraints by Deb's feasibility rules (the default; `feasibility = "epsilon"`:
//!   the ε-level comparison, see [`crate::feasibility`]): a particle's previous best is
//!   replaced by a point that ranks strictly before it (feasible before infeasible,
//!   infeasible by total violation), the best informant and the swarm's best are the
//!   first ranked first, and "the swarm's best improved" is ranked the same way.

mod params;
mod run;

pub use params::{PsoParams, PsoUpdating};
pub use run::PsoRun;

use optbench_core::limits::{StateSize, f64_bytes};
use optbench_core::{Bounds, Capabilities, Optimizer, Rng, Search};

/// A checked SPSO 2011 configuration; built by [`PsoParams::check`].
///
/// ```
/// use optbench_core::{Batch, Bounds, Optimizer, Rng};
/// use optbench_optimizers::pso::PsoParams;
/// use rand::SeedableRng;
///
/// let pso = PsoParams::default().check().unwrap();
/// let bounds = Bounds::uniform(3, 0.0, 1.0).unwrap();
/// let mut rng = Rng::seed_from_u64(1);
/// let mut search = pso.start(&bounds, &mut rng);
/// let mut batch = Batch::new(3);
/// search.ask(&mut rng, &mut batch);
/// assert_eq!(batch.len(), 40);
/// ```
#[derive(Debug, Clone)]
pub struct Pso {
    params: PsoParams,
}

impl Pso {
    /// The bytes one run on `dim` variables holds, 8 bytes a number: four `swarm × dim` arrays (positions, velocities, personal bests, the asked batch) and the `swarm × swarm` links.
    /// The bytes [`Optimizer::state_size`] states (checked against the run's memory limit).
    pub fn state_bytes(&self, dim: usize) -> u64 {
        let s = self.params.swarm;
        // Positions, velocities, personal bests and the asked batch; the `S × S` links
        // (one byte each).
        f64_bytes(&[s, dim])
            .saturating_mul(4)
            .saturating_add(f64_bytes(&[s, s]) / 8)
            .saturating_add(f64_bytes(&[s]))
    }

    /// The checked parameters.
    pub fn params(&self) -> &PsoParams {
        &self.params
    }

    /// Begins a run; as [`Optimizer::start`] with the concrete run type. Draws nothing:
    /// the initial swarm is drawn by the first ask.
    pub fn run(&self, bounds: &Bounds) -> PsoRun {
        PsoRun::new(self.params.clone(), bounds)
    }
}

impl Optimizer for Pso {
    fn id(&self) -> &str {
        "pso"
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
                "pso: a swarm of {} particles of dimension {dim}",
                self.params.swarm
            ),
            bytes: self.state_bytes(dim),
        })
    }
}
