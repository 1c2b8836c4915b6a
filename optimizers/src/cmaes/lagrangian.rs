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
//! m`, factor `4 / (2 + m)` for `m` constraints: pycma initialises it with `len(mu)`).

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
        // pycma initialises `CountLastSameChanges` with `len(mu)`: its "dimension" is
        // the number of constraints.
        let threshold = 2.0 + self.m as f64;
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

/// NumPy's `percentile(data, [25, 75])` difference (its linear interpolation between
/// order statistics, `_lerp`: from the upper one when the fraction is at least 1/2):
/// pycma's `Mh.iqr`.
fn iqr(data: &[f64]) -> f64 {
    let mut s = data.to_vec();
    s.sort_by(f64::total_cmp);
    let at = |q: f64| {
        let h = (s.len() - 1) as f64 * q;
        let lo = h.floor() as usize;
        let hi = (lo + 1).min(s.len() - 1);
        let (a, b, t) = (s[lo], s[hi], h - lo as f64);
        if t >= 0.5 {
            b - (b - a) * (1.0 - t)
        } else {
            a + (b - a) * t
        }
    };
    at(0.75) - at(0.25)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// pycma 4.6.0's `lam` and `mu` after each of 40 generations of a fixed sequence of
    /// populations, printed by `optimizers/tests/reference/pycma_al_sequence.py`
    /// (`ConstrainedFitnessAL(..., dimension=3, archives=False)`, `cfun(x)` for each of 7
    /// points, then `cfun.update(es)`): constraint 1 changes sign in every generation,
    /// constraint 2 is never violated, so its coefficients stay 0.
    const PYCMA: [([f64; 2], [f64; 2]); 40] = [
        ([0.1904761904749811, 0.0], [0.25396825396664147, 0.0]),
        ([0.18031746031631543, 0.0], [0.2569192229321903, 0.0]),
        ([0.18853887545014553, 0.0], [0.2599044805054672, 0.0]),
        ([0.1752317660482656, 0.0], [0.2569192229321903, 0.0]),
        ([0.16470835467696307, 0.0], [0.25396825396664147, 0.0]),
        ([0.16470835467696307, 0.0], [0.25396825396664147, 0.0]),
        ([0.15472191658178838, 0.0], [0.2510511797705701, 0.0]),
        ([0.14682452932541523, 0.0], [0.24816761102934395, 0.0]),
        ([0.14474274851819358, 0.0], [0.24249945495983596, 0.0]),
        ([0.14637013481249095, 0.0], [0.24531716289999053, 0.0]),
        ([0.14373606183298354, 0.0], [0.242499454959836, 0.0]),
        ([0.1416530073762829, 0.0], [0.23971411115573354, 0.0]),
        ([0.1416530073762829, 0.0], [0.23971411115573354, 0.0]),
        ([0.13967624398210002, 0.0], [0.2369607597538752, 0.0]),
        ([0.13811299731804388, 0.0], [0.23423903329017992, 0.0]),
        ([0.13770091965279338, 0.0], [0.22888900637590048, 0.0]),
        ([0.13802305229148829, 0.0], [0.23154856852125164, 0.0]),
        ([0.13750165126803304, 0.0], [0.2288890063759005, 0.0]),
        ([0.13708932149050357, 0.0], [0.2262599919072211, 0.0]),
        ([0.13708932149050357, 0.0], [0.2262599919072211, 0.0]),
        ([0.13669803147505055, 0.0], [0.22366117424522086, 0.0]),
        ([0.13638859494201103, 0.0], [0.2210922065499929, 0.0]),
        ([0.13630702631499264, 0.0], [0.21604245357344884, 0.0]),
        ([0.13637079079259465, 0.0], [0.2185527459654264, 0.0]),
        ([0.13626758217636603, 0.0], [0.21604245357344884, 0.0]),
        ([0.13618596364503546, 0.0], [0.21356099434879383, 0.0]),
        ([0.13618596364503546, 0.0], [0.21356099434879383, 0.0]),
        ([0.13610850982499623, 0.0], [0.21110803711428833, 0.0]),
        ([0.13604725847536528, 0.0], [0.20868325449665356, 0.0]),
        ([0.13603111239059842, 0.0], [0.2039169223767057, 0.0]),
        ([0.13604373423674332, 0.0], [0.2062863228828136, 0.0]),
        ([0.13602330462885104, 0.0], [0.2039169223767057, 0.0]),
        ([0.13600714866578556, 0.0], [0.2015747367565868, 0.0]),
        ([0.13600714866578556, 0.0], [0.2015747367565868, 0.0]),
        ([0.13599181708562313, 0.0], [0.19925945343283033, 0.0]),
        ([0.13597969270006735, 0.0], [0.1969707634062078, 0.0]),
        ([0.13597649666670467, 0.0], [0.19247194495247935, 0.0]),
        ([0.1359789950953925, 0.0], [0.1947083612266496, 0.0]),
        ([0.13597495116094319, 0.0], [0.19247194495247938, 0.0]),
        ([0.13597175317222276, 0.0], [0.1902612161101167, 0.0]),
    ];

    #[test]
    fn coefficients_follow_pycma_on_a_fixed_sequence() {
        let mut al = Lagrangian::new(3, 2);
        let mut s = 1.0;
        for (t, (lam, mu)) in PYCMA.iter().enumerate() {
            for i in 0..7usize {
                let f = 1.0 + s * ((i * 5 + t * 3) % 7) as f64 / 7.0;
                let g1 = s * (((i * 3 + t) % 7) as f64 - 3.0) / 4.0;
                let g2 = -1.0 + s * ((i + 2 * t) % 5) as f64 / 10.0;
                al.fitness(f, &[g1, g2]);
            }
            al.end_generation();
            for (got, want) in [(al.lam().unwrap(), lam), (al.mu().unwrap(), mu)] {
                for k in 0..2 {
                    let tol = 1e-13 * want[k].abs();
                    assert!((got[k] - want[k]).abs() <= tol, "generation {t}: {got:?} {want:?}");
                }
            }
            s *= 0.8;
        }
    }

    /// pycma 4.6.0's `lam` and `mu` after each of 30 generations of three constraints,
    /// printed by `optimizers/tests/reference/pycma_al_regimes.py` (7 points in dimension
    /// 3): the branches the sequence above does not reach, two of which runs on
    /// bbob-constrained's separable ellipsoid (f8) take (a `lam` clamped to 0, a `mu`
    /// raised to `mu_new` by `set_coefficients`). `g1` is violated by the whole first
    /// population (sign average 1: set again in the next generation, where `lam` is
    /// rescaled by `mu_new / mu`), then by the best point for 12 generations (12
    /// increases of `mu` in a row, the ramp past its threshold), then `mu` decreases;
    /// `g2` and `g3` have a best point far inside the feasible side while others are
    /// penalised (`lam + mu g / 5 < 0`: `lam` clamped to 0, `mu` kept); `g3` takes values
    /// up to 4e3, where `1e-6 iqr(g^2)` dominates `mu_new`, as on the ellipsoid.
    /// (Replaying the 2,000 generations of each of six f8 10-D runs, their `f` and `g`,
    /// through pycma gave optbench's coefficients bit for bit.)
    const PYCMA_REGIMES: [([f64; 3], [f64; 3]); 30] = [
        ([3.0219780218317216, 0.26190476190349393, 0.011777340032734927], [2.0380611433667446, 0.1746031746023293, 0.0005294723194454123]),
        ([0.15461908221109275, 0.26190476190349393, 0.0], [0.33913327251870984, 0.1746031746023293, 6.971346182791806e-05]),
        ([0.18005407764999598, 0.3142857142841927, 0.0], [0.34307381133313664, 0.17663196576614723, 6.971346182791806e-05]),
        ([0.21436145878330964, 0.29662251770757797, 0.0], [0.34706013700307503, 0.17460317460232933, 6.971346182791806e-05]),
        ([0.257743975908694, 0.33154315262804385, 0.0], [0.3510927815461593, 0.17663196576614726, 6.971346182791806e-05]),
        ([0.3104078931406179, 0.2962167594748144, 0.0], [0.3584699872068954, 0.17460317460232935, 6.971346182791806e-05]),
        ([0.37314014090182457, 0.3136770769350473, 0.0], [0.3694004613442511, 0.1766319657661473, 6.971346182791806e-05]),
        ([0.38237515243543085, 0.26068748720520313, 0.0], [0.38419861940407496, 0.1766319657661473, 6.971346182791806e-05]),
        ([0.4015850834056346, 0.26068748720520313, 0.0], [0.40329970061340664, 0.1766319657661473, 6.971346182791806e-05]),
        ([0.4318325609516401, 0.3136770769350473, 0.0], [0.4272811487660572, 0.17868433034777825, 6.971346182791806e-05]),
        ([0.4745606758282458, 0.2958086439002695, 0.0], [0.45268860803308136, 0.1766319657661473, 6.971346182791806e-05]),
        ([0.5311467518323809, 0.33113503705349895, 0.0], [0.4796068734479305, 0.17868433034777825, 6.971346182791806e-05]),
        ([0.6030877828495705, 0.2953981709839433, 0.0], [0.5081257822191314, 0.1766319657661473, 6.971346182791806e-05]),
        ([0.5772560316032554, 0.26007177783071384, 0.0], [0.5022894598263937, 0.17460317460232938, 6.971346182791806e-05]),
        ([0.5542744881537297, 0.20769082545001502, 0.0], [0.496520173313873, 0.17460317460232938, 6.971346182791806e-05]),
        ([0.5440515780945873, 0.1553098730693162, 0.0], [0.4908171527088134, 0.17460317460232938, 6.971346182791806e-05]),
        ([0.5304091666995241, 0.13784955560908327, 0.0], [0.4851796368823505, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.5142263087769937, 0.0, 0.0], [0.47960687344793057, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.5034283459635785, 0.0, 0.0], [0.4697367067171077, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.5066010691491929, 0.0, 0.0], [0.4751947843384288, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.49504655071744225, 0.0, 0.0], [0.4697367067171077, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.48476692759605194, 0.0, 0.0], [0.4643413204642574, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.48019422938530476, 0.0, 0.0], [0.4590079055080956, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.47409199139088043, 0.0, 0.0], [0.4537357500475699, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.4686630583591637, 0.0, 0.0], [0.4485241504573601, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.46383313958349565, 0.0, 0.0], [0.4392936569158712, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.4609948272927444, 0.0, 0.0], [0.42629505930137457, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.45603703817593033, 0.0, 0.0], [0.4312483692939314, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.45152318190959256, 0.0, 0.0], [0.43625923397624367, 0.17259768609252732, 6.971346182791806e-05]),
        ([0.4494683447722024, 0.0, 0.0], [0.44132832210159306, 0.17259768609252732, 6.971346182791806e-05]),
    ];

    /// The populations of `pycma_al_regimes.py`'s `values(t, i)`.
    fn regimes(t: usize, i: usize) -> (f64, [f64; 3]) {
        let a = ((i * 3 + t) % 7) as f64;
        let b = ((i * 5 + t * 3) % 7) as f64;
        let g1 = match t {
            0 => 1.0 + a / 20.0,
            1..=12 if i == 0 => (a + 1.0) / 8.0,
            1..=12 => (a - 4.0) / 4.0,
            _ => (a - 4.0) / 4.0 * 0.9f64.powi(t as i32),
        };
        let g2 = if i == 6 && t % 3 == 2 { -15.0 } else { (b - 3.0) / 2.0 };
        let g3 = match (t, i) {
            (0, _) => 100.0 * (a + 1.0),
            (_, 0) => -1000.0,
            _ => 1000.0 * (a - 2.0),
        };
        let bonus = if i == 0 && (1..13).contains(&t) { 10.0 } else { 0.0 };
        (1.0 + b / 7.0 + 0.5 * g2 - bonus, [g1, g2, g3])
    }

    #[test]
    fn coefficients_follow_pycma_in_the_f8_regime() {
        let mut al = Lagrangian::new(3, 3);
        for (t, (lam, mu)) in PYCMA_REGIMES.iter().enumerate() {
            for i in 0..7 {
                let (f, g) = regimes(t, i);
                al.fitness(f, &g);
            }
            al.end_generation();
            for (got, want) in [(al.lam().unwrap(), lam), (al.mu().unwrap(), mu)] {
                for k in 0..3 {
                    let tol = 1e-13 * want[k].abs();
                    assert!((got[k] - want[k]).abs() <= tol, "generation {t}: {got:?} {want:?}");
                }
            }
        }
    }

    /// NumPy: `np.subtract(*np.percentile([3, 1, 4, 1, 5, 9, 2], [75, 25]))` = 3.0, and
    /// of `[0.5, 2.25, 1.0, 7.0]` 2.5625.
    #[test]
    fn iqr_as_numpy() {
        assert_eq!(iqr(&[3.0, 1.0, 4.0, 1.0, 5.0, 9.0, 2.0]), 3.0);
        assert_eq!(iqr(&[0.5, 2.25, 1.0, 7.0]), 2.5625);
    }
}
