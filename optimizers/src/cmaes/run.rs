//! The state of one CMA-ES search across its restarts, and its ask/tell loop.

use super::lagrangian::Lagrangian;
use super::margin::Margin;
use super::params::{CmaesParams, Restarts};
use super::stop::Termination;
use super::strategy::{Strategy, Tolerances, state_bytes};
use super::transform::BoxTransform;
use super::weights::Coefficients;
use optbench_core::limits::{MAX_POINTS_PER_ASK, RunLimits};
use optbench_core::{Batch, Bounds, Evaluations, Rng, Search};
use rand::Rng as _;

/// The most samples of one candidate of CMA-ES with margin before it is clipped (the
/// `cmaes` package's `n_max_resampling`).
const MAX_SAMPLES: usize = 100;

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
    /// CMA-ES with margin: `Some(alpha)` (`None` inside: `1 / (n lambda)` for each
    /// run); `None`: integer variables are searched as continuous ones.
    margin_alpha: Option<Option<f64>>,
    /// The current run's margin, when `margin_alpha` is set and a variable is integer.
    margin: Option<Margin>,
    /// The augmented Lagrangian, from the first tell of constraint values; kept across
    /// restarts, as pycma's `ConstrainedFitnessAL` is across `fmin`'s.
    lagrangian: Option<Lagrangian>,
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
            margin_alpha: None,
            margin: None,
            lagrangian: None,
            p,
        }
    }

    /// The same run as CMA-ES with margin for its integer variables, with the margin
    /// `alpha` (`None`: `1 / (n lambda)`, the `cmaes` package's default).
    pub fn with_margin(mut self, alpha: Option<f64>) -> Self {
        self.margin_alpha = Some(alpha);
        self
    }

    /// The augmented Lagrangian's multipliers `lam` and penalty coefficients `mu`
    /// (none before the first tell of constraint values that sets them).
    pub fn lagrangian(&self) -> Option<(&[f64], &[f64])> {
        let al = self.lagrangian.as_ref()?;
        Some((al.lam()?, al.mu()?))
    }

    /// The margin's `A_j` of each integer variable (none without the margin).
    pub fn margin_scales(&self) -> Option<&[f64]> {
        self.margin.as_ref().map(Margin::scales)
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

    /// The evolution paths `(p_sigma, p_c)` of the current run (none before the first
    /// ask), for diagnostics.
    pub fn evolution_paths(&self) -> Option<(&[f64], &[f64])> {
        self.strategy.as_ref().map(Strategy::paths)
    }

    /// The current covariance matrix C, column by column (none before the first ask),
    /// for diagnostics.
    pub fn covariance(&self) -> Option<&[f64]> {
        self.strategy.as_ref().map(|s| s.covariance().as_slice())
    }

    /// The unrepaired genotype `m + sigma B D z_k` of candidate `k` of the generation
    /// asked last, before its tell (none before the first ask or for `k >= lambda`), for
    /// diagnostics: the point the update sees, before the box transform.
    pub fn genotype(&self, k: usize) -> Option<Vec<f64>> {
        let s = self.strategy.as_ref()?;
        (k < s.lambda()).then(|| (0..self.bounds.dim()).map(|j| s.candidate(k, j)).collect())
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
    /// transform (as pycma maps `x0`; under the margin, which uses no transform, the
    /// uniform point itself, as `CMAwM`'s mean), population `lambda`.
    fn begin(&mut self, lambda: usize, rng: &mut Rng) {
        let n = self.bounds.dim();
        self.margin = self
            .margin_alpha
            .and_then(|alpha| Margin::new(&self.bounds, alpha.unwrap_or(1.0 / (n * lambda) as f64)));
        for j in 0..n {
            let x = self.bounds.from_unit(j, rng.random::<f64>());
            self.start[j] = if self.margin.is_some() {
                x
            } else {
                self.transform.inverse(j, x)
            };
        }
        let k = Coefficients::new(n, lambda, self.p.active, self.p.constants);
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
        match &self.margin {
            None => {
                for k in 0..s.lambda() {
                    batch.push_with(|j| t.apply(j, s.candidate(k, j)));
                }
            }
            Some(margin) => {
                let (lo, hi) = (self.bounds.lower(), self.bounds.upper());
                for k in 0..s.lambda() {
                    // `CMAwM.ask`: up to 100 samples until the continuous coordinates are
                    // in their bounds, else one more, clipped (and told as clipped).
                    let inside = |s: &Strategy| {
                        (0..lo.len()).all(|j| {
                            margin.is_integer(j) || (lo[j]..=hi[j]).contains(&s.candidate(k, j))
                        })
                    };
                    let mut samples = 1;
                    while !inside(s) && samples < MAX_SAMPLES {
                        s.resample(k, rng);
                        samples += 1;
                    }
                    if !inside(s) {
                        s.resample(k, rng);
                        let clipped: Vec<f64> = (0..lo.len())
                            .map(|j| match margin.is_integer(j) {
                                true => s.candidate(k, j),
                                false => s.candidate(k, j).clamp(lo[j], hi[j]),
                            })
                            .collect();
                        s.set_candidate(k, &clipped);
                    }
                    let m = s.mean();
                    batch.push_with(|j| match margin.is_integer(j) {
                        true => margin.encode(j, m[j], s.candidate(k, j)),
                        false => s.candidate(k, j).clamp(lo[j], hi[j]),
                    });
                }
            }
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
            stagnation: self.lagrangian.is_none(),
        };
        self.stopped = s.update(&self.values, &tol);
        if let Some(margin) = &mut self.margin {
            let sigma = s.sigma();
            let c: Vec<f64> = (0..self.bounds.dim()).map(|j| s.covariance()[(j, j)]).collect();
            margin.correct(s.mean_mut(), sigma, |j| c[j]);
        }
    }

    /// With constraints, pycma's `ConstrainedFitnessAL` (see the [module](super) docs):
    /// the generation is ranked by `f + sum_i (lam_i g_i + mu_i g_i^2 / 2)` with the
    /// current coefficients, then the coefficients are updated. Without constraints, the
    /// first objective, as [`Search::tell`].
    fn tell_evaluations(
        &mut self,
        batch: &Batch,
        evaluations: &Evaluations,
        rng: &mut Rng,
    ) -> optbench_core::Result<()> {
        let k = evaluations.form().constraints;
        let (n, len) = (self.bounds.dim(), evaluations.len());
        if k == 0 {
            let first: Vec<f64> = (0..len).map(|i| evaluations.objectives(i)[0]).collect();
            self.tell(batch, &first, rng);
            return Ok(());
        }
        let al = self.lagrangian.get_or_insert_with(|| Lagrangian::new(n, k));
        let values: Vec<f64> = (0..len)
            .map(|i| al.fitness(evaluations.objectives(i)[0], evaluations.constraints(i)))
            .collect();
        self.tell(batch, &values, rng);
        if let Some(al) = &mut self.lagrangian {
            al.end_generation();
        }
        Ok(())
    }
}
