//! The state of one DE run and its ask/tell loop.

use super::params::{DeParams, Init, Strategy, Updating};
use optbench_core::limits::try_with_capacity;
use optbench_core::{Batch, Bounds, Domain, Evaluations, Rng, Search};
use rand::Rng as _;

/// `lower_j + t (upper_j - lower_j)`, capped at `upper_j` against rounding. An integer
/// variable is SciPy's (`integrality`): `t` spans `[lower_j - 1/2, upper_j + 1/2]`,
/// rounded to the nearest integer (ties away from zero, where NumPy's `round` takes the
/// even one: a set of `t` of measure zero) and kept in the bounds, so each integer has
/// an equal share of `t`.
fn to_box(bounds: &Bounds, j: usize, t: f64) -> f64 {
    let (lo, hi) = (bounds.lower()[j], bounds.upper()[j]);
    match bounds.domain(j) {
        Domain::Continuous => bounds.from_unit(j, t).min(hi),
        Domain::Integer | Domain::Categorical(_) => {
            (lo - 0.5 + t * (hi - lo + 1.0)).round().clamp(lo, hi)
        }
    }
}

/// The violation of each constraint value of `g`: `max(0, g_i)`, NaN as `+inf`
/// (SciPy's `_constraint_violation_fn`).
fn violations(g: &[f64], out: &mut Vec<f64>) {
    out.extend(
        g.iter()
            .map(|&v| if v.is_nan() { f64::INFINITY } else { v.max(0.0) }),
    );
}

/// Appends the rows of unit coordinates `rows`, mapped to the box (the batch's room for
/// them reserved exactly first).
fn push_rows(bounds: &Bounds, rows: &[f64], batch: &mut Batch) {
    batch.reserve(rows.len() / bounds.dim().max(1));
    for row in rows.chunks_exact(bounds.dim()) {
        batch.push_with(|j| to_box(bounds, j, row[j]));
    }
}

/// What the last ask proposed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Pending {
    Nothing,
    Initial,
    Trials,
}

/// One run of DE: the population in unit coordinates (`[0, 1]` per variable, as SciPy
/// keeps it), its values, and the trials in making.
#[derive(Debug, Clone)]
pub struct DeRun {
    p: DeParams,
    bounds: Bounds,
    np: usize,
    pending: Pending,
    /// `np × dim`, row-major, in `[0, 1]`; row 0 is the best member once told.
    pop: Vec<f64>,
    energy: Vec<f64>,
    /// The trials of the last ask (one row when updating is immediate), unit coordinates.
    trials: Vec<f64>,
    /// The next target (immediate updating).
    candidate: usize,
    /// The mutation factor of the current generation.
    scale: f64,
    generation: u64,
    samples: [usize; 5],
    /// Constraints per point (0: none told, the unconstrained rules).
    constraints: usize,
    /// `np × constraints` violations of the members ([`violations`]).
    cv: Vec<f64>,
    /// The violations of the last told points.
    trial_cv: Vec<f64>,
    /// The objective values of the last told points (kept: no allocation per tell).
    told: Vec<f64>,
}

