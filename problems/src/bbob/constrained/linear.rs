//! bbob-constrained's linear constraints (`c_linear.c`): random gradients, one of them the
//! objective's negative feasible direction, a third of them shifted away (inactive at the
//! optimum), all flipped so that the feasible direction satisfies them.

use super::super::coco_random::CocoRandom;

/// The threshold below which a positive term of a constraint is dropped
/// (`c_sum_variables_evaluate`: "prevent that the optimal solution is infeasible due to
/// loss of precision when shifted").
const TINY: f64 = 1e-11;

/// One linear constraint `g(u) = sum_i a_i (u_i - s a_i)` over the terms that are
/// negative or above [`TINY`], where `s = shift / |a|` (`|a|` as it was when the
/// constraint was made; 0 for an active constraint).
#[derive(Debug, Clone)]
struct Linear {
    gradient: Vec<f64>,
    /// `x_shift_factor`: 0 for an active constraint, in `[0.01, 2.01)` for an inactive one.
    shift: f64,
    /// `|a|` when the constraint was made (COCO keeps it through the disguise).
    norm: f64,
}

impl Linear {
    fn value(&self, u: &[f64]) -> f64 {
        value(&self.gradient, self.shift / self.norm, u)
    }
}

/// `sum_i a_i (u_i - factor a_i)` over the terms that are negative or above [`TINY`],
/// from 0 in order (`c_linear_single_evaluate`, then `c_sum_variables_evaluate`).
fn value(gradient: &[f64], factor: f64, u: &[f64]) -> f64 {
    let mut sum = 0.0;
    for (a, x) in gradient.iter().zip(u) {
        // COCO's `term > 1e-11 || term < 0`; a term of finite factors is never NaN.
        let term = a * (x - factor * a);
        if !(0.0..=TINY).contains(&term) {
            sum += term;
        }
    }
    sum
}

/// `|x|`, summed from 0 in order (`coco_vector_norm`).
fn norm(x: &[f64]) -> f64 {
    x.iter().fold(0.0, |s, v| s + v * v).sqrt()
}

/// The constraints of one problem, in COCO's order, evaluated together.
#[derive(Debug)]
pub(super) struct Constraints {
    n: usize,
    /// Row `j` is constraint `j`'s gradient.
    gradients: Vec<f64>,
    /// `shift / |a|` of each constraint.
    factors: Vec<f64>,
}

/// What the constraints are made from (`c_linear_cons_bbob_problem_allocate`'s arguments).
pub(super) struct Recipe<'a> {
    pub(super) function: u32,
    pub(super) instance: u32,
    /// The number of active constraints (`nb_of_linear_constraints`); half as many
    /// inactive ones are added.
    pub(super) active: usize,
    /// The feasible direction `p`: every constraint is made to hold at `p`.
    pub(super) feasible: &'a [f64],
}

