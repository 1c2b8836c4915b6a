//! CMA-ES, the covariance matrix adaptation evolution strategy, as in Hansen's tutorial
//! (N. Hansen, "The CMA Evolution Strategy: A Tutorial", arXiv:1604.00772, 2016), with
//! IPOP restarts as an option (A. Auger and N. Hansen, "A Restart CMA Evolution Strategy
//! With Increasing Population Size", CEC 2005). The reference implementation is pycma
//! (<https://github.com/CMA-ES/pycma>), whose defaults decide what the tutorial leaves
//! open.
//!
//! # The algorithm
//! Every strategy parameter is the tutorial's Table 1 (appendix A): `lambda = 4 +
//! floor(3 ln n)`, `mu = floor(lambda / 2)`, log weights `ln((lambda + 1) / 2) - ln i`,
//! cumulative step-size adaptation (`c_sigma`, `d_sigma`), rank-one (`c_1`, `c_c`) and
//! rank-mu (`c_mu`) updates with `alpha_cov = 2`, the `h_sigma` stall of `p_c`, and
//! `c_m = 1`. **Active CMA is on by default** (`active = true`): the tutorial's Table 1
//! gives the `lambda - mu` worst points negative weights (its eq. 53, scaled by
//! `n / ||C^(-1/2) y||^2`, eq. 46), as pycma does by default (`CMA_active`); `active =
//! false` gives the positive-weights-only variant. pycma itself differs from the
//! tutorial in small details (its `c_mu` adds 0.25 to `mu_eff - 2 + 1/mu_eff`, its
//! `c_sigma` and `d_sigma` formulas, a cap of 1 on `|Delta ln sigma|`); the tutorial's
//! formulas are the default, and `constants = "pycma"` takes pycma 4.6's
//! ([`Constants::Pycma`], unit-tested against pycma's values). Neither set is better
//! across the bbob functions measured against pycma's own loop, constrained or not
//! (`experiments/side_by_side/RESULTS.md`, section 2): the medians of both are within
//! about 1.2x of pycma's there, so the default stays the tutorial's and earlier records
//! stay as they were. On the ellipsoids with constraints in 10-D pycma's set reaches the
//! last targets in as many runs as pycma, the tutorial's in somewhat fewer: `constants =
//! "pycma"` is the setting for a like-for-like comparison with pycma.
//!
//! The eigendecomposition `C = B D^2 B^T` (nalgebra's `SymmetricEigen`, after
//! symmetrising C) is lazy, as in the tutorial's source code and pycma: it is redone
//! when `max(1, floor(1 / (10 n (c_1 + c_mu))))` generations have passed since the last
//! one (with the default population: every generation up to n of about 150, every 2nd
//! at n = 200, every 4th at n = 500). It runs in `tell` and is the only step that
//! allocates (nalgebra's workspace), besides the amortised growth of the termination
//! histories; an ask allocates nothing once the batch has grown
//! (`tests/steady_alloc.rs`).
//!
//! # Start and bounds
//! The start is a uniform point in the box; `sigma0 = 0.3` of the box width (per
//! coordinate: `sigma = 0.3 max_j w_j` and `C_0 = diag((w_j / max w)^2)`, the same
//! distribution as pycma's `CMA_stds = w`; on a cube, `sigma = 0.3 w` and `C_0 = I`).
//! Bounds are handled as pycma's default `BoundTransform`: the search runs in an
//! unbounded genotype space and every asked point is `T(x)`, `T` the periodic
//! linear-quadratic map onto the box (pycma's `BoxConstraintsLinQuadTransformation`:
//! the identity on `[lb + al, ub - au]` with margins `al = min(w / 2, max(1, |lb|) /
//! 20)`, `au` alike, 95% of `[-5, 5]`; quadratic up to the bounds, mirrored and
//! periodic beyond). **The model update sees the
//! unrepaired genotypes** `x_k = m + sigma B D z_k` ranked by the values of `T(x_k)`,
//! as pycma's `tell` recovers them from its archive; the start point is the inverse
//! image of the uniform draw.
//!
//! # Termination and restarts
//! After every tell the criteria of [`Termination`] are checked (pycma's defaults:
//! `tolfun = 1e-11`, `tolx = 1e-11`, `tolconditioncov = 1e14`, `noeffectaxis`,
//! `noeffectcoord`, `tolfacupx = 1e3`, `tolflatfitness = 1`; stagnation by Hansen's
//! BBOB-2009 rule). pycma's `maxiter`, `tolfunhist`, `tolupsigma` and `tolxstagnation`
//! are not applied: the budget binds. When one fires, `restarts = none` ends the
//! search (the next ask is empty, as pycma without restarts); `restarts = ipop`
//! (preset `cmaes@ipop`) starts a new run from a new uniform point with `sigma0` and
//! the population multiplied by `incpopsize = 2` (floor), as pycma's `restarts` with
//! `incpopsize = 2`, without a limit on the number of restarts other than the
//! population's: a restart whose population would exceed
//! [`MAX_POINTS_PER_ASK`](optbench_core::limits::MAX_POINTS_PER_ASK) or the run's memory
//! limit ends the search instead (the next ask is empty).
//!
//! # Constraints: pycma's augmented Lagrangian ([`Optimizer::capabilities`])
//! On a problem with inequality constraints `g_i(x) <= 0` the generation is ranked by
//! pycma 4.6's `cma.ConstrainedFitnessAL` (its `AugmentedLagrangian` with the default
//! `algorithm = 0`; Atamna et al., FOGA 2017, with pycma's later rules for `mu`):
//! `f + sum_i (lam_i g_i + mu_i g_i^2 / 2)`, `g_i` raised to `-lam_i / mu_i` below it. In
//! pycma's order: the values with the current coefficients, the CMA-ES update, then the
//! coefficients: `set_coefficients` from the generation's interquartile ranges of `f`
//! and `g` until every constraint is initialised, then `lam_i += mu_i g_i / 5` and the
//! `mu_i` change by `2^(+-(1 + ramp) / (20 n))` from the `f` and `g` of the generation's
//! best point by that ranking (`which = 'best'`). Every constant, condition and order is
//! pycma's, line by line (`cmaes/lagrangian.rs`); the state is kept across IPOP
//! restarts, as pycma keeps one `ConstrainedFitnessAL` across `fmin`'s restarts. The
//! runner scores the best feasible value, as pycma's `best_feas` logs it. Without
//! constraints nothing of this runs: `cmaes` is the same, record for record. Integer
//! variables are served by `cmawm` ([`crate::cmawm`], CMA-ES with margin), which shares
//! this implementation.
//!
//! # Memory
//! A run holds `6 n²` numbers for its `n × n` matrices (C, B, `B D`, `C^(-1/2)`, and the
//! copy and eigenvectors of the eigendecomposition) and `3 n lambda` for a generation,
//! 8 bytes each: 4.8 GB in 10,000-D. [`Optimizer::try_start`] checks that against the
//! run's memory limit (2 GiB unless `OPTBENCH_MAX_RUN_MEMORY` raises it, see
//! [`optbench_core::limits::RunLimits`]): in 2 GiB, up to about 6,600 variables.
//!
//! # One iteration = one ask
//! Each ask is one generation of the current run: `lambda` points (10 in 10-D, 8 in
//! 5-D), doubling at every IPOP restart. `max_iter` counts asks across restarts.
//!
//! ```
//! use optbench_core::{Batch, Bounds, Optimizer, Rng};
//! use optbench_optimizers::cmaes::CmaesParams;
//! use rand::SeedableRng;
//!
//! let cma = CmaesParams::default().check().unwrap();
//! let bounds = Bounds::uniform(10, -5.0, 5.0).unwrap();
//! let mut rng = Rng::seed_from_u64(1);
//! let mut search = cma.start(&bounds, &mut rng);
//! let mut batch = Batch::new(10);
//! search.ask(&mut rng, &mut batch);
//! assert_eq!(batch.len(), 10); // 4 + floor(3 ln 10)
//! assert!(batch.rows().all(|x| bounds.contains(x)));
//! ```

