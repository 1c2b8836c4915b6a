//! One run of a genetic algorithm of this module: pymoo 0.6.2's `GeneticAlgorithm` loop
//! (sampling, then mating by tournament, SBX and PM with duplicate elimination, then
//! survival of the merged population), with NSGA-II's or SMS-EMOA's survival.

use super::Survival;
use super::hypervolume::contributions;
use super::params::GeneticParams;
use super::sort::{crowding_distance, dominance, fronts};
use super::variation::{Pm, Sbx, duplicate, pm, round_integers, sample, sbx};
use optbench_core::{Batch, Bounds, Evaluations, Rng, Search};
use rand::Rng as _;
use rand::seq::SliceRandom;
use std::cmp::Ordering;

/// pymoo's `n_max_iterations` of `Mating`: matings tried a generation to fill it with
/// children that are not duplicates.
const MAX_MATINGS: usize = 100;

/// pymoo SMS-EMOA's `eps`: the reference point is `1 + eps` in every normalised objective.
const SMS_EPS: f64 = 10.0;

/// What the last ask proposed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Pending {
    Nothing,
    Initial,
    Offspring,
}

/// The state of one run: the population (rows of `dim` variables), its objectives
/// (`m` a row), total constraint violations and crowding distances, and the children of
/// the last ask.
#[derive(Debug, Clone)]
pub struct GeneticRun {
    survival: Survival,
    bounds: Bounds,
    pop_size: usize,
    offspring: usize,
    crossover_prob: f64,
    mutation_prob: f64,
    eliminate_duplicates: bool,
    sbx: Sbx,
    pm: Pm,
    pending: Pending,
    /// Objectives a point (1 until told otherwise).
    m: usize,
    /// Whether the problem has constraints (pymoo's `has_constraints`: the feasible
    /// points survive first).
    constrained: bool,
    x: Vec<f64>,
    f: Vec<f64>,
    cv: Vec<f64>,
    crowding: Vec<f64>,
    /// The points of the last ask, rows of `dim`.
    asked: Vec<f64>,
    told_f: Vec<f64>,
    told_cv: Vec<f64>,
    generation: u64,
    /// The population's rows and those of the current round of breeding (the children
    /// kept before it, then its rows so far), which a new row must not duplicate.
    members: RowIndex,
    round: RowIndex,
}

/// Rows (copied) ordered by their first variable, so that a duplicate test by pymoo's
/// rule ([`duplicate`]) compares a row only with the rows whose first variable is
/// within `1e-16` of its own: `O(log n)` to find them, instead of one test a row.
#[derive(Debug, Clone, Default)]
struct RowIndex {
    dim: usize,
    rows: Vec<f64>,
    /// `(first variable, row)`, by increasing first variable.
    keys: Vec<(f64, usize)>,
}

impl RowIndex {
    /// The index of `rows` (`dim` a row), rebuilt in place.
    fn build(&mut self, dim: usize, rows: &[f64]) {
        self.dim = dim;
        self.rows.clear();
        self.rows.extend_from_slice(rows);
        self.keys.clear();
        self.keys
            .extend(rows.chunks_exact(dim).enumerate().map(|(r, x)| (x[0], r)));
        self.keys.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    }

    /// Adds a row.
    fn insert(&mut self, x: &[f64]) {
        let r = self.keys.len();
        self.rows.extend_from_slice(x);
        let at = self.keys.partition_point(|k| k.0 <= x[0]);
        self.keys.insert(at, (x[0], r));
    }

    /// Whether `x` duplicates a row of the index ([`duplicate`]). `duplicate` rejects a
    /// pair as soon as the squared difference of the first variables exceeds `1e-32`;
    /// that difference grows with the distance of the first variables (rounding is
    /// monotone), so the rows it accepts are one run of `keys` around `x[0]`.
    fn contains(&self, x: &[f64]) -> bool {
        let a = x[0];
        let near = |b: f64| (a - b) * (a - b) <= 1e-32;
        let start = self.keys.partition_point(|k| k.0 < a && !near(k.0));
        let d = self.dim;
        self.keys[start..]
            .iter()
            .take_while(|k| near(k.0))
            .any(|&(_, r)| duplicate(x, &self.rows[r * d..(r + 1) * d]))
    }
}

