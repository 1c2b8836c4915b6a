//! CMA-ES with margin for integer variables (R. Hamano, S. Saito, M. Nomura and S.
//! Shirakawa, GECCO 2022, arXiv:2205.13482), as the `cmaes` package's `CMAwM` (0.13.1):
//! the CMA-ES of [`crate::cmaes`] whose integer variables are evaluated at the integer
//! nearest to `m_j + A_j (x_j - m_j)` while the update sees the continuous `x_j`, and
//! whose mean and `A_j` are corrected after every update so that the probability of
//! leaving the mean's integer stays at least `margin / 2` on each side (see
//! `cmaes/margin.rs` for the rule, line by line `CMAwM.tell`).
//!
//! # Why a registry id of its own
//! `cmaes` searches integer variables as continuous ones only when the experiment asks
//! for it (`adapt = ["relax"]` on bbob-mixint, whose problems round by themselves), as a
//! baseline; `cmawm` serves integer variables (its capabilities say so) and is what a
//! user of the `cmaes` package's `CMAwM` runs. Both read constraints through pycma's
//! augmented Lagrangian.
//!
//! # The defaults: the `cmaes` package's
//! `margin = 1 / (n lambda)`, `lambda = 4 + floor(3 ln n)`, active weights, and the
//! tutorial's learning rates (which `cmaes`'s `CMA` uses too). Differences from
//! `CMAwM`, as in [`crate::cmaes`]: the start is a uniform point of the box with
//! `sigma0 = 0.3` of each variable's width (`CMAwM` is given a mean and `sigma`); the
//! termination criteria are pycma's ([`crate::cmaes::Termination`]), and IPOP restarts
//! are an option. As in `CMAwM` (and unlike `cmaes`, which uses pycma's transform), a
//! candidate whose continuous coordinates leave their bounds is resampled, up to 100
//! samples, and then clipped, the update seeing the clipped point; on a problem without
//! integer variables `cmawm` is `cmaes`, transform included.
//!
//! ```
//! use optbench_core::{Batch, Bounds, Domain, Optimizer, Rng};
//! use optbench_optimizers::cmawm::CmawmParams;
//! use rand::SeedableRng;
//!
//! let cma = CmawmParams::default().check().unwrap();
//! assert!(cma.capabilities().integer);
//! let bounds = Bounds::new(vec![0.0, -5.0], vec![7.0, 5.0])?
//!     .with_domains(vec![Domain::Integer, Domain::Continuous])?;
//! let mut rng = Rng::seed_from_u64(1);
//! let mut search = cma.start(&bounds, &mut rng);
//! let mut batch = Batch::new(2);
//! search.ask(&mut rng, &mut batch);
//! assert!(batch.rows().all(|x| bounds.inadmissible(x).is_none() && bounds.contains(x)));
//! # Ok::<(), optbench_core::Error>(())
//! ```

use crate::cmaes::{Cmaes, CmaesParams, Restarts};
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// Parameters of CMA-ES with margin; every other setting is [`CmaesParams`]'s default.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CmawmParams {
    /// The margin `alpha`, in `(0, 1/2)`: the least probability, `alpha / 2` on each
    /// side, that an integer variable leaves the mean's integer. Absent means
    /// `1 / (n lambda)` (the `cmaes` package's default). Default absent.
    pub margin: Option<f64>,
    /// Population size lambda (>= 2); absent means `4 + floor(3 ln n)`. Default absent.
    pub popsize: Option<usize>,
    /// Initial step size as a fraction of each variable's width (> 0). Default 0.3.
    pub sigma0: f64,
    /// Restart strategy (`none` or `ipop`, as `cmaes`'s). Default `none`.
    pub restarts: Restarts,
    /// Asks before the search stops by itself; absent runs until the budget.
    pub max_iter: Option<u64>,
}

impl Default for CmawmParams {
    fn default() -> Self {
        let c = CmaesParams::default();
        CmawmParams {
            margin: None,
            popsize: c.popsize,
            sigma0: c.sigma0,
            restarts: c.restarts,
            max_iter: c.max_iter,
        }
    }
}

impl CmawmParams {
    /// Checks every invariant (the CMA-ES ones as [`CmaesParams::check`]); the error
    /// names the first offending parameter.
    pub fn check(self) -> Result<Cmaes> {
        if let Some(a) = self.margin
            && !(a > 0.0 && a < 0.5)
        {
            return Err(Error::param(
                "margin",
                a,
                "a number in (0, 0.5), or absent for 1 / (n lambda)",
            ));
        }
        let cmaes = CmaesParams {
            popsize: self.popsize,
            sigma0: self.sigma0,
            restarts: self.restarts,
            max_iter: self.max_iter,
            ..CmaesParams::default()
        }
        .check()?;
        Ok(cmaes.with_margin(self.margin))
    }
}

impl crate::builtin::Builtin for CmawmParams {
    type Optimizer = Cmaes;
    const ID: &'static str = "cmawm";
    const SUMMARY: &'static str =
        "CMA-ES with margin for integer variables, the `cmaes` package's CMAwM (Hamano et al. 2022)";

    fn presets() -> Vec<(&'static str, Self)> {
        vec![(
            "ipop",
            CmawmParams {
                restarts: Restarts::Ipop,
                ..CmawmParams::default()
            },
        )]
    }

    fn build(self) -> Result<Cmaes> {
        self.check()
    }
}
