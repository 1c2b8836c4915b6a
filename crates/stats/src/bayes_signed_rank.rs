//! The Bayesian signed-rank test (Benavoli, Corani, Demšar and Zaffalon 2017, "Time for a
//! change: a tutorial for comparing multiple classifiers through Bayesian analysis",
//! JMLR 18; the `baycomp` package's `SignedRankTest`).

use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// `baycomp`'s default prior strength of the Dirichlet process (its `prior=0.5`), on a
/// pseudo-observation at a zero difference.
pub const BAYCOMP_PRIOR: f64 = 0.5;

/// At most this many posterior samples are kept in [`BayesSignedRank::points`].
pub const PLOT_POINTS: usize = 1000;

/// The posterior of a Bayesian signed-rank test of `x` against `y` (lower is better).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BayesSignedRank {
    /// The posterior probability that x is better (lower): the fraction of posterior
    /// samples in which `left` is the largest of (left, rope, right).
    pub p_left: f64,
    /// The same for the region of practical equivalence.
    pub p_rope: f64,
    /// The same for y better (lower).
    pub p_right: f64,
    /// The number of posterior samples drawn.
    pub samples: usize,
    /// The first [`PLOT_POINTS`] samples (all of them if fewer) of `(left, rope, right)`,
    /// points of the probability simplex for a ternary plot; independent draws, so a
    /// random subset of the posterior.
    pub points: Vec<[f64; 3]>,
}

/// The Bayesian signed-rank test of paired samples with a Dirichlet process prior, equal
/// in distribution to baycomp's `SignedRankTest` (baycomp 1.0.3).
///
/// With `d = x - y` per problem and a pseudo-observation `d_0 = 0` of weight `prior`, each
/// posterior sample draws weights `w ~ Dirichlet(prior, 1, ..., 1)` and takes
/// `left = sum_ij w_i w_j H(-(d_i + d_j) - 2 rope)` and
/// `right = sum_ij w_i w_j H(d_i + d_j - 2 rope)` (the posterior probability that the pseudo-median of `d` lies below `-rope` or above
/// `rope`; `H` is the Heaviside step with `H(0) = 1/2`) and `rope = 1 - left - right`;
/// with `rope = 0`, `left = 1 - right` and `rope = 0`. The probabilities count the samples
/// in which each component is the largest (the first on ties), as baycomp's `probs`.
///
/// The directions: baycomp compares scores where higher is better, its `left` being "the
/// first argument better". Here lower is better and `left` means x is lower, so
/// `bayes_signed_rank(x, y, ..)` corresponds to `SignedRankTest(y, x, rope)` (whose
/// `y - x` is this `x - y`). A difference `+inf - +inf` is 0 (a tie); a pair of opposite
/// infinite differences sums to 0.
///
/// Weights come from Gamma draws normalised (`-ln u` for the shape 1 of the problems,
/// Marsaglia and Tsang's method for the prior's shape) on a `ChaCha8Rng` seeded with
/// `seed`: the same seed gives bit-identical output. `None` if the samples are empty or
/// differ in length, `rope` is negative or NaN, `prior` is not positive and finite, or
/// `samples` is 0.
///
/// ```
/// use optbench_stats::{BAYCOMP_PRIOR, bayes_signed_rank};
/// let x = [0.1, 0.3, 0.2, 0.5, 0.4];
/// let y = [0.2, 0.5, 0.3, 0.6, 0.45];
/// let b = bayes_signed_rank(&x, &y, 0.0, BAYCOMP_PRIOR, 2000, 7).unwrap();
/// assert!(b.p_left > 0.9);
/// assert_eq!(b.p_left + b.p_rope + b.p_right, 1.0);
/// ```
pub fn bayes_signed_rank(
    x: &[f64],
    y: &[f64],
    rope: f64,
    prior: f64,
    samples: usize,
    seed: u64,
) -> Option<BayesSignedRank> {
    if x.is_empty()
        || x.len() != y.len()
        || rope.is_nan()
        || rope < 0.0
        || !(prior > 0.0 && prior.is_finite())
        || samples == 0
    {
        return None;
    }
    let d: Vec<f64> = std::iter::once(0.0)
        .chain(x.iter().zip(y).map(|(a, b)| a - b))
        .map(|d| if d.is_nan() { 0.0 } else { d })
        .collect();
    let m = d.len();
    // baycomp's heaviside(a, t): 1 above t, 1/2 at t.
    let step = |a: f64, t: f64| {
        if a > t {
            1.0
        } else if a == t {
            0.5
        } else {
            0.0
        }
    };
    // The (m x m) indicators of the pairwise sums below -2 rope and above 2 rope.
    let (mut below, mut above) = (Vec::with_capacity(m * m), Vec::with_capacity(m * m));
    for &di in &d {
        for &dj in &d {
            let s = di + dj;
            let s = if s.is_nan() { 0.0 } else { s };
            below.push(step(-s, 2.0 * rope));
            above.push(step(s, 2.0 * rope));
        }
    }
    let quadratic = |h: &[f64], w: &[f64]| -> f64 {
        w.iter()
            .zip(h.chunks_exact(m))
            .map(|(wi, row)| wi * row.iter().zip(w).map(|(h, wj)| h * wj).sum::<f64>())
            .sum()
    };
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut wins = [0usize; 3];
    let mut points = Vec::with_capacity(samples.min(PLOT_POINTS));
    let mut w = vec![0.0; m];
    for s in 0..samples {
        w[0] = gamma(&mut rng, prior);
        for wi in &mut w[1..] {
            *wi = exponential(&mut rng);
        }
        let total: f64 = w.iter().sum();
        for wi in &mut w {
            *wi /= total;
        }
        let right = quadratic(&above, &w);
        let point = if rope > 0.0 {
            let left = quadratic(&below, &w);
            [left, 1.0 - left - right, right]
        } else {
            [1.0 - right, 0.0, right]
        };
        let best = (1..3).fold(0, |b, i| if point[i] > point[b] { i } else { b });
        wins[best] += 1;
        if s < PLOT_POINTS {
            points.push(point);
        }
    }
    let fraction = |c: usize| c as f64 / samples as f64;
    Some(BayesSignedRank {
        p_left: fraction(wins[0]),
        p_rope: fraction(wins[1]),
        p_right: fraction(wins[2]),
        samples,
        points,
    })
}

