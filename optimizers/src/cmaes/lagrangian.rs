//! pycma's augmented Lagrangian for inequality constraints `g_i(x) <= 0`
//! (`cma.ConstrainedFitnessAL` over `cma.constraints_handler.AugmentedLagrangian`, pycma
//! 4.6.0, its default `algorithm = 0`; Atamna, Auger and Hansen, "Linearly convergent
//! evolution strategies via augmented Lagrangian constraint handling", FOGA 2017, with
//! pycma's later changes to the update of `mu`, Dufossé and Atamna 2022).
//!
//! The fitness CMA-ES ranks is `f(x) + sum_i (lam_i g_i + mu_i g_i^2 / 2)` with each
//! `g_i` raised to `-lam_i / mu_i` where it is below (no penalty deep inside the
//! feasible side). One generation, in pycma's loop `es.tell(X, [cfun(x) for x in X]);
//! cfun.update(es)`:
//! 1. every point's fitness with the current coefficients ([`Lagrangian::fitness`],
//!    `ConstrainedFitnessAL.__call__`);
//! 2. CMA-ES's update from those values;
//! 3. [`Lagrangian::end_generation`] (`ConstrainedFitnessAL.update` with `which =
//!    'best'`): until every constraint is initialised, `set_coefficients` from the
//!    generation's `f` and `g`; then `AugmentedLagrangian.update` with the `f` and `g` of
//!    the generation's best point by the fitness of step 1.
//!
//! Every constant is pycma's: `dgamma = 5` (damping of the `lam` change), `chi_domega =
//! 2^(1 / (5 n))` (the factor of the `mu` change, `set_atamna2017`), the cdf horizon `5 +
//! n` over a history of `n + 20` best-point constraint values, the thresholds 0.95 and
//! 0.9 of `muplus3`/`muminus3`, and the ramp of `CountLastSameChanges` (threshold `2 +
//! n`, factor `4 / (2 + n)`).

use std::collections::VecDeque;

/// The state of pycma's `ConstrainedFitnessAL` for `m` inequality constraints in
/// dimension `n`.
#[derive(Debug, Clone)]
pub(crate) struct Lagrangian {
    n: usize,
    m: usize,
    /// The Lagrange multipliers `lam` and penalty coefficients `mu`; `None` until the
    /// first `set_coefficients` (pycma's `lam is None`).
    coefficients: Option<(Vec<f64>, Vec<f64>)>,
    initialized: Vec<bool>,
    /// `count_g_in_penalized_domain`: per constraint, the `g` seen in the penalised
    /// domain (`mu g > -lam`) since the last update (counted once `mu` is set).
    penalized: Vec<u32>,
    /// The `f` and `g` of the previous update (`None`: none yet).
    previous: Option<(f64, Vec<f64>)>,
    /// Updates made (pycma's `count`).
    count: u64,
    /// `g_history`: the `g` of the last `n + 20` updates, newest last.
    history: VecDeque<Vec<f64>>,
    /// `CountLastSameChanges.same_changes`.
    same_changes: Vec<f64>,
    /// The generation's objectives, constraint rows and fitness values.
    f: Vec<f64>,
    g: Vec<f64>,
    fitness: Vec<f64>,
}

/// The damping of the `lam` update (pycma's `dgamma`).
const DGAMMA: f64 = 5.0;

impl Lagrangian {
    /// Unset coefficients for `m` constraints in dimension `n`.
    pub(crate) fn new(n: usize, m: usize) -> Self {
        Lagrangian {
            n,
            m,
            coefficients: None,
            initialized: vec![false; m],
            penalized: vec![0; m],
            previous: None,
            count: 0,
            history: VecDeque::with_capacity(n + 20),
            same_changes: vec![0.0; m],
            f: Vec::new(),
            g: Vec::new(),
            fitness: Vec::new(),
        }
    }

    /// The multipliers `lam` (none before they are first set).
    pub(crate) fn lam(&self) -> Option<&[f64]> {
        self.coefficients.as_ref().map(|(l, _)| l.as_slice())
    }

    /// The penalty coefficients `mu` (none before they are first set).
    pub(crate) fn mu(&self) -> Option<&[f64]> {
        self.coefficients.as_ref().map(|(_, m)| m.as_slice())
    }

