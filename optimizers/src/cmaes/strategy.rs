//! One CMA-ES run between restarts: sampling and the tutorial's update (Hansen 2016,
//! arXiv:1604.00772, appendix A, equations (38)-(47) with the active weights (53)).

use super::stop::{Termination, Watch};
use super::params::Constants;
use super::weights::Coefficients;
use nalgebra::{DMatrix, DVector, SymmetricEigen};
use optbench_core::Rng;
use optbench_core::limits::f64_bytes;

/// The bytes of a run's state on `n` variables with population `lambda`: six `n × n`
/// matrices (C, B, `B D`, `C^(-1/2)`, and the copy of C and its eigenvectors while it is
/// decomposed), three `n × lambda` (z, y, the asked batch), the per-candidate and
/// per-variable vectors; saturating.
pub(crate) fn state_bytes(n: usize, lambda: usize) -> u64 {
    f64_bytes(&[n, n])
        .saturating_mul(6)
        .saturating_add(f64_bytes(&[n, lambda]).saturating_mul(3))
        .saturating_add(f64_bytes(&[lambda]).saturating_mul(6))
        .saturating_add(f64_bytes(&[n]).saturating_mul(16))
}

/// The distribution `N(m, sigma^2 C)` and its evolution paths, with every buffer a
/// generation needs (nothing is allocated between eigendecompositions).
#[derive(Debug, Clone)]
pub(crate) struct Strategy {
    k: Coefficients,
    mean: DVector<f64>,
    sigma: f64,
    c: DMatrix<f64>,
    /// Eigenvectors of C (columns), from the last decomposition.
    b: DMatrix<f64>,
    /// Square roots of the eigenvalues of C.
    d: DVector<f64>,
    /// `B diag(d)`: maps N(0, I) to N(0, C).
    bd: DMatrix<f64>,
    /// `C^(-1/2) = B diag(1/d) B^T`.
    inv_sqrt: DMatrix<f64>,
    ps: DVector<f64>,
    pc: DVector<f64>,
    z: DMatrix<f64>,
    /// `y_k = B D z_k`, one column per candidate.
    y: DMatrix<f64>,
    order: Vec<usize>,
    sorted: Vec<f64>,
    y_w: DVector<f64>,
    tmp: DVector<f64>,
    generation: u64,
    decomposed_at: u64,
    /// `sigma0 sqrt(C0_jj)`, for `tolfacupx`.
    initial_std: Vec<f64>,
    watch: Watch,
}

impl Strategy {
    /// A run from mean `m0` (genotype) with step size `sigma0` and a diagonal initial
    /// covariance `diag(c0)`.
    pub(crate) fn new(k: Coefficients, m0: &[f64], sigma0: f64, c0: &[f64]) -> Self {
        let (n, lambda) = (k.n, k.lambda);
        let d = DVector::from_iterator(n, c0.iter().map(|v| v.sqrt()));
        let b = DMatrix::identity(n, n);
        let bd = DMatrix::from_diagonal(&d);
        let inv_sqrt = DMatrix::from_diagonal(&d.map(|v| 1.0 / v));
        Strategy {
            mean: DVector::from_column_slice(m0),
            sigma: sigma0,
            c: DMatrix::from_diagonal(&DVector::from_column_slice(c0)),
            b,
            bd,
            inv_sqrt,
            ps: DVector::zeros(n),
            pc: DVector::zeros(n),
            z: DMatrix::zeros(n, lambda),
            y: DMatrix::zeros(n, lambda),
            order: Vec::with_capacity(lambda),
            sorted: Vec::with_capacity(lambda),
            y_w: DVector::zeros(n),
            tmp: DVector::zeros(n),
            generation: 0,
            decomposed_at: 0,
            initial_std: d.iter().map(|v| sigma0 * v).collect(),
            watch: Watch::new(n, lambda),
            d,
            k,
        }
    }

    /// Population size lambda.
    pub(crate) fn lambda(&self) -> usize {
        self.k.lambda
    }

    /// The step size sigma.
    pub(crate) fn sigma(&self) -> f64 {
        self.sigma
    }

    /// The mean (genotype).
    pub(crate) fn mean(&self) -> &[f64] {
        self.mean.as_slice()
    }

    /// The mean (genotype), for a correction after the update (the margin's).
    pub(crate) fn mean_mut(&mut self) -> &mut [f64] {
        self.mean.as_mut_slice()
    }

