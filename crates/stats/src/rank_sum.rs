//! The Wilcoxon rank-sum (Mann-Whitney U) test.

use super::normal::normal_sf;
use super::ranks::{mid_ranks, tie_sizes};
use serde::Serialize;

/// Both samples must be smaller than this for the exact distribution (R's `wilcox.test`
/// rule); larger samples use the normal approximation.
const EXACT_BELOW: usize = 50;

/// How the p-value of a [`RankSum`] was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RankSumMethod {
    /// The exact null distribution of U (no ties, both samples below 50).
    Exact,
    /// The normal approximation with tie and continuity correction.
    Normal,
}

/// The outcome of a two-sided rank-sum test of `x` against `y`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RankSum {
    /// `U_x = R_x - n_x (n_x + 1) / 2`: the number of pairs with `x_i > y_j`, ties counting
    /// one half (R's `W`). Small U means x tends to be lower (better).
    pub u: f64,
    /// The standardised statistic of the normal approximation (with continuity
    /// correction); `None` for the exact method.
    pub z: Option<f64>,
    /// Two-sided p-value.
    pub p: f64,
    /// How `p` was computed.
    pub method: RankSumMethod,
}

/// Two-sided Wilcoxon rank-sum test of `x` against `y` (lower values rank first).
///
/// Exact when both samples have fewer than 50 values and there are no ties:
/// `p = min(1, 2 min(P(U <= u), P(U >= u)))` under the null distribution of U, counted as
/// the coefficients of the Gaussian binomial coefficient `[n_x + n_y choose n_x]_q`
/// (Mann and Whitney 1947), in exact integer arithmetic. Otherwise the normal
/// approximation with mean `n_x n_y / 2`, the tie-corrected variance
/// `n_x n_y / 12 ((N + 1) - sum(t^3 - t) / (N (N - 1)))` and a continuity correction of
/// 0.5 towards the mean, as R's `wilcox.test(correct = TRUE)` and SciPy's `mannwhitneyu`
/// (`p = erfc(|z| / sqrt 2)` by [`normal_sf`](crate::normal_sf), equal to SciPy's to
/// ~1e-15 relative however small).
/// When every value is tied, `p = 1`. `None` if a sample is empty.
///
/// ```
/// // Hollander and Wolfe (1973, p. 69), the example of R's `?wilcox.test`:
/// let x = [0.80, 0.83, 1.89, 1.04, 1.45, 1.38, 1.91, 1.64, 0.73, 1.46];
/// let y = [1.15, 0.88, 0.90, 0.74, 1.21];
/// let t = optbench_stats::rank_sum(&x, &y).unwrap();
/// assert_eq!(t.u, 35.0);
/// assert!((t.p - 0.2544).abs() < 5e-5);
/// ```
pub fn rank_sum(x: &[f64], y: &[f64]) -> Option<RankSum> {
    let (nx, ny) = (x.len(), y.len());
    if nx == 0 || ny == 0 {
        return None;
    }
    let all: Vec<f64> = x.iter().chain(y).copied().collect();
    let ranks = mid_ranks(&all);
    let rx: f64 = ranks[..nx].iter().sum();
    let u = rx - (nx * (nx + 1)) as f64 / 2.0;
    let ties = tie_sizes(&all);
    let tied = ties.iter().any(|&t| t > 1);
    if !tied && nx < EXACT_BELOW && ny < EXACT_BELOW {
        let dist = u_distribution(nx, ny);
        let k = u.round() as usize;
        let lower: f64 = dist[..=k].iter().sum();
        let upper: f64 = dist[k..].iter().sum();
        let p = (2.0 * lower.min(upper)).min(1.0);
        return Some(RankSum {
            u,
            z: None,
            p,
            method: RankSumMethod::Exact,
        });
    }
    let n = (nx + ny) as f64;
    let mean = (nx * ny) as f64 / 2.0;
    let tie_term: f64 = ties.iter().map(|&t| (t * t * t - t) as f64).sum::<f64>() / (n * (n - 1.0));
    let var = (nx * ny) as f64 / 12.0 * ((n + 1.0) - tie_term);
    if var <= 0.0 {
        return Some(RankSum {
            u,
            z: Some(0.0),
            p: 1.0,
            method: RankSumMethod::Normal,
        });
    }
    // The continuity correction moves U half a unit towards the mean, and not at all at
    // the mean (R's `sign(z) * 0.5`; `f64::signum(0.0)` would be +1 and give p < 1 for
    // two identical samples).
    let d = u - mean;
    let correction = if d == 0.0 { 0.0 } else { 0.5 * d.signum() };
    let z = (d - correction) / var.sqrt();
    let p = (2.0 * normal_sf(z.abs())).min(1.0);
    Some(RankSum {
        u,
        z: Some(z),
        p,
        method: RankSumMethod::Normal,
    })
}

