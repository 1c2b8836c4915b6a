//! Uniform random search: the baseline.

use optbench_core::limits::{MAX_POINTS_PER_ASK, StateSize, count, f64_bytes};
use optbench_core::{Batch, Bounds, Capabilities, Error, Optimizer, Result, Rng, Search};
use rand::Rng as _;
use serde::{Deserialize, Serialize};

/// Parameters of [`RandomSearch`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct RandomParams {
    /// Points per generation (>= 1). Default 100.
    pub batch: usize,
    /// Generations before the search stops by itself; `None` runs until the budget.
    pub max_iter: Option<u64>,
}

impl Default for RandomParams {
    fn default() -> Self {
        RandomParams {
            batch: 100,
            max_iter: None,
        }
    }
}

impl RandomParams {
    /// Preset `paper`: the budget of `ga@paper`, 200 points × 381 generations = 76,200
    /// evaluations (COA.md §10.3: `200 + 400 × 190`).
    pub fn paper() -> Self {
        RandomParams {
            batch: 200,
            max_iter: Some(381),
        }
    }

    /// Preset `coa_paper`: the budget of `coa@paper`, 842 points × 400 iterations =
    /// 336,800 evaluations. 842 is the measured mean number of evaluations per iteration
    /// of `coa@paper` (5 seeds, 400 iterations, 6-D shifted sphere: 839.4 to 844.0; COA.md
    /// §5 reports 844 for the script, which re-evaluates 4 more points per iteration), so
    /// iteration `t` of both has spent about the same budget.
    pub fn coa_paper() -> Self {
        RandomParams {
            batch: 842,
            max_iter: Some(400),
        }
    }

    /// Checks the parameters.
    pub fn check(self) -> Result<RandomSearch> {
        count("batch", self.batch, 1, MAX_POINTS_PER_ASK)?;
        if self.max_iter == Some(0) {
            return Err(Error::param("max_iter", 0, "an integer >= 1, or absent"));
        }
        Ok(RandomSearch { params: self })
    }
}

impl crate::builtin::Builtin for RandomParams {
    type Optimizer = RandomSearch;
    const ID: &'static str = "random";
    const SUMMARY: &'static str = "uniform random search (baseline)";

    fn presets() -> Vec<(&'static str, Self)> {
        vec![
            ("paper", Self::paper()),
            ("coa_paper", Self::coa_paper()),
        ]
    }

    fn build(self) -> Result<RandomSearch> {
        self.check()
    }
}

/// Uniform random search: every generation draws `batch` points independently and
/// uniformly in the bounds (each coordinate `lower + U (upper - lower)`, `U` in `[0, 1)`;
/// an integer variable `lower + floor(U (upper - lower + 1))`, each of its integers
/// equally likely, and a categorical one each code equally likely). It reads no value,
/// so it serves every form ([`Capabilities::all`]): constraints, several objectives and
/// noise are the framework's to score.
#[derive(Debug, Clone)]
pub struct RandomSearch {
    params: RandomParams,
}

impl Optimizer for RandomSearch {
    fn id(&self) -> &str {
        "random"
    }
    fn capabilities(&self) -> Capabilities {
        Capabilities::all()
    }
    fn start(&self, bounds: &Bounds, _rng: &mut Rng) -> Box<dyn Search> {
        Box::new(RandomRun {
            bounds: bounds.clone(),
            batch: self.params.batch,
            left: self.params.max_iter,
        })
    }

    fn state_size(&self, dim: usize) -> Option<StateSize> {
        let batch = self.params.batch;
        Some(StateSize {
            what: format!("random: a batch of {batch} points of dimension {dim}"),
            bytes: f64_bytes(&[batch, dim]).saturating_add(f64_bytes(&[batch])),
        })
    }
}

#[derive(Debug)]
struct RandomRun {
    bounds: Bounds,
    batch: usize,
    left: Option<u64>,
}

impl Search for RandomRun {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        if let Some(left) = self.left.as_mut() {
            if *left == 0 {
                return;
            }
            *left -= 1;
        }
        let b = &self.bounds;
        for _ in 0..self.batch {
            batch.push_with(|j| crate::domain::uniform(b, j, rng.random::<f64>()));
        }
    }
    fn tell(&mut self, _: &Batch, _: &[f64], _: &mut Rng) {}
}
