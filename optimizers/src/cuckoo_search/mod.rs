//! Cuckoo search (X.-S. Yang and S. Deb, "Cuckoo Search via Levy Flights", World
//! Congress on Nature & Biologically Inspired Computing, 2009, pp. 210-214), following
//! Yang's reference MATLAB code `cuckoo_search.m` (2010, MathWorks File Exchange 29809)
//! where the paper leaves a step open. Not to be confused with Rajabioun's Cuckoo
//! Optimization Algorithm ([`crate::coa`]).
//!
//! # The algorithm
//! 25 nests uniform in the box. One generation of Yang's loop is two steps, each
//! evaluating every nest's candidate and keeping it when it is no worse (`<=`):
//! 1. Levy flights (`get_cuckoos`): `x + alpha (u / |v|^(1/beta)) (x - best) r` with
//!    Mantegna's `u ~ N(0, sigma_u^2)`, `v ~ N(0, 1)` (beta = 1.5, sigma_u = 0.6966),
//!    `alpha = 0.01` and, as in Yang's code, one more factor `r ~ N(0, 1)`, all drawn
//!    per coordinate.
//! 2. Discovery (`empty_nests`): `x_i + U (x_P(i) - x_Q(i)) K_i`, where P and Q are
//!    random permutations of the nests, U one uniform draw per step, and `K_ij = 1`
//!    with probability `1 - pa` (Yang's code `K = rand > pa`: a fraction pa of the
//!    coordinates stays, where the paper's text abandons a fraction pa of nests).
//!
//! The best nest is updated after step 2 only (Yang's code), when a value is strictly
//! below it. Bounds: every candidate is clipped to the box (Yang's `simplebounds`).
//!
//! # One iteration = one ask
//! Ask 1 is the initial 25 nests; then asks alternate between step 1 and step 2, so
//! Yang and Deb's generation (2 x 25 evaluations) is two asks. A candidate equal to its
//! nest (the best nest's Levy flight has length 0; a discovery move can be 0) has a known
//! value and is not asked: step 1 asks 24 points, step 2 usually 25, so a generation
//! costs about 49 evaluations where Yang's code spends 50. `max_iter` counts asks.
//!
//! # Constraints ([`Optimizer::capabilities`])
//! - Integer and categorical variables are not served: rounding the candidates was tried
//!   and stalls (Levy steps `0.01 (x - best)` round to no move, and the discovery step
//!   dies once the nests agree: 3 integers in 0..=5 were not solved in 1,500
//!   evaluations), so bbob-mixint runs it only with `adapt = ["relax"]`.
//! - Constraints by Deb's feasibility rules (the default; `feasibility = "epsilon"`:
//!   the ε-level comparison, see [`crate::feasibility`]): a candidate replaces its nest
//!   when the rule lets it (ties to the candidate, as Yang's `<=`), and the best nest is
//!   the nest ranked first (feasible before infeasible, infeasible by total violation),
//!   updated when one ranks strictly before it.
//!
//! ```
//! use optbench_core::{Batch, Bounds, Optimizer, Rng};
//! use optbench_optimizers::cuckoo_search::CuckooParams;
//! use rand::SeedableRng;
//!
//! let cs = CuckooParams::default().check().unwrap();
//! let bounds = Bounds::uniform(5, -5.0, 5.0).unwrap();
//! let mut rng = Rng::seed_from_u64(1);
//! let mut search = cs.start(&bounds, &mut rng);
//! let mut batch = Batch::new(5);
//! search.ask(&mut rng, &mut batch);
//! assert_eq!(batch.len(), 25);
//! ```

mod levy;
mod params;
mod run;

pub use params::CuckooParams;
pub use run::CuckooRun;

use optbench_core::limits::{StateSize, f64_bytes};
use optbench_core::{Bounds, Capabilities, Optimizer, Rng, Search};

/// A checked cuckoo search configuration; built by [`CuckooParams::check`].
#[derive(Debug, Clone)]
pub struct CuckooSearch {
    params: CuckooParams,
}

impl CuckooSearch {
    /// The bytes one run on `dim` variables holds, 8 bytes a number: three `nests × dim` arrays (the nests, the candidates, the asked batch).
    /// The bytes [`Optimizer::state_size`] states (checked against the run's memory limit).
    pub fn state_bytes(&self, dim: usize) -> u64 {
        let n = self.params.nests;
        // The nests, the candidates and the asked batch.
        f64_bytes(&[n, dim])
            .saturating_mul(3)
            .saturating_add(f64_bytes(&[n]).saturating_mul(2))
    }

    /// The checked parameters.
    pub fn params(&self) -> &CuckooParams {
        &self.params
    }

    /// Begins a run; as [`Optimizer::start`] with the concrete run type. Draws nothing:
    /// the initial nests are drawn by the first ask.
    pub fn run(&self, bounds: &Bounds) -> CuckooRun {
        CuckooRun::new(self.params.clone(), bounds)
    }
}

impl Optimizer for CuckooSearch {
    fn id(&self) -> &str {
        "cuckoo_search"
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities {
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
                "cuckoo_search: {} nests of dimension {dim}",
                self.params.nests
            ),
            bytes: self.state_bytes(dim),
        })
    }
}
