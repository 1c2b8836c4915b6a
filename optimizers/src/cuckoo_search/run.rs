//! The state of one cuckoo search run and its ask/tell loop (Yang's `cuckoo_search.m`).

use super::levy::{mantegna_sigma, step};
use super::params::CuckooParams;
use crate::feasibility::{Point, Rules, Scores};
use crate::normal;
use optbench_core::{Batch, Bounds, Rng, Search};
use rand::Rng as _;
use rand::seq::SliceRandom;

/// Which step the next ask makes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Phase {
    /// The initial nests (ask 1).
    Initial,
    /// Levy flights of every nest towards/around the best (`get_cuckoos`).
    Levy,
    /// Discovery of nests by a fraction pa (`empty_nests`).
    Discovery,
}

/// One cuckoo search run: the nests, their values, the best nest, the candidates in
/// flight.
#[derive(Debug, Clone)]
pub struct CuckooRun {
    p: CuckooParams,
    bounds: Bounds,
    sigma_u: f64,
    phase: Phase,
    nests: Vec<f64>,
    /// The nests' values and violations.
    fitness: Scores,
    best: Vec<f64>,
    fmin: f64,
    /// The best nest's total violation.
    best_violation: f64,
    /// The values and violations of the last told points.
    told: Scores,
    /// How points compare ([`CuckooParams::feasibility`]).
    rules: Rules,
    candidates: Vec<f64>,
    /// The nests whose candidate was asked, in batch order.
    asked: Vec<usize>,
    pending: Option<Phase>,
    perm_a: Vec<usize>,
    perm_b: Vec<usize>,
    noise: Vec<f64>,
    asks: u64,
    generation: u64,
}

impl CuckooRun {
    pub(super) fn new(p: CuckooParams, bounds: &Bounds) -> Self {
        let n = p.nests;
        let d = bounds.dim();
        CuckooRun {
            sigma_u: mantegna_sigma(p.beta),
            bounds: bounds.clone(),
            phase: Phase::Initial,
            nests: vec![0.0; n * d],
            fitness: Scores::default(),
            best: vec![0.0; d],
            fmin: f64::INFINITY,
            best_violation: 0.0,
            told: Scores::default(),
            rules: Rules::new(p.feasibility, p.epsilon, d),
            candidates: vec![0.0; n * d],
            asked: Vec::with_capacity(n),
            pending: None,
            perm_a: (0..n).collect(),
            perm_b: (0..n).collect(),
            noise: vec![0.0; 3 * d],
            asks: 0,
            generation: 0,
            p,
        }
    }

    /// Yang and Deb's generations completed (a Levy ask and a discovery ask each).
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The best nest and its value (none before the first tell).
    pub fn best(&self) -> Option<(&[f64], f64)> {
        (self.phase != Phase::Initial).then_some((&self.best[..], self.fmin))
    }

    fn dim(&self) -> usize {
        self.bounds.dim()
    }

    /// `get_cuckoos`: `s + alpha (u / |v|^(1/beta)) (s - best) r`, per coordinate with
    /// `u ~ N(0, sigma_u^2)`, `v, r ~ N(0, 1)` (drawn as d values of u, of v, then of r
    /// for each nest in turn), clipped to the box.
    fn levy(&mut self, rng: &mut Rng) {
        let d = self.dim();
        for i in 0..self.p.nests {
            normal::fill(rng, &mut self.noise);
            let (u, rest) = self.noise.split_at(d);
            let (v, r) = rest.split_at(d);
            let s = &self.nests[i * d..(i + 1) * d];
            let c = &mut self.candidates[i * d..(i + 1) * d];
            for j in 0..d {
                let l = step(u[j], v[j], self.sigma_u, self.p.beta);
                c[j] = s[j] + self.p.alpha * l * (s[j] - self.best[j]) * r[j];
            }
            self.bounds.clip(c);
        }
    }

    /// `empty_nests`: `K = rand(n, d) > pa`, one scalar `r ~ U[0, 1)`, two random
    /// permutations P, Q of the nests; candidate `i = s_i + r (s_P(i) - s_Q(i)) K_i`,
    /// clipped to the box.
    fn discovery(&mut self, rng: &mut Rng) {
        let d = self.dim();
        let n = self.p.nests;
        // K first (n x d uniforms, nest by nest), held as 0/1 in the candidates.
        for c in &mut self.candidates {
            *c = if rng.random::<f64>() > self.p.pa {
                1.0
            } else {
                0.0
            };
        }
        let r = rng.random::<f64>();
        self.perm_a.shuffle(rng);
        self.perm_b.shuffle(rng);
        for i in 0..n {
            let (a, b) = (self.perm_a[i], self.perm_b[i]);
            for j in 0..d {
                let k = self.candidates[i * d + j];
                let diff = self.nests[a * d + j] - self.nests[b * d + j];
                self.candidates[i * d + j] = self.nests[i * d + j] + r * diff * k;
            }
            self.bounds.clip(&mut self.candidates[i * d..(i + 1) * d]);
        }
    }

