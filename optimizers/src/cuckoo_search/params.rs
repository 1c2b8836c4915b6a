//! The parameters of cuckoo search and their checks.

use super::CuckooSearch;
use crate::feasibility::{EpsilonLevel, Feasibility};
use optbench_core::limits::{MAX_POINTS_PER_ASK, count};
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// Parameters of cuckoo search; the defaults are Yang and Deb's (2009) and those of
/// Yang's reference code `cuckoo_search.m`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct CuckooParams {
    /// Number of nests n (>= 2: the discovery step pairs two random nests). Default 25.
    pub nests: usize,
    /// Discovery rate pa in `[0, 1]`: each coordinate of each nest is moved by the
    /// discovery step with probability `1 - pa` (as Yang's code's `K = rand > pa`).
    /// Default 0.25.
    pub pa: f64,
    /// Levy exponent beta of Mantegna's algorithm, in `[0.3, 1.99]` (the range Mantegna
    /// 1994 gives for his method). Default 1.5.
    pub beta: f64,
    /// Step scale alpha of the Levy flight `alpha L (x - best)` (> 0). Default 0.01.
    pub alpha: f64,
    /// Asks before the search stops by itself (the initial nests are ask 1, then two asks
    /// per generation); absent runs until the budget. Default absent.
    pub max_iter: Option<u64>,
    /// How two points compare on a problem with constraints ([`crate::feasibility`]):
    /// `deb` (Deb's feasibility rules, the default), `epsilon` (the ε-level comparison)
    /// or `lampinen`.
    pub feasibility: Feasibility,
    /// The ε-level control of `feasibility = "epsilon"`.
    pub epsilon: EpsilonLevel,
}

impl Default for CuckooParams {
    fn default() -> Self {
        CuckooParams {
            nests: 25,
            pa: 0.25,
            beta: 1.5,
            alpha: 0.01,
            max_iter: None,
            feasibility: Feasibility::Deb,
            epsilon: EpsilonLevel::default(),
        }
    }
}

impl CuckooParams {
    /// Checks every invariant; the error names the first offending parameter.
    pub fn check(self) -> Result<CuckooSearch> {
        count("nests", self.nests, 2, MAX_POINTS_PER_ASK)?;
        if !(0.0..=1.0).contains(&self.pa) {
            return Err(Error::param("pa", self.pa, "a number in [0, 1]"));
        }
        if !(0.3..=1.99).contains(&self.beta) {
            return Err(Error::param("beta", self.beta, "a number in [0.3, 1.99]"));
        }
        if !(self.alpha.is_finite() && self.alpha > 0.0) {
            return Err(Error::param("alpha", self.alpha, "a finite number > 0"));
        }
        if self.max_iter == Some(0) {
            return Err(Error::param("max_iter", 0, "an integer >= 1, or absent"));
        }
        self.epsilon.check()?;
        Ok(CuckooSearch { params: self })
    }
}

impl crate::builtin::Builtin for CuckooParams {
    type Optimizer = CuckooSearch;
    const ID: &'static str = "cuckoo_search";
    const SUMMARY: &'static str = "Yang and Deb's cuckoo search (2009), Levy flights by Mantegna";
    const LATE: &'static [&'static str] = crate::feasibility::PARAMETERS;

    fn build(self) -> Result<CuckooSearch> {
        self.check()
    }
}