/// The null distribution of U for samples of sizes `m` and `n` without ties:
/// `P(U = u)` for `u = 0..=m n`.
///
/// The count of arrangements with `U = u` is the coefficient of `q^u` in
/// `[m + n choose m]_q = prod_{i=1..m} (1 - q^(n+i)) / (1 - q^i)`. Both steps of the
/// product are exact in `i128` for `m, n < 50` (the largest count, `C(98, 49) ~ 2.5e28`, is
/// far below `i128::MAX ~ 1.7e38`).
fn u_distribution(m: usize, n: usize) -> Vec<f64> {
    let (m, n) = if m <= n { (m, n) } else { (n, m) };
    let mut c: Vec<i128> = vec![1];
    for i in 1..=m {
        let s = n + i;
        let mut next = vec![0i128; c.len() + s];
        for (k, &v) in c.iter().enumerate() {
            next[k] += v;
            next[k + s] -= v;
        }
        // Divide by (1 - q^i): r[k] = next[k] + r[k - i], in place.
        for k in i..next.len() {
            next[k] += next[k - i];
        }
        next.truncate(next.len() - i);
        c = next;
    }
    let total: i128 = c.iter().sum();
    c.iter().map(|&v| v as f64 / total as f64).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use approx::assert_relative_eq;

    /// Enumerates every split of 0..m+n into an x-part of size m and counts U: an
    /// independent reference for the exact distribution.
    fn brute_force(m: usize, n: usize) -> Vec<f64> {
        let total = m + n;
        let mut counts = vec![0u64; m * n + 1];
        for mask in 0u32..(1 << total) {
            if mask.count_ones() as usize != m {
                continue;
            }
            // U = number of (x, y) pairs with x > y, values = positions.
            let mut u = 0;
            let mut ys_below = 0;
            for pos in 0..total {
                if mask & (1 << pos) != 0 {
                    u += ys_below;
                } else {
                    ys_below += 1;
                }
            }
            counts[u] += 1;
        }
        let sum: u64 = counts.iter().sum();
        counts.iter().map(|&c| c as f64 / sum as f64).collect()
    }

    #[test]
    fn exact_distribution_matches_enumeration() {
        for (m, n) in [(1, 1), (2, 3), (4, 4), (5, 7), (3, 9)] {
            let d = u_distribution(m, n);
            let b = brute_force(m, n);
            assert_eq!(d.len(), b.len());
            for (a, e) in d.iter().zip(&b) {
                assert_relative_eq!(a, e, max_relative = 1e-12);
            }
            assert_eq!(u_distribution(n, m), d, "symmetric in (m, n)");
        }
    }

    #[test]
    fn normal_p_values_equal_scipy_far_in_the_tail() {
        // x = 0, 1, ..., 59 and y = x + 27.5: no ties, 60 values each (normal method).
        // SciPy 1.17.1, scipy.stats.mannwhitneyu(x, y, method='asymptotic'):
        // statistic 528.0, pvalue 2.4952807993994337e-11.
        let x: Vec<f64> = (0..60).map(f64::from).collect();
        let y: Vec<f64> = x.iter().map(|v| v + 27.5).collect();
        let t = rank_sum(&x, &y).unwrap();
        assert_eq!((t.u, t.method), (528.0, RankSumMethod::Normal));
        assert_relative_eq!(t.p, 2.4952807993994337e-11, max_relative = 1e-14);
        // Each of 0..20 three times against each of 9..29 three times (ties).
        // scipy.stats.mannwhitneyu(np.repeat(np.arange(20.0), 3),
        // np.repeat(np.arange(20.0) + 9, 3)): statistic 544.5, pvalue 4.3313885213697824e-11.
        let x: Vec<f64> = (0..60).map(|i| f64::from(i / 3)).collect();
        let y: Vec<f64> = x.iter().map(|v| v + 9.0).collect();
        let t = rank_sum(&x, &y).unwrap();
        assert_eq!(t.u, 544.5);
        assert_relative_eq!(t.p, 4.3313885213697824e-11, max_relative = 1e-14);
    }

    #[test]
    fn identical_samples_give_p_one_exactly() {
        // Two identical 15-run samples: every value tied across the samples, U = n1 n2 / 2
        // = 112.5 exactly, so the continuity correction must not apply (R's
        // `sign(0) * 0.5 = 0`; SciPy 1.17.1 `mannwhitneyu(x, x)` gives pvalue 1.0). Before
        // the fix `f64::signum(0.0) = +1` gave 0.9834.
        let x: Vec<f64> = (0..15).map(|i| 0.5 + f64::from(i) * 0.25).collect();
        let t = rank_sum(&x, &x).unwrap();
        assert_eq!(
            (t.u, t.method, t.z, t.p),
            (112.5, RankSumMethod::Normal, Some(0.0), 1.0)
        );
        // Half a unit off the mean (ties, so the normal method): U = 5 against a mean of
        // 4.5, the correction takes it to the mean and p = 1 (SciPy 1.17.1
        // `mannwhitneyu([2, 2, 4], [1, 3, 3])`: statistic 5.0, pvalue 1.0).
        let t = rank_sum(&[2.0, 2.0, 4.0], &[1.0, 3.0, 3.0]).unwrap();
        assert_eq!((t.u, t.p), (5.0, 1.0));
    }

    #[test]
    fn exact_distribution_is_exact_at_the_largest_size() {
        // m = n = 49: total count C(98, 49) = 25477612258980856902730428600 (exact).
        let d = u_distribution(49, 49);
        assert_eq!(d.len(), 49 * 49 + 1);
        // P(U = 0) = 1 / C(98, 49).
        assert_relative_eq!(
            d[0],
            1.0 / 25477612258980856902730428600.0,
            max_relative = 1e-12
        );
        assert_relative_eq!(d.iter().sum::<f64>(), 1.0, max_relative = 1e-12);
        // Symmetry of the null distribution: P(U = u) = P(U = mn - u).
        assert_relative_eq!(d[100], d[49 * 49 - 100], max_relative = 1e-12);
    }
}
