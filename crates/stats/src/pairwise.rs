//! Pairwise signed-rank tests over problems with Holm's correction, and the groups of a
//! critical-difference diagram drawn from them (Benavoli, Corani and Mangili 2016, "Should
//! we really use post-hoc tests based on mean-ranks?", JMLR 17; as `autorank` does).

use super::friedman::mean_ranks;
use super::holm::holm;
use super::signed_rank::{SignedRank, signed_rank};
use serde::Serialize;

/// One pair of methods `i < j` compared over the problems.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct SignedRankPair {
    /// The first method (column).
    pub i: usize,
    /// The second method (column).
    pub j: usize,
    /// The signed-rank test of column i against column j ([`signed_rank`]); `None` when
    /// the two are equal on every problem.
    pub test: Option<SignedRank>,
    /// The test's p-value, 1 when there is no test (nothing differs).
    pub p: f64,
    /// The Holm-adjusted p-value over all `k (k - 1) / 2` pairs.
    pub p_holm: f64,
}

/// Every pairwise signed-rank test between k methods over N problems.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct PairwiseSignedRank {
    /// Average rank of each method (1 = best), in input order, as [`friedman`](crate::friedman)
    /// ranks them.
    pub mean_ranks: Vec<f64>,
    /// The pairs `(0, 1), (0, 2), ..., (0, k-1), (1, 2), ..., (k-2, k-1)`.
    pub pairs: Vec<SignedRankPair>,
}

/// The Wilcoxon signed-rank test of every pair of methods over the problems, with Holm's
/// correction: `blocks[p][m]` is the value of method m on problem p, lower is better, as
/// [`friedman`](crate::friedman) takes it; the test of methods i and j ranks the scores
/// `score(blocks[p][i], blocks[p][j])` (`|a, b| a - b` for the plain differences;
/// [`relative_difference`](crate::relative_difference) for a scale-free score, which the
/// Bayesian test takes too). Benavoli et al. (2016) recommend this over
/// the mean-rank post-hoc tests (Nemenyi), whose outcome for a pair depends on the other
/// methods in the comparison. `None` unless there are at least 1 problem and 2 methods and
/// every row has the same length.
///
/// ```
/// // Method 0 is best on all 6 problems and method 1 on none.
/// let b: Vec<Vec<f64>> = (0..6).map(|p| vec![p as f64, p as f64 + 2.0, p as f64 + 1.5]).collect();
/// let t = optbench_stats::pairwise_signed_rank(&b, |a, b| a - b).unwrap();
/// assert_eq!(t.mean_ranks, [1.0, 3.0, 2.0]);
/// assert_eq!((t.pairs[0].i, t.pairs[0].j), (0, 1));
/// // Six ties of |d| = 2 (exact sign flips): p = 2 / 64; Holm over 3 pairs: 3 * 2 / 64.
/// assert_eq!(t.pairs[0].p, 0.03125);
/// assert_eq!(t.pairs[0].p_holm, 0.09375);
/// ```
pub fn pairwise_signed_rank(
    blocks: &[Vec<f64>],
    score: impl Fn(f64, f64) -> f64,
) -> Option<PairwiseSignedRank> {
    let k = blocks.first()?.len();
    if k < 2 || blocks.iter().any(|b| b.len() != k) {
        return None;
    }
    let zeros = vec![0.0; blocks.len()];
    let mut pairs = Vec::with_capacity(k * (k - 1) / 2);
    for i in 0..k {
        for j in i + 1..k {
            let d: Vec<f64> = blocks.iter().map(|b| score(b[i], b[j])).collect();
            let test = signed_rank(&d, &zeros);
            let p = test.map_or(1.0, |t| t.p);
            pairs.push(SignedRankPair {
                i,
                j,
                test,
                p,
                p_holm: p,
            });
        }
    }
    let raw: Vec<f64> = pairs.iter().map(|pair| pair.p).collect();
    for (pair, adjusted) in pairs.iter_mut().zip(holm(&raw)) {
        pair.p_holm = adjusted;
    }
    Some(PairwiseSignedRank {
        mean_ranks: mean_ranks(blocks, k),
        pairs,
    })
}

