//! The state of one SPSO 2011 run and its ask/tell loop.

use super::params::{PsoParams, PsoUpdating};
use crate::domain;
use crate::feasibility::{Point, Rules, Scores};
use optbench_core::{Batch, Bounds, Rng, Search};
use rand::Rng as _;
use rand::seq::SliceRandom;

/// One run of SPSO 2011: positions, velocities, previous bests and the information links.
#[derive(Debug, Clone)]
pub struct PsoRun {
    p: PsoParams,
    bounds: Bounds,
    /// `S × n` each, row-major.
    x: Vec<f64>,
    v: Vec<f64>,
    best_x: Vec<f64>,
    /// The values and violations of the previous bests.
    best_f: Scores,
    /// The values and violations of the last told points.
    told: Scores,
    /// How points compare ([`PsoParams::feasibility`]).
    rules: Rules,
    /// `links[a * S + b]`: particle `a` informs particle `b`.
    links: Vec<bool>,
    /// Redraw the links before the next move (at the start and after an iteration
    /// that did not improve the swarm's best).
    relink: bool,
    moves: u64,
    /// Asynchronous updating: this iteration's order of the particles, the position in
    /// it, and the swarm's best value when the iteration began.
    order: Vec<usize>,
    next: usize,
    /// The swarm's best (value, total violation) when the iteration began.
    best_before: (f64, f64),
    /// Scratch: the centre `G` and the sampled point of one particle.
    g: Vec<f64>,
    u: Vec<f64>,
}

impl PsoRun {
    pub(super) fn new(p: PsoParams, bounds: &Bounds) -> Self {
        let (s, n) = (p.swarm, bounds.dim());
        PsoRun {
            bounds: bounds.clone(),
            x: vec![0.0; s * n],
            v: vec![0.0; s * n],
            best_x: vec![0.0; s * n],
            best_f: Scores::default(),
            told: Scores::default(),
            rules: Rules::new(p.feasibility, p.epsilon, n),
            links: vec![false; s * s],
            relink: true,
            moves: 0,
            order: (0..s).collect(),
            next: 0,
            best_before: (f64::INFINITY, 0.0),
            g: vec![0.0; n],
            u: vec![0.0; n],
            p,
        }
    }

    /// Iterations (moves of the whole swarm) completed after the initial positions.
    pub fn moves(&self) -> u64 {
        self.moves
    }

    /// The best previous position of the swarm and its value (none before the first
    /// tell): the best point told so far.
    pub fn best(&self) -> Option<(&[f64], f64)> {
        let n = self.bounds.dim();
        let i = self.swarm_best()?;
        Some((&self.best_x[i * n..(i + 1) * n], self.best_f.value(i)))
    }

    fn swarm_best(&self) -> Option<usize> {
        self.best_f.best(&self.rules)
    }

    /// SPSO 2011 initialisation: `x ~ U(lower, upper)` (an integer variable: each of
    /// its integers equally likely), `v ~ U(lower - x, upper - x)`.
    fn initialise(&mut self, rng: &mut Rng) {
        let n = self.bounds.dim();
        for (k, (x, v)) in self.x.iter_mut().zip(&mut self.v).enumerate() {
            let j = k % n;
            let (lo, hi) = (self.bounds.lower()[j], self.bounds.upper()[j]);
            *x = domain::uniform(&self.bounds, j, rng.random::<f64>()).min(hi);
            *v = (lo - *x) + (hi - lo) * rng.random::<f64>();
        }
    }

    /// Each particle informs itself and K particles drawn uniformly with replacement.
    fn draw_links(&mut self, rng: &mut Rng) {
        let s = self.p.swarm;
        self.links.fill(false);
        for a in 0..s {
            self.links[a * s + a] = true;
            for _ in 0..self.p.informants {
                let b = rng.random_range(0..s);
                self.links[a * s + b] = true;
            }
        }
    }

    /// The informant of `i` with the best previous position (`i` itself on ties).
    fn best_informant(&self, i: usize) -> usize {
        let s = self.p.swarm;
        (0..s).filter(|&a| self.links[a * s + i]).fold(i, |l, a| {
            if self.rules.less(self.best_f.point(a), self.best_f.point(l)) {
                a
            } else {
                l
            }
        })
    }

