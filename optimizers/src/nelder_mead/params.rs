//! The parameters of Nelder-Mead, their presets and their checks.

use super::NelderMead;
use optbench_core::{Error, Result};
use serde::{Deserialize, Serialize};

/// Parameters of Nelder-Mead. The defaults are SciPy's `minimize(method="Nelder-Mead")`
/// with `adaptive=True` (`scipy/optimize/_optimize.py`, `_minimize_neldermead`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NelderMeadParams {
    /// Coefficients of Gao and Han (2012) on `n` variables: reflection 1, expansion
    /// `1 + 2/n`, contraction `0.75 - 1/(2n)`, shrink `1 - 1/n`; `false` gives Nelder and
    /// Mead's 1, 2, 1/2, 1/2. Default `true`.
    pub adaptive: bool,
    /// Convergence in x: every vertex within `xatol` (max norm) of the best. >= 0.
    /// Default 1e-4 (SciPy).
    pub xatol: f64,
    /// Convergence in f: every vertex's value within `fatol` of the best's. >= 0.
    /// Default 1e-4 (SciPy).
    pub fatol: f64,
    /// Relative step of the initial simplex: vertex `k` moves `x0_k` to
    /// `(1 + nonzdelt) x0_k`. > 0. Default 0.05 (SciPy).
    pub nonzdelt: f64,
    /// Absolute step of the initial simplex where `x0_k = 0`. > 0. Default 0.00025 (SciPy).
    pub zdelt: f64,
}

impl Default for NelderMeadParams {
    fn default() -> Self {
        NelderMeadParams {
            adaptive: true,
            xatol: 1e-4,
            fatol: 1e-4,
            nonzdelt: 0.05,
            zdelt: 0.00025,
        }
    }
}

impl NelderMeadParams {
    /// Preset `classic`: Nelder and Mead's (1965) fixed coefficients 1, 2, 1/2, 1/2
    /// (SciPy's `adaptive=False`, its default).
    pub fn classic() -> Self {
        NelderMeadParams {
            adaptive: false,
            ..NelderMeadParams::default()
        }
    }

    /// The coefficients `(rho, chi, psi, sigma)` on `n` variables.
    pub fn coefficients(&self, n: usize) -> (f64, f64, f64, f64) {
        if self.adaptive {
            let n = n as f64;
            (1.0, 1.0 + 2.0 / n, 0.75 - 1.0 / (2.0 * n), 1.0 - 1.0 / n)
        } else {
            (1.0, 2.0, 0.5, 0.5)
        }
    }

    /// Checks every invariant; the error names the first offending parameter.
    pub fn check(self) -> Result<NelderMead> {
        for (key, v) in [("xatol", self.xatol), ("fatol", self.fatol)] {
            if !(v >= 0.0 && v.is_finite()) {
                return Err(Error::param(key, v, "a finite number >= 0"));
            }
        }
        for (key, v) in [("nonzdelt", self.nonzdelt), ("zdelt", self.zdelt)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(Error::param(key, v, "a finite number > 0"));
            }
        }
        Ok(NelderMead { params: self })
    }
}

impl crate::builtin::Builtin for NelderMeadParams {
    type Optimizer = NelderMead;
    const ID: &'static str = "nelder_mead";
    const SUMMARY: &'static str = "Nelder-Mead simplex, SciPy's with adaptive coefficients, clipping and restarts";

    fn presets() -> Vec<(&'static str, Self)> {
        vec![
            ("classic", Self::classic()),
        ]
    }

    fn build(self) -> Result<NelderMead> {
        self.check()
    }
}