impl DeRun {
    /// A run whose population, values and trials are allocated fallibly: a population
    /// the machine cannot hold is an [`optbench_core::Error::Allocation`], not an abort.
    pub(super) fn try_new(p: DeParams, bounds: &Bounds) -> optbench_core::Result<Self> {
        let np = p.population(bounds.dim());
        let values = np.saturating_mul(bounds.dim());
        let what = |buffer: &'static str| {
            move || {
                format!(
                    "de: the {buffer} of a population of {np} points of dimension {}",
                    bounds.dim()
                )
            }
        };
        Ok(DeRun {
            bounds: bounds.clone(),
            np,
            pending: Pending::Nothing,
            pop: try_with_capacity(values, what("members"))?,
            energy: try_with_capacity(np, what("values"))?,
            trials: try_with_capacity(values, what("trials"))?,
            candidate: 0,
            scale: p.mutation[0],
            generation: 0,
            samples: [0; 5],
            constraints: 0,
            cv: Vec::new(),
            trial_cv: Vec::new(),
            told: Vec::new(),
            p,
        })
    }

    /// The population size `NP`.
    pub fn population(&self) -> usize {
        self.np
    }

    /// Generations begun after the initial population.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The best member and its value (none before the first tell): the best point told
    /// so far, since DE's selection never loses it.
    pub fn best(&self) -> Option<(Vec<f64>, f64)> {
        let e = *self.energy.first()?;
        let d = self.bounds.dim();
        let mut x = vec![0.0; d];
        for (j, x) in x.iter_mut().enumerate() {
            *x = to_box(&self.bounds, j, self.pop[j]);
        }
        Some((x, e))
    }

    fn initial_population(&mut self, rng: &mut Rng) {
        let (np, d) = (self.np, self.bounds.dim());
        self.pop.clear();
        self.pop.resize(np * d, 0.0);
        let seg = 1.0 / np as f64;
        match self.p.init {
            Init::Random => self.pop.iter_mut().for_each(|t| *t = rng.random::<f64>()),
            Init::LatinHypercube => {
                // Per variable: segment k holds k/np + U/np, the segments shuffled
                // (Fisher-Yates) across members.
                for j in 0..d {
                    for i in 0..np {
                        self.pop[i * d + j] = (i as f64 + rng.random::<f64>()) * seg;
                    }
                    for i in (1..np).rev() {
                        let k = rng.random_range(0..=i);
                        self.pop.swap(i * d + j, k * d + j);
                    }
                }
            }
        }
    }

    /// Draws `n` distinct members, none of them `target`, into `self.samples` (by
    /// rejection: uniform over ordered `n`-tuples, like SciPy's shuffle-and-take).
    fn select_samples(&mut self, target: usize, n: usize, rng: &mut Rng) {
        let mut k = 0;
        while k < n {
            let r = rng.random_range(0..self.np);
            if r != target && !self.samples[..k].contains(&r) {
                self.samples[k] = r;
                k += 1;
            }
        }
    }

    /// Builds the trial of `target` into `trials[row]`: a mutant by the strategy, binomial
    /// crossover with `CR` and one forced coordinate (drawn first, as SciPy does), then
    /// every coordinate outside `[0, 1]` replaced by a uniform draw.
    fn make_trial(&mut self, target: usize, row: usize, rng: &mut Rng) {
        let d = self.bounds.dim();
        let fill = rng.random_range(0..d);
        self.select_samples(target, self.p.strategy.samples(), rng);
        let [r0, r1, r2, r3, r4] = self.samples;
        let (pop, f) = (&self.pop, self.scale);
        let at = |i: usize, j: usize| pop[i * d + j];
        for j in 0..d {
            let cross = rng.random::<f64>() < self.p.recombination || j == fill;
            let t = if cross {
                match self.p.strategy {
                    Strategy::Best1bin => at(0, j) + f * (at(r0, j) - at(r1, j)),
                    Strategy::Rand1bin => at(r0, j) + f * (at(r1, j) - at(r2, j)),
                    Strategy::Currenttobest1bin => {
                        at(target, j) + f * (at(0, j) - at(target, j) + at(r0, j) - at(r1, j))
                    }
                    Strategy::Randtobest1bin => {
                        let b = at(r0, j) + f * (at(0, j) - at(r0, j));
                        b + f * (at(r1, j) - at(r2, j))
                    }
                    Strategy::Best2bin => {
                        at(0, j) + f * (at(r0, j) + at(r1, j) - at(r2, j) - at(r3, j))
                    }
                    Strategy::Rand2bin => {
                        at(r0, j) + f * (at(r1, j) + at(r2, j) - at(r3, j) - at(r4, j))
                    }
                }
            } else {
                at(target, j)
            };
            self.trials[row * d + j] = t;
        }
        for t in &mut self.trials[row * d..(row + 1) * d] {
            if !(0.0..=1.0).contains(t) {
                *t = rng.random::<f64>();
            }
        }
    }

    /// Whether member `i` is feasible (always, without constraints).
    fn feasible(&self, i: usize) -> bool {
        let k = self.constraints;
        self.cv[i * k..(i + 1) * k].iter().all(|&v| v == 0.0)
    }

    /// Swaps the best member into row 0 (SciPy `_promote_lowest_energy`: the first
    /// minimum; with constraints, of the feasible members, or without one the member of
    /// the least total violation).
    fn promote_lowest(&mut self) {
        let l = if self.constraints == 0 {
            (1..self.np).fold(0, |l, i| {
                if self.energy[i] < self.energy[l] {
                    i
                } else {
                    l
                }
            })
        } else {
            let k = self.constraints;
            let total = |i: usize| self.cv[i * k..(i + 1) * k].iter().sum::<f64>();
            let feasible: Vec<usize> = (0..self.np).filter(|&i| self.feasible(i)).collect();
            match feasible.first() {
                Some(&first) => feasible.iter().fold(first, |l, &i| {
                    if self.energy[i] < self.energy[l] {
                        i
                    } else {
                        l
                    }
                }),
                None => (1..self.np).fold(0, |l, i| if total(i) < total(l) { i } else { l }),
            }
        };
        if l != 0 {
            self.energy.swap(0, l);
            let d = self.bounds.dim();
            let (head, tail) = self.pop.split_at_mut(l * d);
            head[..d].swap_with_slice(&mut tail[..d]);
            let k = self.constraints;
            if k > 0 {
                let (head, tail) = self.cv.split_at_mut(l * k);
                head[..k].swap_with_slice(&mut tail[..k]);
            }
        }
    }

    /// Draws the generation's mutation factor `U[F_min, F_max)`.
    fn new_generation(&mut self, rng: &mut Rng) {
        let [lo, hi] = self.p.mutation;
        self.scale = if hi > lo {
            lo + (hi - lo) * rng.random::<f64>()
        } else {
            lo
        };
        self.generation += 1;
    }

    /// Puts trial `row` into slot `target` if its value is not worse (SciPy accepts ties);
    /// with constraints, by Lampinen's feasibility rules as SciPy's `_accept_trial`: a
    /// feasible trial beats an infeasible target, two feasible ones compare values, and an
    /// infeasible trial wins only if no constraint of it is violated more than the
    /// target's.
    fn accept(&mut self, target: usize, row: usize, value: f64) -> bool {
        let k = self.constraints;
        let better = if k == 0 {
            value <= self.energy[target]
        } else {
            let trial = &self.trial_cv[row * k..(row + 1) * k];
            let orig = &self.cv[target * k..(target + 1) * k];
            let (tf, of) = (trial.iter().all(|&v| v == 0.0), self.feasible(target));
            match (tf, of) {
                (true, true) => value <= self.energy[target],
                (true, false) => true,
                (false, _) => trial.iter().zip(orig).all(|(t, o)| t <= o),
            }
        };
        if !better {
            return false;
        }
        let d = self.bounds.dim();
        self.energy[target] = value;
        self.pop[target * d..(target + 1) * d]
            .copy_from_slice(&self.trials[row * d..(row + 1) * d]);
        if k > 0 {
            self.cv[target * k..(target + 1) * k]
                .copy_from_slice(&self.trial_cv[row * k..(row + 1) * k]);
        }
        true
    }

    /// Whether trial 0 of an immediate update is the new best: not worse than the best
    /// member by the same rules.
    fn beats_best(&self, value: f64) -> bool {
        if self.constraints == 0 {
            return value <= self.energy[0];
        }
        let k = self.constraints;
        let trial = &self.trial_cv[..k];
        match (trial.iter().all(|&v| v == 0.0), self.feasible(0)) {
            (true, true) => value <= self.energy[0],
            (true, false) => true,
            (false, true) => false,
            (false, false) => {
                trial.iter().sum::<f64>() <= self.cv[..k].iter().sum::<f64>()
            }
        }
    }
}