    /// The evolution paths `(p_sigma, p_c)`.
    pub(crate) fn paths(&self) -> (&[f64], &[f64]) {
        (self.ps.as_slice(), self.pc.as_slice())
    }

    /// The covariance matrix C.
    pub(crate) fn covariance(&self) -> &DMatrix<f64> {
        &self.c
    }

    /// Draws the generation: `z_k ~ N(0, I)` (column by column), `y_k = B D z_k`.
    pub(crate) fn sample(&mut self, rng: &mut Rng) {
        crate::normal::fill(rng, self.z.as_mut_slice());
        // Column by column: nalgebra's `gemm` hands larger products to `matrixmultiply`,
        // which allocates packing buffers; `gemv` does not allocate.
        for k in 0..self.k.lambda {
            self.y
                .column_mut(k)
                .gemv(1.0, &self.bd, &self.z.column(k), 0.0);
        }
    }

    /// Redraws candidate `k` alone: `z_k ~ N(0, I)`, `y_k = B D z_k` (a rejected
    /// candidate resampled, as the `cmaes` package's `CMAwM.ask`).
    pub(crate) fn resample(&mut self, k: usize, rng: &mut Rng) {
        let n = self.k.n;
        crate::normal::fill(rng, &mut self.z.as_mut_slice()[k * n..(k + 1) * n]);
        self.y
            .column_mut(k)
            .gemv(1.0, &self.bd, &self.z.column(k), 0.0);
    }

    /// Makes candidate `k` the genotype `x` (a repaired candidate, which the update then
    /// sees): `y_k = (x - m) / sigma`.
    pub(crate) fn set_candidate(&mut self, k: usize, x: &[f64]) {
        for (j, &v) in x.iter().enumerate() {
            self.y[(j, k)] = (v - self.mean[j]) / self.sigma;
        }
    }

    /// Genotype coordinate `j` of candidate `k`: `m_j + sigma y_jk`.
    pub(crate) fn candidate(&self, k: usize, j: usize) -> f64 {
        self.mean[j] + self.sigma * self.y[(j, k)]
    }

    /// The update from the values of the sampled generation (`+inf` for NaN), then the
    /// termination criteria.
    pub(crate) fn update(&mut self, values: &[f64], tol: &Tolerances) -> Option<Termination> {
        let k = &self.k;
        let (n, lambda, mu, mueff, sum_w) = (k.n, k.lambda, k.mu, k.mueff, k.sum_w);
        let (cs, ds, cc, c1, cmu, chi_n) = (k.cs, k.ds, k.cc, k.c1, k.cmu, k.chi_n);
        self.order.clear();
        self.order.extend(0..lambda);
        self.order.sort_by(|&a, &b| values[a].total_cmp(&values[b]));
        self.sorted.clear();
        self.sorted.extend(self.order.iter().map(|&i| values[i]));

        // (41) y_w, (42) m <- m + sigma y_w (c_m = 1).
        self.y_w.fill(0.0);
        for (i, &idx) in self.order[..mu].iter().enumerate() {
            self.y_w.axpy(self.k.weights[i], &self.y.column(idx), 1.0);
        }
        self.mean.axpy(self.sigma, &self.y_w, 1.0);

        // (43) p_sigma with C^(-1/2) y_w.
        self.tmp.gemv(1.0, &self.inv_sqrt, &self.y_w, 0.0);
        self.ps
            .axpy((cs * (2.0 - cs) * mueff).sqrt(), &self.tmp, 1.0 - cs);
        self.generation += 1;
        let ps_norm = self.ps.norm();
        let g = self.generation as f64;
        let bias = 1.0 - (1.0 - cs).powf(2.0 * g);
        let nf = n as f64;
        let h_sigma = match k.rule {
            Constants::Tutorial => ps_norm / bias.sqrt() < (1.4 + 2.0 / (nf + 1.0)) * chi_n,
            Constants::Pycma => ps_norm * ps_norm / bias / nf - 1.0 < 1.0 + 4.0 / (nf + 1.0),
        };

        // (45) p_c, (47) C with the rank-one and rank-mu terms (active weights (46)).
        let h = if h_sigma { 1.0 } else { 0.0 };
        self.pc
            .axpy(h * (cc * (2.0 - cc) * mueff).sqrt(), &self.y_w, 1.0 - cc);
        let delta = (1.0 - h) * cc * (2.0 - cc);
        self.c *= 1.0 + c1 * delta - c1 - cmu * sum_w;
        self.c.ger(c1, &self.pc, &self.pc, 1.0);
        for (i, &idx) in self.order.iter().enumerate() {
            let mut w = self.k.weights[i];
            if w == 0.0 {
                continue;
            }
            let yi = self.y.column(idx);
            if w < 0.0 {
                self.tmp.gemv(1.0, &self.inv_sqrt, &yi, 0.0);
                w *= n as f64 / self.tmp.norm_squared();
            }
            self.c.ger(cmu * w, &yi, &yi, 1.0);
        }

        // (44) sigma.
        let log_step = (cs / ds) * (ps_norm / chi_n - 1.0);
        self.sigma *= match self.k.rule {
            Constants::Tutorial => log_step,
            Constants::Pycma => log_step.clamp(-1.0, 1.0),
        }
        .exp();

        if self.generation - self.decomposed_at >= self.k.eigen_gap && !self.decompose() {
            return Some(Termination::ConditionCov);
        }
        self.check(tol)
    }

