//! Nelder-Mead simplex search as SciPy implements it (`scipy/optimize/_optimize.py`,
//! `_minimize_neldermead`), with the adaptive coefficients of F. Gao and L. Han
//! ("Implementing the Nelder-Mead simplex algorithm with adaptive parameters", Comput.
//! Optim. Appl. 51 (2012) 259-277) by default, SciPy's bound handling (every proposed
//! point clipped to the box), and restarts from a fresh simplex when SciPy's convergence
//! test holds before the budget is spent.
//!
//! # What one ask is
//! Each ask is one request of SciPy's loop, so the sequential logic is kept exactly:
//! - a simplex: the `n + 1` vertices of the initial simplex (the first ask and every
//!   restart);
//! - one point: the reflection, then if needed the expansion or the (outside or inside)
//!   contraction;
//! - a shrink: the `n` vertices other than the best.
//!
//! One SciPy iteration is therefore one to three asks (one to `n + 2` evaluations); the
//! iteration views count asks.
//!
//! # Choices SciPy leaves open or that a budgeted run needs
//! - `x0` (which SciPy takes from the caller) is uniform in the box, for the first start
//!   and for every restart; a restart forgets the previous simplex (the framework keeps
//!   the best point seen).
//! - The convergence test is SciPy's (`xatol`, `fatol`, both absolute), checked before
//!   every reflection; SciPy's iteration and evaluation limits (`200 n` each) are not
//!   applied: the budget ends the run.
//! - Sorting is stable (SciPy's `argsort` leaves the order of ties unspecified).
//! - Infinite values are kept and sort last; the convergence test then fails, as in SciPy.

mod params;
mod run;

pub use params::NelderMeadParams;
pub use run::NelderMeadRun;

use optbench_core::limits::{StateSize, f64_bytes};
use optbench_core::{Bounds, Optimizer, Rng, Search};

/// A checked Nelder-Mead configuration; built by [`NelderMeadParams::check`].
///
/// ```
/// use optbench_core::{Batch, Bounds, Optimizer, Rng};
/// use optbench_optimizers::nelder_mead::NelderMeadParams;
/// use rand::SeedableRng;
///
/// let nm = NelderMeadParams::default().check().unwrap();
/// let bounds = Bounds::uniform(3, 0.0, 1.0).unwrap();
/// let mut rng = Rng::seed_from_u64(1);
/// let mut search = nm.start(&bounds, &mut rng);
/// let mut batch = Batch::new(3);
/// search.ask(&mut rng, &mut batch);
/// assert_eq!(batch.len(), 4); // the initial simplex
/// ```
#[derive(Debug, Clone)]
pub struct NelderMead {
    params: NelderMeadParams,
}

impl NelderMead {
    /// The bytes one run on `dim` variables holds, 8 bytes a number: two `(dim + 1) × dim` arrays (the simplex and the asked batch).
    /// The bytes [`Optimizer::state_size`] states (checked against the run's memory limit).
    pub fn state_bytes(&self, dim: usize) -> u64 {
        // The simplex and the asked batch (a shrink asks `dim` points): `(dim + 1) × dim`
        // numbers each.
        f64_bytes(&[dim.saturating_add(1), dim]).saturating_mul(2)
    }

    /// The checked parameters.
    pub fn params(&self) -> &NelderMeadParams {
        &self.params
    }

    /// Begins a run; as [`Optimizer::start`] with the concrete run type. Draws nothing:
    /// the first simplex is drawn by the first ask.
    pub fn run(&self, bounds: &Bounds) -> NelderMeadRun {
        NelderMeadRun::new(self.params.clone(), bounds)
    }
}

impl Optimizer for NelderMead {
    fn id(&self) -> &str {
        "nelder_mead"
    }
    fn start(&self, bounds: &Bounds, _rng: &mut Rng) -> Box<dyn Search> {
        Box::new(self.run(bounds))
    }

    fn state_size(&self, dim: usize) -> Option<StateSize> {
        Some(StateSize {
            what: format!(
                "nelder_mead: a simplex of {} points of dimension {dim}",
                dim.saturating_add(1)
            ),
            bytes: self.state_bytes(dim),
        })
    }
}
