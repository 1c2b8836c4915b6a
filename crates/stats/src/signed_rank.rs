//! The Wilcoxon signed-rank test of paired samples.

use super::normal::normal_sf;
use super::ranks::{mid_ranks, tie_sizes};
use serde::Serialize;

/// Samples longer than this use the normal approximation (SciPy's `method='auto'`).
const EXACT_UP_TO: usize = 50;
/// With ties or zero differences, samples up to this length use the exact sign-flip
/// distribution (SciPy's `PermutationMethod`, which enumerates all `2^n` flips while that
/// is at most its 9999 resamples); longer ones the normal approximation.
const PERMUTATION_UP_TO: usize = 13;

/// How the p-value of a [`SignedRank`] was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SignedRankMethod {
    /// The exact null distribution of `W+` (no ties, no zero differences, n <= 50).
    Exact,
    /// The exact distribution of `W+` over the `2^n` sign flips of the differences, with
    /// their mid-ranks (ties or zero differences, n <= 13).
    Permutation,
    /// The normal approximation with the tie correction of the variance and no continuity
    /// correction.
    Normal,
}

/// The outcome of a two-sided Wilcoxon signed-rank test of `x` against `y`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SignedRank {
    /// The sum of the ranks of `|x_i - y_i|` over the pairs with `x_i > y_i` (x worse).
    pub w_plus: f64,
    /// The same over the pairs with `x_i < y_i` (x better). `w_minus > w_plus` means x
    /// tends to be lower; `w_plus + w_minus = n (n + 1) / 2`.
    pub w_minus: f64,
    /// `min(w_plus, w_minus)`, the statistic SciPy reports for the two-sided test.
    pub statistic: f64,
    /// `(w_plus - n (n + 1) / 4) / sd` for the normal method (positive when x tends to be
    /// higher); `None` otherwise.
    pub z: Option<f64>,
    /// Two-sided p-value.
    pub p: f64,
    /// The number of pairs with a non-zero difference, which the test ranks.
    pub n: usize,
    /// The number of pairs with a zero difference (dropped, Wilcoxon's treatment).
    pub zeros: usize,
    /// How `p` was computed.
    pub method: SignedRankMethod,
}

impl SignedRank {
    /// Whether x tends to be lower (better) than y: `w_minus > w_plus`.
    pub fn x_tends_lower(&self) -> bool {
        self.w_minus > self.w_plus
    }
}

/// Two-sided Wilcoxon signed-rank test of the pairs `(x_i, y_i)`, equal to SciPy's
/// `scipy.stats.wilcoxon(x, y)` with its defaults (SciPy 1.17: `zero_method='wilcox'`,
/// `correction=False`, `method='auto'`).
///
/// The differences `d = x - y` equal to zero are dropped (`+inf - +inf` counts as zero: the
/// two runs tie); the others are ranked by `|d|` with mid-ranks, an infinite difference
/// ranking last. The p-value is `min(1, 2 min(P(W+ <= w), P(W+ >= w)))`:
///
/// - with more than 50 pairs (zeros included), from the normal approximation: mean
///   `n (n + 1) / 4`, variance `(n (n + 1) (2 n + 1) - sum(t^3 - t) / 2) / 24` over the
///   groups of t tied `|d|` (zeros excluded), no continuity correction;
/// - otherwise, without ties or zeros, from the exact null distribution of `W+`;
/// - otherwise, with at most 13 pairs, from the exact distribution over the `2^n` sign
///   flips of the mid-ranks (what SciPy's permutation test enumerates);
/// - otherwise from the normal approximation.
///
/// `None` if the samples are empty, differ in length, or every difference is zero.
///
/// ```
/// // x is higher on 8 of 10 pairs: W+ = 46, W- = 9. SciPy 1.17.1's
/// // scipy.stats.wilcoxon(x, y): statistic 9.0, pvalue 0.064453125 (exact).
/// let x = [2.5, 1.75, 6.0, 4.25, 0.0, 9.5, 3.75, 8.0, 1.0, 12.0];
/// let y = [1.0, 2.0, 3.0, 2.0, 1.0, 5.0, 3.0, 3.0, 3.0, 6.0];
/// let t = optbench_stats::signed_rank(&x, &y).unwrap();
/// assert_eq!((t.w_plus, t.w_minus, t.statistic), (46.0, 9.0, 9.0));
/// assert_eq!(t.p, 0.064453125);
/// assert!(!t.x_tends_lower());
/// ```
pub fn signed_rank(x: &[f64], y: &[f64]) -> Option<SignedRank> {
    if x.is_empty() || x.len() != y.len() {
        return None;
    }
    let d: Vec<f64> = x
        .iter()
        .zip(y)
        .map(|(a, b)| a - b)
        .filter(|d| !d.is_nan() && *d != 0.0)
        .collect();
    let (n, zeros) = (d.len(), x.len() - d.len());
    if n == 0 {
        return None;
    }
    let magnitudes: Vec<f64> = d.iter().map(|d| d.abs()).collect();
    let ranks = mid_ranks(&magnitudes);
    // Folded from +0.0: `Iterator::sum` of no f64 is -0.0, printed as "-0".
    let sum_where = |positive: bool| -> f64 {
        d.iter()
            .zip(&ranks)
            .filter(|(d, _)| (**d > 0.0) == positive)
            .fold(0.0, |s, (_, r)| s + r)
    };
    let (w_plus, w_minus) = (sum_where(true), sum_where(false));
    let ties = tie_sizes(&magnitudes);
    let tied = ties.iter().any(|&t| t > 1);
    let method = if x.len() > EXACT_UP_TO {
        SignedRankMethod::Normal
    } else if !tied && zeros == 0 {
        SignedRankMethod::Exact
    } else if x.len() <= PERMUTATION_UP_TO {
        SignedRankMethod::Permutation
    } else {
        SignedRankMethod::Normal
    };
    let (z, p) = if method == SignedRankMethod::Normal {
        let nf = n as f64;
        let tie_term: f64 = ties.iter().map(|&t| (t * t * t - t) as f64).sum();
        let sd = ((nf * (nf + 1.0) * (2.0 * nf + 1.0) - tie_term / 2.0) / 24.0).sqrt();
        let z = (w_plus - nf * (nf + 1.0) / 4.0) / sd;
        (Some(z), (2.0 * normal_sf(z.abs())).min(1.0))
    } else {
        (None, sign_flip_p(&ranks, w_plus))
    };
    Some(SignedRank {
        w_plus,
        w_minus,
        statistic: w_plus.min(w_minus),
        z,
        p,
        n,
        zeros,
        method,
    })
}