impl PairwiseSignedRank {
    /// The bars of a critical-difference diagram at level `alpha`: the maximal sets of two
    /// or more methods, contiguous in the order of mean rank, within which no pair differs
    /// significantly (`p_holm < alpha`), as autorank draws them. Each set lists its
    /// methods best first; the sets come in the order of their best method, and none is
    /// contained in another. A method in no set differs significantly from both of its
    /// neighbours in rank. Equal mean ranks keep the input order.
    ///
    /// ```
    /// use optbench_stats::{PairwiseSignedRank, SignedRankPair};
    /// let pair = |i, j, p_holm| SignedRankPair { i, j, test: None, p: p_holm, p_holm };
    /// let t = PairwiseSignedRank {
    ///     mean_ranks: vec![1.2, 2.0, 2.8],
    ///     pairs: vec![pair(0, 1, 0.3), pair(0, 2, 0.01), pair(1, 2, 0.2)],
    /// };
    /// assert_eq!(t.groups(0.05), [vec![0, 1], vec![1, 2]]);
    /// assert_eq!(t.groups(0.001), [vec![0, 1, 2]]);
    /// ```
    pub fn groups(&self, alpha: f64) -> Vec<Vec<usize>> {
        let k = self.mean_ranks.len();
        let mut differs = vec![vec![false; k]; k];
        for pair in self.pairs.iter().filter(|pair| pair.i < k && pair.j < k) {
            let significant = pair.p_holm < alpha;
            differs[pair.i][pair.j] = significant;
            differs[pair.j][pair.i] = significant;
        }
        let mut order: Vec<usize> = (0..k).collect();
        order.sort_by(|&a, &b| self.mean_ranks[a].total_cmp(&self.mean_ranks[b]));
        let mut groups: Vec<Vec<usize>> = Vec::new();
        let mut reached = 0;
        for start in 0..k {
            // Extend the set order[start..end] while the next method differs from none.
            let mut end = start + 1;
            while end < k && order[start..end].iter().all(|&m| !differs[m][order[end]]) {
                end += 1;
            }
            // A set ending no later than an earlier one is contained in it.
            if end - start >= 2 && end > reached {
                groups.push(order[start..end].to_vec());
                reached = end;
            }
        }
        groups
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    #[test]
    fn scipy_p_values_and_holm_by_hand() {
        let blocks = vec![
            vec![0.10, 0.35, 0.52],
            vec![1.20, 1.75, 1.31],
            vec![0.05, 0.42, 0.95],
            vec![2.00, 1.60, 2.90],
            vec![0.70, 0.78, 1.60],
            vec![0.33, 0.96, 0.47],
            vec![1.10, 2.15, 1.45],
            vec![0.01, 0.12, 0.89],
            vec![0.60, 0.57, 1.48],
            vec![0.25, 0.88, 1.06],
            vec![0.90, 1.37, 0.98],
            vec![0.45, 0.50, 1.74],
        ];
        let t = pairwise_signed_rank(&blocks, |a, b| a - b).unwrap();
        // scipy.stats.rankdata(T, axis=1).mean(axis=0) (SciPy 1.17.1): 14/12, 26/12, 32/12.
        for (r, e) in t.mean_ranks.iter().zip([14.0, 26.0, 32.0]) {
            assert_relative_eq!(*r, e / 12.0, max_relative = 1e-15);
        }
        // scipy.stats.wilcoxon(T[:, i], T[:, j]) (SciPy 1.17.1, defaults):
        // (0, 1): statistic 8.0, pvalue 0.01220703125
        // (0, 2): statistic 0.0, pvalue 0.00048828125
        // (1, 2): statistic 19.0, pvalue 0.12939453125
        // Holm by hand: sorted 0.00048828125 * 3 = 0.00146484375,
        // 0.01220703125 * 2 = 0.0244140625, 0.12939453125 * 1 (already increasing).
        let expected = [
            (0, 1, 8.0, 0.01220703125, 0.0244140625),
            (0, 2, 0.0, 0.00048828125, 0.00146484375),
            (1, 2, 19.0, 0.12939453125, 0.12939453125),
        ];
        assert_eq!(t.pairs.len(), 3);
        for (pair, (i, j, statistic, p, p_holm)) in t.pairs.iter().zip(expected) {
            assert_eq!((pair.i, pair.j), (i, j));
            assert_eq!(pair.test.map(|t| t.statistic), Some(statistic));
            assert_relative_eq!(pair.p, p, max_relative = 1e-13);
            assert_relative_eq!(pair.p_holm, p_holm, max_relative = 1e-13);
        }
        // alpha 0.05: 0 differs from 1 and 2, 1 and 2 do not -> one bar {1, 2}.
        assert_eq!(t.groups(0.05), [vec![1, 2]]);
        // alpha 0.01: only 0 vs 2 differs -> {0, 1} and {1, 2}.
        assert_eq!(t.groups(0.01), [vec![0, 1], vec![1, 2]]);
        assert!(pairwise_signed_rank(&[vec![1.0]], |a, b| a - b).is_none());
        assert!(pairwise_signed_rank(&[vec![1.0, 2.0], vec![1.0]], |a, b| a - b).is_none());
    }

    #[test]
    fn groups_worked_out_by_hand() {
        // Five methods given out of rank order: A = 3, B = 0, C = 4, D = 1, E = 2 with mean
        // ranks 1 .. 5 for A .. E. Significant (p_holm 0.01): A-C, A-D, A-E, B-E, C-E; every
        // other pair 0.5. Scanning A B C D E:
        //   from A: B joins (A-B 0.5), C differs from A       -> {A, B}
        //   from B: C, D join (B-C, B-D, C-D), E differs from B -> {B, C, D}
        //   from C: D joins, E differs from C -> {C, D}, inside {B, C, D}: dropped
        //   from D: E joins (D-E)              -> {D, E}
        //   from E: alone                      -> no bar
        let index = [3, 0, 4, 1, 2]; // A, B, C, D, E
        let mut mean_ranks = vec![0.0; 5];
        for (rank, &m) in index.iter().enumerate() {
            mean_ranks[m] = rank as f64 + 1.0;
        }
        let significant = [(0, 2), (0, 3), (0, 4), (1, 4), (2, 4)]; // in letters
        let mut pairs = Vec::new();
        for i in 0..5 {
            for j in i + 1..5 {
                let letter = |m| index.iter().position(|&x| x == m).unwrap();
                let (a, b) = (letter(i).min(letter(j)), letter(i).max(letter(j)));
                let p_holm = if significant.contains(&(a, b)) {
                    0.01
                } else {
                    0.5
                };
                pairs.push(SignedRankPair {
                    i,
                    j,
                    test: None,
                    p: p_holm,
                    p_holm,
                });
            }
        }
        let t = PairwiseSignedRank { mean_ranks, pairs };
        let (a, b, c, d, e) = (3, 0, 4, 1, 2);
        assert_eq!(t.groups(0.05), [vec![a, b], vec![b, c, d], vec![d, e]]);
        // At alpha 0.001 nothing differs: one bar of all five.
        assert_eq!(t.groups(0.001), [vec![a, b, c, d, e]]);
        // At alpha 1 everything differs: no bar.
        assert!(t.groups(1.0).is_empty());
    }
}