    /// Pushes the candidates that differ from their nest (a candidate equal to its nest
    /// has a known value and is not asked again).
    fn push_moved(&mut self, batch: &mut Batch) {
        let d = self.dim();
        self.asked.clear();
        for i in 0..self.p.nests {
            let c = &self.candidates[i * d..(i + 1) * d];
            if c != &self.nests[i * d..(i + 1) * d] {
                batch.push(c);
                self.asked.push(i);
            }
        }
    }
}

impl Search for CuckooRun {
    /// Ask 1: the `nests` initial nests, uniform in the box. Then asks alternate: the
    /// Levy flights of all nests, then the discovery step; each asks only the candidates
    /// that moved (at most `nests`; the best nest's Levy flight has zero length, so
    /// usually `nests - 1` and `nests`). A phase where no candidate moves is skipped; if
    /// two phases in a row move nothing (every nest identical), the ask is empty and the
    /// run ends.
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        if self.p.max_iter.is_some_and(|m| self.asks >= m) {
            return;
        }
        if self.phase == Phase::Initial {
            for _ in 0..self.p.nests {
                batch.push_with(|j| self.bounds.from_unit(j, rng.random::<f64>()));
            }
            self.asks += 1;
            self.pending = Some(Phase::Initial);
            return;
        }
        for _ in 0..2 {
            let phase = self.phase;
            match phase {
                Phase::Levy => self.levy(rng),
                _ => self.discovery(rng),
            }
            self.push_moved(batch);
            if !batch.is_empty() {
                self.asks += 1;
                self.pending = Some(phase);
                return;
            }
            self.finish(phase);
        }
    }

    crate::feasibility::tell_then_select! {
        /// Greedy replacement as Yang's `get_best_nest`: a candidate replaces its nest when
        /// its value is `<=` the nest's (on a constrained problem: when the rules let it,
        /// [`Rules::replaces`]). After the discovery phase (and the initial nests) the best
        /// nest is updated if the best nest ranks strictly before it.
        fn tell;
        /// The values and, on a constrained problem, the violations that the replacement
        /// and the best nest read (see the [module](super) docs).
        fn tell_evaluations;
    }
}

impl CuckooRun {
    /// Takes the told points (`self.told`, of `batch`) into the nests.
    fn select(&mut self, batch: &Batch) {
        let Some(phase) = self.pending.take() else {
            return;
        };
        self.rules.observe(&self.told);
        let d = self.dim();
        if phase == Phase::Initial {
            self.fitness.clear();
            for (i, x) in batch.rows().enumerate().take(self.p.nests) {
                self.nests[i * d..(i + 1) * d].copy_from_slice(x);
                self.fitness.push_from(&self.told, i);
            }
        } else {
            for (k, &i) in self.asked.iter().enumerate() {
                if self
                    .rules
                    .replaces(self.told.point(k), self.fitness.point(i))
                {
                    self.fitness.set(i, &self.told, k);
                    let (nest, cand) = (&mut self.nests, &self.candidates);
                    nest[i * d..(i + 1) * d].copy_from_slice(&cand[i * d..(i + 1) * d]);
                }
            }
        }
        self.finish(phase);
    }

    /// Ends a phase: the next phase, and the best nest after the initial nests or a
    /// discovery step (Yang updates `bestnest` only there).
    fn finish(&mut self, phase: Phase) {
        let d = self.dim();
        self.phase = match phase {
            Phase::Initial | Phase::Discovery => Phase::Levy,
            Phase::Levy => Phase::Discovery,
        };
        if phase == Phase::Levy {
            return;
        }
        if phase == Phase::Discovery {
            self.generation += 1;
        }
        let (fitness, rules) = (&self.fitness, &self.rules);
        let k = (0..fitness.len())
            .min_by(|&a, &b| rules.cmp(fitness.point(a), fitness.point(b)))
            .unwrap_or(0);
        let best = Point {
            value: self.fmin,
            violation: self.best_violation,
            violations: &[],
        };
        if phase == Phase::Initial || rules.less(fitness.point(k), best) {
            self.fmin = fitness.value(k);
            self.best_violation = fitness.violation(k);
            self.best.copy_from_slice(&self.nests[k * d..(k + 1) * d]);
        }
    }
}