/// `min(1, 2 min(P(S <= w), P(S >= w)))` for S the sum of the ranks given a random sign
/// each: the counts of the `2^n` sign patterns by sum, in exact integers over the doubled
/// (integral) mid-ranks. `2^n <= 2^50` fits `u64`.
fn sign_flip_p(ranks: &[f64], w_plus: f64) -> f64 {
    let doubled: Vec<usize> = ranks.iter().map(|r| (2.0 * r).round() as usize).collect();
    let max: usize = doubled.iter().sum();
    let mut counts = vec![0u64; max + 1];
    counts[0] = 1;
    for &r in &doubled {
        for s in (r..=max).rev() {
            counts[s] += counts[s - r];
        }
    }
    let w = ((2.0 * w_plus).round() as usize).min(max);
    let total = (1u64 << ranks.len()) as f64;
    let lower = counts[..=w].iter().sum::<u64>() as f64 / total;
    let upper = counts[w..].iter().sum::<u64>() as f64 / total;
    (2.0 * lower.min(upper)).min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// The reference values are SciPy 1.17.1's `scipy.stats.wilcoxon(x, y)` with its
    /// defaults (statistic, pvalue), Python 3.11.7, NumPy 2.4.6.
    fn check(x: &[f64], y: &[f64], statistic: f64, p: f64, n: usize, method: SignedRankMethod) {
        let t = signed_rank(x, y).unwrap();
        assert_eq!((t.statistic, t.n, t.method), (statistic, n, method));
        assert_relative_eq!(t.p, p, max_relative = 1e-13);
        assert_eq!(t.w_plus + t.w_minus, (n * (n + 1)) as f64 / 2.0);
        assert_eq!(t.zeros, x.len() - n);
    }

    #[test]
    fn exact_without_ties_and_symmetric() {
        let x = [2.5, 1.75, 6.0, 4.25, 0.0, 9.5, 3.75, 8.0, 1.0, 12.0];
        let y = [1.0, 2.0, 3.0, 2.0, 1.0, 5.0, 3.0, 3.0, 3.0, 6.0];
        // statistic 9.0, pvalue 0.064453125 both ways round.
        check(&x, &y, 9.0, 0.064453125, 10, SignedRankMethod::Exact);
        let t = signed_rank(&y, &x).unwrap();
        assert_eq!((t.w_plus, t.w_minus), (9.0, 46.0));
        assert!(t.x_tends_lower());
        check(&y, &x, 9.0, 0.064453125, 10, SignedRankMethod::Exact);
    }

    #[test]
    fn ties_and_zeros_in_small_samples_enumerate_the_sign_flips() {
        // Ties among |d| (d = 2, 1, -1, 2, 2, 1, -1, 4, 1, 3): statistic 6.0, pvalue 0.03125.
        let x = [3.0, 5.0, 2.0, 7.0, 4.0, 6.0, 1.0, 8.0, 5.0, 9.0];
        let y = [1.0, 4.0, 3.0, 5.0, 2.0, 5.0, 2.0, 4.0, 4.0, 6.0];
        check(&x, &y, 6.0, 0.03125, 10, SignedRankMethod::Permutation);
        // Three zero differences of 8: statistic 1.5, pvalue 0.1875 (5 pairs ranked).
        let x = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0];
        let y = [1.0, 0.5, 3.0, 1.0, 6.5, 0.0, 7.0, 1.5];
        check(&x, &y, 1.5, 0.1875, 5, SignedRankMethod::Permutation);
    }

    #[test]
    fn normal_approximation_with_ties_zeros_or_many_pairs() {
        // x_i = i mod 7, y_i = (3 i mod 5) + 0.5, i = 0..20 (ties):
        // statistic 87.5, pvalue 0.5101764994666826.
        let x: Vec<f64> = (0..20).map(|i| f64::from(i % 7)).collect();
        let y: Vec<f64> = (0..20).map(|i| f64::from((3 * i) % 5) + 0.5).collect();
        check(
            &x,
            &y,
            87.5,
            0.5101764994666826,
            20,
            SignedRankMethod::Normal,
        );
        // x_i = i, y_i = i + (i mod 4) - 1: five zeros (dropped, and not in the tie
        // correction): statistic 27.5, pvalue 0.05500556674914353.
        let x: Vec<f64> = (0..20).map(f64::from).collect();
        let y: Vec<f64> = (0..20).map(|i| f64::from(i + (i % 4) - 1)).collect();
        check(
            &x,
            &y,
            27.5,
            0.05500556674914353,
            15,
            SignedRankMethod::Normal,
        );
        // 60 pairs without ties: x_i = i / 2, y_i = x_i - (i + 1) / 64 (+ when 3 | i):
        // statistic 590.0, pvalue 0.016733071607703435.
        let x: Vec<f64> = (0..60).map(|i| f64::from(i) * 0.5).collect();
        let y: Vec<f64> = (0..60)
            .map(|i| {
                let sign = if i % 3 == 0 { -1.0 } else { 1.0 };
                f64::from(i) * 0.5 - f64::from(i + 1) / 64.0 * sign
            })
            .collect();
        check(
            &x,
            &y,
            590.0,
            0.016733071607703435,
            60,
            SignedRankMethod::Normal,
        );
    }

    #[test]
    fn infinities_rank_largest_and_tie_with_each_other() {
        // +inf - finite and finite - +inf tie as the largest |d|; +inf - +inf is a zero.
        // SciPy has no such rule, so its reference takes finite stand-ins with the same
        // ranks: x[1] = 1e6 against 0, y[2] = 1000003 against 3 (|d| = 1e6 both), and
        // 0 against 0: scipy.stats.wilcoxon gives statistic 26.0, pvalue 0.17190430948877466.
        let inf = f64::INFINITY;
        let x = [
            1.0, inf, 3.0, inf, 2.0, 0.5, 4.0, 6.0, 1.5, 7.0, 2.5, 3.5, 8.0, 9.0,
        ];
        let y = [
            2.0, 1.0, inf, inf, 1.0, 0.25, 3.0, 5.5, 0.0, 9.0, 2.0, 1.5, 4.0, 5.0,
        ];
        check(
            &x,
            &y,
            26.0,
            0.17190430948877466,
            13,
            SignedRankMethod::Normal,
        );
        assert!(signed_rank(&[inf, 1.0], &[inf, 1.0]).is_none());
        assert!(signed_rank(&[1.0], &[1.0, 2.0]).is_none());
        assert!(signed_rank(&[], &[]).is_none());
    }

    #[test]
    fn a_rank_sum_over_no_pair_is_plus_zero() {
        // x lower on every pair: no pair has x > y, so W+ = 0, and it must print "0", not
        // "-0" (an empty `Iterator::sum` of f64 is -0.0). W- = 1 + 2 + 3 = 6.
        let t = signed_rank(&[1.0, 2.0, 3.0], &[2.0, 4.0, 6.0]).unwrap();
        assert_eq!(t.w_plus.to_bits(), 0.0f64.to_bits());
        assert_eq!(format!("{} {}", t.w_plus, t.w_minus), "0 6");
        assert_eq!(t.statistic.to_bits(), 0.0f64.to_bits());
        let t = signed_rank(&[2.0, 4.0, 6.0], &[1.0, 2.0, 3.0]).unwrap();
        assert_eq!(format!("{} {}", t.w_plus, t.w_minus), "6 0");
    }

    #[test]
    fn sign_flip_counts_match_enumeration() {
        // 2^n patterns enumerated directly for mid-ranks with ties.
        let ranks = [1.5, 1.5, 3.0, 5.0, 5.0, 5.0, 7.0];
        for w in [0.0, 4.5, 10.0, 14.0, 20.5, 28.0] {
            let (mut le, mut ge) = (0u32, 0u32);
            for mask in 0u32..(1 << ranks.len()) {
                let s: f64 = (0..ranks.len())
                    .filter(|i| mask & (1 << i) != 0)
                    .map(|i| ranks[i])
                    .sum();
                le += u32::from(s <= w);
                ge += u32::from(s >= w);
            }
            let e = (2.0 * f64::from(le.min(ge)) / 128.0).min(1.0);
            assert_eq!(sign_flip_p(&ranks, w), e, "w = {w}");
        }
    }
}