    /// `chi_domega = 2^(1 / (5 n))`.
    fn chi(&self) -> f64 {
        2f64.powf(1.0 / 5.0 / self.n as f64)
    }

    /// `AugmentedLagrangian.__call__`: the sum of the penalties of `g`, counting each
    /// constraint found in the penalised domain.
    fn penalty(&mut self, g: &[f64]) -> f64 {
        let Some((lam, mu)) = &self.coefficients else {
            return 0.0;
        };
        for i in 0..self.m {
            self.penalized[i] += u32::from(mu[i] * g[i] > -lam[i]);
        }
        (0..self.m)
            .map(|i| {
                let gi = if mu[i] * g[i] < -lam[i] {
                    -lam[i] / mu[i]
                } else {
                    g[i]
                };
                lam[i] * gi + 0.5 * mu[i] * (gi * gi)
            })
            .sum()
    }

    /// The fitness `f + sum(penalties)` of a point (`ConstrainedFitnessAL.__call__`),
    /// kept with its `f` and `g` for [`Lagrangian::end_generation`].
    pub(crate) fn fitness(&mut self, f: f64, g: &[f64]) -> f64 {
        let v = f + self.penalty(g);
        self.f.push(f);
        self.g.extend_from_slice(g);
        self.fitness.push(v);
        v
    }

    /// `ConstrainedFitnessAL.update`, after CMA-ES's tell: the coefficients' first
    /// values from the generation (until every constraint is initialised), then the
    /// update from the generation's best point by fitness.
    pub(crate) fn end_generation(&mut self) {
        if self.f.is_empty() {
            return;
        }
        if !self.initialized.iter().all(|&b| b) && self.f.iter().all(|v| v.is_finite()) {
            self.set_coefficients();
        }
        // nanargmin: the first least fitness, NaN ignored.
        let best = (0..self.fitness.len())
            .filter(|&i| !self.fitness[i].is_nan())
            .fold(None, |b: Option<usize>, i| match b {
                Some(b) if self.fitness[b] <= self.fitness[i] => Some(b),
                _ => Some(i),
            });
        let (f, g) = match best {
            Some(i) => (self.f[i], self.g[i * self.m..(i + 1) * self.m].to_vec()),
            None => (f64::NAN, Vec::new()),
        };
        self.f.clear();
        self.g.clear();
        self.fitness.clear();
        if f.is_finite() {
            self.update(f, &g);
        }
    }

    /// The `g` values of constraint `i` over the generation.
    fn column(&self, i: usize) -> Vec<f64> {
        self.g.iter().skip(i).step_by(self.m).copied().collect()
    }

    /// `AugmentedLagrangian.set_coefficients(F, G)`.
    fn set_coefficients(&mut self) {
        let (n, m) = (self.n as f64, self.m);
        if let Some((_, mu)) = &self.coefficients
            && (0..m).all(|i| self.initialized[i] && mu[i] > 0.0)
        {
            return;
        }
        let columns: Vec<Vec<f64>> = (0..m).map(|i| self.column(i)).collect();
        let sign_average: Vec<f64> = columns
            .iter()
            .map(|c| -1.0 + 2.0 * c.iter().filter(|&&v| v > 0.0).count() as f64 / c.len() as f64)
            .collect();
        let (lam, mu) = self
            .coefficients
            .get_or_insert_with(|| (vec![0.0; m], vec![0.0; m]));
        let idx: Vec<bool> = (0..m)
            .map(|i| (!self.initialized[i] || mu[i] == 0.0) && sign_average[i] > -0.8)
            .collect();
        if !idx.iter().any(|&b| b) {
            return;
        }
        let df = iqr(&self.f);
        for i in (0..m).filter(|&i| idx[i]) {
            let dg = iqr(&columns[i]);
            let squares: Vec<f64> = columns[i].iter().map(|v| v * v).collect();
            let dg2 = iqr(&squares);
            let mu_new = 2.0 / 5.0 * df / n / (dg + 1e-6 * dg2 + 1e-11 * (df + 1.0));
            lam[i] = df / (n * dg + 1e-11 * (df + 1.0));
            let sa = sign_average[i];
            let decrease = sa <= 0.2 && (mu[i] == 0.0 || mu[i] > mu_new);
            if decrease && mu[i] > 0.0 {
                lam[i] *= mu_new / mu[i];
            }
            mu[i] = mu_new;
            let gmax = columns[i].iter().fold(0.0f64, |a, v| a.max(v.abs()));
            mu[i] = (20.0 * mu[i]).min(mu[i].max(lam[i] / (1e-22 + gmax)));
            if self.count > 2 + self.n as u64 || sa.abs() < 0.8 {
                self.initialized[i] = true;
            }
        }
    }