mod lagrangian;
mod margin;
mod params;
mod run;
mod stop;
mod strategy;
mod transform;
mod weights;

pub use params::{CmaesParams, Constants, Restarts};
pub use run::CmaesRun;
pub use stop::Termination;

use optbench_core::limits::{RunLimits, StateSize};
use optbench_core::{Bounds, Capabilities, Optimizer, Result, Rng, Search};

/// A checked CMA-ES configuration; built by [`CmaesParams::check`] (id `cmaes`) or
/// [`crate::cmawm::CmawmParams`] (id `cmawm`: with the margin for integer variables).
#[derive(Debug, Clone)]
pub struct Cmaes {
    params: CmaesParams,
    /// CMA-ES with margin: `Some(alpha)`, `Some(None)` for `1 / (n lambda)`.
    margin: Option<Option<f64>>,
}

impl Cmaes {
    /// The bytes one run on `dim` variables holds with its first population (see the
    /// module's "Memory"), 8 bytes a number: what [`Optimizer::try_start`] checks
    /// against the run's memory limit.
    pub fn state_bytes(&self, dim: usize) -> u64 {
        strategy::state_bytes(dim, self.run_popsize(dim))
    }

    /// The population of the first run on `dim` variables: `popsize`, else
    /// `4 + floor(3 ln dim)`.
    fn run_popsize(&self, dim: usize) -> usize {
        self.params
            .popsize
            .unwrap_or(4 + (3.0 * (dim as f64).ln()).floor() as usize)
    }

