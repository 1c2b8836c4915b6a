//! The state of one GA run and its ask/tell loop (COA.md §10.3-10.4).

use super::params::{Crossover, GaParams, Scheme};
use crate::domain;
use crate::feasibility::{Rules, Scores};
use optbench_core::{Batch, Bounds, Domain, Rng, Search};
use rand::Rng as _;
use rand::seq::SliceRandom;

/// What the last ask proposed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Pending {
    Nothing,
    Initial,
    Children,
}

/// One run of the GA: the current population with its costs and the next one in making.
#[derive(Debug, Clone)]
pub struct GaRun {
    p: GaParams,
    elites: usize,
    n_cross: usize,
    n_mutate: usize,
    bounds: Bounds,
    generation: u64,
    pending: Pending,
    pop: Vec<f64>,
    /// The members' values and violations.
    cost: Scores,
    next: Vec<f64>,
    next_cost: Scores,
    /// The values and violations of the last told points.
    told: Scores,
    /// How points compare ([`GaParams::feasibility`]).
    rules: Rules,
    order: Vec<usize>,
    expectation: Vec<f64>,
    parents: Vec<usize>,
}

impl GaRun {
    pub(super) fn new(p: GaParams, bounds: &Bounds) -> Self {
        let elites = p.elites();
        let rest = p.pop_size - elites;
        // MATLAB: nXoverKids = round(CrossoverFraction * (P - E)).
        let n_cross = ((p.crossover_fraction * rest as f64).round() as usize).min(rest);
        GaRun {
            elites,
            n_cross,
            n_mutate: rest - n_cross,
            bounds: bounds.clone(),
            generation: 0,
            pending: Pending::Nothing,
            pop: Vec::new(),
            cost: Scores::default(),
            next: Vec::new(),
            next_cost: Scores::default(),
            told: Scores::default(),
            rules: Rules::new(p.feasibility, p.epsilon, bounds.dim()),
            order: Vec::new(),
            expectation: Vec::new(),
            parents: Vec::new(),
            p,
        }
    }

    /// Generations produced after the initial population.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The crossover and mutation children per generation (`matlab` scheme; the
    /// `textbook` scheme makes `pop_size - elites` children of either kind).
    pub fn children(&self) -> (usize, usize) {
        (self.n_cross, self.n_mutate)
    }

    /// The best member of the current population and its cost (none before the first
    /// tell), ranked by the rules on a constrained problem. With at least one elite it
    /// is the best point told so far.
    pub fn best(&self) -> Option<(&[f64], f64)> {
        let d = self.dim();
        let (cost, rules) = (&self.cost, &self.rules);
        let i = (0..cost.len()).min_by(|&a, &b| rules.cmp(cost.point(a), cost.point(b)))?;
        Some((&self.pop[i * d..(i + 1) * d], self.cost.value(i)))
    }

    fn dim(&self) -> usize {
        self.bounds.dim()
    }

    /// MATLAB `fitscalingrank` then `selectionstochunif` (COA.md §10.3): the individual
    /// of rank `r` (1 = best) expects `n r^(-1/2) / Σ_s s^(-1/2)` of the `n` parents;
    /// one offset `U / n` and `n` pointers `1/n` apart on the cumulative expectation pick
    /// them; the list is then shuffled (MATLAB `stepGA` shuffles the selected parents).
    fn select_parents(&mut self, n: usize, rng: &mut Rng) {
        let pop = self.p.pop_size;
        self.expectation.clear();
        self.expectation.resize(pop, 0.0);
        for (r, &i) in self.order.iter().enumerate() {
            self.expectation[i] = 1.0 / ((r + 1) as f64).sqrt();
        }
        let total: f64 = self.expectation.iter().sum();
        let step = 1.0 / n as f64;
        let mut position = rng.random::<f64>() * step;
        let mut cumulative = self.expectation[0] / total;
        let mut j = 0;
        self.parents.clear();
        for _ in 0..n {
            while position >= cumulative && j + 1 < pop {
                j += 1;
                cumulative += self.expectation[j] / total;
            }
            self.parents.push(j);
            position += step;
        }
        self.parents.shuffle(rng);
    }

    /// Binary tournament: two uniform draws with replacement, the lower cost (by the
    /// rules) wins (the first drawn on ties).
    fn tournament(&self, rng: &mut Rng) -> usize {
        let a = rng.random_range(0..self.p.pop_size);
        let b = rng.random_range(0..self.p.pop_size);
        if self.rules.less(self.cost.point(b), self.cost.point(a)) {
            b
        } else {
            a
        }
    }

