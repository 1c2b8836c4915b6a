//! The parameters of CMA-ES, their presets and their checks.

use super::Cmaes;
use optbench_core::limits::MAX_POINTS_PER_ASK;
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// What happens when a termination criterion fires ([`super::Termination`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Restarts {
    /// The run ends (the next ask is empty), as pycma without restarts.
    #[default]
    None,
    /// IPOP (Auger and Hansen 2005): restart from a new uniform point in the box with
    /// `sigma0` again and the population multiplied by `incpopsize`, until the budget.
    Ipop,
}

/// Which formulas set the strategy constants (learning rates, damping, `E||N(0, I)||`,
/// the `h_sigma` test). Both share the weights, `mu_eff`, `c_c`, `c_1` (for `lambda >= 6`)
/// and the active weights' scaling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum Constants {
    /// Hansen's tutorial (2016, Table 1): `c_mu = 2 (mu_eff - 2 + 1/mu_eff) / ((n + 2)^2 +
    /// mu_eff)`, `c_sigma = (mu_eff + 2) / (n + mu_eff + 5)`, `d_sigma = 1 + 2 max(0,
    /// sqrt((mu_eff - 1) / (n + 1)) - 1) + c_sigma`, `E||N(0, I)||` by the series `sqrt(n)
    /// (1 - 1/(4n) + 1/(21 n^2))`, `h_sigma` when `||p_sigma|| / sqrt(1 - (1 -
    /// c_sigma)^(2g)) < (1.4 + 2 / (n + 1)) E||N(0, I)||`.
    #[default]
    Tutorial,
    /// pycma 4.6's (`CMAOptions` defaults): `c_mu` with `mu_eff - 2 + 1/mu_eff + 0.25`,
    /// `c_1` times `min(1, lambda / 6)`, `c_sigma = (mu_eff + 2) / (n + mu_eff + 3)`,
    /// `d_sigma = 1 + 2 max(0, d sqrt((mu_eff - 1) / (n + 1)) - 1) + c_sigma` with `d =
    /// max(1, 3 (1 - 2^(-n/9)))`, the exact `E||N(0, I)||` (`sqrt(2) Gamma((n + 1) / 2) /
    /// Gamma(n / 2)`), `h_sigma` when `||p_sigma||^2 / (1 - (1 - c_sigma)^(2g)) / n - 1 <
    /// 1 + 4 / (n + 1)`, and `|Delta ln sigma|` capped at 1. Not taken over: pycma's
    /// mirrored sampling for `lambda < 6` (n = 1 only) and its `1e-5 i` perturbation of
    /// `C_0`'s diagonal.
    Pycma,
}

/// Parameters of CMA-ES. Every default is the tutorial's (Hansen 2016, Table 1) or
/// pycma's; absent sizes are computed from the dimension `n` when a run starts.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CmaesParams {
    /// Population size lambda (>= 2); absent means `4 + floor(3 ln n)`. With IPOP, the
    /// size of the first run. Default absent.
    pub popsize: Option<usize>,
    /// Initial step size as a fraction of the box width (> 0): `sigma0 = sigma0 *
    /// max_j width_j` with the initial covariance `diag((width_j / max width)^2)`, so
    /// every coordinate starts with standard deviation `sigma0 * width_j`. Default 0.3.
    pub sigma0: f64,
    /// Active CMA: the `lambda - mu` worst points enter the rank-mu update with the
    /// tutorial's negative weights (its Table 1, pycma's default `CMA_active`). `false`
    /// gives positive weights only (`w_i = 0` for `i > mu`). Default `true`.
    pub active: bool,
    /// Which formulas set the strategy constants: `tutorial` or `pycma`
    /// ([`Constants`]). Default `tutorial`.
    pub constants: Constants,
    /// Restart strategy. Default `none`.
    pub restarts: Restarts,
    /// IPOP's population factor per restart (> 1; pycma's `incpopsize`). Default 2.
    pub incpopsize: f64,
    /// `tolfun`: stop when the range of this generation's values and of the best values
    /// of the last `10 + ceil(30 n / lambda)` generations are both below it (>= 0).
    /// Default 1e-11 (pycma).
    pub tolfun: f64,
    /// `tolx`: stop when `sigma sqrt(C_ii)` and `sigma |pc_i|` are below it for every
    /// `i` (>= 0). Default 1e-11 (pycma).
    pub tolx: f64,
    /// `tolconditioncov`: stop when the condition number of C exceeds it (> 1).
    /// Default 1e14 (pycma).
    pub tolconditioncov: f64,
    /// Asks (generations, all restarts together) before the search stops by itself;
    /// absent runs until the budget. Default absent.
    pub max_iter: Option<u64>,
}

impl Default for CmaesParams {
    fn default() -> Self {
        CmaesParams {
            popsize: None,
            sigma0: 0.3,
            active: true,
            constants: Constants::Tutorial,
            restarts: Restarts::None,
            incpopsize: 2.0,
            tolfun: 1e-11,
            tolx: 1e-11,
            tolconditioncov: 1e14,
            max_iter: None,
        }
    }
}

impl CmaesParams {
    /// Preset `ipop`: IPOP-CMA-ES (Auger and Hansen 2005, as pycma's `restarts` with
    /// `incpopsize = 2`), the default population doubled at every restart.
    pub fn ipop() -> Self {
        CmaesParams {
            restarts: Restarts::Ipop,
            ..CmaesParams::default()
        }
    }

    /// Checks every invariant; the error names the first offending parameter.
    pub fn check(self) -> Result<Cmaes> {
        if let Some(l) = self.popsize
            && !(2..=MAX_POINTS_PER_ASK).contains(&l)
        {
            return Err(Error::param(
                "popsize",
                l,
                &format!("an integer from 2 to {MAX_POINTS_PER_ASK}, or absent"),
            ));
        }
        if !(self.sigma0.is_finite() && self.sigma0 > 0.0) {
            return Err(Error::param("sigma0", self.sigma0, "a finite number > 0"));
        }
        if !(self.incpopsize.is_finite() && self.incpopsize > 1.0) {
            return Err(Error::param(
                "incpopsize",
                self.incpopsize,
                "a finite number > 1",
            ));
        }
        for (key, v) in [("tolfun", self.tolfun), ("tolx", self.tolx)] {
            if !(v.is_finite() && v >= 0.0) {
                return Err(Error::param(key, v, "a finite number >= 0"));
            }
        }
        if self.tolconditioncov.is_nan() || self.tolconditioncov <= 1.0 {
            return Err(Error::param(
                "tolconditioncov",
                self.tolconditioncov,
                "a number > 1 (inf disables the test)",
            ));
        }
        if self.max_iter == Some(0) {
            return Err(Error::param("max_iter", 0, "an integer >= 1, or absent"));
        }
        Ok(Cmaes {
            params: self,
            margin: None,
        })
    }
}

impl crate::builtin::Builtin for CmaesParams {
    type Optimizer = Cmaes;
    const ID: &'static str = "cmaes";
    const SUMMARY: &'static str = "CMA-ES as in Hansen's tutorial (2016), pycma's bound transform, IPOP as a preset";

    /// `constants` came after the first records of `cmaes`; at `tutorial`
    /// it is not recorded, so those records stay as they were.
    const LATE: &'static [&'static str] = &["constants"];

    fn presets() -> Vec<(&'static str, Self)> {
        vec![("ipop", Self::ipop())]
    }

    fn build(self) -> Result<Cmaes> {
        self.check()
    }
}