    /// The checked parameters.
    pub fn params(&self) -> &CmaesParams {
        &self.params
    }

    /// The same configuration as CMA-ES with margin for integer variables (margin
    /// `alpha`, `None`: `1 / (n lambda)`): the optimiser `cmawm`.
    pub(crate) fn with_margin(mut self, alpha: Option<f64>) -> Self {
        self.margin = Some(alpha);
        self
    }

    /// Begins a search; as [`Optimizer::start`] with the concrete run type. Draws
    /// nothing: the start point is drawn by the first ask.
    pub fn run(&self, bounds: &Bounds) -> CmaesRun {
        let run = CmaesRun::new(self.params.clone(), bounds);
        match self.margin {
            Some(alpha) => run.with_margin(alpha),
            None => run,
        }
    }
}

impl Optimizer for Cmaes {
    fn id(&self) -> &str {
        if self.margin.is_some() { "cmawm" } else { "cmaes" }
    }

    /// Constraints by pycma's augmented Lagrangian; integer variables only with the
    /// margin (`cmawm`).
    fn capabilities(&self) -> Capabilities {
        Capabilities {
            integer: self.margin.is_some(),
            constraints: true,
            ..Capabilities::default()
        }
    }
    fn start(&self, bounds: &Bounds, _rng: &mut Rng) -> Box<dyn Search> {
        Box::new(self.run(bounds))
    }

    fn state_size(&self, n: usize) -> Option<StateSize> {
        Some(StateSize {
            what: format!(
                "cmaes: 6 matrices of {n} x {n} and a population of {} points of dimension {n}",
                self.run_popsize(n)
            ),
            bytes: self.state_bytes(n),
        })
    }

    /// Checks [`Optimizer::state_size`] against `limits`, then starts a run that keeps
    /// them (its IPOP restarts stop rather than outgrow them).
    fn try_start(
        &self,
        bounds: &Bounds,
        _rng: &mut Rng,
        limits: &RunLimits,
    ) -> Result<Box<dyn Search>> {
        limits.check(self.state_size(bounds.dim()))?;
        Ok(Box::new(self.run(bounds).within(*limits)))
    }
}
