//! The state of one DE run and its ask/tell loop.

use super::params::{DeParams, Init, Strategy, Updating};
use crate::feasibility::{Rules, Scores};
use optbench_core::limits::try_with_capacity;
use optbench_core::{Batch, Bounds, Domain, Rng, Search};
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
    /// The members' values and violations (row 0 the best once told).
    members: Scores,
    /// The trials of the last ask (one row when updating is immediate), unit coordinates.
    trials: Vec<f64>,
    /// The next target (immediate updating).
    candidate: usize,
    /// The mutation factor of the current generation.
    scale: f64,
    generation: u64,
    samples: [usize; 5],
    /// The values and violations of the last told points (kept: no allocation per tell).
    told: Scores,
    /// How points compare ([`DeParams::feasibility`]).
    rules: Rules,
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
            members: Scores::try_with_capacity(np, what("values"))?,
            trials: try_with_capacity(values, what("trials"))?,
            candidate: 0,
            scale: p.mutation[0],
            generation: 0,
            samples: [0; 5],
            told: Scores::try_with_capacity(np, what("told values"))?,
            rules: Rules::new(p.feasibility, p.epsilon, bounds.dim()),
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
        let e = (!self.members.is_empty()).then(|| self.members.value(0))?;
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

    /// Swaps the best member into row 0 (SciPy `_promote_lowest_energy`: the first
    /// minimum; with constraints, the first ranked first by the rules: for Lampinen's,
    /// SciPy's, the feasible member of least value, or without one the member of the
    /// least total violation).
    fn promote_lowest(&mut self) {
        let l = self.members.best(&self.rules).unwrap_or(0);
        if l != 0 {
            self.members.swap(0, l);
            let d = self.bounds.dim();
            let (head, tail) = self.pop.split_at_mut(l * d);
            head[..d].swap_with_slice(&mut tail[..d]);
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

    /// Puts told trial `row` into slot `target` if it is not worse (SciPy accepts ties):
    /// without constraints, a value `<=` the target's; with them, by the rules
    /// ([`Rules::replaces`]; Lampinen's is SciPy's `_accept_trial`).
    fn accept(&mut self, target: usize, row: usize) -> bool {
        if !self
            .rules
            .replaces(self.told.point(row), self.members.point(target))
        {
            return false;
        }
        let d = self.bounds.dim();
        self.members.set(target, &self.told, row);
        self.pop[target * d..(target + 1) * d]
            .copy_from_slice(&self.trials[row * d..(row + 1) * d]);
        true
    }

    /// Selection on the told points (`self.told`; the trials are kept in `self.trials`,
    /// so the batch itself is not read).
    fn select(&mut self, _batch: &Batch) {
        self.rules.observe(&self.told);
        match std::mem::replace(&mut self.pending, Pending::Nothing) {
            Pending::Nothing => {}
            Pending::Initial => {
                std::mem::swap(&mut self.members, &mut self.told);
                self.promote_lowest();
            }
            Pending::Trials => match self.p.updating {
                Updating::Immediate => {
                    // SciPy: a trial that replaced its target and is not worse than the
                    // best member (by the same rule) is promoted.
                    let c = self.candidate;
                    let best = self
                        .rules
                        .replaces(self.told.point(0), self.members.point(0));
                    if self.accept(c, 0) && best {
                        self.promote_lowest();
                    }
                    self.candidate = (c + 1) % self.np;
                }
                Updating::Deferred => {
                    for i in 0..self.told.len() {
                        self.accept(i, i);
                    }
                    self.promote_lowest();
                }
            },
        }
    }
}

impl Search for DeRun {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        let d = self.bounds.dim();
        if self.members.is_empty() {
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

    crate::feasibility::tell_then_select! {
        fn tell;
        /// The objective values, and with constraints each point's violations, which the
        /// selection reads by the feasibility rules (see the [module](super) docs).
        fn tell_evaluations;
    }
}