impl GeneticRun {
    /// A run of `p` (checked) with `survival` on `bounds`.
    pub(super) fn new(p: &GeneticParams, survival: Survival, bounds: &Bounds) -> Self {
        GeneticRun {
            survival,
            bounds: bounds.clone(),
            pop_size: p.pop_size,
            offspring: p.offspring.unwrap_or(survival.offspring(p.pop_size)),
            crossover_prob: p.crossover_prob,
            mutation_prob: p.mutation_prob,
            eliminate_duplicates: p.eliminate_duplicates,
            sbx: p.sbx(),
            pm: p.pm(bounds.dim()),
            pending: Pending::Nothing,
            m: 1,
            constrained: false,
            x: Vec::new(),
            f: Vec::new(),
            cv: Vec::new(),
            crowding: Vec::new(),
            asked: Vec::new(),
            told_f: Vec::new(),
            told_cv: Vec::new(),
            generation: 0,
            members: RowIndex::default(),
            round: RowIndex::default(),
        }
    }

    /// The members of the population.
    pub fn population(&self) -> usize {
        self.cv.len()
    }

    /// Generations bred after the initial population.
    pub fn generation(&self) -> u64 {
        self.generation
    }

    /// The children a generation breeds.
    pub fn offspring(&self) -> usize {
        self.offspring
    }

    fn dim(&self) -> usize {
        self.bounds.dim()
    }

    fn objectives(&self, i: usize) -> &[f64] {
        &self.f[i * self.m..(i + 1) * self.m]
    }

    /// Appends to `self.asked` each row of `rows` (`dim` a row) that duplicates no
    /// earlier row of `rows`, member of the population or child kept before (all of them
    /// when duplicates are not eliminated), until `self.asked` holds `wanted` rows.
    /// Returns how many it holds. The population's index ([`RowIndex`]) is built by the
    /// caller, once for all rounds of a generation.
    fn keep_new(&mut self, rows: &[f64], wanted: usize) -> usize {
        let d = self.dim();
        let mut kept = self.asked.len() / d;
        if !self.eliminate_duplicates {
            let take = (wanted.saturating_sub(kept)).min(rows.len() / d);
            self.asked.extend_from_slice(&rows[..take * d]);
            return kept + take;
        }
        self.round.build(d, &self.asked);
        for row in rows.chunks_exact(d) {
            if kept == wanted {
                break;
            }
            if !self.members.contains(row) && !self.round.contains(row) {
                self.asked.extend_from_slice(row);
                kept += 1;
            }
            self.round.insert(row);
        }
        kept
    }

    /// The initial population: `pop_size` random points (integers for integer
    /// variables), without duplicates when they are eliminated (pymoo's `Initialization`).
    fn sample_population(&mut self, rng: &mut Rng) {
        let d = self.dim();
        let mut rows = vec![0.0; self.pop_size * d];
        for row in rows.chunks_exact_mut(d) {
            sample(&self.bounds, rng, row);
        }
        self.asked.clear();
        self.members.build(d, &self.x);
        self.keep_new(&rows, self.pop_size);
    }