    /// `DequeCDF.cdf(i, 0, len)`: the share of the last `len` history values of
    /// constraint `i` below 0, a 0 counting one half.
    fn cdf(&self, i: usize, len: usize) -> f64 {
        let j0 = len.min(self.history.len());
        let s: f64 = self
            .history
            .iter()
            .skip(self.history.len() - j0)
            .map(|g| match g[i] {
                v if v < 0.0 => 1.0,
                0.0 => 0.5,
                _ => 0.0,
            })
            .sum();
        s / j0 as f64
    }

    /// `CountLastSameChanges.update(i, change).shape_exponent(i)`.
    fn same_change(&mut self, i: usize, change: f64) -> f64 {
        if change * self.same_changes[i] < 0.0 {
            self.same_changes[i] = 0.0;
        }
        self.same_changes[i] += change;
        let threshold = 2.0 + self.n as f64;
        let factor = 4.0 / threshold;
        let mut d = self.same_changes[i];
        let s = d.signum() * f64::from(u8::from(d != 0.0));
        d -= s * threshold;
        if d * s <= 0.0 {
            d = 0.0;
        }
        factor * s * threshold.min(s * d)
    }

    /// `AugmentedLagrangian.update(f, g)` (algorithm 0: the `muplus3`/`muminus3` rules).
    fn update(&mut self, f: f64, g: &[f64]) {
        if self.history.len() == self.n + 20 {
            self.history.pop_front();
        }
        self.history.push_back(g.to_vec());
        if self.coefficients.is_none() || self.m == 0 {
            return;
        }
        let previous = self
            .previous
            .take()
            .unwrap_or_else(|| (f64::NAN, vec![f64::NAN; self.m]));
        // pycma computes `dh` from these two calls (read by its algorithms 1 and 2 only);
        // their counts of the penalised domain enter the `lam` rule below.
        self.penalty(g);
        self.penalty(&previous.1);
        let horizon = 5 + self.n;
        let chi = self.chi();
        for i in 0..self.m {
            let Some((mut lam, mu)) = self.coefficients.as_ref().map(|(l, m)| (l[i], m[i]))
            else {
                return;
            };
            if mu == 0.0 {
                continue;
            }
            if g[i] * mu > -lam || self.penalized[i] > 0 {
                lam += mu * g[i] / DGAMMA;
            }
            if lam < 0.0 {
                self.set(i, 0.0, mu);
                continue;
            }
            self.set(i, lam, mu);
            if g[i] * mu < -lam {
                continue;
            }
            let plus = g[i] > 0.0 || (g[i] * mu > -lam && self.cdf(i, horizon) > 0.95);
            if plus {
                let e = self.same_change(i, 1.0);
                self.set(i, lam, mu * chi.powf(0.25 * (1.0 + e)));
            } else if self.cdf(i, horizon) < 0.9 && g[i] < 0.0 {
                let e = self.same_change(i, -1.0);
                self.set(i, lam, mu * chi.powf(-0.25 * (1.0 - e)));
            }
        }
        self.count += 1;
        self.previous = Some((f, g.to_vec()));
        self.penalized.fill(0);
    }

    fn set(&mut self, i: usize, lam: f64, mu: f64) {
        if let Some((l, m)) = &mut self.coefficients {
            l[i] = lam;
            m[i] = mu;
        }
    }
}

/// NumPy's `percentile(data, [25, 75])` difference (linear interpolation between order
/// statistics): pycma's `Mh.iqr`.
fn iqr(data: &[f64]) -> f64 {
    let mut s = data.to_vec();
    s.sort_by(f64::total_cmp);
    let at = |q: f64| {
        let h = (s.len() - 1) as f64 * q;
        let lo = h.floor() as usize;
        let hi = (lo + 1).min(s.len() - 1);
        s[lo] + (h - lo as f64) * (s[hi] - s[lo])
    };
    at(0.75) - at(0.25)
}