impl Recipe<'_> {
    /// `c_linear_single_cons_bbob_problem_allocate`: constraint number `number`, with the
    /// given gradient (scaled to norm `factor1 factor2`) or a random one
    /// (`factor1 factor2 N(0, I) / sqrt(n)`), `factor2 = 100^U` from the constraint's own
    /// generator; flipped if it does not hold at the feasible direction.
    fn single(&self, number: usize, factor1: f64, given: Option<&mut [f64]>, shift: f64) -> Linear {
        let n = self.feasible.len();
        let seed =
            i64::from(self.function) + 10_000 * i64::from(self.instance) + 50_000 * number as i64;
        let mut rng = CocoRandom::new(seed as u32);
        let factor2 = 100f64.powf(rng.uniform());
        let gradient = match given {
            Some(g) => {
                let scale = factor1 * factor2 / norm(g);
                g.iter_mut().for_each(|v| *v *= scale);
                g.to_vec()
            }
            None => (0..n)
                .map(|_| factor1 * rng.normal() * factor2 / (n as f64).sqrt())
                .collect(),
        };
        let norm = norm(&gradient);
        let mut c = Linear {
            gradient,
            shift,
            norm,
        };
        if c.value(self.feasible) > 0.0 {
            c.gradient.iter_mut().for_each(|v| *v = -*v);
        }
        c
    }

    /// All the constraints (`c_linear_cons_bbob_problem_allocate` for the suite
    /// `bbob-constrained`: inactive constraints added, the first gradient disguised).
    pub(super) fn build(&self) -> Constraints {
        let (n, active, instance) = (self.feasible.len(), self.active, self.instance as usize);
        let mut inactive_left = active / 2;
        let total = active + inactive_left;
        let mut objective_gradient: Vec<f64> = self.feasible.iter().map(|v| -v).collect();
        let seed = (i64::from(self.function) + 10_000 * i64::from(self.instance)) as u32;
        let (mut rng, mut weights) = (CocoRandom::new(seed), CocoRandom::new(seed));
        let factor1 = 100.0 * 10f64.powf(rng.uniform());
        // The active constraints' random gradients, summed with random weights.
        let mut combination = vec![0.0; n];
        let mut add = |c: &Linear, w: f64| {
            if w != 0.0 {
                for (s, a) in combination.iter_mut().zip(&c.gradient) {
                    *s += w * a;
                }
            }
        };
        // The constraint whose gradient is the objective's (exactly one active one).
        let mut first = 0;
        let mut list = Vec::with_capacity(total);
        let given = instance.is_multiple_of(active);
        let c = self.single(
            1,
            factor1,
            given.then_some(&mut objective_gradient[..]),
            0.0,
        );
        if !given {
            add(&c, weights.uniform());
        }
        list.push(c);
        let mut made = 1;
        for _ in 1..total {
            let threshold = inactive_left as f64 / total as f64;
            let (given, shift) = if made < active && rng.uniform() + 1e-23 > threshold {
                made += 1;
                ((made - 1 + instance).is_multiple_of(active), 0.0)
            } else {
                inactive_left -= 1;
                (false, 0.01 + 2.0 * rng.uniform())
            };
            // COCO numbers an inactive constraint as the last active one (its
            // `i <= number_of_active_constraints` always holds), so both share a seed.
            let c = self.single(
                made,
                factor1,
                given.then_some(&mut objective_gradient[..]),
                shift,
            );
            if shift == 0.0 {
                if given {
                    first = list.len();
                } else {
                    add(&c, weights.uniform());
                }
            }
            list.push(c);
        }
        if active > 1 {
            // Disguise the objective's gradient: subtract a random part of the
            // combination of the others, then restore the norm.
            let c = &mut list[first];
            let dim = n as f64;
            let product = combination
                .iter()
                .zip(&c.gradient)
                .fold(0.0, |s, (l, g)| s + l * g);
            let mut fac = if product <= 0.0 {
                dim
            } else {
                let r = c.norm * c.norm / product;
                if dim <= r { dim } else { r }
            };
            fac *= (1.0 + weights.uniform()) / (2.0 + 1.0 / dim);
            for (g, l) in c.gradient.iter_mut().zip(&combination) {
                *g -= fac * l;
            }
            let scale = c.norm / norm(&c.gradient);
            c.gradient.iter_mut().for_each(|v| *v *= scale);
        }
        Constraints {
            n,
            factors: list.iter().map(|c| c.shift / c.norm).collect(),
            gradients: list.into_iter().flat_map(|c| c.gradient).collect(),
        }
    }
}

impl Constraints {
    /// The number of constraints.
    pub(super) fn len(&self) -> usize {
        self.factors.len()
    }

    /// Every constraint's value at a finite `u`, into `out` (of [`len`](Self::len)).
    pub(super) fn evaluate(&self, u: &[f64], out: &mut [f64]) {
        for ((o, a), &factor) in out
            .iter_mut()
            .zip(self.gradients.chunks_exact(self.n))
            .zip(&self.factors)
        {
            *o = value(a, factor, u);
        }
    }
}