    /// The winner of the binary tournament of members `a` and `b` (pymoo's
    /// `binary_tournament` and `cv_and_dom_tournament`): with an infeasible one, the
    /// smaller total violation; of two feasible ones, the dominating one; else NSGA-II the
    /// larger crowding distance, SMS-EMOA either; remaining ties at random.
    fn tournament(&self, a: usize, b: usize, rng: &mut Rng) -> usize {
        let either = |rng: &mut Rng| if rng.random_bool(0.5) { a } else { b };
        let (ca, cb) = (self.cv[a], self.cv[b]);
        if ca > 0.0 || cb > 0.0 {
            return match ca.total_cmp(&cb) {
                Ordering::Less => a,
                Ordering::Greater => b,
                Ordering::Equal => either(rng),
            };
        }
        match dominance(self.objectives(a), self.objectives(b)) {
            Ordering::Less => a,
            Ordering::Greater => b,
            Ordering::Equal => match self.survival {
                Survival::RankAndCrowding => match self.crowding[a].total_cmp(&self.crowding[b]) {
                    Ordering::Greater => a,
                    Ordering::Less => b,
                    Ordering::Equal => either(rng),
                },
                Survival::LeastContribution => either(rng),
            },
        }
    }

    /// The parents of `matings` matings: `4 × matings` tournament entrants drawn from
    /// concatenated random permutations of the population (pymoo's
    /// `TournamentSelection`), two tournaments a mating.
    fn select(&self, matings: usize, rng: &mut Rng) -> Vec<usize> {
        let n = self.population();
        let wanted = 4 * matings;
        let mut entrants = Vec::with_capacity(wanted + n);
        while entrants.len() < wanted {
            let start = entrants.len();
            entrants.extend(0..n);
            entrants[start..].shuffle(rng);
        }
        entrants[..wanted]
            .chunks_exact(2)
            .map(|t| self.tournament(t[0], t[1], rng))
            .collect()
    }

    /// Breeds the generation's children into `self.asked` (pymoo's `Mating` in an
    /// `InfillCriterion` loop): while fewer than `offspring`, `ceil(left / 2)` matings,
    /// each crossed by SBX with probability `crossover_prob` (else the parents' copies),
    /// their first children before their second ones, each mutated by PM with
    /// probability `mutation_prob`, integer variables rounded after each operator;
    /// duplicates dropped, the surplus cut; at most [`MAX_MATINGS`] rounds.
    fn breed(&mut self, rng: &mut Rng) {
        let d = self.dim();
        self.asked.clear();
        if self.eliminate_duplicates {
            self.members.build(d, &self.x);
        }
        let mut kept = 0;
        for _ in 0..MAX_MATINGS {
            if kept >= self.offspring {
                break;
            }
            let left = self.offspring - kept;
            let matings = left.div_ceil(2);
            let parents = self.select(matings, rng);
            let mut brood = vec![0.0; 2 * matings * d];
            let (first, second) = brood.split_at_mut(matings * d);
            for (i, (c, e)) in first
                .chunks_exact_mut(d)
                .zip(second.chunks_exact_mut(d))
                .enumerate()
            {
                let (a, b) = (parents[2 * i], parents[2 * i + 1]);
                let (pa, pb) = (&self.x[a * d..(a + 1) * d], &self.x[b * d..(b + 1) * d]);
                if rng.random::<f64>() < self.crossover_prob {
                    sbx(&self.sbx, &self.bounds, [pa, pb], [c, e], rng);
                } else {
                    c.copy_from_slice(pa);
                    e.copy_from_slice(pb);
                }
            }
            for child in brood.chunks_exact_mut(d) {
                round_integers(&self.bounds, child);
                if rng.random::<f64>() <= self.mutation_prob {
                    pm(&self.pm, &self.bounds, child, rng);
                    round_integers(&self.bounds, child);
                }
            }
            kept = self.keep_new(&brood, self.offspring);
        }
    }

    /// Takes in the told values of the asked points, then selects the survivors.
    fn absorb(&mut self, rng: &mut Rng) {
        let pending = std::mem::replace(&mut self.pending, Pending::Nothing);
        let (mut x, mut f, mut cv, n_survive, scale) = match pending {
            Pending::Nothing => return,
            Pending::Initial => {
                let n = self.told_cv.len();
                (Vec::new(), Vec::new(), Vec::new(), n, None)
            }
            Pending::Offspring => (
                std::mem::take(&mut self.x),
                std::mem::take(&mut self.f),
                std::mem::take(&mut self.cv),
                self.pop_size,
                Some(self.objective_range()),
            ),
        };
        x.extend_from_slice(&self.asked);
        f.extend_from_slice(&self.told_f);
        cv.extend_from_slice(&self.told_cv);
        let (survivors, crowding) = self.survive(&f, &cv, n_survive, scale, rng);
        let (d, m) = (self.dim(), self.m);
        self.x.clear();
        self.f.clear();
        self.cv.clear();
        for &i in &survivors {
            self.x.extend_from_slice(&x[i * d..(i + 1) * d]);
            self.f.extend_from_slice(&f[i * m..(i + 1) * m]);
            self.cv.push(cv[i]);
        }
        self.crowding = crowding;
    }

