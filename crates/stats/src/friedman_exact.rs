//! The permutation distribution of Friedman's statistic: exact for small designs, seeded
//! Monte Carlo with its standard error otherwise.

use super::ranks::mid_ranks;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::Serialize;

/// Designs with at most this many arrangements of the blocks after the first are
/// enumerated; larger ones are sampled.
const ENUMERATE_UP_TO: f64 = 2_000_000.0;
/// Monte Carlo draws of a larger design.
pub const MONTE_CARLO_DRAWS: usize = 20_000;
/// The Monte Carlo sampler's seed (fixed: the same data give the same p).
const SEED: u64 = 0x0f71_ed3a_2006_0001;

/// How a [`Permutation`] p-value was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum PermutationMethod {
    /// Every arrangement of the within-block ranks counted.
    Exact,
    /// Seeded random arrangements ([`MONTE_CARLO_DRAWS`]).
    MonteCarlo,
}

/// The permutation p-value of Friedman's statistic.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Permutation {
    /// `P(S >= s)` under the null hypothesis that within every block each arrangement of
    /// the ranks is equally likely, S the sum of the squared rank sums.
    pub p: f64,
    /// Exact or Monte Carlo.
    pub method: PermutationMethod,
    /// The Monte Carlo draws (0 when exact).
    pub draws: usize,
    /// The Monte Carlo standard error `sqrt(p (1 - p) / draws)` (0 when exact).
    pub se: f64,
    /// The smallest p-value the design (k methods, N blocks) can produce at all:
    /// `1 / (k!)^(N - 1)`, the probability that every block ranks the methods as the first
    /// does (with ties it can only be larger).
    pub p_min: f64,
}

/// The permutation p of Friedman's test on `blocks` (N >= 2 blocks of k >= 2 values,
/// lower is better), ranked within blocks with mid-ranks.
///
/// Since S is symmetric in the methods, the first block can be held fixed: the
/// `(k!)^(N - 1)` arrangements of the others (ties counted with multiplicity, as
/// permutations of the k positions) are enumerated when there are at most 2 million;
/// otherwise [`MONTE_CARLO_DRAWS`] random arrangements are drawn from a fixed seed and
/// `p = (b + 1) / (draws + 1)` for b draws at or above the observed S (never 0).
/// Rank sums are taken in doubled ranks, integers, so "at or above" is exact.
pub(crate) fn permutation_p(blocks: &[Vec<f64>]) -> Permutation {
    let n = blocks.len();
    let k = blocks.first().map_or(0, Vec::len);
    let doubled: Vec<Vec<i64>> = blocks
        .iter()
        .map(|b| {
            mid_ranks(b)
                .iter()
                .map(|r| (2.0 * r).round() as i64)
                .collect()
        })
        .collect();
    let statistic = |sums: &[i64]| -> i64 { sums.iter().map(|s| s * s).sum() };
    let mut observed = vec![0i64; k];
    for b in &doubled {
        for (s, r) in observed.iter_mut().zip(b) {
            *s += r;
        }
    }
    let s_obs = statistic(&observed);
    let factorial: f64 = (1..=k).map(|i| i as f64).product();
    let arrangements = factorial.powi(n as i32 - 1);
    let p_min = 1.0 / arrangements;
    if arrangements <= ENUMERATE_UP_TO {
        let perms: Vec<Vec<Vec<i64>>> = doubled[1..].iter().map(|b| permutations(b)).collect();
        let mut sums = doubled[0].clone();
        let (mut hits, mut total) = (0u64, 0u64);
        enumerate(&perms, &mut sums, &mut |s| {
            total += 1;
            hits += u64::from(statistic(s) >= s_obs);
        });
        return Permutation {
            p: hits as f64 / total as f64,
            method: PermutationMethod::Exact,
            draws: 0,
            se: 0.0,
            p_min,
        };
    }
    let mut rng = ChaCha8Rng::seed_from_u64(SEED);
    let mut hits = 0usize;
    let mut row = vec![0i64; k];
    for _ in 0..MONTE_CARLO_DRAWS {
        let mut sums = doubled[0].clone();
        for b in &doubled[1..] {
            row.copy_from_slice(b);
            for i in (1..k).rev() {
                row.swap(i, rng.random_range(0..=i));
            }
            for (s, r) in sums.iter_mut().zip(&row) {
                *s += r;
            }
        }
        hits += usize::from(statistic(&sums) >= s_obs);
    }
    let p = (hits + 1) as f64 / (MONTE_CARLO_DRAWS + 1) as f64;
    Permutation {
        p,
        method: PermutationMethod::MonteCarlo,
        draws: MONTE_CARLO_DRAWS,
        se: (p * (1.0 - p) / MONTE_CARLO_DRAWS as f64).sqrt(),
        p_min,
    }
}

/// Every permutation of `values` (k! of them, repeats kept), by Heap's algorithm.
fn permutations(values: &[i64]) -> Vec<Vec<i64>> {
    let mut a = values.to_vec();
    let mut c = vec![0usize; a.len()];
    let mut out = vec![a.clone()];
    let mut i = 1;
    while i < a.len() {
        if c[i] < i {
            a.swap(if i % 2 == 0 { 0 } else { c[i] }, i);
            out.push(a.clone());
            c[i] += 1;
            i = 1;
        } else {
            c[i] = 0;
            i += 1;
        }
    }
    out
}

/// Calls `leaf` with the rank sums of every choice of one permutation per block of
/// `perms`, added to `sums`.
fn enumerate(perms: &[Vec<Vec<i64>>], sums: &mut [i64], leaf: &mut impl FnMut(&[i64])) {
    let Some((first, rest)) = perms.split_first() else {
        leaf(sums);
        return;
    };
    for p in first {
        for (s, r) in sums.iter_mut().zip(p) {
            *s += r;
        }
        enumerate(rest, sums, leaf);
        for (s, r) in sums.iter_mut().zip(p) {
            *s -= r;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn heap_gives_every_permutation_once() {
        let mut p = permutations(&[1, 2, 3, 4]);
        assert_eq!(p.len(), 24);
        p.sort();
        p.dedup();
        assert_eq!(p.len(), 24);
    }

    #[test]
    fn monte_carlo_is_seeded_and_near_the_exact_value() {
        // k = 9, N = 3: (9!)^2 = 1.3e11 arrangements, so sampled. Every block ranks the
        // methods alike but for one swap: the exact p is tiny, the estimate 1 / 20001.
        let mut blocks = vec![(0..9).map(f64::from).collect::<Vec<_>>(); 3];
        blocks[2].swap(0, 1);
        let a = permutation_p(&blocks);
        assert_eq!(a.method, PermutationMethod::MonteCarlo);
        assert_eq!(a, permutation_p(&blocks));
        assert_eq!(a.p, 1.0 / 20_001.0);
        // Rank sums 12, 15, 18 three times each, near the smallest possible S: p near 1.
        let blocks: Vec<Vec<f64>> = (0..3)
            .map(|b| (0..9).map(|j| f64::from((j + 3 * b) % 9)).collect())
            .collect();
        let c = permutation_p(&blocks);
        assert!(
            c.p > 0.5 && c.p <= 1.0 && c.se > 0.0 && c.se < 0.005,
            "{c:?}"
        );
    }
}