    /// Moves particle `i` (SPSO 2011): `p' = x + c U ⊗ (p - x)`, `l' = x + c U ⊗ (l - x)`,
    /// centre `G = (x + p' + l') / 3` (`(x + p') / 2` when `i` is its own best informant),
    /// `x'` uniform in the ball of centre `G` and radius `|G - x|`, `v ← w v + x' - x`,
    /// `x ← x + v`; then confinement: a coordinate outside the box is set to the bound
    /// and its velocity to `-0.5` times itself.
    fn move_particle(&mut self, i: usize, rng: &mut Rng) {
        let n = self.bounds.dim();
        let l = self.best_informant(i);
        let c = self.p.acceleration;
        let r = i * n..(i + 1) * n;
        let (x, p, lb) = (&self.x[r.clone()], &self.best_x[r.clone()], l * n);
        let mut radius2 = 0.0;
        for j in 0..n {
            let pp = x[j] + c * rng.random::<f64>() * (p[j] - x[j]);
            self.g[j] = if l == i {
                (x[j] + pp) / 2.0
            } else {
                let ll = x[j] + c * rng.random::<f64>() * (self.best_x[lb + j] - x[j]);
                (x[j] + pp + ll) / 3.0
            };
            radius2 += (self.g[j] - x[j]) * (self.g[j] - x[j]);
        }
        ball(&mut self.u, radius2.sqrt(), rng);
        let w = self.p.inertia;
        for j in 0..n {
            let k = i * n + j;
            let target = self.g[j] + self.u[j];
            let mut vel = w * self.v[k] + target - self.x[k];
            let mut pos = self.x[k] + vel;
            let (lo, hi) = (self.bounds.lower()[j], self.bounds.upper()[j]);
            if pos < lo || pos > hi || pos.is_nan() {
                pos = if pos > hi { hi } else { lo };
                vel *= -0.5;
            }
            self.x[k] = pos;
            self.v[k] = vel;
        }
        domain::round_integers(&self.bounds, &mut self.x[i * n..(i + 1) * n]);
    }
}

/// A point uniform in the ball of radius `r` around 0 (written into `u`): a direction
/// from `n` standard normals (Box-Muller), a radius `r U^(1/n)`.
fn ball(u: &mut [f64], r: f64, rng: &mut Rng) {
    let n = u.len();
    let mut norm2 = 0.0;
    for pair in u.chunks_mut(2) {
        let a = 1.0 - rng.random::<f64>(); // in (0, 1]
        let b = rng.random::<f64>();
        let m = (-2.0 * a.ln()).sqrt();
        let t = std::f64::consts::TAU * b;
        pair[0] = m * t.cos();
        if let Some(y) = pair.get_mut(1) {
            *y = m * t.sin();
        }
    }
    u.iter().for_each(|z| norm2 += z * z);
    let scale = if norm2 > 0.0 {
        r * rng.random::<f64>().powf(1.0 / n as f64) / norm2.sqrt()
    } else {
        0.0
    };
    u.iter_mut().for_each(|z| *z *= scale);
}

impl PsoRun {
    /// The swarm's best value and total violation.
    fn best_value(&self) -> (f64, f64) {
        self.swarm_best().map_or((f64::INFINITY, 0.0), |i| {
            (self.best_f.value(i), self.best_f.violation(i))
        })
    }

    /// Begins an iteration: redraws the links if the last one did not improve.
    fn begin_iteration(&mut self, rng: &mut Rng) {
        if self.relink {
            self.draw_links(rng);
        }
        self.best_before = self.best_value();
    }

    /// Ends an iteration: the links are redrawn next time unless the best improved.
    fn end_iteration(&mut self) {
        let point = |(value, violation): (f64, f64)| Point {
            value,
            violation,
            violations: &[],
        };
        let improved = self
            .rules
            .less(point(self.best_value()), point(self.best_before));
        self.relink = !improved;
        self.moves += 1;
    }

    /// Particle `i`'s new position (told point `k`): its previous best if strictly
    /// better (by the rules on a constrained problem).
    fn update_best(&mut self, i: usize, k: usize) {
        let n = self.bounds.dim();
        if self.rules.less(self.told.point(k), self.best_f.point(i)) {
            self.best_f.set(i, &self.told, k);
            self.best_x[i * n..(i + 1) * n].copy_from_slice(&self.x[i * n..(i + 1) * n]);
        }
    }
}

impl Search for PsoRun {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        let n = self.bounds.dim();
        if self.best_f.is_empty() {
            self.initialise(rng);
            for row in self.x.chunks_exact(n) {
                batch.push(row);
            }
            return;
        }
        match self.p.updating {
            PsoUpdating::Synchronous => {
                self.begin_iteration(rng);
                for i in 0..self.p.swarm {
                    self.move_particle(i, rng);
                }
                for row in self.x.chunks_exact(n) {
                    batch.push(row);
                }
            }
            PsoUpdating::Asynchronous => {
                if self.next == 0 {
                    self.begin_iteration(rng);
                    self.order.shuffle(rng);
                }
                let i = self.order[self.next];
                self.move_particle(i, rng);
                batch.push(&self.x[i * n..(i + 1) * n]);
            }
        }
    }

    crate::feasibility::tell_then_select! {
        fn tell;
        /// The values and, on a constrained problem, the violations that the previous and
        /// informants' bests are chosen by (see the [module](super) docs).
        fn tell_evaluations;
    }
}

impl PsoRun {
    /// Updates the previous bests from the told points (`self.told`; every point of the
    /// batch is a particle's, so the batch itself is not read).
    fn select(&mut self, _batch: &Batch) {
        self.rules.observe(&self.told);
        if self.best_f.is_empty() {
            std::mem::swap(&mut self.best_f, &mut self.told);
            self.best_x.copy_from_slice(&self.x);
            self.relink = true;
            return;
        }
        match self.p.updating {
            PsoUpdating::Synchronous => {
                for i in 0..self.told.len() {
                    self.update_best(i, i);
                }
                self.end_iteration();
            }
            PsoUpdating::Asynchronous => {
                self.update_best(self.order[self.next], 0);
                self.next += 1;
                if self.next == self.p.swarm {
                    self.next = 0;
                    self.end_iteration();
                }
            }
        }
    }
}