/// A uniform draw on (0, 1].
fn uniform(rng: &mut ChaCha8Rng) -> f64 {
    1.0 - rng.random::<f64>()
}

/// A Gamma(1) (standard exponential) draw.
fn exponential(rng: &mut ChaCha8Rng) -> f64 {
    -uniform(rng).ln()
}

/// A standard normal draw (Box and Muller 1958).
fn standard_normal(rng: &mut ChaCha8Rng) -> f64 {
    let (u, v) = (uniform(rng), uniform(rng));
    (-2.0 * u.ln()).sqrt() * (2.0 * std::f64::consts::PI * v).cos()
}

/// A Gamma(`shape`, 1) draw: Marsaglia and Tsang (2000) for shape >= 1, and
/// `Gamma(shape + 1) U^(1 / shape)` below.
fn gamma(rng: &mut ChaCha8Rng, shape: f64) -> f64 {
    if shape == 1.0 {
        return exponential(rng);
    }
    if shape < 1.0 {
        let boost = uniform(rng).powf(1.0 / shape);
        return gamma(rng, shape + 1.0) * boost;
    }
    let d = shape - 1.0 / 3.0;
    let c = 1.0 / (9.0 * d).sqrt();
    loop {
        let z = standard_normal(rng);
        let v = (1.0 + c * z).powi(3);
        if v > 0.0 && uniform(rng).ln() < 0.5 * z * z + d - d * v + d * v.ln() {
            return d * v;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const X: [f64; 12] = [
        0.42, 0.51, 0.38, 0.60, 0.47, 0.55, 0.33, 0.49, 0.58, 0.44, 0.52, 0.40,
    ];
    const Y: [f64; 12] = [
        0.45, 0.47, 0.43, 0.61, 0.50, 0.54, 0.36, 0.52, 0.54, 0.47, 0.53, 0.41,
    ];

    #[test]
    fn matches_baycomp() {
        // baycomp 1.0.3 (NumPy 2.4.6, Python 3.11.7):
        // baycomp.SignedRankTest.probs(Y, X, rope, nsamples=500000, random_state=1), i.e.
        // the arguments swapped (baycomp: higher is better), gives for
        //   rope = 0:    (p_left, p_right) = (0.888748, 0.111252)
        //   rope = 0.01: (p_left, p_rope, p_right) = (0.907114, 0.041722, 0.051164)
        //   rope = 0.02: (p_left, p_rope, p_right) = (0.20879, 0.790924, 0.000286)
        // (Monte Carlo standard errors below 0.0006 there, below 0.0013 here.)
        let cases = [
            (0.0, [0.888748, 0.0, 0.111252]),
            (0.01, [0.907114, 0.041722, 0.051164]),
            (0.02, [0.20879, 0.790924, 0.000286]),
        ];
        for (rope, e) in cases {
            let b = bayes_signed_rank(&X, &Y, rope, BAYCOMP_PRIOR, 100_000, 1).unwrap();
            let got = [b.p_left, b.p_rope, b.p_right];
            for (g, e) in got.iter().zip(e) {
                assert!((g - e).abs() < 0.01, "rope {rope}: {got:?} vs {e:?}");
            }
            assert_eq!(b.points.len(), PLOT_POINTS);
            for p in &b.points {
                assert!((p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
                assert!(p.iter().all(|&v| v >= -1e-12));
            }
        }
    }

    #[test]
    fn deterministic_in_the_seed() {
        let a = bayes_signed_rank(&X, &Y, 0.01, BAYCOMP_PRIOR, 3000, 42).unwrap();
        let b = bayes_signed_rank(&X, &Y, 0.01, BAYCOMP_PRIOR, 3000, 42).unwrap();
        let c = bayes_signed_rank(&X, &Y, 0.01, BAYCOMP_PRIOR, 3000, 43).unwrap();
        assert_eq!(a, b);
        assert_ne!(a.points, c.points);
        assert_eq!(a.points.len(), 1000);
        assert_eq!(
            bayes_signed_rank(&X, &Y, 0.01, 1.0, 10, 1)
                .unwrap()
                .points
                .len(),
            10
        );
        assert!(bayes_signed_rank(&X, &Y, -0.1, 1.0, 10, 1).is_none());
        assert!(bayes_signed_rank(&X, &Y, 0.0, 0.0, 10, 1).is_none());
        assert!(bayes_signed_rank(&X, &Y[1..], 0.0, 1.0, 10, 1).is_none());
        assert!(bayes_signed_rank(&X, &Y, 0.0, 1.0, 0, 1).is_none());
    }

    #[test]
    fn gamma_draws_have_the_gamma_moments() {
        // Gamma(a, 1): mean a, variance a. 200000 draws: standard errors of the mean
        // sqrt(a / 200000) < 0.005 for a <= 3.
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        for a in [0.5, 1.0, 3.0] {
            let n = 200_000;
            let v: Vec<f64> = (0..n).map(|_| gamma(&mut rng, a)).collect();
            let mean = v.iter().sum::<f64>() / n as f64;
            let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1) as f64;
            assert!((mean - a).abs() < 0.02, "a = {a}: mean {mean}");
            assert!((var - a).abs() < 0.06 * a, "a = {a}: var {var}");
        }
    }

    #[test]
    fn infinite_differences() {
        // x infinitely worse on two problems of three, better on one: the pseudo-median
        // of d is +inf-dominated, so y is better with high probability.
        let inf = f64::INFINITY;
        let b = bayes_signed_rank(&[inf, inf, 0.0], &[1.0, 2.0, 1.0], 0.0, 1.0, 5000, 3).unwrap();
        assert!(b.p_right > b.p_left);
        // inf - inf is a tie: only zeros, every sample is exactly one half.
        let b = bayes_signed_rank(&[inf, 1.0], &[inf, 1.0], 0.0, 1.0, 100, 3).unwrap();
        for p in &b.points {
            assert!((p[0] - 0.5).abs() < 1e-12 && p[1] == 0.0 && (p[2] - 0.5).abs() < 1e-12);
        }
    }
}