    /// Appends one or two children of parents `a` and `b` to `next`.
    fn cross(&mut self, a: usize, b: usize, two: bool, rng: &mut Rng) {
        let d = self.dim();
        let start = self.next.len();
        self.next.resize(start + d * (1 + usize::from(two)), 0.0);
        let (p1, p2) = (&self.pop[a * d..(a + 1) * d], &self.pop[b * d..(b + 1) * d]);
        let (c1, c2) = self.next[start..].split_at_mut(d);
        for j in 0..d {
            let (x, y) = match self.p.crossover {
                Crossover::Scattered => {
                    if rng.random::<f64>() < 0.5 {
                        (p1[j], p2[j])
                    } else {
                        (p2[j], p1[j])
                    }
                }
                Crossover::Blend => {
                    let t = rng.random::<f64>();
                    match self.bounds.domain(j) {
                        Domain::Continuous => {
                            (t * p1[j] + (1.0 - t) * p2[j], (1.0 - t) * p1[j] + t * p2[j])
                        }
                        // The nearest integers of the blends, between the parents.
                        Domain::Integer => (
                            (t * p1[j] + (1.0 - t) * p2[j]).round(),
                            ((1.0 - t) * p1[j] + t * p2[j]).round(),
                        ),
                        // Categories do not blend: each parent's with probability 1/2.
                        Domain::Categorical(_) if t < 0.5 => (p1[j], p2[j]),
                        Domain::Categorical(_) => (p2[j], p1[j]),
                    }
                }
            };
            c1[j] = x;
            if let Some(c) = c2.get_mut(j) {
                *c = y;
            }
        }
        let lo = self.bounds.lower();
        let hi = self.bounds.upper();
        for c in self.next[start..].chunks_exact_mut(d) {
            // A blend of two in-bound parents is in bounds up to rounding; keep it exact.
            for ((x, &l), &h) in c.iter_mut().zip(lo).zip(hi) {
                *x = x.clamp(l, h);
            }
        }
    }

    /// Resets each gene of the child in `next` starting at `start` with probability
    /// `mutation_rate` to a uniform draw in its interval (MATLAB `mutationuniform`): an
    /// integer gene to one of its integers, a categorical gene to one of its other
    /// categories (each equally likely).
    fn mutate(&mut self, start: usize, rng: &mut Rng) {
        let d = self.dim();
        for (j, x) in self.next[start..start + d].iter_mut().enumerate() {
            if rng.random::<f64>() < self.p.mutation_rate {
                let u = rng.random::<f64>();
                *x = match self.bounds.domain(j) {
                    Domain::Categorical(_) => domain::other_category(&self.bounds, j, *x, u),
                    _ => domain::uniform(&self.bounds, j, u),
                };
            }
        }
    }

    /// Builds the next population: elites (with their costs), then the children.
    fn breed(&mut self, rng: &mut Rng) {
        let d = self.dim();
        self.order.clear();
        self.order.extend(0..self.p.pop_size);
        let (cost, rules) = (&self.cost, &self.rules);
        self.order
            .sort_by(|&a, &b| rules.cmp(cost.point(a), cost.point(b)));
        self.next.clear();
        self.next_cost.clear();
        for k in 0..self.elites {
            let i = self.order[k];
            self.next.extend_from_slice(&self.pop[i * d..(i + 1) * d]);
            self.next_cost.push_from(&self.cost, i);
        }
        match self.p.scheme {
            Scheme::Matlab => {
                self.select_parents(2 * self.n_cross + self.n_mutate, rng);
                for k in 0..self.n_cross {
                    let (a, b) = (self.parents[2 * k], self.parents[2 * k + 1]);
                    self.cross(a, b, false, rng);
                }
                for k in 0..self.n_mutate {
                    let start = self.next.len();
                    let parent = self.parents[2 * self.n_cross + k];
                    self.next
                        .extend_from_slice(&self.pop[parent * d..(parent + 1) * d]);
                    self.mutate(start, rng);
                }
            }
            Scheme::Textbook => {
                let target = self.p.pop_size * d;
                while self.next.len() < target {
                    let (a, b) = (self.tournament(rng), self.tournament(rng));
                    let two = target - self.next.len() >= 2 * d;
                    let start = self.next.len();
                    if rng.random::<f64>() < self.p.crossover_fraction {
                        self.cross(a, b, two, rng);
                    } else {
                        self.next.extend_from_slice(&self.pop[a * d..(a + 1) * d]);
                        if two {
                            self.next.extend_from_slice(&self.pop[b * d..(b + 1) * d]);
                        }
                    }
                    for c in (start..self.next.len()).step_by(d) {
                        self.mutate(c, rng);
                    }
                }
            }
        }
    }
}