    /// Recomputes B and D from C (symmetrised); false if C is no longer positive
    /// definite.
    fn decompose(&mut self) -> bool {
        let n = self.k.n;
        for i in 0..n {
            for j in 0..i {
                let v = 0.5 * (self.c[(i, j)] + self.c[(j, i)]);
                self.c[(i, j)] = v;
                self.c[(j, i)] = v;
            }
        }
        self.decomposed_at = self.generation;
        if self.c.iter().any(|v| !v.is_finite()) {
            return false;
        }
        let Some(eig) = SymmetricEigen::try_new(self.c.clone(), f64::EPSILON, 0) else {
            return false;
        };
        if eig.eigenvalues.iter().any(|&v| !(v > 0.0 && v.is_finite())) {
            return false;
        }
        self.b = eig.eigenvectors;
        for (dj, &v) in self.d.iter_mut().zip(eig.eigenvalues.iter()) {
            *dj = v.sqrt();
        }
        self.inv_sqrt.fill(0.0);
        for j in 0..n {
            let dj = self.d[j];
            self.inv_sqrt
                .ger(1.0 / dj, &self.b.column(j), &self.b.column(j), 1.0);
            for i in 0..n {
                self.bd[(i, j)] = self.b[(i, j)] * dj;
            }
        }
        true
    }

    /// The criteria on the distribution, after those on the values.
    fn check(&mut self, tol: &Tolerances) -> Option<Termination> {
        if let Some(t) = self.watch.record(&self.sorted, tol.fun, tol.stagnation) {
            return Some(t);
        }
        let n = self.k.n;
        let s = self.sigma;
        let std = |j: usize| s * self.c[(j, j)].sqrt();
        if (0..n).all(|j| std(j) < tol.x && s * self.pc[j].abs() < tol.x) {
            return Some(Termination::TolX);
        }
        let (dmin, dmax) = self
            .d
            .iter()
            .fold((f64::INFINITY, 0.0f64), |(l, h), &v| (l.min(v), h.max(v)));
        if (dmax / dmin).powi(2) > tol.condition {
            return Some(Termination::ConditionCov);
        }
        let axis = (self.generation % n as u64) as usize;
        let scale = 0.1 * s * self.d[axis];
        if (0..n).all(|j| self.mean[j] == self.mean[j] + scale * self.b[(j, axis)]) {
            return Some(Termination::NoEffectAxis);
        }
        if (0..n).any(|j| self.mean[j] == self.mean[j] + 0.2 * std(j)) {
            return Some(Termination::NoEffectCoord);
        }
        if (0..n).any(|j| std(j) > 1e3 * self.initial_std[j]) {
            return Some(Termination::TolFacUpX);
        }
        None
    }
}

/// The tolerances of the termination criteria.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Tolerances {
    /// `tolfun`.
    pub fun: f64,
    /// `tolx`.
    pub x: f64,
    /// `tolconditioncov`.
    pub condition: f64,
    /// Whether the stagnation criterion applies: not under the augmented Lagrangian,
    /// whose values move with its multipliers (pycma's `fmin_con2` and
    /// `ConstrainedFitnessAL`'s example set `tolstagnation = 0` for that reason).
    pub stagnation: bool,
}