    /// The population's ideal point and its largest objectives `+ 1e-32` (pymoo's
    /// SMS-EMOA normalises by them, from the population before it meets the children).
    fn objective_range(&self) -> (Vec<f64>, Vec<f64>) {
        let (lo, mut hi) = range(&self.f, self.m, 0..self.population());
        hi.iter_mut().for_each(|h| *h += 1e-32);
        (lo, hi)
    }

    /// The survivors among the points of objectives `f` and violations `cv` (indices,
    /// in pymoo's order) and their crowding distances (0 where unused): pymoo's
    /// `Survival.do`: with constraints, the feasible points by the algorithm's survival,
    /// then the infeasible ones by increasing total violation.
    fn survive(
        &self,
        f: &[f64],
        cv: &[f64],
        n_survive: usize,
        scale: Option<(Vec<f64>, Vec<f64>)>,
        rng: &mut Rng,
    ) -> (Vec<usize>, Vec<f64>) {
        let n = cv.len();
        let n_survive = n_survive.min(n);
        if !self.constrained {
            let all: Vec<usize> = (0..n).collect();
            return self.rank(f, &all, n_survive, scale, rng);
        }
        let feasible: Vec<usize> = (0..n).filter(|&i| cv[i] <= 0.0).collect();
        let mut infeasible: Vec<usize> = (0..n).filter(|&i| cv[i] > 0.0).collect();
        infeasible.sort_by(|&a, &b| cv[a].total_cmp(&cv[b]));
        let (mut survivors, mut crowding) = if feasible.is_empty() {
            (Vec::new(), Vec::new())
        } else {
            self.rank(f, &feasible, n_survive.min(feasible.len()), scale, rng)
        };
        let left = n_survive - survivors.len();
        survivors.extend_from_slice(&infeasible[..left]);
        crowding.resize(survivors.len(), 0.0);
        (survivors, crowding)
    }

    /// `n_survive` of `members` by non-dominated sorting, the last front cut by the
    /// algorithm's rule: NSGA-II keeps its largest crowding distances (ties at random,
    /// pymoo's `randomized_argsort`), SMS-EMOA removes the least hypervolume contributor
    /// one at a time (in the normalised objectives, reference point 11 in each).
    fn rank(
        &self,
        f: &[f64],
        members: &[usize],
        n_survive: usize,
        scale: Option<(Vec<f64>, Vec<f64>)>,
        rng: &mut Rng,
    ) -> (Vec<usize>, Vec<f64>) {
        let m = self.m;
        let mut survivors = Vec::with_capacity(n_survive);
        let mut crowding = Vec::with_capacity(n_survive);
        for front in fronts(f, m, members, n_survive) {
            let room = n_survive - survivors.len();
            match self.survival {
                Survival::RankAndCrowding => {
                    let cd = crowding_distance(f, m, &front);
                    let mut order: Vec<usize> = (0..front.len()).collect();
                    if front.len() > room {
                        order.shuffle(rng);
                        order.sort_by(|&a, &b| cd[b].total_cmp(&cd[a]));
                        order.truncate(room);
                    }
                    survivors.extend(order.iter().map(|&r| front[r]));
                    crowding.extend(order.iter().map(|&r| cd[r]));
                }
                Survival::LeastContribution => {
                    let mut front = front;
                    if front.len() > room {
                        let (ideal, nadir) = scale
                            .clone()
                            .unwrap_or_else(|| range(f, m, members.iter().copied()));
                        remove_least_contributors(f, m, &mut front, room, &ideal, &nadir);
                    }
                    crowding.resize(crowding.len() + front.len(), 0.0);
                    survivors.extend(front);
                }
            }
        }
        (survivors, crowding)
    }
}

