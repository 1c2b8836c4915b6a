//! The Friedman test over problems, and the Nemenyi post-hoc test (Demšar 2006).

use super::friedman_exact::{Permutation, permutation_p};
use super::normal::normal_cdf;
use super::ranks::{mid_ranks, tie_sizes};
use serde::Serialize;
use statrs::distribution::{ChiSquared, ContinuousCDF, FisherSnedecor};

/// The Friedman test of k methods over N blocks (problems).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Friedman {
    /// Number of methods.
    pub k: usize,
    /// Number of blocks (problems).
    pub n: usize,
    /// Average rank of each method (1 = best), in input order.
    pub mean_ranks: Vec<f64>,
    /// Friedman's statistic with the correction for ties (as SciPy's `friedmanchisquare`
    /// and R's `friedman.test`): [`chi2_uncorrected`](Self::chi2_uncorrected) divided by
    /// `1 - sum (t^3 - t) / (N k (k^2 - 1))`, the sum over the groups of t tied values
    /// within each block. Without ties both are the same.
    pub chi2: f64,
    /// Friedman's statistic without a tie correction, as in Demšar (2006, section 3.2.2):
    /// `chi2_F = 12 N / (k (k + 1)) [sum R_j^2 - k (k + 1)^2 / 4]`.
    pub chi2_uncorrected: f64,
    /// Its p-value from the chi-square distribution with k - 1 degrees of freedom, never
    /// below [`Permutation::p_min`] (an asymptotic p the design cannot produce is
    /// reported as that smallest attainable p).
    pub p_chi2: f64,
    /// Iman and Davenport's statistic `F_F = (N - 1) chi2 / (N (k - 1) - chi2)` from the
    /// tie-corrected `chi2` (infinite when every block ranks the methods the same way).
    pub iman_davenport: f64,
    /// Its p-value from F with (k - 1, (k - 1)(N - 1)) degrees of freedom, never below
    /// [`Permutation::p_min`]; NaN (undefined) when `F_F` is infinite, where only
    /// `p_chi2` applies (reporting 0 there would claim significance from as few as two
    /// problems).
    pub p_iman_davenport: f64,
    /// The permutation p-value (exact for small designs, else seeded Monte Carlo with its
    /// standard error) and the smallest p the design can produce: the p to read when N or
    /// k is small, where the asymptotic ones are far off (k = 5, N = 3: chi-square 0.0218,
    /// Iman-Davenport 1.9e-5, exact 9.0e-4, smallest attainable 6.9e-5).
    pub permutation: Permutation,
}

/// The Friedman test; `blocks[i][j]` is the value of method j on block i, lower is better.
///
/// Ranks within each block are mid-ranks. [`Friedman::chi2`] carries the tie correction
/// (SciPy's and R's value), [`Friedman::chi2_uncorrected`] is Demšar's (2006, section
/// 3.2.2) formula without it; the p-values and Iman-Davenport's statistic use the corrected
/// one. When every block is one tie (all methods equal everywhere) the correction is
/// undefined and both are 0. [`Friedman::permutation`] is the permutation p-value of the
/// same statistic (see [`Permutation`]); the asymptotic p-values are floored at the
/// smallest p the design can produce. `None` unless there are at least 2 blocks and 2 methods and
/// every block has the same number of values.
///
/// ```
/// // Three methods ranked the same way on four problems: mean ranks 1, 2, 3 and
/// // chi2 = 12 * 4 / (3 * 4) * (1 + 4 + 9 - 3 * 16 / 4) = 8.
/// let b = vec![vec![1.0, 2.0, 3.0]; 4];
/// let f = optbench_stats::friedman(&b).unwrap();
/// assert_eq!(f.mean_ranks, [1.0, 2.0, 3.0]);
/// assert!((f.chi2 - 8.0).abs() < 1e-12);
/// ```
pub fn friedman(blocks: &[Vec<f64>]) -> Option<Friedman> {
    let n = blocks.len();
    let k = blocks.first()?.len();
    if n < 2 || k < 2 || blocks.iter().any(|b| b.len() != k) {
        return None;
    }
    let mean_ranks = mean_ranks(blocks, k);
    let ties: f64 = blocks
        .iter()
        .flat_map(|block| tie_sizes(block))
        .map(|t| (t * t * t - t) as f64)
        .sum();
    let (nf, kf) = (n as f64, k as f64);
    let sum_sq: f64 = mean_ranks.iter().map(|r| r * r).sum();
    let chi2_uncorrected =
        (12.0 * nf / (kf * (kf + 1.0)) * (sum_sq - kf * (kf + 1.0).powi(2) / 4.0)).max(0.0);
    let correction = 1.0 - ties / (nf * kf * (kf * kf - 1.0));
    let chi2 = if correction > 0.0 {
        chi2_uncorrected / correction
    } else {
        0.0
    };
    let permutation = permutation_p(blocks);
    let floor = |p: f64| p.max(permutation.p_min);
    let p_chi2 = ChiSquared::new(kf - 1.0).map_or(f64::NAN, |d| floor(d.sf(chi2)));
    let denom = nf * (kf - 1.0) - chi2;
    let (iman_davenport, p_iman_davenport) = if denom <= 0.0 {
        (f64::INFINITY, f64::NAN)
    } else {
        let f = (nf - 1.0) * chi2 / denom;
        let p = FisherSnedecor::new(kf - 1.0, (kf - 1.0) * (nf - 1.0))
            .map_or(f64::NAN, |d| floor(d.sf(f)));
        (f, p)
    };
    Some(Friedman {
        k,
        n,
        mean_ranks,
        chi2,
        chi2_uncorrected,
        p_chi2,
        iman_davenport,
        p_iman_davenport,
        permutation,
    })
}