impl Search for GaRun {
    /// The first ask is the initial population (`pop_size` uniform points); each later
    /// ask is one generation's `pop_size - elites` children (the elites keep their known
    /// costs). Empty after `max_iter` generations, if limited.
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        let d = self.dim();
        if self.pop.is_empty() {
            for _ in 0..self.p.pop_size {
                batch.push_with(|j| domain::uniform(&self.bounds, j, rng.random::<f64>()));
            }
            self.pending = Pending::Initial;
            return;
        }
        if self.p.max_iter.is_some_and(|m| self.generation >= m) {
            return;
        }
        self.generation += 1;
        self.breed(rng);
        for child in self.next[self.elites * d..].chunks_exact(d) {
            batch.push(child);
        }
        self.pending = Pending::Children;
    }

    crate::feasibility::tell_then_select! {
        fn tell;
        /// The values and, on a constrained problem, the violations that the ranking reads
        /// (see the [module](super) docs).
        fn tell_evaluations;
    }
}

impl GaRun {
    /// Takes the told points (`self.told`, of `batch`) into the population.
    fn select(&mut self, batch: &Batch) {
        self.rules.observe(&self.told);
        match self.pending {
            Pending::Nothing => return,
            Pending::Initial => {
                self.pop.clear();
                self.cost.clear();
                for (k, x) in batch.rows().enumerate() {
                    self.pop.extend_from_slice(x);
                    self.cost.push_from(&self.told, k);
                }
            }
            Pending::Children => {
                for k in 0..self.p.pop_size - self.elites {
                    self.next_cost.push_from(&self.told, k);
                }
                std::mem::swap(&mut self.pop, &mut self.next);
                std::mem::swap(&mut self.cost, &mut self.next_cost);
            }
        }
        self.pending = Pending::Nothing;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    /// Stochastic uniform sampling gives individual `i` either `floor(e_i)` or
    /// `ceil(e_i)` of the `n` parents, where `e_i = n r_i^(-1/2) / Σ_s s^(-1/2)` and
    /// `r_i` is its rank (Baker 1987; MATLAB `fitscalingrank` + `selectionstochunif`).
    #[test]
    fn stochastic_uniform_respects_rank_expectations() {
        let bounds = Bounds::uniform(1, 0.0, 1.0).unwrap();
        let p = GaParams {
            pop_size: 10,
            ..GaParams::default()
        };
        let mut run = GaRun::new(p, &bounds);
        // Costs in a scrambled order: ranks 1..10 are individuals 3, 7, 0, ...
        let cost = vec![3.0, 9.0, 5.0, 1.0, 8.0, 6.0, 10.0, 2.0, 7.0, 4.0];
        run.cost.read_values(&cost);
        run.pop = vec![0.5; 10];
        run.order = (0..10).collect();
        run.order.sort_by(|&a, &b| cost[a].total_cmp(&cost[b]));
        let n = 23;
        let total: f64 = (1..=10).map(|r| 1.0 / f64::from(r).sqrt()).sum();
        let mut rng = Rng::seed_from_u64(5);
        for _ in 0..200 {
            run.select_parents(n, &mut rng);
            assert_eq!(run.parents.len(), n);
            for (i, &c) in cost.iter().enumerate() {
                let rank = c as usize; // costs are 1..10, so cost = rank
                let e = n as f64 / (rank as f64).sqrt() / total;
                let got = run.parents.iter().filter(|&&p| p == i).count() as f64;
                assert!(got == e.floor() || got == e.ceil(), "ind {i}: {got} vs {e}");
            }
        }
    }

    /// MATLAB's split, hand-computed: P = 200, E = ceil(0.05 · 200) = 10,
    /// round(0.8 · 190) = 152 crossover and 38 mutation children (COA.md §10.3); the
    /// documentation example P = 20, E = 2: 14 and 4 (COA.md §10.1).
    #[test]
    fn matlab_children_split() {
        let bounds = Bounds::uniform(1, 0.0, 1.0).unwrap();
        assert_eq!(GaRun::new(GaParams::paper(), &bounds).children(), (152, 38));
        let p = GaParams {
            pop_size: 20,
            elite_count: Some(2),
            ..GaParams::default()
        };
        assert_eq!(GaRun::new(p, &bounds).children(), (14, 4));
    }
}
