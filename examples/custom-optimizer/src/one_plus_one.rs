//! The (1+1) evolution strategy with the 1/5th success rule (Rechenberg 1973): its
//! parameters, the checked optimiser and one run. Nothing here knows the registry;
//! `main.rs` registers it (and optbench's `tests/registry.rs` includes this very file to
//! register it the in-tree way and run the registry's property tests on it).

use optbench_core::prelude::*;
use serde::{Deserialize, Serialize};

/// Parameters of the (1+1)-ES.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct EsParams {
    /// Initial step size as a fraction of each variable's range. Default 0.1.
    pub sigma0: f64,
}

impl Default for EsParams {
    fn default() -> Self {
        EsParams { sigma0: 0.1 }
    }
}

/// The configured optimiser.
#[derive(Debug)]
pub struct OnePlusOne {
    sigma0: f64,
}

impl EsParams {
    /// Checks the parameters: `sigma0` in (0, 1].
    pub fn check(self) -> Result<OnePlusOne, Error> {
        if !(self.sigma0 > 0.0 && self.sigma0 <= 1.0) {
            return Err(Error::param("sigma0", self.sigma0, "a number in (0, 1]"));
        }
        Ok(OnePlusOne {
            sigma0: self.sigma0,
        })
    }
}

impl Optimizer for OnePlusOne {
    fn id(&self) -> &str {
        "one_plus_one"
    }
    fn start(&self, bounds: &Bounds, rng: &mut Rng) -> Box<dyn Search> {
        let parent = (0..bounds.dim())
            .map(|j| bounds.from_unit(j, rng.random()))
            .collect();
        Box::new(EsRun {
            bounds: bounds.clone(),
            parent,
            parent_f: f64::INFINITY,
            sigma: self.sigma0,
        })
    }
}

/// One run: the parent, its value and the step size.
struct EsRun {
    bounds: Bounds,
    parent: Vec<f64>,
    parent_f: f64,
    sigma: f64,
}

impl Search for EsRun {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        if self.parent_f.is_infinite() {
            batch.push(&self.parent); // evaluate the initial parent first
            return;
        }
        batch.push_with(|j| {
            // Box-Muller normal deviate, scaled to the variable's range.
            let (u1, u2): (f64, f64) = (1.0 - rng.random::<f64>(), rng.random());
            let n = (-2.0 * u1.ln()).sqrt() * (std::f64::consts::TAU * u2).cos();
            self.parent[j] + self.sigma * self.bounds.width(j) * n
        });
        self.bounds.clip(batch.row_mut(0));
    }

    fn tell(&mut self, batch: &Batch, values: &[f64], _: &mut Rng) {
        let success = values[0] < self.parent_f;
        if success {
            self.parent.copy_from_slice(batch.row(0));
            self.parent_f = values[0];
        }
        // 1/5th rule: grow on success, shrink otherwise, stationary at a 1/5 success rate.
        self.sigma *= if success { 1.5 } else { 1.5f64.powf(-0.25) };
    }
}