/// The smallest and largest objectives of the rows `members` of `f` (pymoo's SMS-EMOA
/// without a given ideal and nadir).
fn range(f: &[f64], m: usize, members: impl Iterator<Item = usize>) -> (Vec<f64>, Vec<f64>) {
    let mut lo = vec![f64::INFINITY; m];
    let mut hi = vec![f64::NEG_INFINITY; m];
    for i in members {
        for o in 0..m {
            lo[o] = lo[o].min(f[i * m + o]);
            hi[o] = hi[o].max(f[i * m + o]);
        }
    }
    (lo, hi)
}

/// Removes from `front` (rows of `f`) its least hypervolume contributor until `keep`
/// remain (the first of equal least ones, NumPy's `argmin`), the objectives normalised
/// by pymoo's `normalize(F, ideal, nadir)` (`f - ideal` where `nadir == ideal`) and the
/// reference point `1 + 10` in each. One objective counts as a second that is 0.
fn remove_least_contributors(
    f: &[f64],
    m: usize,
    front: &mut Vec<usize>,
    keep: usize,
    ideal: &[f64],
    nadir: &[f64],
) {
    let norm = |i: usize, o: usize| {
        let v = f[i * m + o] - ideal[o];
        let w = nadir[o] - ideal[o];
        if w == 0.0 { v } else { v / w }
    };
    let mut points: Vec<[f64; 2]> = front
        .iter()
        .map(|&i| [norm(i, 0), if m > 1 { norm(i, 1) } else { 0.0 }])
        .collect();
    let reference = [1.0 + SMS_EPS; 2];
    let mut share = Vec::new();
    while front.len() > keep {
        contributions(&points, reference, &mut share);
        let least = (1..share.len()).fold(0, |l, i| if share[i] < share[l] { i } else { l });
        front.remove(least);
        points.remove(least);
    }
}

impl Search for GeneticRun {
    fn ask(&mut self, rng: &mut Rng, batch: &mut Batch) {
        if self.cv.is_empty() {
            self.sample_population(rng);
            self.pending = Pending::Initial;
        } else {
            self.breed(rng);
            self.generation += 1;
            self.pending = Pending::Offspring;
        }
        let d = self.dim();
        batch.reserve(self.asked.len() / d.max(1));
        for row in self.asked.chunks_exact(d) {
            batch.push(row);
        }
    }

    fn tell(&mut self, _batch: &Batch, values: &[f64], rng: &mut Rng) {
        self.m = 1;
        self.told_f.clear();
        self.told_f.extend(
            values
                .iter()
                .map(|&v| if v.is_nan() { f64::INFINITY } else { v }),
        );
        self.told_cv.clear();
        self.told_cv.resize(values.len(), 0.0);
        self.absorb(rng);
    }

    /// The objectives and each point's total constraint violation (the sum of the
    /// positive constraint values), which the survival and the tournaments read by
    /// constraint domination (see the [module](super) docs).
    fn tell_evaluations(
        &mut self,
        _batch: &Batch,
        evaluations: &Evaluations,
        rng: &mut Rng,
    ) -> optbench_core::Result<()> {
        let form = evaluations.form();
        self.m = form.objectives;
        self.constrained = form.constraints > 0;
        self.told_f.clear();
        self.told_cv.clear();
        for i in 0..evaluations.len() {
            self.told_f.extend(
                evaluations
                    .objectives(i)
                    .iter()
                    .map(|&v| if v.is_nan() { f64::INFINITY } else { v }),
            );
            self.told_cv.push(evaluations.violation(i));
        }
        self.absorb(rng);
        Ok(())
    }
}