/// The average over the blocks of each method's mid-rank within its block (1 = lowest
/// value = best); every block holds k values.
pub(crate) fn mean_ranks(blocks: &[Vec<f64>], k: usize) -> Vec<f64> {
    // Rank sums are exact (multiples of 1/2), so the one division rounds once.
    let mut sums = vec![0.0; k];
    for block in blocks {
        for (m, r) in sums.iter_mut().zip(mid_ranks(block)) {
            *m += r;
        }
    }
    sums.iter().map(|s| s / blocks.len() as f64).collect()
}

/// `P(W <= w)` for the range W of k independent standard normal values (the studentized
/// range with infinite degrees of freedom):
/// `k * integral phi(z) [Phi(z + w) - Phi(z)]^(k - 1) dz`, by composite Simpson's rule on
/// [-9, 9] with 3000 intervals (absolute error below 1e-9 for k <= 50).
pub fn studentized_range_cdf(w: f64, k: usize) -> f64 {
    if w <= 0.0 || k < 2 {
        return if k < 2 { 1.0 } else { 0.0 };
    }
    let (a, b, intervals) = (-9.0f64, 9.0f64, 3000usize);
    let h = (b - a) / intervals as f64;
    let f = |z: f64| {
        let inner = (normal_cdf(z + w) - normal_cdf(z)).max(0.0);
        (-0.5 * z * z).exp() / (2.0 * std::f64::consts::PI).sqrt() * inner.powi(k as i32 - 1)
    };
    let mut s = f(a) + f(b);
    for i in 1..intervals {
        let z = a + i as f64 * h;
        s += if i % 2 == 1 { 4.0 } else { 2.0 } * f(z);
    }
    (k as f64 * s * h / 3.0).clamp(0.0, 1.0)
}

/// The Nemenyi critical value `q_alpha` for k methods: the `1 - alpha` quantile of the
/// studentized range of k normals divided by `sqrt 2` (Demšar 2006, Table 5a:
/// 1.960, 2.343, 2.569, ... for k = 2, 3, 4 at alpha = 0.05). Found by bisection on
/// [`studentized_range_cdf`]. `None` for k < 2 or alpha outside (0, 1).
pub fn nemenyi_q(k: usize, alpha: f64) -> Option<f64> {
    if k < 2 || !(alpha > 0.0 && alpha < 1.0) {
        return None;
    }
    let (mut lo, mut hi) = (0.0f64, 20.0f64);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if studentized_range_cdf(mid, k) < 1.0 - alpha {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(0.5 * (lo + hi) / std::f64::consts::SQRT_2)
}

/// The Nemenyi critical difference of average ranks for k methods over n problems:
/// `CD = q_alpha sqrt(k (k + 1) / (6 n))` (Demšar 2006, section 3.2.2). Two methods whose
/// average ranks differ by at least CD differ significantly.
///
/// ```
/// // Demšar (2006): k = 4, N = 14, alpha = 0.05 -> q = 2.569, CD = 1.25.
/// let cd = optbench_stats::nemenyi_cd(4, 14, 0.05).unwrap();
/// assert!((cd - 1.25).abs() < 0.005);
/// ```
pub fn nemenyi_cd(k: usize, n: usize, alpha: f64) -> Option<f64> {
    if n == 0 {
        return None;
    }
    Some(nemenyi_q(k, alpha)? * (k as f64 * (k as f64 + 1.0) / (6.0 * n as f64)).sqrt())
}

/// The Nemenyi p-value of a difference `d` of average ranks between two of k methods over
/// n problems: `1 - P(W <= sqrt 2 * d / sqrt(k (k + 1) / (6 n)))` with W the range of k
/// normals.
pub fn nemenyi_p(d: f64, k: usize, n: usize) -> f64 {
    let se = (k as f64 * (k as f64 + 1.0) / (6.0 * n as f64)).sqrt();
    1.0 - studentized_range_cdf(std::f64::consts::SQRT_2 * d.abs() / se, k)
}

#[cfg(test)]
mod tests {
    use super::*;
    use statrs::distribution::Normal;

    #[test]
    fn range_of_two_normals_is_sqrt2_half_normal() {
        // W = |Z1 - Z2| ~ sqrt(2) |N(0,1)|: P(W <= w) = 2 Phi(w / sqrt 2) - 1.
        let nd = Normal::standard();
        for w in [0.5, 1.0, 2.77] {
            let e = 2.0 * nd.cdf(w / std::f64::consts::SQRT_2) - 1.0;
            assert!((studentized_range_cdf(w, 2) - e).abs() < 1e-9);
        }
        assert_eq!(studentized_range_cdf(0.0, 3), 0.0);
        // Perfect agreement: chi2 = N (k - 1) and F_F is infinite, its p undefined.
        let f = friedman(&[vec![1.0, 2.0], vec![1.0, 2.0]]).unwrap();
        assert!((f.chi2 - 2.0).abs() < 1e-12);
        assert!(f.iman_davenport.is_infinite() && f.p_iman_davenport.is_nan());
        // P(chi2_1 > 2) = 2 (1 - Phi(sqrt 2)) = 0.1573 is below 1/2, the smallest p two
        // methods on two problems can produce (the second block as the first: 1 of 2): so 1/2,
        // which is also the exact permutation p.
        assert!(2.0 * nd.sf(2f64.sqrt()) < 0.5);
        assert_eq!(
            (f.p_chi2, f.permutation.p, f.permutation.p_min),
            (0.5, 0.5, 0.5)
        );
        assert!(nemenyi_q(1, 0.05).is_none());
        assert!(nemenyi_q(3, 1.5).is_none());
    }
}
