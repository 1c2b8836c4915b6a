//! The state of one CMA-ES search across its restarts, and its ask/tell loop.

use super::params::{CmaesParams, Restarts};
use super::stop::Termination;
use super::strategy::{Strategy, Tolerances, state_bytes};
use super::transform::BoxTransform;
use super::weights::Constants;
use optbench_core::limits::{MAX_POINTS_PER_ASK, RunLimits};
use optbench_core::{Batch, Bounds, Rng, Search};
use rand::Rng as _;

/// One CMA-ES search: the current run (mean, step size, covariance, paths), the
/// restart count and the pending generation.
#[derive(Debug, Clone)]
pub struct CmaesRun {
    p: CmaesParams,
    bounds: Bounds,
    transform: BoxTransform,
    /// `sigma0 * max_j width_j`.
    sigma0: f64,
    /// `(width_j / max width)^2`: the initial covariance's diagonal.
    c0: Vec<f64>,
    first_popsize: usize,
    strategy: Option<Strategy>,
    stopped: Option<Termination>,
    restarts: u32,
    asks: u64,
    pending: bool,
    start: Vec<f64>,
    values: Vec<f64>,
    /// What a restart's population may cost (unlimited unless started by `try_start`).
    limits: RunLimits,
}

impl CmaesRun {
    pub(super) fn new(p: CmaesParams, bounds: &Bounds) -> Self {
        let n = bounds.dim();
        let widest = (0..n).map(|j| bounds.width(j)).fold(0.0, f64::max);
        let first_popsize = p
            .popsize
            .unwrap_or(4 + (3.0 * (n as f64).ln()).floor() as usize);
        CmaesRun {
            sigma0: p.sigma0 * widest,
            c0: (0..n).map(|j| (bounds.width(j) / widest).powi(2)).collect(),
            transform: BoxTransform::new(bounds),
            bounds: bounds.clone(),
            first_popsize,
            strategy: None,
            stopped: None,
            restarts: 0,
            asks: 0,
            pending: false,
            start: vec![0.0; n],
            values: Vec::new(),
            limits: RunLimits::unlimited(),
            p,
        }
    }

    /// The same run, its IPOP restarts kept within `limits` (a restart whose state would
    /// not fit ends the search).
    pub fn within(mut self, limits: RunLimits) -> Self {
        self.limits = limits;
        self
    }

    /// Population size of the current run (of the next, before the first ask).
    pub fn popsize(&self) -> usize {
        self.strategy
            .as_ref()
            .map_or(self.first_popsize, Strategy::lambda)
    }

    /// Restarts made so far (IPOP).
    pub fn restarts(&self) -> u32 {
        self.restarts
    }

    /// The criterion that ended the current run, if one did.
    pub fn termination(&self) -> Option<Termination> {
        self.stopped
    }

    /// The current step size sigma (none before the first ask).
    pub fn sigma(&self) -> Option<f64> {
        self.strategy.as_ref().map(Strategy::sigma)
    }

    /// The current mean, in the unbounded genotype space (none before the first ask).
    pub fn mean(&self) -> Option<&[f64]> {
        self.strategy.as_ref().map(Strategy::mean)
    }

    /// Eigenvalues of the current covariance matrix C, ascending (none before the
    /// first ask); computed on demand, for diagnostics.
    pub fn covariance_eigenvalues(&self) -> Option<Vec<f64>> {
        let c = self.strategy.as_ref()?.covariance().clone();
        let mut v: Vec<f64> = c.symmetric_eigenvalues().iter().copied().collect();
        v.sort_by(f64::total_cmp);
        Some(v)
    }

    /// A new run: uniform start in the box, mapped to the genotype by the inverse
    /// transform (as pycma maps `x0`), population `lambda`.
    fn begin(&mut self, lambda: usize, rng: &mut Rng) {
        let n = self.bounds.dim();
        for j in 0..n {
            let x = self.bounds.from_unit(j, rng.random::<f64>());
            self.start[j] = self.transform.inverse(j, x);
        }
        let k = Constants::new(n, lambda, self.p.active);
        self.strategy = Some(Strategy::new(k, &self.start, self.sigma0, &self.c0));
        self.stopped = None;
    }
}

impl Search for CmaesRun {
    /// One generation of the current run: `lambda` points `T(m + sigma B D z_k)`, `T`
    /// the box transform. After a termination criterion the ask is empty (`restarts =
    /// none`) or the first generation of the next IPOP run.
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        if self.p.max_iter.is_some_and(|m| self.asks >= m) {
            return;
        }
        match (&self.strategy, self.stopped, self.p.restarts) {
            (None, _, _) => self.begin(self.first_popsize, rng),
            (Some(_), None, _) => {}
            (Some(_), Some(_), Restarts::None) => return,
            (Some(s), Some(_), Restarts::Ipop) => {
                let lambda =
                    ((s.lambda() as f64 * self.p.incpopsize).floor() as usize).max(s.lambda() + 1);
                let n = self.bounds.dim();
                if lambda > MAX_POINTS_PER_ASK || state_bytes(n, lambda) > self.limits.max_memory()
                {
                    return; // the next population does not fit: the search ends
                }
                self.restarts += 1;
                self.begin(lambda, rng);
            }
        }
        let Some(s) = self.strategy.as_mut() else {
            return;
        };
        s.sample(rng);
        let t = &self.transform;
        for k in 0..s.lambda() {
            batch.push_with(|j| t.apply(j, s.candidate(k, j)));
        }
        self.asks += 1;
        self.pending = true;
    }

    /// The update of the current run from the values of its generation; the model sees
    /// the unrepaired genotypes `m + sigma B D z_k`, not the transformed points.
    fn tell(&mut self, _batch: &Batch, values: &[f64], _rng: &mut Rng) {
        if !std::mem::take(&mut self.pending) {
            return;
        }
        let Some(s) = self.strategy.as_mut() else {
            return;
        };
        self.values.clear();
        self.values
            .extend((0..s.lambda()).map(|k| match values.get(k) {
                Some(v) if !v.is_nan() => *v,
                _ => f64::INFINITY,
            }));
        let tol = Tolerances {
            fun: self.p.tolfun,
            x: self.p.tolx,
            condition: self.p.tolconditioncov,
        };
        self.stopped = s.update(&self.values, &tol);
    }
}