impl Search for DeRun {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        let d = self.bounds.dim();
        if self.energy.is_empty() {
            self.initial_population(rng);
            push_rows(&self.bounds, &self.pop, batch);
            self.pending = Pending::Initial;
            return;
        }
        match self.p.updating {
            Updating::Immediate => {
                if self.candidate == 0 {
                    self.new_generation(rng);
                }
                self.trials.resize(d, 0.0);
                self.make_trial(self.candidate, 0, rng);
            }
            Updating::Deferred => {
                self.new_generation(rng);
                self.trials.resize(self.np * d, 0.0);
                for i in 0..self.np {
                    self.make_trial(i, i, rng);
                }
            }
        }
        push_rows(&self.bounds, &self.trials, batch);
        self.pending = Pending::Trials;
    }

    fn tell(&mut self, _batch: &Batch, values: &[f64], _rng: &mut Rng) {
        match std::mem::replace(&mut self.pending, Pending::Nothing) {
            Pending::Nothing => {}
            Pending::Initial => {
                self.energy.clear();
                self.energy.extend_from_slice(values);
                std::mem::swap(&mut self.cv, &mut self.trial_cv);
                self.promote_lowest();
            }
            Pending::Trials => match self.p.updating {
                Updating::Immediate => {
                    let c = self.candidate;
                    let best = self.beats_best(values[0]);
                    if self.accept(c, 0, values[0]) && best {
                        self.promote_lowest();
                    }
                    self.candidate = (c + 1) % self.np;
                }
                Updating::Deferred => {
                    for (i, &v) in values.iter().enumerate() {
                        self.accept(i, i, v);
                    }
                    self.promote_lowest();
                }
            },
        }
    }

    /// The objective values, and with constraints each point's violations, which the
    /// selection reads by the feasibility rules (see the [module](super) docs).
    fn tell_evaluations(
        &mut self,
        batch: &Batch,
        evaluations: &Evaluations,
        rng: &mut Rng,
    ) -> optbench_core::Result<()> {
        self.constraints = evaluations.form().constraints;
        self.trial_cv.clear();
        let mut values = std::mem::take(&mut self.told);
        values.clear();
        for i in 0..evaluations.len() {
            let v = evaluations.objectives(i)[0];
            values.push(if v.is_finite() { v } else { f64::INFINITY });
            violations(evaluations.constraints(i), &mut self.trial_cv);
        }
        self.tell(batch, &values, rng);
        self.told = values;
        Ok(())
    }
}
